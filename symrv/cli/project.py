"""The commands about symrv's own artefacts: ``vehicles``, ``derive``, ``report``, ``cache``.

``symrv report`` regenerates ``reports/`` by running the derivation scripts of
the source repository (``derivations/``, which show the independent oracles of
``tests/oracles/``) as ``python -m derivations`` from the repository root, in a
process of their own: the scripts and the oracles belong to the repository, not
to the installed package, which never imports them. Outside a source checkout
the command says so (exit status 2).

Examples
--------
::

    symrv vehicles                 # list the catalogue
    symrv derive --latex eqs.tex   # derive every equation and write LaTeX
    symrv report --out reports     # regenerate reports/ (in a source checkout)
    symrv cache info               # where derived and compiled artefacts are kept
    symrv cache build              # derive and compile what the commands need, once
"""

from __future__ import annotations

__all__ = ["add_commands", "cmd_cache", "cmd_derive", "cmd_report", "cmd_vehicles"]

import argparse
import contextlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import symrv
from symrv._lazy import lazy_import
from symrv.cli.common import EXIT_FAILED, EXIT_INTERRUPTED, add_command, json_option, output_path

if TYPE_CHECKING:
    from symrv import cache, io, linear, model, report, roll, simulate, stability, trim, vehicles
    from symrv.report import latex, pdf
    from symrv.vehicles import summary
else:
    cache = lazy_import("symrv.cache")
    io = lazy_import("symrv.io")
    latex = lazy_import("symrv.report.latex")  # a module of its own, not symrv.report's attribute
    pdf = lazy_import("symrv.report.pdf")
    linear = lazy_import("symrv.linear")
    model = lazy_import("symrv.model")
    report = lazy_import("symrv.report")
    roll = lazy_import("symrv.roll")
    simulate = lazy_import("symrv.simulate")
    stability = lazy_import("symrv.stability")
    trim = lazy_import("symrv.trim")
    vehicles = lazy_import("symrv.vehicles")
    summary = lazy_import("symrv.vehicles.summary")

