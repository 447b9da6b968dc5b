"""reports/benchmarks.md from the recorded benchmark runs (benchmarks/results/*.txt).

``make bench`` (or ``symrv bench``) runs the benchmarks and records each one's
output; the report copies the latest record of every benchmark, so it stays
deterministic and does not re-run minutes of timings.
"""

from __future__ import annotations

from pathlib import Path

from symrv.report import ReportContext

RESULTS = Path(__file__).resolve().parents[1] / "benchmarks" / "results"

WHAT = {
    "bench_grid": "grid evaluation: lambdify + NumPy vs CasADi map vs the compiled C evaluator",
    "bench_maps": "stability maps: criterion throughput and time to a 1e-8 boundary (tracing "
    "vs grid refinement)",
    "bench_montecarlo": "Monte Carlo: trajectories per minute, executors, solve_ivp loop",
    "bench_routh": "Routh/Hurwitz criteria of the derived quartic over 10⁶ points",
    "bench_simulate": "single trajectory: error-vs-time fronts against SciPy and CVODES",
}


def run(ctx: ReportContext) -> None:
    records = sorted(RESULTS.glob("bench_*.txt")) if RESULTS.is_dir() else []
    lines = [
        "# Benchmarks",
        "",
        "Recorded by `make bench` (`python -m benchmarks`, or `symrv bench NAME`): each "
        "benchmark compares symrv with the baseline a user would otherwise use, side by side "
        "in one run, and prints the ratios. The first line of each record names the date and "
        "the machine.",
        "",
    ]
    if not records:
        lines.append("No benchmark run is recorded: run `make bench`.")
    for path in records:
        name = path.stem
        lines += [
            f"## {name}: {WHAT.get(name, '')}".rstrip(": "),
            "",
            "```text",
            path.read_text(encoding="utf-8").rstrip(),
            "```",
            "",
        ]
    ctx.write_text(
        "benchmarks.md",
        "\n".join(lines) + "\n",
        title="Benchmark results",
        group="benchmarks",
        description="the latest recorded run of every benchmark",
    )
