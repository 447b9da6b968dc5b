"""Grid evaluation: sympy.lambdify + NumPy vs CasADi Function.map vs GridEvaluator (C).

Builds a Routh/Hurwitz-criteria-like set of 12 outputs (about 160 scalar
operations) of 6 parameters, evaluates it at 10⁶ random points with each
method in one run, checks that they agree, and prints the time per point and
the ratios. Run with ``python benchmarks/bench_grid.py [--points N]``.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from collections.abc import Callable

import casadi
import numpy as np
import sympy as sp

from symrv.numeric.bridge import to_casadi
from symrv.numeric.functions import GridEvaluator

TARGET_RATIO = 5.0  # the C back end must beat lambdify + NumPy by at least this


def criteria() -> tuple[list[sp.Symbol], dict[str, sp.Expr]]:
    """Quartic coefficients of a spinning-body pitch/yaw model and Routh/Hurwitz terms."""
    p, lam, mu, d, k, e = sp.symbols("p lambda_ mu d k e", real=True)
    a3 = 2 * d + mu * e + d * lam**2 + e * p * lam / 3
    a2 = k + p**2 * (1 - lam) ** 2 + d**2 + e * d * mu - k * lam * mu + (e * mu) ** 2 / 4
    a1 = 2 * d * k + p**2 * d * (1 + lam**2) * mu - e * k * p + d**3 * lam + k * mu * lam * p
    a0 = (
        (k - lam * p**2) ** 2
        + (d * p * (1 - lam)) ** 2
        + e * mu * k
        + d * e * p**3
        + lam**2 * d**2 * k
        - mu * e**2 * p / 5
    )
    h2 = a3 * a2 - a1
    h3 = a1 * h2 - a3**2 * a0
    static = k - lam * p**2 + mu * e / (1 + d**2) + d * p / 7
    outputs = {
        "a0": a0,
        "a1": a1,
        "a2": a2,
        "a3": a3,
        "H2": h2,
        "H3": h3,
        "routh_b1": h2 / a3,
        "routh_c1": h3 / h2,
        "static": static,
        "dynamic": (a1 * h2 - a3**2 * a0) / (a3 * a2 + 1),
        "damping": a1 / (2 * sp.sqrt(a0**2 + 1)) - d * (1 + lam) / (1 + p**2),
        "frequency": sp.sqrt(sp.Abs(a2 / 2 + sp.sqrt(sp.Abs(a2**2 / 4 - a0)))),
    }
    return [p, lam, mu, d, k, e], outputs


def best_of(fn: Callable[[], object], repeats: int) -> float:
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--check", action="store_true", help="exit 1 if C/NumPy < target")
    args = parser.parse_args(argv)
    n = args.points
    threads = os.cpu_count() or 1

    symbols, outputs = criteria()
    names = [str(s) for s in symbols]
    f = to_casadi(outputs, dict(zip(names, symbols, strict=True)), "criteria")
    n_ops = f.n_instructions() - f.n_in() - f.n_out()
    rng = np.random.default_rng(20240601)
    values = {name: rng.uniform(0.2, 2.0, n) for name in names}
    arrays = [values[name] for name in names]
    print(
        f"machine: {platform.machine()}, {threads} cores, {platform.python_implementation()} "
        f"{platform.python_version()}, numpy {np.__version__}, sympy {sp.__version__}, "
        f"casadi {casadi.__version__}"
    )
    print(
        f"expression: {len(outputs)} outputs, {len(symbols)} inputs, "
        f"{n_ops} CasADi operations; {n:,} points\n"
    )

    results: dict[str, float] = {}

    # 1. sympy.lambdify + NumPy (plain, and with common sub-expressions extracted).
    exprs = list(outputs.values())
    for label, cse in (("lambdify+NumPy", False), ("lambdify+NumPy (cse)", True)):
        fn = sp.lambdify(symbols, exprs, modules="numpy", cse=cse)
        fn(*arrays)
        results[label] = best_of(lambda fn=fn: fn(*arrays), args.repeats) / n
    reference = np.array(sp.lambdify(symbols, exprs, modules="numpy", cse=True)(*arrays))

    # 2. CasADi Function.map over the points (NumPy <-> DM conversion included).
    fmap = f.map(n, "thread", threads)
    rows = [a.reshape(1, -1) for a in arrays]

    def run_map() -> list[np.ndarray]:
        return [np.asarray(r).ravel() for r in fmap(*rows)]

    mapped = np.array(run_map())
    results["CasADi Function.map"] = best_of(run_map, 2) / n

    # 3. GridEvaluator, C back end (cold compile into a fresh cache, then warm load).
    with tempfile.TemporaryDirectory() as cache:
        t0 = time.perf_counter()
        grid = GridEvaluator(outputs, symbols, backend="c", cache_dir=cache)
        cold = time.perf_counter() - t0
        t0 = time.perf_counter()
        GridEvaluator(outputs, symbols, backend="c", cache_dir=cache)
        warm = time.perf_counter() - t0
        out = grid(values)
        results["GridEvaluator C"] = best_of(lambda: grid(values), args.repeats) / n
        compiled = np.array([out[name] for name in outputs])
        buffers = {name: np.empty(n) for name in outputs}
        results["GridEvaluator C, out= reused"] = (
            best_of(lambda: grid.evaluate(values, out=buffers), args.repeats) / n
        )
        grid1 = GridEvaluator(outputs, symbols, backend="c", cache_dir=cache, threads=1)
        results["GridEvaluator C, 1 thread"] = best_of(lambda: grid1(values), args.repeats) / n

    numpy_grid = GridEvaluator(outputs, symbols, backend="numpy")
    results["GridEvaluator numpy"] = best_of(lambda: numpy_grid(values), args.repeats) / n

    # Relative differences; the largest come from rounding in sums that cancel
    # (H2 = a3 a2 - a1 near a stability boundary), the median is at ulp level.
    scale = np.maximum(np.abs(reference), np.finfo(float).tiny)
    rel_c = np.abs(compiled - reference) / scale
    rel_map = np.abs(mapped - reference) / scale

    base = results["lambdify+NumPy"]
    print(f"{'method':<30}{'ns/point':>10}{'vs lambdify':>14}")
    for label, seconds in results.items():
        print(f"{label:<30}{seconds * 1e9:>10.1f}{base / seconds:>13.2f}x")
    print(
        f"\nGridEvaluator compile (cold) {cold:.2f} s, load from cache (warm) {warm * 1e3:.1f} ms;"
        f" OpenMP: {grid.openmp}, threads: {grid.threads}"
    )
    print(
        f"relative difference vs lambdify (max / median): C {rel_c.max():.1e} / "
        f"{np.median(rel_c):.1e}, Function.map {rel_map.max():.1e} / {np.median(rel_map):.1e}"
    )
    ratio = results["GridEvaluator numpy"] / results["GridEvaluator C"]
    verdict = "meets" if ratio >= TARGET_RATIO else "BELOW"
    print(
        f"GridEvaluator c vs numpy back end: {ratio:.1f}x "
        f"({verdict} the {TARGET_RATIO:.0f}x target); with out= reused: "
        f"{results['GridEvaluator numpy'] / results['GridEvaluator C, out= reused']:.1f}x"
    )
    return 1 if args.check and ratio < TARGET_RATIO else 0


if __name__ == "__main__":
    sys.exit(main())