#: What marks the source checkout the report is built in, relative to its root.
_CHECKOUT_MARKS = ("pyproject.toml", "derivations/__main__.py")


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``cache``, ``vehicles``, ``derive`` and ``report`` commands.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser; these four take no vehicle.
    """
    p = add_command(
        sub,
        "cache",
        cmd_cache,
        "show, fill or clear the cache of derived and compiled artefacts",
        description=(
            "The persistent cache of derived equations and compiled functions "
            "(directory: $SYMRV_CACHE_DIR, else the user cache directory). 'info' shows it, "
            "'build' derives and compiles what the commands need, 'clear' removes symrv's "
            "files from it."
        ),
        epilog="example: symrv cache build",
    )
    p.add_argument("action", choices=("info", "build", "clear"))
    json_option(p)

    p = add_command(
        sub,
        "vehicles",
        cmd_vehicles,
        "list the vehicle catalogue, or summarise one vehicle",
        description=(
            "List the catalogue vehicles; with NAME (a catalogue name or a vehicle file), "
            "print its mass properties, geometry, derived quantities, aerodynamic "
            "coefficients and asymmetries."
        ),
        epilog="examples: symrv vehicles; symrv vehicles rvrtv; symrv vehicles my.toml --json",
    )
    p.add_argument("name", nargs="?", metavar="NAME", help="a catalogue name or a vehicle file")
    json_option(p)

    p = add_command(
        sub,
        "derive",
        cmd_derive,
        "derive the reduced equations",
        description="Derive every reduced equation from the symbolic model.",
        epilog="examples: symrv derive --latex derivations.tex; symrv derive --pdf derivations.pdf",
    )
    p.add_argument("--latex", metavar="FILE", help="write a LaTeX document of the equations")
    p.add_argument(
        "--pdf",
        metavar="FILE",
        help="compile the LaTeX document to FILE (needs pdflatex or lualatex on PATH)",
    )
    p.add_argument(
        "--engine",
        choices=("pdflatex", "lualatex"),
        help="TeX engine for --pdf (default: the first found, in this order)",
    )
    json_option(p)

    p = add_command(
        sub,
        "report",
        cmd_report,
        "regenerate the reports directory",
        description=(
            "Regenerate reports/ from scratch. The directory is built beside --out and "
            "swapped in at the end (an interrupted run leaves the previous report). --out "
            "must be absent, an empty directory or a previous report (marked by its "
            ".symrv-report file, or a report of an older symrv: a README.md starting with "
            "the index heading and an errata.md), and a previous report must hold only its "
            "own files: nothing else is ever deleted. A directory with other files, a file, "
            "a symbolic link, the working directory or one of its ancestors ('.'), the home "
            "directory and / are refused before any work (exit status 2)."
        ),
        epilog="example: symrv report --out reports",
    )
    p.add_argument(
        "--out",
        default="reports",
        metavar="DIR",
        help="output directory: absent, empty or a previous report (default reports)",
    )
    json_option(p)


def cmd_vehicles(args: argparse.Namespace) -> int:
    """``symrv vehicles [NAME]``: list the vehicle catalogue, or summarise one vehicle.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``name`` (or ``None``) and ``json``.

    Returns
    -------
    int
        Exit status 0 (an unknown name or a bad file raises :class:`ValueError`).
    """
    if args.name is not None:
        return _vehicle_summary(args.name, args.json)
    rows = []
    for name in vehicles.names():
        v = symrv.load_vehicle(name)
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


def _vehicle_summary(name: str, as_json: bool) -> int:
    vehicle = symrv.load_vehicle(name)
    source = None
    if name in vehicles.names():
        first = vehicles.path(name).read_text(encoding="utf-8").splitlines()[0]
        source = first.lstrip("# ").strip() or None
    if as_json:
        doc = {
            "name": vehicle.name,
            "source": source,
            "vehicle": vehicle.to_dict(),
            "asymmetries": summary.asymmetries(vehicle),
        }
        print(json.dumps(doc, indent=2))
    else:
        print(summary.summary(vehicle, source))
    return 0


def cmd_derive(args: argparse.Namespace) -> int:
    """``symrv derive``: derive every reduced equation; print it, write LaTeX or a PDF.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``latex`` and ``pdf`` (files or
        ``None``), ``engine`` and ``json``.

    Returns
    -------
    int
        Exit status 0, or 1 when the TeX engine is missing or stops on an error
        (an unwritable ``--latex`` or ``--pdf`` raises :class:`ValueError`).
    """
    output_path(args.latex, "--latex")
    output_path(args.pdf, "--pdf")
    sections = latex.derived_equations()
    text = latex.document(sections) if (args.latex or args.pdf) else ""
    if args.latex:
        io.atomic_write_text(args.latex, text)
    if args.pdf:
        with tempfile.TemporaryDirectory(prefix="symrv-derive-") as work:
            tex = Path(work) / "derivations.tex"
            tex.write_text(text, encoding="utf-8")
            try:
                build = pdf.compile_pdf(tex, args.pdf, engine=args.engine)
            except pdf.LatexError as exc:
                print(f"symrv derive: error: {exc}", file=sys.stderr)
                return EXIT_FAILED
        for width in build.overfull:
            print(f"symrv derive: warning: a line of {args.pdf} is {width:g} pt too wide")
    if args.json:
        doc = {
            title: {
                eq.key: {"source": eq.source, "latex": latex.expression_latex(eq.rhs)} for eq in eqs
            }
            for title, eqs in sections
        }
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif not (args.latex or args.pdf):
        for title, eqs in sections:
            print(f"## {title}")
            for eq in eqs:
                print(f"{eq.key} ({eq.source}): {eq.rhs}")
    else:
        count = sum(len(eqs) for _, eqs in sections)
        written = " and ".join(f for f in (args.latex, args.pdf) if f)
        print(f"wrote {count} derived equations to {written}")
    return 0


def _checkout() -> Path:
    """The source checkout the ``symrv`` package is in (its derivation scripts beside it)."""
    root = Path(symrv.__file__).resolve().parents[1]
    missing = [mark for mark in _CHECKOUT_MARKS if not (root / mark).is_file()]
    if missing:
        raise ValueError(
            "the report is built by the derivation scripts of the source repository "
            "(derivations/, run as python -m derivations from its root), which an installed "
            f"symrv does not include: no {missing[0]} next to the symrv package in {root}; "
            "run symrv report in a source checkout (pip install -e .)"
        )
    return root


def cmd_report(args: argparse.Namespace) -> int:
    """``symrv report``: regenerate the report directory (in a source checkout).

    ``--out`` is checked here first, in the caller's working directory, before any
    work; then ``python -m derivations`` builds the report from the repository root
    (its progress on standard error) and the files are read from the new report's
    marker.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``out`` and ``json``, and the global
        ``progress`` and ``quiet``, passed on to the build.

    Returns
    -------
    int
        Exit status: 0, or that of the build, which has printed its reason (bad input
        raises :class:`ValueError`).
    """
    root = _checkout()
    out = report.check_out(Path(args.out))
    command = [sys.executable, "-m", "derivations", "--out", str(out)]
    command += ["--progress"] if args.progress else ["--quiet"] if args.quiet else []
    env = {k: v for k, v in os.environ.items() if k != "PYTHONSAFEPATH"}  # the root on sys.path
    build = subprocess.Popen(command, cwd=root, env=env)
    try:
        status = build.wait()
    except KeyboardInterrupt:  # a terminal's Ctrl-C reaches the build too: it cleans up
        try:
            status = build.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            build.send_signal(signal.SIGINT)
            status = build.wait()
        if status == 0:
            raise
        return EXIT_INTERRUPTED
    if status != 0:
        return status if status > 0 else 128 - status  # the build printed why
    written = report.report_files(out)
    if args.json:
        print(json.dumps({"out": str(args.out), "files": [str(p) for p in written]}, indent=2))
    else:
        print(f"wrote {len(written)} files to {args.out}")
    return 0


def _warm_up() -> list[tuple[str, Any]]:
    """What ``symrv cache build`` derives: the artefacts of every command's default path."""

    def linear_models() -> None:
        cond = model.FlightCondition(6000.0, 0.02, 18.85)
        for name in vehicles.names():
            vehicle = symrv.load_vehicle(name)
            linear.linear_model(vehicle, cond)
            with contextlib.suppress(ValueError):  # statically unstable catalogue entries
                stability.modes.epicyclic_modes(vehicle, cond, method="approx")
                stability.modes.critical_frequencies(vehicle, cond)

    def trim_and_roll() -> None:
        cond = model.FlightCondition(6000.0, 0.02, 18.85)
        vehicle = symrv.load_vehicle("rvrtv").replace(aero__Cm0=0.001, Jxy=0.01)
        trim.trim_angle(vehicle, cond)
        trim.trim_ratios(vehicle, cond)
        roll.roll_acceleration(vehicle, cond)

    def flight_models() -> None:
        vehicle = symrv.load_vehicle("rvrtv")
        start = simulate.InitialState(
            altitude=54864.0, velocity=6583.7, flight_path_angle=-0.36, alpha=0.1, p=18.85
        )
        for mode in ("full", "straight"):
            simulate.six_dof(vehicle, start, 0.01, mode=mode)

    def derivations() -> None:
        latex.derived_equations()

    return [
        ("the linear models, modes and critical roll rates", linear_models),
        ("the trim and roll torque", trim_and_roll),
        ("the simulator's flight models", flight_models),
        ("every exported derivation", derivations),
    ]


def cmd_cache(args: argparse.Namespace) -> int:
    """``symrv cache``: show, fill or clear the cache of derived and compiled artefacts.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``action`` (``info``, ``build`` or
        ``clear``) and ``json``.

    Returns
    -------
    int
        Exit status 0, also for a cache that cannot be used (shown with the reason).
    """
    if args.action == "clear":
        removed = cache.clear()
        if args.json:
            print(json.dumps({"removed": removed, "directory": str(cache.cache_dir())}))
        else:
            print(f"removed {removed} file(s) from {cache.cache_dir()}")
        return 0
    if args.action == "build":
        for what, build in _warm_up():
            start = time.perf_counter()
            print(f"{what} …", end="", flush=True, file=sys.stderr)
            build()
            print(f" {time.perf_counter() - start:.1f} s", file=sys.stderr)
    state = cache.info()
    if args.json:
        print(
            json.dumps(
                {
                    "directory": str(state.directory),
                    "usable": state.usable,
                    "reason": state.reason,
                    "derivations": state.derivations,
                    "libraries": state.libraries,
                    "bytes": state.size,
                }
            )
        )
    else:
        print(state)
    return 0
