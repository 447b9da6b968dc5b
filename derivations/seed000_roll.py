"""Seed 000 (Glover 1965): roll amplification, roll equilibrium, inertia-difference oscillation.

Reproduces, with symrv's derived expressions (:mod:`symrv.roll`):

* Fig. 3 — ``G`` against ``B/E`` for ``D = 0.06`` and a family of
  ``±D cot ψ0``, with the roll equilibria ``(B/E)_e`` (Eq. 16) marked;
* the derived forms against the printed Eqs. 9, 11–18 and 21 (symbolic
  identity and 200 seeded points), the text's Eq. 17 and resonance numbers,
  Eq. 21 against an integration of the torque-free Euler equations, and the
  derived roll acceleration against the trim of the full 6-DOF model at
  frozen roll rate;
* the c.g.-offset example's claims (text after Figs. 8–11, Summary items
  3–6): sign changes of the roll torque with ``Δx/d``, ``C_n0`` and ``p``,
  and the trends of the roll change to impact (quasi-steady roll equation),
  with the claims that need the lost ``q(t)`` history listed;
* the errata: OCR damage confirmed by the derivation, an order-of-terms
  inconsistency between Eqs. 9 and 13, the Eq. 17 example value, and the
  reading aid's quadrant note.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from symrv import roll
from symrv.model import FlightCondition
from symrv.plotting.roll import plot_curves_with_roots
from symrv.quasi_steady import roll_history_quasi_steady
from symrv.report import Erratum, ReportContext, residual
from symrv.symbolic import roll as roll_derivation
from symrv.symbolic.symbols import SYM as s
from tests.oracles import glover_cases as GC
from tests.oracles import paper_forms_glover as PG
from tests.oracles import seed000_001_claims as CL

GROUP = "seed 000 (Glover: roll amplification)"
FIG3_D = 0.06
FIG3_K = (-0.2, -0.1, 0.0, 0.1, 0.2)
NO_MAGNUS = {s.Cm_p_beta: 0}
GLOVER_PLANE = {s.z_cg: 0, s.Jxy: 0, s.Jxz: 0, s.CY0: 0, s.CZ0: 0, s.Cl0: 0, s.Cl_p: 0}


def integrate_torque_free(p_i, R, Ix, Iy, Iz, periods: float = 6.0):
    """Integrate Euler's torque-free equations (seed 000 Eqs. 1–3, l = m = n = 0).

    SciPy DOP853, rtol 1e-10, from ``q = 0, r = −R`` (the ``t = 0`` of Eqs. 19, 20).
    Returns ``(peak-to-peak roll-rate change, mean period between the minima
    of p, exact peak-to-peak change from the energy and momentum integrals)``.
    The minima of ``p`` are where ``r = 0`` (``ṗ ∝ qr``), found as events.
    """
    sol = GC.euler_torque_free(p_i, R, Ix, Iy, Iz, periods)
    T = sol.t[-1]
    t_min = sol.t_events[0]
    p_min = np.array([sol.sol(tk)[0] for tk in t_min])
    tt = np.linspace(0.0, T, 20001)
    pp = sol.sol(tt)[0]
    swing = float(max(pp.max(), p_i) - min(pp.min(), p_min.min()))
    # Exact: at r = 0 the integrals 2T = I_X p² + I_Y q², H² = I_X² p² + I_Y² q² give p².
    two_T = Ix * p_i**2 + Iz * R**2
    H2 = Ix**2 * p_i**2 + Iz**2 * R**2
    p_extreme = math.sqrt((H2 - Iy * two_T) / (Ix * (Ix - Iy)))
    return swing, float(np.mean(np.diff(t_min))), abs(abs(p_i) - p_extreme)


# ---------------------------------------------------------------------------
# Figure 3
# ---------------------------------------------------------------------------
def fig3_data():
    """``B/E`` grid, ``G`` curves and equilibria for Fig. 3 (``D = 0.06``)."""
    x = np.linspace(0.0, 3.0, 1501)
    curves, roots = {}, {}
    for k in FIG3_K:
        label = f"±D cot ψ0 = {k:+.1f}" if k else "±D cot ψ0 = 0"
        cot = k / FIG3_D
        curves[label] = roll.amplification_G(x, FIG3_D, cot, 1)
        roots[label] = [roll.equilibrium_B_over_E(FIG3_D, cot, 1)]
    return x, curves, roots


def fig3(ctx: ReportContext) -> None:
    x, curves, roots = fig3_data()
    fig = plot_curves_with_roots(
        x,
        curves,
        roots,
        xlabel="B/E  (= λ²)",
        ylabel="G = ṗ / ṗ₀",
        title=f"Seed 000 Fig. 3: roll amplification, D = {FIG3_D}",
        vlines=[(1.0, "resonance B/E = 1")],
        ylim=(-60.0, 60.0),
    )
    zeros = ", ".join(f"{r[0]:.4f}" for r in roots.values())
    ctx.add_figure(
        fig,
        "seed000_fig3.png",
        title="Fig. 3: roll amplification G vs B/E",
        group=GROUP,
        description=(
            "The paper's Fig. 3 shows typical variations of Glover's roll amplification "
            "factor G (Eq. 11) with B/E: G = 1 at p = 0, a large positive or negative "
            "peak near roll-yaw resonance B/E = 1 whose sign depends on ±D cot ψ0, a zero "
            "(the roll equilibrium) close to resonance, and G → 0⁻ far above it. The "
            "paper's figure itself is not in the available copy, so only these "
            "features can be compared. symrv's curves come from the derived G "
            "(quasi-steady trim of the derived complex angle-of-attack equation, times "
            "the roll torque of the c.g. offset), drawn for D = 0.06 and "
            f"±D cot ψ0 = {', '.join(f'{k:g}' for k in FIG3_K)}, and show every "
            "feature the text describes: G(0) = 1, G(1) = −(±cot ψ0)/D, zeros "
            "(circles, Eq. 16) at "
            f"B/E = {zeros}, below resonance for ±D cot ψ0 > 0 and above it for "
            "±D cot ψ0 < 0, and G < 0 for B/E beyond the zero."
        ),
    )


# ---------------------------------------------------------------------------
# Checks table
# ---------------------------------------------------------------------------
def _to_model(expr: sp.Expr) -> sp.Expr:
    return sp.sympify(expr).xreplace(PG.equivalent_vehicle())


def _printed_identities():
    """(label, derived, printed) pairs of the symbolic comparison, in model symbols."""
    tr = roll_derivation.trim_roll_symbolic()
    first = roll_derivation.trim_roll_symbolic(drag=False, second_order=False)
    amp = roll_derivation.amplification_symbolic()
    osc = roll_derivation.roll_oscillation_symbolic()
    X, D, c, sg = amp.B_over_E, amp.D, amp.cot_psi0, amp.sign
    plane = {**GLOVER_PLANE, **NO_MAGNUS}
    omega2 = _to_model(PG.omega_squared())
    rows = [
        ("Eq. 12, B", tr.B, _to_model(PG.eq12_B())),
        ("Eq. 13, E", tr.E, _to_model(PG.eq13_E())),
        ("Eq. 14, D (no Magnus)", tr.D.xreplace(NO_MAGNUS), _to_model(PG.eq14_D())),
        ("Eq. 15, cot ψ0", tr.cot_psi0.xreplace(plane), _to_model(PG.eq15_cot_psi0())),
        ("Eq. 9, ṗ0 × E/ω²", (tr.pdot0 * tr.E / omega2).xreplace(plane), _to_model(PG.eq9_pdot0())),
        (
            "Eq. 9, ṗ0 (first-order truncation)",
            first.pdot0.xreplace(plane),
            _to_model(PG.eq9_pdot0()),
        ),
    ]
    for sign in (1, -1):
        rows.append((f"Eq. 11, G (sign {sign:+d})", amp.G.subs(sg, sign), PG.eq11_G(X, D, c, sign)))
        rows.append(
            (
                f"Eq. 16, (B/E)_e (sign {sign:+d})",
                amp.equilibrium.subs(amp.k, sign * D * c),
                PG.eq16_equilibrium(D, c, sign),
            )
        )
        rows.append(
            (
                f"Eq. 17 (sign {sign:+d})",
                amp.equilibrium_small.subs(amp.k, sign * D * c),
                PG.eq17_equilibrium(D, c, sign),
            )
        )
    # Eq. 18: ṗ = v ṗ0∥ at C_m0 = 0 with the model's B/E and D.
    p_pos = sp.Symbol("p_pos", positive=True)
    eq18_model = _eq18_derived(p_pos) * tr.E / omega2
    eq18_printed = _to_model(PG.eq18_pdot(PG.eq12_B() / PG.eq13_E(), PG.eq14_D(), 1))
    rows.append(
        (
            "Eq. 18, ṗ × E/ω² (C_m0 = 0, p > 0)",
            eq18_model.xreplace(NO_MAGNUS),
            eq18_printed.xreplace({s.Cm0: 0}).subs(s.p, p_pos),
        )
    )
    t, p_i, R, Ix, Iy, Iz = osc.t, osc.p_i, osc.R, osc.Ix, osc.Iy, osc.Iz
    rows += [
        ("Eq. 19, q", osc.q, PG.eq19_20_rates(t, p_i, R, Ix, Iy)[0]),
        ("Eq. 20, r", osc.r, PG.eq19_20_rates(t, p_i, R, Ix, Iy)[1]),
        ("Eq. 21, p − p_i", osc.delta_p, PG.eq21_roll(t, p_i, R, Ix, Iy, Iz)),
    ]
    return rows


def _eq18_derived(p_pos: sp.Symbol) -> sp.Expr:
    """Derived ``ṗ = v ṗ0∥`` for ``C_m0 = 0`` and ``p = p_pos > 0``, the model's ``B/E``, ``D``."""
    tr = roll_derivation.trim_roll_symbolic()
    amp = roll_derivation.amplification_symbolic()
    v = amp.v.subs({amp.B_over_E: (tr.B / tr.E).subs(s.p, p_pos), amp.D: tr.D, amp.sign: 1})
    return (v * tr.pdot0_in_plane).xreplace({**GLOVER_PLANE, s.Cm0: 0})


