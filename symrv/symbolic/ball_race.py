r"""The ball in a circular race, symbolically (thesis Ch. IV–V).

Everything here is derived from the two-body model of
:mod:`symrv.symbolic.two_body` and its reductions in
:mod:`symrv.symbolic.ball_reductions` (the stationary-ball trim in
ratio form, the near-steady ball equation, the race-friction roll torque);
nothing is typed in.  The symbols are :func:`symrv.symbolic.symbols.
structure_symbols`.  With ``θ = β + iα``, ``C = 1 − λ²``, ``D = μλ``
(:func:`trim_denominator`), the imported trim of a ball held at ``φ``,
``θ(φ) = θ_T + H (C − iD) e^{iφ}`` (thesis 4-16/4-17 with ``α_c = β_c = 0``),
and the imported ball equation ``ρ φ̈ + c_h φ̇ + K(α cos φ − β sin φ) = 0``
(4-22/4-23 with ``C_yo = C_zo = 0`` and the ``ṗ`` term dropped, 4-29):

* :func:`equilibrium_solution` — ``R = 0`` gives ``tan φ = α/β`` (4-24) and
  the two branches ``N = ±(θ_T² − H²D²)^½``, ``θ' = HC + N``, ``(β, α)_eq``
  (4-27/4-28, 5-1); the quasi-static stiffness ``dR/dφ|_eq = −KN`` (4-31);
* :func:`characteristic_polynomial` — the linearisation of the coupled
  ``θ`` equation ``θ̈ + Eθ̇ + Fθ = F θ(φ)`` and ball equation about an
  equilibrium: ``(P² + Q²)(ρs² + c_h s − Kθ') + K ω² h_0 P`` with ``P = s² +
  E_R s + ω²C``, ``Q = E_I s + ω²D``, ``h_0 = H(C² + D²)``.  Its ``s → 0``
  limit is ``−KN|F|²`` (4-31); the printed 4-30 (``−KN`` with explicit
  coupling, ``E_I s − F_I``) is not consistent with it (errata);
* :func:`real_N_polynomial`, :func:`max_damping_expression` — the ``λ``
  regions with real ``N`` and the largest ``μ`` with a real ``N`` at a given
  ``λ`` (Ch. VI, Figs. 5–6);
* :func:`running_rate_expression` — for imaginary ``N`` the ball runs along
  ``sign(K H D)`` (4-32, sign as corrected), at the overdamped mean rate
  ``|K|(H²D² − θ_T²)^½/c_h``; :func:`race_roll_ratio_term`, its race-friction
  term in ``λ̇`` (4-33).

The physical side (:func:`physical_coefficients`): the structure symbols as
expressions of the vehicle, ball and flight condition: ``θ_T``, ``H``, ``λ``,
``μ`` from :func:`symrv.symbolic.ball_reductions.ball_trim_form`, ``K`` and ``c_h``
from :func:`~symrv.symbolic.ball_reductions.near_steady_ball_equation`, and ``E``,
``F`` of the vehicle + ball system (:func:`system_angle_equation`) from the
thesis's geometric-axis equation
(:func:`symrv.symbolic.reduce.geometric_axis_equation`) with the equivalent
rigid body of :func:`~symrv.symbolic.two_body.fixed_ball_body` (``I_A = I +
m_r x_b²``, system ``C_Mθ``, total mass; the ``m_r ρ_b²`` lateral-inertia
terms dropped as the thesis drops ``α_c, β_c``).  :mod:`symrv.variable_asymmetry`
compiles and evaluates them; the flap of App. C is :mod:`symrv.symbolic.flap`.
"""

from __future__ import annotations

__all__ = [
    "CharacteristicPolynomial",
    "EquilibriumSolution",
    "ball_restoring_form",
    "characteristic_polynomial",
    "equilibrium_solution",
    "max_damping_expression",
    "physical_coefficients",
    "race_roll_ratio_term",
    "ratio_substitution",
    "real_N_polynomial",
    "running_rate_expression",
    "system_angle_equation",
    "trim_denominator",
]

from dataclasses import dataclass
from typing import Any

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.aero import symmetric_substitutions
from symrv.symbolic.ball_reductions import (
    ball_trim_form,
    near_steady_ball_equation,
    race_roll_torque,
)
from symrv.symbolic.linearise import laplace_matrix
from symrv.symbolic.reduce import geometric_axis_equation
from symrv.symbolic.symbols import SYM as S
from symrv.symbolic.symbols import structure_symbols
from symrv.symbolic.two_body import fixed_ball_body, mass_substitutions


