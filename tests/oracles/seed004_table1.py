"""Seed 004 Table 1 and the numbers its text quotes for the Table-1 trajectory, as printed.

Typed from the OCR of seed 004 (Hodapp, "Effects of Unsymmetrical Stability
Derivative Characteristics on Re-entry Vehicle Transient Angular Motion"):
Table 1 "Comparison of analytical and numerical results (G = 1.15)" and the
section "Numerical Analysis". Nothing here is computed; this module imports
nothing from symrv.

Table 1 prints the slow transient vector only ("analytical results for the
damping and frequency of a slow transient vector are compared"): λ_s and ω_s
from Eqs. 32 and 34 (analytical) and from the roots of Eq. 7 (numerical). The
frequencies carry the table's own sign (positive at 200,000 and 150,000 ft).
"""

from __future__ import annotations

__all__ = [
    "AVERAGE_STATIC_SLOPE",
    "BALLISTIC_COEFFICIENT_PSF",
    "BAND_EDGES_G",
    "BASE_DIAMETER_FT",
    "CM_ALPHA",
    "CN_BETA",
    "FAST_OMEGA_ACCURACY",
    "GAMMA_DEG",
    "H0_FT",
    "OCR_75KFT_OMEGA_ANALYTIC",
    "ROLL_RATE",
    "ROWS",
    "SLOW_OMEGA_ACCURACY",
    "TABLE1",
    "V0_FPS",
    "G",
]

#: Table 1 rows: (h [ft], λ_s analytic [1/s], ω_s analytic [rad/s],
#: λ_s numerical [1/s], ω_s numerical [rad/s]). The OCR prints the altitude
#: column as "h (ft × 10⁻³)": 200, 150, 100, 75, 50, 25, 5.
TABLE1: tuple[tuple[float, float, float, float, float], ...] = (
    (200e3, -0.0043350, 13.039, -0.0043350, 13.039),
    (150e3, -0.036301, 4.1384, -0.036301, 4.1381),
    (100e3, -0.29503, -19.794, -0.29503, -19.791),
    (75e3, -0.79642, -41.770, -0.79642, -41.691),
    (50e3, -1.8792, -64.432, -1.8792, -64.400),
    (25e3, -3.0028, -59.446, -3.0028, -59.354),
    (5e3, -2.0765, -17.256, -2.0765, -17.068),
)

#: Table 1 as a mapping altitude [ft] → {"lambda_analytic", "omega_analytic",
#: "lambda_numerical", "omega_numerical"}.
ROWS: dict[float, dict[str, float]] = {
    h: {
        "lambda_analytic": la,
        "omega_analytic": wa,
        "lambda_numerical": ln,
        "omega_numerical": wn,
    }
    for h, la, wa, ln, wn in TABLE1
}

#: The OCR's token for the 75,000 ft analytical ω_s ("—~417701"): read as
#: −41.770 in :data:`TABLE1`; −41.701 (a doubled 7) is the other reading.
OCR_75KFT_OMEGA_ANALYTIC = "—~417701"

# --- the reference trajectory and vehicle (section "Numerical Analysis") ---------
#: Initial speed, ft/s ("U_i = 21,600 fps").
V0_FPS = 21600.0
#: Initial flight-path angle, deg ("γ_i = −20.6°").
GAMMA_DEG = -20.6
#: Initial altitude, ft ("h_i = 180,000 ft").
H0_FT = 180000.0
#: Roll rate, rad/s ("p_i = 18.85 rad/sec"; M_X = 0 keeps it constant).
ROLL_RATE = 18.85
#: Base diameter, ft ("a 1.25 ft (0.381 m) base diameter").
BASE_DIAMETER_FT = 1.25
#: Newtonian ballistic coefficient, lb/ft² ("approximately 1100 lb/ft²").
BALLISTIC_COEFFICIENT_PSF = 1100.0
#: Critical frequency ratio of Table 1.
G = 1.15
#: Static-moment slopes of the G = 1.15 example (text after Eq. 34), per rad.
CM_ALPHA = -0.353
CN_BETA = 0.267
#: Their average, (−C_mα + C_nβ)/2 (text after Eq. 34), per rad.
AVERAGE_STATIC_SLOPE = 0.31

# --- claims of the text about Table 1 and the trajectory ------------------------
#: "the theory [Eq. (42)] predicts the vehicle to be unstable for G < 0.986 and
#: G > 1.014" at the high-altitude resonance encounter of Fig. 4.
BAND_EDGES_G = (0.986, 1.014)
#: "ω_s ... accurate within 0.2% down to an altitude of 25,000 ft".
SLOW_OMEGA_ACCURACY = 0.002
#: "the analytical expression for ω_f is accurate to within 0.04% over the
#: complete altitude range used in Table 1".
FAST_OMEGA_ACCURACY = 0.0004