def _identity_table() -> list[str]:
    lines = [
        "## Derived forms against the printed equations",
        "",
        "Glover's quantities are written in symrv's symbols through the equivalent vehicle",
        "of `tests/oracles/paper_forms_glover.py` (F_α = C_Nα q'S, M_q = q'S d² C_mq/2V,",
        "Δx = −C_mα d/C_Nα, δΔx = y_cg, g_X W = −C_A q'S). 'max rel. diff.' is over 200",
        "seeded random points with physical signs (C_mα, C_mq < 0, I_X < I); 'symbolic' is",
        "SymPy's cancellation of the difference or of the squares ('points only' where it",
        "does not decide); below 1e-12 the difference is round-off and printed as that bound.",
        "Eqs. 9 and 18 carry the factor E/ω² of erratum seed000-eq9-eq13-order.",
        "",
        "| printed form | symbolic | max rel. diff. |",
        "|---|---|---|",
    ]
    for k, (label, derived, printed) in enumerate(_printed_identities()):
        equal = GC.symbolically_equal(derived, printed)
        verdict = "equal" if equal else "points only"
        err = GC.physical_difference(derived, printed, seed=500 + k)
        # 1e-12: ≈ 5e3 × eps; round-off of forms with < 1e3 operations, relative to
        # max(|derived|, |printed|), with room for moderate cancellation (measured ≤ 2e-14)
        lines.append(f"| {label} | {verdict} | {residual(err, 1e-12)} |")
    return lines


