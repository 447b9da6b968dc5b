"""Routh criteria of the derived quartic on a (p, q') grid: GridEvaluator vs lambdify+NumPy.

The four first-column Routh elements of seed 004's quartic (Eq. 39: c,
θ₁ = f − k/c, ψ₁ = k − cℓ/θ₁, θ₂ = ℓ), derived by symrv for the RVRTV with
G = 1.15 and every parameter but the roll rate p and the dynamic pressure q'
fixed, are evaluated on a 1000 × 1000 grid by symrv's compiled grid
evaluator and by vectorised ``sympy.lambdify`` + NumPy (with common
sub-expression elimination, the faster lambdify variant), in one run.
Prints both times, the ratio and the agreement. Target: ≥ 5× faster.
Run: ``python -m benchmarks.bench_routh [--points 1000]``.
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time

import numpy as np
import sympy as sp

import symrv
from symrv.linear import characteristic_quartic
from symrv.numeric.functions import GridEvaluator
from symrv.numeric.models import parameter_values
from symrv.stability import routh_array
from symrv.symbolic.symbols import SYM as s

TARGET = 5.0


def criteria() -> tuple[dict[str, sp.Expr], dict[sp.Symbol, float]]:
    """The Routh elements as expressions of every model symbol, and the vehicle's values.

    Kept general (one compiled evaluator serves any vehicle, as a stability map
    does); the vehicle's parameters are passed as scalars, p and q' as grids.
    """
    vehicle = symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)
    vals = parameter_values(vehicle, 0.01)
    vals[s.V] = 5000.0
    quartic = characteristic_quartic(inertia_coupling=False)
    cfkl = sp.symbols("c f k l")
    # Routh array in c, f, k, ℓ (Eq. 39), then the derived coefficients substituted
    first = [
        e.xreplace({x: quartic[n] for x, n in zip(cfkl, "cfkl", strict=True)})
        for e in routh_array([1, *cfkl]).first_column
    ]
    names = ("c", "theta1", "psi1", "theta2")
    exprs = {n: sp.sympify(e) for n, e in zip(names, first[1:], strict=True)}
    used = set().union(*(e.free_symbols for e in exprs.values()))
    return exprs, {k: v for k, v in vals.items() if k in used}


def best(fn, repeats: int) -> float:
    out = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        out = min(out, time.perf_counter() - t0)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000, help="grid points per axis")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    exprs, fixed = criteria()
    ops = sum(sp.count_ops(e) for e in exprs.values())
    P, Q = np.meshgrid(np.linspace(0.0, 60.0, args.points), np.linspace(10.0, 4e5, args.points))
    others = sorted((k for k in fixed if k not in (s.p, s.qbar)), key=str)
    inputs = {"p": s.p, "qbar": s.qbar, **{str(k): k for k in others}}
    scalars = {str(k): fixed[k] for k in others}
    with tempfile.TemporaryDirectory() as cache:
        grid = GridEvaluator(exprs, inputs, cache_dir=cache)
        lam = sp.lambdify([s.p, s.qbar, *others], list(exprs.values()), modules="numpy", cse=True)
        args_np = [fixed[k] for k in others]
        t_grid = best(lambda: grid(p=P, qbar=Q, **scalars), args.repeats)
        t_np = best(lambda: lam(P, Q, *args_np), args.repeats)
        got = grid(p=P, qbar=Q, **scalars)
        ref = lam(P, Q, *args_np)
    worst = max(
        float(np.max(np.abs(got[n] - r) / np.maximum(np.abs(r), 1e-300)))
        for n, r in zip(exprs, ref, strict=True)
    )
    n = P.size
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores; grid {args.points}², "
          f"{len(exprs)} criteria, {ops} operations (sympy count)")
    print(f"symrv GridEvaluator ({grid.backend}): {t_grid:.3f} s ({1e9 * t_grid / n:.1f} ns/point)")
    print(f"lambdify + NumPy (cse):       {t_np:.3f} s ({1e9 * t_np / n:.1f} ns/point)")
    print(f"ratio: {t_np / t_grid:.1f}x (target {TARGET:g}x); largest relative difference "
          f"{worst:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
