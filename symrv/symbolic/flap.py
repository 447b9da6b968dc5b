r"""The rotating flap, symbolically (thesis App. C).

A flap whose moment ``C_Mf`` points along ``φ + φ_f`` (``φ`` the flap
position, ``φ_f`` its phase; :func:`symrv.symbolic.symbols.flap_symbols`) is a
trim moment that turns with the flap.  Derived from the two-body model of
:mod:`symrv.symbolic.ball_reductions`, in the structure symbols of
:func:`symrv.symbolic.symbols.structure_symbols`:

* :func:`flap_trim_form` — the trim increment ``−iC_Tf(C − iD)e^{i(φ+φ_f)}``
  (C-1..C-3);
* :func:`flap_equilibrium_solution` — the two equilibria with the flap along
  the wind (C-4/C-5 corrected);
* :func:`flap_stiffness` — the flap's ``K`` with its own normal force (C-6).

``φ_f = 90°`` is the ball of :mod:`symrv.symbolic.ball_race` (X-8).
:func:`symrv.variable_asymmetry.flap_equilibria` evaluates the equilibria.
"""

from __future__ import annotations

__all__ = ["FlapSolution", "flap_equilibrium_solution", "flap_stiffness", "flap_trim_form"]

import math
from dataclasses import dataclass
from typing import Any

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.ball_race import trim_denominator
from symrv.symbolic.ball_reductions import ball_trim_form, near_steady_ball_equation
from symrv.symbolic.symbols import SYM as S
from symrv.symbolic.symbols import flap_symbols, structure_symbols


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
    CMf, phi_f = flap_symbols()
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
    y = structure_symbols()
    bT, aT, CTf, phi_f, Nf = y["beta_T"], y["alpha_T"], y["C_Tf"], y["phi_f"], y["N_f"]
    C, D = trim_denominator()
    phi = y["phi"]
    c, s = y["c_phi"], y["s_phi"]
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
    rho_f, CNf, m_f = S.rho_f, S.C_Nf, S.m_f
    be = near_steady_ball_equation()
    R22 = be.R_22.xreplace({S.CY0: 0, S.CZ0: 0})
    aero = CNf * S.qbar * S.S * (S.alpha * sp.cos(S.phi_b) - S.beta * sp.sin(S.phi_b))
    R_f = sp.expand(R22 - rho_f * aero / (S.rho_b * m_f)).xreplace({S.rho_b: S.rho_g})
    K_f = sp.expand(R_f.coeff(S.alpha).coeff(sp.cos(S.phi_b)))
    return {
        "K": K_f,
        "K_ball": be.K,
        "increment": sp.expand(K_f - be.K),
        "rho_g": S.rho_g,
    }
