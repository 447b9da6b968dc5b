"""Six-degree-of-freedom rigid-body equations in body axes at the c.g.

Translation (thesis Eqs. 2-1..2-3)::

    m (dv_b/dt + omega x v_b) = F

Rotation with the full inertia tensor, products of inertia included (thesis
Eqs. 2-4..2-6, product convention ``J = +∫xy dm``)::

    I domega/dt + omega x (I omega) = M,
    I = [[Ix, -Jxy, -Jxz], [-Jxy, Iy, -Jyz], [-Jxz, -Jyz, Iz]].

``v_b = (u, v, w)`` is the air-relative velocity of the c.g. in body axes
(no wind: the inertial velocity) and ``omega = (p, q, r)`` the inertial
angular velocity.  These functions build SymPy expressions from whatever
velocity, rate and load expressions the caller gives, so the same equations
serve the full model (:mod:`symrv.symbolic.model`) and the reductions
(:mod:`symrv.symbolic.reduce`).
"""

from __future__ import annotations

__all__ = [
    "euler_residual",
    "inertia_tensor",
    "rotational_acceleration",
    "translation_residual",
]

import sympy as sp


def inertia_tensor(
    Ix: sp.Expr,
    Iy: sp.Expr,
    Iz: sp.Expr,
    Jxy: sp.Expr = 0,
    Jxz: sp.Expr = 0,
    Jyz: sp.Expr = 0,
) -> sp.Matrix:
    """Return the inertia tensor with products of inertia ``J = +∫xy dm``.

    Parameters
    ----------
    Ix, Iy, Iz : sympy.Expr
        Moments of inertia about the body axes.
    Jxy, Jxz, Jyz : sympy.Expr, optional
        Products of inertia (positive integrals); they enter the tensor with
        a minus sign (thesis Eqs. 2-4..2-6).

    Returns
    -------
    sympy.Matrix
        The symmetric 3×3 tensor.

    Examples
    --------
    >>> from symrv.symbolic.rigid_body import inertia_tensor
    >>> from symrv.symbolic.symbols import SYM
    >>> inertia_tensor(SYM.Ix, SYM.Iy, SYM.Iz, Jxz=SYM.Jxz)
    Matrix([
    [  Ix,  0, -Jxz],
    [   0, Iy,    0],
    [-Jxz,  0,   Iz]])
    """
    return sp.Matrix([[Ix, -Jxy, -Jxz], [-Jxy, Iy, -Jyz], [-Jxz, -Jyz, Iz]])


def translation_residual(
    m: sp.Expr, vel: sp.Matrix, vel_dot: sp.Matrix, omega: sp.Matrix, force: sp.Matrix
) -> sp.Matrix:
    """Residual of Newton's law in rotating body axes (thesis Eqs. 2-1..2-3).

    Parameters
    ----------
    m : sympy.Expr
        Mass.
    vel, vel_dot : sympy.Matrix
        Body-axis velocity ``(u, v, w)`` and its body-frame time derivative.
    omega : sympy.Matrix
        Angular velocity ``(p, q, r)``.
    force : sympy.Matrix
        External force in body axes.

    Returns
    -------
    sympy.Matrix
        ``m (vel_dot + omega × vel) − force``; zero on a solution.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.rigid_body import translation_residual
    >>> from symrv.symbolic.symbols import SYM as S
    >>> vel, omega = sp.Matrix([S.u, 0, 0]), sp.Matrix([S.p, S.q, S.r])
    >>> translation_residual(S.m, vel, sp.zeros(3, 1), omega, sp.zeros(3, 1)).T
    Matrix([[0, m*r*u, -m*q*u]])
    """
    return m * (vel_dot + omega.cross(vel)) - force


def euler_residual(
    inertia: sp.Matrix, omega: sp.Matrix, omega_dot: sp.Matrix, moment: sp.Matrix
) -> sp.Matrix:
    """Residual of Euler's equations with the full inertia tensor.

    Thesis Eqs. 2-4..2-6 (products of inertia included); seed 000 Eqs. 1-3
    in principal axes.

    Parameters
    ----------
    inertia : sympy.Matrix
        3×3 inertia tensor about the c.g. in body axes.
    omega, omega_dot : sympy.Matrix
        Angular velocity and its body-frame derivative.
    moment : sympy.Matrix
        External moment about the c.g.

    Returns
    -------
    sympy.Matrix
        ``I ω̇ + ω × (I ω) − M``; zero on a solution.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.rigid_body import euler_residual, inertia_tensor
    >>> from symrv.symbolic.symbols import SYM as S
    >>> omega, omega_dot = sp.Matrix([S.p, S.q, S.r]), sp.Matrix([S.pdot, S.qdot, S.rdot])
    >>> euler_residual(inertia_tensor(S.Ix, S.Iy, S.Iz), omega, omega_dot, sp.zeros(3, 1)).T
    Matrix([[Ix*pdot - Iy*q*r + Iz*q*r, Ix*p*r + Iy*qdot - Iz*p*r, -Ix*p*q + Iy*p*q + Iz*rdot]])
    """
    return inertia * omega_dot + omega.cross(inertia * omega) - moment


def rotational_acceleration(inertia: sp.Matrix, omega: sp.Matrix, moment: sp.Matrix) -> sp.Matrix:
    """Solve Euler's equations (thesis Eqs. 2-4..2-6) for ``ω̇ = I⁻¹ (M − ω × I ω)``.

    Parameters
    ----------
    inertia : sympy.Matrix
        3×3 inertia tensor (invertible).
    omega : sympy.Matrix
        Angular velocity.
    moment : sympy.Matrix
        External moment about the c.g.

    Returns
    -------
    sympy.Matrix
        The angular acceleration, via the adjugate so that no pivoting
        assumption enters.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.rigid_body import inertia_tensor, rotational_acceleration
    >>> from symrv.symbolic.symbols import SYM as S
    >>> omega = sp.Matrix([S.p, S.q, 0])
    >>> rotational_acceleration(inertia_tensor(S.Ix, S.It, S.It), omega, sp.zeros(3, 1)).T
    Matrix([[0, 0, (-It*p*q + Ix*p*q)/It]])
    """
    adj = inertia.adjugate()
    det = inertia.det()
    return adj * (moment - omega.cross(inertia * omega)) / det
