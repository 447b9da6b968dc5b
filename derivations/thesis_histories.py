"""Thesis Ch. VI, Figs. 7–9: roll-rate histories with the ball in its race.

The Table I entry (App. B: 25,000 ft/s, γ = −20°, 175,000 ft, the B-1 exponential
atmosphere, constant flight path, no gravity) is flown with the 6-DOF simulator
and the ball's degree of freedom (``symrv.simulate.six_dof(mode="straight",
ball=...)``, the unreduced two-body equations of symrv.symbolic.two_body) for the
runs of Figs. 7–9 with their Table II parameters: Runs 13 (resident C_mo only), 4
and 11 (m_b/m_v = 0.01, h = 0.3 and 1.0 lb·s), 7 and 8 (0.03, h = 3.0 and 0.9);
Fig. 9: Runs 12 (resident C_no only), 5 (0.01) and 9 (0.03).

What had to be assumed (the thesis gives neither the vehicle's size, mass and
inertia nor the initial roll rate): the vehicle of ``thesis_table1.toml``
(RVRTV size, ballistic coefficient 1100 lb/ft², solid-cone I_x, I = 10 I_x), the
race read in feet and h in lb·s (tests/oracles/paper_forms_variable.py), the
vehicle's C_mα set so that the system keeps the 0.03 d static margin, the ball at
rest at φ = 0 at t = 0, and one initial roll rate for all runs: Runs 4 and 7 both
list λ = 1.75 at μ = 0.08 in Table II, so p_0 = 1.75 p_cr at the altitude where
μ = 0.08, taken as constant until then (no torque acts on the body at 175,000 ft).
λ and μ are those of the system (vehicle + ball, thesis Eq. 4-16), so λ is
comparable between runs with different balls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from derivations import thesis_ball as TB
from symrv import variable_asymmetry as VA
from symrv.model import FlightCondition
from symrv.plotting.variable import plot_roll_histories
from symrv.report import ReportContext
from symrv.simulate import InitialState, six_dof
from tests.oracles import paper_forms_variable as P
from tests.oracles.thesis_cases import (
    N_OUT,
    RUNS_FIG7,
    RUNS_FIG9,
    T_END,
    initial_roll_rate,
    run_parameters,
)
from tests.oracles.thesis_cases import history_system as _system

GROUP = TB.GROUP
FT, PSF = P.FT, P.PSF


@dataclass(frozen=True)
class History:
    """One run's time history; λ, p_cr, μ and N² are the system's (NaN without a ball)."""

    run: int
    t: np.ndarray
    p: np.ndarray
    lam: np.ndarray
    p_cr: np.ndarray
    mu: np.ndarray
    N2: np.ndarray
    phidot_b: np.ndarray
    altitude: np.ndarray
    total_alpha: np.ndarray
    termination: str


@lru_cache(maxsize=16)
def history(run: int) -> History:
    """Fly a Table II run along the Table I entry with the ball's degree of freedom."""
    v, ball, _ratio = _system(run)
    init = InitialState(
        altitude=P.TRAJECTORY["altitude_ft"] * FT,
        velocity=P.TRAJECTORY["velocity_fps"] * FT,
        p=initial_roll_rate(),
        flight_path_angle=math.radians(P.TRAJECTORY["gamma_deg"]),
    )
    tr = six_dof(
        v,
        init,
        T_END,
        mode="straight",
        ball=ball,
        atmosphere="exponential",
        n_out=N_OUT,
        rtol=1e-10,
        atol=1e-10,
        integrator="extrapolation",
    )
    s = tr.states
    n = tr.t.size
    p_cr, mu, N2 = (np.full(n, np.nan) for _ in range(3))
    phidot = np.full(n, np.nan)
    if ball is None:
        p_cr = np.asarray(s["p_cr"], dtype=float)
    else:
        phidot = np.asarray(s["phidot_b"], dtype=float)
        for i in range(n):
            # p_cr and μ do not depend on the sense of roll; N² is evaluated for p > 0
            # only (the reduced analysis is written for it)
            p_i = float(s["p"][i])
            if abs(p_i) < 1e-9:
                continue
            c = VA.ball_condition(
                v, ball, FlightCondition(float(s["velocity"][i]), float(s["density"][i]), abs(p_i))
            )
            p_cr[i], mu[i] = c.p_cr, c.mu
            N2[i] = c.N_squared if p_i > 0 else math.nan
    return History(
        run=run,
        t=tr.t,
        p=np.asarray(s["p"], dtype=float),
        lam=s["p"] / p_cr,
        p_cr=p_cr,
        mu=mu,
        N2=N2,
        phidot_b=phidot,
        altitude=np.asarray(s["altitude"], dtype=float),
        total_alpha=np.asarray(s["total_alpha"], dtype=float),
        termination=tr.termination,
    )


