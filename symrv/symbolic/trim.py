"""Quasi-steady trim of a rolling vehicle, derived (seeds 001, 002 Ch. III, 004 Ref. 7).

Derived from the complex angle-of-attack equation of
:func:`symrv.symbolic.reduce.complex_aoa_equation` with frozen
coefficients: the particular solution ``ξ_T = C̄/B̄`` (seed 001 Eq. 2,
:func:`trim_symbolic`).

The ratio form of seed 001 Eqs. 3–5 is *derived* by eliminating the
vehicle parameters in favour of the roll-rate ratio ``λ = p/p_cr``, the
damping ratio ``μ``, the reference trims of mass/aerodynamic asymmetry
``β_TR + iα_TR`` and of inertia asymmetry ``δ_β + iδ_α``
(:func:`ratio_form`, with the definitions of :func:`ratio_definitions`):
``ξ_T = [(β_TR − λ²δ_β) + i(α_TR − λ²δ_α)] / [(1 − λ²) + iμλ]``.

For a vehicle with unsymmetrical derivatives or ``I_Y ≠ I_Z`` the complex
equation does not hold; :func:`pair_trim_symbolic` solves the static part of
the coupled pair (seed 004 Eqs. 1–2), which equals ``C̄/B̄`` in the
symmetric limit.  The numbers are in :mod:`symrv.trim`.
"""

from __future__ import annotations

__all__ = ["pair_trim_symbolic", "ratio_definitions", "ratio_form", "trim_symbolic"]

import sympy as sp

from symrv.cache import derived
from symrv.symbolic import reduce
from symrv.symbolic.symbols import SYM, pair_symbols, ratio_symbols, trim_working_symbols


@derived("the quasi-steady trim (seed 001 Eq. 2)")
def trim_symbolic() -> sp.Expr:
    """Derive the quasi-steady complex trim ``ξ_T = C̄/B̄`` (seed 001 Eq. 2).

    Returns
    -------
    sympy.Expr
        ``β_T + iα_T`` in the glossary symbols (symmetric vehicle).

    Examples
    --------
    >>> from symrv.symbolic.symbols import SYM
    >>> from symrv.symbolic.trim import trim_symbolic
    >>> SYM.Cm0 in trim_symbolic().free_symbols
    True
    """
    eq = reduce.complex_aoa_equation()
    return eq.C / eq.B


@derived("the reference trims (seed 001 Eq. 5)")
def ratio_definitions() -> dict[str, sp.Expr]:
    """Seed 001 Eq. 5 and the text's reference trims, as definitions of new variables.

    Returns
    -------
    dict
        ``p_cr`` (for ``p > 0``), ``lam``, ``mu``, ``alpha_TR``, ``beta_TR``,
        ``delta_alpha``, ``delta_beta`` in the glossary symbols (symmetric
        vehicle, ``I = I_Y = I_Z``).

    Examples
    --------
    >>> from symrv.symbolic.trim import ratio_definitions
    >>> ratio_definitions()["delta_alpha"]
    Jxz/(It - Ix)
    """
    s = SYM
    chi_I = s.It - s.Ix
    p_cr = sp.sqrt(-s.Cm_alpha * s.qbar * s.S * s.d / chi_I)  # p > 0
    rho = 2 * s.qbar / s.V**2
    mu = (
        -sp.sqrt(rho)
        * s.S
        * ((s.CA - s.CN_alpha) / (2 * s.m) + s.d**2 / 4 * (s.Cm_q + s.Cm_p_beta) / chi_I)
        / sp.sqrt(-s.Cm_alpha * s.S * s.d / (2 * chi_I))
    )
    return {
        "p_cr": p_cr,
        "lam": s.p / p_cr,
        "mu": mu,
        "alpha_TR": -s.Cm0 / s.Cm_alpha - s.CA * s.z_cg / (s.Cm_alpha * s.d),
        "beta_TR": s.Cn0 / s.Cm_alpha - s.CA * s.y_cg / (s.Cm_alpha * s.d),
        "delta_alpha": s.Jxz / chi_I,
        "delta_beta": s.Jxy / chi_I,
    }