def trim_denominator() -> tuple[sp.Expr, sp.Expr]:
    """Return ``C = 1 − λ²``, ``D = μλ`` of the trim denominator ``C + iD`` (thesis Eq. 4-16).

    Returns
    -------
    tuple of sympy.Expr
        ``(C, D)`` in the structure symbols ``lam``, ``mu``.

    Examples
    --------
    >>> from symrv.symbolic.ball_race import trim_denominator
    >>> trim_denominator()
    (1 - lam**2, lam*mu)
    """
    y = structure_symbols()
    return 1 - y["lam"] ** 2, y["mu"] * y["lam"]


def _trim_at(phi: sp.Expr) -> sp.Expr:
    """``θ(φ) = θ_T + H(C − iD)e^{iφ}``: the imported ratio form of 4-16/4-17."""
    y = structure_symbols()
    C, D = trim_denominator()
    return y["beta_T"] + sp.I * y["alpha_T"] + y["H"] * (C - sp.I * D) * sp.exp(sp.I * phi)


# ===========================================================================
# The ball's restoring force (thesis Eqs. 4-22, 4-23, 4-29)
# ===========================================================================
@derived("the ball restoring force R_M (thesis)")
def ball_restoring_form() -> sp.Expr:
    """Derive the simplified position force ``R_M = K(α cos φ − β sin φ)`` (thesis Eq. 4-29).

    The imported near-steady ball equation (:func:`symrv.symbolic.ball_reductions.
    near_steady_ball_equation`, 4-22 with ``ρ_b ṗ`` on the left) with
    ``C_yo = C_zo = 0`` divided by its ``K``; the remainder must vanish.  The
    ``ṗ`` term of 4-23 (``ρ_b`` times the roll acceleration of the vehicle's
    own c.g. offset) is the "slight phase shift" the thesis drops with it.

    Returns
    -------
    sympy.Expr
        ``K (α cos φ − β sin φ)`` in the structure symbol ``K`` and the
        glossary ``alpha``, ``beta``, ``phi_b``.

    Raises
    ------
    RuntimeError
        If the imported equation is not of this form.
    """
    be = near_steady_ball_equation()
    R = sp.expand(be.R_22.xreplace({S.CY0: 0, S.CZ0: 0}))
    shape = sp.expand(sp.cancel(R / be.K))
    target = S.alpha * sp.cos(S.phi_b) - S.beta * sp.sin(S.phi_b)
    if sp.simplify(shape - target) != 0:
        raise RuntimeError(f"the ball's position force is not K(α cos φ − β sin φ): {shape}")
    return structure_symbols()["K"] * target


# ===========================================================================
# Ball equilibria (thesis Eqs. 4-24..4-28, 4-31, 5-1)
# ===========================================================================
@dataclass(frozen=True)
class EquilibriumSolution:
    """The two ball equilibria in structure symbols (thesis Eqs. 4-24..4-28, 4-31).

    Attributes
    ----------
    trim : sympy.Expr
        ``θ(φ) = θ_T + H(C − iD) e^{iφ}`` (4-16/4-17, ``α_c = β_c = 0``).
    restoring : sympy.Expr
        ``R(φ)``: ``R_M`` with ``α, β`` of ``θ(φ)`` (the vehicle following the
        ball quasi-statically): ``−K(β_T sin φ − α_T cos φ + HD)``.
    N_squared : sympy.Expr
        ``α_T² + β_T² − H²D²``.
    branches : tuple of dict
        For ``N = −√`` and ``N = +√`` (keys ``sign``, ``cos``, ``sin``,
        ``theta_p``, ``beta``, ``alpha``, ``N``): ``cos φ_eq``, ``sin φ_eq``,
        ``θ'``, ``β_eq``, ``α_eq`` in the symbol ``N`` (and the radical
        ``N`` stands for).
    stiffness : sympy.Expr
        ``dR/dφ`` at the equilibrium, in ``N``: ``−KN`` (4-31).
    """

    trim: sp.Expr
    restoring: sp.Expr
    N_squared: sp.Expr
    branches: tuple[dict[str, Any], ...]
    stiffness: sp.Expr


