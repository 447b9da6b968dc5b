"""Roll-rate-ratio equation and the trim derivatives of roll lock-in, derived (thesis Ch. III).

* ``λ = p/p_cr`` ⇒ ``λ̇ = ṗ/p_cr − λ ṗ_cr/p_cr`` with ``ṗ = M_X/I_X`` of
  :func:`symrv.symbolic.reduce.roll_equation` (principal axes; the inertial
  roll torques of products of inertia, usually ≪ M_X, are left out as in
  the thesis) and the quasi-steady trim ``α(λ), β(λ)`` of
  :func:`symrv.symbolic.trim.ratio_form` (thesis Eq. 3-2,
  :func:`roll_ratio_equation`);
* the trim derivatives ``∂α/∂λ``, ``∂β/∂λ`` of the linearisation
  ``δλ̇ = (∂λ̇/∂λ) δλ`` (thesis Eqs. 3-3, 3-4, :func:`trim_derivatives`),
  by differentiating the derived trim.

The equilibria and their stability are evaluated in :mod:`symrv.lockin`.
"""

from __future__ import annotations

__all__ = ["roll_ratio_equation", "roll_ratio_slope", "trim_derivatives"]

import sympy as sp

from symrv.cache import derived
from symrv.symbolic import aero, reduce
from symrv.symbolic import trim as trim_derivation
from symrv.symbolic.symbols import SYM, ratio_symbols, roll_ratio_symbols


@derived("the trim derivatives (thesis Eq. 3-4)")
def trim_derivatives() -> tuple[sp.Expr, sp.Expr]:
    """Derive ``∂α/∂λ`` and ``∂β/∂λ`` of the quasi-steady trim (thesis Eq. 3-4).

    Differentiates :func:`symrv.symbolic.trim.ratio_form` at constant ``μ`` and
    reference trims.

    Returns
    -------
    tuple of sympy.Expr
        ``(∂α/∂λ, ∂β/∂λ)`` in the symbols of
        :func:`symrv.symbolic.symbols.ratio_symbols`.

    Examples
    --------
    >>> from symrv.symbolic.lockin import trim_derivatives
    >>> from symrv.symbolic.symbols import ratio_symbols
    >>> dalpha, dbeta = trim_derivatives()
    >>> ratio_symbols()["lam"] in dalpha.free_symbols
    True
    """
    r = ratio_symbols()
    xi = trim_derivation.ratio_form()
    re, im = xi.as_real_imag()
    dbeta = sp.simplify(sp.diff(re, r["lam"]))
    dalpha = sp.simplify(sp.diff(im, r["lam"]))
    return dalpha, dbeta


@derived("the roll-ratio equation (thesis Eq. 3-2)")
def roll_ratio_equation(with_trim: bool = True) -> sp.Expr:
    """Derive the roll-rate-ratio equation ``λ̇`` (thesis Eq. 3-2).

    ``λ̇ = M_X(α, β, p = λ p_cr)/(I_X p_cr) − λ ṗ_cr/p_cr``, with ``M_X`` the
    model's external roll moment (c.g. offset × lateral force, ``C_lp``,
    ``C_l0``); with ``with_trim`` the angles are the quasi-steady trim
    ``α_T(λ), β_T(λ)`` of the symmetric vehicle.

    Parameters
    ----------
    with_trim : bool, optional
        Substitute the trim (``λ̇(λ)``); ``False`` keeps ``alpha``, ``beta``.

    Returns
    -------
    sympy.Expr
        ``λ̇`` in the glossary symbols, ``lam`` (λ) and ``pcr_rate``
        (``ṗ_cr/p_cr``) of :func:`symrv.symbolic.symbols.roll_ratio_symbols`;
        ``p_cr = [−C_mα q'Sd/(I − I_X)]^½`` (p > 0).

    Examples
    --------
    >>> from symrv.symbolic.lockin import roll_ratio_equation
    >>> from symrv.symbolic.symbols import SYM, roll_ratio_symbols
    >>> lam_dot = roll_ratio_equation(with_trim=False)
    >>> {SYM.alpha, roll_ratio_symbols()["pcr_rate"]} <= lam_dot.free_symbols
    True
    """
    s = SYM
    rr = roll_ratio_symbols()
    lam, pcr_rate = rr["lam"], rr["pcr_rate"]
    defs = trim_derivation.ratio_definitions()
    r = ratio_symbols()
    p_cr = defs["p_cr"]
    xi = trim_derivation.ratio_form().xreplace(
        {
            r["lam"]: lam,
            r["mu"]: defs["mu"],
            r["alpha_TR"]: defs["alpha_TR"],
            r["beta_TR"]: defs["beta_TR"],
            r["delta_alpha"]: defs["delta_alpha"],
            r["delta_beta"]: defs["delta_beta"],
        }
    )
    beta_T, alpha_T = xi.as_real_imag()
    M_X = reduce.roll_equation().M_X.xreplace(aero.symmetric_substitutions())
    M_X = M_X.xreplace({s.p: lam * p_cr})
    if with_trim:
        M_X = M_X.xreplace({s.alpha: alpha_T, s.beta: beta_T})
    return M_X / (s.Ix * p_cr) - lam * pcr_rate


def roll_ratio_slope(with_trim: bool = True) -> sp.Expr:
    """Derive ``∂λ̇/∂λ``, the slope whose sign decides an equilibrium's stability (thesis Eq. 3-4).

    Parameters
    ----------
    with_trim : bool, optional
        As in :func:`roll_ratio_equation`.

    Returns
    -------
    sympy.Expr
        The derivative of :func:`roll_ratio_equation` with respect to ``lam``:
        an equilibrium ``λ̇ = 0`` is stable (lock-in) where it is negative.

    Examples
    --------
    >>> from symrv.symbolic.lockin import roll_ratio_slope
    >>> from symrv.symbolic.symbols import roll_ratio_symbols
    >>> roll_ratio_symbols()["pcr_rate"] in roll_ratio_slope(with_trim=False).free_symbols
    True
    """
    return sp.diff(roll_ratio_equation(with_trim), roll_ratio_symbols()["lam"])