def _numbers() -> dict[str, float]:
    """Every number of the checks table, computed."""
    n: dict[str, float] = {}
    D, cot = PG.TEXT_D, PG.TEXT_COT_PSI0
    k = D * cot
    n["k"] = k
    n["eq17"] = roll.equilibrium_B_over_E(D, cot, 1, exact=False)
    n["eq16"] = roll.equilibrium_B_over_E(D, cot, 1, exact=True)
    # Rounding of "D ≈ 0.06" (one figure) and "cot ψ0 ≈ 1.74" (three figures).
    n["eq17_lo"] = roll.equilibrium_B_over_E(0.065, 1.745, 1, exact=False)
    n["eq17_hi"] = roll.equilibrium_B_over_E(0.055, 1.735, 1, exact=False)
    n["k_text"] = 1.0 - PG.TEXT_EQUILIBRIUM
    chi = PG.TEXT_INERTIA_RATIO
    n["pe_over_omega_eq17"] = math.sqrt(n["eq17"] / (1 - chi))
    n["pe_over_omega_text"] = math.sqrt(PG.TEXT_EQUILIBRIUM / (1 - chi))
    n["pres_over_omega"] = 1.0 / math.sqrt(1 - chi)
    n["G0"] = roll.amplification_G(0.0, D, cot, 1)
    n["G1"] = roll.amplification_G(1.0, D, cot, 1)
    n["G_e"] = roll.amplification_G(n["eq16"], D, cot, 1)
    n["G_large"] = roll.amplification_G(1e4, D, cot, 1)
    # The catalogue body at the density where its D is the text's 0.06.
    body = GC.glover_case_vehicle(Cn0=0.0)
    rho = GC.density_for_D(body, D)
    cond = FlightCondition(velocity=5000.0, density=rho, roll_rate=1.0)
    E = roll.stiffness_E(body, cond)
    omega2 = -body.aero.Cm_alpha * cond.dynamic_pressure * body.S * body.d / body.Iy
    n["body_rho"] = rho
    n["body_E_over_omega2"] = E / omega2
    n["body_pres_over_omega"] = roll.resonance_roll_rate(body, cond) / math.sqrt(omega2)
    p_e = roll.resonance_roll_rate(body, cond) * math.sqrt(n["eq17"])
    n["body_pe_over_omega"] = p_e / math.sqrt(omega2)
    # Eq. 21 against integration.
    osc = roll.roll_oscillation(**GC.EQ21_CASE)
    swing, period, exact = integrate_torque_free(**GC.EQ21_CASE)
    n["eq21_amp"] = abs(osc.amplitude)
    n["eq21_period"] = osc.period
    n["num_amp"] = swing
    n["num_period"] = period
    n["exact_amp"] = exact
    return n


def _six_dof_rows() -> list[str]:
    body = GC.glover_case_vehicle(Cm0=0.001, dy_over_d=0.00834, eps_deg=1.0)
    rho = GC.density_for_D(body, 0.05)
    base = FlightCondition(velocity=5000.0, density=rho, roll_rate=0.0)
    p_res = roll.resonance_roll_rate(body, base)
    lines = [
        "## Roll acceleration against the trim of the full 6-DOF model",
        "",
        f"Catalogue `glover_body` with C_m0 = 0.001, Δy/d = 0.00834, ε = 1° (y_cg = "
        f"{body.y_cg * 1e3:.3f} mm), V = 5000 m/s, ρ = {rho:.4g} kg/m³ (D = 0.05). The 6-DOF",
        "column is the roll row of the unreduced rigid-body equations at their trim, solved",
        "by Newton's method at frozen speed and roll rate; 'derived' is `roll.roll_acceleration`",
        "(quasi-steady ξ_T = C̄/B̄ of the derived complex equation, Glover's truncation).",
        "",
        "| λ = p/p_res | trim angle [deg] | ṗ 6-DOF [rad/s²] | ṗ derived | rel. diff. |"
        " ṗ with drag term | rel. diff. |",
        "|---|---|---|---|---|---|---|",
    ]
    errors: dict[float, tuple[float, float]] = {}
    for lam in (0.3, 0.8, 0.95, 1.05, 1.5, 3.0):
        cond = base.replace(roll_rate=lam * p_res)
        ref, angle = GC.six_dof_trim_roll(body, cond)
        glover = roll.roll_acceleration(body, cond)
        drag = roll.roll_acceleration(body, cond, drag=True)
        errors[lam] = (abs(glover / ref - 1), abs(drag / ref - 1))
        lines.append(
            f"| {lam:g} | {math.degrees(angle):.3f} | {ref:.6g} | {glover:.6g} | "
            f"{glover / ref - 1:.1e} | {drag:.6g} | {drag / ref - 1:.1e} |"
        )
    far = [lam for lam in errors if abs(1 - lam**2) > 0.3]
    near = [lam for lam in errors if lam not in far]
    lines += [
        "",
        f"Away from resonance (λ = {', '.join(f'{x:g}' for x in far)}) Glover's truncation "
        f"agrees with the 6-DOF trim to {max(errors[x][0] for x in far):.0e} at worst, and "
        f"with the drag-deceleration term of seed 001 kept in B̄ to "
        f"{max(errors[x][1] for x in far):.0e}. Near resonance (λ = "
        f"{', '.join(f'{x:g}' for x in near)}) the differences grow to "
        f"{max(max(errors[x]) for x in near):.0e}: the trim angle grows as 1/D and the",
        "neglected terms (small-angle, higher order in the rate terms) are amplified with it.",
        "",
    ]
    return lines


