"""Seed 004: damping/frequency table, static-stability parameters, instability map.

Reproduces, with symrv's derived expressions:

* Table 1 — analytic (Eqs. 32, 34) vs exact (quartic roots) slow and fast
  damping and frequency of the RVRTV with G = 1.15 along the reference
  trajectory;
* Fig. 3 — 2G/(G² − Gμ_pμ_y + 1) vs G for μ_pμ_y = 0, 0.01, 0.05, 0.1;
* the statically unstable region in (λ_p, G) (ℓ < 0, Eqs. 40–42);
* the Routh array of the quartic (Eq. 39) in LaTeX;
* Eqs. 25–26, 43 and 44–45 derived, against the printed forms and numpy's quartic roots,
  and the real slow pair between the resonances;
* the biased-average example of symmetric-model data reduction (text after Eq. 34).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

import symrv
from symrv import plotting
from symrv.linear import linear_model
from symrv.numeric.codegen import GridEvaluator
from symrv.report import Erratum, ReportContext, residual, significant
from symrv.report.latex import aligned_equation, standalone
from symrv.stability import hurwitz_conditions, modes, routh_array
from symrv.symbolic import modes as modes_derivation
from symrv.symbolic.pitch_yaw import quartic_in_pair_coefficients
from symrv.symbolic.symbols import SYM
from symrv.trajectory import StraightEntry
from tests.oracles import paper_forms as P
from tests.oracles import paper_forms_seed004 as P4
from tests.oracles.compare import max_relative_difference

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
    w43 = modes_derivation.slow_frequency_near_resonance()
    ctx.add_erratum(
        Erratum(
            key="seed004-eq43-ocr",
            source="seed 004 Eq. 43 (slow frequency near resonance), OCR",
            printed="garbled: legible fragments 'ω_s = ±p{', '(1 − λ_p²)', "
            "'(I_Z − I_X)(I_Y − I_X)', 'G', '(I_Y − I_X)'",
            derived=f"ω_s² ≈ ℓ/(−D_αD_β) undamped = {w43['omega_s2']}",
            evidence=(
                "symrv.symbolic.modes.slow_frequency_near_resonance expands the exact undamped "
                "slow root ω_s² = Λ/2 − ½(Λ² − 4Γ)^½ with B_α, B_β small and writes the derived "
                "pair coefficients through λ_p and G (Eqs. 12-16); the fragments fit this form, "
                "whose sign changes exactly at λ_p = 1 and Gλ_p = 1 as the text says. Against "
                "numpy's roots of Eq. 7 its error is (B_α + B_β)/(−D_αD_β) to first order: "
                "4-10 % at the resonances for G = 1.15 (seed004_forms.md), because at each "
                "resonance only one B vanishes."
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
    ctx.write_text(
        "seed004_forms.md",
        forms_report(),
        title="Eqs. 25-26, 43, 44-45 and the real slow pair",
        group=GROUP,
        description="derived vs printed forms, vs numpy roots of the quartic",
    )
    ctx.write_text(
        "seed004_biased_average.md",
        biased_average_report(),
        title="Biased averages of symmetric-model data reduction",
        group=GROUP,
        description="G = 1.15 example after Eq. 34: printed vs symrv vs residual",
    )


def _slow_root_of_printed_quartic(B_a: float, B_b: float, D_a: float, D_b: float) -> complex:
    """The slow root of the printed undamped Eq. 7 (numpy)."""
    f = B_a + B_b - D_a * D_b
    return complex(min(np.roots([1.0, 0.0, f, 0.0, B_a * B_b]), key=abs))


def forms_report() -> str:
    """Eqs. 25-26, 43, 44-45 derived vs printed, and the real slow pair vs numpy roots."""
    Lam, Q, Gam = sp.symbols("Lambda Q Gamma")
    r = modes_derivation.resolvent_root()
    w43 = modes_derivation.slow_frequency_near_resonance()
    b = modes_derivation.binomial_frequencies()
    x = {v.name: v for v in w43["omega_s2"].free_symbols}
    s = SYM
    printed43 = P4.eq43_slow_frequency(s.p, x["lambda_p"], x["G"], s.Ix, s.Iy, s.Iz) ** 2
    printed44 = P4.eqs44_45_binomial(b["omega_0"], b["Delta_omega"], b["omega_A"])
    checks = [
        ("Eq. 25 resolvent cubic", r["cubic"], P4.eq25_resolvent_cubic(r["symbol"], Lam, Q, Gam)),
        ("Eq. 26 perturbation root", r["a"], P4.eq26_resolvent_root(Lam, Q, Gam)),
        ("Eq. 43 ω_s² (OCR reading)", w43["omega_s2"], printed43),
        ("Eq. 44 ω_f", b["omega_f"], printed44["omega_f"]),
        ("Eq. 45 ω_s", b["omega_s"], printed44["omega_s"]),
    ]
    lines = [
        "# Seed 004 Eqs. 25-26, 43, 44-45, derived",
        "",
        "Derived by symrv.symbolic.modes (resolvent_root, slow_frequency_near_resonance,",
        "binomial_frequencies) from the model's quartic; compared with the printed forms",
        "(symbolic difference, and the largest relative difference at 200 seeded points).",
        "",
        "| form | derived − printed (simplified) | max rel. difference |",
        "|---|---|---|",
    ]
    for name, derived, printed in checks:
        diff = sp.simplify(sp.together(sp.expand(derived - printed)))
        # relative to the terms' magnitudes: round-off of O(10) terms, < 1e-12
        # Γ = ω_f²ω_s² > 0 at the random points (Eq. 26 holds its square root)
        positive = {Gam: sp.Symbol("Gamma_pos", positive=True)}
        rel = max_relative_difference(
            derived.xreplace(positive), printed.xreplace(positive), seed=4
        )
        lines.append(f"| {name} | {diff} | {residual(rel)} |")
    lines += [
        "",
        "Derived forms:",
        "",
        f"* Eq. 25: `{r['cubic']} = 0` (from b = (Λ + a)²/4 and Q² = 4a(b − Γ), Eqs. 21-22)",
        f"* Eq. 26: `a ≈ {r['a']}`",
        f"* Eq. 43: `ω_s² ≈ {w43['omega_s2_pair']}` = `{w43['omega_s2']}`",
        f"* Eqs. 44-45: `ω_f ≈ {b['omega_f']}`, `ω_s ≈ {b['omega_s']}`",
        "",
    ]
    lines += _eq43_table() + _real_pair_table()
    return "\n".join(lines)


def _eq43_table() -> list[str]:
    """Eq. 43 against numpy's slow root of the printed undamped quartic near resonance."""
    w43 = modes_derivation.slow_frequency_near_resonance()["omega_s2"]
    x = {v.name: v for v in w43.free_symbols}
    s = SYM
    f43 = sp.lambdify((s.p, x["lambda_p"], x["G"], s.Ix, s.Iy, s.Iz), w43, "numpy")
    p, G, Ix, Iy = 18.85, 1.15, vehicle_g115().Ix, vehicle_g115().Iy
    lines = [
        "## Eq. 43 near the resonances (RVRTV inertias, G = 1.15, p = 18.85 rad/s, undamped)",
        "",
        "Exact: numpy's slow root m of the printed Eq. 7 with the printed Eqs. 8-9, ω_s² = −m².",
        "Eq. 43 keeps only −D_αD_β of Λ; its first-order error is (B_α + B_β)/(−D_αD_β).",
        "",
        "| λ_p | ω_s² exact | ω_s² Eq. 43 | rel. error | (B_α + B_β)/(−D_αD_β) |",
        "|---|---|---|---|---|",
    ]
    for lam in (0.85, 0.86, 0.88, 0.93, 0.98, 0.99, 1.01, 1.03):
        c = {k: float(v) for k, v in P4.eqs8_9_stiffness(p, lam, G, Ix, Iy, Iy).items()}
        m = _slow_root_of_printed_quartic(c["B_alpha"], c["B_beta"], c["D_alpha"], c["D_beta"])
        exact = float(np.real(-(m**2)))
        approx = float(f43(p, lam, G, Ix, Iy, Iy))
        law = (c["B_alpha"] + c["B_beta"]) / (-c["D_alpha"] * c["D_beta"])
        lines.append(
            f"| {lam:.2f} | {exact:.5g} | {approx:.5g} | {approx / exact - 1:.2e} | {law:.2e} |"
        )
    lines += [
        "",
        "ω_s² < 0 (a real slow pair) exactly for 1/G = 0.870 < λ_p < 1, in both columns.",
        "",
    ]
    return lines


