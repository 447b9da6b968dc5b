"""The thesis's printed variable-asymmetry forms (Ch. IV–V, App. C), as reconstructed.

Reference only: typed from the thesis "Dynamics of Ballistic Bodies with
Variable Asymmetries" through docs/equations.md (section 3), never used by
symrv itself.  Each function cites the equation it transcribes; where the
printed form is wrong both the printed and the corrected form are given and
the tests pin the derived one (reports/errata.md records the evidence).

Notation (thesis): θ = β + iα, C = 1 − λ², D = μλ, θ_T = β_T + iα_T the trim
of the resident asymmetries alone, H the ball's trim factor (4-25/4-26), K
the ball's stiffness (4-23), ρ the race radius, h the race damping.

The second half holds the thesis's example data (Tables I and II) and the
reading of them used by the report and the tests, with every assumption the
printed tables leave open.
"""

from __future__ import annotations

import sympy as sp

I = sp.I  # noqa: E741 - imaginary unit, as in the thesis


# ---------------------------------------------------------------------------
# Ball equilibria (TH-EQ-4-24..4-28, 5-1)
# ---------------------------------------------------------------------------
def ball_trim(beta_T, alpha_T, H, lam, mu, phi):
    """Thesis Eqs. 4-16/4-17 with α_c = β_c = 0 written as 4-25/4-26 before φ = φ_eq.

    ``β = β_T + H(C cos φ + D sin φ)``, ``α = α_T + H(C sin φ − D cos φ)``
    (the form used in the text after Eq. 4-30 for R_M).  Returns (β, α).
    """
    C, D = 1 - lam**2, mu * lam
    return (
        beta_T + H * (C * sp.cos(phi) + D * sp.sin(phi)),
        alpha_T + H * (C * sp.sin(phi) - D * sp.cos(phi)),
    )


def ball_equilibrium(beta_T, alpha_T, H, lam, mu, N):
    """Thesis Eqs. 4-27/4-28 (TH-EQ-4-27 [T]) for a given branch value ``N``.

    ``β_eq = (β_T N + α_T HD)θ'/(α_T² + β_T²)``,
    ``α_eq = (−β_T HD + α_T N)θ'/(α_T² + β_T²)`` with ``θ' = HC + N`` (Eq. 5-1).
    Returns (β_eq, α_eq, θ').
    """
    C, D = 1 - lam**2, mu * lam
    theta_p = H * C + N
    t2 = alpha_T**2 + beta_T**2
    return (
        (beta_T * N + alpha_T * H * D) * theta_p / t2,
        (-beta_T * H * D + alpha_T * N) * theta_p / t2,
        theta_p,
    )


def ball_N_squared(beta_T, alpha_T, H, lam, mu):
    """Thesis Eq. 4-28: ``N² = α_T² + β_T² − H²D²`` (N = ± its root)."""
    return alpha_T**2 + beta_T**2 - (H * mu * lam) ** 2


def ball_H(m, m_t, rho, x, CA, CM, d, I_A, Ix, lam, mu):
    """Thesis 4-25/4-26 H = −(mρC_xo/(m_t C_Mθ d) + λ² m x ρ/(I_A − I_x))/(C² + D²)."""
    C, D = 1 - lam**2, mu * lam
    return -(m * rho * CA / (m_t * CM * d) + lam**2 * m * x * rho / (I_A - Ix)) / (C**2 + D**2)


def ball_resident_trim(Cn0, Cm0, CA, Y_M, Z_M, CM, d, lam, mu):
    """Thesis 4-25/4-26 β_T, α_T.

    A_1 = (C_no + C_xo Y_M/d)/C_Mθ, B_1 = −(C_mo − C_xo Z_M/d)/C_Mθ.
    """
    C, D = 1 - lam**2, mu * lam
    A1 = (Cn0 + CA * Y_M / d) / CM
    B1 = -(Cm0 - CA * Z_M / d) / CM
    return (A1 * C + B1 * D) / (C**2 + D**2), (B1 * C - A1 * D) / (C**2 + D**2)


def ball_restoring(beta_T, alpha_T, H, K, lam, mu, phi):
    """Text after Eq. 4-30: ``R_M = −K(β_T sin φ − α_T cos φ + HD)`` (4-29 with 4-16/4-17)."""
    return -K * (beta_T * sp.sin(phi) - alpha_T * sp.cos(phi) + H * mu * lam)


