"""The inputs of a simulation: initial state, ball, and the validation of numbers.

:class:`InitialState` (altitude, speed, flight path, incidence, rates) and
:class:`Ball` (a mass in a circular race, thesis Ch. IV) check their
fields on construction; :func:`body_velocity`, :func:`body_to_ned` and
:func:`quaternion_from_matrix` turn an initial state into body-axis
velocity and attitude. Every number is checked by :func:`symrv.model.real_value`,
the data model's own check, so the simulator takes what the model takes (SI
numbers, unit strings, pint quantities) and words its errors alike.
"""

from __future__ import annotations

__all__ = [
    "Ball",
    "InitialState",
    "body_to_ned",
    "body_velocity",
    "quaternion_from_matrix",
]

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from symrv.model import MAX_SPEED, Vehicle, echo, real_value
from symrv.parameters import BALL


def _short(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters (:func:`symrv.model.echo`)."""
    return echo(value, limit)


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
        Angle of attack ``α = atan2(w, u)`` and sideslip angle
        ``β = asin(v/V)``, rad, each within ±90° (the body-axis velocity is
        ``V (cos α cos β, sin β, sin α cos β)``, :func:`body_velocity`).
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
            value = real_value("InitialState", name, getattr(self, name), units.get(name, "rad"))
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
        for name in ("alpha", "beta"):
            if not abs(getattr(self, name)) < 0.5 * math.pi:
                raise ValueError(
                    f"InitialState.{name} = {getattr(self, name)!r}: expected an angle "
                    "between -90 deg and 90 deg (-pi/2 and pi/2 rad)"
                )

    @property
    def incidence(self) -> tuple[float, float]:
        """``(w/V, v/V) = (sin α cos β, sin β)``: the incidence state of the angle modes.

        Examples
        --------
        >>> import math
        >>> w_V, v_V = InitialState(30e3, 5e3, alpha=math.radians(10)).incidence
        >>> round(math.degrees(math.asin(w_V)), 9), v_V
        (10.0, 0.0)
        """
        return math.sin(self.alpha) * math.cos(self.beta), math.sin(self.beta)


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
        units = {
            "mass": "kg",
            "station": "m",
            "radius": "m",
            "damping": "N*s",
            "phi": "rad",
            "phidot": "rad/s",
            "body_radius": "m",
        }
        for name, unit in units.items():
            value = getattr(self, name)
            if name == "body_radius" and value is None:
                continue
            object.__setattr__(self, name, real_value("Ball", name, value, unit))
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

    def parameter_values(self) -> dict[str, float]:
        """The ball's parameters by name (:data:`symrv.parameters.BALL`)."""
        return {"m_b": self.mass, "x_b": self.station, "rho_b": self.radius, "h_b": self.damping}

    def parameters(self) -> np.ndarray:
        """``(m_b, x_b, rho_b, h_b)``: the :data:`symrv.parameters.BALL` vector."""
        return BALL.vector(self.parameter_values())


# ---------------------------------------------------------------------------
# attitude and body velocity of an initial state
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
    """Body-axis velocity ``(u, v, w)`` of an initial state from its angles ``α``, ``β``.

    Parameters
    ----------
    initial : InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        ``V (cos α cos β, sin β, sin α cos β)``.
    """
    a, b, V = initial.alpha, initial.beta, initial.velocity
    return V * np.array([math.cos(a) * math.cos(b), math.sin(b), math.sin(a) * math.cos(b)])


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
    a, b = initial.alpha, initial.beta
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    wind_to_body = np.array([[ca * cb, -ca * sb, -sa], [sb, cb, 0.0], [sa * cb, -sa * sb, ca]])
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
        e = [
            e0,
            (C[2, 1] - C[1, 2]) / (4 * e0),
            (C[0, 2] - C[2, 0]) / (4 * e0),
            (C[1, 0] - C[0, 1]) / (4 * e0),
        ]
    elif k == 1:
        e1 = 0.5 * math.sqrt(1 + 2 * C[0, 0] - tr)
        e = [
            (C[2, 1] - C[1, 2]) / (4 * e1),
            e1,
            (C[0, 1] + C[1, 0]) / (4 * e1),
            (C[0, 2] + C[2, 0]) / (4 * e1),
        ]
    elif k == 2:
        e2 = 0.5 * math.sqrt(1 + 2 * C[1, 1] - tr)
        e = [
            (C[0, 2] - C[2, 0]) / (4 * e2),
            (C[0, 1] + C[1, 0]) / (4 * e2),
            e2,
            (C[1, 2] + C[2, 1]) / (4 * e2),
        ]
    else:
        e3 = 0.5 * math.sqrt(1 + 2 * C[2, 2] - tr)
        e = [
            (C[1, 0] - C[0, 1]) / (4 * e3),
            (C[0, 2] + C[2, 0]) / (4 * e3),
            (C[1, 2] + C[2, 1]) / (4 * e3),
            e3,
        ]
    e = np.array(e)
    return e if e[0] >= 0 else -e
