"""The linear pitch/yaw pair in state form and its characteristic quartic, derived (seed 004).

The derived coupled pitch/yaw pair of seed 004 (Eqs. 1–2,
:func:`symrv.symbolic.reduce.pitch_yaw_equations`) at frozen speed, density
and roll rate, written in the state ``(α, β, q, r)`` through the derived
linear kinematics ``q = α̇ + pβ − a_α α``, ``r = −β̇ + pα + a_β β``
(:func:`symrv.symbolic.reduce.kinematic_relations`):
:func:`symbolic_linear_model`.  Its characteristic polynomial is the
determinant of the 2×2 second-order system (seed 004 Eq. 7), derived, not
typed.

The quartic ``m⁴ + c m³ + f m² + k m + ℓ``:

* ``characteristic_quartic()`` — the exact determinant, normalised by its
  leading coefficient ``1 − C_α C_β``: the characteristic polynomial of
  the state matrix for any ``J_YZ``;
* ``characteristic_quartic(inertia_coupling=False)`` — seed 004 Eq. 7, with
  the products containing ``C_α = J_YZ/I_Y``, ``C_β = J_YZ/I_Z`` neglected.

The numbers of a vehicle are in :mod:`symrv.linear`.
"""

from __future__ import annotations

__all__ = [
    "SymbolicLinearModel",
    "characteristic_quartic",
    "quartic_in_pair_coefficients",
    "symbolic_linear_model",
]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic import reduce
from symrv.symbolic.symbols import SYM, characteristic_root, pair_symbols


@derived("the quartic in the pair coefficients (seed 004 Eq. 7)")
def quartic_in_pair_coefficients(inertia_coupling: bool = True) -> dict[str, sp.Expr]:
    """Derive seed 004 Eq. 7 in terms of the pair coefficients ``A_α`` … ``E_β``.

    ``det [[m² + A_α m + B_α, C_α m² + D_α m + E_α], [C_β m² + D_β m + E_β,
    m² + A_β m + B_β]]`` expanded in ``m`` and normalised by its ``m⁴``
    coefficient.

    Parameters
    ----------
    inertia_coupling : bool, optional
        Keep the products containing ``C_α``, ``C_β`` (exact); ``False``
        drops them as seed 004 does.

    Returns
    -------
    dict
        ``c``, ``f``, ``k``, ``l`` as expressions of the pair symbols.

    Examples
    --------
    >>> from symrv.symbolic.pitch_yaw import quartic_in_pair_coefficients
    >>> quartic_in_pair_coefficients(inertia_coupling=False)["c"]
    A_alpha + A_beta
    """
    P = pair_symbols()
    mm = characteristic_root()
    C_a, C_b = (P["C_alpha"], P["C_beta"]) if inertia_coupling else (0, 0)
    M = sp.Matrix(
        [
            [
                mm**2 + P["A_alpha"] * mm + P["B_alpha"],
                C_a * mm**2 + P["D_alpha"] * mm + P["E_alpha"],
            ],
            [C_b * mm**2 + P["D_beta"] * mm + P["E_beta"], mm**2 + P["A_beta"] * mm + P["B_beta"]],
        ]
    )
    poly = sp.Poly(sp.expand(M.det()), mm)
    coeffs = poly.all_coeffs()
    lead = coeffs[0]
    names = ("c", "f", "k", "l")
    return {
        n: sp.simplify(c / lead) if inertia_coupling else sp.expand(c / lead)
        for n, c in zip(names, coeffs[1:], strict=True)
    }


