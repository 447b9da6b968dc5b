r"""Variable asymmetries: a mass in a circular race and a rotating flap (thesis Ch. IV–V, App. C).

Everything here is derived from the two-body model of
:mod:`symrv.symbolic.two_body` and its reductions (the stationary-ball trim in
ratio form, the near-steady ball equation, the race-friction roll torque);
nothing is typed in.  Two layers:

**Structure** (symbols of :func:`structure_symbols`).  With ``θ = β + iα``,
``C = 1 − λ²``, ``D = μλ``, the imported trim of a ball held at ``φ``,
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
  ``|K|(H²D² − θ_T²)^½/c_h``;
* the flap of App. C: :func:`flap_trim_form` (C-1..C-3),
  :func:`flap_equilibrium_solution` (C-4/C-5 corrected), :func:`flap_stiffness`
  (C-6); ``φ_f = 90°`` is the ball (X-8).

**Physical** (:func:`physical_coefficients`).  The structure symbols as
expressions of the vehicle, ball and flight condition: ``θ_T``, ``H``, ``λ``,
``μ`` from :func:`symrv.symbolic.ball_reductions.ball_trim_form`, ``K`` and ``c_h``
from :func:`~symrv.symbolic.ball_reductions.near_steady_ball_equation`, and ``E``,
``F`` of the vehicle + ball system from the thesis's geometric-axis equation
(:func:`symrv.symbolic.reduce.geometric_axis_equation`) with the equivalent
rigid body of :func:`~symrv.symbolic.two_body.fixed_ball_body` (``I_A = I +
m_r x_b²``, system ``C_Mθ``, total mass; the ``m_r ρ_b²`` lateral-inertia
terms dropped as the thesis drops ``α_c, β_c``).  They are compiled once
through :mod:`symrv.numeric.bridge` and evaluated by :func:`ball_condition`,
:func:`ball_equilibria` (both branches, the necessary condition, the full
polynomial, its Routh verdict and roots) and :func:`running_ball`.

The ratio functions (:func:`ratio_parameters`, :func:`ratio_equilibria`,
:func:`real_N_boundaries`, :func:`max_damping_with_real_N`) evaluate the
branch solution over arrays of ``λ``, ``μ`` for a fixed vehicle and ball:
``θ_T = θ_TR/(C + iD)`` and ``h_0 = h_a + h_b λ²`` (thesis Figs. 5–6 depend
on nothing else).

The numerical reference is :func:`symrv.numeric.models.ball_state_equilibrium`
and :func:`~symrv.numeric.models.ball_state_jacobian` (unreduced, frozen
``V``, ``ρ``, ``p``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import BALL

if TYPE_CHECKING:  # SymPy and CasADi are imported lazily
    import sympy as sp

__all__ = [
    "BallCondition",
    "BallEquilibrium",
    "CharacteristicPolynomial",
    "EquilibriumSolution",
    "FlapSolution",
    "RatioParameters",
    "RunningBall",
    "ball_condition",
    "ball_equilibria",
    "ball_restoring_form",
    "characteristic_polynomial",
    "equilibrium_solution",
    "flap_equilibria",
    "flap_equilibrium_solution",
    "flap_stiffness",
    "flap_trim_form",
    "max_damping_expression",
    "max_damping_with_real_N",
    "physical_coefficients",
    "race_roll_ratio_term",
    "ratio_equilibria",
    "ratio_parameters",
    "real_N_boundaries",
    "real_N_polynomial",
    "running_ball",
    "running_rate_expression",
    "structure_symbols",
    "system_angle_equation",
]


# ===========================================================================
# Structure symbols
# ===========================================================================
@derived("the ball and flap structure symbols")
def structure_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the ratio-level ball and flap equations (thesis 4-24..4-33, App. C).

    Returns
    -------
    dict
        ``lam``, ``mu`` (:func:`symrv.trim.ratio_symbols`); ``beta_T``,
        ``alpha_T`` (resident trim at ``λ``, 4-25/4-26); ``H``; ``K``
        (4-23); ``N``, ``theta_p`` (``θ'``, 4-28/5-1); ``omega2`` (``ω² =
        F|_{p=0}``); ``E_R``, ``E_I`` (``E``); ``c_h`` (race damping per unit
        reduced mass); ``rho_b`` (race radius); ``s`` (Laplace variable);
        ``phi`` (ball angle); ``C_Tf``, ``phi_f``, ``N_f`` (flap, App. C);
        ``beta_TR``, ``alpha_TR`` (``θ_T (C + iD)``), ``h_a``, ``h_b``
        (``h_0 = h_a + h_b λ²``).
    """
    import sympy as sp

    from symrv.symbolic.symbols import SYM
    from symrv.trim import ratio_symbols

    r = ratio_symbols()
    real = {"real": True}
    out = {
        "lam": r["lam"],
        "mu": r["mu"],
        "beta_TR": r["beta_TR"],
        "alpha_TR": r["alpha_TR"],
        "rho_b": SYM.rho_b,
        "phi": SYM.phi_b,
        "s": sp.Symbol("s"),
        "omega2": sp.Symbol("omega2", positive=True),
        "c_h": sp.Symbol("c_h", positive=True),
    }
    for name in (
        "beta_T",
        "alpha_T",
        "H",
        "K",
        "N",
        "theta_p",
        "E_R",
        "E_I",
        "C_Tf",
        "phi_f",
        "N_f",
        "h_a",
        "h_b",
    ):
        out[name] = sp.Symbol(name, **real)
    return out


def _CD() -> tuple[sp.Expr, sp.Expr]:
    y = structure_symbols()
    return 1 - y["lam"] ** 2, y["mu"] * y["lam"]