@derived("the ball equilibria (thesis Eqs. 4-24..4-28)")
def equilibrium_solution() -> EquilibriumSolution:
    """Derive the ball equilibria (thesis Eqs. 4-24..4-28, 4-31, 5-1).

    ``R_M = 0`` (:func:`ball_restoring_form`) with ``α, β`` of the stationary
    trim ``θ(φ)`` is solved for ``(cos φ, sin φ)`` on the unit circle: two
    solutions, told apart by the sign of ``N ≡ β_T cos φ + α_T sin φ =
    Re(θ_T e^{−iφ})``.  ``θ' = Re(θ(φ) e^{−iφ})`` and ``Im(θ(φ)e^{−iφ}) =
    0`` (4-24: the angle of attack along ``±e^{iφ}``).  The stiffness is
    ``dR/dφ`` along ``θ(φ)`` at the solution.

    Returns
    -------
    EquilibriumSolution
        Both branches.

    Raises
    ------
    RuntimeError
        If the solution does not have two branches ``N = ±√(θ_T² − H²D²)``
        or the derived relations fail.
    """
    y = structure_symbols()
    bT, aT, H, K, Nsym = y["beta_T"], y["alpha_T"], y["H"], y["K"], y["N"]
    _C, D = trim_denominator()
    phi = y["phi"]
    c, s = y["c_phi"], y["s_phi"]
    on_circle = {sp.cos(phi): c, sp.sin(phi): s}
    theta = sp.expand(sp.expand_complex(_trim_at(phi))).xreplace(on_circle)
    beta, alpha = sp.re(theta), sp.im(theta)
    R = ball_restoring_form().xreplace({S.alpha: alpha, S.beta: beta}).xreplace(on_circle)
    R = sp.expand(sp.expand(R).subs(s**2, 1 - c**2))
    sols = sp.solve([R / K, c**2 + s**2 - 1], [c, s], dict=True)
    radical = sp.sqrt(aT**2 + bT**2 - H**2 * D**2)
    t2 = aT**2 + bT**2
    branches = []
    for sol in sols:
        n_k = sp.simplify(bT * sol[c] + aT * sol[s])
        if sp.simplify(n_k - radical) == 0:
            sign = 1
        elif sp.simplify(n_k + radical) == 0:
            sign = -1
        else:
            raise RuntimeError(f"unexpected equilibrium branch N = {n_k}")
        cos_e = sp.factor(sp.simplify(sol[c].subs(radical, sign * Nsym)))
        sin_e = sp.factor(sp.simplify(sol[s].subs(radical, sign * Nsym)))
        rot = sp.expand((beta * c + alpha * s).xreplace({c: cos_e, s: sin_e}))
        # reduce with N² = θ_T² − H²D²
        theta_p = sp.factor(sp.expand(sp.cancel(rot)).subs(Nsym**2, t2 - H**2 * D**2))
        theta_p = sp.expand(theta_p).subs(aT**2, Nsym**2 + H**2 * D**2 - bT**2)
        theta_p = sp.factor(sp.cancel(theta_p))
        cross = sp.expand(sp.cancel((alpha * c - beta * s).xreplace({c: cos_e, s: sin_e})))
        cross = sp.cancel(cross.subs(aT**2, Nsym**2 + H**2 * D**2 - bT**2))
        if sp.simplify(cross) != 0:
            raise RuntimeError("the equilibrium angle of attack is not along the ball (4-24)")
        branches.append(
            {
                "sign": sign,
                "cos": cos_e,
                "sin": sin_e,
                "theta_p": theta_p,
                "beta": sp.factor(theta_p * cos_e),
                "alpha": sp.factor(theta_p * sin_e),
                "N": sign * radical,
            }
        )
    if sorted(b["sign"] for b in branches) != [-1, 1]:
        raise RuntimeError("expected the two branches N = ±√(θ_T² − H²D²)")
    branches.sort(key=lambda b: b["sign"])
    # quasi-static stiffness along θ(φ)
    theta_phi = sp.expand(sp.expand_complex(_trim_at(phi)))
    R_phi = ball_restoring_form().xreplace({S.alpha: sp.im(theta_phi), S.beta: sp.re(theta_phi)})
    R_phi = sp.simplify(sp.expand(sp.trigsimp(sp.expand(R_phi))))
    slope = sp.diff(R_phi, phi).xreplace(on_circle)
    stiff = {
        sp.simplify(
            sp.expand(slope.xreplace({c: b["cos"], s: b["sin"]})).subs(
                aT**2, Nsym**2 + H**2 * D**2 - bT**2
            )
        )
        for b in branches
    }
    if len(stiff) != 1:
        raise RuntimeError(f"the stiffness differs between the branches: {stiff}")
    return EquilibriumSolution(
        trim=_trim_at(phi),
        restoring=R_phi,
        N_squared=aT**2 + bT**2 - H**2 * D**2,
        branches=tuple(branches),
        stiffness=sp.factor(stiff.pop()),
    )