@derived("the characteristic quartic (seed 004 Eq. 7)")
def characteristic_quartic(inertia_coupling: bool = True) -> dict[str, sp.Expr]:
    """The characteristic quartic of the derived pitch/yaw pair (seed 004 Eq. 7).

    Parameters
    ----------
    inertia_coupling : bool, optional
        See :func:`quartic_in_pair_coefficients`.

    Returns
    -------
    dict
        ``c``, ``f``, ``k``, ``l`` as expressions of the glossary symbols.

    Examples
    --------
    >>> from symrv.symbolic.pitch_yaw import characteristic_quartic
    >>> from symrv.symbolic.symbols import SYM
    >>> q = characteristic_quartic()
    >>> sorted(q), SYM.p in q["f"].free_symbols
    (['c', 'f', 'k', 'l'], True)
    """
    pair = reduce.pitch_yaw_equations().coefficients
    subs = {symbol: pair[name] for name, symbol in pair_symbols().items()}
    return {n: e.xreplace(subs) for n, e in quartic_in_pair_coefficients(inertia_coupling).items()}


@dataclass(frozen=True)
class SymbolicLinearModel:
    """The linear model as SymPy expressions of named symbols.

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(alpha, beta, q, r)``.
    A : sympy.Matrix
        State matrix.
    B : sympy.Matrix
        Input matrix of the forcing ``(F_α, F_β)`` of seed 004 Eqs. 1–2.
    forcing : tuple of sympy.Expr
        ``F_α``, ``F_β`` in the glossary symbols.
    quartic : dict
        ``c, f, k, l`` (exact determinant).
    """

    state: tuple[sp.Symbol, ...]
    A: sp.Matrix
    B: sp.Matrix
    forcing: tuple[sp.Expr, sp.Expr]
    quartic: dict[str, sp.Expr]


@derived("the linear pitch/yaw model (seed 004 Eqs. 1-7)")
def symbolic_linear_model() -> SymbolicLinearModel:
    """Derive the linear pitch/yaw model in the state ``(α, β, q, r)`` (seed 004 Eqs. 1–7).

    The pair ``M ẍ₂ + C ẋ₂ + K x₂ = F`` in ``x₂ = (α, β)`` as a first-order
    system in ``(α, β, α̇, β̇)``, then written in ``(α, β, q, r)`` through the
    derived linear kinematics.

    Returns
    -------
    SymbolicLinearModel
        State, ``A``, ``B``, forcing and the exact quartic.

    Examples
    --------
    >>> from symrv.symbolic.pitch_yaw import symbolic_linear_model
    >>> model = symbolic_linear_model()
    >>> model.state, model.A.shape, model.B.shape
    ((alpha, beta, q, r), (4, 4), (4, 2))
    """
    s = SYM
    pair = reduce.pitch_yaw_equations().coefficients
    q_lin, r_lin = reduce.kinematic_relations()
    # T maps (α, β, α̇, β̇) to (α, β, q, r).
    x2 = (s.alpha, s.beta, s.alphadot, s.betadot)
    T = sp.Matrix(
        [
            [1, 0, 0, 0],
            [0, 1, 0, 0],
            [sp.diff(q_lin, v) for v in x2],
            [sp.diff(r_lin, v) for v in x2],
        ]
    )
    Mmat = sp.Matrix([[1, pair["C_alpha"]], [pair["C_beta"], 1]])
    Cmat = sp.Matrix([[pair["A_alpha"], pair["D_alpha"]], [pair["D_beta"], pair["A_beta"]]])
    Kmat = sp.Matrix([[pair["B_alpha"], pair["E_alpha"]], [pair["E_beta"], pair["B_beta"]]])
    Minv = Mmat.inv()
    Ac = sp.zeros(4, 4)
    Ac[0, 2] = Ac[1, 3] = 1
    Ac[2:, :2] = -Minv * Kmat
    Ac[2:, 2:] = -Minv * Cmat
    Bc = sp.zeros(4, 2)
    Bc[2:, :] = Minv
    Tinv = T.inv()
    A = (T * Ac * Tinv).applyfunc(sp.simplify)
    B = (T * Bc).applyfunc(sp.simplify)
    return SymbolicLinearModel(
        state=(s.alpha, s.beta, s.q, s.r),
        A=A,
        B=B,
        forcing=(pair["F_alpha"], pair["F_beta"]),
        quartic=characteristic_quartic(True),
    )