def _trim_at(phi: sp.Expr) -> sp.Expr:
    """``θ(φ) = θ_T + H(C − iD)e^{iφ}``: the imported ratio form of 4-16/4-17."""
    import sympy as sp

    y = structure_symbols()
    C, D = _CD()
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
    import sympy as sp

    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.ball_reductions import near_steady_ball_equation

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
    import sympy as sp

    from symrv.symbolic.symbols import SYM as S

    y = structure_symbols()
    bT, aT, H, K, Nsym = y["beta_T"], y["alpha_T"], y["H"], y["K"], y["N"]
    _C, D = _CD()
    phi = y["phi"]
    c, s = sp.symbols("c_phi s_phi", real=True)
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
    import sympy as sp

    from symrv.symbolic.symbols import SYM as S

    y = structure_symbols()
    s, phi, rho, ch = y["s"], y["phi"], y["rho_b"], y["c_h"]
    H, K, N, w2 = y["H"], y["K"], y["N"], y["omega2"]
    C, D = _CD()
    E = y["E_R"] + sp.I * y["E_I"]
    F = w2 * (C + sp.I * D)
    P = s**2 + y["E_R"] * s + w2 * C
    Q = y["E_I"] * s + w2 * D
    forcing = sp.expand(sp.expand_complex(F * _trim_at(phi)))
    dG = sp.diff(forcing, phi)
    b_e, a_e = sp.symbols("beta_e alpha_e", real=True)
    R = ball_restoring_form().xreplace({S.alpha: a_e, S.beta: b_e, S.phi_b: phi})
    s_real = sp.Dummy("s", real=True)  # split for real s; the identity then holds for all s
    lhs = sp.expand(sp.expand_complex(s_real**2 + E * s_real + F))
    Lr, Li = (part.xreplace({s_real: s}) for part in (sp.re(lhs), sp.im(lhs)))
    M = sp.Matrix(
        [
            [Lr, -Li, -sp.re(dG)],
            [Li, Lr, -sp.im(dG)],
            [sp.diff(R, b_e), sp.diff(R, a_e), rho * s**2 + ch * s + sp.diff(R, phi)],
        ]
    )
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
def _ratio_substitution() -> dict[sp.Symbol, sp.Expr]:
    """``θ_T = θ_TR/(C + iD)``, ``H = (h_a + h_b λ²)/(C² + D²)``."""
    import sympy as sp

    y = structure_symbols()
    C, D = _CD()
    theta_T = (y["beta_TR"] + sp.I * y["alpha_TR"]) / (C + sp.I * D)
    bT, aT = (sp.simplify(z) for z in sp.expand_complex(theta_T).as_real_imag())
    return {
        y["beta_T"]: bT,
        y["alpha_T"]: aT,
        y["H"]: (y["h_a"] + y["h_b"] * y["lam"] ** 2) / (C**2 + D**2),
    }


@derived("the real-N polynomial (thesis)")
def real_N_polynomial() -> sp.Expr:
    """Derive the polynomial whose sign is that of ``N²`` in the ratio parameters (Ch. VI).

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
    import sympy as sp

    C, D = _CD()
    sol = equilibrium_solution()
    n2 = sol.N_squared.xreplace(_ratio_substitution())
    return sp.expand(sp.simplify(n2 * (C**2 + D**2) ** 2))


@derived("the largest damping with a real N (thesis Ch. VI)")
def max_damping_expression() -> sp.Expr:
    """Derive the largest ``μ`` with a real ``N`` at given ``λ`` (Ch. VI, Figs. 5–6).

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
    import sympy as sp

    y = structure_symbols()
    m2 = sp.Symbol("m2", positive=True)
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
    import sympy as sp

    y = structure_symbols()
    _C, D = _CD()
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
    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.ball_reductions import ball_trim_form, race_roll_torque

    return race_roll_torque() / (S.Ix * ball_trim_form().p_cr)


# ===========================================================================
# Rotating flap (thesis App. C)
# ===========================================================================
def _flap_symbols() -> tuple[sp.Symbol, sp.Symbol]:
    import sympy as sp

    return sp.Symbol("C_Mf", real=True), sp.Symbol("phi_f", real=True)


@derived("the flap trim (thesis Eqs. C-1..C-3)")
def flap_trim_form() -> dict[str, sp.Expr]:
    """Derive the trim with a rotating flap moment (thesis Eqs. C-1..C-3).

    The flap's moment ``C_Mf`` along the direction ``φ + φ_f`` is a trim
    moment ``C_mo + iC_no → C_mo + iC_no + C_Mf e^{i(φ + φ_f)}``, i.e. the
    forcing ``G_Pf = iC_Mf e^{i(φ+φ_f)}/I'`` (C-1); substituted into the
    imported resident trim ``θ_T`` (:func:`symrv.symbolic.ball_reductions.
    ball_trim_form`, linear in ``C_m0``, ``C_n0``) it adds ``−iC_Tf(C −
    iD)e^{i(φ+φ_f)}`` with ``C_Tf = C_Mf/(C_Mθ(C² + D²))`` (C-2/C-3).

    Returns
    -------
    dict
        ``increment`` (model symbols, ``C_Mf``, ``phi_f``, ``phi_b``),
        ``C_Tf`` (model symbols) and ``structure`` (the increment in the
        structure symbol ``C_Tf``).

    Raises
    ------
    RuntimeError
        If the increment is not of the structure form.
    """
    import sympy as sp

    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.ball_reductions import ball_trim_form

    CMf, phi_f = _flap_symbols()
    bt = ball_trim_form()
    psi = S.phi_b + phi_f
    moved = bt.theta_T.xreplace(
        {S.Cm0: S.Cm0 + CMf * sp.cos(psi), S.Cn0: S.Cn0 + CMf * sp.sin(psi)}
    )
    inc = sp.simplify(sp.expand(moved - bt.theta_T))
    lam, mu = structure_symbols()["lam"], structure_symbols()["mu"]
    C, D = 1 - lam**2, mu * lam
    CTf = CMf / (bt.C_Mtheta * (C**2 + D**2))
    y = structure_symbols()
    structure = -sp.I * y["C_Tf"] * (C - sp.I * D) * sp.exp(sp.I * (y["phi"] + y["phi_f"]))
    check = sp.simplify(
        sp.expand_complex(
            inc - structure.xreplace({y["C_Tf"]: CTf, y["phi_f"]: phi_f, y["phi"]: S.phi_b})
        )
    )
    if check != 0:
        raise RuntimeError(f"the flap's trim increment is not −iC_Tf(C − iD)e^(iψ): {check}")
    return {"increment": inc, "C_Tf": CTf, "structure": structure}


