"""Reduced angular-motion equations: derive, compare with the papers, write LaTeX.

Seeds 001 (Eq. 1, Eq. 6), 002 (Eqs. 2-20, 2-21, 2-23) and 004 (Eqs. 1-2).
Writes ``derivations.tex`` (every derived equation) and ``reductions.md``
(each derived coefficient against the paper's form) and records the
printed forms the derivation corrects.
"""

from __future__ import annotations

import sympy as sp

from symrv.report import Erratum, ReportContext, latex, residual
from symrv.symbolic import reduce as R
from symrv.symbolic.symbols import SYM as s
from tests.oracles import paper_forms as P
from tests.oracles.compare import max_relative_difference, symbolic_difference

NO_MAGNUS = {s.Cm_p_beta: 0, s.Cn_p_alpha: 0}


def comparisons() -> list[tuple[str, str, sp.Expr, sp.Expr, str]]:
    """(name, source, derived, reference, note) for every compared coefficient."""
    rows = []
    pair = R.pitch_yaw_equations()
    for name, ref in P.seed004_pair().items():
        rows.append(
            (
                name,
                "seed 004 Eqs. 1-2",
                pair[name].subs(NO_MAGNUS),
                ref,
                "Magnus terms (absent from the paper) set to zero",
            )
        )
    hc = R.complex_aoa_equation()
    for label, derived, ref in zip(
        ("Ā", "B̄", "C̄"), (hc.A, hc.B, hc.C), P.seed001_complex(), strict=True
    ):
        rows.append((label, "seed 001 Eq. 1", derived, ref, ""))
    th = R.principal_axis_equation()
    for label, derived, ref in zip(
        ("E_P", "F_P", "G_P"), (th.A, th.B, th.C), P.thesis_principal(), strict=True
    ):
        note = "first G_P term with the corrected sign (errata)" if label == "G_P" else ""
        rows.append((label, "thesis Eq. 2-20", derived, ref, note))
    beta_J, alpha_J = R.principal_axis_angles()
    geo = R.geometric_axis_equation()
    for label, derived, ref in zip(
        ("E", "F", "G"), (geo.A, geo.B, geo.C), P.thesis_geometric(beta_J, alpha_J), strict=True
    ):
        rows.append((label, "thesis Eq. 2-23", derived, ref, "as reconstructed (errata)"))
    roll = R.roll_equation()
    rows.append(
        (
            "ṗ",
            "seed 001 Eq. 6",
            roll.pdot_generic,
            P.seed001_roll(s.M_X),
            "reconstructed M_X term (errata)",
        )
    )
    return rows


def _table(rows) -> str:
    lines = [
        "# Derived reduced equations vs the papers",
        "",
        "Each coefficient is derived by `symrv.symbolic.reduce` from the 6-DOF",
        "rigid-body model and compared with the paper's form (as reconstructed",
        "in the reading aid): symbolically, and at 200 seeded random parameter",
        "points (largest difference relative to the sum of the term magnitudes; below",
        "1e-12 it is round-off and printed as that bound).",
        "",
        "| coefficient | source | symbolically equal | max rel. difference | note |",
        "|---|---|---|---|---|",
    ]
    for k, (name, source, derived, ref, note) in enumerate(rows):
        equal = symbolic_difference(derived, ref) == 0
        err = max_relative_difference(derived, ref, seed=1000 + k)
        # 1e-12: the difference is relative to the sum of the terms' magnitudes, so each
        # evaluation contributes at most (number of operations, < 1e3) × eps ≈ 2e-13; below
        # the bound the two forms are equal to round-off (measured up to 7e-15).
        lines.append(
            f"| {name} | {source} | {'yes' if equal else 'NO'} | {residual(err, 1e-12)} | {note} |"
        )
    return "\n".join(lines) + "\n"


