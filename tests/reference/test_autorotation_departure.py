"""Seed 003 §VI.C (Fig. 21): the Magnus spin at pd/2V = 0.1 departs from the flat spin.

The report: from α₀ = 90°, r₀ = 0 (20,000 ft, 313 ft/s) "the motion resulting from a
Magnus autorotative moment becomes unstable in α for the smallest surface speed ratio,
pd/2V = 0.1.  The instability appears to correspond to a real root", and the spin rate
approaches the roll rate "in accordance with conservation of the roll angular momentum".

symrv's findings, checked here against independent paths (SciPy DOP853 on the same CasADi
right-hand side with its own event location, the drag/weight balance written out, the
tail-first terminal speed, the two-moment cubic):

* the two-moment cubic at the steady spin is stable (the linear theory's verdict differs
  from the paper's), and the angular motion alone (translation frozen) stays on, or
  returns to, the flat spin;
* with translation free the body departs even from the steady spin at which drag carries
  the weight: the attitude and the descent speed couple at constant roll rate, which the
  two-moment theory omits; it ends in tail-first descent, where the 6-DOF now stops with
  ``termination = "axial_flow"`` instead of a CVODES failure (CV_TOO_MUCH_WORK at 35.8 s).
"""

from __future__ import annotations

import math

import casadi
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from symrv import atmosphere
from symrv import autorotation as A
from symrv.autorotation import motion as AM
from symrv.symbolic import fixed_plane as F
from tests.oracles import brunk_cases as BC

FT = BC.FT
STATE = ("x_E", "y_E", "z_E", "e0", "e1", "e2", "e3", "u", "v", "w", "p", "q", "r")


def _condition():
    """Booster, Magnus moments, series, ρ and V of §VI.C (20,000 ft, 313 ft/s)."""
    _, b, e = BC.booster()
    rho = atmosphere.density(e["descent_altitude_ft"] * FT)
    V = e["descent_velocity_fps"] * FT
    return b, BC.booster_aero(e, "magnus"), BC.booster_series(e), rho, V


def _fig21(frozen: bool = False, t_end: float = 60.0, **kw):
    """The Fig. 21 run: α₀ = 90° (θ₀ = 0), r₀ = 0, p = 0.1 × 2V/d."""
    b, aero, ser, rho, V = _condition()
    body, g = BC.translation(b, frozen)
    return A.simulate_large_angle(
        body,
        aero,
        ser,
        rho,
        theta0=0.0,
        r0=0.0,
        p0=0.1 * 2 * V / b.d,
        velocity0=V,
        t_end=t_end,
        n_out=int(10 * t_end) + 1,
        gravity=g,
        **kw,
    )


def _drag_over_weight(b, ser, rho, V, alpha):
    """Drag of the power-series forces (axial Q S C_x x̂, normal −Q S C_N ê_z) over the weight."""
    CN = ser.CN1 * alpha + ser.CN3 * alpha**3 + ser.CN5 * alpha**5
    Cx = ser.Cx0 + ser.Cx2 * alpha**2
    D = 0.5 * rho * V**2 * b.S * (CN * math.sin(alpha) - Cx * math.cos(alpha))
    return D / (b.mass * 9.80665)


def test_linear_theory_at_pd2v_0_1_is_stable_unlike_the_printed_instability():
    """The paper calls the pd/2V = 0.1 motion unstable (a real root); the two-moment cubic at
    the steady Magnus spin has three roots with Re λ < 0 (Routh: no sign change) -- the
    verdicts differ.  A second path: the angular motion alone (translation frozen) started
    1° off θ_ss returns towards θ_ss instead of departing."""
    b, aero, ser, rho, V = _condition()
    p = 0.1 * 2 * V / b.d
    ss = A.steady_state(b, aero, rho, V, p)
    assert ss and 0.0 < ss.theta < math.radians(60.0)
    st = A.stability(b, aero, ss)
    assert st.stable and st.routh.sign_changes == 0
    assert all(z.real < 0 for z in st.roots)
    assert np.roots(st.cubic).real.max() < 0  # the cubic's roots by numpy's companion matrix
    body, g = BC.translation(b, frozen=True)
    start = BC.run_start(ss, V, math.radians(1.0))
    h = A.simulate_large_angle(body, aero, ser, rho, **start, t_end=100.0, n_out=1001, gravity=g)
    assert h.termination == "t_end" and h.t[-1] == pytest.approx(100.0, abs=1e-12)
    assert abs(h.states["theta"][-1] - ss.theta) < 0.5 * math.radians(1.0)


