"""The simulator with a mass in a circular race (thesis Ch. IV): inputs and basic physics."""

from __future__ import annotations

import math

import numpy as np
import pytest

import symrv
from symrv.simulate import Ball, InitialState, six_dof


@pytest.fixture(scope="module")
def body():
    """RVRTV with a small c.g. offset and trim moment, so that it trims at a small angle."""
    return symrv.load_vehicle("rvrtv").replace(z_cg=0.0013, aero__Cm0=0.001)


FROZEN = InitialState(altitude=30000.0, velocity=5000.0, p=15.0)


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"mass": 40.0}, "Ball.mass = 40.0: expected less than the vehicle mass"),
        ({"radius": 0.5}, "the race lies outside the body (body radius 0.1905"),
        ({"radius": 0.15, "body_radius": 0.1}, "outside the body (body radius 0.1 m)"),
        ({"damping": -1.0}, "Ball.damping = -1.0: expected a damping ≥ 0"),
        ({"mass": 0.0}, "Ball.mass = 0.0: expected a mass > 0"),
        ({"phi": float("nan")}, "Ball.phi = nan"),
    ],
)
def test_bad_balls_are_refused_before_integrating(body, kwargs, words):
    spec = dict(mass=0.3, station=-0.1, radius=0.1, damping=0.05)
    spec.update(kwargs)
    with pytest.raises(ValueError) as info:
        six_dof(body, FROZEN, 1.0, mode="frozen", ball=Ball(**spec))
    assert words in str(info.value)


def test_ball_needs_a_gravity_free_mode(body):
    with pytest.raises(ValueError, match="expected 'straight' or 'frozen'"):
        six_dof(body, FROZEN, 1.0, ball=Ball(mass=0.3, station=-0.1, radius=0.1, damping=0.05))


def test_a_vanishing_ball_leaves_the_motion_unchanged(body):
    init = InitialState(altitude=30000.0, velocity=5000.0, alpha=0.02, p=15.0, q=0.2)
    kw = dict(mode="frozen", rtol=1e-12, atol=1e-12, n_out=101)
    plain = six_dof(body, init, 2.0, **kw)
    # an undamped ball: its own motion does not depend on its mass, which is not stiff
    light = six_dof(
        body, init, 2.0, ball=Ball(mass=1e-9, station=-0.1, radius=0.1, damping=0.0, phi=1.0), **kw
    )
    for name in ("alpha", "beta", "q", "r"):
        np.testing.assert_allclose(light.states[name], plain.states[name], atol=1e-9)
    assert light.state_names[-2:] == ("phi_b", "phidot_b")


def test_the_drag_of_a_straight_entry_decelerates_vehicle_and_ball_together(body):
    """Speed and altitude follow the system's mass: a vehicle carrying a 1 kg ball flies the
    straight entry's V(h) of a vehicle 1 kg heavier without one (the speed equation does not
    depend on the angles)."""
    init = InitialState(altitude=40e3, velocity=6000.0, flight_path_angle="-20 deg", p=15.0)
    kw = dict(mode="straight", atmosphere="exponential", rtol=1e-11, atol=1e-11, n_out=21)
    ball = Ball(mass=1.0, station=-0.1, radius=0.1, damping=0.05)
    carried = six_dof(body, init, 10.0, ball=ball, **kw)
    heavier = six_dof(body.replace(mass=body.mass + ball.mass), init, 10.0, **kw)
    lighter = six_dof(body, init, 10.0, **kw)
    np.testing.assert_allclose(carried.states["velocity"], heavier.states["velocity"], rtol=1e-9)
    assert abs(carried.states["velocity"][-1] - lighter.states["velocity"][-1]) > 10.0  # m/s


def test_the_ball_settles_along_the_trim_direction(body):
    """Thesis Eq. 4-24: at a ball equilibrium tan φ = α/β (the ball along the total angle
    of attack, or opposite to it), the trim asymmetry's own direction being arbitrary."""
    ball = Ball(mass=0.01 * body.mass, station=-0.1, radius=0.1, damping=0.05, phi=0.3)
    tr = six_dof(body, FROZEN, 30.0, mode="frozen", ball=ball, n_out=601)
    s = tr.states
    tail = tr.t > 25.0
    assert np.ptp(s["phi_b"][tail]) < 1e-3  # settled
    assert np.max(np.abs(s["phidot_b"][tail])) < 1e-3
    phi = s["phi_b"][-1]
    direction = math.atan2(s["alpha"][-1], s["beta"][-1])
    miss = (phi - direction + math.pi / 2) % math.pi - math.pi / 2  # along or opposite
    assert abs(miss) < math.radians(1.0)


