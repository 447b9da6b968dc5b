"""Independent SciPy baseline of the 6-DOF re-entry simulator: textbook equations, solve_ivp.

What a performance-aware user would write without symrv, from the standard
rigid-body flight equations (flat, non-rotating Earth, still air, uniform
gravity ``g0`` down, exponential atmosphere ρ = ρ0 exp(−h/H)), so that it
shares no code — and so no mistake — with :func:`symrv.simulate.six_dof`:

* state ``(x_N, y_E, z_D, ψ, θ, φ, u, v, w, p, q, r)``: position in
  north-east-down axes, **3-2-1 Euler angles** (yaw ψ, pitch θ, roll φ;
  body → NED ``C = R_z(ψ) R_y(θ) R_x(φ)``) instead of symrv's norm-controlled
  quaternion, body-axis velocity and body rates;
* kinematics ``ṙ = C v_b``; ``φ̇ = p + (q sin φ + r cos φ) tan θ``,
  ``θ̇ = q cos φ − r sin φ``, ``ψ̇ = (q sin φ + r cos φ)/cos θ``;
* Newton in body axes ``v̇_b = F/m + g_b − ω × v_b`` with
  ``g_b = g0 (−sin θ, sin φ cos θ, cos φ cos θ)``; Euler
  ``ω̇ = I⁻¹ (M − ω × I ω)`` with the full inertia tensor
  ``[[Ix, −Jxy, −Jxz], [−Jxy, Iy, −Jyz], [−Jxz, −Jyz, Iz]]`` (inverted once);
* the linear aerodynamics of the RVRTV model (:class:`symrv.model.Aero`,
  thesis Eqs. 2-7..2-12) in ``α = w/V``, ``β = v/V``, with ``α̇``, ``β̇``
  from ``v̇_b`` (gravity included), moments transferred from the axis point
  to the c.g. at ``(y_cg, z_cg)``: ``M_cg = M_ref + (0, −y_cg, −z_cg) × F``.

The right-hand side is scalar Python floating point (``math``) — for 12
states faster than small NumPy arrays; numba is not a dependency — and
``scipy.integrate.solve_ivp`` integrates it. Only the vehicle's numbers are
read (:class:`symrv.model.Vehicle`, :class:`symrv.atmosphere.ExponentialAtmosphere`);
nothing comes from ``symrv.simulate``, ``symrv.numeric`` or ``symrv.symbolic``.
The initial attitude is built from the convention documented on
``symrv.simulate.InitialState`` (any object with its attributes will do).
For comparison with the simulator the Euler angles are turned into the
scalar-first body → NED quaternion at the output times (sign continuous,
``e0 ≥ 0`` at t = 0): :attr:`BaselineRun.x` has symrv's 13-state layout.
The 3-2-1 angles are singular at θ = ±90°: a run stops there (``success``
false). The reference test (``tests/integration/test_simulate_reference.py``)
and the benchmarks (``bench_simulate``, ``bench_montecarlo``) use it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from symrv.atmosphere import ExponentialAtmosphere
from symrv.model import Vehicle

__all__ = [
    "G0",
    "GROUPS",
    "BaselineRun",
    "euler_from_matrix",
    "flight_rhs",
    "group_errors",
    "initial_euler_state",
    "initial_state_vector",
    "quaternion_from_euler",
    "rotation_matrix",
    "solve_baseline",
    "velocity_direction",
]

#: Standard gravity of the flat Earth, m/s².
G0 = 9.80665
#: State groups (columns of the 13-state comparison vector) for the error norms.
GROUPS: dict[str, slice] = {
    "position": slice(0, 3),
    "quaternion": slice(3, 7),
    "velocity": slice(7, 10),
    "rates": slice(10, 13),
}
#: |cos θ| below which a run stops (θ within 0.06° of ±90°).
_GIMBAL = 1e-3


def _turn(axis: int, angle: float) -> np.ndarray:
    """Active rotation by ``angle`` about body axis ``axis`` (Rodrigues' formula)."""
    k = np.zeros(3)
    k[axis] = 1.0
    K = np.cross(np.eye(3), k)  # K v = k × v
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def _entry_attitude(initial) -> np.ndarray:
    """Body → NED matrix of an initial state.

    Wind axes: heading χ, flight-path angle γ, bank μ about the velocity
    (``R_z(χ) R_y(γ) R_x(μ)``); body from wind: the sideslip angle β about
    −z, then the angle of attack α about y.
    """
    turns = (
        (2, initial.heading),
        (1, initial.flight_path_angle),
        (0, initial.bank),
        (2, -initial.beta),
        (1, initial.alpha),
    )
    C = np.eye(3)
    for axis, angle in turns:
        C = C @ _turn(axis, angle)
    return C


def _body_velocity(initial) -> np.ndarray:
    # the angles' definitions, α = atan2(w, u) and β = asin(v/V), solved for (u, v, w)
    a, b = initial.alpha, initial.beta
    return initial.velocity * np.array(
        [math.cos(a) * math.cos(b), math.sin(b), math.sin(a) * math.cos(b)]
    )


def euler_from_matrix(C: np.ndarray) -> tuple[float, float, float]:
    """3-2-1 Euler angles ``(ψ, θ, φ)`` of a body → NED matrix ``C = R_z(ψ) R_y(θ) R_x(φ)``.

    Parameters
    ----------
    C : numpy.ndarray
        Direction cosines ``v_NED = C v_b``.

    Returns
    -------
    tuple of float
        Yaw, pitch (|θ| ≤ π/2) and roll, rad.
    """
    theta = math.asin(min(1.0, max(-1.0, -float(C[2, 0]))))
    return math.atan2(C[1, 0], C[0, 0]), theta, math.atan2(C[2, 1], C[2, 2])


def quaternion_from_euler(psi, theta, phi) -> np.ndarray:
    """Scalar-first quaternion ``q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ)`` of 3-2-1 Euler angles.

    Continuous in the angles, so along an integrated (unwrapped) history it
    is the continuous quaternion of the motion.

    Parameters
    ----------
    psi, theta, phi : float or numpy.ndarray
        Yaw, pitch and roll, rad.

    Returns
    -------
    numpy.ndarray
        ``(e0, e1, e2, e3)`` along the first axis.
    """
    cy, sy = np.cos(np.multiply(psi, 0.5)), np.sin(np.multiply(psi, 0.5))
    cp, sp = np.cos(np.multiply(theta, 0.5)), np.sin(np.multiply(theta, 0.5))
    cr, sr = np.cos(np.multiply(phi, 0.5)), np.sin(np.multiply(phi, 0.5))
    return np.array(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ]
    )