def test_fig21_departure_ends_in_tail_first_descent_with_a_named_termination():
    """Fig. 21 run (translation free): the body pitches to α → π and the run ends with
    ``termination = "axial_flow"`` (no CVODES failure) where min(α, π − α) = 1°, at the time
    SciPy's DOP853 event on the same CasADi right-hand side finds (1e-5 s); the roll rate is
    conserved (the paper: conservation of roll angular momentum) and the speed is the
    tail-first terminal speed √(2mg/(ρ S C_x(π))) (drag = C_x(π) Q S at α = π)."""
    b, aero, ser, rho, V = _condition()
    p = 0.1 * 2 * V / b.d
    h = _fig21()
    assert h.termination == "axial_flow"
    assert "tail-first" in h.message and "axial flow" in h.message
    assert 20.0 < h.t[-1] < 60.0
    alpha = h.states["alpha"]
    assert math.pi - alpha[-1] == pytest.approx(AM.AXIAL_FLOW_MARGIN, abs=1e-9)
    assert np.all(np.minimum(alpha[:-1], math.pi - alpha[:-1]) > AM.AXIAL_FLOW_MARGIN)
    assert np.ptp(h.states["p_axial"]) < 1e-8 * p
    Cx_pi = ser.Cx0 + ser.Cx2 * math.pi**2
    V_tail = math.sqrt(2 * b.mass * 9.80665 / (rho * b.S * Cx_pi))
    assert h.states["speed"][-1] == pytest.approx(V_tail, rel=5e-3)

    dae, f_out, names, _, _ = AM._six_dof_function()
    f = casadi.Function("f", [dae["x"], dae["p"]], [dae["ode"]])
    par = np.array(BC.six_dof_parameters(b, aero, ser, rho, F.PARAMETER_NAMES))
    x0 = np.array([h.states[n][0] for n in STATE])
    ia = names.index("alpha")

    def axial(t, x):
        a = float(np.array(f_out(x, par)).ravel()[ia])
        return min(a, math.pi - a) - math.radians(1.0)

    axial.terminal = True
    sol = solve_ivp(
        lambda t, x: np.array(f(x, par)).ravel(),
        (0.0, 60.0),
        x0,
        method="DOP853",
        rtol=1e-11,
        atol=1e-11,
        events=axial,
    )
    assert sol.status == 1
    assert h.t[-1] == pytest.approx(sol.t_events[0][0], abs=1e-5)


def test_departure_needs_translation_even_from_the_drag_balanced_steady_spin():
    """At constant roll rate (pd/2V = 0.1 at 313 ft/s) the steady spin whose drag carries the
    weight (solved here with the power-series forces) departs when translation is free and
    stays when it is frozen: the instability is the attitude/descent-speed coupling that
    the two-moment theory (and its cubic, stable here too) leaves out."""
    b, aero, ser, rho, V0 = _condition()
    p = 0.1 * 2 * V0 / b.d

    def balance(V):
        return _drag_over_weight(b, ser, rho, V, A.steady_state(b, aero, rho, V, p).alpha) - 1.0

    V = brentq(balance, 95.0, 110.0, xtol=1e-10)
    ss = A.steady_state(b, aero, rho, V, p)
    assert A.stability(b, aero, ss).stable
    free = A.simulate_large_angle(b, aero, ser, rho, **BC.run_start(ss, V), t_end=150.0)
    assert free.termination == "axial_flow" and free.t[-1] < 150.0
    theta = free.states["theta"]
    assert theta[-1] > math.radians(85.0)
    heavy, g = BC.translation(b, frozen=True)
    frozen = A.simulate_large_angle(
        heavy, aero, ser, rho, **BC.run_start(ss, V), t_end=150.0, gravity=g
    )
    assert frozen.termination == "t_end"
    assert abs(frozen.states["theta"][-1] - ss.theta) < math.radians(0.5)


def test_fig21_angular_motion_alone_passes_near_the_wind_and_returns():
    """Translation frozen, the Fig. 21 start swings within 3° of the relative wind (α ≈ 177°
    at 3 s) and comes back towards the flat spin: the default margin (1°) must not end such a
    transient, a 5° margin does."""
    h = _fig21(frozen=True)
    assert h.termination == "t_end" and h.message == ""
    alpha = h.states["alpha"]
    assert math.radians(175.0) < alpha.max() < math.pi - AM.AXIAL_FLOW_MARGIN
    assert h.states["theta"][-1] < math.radians(60.0)
    wide = _fig21(frozen=True, t_end=10.0, axial_margin=math.radians(5.0))
    assert wide.termination == "axial_flow" and wide.t[-1] < 5.0


def test_axial_margin_is_checked():
    """A margin outside (0, π/2) and a start already within it are refused, with the value."""
    with pytest.raises(ValueError, match=r"axial_margin = 0\.0"):
        _fig21(t_end=1.0, axial_margin=0.0)
    b, aero, ser, rho, V = _condition()
    with pytest.raises(ValueError, match="within axial_margin"):
        A.simulate_large_angle(
            b, aero, ser, rho, theta0=math.radians(89.5), r0=0.0, p0=1.0, velocity0=V, t_end=1.0
        )
    with pytest.raises(ValueError, match="n_out"):
        A.simulate_large_angle(
            b, aero, ser, rho, theta0=0.0, r0=0.0, p0=1.0, velocity0=V, t_end=1.0, n_out=1
        )