def checks_markdown() -> str:
    n = _numbers()
    lines = [
        "# Seed 000 checks: Eq. 16/17, resonance, Eq. 21",
        "",
        "All values computed by `symrv.roll` from the derived expressions.",
        "",
        "## Numbers in the text",
        "",
        "| check | paper | derived | note |",
        "|---|---|---|---|",
        f"| (B/E)_e from Eq. 17, D ≈ 0.06, cot ψ0 ≈ 1.74 | {PG.TEXT_EQUILIBRIUM} | "
        f"{n['eq17']:.4f} | rounding of the inputs (D 0.055–0.065, cot ψ0 1.735–1.745) gives "
        f"{n['eq17_lo']:.3f}–{n['eq17_hi']:.3f}; the text's value needs ±D cot ψ0 = "
        f"{n['k_text']:.3f} (e.g. D = {n['k_text'] / PG.TEXT_COT_PSI0:.4f}) |",
        f"| (B/E)_e from Eq. 16 (exact), same inputs | — | {n['eq16']:.4f} | Eq. 17 is the "
        "first-order expansion; the exact root is higher by ≈ k²/2 |",
        f'| p_e/ω at (B/E)_e (E = ω², I_X/I = {PG.TEXT_INERTIA_RATIO}) | "p ≈ ω" | '
        f"{n['pe_over_omega_eq17']:.4f} | with the text's 0.893: "
        f"{n['pe_over_omega_text']:.4f} |",
        f"| resonance B/E = 1, p/ω = (1 − I_X/I)^−½ | {PG.TEXT_RESONANCE_P_OVER_OMEGA} | "
        f"{n['pres_over_omega']:.4f} | |",
        f"| catalogue glover_body at D = 0.06 (ρ = {n['body_rho']:.4g} kg/m³): E/ω² | — | "
        f"{n['body_E_over_omega2']:.6f} | the damping × lift product of Eq. 13 |",
        f"| same body: resonance p/ω | {PG.TEXT_RESONANCE_P_OVER_OMEGA} | "
        f"{n['body_pres_over_omega']:.4f} | |",
        f'| same body: p_e/ω from Eq. 17 | "p ≈ ω" | {n["body_pe_over_omega"]:.4f} | |',
        "",
        "## Limits of G (D = 0.06, cot ψ0 = 1.74, p > 0)",
        "",
        "| limit | Eq. 11 / text | derived |",
        "|---|---|---|",
        f"| B/E = 0 | 1 | {n['G0']:.6g} |",
        f"| B/E = 1 | −cot ψ0/D = {-PG.TEXT_COT_PSI0 / PG.TEXT_D:.6g} | {n['G1']:.6g} |",
        # 1e-10: G is evaluated at the computed root, where |dG/d(B/E)| ≈ 3e2, so its
        # round-off is ≈ 3e2 × eps ≈ 7e-14; the bound leaves a factor 1e3
        f"| B/E = (B/E)_e (Eq. 16) | 0 | {residual(n['G_e'], 1e-10)} |",
        f"| B/E = 1e4 | → 0⁻ (≈ −E/B = −1e-4) | {n['G_large']:.6g} |",
        "",
        "## Eq. 21 against integration of the torque-free Euler equations",
        "",
        "I_X = 0.1, I_Y = 1, I_Z = 1.02, p_i = 10 rad/s, R = 150°/s; SciPy DOP853, rtol 1e-10.",
        "",
        "| quantity | Eq. 21 (derived) | integration | rel. diff. | exact (energy, momentum) |",
        "|---|---|---|---|---|",
        f"| amplitude [rad/s] | {n['eq21_amp']:.4f} | {n['num_amp']:.4f} | "
        f"{n['eq21_amp'] / n['num_amp'] - 1:+.1%} | {n['exact_amp']:.4f} |",
        f"| period [s] | {n['eq21_period']:.4f} | {n['num_period']:.4f} | "
        f"{n['eq21_period'] / n['num_period'] - 1:+.2%} | |",
        "",
        "Eq. 21 is first order in (I_Y − I_Z): it keeps I_Y where the exact amplitude has I_Z",
        "and holds p at p_i in the coning rate, hence the 2.4 % low amplitude and 0.3 % short",
        "period for a 2 % inertia difference.",
        "",
    ]
    lines += _identity_table()
    lines.append("")
    lines += _six_dof_rows()
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------
# Errata
# ---------------------------------------------------------------------------
def errata(ctx: ReportContext) -> None:
    tr = roll_derivation.trim_roll_symbolic()
    omega2 = _to_model(PG.omega_squared())
    product = sp.factor(sp.expand(tr.E - omega2))
    Mq = _to_model(PG.M_q)
    F_alpha = _to_model(PG.F_alpha)
    glover_form = sp.factor(-F_alpha * Mq / (s.m * s.V * s.It))
    ctx.add_erratum(
        Erratum(
            key="seed000-eq13-M-sigma",
            source="seed 000 Eq. 13 (OCR)",
            printed="E = ω² − F_α M_σ/(M V I)",
            derived="E = ω² − F_α M_q/(M V I), M_q = q'S d² C_mq/(2V) (pitch damping per rate)",
            evidence=(
                "symbolic.roll.trim_roll_symbolic() derives E = B̄(p = 0) from the pitch/yaw "
                "pair kept to "
                f"second order in the rate terms: E − ω² = `{product}`, which equals "
                f"−F_α M_q/(MVI) = `{glover_form}` "
                f"({'identical' if sp.expand(product - glover_form) == 0 else 'NOT identical'}); "
                "σ (the density) does not appear."
            ),
        )
    )
    first = roll_derivation.trim_roll_symbolic(drag=False, second_order=False)
    alpha0 = sp.factor(first.alpha_T0.xreplace(GLOVER_PLANE))
    Fz0_dx = sp.factor(-s.CN_alpha * alpha0 * s.qbar * s.S * _to_model(PG.Delta_x))
    ctx.add_erratum(
        Erratum(
            key="seed000-eq5-Cm0",
            source="seed 000 Eq. 5 (OCR)",
            printed="m = F_Z Δx(1 − θδ) + C_mq q_D S d + M_q q",
            derived="m = F_Z Δx(1 − θδ) + C_m0 q_D S d + M_q q",
            evidence=(
                "the derived p = 0 trim (damping neglected, as for Eq. 7) has α_T0 = "
                f"`{alpha0}`, so F_Z0 Δx = `{Fz0_dx}` = −C_m0 q_D S d (Eq. 7, which the text "
                "derives from Eq. 5); with C_mq in Eq. 5 the p = 0 trim would not depend on C_m0 "
                "and Eqs. 7–9 could not follow."
            ),
        )
    )
    body = GC.glover_case_vehicle()
    rho = GC.density_for_D(body, PG.TEXT_D)
    cond = FlightCondition(velocity=5000.0, density=rho, roll_rate=0.0)
    E = roll.stiffness_E(body, cond)
    w2 = -body.aero.Cm_alpha * cond.dynamic_pressure * body.S * body.d / body.Iy
    derived_p0 = roll.pdot0(body, cond)
    eq9 = float(
        _to_model(PG.eq9_pdot0()).xreplace(
            {
                s.qbar: cond.dynamic_pressure,
                s.S: body.S,
                s.d: body.d,
                s.Cm0: body.aero.Cm0,
                s.y_cg: body.y_cg,
                s.Cm_alpha: body.aero.Cm_alpha,
                s.CN_alpha: body.aero.CN_alpha,
                s.Ix: body.Ix,
                s.CA: body.aero.CA,
            }
        )
    )
    ctx.add_erratum(
        Erratum(
            key="seed000-eq9-eq13-order",
            source="seed 000 Eqs. 7, 9 vs Eqs. 11, 13",
            printed="ṗ_0 from the p = 0 trim with the damping terms neglected (Eq. 7), "
            "G from rolling trim with the damping × lift product kept in E (Eq. 13), G(0) = 1",
            derived="the rolling trim at p = 0 is C̄/E, so M_X/I_X at p = 0 is Eq. 9 × ω²/E; "
            "ṗ = (ω²/E) ṗ_0(Eq. 9) G to the order Eq. 13 keeps",
            evidence=(
                "symbolically, trim_roll_symbolic().pdot0 × E/ω² equals Eq. 9 (seed000_checks.md). "
                f"For the catalogue glover_body at D = 0.06 (ρ = {rho:.4g} kg/m³) E/ω² − 1 = "
                f"{E / w2 - 1:.2e}; derived ṗ_0 = {derived_p0:.6g} rad/s² vs Eq. 9 = {eq9:.6g} "
                f"(ratio − 1 = {derived_p0 / eq9 - 1:.2e}). The inconsistency is of the order of "
                "the term Eq. 13 adds, negligible in practice."
            ),
        )
    )
    n_lo = roll.equilibrium_B_over_E(0.065, 1.745, 1, exact=False)
    n_hi = roll.equilibrium_B_over_E(0.055, 1.735, 1, exact=False)
    value = roll.equilibrium_B_over_E(PG.TEXT_D, PG.TEXT_COT_PSI0, 1, exact=False)
    ctx.add_erratum(
        Erratum(
            key="seed000-eq17-example",
            source="seed 000, text after Fig. 9 (t ≈ 34 s)",
            printed="D ≈ 0.06, cot ψ0 ≈ 1.74, "
            "'the equilibrium value of B/E from Eq. (17) is 0.893'",
            derived=f"Eq. 17 with the printed inputs gives {value:.4f} (1 − 0.06 × 1.74)",
            evidence=(
                f"the printed value needs ±D cot ψ0 = {1 - PG.TEXT_EQUILIBRIUM:.3f}; the inputs "
                f"as rounded in the text (D 0.055–0.065, cot ψ0 1.735–1.745) give "
                f"{n_lo:.3f}–{n_hi:.3f}, which contains 0.893: a rounding of the inputs, not an "
                "error in Eq. 17. The conclusion p ≈ ω holds either way (seed000_checks.md)."
            ),
        )
    )
    osc = roll_derivation.roll_oscillation_symbolic()
    args = (osc.t, osc.p_i, osc.R, osc.Ix, osc.Iy, osc.Iz)
    qr = sp.lambdify(args, (osc.q, osc.r))
    pdot = sp.lambdify(args, sp.diff(osc.delta_p, osc.t))
    case = (10.0, 1.0, 0.1, 1.0, 1.02)  # p_i > 0, I_Z > I_Y
    q, r = qr(np.array([0.0, 0.01]), *case)
    # Drawing with +Y to the right and +Z downward: screen coordinates (q, −r).
    turn = math.degrees(math.atan2(-r[1], q[1]) - math.atan2(-r[0], q[0]))
    # R at the middle of each drawn quadrant: drawing angle 90° + ωt = 45°, 135°, ...
    w = case[0] * (1 - case[2] / case[3])
    quadrant = {}
    for name, deg in (("I", 45.0), ("II", 135.0), ("III", 225.0), ("IV", 315.0)):
        tq = math.radians((deg - 90.0) % 360.0) / w
        quadrant[name] = float(pdot(tq, *case))
    signs = ", ".join(f"{k}: {'+' if v > 0 else '−'}" for k, v in quadrant.items())
    ctx.add_erratum(
        Erratum(
            key="readingaid-GL-T6-quadrants",
            source="reading aid GL-T6 / OI-9 on seed 000 Fig. 4 ('positive if R lies in quadrants "
            "I or III' for I_Z > I_Y)",
            printed="the quadrant rule conflicts with sign((I_Y − I_Z) q r) under standard (q, r) "
            "quadrants, so Fig. 4's axes must differ",
            derived="with Fig. 4 drawn looking along +X (+Y right, +Z down, right-handed), "
            "both the quadrant rule and the text's 'R rotates counterclockwise' follow from "
            "Eqs. 1, 19, 20",
            evidence=(
                "derived Eqs. 19–20 (roll_oscillation_symbolic) for p_i > 0: in the +Y-right, "
                f"+Z-down drawing R turns by {turn:+.2f}° in the first 0.01 s (counterclockwise, "
                "as the text says; in a +Z-up drawing it would be clockwise). Sign of the "
                "derived ṗ (Eq. 1 torque) for I_Z > I_Y with R in the middle of each drawn "
                f"quadrant: {signs} "
                "— positive in I and III as printed."
            ),
        )
    )