def _errata(ctx: ReportContext) -> None:
    derived_GP = R.principal_axis_equation().C
    printed_GP = P.thesis_principal(printed_sign=True)[2]
    diff = sp.factor(sp.expand(printed_GP - derived_GP))
    roll = R.roll_equation()
    beta_J, _ = R.principal_axis_angles()
    G = R.geometric_axis_equation().C
    for erratum in (
        Erratum(
            key="thesis-2-20-GP-sign",
            source="thesis Eq. 2-20, first term of G_P",
            printed="+C_Mθ̇ (C_yo + i C_zo) d/(2V M' I')",
            derived="−C_Mθ̇ (C_yo + i C_zo) d/(2V M' I')",
            evidence=(
                "symrv.symbolic.reduce.principal_axis_equation() derives G_P from the 6-DOF model; "
                f"printed − derived = `{diff}` (non-zero). The term is O(1/(I'M'V)) and the thesis "
                "deletes it, so no later result is affected."
            ),
        ),
        Erratum(
            key="thesis-2-21-Cyo-sign",
            source="thesis Eq. 2-21 (roll, principal axes)",
            printed="δZ (C_Nθ β_P + C_yo) inside −(δY(...) − δZ(...))",
            derived="δZ (C_Nθ β_P − C_yo): M_X = F_z δY − F_y δZ of Eq. 2-10",
            evidence=(
                f"derived external roll moment M_X = `{sp.factor_terms(roll.M_X)}` with "
                "δY = −y_cg, δZ = −z_cg; the side force is (C_yβ β + C_yo) q'S with C_yβ = −C_Nθ, "
                "so C_yo enters with the opposite sign to C_Nθ β."
            ),
        ),
        Erratum(
            key="thesis-2-23-G",
            source="thesis Eq. 2-23 (geometric axes), G",
            printed=("−C_xo(δZ − iδY)/(I'd) (no i); +ip(C_Mpθ + C_Mθ̇)θ_J d/(2VI'); +ipθ_J"),
            derived=(
                "−iC_xo(δZ − iδY)/(I'd); −ip(C_Mpθ + C_Mθ̇)θ_J d/(2VI'); +iṗθ_J (G = G_P + F_P θ_J)"
            ),
            evidence=(
                "geometric_axis_equation() substitutes θ_P = θ − θ_J into the derived Eq. 2-20; "
                "its G equals the reconstructed form symbolically (reductions.md); the derived "
                f"coefficient of β_J in G is `{sp.factor_terms(G.coeff(beta_J))}`."
            ),
        ),
        Erratum(
            key="seed001-eq6-MX",
            source="seed 001 Eq. 6 (OCR lost the M_X term and its definition)",
            printed="ṗ = (1/I_X){ (1/I)[J_XY(M_Y − I_X p r) + J_XZ(M_Z + I_X p q)] } (no M_X)",
            derived="ṗ = (1/I_X){ M_X + (1/I)[J_XY(M_Y − I_X p r) + J_XZ(M_Z + I_X p q)] }",
            evidence=(
                "roll_equation() solves Euler's equations with products of inertia to first order "
                f"in J and in q, r: `{roll.pdot_generic}`; M_X of the model is `{roll.M_X}`."
            ),
        ),
    ):
        ctx.add_erratum(erratum)


def run(ctx: ReportContext) -> None:
    """Write the derived equations and their comparison with the papers."""
    ctx.write_text(
        "derivations.tex",
        latex.document(),
        title="LaTeX of every derived equation",
        group="Derived equations",
        description=(
            "pitch/yaw pair (seed 004), complex angle of attack (seed 001, thesis), "
            "roll, trim, quartic and static boundary, Glover's G, ball and flap"
        ),
    )
    ctx.write_text(
        "reductions.md",
        _table(comparisons()),
        title="Derived coefficients vs the papers' forms",
        group="Derived equations",
        description="symbolic identity and 200-point check of every reduced coefficient",
    )
    _errata(ctx)
