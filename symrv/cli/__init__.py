"""The ``symrv`` command line.

Every computing command takes a vehicle name (``symrv vehicles``) or a TOML
file, prints a readable table or, with ``--json``, one JSON document, and
exits with status 2 and a one-line reason on bad input, 1 when the
computation fails (an integrator failure) and 130 when interrupted. Output
paths are checked before any work starts. Quantities are SI
numbers or ``"number unit"`` strings.

Examples
--------
::

    symrv vehicles                 # list the catalogue
    symrv derive --latex eqs.tex   # derive every equation and write LaTeX
    symrv report --out reports     # regenerate reports/
    symrv stability rvrtv --altitude "30 km" --velocity "21600 ft/s" --roll-rate 18.85
    symrv trim thesis_table1 --altitude "30 km" --velocity 6583.7 --roll-rate "3 rad/s"
    symrv map rvrtv --x altitude --y roll-rate --criterion static --json
    symrv map - --x lambda_p --y G --criterion static_ratio --plot static.png
    symrv simulate rvrtv --altitude "180000 ft" --velocity "21600 ft/s" \
        --gamma "-20.6 deg" --alpha "10 deg" --roll-rate 18.85 --plot run.png
    symrv montecarlo study.toml --out study-results   # dispersion study, resumable
    symrv bench --list             # the repository's benchmarks (symrv bench maps runs one)
    symrv cache info               # where derived and compiled artefacts are kept
    symrv cache build              # derive and compile what the commands need, once

The first run of a command derives the equations it needs from the symbolic
model and compiles them (seconds to a minute); the results are kept in a
persistent cache (:mod:`symrv.cache`, ``$SYMRV_CACHE_DIR``), so later runs
start at once. While deriving, a command prints its stages to standard
error when that is a terminal (``--progress`` always, ``--quiet`` never).

``symrv report`` and ``symrv bench`` run the derivation scripts and the
benchmarks of the source repository (a checkout, next to the ``symrv``
package); the environment variable ``SYMRV_BENCHMARKS`` names another
benchmarks directory.

One module per command group, each with its options (``add_commands``) and its
code: :mod:`symrv.cli.analysis` (``stability``, ``trim``),
:mod:`symrv.cli.simulation` (``simulate``), :mod:`symrv.cli.dispersion`
(``montecarlo``), :mod:`symrv.cli.mapping` (``map``), :mod:`symrv.cli.project`
(``vehicles``, ``derive``, ``report``, ``cache``), :mod:`symrv.cli.bench`
(``bench``); what they share (exit statuses, quantities, output paths, the
flight condition) is :mod:`symrv.cli.common`. Every stage a command computes
with is imported when the command first uses it, so that ``symrv --help`` and
the start of a command stay light.
"""

from __future__ import annotations

__all__ = [
    "EXIT_BAD_INPUT",
    "EXIT_FAILED",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "build_parser",
    "main",
]

import argparse
import sys
import warnings
from collections.abc import Sequence
from typing import TYPE_CHECKING

import symrv
from symrv._lazy import lazy_import
from symrv.cli import analysis, bench, dispersion, mapping, project, simulation
from symrv.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    EXIT_OK,
    Formatter,
    show_progress,
    show_warning,
)

if TYPE_CHECKING:
    from symrv import simulate
else:
    simulate = lazy_import("symrv.simulate")


def build_parser() -> argparse.ArgumentParser:
    """The ``symrv`` parser: the global options and every command's.

    Returns
    -------
    argparse.ArgumentParser
        Each command sets ``func``, the function that runs it.

    Examples
    --------
    >>> argv = ["trim", "rvrtv", "--velocity", "6000", "--roll-rate", "3"]
    >>> args = build_parser().parse_args(argv)
    >>> args.command, args.func.__name__
    ('trim', 'cmd_trim')
    """
    parser = argparse.ArgumentParser(
        prog="symrv",
        description="Angular motion of rolling ballistic re-entry vehicles.",
        epilog="Run 'symrv COMMAND --help' for the options of a command.",
        formatter_class=Formatter,
    )
    parser.add_argument(
        "--version",
        action="version",
        version=f"symrv {symrv.__version__}",
        help="print the version",
    )
    shown = parser.add_mutually_exclusive_group()
    shown.add_argument(
        "--progress",
        action="store_true",
        help="print the derivation stages of a first run to stderr",
    )
    shown.add_argument("--quiet", action="store_true", help="print no derivation stages")
    sub = parser.add_subparsers(dest="command", required=True)

    for group in (project, simulation, dispersion, analysis, mapping, bench):
        group.add_commands(sub)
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
        Exit status: 0 on success, 1 when the computation failed (an
        integrator failure, with the time and state), 2 on bad input (one
        line naming the file, option or value), 130 when interrupted.

    Examples
    --------
    >>> main(["vehicles"])  # doctest: +ELLIPSIS
    name                      mass [kg]      d [m]    Ix/Iy
    ...
    0
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    show_progress(args)
    with warnings.catch_warnings():
        warnings.showwarning = show_warning
        try:
            return int(args.func(args))
        except (ValueError, OSError) as exc:
            print(f"symrv {args.command}: error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except KeyboardInterrupt:
            print(f"symrv {args.command}: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        except RuntimeError as exc:
            if not isinstance(exc, simulate.IntegrationError):
                raise
            print(f"symrv {args.command}: integration failed: {exc}", file=sys.stderr)
            return EXIT_FAILED