# ---------------------------------------------------------------------------
# Claims of the c.g.-offset example (issue 17 item 5)
# ---------------------------------------------------------------------------
CLAIM_RHO = 0.01  # kg/m³ at V = 5000 m/s: D ≈ 0.009 for glover_body, a lightly damped case
CLAIM_LAMBDA = 0.5  # B/E = 0.25, below every (B/E)_e of the cases: G > 0 (Fig. 10 text)
DX_GRID = np.linspace(0.05, 1.0, 96)  # Δx/d, from low to high static stability
# Summary item 6: a weak asymmetry keeps p ≪ ω below 60 km (item 6's condition).
TREND_BASE = {"dy_over_d": 1e-4, "Cm0": 1e-4}
TREND_ENTRY = {"velocity0": 6700.0, "gamma_deg": -25.0, "altitude0": 60e3, "p0": 1.0}


def offset_vehicle(dx_over_d: float, dy_over_d: float, eps_deg: float, Cm0: float, Cn0=0.0):
    """Catalogue ``glover_body`` with static margin ``Δx/d`` and Glover's offset ``δΔx = y_cg``.

    ``C_mα = −C_Nα Δx/d`` (``C_Nα Δx = −C_mα d``) and ``δ = ε + Δy/Δx``
    (seed 000, text before Eq. 4), so that a lower ``Δx`` is a lower static
    stability, as in the text after Fig. 10.
    """
    body = GC.glover_case_vehicle(Cm0=Cm0, dy_over_d=0.0, eps_deg=0.0, Cn0=Cn0)
    cma = -dx_over_d * body.aero.CN_alpha
    delta = CL.delta(math.radians(eps_deg), dy_over_d, dx_over_d)
    return body.replace(aero__Cm_alpha=cma, aero__Cn_beta=-cma, y_cg=delta * dx_over_d * body.d)