def rotation_matrix(e: np.ndarray) -> np.ndarray:
    """Rotation matrix of a quaternion: ``(e0² − |ε|²) I + 2 ε εᵀ + 2 e0 [ε×]``.

    Parameters
    ----------
    e : numpy.ndarray
        Scalar-first quaternion ``(e0, ε)``; normalised here.

    Returns
    -------
    numpy.ndarray
        3×3 matrix ``C`` with ``v_NED = C v_b`` for a body → NED quaternion.
    """
    e = np.asarray(e, dtype=float) / np.linalg.norm(e)
    s, eps = e[0], e[1:]
    cross = np.cross(np.eye(3), eps)  # [ε×]: cross @ v = ε × v
    return (s * s - eps @ eps) * np.eye(3) + 2.0 * np.outer(eps, eps) + 2.0 * s * cross


def initial_euler_state(initial) -> np.ndarray:
    """The 12 integration states ``(x_N, y_E, z_D, ψ, θ, φ, u, v, w, p, q, r)`` at t = 0.

    Parameters
    ----------
    initial : symrv.simulate.InitialState
        Or any object with its attributes (altitude, velocity,
        flight_path_angle, heading, alpha, beta, p, q, r, bank).

    Returns
    -------
    numpy.ndarray
        Position ``(0, 0, −h)``, Euler angles, ``V((1 − α² − β²)^½, β, α)``, rates.
    """
    angles = euler_from_matrix(_entry_attitude(initial))
    return np.concatenate(
        [
            [0.0, 0.0, -initial.altitude],
            angles,
            _body_velocity(initial),
            [initial.p, initial.q, initial.r],
        ]
    )


def _comparison_states(y: np.ndarray, y0: np.ndarray) -> np.ndarray:
    """Rows of 12 baseline states → rows of symrv's 13 (the quaternion's sign: e0 ≥ 0 at ``y0``)."""
    y = np.atleast_2d(y)
    e = quaternion_from_euler(y[:, 3], y[:, 4], y[:, 5]).T
    sign = 1.0 if quaternion_from_euler(*y0[3:6])[0] >= 0 else -1.0
    return np.column_stack([y[:, 0:3], sign * e, y[:, 6:12]])


def initial_state_vector(initial) -> np.ndarray:
    """The 13 states of symrv's layout at t = 0, from the documented convention.

    Parameters
    ----------
    initial : symrv.simulate.InitialState
        The state (:func:`initial_euler_state`).

    Returns
    -------
    numpy.ndarray
        ``(x, y, z, e0, e1, e2, e3, u, v, w, p, q, r)`` with ``e0 ≥ 0``.
    """
    y0 = initial_euler_state(initial)
    return _comparison_states(y0, y0)[0]


