r"""Roll torque of asymmetric rolling vehicles: amplification, lock-in, inertia difference.

Seed 000 (Glover 1965) Eqs. 9–21, and the roll torques of seed 001
(Hodapp & Clark 1971, Eq. 6 and the mass-asymmetry result HC-EQ-8), derived
from symrv's symbolic model.  Nothing here is typed from the papers; the
tests compare every result with the printed forms.

Trim roll torque (:func:`trim_roll_symbolic`)
    The complex angle-of-attack equation ``ξ̈ + Āξ̇ + B̄ξ = C̄`` (seed 001
    Eq. 1) is formed from the coupled pitch/yaw pair of
    :func:`symrv.symbolic.reduce.pitch_yaw_equations` in the symmetric limit,
    with one of two truncations of the homogeneous part:

    * Glover's (the default, ``drag=False, second_order=True``): no drag
      deceleration in ``ξ̇`` and terms to second order in the aerodynamic
      rate tag, which keeps the damping × lift product ``−F_α M_q/(MVI)``
      of Glover's ``E`` (Eq. 13);
    * seed 001's (``drag=True, second_order=False``): exactly seed 001 Eq. 1.

    The quasi-steady trim ``ξ_T = C̄/B̄`` (seed 001 Eq. 2) is put into the
    model's external roll moment ``M_X = −y_cg F_z + z_cg F_y`` (seed 001
    Eq. 6 with the inertial roll torques of products of inertia left out):
    ``ṗ = M_X/I_X``.

Glover's variables, derived from ``B̄`` and the ``p = 0`` trim
    ``E = B̄(p = 0)`` (Eq. 13); ``B = E − Re B̄``, which the code verifies is
    ``p²(1 − I_X/I)`` (Eq. 12); ``D = Im B̄ /(p [E(1 − I_X/I)]^½)`` (Eq. 14);
    ``ṗ_0``, the roll acceleration of the ``p = 0`` trim force acting with
    the c.g. offset (Eq. 9); ``ṗ_0∥``, that of the same trim turned by 90°
    about X; and ``cot ψ_0 = ṗ_0∥/ṗ_0`` (Eq. 15), the ratio of the in-plane
    to the out-of-plane component of the ``p = 0`` trim force, "plane"
    being the plane of the X axis and the c.g. offset.

Amplification (:func:`amplification_symbolic`)
    Without products of inertia ``C̄`` does not depend on ``p``, so
    ``ξ_T = ξ_T0 /(B̄/E)`` with ``B̄/E = (1 − B/E) ± iD(B/E)^½``.  ``M_X`` is
    real-linear in ``ξ``; with ``1/(B̄/E) = u + iv`` this gives
    ``ṗ = u ṗ_0 + v ṗ_0∥`` and ``G = ṗ/ṗ_0 = u + v cot ψ_0``: Glover's
    Eq. 11.  ``ṗ = v ṗ_0∥`` is the ``C_m0 = 0`` case (Eq. 18), and the root
    of the numerator of ``G`` is the roll equilibrium (Eqs. 16, 17).

Inertia difference (:func:`roll_oscillation_symbolic`)
    The torque-free Euler equations to first order in ``(I_Y − I_Z)`` and
    ``R²`` (Eqs. 19–21).

Conventions: SI units.  ``D > 0`` for a damped body; Glover's ``±`` is the
argument ``sign`` = sign(p); ``±D`` is seed 001's damping ratio ``μ``
(which carries the sign of ``p``) when ``C_A`` and the Magnus moment are
neglected, and ``B/E`` is ``λ²`` with ``p_cr² = E/(1 − I_X/I)`` (cross-paper
identity X-3).  Glover's lateral offset ``δΔx`` (``δ = ε + Δy/Δx``) is the
model's ``y_cg``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import sympy as sp

from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.symbolic.symbols import SYM

__all__ = [
    "AmplificationDerivation",
    "AmplificationParameters",
    "RollOscillation",
    "RollOscillationDerivation",
    "TrimRoll",
    "amplification_G",
    "amplification_in_plane",
    "amplification_parameters",
    "amplification_symbolic",
    "cot_psi0",
    "damping_D",
    "equilibrium_B_over_E",
    "equilibrium_roll_rate",
    "pdot0",
    "pdot0_in_plane",
    "quasi_steady_pdot",
    "resonance_roll_rate",
    "roll_acceleration",
    "roll_oscillation",
    "roll_oscillation_symbolic",
    "spin_stiffness_B",
    "stiffness_E",
    "trim_roll_symbolic",
]

ArrayLike = Any


# ---------------------------------------------------------------------------
# Truncation rules (tags of symrv.symbolic.symbols)
# ---------------------------------------------------------------------------
def _keep_first_order(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eps] + e[s.sigma] <= 1 and e[s.eta] == 0


def _keep_second_order(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eps] <= 2 and e[s.eta] == 0 and e[s.sigma] == 0


def _glover_asymmetries() -> dict[sp.Symbol, int]:
    """Asymmetries outside Glover's Eqs. 9–15 (products of inertia, C_Y0, C_Z0, roll moments)."""
    s = SYM
    return {s.Jxy: 0, s.Jxz: 0, s.CY0: 0, s.CZ0: 0, s.Cl0: 0, s.Cl_p: 0}


