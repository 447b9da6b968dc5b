"""Thesis Eqs. 4-29/4-30: the ball's characteristic polynomial derived from the two-body model.

The hand-set reduced system of :func:`symrv.symbolic.ball_race.characteristic_polynomial`
(``θ̈ + Eθ̇ + Fθ = Fθ(φ)`` with the near-steady ball equation) is compared with a
linear system derived by code from the two-body equations
(:func:`symrv.symbolic.ball_reductions.quasi_steady_ball_system`: race force by ball
Newton, frozen ``V``, quasi-steady roll as an explicit step, Laplace linearisation)
and with the unreduced two-body Jacobian, at the Table II points of Run 3 and at
Run 9 (Q = 7000 lb/ft²).  The Run 9, λ = 0.9 ball positions of the reduced and the
unreduced equilibria are shown.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg as sl
import sympy as sp

from symrv import variable_asymmetry as VA
from symrv.numeric.models import _ball_theta
from symrv.report import Erratum, ReportContext, residual, significant
from symrv.symbolic import ball_reductions as T
from symrv.symbolic.symbols import SYM as S
from symrv.symbolic.two_body import two_body_equations
from tests.oracles import paper_forms_reduced as PR
from tests.oracles import paper_forms_variable as P
from tests.oracles.thesis_cases import (
    altitude_at_mu,
    altitude_at_q,
    exact_equilibrium,
    frozen_condition,
    match_roots,
    run9_setup,
    thesis_ball,
    thesis_vehicle,
    wrap_deg,
)

GROUP = "seed 002 (thesis Ch. IV–VI, App. C: variable asymmetries)"
_RATES0 = dict.fromkeys((S.alphadot, S.betadot, S.qdot, S.rdot, S.phidot_b, S.phiddot_b), 0)


def _compiled():
    qs = T.quasi_steady_ball_system()
    args = [*qs.coordinates, S.V, S.p, S.eta, S.sigma, *two_body_equations().parameters]
    mats = [sp.lambdify(args, M.xreplace(_RATES0), "numpy") for M in (qs.M0, qs.M1, qs.M2)]
    res = sp.lambdify(args, qs.residual.xreplace(_RATES0), "numpy")
    return mats, res


def derived_roots(vehicle, ball, cond, z, *, sigma: float = 1.0, compiled=None) -> np.ndarray:
    """Roots of det M(s) of the derived quasi-steady system at the state ``z``."""
    mats, res = compiled or _compiled()
    th = _ball_theta(vehicle, cond.density, ball.parameters())

    def args(a):
        return [*z[:5], *a, cond.velocity, cond.roll_rate, 1.0, sigma, *th]

    r0 = np.array(res(*args([0.0] * 4)), float).ravel()
    J = np.column_stack([np.array(res(*args(list(e))), float).ravel() - r0 for e in np.eye(4)])
    acc = np.linalg.lstsq(J, -r0, rcond=None)[0]  # u̇, v̇, ẇ, ṗ at the state (affine)
    M0, M1, M2 = (np.array(m(*args(acc)), float) for m in mats)
    n = M0.shape[0]
    Z, eye = np.zeros((n, n)), np.eye(n)
    w = sl.eig(np.block([[Z, eye], [-M0, -M1]]), np.block([[eye, Z], [Z, M2]]), right=False)
    return w[np.isfinite(w)]


def printed_roots(bc, ball) -> np.ndarray:
    """Roots of the printed 4-30 (:mod:`tests.oracles.paper_forms_reduced`), N > 0 branch."""
    N = math.sqrt(bc.N_squared)
    vals = {
        PR.K: bc.K,
        PR.N: N,
        PR.H: bc.H,
        S.omega2: bc.omega2,
        S.E_R: bc.E.real,
        S.E_I: bc.E.imag,
        S.c_h: ball.damping / ball.mass,
        S.rho_b: ball.radius,
        S.lam: bc.lam,
        S.mu: bc.mu,
    }
    poly = sp.Poly(sp.expand(PR.PRINTED_4_30.xreplace(vals)), PR.s)
    return np.roots([float(c) for c in poly.all_coeffs()])


def cases():
    """Run 3's Table II points and Run 9 at Q = 7000 lb/ft², λ = 0.5, 0.7, 0.9."""
    out = []
    lams, mus, Cm0, Cn0, ratio, h = P.TABLE2[3]
    v = thesis_vehicle(ratio, Cm0, Cn0)
    ball = thesis_ball(ratio, h, v.mass)
    for lam, mu in zip(lams, mus, strict=True):
        alt = altitude_at_mu(v, ball, ratio, mu)
        if alt is not None:
            out.append(("3", lam, v, ball, frozen_condition(v, ball, ratio, alt, lam)))
    v9, b9 = run9_setup()
    alt9 = altitude_at_q(0.03, P.RUN9_Q_PSF)
    for lam in (0.5, 0.7, 0.9):
        out.append(("9", lam, v9, b9, frozen_condition(v9, b9, 0.03, alt9, lam)))
    return out


