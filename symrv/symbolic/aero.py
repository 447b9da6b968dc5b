"""Aerodynamic force and moment model with unsymmetrical derivatives.

Linear aerodynamics in the small-angle variables ``alpha = w/V`` and
``beta = v/V`` of seeds 001, 002 and 004 (thesis Eqs. 2-7..2-12, seed 004
Eqs. 1-2), with every pitch/yaw pair allowed to differ (``Cm_alpha ≠
−Cn_beta``, ``CY_beta ≠ CZ_alpha``, ``Cm_q ≠ Cn_r``, ...)::

    F_x = −C_A q'S
    F_y = (C_Yβ β + C_Y0) q'S
    F_z = (C_Zα α + C_Z0) q'S
    L   = (C_lp pd/2V + C_l0) q'Sd
    M   = (C_mα α + C_mq qd/2V + C_mα̇ α̇d/2V + C_mpβ (pd/2V) β + C_m0) q'Sd
    N   = (C_nβ β + C_nr rd/2V + C_nβ̇ β̇d/2V + C_npα (pd/2V) α + C_n0) q'Sd

The moments are referred to the point of the geometric axis at the c.g.
station and transferred to the c.g., which lies at ``(y_cg, z_cg)`` from
the axis: ``M_cg = M_ref + r × F`` with ``r = (0, −y_cg, −z_cg)``.  This
produces the ``C_A z_cg`` and ``C_A y_cg`` trim terms of seed 001 Eq. 1 and
the roll torque ``M_X = −y_cg F_z + z_cg F_y`` of seed 001 Eq. 6 / thesis
Eq. 2-10.

Because ``alpha`` and ``beta`` are the components of ``(v + i w)/V`` the
model is exactly axisymmetric for symmetric coefficients at any incidence
(the normal force grows as the sine of the total angle of attack).

Bookkeeping tags (:mod:`symrv.symbolic.symbols`): damping and Magnus
moments carry ``eps``; asymmetries carry ``eta``.  Pass ``tagged=False``
for the plain model.
"""

from __future__ import annotations

__all__ = ["AeroLoads", "aero_loads", "symmetric_substitutions"]

from dataclasses import dataclass

import sympy as sp

from symrv.symbolic.symbols import SYM


@dataclass(frozen=True)
class AeroLoads:
    """Aerodynamic loads in body axes.

    Attributes
    ----------
    force : sympy.Matrix
        ``(F_x, F_y, F_z)``.
    moment : sympy.Matrix
        ``(L, M, N)`` about the c.g.
    moment_ref : sympy.Matrix
        The same moments about the geometric-axis reference point.
    """

    force: sp.Matrix
    moment: sp.Matrix
    moment_ref: sp.Matrix


def aero_loads(
    alpha: sp.Expr,
    beta: sp.Expr,
    p: sp.Expr,
    q: sp.Expr,
    r: sp.Expr,
    alphadot: sp.Expr,
    betadot: sp.Expr,
    V: sp.Expr,
    rho: sp.Expr | None = None,
    *,
    tagged: bool = True,
) -> AeroLoads:
    """Return the aerodynamic force and moments of the model.

    Thesis Eqs. 2-7..2-12; seed 001 Eq. 1 assumptions (c); seed 004 Eqs. 1-2
    for the unsymmetrical derivatives.

    Parameters
    ----------
    alpha, beta : sympy.Expr
        Small-angle incidence variables ``w/V`` and ``v/V``.
    p, q, r : sympy.Expr
        Body rates.
    alphadot, betadot : sympy.Expr
        Rates of ``alpha`` and ``beta`` (for the ``C_mα̇``, ``C_nβ̇`` terms).
    V : sympy.Expr
        Air-relative speed.
    rho : sympy.Expr, optional
        Air density (default: the glossary symbol ``rho``).
    tagged : bool, optional
        Multiply damping terms by ``eps`` and asymmetries by ``eta``.

    Returns
    -------
    AeroLoads
        Forces and moments about the c.g. and about the reference point.

    Examples
    --------
    >>> from symrv.symbolic.aero import aero_loads
    >>> from symrv.symbolic.symbols import SYM as S
    >>> aero_loads(S.alpha, S.beta, S.p, S.q, S.r, 0, 0, S.V, tagged=False).force[0]
    -CA*S*V**2*rho/2
    """
    s = SYM
    rho = s.rho if rho is None else rho
    one = sp.Integer(1)
    eps = s.eps if tagged else one
    eta = s.eta if tagged else one
    qS = rho * V**2 / 2 * s.S
    L = s.d / (2 * V)

    Fx = -s.CA * qS
    Fy = (s.CY_beta * beta + eta * s.CY0) * qS
    Fz = (s.CZ_alpha * alpha + eta * s.CZ0) * qS
    l_ref = (eps * s.Cl_p * p * L + eta * s.Cl0) * qS * s.d
    m_ref = (
        (
            s.Cm_alpha * alpha
            + eps * (s.Cm_q * q + s.Cm_alphadot * alphadot + s.Cm_p_beta * p * beta) * L
            + eta * s.Cm0
        )
        * qS
        * s.d
    )
    n_ref = (
        (
            s.Cn_beta * beta
            + eps * (s.Cn_r * r + s.Cn_betadot * betadot + s.Cn_p_alpha * p * alpha) * L
            + eta * s.Cn0
        )
        * qS
        * s.d
    )

    force = sp.Matrix([Fx, Fy, Fz])
    moment_ref = sp.Matrix([l_ref, m_ref, n_ref])
    arm = sp.Matrix([0, -eta * s.y_cg, -eta * s.z_cg])  # reference point seen from the c.g.
    moment = moment_ref + arm.cross(force)
    return AeroLoads(force=force, moment=moment, moment_ref=moment_ref)


def symmetric_substitutions() -> dict[sp.Symbol, sp.Expr]:
    """Return the substitutions that make the aerodynamics axisymmetric.

    ``CY_beta = CZ_alpha = −CN_alpha``, ``Cn_beta = −Cm_alpha``,
    ``Cn_r = Cm_q``, ``Cn_betadot = −Cm_alphadot``, ``Cn_p_alpha =
    Cm_p_beta`` (docs/api.md, seed 001 assumption (c), thesis Eqs. 2-16..2-19).

    Returns
    -------
    dict
        Symbol → replacement.

    Examples
    --------
    >>> from symrv.symbolic.aero import symmetric_substitutions
    >>> from symrv.symbolic.symbols import SYM
    >>> symmetric_substitutions()[SYM.Cn_beta]
    -Cm_alpha
    """
    s = SYM
    return {
        s.CY_beta: -s.CN_alpha,
        s.CZ_alpha: -s.CN_alpha,
        s.Cn_beta: -s.Cm_alpha,
        s.Cn_r: s.Cm_q,
        s.Cn_betadot: -s.Cm_alphadot,
        s.Cn_p_alpha: s.Cm_p_beta,
    }
