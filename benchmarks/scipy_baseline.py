"""Independent SciPy integration of the full flight equations (the simulator's baseline).

The right-hand side is :func:`symrv.symbolic.flight.flight_equations` turned
into NumPy code by ``sympy.lambdify`` (with common sub-expression
elimination); the density of the exponential atmosphere is evaluated here
from its formula ρ = ρ0 exp(−h/H); ``scipy.integrate.solve_ivp`` integrates
it. The initial state is built here from the documented convention of
:class:`symrv.simulate.InitialState` by quaternion products, not by the
simulator's own routine, so that this path shares with
:func:`symrv.simulate.six_dof` only the symbolic model and the parameter
vector. The reference test (``tests/integration/test_simulate_reference.py``)
and the benchmark (``benchmarks/bench_simulate.py``) both use it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

import symrv
from symrv.atmosphere import ExponentialAtmosphere
from symrv.model import Vehicle
from symrv.numeric.models import parameter_vector
from symrv.simulate import InitialState
from symrv.symbolic.flight import flight_equations

__all__ = [
    "FT",
    "G0",
    "GROUPS",
    "BaselineRun",
    "group_errors",
    "initial_state_vector",
    "lambdified_rhs",
    "lambdify_flight_equations",
    "quaternion_product",
    "rotation_matrix",
    "rvrtv_entry",
    "solve_baseline",
    "velocity_direction",
]

FT = 0.3048
#: Standard gravity of the flat Earth, m/s².
G0 = 9.80665
#: Index of the density in :func:`symrv.numeric.models.parameter_vector`.
RHO_INDEX = 11
#: State groups (columns of the 13-state vector) for the error norms.
GROUPS: dict[str, slice] = {
    "position": slice(0, 3),
    "quaternion": slice(3, 7),
    "velocity": slice(7, 10),
    "rates": slice(10, 13),
}


def rvrtv_entry() -> tuple[Vehicle, InitialState]:
    """The RVRTV and its reference entry: 21,600 ft/s, γ = −20.6°, 180,000 ft, α = 10°.

    Returns
    -------
    tuple of (Vehicle, InitialState)
        The symmetric RVRTV and the initial state (roll rate 18.85 rad/s).
    """
    vehicle = symrv.load_vehicle("rvrtv")
    initial = InitialState(
        altitude=180000 * FT,
        velocity=21600 * FT,
        flight_path_angle=math.radians(-20.6),
        alpha=math.radians(10.0),
        p=18.85,
    )
    return vehicle, initial


def quaternion_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b`` of scalar-first quaternions.

    Parameters
    ----------
    a, b : numpy.ndarray
        Quaternions ``(e0, e1, e2, e3)``.

    Returns
    -------
    numpy.ndarray
        The product.
    """
    a0, av = a[0], np.asarray(a[1:])
    b0, bv = b[0], np.asarray(b[1:])
    return np.concatenate([[a0 * b0 - av @ bv], a0 * bv + b0 * av + np.cross(av, bv)])


def _axis_quaternion(axis: int, angle: float) -> np.ndarray:
    e = np.zeros(4)
    e[0] = math.cos(angle / 2)
    e[1 + axis] = math.sin(angle / 2)
    return e


def rotation_matrix(e: np.ndarray) -> np.ndarray:
    """Rotation matrix of the unit quaternion ``e`` (``v_rotated = C v``).

    Parameters
    ----------
    e : numpy.ndarray
        Scalar-first quaternion; normalised here.

    Returns
    -------
    numpy.ndarray
        3×3 matrix, ``C v = e ⊗ (0, v) ⊗ e*``.
    """
    e = np.asarray(e, dtype=float) / np.linalg.norm(e)
    conj = e * np.array([1.0, -1.0, -1.0, -1.0])
    columns = [quaternion_product(quaternion_product(e, np.r_[0.0, col]), conj)[1:]
               for col in np.eye(3)]
    return np.column_stack(columns)


def initial_state_vector(initial: InitialState) -> np.ndarray:
    """The 13 flat-Earth states of an initial state, from the documented convention.

    Body → NED is the wind axes' yaw ``χ``, pitch ``γ`` and bank ``μ``
    followed by the body's turn from the wind axes, ``β_s = asin(v/V)``
    about −z and ``α_s = atan2(w, u)`` about y (``u = V(1 − α² − β²)^½``,
    ``v = Vβ``, ``w = Vα``). The quaternion is the product of the five
    elementary rotations, sign chosen with ``e0 ≥ 0``; position
    ``(0, 0, −h)``.

    Parameters
    ----------
    initial : InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        ``(x, y, z, e0, e1, e2, e3, u, v, w, p, q, r)``.
    """
    V, a, b = initial.velocity, initial.alpha, initial.beta
    vel = V * np.array([math.sqrt(1.0 - a * a - b * b), b, a])
    alpha_s = math.atan2(vel[2], vel[0])
    beta_s = math.asin(b)
    e = np.array([1.0, 0.0, 0.0, 0.0])
    for axis, angle in ((2, initial.heading), (1, initial.flight_path_angle),
                        (0, initial.bank), (2, -beta_s), (1, alpha_s)):
        e = quaternion_product(e, _axis_quaternion(axis, angle))
    e = e if e[0] >= 0 else -e
    pos = np.array([0.0, 0.0, -initial.altitude])
    return np.concatenate([pos, e, vel, [initial.p, initial.q, initial.r]])