def ball_restoring_slope_printed(beta_T, alpha_T, K, phi):
    """Text before Eq. 4-31: ``dR_M/dφ = −K(β_T cos φ + α_T sin φ)``; at φ_eq, −KN (4-31)."""
    return -K * (beta_T * sp.cos(phi) + alpha_T * sp.sin(phi))


# ---------------------------------------------------------------------------
# Characteristic equation (TH-EQ-4-29/4-30)
# ---------------------------------------------------------------------------
def characteristic_printed(s, E_R, E_I, F_R, F_I, rho, h_over_mb, K, N, H_prime):
    """Thesis Eq. 4-30 as printed (TH-EQ-4-30 [T/R]).

    ``(s² + E_R s + F_R)²(ρs² + (h/m_b)s − KN) + (E_I s − F_I)²(ρs² + (h/m_b)s − KN)
    + K H'(s² + E_R s + F_R)``.
    """
    P = s**2 + E_R * s + F_R
    ball = rho * s**2 + h_over_mb * s - K * N
    return P**2 * ball + (E_I * s - F_I) ** 2 * ball + K * H_prime * P


def characteristic_corrected(s, E_R, E_I, F_R, F_I, rho, h_over_mb, K, theta_p, omega2, h0):
    """docs/equations.md TH-EQ-4-30 [D] caution: the consistent linearisation.

    θ-block determinant ``(s² + E_R s + F_R)² + (E_I s + F_I)²``, direct stiffness
    ``−Kθ'`` and θ-forcing ``iω²h_0 e^{iφ}δφ`` (``h_0 = H(C² + D²)``, ``H' = −h_0ω²``).
    """
    P = s**2 + E_R * s + F_R
    Q = E_I * s + F_I
    return (P**2 + Q**2) * (rho * s**2 + h_over_mb * s - K * theta_p) + K * omega2 * h0 * P


def H_prime_printed(m, rho, x, p, I_lat, Ip, CA, m_t, d):
    """Thesis after Eq. 4-30: ``H' = −mρ(xp²/I + C_xo/(I' m_t d))`` (I_lat: the lateral I)."""
    return -m * rho * (x * p**2 / I_lat + CA / (Ip * m_t * d))


# ---------------------------------------------------------------------------
# Running ball and roll (TH-EQ-4-32, 4-33)
# ---------------------------------------------------------------------------
#: Thesis after Eq. 4-32: the ball "is driven in the direction of −KHλ" (printed);
#: docs/equations.md: +KHλ (the ball accelerates along −R_M).
RUNNING_DIRECTION_PRINTED = -1
RUNNING_DIRECTION_CORRECTED = +1


def roll_ratio_race_term_printed(rho, h, phidot):
    """Thesis Eq. 4-33 as printed: the race term ``−ρhφ`` (dot lost, no 1/(I_x p_cr))."""
    return -rho * h * phidot


def roll_ratio_race_term_corrected(rho, h, phidot, Ix, p_cr):
    """docs/equations.md TH-EQ-4-33 [R]: ``+ρ h φ̇/(I_x p_cr)``."""
    return rho * h * phidot / (Ix * p_cr)


# ---------------------------------------------------------------------------
# Rotating flap (TH-EQ-C-1..C-6)
# ---------------------------------------------------------------------------
def flap_trim(beta_T, alpha_T, C_Tf, lam, mu, phi, phi_f):
    """Thesis Eqs. C-2/C-3: ``β = β_T + C_Tf(C sin ψ − D cos ψ)``,
    ``α = α_T − C_Tf(C cos ψ + D sin ψ)``, ψ = φ + φ_f, ``C_Tf = C_Mf/(C_Mθ(C² + D²))``.

    Returns (β, α)."""
    C, D = 1 - lam**2, mu * lam
    psi = phi + phi_f
    return (
        beta_T + C_Tf * (C * sp.sin(psi) - D * sp.cos(psi)),
        alpha_T - C_Tf * (C * sp.cos(psi) + D * sp.sin(psi)),
    )