# ---------------------------------------------------------------------------
# Measures of a history (used by the report and by tests/reference)
# ---------------------------------------------------------------------------
def longest_hold(h: History, centre: float, band: float) -> tuple[float, float]:
    """Longest interval with |λ − centre| ≤ band: (duration, mean λ over it)."""
    inside = np.abs(h.lam - centre) <= band
    best, start, mean = 0.0, None, math.nan
    for i, flag in enumerate(np.append(inside, False)):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            if h.t[i - 1] - h.t[start] > best:
                best = float(h.t[i - 1] - h.t[start])
                mean = float(np.mean(h.lam[start:i]))
            start = None
    return best, mean


def largest_fall(h: History, after: float = 15.0, window: float = 3.0) -> dict[str, float]:
    """The largest fall of λ within ``window`` s starting after ``after`` s.

    Returns its start time and λ, the fall, the fraction of the window with N² < 0
    (no ball equilibrium: the ball runs) and the mean ball rate over the window.
    """
    best = (-math.inf, 0, 0)
    for i in np.flatnonzero(h.t >= after):
        w = np.flatnonzero((h.t >= h.t[i]) & (h.t <= h.t[i] + window))
        fall = h.lam[i] - np.min(h.lam[w])
        if fall > best[0]:
            best = (fall, i, w)
    fall, i, w = best
    return {
        "t_start": float(h.t[i]),
        "lam_start": float(h.lam[i]),
        "fall": float(fall),
        "running_fraction": float(np.mean(h.N2[w] < 0)),
        "ball_rate": float(np.mean(h.phidot_b[w])),
    }


def equilibrium_lost(h: History, after: float = 15.0) -> tuple[float, float, float]:
    """(t, λ, μ) where N² first turns negative after ``after`` s (NaNs if it does not)."""
    i = np.flatnonzero((h.t >= after) & (h.N2 < 0))
    if i.size == 0:
        return math.nan, math.nan, math.nan
    k = int(i[0])
    return float(h.t[k]), float(h.lam[k]), float(h.mu[k])


def lambda_at_mu(h: History, mu: float) -> float:
    """Simulated λ where the system's μ first reaches ``mu`` on the descent."""
    ok = np.isfinite(h.mu)
    reached = np.flatnonzero(ok & (h.mu >= mu))
    if reached.size == 0 or reached[0] == 0:
        return math.nan
    k = int(reached[0])
    f = (mu - h.mu[k - 1]) / (h.mu[k] - h.mu[k - 1])
    return float(h.lam[k - 1] + f * (h.lam[k] - h.lam[k - 1]))


def lock_unlock_cycles(h: History, after: float = 10.0) -> int:
    """Number of times the ball equilibrium is lost (N² turning negative) after ``after`` s."""
    n2 = h.N2[h.t >= after]
    neg = n2 < 0
    return int(np.count_nonzero(neg[1:] & ~neg[:-1]))