def rows():
    compiled = _compiled()
    out = []
    for run, lam, v, ball, cond in cases():
        eqs = VA.ball_equilibria(v, ball, cond)
        if not eqs:
            continue
        eq = eqs[1]
        z, ev = exact_equilibrium(v, ball, cond, eq)
        bc = VA.ball_condition(v, ball, cond)
        full = derived_roots(v, ball, cond, z, compiled=compiled)
        nodrag = derived_roots(v, ball, cond, z, sigma=0.0, compiled=compiled)
        out.append(
            {
                "run": run,
                "lam": lam,
                "mu": bc.mu,
                "theta_deg": math.degrees(abs(complex(z[1], z[0]))),
                "phi_reduced": math.degrees(eq.phi),
                "phi_exact": math.degrees(z[4]),
                "err_handset": float(match_roots(eq.roots, ev).max()),
                "err_printed": float(match_roots(printed_roots(bc, ball), ev).max()),
                "err_derived": float(match_roots(full, ev).max()),
                "err_nodrag": float(match_roots(nodrag, ev).max()),
                "stable_exact": bool(ev.real.max() < 0),
                "stable_handset": eq.stable,
                "stable_derived": bool(full.real.max() < 0),
                "stable_nodrag": bool(nodrag.real.max() < 0),
            }
        )
    return out


def _slope(x, y) -> tuple[float, float]:
    """Least-squares fit y = c x^k in logs: (k, c)."""
    k, lc = np.polyfit(np.log(x), np.log(y), 1)
    return float(k), float(math.exp(lc))