# ===========================================================================
# Characteristic polynomial (thesis Eqs. 4-29/4-30, corrected)
# ===========================================================================
@dataclass(frozen=True)
class CharacteristicPolynomial:
    """Linearised ball + angle-of-attack equations about a ball equilibrium (thesis 4-29/4-30).

    Attributes
    ----------
    matrix : sympy.Matrix
        ``M(s)`` acting on ``(δβ, δα, δφ)`` at a general point ``(β_e, α_e,
        φ_e)`` of the reduced equations.
    at_equilibrium : sympy.Expr
        ``det M(s)`` at an equilibrium, in ``θ'``: ``(P² + Q²)(ρs² + c_h s −
        Kθ') + Kω²h_0 P``.
    coefficients : tuple of sympy.Expr
        Its coefficients in ``s``, highest power first (degree 6).
    static_limit : sympy.Expr
        ``at_equilibrium`` at ``s = 0`` with ``θ' = HC + N``: ``−KN|F|²``.
    equation_F : sympy.Expr
        ``F = ω²(C + iD)`` (the form assumed; :func:`physical_coefficients`
        checks it).
    """

    matrix: sp.Matrix
    at_equilibrium: sp.Expr
    coefficients: tuple[sp.Expr, ...]
    static_limit: sp.Expr
    equation_F: sp.Expr


def _linearised_equations(beta_e: sp.Symbol, alpha_e: sp.Symbol) -> sp.Matrix:
    """``M(s)`` of the reduced equations linearised about ``(β_e, α_e, φ_b)`` (thesis 4-29/4-30).

    The residuals ``Re, Im(θ̈ + Eθ̇ + Fθ − Fθ(φ))`` (``F = ω²(C + iD)``, the
    trim ``θ(φ)`` of :func:`_trim_at`) and ``ρ_b φ̈ + c_h φ̇ + R_M(α, β, φ)``
    (:func:`ball_restoring_form`) in the coordinates ``(β, α, φ_b)``, through
    :func:`symrv.symbolic.linearise.laplace_matrix`.
    """
    y = structure_symbols()
    s, phi = y["s"], y["phi"]
    C, D = trim_denominator()
    E = y["E_R"] + sp.I * y["E_I"]
    F = y["omega2"] * (C + sp.I * D)
    theta = [S.beta + sp.I * S.alpha, S.betadot + sp.I * S.alphadot]
    theta.append(S.betaddot + sp.I * S.alphaddot)
    angle = theta[2] + E * theta[1] + F * theta[0] - F * _trim_at(phi)
    angle = sp.expand(sp.expand_complex(angle))
    ball = y["rho_b"] * S.phiddot_b + y["c_h"] * S.phidot_b + ball_restoring_form()
    coordinates = [
        [S.beta, S.alpha, phi],
        [S.betadot, S.alphadot, S.phidot_b],
        [S.betaddot, S.alphaddot, S.phiddot_b],
    ]
    residual = [sp.re(angle), sp.im(angle), ball]
    return laplace_matrix(residual, coordinates, s, point={S.beta: beta_e, S.alpha: alpha_e})


