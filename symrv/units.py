"""Physical quantities: ``"number unit"`` strings and pint quantities to SI numbers.

Every physical input of symrv — a vehicle or study file's field, a command-line
option, an argument of the Python API (``InitialState(altitude="180000 ft")``,
``FlightCondition(velocity=ureg.Quantity(21600, "ft/s"), ...)``) — goes through
:func:`parse_quantity`; :func:`si_value` picks the kind from the SI unit a field
is documented in.

A number is taken as SI; a string must match ``number unit-expression``, where
the unit expression contains only letters, digits, spaces, ``*``, ``/``, ``^``
(or ``**``) and parentheses. It is never evaluated as code: pint's own unit
parser reads it (pint is imported only for a unit text not seen before) and its
dimension is checked against the expected kind (:data:`_KINDS`).
"""

from __future__ import annotations

__all__ = ["UNIT_KINDS", "finite_real", "parse_quantity", "quantity_example", "si_value"]

import functools
import math
import numbers
import re
from dataclasses import dataclass
from importlib import resources
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.cache import derived

if TYPE_CHECKING:
    import pint
else:
    pint = lazy_import("pint")

_MAX_TEXT = 100  # characters in a quantity string
_NUMBER = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"
_QUANTITY = re.compile(
    rf"^\s*(?P<number>{_NUMBER})\s*(?P<unit>(?:(?:[A-Za-z(/]|1\s*/)[A-Za-z0-9*/^()\s]*)?)$"
)


@dataclass(frozen=True)
class _Kind:
    """Expected dimension of a field."""

    label: str  # for messages
    si: str  # pint unit of the SI value
    example: str
    angle_powers: tuple[int, ...] = (0,)  # allowed powers of angle units
    needs_unit: bool = True  # a bare number-string must carry a unit

    def describe(self) -> str:
        si = f" in {self.si}" if self.si != "dimensionless" else ""
        return f"{self.label} (a number{si}, or a string such as {self.example!r})"


_KINDS: dict[str, _Kind] = {
    "mass": _Kind("a mass", "kg", "2.34 slug"),
    "length": _Kind("a length", "m", "1.25 ft"),
    "area": _Kind("an area", "m**2", "1.227 ft**2"),
    "inertia": _Kind("a moment of inertia (mass·length²)", "kg*m**2", "0.54 slug*ft**2"),
    "angle": _Kind("an angle", "radian", "10 deg", (0, 1), needs_unit=False),
    "coefficient": _Kind(
        "a dimensionless coefficient", "dimensionless", "0.07", (0,), needs_unit=False
    ),
    "per_radian": _Kind(
        "a dimensionless per-radian coefficient",
        "dimensionless",
        "0.7 /rad",
        (0, -1),
        needs_unit=False,
    ),
    "speed": _Kind("a speed", "m/s", "21600 ft/s"),
    # an angle per time: "3 Hz" or "18 1/s" would be ambiguous (cycles or radians?)
    "angular_rate": _Kind("an angular rate", "radian/s", "1080 deg/s", (1,)),
    "time": _Kind("a time", "s", "40 s"),
    "pressure": _Kind("a pressure", "Pa", "500 psf"),
    "density": _Kind("a density", "kg/m**3", "0.0027 slug/ft**3"),
}


#: The kind of a field documented in an SI unit (the units the data model states).
UNIT_KINDS: dict[str, str] = {
    "m": "length",
    "m/s": "speed",
    "rad/s": "angular_rate",
    "rad": "angle",
    "kg": "mass",
    "kg·m²": "inertia",
    "m²": "area",
    "kg/m³": "density",
    "s": "time",
    "Pa": "pressure",
    "": "coefficient",
}


def quantity_example(kind: str) -> str:
    """A unit string of a kind, for messages and help texts (``"length"`` → ``"1.25 ft"``).

    Parameters
    ----------
    kind : str
        A kind of :data:`UNIT_KINDS` (``"length"``, ``"angular_rate"``, ...).

    Returns
    -------
    str
        An example the parser takes.

    Examples
    --------
    >>> from symrv.units import quantity_example
    >>> quantity_example("angular_rate")
    '1080 deg/s'
    """
    return _KINDS[kind].example


