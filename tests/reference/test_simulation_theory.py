"""Theory against simulation: ``symrv.simulate.six_dof`` checked against the derived results.

Each test compares the unreduced nonlinear integration with a result of the
theory reached by another path (derived linear model, quasi-steady trim,
printed closed form, conservation law, Allen–Eggers trajectory).  The cases
(vehicles, conditions, initial states) and the references that do not use the
simulator come from :mod:`tests.oracles.simulator_cases`, which the report's
``simulator.md`` uses too; the runs, fits and measures are computed here, apart
from the report's.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
from scipy.optimize import brentq

from symrv import roll, stability
from symrv.linear import linear_model
from symrv.model import FlightCondition
from symrv.simulate import InitialState, Trajectory, six_dof
from symrv.stability import modes
from symrv.trajectory import StraightEntry
from symrv.trim import trim_angle
from tests.oracles import simulator_cases as SC


# ---------------------------------------------------------------------------
# The fitting helper
# ---------------------------------------------------------------------------
def test_matrix_pencil_recovers_known_exponents():
    """Two channels of three damped modes (one real), 1e-9 relative."""
    s = np.array([-0.3 + 17.0j, -0.3 - 17.0j, -0.8 + 52.0j, -0.8 - 52.0j, 1.7 + 0.0j])
    t = np.linspace(0.0, 2.0, 801)
    rng = np.random.default_rng(3)
    a = rng.normal(size=(2, 3)) + 1j * rng.normal(size=(2, 3))
    y = [
        np.real(a[c, 0] * np.exp(s[0] * t) + a[c, 1] * np.exp(s[2] * t))
        + a[c, 2].real * np.exp(s[4].real * t)
        for c in range(2)
    ]
    fit = SC.matrix_pencil(t, y)
    assert fit.size == s.size
    np.testing.assert_allclose(SC.nearest(s, fit), s, rtol=1e-9)


def test_matrix_pencil_refuses_unequal_steps():
    t = np.array([0.0, 0.1, 0.3, 0.4])
    with pytest.raises(ValueError, match="equally spaced"):
        SC.matrix_pencil(t, [np.ones(4)])


# ---------------------------------------------------------------------------
# 1. Frozen conditions: modes
# ---------------------------------------------------------------------------
def _frozen_modes(case: SC.FrozenCase) -> tuple[np.ndarray, np.ndarray]:
    """linear_model's eigenvalues and, for each, the nearest exponent fitted to α(t), β(t)."""
    a = case.amplitude
    init = InitialState(
        case.altitude, case.velocity, alpha=a, beta=0.5 * a, q=20 * a, r=-10 * a, p=case.roll_rate
    )
    traj = six_dof(case.vehicle, init, case.t_end, mode="frozen", n_out=1001)
    fit = SC.matrix_pencil(traj.t, [traj.states["alpha"], traj.states["beta"]])
    theory = linear_model(case.vehicle, case.condition).eigenvalues()
    return theory, SC.nearest(theory, fit)


@pytest.mark.parametrize("name", SC.FROZEN_CASE_NAMES)
def test_frozen_modes_match_the_linear_model(name):
    """Fitted decay rates and frequencies within 1 % of |m| of linear_model's eigenvalues;
    the decay rates also within 1 % of their own size."""
    theory, fit = _frozen_modes(SC.frozen_case(name))
    size = np.abs(theory)
    assert np.all(np.abs(fit.real - theory.real) <= 1e-2 * size), (theory, fit)
    assert np.all(np.abs(fit.imag - theory.imag) <= 1e-2 * size), (theory, fit)
    assert np.all(np.abs(fit.real - theory.real) <= 1e-2 * np.abs(theory.real)), (theory, fit)


def test_frozen_run_between_the_resonances_diverges_at_the_real_root():
    """λ_p = 0.95, G = 1.15: one real positive root (ℓ < 0), found in the integration."""
    theory, fit = _frozen_modes(SC.frozen_case(SC.FROZEN_CASE_NAMES[3]))
    real = theory[np.abs(theory.imag) < 1e-9 * np.abs(theory)]
    assert np.sum(real.real > 0) == 1
    grow = real[real.real > 0][0]
    assert SC.nearest([grow], fit)[0] == pytest.approx(grow, rel=1e-3)


