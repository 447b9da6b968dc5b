"""Verification simulator: the full nonlinear equations integrated by CasADi.

Every seed checks its theory against a six-degree-of-freedom integration;
:func:`six_dof` is that integration for any :class:`~symrv.model.Vehicle`.
The right-hand sides are the symbolic models of
:mod:`symrv.symbolic.flight` (13 states: position, attitude quaternion,
body velocity and rates) and :mod:`symrv.symbolic.six_dof`, compiled
through :mod:`symrv.numeric.bridge`; CasADi's SUNDIALS (CVODES, IDAS) or
fixed-step (``rk``, ``collocation``) integrators solve them.

Trajectory modes (``mode=``)
----------------------------
``"full"``
    Translation and rotation with attitude by quaternion, optional gravity
    on a flat or spherical non-rotating Earth (``earth=``), density from the
    altitude.
``"straight"``
    The seeds' reference entry (thesis App. B, seed 004 §V): constant
    flight-path angle, no gravity, ``ḣ = V sin γ``, ``V̇ = −C_A q'S/m``;
    the angular states ``(α, β, p, q, r)`` obey the full rigid-body
    equations along it.
``"prescribed"``
    A prescribed dynamic-pressure (and speed) history ``q'(t)``, ``V(t)``
    (seed 000's trajectory runs); angular states ``(α, β, p, q, r)``.
``"frozen"``
    Frozen ``V``, ``q'`` and roll rate ``p``; states ``(α, β, q, r)`` —
    the conditions of the quasi-steady theory: ``ṗ`` from the roll equation
    still acts on the other rates (products of inertia, a ball), it is only
    not integrated. With ``hold_roll=True`` a roll torque holds ``p``, so
    ``ṗ = 0`` in every equation (:func:`symrv.numeric.models.hold_roll`).

In the angle modes ``u = V (1 − α² − β²)^½``, ``v = Vβ``, ``w = Vα``
exactly, as in the seeds (``α = w/V``, ``β = v/V``).

A :class:`Ball` (a mass in a circular race, thesis Ch. IV) adds its angle
and rate to the ``"straight"`` and ``"frozen"`` states; the equations are
then the exact two-body ones of :mod:`symrv.symbolic.two_body`.

Integration runs in chunks of output intervals on one compiled,
time-scaled integrator (``dx/ds = T f(x, t₀ + sT)``), so that events can be
checked between chunks and located by a secant search, and so that an
integrator failure still returns everything computed before it
(:class:`IntegrationError`).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi
import numpy as np

from symrv.cache import derived
from symrv.model import MAX_SPEED, Vehicle

__all__ = [
    "ATMOSPHERES",
    "EARTH_MODELS",
    "INTEGRATORS",
    "MODES",
    "Ball",
    "InitialState",
    "IntegrationError",
    "Trajectory",
    "six_dof",
]

MODES = ("full", "straight", "prescribed", "frozen")
EARTH_MODELS = ("none", "flat", "spherical")
INTEGRATORS = ("cvodes", "idas", "rk", "collocation", "extrapolation")
ATMOSPHERES = ("us1976", "exponential")

#: Standard gravity (m/s²), the flat Earth's ``g0``.
G0 = 9.80665
#: Earth's gravitational parameter (m³/s², WGS 84).
MU_EARTH = 3.986004418e14
#: Mean Earth radius (m), the spherical Earth's altitude datum.
R_EARTH = 6.371e6
#: Highest altitude of the US 1976 table (m).
_US1976_TOP = 81000.0

#: Serialises the one-time compilation of the extrapolation library between threads.
_BUILD_LOCK = threading.Lock()

_STATE_NAMES = {
    "full": ("x", "y", "z", "e0", "e1", "e2", "e3", "u", "v", "w", "p", "q", "r"),
    "straight": ("altitude", "velocity", "alpha", "beta", "p", "q", "r"),
    "prescribed": ("alpha", "beta", "p", "q", "r"),
    "frozen": ("alpha", "beta", "q", "r"),
}


class IntegrationError(RuntimeError):
    """The integrator failed; the partial trajectory is kept.

    Attributes
    ----------
    t : float
        Last time reached, s.
    state : dict
        Integrated state at ``t`` (name → value).
    trajectory : Trajectory
        Everything computed up to ``t``.
    """

    def __init__(self, message: str, t: float, state: dict[str, float], trajectory: Trajectory):
        self.t = t
        self.state = state
        self.trajectory = trajectory
        super().__init__(message)


def _finite(owner: str, name: str, value: Any, unit: str) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(
            f"{owner}.{name} = {_short(value)}: expected a real number in {unit}"
        ) from None
    except OverflowError:  # an integer beyond the float range
        x = math.inf
    if isinstance(value, bool) or not math.isfinite(x):
        raise ValueError(
            f"{owner}.{name} = {_short(value)}: expected a finite real number in {unit}"
        )
    return x


def _short(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters (huge integers, long strings)."""
    text = repr(value) if not isinstance(value, int) or value.bit_length() < 200 else (
        f"<an integer of {len(str(abs(value)))} digits>"
    )
    return text if len(text) <= limit else text[: limit - 1] + "…"


@dataclass(frozen=True)
class InitialState:
    """Initial flight state (SI, radians).

    Parameters
    ----------
    altitude : float
        Altitude above the datum, m (≥ 0).
    velocity : float
        Air-relative speed, m/s (> 0).
    flight_path_angle : float, optional
        γ, positive climbing (re-entry: negative), rad.
    heading : float, optional
        Azimuth of the velocity from north, rad (``"full"`` mode).
    alpha, beta : float, optional
        Incidence ``w/V`` and ``v/V``; ``α² + β² < 1``.
    p, q, r : float, optional
        Body rates, rad/s.
    bank : float, optional
        Rotation of the body about the velocity vector, rad (``"full"``).
    """

    altitude: float
    velocity: float
    flight_path_angle: float = 0.0
    heading: float = 0.0
    alpha: float = 0.0
    beta: float = 0.0
    p: float = 0.0
    q: float = 0.0
    r: float = 0.0
    bank: float = 0.0

    def __post_init__(self) -> None:
        units = {"altitude": "m", "velocity": "m/s", "p": "rad/s", "q": "rad/s", "r": "rad/s"}
        for name in self.__dataclass_fields__:
            value = _finite("InitialState", name, getattr(self, name), units.get(name, "rad"))
            object.__setattr__(self, name, value)
        if self.altitude < 0:
            raise ValueError(
                f"InitialState.altitude = {self.altitude!r}: expected an altitude ≥ 0 m"
            )
        if not 0 < self.velocity <= MAX_SPEED:
            raise ValueError(
                f"InitialState.velocity = {self.velocity!r}: expected a speed > 0 and "
                f"≤ {MAX_SPEED:g} m/s"
            )
        if math.hypot(self.alpha, self.beta) >= 1:
            raise ValueError(
                f"InitialState.alpha, beta = {self.alpha!r}, {self.beta!r}: expected "
                "alpha² + beta² < 1 (alpha = w/V, beta = v/V)"
            )


