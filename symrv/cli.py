"""The ``symrv`` command line.

Examples
--------
::

    symrv vehicles                 # list the catalogue
    symrv derive --latex eqs.tex   # derive every equation and write LaTeX
    symrv report --out reports     # regenerate reports/
    symrv simulate rvrtv --altitude "180000 ft" --velocity "21600 ft/s" \
        --gamma "-20.6 deg" --alpha "10 deg" --roll-rate 18.85 --plot run.png
    symrv montecarlo study.toml --out study-results   # dispersion study, resumable
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

__all__ = ["main"]


def _cmd_vehicles(args: argparse.Namespace) -> int:
    from symrv import load_vehicle
    from symrv.vehicles import names

    rows = []
    for name in names():
        v = load_vehicle(name)
        rows.append({"name": name, "mass_kg": v.mass, "d_m": v.d, "Ix_over_Iy": v.Ix / v.Iy})
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(f"{'name':<22} {'mass [kg]':>12} {'d [m]':>10} {'Ix/Iy':>8}")
        for r in rows:
            print(
                f"{r['name']:<22} {r['mass_kg']:>12.4g} {r['d_m']:>10.4g} {r['Ix_over_Iy']:>8.4f}"
            )
    return 0


def _cmd_derive(args: argparse.Namespace) -> int:
    from symrv import latex

    sections = latex.derived_equations()
    if args.latex:
        from symrv.io import atomic_write_text

        atomic_write_text(args.latex, latex.document(sections))
    if args.json:
        doc = {
            title: {
                eq.key: {"source": eq.source, "latex": latex.expression_latex(eq.rhs)} for eq in eqs
            }
            for title, eqs in sections
        }
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif not args.latex:
        for title, eqs in sections:
            print(f"## {title}")
            for eq in eqs:
                print(f"{eq.key} ({eq.source}): {eq.rhs}")
    else:
        count = sum(len(eqs) for _, eqs in sections)
        print(f"wrote {count} derived equations to {args.latex}")
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from symrv.report import build_report

    written = build_report(Path(args.out))
    if args.json:
        print(json.dumps({"out": str(args.out), "files": [str(p) for p in written]}, indent=2))
    else:
        print(f"wrote {len(written)} files to {args.out}")
    return 0


def _quantity(text: str, kind: str, option: str) -> float:
    """A command-line quantity: a plain number (SI) or ``"number unit"``."""
    from symrv.config import parse_quantity

    try:
        return float(text)
    except ValueError:
        pass
    try:
        return parse_quantity(text, kind)
    except ValueError as exc:
        raise ValueError(f"{option} {text!r}: expected {exc}") from None


def _cmd_simulate(args: argparse.Namespace) -> int:
    from symrv import load_vehicle
    from symrv.simulate import InitialState, six_dof

    vehicle = load_vehicle(args.vehicle)
    initial = InitialState(
        altitude=_quantity(args.altitude, "length", "--altitude"),
        velocity=_quantity(args.velocity, "speed", "--velocity"),
        flight_path_angle=_quantity(args.gamma, "angle", "--gamma"),
        alpha=_quantity(args.alpha, "angle", "--alpha"),
        beta=_quantity(args.beta, "angle", "--beta"),
        p=_quantity(args.roll_rate, "angular_rate", "--roll-rate"),
        q=_quantity(args.pitch_rate, "angular_rate", "--pitch-rate"),
        r=_quantity(args.yaw_rate, "angular_rate", "--yaw-rate"),
    )
    atmosphere: str | float = args.atmosphere
    if args.atmosphere not in ("us1976", "exponential"):
        atmosphere = _quantity(args.atmosphere, "density", "--atmosphere")
    traj = six_dof(
        vehicle,
        initial,
        _quantity(args.t_end, "time", "--t-end"),
        mode=args.mode,
        atmosphere=atmosphere,
        earth=args.earth,
        integrator=args.integrator,
        rtol=args.rtol,
        atol=args.atol,
        n_out=args.n_out,
    )
    if args.csv:
        traj.to_csv(args.csv)
    if args.plot:
        traj.plot(args.plot)
    summary = {"vehicle": vehicle.name or str(args.vehicle), **traj.to_dict()}
    if args.json:
        print(json.dumps(summary, indent=2, sort_keys=True))
    else:
        f = summary["final"]
        print(
            f"{summary['vehicle']}: {summary['mode']} run ended by {summary['termination']} "
            f"at t = {summary['t_final']:.3f} s"
        )
        print(
            f"  altitude {f['altitude']:.1f} m, speed {f['velocity']:.2f} m/s, "
            f"roll rate {f['p']:.4f} rad/s, total angle of attack "
            f"{math.degrees(f['total_alpha']):.4f} deg"
        )
        print(
            f"  peak total angle of attack {math.degrees(summary['max_total_alpha']):.4f} deg; "
            f"roll rate range [{summary['p_min']:.4f}, {summary['p_max']:.4f}] rad/s"
        )
        for what, path in (("csv", args.csv), ("plot", args.plot)):
            if path:
                print(f"  wrote {what} to {path}")
    return 0


def _cmd_montecarlo(args: argparse.Namespace) -> int:
    from symrv.numeric.montecarlo import run_montecarlo

    result = run_montecarlo(
        args.config,
        executor=args.executor,
        workers=args.workers,
        scheduler=args.scheduler,
        out_dir=args.out,
        progress=not args.no_progress,
    )
    if args.json:
        print(result.to_json(), end="")
        return 0
    s = result.statistics
    title = result.config.title or str(args.config)
    rate = s["samples"] / result.elapsed * 60.0 if result.elapsed > 0 else math.inf
    print(
        f"{title}: {s['samples']} samples (seed {result.config.seed}), {s['completed']} "
        f"completed, {s['failed']} failed; {result.chunks_computed} chunks integrated, "
        f"{result.chunks_loaded} resumed, {result.elapsed:.1f} s ({rate:.0f} per minute)"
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
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="symrv",
        description="Angular motion of rolling ballistic re-entry vehicles.",
        epilog="Run 'symrv COMMAND --help' for the options of a command.",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser(
        "vehicles",
        help="list the vehicle catalogue",
        description="List the catalogue vehicles.",
        epilog="example: symrv vehicles --json",
    )
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_vehicles)

    p = sub.add_parser(
        "derive",
        help="derive the reduced equations",
        description="Derive every reduced equation from the symbolic model.",
        epilog="example: symrv derive --latex derivations.tex",
    )
    p.add_argument("--latex", metavar="FILE", help="write a LaTeX document of the equations")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_derive)

    p = sub.add_parser(
        "report",
        help="regenerate the reports directory",
        description="Regenerate reports/ from scratch.",
        epilog="example: symrv report --out reports",
    )
    p.add_argument("--out", default="reports", metavar="DIR", help="output directory")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_report)

    p = sub.add_parser(
        "simulate",
        help="integrate the full nonlinear 6-DOF equations",
        description=(
            "Integrate a vehicle's full nonlinear equations (symrv.simulate.six_dof). "
            "Quantities are SI numbers or 'number unit' strings."
        ),
        epilog=(
            'example: symrv simulate rvrtv --altitude "180000 ft" --velocity "21600 ft/s" '
            '--gamma "-20.6 deg" --alpha "10 deg" --roll-rate 18.85 --csv run.csv'
        ),
    )
    p.add_argument("vehicle", help="catalogue name (symrv vehicles) or TOML file")
    p.add_argument("--altitude", required=True, help="initial altitude (m or e.g. '180000 ft')")
    p.add_argument("--velocity", required=True, help="initial speed (m/s or e.g. '21600 ft/s')")
    p.add_argument("--roll-rate", default="0", help="initial roll rate p (rad/s)")
    p.add_argument("--pitch-rate", default="0", help="initial pitch rate q (rad/s)")
    p.add_argument("--yaw-rate", default="0", help="initial yaw rate r (rad/s)")
    p.add_argument("--gamma", default="0", help="flight-path angle, negative descending (rad)")
    p.add_argument("--alpha", default="0", help="initial angle of attack w/V (rad)")
    p.add_argument("--beta", default="0", help="initial sideslip v/V (rad)")
    p.add_argument("--t-end", default="40", help="final time (s, default 40)")
    p.add_argument("--mode", default="full", choices=["full", "straight", "frozen"],
                   help="trajectory mode (default full)")
    p.add_argument("--atmosphere", default="us1976",
                   help="us1976 (default), exponential, or a constant density")
    p.add_argument("--earth", default="flat", choices=["flat", "spherical", "none"],
                   help="gravity model of the full mode (default flat)")
    p.add_argument("--integrator", default="cvodes",
                   choices=["cvodes", "idas", "rk", "collocation", "extrapolation"],
                   help="integration method (default cvodes)")
    p.add_argument("--rtol", type=float, default=1e-10, help="relative tolerance")
    p.add_argument("--atol", type=float, default=1e-10, help="absolute tolerance")
    p.add_argument("--n-out", type=int, default=1001, help="number of output times")
    p.add_argument("--csv", metavar="FILE", help="write the trajectory as CSV")
    p.add_argument("--plot", metavar="FILE", help="write a PNG plot of the trajectory")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_simulate)

    p = sub.add_parser(
        "montecarlo",
        help="run a dispersion study of roll lock-in",
        description=(
            "Draw asymmetries and initial conditions from the distributions of a TOML "
            "configuration (symrv.montecarlo_config), integrate every sample and print the "
            "statistics: probability of roll lock-in with its confidence interval, peak total "
            "angle of attack, roll-rate excursion."
        ),
        epilog="example: symrv montecarlo study.toml --out study-results --workers 2",
    )
    p.add_argument("config", metavar="CONFIG.toml", help="the study's configuration file")
    p.add_argument("--executor", choices=["processes", "threads", "serial", "dask"],
                   help="where samples run (default processes; dask with --scheduler)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="processes, threads or local Dask workers (default: CPUs)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="address of a Dask scheduler, e.g. tcp://10.0.0.5:8786")
    p.add_argument("--out", metavar="DIR",
                   help="write each finished chunk there; a rerun resumes from it")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=_cmd_montecarlo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``symrv`` command line.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 2 on bad input.
    """
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (ValueError, OSError) as exc:
        print(f"symrv {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
