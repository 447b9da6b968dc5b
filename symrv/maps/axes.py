"""Map parameters: the axes and fixed inputs of a criterion, by name, and their checks.

A :class:`Parameter` names a criterion input (``"roll_rate"`` sets ``p``, an
altitude sets the density ``rho`` through :func:`symrv.atmosphere.density`).
The vehicle criteria share one table (:func:`_vehicle_parameters`: the flight
condition and every vehicle field); the ratio criteria bring their own
(:mod:`symrv.maps.expressions`).
"""

from __future__ import annotations

__all__ = ["DEFAULT_CONDITION", "Parameter"]

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from symrv.atmosphere import density
from symrv.cache import derived
from symrv.maps.catalogue import Criterion
from symrv.model import ParameterError
from symrv.units import UNIT_KINDS, quantity_example, si_value

#: Flight condition used for the parameters not mapped or fixed: seed 004's
#: reference entry (21,600 ft/s, p_i = 18.85 rad/s) at 30 km.
DEFAULT_CONDITION = {"altitude": 30_000.0, "velocity": 21_600 * 0.3048, "roll_rate": 18.85}


@dataclass(frozen=True)
class Parameter:
    """A map axis or fixed input, by name (docs/api.md units).

    Attributes
    ----------
    name : str
        Canonical name (``"roll_rate"``, ``"Cm_alpha"``, ``"lambda_p"``).
    symbol : str
        Name of the criterion input it sets (``"p"``, ``"rho"``, ...).
    unit : str
        SI unit (``""`` for ratios).
    label : str
        Axis label.
    default_range : tuple of float or None
        Range used when none is given (``None``: a range must be given).
    default : float or None
        Value when neither mapped nor fixed (ratio parameters; vehicle
        fields come from the vehicle).
    """

    name: str
    symbol: str
    unit: str
    label: str
    default_range: tuple[float, float] | None = None
    default: float | None = None

    def to_input(self, value: Any, atmosphere: str) -> Any:
        """Map a parameter value to the criterion input (the density for an altitude).

        Parameters
        ----------
        value : float or numpy.ndarray
            Parameter value(s), SI.
        atmosphere : str
            Atmosphere model for ``"altitude"`` (:func:`symrv.atmosphere.density`).

        Returns
        -------
        float or numpy.ndarray
            Input value(s).
        """
        if self.name == "altitude":
            return density(np.asarray(value, dtype=float), atmosphere)
        return value

    def input_derivative(self, value: float, atmosphere: str) -> float:
        """Derivative of :meth:`to_input` (``dρ/dh`` by central differences; 1 otherwise).

        Parameters
        ----------
        value : float
            Parameter value, SI.
        atmosphere : str
            Atmosphere model.

        Returns
        -------
        float
            d input / d parameter.
        """
        if self.name == "altitude":
            dh = 0.5
            return float(
                (density(value + dh, atmosphere) - density(value - dh, atmosphere)) / (2 * dh)
            )
        return 1.0


_VEHICLE_FIELDS = {
    "mass": ("m", "kg"),
    "Ix": ("Ix", "kg·m²"),
    "Iy": ("Iy", "kg·m²"),
    "Iz": ("Iz", "kg·m²"),
    "Jxy": ("Jxy", "kg·m²"),
    "Jxz": ("Jxz", "kg·m²"),
    "Jyz": ("Jyz", "kg·m²"),
    "y_cg": ("y_cg", "m"),
    "z_cg": ("z_cg", "m"),
    "d": ("d", "m"),
    "S": ("S", "m²"),
}
_AERO_FIELDS = (
    "CA CY_beta CZ_alpha Cm_alpha Cn_beta Cm_q Cn_r Cm_alphadot Cn_betadot "
    "Cm_p_beta Cn_p_alpha Cl_p Cl0 Cm0 Cn0 CY0 CZ0"
).split()
_ALIASES = {
    "h": "altitude",
    "p": "roll_rate",
    "roll": "roll_rate",
    "v": "velocity",
    "speed": "velocity",
    "rho": "density",
    "m": "mass",
    "lambda": "lambda_p",
    "lam_p": "lambda_p",
}