@dataclass(frozen=True)
class Ball:
    """A point mass free to run in a circular race (thesis Ch. IV, Table I).

    The race is perpendicular to the body axis at station ``station``
    (body X, from the vehicle c.g., negative aft) with radius ``radius``;
    the ball's angle ``phi`` runs from +Y toward +Z.  The race resists the
    ball's motion with the tangential force ``−damping · φ̇`` (thesis 4-19).

    Parameters
    ----------
    mass : float
        Ball mass, kg (> 0, less than the vehicle's).
    station : float
        Race station from the vehicle c.g. along X, m.
    radius : float
        Race radius, m (> 0; inside the body: ≤ ``body_radius``).
    damping : float
        Viscous race damping ``h``, N·s (force per rad/s of ``φ̇``; ≥ 0).
    phi, phidot : float, optional
        Initial ball angle (rad) and rate (rad/s).
    body_radius : float or None, optional
        Body radius at the race, m (default: half the reference length).
    """

    mass: float
    station: float
    radius: float
    damping: float
    phi: float = 0.0
    phidot: float = 0.0
    body_radius: float | None = None

    def __post_init__(self) -> None:
        units = {"mass": "kg", "station": "m", "radius": "m", "damping": "N*s", "phi": "rad",
                 "phidot": "rad/s", "body_radius": "m"}
        for name, unit in units.items():
            value = getattr(self, name)
            if name == "body_radius" and value is None:
                continue
            object.__setattr__(self, name, _finite("Ball", name, value, unit))
        if self.mass <= 0:
            raise ValueError(f"Ball.mass = {self.mass!r}: expected a mass > 0 kg")
        if self.radius <= 0:
            raise ValueError(f"Ball.radius = {self.radius!r}: expected a race radius > 0 m")
        if self.damping < 0:
            raise ValueError(f"Ball.damping = {self.damping!r}: expected a damping ≥ 0 N*s")
        if self.body_radius is not None and self.body_radius <= 0:
            raise ValueError(f"Ball.body_radius = {self.body_radius!r}: expected a radius > 0 m")

    def check(self, vehicle: Vehicle) -> None:
        """Raise ValueError unless the ball fits the vehicle (mass below, race inside)."""
        if self.mass >= vehicle.mass:
            raise ValueError(
                f"Ball.mass = {self.mass!r}: expected less than the vehicle mass "
                f"{vehicle.mass!r} kg"
            )
        body = self.body_radius if self.body_radius is not None else 0.5 * vehicle.d
        if self.radius > body:
            raise ValueError(
                f"Ball.radius = {self.radius!r}: the race lies outside the body (body radius "
                f"{body:.6g} m); expected a radius ≤ {body:.6g} m"
            )

    def parameters(self) -> np.ndarray:
        """``(m_b, x_b, rho_b, h_b)`` in the order of the two-body model."""
        return np.array([self.mass, self.station, self.radius, self.damping])