@derived("the ball characteristic polynomial (thesis App. C)")
def characteristic_polynomial() -> CharacteristicPolynomial:
    """Derive the characteristic polynomial of the ball equilibrium (thesis 4-29/4-30 corrected).

    The reduced equations: the angle-of-attack equation ``θ̈ + Eθ̇ + Fθ =
    Fθ(φ)`` (thesis 4-15 with the ball's forcing; its quasi-steady solution is
    the imported trim ``θ(φ)``) split into real and imaginary parts, and the
    ball equation ``ρ_b φ̈ + c_h φ̇ + R_M(α, β, φ) = 0`` with the simplified
    ``R_M`` of :func:`ball_restoring_form`.  Linearised about ``(β_e, α_e,
    φ_e)`` (Laplace variable ``s``): ``M(s)`` and ``det M(s)``; at an
    equilibrium ``(β_e, α_e) = θ'(cos φ_e, sin φ_e)`` the angle ``φ_e``
    drops out.

    Returns
    -------
    CharacteristicPolynomial
        The matrix, the polynomial, its coefficients and its static limit.

    Raises
    ------
    RuntimeError
        If the determinant at the equilibrium is not the compact form or its
        static limit is not ``−KN|F|²``.
    """
    y = structure_symbols()
    s, phi, rho, ch = y["s"], y["phi"], y["rho_b"], y["c_h"]
    H, K, N, w2 = y["H"], y["K"], y["N"], y["omega2"]
    C, D = trim_denominator()
    F = w2 * (C + sp.I * D)
    P = s**2 + y["E_R"] * s + w2 * C
    Q = y["E_I"] * s + w2 * D
    b_e, a_e = y["beta_e"], y["alpha_e"]
    M = _linearised_equations(b_e, a_e)
    thp = y["theta_p"]
    det = sp.expand(M.det()).xreplace({b_e: thp * sp.cos(phi), a_e: thp * sp.sin(phi)})
    det = sp.expand(sp.trigsimp(sp.expand(det)))
    h0 = H * (C**2 + D**2)
    compact = (P**2 + Q**2) * (rho * s**2 + ch * s - K * thp) + K * w2 * h0 * P
    if det.has(phi) or sp.simplify(sp.expand(det - compact)) != 0:
        raise RuntimeError("the determinant at the equilibrium is not the compact form")
    static = sp.factor(sp.expand(compact.subs(s, 0).subs(thp, H * C + N)))
    if sp.simplify(static + K * N * sp.expand(F * sp.conjugate(F))) != 0:
        raise RuntimeError(f"the static limit is not −KN|F|²: {static}")
    poly = sp.Poly(sp.expand(compact), s)
    coeffs = tuple(sp.factor(c) for c in poly.all_coeffs())
    return CharacteristicPolynomial(
        matrix=M, at_equilibrium=compact, coefficients=coeffs, static_limit=static, equation_F=F
    )


# ===========================================================================
# Regions of real N, the largest damping with real N (Ch. VI, Figs. 5-6)
# ===========================================================================
def ratio_substitution() -> dict[sp.Symbol, sp.Expr]:
    """Return the ratio form of the trim: ``θ_T = θ_TR/(C + iD)``, ``H = h_0/(C² + D²)``.

    With ``h_0 = h_a + h_b λ²`` the ball's equilibria depend on ``λ``, ``μ``
    and the vehicle + ball constants ``θ_TR``, ``h_a``, ``h_b`` only (thesis
    Figs. 5–6).

    Returns
    -------
    dict
        ``beta_T``, ``alpha_T``, ``H`` (structure symbols) → their expressions
        in ``lam``, ``mu``, ``beta_TR``, ``alpha_TR``, ``h_a``, ``h_b``.
    """
    y = structure_symbols()
    C, D = trim_denominator()
    theta_T = (y["beta_TR"] + sp.I * y["alpha_TR"]) / (C + sp.I * D)
    bT, aT = (sp.simplify(z) for z in sp.expand_complex(theta_T).as_real_imag())
    return {
        y["beta_T"]: bT,
        y["alpha_T"]: aT,
        y["H"]: (y["h_a"] + y["h_b"] * y["lam"] ** 2) / (C**2 + D**2),
    }


@derived("the real-N polynomial (thesis)")
def real_N_polynomial() -> sp.Expr:
    """Derive the polynomial whose sign is that of ``N²`` in the ratio parameters (thesis Ch. VI).

    ``N²(C² + D²)² = |θ_TR|²(C² + D²) − h_0² D²`` with ``θ_T = θ_TR/(C +
    iD)``, ``h_0 = h_a + h_b λ²``: a polynomial in ``λ`` (degree 8, even);
    its positive roots are the end points of the ``λ`` regions with real
    ``N`` (the asterisks of Figs. 5–6).

    Returns
    -------
    sympy.Expr
        The polynomial in ``lam``, ``mu``, ``beta_TR``, ``alpha_TR``, ``h_a``,
        ``h_b``.
    """
    C, D = trim_denominator()
    sol = equilibrium_solution()
    n2 = sol.N_squared.xreplace(ratio_substitution())
    return sp.expand(sp.simplify(n2 * (C**2 + D**2) ** 2))