def running_direction(run: int, fall: dict[str, float]) -> tuple[int, int]:
    """Ball-rate sign and sign(KHD) of the reduced theory (4-32 corrected) while it runs.

    Evaluated at the first output of the ``fall`` window (:func:`largest_fall`) with
    N² < 0; (0, 0) when the ball keeps an equilibrium throughout.
    """
    h = history(run)
    v, ball, _ = _system(run)
    w = np.flatnonzero((h.t >= fall["t_start"]) & (h.t <= fall["t_start"] + 3.0) & (h.N2 < 0))
    if w.size == 0:
        return 0, 0
    i = int(w[0])
    tr = TB.trajectory(run_parameters(run)[2])
    c = tr.condition(float(h.altitude[i]), float(h.p[i]))
    rb = VA.running_ball(v, ball, FlightCondition(c.velocity, c.density, float(h.p[i])))
    running = np.flatnonzero((h.t >= h.t[i]) & (h.N2 < 0))
    rate = float(np.mean(h.phidot_b[running[: max(1, running.size // 4)]]))
    return int(np.sign(rate)), 0 if rb is None else rb.direction


# ---------------------------------------------------------------------------
# Report section
# ---------------------------------------------------------------------------
def _figures(ctx: ReportContext, hs: dict[int, History]) -> None:
    fig = plot_roll_histories(
        {f"Run {r}": (hs[r].t, hs[r].lam) for r in RUNS_FIG7},
        ylabel="λ = p/p_cr (system)",
        extra={"|μ| (Run 4)": (hs[4].t, np.abs(hs[4].mu))},
        title=(
            "Thesis Fig. 7: thesis_table1 on the Table I entry (25,000 ft/s, γ = −20°, "
            "175,000 ft)\nroll-rate ratio and damping parameter, Runs 13, 4, 11, 7, 8"
        ),
        hlines=(1.0, -1.0),
    )
    ctx.add_figure(
        fig,
        "thesis_fig7.png",
        title="Fig. 7: λ and μ against time, Runs 13, 4, 11, 7, 8",
        group=GROUP,
        description=(
            "6-DOF with the ball's degree of freedom along the Table I entry. Run 13 "
            "(resident C_mo only) passes λ = 1; Runs 4/11 hold λ near 1 until the "
            "ball loses its equilibrium and runs; Run 7 is spun through zero; Run 8 "
            "locks and unlocks repeatedly — the behaviour the thesis describes "
            "(see thesis_histories.md for the comparison and the assumptions)."
        ),
    )
    fig = plot_roll_histories(
        {f"Run {r}": (hs[r].t, hs[r].p) for r in RUNS_FIG7},
        ylabel="roll rate p, rad/s",
        extra={"p_cr (system)": (hs[4].t, hs[4].p_cr)},
        title=(
            "Thesis Fig. 8: thesis_table1 on the Table I entry (25,000 ft/s, γ = −20°, "
            "175,000 ft)\nroll rate, Runs 13, 4, 11, 7, 8"
        ),
        hlines=(0.0,),
    )
    ctx.add_figure(
        fig,
        "thesis_fig8.png",
        title="Fig. 8: roll rate against time, Runs 13, 4, 11, 7, 8",
        group=GROUP,
        description="Roll rate with the system's p_cr (dashed).",
    )
    fig = plot_roll_histories(
        {f"Run {r}": (hs[r].t, hs[r].lam) for r in RUNS_FIG9},
        ylabel="λ = p/p_cr (system)",
        title=(
            "Thesis Fig. 9: thesis_table1 on the Table I entry\nresident C_no with no ball, "
            "m_b/m_v = 0.01 and 0.03 (Runs 12, 5, 9)"
        ),
        hlines=(1.0,),
    )
    ctx.add_figure(
        fig,
        "thesis_fig9.png",
        title="Fig. 9: λ against time, Runs 12, 5, 9",
        group=GROUP,
        description=(
            "The resident C_no alone locks just below λ = 1; the ball lowers "
            "the λ of trajectory equilibrium, more for the heavier ball."
        ),
    )


def run(ctx: ReportContext) -> None:
    hs = {r: history(r) for r in RUNS_FIG7 + RUNS_FIG9}
    _figures(ctx, hs)
    p0 = initial_roll_rate()
    hold4, mean4 = longest_hold(hs[4], 1.0, 0.1)
    hold11, mean11 = longest_hold(hs[11], 1.0, 0.1)
    d4, d11 = largest_fall(hs[4]), largest_fall(hs[11])
    sim4, dir4 = running_direction(4, d4)
    lost4, lost11 = equilibrium_lost(hs[4]), equilibrium_lost(hs[11])
    p7, p8 = hs[7].p.min(), hs[8].p.min()
    neg7 = hs[7].t[np.argmax(hs[7].p < 0)]
    hold7, mean7 = longest_hold(hs[7], P.RUN7_NEGATIVE_LAMBDA, 0.3)
    cyc8 = lock_unlock_cycles(hs[8])
    lam8 = float(np.interp(P.RUN8_LOCK[1], hs[8].t, hs[8].lam))
    eq9 = {r: longest_hold(hs[r], 0.75, 0.3) for r in RUNS_FIG9}
    lines = [
        "# Thesis Figs. 7–9: roll-rate histories with the ball in its race",
        "",
        "6-DOF with the ball's degree of freedom (the unreduced two-body equations), straight "
        "entry of Table I (App. B: 25,000 ft/s, γ = −20°, 175,000 ft, B-1 atmosphere, no "
        "gravity), Table II parameters.",
        "",
        "**Assumed** (not in the thesis): the vehicle of `thesis_table1.toml` (3.5 ft, "
        "42.86 kg, I_x = 0.4666 kg·m², I = 10 I_x), the race in feet (x = −2.5 ft, ρ = 1.0 "
        "ft), h in lb·s, the vehicle's C_mα set for a system static margin of 0.03 d, the "
        "ball at rest at φ = 0 at t = 0, and one initial roll rate "
        f"p_0 = {p0:.3f} rad/s for every run — λ = 1.75 at μ = 0.08, the Table II point "
        "that Runs 4 and 7 share. λ, p_cr and μ are the system's (vehicle + ball).",
        "",
        "| Thesis (Ch. VI) | symrv |",
        "|---|---|",
        f"| Run 4: λ falls to {P.RUN4_LOCK_LAMBDA} and is held, slowly rising | held within "
        f"±0.1 of λ = 1 for {hold4:.1f} s (mean {mean4:.3f}); Run 11: {hold11:.1f} s "
        f"(mean {mean11:.3f}) |",
        f"| Runs 4/11: beyond λ ≈ {P.RUN4_RUNNING_LAMBDA} no ball equilibrium; the running ball "
        f"drives λ down (t ≈ {P.RUN4_SPIN_DOWN_TIME:.0f} s) | N² < 0 from λ = {lost4[1]:.2f} "
        f"(t = {lost4[0]:.1f} s, μ = {lost4[2]:.2f}) on Run 4, λ = {lost11[1]:.2f} "
        f"(t = {lost11[0]:.1f} s, μ = {lost11[2]:.2f}) on Run 11. Run 4: λ = "
        f"{d4['lam_start']:.2f} at t = {d4['t_start']:.1f} s falls by {d4['fall']:.2f} in 3 s "
        f"with N² < 0 for {100 * d4['running_fraction']:.0f} % of it, ball rate "
        f"{d4['ball_rate']:+.1f} rad/s (running: sign {sim4:+d}; reduced theory, 4-32 "
        f"corrected: sign(KHD) = {dir4:+d}, i.e. against the roll); Run "
        f"11: {d11['lam_start']:.2f} at {d11['t_start']:.1f} s falls by {d11['fall']:.2f} in 3 s |",
        "| Run 11 (h = 1.0) is driven down faster than Run 4 (h = 0.3) | "
        + (
            "yes"
            if d11["fall"] > d4["fall"]
            else f"no: Run 11's fall starts later (t = {d11['t_start']:.1f} s against "
            f"{d4['t_start']:.1f} s), from a higher λ, and is smaller"
        )
        + " |",
        f"| Run 7 (h = 3.0): roll rate goes negative; equilibrium at λ = "
        f"{P.RUN7_NEGATIVE_LAMBDA} | p < 0 from t = {neg7:.1f} s (min {p7:.1f} rad/s); held "
        f"within ±0.3 of λ = −0.3 for {hold7:.1f} s (mean {mean7:.2f}) |",
        f"| Run 8 (h = 0.9): roll rate stays positive | min p = {p8:.1f} rad/s |",
        f"| Run 8: ball equilibrium at λ = {P.RUN8_LOCK[0]} at t = {P.RUN8_LOCK[1]:.0f} s, then "
        f"lost and re-established repeatedly | λ = {lam8:.2f} at t = 9 s; ball equilibrium "
        f"lost {cyc8} times after t = 10 s |",
        "| Fig. 9: Run 12 locks just below λ = 1; the ball lowers the λ of trajectory "
        "equilibrium | longest hold (mean λ): "
        + ", ".join(f"Run {r} {eq9[r][0]:.1f} s ({eq9[r][1]:.3f})" for r in RUNS_FIG9)
        + " |",
        "",
        "Table II's λ at its μ points against the simulated λ where the system's μ takes that "
        "value on the descent. Below resonance the histories pass through the thesis's "
        "points; above it (Runs 4 and 7, λ = 1.75 at μ = 0.08) they do not: there the N > 0 "
        "ball position is unstable in this model, in the reduced polynomial and the "
        "unreduced equations alike (thesis_ball.md, Figs. 5–6), so the ball leaves it, runs, "
        "and its race friction spins the vehicle down before μ reaches 0.08:",
        "",
        "| Run | μ | λ (Table II) | λ (simulated) |",
        "|---|---|---|---|",
    ]
    for r in (4, 7, 8, 5, 9):
        lams, mus = P.TABLE2[r][0], P.TABLE2[r][1]
        for lam, mu in zip(lams, mus, strict=True):
            sim = lambda_at_mu(hs[r], mu)
            text = (
                f"{sim:.2f}"
                if math.isfinite(sim)
                else (f"not reached (μ ≤ {np.nanmax(hs[r].mu):.2f} on this entry)")
            )
            lines.append(f"| {r} | {mu} | {lam} | {text} |")
    lines += [
        "",
        "The histories reproduce each behaviour the thesis describes — lock-in near λ = 1 "
        "for the light ball, its loss when N turns imaginary with the ball then running "
        "against the roll (the corrected 4-32), the heavy, highly damped ball spinning the "
        "vehicle through zero, the repeated capture and loss of Run 8 and the lowered "
        "trajectory equilibrium of Fig. 9 — but not its times or λ values one for one, nor "
        "the faster spin-down of Run 11, which depends on when each ball loses its "
        "equilibrium and so on the assumed vehicle and p_0.",
        "",
    ]
    ctx.write_text(
        "thesis_histories.md",
        "\n".join(lines),
        title="Figs. 7–9: roll-rate histories against the thesis's statements",
        group=GROUP,
    )