def _at_lambda(vehicle, lam: float, sign: int = 1) -> FlightCondition:
    base = FlightCondition(velocity=5000.0, density=CLAIM_RHO, roll_rate=float(sign))
    return base.replace(roll_rate=lam * roll.resonance_roll_rate(vehicle, base))


def _pdot_of_dx(dx_over_d: float, dy_over_d: float, eps_deg: float, Cm0: float) -> float:
    v = offset_vehicle(dx_over_d, dy_over_d, eps_deg, Cm0)
    return roll.roll_acceleration(v, _at_lambda(v, CLAIM_LAMBDA))


def _roll_change_to_impact(vehicle, velocity0, gamma_deg, altitude0, p0):
    """Quasi-steady ``p(impact) − p_i`` and ``V_i − V_f`` along a straight entry to ``h = 0``."""
    t = np.linspace(0.0, 200.0, 4001)
    h = roll_history_quasi_steady(
        vehicle, p0, t, velocity0=velocity0, gamma=math.radians(gamma_deg), altitude0=altitude0
    )
    k = int(np.argmax(h.altitude <= 0.0))
    w = h.altitude[k - 1] / (h.altitude[k - 1] - h.altitude[k])
    p_f = h.p[k - 1] + w * (h.p[k] - h.p[k - 1])
    V_f = h.velocity[k - 1] + w * (h.velocity[k] - h.velocity[k - 1])
    return p_f - p0, velocity0 - V_f, float(np.max(h.p[: k + 1] / h.p_cr[: k + 1]))


def _trend_vehicle(dy_over_d=1e-4, Cm0=1e-4, dx_scale=1.0, mass_scale=1.0, Ix_scale=1.0):
    body = GC.glover_case_vehicle(Cm0=Cm0, dy_over_d=0.0, eps_deg=0.0)
    dx = body.static_margin * dx_scale
    cma = -dx * body.aero.CN_alpha
    return body.replace(
        aero__Cm_alpha=cma,
        aero__Cn_beta=-cma,
        mass=body.mass * mass_scale,
        Ix=body.Ix * Ix_scale,
        y_cg=dy_over_d * body.d,
    )