@derived("the trim in lambda and mu (seed 001 Eqs. 3-4)")
def ratio_form() -> sp.Expr:
    """Derive seed 001 Eqs. 3–4: ``ξ_T`` in ``λ, μ`` and the reference trims.

    Each definition of Eq. 5 and the text (``λ = p/p_cr``, ``μ``, ``α_TR``,
    ``β_TR``, ``δ_α = J_XZ/(I − I_X)``, ``δ_β = J_XY/(I − I_X)``) is solved
    for one model parameter (``p``, ``C_mq``, ``C_m0``, ``C_n0``, ``J_XZ``,
    ``J_XY``), substituted into :func:`trim_symbolic`, and the result
    simplified; every other parameter cancels.

    Returns
    -------
    sympy.Expr
        ``ξ_T`` in the symbols of :func:`symrv.symbolic.symbols.ratio_symbols`
        (``p > 0``, statically stable vehicle).

    Raises
    ------
    RuntimeError
        If a model parameter survives the elimination.

    Examples
    --------
    >>> from symrv.symbolic.symbols import ratio_symbols
    >>> from symrv.symbolic.trim import ratio_form
    >>> sorted(map(str, ratio_form().free_symbols)) == sorted(ratio_symbols())
    True
    """
    s = SYM
    r = ratio_symbols()
    w = trim_working_symbols()
    # Work in the statically stable, p > 0 region so that the square roots simplify.
    p_pos = w["p_pos"]
    pos = {
        s.Cm_alpha: -w["mCma"],
        s.It: s.Ix + w["dI"],
        s.p: p_pos,
    }
    defs = {k: v.xreplace(pos) for k, v in ratio_definitions().items()}
    solve_for = {
        "lam": p_pos,
        "mu": s.Cm_q,
        "alpha_TR": s.Cm0,
        "beta_TR": s.Cn0,
        "delta_alpha": s.Jxz,
        "delta_beta": s.Jxy,
    }
    subs: dict[sp.Symbol, sp.Expr] = {}
    for name, target in solve_for.items():
        sol = sp.solve(sp.Eq(r[name], defs[name]), target, dict=True)
        if len(sol) != 1:
            raise RuntimeError(f"cannot solve the definition of {name} for {target}")
        subs[target] = sol[0][target]
    xi = trim_symbolic().xreplace(pos).subs(subs)
    xi = sp.simplify(sp.factor(sp.together(xi)))
    leftover = xi.free_symbols - set(r.values())
    if leftover:
        raise RuntimeError(f"ratio form did not eliminate {sorted(map(str, leftover))}")
    return xi


@derived("the trim of the unsymmetrical pair (seed 004)")
def pair_trim_symbolic() -> tuple[sp.Expr, sp.Expr]:
    """Derive the trim of the unsymmetrical pair (seed 004 Ref. 7, docs/equations.md H4-EQ-35..38).

    The static part of seed 004 Eqs. 1–2, ``B_α α + E_α β = F_α`` and
    ``E_β α + B_β β = F_β``, solved by Cramer's rule.

    Returns
    -------
    tuple of sympy.Expr
        ``(α_T, β_T)`` in the symbols of :func:`symrv.symbolic.symbols.pair_symbols`.

    Examples
    --------
    >>> from symrv.symbolic.trim import pair_trim_symbolic
    >>> alpha_T, beta_T = pair_trim_symbolic()
    >>> str(alpha_T)
    '(B_beta*F_alpha - E_alpha*F_beta)/(B_alpha*B_beta - E_alpha*E_beta)'
    """
    P = pair_symbols()
    w = trim_working_symbols()
    a, b = w["a_T"], w["b_T"]
    sol = sp.solve(
        [
            P["B_alpha"] * a + P["E_alpha"] * b - P["F_alpha"],
            P["E_beta"] * a + P["B_beta"] * b - P["F_beta"],
        ],
        [a, b],
        dict=True,
    )[0]
    return sp.factor(sol[a]), sp.factor(sol[b])