@dataclass(frozen=True)
class FlapSolution:
    """The flap equilibria in structure symbols (thesis Eqs. C-2..C-5).

    Attributes
    ----------
    trim : sympy.Expr
        ``θ(φ) = θ_T − iC_Tf(C − iD)e^{i(φ+φ_f)}``.
    X : sympy.Expr
        ``C cos φ_f + D sin φ_f``.
    Nf_squared : sympy.Expr
        ``θ_T²/C_Tf² − X²`` (``N_f = ±`` its root).
    branches : tuple of dict
        ``sign``, ``cos``, ``sin``, ``amplitude`` (``|θ|`` signed, ``C_Tf(C
        sin φ_f − D cos φ_f + N_f)``), ``beta``, ``alpha`` in the symbol
        ``N_f``.
    """

    trim: sp.Expr
    X: sp.Expr
    Nf_squared: sp.Expr
    branches: tuple[dict[str, Any], ...]


@derived("the flap equilibria (thesis Eqs. C-2..C-5)")
def flap_equilibrium_solution() -> FlapSolution:
    """Derive the flap equilibria (thesis Eqs. C-2..C-5, corrected).

    The flap's tangential force is, like the ball's, ``K_f(α cos φ − β sin
    φ)`` (C-6, :func:`flap_stiffness`), so its equilibrium is the flap along
    the wind, ``Im(θ(φ)e^{−iφ}) = 0`` (``cos φ = β/θ``, ``sin φ = α/θ``).
    Solved on the unit circle as for the ball; the branches are labelled by
    the sign of ``N_f ≡ Re(θ_T e^{−iφ})/C_Tf``.

    Returns
    -------
    FlapSolution
        Both branches.

    Raises
    ------
    RuntimeError
        If the solution is not two branches ``N_f = ±(θ_T²/C_Tf² − X²)^½``.
    """
    import sympy as sp

    y = structure_symbols()
    bT, aT, CTf, phi_f, Nf = y["beta_T"], y["alpha_T"], y["C_Tf"], y["phi_f"], y["N_f"]
    C, D = _CD()
    phi = y["phi"]
    c, s = sp.symbols("c_phi s_phi", real=True)
    trim = bT + sp.I * aT + flap_trim_form()["structure"]
    theta = sp.expand(sp.expand_trig(sp.expand(sp.expand_complex(trim)))).xreplace(
        {sp.cos(phi): c, sp.sin(phi): s}
    )
    beta, alpha = sp.re(theta), sp.im(theta)
    cross = sp.expand(sp.expand(alpha * c - beta * s).subs(s**2, 1 - c**2))
    sols = sp.solve([cross, c**2 + s**2 - 1], [c, s], dict=True)
    X = C * sp.cos(phi_f) + D * sp.sin(phi_f)
    t2 = aT**2 + bT**2
    # the solutions carry one radical, √(θ_T² − C_Tf² X²) in SymPy's own form: find it,
    # check it numerically, and write it as ± C_Tf N_f (N_f = ±√(θ_T²/C_Tf² − X²))
    probe = {bT: 0.031, aT: -0.047, CTf: 0.013, phi_f: 1.1, y["lam"]: 0.7, y["mu"]: 0.3}
    reference = math.sqrt(float((t2 - CTf**2 * X**2).subs(probe)))
    branches = []
    for sol in sols:
        radicals = {a for e in sol.values() for a in e.atoms(sp.Pow) if a.exp == sp.Rational(1, 2)}
        if len(radicals) != 1 or abs(float(next(iter(radicals)).subs(probe)) - reference) > 1e-12:
            raise RuntimeError(f"unexpected flap solution {sol}")
        radical = radicals.pop()
        n_k = complex(((bT * sol[c] + aT * sol[s]) / CTf).subs(probe))
        sign = 1 if n_k.real > 0 else -1
        if abs(n_k - sign * reference / float(CTf.subs(probe))) > 1e-12 * abs(n_k):
            raise RuntimeError(f"unexpected flap branch N_f = {n_k}")
        rep = {radical: sign * CTf * Nf}
        cos_e = sp.cancel(sp.expand(sol[c].xreplace(rep)))
        sin_e = sp.cancel(sp.expand(sol[s].xreplace(rep)))
        amp = sp.expand((beta * c + alpha * s).xreplace({c: cos_e, s: sin_e}))
        amp = sp.cancel(sp.expand(amp).subs(Nf**2, t2 / CTf**2 - X**2))
        branches.append(
            {
                "sign": sign,
                "cos": cos_e,
                "sin": sin_e,
                "amplitude": amp,
                "beta": amp * cos_e,
                "alpha": amp * sin_e,
            }
        )
    if sorted(b["sign"] for b in branches) != [-1, 1]:
        raise RuntimeError("expected the two flap branches N_f = ±√(θ_T²/C_Tf² − X²)")
    branches.sort(key=lambda b: b["sign"])
    return FlapSolution(trim=trim, X=X, Nf_squared=t2 / CTf**2 - X**2, branches=tuple(branches))