def _claim_rows() -> list[tuple[str, str, str, str]]:
    """(source, claim as printed, symrv, verdict) of the c.g.-offset example."""
    rows = []
    eps = math.radians(CL.FIG10_EPS_DEG)
    # Fig. 10, Δy/d = 0: δ = ε < 0 at every Δx.
    pd0 = [_pdot_of_dx(x, 0.0, CL.FIG10_EPS_DEG, CL.FIG10_CM0) for x in DX_GRID]
    G0 = [
        roll.amplification_parameters(v, _at_lambda(v, CLAIM_LAMBDA)).G
        for v in (offset_vehicle(x, 0.0, CL.FIG10_EPS_DEG, CL.FIG10_CM0) for x in DX_GRID)
    ]
    rows.append(
        (
            "seed 000, text after Fig. 10",
            "'For Δy/d = 0, δ is negative during the entire trajectory, and after about 16 sec "
            "G is positive. Therefore, from Eqs. (9) and (10), the roll acceleration is negative'",
            f"C_m0 = 0.010, ε = −1°, B/E = {CLAIM_LAMBDA**2:g}: G = {min(G0):.3f}…{max(G0):.3f} "
            f"> 0 and ṗ = {min(pd0):.3f}…{max(pd0):.3f} rad/s² for Δx/d = "
            f"{DX_GRID[0]:g}…{DX_GRID[-1]:g}",
            "sign reproduced; 't ≈ 16 s' needs the lost q(t), α(t) (Figs. 6, 9): not checkable",
        )
    )
    for dy in CL.FIG10_DY_OVER_D[1:]:
        root = brentq(
            lambda x, dy=dy: _pdot_of_dx(x, dy, CL.FIG10_EPS_DEG, CL.FIG10_CM0),
            DX_GRID[0],
            DX_GRID[-1],
            xtol=1e-14,
        )
        printed = CL.dx_over_d_where_delta_vanishes(eps, dy)
        above = _pdot_of_dx(min(1.2 * printed, 1.0), dy, CL.FIG10_EPS_DEG, CL.FIG10_CM0)
        below = _pdot_of_dx(0.8 * printed, dy, CL.FIG10_EPS_DEG, CL.FIG10_CM0)
        rows.append(
            (
                "seed 000, text after Fig. 10",
                f"'For Δy/d = 0.0050 and 0.00834, δ is negative until t ≈ 30 sec, but then becomes "
                "positive due to the decrease in aerodynamic stability (decrease in Δx) … the "
                f"reversal in the sign of the roll acceleration' (here Δy/d = {dy:g}; δ = 0 at "
                f"Δx/d = −(Δy/d)/ε = {printed:.6f})",
                f"ṗ changes sign at Δx/d = {root:.6f}; ṗ = {above:.3g} rad/s² at 1.2× (or 1.0), "
                f"{below:.3g} at 0.8× that Δx/d",
                # 1e-12: brentq to xtol 1e-14 on a torque linear in y_cg near its zero
                f"reproduced (residual {residual(root / printed - 1, 1e-12)}); 't ≈ 30 s' needs "
                "the lost Δx(α) of Fig. 7 and α(t) of Fig. 9: not checkable",
            )
        )
    # Fig. 8 set: C_m0 = 0.010, Δy/d = 0.00834, ε = +1°.
    fig8 = [offset_vehicle(x, CL.FIG8_DY_OVER_D, CL.FIG8_EPS_DEG, CL.FIG8_CM0) for x in DX_GRID]
    cots = [roll.cot_psi0(v, _at_lambda(v, 1.0)) for v in fig8]
    rows.append(
        (
            "seed 000, text before Fig. 8",
            "'since p and cot ψ0 are positive' (C_m0 = 0.010, Δy/d = 0.00834, ε = ±1°, here +1°)",
            f"cot ψ0 = {min(cots):.4f}…{max(cots):.4f} for Δx/d = {DX_GRID[0]:g}…{DX_GRID[-1]:g}",
            "reproduced (positive)",
        )
    )
    v8 = offset_vehicle(0.5, CL.FIG8_DY_OVER_D, CL.FIG8_EPS_DEG, CL.FIG8_CM0)
    at1 = roll.amplification_parameters(v8, _at_lambda(v8, 1.0))
    p_1 = roll.roll_acceleration(v8, _at_lambda(v8, 1.0))
    lam_e = math.sqrt(roll.equilibrium_B_over_E(at1.D, at1.cot_psi0, 1))
    below_e = roll.amplification_parameters(v8, _at_lambda(v8, 0.9 * lam_e))
    rows.append(
        (
            "seed 000, text before Fig. 8",
            "'as B/E decreases toward unity, G becomes large and a significant negative roll "
            "torque is produced as indicated by Eqs. (9) and (10)'",
            f"Δx/d = 0.5: at B/E = 1 G = {at1.G:.4g} (−cot ψ0/D = "
            f"{-at1.cot_psi0 / at1.D:.4g}), ṗ = {p_1:.4g} rad/s² vs ṗ0 = {at1.pdot0:.4g}",
            "reproduced (|G| ≫ 1, ṗ < 0)",
        )
    )
    rows.append(
        (
            "seed 000, text before Fig. 8 and after Fig. 9",
            "'The value of B/E continues to decrease and G becomes positive' … 'Since G and ṗ0 "
            "are positive, the roll rate increases, seeking the equilibrium condition'",
            f"at λ = 0.9 λ_e (λ_e = {lam_e:.4f}, Eq. 16): G = {below_e.G:.4g}, "
            f"ṗ0 = {below_e.pdot0:.4g} rad/s², ṗ = {below_e.pdot:.4g}",
            "reproduced; the times (t ≈ 21, 24, 34 s) and 'so small … negligible' need the lost "
            "q(t) (Fig. 6): not checkable",
        )
    )
    # Δy alone (C_m0 = 0): Eq. 18, Fig. 11, Summary item 3.
    worst = -math.inf
    for x in (0.1, 0.3, 0.6):
        v = offset_vehicle(x, 0.00834, 0.0, 0.0)
        for sign in (1, -1):
            for lam in np.linspace(0.05, 3.0, 60):
                pdot = roll.roll_acceleration(v, c := _at_lambda(v, lam, sign))
                worst = max(worst, pdot * c.roll_rate)
    rows.append(
        (
            "seed 000 Summary item 3; text after Fig. 11",
            "'a roll torque is produced which always tends to reduce the magnitude of the roll "
            "rate' (Δy alone); 'The value of ṗ obtained using Eq. (18) is −7°/sec² at t = 34 sec'",
            f"Δy/d = 0.00834, Δx/d = 0.1, 0.3, 0.6, λ = ±0.05…±3: max p ṗ = {worst:.3g} rad²/s³",
            "reproduced (p ṗ < 0 everywhere, so ṗ < 0 for p > 0 as the −7°/s²); the magnitude "
            "−7°/s² needs q', D and B/E at t = 34 s (Figs. 6–9): not checkable",
        )
    )
    mag = [
        abs(roll.roll_acceleration(v, _at_lambda(v, CLAIM_LAMBDA)))
        for v in (offset_vehicle(x, 0.00834, 0.0, 0.0) for x in DX_GRID)
    ]
    v3 = offset_vehicle(0.3, 0.00834, 0.0, 0.0)
    lams = np.linspace(0.3, 2.0, 1701)
    by_lam = [abs(roll.roll_acceleration(v3, _at_lambda(v3, lam))) for lam in lams]
    rows.append(
        (
            "seed 000 Summary item 3",
            "'This effect can be appreciable when the aerodynamic stability is low or when "
            "conditions are near roll-yaw resonance'",
            f"|ṗ| at B/E = {CLAIM_LAMBDA**2:g} grows monotonically as Δx/d falls "
            f"({'yes' if np.all(np.diff(mag) < 0) else 'NO'}; ×{mag[0] / mag[-1]:.3g} from "
            f"Δx/d = {DX_GRID[-1]:g} to {DX_GRID[0]:g}); at Δx/d = 0.3 |ṗ| peaks at λ = "
            f"{lams[int(np.argmax(by_lam))]:.3f}",
            "reproduced",
        )
    )
    # Summary item 5: C_n0 changes the sign of the Eq. 18 torque.
    dxd, dy = 0.3, 0.00834
    base = offset_vehicle(dxd, dy, 0.0, 0.0)
    cond = _at_lambda(base, CLAIM_LAMBDA)
    root = brentq(
        lambda c: roll.roll_acceleration(offset_vehicle(dxd, dy, 0.0, 0.0, Cn0=c), cond),
        -0.01,
        0.01,
        xtol=1e-16,
    )
    printed = CL.cn0_where_eq18_bracket_vanishes(CL.delta(0.0, dy, dxd), base.aero.CA, dxd)
    rows.append(
        (
            "seed 000 Summary item 5; Eq. 18",
            "'the roll torque may either increase or decrease the roll rate, depending upon the "
            "sign and magnitude of C_n0' (bracket δ²Δx/d − δC_n0/C_A of Eq. 18 vanishes at "
            f"C_n0 = δC_AΔx/d = {printed:.6g})",
            f"Δy/d = {dy:g}, Δx/d = {dxd:g}, B/E = {CLAIM_LAMBDA**2:g}: ṗ changes sign at "
            f"C_n0 = {root:.6g}",
            # 1e-10: brentq to xtol 1e-16 on a root of size 1e-4
            f"reproduced (residual {residual(root / printed - 1, 1e-10)})",
        )
    )
    v4 = offset_vehicle(0.3, 0.00834, 1.0, 0.010)
    c4 = FlightCondition(velocity=5000.0, density=CLAIM_RHO, roll_rate=1.0)
    ratio = roll.pdot0(v4, c4.replace(density=2 * CLAIM_RHO)) / roll.pdot0(v4, c4)
    rows.append(
        (
            "seed 000 Summary item 4",
            "'The maximum torque tends to occur at maximum dynamic pressure but may be shifted "
            "… if the aerodynamic stability changes markedly'",
            f"ṗ0(2q')/ṗ0(q') = {ratio:.6f} (∝ q' up to the E/ω² factor of erratum "
            "seed000-eq9-eq13-order); G depends on q' only through B/E and D",
            "reproduced at fixed B/E, D, Δx; where the maximum falls in the paper's flight "
            "needs its q(t) and Δx(α): not checkable",
        )
    )
    rows += _trend_rows()
    return rows


