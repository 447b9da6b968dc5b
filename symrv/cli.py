"""The ``symrv`` command line.

Examples
--------
::

    symrv vehicles                 # list the catalogue
    symrv derive --latex eqs.tex   # derive every equation and write LaTeX
    symrv report --out reports     # regenerate reports/
"""

from __future__ import annotations

import argparse
import json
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
