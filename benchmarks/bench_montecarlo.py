"""Monte Carlo throughput: trajectories per minute by executor, and against a solve_ivp loop.

The example dispersion study (``symrv/examples/montecarlo_rvrtv.toml``: RVRTV
from 180,000 ft, 40 s, asymmetries and entry conditions dispersed,
rtol = atol = 1e-8, 401 output times) in the 13-state ``full`` mode (flat
Earth, gravity) and the ``straight`` mode, run by
:func:`symrv.montecarlo.run_montecarlo` on every executor: serial,
threads, processes and a Dask ``LocalCluster`` with one and two workers.
Wall times include each executor's start-up (process spawn, loading the
compiled model in every worker, the cluster start), as a user sees them.

Baseline: the plain Python loop a user would otherwise write — the same
samples' vehicles and initial states, ``scipy.integrate.solve_ivp``
(DOP853, rtol = atol = 1e-8, the study's output times, stopping at its
``stop_altitude``) on the independent textbook right-hand side of
:mod:`benchmarks.scipy_baseline` (3-2-1 Euler angles, scalar Python; full
mode, exponential atmosphere — a cheaper density than the study's US 1976
table), one after another; a subset is timed and the time per trajectory
scaled. Its agreement with symrv (``six_dof`` in the same full mode and
atmosphere) on the first sample is printed: the largest relative state-group
difference over the outputs above the ground at rtol 1e-12, and each code's
error at the study's tolerances. Targets (printed, not
asserted): ≥ 1000 trajectories per minute on this 2-core machine, ≥ 50× the
solve_ivp loop, Dask with 2 workers ≥ 1.7× one worker.

Run: ``python -m benchmarks.bench_montecarlo [--samples 400] [--baseline 8]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import time
from importlib import resources

import numpy as np

from benchmarks.scipy_baseline import group_errors, solve_baseline
from symrv.montecarlo import MonteCarloConfig, run_montecarlo
from symrv.simulate import six_dof

TARGET_RATE = 1000.0  # trajectories per minute
TARGET_LOOP = 50.0
TARGET_DASK = 1.7

CASES = (
    ("serial", "serial", None),
    ("threads x2", "threads", 2),
    ("processes x1", "processes", 1),
    ("processes x2", "processes", 2),
    ("dask LocalCluster x1", "dask", 1),
    ("dask LocalCluster x2", "dask", 2),
)


def _config(samples: int, mode: str) -> MonteCarloConfig:
    path = resources.files("symrv") / "examples" / "montecarlo_rvrtv.toml"
    with resources.as_file(path) as p:
        base = MonteCarloConfig.from_toml(p)
    return dataclasses.replace(
        base, samples=samples, simulation=dataclasses.replace(base.simulation, mode=mode)
    )


def _baseline_seconds(cfg: MonteCarloConfig, n: int) -> float:
    """Seconds per trajectory of a plain solve_ivp loop over the first ``n`` samples."""
    draws = cfg.draw()
    sim = cfg.simulation
    grid = np.linspace(0.0, sim.t_end, sim.n_out)
    t0 = time.perf_counter()
    for i in range(n):
        vehicle, initial = cfg.sample_inputs({k: float(v[i]) for k, v in draws.items()})
        solve_baseline(
            vehicle,
            initial,
            sim.t_end,
            grid,
            method="DOP853",
            rtol=sim.rtol,
            atol=sim.atol,
            stop_altitude=sim.stop_altitude,
        )
    return (time.perf_counter() - t0) / n


def _baseline_agreement(cfg: MonteCarloConfig) -> dict[str, dict[str, float]]:
    """Baseline vs ``six_dof`` on the first sample: agreement and each one's error.

    Both in the full mode with the exponential atmosphere at the study's
    output times, over the outputs above the ground; the largest relative
    state-group difference of the two codes at rtol = atol = 1e-12
    (``"agreement"``), and of each at the study's tolerances against the
    baseline at 1e-12 (``"symrv"``, ``"baseline"``).
    """
    draws = cfg.draw()
    sim = cfg.simulation
    vehicle, initial = cfg.sample_inputs({k: float(v[0]) for k, v in draws.items()})
    common = dict(
        mode="full",
        atmosphere="exponential",
        earth="flat",
        n_out=sim.n_out,
        stop_altitude=None,
        max_total_alpha=None,
    )
    tight = six_dof(
        vehicle,
        initial,
        sim.t_end,
        integrator="cvodes",
        method="adams",
        rtol=1e-12,
        atol=1e-12,
        **common,
    )
    traj = six_dof(vehicle, initial, sim.t_end, rtol=sim.rtol, atol=sim.atol, **common)
    runs = {
        tol: solve_baseline(
            vehicle, initial, sim.t_end, traj.t, method="DOP853", rtol=tol, atol=tol
        )
        for tol in (1e-12, sim.rtol)
    }
    for run in runs.values():
        if not run.success:
            raise RuntimeError(f"baseline failed: {run.message}")
    ref = runs[1e-12].x
    above = (tight.x[:, 2] < 0) & (ref[:, 2] < 0)

    def worst(x):
        return {k: float(v.max()) for k, v in group_errors(x[above], ref[above]).items()}

    return {
        "agreement": worst(tight.x),
        "symrv": worst(traj.x),
        "baseline": worst(runs[sim.rtol].x),
    }


def _dask_warm_rate(cfg: MonteCarloConfig, workers: int) -> float:
    """Trajectories per minute on a running LocalCluster (start-up and first load excluded)."""
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        warm = dataclasses.replace(cfg, samples=4 * workers)
        run_montecarlo(warm, scheduler=cluster.scheduler_address, progress=False)
        t0 = time.perf_counter()
        run_montecarlo(cfg, scheduler=cluster.scheduler_address, progress=False)
        return cfg.samples / (time.perf_counter() - t0) * 60.0


def main(argv: list[str] | None = None) -> int:
    """Run every executor on both modes and the solve_ivp loop; print rates and ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=400, help="samples per run")
    parser.add_argument("--baseline", type=int, default=8, help="solve_ivp runs timed")
    args = parser.parse_args(argv)
    load = os.getloadavg()[0]
    print(
        f"{os.cpu_count()} CPUs, load average {load:.2f}; {args.samples} samples per run; "
        "wall time including executor start-up\n"
    )
    rates: dict[tuple[str, str], float] = {}
    for mode in ("full", "straight"):
        cfg = _config(args.samples, mode)
        reference = None
        for label, executor, workers in CASES:
            t0 = time.perf_counter()
            result = run_montecarlo(cfg, executor=executor, workers=workers, progress=False)
            wall = time.perf_counter() - t0
            rate = args.samples / wall * 60.0
            rates[(mode, label)] = rate
            same = reference is None or result.statistics == reference.statistics
            reference = reference or result
            print(
                f"{mode:<9} {label:<22} {wall:7.2f} s {rate:8.0f} traj/min  "
                f"P(lock-in) {result.statistics['lock_in']['probability']:.3f}  "
                f"{'identical statistics' if same else 'STATISTICS DIFFER'}",
                flush=True,
            )
        print()

    per_traj = _baseline_seconds(_config(args.samples, "full"), args.baseline)
    loop_rate = 60.0 / per_traj
    best = max(r for (mode, _), r in rates.items() if mode == "full")
    dask_ratio = rates[("full", "dask LocalCluster x2")] / rates[("full", "dask LocalCluster x1")]
    cfg = _config(args.samples, "full")
    warm = {k: _dask_warm_rate(cfg, k) for k in (1, 2)}
    agreement = _baseline_agreement(cfg)
    print(
        f"solve_ivp loop (DOP853, rtol {cfg.simulation.rtol:g}, full mode, {args.baseline} "
        f"runs): {per_traj:.3f} s per trajectory = {loop_rate:.0f} traj/min"
    )

    def groups(d: dict[str, float]) -> str:
        return ", ".join(f"{k} {v:.1e}" for k, v in d.items())

    print(
        "baseline vs symrv six_dof on sample 0 (full mode, exponential atmosphere), largest "
        "relative state-group difference above the ground: at rtol 1e-12 "
        f"{groups(agreement['agreement'])}; at rtol {cfg.simulation.rtol:g}, error against "
        f"the baseline at 1e-12: symrv {groups(agreement['symrv'])}; baseline "
        f"{groups(agreement['baseline'])}"
    )
    print(
        f"best symrv (full mode): {best:.0f} traj/min = {best / loop_rate:.0f}x the loop "
        f"(target {TARGET_LOOP:g}x); ≥ {TARGET_RATE:g} traj/min: "
        f"{'met' if best >= TARGET_RATE else 'NOT met'}"
    )
    print(
        f"Dask LocalCluster 2 workers / 1 worker (full mode): {dask_ratio:.2f}x with start-up, "
        f"{warm[2] / warm[1]:.2f}x on running clusters ({warm[1]:.0f} and {warm[2]:.0f} "
        f"traj/min; target {TARGET_DASK:g}x; the machine has {os.cpu_count()} cores)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