def _trend_rows() -> list[tuple[str, str, str, str]]:
    """Summary item 6 a)–f): roll change to impact along symrv's straight entry."""
    e = TREND_ENTRY
    base_dp, base_dV, base_lam = _roll_change_to_impact(_trend_vehicle(), **e)
    cases = [
        ("a) increasing initial velocity", _trend_vehicle(), {**e, "velocity0": 7000.0}),
        (
            "b) decreasing magnitude of initial flight path angle",
            _trend_vehicle(),
            {**e, "gamma_deg": -20.0},
        ),
        ("c) increasing magnitude of the asymmetry Δy/d", _trend_vehicle(dy_over_d=1.2e-4), e),
        ("d) increasing ballistic coefficient W/C_AS", _trend_vehicle(mass_scale=1.2), e),
        (
            "e) decreasing magnitude of the asymmetry coefficient, I_X/C_m0Sd",
            _trend_vehicle(Ix_scale=0.8),
            e,
        ),
        ("f) decreasing aerodynamic static stability Δx/d", _trend_vehicle(dx_scale=0.8), e),
    ]
    body = _trend_vehicle()
    delta = body.y_cg / (body.static_margin * body.d)
    closed = CL.roll_change_low_roll_rate(
        body.mass, body.Ix, body.d, body.aero.Cm0, delta, body.aero.CA, base_dV
    )
    rows = [
        (
            "seed 000 Summary item 6 (Eq. 9 with M V̇ = −C_A q'S)",
            "'if the roll rate is low compared to the aerodynamic pitch frequency … the total "
            "change in roll rate from initial re-entry to impact' (closed form Δp = M d C_m0 δ "
            "(V_i − V_f)/(I_X C_A) for G = 1)",
            f"quasi-steady Δp = {base_dp:.5f} rad/s (max p/p_cr = {base_lam:.3f}); closed form "
            f"{closed:.5f}",
            f"reproduced (rel. diff. {base_dp / closed - 1:.1e}: G − 1 = O(λ²))",
        )
    ]
    for label, vehicle, entry in cases:
        dp, _, lam = _roll_change_to_impact(vehicle, **entry)
        rows.append(
            (
                "seed 000 Summary item 6",
                f"'the total change in roll rate from initial re-entry to impact increases "
                f"with {label}'",
                f"Δp = {dp:.5f} vs {base_dp:.5f} rad/s (max p/p_cr = {lam:.3f})",
                "reproduced" if dp > base_dp else "NOT reproduced",
            )
        )
    return rows


def claims_markdown() -> str:
    """The c.g.-offset claims table (issue 17 item 5)."""
    lines = [
        "# Seed 000: c.g.-offset example — sign changes and trends",
        "",
        "Claims of the text after Figs. 8–11 and of the Summary, checked with symrv's derived",
        "roll torque (`roll.roll_acceleration`, `roll.amplification_parameters`) for the",
        f"catalogue `glover_body` at V = 5000 m/s, ρ = {CLAIM_RHO} kg/m³, its static margin",
        "set to Δx/d (C_mα = −C_Nα Δx/d) and Glover's offset δΔx as the model's y_cg,",
        "δ = ε + Δy/Δx;",
        "Summary item 6 with the quasi-steady roll equation along symrv's straight entry",
        f"(V_i = {TREND_ENTRY['velocity0']:g} m/s, γ = {TREND_ENTRY['gamma_deg']:g}°, h_i = "
        f"{TREND_ENTRY['altitude0'] / 1e3:g} km, p_i = {TREND_ENTRY['p0']:g} rad/s,",
        f"Δy/d = {TREND_BASE['dy_over_d']:g}, C_m0 = {TREND_BASE['Cm0']:g}, to h = 0), each",
        "input changed by 20 % (V_i by 300 m/s, γ by 5°).",
        "",
        "| source | claim as printed | symrv | verdict |",
        "|---|---|---|---|",
    ]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in _claim_rows()]
    lines += [
        "",
        "Not checkable (need the lost q(t), Mach, altitude histories of Fig. 6, the Δx(α),",
        "C_A of Fig. 7 or the α histories of Fig. 9): the times t ≈ 16, 21, 24, 30, 34 s; the",
        "α ≈ 3.5° at resonance and the roll oscillations from t = 21 to 26 s; the magnitude",
        "−7°/s² of Eq. 18 at t = 34 s; the agreement of Eq. (10) with Figs. 10 and 11; the R",
        "traces of Figs. 5 and 12 (t = 20–32 s). For both Fig. 10 offsets to reverse near",
        "t ≈ 30 s, Δx/d must fall from above the larger δ = 0 threshold to below the smaller",
        "one (rows above), a drop the text attributes to the static margin at small α.",
        "",
    ]
    return "\n".join(lines)


def run(ctx: ReportContext) -> None:
    """Write seed 000's Fig. 3, the checks table and the errata."""
    fig3(ctx)
    ctx.write_text(
        "seed000_checks.md",
        checks_markdown(),
        title="Eq. 16/17, resonance and Eq. 21 checks",
        group=GROUP,
        description=(
            "the text's equilibrium and resonance numbers, the limits of G, "
            "Eq. 21 vs integration, every derived form vs the printed one, and "
            "ṗ vs the 6-DOF trim"
        ),
    )
    ctx.write_text(
        "seed000_claims.md",
        claims_markdown(),
        title="c.g.-offset example: sign changes with Δx/d and trends",
        group=GROUP,
        description=(
            "the text's sign changes of the roll torque with Δx/d, C_n0 and p, and the "
            "Summary's trends, checked with the derived roll torque and the quasi-steady "
            "roll equation; the claims that need the lost q(t) history are listed"
        ),
    )
    errata(ctx)