def test_settling_point_is_the_stable_equilibrium_and_the_other_branch_is_left(body):
    """Two paths: Newton on the frozen two-body equations (and their Jacobian's eigenvalues)
    against the integration: the ball settles on the stable equilibrium and leaves the
    branch 180° away, which the Jacobian calls unstable."""
    from symrv.atmosphere import density
    from symrv.numeric.models import ball_state_equilibrium, ball_state_jacobian

    ball = Ball(mass=0.01 * body.mass, station=-0.1, radius=0.1, damping=0.05, phi=0.3)
    rho = float(density(FROZEN.altitude, "us1976"))
    args = (body, ball.parameters(), FROZEN.velocity, rho, FROZEN.p)
    tr = six_dof(body, FROZEN, 40.0, mode="frozen", ball=ball, n_out=801, rtol=1e-12, atol=1e-12)
    names = ("alpha", "beta", "q", "r", "phi_b", "phidot_b")
    settled = np.array([tr.states[k][-1] for k in names])
    stable = ball_state_equilibrium(*args, settled)
    np.testing.assert_allclose(settled[:4], stable[:4], rtol=1e-3, atol=1e-9)  # slow tail
    assert settled[4] == pytest.approx(stable[4], abs=1e-5)
    assert np.max(np.linalg.eigvals(ball_state_jacobian(*args, stable)).real) < 0

    other = ball_state_equilibrium(*args, settled + np.array([0, 0, 0, 0, math.pi, 0]))
    assert (other[4] - stable[4]) % (2 * math.pi) == pytest.approx(math.pi, abs=0.05)
    assert np.max(np.linalg.eigvals(ball_state_jacobian(*args, other)).real) > 0
    start = InitialState(
        altitude=FROZEN.altitude,
        velocity=FROZEN.velocity,
        p=FROZEN.p,
        alpha=other[0],
        beta=other[1],
        q=other[2],
        r=other[3],
    )
    nudged = Ball(
        mass=ball.mass,
        station=ball.station,
        radius=ball.radius,
        damping=ball.damping,
        phi=other[4] + 1e-3,
    )
    left = six_dof(body, start, 40.0, mode="frozen", ball=nudged, n_out=801)
    final = left.states["phi_b"][-1]
    assert (final - stable[4] + math.pi) % (2 * math.pi) - math.pi == pytest.approx(0, abs=1e-3)


def test_hold_roll_equals_the_two_body_system_with_a_roll_torque_unknown():
    """models.hold_roll against a different path: the nine residuals of the two-body system
    (two_body_system, affine in the accelerations) solved by NumPy with ṗ = 0 and an
    unknown roll torque in place of ṗ."""
    import casadi
    import sympy as sp

    from symrv.numeric.models import hold_roll, two_body_function
    from symrv.parameters import TWO_BODY, parameter_values
    from symrv.symbolic.two_body import two_body_equations, two_body_system

    system, model = two_body_system(), two_body_equations()
    unknowns = list(system.unknowns)
    A = system.residual.jacobian(unknowns)
    b = system.residual.xreplace(dict.fromkeys(unknowns, 0))
    args = [*model.state, *model.parameters]
    fA, fb = sp.lambdify(args, A, "numpy"), sp.lambdify(args, b, "numpy")

    f = two_body_function()
    x, th = casadi.SX.sym("x", 8), casadi.SX.sym("theta", len(TWO_BODY))
    held = casadi.Function("held", [x, th], [hold_roll(f(x, th), TWO_BODY.unpack(th)["Cl0"])])
    vehicle = symrv.load_vehicle("rvrtv").replace(
        Jxz=0.02, Jxy=-0.01, z_cg=0.002, aero__Cm0=0.001, aero__Cl0=0.0005
    )
    ball = {"m_b": 0.4, "x_b": -0.2, "rho_b": 0.1, "h_b": 0.3}
    theta = TWO_BODY.vector({**parameter_values(vehicle, 0.02), **ball})
    rng = np.random.default_rng(7)
    for _ in range(5):
        state = np.array(
            [3000.0, *rng.normal(0, 60, 2), *rng.normal(0, 3, 3), *rng.uniform(-3, 3, 2)]
        )
        a = np.array(fA(*state, *theta), dtype=float)
        rhs = -np.array(fb(*state, *theta), dtype=float).ravel()
        a[:, 3] = 0.0
        a[6, 3] = -1.0  # row 6, the roll-moment residual Iω̇ + ω×Iω − M − M_c: M_c replaces ṗ
        y = np.linalg.solve(a, rhs)
        expected = np.array([*y[:3], 0.0, y[4], y[5], state[7], y[6]])
        got = np.array(held(state, theta)).ravel()
        np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
        assert abs(y[3]) > 1e-6  # a roll torque is needed: the test is not trivial


def test_hold_roll_is_refused_outside_frozen_mode_and_in_vacuum(body):
    with pytest.raises(ValueError, match="hold_roll=True with mode = 'straight'"):
        six_dof(body, FROZEN, 1.0, mode="straight", hold_roll=True, atmosphere="exponential")
    with pytest.raises(ValueError, match="expected a density > 0"):
        six_dof(body, FROZEN, 1.0, mode="frozen", hold_roll=True, atmosphere=0.0)
