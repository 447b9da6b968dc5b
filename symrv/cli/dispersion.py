"""``symrv montecarlo``: a dispersion study of roll lock-in (:mod:`symrv.montecarlo`).

Examples
--------
::

    symrv montecarlo study.toml --out study-results   # resumable
"""

from __future__ import annotations

__all__ = ["add_commands", "cmd_montecarlo"]

import argparse
import dataclasses
import math
import sys
from typing import TYPE_CHECKING

from symrv._lazy import lazy_import
from symrv.cli.common import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    add_command,
    json_option,
    output_path,
    plot_options,
)

if TYPE_CHECKING:
    from symrv import montecarlo
else:
    montecarlo = lazy_import("symrv.montecarlo")


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``montecarlo`` command.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser; ``montecarlo`` takes a study file and where its
        samples run.
    """
    p = add_command(
        sub,
        "montecarlo",
        cmd_montecarlo,
        "run a dispersion study of roll lock-in",
        description=(
            "Draw asymmetries and initial conditions from the distributions of a TOML "
            "configuration (symrv.montecarlo.study), integrate every sample and print the "
            "statistics: probability of roll lock-in with its confidence interval, peak total "
            "angle of attack, roll-rate excursion."
        ),
        epilog=(
            "example: symrv montecarlo study.toml --out study-results --workers 2. Exit "
            "status: 0; 1 when every sample failed; 2 for a bad study file or option; 130 "
            "when interrupted (the finished chunks are kept: rerun with the same --out)."
        ),
    )
    p.add_argument("config", metavar="CONFIG.toml", help="the study's configuration file")
    p.add_argument(
        "--samples", type=int, metavar="N", help="number of trajectories (overrides the file's)"
    )
    p.add_argument("--seed", type=int, metavar="S", help="random seed (overrides the file's)")
    p.add_argument(
        "--executor",
        choices=["processes", "threads", "serial", "dask"],
        help="where samples run (default processes; dask with --scheduler)",
    )
    p.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="processes, threads or local Dask workers (default: CPUs)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="address of a Dask scheduler, e.g. tcp://10.0.0.5:8786",
    )
    p.add_argument(
        "--out", metavar="DIR", help="write each finished chunk there; a rerun resumes from it"
    )
    plot_options(p, "the peak total angle of attack and the convergence of P(lock-in)")
    json_option(p)
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def cmd_montecarlo(args: argparse.Namespace) -> int:
    """``symrv montecarlo``: run a dispersion study and print its statistics.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``config``, where the samples run
        (``executor``, ``workers``, ``scheduler``), ``out``, ``json`` and ``no_progress``.

    Returns
    -------
    int
        0; 1 when every sample failed; 130 when interrupted (bad input raises
        :class:`ValueError`, exit status 2).
    """
    # Read before the study starts: an interrupt while importing is the command's.
    run_montecarlo = montecarlo.run_montecarlo
    MonteCarloFailedError = montecarlo.MonteCarloFailedError
    MonteCarloInterrupted = montecarlo.MonteCarloInterrupted
    output_path(args.plot, "--plot")
    config = args.config
    if args.samples is not None or args.seed is not None:
        config = montecarlo.MonteCarloConfig.from_toml(args.config)
        changes = {"samples": args.samples, "seed": args.seed}
        config = dataclasses.replace(config, **{k: v for k, v in changes.items() if v is not None})
    try:
        result = run_montecarlo(
            config,
            executor=args.executor,
            workers=args.workers,
            scheduler=args.scheduler,
            out_dir=args.out,
            progress=not args.no_progress,
        )
    except MonteCarloInterrupted as exc:
        done = f"symrv montecarlo: interrupted after {exc.completed} of {exc.samples} samples"
        if exc.out_dir is None:
            print(f"{done} (not kept: no --out)", file=sys.stderr)
        else:
            print(f"{done}; rerun with the same --out to resume", file=sys.stderr)
        return EXIT_INTERRUPTED
    except MonteCarloFailedError as exc:
        if args.json:
            print(exc.result.to_json(), end="")
        print(f"symrv montecarlo: error: {exc}", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:  # outside the integration (reading, checking, summing up)
        again = "; rerun with the same --out to resume" if args.out else ""
        print(f"symrv montecarlo: interrupted{again}", file=sys.stderr)
        return EXIT_INTERRUPTED
    if args.plot:
        result.plot(args.plot, dpi=args.dpi)
    if args.json:
        print(result.to_json(), end="")
        return 0
    s = result.statistics
    title = result.config.title or str(args.config)
    computed = result.samples_computed
    rate = f" ({computed / result.elapsed * 60.0:.0f} per minute)" if result.elapsed > 0 else ""
    integrated = (
        f"{computed} samples integrated in {result.elapsed:.1f} s{rate}"
        if computed
        else ("nothing integrated")
    )
    resumed = f", {result.chunks_loaded} chunks resumed" if result.chunks_loaded else ""
    print(
        f"{title}: {s['samples']} samples (seed {result.config.seed}), {s['completed']} "
        f"completed, {s['failed']} failed; {integrated}{resumed}"
    )
    level = f"{100 * s['confidence']:g} %"
    for label, key in (("roll lock-in", "lock_in"), ("divergence", "divergence")):
        d = s[key]
        if d["probability"] is None:
            print(f"  {label}: no completed sample")
            continue
        low, high = d["interval"]
        print(
            f"  {label} probability {d['probability']:.4f} ({d['count']}/{s['completed']}), "
            f"{level} interval [{low:.4f}, {high:.4f}]"
        )
    lock = s["lock_in"]
    print(f"  lock-in: | |p/p_cr| - 1 | <= {lock['band']:g} for at least {lock['dwell']:g} s")
    for label, key, scale, unit in (
        ("peak total angle of attack", "peak_total_alpha", 180.0 / math.pi, "deg"),
        ("roll-rate excursion", "roll_rate_excursion", 1.0, "rad/s"),
        ("longest stay in the lock-in band", "lock_in_duration", 1.0, "s"),
    ):
        m = s["metrics"][key]
        if m["count"]:
            print(
                f"  {label}: mean {m['mean'] * scale:.4g}, median {m['p50'] * scale:.4g}, "
                f"95 % {m['p95'] * scale:.4g}, max {m['max'] * scale:.4g} {unit}"
            )
    for f in result.failures:
        print(f"  failed sample {f.index}: {f.error}: {f.message}")
    if result.out_dir is not None:
        print(f"  wrote {result.out_dir / 'result.json'}")
    if args.plot:
        print(f"  wrote plot to {args.plot}")
    return 0
