"""Theory against simulation: the 6-DOF integrator of ``symrv.simulate`` checked.

Each check compares a result of the theory (a derived linear model, a
quasi-steady trim, a printed closed form, a conservation law) with the
unreduced nonlinear equations integrated by :func:`symrv.simulate.six_dof`,
through a path that does not share the number being checked:

1. frozen conditions, small perturbation — the decay rates and frequencies
   read off the integrated ``α(t)``, ``β(t)`` by a multichannel matrix-pencil
   fit (:func:`matrix_pencil`, NumPy only) against the eigenvalues of the
   derived pitch/yaw pair (:func:`symrv.linear.linear_model`, seed 004
   Eqs. 1–7);
2. the settled trim of the integration with mass, aerodynamic and inertia
   asymmetries against the quasi-steady trim (:func:`symrv.trim.trim_angle`,
   seed 001 Eq. 2, seed 004 Ref. 7), and against the Newton equilibrium of
   the unreduced equations;
3. seed 004 Fig. 4 — the RVRTV on the reference entry with G = 1.0, 1.15,
   1.20: the undamped resonance crossings along the trajectory, the static
   criterion ℓ < 0 of the Routh array between them, and the growth of the
   slow vector there;
4. seed 000 Eq. 21 — the roll oscillation of a body with I_Y ≠ I_Z in
   torque-free coning, against the printed formula and against the exact
   extremes from the energy and momentum integrals;
5. torque-free motion over 10⁴ coning periods — |H|, kinetic energy, the
   inertial direction of H, the inertial velocity and the quaternion norm.

The cases (vehicles, conditions, initial states) and the references that do not
use the simulator come from :mod:`tests.oracles.simulator_cases`; the same checks
run, computed separately, in ``tests/reference/test_simulation_theory.py``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from symrv import plotting, roll, stability
from symrv.linear import linear_model
from symrv.model import FlightCondition, Vehicle
from symrv.numeric.models import angle_state_equilibrium
from symrv.plotting.simulation import plot_histories
from symrv.report import Erratum, ReportContext, residual, significant
from symrv.simulate import InitialState, Trajectory, six_dof
from symrv.stability import modes
from symrv.trim import trim_angle
from tests.oracles.simulator_cases import (
    EQ21_CASE,
    FIG4_G,
    FIG4_N_OUT,
    FIG4_ROLL_RATE,
    FIG4_T_END,
    TRIM_ALTITUDE,
    TRIM_AVERAGE,
    TRIM_ROLL_RATES,
    TRIM_T_END,
    TRIM_VELOCITY,
    FrozenCase,
    coning_period,
    conservation_case,
    eq21_case,
    eq21_printed,
    exact_roll_extreme,
    fig4_initial,
    frozen_cases,
    matrix_pencil,
    nearest,
    rotation_matrices,
    trim_vehicles,
    vehicle_with_G,
)

GROUP = "simulator (6-DOF integration against the theory)"


# ---------------------------------------------------------------------------
# Check 1: frozen small-perturbation modes
# ---------------------------------------------------------------------------
#: Absolute tolerance of the frozen runs, relative to the perturbation amplitude.
FROZEN_ATOL = 1e-7
#: Bound below which |Δ Re|/|m| of check 1 is the fit's noise: with rtol 1e-10 and atol
#: 1e-7 of the amplitude, changing both by a factor 3 (a change of the integrator's step
#: sequence, as another machine's floating point makes) moves |Δ Re|/|m| by up to 3e-8;
#: the bound leaves a factor 30. Relative to |Re m| the same noise is |m|/|Re m| times
#: larger (≈ 130 for the lightly damped modes, 1 for the real roots).
FROZEN_RE_BOUND = 1e-6


def _ceil1(x: float) -> float:
    """``x`` rounded up to one significant digit (a bound stays a bound when printed)."""
    e = math.floor(math.log10(x))
    return float(f"{math.ceil(x / 10**e)}e{e}")


def _c(z: complex, re: int = 5, im: int = 4) -> str:
    """``a ±bi`` with ``re``, ``im`` decimals; a part that rounds to zero is printed ``+0``."""
    a = 0.0 if round(z.real, re) == 0 else z.real
    b = 0.0 if round(z.imag, im) == 0 else z.imag
    return f"{a:.{re}f} {b:+.{im}f}i"


def frozen_modes(case: FrozenCase) -> tuple[np.ndarray, np.ndarray]:
    """Theory eigenvalues and the nearest fitted exponents of a frozen run.

    The run starts from ``α = a``, ``β = a/2``, ``q = 20a``, ``r = −10a``
    (1/s) so that every mode is excited.

    Returns
    -------
    tuple of numpy.ndarray
        ``linear_model(...).eigenvalues()`` and, for each, the nearest
        exponent fitted to the integrated ``α(t)``, ``β(t)``.
    """
    a = case.amplitude
    init = InitialState(
        case.altitude, case.velocity, alpha=a, beta=0.5 * a, q=20 * a, r=-10 * a, p=case.roll_rate
    )
    # atol 1e-7 of the perturbation: the 1e-6-rad case is integrated as accurately as the
    # 1e-3-rad ones (the default 1e-10 would be 1e-4 of it and dominate its fit)
    traj = six_dof(case.vehicle, init, case.t_end, mode="frozen", n_out=1001, atol=FROZEN_ATOL * a)
    fitted = matrix_pencil(traj.t, [traj.states["alpha"], traj.states["beta"]])
    theory = linear_model(case.vehicle, case.condition).eigenvalues()
    return theory, nearest(theory, fitted)


# ---------------------------------------------------------------------------
# Check 2: settled trim
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class TrimResult:
    """Quasi-steady, settled-integration and Newton trims (``β + iα``, rad)."""

    theory: complex
    simulation: complex
    newton: complex
    spread: float
    lambda_p: float


def settled_trim(vehicle: Vehicle, roll_rate: float) -> TrimResult:
    """Integrate from zero incidence at frozen conditions and average the settled part.

    The run lasts ``TRIM_T_END`` s (≥ 10 e-folding times of the slowest mode
    at 30 km) and the last ``TRIM_AVERAGE`` s are averaged; ``spread`` is
    the peak-to-peak of ``|ξ|`` there.
    """
    cond = FlightCondition.from_altitude(TRIM_ALTITUDE, TRIM_VELOCITY, roll_rate)
    init = InitialState(TRIM_ALTITUDE, TRIM_VELOCITY, p=roll_rate)
    traj = six_dof(vehicle, init, TRIM_T_END, mode="frozen", n_out=4001)
    last = traj.t >= TRIM_T_END - TRIM_AVERAGE
    xi = traj.states["beta"][last] + 1j * traj.states["alpha"][last]
    a, b, _, _ = angle_state_equilibrium(vehicle, TRIM_VELOCITY, cond.density, roll_rate)
    cf = modes.critical_frequencies(vehicle, cond)
    return TrimResult(
        theory=trim_angle(vehicle, cond),
        simulation=complex(np.mean(xi)),
        newton=complex(b, a),
        spread=float(np.ptp(np.abs(xi))),
        lambda_p=roll_rate / cf.p_crp,
    )


# ---------------------------------------------------------------------------
# Check 3: seed 004 Fig. 4
# ---------------------------------------------------------------------------
@lru_cache(maxsize=32)
def fig4_run(G: float, orientation: float = 0.0) -> Trajectory:
    """The straight-entry run of seed 004 Fig. 4 (exponential atmosphere, no trim, M_X = 0)."""
    return six_dof(
        vehicle_with_G(G),
        fig4_initial(orientation),
        FIG4_T_END,
        mode="straight",
        atmosphere="exponential",
        n_out=FIG4_N_OUT,
    )


def _condition_at(traj: Trajectory, t: float) -> FlightCondition:
    s = traj.states
    return FlightCondition(
        velocity=float(np.interp(t, traj.t, s["velocity"])),
        density=float(np.interp(t, traj.t, s["density"])),
        roll_rate=FIG4_ROLL_RATE,
    )


def _crossing(t: np.ndarray, y: np.ndarray, level: float) -> float:
    """First time ``y`` falls through ``level`` (linear interpolation)."""
    below = np.nonzero(y < level)[0]
    if below.size == 0 or below[0] == 0:
        raise ValueError("no downward crossing in the record")
    j = below[0]
    return float(t[j - 1] + (level - y[j - 1]) * (t[j] - t[j - 1]) / (y[j] - y[j - 1]))


def resonance_times(G: float) -> tuple[float, float]:
    """Times at which ``λ_p = 1`` and ``λ_y = Gλ_p = 1`` along the Fig. 4 run.

    ``λ_p = p/p_crp`` of :func:`symrv.stability.modes.critical_frequencies` (seed 004
    Eqs. 13–16) evaluated at the integrated speed and density.
    """
    traj = fig4_run(G)
    v = vehicle_with_G(G)
    step = 10
    ts = traj.t[::step]
    lam_p, lam_y = [], []
    for t in ts:
        cf = modes.critical_frequencies(v, _condition_at(traj, t))
        lam_p.append(cf.lambda_p)
        lam_y.append(cf.lambda_y)
    return _crossing(ts, np.array(lam_p), 1.0), _crossing(ts, np.array(lam_y), 1.0)


def static_criterion(G: float, t: float) -> tuple[float, int]:
    """``ℓ`` (Routh θ₂, seed 004 Eq. 39) and the number of right-half-plane roots at ``t``."""
    lm = linear_model(vehicle_with_G(G), _condition_at(fig4_run(G), t))
    arr = stability.routh_array(lm.charpoly())
    return float(arr.first_column[-1]), int(arr.rhp_roots)


def quasi_steady_gain(G: float, t0: float, t1: float, n: int = 201) -> float:
    """``exp ∫ max Re m dt`` over ``[t0, t1]``: the frozen-coefficient growth of the slow vector."""
    traj = fig4_run(G)
    v = vehicle_with_G(G)
    ts = np.linspace(t0, t1, n)
    sigma = np.array([linear_model(v, _condition_at(traj, t)).eigenvalues().real.max() for t in ts])
    return float(np.exp(np.sum(0.5 * (sigma[1:] + sigma[:-1]) * np.diff(ts))))


def slow_amplitude(traj: Trajectory, vehicle: Vehicle) -> np.ndarray:
    """``|ξ|`` averaged over one fast period: the slow vector's length (rad).

    The fast vector turns at ``ω_f ≈ p(2 − I_X/I)`` near resonance (seed 004
    Eq. 45 discussion); a moving average of ``ξ = β + iα`` over ``2π/ω_f``
    removes it.
    """
    dt = traj.t[1] - traj.t[0]
    omega_f = FIG4_ROLL_RATE * (2.0 - vehicle.axial_ratio)
    n = max(1, round(2 * math.pi / omega_f / dt))
    xi = traj.states["beta"] + 1j * traj.states["alpha"]
    return np.abs(np.convolve(xi, np.ones(n) / n, mode="same"))


@dataclass(frozen=True)
class Fig4Result:
    """Features of one Fig. 4 run.

    Attributes
    ----------
    t_p, t_y : float
        Times of ``λ_p = 1`` and ``λ_y = 1`` (s).
    slow_entry : float
        Slow-vector length at ``t_p`` (deg).
    slow_peak, t_peak : float
        Its largest value in ``[t_p, t_y + 1 s]`` (deg) and when.
    slow_final : float
        Its value at the end of the run (deg).
    total_peak : float
        Largest total angle of attack after ``t = 1 s`` (deg).
    termination : str
        The run's termination.
    """

    t_p: float
    t_y: float
    slow_entry: float
    slow_peak: float
    t_peak: float
    slow_final: float
    total_peak: float
    termination: str

    @property
    def growth(self) -> float:
        """``slow_peak / slow_entry``."""
        return self.slow_peak / self.slow_entry


def fig4_result(G: float, orientation: float = 0.0) -> Fig4Result:
    """Resonance times and the slow-vector growth of the Fig. 4 run for ``G``."""
    traj = fig4_run(G, orientation)
    t_p, t_y = resonance_times(G)
    amp = np.degrees(slow_amplitude(traj, vehicle_with_G(G)))
    window = (traj.t >= t_p) & (traj.t <= t_y + 1.0)
    j = int(np.argmax(np.where(window, amp, -np.inf)))
    late = traj.t >= 1.0
    return Fig4Result(
        t_p=t_p,
        t_y=t_y,
        slow_entry=float(np.interp(t_p, traj.t, amp)),
        slow_peak=float(amp[j]),
        t_peak=float(traj.t[j]),
        slow_final=float(np.mean(amp[-50:])),
        total_peak=float(np.degrees(np.max(traj.states["total_alpha"][late]))),
        termination=traj.termination,
    )


def band_edges_G(t: float) -> tuple[float, float]:
    """Eq. 42's stable range ``(G₋, G₊)`` of the RVRTV at time ``t`` of the G = 1 run.

    ``G± = 1 + M/2 ± (M + M²/4)^½`` with ``M = μ_pμ_y`` (docs/equations.md H4-EQ-42).
    """
    cf = modes.critical_frequencies(vehicle_with_G(1.0), _condition_at(fig4_run(1.0), t))
    M = cf.mu_p * cf.mu_y
    root = math.sqrt(M + M * M / 4)
    return 1 + M / 2 - root, 1 + M / 2 + root


#: Seed 004's stability limits at the Fig. 4 resonance encounter ("unstable for G < 0.986
#: and G > 1.014").
PAPER_G_LIMITS = (0.986, 1.014)


def paper_mu_product() -> float:
    """``μ_pμ_y`` implied by the paper's ``G₊ = 1.014`` (inverting Eq. 42's band edge)."""
    g = PAPER_G_LIMITS[1]
    return (g - 1) ** 2 / g


# ---------------------------------------------------------------------------
# Check 4: seed 000 Eq. 21
# ---------------------------------------------------------------------------
@lru_cache(maxsize=1)
def eq21_run() -> Trajectory:
    """Torque-free coning of the Eq. 21 body: ``mode="full"``, vacuum, no gravity."""
    c = eq21_case()
    return six_dof(c.vehicle, c.initial, c.t_end, **c.settings)


def _refined_min(t: np.ndarray, y: np.ndarray) -> float:
    j = int(np.clip(np.argmin(y), 1, y.size - 2))
    y0, y1, y2 = y[j - 1], y[j], y[j + 1]
    den = y0 - 2 * y1 + y2
    return float(y1 - (y2 - y0) ** 2 / (8 * den)) if den > 0 else float(y1)


def eq21_simulated() -> tuple[float, float]:
    """Simulated ``min p − p_i`` (parabola through the lowest samples) and period of ``p``.

    The period is the mean spacing of the zeros of ``r``, the minima of ``p``
    (``ṗ ∝ qr``), located by linear interpolation.
    """
    traj = eq21_run()
    t, p, r = traj.t, traj.states["p"], traj.states["r"]
    idx = np.nonzero(np.diff(np.sign(r)) != 0)[0]
    zeros = t[idx] - r[idx] * (t[idx + 1] - t[idx]) / (r[idx + 1] - r[idx])
    return _refined_min(t, p) - EQ21_CASE["p_i"], float(np.mean(np.diff(zeros)))


# ---------------------------------------------------------------------------
# Check 5: torque-free conservation
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class ConservationResult:
    """Largest relative drifts over the run (and the run's length in coning periods)."""

    periods: float
    momentum: float
    energy: float
    momentum_direction: float
    velocity: float
    quaternion_norm: float


@lru_cache(maxsize=1)
def conservation_run() -> ConservationResult:
    """Torque-free motion over ``CONSERVATION_PERIODS`` coning periods (rtol 1e-12)."""
    c = conservation_case()
    vehicle, init = c.vehicle, c.initial
    traj = six_dof(vehicle, init, c.t_end, **c.settings)
    s = traj.states
    inertia = vehicle.inertia_tensor
    w = np.stack([s["p"], s["q"], s["r"]], axis=1)
    Hb = w @ inertia.T
    C = rotation_matrices(traj)
    HE = np.einsum("nij,nj->ni", C, Hb)
    vE = np.einsum("nij,nj->ni", C, np.stack([s["u"], s["v"], s["w"]], axis=1))
    H0 = np.linalg.norm(Hb[0])
    KE = 0.5 * np.einsum("ni,ni->n", w, Hb)
    return ConservationResult(
        periods=float(traj.t[-1] / coning_period(vehicle)),
        momentum=float(np.max(np.abs(np.linalg.norm(Hb, axis=1) / H0 - 1))),
        energy=float(np.max(np.abs(KE / KE[0] - 1))),
        momentum_direction=float(np.max(np.linalg.norm(HE - HE[0], axis=1)) / H0),
        velocity=float(np.max(np.linalg.norm(vE - vE[0], axis=1)) / init.velocity),
        quaternion_norm=float(np.max(np.abs(s["quaternion_norm"] - 1))),
    )


# ---------------------------------------------------------------------------
# Orientation of the initial angle (seed 004 Fig. 4)
# ---------------------------------------------------------------------------
FIG4_ORIENTATIONS_DEG = tuple(range(0, 180, 20))


@dataclass(frozen=True)
class OrientationRow:
    """Fig. 4 features for one orientation of the initial 10° (deg from the pitch plane)."""

    orientation_deg: float
    growth: dict[float, float]
    after_band_ratio: dict[float, float]
    total_peak: dict[float, float]


def after_band_ratio(G: float, orientation: float = 0.0) -> float:
    """Slow vector of the G run over that of G = 1.0, 1 s after its ``λ_y = 1``."""
    r = fig4_result(G, orientation)
    t = r.t_y + 1.0
    amp = slow_amplitude(fig4_run(G, orientation), vehicle_with_G(G))
    ref = slow_amplitude(fig4_run(1.0), vehicle_with_G(1.0))
    return float(np.interp(t, fig4_run(G, orientation).t, amp) / np.interp(t, fig4_run(1.0).t, ref))


def orientation_scan() -> list[OrientationRow]:
    """:func:`fig4_result` for G = 1.15, 1.20 and the orientations ``FIG4_ORIENTATIONS_DEG``."""
    rows = []
    for deg in FIG4_ORIENTATIONS_DEG:
        phi = math.radians(deg)
        res = {G: fig4_result(G, phi) for G in FIG4_G[1:]}
        rows.append(
            OrientationRow(
                orientation_deg=float(deg),
                growth={G: r.growth for G, r in res.items()},
                after_band_ratio={G: after_band_ratio(G, phi) for G in res},
                total_peak={G: r.total_peak for G, r in res.items()},
            )
        )
    return rows


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------
def _row(*cells: str) -> str:
    return "| " + " | ".join(cells) + " |"


def _distinct(values: np.ndarray) -> list[complex]:
    out: list[complex] = []
    for x in values:
        if all(abs(x - y) > 1e-9 * abs(x) for y in out):
            out.append(complex(x))
    return out


def _frozen_section() -> list[str]:
    lines = [
        "## 1. Frozen conditions: decay rates and frequencies",
        "",
        '`six_dof(mode="frozen")` (V, density and p frozen, the unreduced equations in',
        "α, β, q, r) from α = a, β = a/2, q = 20a, r = −10a 1/s (a = 1e-3 rad, 1e-6 rad in",
        "the statically unstable case), 1001 samples; the exponents are fitted to α(t), β(t)",
        "by a two-channel matrix pencil (NumPy only) and compared with",
        "`linear_model(...).eigenvalues()` (the derived pair, seed 004 Eqs. 1–7), one row per",
        "distinct root of the upper half plane (atol 1e-7 of a). Tolerance: 1 % of \\|m\\| on",
        "the real and imaginary parts; the real parts are also held to 1 % of their own size.",
        "Differences are printed to one significant digit; those below the fit's noise",
        f"(\\|Δ Re\\| / \\|m\\| {residual(0.0, FROZEN_RE_BOUND)}, i.e. \\|Δ Re\\| / \\|Re m\\| "
        f"{residual(0.0, FROZEN_RE_BOUND)} × \\|m\\| / \\|Re m\\|) as that bound.",
        "",
        _row(
            "case",
            "theory m [1/s]",
            "fit [1/s]",
            "\\|Δ Re\\| / \\|m\\|",
            "\\|Δ Im\\| / \\|m\\|",
            "\\|Δ Re\\| / \\|Re m\\|",
            "tolerance",
        ),
        "|---|---|---|---|---|---|---|",
    ]
    worst_im, worst_re = 0.0, 0.0
    for name, case in frozen_cases().items():
        theory, fit = frozen_modes(case)
        pairs = dict(zip(map(complex, theory), map(complex, fit), strict=True))
        # rows in a fixed order (by |Im m|, then Re m), not LAPACK's
        order = np.lexsort((theory.real, np.round(np.abs(theory.imag), 6)))
        for m in _distinct(theory[order]):
            if m.imag < 0:
                continue
            f = pairs[m]
            d_re, d_im = abs(f.real - m.real), abs(f.imag - m.imag)
            worst_im = max(worst_im, d_im / abs(m))
            worst_re = max(worst_re, d_re / abs(m.real))
            # The fit moves by up to 3e-6 1/s in Re and 4e-6 1/s in Im when the integrator's
            # tolerances change by a factor 3: one decimal fewer than the theory's in Re,
            # two in Im. Differences to one significant digit: they are sizes of errors.
            lines.append(
                _row(
                    name,
                    _c(m),
                    _c(f, 4, 3),
                    residual(d_re / abs(m), FROZEN_RE_BOUND, 1),
                    significant(d_im / abs(m), 1),
                    residual(d_re / abs(m.real), _ceil1(FROZEN_RE_BOUND * abs(m) / abs(m.real)), 1),
                    "1e-2",
                )
            )
    lines += [
        "",
        "The differences are the terms the derived pair drops (its linearised kinematics and",
        "the C_mq × translation products): at most "
        f"{worst_im:.0e} of \\|m\\| in frequency and {worst_re:.0e} of the decay",
        "rate itself. Between the resonances (λ_p = 0.95, λ_y = 1.09) the slow pair is real,",
        "one root positive, and the integration grows at that rate.",
        "",
    ]
    return lines


def _trim_section() -> list[str]:
    lines = [
        "## 2. Quasi-steady trim against the settled integration",
        "",
        f'`six_dof(mode="frozen")` at {TRIM_ALTITUDE / 1000:.0f} km, {TRIM_VELOCITY:.0f} m/s, '
        f"from zero incidence for {TRIM_T_END:.0f} s;",
        f"ξ = β + iα averaged over the last {TRIM_AVERAGE:.0f} s (its peak-to-peak there is the",
        "'spread'). Theory: `trim.trim_angle` (static part of the derived pair). Tolerance:",
        "2 % on \\|ξ\\|, 0.02 rad on the phase. The Newton equilibrium of the unreduced",
        "equations (`numeric.models.angle_state_equilibrium`) is a third path.",
        "",
        _row(
            "vehicle",
            "p [rad/s]",
            "λ_p",
            "\\|ξ_T\\| theory [deg]",
            "\\|ξ\\| settled [deg]",
            "Δ\\|ξ\\| / \\|ξ_T\\|",
            "Δ phase [rad]",
            "\\|settled − Newton\\| / \\|ξ\\|",
            "spread / \\|ξ\\|",
        ),
        "|---|---|---|---|---|---|---|---|---|",
    ]
    worst = 0.0
    for name, vehicle in trim_vehicles().items():
        for p in TRIM_ROLL_RATES:
            r = settled_trim(vehicle, p)
            d_mag = abs(r.simulation) / abs(r.theory) - 1
            d_phase = float(np.angle(r.simulation / r.theory))
            worst = max(worst, abs(d_mag), abs(d_phase))
            # Differences to one significant digit. Changing the integrator's tolerances by
            # a factor 3 (a change of its step sequence, as another machine's floating point
            # makes) moves the settled phase by up to 2e-7 rad, the settled − Newton
            # difference by 3e-7 and the spread by 1e-4 of |ξ|: below the bounds (a factor
            # 30-50 above those) the numbers are that noise, printed as the bound.
            lines.append(
                _row(
                    name,
                    f"{p:g}",
                    f"{r.lambda_p:.2f}",
                    f"{math.degrees(abs(r.theory)):.5f}",
                    f"{math.degrees(abs(r.simulation)):.5f}",
                    significant(d_mag, 1),
                    residual(d_phase, 1e-5, 1),
                    residual(abs(r.simulation - r.newton) / abs(r.newton), 1e-5, 1),
                    residual(r.spread / abs(r.simulation), 1e-3, 1),
                )
            )
    lines += [
        "",
        f"The quasi-steady trim agrees with the settled integration to {worst:.0e} or better",
        "in magnitude and phase at every roll rate, sub- and super-resonant; the settled",
        "integration and the Newton equilibrium of the same equations agree more closely",
        "still (what is left is the decaying transient).",
        "",
    ]
    return lines


def _fig4_section() -> tuple[list[str], dict[float, Fig4Result]]:
    results = {G: fig4_result(G) for G in FIG4_G}
    r0, r1, r2 = (results[G] for G in FIG4_G)
    lines = [
        "## 3. Seed 004 Fig. 4: resonance passage with unsymmetrical static moments",
        "",
        '`six_dof(mode="straight", atmosphere="exponential")`: U_i = 21,600 ft/s, γ = −20.6°,',
        "h_i = 180,000 ft, p = 18.85 rad/s (C_lp = 0, no products of inertia, no trim",
        "asymmetry, so p stays constant), α_i = 10°, q_i = r_i = 0; RVRTV with −C_mα, C_nβ",
        "set for G at the average slope 0.31. t_p, t_y: times of λ_p = 1 and λ_y = Gλ_p = 1",
        "(`modes.critical_frequencies` at the integrated V, ρ); ℓ and the number of",
        "right-half-plane roots from `stability.routh_array` of the quartic at mid-band and",
        "0.2 s outside it. 'Slow vector' = \\|ξ\\| averaged over one fast period",
        "2π/[p(2 − I_X/I)]; 'growth' = its peak in [t_p, t_y + 1 s] over its value at t_p;",
        "'quasi-steady gain' = exp ∫ max Re m dt from t_p to that peak (frozen-coefficient",
        "growth).",
        "",
        _row(
            "G",
            "t_p [s]",
            "t_y [s]",
            "ℓ, RHP roots at mid-band",
            "ℓ > 0 outside",
            "slow vector at t_p [deg]",
            "peak [deg] (t [s])",
            "growth",
            "quasi-steady gain",
            "peak total α after 1 s [deg]",
            "termination",
        ),
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for G, r in results.items():
        mid = 0.5 * (r.t_p + r.t_y)
        ell, rhp = static_criterion(G, mid)
        outside = all(static_criterion(G, t)[0] > 0 for t in (r.t_p - 0.2, r.t_y + 0.2))
        gain = quasi_steady_gain(G, r.t_p, r.t_peak)
        lines.append(
            _row(
                f"{G:.2f}",
                f"{r.t_p:.3f}",
                f"{r.t_y:.3f}",
                f"{ell:.3e}, {rhp}",
                "yes" if outside else "no",
                f"{r.slow_entry:.2f}",
                f"{r.slow_peak:.2f} ({r.t_peak:.2f})",
                f"{r.growth:.2f}",
                f"{gain:.2f}",
                f"{r.total_peak:.2f}",
                r.termination,
            )
        )
    g_lo, g_hi = band_edges_G(r0.t_p)
    lines += [
        "",
        f"As seed 004 predicts, G = 1.0 passes resonance (t = {r0.t_p:.2f} s) with its slow",
        f"vector bounded (growth {r0.growth:.2f}); for G = 1.15 and 1.20 ℓ < 0 (one real",
        "positive root) exactly between the undamped resonances, and the slow vector grows",
        f"there, by {r1.growth:.1f}× and {r2.growth:.1f}×, then converges again below the second",
        f"resonance. The growth lags the band (the peaks come {r1.t_peak - r1.t_y:.2f} s and",
        f"{r2.t_peak - r2.t_y:.2f} s after λ_y = 1; the paper notes that the changes 'lag the",
        "final crossing') and exceeds the frozen-coefficient gain. For G = 1.20 the total",
        f"angle of attack reaches {r2.total_peak:.1f}° from 10°; no run reaches the 80°",
        "divergence stop.",
        "",
        f"Eq. 42 for this RVRTV at the first resonance gives the stable range "
        f"G = {g_lo:.4f} … {g_hi:.4f};",
        f"the paper quotes {PAPER_G_LIMITS[0]} … {PAPER_G_LIMITS[1]} for its vehicle, i.e. "
        f"μ_pμ_y = {paper_mu_product():.2e} by Eq. 42.",
        "",
    ]
    return lines, results


def _orientation_section(scan: Sequence[OrientationRow]) -> list[str]:
    lines = [
        "### Orientation of the initial angle",
        "",
        "The unstable direction between the resonances is fixed in the body (yaw, where",
        "B_β < 0), so the growth depends on where the slow vector points on entering the",
        "band, i.e. on the orientation of the initial 10° (0° = α_i, 90° = β_i), which the",
        "paper does not state. 'After band' is the slow vector 1 s after λ_y = 1 over that",
        "of G = 1.0 at the same time (G = 1.0 is axisymmetric: independent of orientation).",
        "",
        _row(
            "orientation [deg]",
            "growth G = 1.15",
            "after band G = 1.15",
            "peak total α G = 1.15 [deg]",
            "growth G = 1.20",
            "after band G = 1.20",
            "peak total α G = 1.20 [deg]",
        ),
        "|---|---|---|---|---|---|---|",
    ]
    for row in scan:
        lines.append(
            _row(
                f"{row.orientation_deg:.0f}",
                *(
                    f"{v:.2f}"
                    for G in FIG4_G[1:]
                    for v in (row.growth[G], row.after_band_ratio[G], row.total_peak[G])
                ),
            )
        )
    lines.append("")
    return lines


def _eq21_section() -> list[str]:
    amp_printed, period_printed = eq21_printed()
    osc = roll.roll_oscillation(**EQ21_CASE)
    amp_sim, period_sim = eq21_simulated()
    exact = exact_roll_extreme()
    return [
        "## 4. Seed 000 Eq. 21: roll oscillation of I_Y ≠ I_Z",
        "",
        '`six_dof(mode="full", atmosphere=0.0, earth="none")`, I_X = 0.1, I_Y = 1, I_Z = 1.02',
        "(the RVRTV's inertias rescaled), p_i = 10 rad/s, q_i = 0, r_i = −150°/s, six",
        "periods, rtol 1e-11. Amplitude: the minimum of p − p_i; period: spacing of the",
        "minima (zeros of r).",
        "",
        _row("quantity", "theory", "simulation", "theory / simulation − 1", "tolerance"),
        "|---|---|---|---|---|",
        _row(
            "amplitude, Eq. 21 as printed [rad/s]",
            f"{amp_printed:.5f}",
            f"{amp_sim:.5f}",
            f"{amp_printed / amp_sim - 1:+.2%}",
            "3 %",
        ),
        _row(
            "amplitude, Eq. 21 derived (`roll.roll_oscillation`)",
            f"{osc.amplitude:.5f}",
            f"{amp_sim:.5f}",
            f"{osc.amplitude / amp_sim - 1:+.2%}",
            "3 %",
        ),
        _row(
            "amplitude, exact (energy and momentum integrals)",
            f"{exact:.7f}",
            # 1e-8: 1e3 × the run's rtol 1e-11; the difference (measured 2e-10, 3e-9 with
            # the tolerances × 3) is the integration error, not a digit to print
            f"{amp_sim:.7f}",
            residual(exact / amp_sim - 1, 1e-8),
            "1e-6",
        ),
        _row(
            "period, Eq. 21 [s]",
            f"{period_printed:.5f}",
            f"{period_sim:.5f}",
            f"{period_printed / period_sim - 1:+.2%}",
            "0.5 %",
        ),
        "",
        "Eq. 21 is first order in I_Y − I_Z (I_Y where the exact motion has I_Z, p held at",
        f"p_i in the coning rate): its amplitude is {abs(amp_printed / amp_sim - 1):.1%} low "
        f"and its period {abs(period_printed / period_sim - 1):.2%} short",
        "for this 2 % inertia difference, within the tolerances; the integration meets the",
        "exact extreme of the conservation integrals.",
        "",
    ]


def _conservation_section() -> list[str]:
    r = conservation_run()
    return [
        "## 5. Torque-free motion: conservation",
        "",
        '`six_dof(mode="full", atmosphere=0.0, earth="none")`, I_X = 0.85, I_Y = 1,',
        "I_Z = 1.05, J_XY = 0.03, J_XZ = −0.02, J_YZ = 0.04 kg·m², ω_i = (10, 1.5, −1) rad/s,",
        f"{r.periods:.0f} coning periods (2π I/\\|H\\|), rtol = atol = 1e-12. H and the",
        "velocity are rotated to Earth axes with the integrated quaternion; with no force",
        "the inertial velocity is constant too.",
        "",
        _row("quantity", "largest drift", "tolerance"),
        "|---|---|---|",
        # The drifts at rtol = atol = 1e-12 are the integrator's round-off and error; they
        # change with its step sequence: with the tolerances × 3, |H| and the energy drift
        # by 3e-13, the quaternion norm by 3e-12, H_E by 2e-11 and the velocity by 1e-7
        # (about rtol × periods = 1e-8 at the run's tolerance). Printed as bounds 3 to 30
        # times above those; a drift above its bound is printed as a value.
        _row("\\|H\\| (relative)", residual(r.momentum, 1e-11), "1e-8"),
        _row("kinetic energy (relative)", residual(r.energy, 1e-11), "1e-8"),
        _row(
            "H in Earth axes, \\|ΔH_E\\| / \\|H\\|", residual(r.momentum_direction, 1e-10), "1e-8"
        ),
        _row("velocity in Earth axes, \\|Δv_E\\| / V", residual(r.velocity, 1e-7), "1e-7"),
        _row("quaternion norm − 1", residual(r.quaternion_norm, 1e-11), "1e-10"),
        "",
        "The body velocity turns through the whole coning cone each period, so its",
        "relative integration error accumulates to about rtol × (number of periods).",
        "",
    ]


def fig4_figure(ctx: ReportContext, results: dict[float, Fig4Result]) -> None:
    curves = {
        f"G = {G:.2f}": (fig4_run(G).t, np.degrees(fig4_run(G).states["total_alpha"]))
        for G in FIG4_G
    }
    r0, r1, r2 = (results[G] for G in FIG4_G)
    fig = plot_histories(
        curves,
        xlabel="time, s",
        ylabel="total angle of attack, deg",
        title="Seed 004 Fig. 4: RVRTV, p = 18.85 rad/s, straight entry (6-DOF)",
        vlines=[
            (r0.t_p, "λ_p = λ_y = 1 (G = 1.0)"),
            (r1.t_y, "λ_y = 1 (G = 1.15)"),
            (r2.t_y, "λ_y = 1 (G = 1.20)"),
        ],
        spans=[
            (r2.t_p, r2.t_y, "ℓ < 0, G = 1.20", "tab:red"),
            (r1.t_p, r1.t_y, "ℓ < 0, G = 1.15", "tab:blue"),
        ],
    )
    ctx.add_figure(
        fig,
        "simulator_fig4.png",
        title="Seed 004 Fig. 4 reproduced (6-DOF)",
        group=GROUP,
        description=(
            "total angle of attack against time for G = 1.0, 1.15, 1.20 on the reference "
            "entry, α_i = 10°; shaded: the statically unstable interval ℓ < 0, which starts "
            f"at λ_p = 1 and ends at λ_y = 1. G = 1.0 converges through resonance; the slow "
            f"vector grows by {r1.growth:.1f}× (G = 1.15) and {r2.growth:.1f}× (G = 1.20) in "
            f"and just after the band, the total angle reaching {r2.total_peak:.1f}° for "
            "G = 1.20"
        ),
    )


def eq21_figure(ctx: ReportContext) -> None:
    traj = eq21_run()
    osc = roll.roll_oscillation(**EQ21_CASE)
    fig = plotting.plot_curves(
        traj.t,
        {"6-DOF (full, vacuum)": traj.states["p"], "Eq. 21": osc(traj.t)},
        xlabel="time, s",
        ylabel="roll rate p, rad/s",
        title="Seed 000 Eq. 21: roll oscillation, I_X = 0.1, I_Y = 1, I_Z = 1.02",
    )
    ctx.add_figure(
        fig,
        "simulator_eq21.png",
        title="Seed 000 Eq. 21 against the 6-DOF",
        group=GROUP,
        description="p(t) of torque-free coning with I_Y ≠ I_Z: integration and Eq. 21",
    )


def errata(
    ctx: ReportContext, results: dict[float, Fig4Result], scan: Sequence[OrientationRow]
) -> None:
    r0 = results[1.0]
    ratio = after_band_ratio(1.15)
    ratios = [row.after_band_ratio[1.15] for row in scan]
    lo = min(scan, key=lambda row: row.after_band_ratio[1.15])
    hi = max(scan, key=lambda row: row.after_band_ratio[1.15])
    g_lo, g_hi = band_edges_G(r0.t_p)
    cf = modes.critical_frequencies(vehicle_with_G(1.0), _condition_at(fig4_run(1.0), r0.t_p))
    ctx.add_erratum(
        Erratum(
            key="seed004-fig4-g115-amplitude",
            source="seed 004, Numerical Analysis (Fig. 4): the G = 1.15 divergence 'causes the "
            "magnitude of the total angle of attack to become slightly greater than that of "
            "the G = 1.0 reference curve'",
            printed="after the resonance band the G = 1.15 angle is slightly above the G = 1.0 "
            "curve",
            derived=(
                f"with α_i = 10° (the reading of 'σ_i = 10°') the G = 1.15 slow vector is "
                f"{ratio:.1f}× that of G = 1.0 one second after λ_y = 1; over the "
                f"orientations of the initial 10° the ratio ranges from {min(ratios):.2f} "
                f"({lo.orientation_deg:.0f}°) to {max(ratios):.2f} "
                f"({hi.orientation_deg:.0f}°)"
            ),
            evidence=(
                "6-DOF straight entry of the catalogue RVRTV (simulator.md §3). The mechanism is "
                "the paper's: ℓ < 0 with one real positive root exactly between λ_p = 1 and "
                "λ_y = 1, and the slow vector grows there. How much depends on the orientation of "
                "the slow vector entering the band (the unstable direction is fixed in the "
                "body), which the paper's initial condition does not fix, and on the damping "
                "ratios, which it does not publish: its stability limits at this encounter, "
                f"G = {PAPER_G_LIMITS[0]} and {PAPER_G_LIMITS[1]}, imply μ_pμ_y = "
                f"{paper_mu_product():.2e} by Eq. 42, against {cf.mu_p * cf.mu_y:.2e} for the "
                f"catalogue RVRTV (limits {g_lo:.4f}, {g_hi:.4f}). 'Slightly greater' holds for "
                "some orientations only."
            ),
        )
    )


def report_markdown() -> tuple[str, dict[float, Fig4Result], list[OrientationRow]]:
    fig4_lines, results = _fig4_section()
    scan = orientation_scan()
    lines = [
        "# Simulator checks: the 6-DOF integration against the theory",
        "",
        "Every row compares a result of the theory with `symrv.simulate.six_dof`, the",
        "unreduced nonlinear equations integrated by CasADi/CVODES (Adams, rtol 1e-10 unless",
        "stated), through an independent path (`derivations/simulator_checks.py`; the same",
        "checks run in `tests/reference/test_simulation_theory.py`).",
        "",
    ]
    lines += (
        _frozen_section()
        + _trim_section()
        + fig4_lines
        + _orientation_section(scan)
        + _eq21_section()
        + _conservation_section()
    )
    return "\n".join(lines), results, scan


def run(ctx: ReportContext) -> None:
    """Write ``simulator.md``, the Fig. 4 and Eq. 21 figures and the errata."""
    text, results, scan = report_markdown()
    ctx.write_text(
        "simulator.md",
        text,
        title="Simulator checks: theory against the 6-DOF",
        group=GROUP,
        description=(
            "frozen-condition modes, quasi-steady trim, seed 004 Fig. 4, seed 000 "
            "Eq. 21 and torque-free conservation, each with its tolerance"
        ),
    )
    fig4_figure(ctx, results)
    eq21_figure(ctx)
    errata(ctx, results, scan)
