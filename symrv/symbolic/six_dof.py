"""The full nonlinear six-degree-of-freedom model as explicit expressions.

State ``x = (u, v, w, p, q, r)``: air-relative c.g. velocity and inertial
angular velocity in body axes.  The right-hand side is assembled from
:mod:`symrv.symbolic.rigid_body` and :mod:`symrv.symbolic.aero` without
any approximation:

1. ``alpha = w/V``, ``beta = v/V``, ``V = |v_b|``;
2. ``dv_b/dt = F/m − ω × v_b`` (the forces do not depend on rates);
3. ``alphadot = (wdot V − w Vdot)/V²`` and likewise ``betadot``, with
   ``Vdot = v_b · dv_b/dt / V``;
4. ``dω/dt = I⁻¹ (M − ω × I ω)`` with the moments of step 3.

Gravity and attitude are not part of the angular-motion model (seeds 001,
002, 004 neglect gravity); the trajectory simulator adds them.
"""

from __future__ import annotations

__all__ = ["SixDOF", "body_dynamics", "six_dof"]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.parameters import SIX_DOF
from symrv.symbolic.aero import aero_loads
from symrv.symbolic.parameters import parameter_symbols
from symrv.symbolic.rigid_body import inertia_tensor, rotational_acceleration
from symrv.symbolic.symbols import SYM


@dataclass(frozen=True)
class SixDOF:
    """Explicit 6-DOF right-hand side.

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(u, v, w, p, q, r)``.
    rhs : sympy.Matrix
        Time derivatives of the state.
    parameters : tuple of sympy.Symbol
        Vehicle, aerodynamic and atmosphere symbols the right-hand side
        depends on, in the order of :data:`symrv.parameters.SIX_DOF`.
    """

    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    parameters: tuple[sp.Symbol, ...]


def body_dynamics(
    vel: sp.Matrix, omega: sp.Matrix, extra_acceleration: sp.Matrix | None = None
) -> tuple[sp.Matrix, sp.Matrix]:
    """Translational and rotational accelerations of the rigid body in body axes.

    Thesis Eqs. 2-1..2-12 solved exactly for the rates: ``dv_b/dt = F/m +
    a_extra − ω × v_b`` and ``dω/dt = I⁻¹ (M − ω × I ω)``, with the
    ``α̇``, ``β̇`` of the damping moments taken from the first equation
    (``α = w/V``, ``β = v/V``).

    Parameters
    ----------
    vel, omega : sympy.Matrix
        Air-relative c.g. velocity ``(u, v, w)`` and angular velocity
        ``(p, q, r)`` in body axes.
    extra_acceleration : sympy.Matrix, optional
        A non-aerodynamic specific force in body axes (gravity), which also
        changes ``α̇`` and ``β̇``.

    Returns
    -------
    tuple of sympy.Matrix
        ``(dv_b/dt, dω/dt)``.
    """
    s = SYM
    u, v, w = vel
    p, q, r = omega
    V = sp.sqrt(u**2 + v**2 + w**2)
    alpha, beta = w / V, v / V

    # Forces depend on the state only, so the translational accelerations are explicit.
    loads0 = aero_loads(alpha, beta, p, q, r, 0, 0, V, tagged=False)
    vel_dot = loads0.force / s.m - omega.cross(vel)
    if extra_acceleration is not None:
        vel_dot = vel_dot + extra_acceleration
    Vdot = (vel.T * vel_dot)[0] / V
    alphadot = (vel_dot[2] * V - w * Vdot) / V**2
    betadot = (vel_dot[1] * V - v * Vdot) / V**2

    loads = aero_loads(alpha, beta, p, q, r, alphadot, betadot, V, tagged=False)
    inertia = inertia_tensor(s.Ix, s.Iy, s.Iz, s.Jxy, s.Jxz, s.Jyz)
    omega_dot = rotational_acceleration(inertia, omega, loads.moment)
    return vel_dot, omega_dot


@derived("the 6-DOF rigid-body model")
def six_dof() -> SixDOF:
    """Build the full nonlinear 6-DOF right-hand side (body axes, c.g.).

    Thesis Eqs. 2-1..2-12 without the small-angle step: the same rigid
    body and aerodynamic model from which every reduced equation of
    :mod:`symrv.symbolic.reduce` is derived.

    Returns
    -------
    SixDOF
        State, right-hand side and parameter order.
    """
    s = SYM
    vel = sp.Matrix([s.u, s.v, s.w])
    omega = sp.Matrix([s.p, s.q, s.r])
    vel_dot, omega_dot = body_dynamics(vel, omega)
    rhs = sp.Matrix([*vel_dot, *omega_dot])
    return SixDOF(
        state=(s.u, s.v, s.w, s.p, s.q, s.r), rhs=rhs, parameters=parameter_symbols(SIX_DOF)
    )