@derived("the largest damping with a real N (thesis Ch. VI)")
def max_damping_expression() -> sp.Expr:
    """Derive the largest ``μ`` with a real ``N`` at given ``λ`` (thesis Ch. VI, Figs. 5–6).

    :func:`real_N_polynomial` is linear in ``μ²``; its root is ``μ_max² =
    |θ_TR|² C²/(λ²(h_0² − |θ_TR|²))`` (no limit when ``h_0² ≤ |θ_TR|²``).

    Returns
    -------
    sympy.Expr
        ``μ_max²`` in ``lam`` and the ratio parameters.

    Raises
    ------
    RuntimeError
        If the polynomial is not linear in ``μ²``.
    """
    y = structure_symbols()
    m2 = y["mu2"]
    poly = real_N_polynomial().subs(y["mu"] ** 2, m2)
    if poly.has(y["mu"]) or sp.degree(poly, m2) != 1:
        raise RuntimeError("the real-N condition is not linear in mu^2")
    return sp.factor(sp.solve(poly, m2)[0])


# ===========================================================================
# Running ball (thesis Eqs. 4-20, 4-32, 4-33)
# ===========================================================================
@derived("the running-ball rate (thesis)")
def running_rate_expression() -> sp.Expr:
    """Derive the mean rate of a running ball, overdamped limit (thesis Eq. 4-32).

    For ``N² < 0``, ``|HD| > |β_T sin φ − α_T cos φ|`` for every ``φ``
    (Schwarz), so ``−R(φ) = K(β_T sin φ − α_T cos φ + HD)`` keeps the sign of
    ``KHD``: the ball runs along ``sign(KHD) = sign(KHλ)`` for ``μ > 0`` (the
    printed "−KHλ" is a sign slip; docs/equations.md).  Without the ball's
    inertia, ``c_h φ̇ = −R(φ) = K(HD + θ_T sin ψ)``; the period of one
    revolution ``∮ c_h dψ/(K(HD + θ_T sin ψ))`` gives the mean rate
    ``sign(KHD) |K| (H²D² − θ_T²)^½ / c_h``; for fast running (light
    damping) it tends to ``KHD/c_h``.

    Returns
    -------
    sympy.Expr
        The overdamped mean rate in structure symbols.
    """
    y = structure_symbols()
    _C, D = trim_denominator()
    H, K = y["H"], y["K"]
    root = sp.sqrt(H**2 * D**2 - y["beta_T"] ** 2 - y["alpha_T"] ** 2)
    return sp.sign(K * H * D) * sp.Abs(K) * root / y["c_h"]


@derived("the race-friction roll term (thesis)")
def race_roll_ratio_term() -> sp.Expr:
    """Derive the race-friction term of the roll-rate-ratio equation (thesis Eqs. 4-20, 4-33).

    ``λ = p/p_cr`` so ``λ̇ ∋ ṗ/p_cr``; the imported race torque
    (:func:`symrv.symbolic.ball_reductions.race_roll_torque`, ``I_x ṗ = M_X + ρ_b h_b
    φ̇_b``) adds ``ρ_b h_b φ̇_b/(I_x p_cr)`` with the system's ``p_cr``
    (:func:`~symrv.symbolic.ball_reductions.ball_trim_form`).  The printed 4-33 has
    "−ρhφ" (errata).

    Returns
    -------
    sympy.Expr
        ``ρ_b h_b φ̇_b/(I_x p_cr)`` in the model symbols.
    """
    return race_roll_torque() / (S.Ix * ball_trim_form().p_cr)