def velocity_direction(initial) -> np.ndarray:
    """Velocity direction in NED of an initial state: ``(cos γ cos χ, cos γ sin χ, −sin γ)``.

    Parameters
    ----------
    initial : symrv.simulate.InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        Unit vector.
    """
    g, chi = initial.flight_path_angle, initial.heading
    return np.array([math.cos(g) * math.cos(chi), math.cos(g) * math.sin(chi), -math.sin(g)])


def flight_rhs(
    vehicle: Vehicle, atmosphere: ExponentialAtmosphere | None = None, g0: float = G0
) -> Callable[[float, np.ndarray], np.ndarray]:
    """``f(t, y)`` of the 12-state flat-Earth flight equations (module docstring) for ``solve_ivp``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its numbers only).
    atmosphere : ExponentialAtmosphere, optional
        ρ0 and H (default: the thesis's).
    g0 : float, optional
        Gravity, m/s².

    Returns
    -------
    callable
        The right-hand side.
    """
    atm = atmosphere or ExponentialAtmosphere()
    rho0, H = atm.rho0, atm.scale_height
    a = vehicle.aero
    m, S, d = vehicle.mass, vehicle.S, vehicle.d
    ycg, zcg = vehicle.y_cg, vehicle.z_cg
    inertia = np.array(
        [
            [vehicle.Ix, -vehicle.Jxy, -vehicle.Jxz],
            [-vehicle.Jxy, vehicle.Iy, -vehicle.Jyz],
            [-vehicle.Jxz, -vehicle.Jyz, vehicle.Iz],
        ]
    )
    (i11, i12, i13), (i21, i22, i23), (i31, i32, i33) = inertia.tolist()
    (j11, j12, j13), (j21, j22, j23), (j31, j32, j33) = np.linalg.inv(inertia).tolist()
    CA, CYb, CZa, CY0, CZ0 = a.CA, a.CY_beta, a.CZ_alpha, a.CY0, a.CZ0
    Clp, Cl0 = a.Cl_p, a.Cl0
    Cma, Cmq, Cmad, Cmpb, Cm0 = a.Cm_alpha, a.Cm_q, a.Cm_alphadot, a.Cm_p_beta, a.Cm0
    Cnb, Cnr, Cnbd, Cnpa, Cn0 = a.Cn_beta, a.Cn_r, a.Cn_betadot, a.Cn_p_alpha, a.Cn0
    sin, cos, sqrt, exp = math.sin, math.cos, math.sqrt, math.exp

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        _, _, zD, psi, th, ph, u, v, w, p, q, r = y.tolist()
        sps, cps, sth, cth, sph, cph = sin(psi), cos(psi), sin(th), cos(th), sin(ph), cos(ph)
        V2 = u * u + v * v + w * w
        V = sqrt(V2)
        qS = 0.5 * rho0 * exp(zD / H) * V2 * S  # altitude h = −z_D
        al, be = w / V, v / V
        X = -CA * qS
        Y = (CYb * be + CY0) * qS
        Z = (CZa * al + CZ0) * qS
        udot = X / m - g0 * sth + r * v - q * w
        vdot = Y / m + g0 * sph * cth + p * w - r * u
        wdot = Z / m + g0 * cph * cth + q * u - p * v
        Vdot = (u * udot + v * vdot + w * wdot) / V
        aldot, bedot = (wdot - al * Vdot) / V, (vdot - be * Vdot) / V
        k, qSd = d / (2.0 * V), qS * d
        L = (Clp * p * k + Cl0) * qSd - ycg * Z + zcg * Y
        M = (Cma * al + (Cmq * q + Cmad * aldot + Cmpb * p * be) * k + Cm0) * qSd - zcg * X
        N = (Cnb * be + (Cnr * r + Cnbd * bedot + Cnpa * p * al) * k + Cn0) * qSd + ycg * X
        hx = i11 * p + i12 * q + i13 * r
        hy = i21 * p + i22 * q + i23 * r
        hz = i31 * p + i32 * q + i33 * r
        tx, ty, tz = L - (q * hz - r * hy), M - (r * hx - p * hz), N - (p * hy - q * hx)
        # body → NED direction cosines of R_z(ψ) R_y(θ) R_x(φ)
        c11, c12, c13 = cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps
        c21, c22, c23 = cth * sps, sph * sth * sps + cph * cps, cph * sth * sps - sph * cps
        turn = q * sph + r * cph
        return np.array(
            [
                c11 * u + c12 * v + c13 * w,
                c21 * u + c22 * v + c23 * w,
                -sth * u + sph * cth * v + cph * cth * w,
                turn / cth,
                q * cph - r * sph,
                p + turn * sth / cth,
                udot,
                vdot,
                wdot,
                j11 * tx + j12 * ty + j13 * tz,
                j21 * tx + j22 * ty + j23 * tz,
                j31 * tx + j32 * ty + j33 * tz,
            ]
        )

    return rhs