def test_symmetric_vehicle_without_roll_has_planar_double_modes():
    """p = 0: the pitch and yaw oscillations coincide; the fit finds two exponents."""
    case = SC.frozen_case(SC.FROZEN_CASE_NAMES[0])
    a = case.amplitude
    init = InitialState(
        case.altitude, case.velocity, alpha=a, beta=0.5 * a, q=20 * a, r=-10 * a, p=0.0
    )
    traj = six_dof(case.vehicle, init, case.t_end, mode="frozen", n_out=1001)
    fit = SC.matrix_pencil(traj.t, [traj.states["alpha"], traj.states["beta"]])
    assert fit.size == 2
    assert np.all(traj.states["p"] == 0.0)


# ---------------------------------------------------------------------------
# 2. Quasi-steady trim
# ---------------------------------------------------------------------------
@lru_cache(maxsize=32)
def _settled(name: str, p: float) -> dict[str, complex | float]:
    """Settled ξ = β + iα of the frozen run (mean and peak-to-peak of |ξ| over the last
    TRIM_AVERAGE s), trim.trim_angle, the Newton equilibrium of the unreduced equations
    and λ_p."""
    from symrv.numeric.models import angle_state_equilibrium

    vehicle = SC.trim_vehicles()[name]
    h, V = SC.TRIM_ALTITUDE, SC.TRIM_VELOCITY
    cond = FlightCondition.from_altitude(h, V, p)
    traj = six_dof(vehicle, InitialState(h, V, p=p), SC.TRIM_T_END, mode="frozen", n_out=4001)
    last = traj.t >= SC.TRIM_T_END - SC.TRIM_AVERAGE
    xi = traj.states["beta"][last] + 1j * traj.states["alpha"][last]
    a, b, _, _ = angle_state_equilibrium(vehicle, V, cond.density, p)
    return {
        "simulation": complex(np.mean(xi)),
        "spread": float(np.max(np.abs(xi)) - np.min(np.abs(xi))),
        "theory": trim_angle(vehicle, cond),
        "newton": complex(b, a),
        "lambda_p": p / modes.critical_frequencies(vehicle, cond).p_crp,
    }


@pytest.mark.parametrize("p", SC.TRIM_ROLL_RATES)
@pytest.mark.parametrize("name", SC.TRIM_VEHICLE_NAMES)
def test_settled_trim_matches_the_quasi_steady_trim(name, p):
    """|ξ| within 2 % and phase within 0.02 rad of trim.trim_angle, off resonance."""
    r = _settled(name, p)
    assert abs(1 - r["lambda_p"]) > 0.25
    assert r["spread"] <= 1e-3 * abs(r["simulation"])
    assert abs(r["simulation"]) == pytest.approx(abs(r["theory"]), rel=0.02)
    assert abs(np.angle(r["simulation"] / r["theory"])) <= 0.02
    # the Newton equilibrium of the same unreduced equations: the transient is gone
    assert abs(r["simulation"] - r["newton"]) <= 1e-4 * abs(r["newton"])


def test_rolling_trim_differs_from_the_non_rolling_one():
    """The check is not vacuous: the trim moves by more than the tolerance with p."""
    name = SC.TRIM_VEHICLE_NAMES[2]
    still, rolling = _settled(name, 0.0), _settled(name, 25.0)
    assert abs(abs(rolling["simulation"]) / abs(still["simulation"]) - 1) > 0.2


# ---------------------------------------------------------------------------
# 3. Seed 004 Fig. 4
# ---------------------------------------------------------------------------
@lru_cache(maxsize=8)
def _fig4_run(G: float) -> Trajectory:
    """The straight entry of Fig. 4 (exponential atmosphere, no trim, M_X = 0), α_i = 10°."""
    return six_dof(
        SC.vehicle_with_G(G),
        SC.fig4_initial(),
        SC.FIG4_T_END,
        mode="straight",
        atmosphere="exponential",
        n_out=SC.FIG4_N_OUT,
    )


def _condition(traj: Trajectory, t: float) -> FlightCondition:
    """The frozen condition at time t of a run (interpolated V and ρ, p = 18.85)."""
    return FlightCondition(
        velocity=float(np.interp(t, traj.t, traj.states["velocity"])),
        density=float(np.interp(t, traj.t, traj.states["density"])),
        roll_rate=SC.FIG4_ROLL_RATE,
    )


