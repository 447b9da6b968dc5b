"""The 6-DOF simulator against an independent SciPy integration of the same flight.

``symrv.simulate.six_dof`` (CasADi-compiled right-hand side, CVODES) must
agree with ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10) on the
textbook flight equations of :mod:`benchmarks.scipy_baseline` to 1e-6
relative, state group by state group, on the final state and at every 0.5 s
output of an RVRTV re-entry from 180,000 ft (21,600 ft/s, γ = −20.6°,
α₀ = 10°, p = 18.85 rad/s). The run lasts 30 s: down to about 1.5 km,
through the peak dynamic pressure (≈ 2.4 MPa near 20 s) and the damping of
the initial 10° incidence. The baseline shares no code with the simulator:
it reads the vehicle's numbers only and writes its own right-hand side
(3-2-1 Euler-angle kinematics instead of the quaternion, its own Newton and
Euler equations, aerodynamics and exponential density), its own initial
attitude from the documented convention and its own quaternion for the
comparison.

Error norm: for each state group (position, quaternion, body velocity, body
rates) ``‖x_g − x_g,ref‖ / ‖x_g,ref‖`` at the same time; the quaternion's
norm is ≈ 1, so its error is about half the attitude error in radians.
The transverse rates ``(q, r)`` and the incidence ``(v, w)/V`` are also
compared with their largest value over the run, so that the small late-time
oscillation is checked as well and not hidden behind the roll rate or the
speed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from benchmarks.cases import rvrtv_entry
from benchmarks.scipy_baseline import (
    GROUPS,
    group_errors,
    initial_state_vector,
    rotation_matrix,
    solve_baseline,
    velocity_direction,
)
from symrv.atmosphere import ExponentialAtmosphere
from symrv.simulate import (
    InitialState,
    body_to_ned,
    body_velocity,
    quaternion_from_matrix,
    six_dof,
)

T_END = 30.0
T_OUT = np.linspace(0.0, T_END, 61)
TOLERANCE = 1e-6


def _asymmetric():
    """The RVRTV with c.g. offset, trim moments, product of inertia and Iy ≠ Iz.

    From a general initial state (heading, bank, sideslip, pitch and yaw
    rates); the asymmetries reverse the roll, which passes through zero and
    the pitch frequency (roll resonance) before 30 s.
    """
    vehicle, entry = rvrtv_entry()
    vehicle = vehicle.replace(
        z_cg=0.00333 * vehicle.d,
        Jxz=0.02,
        Iz=1.03 * vehicle.Iy,
        aero__Cm0=0.002,
        aero__Cn0=-0.001,
    )
    initial = InitialState(
        altitude=entry.altitude,
        velocity=entry.velocity,
        flight_path_angle=entry.flight_path_angle,
        heading=math.radians(30.0),
        alpha=math.radians(8.0),
        beta=math.radians(-3.0),
        p=entry.p,
        q=0.1,
        r=-0.2,
        bank=math.radians(40.0),
    )
    return vehicle, initial


def _runs(vehicle, initial):
    traj = six_dof(
        vehicle,
        initial,
        T_END,
        mode="full",
        atmosphere="exponential",
        earth="flat",
        integrator="cvodes",
        method="adams",
        rtol=1e-13,
        atol=1e-13,
        n_out=T_OUT.size,
        stop_altitude=None,
        max_total_alpha=None,
    )
    base = solve_baseline(vehicle, initial, T_END, T_OUT, method="DOP853", rtol=1e-10, atol=1e-10)
    assert base.success, base.message
    assert traj.termination == "t_end"
    np.testing.assert_allclose(traj.t, T_OUT, rtol=0, atol=1e-12)
    np.testing.assert_allclose(base.t, T_OUT, rtol=0, atol=1e-12)
    return traj, base


def _check_agreement(traj, base):
    x, ref = traj.x, base.x
    errors = group_errors(x, ref)
    assert set(errors) == set(GROUPS)
    final = {name: float(err[-1]) for name, err in errors.items()}
    worst = {name: float(err.max()) for name, err in errors.items()}
    assert max(final.values()) < TOLERANCE, final
    assert max(worst.values()) < TOLERANCE, worst
    # small components against their own scale over the run
    transverse = np.abs(x[:, 11:13] - ref[:, 11:13]).max() / np.abs(ref[:, 11:13]).max()
    speed = np.linalg.norm(ref[:, 7:10], axis=1)
    incidence = (
        x[:, 8:10] / np.linalg.norm(x[:, 7:10], axis=1)[:, None] - ref[:, 8:10] / speed[:, None]
    )
    incidence_err = np.abs(incidence).max() / np.abs(ref[:, 8:10] / speed[:, None]).max()
    assert transverse < TOLERANCE
    assert incidence_err < TOLERANCE


@pytest.mark.parametrize(
    "initial",
    [
        rvrtv_entry()[1],
        _asymmetric()[1],
        InitialState(
            altitude=1000.0,
            velocity=300.0,
            flight_path_angle=0.7,
            heading=-2.5,
            alpha=-0.3,
            beta=0.4,
            p=1.0,
            bank=-2.0,
        ),
    ],
    ids=["entry", "general", "steep-banked"],
)
def test_initial_state_follows_the_documented_convention(initial):
    x0 = initial_state_vector(initial)
    e = x0[3:7]
    C = rotation_matrix(e)
    v_b = x0[7:10]
    V = initial.velocity
    assert np.linalg.norm(e) == pytest.approx(1.0, abs=1e-15)
    # the angles by their definitions: α = atan2(w, u), β = asin(v/V)
    assert math.atan2(v_b[2], v_b[0]) == pytest.approx(initial.alpha, abs=1e-15)
    assert math.asin(v_b[1] / V) == pytest.approx(initial.beta, abs=1e-15)
    assert np.linalg.norm(v_b) == pytest.approx(V, rel=1e-15)
    # velocity along (cos γ cos χ, cos γ sin χ, −sin γ) in north-east-down axes
    np.testing.assert_allclose(C @ v_b, V * velocity_direction(initial), atol=1e-12 * V)
    np.testing.assert_allclose(x0[:3], [0.0, 0.0, -initial.altitude], atol=0)
    # the public helpers of the simulator give the same rotation and quaternion
    np.testing.assert_allclose(body_velocity(initial), v_b, rtol=1e-15)
    np.testing.assert_allclose(body_to_ned(initial), C, atol=1e-14)
    np.testing.assert_allclose(quaternion_from_matrix(body_to_ned(initial)), e, atol=1e-14)


def test_bank_turns_the_body_about_the_velocity():
    # no sideslip: the body y axis is inclined to the horizontal by the bank, cos γ sin μ
    _, entry = rvrtv_entry()
    for bank in (0.0, 0.4, -1.2, 2.9):
        banked = InitialState(
            altitude=entry.altitude,
            velocity=entry.velocity,
            flight_path_angle=entry.flight_path_angle,
            heading=0.3,
            alpha=entry.alpha,
            p=entry.p,
            bank=bank,
        )
        C = rotation_matrix(initial_state_vector(banked)[3:7])
        y_down = C[2, 1]
        assert y_down == pytest.approx(
            math.cos(entry.flight_path_angle) * math.sin(bank), abs=1e-14
        )


def test_entry_pitch_attitude_is_gamma_plus_alpha():
    # wings-level entry, heading north: the body pitch attitude is γ + α
    _, entry = rvrtv_entry()
    theta = entry.flight_path_angle + entry.alpha
    expected = [math.cos(theta / 2), 0.0, math.sin(theta / 2), 0.0]
    np.testing.assert_allclose(initial_state_vector(entry)[3:7], expected, atol=1e-15)


def test_exponential_atmosphere_of_the_baseline_is_the_simulators():
    vehicle, entry = rvrtv_entry()
    traj = six_dof(
        vehicle, entry, 2.0, atmosphere="exponential", earth="flat", n_out=5, stop_altitude=None
    )
    atm = ExponentialAtmosphere()
    rho = atm.rho0 * np.exp(traj.x[:, 2] / atm.scale_height)
    np.testing.assert_allclose(traj.states["density"], rho, rtol=1e-14)
    np.testing.assert_allclose(traj.states["altitude"], -traj.x[:, 2], rtol=0, atol=0)


def test_rvrtv_entry_agrees_with_scipy_dop853():
    vehicle, initial = rvrtv_entry()
    traj, base = _runs(vehicle, initial)
    np.testing.assert_allclose(traj.x[0], initial_state_vector(initial), rtol=0, atol=1e-15)
    _check_agreement(traj, base)
    # the run is the meaningful part of the entry
    s = traj.states
    assert 1000.0 < s["altitude"][-1] < 2000.0
    assert s["dynamic_pressure"].max() > 2.0e6
    assert s["velocity"][-1] < 0.2 * s["velocity"][0]
    assert s["total_alpha"][-1] < 1e-3 * s["total_alpha"][0]


def test_asymmetric_rvrtv_agrees_with_scipy_dop853():
    vehicle, initial = _asymmetric()
    traj, base = _runs(vehicle, initial)
    np.testing.assert_allclose(traj.x[0], initial_state_vector(initial), rtol=0, atol=1e-15)
    _check_agreement(traj, base)
    # the asymmetry terms act: the roll reverses and the trim persists
    p = traj.states["p"]
    assert p.min() < -50.0 < p.max()
    assert traj.states["total_alpha"][-1] > 1e-3