def flap_Nf(beta_T, alpha_T, C_Tf, lam, mu, phi_f, sign=1):
    """Thesis C-4/C-5 N_f (printed and corrected agree): ±[(D cos φ_f − C sin φ_f)² − (C² + D²)
    + (α_T² + β_T²)/C_Tf²]^½."""
    C, D = 1 - lam**2, mu * lam
    return sign * sp.sqrt(
        (D * sp.cos(phi_f) - C * sp.sin(phi_f)) ** 2
        - (C**2 + D**2)
        + (alpha_T**2 + beta_T**2) / C_Tf**2
    )


def flap_equilibrium_printed(beta_T, alpha_T, C_Tf, lam, mu, phi_f, Nf):
    """Thesis Eqs. C-4/C-5 as printed: ``β_eq = (β_T N_f + α_T C_Tf(D cos φ_f + D sin φ_f))θ_f``,
    ``α_eq = (α_T N_f − β_T C_Tf(C cos φ_f + D sin φ_f))θ_f``,
    ``θ_f = C_Tf(C sin φ_f − D cos φ_f + N_f)/(α_T² + β_T²)``.  Returns (β_eq, α_eq)."""
    C, D = 1 - lam**2, mu * lam
    theta_f = C_Tf * (C * sp.sin(phi_f) - D * sp.cos(phi_f) + Nf) / (alpha_T**2 + beta_T**2)
    return (
        (beta_T * Nf + alpha_T * C_Tf * (D * sp.cos(phi_f) + D * sp.sin(phi_f))) * theta_f,
        (alpha_T * Nf - beta_T * C_Tf * (C * sp.cos(phi_f) + D * sp.sin(phi_f))) * theta_f,
    )


def flap_equilibrium_corrected(beta_T, alpha_T, C_Tf, lam, mu, phi_f, Nf):
    """docs/equations.md TH-EQ-C-4/C-5 [R]: with X = C cos φ_f + D sin φ_f,
    ``β_eq = C_Tf θ_f(β_T N_f + α_T X)``, ``α_eq = C_Tf θ_f(α_T N_f − β_T X)``.

    Returns (β_eq, α_eq)."""
    C, D = 1 - lam**2, mu * lam
    X = C * sp.cos(phi_f) + D * sp.sin(phi_f)
    theta_f = C_Tf * (C * sp.sin(phi_f) - D * sp.cos(phi_f) + Nf) / (alpha_T**2 + beta_T**2)
    return (
        C_Tf * theta_f * (beta_T * Nf + alpha_T * X),
        C_Tf * theta_f * (alpha_T * Nf - beta_T * X),
    )


def flap_K_printed(x, p, CN, QS, m_t, rho_f, CNf, rho, m_f):
    """Thesis Eq. C-6: ``K = xp² − C_Nθ QS/m_t − ρ_f C_Nf QS/(ρ m_f)``."""
    return x * p**2 - CN * QS / m_t - rho_f * CNf * QS / (rho * m_f)


def flap_K_printed_in_model_symbols(S, rho):
    """C-6 (:func:`flap_K_printed`) in the model's symbols ``S`` (``SYM``), as compared:
    ``x = x_b``, ``QS = q̄S``, ``m_t = m`` (the vehicle mass where the thesis prints m_t),
    the flap's ``ρ_f``, ``C_Nf``, ``m_f`` as new symbols and ``rho`` its radius of gyration."""
    return flap_K_printed(
        S.x_b,
        S.p,
        S.CN_alpha,
        S.qbar * S.S,
        S.m,
        sp.Symbol("rho_f", positive=True),
        sp.Symbol("C_Nf", real=True),
        rho,
        sp.Symbol("m_f", positive=True),
    )


# ---------------------------------------------------------------------------
# Quoted numbers (Ch. VI)
# ---------------------------------------------------------------------------
#: Ch. VI: the largest μ with a real N at λ = 2.5, per m_b/m_v (Figs. 5 and 6).
MAX_MU_REAL_N_AT_2P5 = {0.01: 0.6, 0.03: 0.2}

#: Ch. VI, Run 9: "a stable ball equilibrium position ... until Q = 7000 when the
#: position becomes unstable ... the stability condition determined by Equation (4-31)
#: is insufficient ... no stable equilibrium ball position exists until λ decreases to
#: less than unity" (lb/ft²).
RUN9_Q_PSF = 7000.0

