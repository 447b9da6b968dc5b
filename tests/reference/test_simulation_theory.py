"""Theory against simulation: ``symrv.simulate.six_dof`` checked against the derived results.

Each test compares the unreduced nonlinear integration with a result of the
theory reached by another path (derived linear model, quasi-steady trim,
printed closed form, conservation law, Allen–Eggers trajectory); the helpers
live in ``derivations/simulator_checks.py`` (also the report's
``simulator.md``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from derivations import simulator_checks as SC
from symrv import roll
from symrv.simulate import InitialState, six_dof
from symrv.trajectory import StraightEntry


# ---------------------------------------------------------------------------
# The fitting helper
# ---------------------------------------------------------------------------
def test_matrix_pencil_recovers_known_exponents():
    """Two channels of three damped modes (one real), 1e-9 relative."""
    s = np.array([-0.3 + 17.0j, -0.3 - 17.0j, -0.8 + 52.0j, -0.8 - 52.0j, 1.7 + 0.0j])
    t = np.linspace(0.0, 2.0, 801)
    rng = np.random.default_rng(3)
    a = rng.normal(size=(2, 3)) + 1j * rng.normal(size=(2, 3))
    y = [np.real(a[c, 0] * np.exp(s[0] * t) + a[c, 1] * np.exp(s[2] * t)) + a[c, 2].real
         * np.exp(s[4].real * t) for c in range(2)]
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
@pytest.mark.parametrize("name", SC.FROZEN_CASE_NAMES)
def test_frozen_modes_match_the_linear_model(name):
    """Fitted decay rates and frequencies within 1 % of |m| of linear_model's eigenvalues;
    the decay rates also within 1 % of their own size."""
    theory, fit = SC.frozen_modes(SC.frozen_case(name))
    size = np.abs(theory)
    assert np.all(np.abs(fit.real - theory.real) <= 1e-2 * size), (theory, fit)
    assert np.all(np.abs(fit.imag - theory.imag) <= 1e-2 * size), (theory, fit)
    assert np.all(np.abs(fit.real - theory.real) <= 1e-2 * np.abs(theory.real)), (theory, fit)


def test_frozen_run_between_the_resonances_diverges_at_the_real_root():
    """λ_p = 0.95, G = 1.15: one real positive root (ℓ < 0), found in the integration."""
    theory, fit = SC.frozen_modes(SC.frozen_case(SC.FROZEN_CASE_NAMES[3]))
    real = theory[np.abs(theory.imag) < 1e-9 * np.abs(theory)]
    assert np.sum(real.real > 0) == 1
    grow = real[real.real > 0][0]
    assert SC.nearest([grow], fit)[0] == pytest.approx(grow, rel=1e-3)


def test_symmetric_vehicle_without_roll_has_planar_double_modes():
    """p = 0: the pitch and yaw oscillations coincide; the fit finds two exponents."""
    case = SC.frozen_case(SC.FROZEN_CASE_NAMES[0])
    a = case.amplitude
    init = InitialState(case.altitude, case.velocity, alpha=a, beta=0.5 * a, q=20 * a,
                        r=-10 * a, p=0.0)
    traj = six_dof(case.vehicle, init, case.t_end, mode="frozen", n_out=1001)
    fit = SC.matrix_pencil(traj.t, [traj.states["alpha"], traj.states["beta"]])
    assert fit.size == 2
    assert np.all(traj.states["p"] == 0.0)


# ---------------------------------------------------------------------------
# 2. Quasi-steady trim
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("p", SC.TRIM_ROLL_RATES)
@pytest.mark.parametrize("name", SC.TRIM_VEHICLE_NAMES)
def test_settled_trim_matches_the_quasi_steady_trim(name, p):
    """|ξ| within 2 % and phase within 0.02 rad of trim.trim_angle, off resonance."""
    r = SC.settled_trim(SC.trim_vehicles()[name], p)
    assert abs(1 - r.lambda_p) > 0.25
    assert r.spread <= 1e-3 * abs(r.simulation)
    assert abs(r.simulation) == pytest.approx(abs(r.theory), rel=0.02)
    assert abs(np.angle(r.simulation / r.theory)) <= 0.02
    # the Newton equilibrium of the same unreduced equations: the transient is gone
    assert abs(r.simulation - r.newton) <= 1e-4 * abs(r.newton)


def test_rolling_trim_differs_from_the_non_rolling_one():
    """The check is not vacuous: the trim moves by more than the tolerance with p."""
    vehicle = SC.trim_vehicles()[SC.TRIM_VEHICLE_NAMES[2]]
    still, rolling = SC.settled_trim(vehicle, 0.0), SC.settled_trim(vehicle, 25.0)
    assert abs(abs(rolling.simulation) / abs(still.simulation) - 1) > 0.2


# ---------------------------------------------------------------------------
# 3. Seed 004 Fig. 4
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("G", SC.FIG4_G)
def test_fig4_vehicle_has_the_stated_G_and_average(G):
    from symrv import FlightCondition, modes

    v = SC.vehicle_with_G(G)
    cf = modes.critical_frequencies(v, FlightCondition.from_altitude(40000.0, 6000.0, 18.85))
    assert cf.G == pytest.approx(G, rel=1e-12)
    assert (-v.aero.Cm_alpha + v.aero.Cn_beta) / 2 == pytest.approx(SC.AVERAGE_SLOPE)
    assert v.aero.Cl_p == 0 and v.Jxy == v.Jxz == v.Jyz == 0 and v.Iy == v.Iz


def test_fig4_trajectory_is_the_allen_eggers_entry_at_constant_roll_rate():
    """Straight mode: V(h) equals the closed form, γ constant, p constant (M_X = 0)."""
    traj = SC.fig4_run(1.15)
    init = SC.fig4_initial()
    entry = StraightEntry(SC.vehicle_with_G(1.15), init.velocity, init.flight_path_angle,
                          init.altitude, atmosphere="exponential")
    h = traj.states["altitude"][::400]
    np.testing.assert_allclose(traj.states["velocity"][::400], entry.velocity(h), rtol=1e-9)
    np.testing.assert_allclose(np.diff(traj.states["altitude"]) / np.diff(traj.t),
                               0.5 * (traj.states["velocity"][1:] + traj.states["velocity"][:-1])
                               * math.sin(init.flight_path_angle), rtol=1e-5)
    assert np.max(np.abs(traj.states["p"] - SC.FIG4_ROLL_RATE)) <= 1e-9


@pytest.mark.parametrize("G", [1.15, 1.20])
def test_fig4_static_instability_lies_between_the_resonances(G):
    """ℓ < 0 with one right-half-plane root (Routh array) between λ_p = 1 and λ_y = 1 only."""
    t_p, t_y = SC.resonance_times(G)
    assert 0.0 < t_p < t_y < SC.FIG4_T_END
    # λ_y = Gλ_p: the band in altitude is H ln G² of the exponential atmosphere
    traj = SC.fig4_run(G)
    h_p, h_y = np.interp([t_p, t_y], traj.t, traj.states["altitude"])
    from symrv.atmosphere import EXPONENTIAL_SCALE_HEIGHT, density

    dens_ratio = (density(h_y, "exponential") / density(h_p, "exponential"))
    v_ratio = np.interp(t_y, traj.t, traj.states["velocity"]) / np.interp(
        t_p, traj.t, traj.states["velocity"])
    assert dens_ratio * v_ratio**2 == pytest.approx(G**2, rel=1e-3)  # q'(t_y)/q'(t_p) = G²
    assert h_p - h_y == pytest.approx(
        EXPONENTIAL_SCALE_HEIGHT * math.log(G**2 / v_ratio**2), rel=1e-3)
    for t in np.linspace(t_p, t_y, 7)[1:-1]:
        ell, rhp = SC.static_criterion(G, t)
        assert ell < 0 and rhp == 1, t
    for t in (t_p - 1.0, t_p - 0.2, t_y + 0.2, t_y + 1.0):
        ell, rhp = SC.static_criterion(G, t)
        assert ell > 0 and rhp == 0, t


def test_fig4_symmetric_vehicle_passes_resonance_bounded():
    """G = 1.0: one resonance, ℓ > 0 through it, the slow vector does not grow."""
    r = SC.fig4_result(1.0)
    assert r.t_p == pytest.approx(r.t_y, abs=1e-9)
    ell, rhp = SC.static_criterion(1.0, r.t_p)
    assert ell > 0 and rhp == 0
    assert r.growth <= 1.05
    assert r.total_peak <= 10.0
    assert r.slow_final < r.slow_entry
    assert r.termination == "t_end"


def test_fig4_G115_slow_vector_grows_between_the_resonances():
    """G = 1.15: growth of the slow vector in (and just after) the band, then convergence."""
    r = SC.fig4_result(1.15)
    traj = SC.fig4_run(1.15)
    amp = np.degrees(SC.slow_amplitude(traj, SC.vehicle_with_G(1.15)))
    at_t_y = float(np.interp(r.t_y, traj.t, amp))
    assert at_t_y >= 1.5 * r.slow_entry  # grown inside the band
    assert r.growth >= 2.0
    assert r.t_p < r.t_peak <= r.t_y + 1.0
    assert r.slow_final <= 0.5 * r.slow_peak
    assert r.termination == "t_end"
    # larger than the symmetric vehicle's after the band (seed 004: 'greater than G = 1.0')
    assert SC.after_band_ratio(1.15) > 1.0


def test_fig4_G120_diverges_strongly():
    """G = 1.20: the static instability lasts longer, the slow vector grows much more."""
    r115, r120 = SC.fig4_result(1.15), SC.fig4_result(1.20)
    assert r120.t_y - r120.t_p > r115.t_y - r115.t_p
    assert r120.growth >= 4.0
    assert r120.growth >= 1.5 * r115.growth
    assert r120.total_peak >= 20.0  # twice the initial 10°
    assert r120.t_p < r120.t_peak <= r120.t_y + 1.0


@pytest.mark.parametrize("G", [1.15, 1.20])
def test_fig4_growth_exceeds_the_frozen_coefficient_gain(G):
    """The quasi-steady gain exp ∫ σ dt is > 1 and below the simulated growth (lag)."""
    r = SC.fig4_result(G)
    gain = SC.quasi_steady_gain(G, r.t_p, r.t_peak)
    assert 1.5 < gain < r.growth


# ---------------------------------------------------------------------------
# 4. Seed 000 Eq. 21
# ---------------------------------------------------------------------------
def test_eq21_roll_oscillation_amplitude_and_period():
    """GL-EQ-21: amplitude within 3 %, period within 0.5 % of the printed formula."""
    amp, period = SC.eq21_printed()
    osc = roll.roll_oscillation(**SC.EQ21_CASE)
    assert osc.amplitude == pytest.approx(amp, rel=1e-12)
    assert osc.period == pytest.approx(period, rel=1e-12)
    amp_sim, period_sim = SC.eq21_simulated()
    assert amp < 0 and amp_sim < 0  # p dips for I_Z > I_Y
    assert amp_sim == pytest.approx(amp, rel=0.03)
    assert period_sim == pytest.approx(period, rel=0.005)


def test_eq21_extreme_equals_the_conservation_integrals():
    """The integrated extreme of p equals the energy/momentum closed form to 1e-6."""
    amp_sim, _ = SC.eq21_simulated()
    assert amp_sim == pytest.approx(SC.exact_roll_extreme(), rel=1e-6)
    assert SC.eq21_run().termination == "t_end"


# ---------------------------------------------------------------------------
# 5. Torque-free conservation
# ---------------------------------------------------------------------------
@pytest.mark.slow
def test_torque_free_motion_conserves_momentum_energy_and_attitude():
    """10⁴ coning periods, products of inertia: |H|, T and H_E to 1e-8, |e| to 1e-10."""
    v = SC.conservation_vehicle()
    assert v.Jxy and v.Jxz and v.Jyz and v.Iy != v.Iz
    r = SC.conservation_run()
    assert r.periods >= 1e4
    assert r.momentum <= 1e-8
    assert r.energy <= 1e-8
    assert r.momentum_direction <= 1e-8
    assert r.velocity <= 1e-7
    assert r.quaternion_norm <= 1e-10