@lru_cache(maxsize=8)
def _resonance_times(G: float) -> tuple[float, float]:
    """Times at which λ_p and λ_y = Gλ_p first fall through 1 (modes.critical_frequencies
    at the run's V and ρ; bracketed on a 0.1 s grid, then brentq)."""
    traj, v = _fig4_run(G), SC.vehicle_with_G(G)

    def lam(t: float, which: str) -> float:
        return getattr(modes.critical_frequencies(v, _condition(traj, t)), which) - 1.0

    grid = np.arange(traj.t[0], traj.t[-1], 0.1)
    out = []
    for which in ("lambda_p", "lambda_y"):
        values = np.array([lam(t, which) for t in grid])
        k = int(np.flatnonzero(values < 0)[0])
        assert k > 0  # λ starts above 1 (q' grows along the entry)
        out.append(brentq(lam, grid[k - 1], grid[k], args=(which,), xtol=1e-12))
    return out[0], out[1]


def _static_criterion(G: float, t: float) -> tuple[float, int]:
    """ℓ (last entry of the Routh first column, seed 004 Eq. 39) and the RHP root count."""
    arr = stability.routh_array(
        linear_model(SC.vehicle_with_G(G), _condition(_fig4_run(G), t)).charpoly()
    )
    return float(arr.first_column[-1]), int(arr.rhp_roots)


def _slow_amplitude(G: float) -> np.ndarray:
    """|ξ| averaged over one fast period 2π/[p(2 − I_X/I)] (deg): the slow vector's length."""
    traj, v = _fig4_run(G), SC.vehicle_with_G(G)
    dt = traj.t[1] - traj.t[0]
    n = max(1, round(2 * math.pi / (SC.FIG4_ROLL_RATE * (2.0 - v.Ix / (0.5 * (v.Iy + v.Iz)))) / dt))
    xi = traj.states["beta"] + 1j * traj.states["alpha"]
    return np.degrees(np.abs(np.convolve(xi, np.ones(n) / n, mode="same")))


@lru_cache(maxsize=8)
def _fig4(G: float) -> dict[str, float | str]:
    """Resonance times, the slow vector at λ_p = 1, its peak in [t_p, t_y + 1 s], its final
    value, the largest total angle after 1 s (deg) and the termination."""
    traj = _fig4_run(G)
    t_p, t_y = _resonance_times(G)
    amp = _slow_amplitude(G)
    window = np.flatnonzero((traj.t >= t_p) & (traj.t <= t_y + 1.0))
    j = window[np.argmax(amp[window])]
    entry = float(np.interp(t_p, traj.t, amp))
    return {
        "t_p": t_p,
        "t_y": t_y,
        "entry": entry,
        "peak": float(amp[j]),
        "t_peak": float(traj.t[j]),
        "growth": float(amp[j]) / entry,
        "final": float(np.mean(amp[-50:])),
        "total_peak": float(np.degrees(traj.states["total_alpha"][traj.t >= 1.0].max())),
        "termination": traj.termination,
    }


@pytest.mark.parametrize("G", SC.FIG4_G)
def test_fig4_vehicle_has_the_stated_G_and_average(G):
    v = SC.vehicle_with_G(G)
    cf = modes.critical_frequencies(v, FlightCondition.from_altitude(40000.0, 6000.0, 18.85))
    assert cf.G == pytest.approx(G, rel=1e-12)
    assert (-v.aero.Cm_alpha + v.aero.Cn_beta) / 2 == pytest.approx(SC.AVERAGE_SLOPE)
    assert v.aero.Cl_p == 0 and v.Jxy == v.Jxz == v.Jyz == 0 and v.Iy == v.Iz


def test_fig4_trajectory_is_the_allen_eggers_entry_at_constant_roll_rate():
    """Straight mode: V(h) equals the closed form, γ constant, p constant (M_X = 0)."""
    traj = _fig4_run(1.15)
    init = SC.fig4_initial()
    entry = StraightEntry(
        SC.vehicle_with_G(1.15),
        init.velocity,
        init.flight_path_angle,
        init.altitude,
        atmosphere="exponential",
    )
    h = traj.states["altitude"][::400]
    np.testing.assert_allclose(traj.states["velocity"][::400], entry.velocity(h), rtol=1e-9)
    np.testing.assert_allclose(
        np.diff(traj.states["altitude"]) / np.diff(traj.t),
        0.5
        * (traj.states["velocity"][1:] + traj.states["velocity"][:-1])
        * math.sin(init.flight_path_angle),
        rtol=1e-5,
    )
    assert np.max(np.abs(traj.states["p"] - SC.FIG4_ROLL_RATE)) <= 1e-9