def run(ctx: ReportContext) -> None:
    rs = rows()
    yn = {True: "stable", False: "unstable"}
    lines = [
        "# Thesis Eqs. 4-29/4-30: reduced polynomial derived from the two-body equations",
        "",
        "Derived system (`symrv.symbolic.ball_reductions.quasi_steady_ball_system`), steps:",
        "",
        *[f"{i}. {st}" for i, st in enumerate(T.quasi_steady_ball_system().steps, 1)],
        "",
        "Its characteristic polynomial det M(s) (degree 6) is evaluated at the unreduced",
        "equilibrium.  Errors are max relative root errors against the eigenvalues of the",
        "unreduced two-body Jacobian (frozen V, ρ, p).  'hand-set': the corrected polynomial",
        "of `ball_race.characteristic_polynomial` at the reduced equilibrium; 'printed': thesis",
        "Eq. 4-30 as printed; 'derived': the derived system, every term kept; 'σ = 0': the",
        "derived system without the drag deceleration in α̇, β̇ (the thesis's kinematics,",
        "Eqs. 2-13..2-15).",
        "",
        "| run | λ | μ | θ_eq, deg | hand-set | printed 4-30 | derived | derived, σ = 0 "
        "| unreduced | hand-set | derived | σ = 0 |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rs:
        derived = residual(r["err_derived"], 1e-9)  # round-off: a bound, not its digits
        lines.append(
            f"| {r['run']} | {r['lam']:g} | {r['mu']:.3f} | {r['theta_deg']:.2f} | "
            f"{r['err_handset']:.3f} | {r['err_printed']:.3f} | {derived} | "
            f"{r['err_nodrag']:.3f} | {yn[r['stable_exact']]} | {yn[r['stable_handset']]} | "
            f"{yn[r['stable_derived']]} | {yn[r['stable_nodrag']]} |"
        )
    mus = np.array([r["mu"] for r in rs])
    ths = np.radians([r["theta_deg"] for r in rs])
    k_h, c_h = _slope(mus, [r["err_handset"] for r in rs])
    k_d, c_d = _slope(ths, [r["err_nodrag"] for r in rs])
    run3 = [r for r in rs if r["run"] == "3" and r["mu"] > 0.5]
    r9 = next(r for r in rs if r["run"] == "9" and r["lam"] == 0.9)
    dphi = wrap_deg(r9["phi_reduced"] - r9["phi_exact"])
    lines += [
        "",
        "## Error laws (least-squares fits over the rows above)",
        "",
        f"* hand-set polynomial: error ≈ {significant(c_h, 2)} μ^{significant(k_h, 2)}, "
        "a weak fit (7 points, 2 mass ratios); the error grows with μ and is not small at "
        "m_b/m_v = 0.01.  Which hand-set step (near-steady ball equation q ≅ βp, r ≅ αp; "
        "quasi-steady forcing Fθ(φ)) carries it is not yet separated.",
        "* derived system with every term: round-off ("
        f"{residual(max(r['err_derived'] for r in rs), 1e-9)}): the quasi-steady step "
        "(p a parameter, "
        "ṗ from the roll row) is exactly the unreduced model's frozen roll.",
        f"* derived system with the thesis's kinematics (σ = 0): error ≈ {significant(c_d, 2)} "
        f"θ_eq^{significant(k_d, 2)} (θ_eq in rad), a rough fit: the dropped term wV̇/V² is "
        "the drag deceleration times the incidence, so it grows with the amplitude.",
        "",
        "## Run 3 at high μ",
        "",
        *[
            f"* λ = {r['lam']:g}, μ = {r['mu']:.3f}: unreduced {yn[r['stable_exact']]}, hand-set "
            f"{yn[r['stable_handset']]}, derived {yn[r['stable_derived']]}, derived σ = 0 "
            f"{yn[r['stable_nodrag']]}."
            for r in run3
        ],
        "",
        "## Run 9, λ = 0.9 (Q = 7000 lb/ft²)",
        "",
        f"Ball position: reduced (4-27/4-28) φ = {r9['phi_reduced']:.1f}°, unreduced "
        f"φ = {r9['phi_exact']:.1f}°: difference {dphi:.1f}°, at θ_eq = "
        f"{r9['theta_deg']:.1f}° where the linear trim of 4-16/4-25 no longer holds.",
        "",
    ]
    ctx.write_text(
        "thesis_reduced.md",
        "\n".join(lines),
        title="Thesis 4-29/4-30: reduced polynomial derived from the two-body equations",
        group=GROUP,
        description="derived quasi-steady system vs hand-set and printed polynomials vs "
        "the unreduced Jacobian (Run 3, Run 9)",
    )
    worst = max(rs, key=lambda r: r["err_printed"])
    ctx.add_erratum(
        Erratum(
            key="thesis-4-30-reduced-roots",
            source="thesis Eq. 4-30 (characteristic equation of the ball equilibrium)",
            printed="(P² + (E_I s − F_I)²)(ρs² + (h/m_b)s − KN) + KH'P",
            derived="det M(s) of the linearised two-body equations at frozen V, p "
            "(symrv.symbolic.ball_reductions.quasi_steady_ball_system)",
            evidence=(
                f"Run {worst['run']}, λ = {worst['lam']:g}: printed roots off the unreduced "
                f"eigenvalues by {worst['err_printed']:.0%}; derived by "
                f"{residual(worst['err_derived'], 1e-9)} (round-off)"
            ),
        )
    )