def _is_real(value: object) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def finite_real(value: object) -> float | None:
    """``float(value)`` for a finite real number, ``None`` for anything else.

    Booleans are no numbers; an integer beyond the float range is not finite
    (``float`` would raise ``OverflowError``).

    Parameters
    ----------
    value : object
        A value read from a file or given by a caller.

    Returns
    -------
    float or None

    Examples
    --------
    >>> from symrv.units import finite_real
    >>> finite_real(3), finite_real(True), finite_real(10**400), finite_real("1")
    (3.0, None, None, None)
    """
    if not _is_real(value):
        return None
    try:
        out = float(value)
    except OverflowError:  # an integer beyond the float range
        return None
    return out if math.isfinite(out) else None


def si_value(value: object, unit: str) -> object:
    """A ``"number unit"`` string or a pint quantity in the SI ``unit``; anything else as is.

    Parameters
    ----------
    value : object
        A number (SI), a string such as ``"180000 ft"`` or a pint ``Quantity``.
    unit : str
        The SI unit the field is documented in (a key of :data:`UNIT_KINDS`).

    Returns
    -------
    object
        The SI float for a string or quantity; ``value`` itself otherwise (the
        caller checks that it is a finite number).

    Raises
    ------
    ValueError
        For a string or quantity of another dimension, or not a quantity.

    Examples
    --------
    >>> from symrv.units import si_value
    >>> round(si_value("180000 ft", "m"), 3), si_value(2.0, "m")
    (54864.0, 2.0)
    """
    if isinstance(value, str) or _is_quantity(value):
        if unit not in UNIT_KINDS:
            raise ValueError(f"a number in {unit} (no unit conversion for this field)")
        return parse_quantity(value, UNIT_KINDS[unit])
    return value


@functools.lru_cache(maxsize=1)
def _registry() -> Any:
    """The pint UnitRegistry, created on first use, with ``rev`` (a turn) and ``psf``."""
    ureg = pint.UnitRegistry()
    ureg.define("rev = turn")
    ureg.define("psf = pound_force / foot ** 2")
    return ureg


#: Exponents of units in a unit string (``ft**2``, ``s^-1``).
_POWER = re.compile(r"(?:\*\*|\^)\s*\(?\s*([-+]?\d+)")
_MAX_POWER = 4
_UNIT_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@functools.cache
def _constant_names() -> frozenset[str]:
    """Names and aliases of pint's physical constants (``pi``, ``c``, ``g0`` …).

    A unit string must name units only: ``"1 kg*pi**400"`` or ``"3 c"`` are
    refused. Read from the constants file pint ships.
    """
    text = resources.files("pint").joinpath("constants_en.txt").read_text(encoding="utf-8")
    names: set[str] = set()
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if "=" not in line or line.startswith("@"):
            continue
        first, *rest = (part.strip() for part in line.split("="))
        names.add(first)
        names.update(part for part in rest[1:] if _UNIT_NAME.fullmatch(part))
    return frozenset(names)


def _angle_power(unit: Any) -> int:
    """Net power of angle units (rad, deg, ...) in a pint unit."""
    ureg = _registry()
    root = ureg.get_root_units(unit)[1]
    return round(dict(root._units).get("radian", 0))