def _real_imag(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Split an expression linear in ``I`` (real symbols otherwise) into its parts."""
    e = sp.expand(expr)
    im = e.coeff(sp.I)
    re = sp.expand(e - sp.I * im)
    if re.has(sp.I) or im.has(sp.I):
        raise RuntimeError(f"expression is not linear in the imaginary unit: {expr}")
    return re, im


def _independent_of(expr: sp.Expr, x: sp.Symbol) -> bool:
    return sp.expand(sp.diff(expr, x)) == 0


# ---------------------------------------------------------------------------
# Trim roll torque
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class TrimRoll:
    """Quasi-steady trim and its roll torque, derived (seed 001 Eqs. 1, 2, 6; seed 000 Eqs. 9–15).

    Attributes
    ----------
    A_bar, B_bar, C_bar : sympy.Expr
        Coefficients of ``ξ̈ + Āξ̇ + B̄ξ = C̄`` for the symmetric vehicle.
    alpha_T, beta_T : sympy.Expr
        Real and imaginary parts of ``ξ_T = C̄/B̄ = β_T + iα_T``.
    M_X : sympy.Expr
        External roll moment at the trim, N·m (all asymmetries of the model).
    pdot : sympy.Expr
        ``M_X/I_X``, rad/s².
    E, B, D : sympy.Expr
        Glover's stiffness (Eq. 13), spin term ``p²(1 − I_X/I)`` (Eq. 12)
        and damping ratio (Eq. 14), derived from ``B̄``.
    alpha_T0, beta_T0 : sympy.Expr
        The trim at ``p = 0``.
    pdot0, pdot0_in_plane : sympy.Expr
        Roll acceleration of the ``p = 0`` trim (Eq. 9) and of the same trim
        turned by 90° about X, without products of inertia, force constants
        ``C_Y0, C_Z0`` or roll moments ``C_l0, C_lp`` (Glover's asymmetries).
    cot_psi0 : sympy.Expr
        ``pdot0_in_plane / pdot0`` (Eq. 15).
    drag, second_order : bool
        The truncation used.
    """

    A_bar: sp.Expr
    B_bar: sp.Expr
    C_bar: sp.Expr
    alpha_T: sp.Expr
    beta_T: sp.Expr
    M_X: sp.Expr
    pdot: sp.Expr
    E: sp.Expr
    B: sp.Expr
    D: sp.Expr
    alpha_T0: sp.Expr
    beta_T0: sp.Expr
    pdot0: sp.Expr
    pdot0_in_plane: sp.Expr
    cot_psi0: sp.Expr
    drag: bool
    second_order: bool


def _complex_coefficients(coeffs: Mapping[str, sp.Expr]) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(β row) + i (α row) of the symmetric pair: ``Ā = A + iD_α``, ``B̄ = B + iE_α``."""
    checks = {
        "A_beta - A_alpha": coeffs["A_beta"] - coeffs["A_alpha"],
        "B_beta - B_alpha": coeffs["B_beta"] - coeffs["B_alpha"],
        "D_beta + D_alpha": coeffs["D_beta"] + coeffs["D_alpha"],
        "E_beta + E_alpha": coeffs["E_beta"] + coeffs["E_alpha"],
        "C_alpha": coeffs["C_alpha"],
        "C_beta": coeffs["C_beta"],
    }
    for name, value in checks.items():
        if sp.expand(value) != 0:
            raise RuntimeError(f"the symmetric pair is not of complex form: {name} = {value}")
    A = sp.expand(coeffs["A_alpha"] + sp.I * coeffs["D_alpha"])
    B = sp.expand(coeffs["B_alpha"] + sp.I * coeffs["E_alpha"])
    C = sp.expand(coeffs["F_beta"] + sp.I * coeffs["F_alpha"])
    return A, B, C


@derived("the quasi-steady trim and roll torque (seed 001)")
def trim_roll_symbolic(drag: bool = False, second_order: bool = True) -> TrimRoll:
    """Derive the quasi-steady trim and its roll torque (seed 001 Eqs. 1, 2, 6; seed 000 Eqs. 9–15).

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration in ``ξ̇`` (seed 001 does, Glover does not).
    second_order : bool, optional
        Keep the homogeneous part to second order in the aerodynamic rate
        tag (Glover's ``E``, Eq. 13, has the damping × lift product).

    Returns
    -------
    TrimRoll
        ``ξ_T``, ``M_X`` and ``ṗ`` in the glossary symbols, and Glover's
        ``E``, ``B``, ``D``, ``ṗ_0``, ``cot ψ_0``.

    Raises
    ------
    RuntimeError
        If the derived equations lack the structure the definitions rest on
        (``B ∝ p²``, ``Im B̄ ∝ p``, ``C̄`` independent of ``p`` without
        products of inertia).
    """
    from symrv.symbolic.reduce import (
        pitch_yaw_equations,
        roll_equation,
        symmetric_vehicle_substitutions,
    )

    s = SYM
    rule = _keep_second_order if second_order else _keep_first_order
    pair = pitch_yaw_equations(homogeneous=rule, drag=drag)
    sym = symmetric_vehicle_substitutions()
    coeffs = {k: sp.expand(v.xreplace(sym)) for k, v in pair.coefficients.items()}
    A, B_bar, C = _complex_coefficients(coeffs)

    Br, Bi = _real_imag(B_bar)
    Cr, Ci = _real_imag(C)
    den = Br**2 + Bi**2
    beta_T = (Cr * Br + Ci * Bi) / den
    alpha_T = (Ci * Br - Cr * Bi) / den

    M_X_lin = sp.expand(roll_equation().M_X.xreplace(sym))
    M_X = M_X_lin.xreplace({s.alpha: alpha_T, s.beta: beta_T})

    # Glover's variables (Eqs. 12-14) from the derived B-bar.
    E = sp.expand(Br.subs(s.p, 0))
    B = sp.expand(E - Br)
    spin = sp.expand(B / s.p**2)
    if not _independent_of(spin, s.p):
        raise RuntimeError(f"E − Re B̄ is not proportional to p²: {B}")
    damping = sp.expand(Bi / s.p)
    if not _independent_of(damping, s.p):
        raise RuntimeError(f"Im B̄ is not proportional to p: {Bi}")
    D = damping / sp.sqrt(E * spin)

    # p = 0 trim and its torques with Glover's asymmetries (Eqs. 7-9, 15).
    glover = _glover_asymmetries()
    Cr0, Ci0 = Cr.xreplace(glover), Ci.xreplace(glover)
    if not (_independent_of(Cr0, s.p) and _independent_of(Ci0, s.p)):
        raise RuntimeError(f"C̄ depends on p without products of inertia: {C}")
    beta0, alpha0 = Cr0 / E, Ci0 / E
    torque = M_X_lin.xreplace(glover)
    pdot0 = sp.together(torque.xreplace({s.alpha: alpha0, s.beta: beta0}) / s.Ix)
    # i ξ0 = −α0 + i β0: the p = 0 trim turned by +90° about X.
    pdot0_in = sp.together(torque.xreplace({s.alpha: beta0, s.beta: -alpha0}) / s.Ix)
    return TrimRoll(
        A_bar=A,
        B_bar=B_bar,
        C_bar=C,
        alpha_T=alpha_T,
        beta_T=beta_T,
        M_X=M_X,
        pdot=M_X / s.Ix,
        E=E,
        B=B,
        D=D,
        alpha_T0=alpha0,
        beta_T0=beta0,
        pdot0=pdot0,
        pdot0_in_plane=pdot0_in,
        cot_psi0=sp.cancel(pdot0_in / pdot0),
        drag=drag,
        second_order=second_order,
    )


# ---------------------------------------------------------------------------
# Amplification factor G (seed 000 Eqs. 10-18)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class AmplificationDerivation:
    """Glover's roll amplification in dimensionless form, derived (seed 000 Eqs. 10–18).

    Attributes
    ----------
    B_over_E, D, cot_psi0, sign, k : sympy.Symbol
        The variables: ``B/E`` (``= λ²``), ``D``, ``cot ψ_0``, the ``±``
        (``sign`` = ±1) and ``k = ±D cot ψ_0``.
    u, v : sympy.Expr
        Real and imaginary parts of ``E/B̄``: ``ṗ = u ṗ_0 + v ṗ_0∥``.
    G : sympy.Expr
        ``u + v cot ψ_0`` (Eq. 11).
    numerator, denominator : sympy.Expr
        Of ``G``.
    equilibrium : sympy.Expr
        ``(B/E)_e`` in ``k``: the positive root of the numerator (Eq. 16).
    equilibrium_stable : sympy.Expr
        The same root written without cancellation for ``k ≥ 0``.
    equilibrium_small : sympy.Expr
        Its expansion to first order in ``k`` (Eq. 17).
    """

    B_over_E: sp.Symbol
    D: sp.Symbol
    cot_psi0: sp.Symbol
    sign: sp.Symbol
    k: sp.Symbol
    u: sp.Expr
    v: sp.Expr
    G: sp.Expr
    numerator: sp.Expr
    denominator: sp.Expr
    equilibrium: sp.Expr
    equilibrium_stable: sp.Expr
    equilibrium_small: sp.Expr


@derived("the roll amplification G (seed 000)")
def amplification_symbolic() -> AmplificationDerivation:
    """Derive Glover's amplification factor ``G`` and its roll equilibrium (seed 000 Eqs. 10–18).

    From :func:`trim_roll_symbolic` (Glover's truncation): the derived
    ``B̄`` is checked to be ``E[(1 − B/E) + i sign(p) D (B/E)^½]`` (Eqs.
    12–14), ``C̄`` to be independent of ``p`` (no products of inertia) and
    the roll moment to be real-linear in ``ξ``; then ``ξ_T = ξ_T0 E/B̄``
    gives ``ṗ = u ṗ_0 + v ṗ_0∥`` with ``u + iv = E/B̄``, ``G = u + v cot ψ_0``
    (Eq. 11), the ``C_m0 = 0`` limit ``ṗ = v ṗ_0∥`` (Eq. 18) and the zero
    of ``G`` (Eqs. 16, 17).

    Returns
    -------
    AmplificationDerivation
        The dimensionless forms.

    Raises
    ------
    RuntimeError
        If a structural check fails.
    """
    s = SYM
    tr = trim_roll_symbolic()
    X = sp.Symbol("B_over_E", nonnegative=True)
    Dsym = sp.Symbol("D", real=True)
    c = sp.Symbol("cot_psi0", real=True)
    sg = sp.Symbol("sign", real=True)
    k = sp.Symbol("k", real=True)

    # B̄/E = (1 − B/E) + i (Im B̄/E); Im B̄/E = sign(p) D (B/E)^½ by the definition
    # of D, because B = p² (B/p²) with B/p² independent of p (checked in trim_roll_symbolic).
    Br, Bi = _real_imag(tr.B_bar)
    if sp.expand(Br - (tr.E - tr.B)) != 0:
        raise RuntimeError("Re B̄ ≠ E − B")
    spin = sp.expand(tr.B / s.p**2)
    if sp.expand(Bi - s.p * tr.D * sp.sqrt(tr.E * spin)) != 0:
        raise RuntimeError("Im B̄ ≠ p D [E(1 − I_X/I)]^½")
    normalised = (1 - X) + sp.I * sg * Dsym * sp.sqrt(X)

    # Real-linearity of the roll moment in ξ: M_X(ξ w) = u M_X(ξ) + v M_X(i ξ).
    from symrv.symbolic.reduce import roll_equation, symmetric_vehicle_substitutions

    a0, b0, us, vs = sp.symbols("a0 b0 u_ v_", real=True)
    M = sp.expand(
        roll_equation()
        .M_X.xreplace(symmetric_vehicle_substitutions())
        .xreplace(_glover_asymmetries())
    )

    def at(z: sp.Expr) -> sp.Expr:
        zr, zi = _real_imag(z)
        return M.xreplace({s.beta: zr, s.alpha: zi})

    xi0 = b0 + sp.I * a0
    lhs = at(sp.expand(xi0 * (us + sp.I * vs)))
    rhs = us * at(xi0) + vs * at(sp.expand(sp.I * xi0))
    if sp.expand(lhs - rhs) != 0:
        raise RuntimeError("the roll moment is not real-linear in ξ")

    re_n, im_n = _real_imag(normalised)
    den = (re_n**2 + im_n**2).subs(sg**2, 1)  # |B̄/E|², kept factored (no cancellation at 1)
    if sp.expand(normalised * (re_n - sp.I * im_n) - den).subs(sg**2, 1) != 0:
        raise RuntimeError("|B̄/E|² does not match the conjugate product")
    u = re_n / den
    v = -im_n / den
    G = sp.together(u + v * c)
    num, dnm = sp.fraction(G)

    x = sp.Symbol("x", positive=True)  # (B/E)^½
    num_x = sp.expand(num.subs(X, x**2).subs(c, k / (sg * Dsym)))
    poly = sp.Poly(num_x, x)
    roots = sp.solve(num_x, x)
    positive = [r for r in roots if r.subs(k, 0).is_positive]
    if len(positive) != 1:
        raise RuntimeError(f"no unique positive equilibrium root among {roots}")
    other = next(r for r in roots if r is not positive[0])
    c2, _, c0 = poly.all_coeffs()
    x_e = positive[0]
    x_stable = sp.simplify(c0 / (c2 * other))  # Vieta: x₊ x₋ = c0/c2
    X_e = sp.expand(x_e**2)
    X_small = sp.series(X_e, k, 0, 2).removeO()
    return AmplificationDerivation(
        B_over_E=X,
        D=Dsym,
        cot_psi0=c,
        sign=sg,
        k=k,
        u=u,
        v=v,
        G=G,
        numerator=num,
        denominator=dnm,
        equilibrium=X_e,
        equilibrium_stable=x_stable**2,
        equilibrium_small=X_small,
    )


@lru_cache(maxsize=1)
def _amplification_numeric() -> dict[str, Callable[..., Any]]:
    from symrv.numeric.bridge import to_numpy

    a = amplification_symbolic()
    X, D, c, sg, k = a.B_over_E, a.D, a.cot_psi0, a.sign, a.k
    g, v = to_numpy([a.G], [X, D, c, sg]), to_numpy([a.v], [X, D, sg])
    eq = to_numpy([a.equilibrium, a.equilibrium_stable, a.equilibrium_small], [k])
    return {"G": g, "v": v, "equilibrium": eq}


def _as_float_or_array(x: np.ndarray) -> float | np.ndarray:
    arr = np.asarray(x, dtype=float)
    return float(arr) if arr.ndim == 0 else arr


def _check_sign(sign: ArrayLike) -> np.ndarray:
    sg = np.asarray(sign, dtype=float)
    if not np.all((sg == 1.0) | (sg == -1.0)):
        raise ValueError(f"sign = {sign!r}: expected +1 (p > 0) or −1 (p < 0)")
    return sg


def _check_B_over_E(B_over_E: ArrayLike) -> np.ndarray:
    X = np.asarray(B_over_E, dtype=float)
    if not np.all(np.isfinite(X)) or np.any(X < 0):
        raise ValueError(f"B_over_E = {B_over_E!r}: expected finite values ≥ 0 (B/E = λ²)")
    return X


def _check_finite(name: str, value: ArrayLike) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {value!r}: expected finite values")
    return arr


def _check_resonance(X: np.ndarray, D: np.ndarray) -> None:
    X, D = np.broadcast_arrays(X, D)
    if np.any((X == 1.0) & (D == 0.0)):
        raise ValueError(
            "unbounded roll amplification: undamped (D = 0) roll-yaw resonance (B/E = 1)"
        )


def amplification_G(
    B_over_E: ArrayLike, D: ArrayLike, cot_psi0: ArrayLike, sign: ArrayLike = 1
) -> float | np.ndarray:
    r"""Roll amplification factor ``G = ṗ/ṗ_0`` (seed 000 Eq. 11; docs/api.md).

    .. math:: G = \frac{1 - B/E - (\pm D\cot\psi_0)(B/E)^{1/2}}{(1 - B/E)^2 + D^2 B/E}

    evaluated from the derived expression of :func:`amplification_symbolic`.
    ``G(0) = 1``; ``G(1) = −(±cot ψ_0)/D``; ``G → −E/B → 0⁻`` for
    ``B/E → ∞``.

    Parameters
    ----------
    B_over_E : float or array_like
        ``B/E = p²(1 − I_X/I)/E`` (``= λ²`` of seed 001), ≥ 0, finite.
    D : float or array_like
        Damping ratio (Eq. 14; ``> 0`` for a damped body).
    cot_psi0 : float or array_like
        In-plane over out-of-plane ``p = 0`` trim force (Eq. 15).
    sign : int or array_like, optional
        Glover's ``±``: ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.

    Returns
    -------
    float or numpy.ndarray
        ``G``; arrays broadcast.

    Raises
    ------
    ValueError
        For ``B/E < 0`` or non-finite input, ``sign`` not ±1, and at the
        undamped resonance ``D = 0``, ``B/E = 1``, where ``G`` is unbounded
        (``0/0`` in Eq. 11, ``→ ±∞`` on every approach): the function raises
        there rather than return an infinity of undetermined sign.
    """
    X = _check_B_over_E(B_over_E)
    Dv = _check_finite("D", D)
    c = _check_finite("cot_psi0", cot_psi0)
    sg = _check_sign(sign)
    _check_resonance(X, Dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = _amplification_numeric()["G"](X, Dv, c, sg)[0]
    shape = np.broadcast_shapes(X.shape, Dv.shape, c.shape, sg.shape)
    return _as_float_or_array(np.broadcast_to(out, shape))


def amplification_in_plane(
    B_over_E: ArrayLike, D: ArrayLike, sign: ArrayLike = 1
) -> float | np.ndarray:
    r"""Factor of the in-plane ``p = 0`` torque: ``ṗ = G_∥ ṗ_0∥`` if ``C_m0 = 0`` (seed 000 Eq. 18).

    .. math:: G_\parallel = -\frac{(\pm D)(B/E)^{1/2}}{(1 - B/E)^2 + D^2 B/E}

    the imaginary part of ``E/B̄`` (:func:`amplification_symbolic`); in
    general ``ṗ = ṗ_0 G(cot ψ_0 = 0) + ṗ_0∥ G_∥``.  With ``ṗ_0∥ = −g_X (Wd/I_X)
    δ(δΔx/d − C_n0/C_A)`` it is Glover's Eq. 18, and with ``B/E = λ²``,
    ``±D = μ`` seed 001's mass-asymmetry roll (HC-EQ-8).  Its sign is
    ``−sign`` for ``D > 0``: the in-plane torque always opposes ``p``.

    Parameters
    ----------
    B_over_E : float or array_like
        ``B/E`` (≥ 0, finite).
    D : float or array_like
        Damping ratio (Eq. 14).
    sign : int or array_like, optional
        ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.

    Returns
    -------
    float or numpy.ndarray
        ``G_∥``.

    Raises
    ------
    ValueError
        As :func:`amplification_G` (also unbounded at ``D = 0``, ``B/E = 1``).
    """
    X = _check_B_over_E(B_over_E)
    Dv = _check_finite("D", D)
    sg = _check_sign(sign)
    _check_resonance(X, Dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = _amplification_numeric()["v"](X, Dv, sg)[0]
    shape = np.broadcast_shapes(X.shape, Dv.shape, sg.shape)
    return _as_float_or_array(np.broadcast_to(out, shape))


def equilibrium_B_over_E(
    D: ArrayLike, cot_psi0: ArrayLike, sign: ArrayLike = 1, exact: bool = True
) -> float | np.ndarray:
    r"""Roll equilibrium ``(B/E)_e`` where ``G = 0`` (seed 000 Eqs. 16, 17; docs/api.md).

    Exact (Eq. 16): the positive root ``x`` of ``1 − x² − kx = 0``,
    ``x = (B/E)^½``, ``k = ±D cot ψ_0``, i.e.
    ``(B/E)_e = ¼{[(D cot ψ_0)² + 4]^½ − (±D cot ψ_0)}²``, derived from the
    numerator of ``G`` and evaluated without cancellation for either sign of
    ``k``.  ``exact=False`` gives the first-order expansion
    ``1 − (±D cot ψ_0)`` (Eq. 17), which is only meaningful for small
    ``|D cot ψ_0|`` (it is negative for ``k > 1``).

    Parameters
    ----------
    D : float or array_like
        Damping ratio (Eq. 14).
    cot_psi0 : float or array_like
        Eq. 15.
    sign : int or array_like, optional
        ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.
    exact : bool, optional
        Eq. 16 (default) or Eq. 17.

    Returns
    -------
    float or numpy.ndarray
        ``(B/E)_e``; the roll rate there is ``p_e² = (B/E)_e E/(1 − I_X/I)``.

    Raises
    ------
    ValueError
        For non-finite input or ``sign`` not ±1.
    """
    Dv = _check_finite("D", D)
    c = _check_finite("cot_psi0", cot_psi0)
    sg = _check_sign(sign)
    k = sg * Dv * c
    full, stable, small = _amplification_numeric()["equilibrium"](k)
    if not exact:
        out = small
    else:
        out = np.where(k >= 0, stable, full)
    return _as_float_or_array(np.broadcast_to(out, np.shape(k)))


# ---------------------------------------------------------------------------
# Vehicle-level quantities
# ---------------------------------------------------------------------------
def _input_symbols() -> tuple[sp.Symbol, ...]:
    s = SYM
    names = (
        "m Ix I d S qbar V p CA CN_alpha Cm_alpha Cm_q Cm_alphadot Cm_p_beta "
        "Cl_p Cl0 Cm0 Cn0 CY0 CZ0 y_cg z_cg Jxy Jxz"
    ).split()
    return tuple(s[n] for n in names)


def _values(vehicle: Vehicle, condition: FlightCondition) -> list[float]:
    """Numbers for :func:`_input_symbols`; checks the symmetric-vehicle assumptions."""
    a = vehicle.aero
    if not math.isclose(vehicle.Iy, vehicle.Iz, rel_tol=1e-12):
        raise ValueError(
            f"Iy = {vehicle.Iy}, Iz = {vehicle.Iz}: the trim roll torque assumes I_Y = I_Z "
            "(seed 000, 'Aerodynamic trim conditions with I_Y = I_Z'; seed 001 assumption b)"
        )
    if vehicle.Jyz != 0.0:
        raise ValueError(f"Jyz = {vehicle.Jyz}: the symmetric complex equation needs J_YZ = 0")
    pairs = {
        "CY_beta": (a.CY_beta, -a.CN_alpha),
        "CZ_alpha": (a.CZ_alpha, -a.CN_alpha),
        "Cn_beta": (a.Cn_beta, -a.Cm_alpha),
        "Cn_r": (a.Cn_r, a.Cm_q),
        "Cn_betadot": (a.Cn_betadot, -a.Cm_alphadot),
        "Cn_p_alpha": (a.Cn_p_alpha, a.Cm_p_beta),
    }
    for name, (value, symmetric) in pairs.items():
        if not math.isclose(value, symmetric, rel_tol=1e-12, abs_tol=1e-15):
            raise ValueError(
                f"aero.{name} = {value}: the complex trim equation needs the axisymmetric "
                f"value {symmetric} (seed 001 assumption c)"
            )
    numbers = {
        "m": vehicle.mass,
        "Ix": vehicle.Ix,
        "I": vehicle.Iy,
        "d": vehicle.d,
        "S": vehicle.S,
        "qbar": condition.dynamic_pressure,
        "V": condition.velocity,
        "p": condition.roll_rate,
        "y_cg": vehicle.y_cg,
        "z_cg": vehicle.z_cg,
        "Jxy": vehicle.Jxy,
        "Jxz": vehicle.Jxz,
    }
    return [
        float(numbers[x.name]) if x.name in numbers else float(getattr(a, x.name))
        for x in _input_symbols()
    ]


@derived("the compiled trim roll torque (seed 001)")
def _vehicle_numeric(drag: bool, second_order: bool) -> Any:
    from symrv.numeric.bridge import to_casadi

    s = SYM
    tr = trim_roll_symbolic(drag, second_order)
    roll_moments = {s.Cl0: 0, s.Cl_p: 0}
    outputs = [
        tr.E,
        tr.B,
        tr.pdot0,
        tr.pdot0_in_plane,
        tr.pdot.xreplace(roll_moments),
        (tr.pdot - tr.pdot.xreplace(roll_moments)),
        tr.alpha_T,
        tr.beta_T,
        sp.expand(tr.B / s.p**2),
        sp.expand(_real_imag(tr.B_bar)[1] / s.p),  # Im B̄ / p = D [E(1 − I_X/I)]^½
    ]
    return to_casadi({"out": sp.Matrix(outputs)}, {"x": list(_input_symbols())}, name="trim_roll")


_OUT = (
    "E",
    "B",
    "pdot0",
    "pdot0_in_plane",
    "pdot",
    "pdot_roll_moments",
    "alpha_T",
    "beta_T",
    "spin",
    "damping",
)


def _evaluate(
    vehicle: Vehicle, condition: FlightCondition, drag: bool = False, second_order: bool = True
) -> dict[str, float]:
    values = np.asarray(_values(vehicle, condition), dtype=float)
    # IEEE semantics: a division by zero gives inf or nan, as NumPy's would
    out = np.asarray(_vehicle_numeric(drag, second_order)(x=values)["out"]).ravel()
    return {name: float(v) for name, v in zip(_OUT, out, strict=True)}


def _glover_inputs(vehicle: Vehicle) -> None:
    a = vehicle.aero
    if a.CY0 != 0.0 or a.CZ0 != 0.0:
        raise ValueError(
            f"aero.CY0 = {a.CY0}, aero.CZ0 = {a.CZ0}: constant force asymmetries are not part "
            "of Glover's Eqs. 9–15 (use roll_acceleration for the model's full torque)"
        )


def spin_stiffness_B(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's ``B = p²(1 − I_X/I)`` (seed 000 Eq. 12), derived as ``E − Re B̄``.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle (``I_Y = I_Z``, axisymmetric derivatives).
    condition : FlightCondition
        Speed, density, roll rate.

    Returns
    -------
    float
        ``B``, rad²/s².

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.
    """
    return _evaluate(vehicle, condition)["B"]


def stiffness_E(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's stiffness ``E = ω² − F_α M_q/(MVI)`` (seed 000 Eq. 13), derived as ``B̄(p = 0)``.

    ``ω² = −C_mα q'Sd/I``; the product of the pitch damping and the lift
    term makes ``E > ω²`` for ``C_mq < 0``.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``E``, rad²/s² (``> 0`` for a statically stable body).

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.
    """
    return _evaluate(vehicle, condition)["E"]


def damping_D(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's damping ``D`` (seed 000 Eq. 14), derived as ``Im B̄/(p[E(1 − I_X/I)]^½)``.

    ``D = [F_α(1 − I_X/I)/(MV) − M_q/I]/[E(1 − I_X/I)]^½``, with the Magnus
    moment ``C_mpβ`` if the vehicle has one (Glover neglects it).  It equals
    ``|μ|`` of seed 001 with ``C_A`` and Magnus neglected (X-3).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``D`` (dimensionless, ``> 0`` when damped).

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions, ``E ≤ 0``
        (statically unstable) or ``I_X ≥ I``.
    """
    out = _evaluate(vehicle, condition.replace(roll_rate=1.0))
    if not out["E"] > 0 or not out["spin"] > 0:
        raise ValueError(f"E = {out['E']}, 1 − I_X/I = {out['spin']}: D needs E > 0 and I_X < I")
    return out["damping"] / math.sqrt(out["E"] * out["spin"])


def pdot0(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll acceleration of the ``p = 0`` trim, ``−g_X W d C_m0 δ/(I_X C_A)`` (seed 000 Eq. 9).

    Derived as ``M_X/I_X`` at the ``p = 0`` trim ``ξ_T0 = C̄/E``: the trim
    force component perpendicular to the plane of the X axis and the c.g.
    offset, times the offset.  With the offset along Y (``y_cg = δΔx``) and
    ``g_X W = −C_A q'S`` it is Eq. 9; with ``C_A`` terms of ``C̄`` it is
    general.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle without constant force asymmetries ``C_Y0, C_Z0``.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``ṗ_0``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions.
    """
    _glover_inputs(vehicle)
    return _evaluate(vehicle, condition)["pdot0"]


def pdot0_in_plane(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll acceleration of the in-plane ``p = 0`` trim force turned by 90° (seed 000 Eqs. 15, 18).

    ``ṗ_0∥ = ṗ_0 cot ψ_0``; finite when ``C_m0 = 0`` (``ṗ_0 = 0``), where
    ``ṗ = ṗ_0∥ G_∥`` (:func:`amplification_in_plane`, Eq. 18).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle without constant force asymmetries.
    condition : FlightCondition
        Speed and density.

    Returns
    -------
    float
        ``ṗ_0∥``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions.
    """
    _glover_inputs(vehicle)
    return _evaluate(vehicle, condition)["pdot0_in_plane"]


def cot_psi0(vehicle: Vehicle, condition: FlightCondition) -> float:
    """``cot ψ_0 = (δ C_A Δx/d − C_n0)/C_m0`` (seed 000 Eq. 15), derived as ``ṗ_0∥/ṗ_0``.

    The ratio of the in-plane to the out-of-plane component of the ``p = 0``
    trim force (plane of the X axis and the c.g. offset); independent of the
    flight condition.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with a c.g. offset.
    condition : FlightCondition
        Speed and density.

    Returns
    -------
    float
        ``cot ψ_0``; ``±inf`` when the ``p = 0`` trim force lies in the plane
        (``ṗ_0 = 0``, e.g. ``C_m0 = 0`` in Eq. 15).

    Raises
    ------
    ValueError
        If both components vanish (no c.g. offset or no trim force).
    """
    out = _evaluate(vehicle, condition)
    _glover_inputs(vehicle)
    if out["pdot0"] == 0.0:
        if out["pdot0_in_plane"] == 0.0:
            raise ValueError("no roll torque at p = 0: the vehicle has no c.g. offset or trim")
        return math.copysign(math.inf, out["pdot0_in_plane"])
    return out["pdot0_in_plane"] / out["pdot0"]


def roll_acceleration(
    vehicle: Vehicle,
    condition: FlightCondition,
    *,
    drag: bool = False,
    second_order: bool = True,
    roll_moments: bool = False,
) -> float:
    """Roll acceleration ``M_X/I_X`` at the quasi-steady trim (seed 001 Eqs. 2, 6; seed 000 Eq. 10).

    The model's roll moment ``−y_cg F_z + z_cg F_y`` at ``ξ_T = C̄/B̄``
    (:func:`trim_roll_symbolic`), with every asymmetry of the model (c.g.
    offset, ``C_m0``, ``C_n0``, ``C_Y0``, ``C_Z0``, products of inertia in
    ``C̄``); the inertial roll torques of products of inertia (the bracket of
    seed 001 Eq. 6) are left out.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle (``I_Y = I_Z``, ``J_YZ = 0``, axisymmetric derivatives).
    condition : FlightCondition
        Speed, density and roll rate.
    drag : bool, optional
        Drag deceleration in ``ξ̇`` (seed 001; Glover neglects it).
    second_order : bool, optional
        Damping × lift products in ``B̄`` (Glover's ``E``).
    roll_moments : bool, optional
        Add the roll moments ``C_l0`` and ``C_lp p d/2V`` (Glover's Eq. 10
        neglects roll damping).

    Returns
    -------
    float
        ``ṗ``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.
    """
    out = _evaluate(vehicle, condition, drag, second_order)
    return out["pdot"] + (out["pdot_roll_moments"] if roll_moments else 0.0)


@dataclass(frozen=True)
class AmplificationParameters:
    """Glover's roll-amplification quantities at one flight condition (seed 000 Eqs. 9–18).

    Attributes
    ----------
    B, E : float
        Eqs. 12, 13, rad²/s².
    B_over_E : float
        ``B/E`` (``= λ²``).
    D : float
        Eq. 14.
    cot_psi0 : float
        Eq. 15 (``±inf`` when ``ṗ_0 = 0``).
    pdot0, pdot0_in_plane : float
        Eq. 9 and its in-plane counterpart, rad/s².
    sign : int
        Glover's ``±`` (``+1`` for ``p ≥ 0``).
    G : float
        Eq. 11 (``nan`` when ``ṗ_0 = 0``, where only ``pdot`` is defined).
    pdot : float
        ``ṗ = ṗ_0 G(cot ψ_0 = 0) + ṗ_0∥ G_∥`` (Eqs. 10, 11, 18), rad/s².
    """

    B: float
    E: float
    B_over_E: float
    D: float
    cot_psi0: float
    pdot0: float
    pdot0_in_plane: float
    sign: int
    G: float
    pdot: float


def amplification_parameters(
    vehicle: Vehicle, condition: FlightCondition
) -> AmplificationParameters:
    """Evaluate Glover's Eqs. 9–18 for a vehicle at a flight condition (seed 000).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with a c.g. offset, no ``C_Y0, C_Z0``.  Products
        of inertia give no ``p = 0`` roll torque (Eq. 8) and are not part of
        Eq. 11; :func:`roll_acceleration` includes their trim.
    condition : FlightCondition
        Speed, density and roll rate.

    Returns
    -------
    AmplificationParameters
        ``B, E, D, cot ψ_0, ṗ_0, G, ṗ``.

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions or ``E ≤ 0``.
    """
    _glover_inputs(vehicle)
    out = _evaluate(vehicle, condition)
    D = damping_D(vehicle, condition)
    X = out["B"] / out["E"]
    sign = 1 if condition.roll_rate >= 0 else -1
    p0, p0_in = out["pdot0"], out["pdot0_in_plane"]
    G_plane = amplification_G(X, D, 0.0, sign)
    G_in = amplification_in_plane(X, D, sign)
    if p0 == 0.0:
        cot, G = (math.copysign(math.inf, p0_in) if p0_in else math.nan), math.nan
    else:
        cot = p0_in / p0
        G = amplification_G(X, D, cot, sign)
    return AmplificationParameters(
        B=out["B"],
        E=out["E"],
        B_over_E=X,
        D=D,
        cot_psi0=cot,
        pdot0=p0,
        pdot0_in_plane=p0_in,
        sign=sign,
        G=G,
        pdot=p0 * G_plane + p0_in * G_in,
    )


def resonance_roll_rate(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll rate of roll-yaw resonance ``B/E = 1``: ``±[E/(1 − I_X/I)]^½`` (seed 000 Eqs. 12, 13).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density; the sign of its roll rate (``+`` for 0) is used.

    Returns
    -------
    float
        ``p`` at resonance, rad/s (``= p_cr`` of seed 001 with Glover's ``E``).

    Raises
    ------
    ValueError
        For ``E ≤ 0`` or ``I_X ≥ I``.
    """
    out = _evaluate(vehicle, condition.replace(roll_rate=1.0))
    if not out["E"] > 0 or not out["spin"] > 0:
        raise ValueError(f"E = {out['E']}, 1 − I_X/I = {out['spin']}: no resonance")
    return math.copysign(math.sqrt(out["E"] / out["spin"]), condition.roll_rate or 1.0)


def equilibrium_roll_rate(
    vehicle: Vehicle, condition: FlightCondition, exact: bool = True
) -> float:
    """Roll rate of the roll equilibrium ``G = 0`` (seed 000 Eqs. 16, 17).

    ``p_e = ±[(B/E)_e E/(1 − I_X/I)]^½`` on the branch of the sign of the
    condition's roll rate.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with ``ṗ_0 ≠ 0``.
    condition : FlightCondition
        Speed, density and (through its sign) roll rate.
    exact : bool, optional
        Eq. 16 (default) or Eq. 17.

    Returns
    -------
    float
        ``p_e``, rad/s.

    Raises
    ------
    ValueError
        For ``ṗ_0 = 0`` (no equilibrium other than ``p = 0``, Eq. 18), ``E ≤ 0``
        or ``(B/E)_e < 0`` (Eq. 17 outside its range).
    """
    par = amplification_parameters(vehicle, condition)
    if not math.isfinite(par.cot_psi0):
        raise ValueError("ṗ_0 = 0: the only roll equilibrium is p = 0 (seed 000 Eq. 18)")
    X_e = equilibrium_B_over_E(par.D, par.cot_psi0, par.sign, exact=exact)
    if X_e < 0:
        raise ValueError(f"(B/E)_e = {X_e} < 0: Eq. 17 is outside its small-D·cot ψ0 range")
    p_res = resonance_roll_rate(vehicle, condition)
    return p_res * math.sqrt(X_e)


# ---------------------------------------------------------------------------
# Torque-free roll oscillation of I_Y ≠ I_Z (seed 000 Eqs. 19-21)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class RollOscillationDerivation:
    """The ``(I_Y − I_Z)qr`` roll oscillation, derived (seed 000 Eqs. 19–21).

    Attributes
    ----------
    t, p_i, R, Ix, Iy, Iz : sympy.Symbol
        Time, initial roll rate, lateral rate, moments of inertia.
    q, r : sympy.Expr
        Zeroth-order lateral rates (``I_Z = I_Y``, ``p = p_i``; Eqs. 19, 20)
        from ``q = 0``, ``r = −R`` at ``t = 0``.
    delta_p : sympy.Expr
        ``p − p_i`` to first order in ``(I_Y − I_Z)`` (Eq. 21).
    amplitude : sympy.Expr
        ``p − p_i`` at its extreme (the coefficient of ``sin²``).
    period : sympy.Expr
        Period of ``delta_p``.
    coning_rate : sympy.Expr
        Rate at which the lateral-rate vector turns in the body, ``p_i(1 − I_X/I_Y)``.
    """

    t: sp.Symbol
    p_i: sp.Symbol
    R: sp.Symbol
    Ix: sp.Symbol
    Iy: sp.Symbol
    Iz: sp.Symbol
    q: sp.Expr
    r: sp.Expr
    delta_p: sp.Expr
    amplitude: sp.Expr
    period: sp.Expr
    coning_rate: sp.Expr


@derived("the roll oscillation of unequal inertias (seed 000)")
def roll_oscillation_symbolic() -> RollOscillationDerivation:
    """Derive the roll oscillation of unequal pitch and yaw inertias (seed 000 Eqs. 19–21).

    The torque-free Euler equations (:func:`symrv.symbolic.rigid_body.euler_residual`,
    seed 000 Eqs. 1–3 with ``l = m = n = 0``) with ``I_Z = I_Y + εΔI``:
    at ``ε⁰`` the ``q, r`` equations at ``p = p_i`` are solved by the matrix
    exponential from ``q = 0, r = −R`` (Eqs. 19, 20); the roll equation at
    ``ε¹`` is then integrated in time (Eq. 21, first order in ``ΔI`` and
    ``R²``).

    Returns
    -------
    RollOscillationDerivation
        ``q, r, p − p_i``, amplitude and period.
    """
    from symrv.symbolic.rigid_body import euler_residual, inertia_tensor

    t, tau = sp.symbols("t tau", real=True)
    p_i = sp.Symbol("p_i", real=True)
    R = sp.Symbol("R", positive=True)
    Ix, Iy, Iz = sp.symbols("I_X I_Y I_Z", positive=True)
    dI, e = sp.Symbol("Delta_I", real=True), sp.Symbol("epsilon")
    p, q, r = sp.symbols("p q r", real=True)
    rates = sp.symbols("pdot qdot rdot")
    res = euler_residual(
        inertia_tensor(Ix, Iy, Iy + e * dI, 0, 0, 0),
        sp.Matrix([p, q, r]),
        sp.Matrix(rates),
        sp.zeros(3, 1),
    )
    sol = sp.solve(list(res), list(rates), dict=True)[0]
    pd, qd, rd = (sol[x] for x in rates)
    lateral = sp.Matrix([qd, rd]).subs({e: 0, p: p_i})
    Mlin = lateral.jacobian([q, r])
    if sp.expand(lateral - Mlin * sp.Matrix([q, r])) != sp.zeros(2, 1):
        raise RuntimeError("the zeroth-order lateral equations are not linear homogeneous")
    qr0 = ((Mlin * t).exp() * sp.Matrix([0, -R])).applyfunc(
        lambda z: sp.simplify(z.rewrite(sp.cos))
    )
    pd1 = sp.diff(pd, e).subs(e, 0).subs({q: qr0[0], r: qr0[1]})
    delta_p = sp.simplify(sp.integrate(pd1.subs(t, tau), (tau, 0, t), conds="none"))
    delta_p = sp.simplify(delta_p.subs(dI, Iz - Iy))
    coning = sp.simplify(Mlin[0, 1])  # q̇ = ω r, ṙ = −ω q
    # Period: write p_i through a positive coning rate w, find the period in w, restore |ω|.
    w = sp.Symbol("w", positive=True)
    in_w = sp.simplify(delta_p.subs(p_i, sp.solve(sp.Eq(coning, w), p_i)[0]))
    # The rate ṗ has no constant part, so its period is the least period of p.
    period_w = sp.periodicity(sp.trigsimp(sp.diff(in_w, t)), t)
    if period_w is None or sp.simplify(in_w.subs(t, t + period_w) - in_w) != 0:
        raise RuntimeError(f"p − p_i is not periodic: {delta_p}")
    period = sp.simplify(period_w.subs(w, sp.Abs(coning)))
    amplitude = sp.simplify(delta_p.subs(t, sp.pi / (2 * coning)))
    return RollOscillationDerivation(
        t=t,
        p_i=p_i,
        R=R,
        Ix=Ix,
        Iy=Iy,
        Iz=Iz,
        q=qr0[0],
        r=qr0[1],
        delta_p=delta_p,
        amplitude=amplitude,
        period=period,
        coning_rate=coning,
    )


@lru_cache(maxsize=1)
def _oscillation_numeric() -> dict[str, Callable[..., list[Any]]]:
    from symrv.numeric.bridge import to_numpy

    d = roll_oscillation_symbolic()
    args = [d.p_i, d.R, d.Ix, d.Iy, d.Iz]
    return {
        "constants": to_numpy([d.amplitude, d.period], args),
        "p": to_numpy([d.p_i + d.delta_p], [d.t, *args]),
    }


@dataclass(frozen=True)
class RollOscillation:
    """Roll oscillation of a vehicle with ``I_Y ≠ I_Z`` in torque-free coning (seed 000 Eq. 21).

    ``p(t) = p_i + amplitude · sin²[p_i(1 − I_X/I_Y)t]``, ``t = 0`` when
    ``r`` is at its negative maximum (Eqs. 19, 20).  Call the instance with
    times (s) to evaluate ``p(t)``.

    Attributes
    ----------
    p_i : float
        Initial roll rate, rad/s.
    R : float
        Lateral angular rate ``(q² + r²)^½``, rad/s.
    Ix, Iy, Iz : float
        Principal moments of inertia, kg·m².
    amplitude : float
        ``(R²/2p_i)[(I_Y − I_Z)/(I_Y − I_X)](I_Y/I_X)``, rad/s: ``p`` ranges
        between ``p_i`` and ``p_i + amplitude`` (negative for ``I_Z > I_Y``,
        ``p_i > 0``).
    period : float
        ``π/[p_i(1 − I_X/I_Y)]``, s.
    """

    p_i: float
    R: float
    Ix: float
    Iy: float
    Iz: float
    amplitude: float
    period: float

    def __call__(self, t: ArrayLike) -> float | np.ndarray:
        """Return ``p(t)``, rad/s."""
        out = _oscillation_numeric()["p"](
            np.asarray(t, dtype=float), self.p_i, self.R, self.Ix, self.Iy, self.Iz
        )[0]
        return _as_float_or_array(np.broadcast_to(out, np.shape(t)))


def roll_oscillation(p_i: float, R: float, Ix: float, Iy: float, Iz: float) -> RollOscillation:
    """Roll oscillation from the ``(I_Y − I_Z)qr`` torque (seed 000 Eq. 21).

    Evaluated from :func:`roll_oscillation_symbolic`.  First order in
    ``(I_Y − I_Z)``: against the exact torque-free motion the amplitude is
    low by a few percent for a 2 % inertia difference (``I_Z`` instead of
    ``I_Y`` and the change of ``p`` in the coning rate are dropped).

    Parameters
    ----------
    p_i : float
        Initial roll rate, rad/s (non-zero).
    R : float
        Lateral rate ``(q² + r²)^½``, rad/s (≥ 0).
    Ix, Iy, Iz : float
        Principal moments of inertia, kg·m² (``I_X < I_Y``).

    Returns
    -------
    RollOscillation
        Amplitude, period and ``p(t)``.

    Raises
    ------
    ValueError
        For ``p_i = 0``, ``R < 0``, non-positive inertias or ``I_X ≥ I_Y``.
    """
    vals = {"p_i": p_i, "R": R, "Ix": Ix, "Iy": Iy, "Iz": Iz}
    for name, value in vals.items():
        if not math.isfinite(value):
            raise ValueError(f"{name} = {value!r}: expected a finite number")
    if p_i == 0:
        raise ValueError("p_i = 0: the roll oscillation needs a rolling body")
    if R < 0:
        raise ValueError(f"R = {R!r}: expected R ≥ 0")
    if min(Ix, Iy, Iz) <= 0:
        raise ValueError("moments of inertia must be positive")
    if not Ix < Iy:
        raise ValueError(f"Ix = {Ix}, Iy = {Iy}: the coning solution (Eqs. 19, 20) needs I_X < I_Y")
    amplitude, period = _oscillation_numeric()["constants"](p_i, R, Ix, Iy, Iz)
    return RollOscillation(
        p_i=float(p_i),
        R=float(R),
        Ix=float(Ix),
        Iy=float(Iy),
        Iz=float(Iz),
        amplitude=float(amplitude),
        period=float(period),
    )


@derived("the quasi-steady roll acceleration (seed 001 Eq. 6)")
def quasi_steady_pdot() -> sp.Expr:
    """Derive ``ṗ(p, q', V)`` of seed 001 Eq. 6 at the quasi-steady trim.

    The trim ``ξ_T`` of :func:`symrv.trim.trim_symbolic`, the trim rates from the
    derived kinematics (``α̇ = β̇ = 0``) and the steady transverse moments
    ``M_Y = −(I − I_X) p r_T``, ``M_Z = (I − I_X) p q_T`` (Euler, ``q̇ = ṙ = 0``).

    Returns
    -------
    sympy.Expr
        Roll acceleration in the glossary symbols (symmetric vehicle,
        ``I = I_Y = I_Z``), including the inertial roll torques of the
        products of inertia.
    """
    from symrv.symbolic.aero import symmetric_substitutions
    from symrv.symbolic.reduce import kinematic_relations, roll_equation
    from symrv.trim import trim_symbolic

    s = SYM
    xi = trim_symbolic()
    beta_T, alpha_T = xi.as_real_imag()
    q_lin, r_lin = kinematic_relations()
    sym = dict(symmetric_substitutions())
    trim_state = {s.alpha: alpha_T, s.beta: beta_T, s.alphadot: 0, s.betadot: 0}
    q_T = q_lin.xreplace(sym).xreplace(trim_state)
    r_T = r_lin.xreplace(sym).xreplace(trim_state)
    roll = roll_equation()
    M_X = roll.M_X.xreplace(sym).xreplace({s.alpha: alpha_T, s.beta: beta_T})
    steady = {
        s.M_X: M_X,
        s.M_Y: -(s.I - s.Ix) * s.p * r_T,
        s.M_Z: (s.I - s.Ix) * s.p * q_T,
        s.q: q_T,
        s.r: r_T,
    }
    return roll.pdot_generic.xreplace(steady)
