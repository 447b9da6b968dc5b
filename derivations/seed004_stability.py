"""Seed 004: damping/frequency table, static-stability parameters, instability map.

Reproduces, with symrv's derived expressions:

* Table 1 — analytic (Eqs. 32, 34) vs exact (quartic roots) slow and fast
  damping and frequency of the RVRTV with G = 1.15 along the reference
  trajectory;
* Fig. 3 — 2G/(G² − Gμ_pμ_y + 1) vs G for μ_pμ_y = 0, 0.01, 0.05, 0.1;
* the statically unstable region in (λ_p, G) (ℓ < 0, Eqs. 40–42);
* the Routh array of the quartic (Eq. 39) in LaTeX.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

import symrv
from symrv import plotting
from symrv.numeric.codegen import GridEvaluator
from symrv.report import Erratum, ReportContext, significant
from symrv.report.latex import aligned_equation, standalone
from symrv.stability import hurwitz_conditions, modes, routh_array
from symrv.symbolic import modes as modes_derivation
from symrv.symbolic.pitch_yaw import quartic_in_pair_coefficients
from symrv.trajectory import StraightEntry
from tests.oracles import paper_forms as P

FT = 0.3048
GROUP = "seed 004 (unsymmetrical stability derivatives)"
ALTITUDES_FT = (200e3, 150e3, 100e3, 75e3, 50e3, 25e3, 5e3)


def vehicle_g115():
    """The RVRTV with the static-moment asymmetry of Table 1 (−C_mα = 0.353, C_nβ = 0.267)."""
    return symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)


def table1() -> str:
    vehicle = vehicle_g115()
    traj = StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)
    lines = [
        "# Seed 004 Table 1: analytic vs exact damping and frequency (G = 1.15)",
        "",
        "RVRTV (catalogue) with −C_mα = 0.353, C_nβ = 0.267 (the values quoted after Eq. 34;",
        "G = 1.150), p = 18.85 rad/s, on the straight reference entry (21,600 ft/s, γ = −20.6°,",
        "180,000 ft, no gravity, US 1976 atmosphere, Allen–Eggers speed). 'approx' is the seed's",
        "closed form (Eqs. 31-34) derived by symrv.symbolic.modes; 'exact' the roots of the "
        "derived",
        "quartic.",
        "Frequencies are signed as in Eqs. 44-45 (ω_s < 0 above resonance).",
        "",
        "| h [ft] | V [ft/s] | λ_p | λ_s approx | λ_s exact | rel. | ω_s approx | ω_s exact | rel."
        " | λ_f rel. | ω_f approx | ω_f exact | rel. |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for h_ft in ALTITUDES_FT:
        cond = traj.condition(h_ft * FT, 18.85)
        ex = modes.epicyclic_modes(vehicle, cond, "exact")
        ap = modes.epicyclic_modes(vehicle, cond, "approx")
        lam_p = modes.critical_frequencies(vehicle, cond).lambda_p
        # The exact damping rates are eigenvalues of the 4×4 state matrix, exact to about
        # eps × ‖A‖ ≈ 1.4e-14 1/s (measured against 40-digit eigenvalues): 3e-12 of λ_s at
        # 200,000 ft, where approx/exact − 1 is 1.1e-10. One significant digit is what that
        # relative difference supports; the frequencies' (≥ 1e-7) keep two.
        lines.append(
            f"| {h_ft:,.0f} | {cond.velocity / FT:,.0f} | {lam_p:.3f} | {ap.lambda_s:.7g} | "
            f"{ex.lambda_s:.7g} | {significant(ap.lambda_s / ex.lambda_s - 1, 1)} | "
            f"{ap.omega_s:.6g} | {ex.omega_s:.6g} | {ap.omega_s / ex.omega_s - 1:.1e} | "
            f"{significant(ap.lambda_f / ex.lambda_f - 1, 1)} | {ap.omega_f:.6g} | "
            f"{ex.omega_f:.6g} | {ap.omega_f / ex.omega_f - 1:.1e} |"
        )
    lines += [
        "",
        "The paper's Table 1 (its vehicle's mass properties and damping are not published,",
        "so the numbers differ; the agreement of analytic and exact values is the point):",
        "",
        "| h [ft] | λ_s analytic | ω_s analytic | λ_s numerical | ω_s numerical |",
        "|---|---|---|---|---|",
    ]
    for h_ft, la, wa, ln, wn in P.SEED004_TABLE1:
        lines.append(f"| {h_ft:,.0f} | {la} | {wa} | {ln} | {wn} |")
    lines += [
        "",
        "As in the paper, the analytic damping rates agree with the exact ones to more than",
        "five significant figures at every altitude, and ω_s to within 0.2 % down to",
        "25,000 ft. The fast frequency ω_f is within 0.04 % down to 50,000 ft; below, the",
        "error grows as ½(λ_f/ω_f)², the damping term that Eq. 33 drops from Λ.",
        "",
    ]
    return "\n".join(lines)


def band_figure(ctx: ReportContext) -> None:
    b = modes_derivation.static_boundary()
    G = np.linspace(0.4, 3.0, 521)
    curves = {}
    for mm in (0.0, 0.01, 0.05, 0.1):
        expr = (
            b["band_condition"]
            .subs(b["mu_p"] * b["mu_y"], mm)
            .subs({b["mu_p"]: np.sqrt(mm), b["mu_y"]: np.sqrt(mm)})
        )
        f = sp.lambdify(b["G"], expr, "numpy")
        curves[f"μ_pμ_y = {mm:g}"] = f(G)
    fig = plotting.plot_curves(
        G,
        curves,
        xlabel="G",
        ylabel="2G / (G² − G μ_p μ_y + 1)",
        title="Seed 004 Fig. 3: static stability within the resonance region",
        hlines=[(1.0, "boundary (Eq. 42)")],
        ylim=(0.6, 1.15),
        annotations=[
            (1.9, 1.07, "stable within resonances"),
            (1.9, 0.64, "unstable within resonances"),
        ],
    )
    ctx.add_figure(
        fig,
        "seed004_fig3.png",
        title="Fig. 3: static-stability parameter vs G",
        group=GROUP,
        description=(
            "The seed plots the left side of Eq. 42 against G for μ_pμ_y = 0 … 0.1; "
            "symrv derives it from ℓ = 0 of its own quartic. Each curve with "
            "μ_pμ_y > 0 crosses 1 at G₋ and G₊ = 1/G₋; between them the vehicle stays "
            "statically stable through the resonances, and the range widens with "
            "μ_pμ_y (lower altitude), as the paper states."
        ),
    )


def instability_map(ctx: ReportContext, mm: float = 0.02) -> None:
    b = modes_derivation.static_boundary()
    lam, G = b["lambda_p"], b["G"]
    ell = b["ell_over_factor"].subs({b["mu_p"]: np.sqrt(mm), b["mu_y"]: np.sqrt(mm)})
    grid = GridEvaluator({"ell": ell}, {"lambda_p": lam, "G": G})
    lp = np.linspace(0.6, 1.4, 401)
    Gs = np.linspace(0.6, 1.6, 401)
    LP, GG = np.meshgrid(lp, Gs)
    unstable = grid(lambda_p=LP, G=GG)["ell"] < 0
    # exact boundary from the derived Eq. 41 roots, for the G where they are real
    roots = [
        sp.lambdify(G, r.subs({b["mu_p"]: np.sqrt(mm), b["mu_y"]: np.sqrt(mm)}), "numpy")
        for r in b["roots"]
    ]
    Gb = np.linspace(0.6, 1.6, 2001)
    with np.errstate(invalid="ignore"):
        r = [np.sqrt(np.real_if_close(f(Gb.astype(complex)))) for f in roots]
    real = np.all([np.abs(np.imag(x)) < 1e-12 for x in r], axis=0)
    segments = []
    edges = np.flatnonzero(np.diff(np.concatenate([[0], real.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        run = slice(start, stop)
        segments.append(
            (
                np.concatenate([np.real(r[0])[run], np.real(r[1])[run][::-1]]),
                np.concatenate([Gb[run], Gb[run][::-1]]),
            )
        )
    fig = plotting.plot_region_map(
        lp,
        Gs,
        unstable,
        xlabel="λ_p = p / p_crp",
        ylabel="G = p_crp / p_cry",
        title=f"Statically unstable region (ℓ < 0), μ_pμ_y = {mm}",
        boundaries={"Eq. 41": segments},
        vlines=[(1.0, "λ_p = 1")],
        curves={"G λ_p = 1": (1.0 / Gs, Gs)},
    )
    ctx.add_figure(
        fig,
        "seed004_static_map.png",
        title="Statically unstable region in (λ_p, G)",
        group=GROUP,
        description=(
            "ℓ < 0 evaluated on a 401×401 grid (compiled evaluator) from the derived "
            "quartic; black: the derived Eq. 41 boundary. The band lies between the "
            "undamped resonances λ_p = 1 and Gλ_p = 1, as the paper states."
        ),
    )


def errata(ctx: ReportContext) -> None:
    vehicle = vehicle_g115()
    traj = StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)
    cond = traj.condition(200e3 * FT, 18.85)
    lam = modes.critical_frequencies(vehicle, cond).lambda_p
    ws = modes.epicyclic_modes(vehicle, cond).omega_s
    ctx.add_erratum(
        Erratum(
            key="seed004-table1-omega-sign",
            source="seed 004 Table 1 vs Eqs. 44-45",
            printed="ω_s = +13.039 (200,000 ft) and +4.1384 (150,000 ft), "
            "negative below 100,000 ft",
            derived="ω_s < 0 above first resonance (λ_p > 1), > 0 below, "
            "as the text of Eq. 45 says",
            evidence=(
                f"at 200,000 ft the derived λ_p = {lam:.2f} > 1 (super-resonant) and the slow root "
                f"turns against the roll (ω_s = {ws:.3f} rad/s); the table's magnitudes and the "
                "sign "
                "change between 150,000 and 100,000 ft (first resonance) agree, so the table uses "
                "the opposite sign convention. symrv follows the text (Eq. 45)."
            ),
        )
    )
    cond25 = traj.condition(25e3 * FT, 18.85)
    ex = modes.epicyclic_modes(vehicle, cond25, "exact")
    ap = modes.epicyclic_modes(vehicle, cond25, "approx")
    err = abs(ap.omega_f / ex.omega_f - 1)
    law = 0.5 * (ex.lambda_f / ex.omega_f) ** 2
    # the paper's own Table 1 at 25,000 ft: λ_s ≈ λ_f = −3.0028, ω_s = −59.446 (its sign);
    # ω_f = |ω_s| + 2Δω with Δω ≈ p(1 − I_X/2I) ≈ 18.85·0.95
    wf_paper = 59.446 + 2 * 18.85 * 0.95
    law_paper = 0.5 * (3.0028 / wf_paper) ** 2
    ctx.add_erratum(
        Erratum(
            key="seed004-omega-f-accuracy",
            source="seed 004, Numerical Analysis: ω_f 'accurate to within 0.04 % over the complete "
            "altitude range' of Table 1",
            printed="|Δω_f/ω_f| ≤ 0.04 % down to 5,000 ft",
            derived="|Δω_f/ω_f| ≈ ½(λ_f/ω_f)²: Eq. 33 drops the damping term (A_αA_β − 6(c/4)²) "
            "of Λ; ≤ 0.04 % only where (λ_f/ω_f)² < 8e-4",
            evidence=(
                f"RVRTV (catalogue) at 25,000 ft: measured {err:.2e}, law {law:.2e}; with the "
                f"paper's own Table 1 values at 25,000 ft (λ = −3.0028, ω_f ≈ {wf_paper:.1f}) the "
                f"law gives {law_paper:.2e} > 4e-4. symrv's test pins 0.04 % down to 50,000 ft and "
                "the error law below."
            ),
        )
    )
    ctx.add_erratum(
        Erratum(
            key="seed004-G-definition",
            source="seed 004, Numerical Analysis: 'G = 1.15 (C_nβ = −1.3 C_mα)'",
            printed="C_nβ = −1.3 C_mα",
            derived="−C_mα = 1.3225 C_nβ (G² = −C_mα/C_nβ for I_Y = I_Z, Eq. 12)",
            evidence=(
                "Eq. 12 with I_Y = I_Z gives G² = −C_mα/C_nβ, so G = 1.15 needs −C_mα/C_nβ = "
                "1.3225; the text's own values (C_nβ = 0.267, C_mα = −0.353, average 0.31) give "
                f"G = {np.sqrt(0.353 / 0.267):.4f}. The printed relation inverts the ratio."
            ),
        )
    )


def routh_latex() -> str:
    """The Routh array of the quartic (Eq. 39) and its criteria, derived, in LaTeX."""
    c, f, k, ell = sp.symbols("c f k l")
    names = {ell: r"\ell"}
    arr = routh_array([1, c, f, k, ell])
    powers = ["m^4", "m^3", "m^2", "m^1", "m^0"]
    newline = " \\\\"
    lines = [
        r"\section*{Routh array of $m^4 + c m^3 + f m^2 + k m + \ell$ (seed 004 Eq. 39)}",
        r"\begin{tabular}{c|ccc}",
    ]
    for power, row in zip(powers, arr.rows, strict=True):
        cells = " & ".join("$" + sp.latex(sp.factor(e), symbol_names=names) + "$" for e in row)
        lines.append(f"${power}$ & {cells}{newline}")
    lines += [
        r"\end{tabular}",
        "",
        r"\section*{Hurwitz conditions (all $> 0$ for stability)}",
        r"\begin{align*}",
    ]
    conds = [
        sp.latex(sp.factor(e), symbol_names=names) for e in hurwitz_conditions([1, c, f, k, ell])
    ]
    lines.append((newline + "\n").join(f"& {e} > 0" for e in conds))
    lines += [
        r"\end{align*}",
        "",
        r"\section*{Eq. 7 coefficients (products with $C_\alpha$, $C_\beta$ dropped)}",
        r"\begin{align*}",
    ]
    q = quartic_in_pair_coefficients(False)
    pair_names = {}
    for e in q.values():
        for x in e.free_symbols:
            letter, axis = x.name.split("_")
            pair_names[x] = f"{letter}_{{\\{axis}}}"
    lines.pop()  # each coefficient is an align* block of its own
    for n, e in q.items():
        lines += aligned_equation(sp.Symbol(r"\ell" if n == "l" else n), e, pair_names)
    return standalone(
        lines,
        "Routh array of the seed 004 quartic (Eq. 39)",
        generator="derivations/seed004_stability.py",
    )


def run(ctx: ReportContext) -> None:
    """Write the seed-004 stability table, figures and errata."""
    ctx.write_text(
        "seed004_routh.tex",
        routh_latex(),
        title="Routh array of the quartic (Eq. 39)",
        group=GROUP,
        description="derived Routh array, Hurwitz conditions and Eq. 7 coefficients, LaTeX",
    )
    ctx.write_text(
        "seed004_table1.md",
        table1(),
        title="Table 1: damping and frequency",
        group=GROUP,
        description="analytic vs exact λ, ω along the reference trajectory",
    )
    band_figure(ctx)
    instability_map(ctx)
    errata(ctx)