# ===========================================================================
# Physical coefficients
# ===========================================================================
@derived("the vehicle + ball angle equation (thesis)")
def system_angle_equation() -> dict[str, sp.Expr]:
    """Derive ``E`` and ``F`` of vehicle + stationary ball (thesis Eqs. 2-23, 4-15).

    The thesis's geometric-axis equation (:func:`symrv.symbolic.reduce.
    geometric_axis_equation`, first order in the rate terms) of the rigid
    body equivalent to the vehicle with the ball held in the race
    (:func:`symrv.symbolic.two_body.fixed_ball_body`, the thesis vehicle:
    principal axes, ``I_Y = I_Z = I``): total mass, ``I_A = I + m_r x_b²`` in
    every lateral inertia (the first ``G_Pb`` term of 4-15), system ``C_Mθ``;
    the ``m_r ρ_b²`` lateral-inertia terms (``α_c``, ``β_c``) dropped; ``ṗ =
    0``.  The ball's products of inertia and c.g. shift are forcing
    (:func:`~symrv.symbolic.ball_reductions.ball_trim_form`).

    Returns
    -------
    dict
        ``E``, ``F`` (complex, model symbols with ``qbar``) and ``omega2`` =
        ``F`` at ``p = 0``.
    """
    eq = geometric_axis_equation()
    params = fixed_ball_body().parameters
    vehicle = {S.Iy: S.It, S.Iz: S.It, S.Jxy: 0, S.Jxz: 0, S.Jyz: 0, S.tau: 0}
    reps = {
        S.It: params[S.Iy].xreplace(vehicle),
        S.Ix: params[S.Ix].xreplace(vehicle),
        S.m: params[S.m],
        S.Cm_alpha: params[S.Cm_alpha],
    }
    sym_aero = symmetric_substitutions()
    reps = {k: v.xreplace(mass_substitutions()).xreplace(sym_aero) for k, v in reps.items()}
    out = {}
    for name, expr in (("E", eq.A), ("F", eq.B)):
        e = expr.xreplace({S.pdot: 0}).xreplace(reps)
        out[name] = sp.expand(e.xreplace({S.rho: 2 * S.qbar / S.V**2}))
    out["omega2"] = sp.factor(out["F"].subs(S.p, 0))
    return out


@derived("the ball structure coefficients (thesis)")
def physical_coefficients() -> dict[str, sp.Expr]:
    """The structure symbols as functions of vehicle, ball and flight (thesis Ch. IV).

    ``lam = p/p_cr``, ``mu``, ``p_cr``, ``theta_T`` (``β_T + iα_T``), ``H``,
    ``h0`` (:func:`symrv.symbolic.ball_reductions.ball_trim_form`), ``K`` and ``c_h``
    (:func:`~symrv.symbolic.ball_reductions.near_steady_ball_equation`: ``x_b p² −
    C_Nα q'S/m`` and ``h_b/m_r + ρ_b² h_b/I_x``), ``E``, ``F``, ``omega2``
    (:func:`system_angle_equation`), ``theta_TR`` (``β_TR + iα_TR``),
    ``h_a``, ``h_b`` (ratio parameters) and ``I_A``, ``C_Mtheta``.

    Returns
    -------
    dict
        Name → SymPy expression in the model symbols (``qbar``, ``V``, ``p``,
        the vehicle's, ``m_b``, ``x_b``, ``rho_b``, ``h_b``); ``theta_T``,
        ``theta_TR``, ``E`` and ``F`` complex, the others real.

    Raises
    ------
    RuntimeError
        If ``h_0`` is not ``h_a + h_b λ²``.
    """
    y = structure_symbols()
    bt = ball_trim_form()
    lam_e = S.p / bt.p_cr
    to_p = {y["lam"]: lam_e, y["mu"]: bt.mu}
    h0 = bt.h0
    h_a = sp.factor(h0.subs(y["lam"], 0))
    h_b = sp.factor(sp.cancel((h0 - h_a) / y["lam"] ** 2))
    if h_b.has(y["lam"]):
        raise RuntimeError("h0 is not h_a + h_b lambda^2")
    be = near_steady_ball_equation()
    sae = system_angle_equation()
    ms = mass_substitutions()
    out = {
        "lam": lam_e,
        "mu": bt.mu,
        "p_cr": bt.p_cr,
        "theta_T": bt.theta_T.xreplace(to_p),
        "H": bt.H.xreplace(to_p),
        "h0": h0.xreplace(to_p),
        "K": be.K,
        "c_h": be.damping.xreplace(ms),
        "E": sae["E"],
        "F": sae["F"],
        "omega2": sae["omega2"],
        "theta_TR": bt.AB_T,
        "h_a": h_a,
        "h_b": h_b,
        "I_A": bt.I_A,
        "C_Mtheta": bt.C_Mtheta,
    }
    return {k: v.xreplace(ms) for k, v in out.items()}
