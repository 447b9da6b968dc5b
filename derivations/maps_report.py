"""Stability maps with traced boundaries (symrv.maps, seed 004 Eqs. 39–42).

* The static-instability band (ℓ < 0) of the seed-004 RVRTV with G = 1.15 over
  altitude and roll rate, its boundary traced by continuation, with the
  reference entry at p = 18.85 rad/s overlaid.
* The same band in the seed's own variables (λ_p, G) at μ_pμ_y = 0.02, the
  traced boundary against the closed form (Eq. 41) and a grid contour that
  spends as many criterion evaluations.
"""

from __future__ import annotations

import math

import numpy as np

from derivations.seed004_stability import vehicle_g115
from symrv import maps
from symrv.report import ReportContext, residual

GROUP = "stability maps (seed 004 Eqs. 39–42, symrv.maps)"
MM = 0.02  # μ_pμ_y
BOX = ((0.6, 1.4), (0.6, 1.6))


def eq41(G: float) -> list[float]:
    """λ_p of Eq. 41 at G (float), both roots where real."""
    b = G**2 - G * MM + 1
    disc = b**2 - 4 * G**2
    if disc < 0:
        return []
    return [
        math.sqrt((b - math.sqrt(disc)) / (2 * G**2)),
        math.sqrt((b + math.sqrt(disc)) / (2 * G**2)),
    ]


def lambda_error(points: np.ndarray) -> float:
    worst = 0.0
    for lam, G in points:
        roots = eq41(float(G))
        if roots:
            worst = max(worst, min(abs(lam - r) for r in roots))
    return worst


def grid_contour_error(cost: int) -> float:
    """λ_p error of a contour on a grid of ``cost`` evaluations (rows of constant G)."""
    import contourpy

    side = math.isqrt(cost)
    lam = np.linspace(*BOX[0], side)
    G = np.linspace(*BOX[1], side)
    fixed = {"mu_p": math.sqrt(MM), "mu_y": math.sqrt(MM)}
    ell = maps.criterion_values(
        None, "static_ratio", "lambda_p", "G", lam[None, :], G[:, None], fixed=fixed
    )
    lines = contourpy.contour_generator(lam, G, ell).lines(0.0)
    vertices = np.concatenate(lines)
    return lambda_error(vertices[np.isin(vertices[:, 1], G)])


def run(ctx: ReportContext) -> None:
    v = vehicle_g115()
    h = np.linspace(60e3, 0.0, 241)
    entry = {"altitude": h, "roll_rate": np.full_like(h, 18.85)}
    m = maps.stability_map(
        v, "static", "altitude", "roll_rate", (0.0, 60e3), (0.0, 40.0), n=121, trajectory=entry
    )
    fig = m.plot()
    held = fig.axes[0].get_title().split("\n")[1:]  # the condition the map held (velocity)
    title = "\n".join(["ℓ < 0: RVRTV with G = 1.15 (seed 004 Table 1 asymmetry)", *held])
    fig.axes[0].set_title(title, fontsize=10)
    ctx.add_figure(
        fig,
        "map_rvrtv_static.png",
        title="Static-instability band over altitude and roll rate",
        group=GROUP,
        description=(
            "ℓ of the derived quartic (compiled, 121² grid) for the RVRTV with the seed's "
            "−C_mα = 0.353, C_nβ = 0.267 (G = 1.15); the boundary is traced by "
            f"pseudo-arclength continuation to 1e-10 of the box ({len(m.boundaries)} curves). "
            "The reference entry at p = 18.85 rad/s crosses the band between λ_p = 1 and "
            "Gλ_p = 1, where the seed places the statically unstable interval."
        ),
    )

    fixed = {"mu_p": math.sqrt(MM), "mu_y": math.sqrt(MM)}
    r = maps.stability_map(
        None, "static_ratio", "lambda_p", "G", *BOX, n=21, fixed=fixed, tol=1e-13
    )
    shown = maps.stability_map(
        None, "static_ratio", "lambda_p", "G", *BOX, n=201, fixed=fixed, tol=1e-13
    )  # the same, shaded on a finer grid
    fig = shown.plot()
    fig.axes[0].set_title(f"ℓ < 0 in (λ_p, G), μ_pμ_y = {MM}: traced boundary", fontsize=10)
    trace_err = max(lambda_error(c.points) for c in r.boundaries)
    cost = r.x.size * r.y.size + sum(c.evaluations for c in r.boundaries)
    grid_err = grid_contour_error(cost)
    ctx.add_figure(
        fig,
        "map_seed004_traced.png",
        title="Seed 004 static band in (λ_p, G), traced",
        group=GROUP,
        description=(
            f"Traced from a 21² seeding grid (shaded here on 201²): largest λ_p error "
            f"against Eq. 41 {residual(trace_err, TRACE_BOUND)} along both branches ({cost} "
            f"evaluations of ℓ in all); a grid contour at the same cost misses by "
            f"{grid_err:.1e}, {_times(grid_err, trace_err)}. The turning points are the "
            "band's ends G± of Eq. 42."
        ),
    )


#: 1e-12: the trace is corrected to tol = 1e-13 and Eq. 41 is evaluated in double
#: precision (round-off ≈ 1e-16 of λ_p ≈ 1), so a traced error below 10 × tol is the
#: corrector's tolerance and round-off, not a property of the method to print digits of.
TRACE_BOUND = 1e-12


def _times(grid_err: float, trace_err: float) -> str:
    """How many times the grid's error exceeds the trace's, at the precision it supports."""
    if trace_err < TRACE_BOUND:
        return f"over {grid_err / TRACE_BOUND:.0e} times more"
    return f"{grid_err / trace_err:.0e} times more"