def velocity_direction(initial: InitialState) -> np.ndarray:
    """Velocity direction in NED of an initial state: ``(cos γ cos χ, cos γ sin χ, −sin γ)``.

    Parameters
    ----------
    initial : InitialState
        The state.

    Returns
    -------
    numpy.ndarray
        Unit vector.
    """
    g, chi = initial.flight_path_angle, initial.heading
    return np.array([math.cos(g) * math.cos(chi), math.cos(g) * math.sin(chi), -math.sin(g)])


@lru_cache(maxsize=2)
def lambdify_flight_equations(earth: str = "flat") -> Callable[..., list]:
    """``sympy.lambdify`` (NumPy, common sub-expressions eliminated) of the flight equations.

    Parameters
    ----------
    earth : str, optional
        Earth model of :func:`symrv.symbolic.flight.flight_equations`.

    Returns
    -------
    callable
        ``f(*state, *parameters)`` → list of the 13 state derivatives.
    """
    eq = flight_equations(earth)
    return sp.lambdify((*eq.state, *eq.parameters), list(eq.rhs), modules="numpy", cse=True)


def lambdified_rhs(vehicle: Vehicle, quaternion_gain: float = 1.0,
                   atmosphere: ExponentialAtmosphere | None = None,
                   ) -> Callable[[float, np.ndarray], np.ndarray]:
    """``f(t, x)`` of the flat-Earth flight equations for ``solve_ivp``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    quaternion_gain : float, optional
        Norm-control gain ``k_q``, 1/s.
    atmosphere : ExponentialAtmosphere, optional
        Density model (default: the thesis's ρ0, H).

    Returns
    -------
    callable
        The right-hand side; the density ρ0 exp(z_E/H) replaces the
        parameter vector's density entry at every call.
    """
    atm = atmosphere or ExponentialAtmosphere()
    rho0, H = atm.rho0, atm.scale_height
    fn = lambdify_flight_equations("flat")
    theta = np.concatenate([parameter_vector(vehicle, rho0), [G0, quaternion_gain]])
    before = tuple(theta[:RHO_INDEX].tolist())
    after = tuple(theta[RHO_INDEX + 1:].tolist())

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        rho = rho0 * math.exp(x[2] / H)  # altitude h = −z_E
        return np.array(fn(*x, *before, rho, *after))

    return rhs


@dataclass(frozen=True)
class BaselineRun:
    """A ``solve_ivp`` run.

    Attributes
    ----------
    t : numpy.ndarray
        Output times, s.
    x : numpy.ndarray
        States at those times, shape ``(len(t), 13)``.
    nfev : int
        Right-hand-side evaluations.
    success : bool
        ``solve_ivp``'s status.
    message : str
        Its message.
    """

    t: np.ndarray
    x: np.ndarray
    nfev: int
    success: bool
    message: str


def solve_baseline(vehicle: Vehicle, initial: InitialState, t_end: float,
                   t_eval: Sequence[float] | None = None, *, method: str = "DOP853",
                   rtol: float = 1e-10, atol: float | np.ndarray = 1e-10,
                   quaternion_gain: float = 1.0, **options) -> BaselineRun:
    """Integrate the flat-Earth flight equations with ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    initial : InitialState
        Initial state (:func:`initial_state_vector`).
    t_end : float
        Final time, s.
    t_eval : sequence of float, optional
        Output times (default: ``[0, t_end]``).
    method : str, optional
        ``solve_ivp`` method.
    rtol, atol : float, optional
        Its tolerances (``atol`` may be per state).
    quaternion_gain : float, optional
        ``k_q``, 1/s.
    **options
        Further ``solve_ivp`` options (e.g. ``max_step``).

    Returns
    -------
    BaselineRun
        The solution at ``t_eval``.
    """
    rhs = lambdified_rhs(vehicle, quaternion_gain)
    t_eval = np.array([0.0, t_end] if t_eval is None else t_eval, dtype=float)
    sol = solve_ivp(rhs, (0.0, t_end), initial_state_vector(initial), method=method,
                    t_eval=t_eval, rtol=rtol, atol=atol, **options)
    return BaselineRun(t=sol.t, x=sol.y.T, nfev=int(sol.nfev), success=bool(sol.success),
                       message=str(sol.message))


def group_errors(x: np.ndarray, reference: np.ndarray) -> dict[str, np.ndarray]:
    """Relative error of each state group against a reference, row by row.

    ``‖x_g − ref_g‖ / ‖ref_g‖`` for the position, quaternion (the norm is
    ≈ 1: an attitude error in radians, about twice the quaternion error),
    velocity and body rates.

    Parameters
    ----------
    x, reference : numpy.ndarray
        States, shape ``(n, 13)`` or ``(13,)``.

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
