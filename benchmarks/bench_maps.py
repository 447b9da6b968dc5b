"""Stability maps: compiled criterion throughput, and time to an accurate boundary.

1. Throughput: 10⁶ evaluations of map criteria (the static criterion ℓ and
   the dynamic ψ₁ of seed 004 Eq. 39, from the exact quartic written as a
   polynomial in ρ and p) at 10⁶ independent random (density, roll rate)
   points of the RVRTV with G = 1.15 (the target), and on a 1000² grid of
   broadcast axes, through ``symrv.maps.criterion_values`` (compiled C, all
   cores and one thread) and through vectorised ``sympy.lambdify`` (cse) +
   NumPy on the same expressions and input values; the measurements
   interleaved. Target: ≥ 5× faster, symrv as it runs by default (all cores;
   NumPy's element-wise arithmetic uses one); one-thread ratios also printed.
2. Time to a boundary accurate to 1e-8 in λ_p: the static-instability
   boundary ℓ = 0 of seed 004 (Eq. 40, μ_pμ_y = 0.02) in the box
   λ_p ∈ [0.6, 1.4], G ∈ [1.2, 1.6], traced by ``symrv.maps.trace_boundary``
   (seeding grid included) vs evaluating ``lambdify`` + NumPy grids of
   doubling size and interpolating the zero crossings (as a contour plot
   does) until the crossings are within 1e-8 of Eq. 41. Both errors are
   measured against Eq. 41 outside the timing. The box leaves out the fold
   at G₊ ≈ 1.152, where λ_p at fixed G is ill-conditioned and a uniform grid
   converges only like the square root of its spacing: this favours the
   grid. The grid is evaluated in blocks of rows to bound memory (the same
   arithmetic). Target: tracing ≥ 100× faster than the grid that first
   reaches 1e-8 (also printed: the whole refinement sequence).

Run: ``python -m benchmarks.bench_maps [--points 1000] [--max-side 20000]``.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from functools import partial

import numpy as np
import sympy as sp

import symrv
from benchmarks.timing import best_interleaved
from symrv import maps
from symrv.parameters import parameter_values
from symrv.symbolic import modes
from symrv.symbolic.symbols import SYM as s

TARGET_THROUGHPUT = 5.0
TARGET_BOUNDARY = 100.0
ACCURACY = 1e-8
MU = math.sqrt(0.02)
BOX = ((0.6, 1.4), (1.2, 1.6))


def eq41(G: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The two λ_p of Eq. 41 at G (float64; well conditioned away from the fold)."""
    M = MU * MU
    b = G**2 - G * M + 1
    disc = np.sqrt(b**2 - 4 * G**2)
    return np.sqrt((b - disc) / (2 * G**2)), np.sqrt((b + disc) / (2 * G**2))


def lambda_error(points: np.ndarray) -> float:
    lam, G = points[:, 0], points[:, 1]
    r1, r2 = eq41(G)
    return float(np.max(np.minimum(np.abs(lam - r1), np.abs(lam - r2))))


def throughput(points: int, repeats: int) -> float:
    """Compiled vs lambdify on 10⁶ independent points (target) and on a broadcast grid."""
    vehicle = symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)
    rng = np.random.default_rng(2026)
    n = points * points
    cases = {
        "points": (10 ** rng.uniform(-4, np.log10(0.5), n), rng.uniform(0.5, 40.0, n)),
        "grid": (np.geomspace(1e-4, 0.5, points)[:, None], np.linspace(0.5, 40.0, points)[None, :]),
    }
    V = maps.DEFAULT_CONDITION["velocity"]
    base = parameter_values(vehicle, 0.01)
    base.update(V=V)
    methods = {}
    results = {}
    for name in ("static", "psi1"):
        exprs = {"value": maps.criterion_expressions(name)["value"]}
        symbols = sorted(set().union(*(e.free_symbols for e in exprs.values())), key=str)
        lam = sp.lambdify(symbols, list(exprs.values()), modules="numpy", cse=True)
        for case, (rho, p) in cases.items():
            args = [rho if x == s.rho else p if x == s.p else base[str(x)] for x in symbols]
            shape = np.broadcast_shapes(rho.shape, p.shape)

            def compiled(name=name, rho=rho, p=p, threads=None):
                return maps.criterion_values(
                    vehicle,
                    name,
                    "density",
                    "roll_rate",
                    rho,
                    p,
                    fixed={"velocity": V},
                    threads=threads,
                )

            def numpy_path(lam=lam, args=args):
                with np.errstate(all="ignore"):
                    return lam(*args)

            compiled()  # compile / load the library for this pattern of inputs
            compiled(threads=1)
            methods[f"{name}, {case}: maps (compiled C)"] = compiled
            methods[f"{name}, {case}: maps (compiled C), 1 thread"] = partial(compiled, threads=1)
            methods[f"{name}, {case}: lambdify + NumPy (cse)"] = numpy_path
            results[name, case] = (compiled(), np.broadcast_to(numpy_path()[0], shape))
    times, cores = best_interleaved(methods, repeats)
    print(
        f"-- throughput: {n:,} criterion evaluations per call ('points': independent random "
        f"(ρ, p); 'grid': {points}² from broadcast axes), {os.cpu_count()} cores"
    )
    print(f"{'method':<48}{'ns/point':>10}{'CPU/wall':>10}")
    for label, t in times.items():
        print(f"{label:<48}{1e9 * t / n:>10.1f}{cores[label]:>10.2f}")
    worst = math.inf
    for (name, case), (got, ref) in results.items():
        rel = np.abs(got - ref) / np.maximum(np.abs(ref), 1e-300)
        base = times[f"{name}, {case}: lambdify + NumPy (cse)"]
        all_cores = base / times[f"{name}, {case}: maps (compiled C)"]
        one = base / times[f"{name}, {case}: maps (compiled C), 1 thread"]
        if case == "points":
            worst = min(worst, all_cores)
        print(
            f"{name}, {case}: compiled vs lambdify {all_cores:.1f}x ({os.cpu_count()} threads), "
            f"{one:.1f}x (1 thread, like NumPy); median relative difference "
            f"{np.median(rel):.1e}"
        )
    verdict = "meets" if worst >= TARGET_THROUGHPUT else "BELOW"
    print(
        f"throughput ratio on 10⁶ independent evaluations, symrv as it runs by default "
        f"(all cores; NumPy's element-wise evaluation uses one) against lambdify + NumPy "
        f"(smallest over the criteria): {worst:.1f}x ({verdict} the {TARGET_THROUGHPUT:g}x "
        "target); the one-thread ratios are printed above. CPU/wall below the thread count "
        "means other work held the cores. On the broadcast grid NumPy evaluates the "
        "sub-expressions of one axis once per row (less than 10⁶ evaluations)."
    )
    return worst