def _real_pair_table() -> list[str]:
    """epicyclic_modes' real slow pair between the resonances vs numpy roots."""
    vehicle = vehicle_g115()
    lines = [
        "## The real slow pair between the resonances (epicyclic_modes)",
        "",
        "RVRTV with G = 1.15, V = 6500 m/s, p midway between p_cry and p_crp. Exact: numpy's",
        "real roots of the quartic (linear_model.charpoly); symrv: Modes.lambda_s_plus and",
        "lambda_s_minus of the 'exact' (eigenvalues) and 'approx' (λ_s ± (−ω_s²)^½, Eqs. 32, 34)",
        "methods; omega_s stays 0 there, as before.",
        "",
        "| ρ [kg/m³] | ℓ | roots (numpy) | exact λ_s± | residual | approx λ_s± | rel. to spread |",
        "|---|---|---|---|---|---|---|",
    ]
    for rho in (1e-4, 1e-2, 0.3):
        base = symrv.FlightCondition(velocity=6500.0, density=rho, roll_rate=1.0)
        cf = modes.critical_frequencies(vehicle, base)
        cond = base.replace(roll_rate=0.5 * (cf.p_crp + cf.p_cry))
        poly = linear_model(vehicle, cond).charpoly()
        roots = np.roots(poly)
        scale = np.max(np.abs(roots))
        real = np.sort(roots[np.abs(roots.imag) <= 1e-9 * scale].real)
        ex = modes.epicyclic_modes(vehicle, cond, "exact")
        ap = modes.epicyclic_modes(vehicle, cond, "approx")
        res = max(abs(ex.lambda_s_plus - real[1]), abs(ex.lambda_s_minus - real[0])) / scale
        spread = real[1] - real[0]
        rel = max(abs(ap.lambda_s_plus - real[1]), abs(ap.lambda_s_minus - real[0])) / spread
        # eigenvalues vs polynomial roots: round-off, 1e-12 of the largest root
        lines.append(
            f"| {rho:g} | {poly[-1]:.4g} | {real[1]:.6g}, {real[0]:.6g} | "
            f"{ex.lambda_s_plus:.6g}, {ex.lambda_s_minus:.6g} | {residual(res)} | "
            f"{ap.lambda_s_plus:.6g}, {ap.lambda_s_minus:.6g} | {rel:.1e} |"
        )
    lines += [
        "",
        "ℓ < 0 ⇔ lambda_s_plus > 0: the static divergence of Eq. 39 ('one of the slow",
        "transient vectors diverges exponentially while the other converges at a higher",
        "rate', after Eq. 43). Denser air (larger μ_pμ_y) closes the unstable band (Fig. 3).",
        "",
    ]
    return lines