def parse_quantity(value: object, kind: str) -> float:
    """Convert a vehicle-file or study-file value to its SI number.

    Parameters
    ----------
    value : object
        A number (taken as SI) or a string ``"number unit"``.
    kind : str
        Expected dimension: ``"mass"``, ``"length"``, ``"area"``,
        ``"inertia"``, ``"angle"``, ``"coefficient"``, ``"per_radian"``,
        ``"speed"``, ``"angular_rate"``, ``"time"``, ``"density"`` or
        ``"pressure"``. An angular rate is an angle per time (``"deg/s"``,
        ``"rev/s"``, ``"rpm"``): ``Hz`` and ``1/s`` are ambiguous and refused.
        ``"kft"`` and ``"psf"`` are understood; a pint ``Quantity`` is read as
        its magnitude and unit.

    Returns
    -------
    float
        The value in SI units (rad for angles).

    Raises
    ------
    ValueError
        With the expectation as its message;
        :func:`~symrv.config.vehicle_from_mapping` turns it into a
        :class:`~symrv.config.ConfigError` naming the file and key.

    Examples
    --------
    >>> from symrv.units import parse_quantity
    >>> round(parse_quantity("1.25 ft", "length"), 6)
    0.381
    >>> round(parse_quantity("0.7 /deg", "per_radian"), 4)  # per degree to per radian
    40.107
    """
    if kind not in _KINDS:
        raise ValueError(f"kind = {kind!r}: expected one of {', '.join(_KINDS)}")
    spec = _KINDS[kind]
    expected = spec.describe()
    if isinstance(value, bool):
        raise ValueError(f"{expected}; a boolean is not a number")
    if isinstance(value, (int, float)):
        out = finite_real(value)
        if out is None:
            raise ValueError(f"{expected}; the number must be finite (and within ±1.8e308)")
        return out
    if _is_quantity(value):  # a pint Quantity (of any registry): read as "number unit"
        magnitude = finite_real(value.magnitude)
        if magnitude is None:
            raise ValueError(f"{expected}; the magnitude must be a finite real number")
        value = f"{magnitude!r} {value.units}"
    if not isinstance(value, str):
        raise ValueError(expected)
    if len(value) > _MAX_TEXT:
        raise ValueError(f"{expected}; the text is longer than {_MAX_TEXT} characters")
    match = _QUANTITY.match(value)
    if match is None:
        raise ValueError(f"{expected}; the text is not a plain 'number unit' quantity")
    number = float(match["number"])
    if not math.isfinite(number):
        raise ValueError(f"{expected}; the number must be finite")
    unit_text = match["unit"].strip()
    if not unit_text:
        if spec.needs_unit:
            raise ValueError(f"{expected}; a string needs a unit (plain numbers are SI)")
        return number
    if unit_text.startswith("/"):
        unit_text = "1" + unit_text
    factor, problem = _unit_factor(unit_text, kind)
    if problem is not None:
        raise ValueError(f"{expected}; {problem}")
    out = number * factor
    if not math.isfinite(out):
        raise ValueError(f"{expected}; the value must be finite")
    return out


def _is_quantity(value: object) -> bool:
    """Whether ``value`` is a pint Quantity (duck-typed: pint is not imported for it)."""
    return (
        type(value).__name__ == "Quantity"
        and hasattr(value, "magnitude")
        and hasattr(value, "units")
    )


@derived("a unit conversion", log=False)
def _unit_factor(unit_text: str, kind: str) -> tuple[float, str | None]:
    """SI factor of ``unit_text`` for ``kind``, or ``(nan, why it does not fit)``.

    Every kind is a plain multiple of its SI unit (no offsets), so one
    factor per unit text converts any number; it is kept in the persistent
    cache, and pint is imported only for a unit text not seen before.
    """
    spec = _KINDS[kind]
    for power in _POWER.findall(unit_text):
        if abs(int(power)) > _MAX_POWER:
            return math.nan, (
                f"{unit_text!r} raises a unit to the power {power} (at most ±{_MAX_POWER})"
            )
    constants = _constant_names()
    for name in _UNIT_NAME.findall(unit_text):
        if name in constants:
            return math.nan, f"{name!r} in {unit_text!r} is a physical constant, not a unit"
    ureg = _registry()
    try:
        unit = ureg.parse_units(unit_text.replace("^", "**"))
        target = ureg.parse_units(spec.si)
        same_dimension = unit.dimensionality == target.dimensionality
        angle_power = _angle_power(unit)
    except Exception as exc:  # pint's parser errors (several exception types)
        return math.nan, f"{unit_text!r} is not a known unit ({exc})"
    if not same_dimension:
        return math.nan, f"{unit_text!r} has dimension {unit.dimensionality}"
    if angle_power not in spec.angle_powers:
        hint = " (an angle per time: Hz and 1/s are ambiguous)" if kind == "angular_rate" else ""
        return math.nan, f"the angle units of {unit_text!r} do not fit{hint}"
    try:
        factor = float(ureg.Quantity(1.0, unit).to(target).magnitude)
    except Exception as exc:  # conversion errors, e.g. overflow
        return math.nan, f"cannot convert {unit_text!r} ({exc})"
    if not math.isfinite(factor) or factor == 0.0:
        return math.nan, f"{unit_text!r} is not a finite, non-zero multiple of {spec.si}"
    return factor, None