@pytest.mark.parametrize("G", [1.15, 1.20])
def test_fig4_static_instability_lies_between_the_resonances(G):
    """ℓ < 0 with one right-half-plane root (Routh array) between λ_p = 1 and λ_y = 1 only."""
    t_p, t_y = _resonance_times(G)
    assert 0.0 < t_p < t_y < SC.FIG4_T_END
    # λ_y = Gλ_p: the band in altitude is H ln G² of the exponential atmosphere
    traj = _fig4_run(G)
    h_p, h_y = np.interp([t_p, t_y], traj.t, traj.states["altitude"])
    from symrv.atmosphere import EXPONENTIAL_SCALE_HEIGHT, density

    dens_ratio = density(h_y, "exponential") / density(h_p, "exponential")
    v_ratio = np.interp(t_y, traj.t, traj.states["velocity"]) / np.interp(
        t_p, traj.t, traj.states["velocity"]
    )
    assert dens_ratio * v_ratio**2 == pytest.approx(G**2, rel=1e-3)  # q'(t_y)/q'(t_p) = G²
    assert h_p - h_y == pytest.approx(
        EXPONENTIAL_SCALE_HEIGHT * math.log(G**2 / v_ratio**2), rel=1e-3
    )
    for t in np.linspace(t_p, t_y, 7)[1:-1]:
        ell, rhp = _static_criterion(G, t)
        assert ell < 0 and rhp == 1, t
    for t in (t_p - 1.0, t_p - 0.2, t_y + 0.2, t_y + 1.0):
        ell, rhp = _static_criterion(G, t)
        assert ell > 0 and rhp == 0, t


def test_fig4_symmetric_vehicle_passes_resonance_bounded():
    """G = 1.0: one resonance, ℓ > 0 through it, the slow vector does not grow."""
    r = _fig4(1.0)
    assert r["t_p"] == pytest.approx(r["t_y"], abs=1e-9)
    ell, rhp = _static_criterion(1.0, r["t_p"])
    assert ell > 0 and rhp == 0
    assert r["growth"] <= 1.05
    assert r["total_peak"] <= 10.0
    assert r["final"] < r["entry"]
    assert r["termination"] == "t_end"


def test_fig4_G115_slow_vector_grows_between_the_resonances():
    """G = 1.15: growth of the slow vector in (and just after) the band, then convergence."""
    r = _fig4(1.15)
    traj = _fig4_run(1.15)
    amp = _slow_amplitude(1.15)
    assert float(np.interp(r["t_y"], traj.t, amp)) >= 1.5 * r["entry"]  # grown in the band
    assert r["growth"] >= 2.0
    assert r["t_p"] < r["t_peak"] <= r["t_y"] + 1.0
    assert r["final"] <= 0.5 * r["peak"]
    assert r["termination"] == "t_end"
    # larger than the symmetric vehicle's after the band (seed 004: 'greater than G = 1.0')
    t = r["t_y"] + 1.0
    ref = _fig4_run(1.0)
    assert np.interp(t, traj.t, amp) > np.interp(t, ref.t, _slow_amplitude(1.0))


def test_fig4_G120_diverges_strongly():
    """G = 1.20: the static instability lasts longer, the slow vector grows much more."""
    r115, r120 = _fig4(1.15), _fig4(1.20)
    assert r120["t_y"] - r120["t_p"] > r115["t_y"] - r115["t_p"]
    assert r120["growth"] >= 4.0
    assert r120["growth"] >= 1.5 * r115["growth"]
    assert r120["total_peak"] >= 20.0  # twice the initial 10°
    assert r120["t_p"] < r120["t_peak"] <= r120["t_y"] + 1.0


@pytest.mark.parametrize("G", [1.15, 1.20])
def test_fig4_growth_exceeds_the_frozen_coefficient_gain(G):
    """The quasi-steady gain exp ∫ max Re m dt (t_p to the peak) is > 1.5 and below the
    simulated growth (the growth lags the band)."""
    r = _fig4(G)
    traj, v = _fig4_run(G), SC.vehicle_with_G(G)
    ts = np.linspace(r["t_p"], r["t_peak"], 201)
    sigma = [linear_model(v, _condition(traj, t)).eigenvalues().real.max() for t in ts]
    gain = math.exp(np.trapezoid(sigma, ts))
    assert 1.5 < gain < r["growth"]