@derived("the flap stiffness K (thesis)")
def flap_stiffness() -> dict[str, sp.Expr]:
    """Derive the flap's stiffness ``K`` with the flap's own normal force (thesis Eq. C-6).

    The flap is the ball's point mass ``m_f`` at its radius of gyration ``ρ``
    (the imported near-steady tangential equation, ``m_b → m_f``, ``ρ_b →
    ρ``) plus a surface at radius ``ρ_f`` with the normal-force coefficient
    ``C_Nf`` (positive pointing into the wind), whose tangential force is
    ``C_Nf q'S (α cos φ − β sin φ)``: its moment ``ρ_f`` times that, divided
    by the flap's ``m_f ρ`` (the form ``ρ φ̈ + … = …``), adds to ``−R``.

    Returns
    -------
    dict
        ``K`` (flap), ``K_ball`` (the imported ball ``K``) and ``increment``
        ``−ρ_f C_Nf q'S/(ρ m_f)``, model symbols plus ``rho_f``, ``C_Nf``,
        ``m_f``.
    """
    import sympy as sp

    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.ball_reductions import near_steady_ball_equation

    rho_f = sp.Symbol("rho_f", positive=True)
    CNf = sp.Symbol("C_Nf", real=True)
    m_f = sp.Symbol("m_f", positive=True)
    be = near_steady_ball_equation()
    R22 = be.R_22.xreplace({S.CY0: 0, S.CZ0: 0})
    aero = CNf * S.qbar * S.S * (S.alpha * sp.cos(S.phi_b) - S.beta * sp.sin(S.phi_b))
    R_f = sp.expand(R22 - rho_f * aero / (S.rho_b * m_f)).xreplace(
        {S.rho_b: sp.Symbol("rho_g", positive=True)}
    )
    K_f = sp.expand(R_f.coeff(S.alpha).coeff(sp.cos(S.phi_b)))
    return {
        "K": K_f,
        "K_ball": be.K,
        "increment": sp.expand(K_f - be.K),
        "rho_g": sp.Symbol("rho_g", positive=True),
    }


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
    import sympy as sp

    from symrv.symbolic.aero import symmetric_substitutions
    from symrv.symbolic.reduce import geometric_axis_equation
    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.two_body import fixed_ball_body, mass_substitutions

    eq = geometric_axis_equation()
    params = fixed_ball_body().parameters
    vehicle = {S.Iy: S.I, S.Iz: S.I, S.Jxy: 0, S.Jxz: 0, S.Jyz: 0, S.tau: 0}
    reps = {
        S.I: params[S.Iy].xreplace(vehicle),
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

    ``lam = p/p_cr``, ``mu``, ``p_cr``, ``beta_T``, ``alpha_T``, ``H``, ``h0``
    (:func:`symrv.symbolic.ball_reductions.ball_trim_form`), ``K`` and ``c_h``
    (:func:`~symrv.symbolic.ball_reductions.near_steady_ball_equation`: ``x_b p² −
    C_Nα q'S/m`` and ``h_b/m_r + ρ_b² h_b/I_x``), ``E_R, E_I, F_R, F_I,
    omega2`` (:func:`system_angle_equation`), ``beta_TR``, ``alpha_TR``,
    ``h_a``, ``h_b`` (ratio parameters) and ``I_A``, ``C_Mtheta``.

    Returns
    -------
    dict
        Name → SymPy expression in the model symbols (``qbar``, ``V``, ``p``,
        the vehicle's, ``m_b``, ``x_b``, ``rho_b``, ``h_b``).

    Raises
    ------
    RuntimeError
        If ``h_0`` is not ``h_a + h_b λ²``.
    """
    import sympy as sp

    from symrv.numeric.bridge import split_complex
    from symrv.symbolic.symbols import SYM as S
    from symrv.symbolic.ball_reductions import ball_trim_form, near_steady_ball_equation
    from symrv.symbolic.two_body import mass_substitutions

    y = structure_symbols()
    bt = ball_trim_form()
    lam_e = S.p / bt.p_cr
    to_p = {y["lam"]: lam_e, y["mu"]: bt.mu}
    theta_T = bt.theta_T.xreplace(to_p)
    bTR, aTR = split_complex(bt.AB_T)
    bT, aT = split_complex(theta_T)
    h0 = bt.h0
    h_a = sp.factor(h0.subs(y["lam"], 0))
    h_b = sp.factor(sp.cancel((h0 - h_a) / y["lam"] ** 2))
    if h_b.has(y["lam"]):
        raise RuntimeError("h0 is not h_a + h_b lambda^2")
    be = near_steady_ball_equation()
    sae = system_angle_equation()
    ER, EI = split_complex(sae["E"])
    FR, FI = split_complex(sae["F"])
    ms = mass_substitutions()
    out = {
        "lam": lam_e,
        "mu": bt.mu,
        "p_cr": bt.p_cr,
        "beta_T": bT,
        "alpha_T": aT,
        "H": bt.H.xreplace(to_p),
        "h0": h0.xreplace(to_p),
        "K": be.K,
        "c_h": be.damping.xreplace(ms),
        "E_R": ER,
        "E_I": EI,
        "F_R": FR,
        "F_I": FI,
        "omega2": sae["omega2"],
        "beta_TR": bTR,
        "alpha_TR": aTR,
        "h_a": h_a,
        "h_b": h_b,
        "I_A": bt.I_A,
        "C_Mtheta": bt.C_Mtheta,
    }
    return {k: v.xreplace(ms) for k, v in out.items()}


_VEHICLE_FIELDS = (
    "m",
    "Ix",
    "I",
    "d",
    "S",
    "CA",
    "CN_alpha",
    "Cm_alpha",
    "Cm_q",
    "Cm_p_beta",
    "Cm0",
    "Cn0",
    "CY0",
    "CZ0",
    "y_cg",
    "z_cg",
)
_BALL_FIELDS = ("m_b", "x_b", "rho_b", "h_b")
_FLIGHT_FIELDS = ("qbar", "V", "p")
_OUTPUTS = (
    "lam",
    "mu",
    "p_cr",
    "beta_T",
    "alpha_T",
    "H",
    "h0",
    "K",
    "c_h",
    "E_R",
    "E_I",
    "F_R",
    "F_I",
    "omega2",
    "beta_TR",
    "alpha_TR",
    "h_a",
    "h_b",
    "I_A",
    "C_Mtheta",
)


@derived("the compiled ball coefficients (thesis Ch. IV)")
def _compiled_coefficients():
    import sympy as sp

    from symrv.numeric.bridge import to_casadi
    from symrv.symbolic.symbols import SYM as S

    coeffs = physical_coefficients()
    inputs = {
        "vehicle": [S[n] for n in _VEHICLE_FIELDS],
        "ball": [S[n] for n in _BALL_FIELDS],
        "flight": [S[n] for n in _FLIGHT_FIELDS],
    }
    outputs = {"out": sp.Matrix([coeffs[k] for k in _OUTPUTS])}
    return to_casadi(outputs, inputs, name="ball_coefficients")


def _vehicle_values(vehicle: Vehicle) -> list[float]:
    a = vehicle.aero
    symmetric = (
        vehicle.Iy == vehicle.Iz
        and vehicle.Jxy == vehicle.Jxz == vehicle.Jyz == 0
        and a.CY_beta == a.CZ_alpha == -a.CN_alpha
        and a.Cn_beta == -a.Cm_alpha
        and a.Cn_r == a.Cm_q
        and a.Cn_p_alpha == a.Cm_p_beta
        and a.Cm_alphadot == 0
        and a.Cn_betadot == 0
    )
    if not symmetric:
        raise ValueError(
            "the thesis's ball analysis (Ch. IV) needs the thesis vehicle: principal axes, "
            "I_Y = I_Z, axisymmetric aerodynamics and no alphadot damping"
        )
    values = {
        "m": vehicle.mass,
        "Ix": vehicle.Ix,
        "I": vehicle.Iy,
        "d": vehicle.d,
        "S": vehicle.S,
        "CA": a.CA,
        "CN_alpha": a.CN_alpha,
        "Cm_alpha": a.Cm_alpha,
        "Cm_q": a.Cm_q,
        "Cm_p_beta": a.Cm_p_beta,
        "Cm0": a.Cm0,
        "Cn0": a.Cn0,
        "CY0": a.CY0,
        "CZ0": a.CZ0,
        "y_cg": vehicle.y_cg,
        "z_cg": vehicle.z_cg,
    }
    return [float(values[n]) for n in _VEHICLE_FIELDS]


def _ball_values(vehicle: Vehicle, ball: Any) -> list[float]:
    from symrv.parameters import check_ball

    params = np.asarray(ball.parameters() if hasattr(ball, "parameters") else ball, dtype=float)
    if params.shape != (4,):
        raise ValueError(
            f"ball = {ball!r}: expected a symrv.simulate.Ball or (m_b, x_b, rho_b, h_b)"
        )
    b = BALL.unpack(params)
    check_ball(vehicle, b["m_b"], b["rho_b"], b["h_b"])
    return [float(v) for v in params]


# ===========================================================================
# Numeric: frozen-condition coefficients and equilibria
# ===========================================================================
@dataclass(frozen=True)
class BallCondition:
    """Coefficients of the reduced ball model at a frozen flight condition (thesis Ch. IV).

    Attributes
    ----------
    lam, mu, p_cr : float
        Roll-rate ratio, damping parameter and critical roll rate of vehicle
        + ball (4-16; ``p_cr`` with the sign of ``p``).
    C, D : float
        ``1 − λ²`` and ``μλ``.
    theta_T : complex
        Resident trim ``β_T + iα_T`` (4-25/4-26).
    H, h0 : float
        Ball trim factor and ``h_0 = H(C² + D²)``.
    K : float
        Ball stiffness ``x_b p² − C_Nα q'S/m``, m/s² (4-23).
    c_h : float
        Race damping per unit reduced mass (with the race-friction roll),
        m/s per rad/s.
    rho_b : float
        Race radius, m.
    E, F : complex
        Coefficients of the system's angle-of-attack equation (1/s, 1/s²).
    omega2 : float
        ``F`` at ``p = 0``, 1/s².
    """

    lam: float
    mu: float
    p_cr: float
    C: float
    D: float
    theta_T: complex
    H: float
    h0: float
    K: float
    c_h: float
    rho_b: float
    E: complex
    F: complex
    omega2: float

    @property
    def N_squared(self) -> float:
        """``α_T² + β_T² − H²D²`` (thesis Eq. 4-28)."""
        return abs(self.theta_T) ** 2 - (self.H * self.D) ** 2


def _evaluate(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> dict[str, float]:
    f = _compiled_coefficients()
    p = float(condition.roll_rate)
    if not p > 0:
        raise ValueError(
            f"roll_rate = {p!r}: the ball analysis is written for p > 0 (λ = p/p_cr > 0, "
            "μ > 0); for p < 0 mirror the vehicle and the ball"
        )
    if not condition.density > 0:
        raise ValueError("p_cr vanishes in vacuum (density 0): λ is undefined")
    flight = [condition.dynamic_pressure, condition.velocity, p]
    out = np.array(f(_vehicle_values(vehicle), _ball_values(vehicle, ball), flight)).ravel()
    values = dict(zip(_OUTPUTS, (float(v) for v in out), strict=True))
    if not np.isfinite(values["p_cr"]) or values["p_cr"] <= 0:
        raise ValueError("vehicle + ball is statically unstable (system C_Mθ ≥ 0): p_cr imaginary")
    return values


def ball_condition(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> BallCondition:
    """Evaluate the reduced ball model's coefficients (thesis Eqs. 4-15..4-30).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (principal axes, ``I_Y = I_Z``, axisymmetric
        aerodynamics, thesis Ch. IV).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)`` (kg, m, m, N·s).
    condition : FlightCondition
        Frozen speed, density and roll rate (``p ≠ 0``).

    Returns
    -------
    BallCondition
        ``λ, μ, θ_T, H, K, c_h, E, F`` … at the condition.

    Raises
    ------
    ValueError
        For a non-thesis vehicle, bad ball parameters, ``p = 0``, vacuum or a
        statically unstable system.
    """
    v = _evaluate(vehicle, ball, condition)
    lam, mu = v["lam"], v["mu"]
    return BallCondition(
        lam=lam,
        mu=mu,
        p_cr=v["p_cr"],
        C=1 - lam**2,
        D=mu * lam,
        theta_T=complex(v["beta_T"], v["alpha_T"]),
        H=v["H"],
        h0=v["h0"],
        K=v["K"],
        c_h=v["c_h"],
        rho_b=float(_ball_values(vehicle, ball)[2]),
        E=complex(v["E_R"], v["E_I"]),
        F=complex(v["F_R"], v["F_I"]),
        omega2=v["omega2"],
    )


@dataclass(frozen=True)
class BallEquilibrium:
    """One ball equilibrium and its stability (thesis Eqs. 4-24..4-31, 5-1).

    Attributes
    ----------
    branch : int
        Sign of ``N`` (+1, −1).
    N, theta_prime : float
        ``N`` and ``θ' = HC + N`` (signed amplitude, rad).
    phi : float
        Ball angle, rad, in ``(−π, π]``.
    alpha, beta : float
        ``α_eq``, ``β_eq`` (4-27/4-28), rad.
    stiffness : float
        ``dR_M/dφ|_eq = −KN`` (4-31), m/s².
    necessary : bool
        ``−KN > 0``: the thesis's necessary condition.
    coefficients : numpy.ndarray
        Characteristic polynomial (:func:`characteristic_polynomial`),
        highest power first.
    roots : numpy.ndarray
        Its roots (1/s), sorted by real part then imaginary part.
    stable : bool
        Routh's verdict (exact, :func:`symrv.stability.is_stable`).
    hurwitz : tuple of float
        The Hurwitz conditions (all > 0 ⇔ stable).
    """

    branch: int
    N: float
    theta_prime: float
    phi: float
    alpha: float
    beta: float
    stiffness: float
    necessary: bool
    coefficients: np.ndarray = field(repr=False)
    roots: np.ndarray = field(repr=False)
    stable: bool
    hurwitz: tuple[float, ...] = field(repr=False)

    def state_guess(self, roll_rate: float) -> np.ndarray:
        """Initial guess ``(α, β, q, r, φ_b, φ̇_b)`` for the unreduced equilibrium.

        Parameters
        ----------
        roll_rate : float
            ``p``, rad/s (``q ≅ βp``, ``r ≅ αp``, thesis Eq. 4-22).

        Returns
        -------
        numpy.ndarray
            Guess for :func:`symrv.numeric.models.ball_state_equilibrium`.
        """
        return np.array(
            [self.alpha, self.beta, roll_rate * self.beta, roll_rate * self.alpha, self.phi, 0.0]
        )


@derived("the compiled ball characteristic polynomial (thesis App. C)")
def _compiled_polynomial():
    import sympy as sp

    from symrv.numeric.bridge import to_casadi

    y = structure_symbols()
    cp = characteristic_polynomial()
    names = ("lam", "mu", "H", "K", "theta_p", "omega2", "E_R", "E_I", "c_h", "rho_b")
    return to_casadi(
        {"c": sp.Matrix(cp.coefficients)}, {n: y[n] for n in names}, name="ball_characteristic"
    )


def _polynomial_coefficients(cond: BallCondition, theta_p: float) -> np.ndarray:
    c = _compiled_polynomial()(
        cond.lam,
        cond.mu,
        cond.H,
        cond.K,
        theta_p,
        cond.omega2,
        cond.E.real,
        cond.E.imag,
        cond.c_h,
        cond.rho_b,
    )
    return np.array(c).ravel()


def _sorted_roots(coeffs: np.ndarray) -> np.ndarray:
    r = np.roots(coeffs)
    return r[np.lexsort((r.imag, r.real))]


def ball_equilibria(
    vehicle: Vehicle, ball: Any, condition: FlightCondition
) -> tuple[BallEquilibrium, ...]:
    """Both ball equilibria and their stability at a frozen condition (thesis 4-24..4-31).

    ``N = ±(θ_T² − H²D²)^½`` (:func:`equilibrium_solution`), the position
    from ``e^{iφ} = θ_T(N − iHD)/|θ_T|²``, the amplitude ``θ' = HC + N``; the
    necessary condition ``−KN > 0`` (4-31) and the full characteristic
    polynomial (:func:`characteristic_polynomial`) with its exact Routh
    verdict and roots.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle, :func:`ball_condition`).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.
    condition : FlightCondition
        Frozen speed, density and roll rate.

    Returns
    -------
    tuple of BallEquilibrium
        ``(N < 0, N > 0)``; empty when ``N`` is imaginary (the ball runs,
        :func:`running_ball`).
    """
    from symrv.stability import hurwitz_conditions, is_stable

    cond = ball_condition(vehicle, ball, condition)
    n2 = cond.N_squared
    if not n2 >= 0:
        return ()
    D, theta_T = cond.D, cond.theta_T
    out = []
    for sign in (-1, 1):
        N = sign * math.sqrt(n2)
        theta_p = cond.H * cond.C + N
        e_phi = theta_T * complex(N, -cond.H * D) / abs(theta_T) ** 2
        theta = theta_p * e_phi
        coeffs = _polynomial_coefficients(cond, theta_p)
        out.append(
            BallEquilibrium(
                branch=sign,
                N=N,
                theta_prime=theta_p,
                phi=math.atan2(e_phi.imag, e_phi.real),
                alpha=theta.imag,
                beta=theta.real,
                stiffness=-cond.K * N,
                necessary=bool(-cond.K * N > 0),
                coefficients=coeffs,
                roots=_sorted_roots(coeffs),
                stable=bool(is_stable(list(coeffs))),
                hurwitz=tuple(float(h) for h in hurwitz_conditions(list(coeffs))),
            )
        )
    return tuple(out)


# ===========================================================================
# Numeric: running ball (N imaginary)
# ===========================================================================
@dataclass(frozen=True)
class RunningBall:
    """The ball driven round the race when no equilibrium exists (thesis Eqs. 4-20, 4-32, 4-33).

    Attributes
    ----------
    direction : int
        Sign of the ball's mean rate, ``sign(KHD)`` (4-32 corrected).
    rate_overdamped : float
        ``⟨φ̇⟩`` without the ball's inertia (:func:`running_rate_expression`), rad/s.
    rate_fast : float
        The light-damping limit ``KHD/c_h``, rad/s.
    rate : float
        ``⟨φ̇⟩`` of the reduced ball equation ``ρφ̈ + c_hφ̇ + R(φ) = 0`` on its
        periodic orbit (integrated), rad/s.
    roll_torque : float
        Mean race-friction roll torque ``ρ_b h_b ⟨φ̇⟩`` on the vehicle, N·m
        (4-20).
    lambda_rate : float
        Its term in ``λ̇``, ``ρ_b h_b ⟨φ̇⟩/(I_x p_cr)`` (4-33 corrected), 1/s.
    """

    direction: int
    rate_overdamped: float
    rate_fast: float
    rate: float
    roll_torque: float
    lambda_rate: float


def _running_orbit_rate(rho: float, c_h: float, K: float, HD: float, theta_T: float) -> float:
    """Mean rate of ``ρφ̈ + c_hφ̇ − K(HD + θ_T sin ψ) = 0`` on its periodic orbit."""
    from scipy.integrate import solve_ivp

    def rhs(_t, y):
        return [y[1], (K * (HD + theta_T * math.sin(y[0])) - c_h * y[1]) / rho]

    def lap(_t, y):
        return y[0] - target[0]

    lap.direction = 1.0 if K * HD > 0 else -1.0  # type: ignore[attr-defined]
    w0 = K * HD / c_h
    state = [0.0, w0]
    period = 2 * math.pi / abs(w0)
    for _ in range(60):  # laps until the rate at ψ ≡ 0 (mod 2π) repeats
        target = [state[0] + (2 * math.pi if w0 > 0 else -2 * math.pi)]
        sol = solve_ivp(
            rhs, (0.0, 50 * period), state, events=lap, rtol=1e-11, atol=1e-12, method="DOP853"
        )
        t_lap = float(sol.t_events[0][0])
        new = [float(v) for v in sol.y_events[0][0]]
        converged = abs(new[1] - state[1]) <= 1e-10 * abs(w0)
        state, period = new, t_lap
        if converged:
            break
    return 2 * math.pi / period * (1.0 if w0 > 0 else -1.0)


def running_ball(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> RunningBall | None:
    """The running ball and its race-friction roll torque (thesis Eqs. 4-20, 4-32, 4-33).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.
    condition : FlightCondition
        Frozen speed, density and roll rate.

    Returns
    -------
    RunningBall or None
        ``None`` when ``N`` is real (an equilibrium exists,
        :func:`ball_equilibria`).
    """
    cond = ball_condition(vehicle, ball, condition)
    if cond.N_squared >= 0:
        return None
    _m_b, _x, rho, h = _ball_values(vehicle, ball)
    HD = cond.H * cond.D
    direction = 1 if cond.K * HD > 0 else -1
    over = direction * abs(cond.K) * math.sqrt(HD**2 - abs(cond.theta_T) ** 2) / cond.c_h
    fast = cond.K * HD / cond.c_h
    rate = _running_orbit_rate(rho, cond.c_h, cond.K, HD, abs(cond.theta_T))
    torque = rho * h * rate
    return RunningBall(
        direction=direction,
        rate_overdamped=over,
        rate_fast=fast,
        rate=rate,
        roll_torque=torque,
        lambda_rate=torque / (vehicle.Ix * cond.p_cr),
    )


# ===========================================================================
# Numeric: ratio form over arrays (Figs. 5-6)
# ===========================================================================
@dataclass(frozen=True)
class RatioParameters:
    """Vehicle + ball parameters of the ratio form (thesis Figs. 5–6).

    Attributes
    ----------
    theta_TR : complex
        ``θ_T (C + iD) = A_1 + iB_1``, rad (resident asymmetries).
    h_a, h_b : float
        ``h_0 = h_a + h_b λ²``: the c.g. shift × drag and the ball's product
        of inertia terms.
    """

    theta_TR: complex
    h_a: float
    h_b: float


def ratio_parameters(vehicle: Vehicle, ball: Any) -> RatioParameters:
    """Evaluate ``θ_TR``, ``h_a``, ``h_b`` of a vehicle and ball (thesis 4-25/4-26).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.

    Returns
    -------
    RatioParameters
        Independent of the flight condition.
    """
    f = _compiled_coefficients()
    out = np.array(f(_vehicle_values(vehicle), _ball_values(vehicle, ball), [1.0, 1.0, 1.0]))
    v = dict(zip(_OUTPUTS, out.ravel(), strict=True))
    return RatioParameters(
        theta_TR=complex(v["beta_TR"], v["alpha_TR"]), h_a=float(v["h_a"]), h_b=float(v["h_b"])
    )


@derived("the compiled ball ratio functions (thesis)")
def _compiled_ratio():
    import sympy as sp

    from symrv.numeric.bridge import to_casadi

    y = structure_symbols()
    sol = equilibrium_solution()
    sub = _ratio_substitution()
    C, D = _CD()
    outputs = {"N2": sp.expand(sol.N_squared.xreplace(sub))}
    for b in sol.branches:
        tag = "p" if b["sign"] > 0 else "m"
        outputs[f"cos_{tag}"] = b["cos"].xreplace(sub)
        outputs[f"sin_{tag}"] = b["sin"].xreplace(sub)
        outputs[f"thp_{tag}"] = b["theta_p"].xreplace(sub)
    outputs["theta_T"] = sp.sqrt(sub[y["beta_T"]] ** 2 + sub[y["alpha_T"]] ** 2)
    outputs["beta_T"], outputs["alpha_T"] = sub[y["beta_T"]], sub[y["alpha_T"]]
    outputs["HD"] = sub[y["H"]] * D
    outputs["HC"] = sub[y["H"]] * C
    names = ("lam", "mu", "beta_TR", "alpha_TR", "h_a", "h_b", "N")
    return to_casadi(outputs, {n: y[n] for n in names}, name="ball_ratio")


def ratio_equilibria(
    lam: Any, mu: Any, params: RatioParameters, branch: int = 1
) -> dict[str, np.ndarray]:
    """Ball equilibria over arrays of ``λ``, ``μ`` (thesis Figs. 5–6, Eqs. 4-27/4-28).

    Parameters
    ----------
    lam, mu : float or array
        Roll-rate ratio (> 0) and damping parameter (broadcast together).
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).
    branch : int, optional
        Sign of ``N`` (+1: the branch 4-31 allows for ``K < 0``).

    Returns
    -------
    dict of numpy.ndarray
        ``N2``; ``theta_prime`` (signed amplitude), ``amplitude_ratio``
        (``|θ_eq|/|θ_T|``), ``phase_shift`` (``φ_T − φ_eq`` of the angle of
        attack, rad in ``(−π, π]``), ``ball_phase`` (``φ_ball − φ_T``, rad)
        and ``theta_T`` (``|θ_T|``); NaN where ``N`` is imaginary.
    """
    lam_a, mu_a = np.broadcast_arrays(np.asarray(lam, float), np.asarray(mu, float))
    shape = lam_a.shape
    lam_f, mu_f = lam_a.ravel(), mu_a.ravel()
    n = lam_f.size
    f = _compiled_ratio()
    tag = "p" if branch > 0 else "m"
    fm = f.map(n)
    base = [
        lam_f[None, :],
        mu_f[None, :],
        np.full((1, n), params.theta_TR.real),
        np.full((1, n), params.theta_TR.imag),
        np.full((1, n), params.h_a),
        np.full((1, n), params.h_b),
    ]
    res0 = fm.call(
        {
            **dict(zip(("lam", "mu", "beta_TR", "alpha_TR", "h_a", "h_b"), base, strict=True)),
            "N": np.zeros((1, n)),
        }
    )
    N2 = np.array(res0["N2"]).ravel()
    with np.errstate(invalid="ignore"):
        N = branch * np.sqrt(N2)
    res = fm.call(
        {
            **dict(zip(("lam", "mu", "beta_TR", "alpha_TR", "h_a", "h_b"), base, strict=True)),
            "N": N[None, :],
        }
    )
    get = {k: np.array(v).ravel() for k, v in res.items()}
    thp = get[f"thp_{tag}"]
    cos_b, sin_b = get[f"cos_{tag}"], get[f"sin_{tag}"]
    tT = get["theta_T"]
    phi_T = np.arctan2(get["alpha_T"], get["beta_T"])
    ball_phase = np.angle(np.exp(1j * (np.arctan2(sin_b, cos_b) - phi_T)))
    aoa = np.arctan2(thp * sin_b, thp * cos_b)
    phase = np.angle(np.exp(1j * (phi_T - aoa)))
    out = {
        "N2": N2,
        "theta_prime": thp,
        "amplitude_ratio": np.abs(thp) / tT,
        "phase_shift": phase,
        "ball_phase": ball_phase,
        "theta_T": tT,
    }
    bad = ~(N2 >= 0)
    for k in ("theta_prime", "amplitude_ratio", "phase_shift", "ball_phase"):
        out[k] = np.where(bad, np.nan, out[k])
    return {k: v.reshape(shape) for k, v in out.items()}


@derived("the compiled real-N coefficients (thesis)")
def _real_N_coefficients():
    import sympy as sp

    from symrv.numeric.bridge import to_casadi

    y = structure_symbols()
    poly = sp.Poly(real_N_polynomial(), y["lam"])
    coeffs = sp.Matrix(poly.all_coeffs())
    names = ("mu", "beta_TR", "alpha_TR", "h_a", "h_b")
    return to_casadi({"c": coeffs}, {n: y[n] for n in names}, name="real_N_polynomial")


def real_N_boundaries(mu: float, params: RatioParameters, lam_max: float = 10.0) -> np.ndarray:
    """End points of the ``λ`` regions with real ``N`` (thesis Figs. 5–6 asterisks).

    Parameters
    ----------
    mu : float
        Damping parameter.
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).
    lam_max : float, optional
        Largest ``λ`` of interest.

    Returns
    -------
    numpy.ndarray
        Sorted positive roots of :func:`real_N_polynomial` below ``lam_max``
        (simple roots: ``N²`` changes sign there).
    """
    c = np.array(
        _real_N_coefficients()(
            mu, params.theta_TR.real, params.theta_TR.imag, params.h_a, params.h_b
        )
    ).ravel()
    c = np.trim_zeros(c, "f")
    r = np.roots(c)
    tol = 1e-9 * max(1.0, float(np.max(np.abs(r)))) if r.size else 0.0
    real = np.sort(r[(np.abs(r.imag) <= tol) & (r.real > 0)].real)
    return real[real < lam_max]


def max_damping_with_real_N(lam: Any, params: RatioParameters) -> np.ndarray:
    """Largest ``μ`` with a real ``N`` at ``λ`` (thesis Ch. VI, Figs. 5–6).

    Parameters
    ----------
    lam : float or array
        Roll-rate ratio.
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).

    Returns
    -------
    numpy.ndarray
        ``μ_max`` (:func:`max_damping_expression`); ``inf`` where ``h_0² ≤
        |θ_TR|²`` (real ``N`` for every ``μ``).
    """
    lam = np.asarray(lam, float)
    h0 = params.h_a + params.h_b * lam**2
    t2 = abs(params.theta_TR) ** 2
    C = 1 - lam**2
    with np.errstate(divide="ignore", invalid="ignore"):
        m2 = t2 * C**2 / (lam**2 * (h0**2 - t2))
    return np.where(h0**2 > t2, np.sqrt(np.where(m2 > 0, m2, 0.0)), np.inf)


# ===========================================================================
# Numeric: flap
# ===========================================================================
@derived("the compiled flap functions (thesis)")
def _compiled_flap():
    import sympy as sp

    from symrv.numeric.bridge import to_casadi

    y = structure_symbols()
    sol = flap_equilibrium_solution()
    outputs = {"Nf2": sol.Nf_squared}
    for b in sol.branches:
        tag = "p" if b["sign"] > 0 else "m"
        outputs[f"cos_{tag}"] = b["cos"]
        outputs[f"sin_{tag}"] = b["sin"]
        outputs[f"amp_{tag}"] = b["amplitude"]
    names = ("lam", "mu", "beta_T", "alpha_T", "C_Tf", "phi_f", "N_f")
    return to_casadi(
        {k: sp.sympify(v) for k, v in outputs.items()},
        {n: y[n] for n in names},
        name="flap_equilibria",
    )


def flap_equilibria(
    lam: float, mu: float, theta_T: complex, C_Tf: float, phi_f: float
) -> tuple[dict[str, float], ...]:
    """Flap equilibria (thesis Eqs. C-4/C-5 corrected) for given ratios.

    Parameters
    ----------
    lam, mu : float
        Roll-rate ratio and damping parameter.
    theta_T : complex
        Resident trim ``β_T + iα_T`` at ``λ``.
    C_Tf : float
        ``C_Mf/(C_Mθ(C² + D²))`` (non-zero).
    phi_f : float
        Phase of the flap moment from the flap position, rad.

    Returns
    -------
    tuple of dict
        ``(N_f < 0, N_f > 0)`` with ``N_f``, ``amplitude`` (signed ``|θ|``,
        ``C_Tf(C sin φ_f − D cos φ_f + N_f)``), ``beta``, ``alpha``, ``phi``
        (flap position, rad); empty when ``N_f`` is imaginary.
    """
    f = _compiled_flap()
    args = [float(lam), float(mu), theta_T.real, theta_T.imag, float(C_Tf), float(phi_f)]
    nf2 = float(f(*args, 0.0)[0])
    if not nf2 >= 0:
        return ()
    out = []
    for sign, tag in ((-1, "m"), (1, "p")):
        nf = sign * math.sqrt(nf2)
        res = f.call(
            dict(
                zip(
                    ("lam", "mu", "beta_T", "alpha_T", "C_Tf", "phi_f", "N_f"),
                    [*args, nf],
                    strict=True,
                )
            )
        )
        c, s_, amp = (float(res[f"{k}_{tag}"]) for k in ("cos", "sin", "amp"))
        out.append(
            {
                "N_f": nf,
                "amplitude": amp,
                "beta": amp * c,
                "alpha": amp * s_,
                "phi": math.atan2(s_, c),
            }
        )
    return tuple(out)
