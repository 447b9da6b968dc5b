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

The numbers (``amplification_G``, ``roll_acceleration``, …) are in
:mod:`symrv.roll`.
"""

from __future__ import annotations

__all__ = [
    "AmplificationDerivation",
    "RollOscillationDerivation",
    "TrimRoll",
    "amplification_symbolic",
    "quasi_steady_pdot",
    "real_imag",
    "roll_oscillation_symbolic",
    "trim_roll_symbolic",
]

from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic import aero, reduce, rigid_body
from symrv.symbolic import trim as trim_derivation
from symrv.symbolic.symbols import SYM, amplification_symbols, roll_oscillation_symbols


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


def real_imag(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Split an expression linear in ``I`` (real symbols otherwise) into its parts.

    The real and imaginary parts of the complex coefficients ``B̄``, ``C̄`` and
    of the trim ``ξ_T = C̄/B̄ = β_T + iα_T`` (seed 001 Eqs. 1, 2).

    Parameters
    ----------
    expr : sympy.Expr
        An expression ``a + I b`` with ``a``, ``b`` free of ``I``.

    Returns
    -------
    tuple of sympy.Expr
        ``(a, b)``, expanded.

    Raises
    ------
    RuntimeError
        If ``expr`` is not linear in the imaginary unit.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.roll import real_imag
    >>> from symrv.symbolic.symbols import SYM
    >>> real_imag(SYM.alpha + sp.I * 2 * SYM.beta)
    (alpha, 2*beta)
    """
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

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.roll import trim_roll_symbolic
    >>> from symrv.symbolic.symbols import SYM
    >>> tr = trim_roll_symbolic()
    >>> sp.simplify(tr.B - SYM.p**2 * (1 - SYM.Ix / SYM.It))  # Glover's Eq. 12
    0
    """
    s = SYM
    rule = _keep_second_order if second_order else _keep_first_order
    pair = reduce.pitch_yaw_equations(homogeneous=rule, drag=drag)
    sym = reduce.symmetric_vehicle_substitutions()
    coeffs = {k: sp.expand(v.xreplace(sym)) for k, v in pair.coefficients.items()}
    A, B_bar, C = _complex_coefficients(coeffs)

    Br, Bi = real_imag(B_bar)
    Cr, Ci = real_imag(C)
    den = Br**2 + Bi**2
    beta_T = (Cr * Br + Ci * Bi) / den
    alpha_T = (Ci * Br - Cr * Bi) / den

    M_X_lin = sp.expand(reduce.roll_equation().M_X.xreplace(sym))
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

    Examples
    --------
    >>> from symrv.symbolic.roll import amplification_symbolic
    >>> a = amplification_symbolic()
    >>> a.G.subs(a.B_over_E, 0)  # no roll: G = 1
    1
    """
    s = SYM
    tr = trim_roll_symbolic()
    a = amplification_symbols()
    X, Dsym, c, sg, k = a["B_over_E"], a["D"], a["cot_psi0"], a["sign"], a["k"]

    # B̄/E = (1 − B/E) + i (Im B̄/E); Im B̄/E = sign(p) D (B/E)^½ by the definition
    # of D, because B = p² (B/p²) with B/p² independent of p (checked in trim_roll_symbolic).
    Br, Bi = real_imag(tr.B_bar)
    if sp.expand(Br - (tr.E - tr.B)) != 0:
        raise RuntimeError("Re B̄ ≠ E − B")
    spin = sp.expand(tr.B / s.p**2)
    if sp.expand(Bi - s.p * tr.D * sp.sqrt(tr.E * spin)) != 0:
        raise RuntimeError("Im B̄ ≠ p D [E(1 − I_X/I)]^½")
    normalised = (1 - X) + sp.I * sg * Dsym * sp.sqrt(X)

    # Real-linearity of the roll moment in ξ: M_X(ξ w) = u M_X(ξ) + v M_X(i ξ).
    a0, b0, us, vs = a["a0"], a["b0"], a["u_"], a["v_"]
    M = sp.expand(
        reduce.roll_equation()
        .M_X.xreplace(reduce.symmetric_vehicle_substitutions())
        .xreplace(_glover_asymmetries())
    )

    def at(z: sp.Expr) -> sp.Expr:
        zr, zi = real_imag(z)
        return M.xreplace({s.beta: zr, s.alpha: zi})

    xi0 = b0 + sp.I * a0
    lhs = at(sp.expand(xi0 * (us + sp.I * vs)))
    rhs = us * at(xi0) + vs * at(sp.expand(sp.I * xi0))
    if sp.expand(lhs - rhs) != 0:
        raise RuntimeError("the roll moment is not real-linear in ξ")

    re_n, im_n = real_imag(normalised)
    den = (re_n**2 + im_n**2).subs(sg**2, 1)  # |B̄/E|², kept factored (no cancellation at 1)
    if sp.expand(normalised * (re_n - sp.I * im_n) - den).subs(sg**2, 1) != 0:
        raise RuntimeError("|B̄/E|² does not match the conjugate product")
    u = re_n / den
    v = -im_n / den
    G = sp.together(u + v * c)
    num, dnm = sp.fraction(G)

    x = a["x"]  # (B/E)^½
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

    Examples
    --------
    >>> from symrv.symbolic.roll import roll_oscillation_symbolic
    >>> d = roll_oscillation_symbolic()
    >>> d.coning_rate
    p_i*(-I_X + I_Y)/I_Y
    """
    o = roll_oscillation_symbols()
    t, tau = o["t"], o["tau"]
    p_i = o["p_i"]
    R = o["R"]
    Ix, Iy, Iz = o["I_X"], o["I_Y"], o["I_Z"]
    dI, e = o["Delta_I"], o["epsilon"]
    p, q, r = o["p"], o["q"], o["r"]
    rates = (o["pdot"], o["qdot"], o["rdot"])
    res = rigid_body.euler_residual(
        rigid_body.inertia_tensor(Ix, Iy, Iy + e * dI, 0, 0, 0),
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
    w = o["w"]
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


@derived("the quasi-steady roll acceleration (seed 001 Eq. 6)")
def quasi_steady_pdot() -> sp.Expr:
    """Derive ``ṗ(p, q', V)`` of seed 001 Eq. 6 at the quasi-steady trim.

    The trim ``ξ_T`` of :func:`symrv.symbolic.trim.trim_symbolic`, the trim rates from the
    derived kinematics (``α̇ = β̇ = 0``) and the steady transverse moments
    ``M_Y = −(I − I_X) p r_T``, ``M_Z = (I − I_X) p q_T`` (Euler, ``q̇ = ṙ = 0``).

    Returns
    -------
    sympy.Expr
        Roll acceleration in the glossary symbols (symmetric vehicle,
        ``I = I_Y = I_Z``), including the inertial roll torques of the
        products of inertia.

    Examples
    --------
    >>> from symrv.symbolic.roll import quasi_steady_pdot
    >>> from symrv.symbolic.symbols import SYM
    >>> {SYM.p, SYM.qbar, SYM.V} <= quasi_steady_pdot().free_symbols
    True
    """
    s = SYM
    xi = trim_derivation.trim_symbolic()
    beta_T, alpha_T = xi.as_real_imag()
    q_lin, r_lin = reduce.kinematic_relations()
    sym = dict(aero.symmetric_substitutions())
    trim_state = {s.alpha: alpha_T, s.beta: beta_T, s.alphadot: 0, s.betadot: 0}
    q_T = q_lin.xreplace(sym).xreplace(trim_state)
    r_T = r_lin.xreplace(sym).xreplace(trim_state)
    roll = reduce.roll_equation()
    M_X = roll.M_X.xreplace(sym).xreplace({s.alpha: alpha_T, s.beta: beta_T})
    steady = {
        s.M_X: M_X,
        s.M_Y: -(s.It - s.Ix) * s.p * r_T,
        s.M_Z: (s.It - s.Ix) * s.p * q_T,
        s.q: q_T,
        s.r: r_T,
    }
    return roll.pdot_generic.xreplace(steady)
