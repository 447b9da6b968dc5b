"""Seed 001 and thesis Ch. III: trim behaviour and roll histories.

* seed 001 Fig. 3 — trim magnitude and orientation vs λ for an inertia
  asymmetry and an equivalent aerodynamic asymmetry (δ_α = α_0 = 0.5°);
* thesis Fig. 3 — trim components (α, β) vs λ for a moment asymmetry about
  the z axis;
* seed 001 Figs. 4–7 — roll histories of the RVRTV along the reference
  entry for in-plane and out-of-plane asymmetries, quasi-steady theory and
  3-angular-DOF integration overlaid;
* the roll-rate reduction at first resonance caused by the mass asymmetry
  ``z_cg/d = 0.00333`` alone (text before the RVRTV paragraph: "less than a
  1.8 rad/sec"), quasi-steady theory and 3-DOF integration.
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from scipy.optimize import brentq

import symrv
from symrv import plotting, trim
from symrv.quasi_steady import roll_history_quasi_steady, roll_history_three_dof
from symrv.report import Erratum, ReportContext
from symrv.symbolic import lockin as lockin_derivation
from symrv.symbolic.symbols import ratio_symbols
from tests.oracles import paper_forms as P
from tests.oracles import seed000_001_claims as CL

FT = 0.3048
GROUP = "seed 001 (products of inertia) and seed 002 (thesis Ch. III)"
DELTA = np.radians(0.5)


def fig3(ctx: ReportContext, mu: float = 0.1) -> None:
    text = (
        "The paper shows that the inertia-asymmetry trim never falls below δ above "
        "resonance and vanishes at p = 0, while the aerodynamic trim never falls below its "
        "reference below resonance and vanishes as p → ∞; both equal δ/μ at λ = 1, and "
        "their orientations differ by exactly 180° at every λ. The reproduction, from "
        "symrv's derived ratio form, shows exactly this (the identities are tested: "
        "ratio λ², 180°, δ/μ, thresholds λ² = 1/(2 − μ²) and 2 − μ²)."
    )
    lam = np.linspace(0.0, 3.0, 601)
    aero = trim.trim_from_ratios(lam, mu, 1j * DELTA, 0)
    inertia = trim.trim_from_ratios(lam, mu, 0, 1j * DELTA)
    fig = plotting.plot_curves(
        lam,
        {
            "mass or aerodynamic asymmetry (α_0 = 0.5°)": np.abs(aero) / DELTA,
            "inertia asymmetry (δ_α = 0.5°)": np.abs(inertia) / DELTA,
        },
        xlabel="roll-rate ratio λ = p/p_cr",
        ylabel="|ξ_T| / 0.5°",
        title=f"Seed 001 Fig. 3a: trim magnitude (μ = {mu})",
        ylim=(0, 11),
    )
    ctx.add_figure(
        fig,
        "seed001_fig3a.png",
        title="Fig. 3a: trim magnitude vs λ",
        group=GROUP,
        description=text,
    )
    phi_a = np.degrees(trim.trim_orientation(lam, mu, 1j * DELTA, 0))
    phi_i = np.degrees(trim.trim_orientation(lam, mu, 0, 1j * DELTA))
    fig = plotting.plot_curves(
        lam,
        {"mass or aerodynamic asymmetry": phi_a, "inertia asymmetry": phi_i},
        xlabel="roll-rate ratio λ = p/p_cr",
        ylabel="orientation φ, deg",
        title=f"Seed 001 Fig. 3b: trim orientation (μ = {mu})",
    )
    ctx.add_figure(
        fig,
        "seed001_fig3b.png",
        title="Fig. 3b: trim orientation vs λ",
        group=GROUP,
        description=text,
    )


def thesis_fig3(ctx: ReportContext, mu: float = 0.2) -> None:
    lam = np.linspace(0.0, 3.0, 601)
    xi = trim.trim_from_ratios(lam, mu, 1j * DELTA, 0)  # moment about the z axis: α_TR
    fig = plotting.plot_curves(
        lam,
        {"α_T / α_TR": xi.imag / DELTA, "β_T / α_TR": xi.real / DELTA},
        xlabel="roll-rate ratio λ",
        ylabel="trim component / reference",
        title=f"Thesis Fig. 3: trim components vs λ (μ = {mu})",
        hlines=[(0.0, "")],
    )
    ctx.add_figure(
        fig,
        "thesis_fig3.png",
        title="Thesis Fig. 3: trim components vs λ",
        group=GROUP,
        description=(
            "The thesis describes one component ∝ C = 1 − λ² that changes sign through "
            "λ = 1 and an orthogonal one ∝ D = μλ of fixed sign peaking near λ = 1; the "
            "derived trim shows the in-plane α_T changing sign at λ = 1 and the "
            "out-of-plane β_T one-signed with its extremum near resonance."
        ),
    )


def roll_histories(ctx: ReportContext) -> None:
    rv = symrv.load_vehicle("rvrtv")
    d = rv.d
    entry = dict(velocity0=21600 * FT, gamma=np.radians(-20.6), altitude0=180000 * FT)
    t = np.linspace(0.0, 35.0, 701)
    d25 = np.radians(0.25)
    z = 0.00333 * d
    cases = {
        "in-plane": {
            "inertia (δ_α = −0.25°)": rv.replace(z_cg=z, Jxz=-d25 * (rv.Iy - rv.Ix)),
            "aerodynamic (α_0 = +0.25°)": rv.replace(z_cg=z, aero__Cm0=-d25 * rv.aero.Cm_alpha),
        },
        "out-of-plane": {
            "inertia (δ_β = −0.25°)": rv.replace(z_cg=z, Jxy=-d25 * (rv.Iy - rv.Ix)),
            "aerodynamic (β_0 = +0.25°)": rv.replace(z_cg=z, aero__Cn0=d25 * rv.aero.Cm_alpha),
        },
    }
    rows = [
        "| orientation | asymmetry | p_i [rad/s] | p_end quasi-steady | p_end 3-DOF | "
        "max‖Δp‖ / max‖p‖, t > 2 s |",
        "|---|---|---|---|---|---|",
    ]
    for orient, vehicles in cases.items():
        fig = plotting.figure(7.0, 4.5)
        ax = fig.axes[0]
        pcr_drawn = False
        for k, (label, veh) in enumerate(vehicles.items()):
            for p0 in HISTORY_ROLL_RATES:
                qs = roll_history_quasi_steady(veh, p0, t, **entry)
                dof = roll_history_three_dof(veh, p0, t, **entry)
                h = dof.altitude / FT / 1000
                color = f"C{k}"
                ax.plot(
                    h, dof.p, color=color, lw=1.2, label=f"{label}, 3-DOF" if p0 == 5.0 else None
                )
                ax.plot(
                    h,
                    qs.p,
                    color=color,
                    lw=0.9,
                    ls="--",
                    label=f"{label}, quasi-steady" if p0 == 5.0 else None,
                )
                if not pcr_drawn:
                    ax.plot(h, dof.p_cr, "k:", lw=0.8, label="±p_cr")
                    ax.plot(h, -dof.p_cr, "k:", lw=0.8)
                    pcr_drawn = True
                after = t > 2.0
                err = np.max(np.abs(qs.p[after] - dof.p[after])) / np.max(np.abs(dof.p))
                rows.append(
                    f"| {orient} | {label} | {p0:g} | {qs.p[-1]:.2f} | {dof.p[-1]:.2f} "
                    f"| {err:.3f} |"
                )
        ax.invert_xaxis()
        ax.set_xlabel("altitude, kft")
        ax.set_ylabel("roll rate p, rad/s")
        ax.set_title(f"RVRTV roll histories, {orient} asymmetries, z_cg/d = 0.00333", fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        name = f"seed001_roll_{orient.replace('-', '_')}.png"
        ctx.add_figure(
            fig,
            name,
            title=f"Roll histories, {orient} asymmetries (Figs. 4-7 style)",
            group=GROUP,
            description=(
                "The paper's Figs. 4-5 (6-DOF) and 6-7 (theory vs 6-DOF) show over-spin "
                "near first resonance, spin-up of the out-of-plane inertia asymmetry "
                "deep into the super-resonant region, and only the aerodynamic "
                "asymmetry spinning through zero to lock-in; symrv reproduces these "
                "trends for its catalogue RVRTV (initial roll rates 5, 15, 45 rad/s; "
                "the paper's are not given). The quasi-steady theory (dashed) agrees "
                "with the 3-DOF integration (solid) for the super-resonant over-spin "
                "and the spin-through-zero lock-in, and mispredicts some first-"
                "resonance passages, as the paper notes."
            ),
        )
    ctx.write_text(
        "seed001_roll_table.md",
        "# Roll histories: quasi-steady theory vs 3-angular-DOF\n\n" + "\n".join(rows) + "\n",
        title="Roll-history comparison table",
        group=GROUP,
        description="final roll rates and the largest difference of the two methods",
    )


HISTORY_ROLL_RATES = (5.0, 15.0, 45.0)  # the initial roll rates of roll_histories()


def first_resonance_drop(history) -> tuple[float, float]:
    """Roll-rate reduction at first resonance and the time of first resonance.

    First resonance is the first crossing of ``λ = p/p_cr = 1`` (seed 001,
    footnote to "first resonance"); the reduction is ``p_i`` minus the mean
    roll rate over the first subresonant stretch ``0.8 ≥ λ ≥ 0.6`` after it
    (the mean removes the nutation-driven roll oscillation of the 3-DOF
    integration; all of it lies before the peak dynamic pressure).

    Parameters
    ----------
    history : symrv.quasi_steady.RollHistory
        A roll history with ``p > p_cr`` at entry.

    Returns
    -------
    tuple of float
        ``(p_i − mean p, t of first resonance)``; ``(nan, nan)`` without a crossing.
    """
    lam = history.p / history.p_cr
    if lam[0] <= 1.0 or not np.any(lam <= 1.0):
        return float("nan"), float("nan")
    k = int(np.argmax(lam <= 1.0))
    n = np.arange(lam.size)
    after = (n > k) & (lam <= 0.8) & (lam >= 0.6) & (n < np.argmax(history.p_cr))
    return float(history.p[0] - history.p[after].mean()), float(history.t[k])


def _mass_asymmetry_drop(p0: float, method) -> tuple[float, float]:
    rv = symrv.load_vehicle("rvrtv")
    veh = rv.replace(z_cg=CL.SEED001_ZCG_OVER_D * rv.d)
    t = np.linspace(0.0, 20.0, 4001)
    return first_resonance_drop(method(veh, p0, t, **CL.SEED001_ENTRY))


def first_resonance_markdown() -> str:
    """The table of the seed-001 bound on the first-resonance roll-rate reduction."""
    bound = CL.SEED001_FIRST_RESONANCE_DROP_BOUND
    rows = []
    for p0 in HISTORY_ROLL_RATES:
        qs, t_qs = _mass_asymmetry_drop(p0, roll_history_quasi_steady)
        dof, _ = _mass_asymmetry_drop(p0, roll_history_three_dof)
        if np.isnan(qs):
            rows.append(f"| {p0:g} | — | no first resonance (p_i < p_cr at entry) | — | — |")
            continue
        verdict = "reproduced" if 0 < max(qs, dof) < bound else "NOT reproduced"
        rows.append(f"| {p0:g} | {t_qs:.2f} | {qs:.3f} | {dof:.3f} | {verdict} |")
    limits = {}
    for name, method, bracket in (
        ("quasi-steady", roll_history_quasi_steady, (45.0, 70.0)),
        ("3-DOF", roll_history_three_dof, (40.0, 60.0)),
    ):
        limits[name] = brentq(
            lambda p0, m=method: _mass_asymmetry_drop(p0, m)[0] - bound, *bracket, xtol=0.05
        )
    rv = symrv.load_vehicle("rvrtv")
    return "\n".join(
        [
            "# Seed 001: roll-rate reduction at first resonance by the mass asymmetry alone",
            "",
            "Claim (seed 001, paragraph before the RVRTV description): 'This particular mass",
            f"asymmetry [z_cg/d = {CL.SEED001_ZCG_OVER_D}] would cause less than a {bound} rad/sec "
            "reduction in roll",
            "rate at first resonance for the reentry conditions and initial roll rates used for",
            "Figs. 4 and 5'. symrv: catalogue RVRTV with only z_cg, the paper's entry (21,600 fps,",
            "−20.6°, 180,000 ft), quasi-steady theory (seed 001 Eqs. 3–6) and 3-angular-DOF",
            "integration from zero angles; reduction = p_i − mean p over 0.8 ≥ λ ≥ 0.6 after the",
            "first λ = 1 crossing. The paper does not print its initial roll rates; these are the",
            "ones of the roll-history figures of this report.",
            "",
            "| p_i [rad/s] | t of first resonance [s] | reduction, quasi-steady [rad/s] | "
            "reduction, 3-DOF [rad/s] | verdict (0 < reduction < 1.8) |",
            "|---|---|---|---|---|",
            *rows,
            "",
            "The reduction grows with p_i (first resonance at higher q'); it reaches "
            f"{bound} rad/s",
            f"at p_i = {limits['quasi-steady']:.1f} rad/s (quasi-steady) and "
            f"{limits['3-DOF']:.1f} rad/s (3-DOF, whose",
            "angle of attack lags the trim and stays larger after resonance), so the printed",
            "bound holds for the paper's",
            "initial roll rates if they are below about "
            f"{min(limits.values()):.0f} rad/s; p_cr at entry is "
            f"{_entry_p_cr(rv):.2f} rad/s,",
            "so an initial roll rate must exceed it for the vehicle to pass first resonance.",
            "",
        ]
    )


def _entry_p_cr(rv) -> float:
    veh = rv.replace(z_cg=CL.SEED001_ZCG_OVER_D * rv.d)
    return float(
        roll_history_quasi_steady(veh, 1.0, np.array([0.0, 0.1]), **CL.SEED001_ENTRY).p_cr[0]
    )


def errata(ctx: ReportContext) -> None:
    r = ratio_symbols()
    da, db = lockin_derivation.trim_derivatives()
    pa, pb = P.thesis_trim_derivatives(
        r["lam"],
        r["mu"],
        r["beta_TR"],
        r["alpha_TR"],
        r["delta_beta"],
        r["delta_alpha"],
        printed=True,
    )
    point = {
        r["lam"]: 0.9,
        r["mu"]: 0.2,
        r["beta_TR"]: 0.003,
        r["alpha_TR"]: -0.002,
        r["delta_beta"]: 0.001,
        r["delta_alpha"]: 0.004,
    }
    vals = {
        k: float(sp.N(v.subs(point))) for k, v in {"da": da, "db": db, "pa": pa, "pb": pb}.items()
    }
    ctx.add_erratum(
        Erratum(
            key="thesis-3-4-derivatives",
            source="thesis Eq. 3-4, ∂α/∂λ and ∂β/∂λ",
            printed=(
                "'∂α/∂λ' = −(2λA − μB + 2λβ_J C + 2λα_J D)/S₂ + …; "
                "'∂β/∂λ' = −(2λB + μA + 2λα_J C + 2λβ_J D)/S₂ + …"
            ),
            derived=(
                "∂β/∂λ is the first printed expression; ∂α/∂λ = −(2λB + μA + 2λα_J C − "
                "2λβ_J D)/S₂ + (BC − AD)(4λC − 2μD)/S₂²"
            ),
            evidence=(
                "symrv.symbolic.lockin.trim_derivatives() differentiates the derived trim; at "
                "λ = 0.9, "
                f"μ = 0.2 (and small reference trims) it gives ∂α/∂λ = {vals['da']:.6g}, "
                f"∂β/∂λ = {vals['db']:.6g}, while the printed labels give {vals['pa']:.6g} and "
                f"{vals['pb']:.6g}; the printed '∂α/∂λ' equals the derived ∂β/∂λ."
            ),
        )
    )
    ctx.add_erratum(
        Erratum(
            key="seed001-beta-TR",
            source="seed 001, reference trims after Eq. 5",
            printed="β_TR = β_0 − C_A y_cg/(C_mo d)",
            derived="β_TR = β_0 − C_A y_cg/(C_mα d)",
            evidence=(
                "symrv.symbolic.trim.ratio_form() eliminates every vehicle parameter from the "
                "derived C̄/B̄ only with C_mα in the denominator (as in α_TR); with C_m0 the "
                "elimination leaves C_m0 behind and the ratio form does not close."
            ),
        )
    )


def run(ctx: ReportContext) -> None:
    """Write the seed-001 and thesis trim figures, the roll histories and the drop bound."""
    errata(ctx)
    fig3(ctx)
    thesis_fig3(ctx)
    roll_histories(ctx)
    ctx.write_text(
        "seed001_first_resonance.md",
        first_resonance_markdown(),
        title="Roll-rate reduction at first resonance (mass asymmetry alone)",
        group=GROUP,
        description=(
            "the printed bound 'less than a 1.8 rad/sec reduction in roll rate at first "
            "resonance' for z_cg/d = 0.00333, quasi-steady theory and 3-DOF integration"
        ),
    )