# ---------------------------------------------------------------------------
# 4. Seed 000 Eq. 21
# ---------------------------------------------------------------------------
@lru_cache(maxsize=1)
def _eq21_run() -> Trajectory:
    """Torque-free coning of the Eq. 21 body: mode="full", vacuum, no gravity, six periods."""
    c = SC.eq21_case()
    return six_dof(c.vehicle, c.initial, c.t_end, **c.settings)


def _eq21_simulated() -> tuple[float, float]:
    """min p − p_i (parabola through the three lowest samples) and the mean spacing of the
    zeros of r (the minima of p, ṗ ∝ qr; linear interpolation)."""
    traj = _eq21_run()
    t, p, r = traj.t, traj.states["p"], traj.states["r"]
    j = int(np.clip(np.argmin(p), 1, p.size - 2))
    y0, y1, y2 = p[j - 1 : j + 2]
    p_min = y1 - (y2 - y0) ** 2 / (8 * (y0 - 2 * y1 + y2))
    k = np.flatnonzero(r[:-1] * r[1:] < 0)
    zeros = t[k] - r[k] * (t[k + 1] - t[k]) / (r[k + 1] - r[k])
    return float(p_min - SC.EQ21_CASE["p_i"]), float(np.mean(np.diff(zeros)))


def test_eq21_roll_oscillation_amplitude_and_period():
    """GL-EQ-21: amplitude within 3 %, period within 0.5 % of the printed formula."""
    amp, period = SC.eq21_printed()
    osc = roll.roll_oscillation(**SC.EQ21_CASE)
    assert osc.amplitude == pytest.approx(amp, rel=1e-12)
    assert osc.period == pytest.approx(period, rel=1e-12)
    amp_sim, period_sim = _eq21_simulated()
    assert amp < 0 and amp_sim < 0  # p dips for I_Z > I_Y
    assert amp_sim == pytest.approx(amp, rel=0.03)
    assert period_sim == pytest.approx(period, rel=0.005)


def test_eq21_extreme_equals_the_conservation_integrals():
    """The integrated extreme of p equals the energy/momentum closed form to 1e-6."""
    amp_sim, _ = _eq21_simulated()
    assert amp_sim == pytest.approx(SC.exact_roll_extreme(), rel=1e-6)
    assert _eq21_run().termination == "t_end"


# ---------------------------------------------------------------------------
# 5. Torque-free conservation
# ---------------------------------------------------------------------------
@pytest.mark.slow
def test_torque_free_motion_conserves_momentum_energy_and_attitude():
    """10⁴ coning periods, products of inertia: |H|, T and H_E to 1e-8, |e| to 1e-10."""
    c = SC.conservation_case()
    v, init = c.vehicle, c.initial
    assert v.Jxy and v.Jxz and v.Jyz and v.Iy != v.Iz
    traj = six_dof(v, init, c.t_end, **c.settings)
    s = traj.states
    w = np.stack([s["p"], s["q"], s["r"]], axis=1)
    H_body = w @ v.inertia_tensor.T
    C = SC.rotation_matrices(traj)
    H_earth = np.einsum("nij,nj->ni", C, H_body)
    v_earth = np.einsum("nij,nj->ni", C, np.stack([s["u"], s["v"], s["w"]], axis=1))
    H0 = np.linalg.norm(H_body[0])
    energy = 0.5 * np.sum(w * H_body, axis=1)
    assert traj.t[-1] / SC.coning_period(v) >= 1e4
    assert np.max(np.abs(np.linalg.norm(H_body, axis=1) / H0 - 1)) <= 1e-8
    assert np.max(np.abs(energy / energy[0] - 1)) <= 1e-8
    assert np.max(np.linalg.norm(H_earth - H_earth[0], axis=1)) / H0 <= 1e-8
    assert np.max(np.linalg.norm(v_earth - v_earth[0], axis=1)) / init.velocity <= 1e-7
    assert np.max(np.abs(s["quaternion_norm"] - 1)) <= 1e-10
