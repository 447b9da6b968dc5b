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

``symrv bench`` looks for ``benchmarks/`` next to the ``symrv`` package (a
source checkout); the environment variable ``SYMRV_BENCHMARKS`` names
another directory.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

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

    _output_path(args.latex, "--latex")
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


def _output_path(path: str | None, option: str) -> None:
    """Check before any work that ``path`` can be written (its directory exists and takes a file).

    Raises
    ------
    ValueError
        Naming the option and the path, with the reason.
    """
    if not path:
        return
    import tempfile

    dest = Path(path)
    if dest.is_dir():
        raise ValueError(f"{option} {path}: is a directory; expected a file name")
    parent = dest.parent if str(dest.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option} {path}: the directory {parent} does not exist")
    try:  # the only reliable test (permissions, read-only or virtual file systems, root)
        with tempfile.NamedTemporaryFile(dir=parent, prefix=".symrv-probe-"):
            pass
    except OSError as exc:
        raise ValueError(
            f"{option} {path}: cannot write in {parent} ({exc.strerror or exc})"
        ) from None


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

    _output_path(args.csv, "--csv")
    _output_path(args.plot, "--plot")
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
    """Run a study; exit 0, 1 when every sample failed, 130 when interrupted (2: bad input)."""
    from symrv.montecarlo import (
        MonteCarloFailedError,
        MonteCarloInterrupted,
        run_montecarlo,
    )

    try:
        result = run_montecarlo(
            args.config,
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


_ATMOSPHERES = ("us1976", "exponential")


def _condition(args: argparse.Namespace) -> tuple[Any, dict[str, Any]]:
    """The frozen flight condition of ``--altitude/--velocity/--roll-rate/--atmosphere``."""
    from symrv.model import FlightCondition

    velocity = _quantity(args.velocity, "speed", "--velocity")
    roll_rate = _quantity(args.roll_rate, "angular_rate", "--roll-rate")
    altitude = None if args.altitude is None else _quantity(args.altitude, "length", "--altitude")
    if args.atmosphere in _ATMOSPHERES:
        if altitude is None:
            raise ValueError(
                f"--altitude is required with --atmosphere {args.atmosphere} "
                "(or give a constant density as --atmosphere)"
            )
        condition = FlightCondition.from_altitude(
            altitude, velocity, roll_rate, atmosphere=args.atmosphere
        )
        atmosphere = args.atmosphere
    else:
        density = _quantity(args.atmosphere, "density", "--atmosphere")
        condition = FlightCondition(velocity=velocity, density=density, roll_rate=roll_rate)
        atmosphere = "constant density"
    info = {
        "altitude": altitude,
        "atmosphere": atmosphere,
        "density": condition.density,
        "velocity": condition.velocity,
        "roll_rate": condition.roll_rate,
        "dynamic_pressure": condition.dynamic_pressure,
    }
    return condition, info


def _condition_line(name: str, info: dict[str, Any]) -> str:
    where = "" if info["altitude"] is None else f"h = {info['altitude'] / 1000:.6g} km, "
    return (
        f"{name} at {where}ρ = {info['density']:.6g} kg/m³ ({info['atmosphere']}), "
        f"V = {info['velocity']:.6g} m/s, p = {info['roll_rate']:.6g} rad/s, "
        f"q' = {info['dynamic_pressure']:.6g} Pa"
    )


def _number(x: Any) -> float | str:
    """A Routh entry as a float, or its text when it holds an ε symbol."""
    try:
        return float(x)
    except (TypeError, ValueError):
        return str(x)


def _fmt_complex(z: complex) -> str:
    sign = "-" if z.imag < 0 else "+"
    return f"{z.real:.6g} {sign} {abs(z.imag):.6g}i"


def _cmd_stability(args: argparse.Namespace) -> int:
    import numpy as np

    from symrv import load_vehicle
    from symrv.linear import linear_model
    from symrv.stability import (
        epicyclic_modes,
        hurwitz_conditions,
        is_stable,
        quartic_roots,
        routh_array,
    )
    from symrv.stability.modes import critical_frequencies

    vehicle = load_vehicle(args.vehicle)
    condition, info = _condition(args)
    quartic = [float(a) for a in linear_model(vehicle, condition).charpoly()]
    roots = np.asarray(quartic_roots(quartic), dtype=complex)
    roots = roots[np.lexsort((roots.imag, roots.real))]
    routh = routh_array(quartic)
    stable = bool(is_stable(quartic))
    modes: dict[str, Any]
    try:
        m = epicyclic_modes(vehicle, condition, method=args.method)
        modes = {
            "method": m.method,
            "lambda_f": m.lambda_f,
            "omega_f": m.omega_f,
            "lambda_s": m.lambda_s,
            "omega_s": m.omega_s,
        }
    except ValueError as exc:
        modes = {"error": str(exc)}
    critical: dict[str, Any]
    try:
        cf = critical_frequencies(vehicle, condition)
        critical = {
            "p_crp": cf.p_crp,
            "p_cry": cf.p_cry,
            "G": cf.G,
            "lambda_p": cf.lambda_p,
            "lambda_y": cf.lambda_y,
            "mu_p": cf.mu_p,
            "mu_y": cf.mu_y,
        }
    except ValueError as exc:
        critical = {"error": str(exc)}
    first = [_number(e) for e in routh.first_column]
    doc = {
        "vehicle": vehicle.name or str(args.vehicle),
        "condition": info,
        "quartic": quartic,
        "roots": [{"re": float(z.real), "im": float(z.imag)} for z in roots],
        "routh": {
            "first_column": first,
            "sign_changes": routh.sign_changes,
            "rhp_roots": routh.rhp_roots,
            "imaginary_axis_roots": routh.imaginary_axis_roots,
            "special_cases": routh.special_cases,
        },
        "hurwitz": [float(h) for h in hurwitz_conditions(quartic)],
        "stable": stable,
        "modes": modes,
        "critical": critical,
    }
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    print(_condition_line(doc["vehicle"], info))
    print("characteristic quartic m⁴ + c m³ + f m² + k m + ℓ (seed 004 Eq. 7):")
    print("  " + "  ".join(f"{n} = {a:.10g}" for n, a in zip("cfkℓ", quartic[1:], strict=True)))
    print("roots:")
    for j, z in enumerate(roots, 1):
        print(f"  m{j} = {_fmt_complex(z)} 1/s")
    column = ", ".join(f"{e:.6g}" if isinstance(e, float) else e for e in first)
    print(f"Routh first column (m⁴ … m⁰): {column}")
    if stable:
        print("  stable: no sign change, every root in Re m < 0")
    else:
        print(
            f"  UNSTABLE: {routh.sign_changes} sign change(s); {routh.rhp_roots} root(s) in "
            f"Re m > 0, {routh.imaginary_axis_roots} on the imaginary axis"
        )
    if "error" in modes:
        print(f"epicyclic modes: not available ({modes['error']})")
    else:
        print(
            f"epicyclic modes ({modes['method']}): fast λ_f = {modes['lambda_f']:.6g} 1/s, "
            f"ω_f = {modes['omega_f']:.6g} rad/s; slow λ_s = {modes['lambda_s']:.6g} 1/s, "
            f"ω_s = {modes['omega_s']:.6g} rad/s"
        )
    if "error" in critical:
        print(f"critical roll rates: not available ({critical['error']})")
    else:
        print(
            f"critical roll rates: p_crp = {critical['p_crp']:.6g} rad/s, "
            f"p_cry = {critical['p_cry']:.6g} rad/s, G = {critical['G']:.6g}"
        )
        print(
            f"  λ_p = p/p_crp = {critical['lambda_p']:.6g}, λ_y = p/p_cry = "
            f"{critical['lambda_y']:.6g}; μ_p = {critical['mu_p']:.6g}, "
            f"μ_y = {critical['mu_y']:.6g}"
        )
    return 0


def _deg(x: float) -> float:
    """Radians to degrees, without a negative zero."""
    return math.degrees(x) + 0.0


def _cmd_trim(args: argparse.Namespace) -> int:
    from symrv import load_vehicle
    from symrv.roll import roll_acceleration
    from symrv.trim import trim_angle, trim_ratios

    vehicle = load_vehicle(args.vehicle)
    condition, info = _condition(args)
    try:
        xi = trim_angle(vehicle, condition)
    except ZeroDivisionError as exc:
        raise ValueError(str(exc)) from None
    size = abs(xi)
    # seed 001 Eq. 4: ξ_T = |ξ_T| (sin φ + i cos φ), φ the aerodynamic roll angle of the trim
    phi = math.atan2(xi.real, xi.imag) if size > 0 else None
    trim = {
        "beta_T": xi.real,
        "alpha_T": xi.imag,
        "magnitude": size,
        "beta_T_deg": _deg(xi.real),
        "alpha_T_deg": _deg(xi.imag),
        "magnitude_deg": _deg(size),
        "orientation_deg": None if phi is None else _deg(phi),
    }
    ratios: dict[str, Any]
    try:
        r = trim_ratios(vehicle, condition)
        den = complex(1.0 - r.lam**2, r.mu * r.lam)
        ratios = {
            "p_cr": r.p_cr,
            "lambda": r.lam,
            "mu": r.mu,
            "magnification": None if den == 0 else 1.0 / abs(den),  # None: unbounded
            "ref_aero": {"beta_TR": r.ref_aero.real, "alpha_TR": r.ref_aero.imag},
            "ref_inertia": {"delta_beta": r.ref_inertia.real, "delta_alpha": r.ref_inertia.imag},
        }
    except ValueError as exc:
        ratios = {"error": str(exc)}
    roll: dict[str, Any]
    try:
        roll = {"pdot": roll_acceleration(vehicle, condition)}
    except ValueError as exc:
        roll = {"error": str(exc)}
    doc = {
        "vehicle": vehicle.name or str(args.vehicle),
        "condition": info,
        "trim": trim,
        "ratios": ratios,
        "roll_acceleration": roll,
    }
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    print(_condition_line(doc["vehicle"], info))
    orient = "undefined (no trim)" if phi is None else f"{trim['orientation_deg']:.6g} deg"
    print(
        f"quasi-steady trim ξ_T = β_T + iα_T (seed 001 Eq. 2): α_T = {trim['alpha_T_deg']:.6g} "
        f"deg, β_T = {trim['beta_T_deg']:.6g} deg"
    )
    print(f"  |ξ_T| = {trim['magnitude_deg']:.6g} deg, orientation φ = {orient}")
    if "error" in ratios:
        print(f"trim ratios: not available ({ratios['error']})")
    else:
        print(
            f"trim ratios (seed 001 Eq. 5): p_cr = {ratios['p_cr']:.6g} rad/s, "
            f"λ = p/p_cr = {ratios['lambda']:.6g}, μ = {ratios['mu']:.6g}, "
            f"magnification 1/|1 − λ² + iμλ| = {ratios['magnification'] or math.inf:.6g}"
        )
        ra, ri = ratios["ref_aero"], ratios["ref_inertia"]
        print(
            f"  reference trims: α_TR = {_deg(ra['alpha_TR']):.6g} deg, β_TR = "
            f"{_deg(ra['beta_TR']):.6g} deg; δ_α = {_deg(ri['delta_alpha']):.6g} deg, "
            f"δ_β = {_deg(ri['delta_beta']):.6g} deg"
        )
    if "error" in roll:
        print(f"quasi-steady roll acceleration: not available ({roll['error']})")
    else:
        print(f"quasi-steady roll acceleration ṗ (seed 001 Eq. 6): {roll['pdot']:.6g} rad/s²")
    return 0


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
    return _quantity(text, kind, option)


def _cmd_map(args: argparse.Namespace) -> int:
    from symrv import maps

    _output_path(args.plot, "--plot")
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
        from symrv.plotting import save

        save(m.plot(), args.plot)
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


def _benchmarks_dir() -> Path:
    """The repository's ``benchmarks/`` (or ``$SYMRV_BENCHMARKS``), which the package lacks."""
    env = os.environ.get("SYMRV_BENCHMARKS")
    path = Path(env) if env else Path(__file__).resolve().parents[1] / "benchmarks"
    if not path.is_dir():
        origin = "SYMRV_BENCHMARKS" if env else "next to the symrv package"
        raise ValueError(
            f"no benchmarks directory at {path} ({origin}): the benchmarks ship with the "
            "source repository, not with the installed package; set SYMRV_BENCHMARKS to "
            "the repository's benchmarks/ directory"
        )
    if not path.name.isidentifier():
        raise ValueError(
            f"benchmarks directory {path}: its name must be a Python identifier "
            "(it is imported as a package)"
        )
    return path


def _benchmarks(root: Path) -> dict[str, tuple[Path, str]]:
    """``bench_*.py`` modules of ``root``: name → (file, first docstring line), not imported."""
    import ast

    out = {}
    for path in sorted(root.glob("bench_*.py")):
        try:
            doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""
        except SyntaxError as exc:
            raise ValueError(f"benchmark {path}: {exc}") from None
        out[path.stem] = (path, doc.strip().splitlines()[0] if doc.strip() else "")
    if not out:
        raise ValueError(f"no bench_*.py module in the benchmarks directory {root}")
    return out


def _cmd_bench(args: argparse.Namespace) -> int:
    root = _benchmarks_dir()
    found = _benchmarks(root)
    chosen = []
    for name in args.names:
        key = name.strip().removesuffix(".py")
        key = key if key in found else f"bench_{key}"
        if key not in found:
            raise ValueError(f"unknown benchmark {name!r}; valid benchmarks: {', '.join(found)}")
        chosen.append(key)
    chosen = chosen or list(found)
    if args.list:
        rows = [{"name": n, "path": str(found[n][0]), "summary": found[n][1]} for n in chosen]
        if args.json:
            print(json.dumps(rows, indent=2))
        else:
            width = max(len(n) for n in chosen)
            for r in rows:
                print(f"{r['name']:<{width}}  {r['summary']}")
        return 0
    if args.json:
        raise ValueError("--json needs --list (the benchmarks print their own reports)")
    import importlib

    if str(root.parent) not in sys.path:
        sys.path.insert(0, str(root.parent))
    if (root / "__main__.py").is_file():
        runner = importlib.import_module(f"{root.name}.__main__")
        if hasattr(runner, "run"):  # records each output in benchmarks/results/
            return int(runner.run(chosen))
    status = 0
    for name in chosen:
        print(f"== {name}", flush=True)
        module = importlib.import_module(f"{root.name}.{name}")
        result = module.main([]) if hasattr(module, "main") else 0
        status = status or int(result or 0)
    return status


class _Formatter(argparse.HelpFormatter):
    """Help text wrapped at spaces only: options like ``--roll-rate`` stay whole."""

    def _split_lines(self, text: str, width: int) -> list[str]:
        import textwrap

        text = self._whitespace_matcher.sub(" ", text).strip()
        return textwrap.wrap(text, width, break_on_hyphens=False, break_long_words=False)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return "\n".join(indent + line for line in self._split_lines(text, width - len(indent)))


def _warm_up() -> list[tuple[str, Any]]:
    """What ``symrv cache build`` derives: the artefacts of every command's default path."""
    from symrv import load_vehicle
    from symrv.model import FlightCondition
    from symrv.simulate import InitialState, six_dof
    from symrv.vehicles import names

    def linear() -> None:
        from symrv.linear import linear_model
        from symrv.stability.modes import critical_frequencies, epicyclic_modes

        cond = FlightCondition(6000.0, 0.02, 18.85)
        for name in names():
            vehicle = load_vehicle(name)
            linear_model(vehicle, cond)
            with contextlib.suppress(ValueError):  # statically unstable catalogue entries
                epicyclic_modes(vehicle, cond, method="approx")
                critical_frequencies(vehicle, cond)

    def trim() -> None:
        from symrv.roll import roll_acceleration
        from symrv.trim import trim_angle, trim_ratios

        cond = FlightCondition(6000.0, 0.02, 18.85)
        vehicle = load_vehicle("rvrtv").replace(aero__Cm0=0.001, Jxy=0.01)
        trim_angle(vehicle, cond)
        trim_ratios(vehicle, cond)
        roll_acceleration(vehicle, cond)

    def simulate() -> None:
        vehicle = load_vehicle("rvrtv")
        start = InitialState(
            altitude=54864.0, velocity=6583.7, flight_path_angle=-0.36, alpha=0.1, p=18.85
        )
        for mode in ("full", "straight"):
            six_dof(vehicle, start, 0.01, mode=mode)

    def derive() -> None:
        from symrv import latex

        latex.derived_equations()

    return [
        ("the linear models, modes and critical roll rates", linear),
        ("the trim and roll torque", trim),
        ("the simulator's flight models", simulate),
        ("every exported derivation", derive),
    ]


def _cmd_cache(args: argparse.Namespace) -> int:
    from symrv import cache

    if args.action == "clear":
        removed = cache.clear()
        if args.json:
            print(json.dumps({"removed": removed, "directory": str(cache.cache_dir())}))
        else:
            print(f"removed {removed} file(s) from {cache.cache_dir()}")
        return 0
    if args.action == "build":
        import time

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


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Print a warning as one ``symrv: warning: …`` line (no source line, no category path)."""
    print(f"symrv: warning: {message}", file=sys.stderr)


def _progress(args: argparse.Namespace) -> None:
    """Show the stages of a cold derivation on standard error (a terminal, or ``--progress``)."""
    import logging

    show = args.progress or (not args.quiet and sys.stderr.isatty())
    if not show:
        return
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("symrv: %(message)s"))
    log = logging.getLogger("symrv.cache")
    log.addHandler(handler)
    log.setLevel(logging.INFO)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="symrv",
        description="Angular motion of rolling ballistic re-entry vehicles.",
        epilog="Run 'symrv COMMAND --help' for the options of a command.",
        formatter_class=_Formatter,
    )
    shown = parser.add_mutually_exclusive_group()
    shown.add_argument(
        "--progress",
        action="store_true",
        help="print the derivation stages of a first run to stderr",
    )
    shown.add_argument("--quiet", action="store_true", help="print no derivation stages")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser(
        "cache",
        formatter_class=_Formatter,
        help="show, fill or clear the cache of derived and compiled artefacts",
        description=(
            "The persistent cache of derived equations and compiled functions "
            "(directory: $SYMRV_CACHE_DIR, else the user cache directory). 'info' shows it, "
            "'build' derives and compiles what the commands need, 'clear' removes symrv's "
            "files from it."
        ),
        epilog="example: symrv cache build",
    )
    p.add_argument("action", choices=("info", "build", "clear"))
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_cache)

    p = sub.add_parser(
        "vehicles",
        formatter_class=_Formatter,
        help="list the vehicle catalogue",
        description="List the catalogue vehicles.",
        epilog="example: symrv vehicles --json",
    )
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_vehicles)

    p = sub.add_parser(
        "derive",
        formatter_class=_Formatter,
        help="derive the reduced equations",
        description="Derive every reduced equation from the symbolic model.",
        epilog="example: symrv derive --latex derivations.tex",
    )
    p.add_argument("--latex", metavar="FILE", help="write a LaTeX document of the equations")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_derive)

    p = sub.add_parser(
        "report",
        formatter_class=_Formatter,
        help="regenerate the reports directory",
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
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_report)

    p = sub.add_parser(
        "simulate",
        formatter_class=_Formatter,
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
    p.add_argument(
        "--mode",
        default="full",
        choices=["full", "straight", "frozen"],
        help="trajectory mode (default full)",
    )
    p.add_argument(
        "--atmosphere",
        default="us1976",
        help="us1976 (default), exponential, or a constant density",
    )
    p.add_argument(
        "--earth",
        default="flat",
        choices=["flat", "spherical", "none"],
        help="gravity model of the full mode (default flat)",
    )
    p.add_argument(
        "--integrator",
        default="cvodes",
        choices=["cvodes", "idas", "rk", "collocation", "extrapolation"],
        help="integration method (default cvodes)",
    )
    p.add_argument("--rtol", type=float, default=1e-10, help="relative tolerance")
    p.add_argument("--atol", type=float, default=1e-10, help="absolute tolerance")
    p.add_argument("--n-out", type=int, default=1001, help="number of output times")
    p.add_argument("--csv", metavar="FILE", help="write the trajectory as CSV")
    p.add_argument("--plot", metavar="FILE", help="write a PNG plot of the trajectory")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_simulate)

    p = sub.add_parser(
        "montecarlo",
        formatter_class=_Formatter,
        help="run a dispersion study of roll lock-in",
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
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=_cmd_montecarlo)

    def condition_options(p: argparse.ArgumentParser) -> None:
        p.add_argument("vehicle", help="catalogue name (symrv vehicles) or TOML file")
        p.add_argument(
            "--altitude",
            help="altitude (m or e.g. '30 km', '98000 ft'); "
            "not needed with a constant-density --atmosphere",
        )
        p.add_argument("--velocity", required=True, help="speed (m/s or e.g. '21600 ft/s')")
        p.add_argument(
            "--roll-rate",
            required=True,
            help="roll rate p (rad/s or e.g. '3 revolution/s', '1080 deg/s')",
        )
        p.add_argument(
            "--atmosphere",
            default="us1976",
            metavar="MODEL|DENSITY",
            help="us1976 (default), exponential, or a constant density "
            "(kg/m³ or e.g. '0.0027 slug/ft**3')",
        )
        p.add_argument("--json", action="store_true", help="print one JSON document")

    p = sub.add_parser(
        "stability",
        formatter_class=_Formatter,
        help="characteristic quartic, roots, Routh verdict, modes at one condition",
        description=(
            "Linear pitch/yaw stability of a vehicle at one frozen flight condition: the "
            "characteristic quartic [1, c, f, k, ℓ] (seed 004 Eq. 7, symrv.linear), its roots, "
            "the Routh first column with the stable/unstable verdict (Eq. 39, "
            "symrv.stability), the epicyclic modes λ_f, ω_f, λ_s, ω_s (Eqs. 27-34) and the "
            "critical roll rates p_cr with λ = p/p_cr (Eqs. 12-18, symrv.stability.modes). "
            "Quantities are SI numbers or 'number unit' strings."
        ),
        epilog=(
            'example: symrv stability rvrtv --altitude "30 km" --velocity "21600 ft/s" '
            "--roll-rate 18.85 --json"
        ),
    )
    condition_options(p)
    p.add_argument(
        "--method",
        default="exact",
        choices=["exact", "approx"],
        help="epicyclic modes from the quartic's roots (default) or the seed's closed forms",
    )
    p.set_defaults(func=_cmd_stability)

    p = sub.add_parser(
        "trim",
        formatter_class=_Formatter,
        help="quasi-steady trim, trim ratios and roll acceleration at one condition",
        description=(
            "Quasi-steady trim ξ_T = β_T + iα_T of a vehicle at one frozen flight condition "
            "(seed 001 Eq. 2, symrv.trim.trim_angle): α_T, β_T, |ξ_T| in degrees and the "
            "orientation φ of ξ_T = |ξ_T|(sin φ + i cos φ); the trim ratios p_cr, λ = p/p_cr, "
            "μ and the magnification 1/|1 − λ² + iμλ| (Eq. 5, symmetric vehicles); the "
            "quasi-steady roll acceleration ṗ (Eq. 6, symrv.roll.roll_acceleration). "
            "Quantities are SI numbers or 'number unit' strings."
        ),
        epilog=(
            'example: symrv trim thesis_table1 --altitude "30 km" --velocity 6583.7 '
            '--roll-rate "3 revolution/s"'
        ),
    )
    condition_options(p)
    p.set_defaults(func=_cmd_trim)

    p = sub.add_parser(
        "map",
        formatter_class=_Formatter,
        help="stability map of a criterion over two parameters, with traced boundaries",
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
    p.add_argument(
        "--atmosphere",
        default="us1976",
        choices=list(_ATMOSPHERES),
        help="atmosphere model for the altitude (default us1976)",
    )
    p.add_argument("--plot", metavar="FILE", help="write a PNG of the map")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=_cmd_map)

    p = sub.add_parser(
        "bench",
        formatter_class=_Formatter,
        help="run the benchmarks of the source repository",
        description=(
            "Run the benchmark modules (benchmarks/bench_*.py of the source repository, next "
            "to the symrv package; $SYMRV_BENCHMARKS overrides the directory): all, or the "
            "named ones (bench_maps or maps). Each prints its times and ratios; they take "
            "minutes. Not available in an installation without the repository."
        ),
        epilog="example: symrv bench --list; symrv bench maps routh",
    )
    p.add_argument("names", nargs="*", metavar="NAME", help="benchmarks to run (default all)")
    p.add_argument("--list", action="store_true", help="list the benchmarks, do not run them")
    p.add_argument("--json", action="store_true", help="with --list: print one JSON document")
    p.set_defaults(func=_cmd_bench)
    return parser


#: Exit status: success.
EXIT_OK = 0
#: Exit status: the computation ran but failed (an integrator failure; every sample of a
#: study failed).
EXIT_FAILED = 1
#: Exit status: bad input (a file, an option, an output path), one line on stderr.
EXIT_BAD_INPUT = 2
#: Exit status: interrupted (Ctrl-C), as shells report SIGINT.
EXIT_INTERRUPTED = 130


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
    """
    parser = _parser()
    args = parser.parse_args(argv)
    _progress(args)
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        try:
            return int(args.func(args))
        except (ValueError, OSError) as exc:
            print(f"symrv {args.command}: error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except KeyboardInterrupt:
            print(f"symrv {args.command}: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        except RuntimeError as exc:
            from symrv.simulate import IntegrationError

            if not isinstance(exc, IntegrationError):
                raise
            print(f"symrv {args.command}: integration failed: {exc}", file=sys.stderr)
            return EXIT_FAILED


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