def _gimbal(t: float, y: np.ndarray) -> float:
    return abs(math.cos(y[4])) - _GIMBAL


_gimbal.terminal = True  # type: ignore[attr-defined]


def _ground(stop_altitude: float) -> Callable[[float, np.ndarray], float]:
    def altitude_above(t: float, y: np.ndarray) -> float:
        return -y[2] - stop_altitude

    altitude_above.terminal = True  # type: ignore[attr-defined]
    altitude_above.direction = -1  # type: ignore[attr-defined]
    return altitude_above


@dataclass(frozen=True)
class BaselineRun:
    """A ``solve_ivp`` run.

    Attributes
    ----------
    t : numpy.ndarray
        The ``t_eval`` reached, s.
    x : numpy.ndarray
        Rows of symrv's 13-state layout at ``t``, shape ``(len(t), 13)``.
    y : numpy.ndarray
        The integrated states (Euler angles), shape ``(len(t), 12)``.
    nfev : int
        Right-hand-side evaluations.
    success : bool
        ``solve_ivp``'s status, false also when the run stopped at θ = ±90°.
    message : str
        Its message.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    nfev: int
    success: bool
    message: str


def solve_baseline(
    vehicle: Vehicle,
    initial,
    t_end: float,
    t_eval: Sequence[float] | None = None,
    *,
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float | np.ndarray = 1e-10,
    atmosphere: ExponentialAtmosphere | None = None,
    stop_altitude: float | None = None,
    **options,
) -> BaselineRun:
    """Integrate the flat-Earth flight equations with ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    initial : symrv.simulate.InitialState
        Initial state (:func:`initial_euler_state`).
    t_end : float
        Final time, s.
    t_eval : sequence of float, optional
        Output times (default: ``[0, t_end]``).
    method : str, optional
        ``solve_ivp`` method.
    rtol, atol : float, optional
        Its tolerances (``atol`` may be given per integration state, 12 values).
    atmosphere : ExponentialAtmosphere, optional
        ρ0 and H (default: the thesis's).
    stop_altitude : float, optional
        Stop where the altitude falls to this, m (None: never), as
        ``six_dof``'s option of that name; the outputs end there.
    **options
        Further ``solve_ivp`` options (e.g. ``max_step``).

    Returns
    -------
    BaselineRun
        The solution at ``t_eval``.
    """
    t_eval = np.array([0.0, t_end] if t_eval is None else t_eval, dtype=float)
    events = [_gimbal] if stop_altitude is None else [_gimbal, _ground(stop_altitude)]
    y0 = initial_euler_state(initial)
    sol = solve_ivp(
        flight_rhs(vehicle, atmosphere),
        (0.0, t_end),
        y0,
        method=method,
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
        events=events,
        **options,
    )
    y = sol.y.T
    stopped = sol.status == 1 and len(sol.t_events[0]) > 0
    message = (
        "stopped: pitch attitude at ±90° (3-2-1 Euler angles singular)"
        if stopped
        else str(sol.message)
    )
    x = _comparison_states(y, y0) if len(y) else np.empty((0, 13))
    return BaselineRun(
        t=sol.t,
        x=x,
        y=y,
        nfev=int(sol.nfev),
        success=bool(sol.success) and not stopped,
        message=message,
    )


def group_errors(x: np.ndarray, reference: np.ndarray) -> dict[str, np.ndarray]:
    """Relative error of each state group against a reference, row by row.

    ``‖x_g − ref_g‖ / ‖ref_g‖`` for the position, quaternion (the norm is
    ≈ 1: an attitude error in radians, about twice the quaternion error),
    velocity and body rates.

    Parameters
    ----------
    x, reference : numpy.ndarray
        States in the 13-state layout, shape ``(n, 13)`` or ``(13,)``.

    Returns
    -------
    dict of str to numpy.ndarray
        Group name → relative errors (one per row).
    """
    x, reference = np.atleast_2d(x), np.atleast_2d(reference)
    return {
        name: np.linalg.norm(x[:, g] - reference[:, g], axis=1)
        / np.linalg.norm(reference[:, g], axis=1)
        for name, g in GROUPS.items()
    }