def _density_for_slow_frequency(vehicle, condition, omega_s: float) -> float:
    """Density (same V, p) at which the exact sub-resonant |ω_s| equals ``omega_s``."""
    from scipy.optimize import brentq

    cf = modes.critical_frequencies(vehicle, condition)
    rho_edge = condition.density * (condition.roll_rate / cf.p_cry) ** 2

    def miss(rho: float) -> float:
        return abs(modes.epicyclic_modes(vehicle, condition.replace(density=rho)).omega_s) - omega_s

    lo = hi = rho_edge * 1.0001
    while miss(hi) < 0:
        lo, hi = hi, 2 * hi
    return brentq(miss, lo, hi, xtol=1e-15, rtol=1e-14)


def biased_average_report() -> str:
    """Seed 004's G = 1.15 example: printed vs symrv vs residual."""
    ex = P4.BIASED_AVERAGE_EXAMPLE
    table = {row[0]: row for row in P.SEED004_TABLE1}
    vehicle = vehicle_g115()
    traj = StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)
    bias = modes_derivation.apparent_static_slope()["bias"]

    def apparent(veh, h_ft: float) -> tuple[float, float]:
        cond = traj.condition(h_ft * FT, 18.85)
        rho = _density_for_slow_frequency(veh, cond, abs(table[h_ft][4]))
        return modes.apparent_static_slope(veh, cond.replace(density=rho)), rho

    C, rho = apparent(vehicle, 75e3)
    G = modes.critical_frequencies(vehicle, traj.condition(75e3 * FT, 18.85)).G
    over_r = 100 * (round(C, 3) / ex["Cn_beta"] - 1)
    under_r = 100 * (1 - round(C, 3) / ex["minus_Cm_alpha"])
    over = 100 * (C / ex["Cn_beta"] - 1)
    under = 100 * (1 - C / ex["minus_Cm_alpha"])
    rows = [
        ("G", ex["G"], G, 4),
        ("(−C_mα + C_nβ)/2", ex["average"], 0.5 * (ex["Cn_beta"] + ex["minus_Cm_alpha"]), 3),
        ("apparent −C_mα = C_nβ (Nelson)", ex["apparent"], C, 3),
        ("overestimate of C_nβ = 0.267 [%]", ex["overestimate_percent"], over_r, 1),
        ("  (of the unrounded slope)", ex["overestimate_percent"], over, 1),
        ("underestimate of −C_mα = 0.353 [%]", ex["underestimate_percent"], under_r, 1),
        ("  (of the unrounded slope)", ex["underestimate_percent"], under, 1),
    ]
    lines = [
        "# Seed 004: biased averages from a symmetric-vehicle data reduction",
        "",
        "Seed 004, after Eqs. 31-34: 'consider evaluating the static moment slope",
        "coefficients of a vehicle with G = 1.15 and (−C_mα + C_nβ)/2 = 0.31 using Nelson's",
        "analytical model ... This would yield the incorrect average −C_mα = C_nβ = 0.327,",
        "which overestimates the minimum static margin by 22.5% (C_nβ = 0.267) and",
        "underestimates the maximum static margin by 7.4% (C_mα = −0.353).'",
        "",
        "symrv (symrv.symbolic.modes.apparent_static_slope, derived): Nelson's model",
        "(B_α = B_β, so ω_A = 0) reads the vehicle's ω_0 of Eq. 34 as ω_0² = B − D_αD_β/4;",
        "solving for −C_mα = C_nβ = C with the derived pair coefficients (I_Z = I_Y) gives",
        f"C − (−C_mα + C_nβ)/2 = `{bias}` = −ω_A I_Y/(q'Sd): the ω_A term the model ignores,",
        "which grows as q'/p².",
        "",
        "The text gives no flight condition. At the paper's own Table 1 point of 75,000 ft",
        f"(p = 18.85 rad/s, |ω_s| = {abs(table[75e3][4])} rad/s from its numerical roots) symrv",
        "fits the dynamic pressure to that ω_s (exact roots, catalogue RVRTV, density",
        f"{rho:.5g} kg/m³ at the trajectory's speed; the paper's vehicle mass properties are not",
        "published) and evaluates the apparent slope there:",
        "",
        "| quantity | printed | symrv | residual (symrv − printed) |",
        "|---|---|---|---|",
    ]
    for name, printed, derived, digits in rows:
        shown = digits + 1  # one digit beyond the print, to show the residual
        lines.append(
            f"| {name} | {printed} | {derived:.{shown}f} | {derived - printed:+.{shown}f} |"
        )
    lines += [
        "",
        "The printed percentages are those of the printed, rounded 0.327 (0.327/0.267 = 1.2247);",
        "the unrounded slope gives 22.4 % and 7.4 %, within the ±0.19 and ±0.14 points that",
        "the print's ±0.0005 on 0.327 allows.",
        "",
        "The same reduction at the other sub-resonant Table 1 points (|ω_s| printed there):",
        "",
        "| h [ft] | printed ω_s magnitude [rad/s] | apparent C |",
        "|---|---|---|",
    ]
    for h_ft in (100e3, 75e3, 50e3, 25e3, 5e3):
        Ch, _ = apparent(vehicle, h_ft)
        lines.append(f"| {h_ft:,.0f} | {abs(table[h_ft][4])} | {Ch:.4f} |")
    lines += [
        "",
        "Only 75,000 ft gives the printed 0.327. Sensitivity to the unpublished inertia ratio",
        "(75,000 ft, ω_s refitted):",
        "",
        "| I_X/I_Y | apparent C |",
        "|---|---|",
    ]
    for chi in (0.05, vehicle.Ix / vehicle.Iy, 0.15):
        Cc, _ = apparent(vehicle.replace(Ix=chi * vehicle.Iy), 75e3)
        lines.append(f"| {chi:.4f} | {Cc:.4f} |")
    lines += [
        "",
        "0.327 to the printed digits for I_X/I_Y between about 0.07 and 0.15 (slender",
        "re-entry vehicles: ≈ 0.1). tests/reference/test_seed004_forms.py pins the",
        "reproduction.",
        "",
    ]
    return "\n".join(lines)