#: Table II: run → (λ values, μ values, C_mo, C_no, m_b/m_v, h).
TABLE2 = {
    1: ((0.02, 0.3, 2.0), (1.0, 0.3, 0.07), -0.001, 0.0, 0.01, 0.1),
    2: ((0.5,), (0.2,), -0.001, 0.0, 0.01, 1.0),
    3: ((1.02, 1.21, 1.26, 1.35), (0.25, 0.79, 0.84, 0.90), 0.001, 0.0, 0.01, 0.1),
    4: ((1.75,), (0.08,), 0.001, 0.0, 0.01, 0.3),
    5: ((0.86, 0.92), (0.98, 0.20), 0.0, -0.001, 0.01, 1.0),
    6: ((1.62,), (0.1,), 0.0, 0.001, 0.01, 1.0),
    7: ((1.29, 1.75), (0.09, 0.08), 0.001, 0.0, 0.03, 3.0),
    8: ((0.53,), (0.30,), 0.001, 0.0, 0.03, 0.9),
    9: ((0.67, 0.85), (0.91, 0.20), 0.0, -0.001, 0.03, 0.3),
    10: ((0.40,), (0.18,), -0.001, 0.0, 0.03, 0.3),
}

#: Table II runs without plotted equilibrium points (Figs. 7–9): run → (C_mo, C_no,
#: m_b/m_v, h); runs 12 and 13 carry the resident asymmetry only (no ball).
TABLE2_HISTORY_ONLY = {
    11: (0.001, 0.0, 0.01, 1.0),
    12: (0.0, -0.001, 0.0, None),
    13: (0.001, 0.0, 0.0, None),
}

#: Ch. VI on Figs. 7–9, statements the histories are checked against.
#: Run 4 (h = 0.3): λ falls to 1.03 and is held ("in equilibrium ... persists with a
#: slow increase in λ"); beyond λ = 1.4 no ball equilibrium exists and "the ball will
#: drive the roll ratio down" (t ≈ 24 s on Runs 4 and 11).
RUN4_LOCK_LAMBDA = 1.03
RUN4_RUNNING_LAMBDA = 1.4
RUN4_SPIN_DOWN_TIME = 24.0
#: Runs 7/8: "possible equilibrium conditions end at λ = 1.1"; Run 7 (h = 3.0): "its
#: roll rate goes negative", then an equilibrium at λ = −0.3; Run 8 (h = 0.9): ball
#: equilibrium at λ = 0.81 at t = 9 s, lost at t = 10.5 s, re-established at 12.5 s,
#: "repeated throughout the remainder of the trajectory".
RUN7_NEGATIVE_LAMBDA = -0.3
RUN8_LOCK = (0.81, 9.0)

# ---------------------------------------------------------------------------
# Reading of the example data (assumptions; every one is stated in the report)
# ---------------------------------------------------------------------------
FT = 0.3048
LBF = 4.4482216152605
PSF = LBF / FT**2

#: Table I gives the race as "x = −2.5, ρ = 1.0" without units.  Read as feet: the
#: thesis's trajectory data are in ft, ft/s and lb/ft², and feet is the only reading
#: that reproduces the quoted μ limits at λ = 2.5 (inches give no visible effect,
#: units of d put the race 8.75 ft behind the c.g.).
RACE_STATION_FT = -2.5
RACE_RADIUS_FT = 1.0
#: Table II's race damping h: force per rad/s of φ̇ (Eq. 4-19 F_b^t = −hφ̇; 4-21 has
#: hφ̇/m_b with ρφ̈ in ft/s²), read as lb·s.
DAMPING_UNIT = LBF  # N·s per (lb·s)
#: "Vehicle static margin = .03 d", "the net static margin of the system is held
#: constant for all examples" (Ch. VI): read as the margin of vehicle + ball about the
#: system c.g., so the vehicle's own C_mα is made more negative by the ball's
#: −x C_Nθ m_b/(m_t d) (Eq. 4-16's system C_Mθ).
SYSTEM_STATIC_MARGIN = 0.03
#: Trajectory of Table I (App. B): V0, γ, h0 and the B-1 atmosphere.
TRAJECTORY = {"velocity_fps": 25000.0, "gamma_deg": -20.0, "altitude_ft": 175000.0}