@derived("the map parameters")
def _vehicle_parameters() -> dict[str, Parameter]:
    out = {
        "altitude": Parameter("altitude", "rho", "m", "altitude h, m", (0.0, 60_000.0)),
        "density": Parameter("density", "rho", "kg/m³", "density ρ, kg/m³", (1e-4, 1.2)),
        "velocity": Parameter("velocity", "V", "m/s", "velocity V, m/s", (1000.0, 7000.0)),
        "roll_rate": Parameter("roll_rate", "p", "rad/s", "roll rate p, rad/s", (0.0, 40.0)),
    }
    for name, (sym, unit) in _VEHICLE_FIELDS.items():
        out[name] = Parameter(name, sym, unit, f"{name}, {unit}")
    for name in _AERO_FIELDS:
        out[name] = Parameter(name, name, "", name)
    return out


def _ratio(name: str, label: str, rng: tuple[float, float], default: float) -> Parameter:
    return Parameter(name, name, "", label, rng, default)


def _extra_vehicle_parameters(name: str) -> dict[str, Parameter]:
    """Inputs a vehicle criterion has besides the vehicle and the flight condition."""
    if name == "lock_in":
        return {
            "pcr_rate": Parameter("pcr_rate", "pcr_rate", "1/s", "ṗ_cr/p_cr, 1/s", (-0.5, 0.5), 0.0)
        }
    return {}


def _parameter(name: str, table: Mapping[str, Parameter], criterion: Criterion) -> Parameter:
    if not isinstance(name, str):
        raise TypeError(f"parameter must be a name (str), got {type(name).__name__}")
    key = name.strip().replace("-", "_")
    if key in table:
        return table[key]
    lowered = {n.lower(): n for n in table}
    alias = _ALIASES.get(key.lower(), key.lower())
    for candidate in (alias, key.lower()):
        if candidate in table:
            return table[candidate]
        if candidate in lowered:
            return table[lowered[candidate]]
    raise ValueError(
        f"unknown parameter {name!r} for criterion {criterion.name!r}; valid parameters: "
        f"{', '.join(table)}"
    )


def _check_axis(field: str, rng: Any, n: Any, p: Parameter) -> tuple[float, float, int]:
    unit = f" ({p.unit})" if p.unit else ""
    if rng is None:
        if p.default_range is None:
            raise ParameterError(
                "stability_map",
                field,
                rng,
                f"a range (lo, hi) for {p.name!r}{unit}: it has no default",
            )
        rng = p.default_range
    try:
        lo, hi = (float(si_value(v, p.unit)) for v in rng)
    except (TypeError, ValueError):
        raise ParameterError(
            "stability_map", field, rng, f"a pair (lo, hi) of finite numbers{unit}{_or(p)}"
        ) from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ParameterError("stability_map", field, rng, f"finite lo and hi{unit}")
    if not lo < hi:
        raise ParameterError(
            "stability_map", field, rng, f"lo < hi{unit} (an empty or inverted range)"
        )
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ParameterError("stability_map", f"n ({p.name})", n, "an integer ≥ 2 (grid points)")
    return lo, hi, int(n)


def _or(p: Parameter, plural: bool = True) -> str:
    """``" or quantities such as '1.25 ft'"`` for a parameter with a unit kind."""
    kind = UNIT_KINDS.get(p.unit)
    if not p.unit or kind is None:
        return ""
    what = "quantities" if plural else "a quantity"
    return f" or {what} such as {quantity_example(kind)!r}"


def _finite(name: str, value: Any, p: Parameter | None = None) -> float:
    """A fixed value (of parameter ``p``, in its SI unit, a unit string or a quantity)."""
    unit = "" if p is None else p.unit
    expected = "a finite number" + (f" ({unit}){_or(p, False)}" if p is not None and unit else "")
    try:
        out = float(si_value(value, unit))
    except (TypeError, ValueError):
        raise ParameterError("stability_map", f"fixed[{name!r}]", value, expected) from None
    if not math.isfinite(out):
        raise ParameterError("stability_map", f"fixed[{name!r}]", value, expected)
    return out
