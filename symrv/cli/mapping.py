"""``symrv map``: a stability criterion over two parameters, with its traced boundary.

The maps themselves are :func:`symrv.maps.stability_map`; here the command reads
the ranges and fixed values (SI numbers, or ``"number unit"`` strings for
dimensional parameters) and prints or plots the map.

Examples
--------
::

    symrv map rvrtv --x altitude --y roll-rate --criterion static --json
    symrv map - --x lambda_p --y G --criterion static_ratio --plot static.png
"""

from __future__ import annotations

__all__ = ["add_commands", "cmd_map"]

import argparse
import json
import math
from typing import TYPE_CHECKING, Any

from symrv._lazy import lazy_import
from symrv.cli.common import (
    ATMOSPHERES,
    add_command,
    json_option,
    one_of,
    output_path,
    plot_options,
    quantity,
)

if TYPE_CHECKING:
    from symrv import maps, plotting
else:
    maps = lazy_import("symrv.maps")
    plotting = lazy_import("symrv.plotting")

#: Criteria of ``symrv map`` for the help text (:func:`symrv.maps.criteria`, not imported
#: here to keep the start-up light; tests check that the two agree).
_MAP_CRITERIA = (
    "static",
    "c",
    "theta1",
    "psi1",
    "hurwitz",
    "max_real_eig",
    "roll_torque",
    "lock_in",
    "static_ratio",
    "trim_magnification",
    "ball_N2",
    "roll_amplification",
)


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``map`` command.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser; ``map`` takes a vehicle (or none), two parameters,
        a criterion and its grid.
    """
    p = add_command(
        sub,
        "map",
        cmd_map,
        "stability map of a criterion over two parameters, with traced boundaries",
        description=(
            "Evaluate a stability criterion over a grid of two named parameters and trace "
            "its boundary (symrv.maps.stability_map). Criteria: "
            + ", ".join(_MAP_CRITERIA)
            + ". Vehicle criteria take the flight condition (altitude or density, velocity, "
            "roll-rate) and any vehicle field (Cm_alpha, Ix, ...) as parameters; the ratio "
            "criteria (static_ratio, trim_magnification, ball_N2, roll_amplification) take "
            "their dimensionless parameters and no vehicle ('-', e.g. symrv map - --x lambda_p "
            "--y G --criterion static_ratio). Default ranges: altitude "
            "0-60 km, roll rate 0-40 rad/s; parameters neither mapped nor fixed take 30 km, "
            "6583.7 m/s, 18.85 rad/s. Ranges and fixed values are SI numbers, or 'number "
            "unit' strings for dimensional parameters."
        ),
        epilog=(
            "example: symrv map rvrtv --x altitude --y roll-rate --criterion static "
            '--y-range 0 "60 rad/s" --fixed velocity="21600 ft/s" --plot map.png'
        ),
    )
    p.add_argument("vehicle", help="catalogue name, TOML file, or '-' for ratio criteria")
    p.add_argument("--x", required=True, metavar="NAME", help="parameter of the x axis")
    p.add_argument("--y", required=True, metavar="NAME", help="parameter of the y axis")
    p.add_argument(
        "--criterion",
        required=True,
        metavar="NAME",
        help="criterion (" + ", ".join(_MAP_CRITERIA) + ")",
    )
    p.add_argument(
        "--x-range", nargs=2, metavar=("LO", "HI"), help="x range (default: the parameter's)"
    )
    p.add_argument(
        "--y-range", nargs=2, metavar=("LO", "HI"), help="y range (default: the parameter's)"
    )
    p.add_argument("--n", type=int, metavar="N", help="grid points per axis (default 201)")
    p.add_argument(
        "--fixed",
        action="append",
        metavar="NAME=VALUE",
        help="value of a parameter not mapped (repeatable)",
    )
    p.add_argument("--level", type=float, help="boundary level (default the criterion's)")
    p.add_argument("--atmosphere", **one_of(ATMOSPHERES, "atmosphere model for the altitude"))
    plot_options(p, "the map", units=True)
    json_option(p)


#: Unit of a map parameter (symrv.maps.parameters) → kind of symrv.config.parse_quantity.
_UNIT_KINDS = {
    "m": "length",
    "m/s": "speed",
    "rad/s": "angular_rate",
    "kg/m³": "density",
    "kg": "mass",
    "kg·m²": "inertia",
    "m²": "area",
    "": "coefficient",
}


def _map_value(text: str, name: str, units: dict[str, str], option: str) -> float:
    """A map range or fixed value in SI: a plain number, or a unit string for a known name."""
    try:
        value = float(text)
    except ValueError:
        pass
    else:
        if not math.isfinite(value):
            raise ValueError(f"{option} {text!r}: expected a finite number")
        return value
    key = name.strip().replace("-", "_").lower()
    canonical = next((n for n in units if n.lower() == key), None)
    if canonical is None:
        raise ValueError(
            f"{option} {text!r}: a value with a unit needs a known parameter name, got "
            f"{name!r}; valid parameters: {', '.join(units)}"
        )
    kind = _UNIT_KINDS.get(units[canonical], "coefficient")
    return quantity(text, kind, option)


def cmd_map(args: argparse.Namespace) -> int:
    """``symrv map``: a stability map of a criterion over two parameters, with its boundaries.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``vehicle``, the axes ``x`` and ``y`` with
        their ranges, ``criterion``, ``n``, ``fixed``, ``level``, ``atmosphere``, ``plot``
        and ``json``.

    Returns
    -------
    int
        Exit status 0 (an unknown criterion or parameter, or a bad range or value, raises
        :class:`ValueError`).
    """
    output_path(args.plot, "--plot")
    units = maps.parameters(args.criterion)  # an unknown criterion: ValueError listing them
    vehicle = None if args.vehicle.strip().lower() in ("-", "none") else args.vehicle
    ranges: list[tuple[float, float] | None] = []
    for option, name, rng in (
        ("--x-range", args.x, args.x_range),
        ("--y-range", args.y, args.y_range),
    ):
        if rng is None:
            ranges.append(None)
            continue
        lo, hi = (_map_value(t, name, units, option) for t in rng)
        if not lo < hi:
            raise ValueError(
                f"{option} {rng[0]!r} {rng[1]!r}: expected LO < HI, got {lo:g} to {hi:g} "
                "(SI): an empty or inverted range"
            )
        ranges.append((lo, hi))
    fixed = {}
    for item in args.fixed or ():
        name, sep, text = item.partition("=")
        if not sep or not name.strip() or not text.strip():
            raise ValueError(f"--fixed {item!r}: expected NAME=VALUE, e.g. velocity=6583.7")
        fixed[name.strip()] = _map_value(text.strip(), name, units, f"--fixed {name.strip()}")
    kwargs: dict[str, Any] = {"fixed": fixed, "atmosphere": args.atmosphere}
    if args.n is not None:
        kwargs["n"] = args.n
    if args.level is not None:
        kwargs["level"] = args.level
    m = maps.stability_map(vehicle, args.criterion, args.x, args.y, ranges[0], ranges[1], **kwargs)
    if args.plot:
        plotting.save(m.plot(units=args.units), args.plot, dpi=args.dpi)
    doc = m.to_dict()
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    who = doc["vehicle"] or "ratio parameters"
    print(f"{who}: criterion {doc['criterion']}: {doc['description']}")
    for axis in ("x", "y"):
        a = doc[axis]
        unit = f" {a['unit']}" if a["unit"] else ""
        print(f"  {axis}: {a['name']} from {a['lo']:.6g} to {a['hi']:.6g}{unit} ({a['n']} points)")
    if doc["fixed"]:
        print(
            "  fixed: "
            + ", ".join(
                f"{k} = {v:.6g} {units.get(k, '')}".rstrip() for k, v in doc["fixed"].items()
            )
        )
    fr = doc["fractions"]
    print(
        f"  region {doc['region']}: {100 * fr['region']:.4g} % of the grid; outside "
        f"{100 * fr['outside']:.4g} %; undefined {100 * fr['undefined']:.4g} %"
    )
    curves = doc["boundaries"]
    print(
        f"  boundary {doc['criterion']} = {doc['level']:g}: {len(curves)} curve(s) traced "
        f"(tolerance {doc['tolerance']:g} of the box)"
    )
    for j, c in enumerate(curves, 1):
        pts = c["points"]
        shape = "closed" if c["closed"] else f"open, ends {c['ends'][0]}/{c['ends'][1]}"
        where = (
            f" from ({pts[0][0]:.6g}, {pts[0][1]:.6g}) to ({pts[-1][0]:.6g}, {pts[-1][1]:.6g})"
            if pts
            else ""
        )
        print(f"    {j}: {len(pts)} points, {shape}{where}")
    if args.plot:
        print(f"  wrote plot to {args.plot}")
    return 0