def grid_boundary(f, side: int, block_rows: int = 512) -> tuple[float, float]:
    """Time and λ_p error of the zero crossings along the rows of a side × side grid."""
    lam = np.linspace(*BOX[0], side)
    G = np.linspace(*BOX[1], side)
    t0 = time.perf_counter()
    crossings = []
    for start in range(0, side, block_rows):
        g = G[start : start + block_rows, None]
        with np.errstate(all="ignore"):
            v = f(lam[None, :], g, MU, MU)
        i, j = np.nonzero(np.sign(v[:, :-1]) * np.sign(v[:, 1:]) < 0)
        a, b = v[i, j], v[i, j + 1]
        x = lam[j] + a / (a - b) * (lam[j + 1] - lam[j])
        crossings.append(np.column_stack([x, g[i, 0]]))
    elapsed = time.perf_counter() - t0
    return elapsed, lambda_error(np.concatenate(crossings))


def boundary(repeats: int, max_side: int) -> float:
    b = modes.static_boundary()
    f = sp.lambdify(
        [b["lambda_p"], b["G"], b["mu_p"], b["mu_y"]], b["ell_over_factor"], "numpy", cse=True
    )
    fixed = {"mu_p": MU, "mu_y": MU}

    def trace():
        return maps.trace_boundary(
            None, "static_ratio", "lambda_p", "G", *BOX, n=11, fixed=fixed, tol=1e-10
        )

    trace()  # compile / load the evaluator
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        curves = trace()
        best = min(best, time.perf_counter() - t0)
    trace_err = max(lambda_error(c.points) for c in curves)
    evals = 11 * 11 + sum(c.evaluations for c in curves)
    print(f"-- boundary to {ACCURACY:g} in λ_p (seed 004 Eq. 41), box λ_p {BOX[0]}, G {BOX[1]}")
    print(
        f"tracing: {best * 1e3:.2f} ms, {len(curves)} curves, "
        f"{sum(len(c.points) for c in curves)} points, {evals} evaluations, "
        f"error {trace_err:.1e}"
    )
    total = 0.0
    side = 100.0
    final = None
    while side <= max_side:
        t, err = grid_boundary(f, int(side))
        total += t
        print(f"grid {int(side):>6}²: {t:8.3f} s, error {err:.1e}")
        if err <= ACCURACY:
            final = t
            break
        side *= math.sqrt(2.0)
    if final is None:
        print(f"grid: not within {ACCURACY:g} up to {max_side}² (sum of times {total:.1f} s)")
        return total / best
    ratio = final / best
    verdict = "meets" if ratio >= TARGET_BOUNDARY and trace_err <= ACCURACY else "BELOW"
    print(
        f"boundary: tracing {ratio:.0f}x faster than the first grid within {ACCURACY:g} "
        f"({total / best:.0f}x counting the whole refinement) ({verdict} the "
        f"{TARGET_BOUNDARY:g}x target)"
    )
    return ratio


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000, help="grid points per axis")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--max-side", type=int, default=20000)
    parser.add_argument("--check", action="store_true", help="exit 1 if below a target")
    args = parser.parse_args(argv)
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.python_version()}")
    r1 = throughput(args.points, args.repeats)
    r2 = boundary(args.repeats, args.max_side)
    below = r1 < TARGET_THROUGHPUT or r2 < TARGET_BOUNDARY
    return 1 if args.check and below else 0


if __name__ == "__main__":
    raise SystemExit(main())