@dataclass(frozen=True)
class Trajectory:
    """A simulated trajectory.

    Attributes
    ----------
    t : numpy.ndarray
        Output times, s.
    states : dict of str to numpy.ndarray
        Named histories: ``alpha`` (w/V), ``beta`` (v/V),
        ``total_alpha`` (angle between the velocity and the body axis),
        ``p``, ``q``, ``r``, ``altitude``, ``velocity``,
        ``dynamic_pressure``, ``p_cr`` (critical roll rate
        ``[−C_mα q'Sd/(I − I_X)]^½``, NaN where statically unstable),
        ``lambda`` (``p/p_cr``), ``density``; ``"full"`` mode adds the
        position, quaternion and its norm, ``flight_path_angle`` and (flat
        Earth) the Euler angles ``psi, theta, phi``.
    mode : str
        The trajectory mode.
    termination : str
        ``"t_end"``, ``"altitude"`` or ``"divergence"``.
    state_names : tuple of str
        Names of the integrated states (columns of :attr:`x`).
    x : numpy.ndarray
        Integrated states, shape ``(len(t), n)``.
    """

    t: np.ndarray
    states: dict[str, np.ndarray]
    mode: str
    termination: str
    state_names: tuple[str, ...]
    x: np.ndarray = field(repr=False)

    @property
    def final(self) -> dict[str, float]:
        """The named states at the last time."""
        return {k: float(v[-1]) for k, v in self.states.items()}

    def to_csv(self, path: str | Path) -> Path:
        """Write ``t`` and every named state as CSV (SI units), atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            Output file.

        Returns
        -------
        pathlib.Path
            The written file.
        """
        from symrv.io import atomic_write_text

        names = ["t", *self.states]
        columns = [self.t, *self.states.values()]
        lines = [",".join(names)]
        lines += [",".join(repr(float(c[i])) for c in columns) for i in range(self.t.size)]
        return atomic_write_text(path, "\n".join(lines) + "\n")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: mode, termination, final state, extremes."""
        s = self.states
        return {
            "mode": self.mode,
            "termination": self.termination,
            "t_final": float(self.t[-1]),
            "final": self.final,
            "max_total_alpha": float(np.nanmax(s["total_alpha"])),
            "p_min": float(np.nanmin(s["p"])),
            "p_max": float(np.nanmax(s["p"])),
        }

    def plot(self, path: str | Path | None = None) -> Any:
        """Plot total angle of attack, roll rate with ±p_cr, and altitude against time.

        Parameters
        ----------
        path : str or pathlib.Path, optional
            Save the figure there (PNG) as well.

        Returns
        -------
        matplotlib.figure.Figure
            The figure.
        """
        from symrv.plotting import plot_trajectory, save

        fig = plot_trajectory(self.t, self.states, title=self.mode)
        if path is not None:
            save(fig, path)
        return fig


# ---------------------------------------------------------------------------
# compiled right-hand sides
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class _Model:
    """A compiled mode: ``ode(x, theta, t)`` and ``outputs(x, theta, t)``."""

    ode: casadi.Function
    outputs: casadi.Function
    output_names: tuple[str, ...]
    n_theta: int
    compiled: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    def extrapolation(self) -> Any:
        """The compiled extrapolation integrator of :attr:`ode` (built once)."""
        with _BUILD_LOCK:
            if "extrapolation" not in self.compiled:
                from symrv.numeric.extrapolation import ExtrapolationIntegrator

                self.compiled["extrapolation"] = ExtrapolationIntegrator(self.ode, self.outputs)
        return self.compiled["extrapolation"]


def _density(h, atmosphere: str, rho_param):
    from symrv.quasi_steady import density_expression

    if atmosphere == "constant":
        return rho_param
    return density_expression(h, atmosphere)


def _critical(theta, qbar, p, V):
    """``p_cr`` and ``λ`` from the parameter vector (Iy, Iz, Ix, Cm_alpha, S, d)."""
    Ix, Iy, Iz, d, S, Cm_alpha = theta[1], theta[2], theta[3], theta[9], theta[10], theta[15]
    p_cr2 = -Cm_alpha * qbar * S * d / ((Iy + Iz) / 2 - Ix)
    p_cr = casadi.if_else(p_cr2 > 0, casadi.sqrt(casadi.fmax(p_cr2, 0)), np.nan)
    return p_cr, p / p_cr


def _outputs(names_values: Mapping[str, Any], x, theta, t) -> tuple[casadi.Function, tuple]:
    names = tuple(names_values)
    fn = casadi.Function("outputs", [x, theta, t], [casadi.vertcat(*names_values.values())])
    return fn, names


@derived("the compiled full flight model")
def _full_model(earth: str, atmosphere: str) -> _Model:
    from symrv.numeric.bridge import to_casadi
    from symrv.symbolic.flight import flight_equations

    eq = flight_equations(earth)
    f = to_casadi(
        {"xdot": eq.rhs, "h": eq.altitude},
        {"x": list(eq.state), "theta": list(eq.parameters)},
        name=f"flight_{earth}",
    )
    x = casadi.SX.sym("x", len(eq.state))
    theta = casadi.SX.sym("theta", len(eq.parameters))
    t = casadi.SX.sym("t")
    h = f(x, theta)[1]
    rho = _density(h, atmosphere, theta[11])
    th = casadi.vertcat(theta[:11], rho, theta[12:])
    xdot = f(x, th)[0]
    ode = casadi.Function("ode", [x, theta, t], [xdot], ["x", "theta", "t"], ["xdot"])

    pos, e, vel, w = x[0:3], x[3:7], x[7:10], x[10:13]
    V = casadi.norm_2(vel)
    qbar = 0.5 * rho * V**2
    p_cr, lam = _critical(theta, qbar, w[0], V)
    n2 = casadi.sumsqr(e)
    e0, e1, e2, e3 = (e[i] / casadi.sqrt(n2) for i in range(4))
    C = casadi.vertcat(
        casadi.horzcat(e0**2 + e1**2 - e2**2 - e3**2, 2 * (e1 * e2 - e0 * e3),
                       2 * (e1 * e3 + e0 * e2)),
        casadi.horzcat(2 * (e1 * e2 + e0 * e3), e0**2 - e1**2 + e2**2 - e3**2,
                       2 * (e2 * e3 - e0 * e1)),
        casadi.horzcat(2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1),
                       e0**2 - e1**2 - e2**2 + e3**2),
    )
    vE = C @ vel
    if earth == "spherical":
        gamma = casadi.asin(casadi.dot(pos, vE) / (casadi.norm_2(pos) * V))
    else:
        gamma = casadi.asin(-vE[2] / V)
    out: dict[str, Any] = {
        "alpha": vel[2] / V,
        "beta": vel[1] / V,
        "total_alpha": casadi.acos(casadi.fmin(vel[0] / V, 1)),
        "p": w[0],
        "q": w[1],
        "r": w[2],
        "altitude": h,
        "velocity": V,
        "dynamic_pressure": qbar,
        "density": rho,
        "p_cr": p_cr,
        "lambda": lam,
        "flight_path_angle": gamma,
        "x": pos[0],
        "y": pos[1],
        "z": pos[2],
        "e0": x[3],
        "e1": x[4],
        "e2": x[5],
        "e3": x[6],
        "quaternion_norm": casadi.sqrt(n2),
        "u": vel[0],
        "v": vel[1],
        "w": vel[2],
    }
    if earth != "spherical":
        out["psi"] = casadi.atan2(C[1, 0], C[0, 0])
        out["theta"] = casadi.asin(casadi.fmin(casadi.fmax(-C[2, 0], -1), 1))
        out["phi"] = casadi.atan2(C[2, 1], C[2, 2])
    fn, names = _outputs(out, x, theta, t)
    return _Model(ode, fn, names, len(eq.parameters))


def _angle_rhs(alpha, beta, p, q, r, V, rho, theta6, ball=None, held=False):
    """Full rigid-body rates in the angle state at speed ``V`` and density ``rho``.

    ``ball = (phi_b, phidot_b, m_b, x_b, rho_b, h_b)`` adds the mass in the race
    (thesis Ch. IV); the ball's ``(φ̇_b, φ̈_b)`` are then appended.  ``held``
    holds the roll rate by a roll torque (:func:`symrv.numeric.models.hold_roll`).
    """
    from symrv.numeric.models import hold_roll, six_dof_function, two_body_function

    u = V * casadi.sqrt(1 - alpha**2 - beta**2)
    v, w = V * beta, V * alpha
    th = casadi.vertcat(theta6[:11], rho, theta6[12:29])
    if ball is None:
        xdot = six_dof_function()(casadi.vertcat(u, v, w, p, q, r), th)
    else:
        phi, phidot, *ball_params = ball
        xdot = two_body_function()(
            casadi.vertcat(u, v, w, p, q, r, phi, phidot), casadi.vertcat(th, *ball_params)
        )
    if held:
        xdot = hold_roll(xdot, theta6)
    Vdot = (u * xdot[0] + v * xdot[1] + w * xdot[2]) / V
    alphadot = (xdot[2] * V - w * Vdot) / V**2
    betadot = (xdot[1] * V - v * Vdot) / V**2
    rates = (alphadot, betadot, xdot[3], xdot[4], xdot[5])
    return rates if ball is None else (*rates, xdot[6], xdot[7])


def _angle_outputs(alpha, beta, p, q, r, h, V, rho, theta):
    qbar = 0.5 * rho * V**2
    p_cr, lam = _critical(theta, qbar, p, V)
    return {
        "alpha": alpha,
        "beta": beta,
        "total_alpha": casadi.asin(casadi.fmin(casadi.sqrt(alpha**2 + beta**2), 1)),
        "p": p,
        "q": q,
        "r": r,
        "altitude": h,
        "velocity": V,
        "dynamic_pressure": qbar,
        "density": rho,
        "p_cr": p_cr,
        "lambda": lam,
    }


@derived("the compiled straight-entry model")
def _straight_model(atmosphere: str, ball: bool = False) -> _Model:
    # theta = vehicle parameters (29) + flight-path angle gamma [+ m_b, x_b, rho_b, h_b]
    nx, nth = (9, 34) if ball else (7, 30)
    x = casadi.SX.sym("x", nx)
    theta = casadi.SX.sym("theta", nth)
    t = casadi.SX.sym("t")
    h, V, alpha, beta, p, q, r = (x[i] for i in range(7))
    rho = _density(h, atmosphere, theta[11])
    gamma, CA, m, S = theta[29], theta[12], theta[0], theta[10]
    extra = (x[7], x[8], *(theta[30 + i] for i in range(4))) if ball else None
    rates = _angle_rhs(alpha, beta, p, q, r, V, rho, theta, extra)
    Vdot = -CA * 0.5 * rho * V**2 * S / m
    xdot = casadi.vertcat(V * casadi.sin(gamma), Vdot, *rates)
    ode = casadi.Function("ode", [x, theta, t], [xdot], ["x", "theta", "t"], ["xdot"])
    out = _angle_outputs(alpha, beta, p, q, r, h, V, rho, theta)
    if ball:
        out.update(phi_b=x[7], phidot_b=x[8])
    fn, names = _outputs(out, x, theta, t)
    return _Model(ode, fn, names, nth)


@derived("the compiled frozen-condition model")
def _frozen_model(ball: bool = False, held: bool = False) -> _Model:
    # theta = vehicle parameters with rho (29) + V, p, altitude [+ m_b, x_b, rho_b, h_b]
    nx, nth = (6, 36) if ball else (4, 32)
    x = casadi.SX.sym("x", nx)
    theta = casadi.SX.sym("theta", nth)
    t = casadi.SX.sym("t")
    alpha, beta, q, r = (x[i] for i in range(4))
    V, p, h, rho = theta[29], theta[30], theta[31], theta[11]
    extra = (x[4], x[5], *(theta[32 + i] for i in range(4))) if ball else None
    rates = _angle_rhs(alpha, beta, p, q, r, V, rho, theta, extra, held=held)
    xdot = casadi.vertcat(rates[0], rates[1], rates[3], rates[4], *rates[5:])
    ode = casadi.Function("ode", [x, theta, t], [xdot], ["x", "theta", "t"], ["xdot"])
    out = _angle_outputs(alpha, beta, p, q, r, h, V, rho, theta)
    if ball:
        out.update(phi_b=x[4], phidot_b=x[5])
    fn, names = _outputs(out, x, theta, t)
    return _Model(ode, fn, names, nth)


def _prescribed_model(t_table: np.ndarray, qbar_table: np.ndarray, V_table: np.ndarray) -> _Model:
    x = casadi.SX.sym("x", 5)
    theta = casadi.SX.sym("theta", 29)
    t = casadi.SX.sym("t")
    alpha, beta, p, q, r = (x[i] for i in range(5))
    qbar_of_t = casadi.interpolant("qbar_t", "linear", [t_table], qbar_table)
    V_of_t = casadi.interpolant("V_t", "linear", [t_table], V_table)
    V = V_of_t(t)
    rho = 2 * qbar_of_t(t) / V**2
    rates = _angle_rhs(alpha, beta, p, q, r, V, rho, theta)
    xdot = casadi.vertcat(*rates)
    ode = casadi.Function("ode", [x, theta, t], [xdot], ["x", "theta", "t"], ["xdot"])
    out = _angle_outputs(alpha, beta, p, q, r, casadi.SX(np.nan), V, rho, theta)
    fn, names = _outputs(out, x, theta, t)
    return _Model(ode, fn, names, 29)


# ---------------------------------------------------------------------------
# initial states
# ---------------------------------------------------------------------------


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def body_velocity(initial: InitialState) -> np.ndarray:
    """Body-axis velocity ``(u, v, w)`` of an initial state (``α = w/V``, ``β = v/V``).

    Parameters
    ----------
    initial : InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        ``V ((1 − α² − β²)^½, β, α)``.
    """
    a, b, V = initial.alpha, initial.beta, initial.velocity
    return V * np.array([math.sqrt(1 - a * a - b * b), b, a])


def body_to_ned(initial: InitialState) -> np.ndarray:
    """Rotation matrix body → local north-east-down axes of an initial state.

    The wind axes are the velocity direction ``(χ, γ)`` banked by ``bank``
    (yaw–pitch–roll ``R_z(χ) R_y(γ) R_x(bank)``); the body axes are turned
    from them by the aerodynamic angles ``atan2(w, u)`` and ``asin(v/V)``.

    Parameters
    ----------
    initial : InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        3×3 matrix ``C`` with ``v_NED = C v_b``.
    """
    u, v, w = body_velocity(initial)
    V = initial.velocity
    a, b = math.atan2(w, u), math.asin(v / V)
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    wind_to_body = np.array(
        [[ca * cb, -ca * sb, -sa], [sb, cb, 0.0], [sa * cb, -sa * sb, ca]]
    )
    wind_to_ned = _rz(initial.heading) @ _ry(initial.flight_path_angle) @ _rx(initial.bank)
    return wind_to_ned @ wind_to_body.T


def quaternion_from_matrix(C: np.ndarray) -> np.ndarray:
    """Unit quaternion (scalar first, ``e0 ≥ 0``) of a rotation matrix (Shepperd's method).

    Parameters
    ----------
    C : numpy.ndarray
        3×3 rotation matrix.

    Returns
    -------
    numpy.ndarray
        ``(e0, e1, e2, e3)``.
    """
    tr = np.trace(C)
    cands = np.array([tr, C[0, 0], C[1, 1], C[2, 2]])
    k = int(np.argmax(cands))
    if k == 0:
        e0 = 0.5 * math.sqrt(1 + tr)
        e = [e0, (C[2, 1] - C[1, 2]) / (4 * e0), (C[0, 2] - C[2, 0]) / (4 * e0),
             (C[1, 0] - C[0, 1]) / (4 * e0)]
    elif k == 1:
        e1 = 0.5 * math.sqrt(1 + 2 * C[0, 0] - tr)
        e = [(C[2, 1] - C[1, 2]) / (4 * e1), e1, (C[0, 1] + C[1, 0]) / (4 * e1),
             (C[0, 2] + C[2, 0]) / (4 * e1)]
    elif k == 2:
        e2 = 0.5 * math.sqrt(1 + 2 * C[1, 1] - tr)
        e = [(C[0, 2] - C[2, 0]) / (4 * e2), (C[0, 1] + C[1, 0]) / (4 * e2), e2,
             (C[1, 2] + C[2, 1]) / (4 * e2)]
    else:
        e3 = 0.5 * math.sqrt(1 + 2 * C[2, 2] - tr)
        e = [(C[1, 0] - C[0, 1]) / (4 * e3), (C[0, 2] + C[2, 0]) / (4 * e3),
             (C[1, 2] + C[2, 1]) / (4 * e3), e3]
    e = np.array(e)
    return e if e[0] >= 0 else -e


#: Earth-centred axes of the local NED frame at the initial point (equator, lon 0).
_NED_TO_ECI = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


def _full_initial(initial: InitialState, earth: str) -> np.ndarray:
    C = body_to_ned(initial)
    if earth == "spherical":
        pos = np.array([R_EARTH + initial.altitude, 0.0, 0.0])
        C = _NED_TO_ECI @ C
    else:
        pos = np.array([0.0, 0.0, -initial.altitude])
    return np.concatenate(
        [pos, quaternion_from_matrix(C), body_velocity(initial), [initial.p, initial.q, initial.r]]
    )


# ---------------------------------------------------------------------------
# integration driver
# ---------------------------------------------------------------------------


def _solver_options(integrator: str, method: str, rtol: float, atol: float,
                    steps_per_output: int, extra: Mapping[str, Any] | None,
                    max_steps: int = 10**7) -> dict[str, Any]:
    if integrator == "extrapolation":
        return {"max_steps": int(max_steps), **(extra or {})}
    if integrator in ("cvodes", "idas"):
        # SUNDIALS' own messages ("At t = …, mxstep steps taken …") would go to stdout,
        # into a --json document: a failure is reported once, as an IntegrationError
        opts: dict[str, Any] = {"abstol": atol, "reltol": rtol, "max_num_steps": int(max_steps),
                                "disable_internal_warnings": True}
        if integrator == "cvodes":
            if method == "adams":
                opts["linear_multistep_method"] = "adams"
                opts["nonlinear_solver_iteration"] = "functional"
            else:
                opts["linear_multistep_method"] = "bdf"
                opts["nonlinear_solver_iteration"] = "newton"
    else:
        # a diverging fixed-step run is reported once, as an IntegrationError, not by a
        # CasADi warning from every step
        opts = {"number_of_finite_elements": int(steps_per_output), "show_eval_warnings": False}
        if integrator == "collocation":
            opts["interpolation_order"] = 4
            # the residuals carry the states' units (positions ~1e5 m): an absolute 1e-12
            # cannot be met in double precision, 1e-8 is met after one more Newton step
            opts["rootfinder"] = "newton"
            opts["rootfinder_options"] = {"abstol": 1e-8, "max_iter": 50}
    opts.update(extra or {})
    return opts


class _StepError(RuntimeError):
    """An integration call that stopped early, with what it completed."""

    def __init__(self, message: str, block: np.ndarray, t: float, x: np.ndarray) -> None:
        super().__init__(message)
        self.block = block
        self.t = t
        self.x = x


class _Stepper:
    """Integrate chunks of equal output intervals with one compiled integrator.

    CasADi integrators are built once per chunk length on the time-scaled
    equation ``dx/ds = T f(x, θ, t₀ + sT)``, ``s ∈ [0, 1]``; the compiled
    extrapolation integrator takes the output times directly.
    """

    def __init__(self, model: _Model, integrator: str, opts: dict[str, Any],
                 rtol: float, atol: float) -> None:
        self._integrator = integrator
        self._rtol, self._atol = rtol, atol
        self._cache: dict[int, casadi.Function] = {}
        self._h = 0.0
        self.last_steps = 0  # steps of the last run() (adaptive integrators)
        if integrator == "extrapolation":
            self._compiled = model.extrapolation()
            self._max_steps = int(opts.get("max_steps", 10**7))
            return
        n = model.ode.size1_in(0)
        self._x = casadi.SX.sym("x", n)
        self._par = casadi.SX.sym("par", model.n_theta + 2)
        s = casadi.SX.sym("s")
        th, t0, T = self._par[: model.n_theta], self._par[model.n_theta], self._par[-1]
        self._ode = T * model.ode(self._x, th, t0 + s * T)
        self._s = s
        self._opts = opts

    def function(self, k: int) -> casadi.Function:
        """The CasADi integrator with ``k`` equal output intervals over ``s ∈ [0, 1]``."""
        if k not in self._cache:
            dae = {"x": self._x, "p": self._par, "t": self._s, "ode": self._ode}
            grid = np.linspace(0.0, 1.0, k + 1)[1:]
            opts = dict(self._opts)
            if "number_of_finite_elements" in opts:  # CasADi counts them over the whole call
                opts["number_of_finite_elements"] *= k
            self._cache[k] = casadi.integrator(
                f"six_dof_{k}", self._integrator, dae, 0.0, grid, opts
            )
        return self._cache[k]

    def run(self, x0: np.ndarray, theta: np.ndarray, t0: float, dt: float, k: int) -> np.ndarray:
        """States at ``t0 + dt, …, t0 + k dt`` (rows); :class:`_StepError` if it stops early."""
        if self._integrator == "extrapolation":
            t_out = t0 + dt * np.arange(1, k + 1)
            res = self._compiled.integrate(x0, theta, t0, t_out, rtol=self._rtol,
                                           atol=self._atol, h0=self._h,
                                           max_steps=self._max_steps)
            self.last_steps = int(res.steps)
            if res.status:
                raise _StepError(res.message, res.x, res.t_reached, res.x_reached)
            return res.x
        f = self.function(k)
        try:
            out = f(x0=x0, p=np.concatenate([theta, [t0, k * dt]]))["xf"]
        finally:
            self.last_steps = int(f.stats().get("nsteps", 0))
        return np.array(out).T


def _locate(stepper: _Stepper, g: Callable[[np.ndarray], float], x0: np.ndarray,
            theta: np.ndarray, t0: float, dt: float) -> tuple[float, np.ndarray]:
    """Time in ``(t0, t0 + dt]`` where ``g`` crosses zero (Illinois secant)."""
    a, ga = 0.0, g(x0)
    b = dt
    xb = stepper.run(x0, theta, t0, dt, 1)[0]
    gb = g(xb)
    side = 0
    for _ in range(60):
        c = b - gb * (b - a) / (gb - ga)
        if not a < c < b:
            c = 0.5 * (a + b)
        xc = stepper.run(x0, theta, t0, c, 1)[0]
        gc = g(xc)
        if gc * gb < 0:
            a, ga = b, gb
            side = 0
        else:
            ga = ga / 2 if side == 1 else ga
            side = 1
        b, gb, xb = c, gc, xc
        if abs(gb) < 1e-12 * (1 + abs(ga)) or abs(b - a) < 1e-12 * (1 + abs(t0)):
            break
    return t0 + b, xb


#: Most output times of one run (13 states: about 100 MB of output).
MAX_N_OUT = 1_000_000

#: Default work limit of one adaptive integrator call (:func:`six_dof` ``max_steps``).
MAX_STEPS = 200_000


def _check_positive(name: str, value: Any) -> float:
    x = _finite("six_dof", name, value, "")
    if x <= 0:
        raise ValueError(f"six_dof: {name} = {value!r}: expected a number > 0")
    return x


def six_dof(
    vehicle: Vehicle,
    initial: InitialState,
    t_end: float,
    *,
    mode: str = "full",
    atmosphere: str | float = "us1976",
    earth: str = "flat",
    integrator: str = "cvodes",
    method: str = "adams",
    rtol: float = 1e-10,
    atol: float = 1e-10,
    n_out: int = 1001,
    chunk: int = 100,
    steps_per_output: int = 20,
    stop_altitude: float | None = 0.0,
    max_total_alpha: float | None = math.radians(80.0),
    dynamic_pressure: tuple[Sequence[float], Sequence[float]] | None = None,
    velocity_history: Sequence[float] | None = None,
    quaternion_gain: float = 1.0,
    ball: Ball | None = None,
    hold_roll: bool = False,
    integrator_options: Mapping[str, Any] | None = None,
    max_steps: int = MAX_STEPS,
) -> Trajectory:
    """Integrate the full nonlinear rigid-body equations of a vehicle.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (full inertia tensor, c.g. offset, all ``Aero`` terms).
    initial : InitialState
        Initial state.  ``"straight"`` keeps ``flight_path_angle`` constant;
        ``"frozen"`` holds ``velocity``, ``p`` and the density at
        ``altitude``; ``"prescribed"`` uses only the angles and rates.
    t_end : float
        Final time, s (> 0).
    mode : str, optional
        ``"full"`` (default), ``"straight"``, ``"prescribed"`` or
        ``"frozen"`` (module docstring).
    atmosphere : str or float, optional
        ``"us1976"`` (default, 0–81 km), ``"exponential"`` (the thesis's
        ρ0 exp(−h/H)) or a constant density in kg/m³ (0 for vacuum).
    earth : str, optional
        ``"flat"`` (uniform gravity, default), ``"spherical"`` (inverse
        square, non-rotating) or ``"none"`` (no gravity); ``"full"`` only.
    integrator : str, optional
        ``"cvodes"`` (default), ``"idas"``, ``"rk"`` or ``"collocation"``.
    method : str, optional
        CVODES multistep method: ``"adams"`` (default; functional iteration,
        suits the non-stiff oscillatory motion) or ``"bdf"`` (Newton).
    rtol, atol : float, optional
        Relative and absolute tolerances of the variable-step integrators.
    n_out : int, optional
        Number of equally spaced output times over ``[0, t_end]``.
    chunk : int, optional
        Output intervals per integrator call (events are checked between
        calls).
    steps_per_output : int, optional
        Steps per output interval of ``"rk"`` and ``"collocation"``.
    stop_altitude : float or None, optional
        Stop when the altitude falls to this value, m (``"full"`` and
        ``"straight"``; ``None``: never).
    max_total_alpha : float or None, optional
        Stop when the total angle of attack exceeds this bound, rad
        (divergence; default 80°, where the linear aerodynamics is long
        meaningless).
    dynamic_pressure : (times, values), optional
        ``"prescribed"`` mode: the history ``q'(t)`` (s, Pa), linearly
        interpolated.
    velocity_history : sequence of float, optional
        ``"prescribed"`` mode: ``V`` at the same times (default: constant
        ``initial.velocity``).
    quaternion_gain : float, optional
        Norm-control gain ``k_q`` (1/s) of the quaternion equation.
    ball : Ball, optional
        A mass in a circular race (thesis Ch. IV): its angle and rate join
        the state (``phi_b``, ``phidot_b``); modes ``"straight"`` (the
        thesis's App. B trajectory) and ``"frozen"``.
    hold_roll : bool, optional
        ``"frozen"`` mode only: hold the roll rate by a roll torque, so that
        ``ṗ = 0`` acts on every equation (the quasi-steady condition of the
        thesis's Eq. 4-24); needs a positive density. Default: ``ṗ`` from
        the roll equation acts on the other rates, ``p`` is not integrated.
    integrator_options : mapping, optional
        Extra CasADi integrator options.
    max_steps : int, optional
        Work limit of the adaptive integrators (``"cvodes"``, ``"idas"``,
        ``"extrapolation"``): the most steps the whole run may take (and one
        integrator call). The README's 40 s entry takes about 8,000 at the
        default tolerances; an absurd input (a rate of 10⁷ rad/s) then fails
        within seconds with :class:`IntegrationError` instead of running for
        minutes.

    Returns
    -------
    Trajectory
        The integrated trajectory.

    Raises
    ------
    ValueError
        For an invalid argument, before any integration.
    IntegrationError
        If the integrator fails; it carries the time, state and partial
        trajectory reached.
    """
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"six_dof: vehicle must be a symrv.Vehicle, got {type(vehicle).__name__}")
    if not isinstance(initial, InitialState):
        raise TypeError(
            f"six_dof: initial must be a symrv.simulate.InitialState, got {type(initial).__name__}"
        )
    for name, value, valid in (
        ("mode", mode, MODES),
        ("earth", earth, EARTH_MODELS),
        ("integrator", integrator, INTEGRATORS),
        ("method", method, ("adams", "bdf")),
    ):
        if value not in valid:
            raise ValueError(f"six_dof: {name} = {value!r}: expected one of {', '.join(valid)}")
    t_end = _check_positive("t_end", t_end)
    rtol = _check_positive("rtol", rtol)
    atol = _check_positive("atol", atol)
    k_q = _check_positive("quaternion_gain", quaternion_gain)
    for name, value in (("n_out", n_out), ("chunk", chunk), ("steps_per_output", steps_per_output),
                        ("max_steps", max_steps)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
            raise ValueError(f"six_dof: {name} = {value!r}: expected a positive integer")
    if not 2 <= n_out <= MAX_N_OUT:
        raise ValueError(
            f"six_dof: n_out = {_short(n_out)}: expected from 2 to {MAX_N_OUT:_} output times"
        )
    if max_total_alpha is not None:
        max_total_alpha = _check_positive("max_total_alpha", max_total_alpha)
    if stop_altitude is not None:
        stop_altitude = _finite("six_dof", "stop_altitude", stop_altitude, "m")

    if isinstance(atmosphere, str):
        if atmosphere not in ATMOSPHERES:
            raise ValueError(
                f"six_dof: atmosphere = {atmosphere!r}: expected one of "
                f"{', '.join(ATMOSPHERES)} or a constant density in kg/m³"
            )
        if atmosphere == "us1976" and initial.altitude > _US1976_TOP and mode != "prescribed":
            raise ValueError(
                f"InitialState.altitude = {initial.altitude!r}: the us1976 atmosphere ends at "
                f"{_US1976_TOP:.0f} m; use atmosphere='exponential' above it"
            )
        atm_key, rho_value = atmosphere, 1.0
    else:
        rho_value = _finite("six_dof", "atmosphere", atmosphere, "kg/m³")
        if rho_value < 0:
            raise ValueError(f"six_dof: atmosphere = {atmosphere!r}: expected a density ≥ 0 kg/m³")
        atm_key = "constant"

    if not isinstance(hold_roll, bool):
        raise TypeError(f"six_dof: hold_roll = {hold_roll!r}: expected True or False")
    if hold_roll and mode != "frozen":
        raise ValueError(f"six_dof: hold_roll=True with mode = {mode!r}: expected mode 'frozen'")
    if hold_roll and atm_key == "constant" and rho_value <= 0:
        raise ValueError(
            f"six_dof: hold_roll=True with atmosphere = {atmosphere!r}: the holding torque is "
            "found from the aerodynamic roll response, expected a density > 0 kg/m³"
        )

    if ball is not None:
        if not isinstance(ball, Ball):
            raise TypeError(
                f"six_dof: ball must be a symrv.simulate.Ball, got {type(ball).__name__}"
            )
        if mode not in ("straight", "frozen"):
            raise ValueError(
                f"six_dof: mode = {mode!r} with a ball: expected 'straight' or 'frozen' (the "
                "thesis's two-body model has no gravity)"
            )
        ball.check(vehicle)

    from symrv.numeric.models import parameter_vector

    theta6 = parameter_vector(vehicle, rho_value)
    with_ball = ball is not None
    ball_theta = ball.parameters() if with_ball else np.zeros(0)
    ball_x0 = np.array([ball.phi, ball.phidot]) if with_ball else np.zeros(0)
    if mode == "full":
        model = _full_model(earth, atm_key)
        constants = {"spherical": [MU_EARTH, R_EARTH], "flat": [G0], "none": []}[earth]
        theta = np.concatenate([theta6, constants, [k_q]])
        x0 = _full_initial(initial, earth)
    elif mode == "straight":
        model = _straight_model(atm_key, with_ball)
        theta = np.concatenate([theta6, [initial.flight_path_angle], ball_theta])
        i = initial
        x0 = np.array([i.altitude, i.velocity, i.alpha, i.beta, i.p, i.q, i.r, *ball_x0])
    elif mode == "frozen":
        if atm_key != "constant":
            from symrv.atmosphere import density

            theta6[11] = float(density(initial.altitude, atm_key))
        model = _frozen_model(with_ball, hold_roll)
        theta = np.concatenate([theta6, [initial.velocity, initial.p, initial.altitude],
                                ball_theta])
        x0 = np.array([initial.alpha, initial.beta, initial.q, initial.r, *ball_x0])
    else:
        model = _prescribed_model(*_prescribed_tables(dynamic_pressure, velocity_history,
                                                      initial.velocity, t_end))
        theta = theta6
        x0 = np.array([initial.alpha, initial.beta, initial.p, initial.q, initial.r])
    if mode != "prescribed" and dynamic_pressure is not None:
        raise ValueError("six_dof: dynamic_pressure is only used with mode='prescribed'")

    opts = _solver_options(integrator, method, rtol, atol, steps_per_output, integrator_options,
                           max_steps)
    # CasADi integrators are built once per model, options and thread (a CasADi
    # integrator must not be evaluated by two threads at once); the compiled
    # extrapolation integrator is reentrant and shared.
    owner = None if integrator == "extrapolation" else threading.get_ident()
    key = ("stepper", integrator, repr(sorted(opts.items())), rtol, atol, owner)
    if key not in model.compiled:
        model.compiled[key] = _Stepper(model, integrator, opts, rtol, atol)
    stepper = model.compiled[key]
    out_names = model.output_names
    i_alpha_t = out_names.index("total_alpha")
    i_h = out_names.index("altitude")

    compiled = model.extrapolation() if integrator == "extrapolation" else None

    def outputs(xs: np.ndarray, ts: np.ndarray) -> np.ndarray:
        if compiled is not None:
            return compiled.outputs(xs, theta, ts)
        return np.array(model.outputs.map(len(ts))(xs.T, theta, ts)).T

    def events(row: np.ndarray) -> list[tuple[str, float]]:
        g = []
        if stop_altitude is not None and mode in ("full", "straight"):
            g.append(("altitude", row[i_h] - stop_altitude))
        if max_total_alpha is not None:
            g.append(("divergence", max_total_alpha - row[i_alpha_t]))
        return g

    t_grid = np.linspace(0.0, t_end, n_out)
    dt = t_grid[1] - t_grid[0]
    xs = [x0[None, :]]
    ts = [t_grid[:1]]
    termination = "t_end"
    for name, value in events(outputs(x0[None, :], t_grid[:1])[0]):
        if value <= 0:
            raise ValueError(f"six_dof: the initial state already meets the {name} stop event")
    i0 = 0
    steps = 0
    while i0 < n_out - 1:
        k = min(chunk, n_out - 1 - i0)
        x_start = xs[-1][-1]
        t_block = t_grid[i0 + 1: i0 + 1 + k]
        failure = None
        try:
            block = stepper.run(x_start, theta, t_grid[i0], dt, k)
        except _StepError as exc:
            block, failure = exc.block, (str(exc), exc.t, exc.x, exc)
        except RuntimeError as exc:
            if _too_much_work(exc):  # no interval-by-interval rerun: it would take as long
                block = np.zeros((0, x_start.size))
                failure = (f"more than max_steps = {max_steps} integrator steps in one call "
                           "(the motion is too fast for the tolerances; raise max_steps if "
                           "intended)", float(t_grid[i0]), x_start, exc)
            else:
                block, failure = _rerun_to_failure(exc, stepper, theta, x_start, t_grid, i0,
                                                   k, dt)
        steps += stepper.last_steps
        if failure is None and steps > max_steps:
            failure = (f"more than max_steps = {max_steps} integrator steps by "
                       f"t = {t_block[-1]:.9g} s (the motion is too fast for the tolerances; "
                       "raise max_steps if intended)", float(t_block[-1]), block[-1], None)
        t_block = t_block[: block.shape[0]]
        y = outputs(block, t_block) if block.shape[0] else np.zeros((0, len(out_names)))
        # the state and the stop-event values must stay finite (other outputs, such as λ in
        # vacuum or p_cr of a statically unstable body, may legitimately be NaN or inf)
        finite = np.all(np.isfinite(block), axis=1)
        for row, yj in enumerate(y):
            finite[row] &= all(np.isfinite(value) for _, value in events(yj))
        if not finite.all():  # diverged: a NaN or inf is no stop event, it is a failure
            j = int(np.argmin(finite))
            t_bad = float(t_block[j])
            block, t_block, y = block[:j], t_block[:j], y[:j]
            x_last = block[-1] if j else x_start
            failure = (f"the state became non-finite (NaN or inf) by t = {t_bad:.9g} s: the "
                       "integration diverged (for 'rk' and 'collocation', more steps_per_output)",
                       float(t_block[-1]) if j else float(t_grid[i0]), x_last, None)
        hit = None
        for j in range(block.shape[0]):
            for name, value in events(y[j]):
                if value <= 0:
                    hit = (j, name)
                    break
            if hit:
                break
        if hit is None:
            xs.append(block)
            ts.append(t_block)
            if failure is not None:
                message, t_fail, x_fail, exc = failure
                t_done = ts[-1][-1] if ts[-1].size else t_grid[i0]
                if t_fail > t_done:
                    xs.append(x_fail[None, :])
                    ts.append(np.array([t_fail]))
                _raise_failure(message, t_fail, x_fail, model, theta, xs, ts, mode, outputs, exc)
            i0 += k
            continue
        j, name = hit
        xs.append(block[:j])
        ts.append(t_block[:j])
        x_prev = block[j - 1] if j else x_start
        t_prev = t_block[j - 1] if j else t_grid[i0]
        idx = [n for n, _ in events(y[j])].index(name)

        def g(x: np.ndarray, idx: int = idx, t_prev: float = t_prev) -> float:
            return events(outputs(x[None, :], np.array([t_prev]))[0])[idx][1]

        t_ev, x_ev = _locate(stepper, g, x_prev, theta, t_prev, dt)
        xs.append(x_ev[None, :])
        ts.append(np.array([t_ev]))
        termination = name
        break
    X = np.vstack(xs)
    T = np.concatenate(ts)
    return _trajectory(T, X, model, theta, mode, termination, outputs, with_ball)


def _state_names(mode: str, ball: bool) -> tuple[str, ...]:
    return _STATE_NAMES[mode] + (("phi_b", "phidot_b") if ball else ())


def _trajectory(T, X, model, theta, mode, termination, outputs, ball=False) -> Trajectory:
    Y = outputs(X, T)
    states = {name: Y[:, i] for i, name in enumerate(model.output_names)}
    if mode == "frozen":
        states["p"] = np.full(T.size, theta[30])
    return Trajectory(
        t=T, states=states, mode=mode, termination=termination,
        state_names=_state_names(mode, ball), x=X,
    )


def _too_much_work(exc: BaseException) -> bool:
    """Whether a CasADi integrator error is SUNDIALS' step limit (``CV_TOO_MUCH_WORK``)."""
    text = str(exc)
    return "TOO_MUCH_WORK" in text or "mxstep" in text


def _failure_text(exc: BaseException) -> str:
    """The informative line of a CasADi integrator error (its return flag, not a file path)."""
    lines = [line.strip() for line in str(exc).strip().splitlines() if line.strip()]
    for line in reversed(lines):
        if any(code in line for code in ("CV_", "IDA_", "KIN_", "mxstep", "flag")):
            return line
    return lines[-1] if lines else type(exc).__name__


def _rerun_to_failure(exc, stepper, theta, x_start, t_grid, i0, k, dt):
    """Re-run a failed chunk interval by interval: the outputs completed, and the failure."""
    x = x_start
    t_last = t_grid[i0]
    rows = []
    for j in range(k):
        try:
            x_new = stepper.run(x, theta, t_grid[i0 + j], dt, 1)[0]
        except RuntimeError:
            break
        if not np.all(np.isfinite(x_new)):
            break
        x = x_new
        t_last = t_grid[i0 + j + 1]
        rows.append(x)
    message = _failure_text(exc)
    block = np.array(rows).reshape(len(rows), x_start.size)
    return block, (message, t_last, x, exc)


def _raise_failure(message, t_last, x, model, theta, xs, ts, mode, outputs, exc) -> None:
    ball = len(x) > len(_STATE_NAMES[mode])
    traj = _trajectory(np.concatenate(ts), np.vstack(xs), model, theta, mode, "failure", outputs,
                       ball)
    state = dict(zip(_state_names(mode, ball), map(float, x), strict=True))
    shown = ", ".join(f"{n}={v:.6g}" for n, v in state.items())
    raise IntegrationError(
        f"six_dof: the integrator failed at t = {t_last:.9g} s (state {shown}): {message}",
        t_last, state, traj,
    ) from exc


def _prescribed_tables(dynamic_pressure, velocity_history, velocity: float, t_end: float):
    if dynamic_pressure is None:
        raise ValueError("six_dof: mode='prescribed' needs dynamic_pressure=(times, values)")
    t_tab = np.asarray(dynamic_pressure[0], dtype=float)
    q_tab = np.asarray(dynamic_pressure[1], dtype=float)
    if t_tab.ndim != 1 or t_tab.size < 2 or q_tab.shape != t_tab.shape:
        raise ValueError(
            "six_dof: dynamic_pressure = (times, values): expected two 1-D arrays of the "
            f"same length ≥ 2, got shapes {t_tab.shape} and {q_tab.shape}"
        )
    if not (np.all(np.isfinite(t_tab)) and np.all(np.isfinite(q_tab))):
        raise ValueError("six_dof: dynamic_pressure contains a non-finite value")
    if np.any(np.diff(t_tab) <= 0):
        raise ValueError("six_dof: dynamic_pressure times must increase strictly")
    if np.any(q_tab < 0):
        raise ValueError("six_dof: dynamic_pressure values must be ≥ 0 Pa")
    if t_tab[0] > 0 or t_tab[-1] < t_end:
        raise ValueError(
            f"six_dof: dynamic_pressure covers [{t_tab[0]}, {t_tab[-1]}] s, expected it to "
            f"cover [0, t_end = {t_end}] s"
        )
    if velocity_history is None:
        V_tab = np.full(t_tab.shape, velocity)
    else:
        V_tab = np.asarray(velocity_history, dtype=float)
        if V_tab.shape != t_tab.shape or not np.all(np.isfinite(V_tab)) or np.any(V_tab <= 0):
            raise ValueError(
                "six_dof: velocity_history: expected finite speeds > 0 m/s at the times of "
                "dynamic_pressure"
            )
    return t_tab, q_tab, V_tab
