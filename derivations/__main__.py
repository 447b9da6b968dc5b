"""Build the report: ``python -m derivations [--out DIR]``, run from the repository root.

This is what ``symrv report`` runs in a source checkout (and ``make report``):
:func:`symrv.report.build_report` runs the scripts of :data:`derivations.DERIVATIONS`
into a fresh report directory and swaps it in. Run from the repository root,
Python finds this package and the oracles of ``tests/oracles/`` there; the
installed ``symrv`` package imports neither. Progress goes to standard error,
one line per script; the exit statuses are those of ``symrv`` (2: a directory
the report may not write, one line naming it; 130: interrupted).
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path

from derivations import DERIVATIONS
from symrv.cli.common import EXIT_BAD_INPUT, EXIT_INTERRUPTED, show_progress, show_warning
from symrv.report import build_report


def main(argv: Sequence[str] | None = None) -> int:
    """Build the report; return the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m derivations",
        description="Regenerate the report directory from the derivation scripts.",
    )
    parser.add_argument(
        "--out",
        default="reports",
        metavar="DIR",
        help="output directory: absent, empty or a previous report (default reports)",
    )
    shown = parser.add_mutually_exclusive_group()
    shown.add_argument(
        "--progress", action="store_true", help="also print the derivation stages of the cache"
    )
    shown.add_argument("--quiet", action="store_true", help="print no derivation stages")
    args = parser.parse_args(argv)
    show_progress(args)
    with warnings.catch_warnings():
        warnings.showwarning = show_warning
        try:
            build_report(Path(args.out), DERIVATIONS)
        except (ValueError, OSError) as exc:
            print(f"symrv report: error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except KeyboardInterrupt:
            print("symrv report: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
    return 0


if __name__ == "__main__":
    sys.exit(main())
