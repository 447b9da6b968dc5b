"""``symrv stability`` and ``symrv trim``: linear analysis at one frozen flight condition.

``stability`` prints the characteristic quartic (seed 004 Eq. 7, :mod:`symrv.linear`),
its roots, the Routh verdict, the epicyclic modes and the critical roll rates
(:mod:`symrv.stability`); ``trim`` the quasi-steady trim, the trim ratios
(:mod:`symrv.trim`) and the roll acceleration (:mod:`symrv.roll`).

Examples
--------
::

    symrv stability rvrtv --altitude "30 km" --velocity "21600 ft/s" --roll-rate 18.85
    symrv trim thesis_table1 --altitude "30 km" --velocity 6583.7 --roll-rate "3 rad/s"
"""

from __future__ import annotations

__all__ = ["add_commands", "cmd_stability", "cmd_trim"]

import argparse
import json
import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import symrv
from symrv._lazy import lazy_import
from symrv.cli.common import add_command, condition, condition_line, condition_options

if TYPE_CHECKING:
    import numpy as np

    from symrv import linear, roll, stability, trim
else:
    np = lazy_import("numpy")
    linear = lazy_import("symrv.linear")
    roll = lazy_import("symrv.roll")
    stability = lazy_import("symrv.stability")
    trim = lazy_import("symrv.trim")


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``stability`` and ``trim`` commands.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser; both commands take a vehicle at one frozen
        flight condition (:func:`~symrv.cli.common.condition_options`).
    """
    p = add_command(
        sub,
        "stability",
        cmd_stability,
        "characteristic quartic, roots, Routh verdict, modes at one condition",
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

    p = add_command(
        sub,
        "trim",
        cmd_trim,
        "quasi-steady trim, trim ratios and roll acceleration at one condition",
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


def _number(x: Any) -> float | str:
    """A Routh entry as a float, or its text when it holds an ε symbol."""
    try:
        return float(x)
    except (TypeError, ValueError):
        return str(x)


def _finite_or_none(x: float) -> float | None:
    """A float for JSON: NaN (a quantity that does not apply) as null."""
    return float(x) if math.isfinite(x) else None


def _fmt_complex(z: complex) -> str:
    sign = "-" if z.imag < 0 else "+"
    return f"{z.real:.6g} {sign} {abs(z.imag):.6g}i"


def _fields(compute: Callable[[], Any], names: Sequence[str]) -> dict[str, Any]:
    """The attributes ``names`` of ``compute()``, or ``{"error": why}`` if it raises ValueError."""
    try:
        result = compute()
        return {name: getattr(result, name) for name in names}
    except ValueError as exc:
        return {"error": str(exc)}


def _json_or_heading(args: argparse.Namespace, doc: dict[str, Any]) -> bool:
    """Print ``doc`` as JSON with ``--json`` (True), else the line of its vehicle and condition."""
    if args.json:
        print(json.dumps(doc, indent=2))
        return True
    print(condition_line(doc["vehicle"], doc["condition"]))
    return False


def cmd_stability(args: argparse.Namespace) -> int:
    """``symrv stability``: quartic, roots, Routh verdict, modes and critical roll rates.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): those of
        :func:`~symrv.cli.common.condition_options` and ``method``.

    Returns
    -------
    int
        Exit status 0, for a stable vehicle or not: the verdict is printed (bad input raises
        :class:`ValueError`).
    """
    vehicle = symrv.load_vehicle(args.vehicle)
    flight, info = condition(args)
    quartic = [float(a) for a in linear.linear_model(vehicle, flight).charpoly()]
    roots = np.asarray(stability.quartic_roots(quartic), dtype=complex)
    roots = roots[np.lexsort((roots.imag, roots.real))]
    routh = stability.routh_array(quartic)
    stable = bool(stability.is_stable(quartic))
    modes = _fields(
        lambda: stability.epicyclic_modes(vehicle, flight, method=args.method),
        ("method", "lambda_f", "omega_f", "lambda_s", "omega_s"),
    )
    critical = _fields(
        lambda: stability.modes.critical_frequencies(vehicle, flight),
        ("p_crp", "p_cry", "G", "lambda_p", "lambda_y", "mu_p", "mu_y"),
    )
    first = [_number(e) for e in routh.first_column]
    damp = linear.damping(roots)
    doc = {
        "vehicle": vehicle.name or str(args.vehicle),
        "condition": info,
        "quartic": quartic,
        "roots": [
            {
                "re": float(z.real),
                "im": float(z.imag),
                "wn": float(wn),
                "zeta": _finite_or_none(zeta),
                "t_half": _finite_or_none(th),
                "t_double": _finite_or_none(td),
            }
            for z, wn, zeta, th, td in zip(
                roots, damp.wn, damp.zeta, damp.t_half, damp.t_double, strict=True
            )
        ],
        "routh": {
            "first_column": first,
            "sign_changes": routh.sign_changes,
            "rhp_roots": routh.rhp_roots,
            "imaginary_axis_roots": routh.imaginary_axis_roots,
            "special_cases": routh.special_cases,
        },
        "hurwitz": [float(h) for h in stability.hurwitz_conditions(quartic)],
        "stable": stable,
        "modes": modes,
        "critical": critical,
    }
    if _json_or_heading(args, doc):
        return 0
    print("characteristic quartic m⁴ + c m³ + f m² + k m + ℓ (seed 004 Eq. 7):")
    print("  " + "  ".join(f"{n} = {a:.10g}" for n, a in zip("cfkℓ", quartic[1:], strict=True)))
    print("roots, ω_n, ζ and the time to half (t½) or double (t×2) amplitude:")
    d = damp
    for j, z in enumerate(roots, 1):
        if d.roots[j - 1].real < 0:
            amplitude = f"t½ = {d.t_half[j - 1]:.4g} s"
        elif d.roots[j - 1].real > 0:
            amplitude = f"t×2 = {d.t_double[j - 1]:.4g} s"
        else:
            amplitude = "neutral"
        print(
            f"  m{j} = {_fmt_complex(z)} 1/s  ω_n = {d.wn[j - 1]:.6g} rad/s  "
            f"ζ = {d.zeta[j - 1]:.4g}  {amplitude}"
        )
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


def cmd_trim(args: argparse.Namespace) -> int:
    """``symrv trim``: quasi-steady trim, trim ratios and roll acceleration.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): those of
        :func:`~symrv.cli.common.condition_options`.

    Returns
    -------
    int
        Exit status 0, also where the trim ratios or the roll acceleration are not available
        (bad input raises :class:`ValueError`).
    """
    vehicle = symrv.load_vehicle(args.vehicle)
    flight, info = condition(args)
    try:
        xi = trim.trim_angle(vehicle, flight)
    except ZeroDivisionError as exc:
        raise ValueError(str(exc)) from None
    size = abs(xi)
    # seed 001 Eq. 4: ξ_T = |ξ_T| (sin φ + i cos φ), φ the aerodynamic roll angle of the trim
    phi = math.atan2(xi.real, xi.imag) if size > 0 else None
    trim_doc = {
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
        r = trim.trim_ratios(vehicle, flight)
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
    roll_torque: dict[str, Any]
    try:
        roll_torque = {"pdot": roll.roll_acceleration(vehicle, flight)}
    except ValueError as exc:
        roll_torque = {"error": str(exc)}
    doc = {
        "vehicle": vehicle.name or str(args.vehicle),
        "condition": info,
        "trim": trim_doc,
        "ratios": ratios,
        "roll_acceleration": roll_torque,
    }
    if _json_or_heading(args, doc):
        return 0
    orient = "undefined (no trim)" if phi is None else f"{trim_doc['orientation_deg']:.6g} deg"
    print(
        f"quasi-steady trim ξ_T = β_T + iα_T (seed 001 Eq. 2): α_T = {trim_doc['alpha_T_deg']:.6g} "
        f"deg, β_T = {trim_doc['beta_T_deg']:.6g} deg"
    )
    print(f"  |ξ_T| = {trim_doc['magnitude_deg']:.6g} deg, orientation φ = {orient}")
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
    if "error" in roll_torque:
        print(f"quasi-steady roll acceleration: not available ({roll_torque['error']})")
    else:
        pdot = roll_torque["pdot"]
        print(f"quasi-steady roll acceleration ṗ (seed 001 Eq. 6): {pdot:.6g} rad/s²")
    return 0
