"""Full flight equations: the 6-DOF rigid body with attitude, position and gravity.

State ``x = (x_E, y_E, z_E, e0, e1, e2, e3, u, v, w, p, q, r)``:

* c.g. position in Earth axes — north-east-down for the flat Earth, or
  Earth-centred non-rotating axes for the spherical Earth;
* the attitude quaternion ``e = (e0, e1, e2, e3)`` (scalar first) of the
  rotation from body to Earth axes;
* the body-axis velocity and angular velocity of :mod:`symrv.symbolic.six_dof`.

Equations (non-rotating Earth, still air, so the air-relative velocity is
the inertial one)::

    d r_E / dt = C(e) v_b
    d e / dt   = ½ e ⊗ (0, ω) + k_q (1 − |e|²) e
    d v_b / dt, d ω / dt  from six_dof.body_dynamics with the specific
                          gravity force g_b = C(e)ᵀ g_E

``C(e)`` is the rotation matrix of ``e/|e|`` (the quadratic form divided by
``|e|²``), so attitude, gravity and position stay exact however the norm
drifts; the ``k_q`` term returns the norm to one at rate ``2 k_q`` (norm
control; seed 003 lost its runs to quaternion drift).

Gravity: ``"flat"`` — uniform ``g0`` along +z_E (down), altitude ``−z_E``;
``"spherical"`` — ``−μ_E r/|r|³``, altitude ``|r| − R_E``; ``"none"`` —
no gravity, flat-Earth axes.
"""

from __future__ import annotations

__all__ = [
    "EARTH_MODELS",
    "FlightEquations",
    "flight_equations",
    "quaternion_rate",
    "rotation_matrix",
]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.parameters import parameter_symbols
from symrv.symbolic.six_dof import body_dynamics
from symrv.symbolic.symbols import SYM

EARTH_MODELS = ("none", "flat", "spherical")


@dataclass(frozen=True)
class FlightEquations:
    """Explicit right-hand side of the full flight equations.

    Attributes
    ----------
    earth : str
        ``"none"``, ``"flat"`` or ``"spherical"``.
    state : tuple of sympy.Symbol
        The 13 states, in the order of the module docstring.
    rhs : sympy.Matrix
        Their time derivatives.
    parameters : tuple of sympy.Symbol
        :func:`~symrv.symbolic.parameters.parameter_symbols` followed by the
        Earth's constants (``g0``; or ``mu_E, R_E``) and ``k_q``.
    altitude : sympy.Expr
        Altitude above the datum as a function of the position.
    """

    earth: str
    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    parameters: tuple[sp.Symbol, ...]
    altitude: sp.Expr


def rotation_matrix(e: sp.Matrix) -> sp.Matrix:
    """Rotation matrix body → Earth of the quaternion ``e/|e|`` (the seeds' 6-DOF attitude).

    Parameters
    ----------
    e : sympy.Matrix
        Quaternion ``(e0, e1, e2, e3)``, scalar first, any non-zero norm.

    Returns
    -------
    sympy.Matrix
        3×3 orthogonal matrix ``C`` with ``v_E = C v_b``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.flight import rotation_matrix
    >>> rotation_matrix(sp.Matrix([1, 0, 0, 1]))
    Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]])
    """
    e0, e1, e2, e3 = e
    n2 = e0**2 + e1**2 + e2**2 + e3**2
    C = sp.Matrix(
        [
            [e0**2 + e1**2 - e2**2 - e3**2, 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
            [2 * (e1 * e2 + e0 * e3), e0**2 - e1**2 + e2**2 - e3**2, 2 * (e2 * e3 - e0 * e1)],
            [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), e0**2 - e1**2 - e2**2 + e3**2],
        ]
    )
    return C / n2


def quaternion_rate(e: sp.Matrix, omega: sp.Matrix, k_q: sp.Expr) -> sp.Matrix:
    """Rate of a body-to-Earth quaternion with norm control: ``½ e ⊗ (0, ω) + k_q (1 − |e|²) e``.

    The attitude equation of the seeds' 6-DOF runs (module docstring), shared
    by :func:`flight_equations` and the large-angle equations of seed 003.

    Parameters
    ----------
    e : sympy.Matrix
        Quaternion ``(e0, e1, e2, e3)``, scalar first.
    omega : sympy.Matrix
        Body-axis angular velocity ``(p, q, r)``.
    k_q : sympy.Expr
        Norm-control gain (the norm returns to one at rate ``2 k_q``).

    Returns
    -------
    sympy.Matrix
        ``de/dt``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.flight import quaternion_rate
    >>> quaternion_rate(sp.Matrix([1, 0, 0, 0]), sp.Matrix([0, 0, 2]), 1).T
    Matrix([[0, 0, 0, 1]])
    """
    e0, e1, e2, e3 = e
    p, q, r = omega
    return (
        sp.Matrix(
            [
                -e1 * p - e2 * q - e3 * r,
                e0 * p + e2 * r - e3 * q,
                e0 * q + e3 * p - e1 * r,
                e0 * r + e1 * q - e2 * p,
            ]
        )
        / 2
        + k_q * (1 - e.dot(e)) * e
    )


@derived("the full flight equations")
def flight_equations(earth: str = "flat") -> FlightEquations:
    """Build the full flight equations for one Earth model (the seeds' 6-DOF verification runs).

    Parameters
    ----------
    earth : str, optional
        ``"none"``, ``"flat"`` or ``"spherical"`` (module docstring).

    Returns
    -------
    FlightEquations
        State, right-hand side, parameter order and altitude.

    Examples
    --------
    >>> from symrv.symbolic.flight import flight_equations
    >>> flight_equations().state
    (x_E, y_E, z_E, e0, e1, e2, e3, u, v, w, p, q, r)
    """
    if earth not in EARTH_MODELS:
        raise ValueError(f"earth model {earth!r} is not one of {', '.join(EARTH_MODELS)}")
    s = SYM
    pos = sp.Matrix([s.x_E, s.y_E, s.z_E])
    e = sp.Matrix([s.e0, s.e1, s.e2, s.e3])
    vel = sp.Matrix([s.u, s.v, s.w])
    omega = sp.Matrix([s.p, s.q, s.r])
    C = rotation_matrix(e)

    if earth == "spherical":
        radius = sp.sqrt(pos.dot(pos))
        g_E = -s.mu_E * pos / radius**3
        altitude = radius - s.R_E
        constants: tuple[sp.Symbol, ...] = (s.mu_E, s.R_E)
    elif earth == "flat":
        g_E = sp.Matrix([0, 0, s.g0])
        altitude = -s.z_E
        constants = (s.g0,)
    else:
        g_E = None
        altitude = -s.z_E
        constants = ()

    g_b = None if g_E is None else C.T * g_E
    vel_dot, omega_dot = body_dynamics(vel, omega, g_b)
    e_dot = quaternion_rate(e, omega, s.k_q)
    rhs = sp.Matrix([*(C * vel), *e_dot, *vel_dot, *omega_dot])
    state = (*pos, *e, *vel, *omega)
    return FlightEquations(
        earth=earth,
        state=tuple(state),
        rhs=rhs,
        parameters=(*parameter_symbols(), *constants, s.k_q),
        altitude=altitude,
    )
