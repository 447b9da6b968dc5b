"""Vehicle files: TOML with units, validated into :class:`~symrv.model.Vehicle`.

A vehicle file is TOML (read with :mod:`tomllib`). Every quantity is either a
number, taken as SI (kg, m, m², kg·m², rad), or a string ``"number unit"``
converted with pint: ``"1.25 ft"``, ``"0.54 slug*ft**2"``, ``"10 deg"``,
``"0.0122 /deg"``. Unit strings are never evaluated as code: a string must
match ``number unit-expression``, where the unit expression contains only
letters, digits, spaces, ``*``, ``/``, ``^`` (or ``**``) and parentheses;
pint's own unit parser then reads it and its dimension is checked.

Layout::

    # comments: source (paper, table, page) and every assumption
    name = "rvrtv"                    # required: identifier
    source = "Hodapp & Clark 1971"    # optional: citation

    [mass_properties]                 # required table
    mass = "2.337 slug"               # required, mass
    Ix = 0.26                         # required, kg·m² (mass·length²)
    Iy = "1.89 slug*ft**2"            # required
    Iz = "1.89 slug*ft**2"            # required
    Jxy = 0.0                         # optional products ∫xy dm etc. (default 0)
    Jxz = 0.0
    Jyz = 0.0
    y_cg = 0.0                        # optional c.g. offset from the geometric axis
    z_cg = "0.004 ft"                 #   (length, default 0)

    [geometry]                        # required table
    d = "1.25 ft"                     # required reference length
    S = "1.2272 ft**2"                # optional reference area (default π d²/4)
    length = "3.495 ft"               # optional, informative: body length
    base_diameter = "1.25 ft"         # optional, informative (when d is not it)
    nose_radius = "0.0104 ft"         # optional, informative
    half_angle = "10 deg"             # optional, informative: cone half-angle
    x_cg = "2.18 ft"                  # optional, informative: c.g. aft of the nose tip

    [aero]                            # required table; every key optional
    CA = 0.0557                       # the fields of symrv.model.Aero; slopes and
    CN_alpha = "1.78 /rad"            #   rate derivatives accept per-angle units
    Cm_alpha = -0.299                 #   (/rad, /deg); missing yaw-plane
    Cm_q = -1.79                      #   coefficients take their symmetric values

    [notes]                           # optional: strings (assumptions, provenance)
    mass = "from W/(C_A S) = 1100 lb/ft²"

    [extra]                           # optional: plain numbers whose meaning the
    CM_pi2 = 0.071                    #   file documents (data outside the Aero model)

Expected dimensions: mass; length (``d``, ``y_cg``, ``z_cg``, geometry
lengths); area (``S``); mass·length² (moments and products of inertia);
angle (``half_angle``; a plain number is rad); dimensionless for the
coefficients — the constant ones (``CA``, ``Cl0``, ``Cm0``, ``Cn0``,
``CY0``, ``CZ0``) must not carry an angle unit, the per-radian ones
(slopes, damping and Magnus derivatives) may carry ``/rad`` or ``/deg``.

Every problem — a missing required key, an unknown key (with the closest
valid key suggested), a wrong unit, a negative mass or inertia, a violated
triangle inequality of the moments of inertia, text that is not a number, a
boolean where a number belongs — raises :class:`ConfigError`, which names
the file, the key, the value found and what was expected.
"""

from __future__ import annotations

import difflib
import functools
import math
import os
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from symrv.cache import derived
from symrv.io import FileTooLargeError, NotRegularFileError, read_capped
from symrv.model import Aero, ParameterError, Vehicle, _clip, echo, finite_real

__all__ = [
    "ConfigError",
    "VehicleData",
    "echo",
    "load_vehicle",
    "load_vehicle_data",
    "parse_quantity",
    "read_toml",
    "vehicle_data_from_mapping",
    "vehicle_from_mapping",
]


class ConfigError(ValueError):
    """A vehicle file (or mapping) that cannot be turned into a :class:`Vehicle`.

    Parameters
    ----------
    path : str
        File name (or other label of the source).
    key : str
        Dotted key, e.g. ``"mass_properties.Ix"``.
    value : object
        The value found (as written in the file).
    expected : str
        What the key expects.

    Attributes
    ----------
    path, key, value, expected
        As given. ``str(error)`` names all four.
    """

    def __init__(self, path: str, key: str, value: object, expected: str) -> None:
        self.path = _clip(str(path), 200)
        self.key = _clip(str(key), 120)
        self.value = value
        self.expected = expected
        super().__init__(f"{self.path}: {self.key} = {echo(value)}: expected {expected}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.path, self.key, self.value, self.expected))


# ----------------------------------------------------------------- quantities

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
    "density": _Kind("a density", "kg/m**3", "0.0027 slug/ft**3"),
}


@functools.lru_cache(maxsize=1)
def _registry() -> Any:
    """The pint UnitRegistry, created on first use."""
    import pint

    return pint.UnitRegistry()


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
    from importlib import resources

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
    """Convert a vehicle-file value to its SI number.

    Parameters
    ----------
    value : object
        A number (taken as SI) or a string ``"number unit"``.
    kind : str
        Expected dimension: ``"mass"``, ``"length"``, ``"area"``,
        ``"inertia"``, ``"angle"``, ``"coefficient"``, ``"per_radian"``,
        ``"speed"``, ``"angular_rate"``, ``"time"`` or ``"density"``.

    Returns
    -------
    float
        The value in SI units (rad for angles).

    Raises
    ------
    ValueError
        With the expectation as its message; :func:`vehicle_from_mapping`
        turns it into a :class:`ConfigError` naming the file and key.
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


# ------------------------------------------------------------------- layout

_MASS_FIELDS: dict[str, str] = {
    "mass": "mass",
    "Ix": "inertia",
    "Iy": "inertia",
    "Iz": "inertia",
    "Jxy": "inertia",
    "Jxz": "inertia",
    "Jyz": "inertia",
    "y_cg": "length",
    "z_cg": "length",
}
_MASS_REQUIRED = ("mass", "Ix", "Iy", "Iz")
_GEOMETRY_VEHICLE: dict[str, str] = {"d": "length", "S": "area"}
_GEOMETRY_INFO: dict[str, str] = {
    "length": "length",
    "base_diameter": "length",
    "nose_radius": "length",
    "half_angle": "angle",
    "x_cg": "length",
}
_GEOMETRY_FIELDS = {**_GEOMETRY_VEHICLE, **_GEOMETRY_INFO}
_CONSTANT_COEFFICIENTS = ("CA", "Cl0", "Cm0", "Cn0", "CY0", "CZ0")
_AERO_FIELDS: dict[str, str] = {
    name: ("coefficient" if name in _CONSTANT_COEFFICIENTS else "per_radian")
    for name in Aero.field_names()
}
_TOP_LEVEL = ("name", "source", "allow", "mass_properties", "geometry", "aero", "notes", "extra")
#: Checks a file may waive by listing them in ``allow``.
_WAIVERS = ("negative_CA",)
#: Physical ranges of a vehicle file (SI): anything outside is a unit slip or a typo.
_RANGES: dict[str, tuple[float, float, str]] = {
    "mass_properties.mass": (1e-3, 1e7, "kg"),
    "geometry.d": (1e-3, 100.0, "m"),
    "geometry.length": (1e-3, 1000.0, "m"),
    "geometry.base_diameter": (1e-3, 100.0, "m"),
}
_TABLES_REQUIRED = ("mass_properties", "geometry", "aero")

#: Vehicle/Aero field -> dotted file key, for errors raised by the model.
_FIELD_KEYS: dict[str, str] = {
    **{f"Vehicle.{k}": f"mass_properties.{k}" for k in _MASS_FIELDS},
    **{f"Vehicle.{k}": f"geometry.{k}" for k in _GEOMETRY_VEHICLE},
    **{f"Aero.{k}": f"aero.{k}" for k in _AERO_FIELDS},
}


def _unknown(source: str, key: str, value: object, allowed: list[str], table: str) -> ConfigError:
    close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
    if not close:
        lower = {a.lower(): a for a in allowed}
        if key.lower() in lower:
            close = [lower[key.lower()]]
    hint = f"; did you mean {close[0]!r}?" if close else ""
    where = f"[{table}]" if table else "the top level"
    return ConfigError(
        source,
        f"{table}.{key}" if table else key,
        value,
        f"one of the keys of {where}: {', '.join(allowed)}{hint}",
    )


def _table(source: str, data: Mapping[str, Any], name: str, required: bool) -> Mapping[str, Any]:
    if name not in data:
        if required:
            raise ConfigError(source, name, None, f"the [{name}] table (missing)")
        return {}
    table = data[name]
    if not isinstance(table, Mapping):
        raise ConfigError(source, name, table, f"the [{name}] table")
    return table


def _quantities(
    source: str, table: Mapping[str, Any], name: str, spec: Mapping[str, str]
) -> dict[str, float]:
    out: dict[str, float] = {}
    for key, value in table.items():
        if key not in spec:
            raise _unknown(source, key, value, list(spec), name)
        try:
            out[key] = parse_quantity(value, spec[key])
        except ValueError as exc:
            raise ConfigError(source, f"{name}.{key}", value, str(exc)) from None
    return out


@dataclass(frozen=True)
class VehicleData:
    """Everything a vehicle file holds.

    Attributes
    ----------
    vehicle : Vehicle
        The validated vehicle (SI).
    name : str
        The file's ``name``.
    source : str
        The file's ``source`` citation ("" if absent).
    geometry : Mapping[str, float]
        Informative geometry in SI units (``length``, ``base_diameter``,
        ``nose_radius``, ``half_angle`` in rad, ``x_cg``), as far as given.
    notes : Mapping[str, str]
        The ``[notes]`` table.
    extra : Mapping[str, float]
        The ``[extra]`` table of plain numbers.
    path : pathlib.Path or None
        The file read, if any.
    """

    vehicle: Vehicle
    name: str
    source: str = ""
    geometry: Mapping[str, float] = field(default_factory=dict)
    notes: Mapping[str, str] = field(default_factory=dict)
    extra: Mapping[str, float] = field(default_factory=dict)
    path: Path | None = None


def vehicle_data_from_mapping(
    data: Mapping[str, Any], source: str = "<mapping>", path: Path | None = None
) -> VehicleData:
    """Validate a parsed vehicle file (the layout of the module docstring).

    Parameters
    ----------
    data : Mapping
        The parsed TOML document.
    source : str
        Label of the origin (file name) used in error messages.
    path : pathlib.Path, optional
        File the mapping was read from.

    Returns
    -------
    VehicleData

    Raises
    ------
    ConfigError
        For any invalid content.
    """
    if not isinstance(data, Mapping):
        raise ConfigError(source, "(document)", data, "a table of vehicle data")
    for key, value in data.items():
        if key not in _TOP_LEVEL:
            raise _unknown(source, key, value, list(_TOP_LEVEL), "")
    name = data.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ConfigError(source, "name", name, "a non-empty string (the vehicle's identifier)")
    cite = data.get("source", "")
    if not isinstance(cite, str):
        raise ConfigError(source, "source", cite, "a string (citation)")

    allow = data.get("allow", [])
    if not isinstance(allow, list) or any(a not in _WAIVERS for a in allow):
        raise ConfigError(
            source,
            "allow",
            allow,
            f"a list of checks to waive, from {', '.join(map(repr, _WAIVERS))}",
        )
    tables = {t: _table(source, data, t, t in _TABLES_REQUIRED) for t in _TOP_LEVEL[3:]}
    mass = _quantities(source, tables["mass_properties"], "mass_properties", _MASS_FIELDS)
    geometry = _quantities(source, tables["geometry"], "geometry", _GEOMETRY_FIELDS)
    aero = _quantities(source, tables["aero"], "aero", _AERO_FIELDS)
    for key in _MASS_REQUIRED:
        if key not in mass:
            raise ConfigError(
                source,
                f"mass_properties.{key}",
                None,
                f"{_KINDS[_MASS_FIELDS[key]].describe()} (missing)",
            )
    if "d" not in geometry:
        raise ConfigError(
            source,
            "geometry.d",
            None,
            f"the reference length: {_KINDS['length'].describe()} (missing)",
        )

    for key, kind in _GEOMETRY_INFO.items():
        if key not in geometry:
            continue
        value = geometry[key]
        raw = tables["geometry"][key]
        if kind == "angle" and not 0.0 < value < 0.5 * math.pi:
            raise ConfigError(source, f"geometry.{key}", raw, "an angle between 0 and 90 deg")
        if key == "x_cg" and value < 0.0:
            raise ConfigError(
                source,
                f"geometry.{key}",
                raw,
                "a non-negative length (station aft of the nose tip)",
            )
        if kind == "length" and key != "x_cg" and not value > 0.0:
            raise ConfigError(source, f"geometry.{key}", raw, "a positive length")

    notes: dict[str, str] = {}
    for key, value in tables["notes"].items():
        if not isinstance(value, str):
            raise ConfigError(source, f"notes.{key}", value, "a string")
        notes[key] = value
    extra: dict[str, float] = {}
    for key, value in tables["extra"].items():
        number = finite_real(value)
        if number is None:
            raise ConfigError(source, f"extra.{key}", value, "a plain finite number")
        extra[key] = number

    raw_of = {
        **{f"mass_properties.{k}": v for k, v in tables["mass_properties"].items()},
        **{f"geometry.{k}": v for k, v in tables["geometry"].items()},
        **{f"aero.{k}": v for k, v in tables["aero"].items()},
    }
    try:
        vehicle = Vehicle(
            **mass,
            d=geometry["d"],
            S=geometry.get("S"),
            aero=Aero(**aero),
            name=name,
        )
    except ParameterError as exc:
        key = _FIELD_KEYS.get(f"{exc.owner}.{exc.field}", exc.field)
        raise ConfigError(source, key, raw_of.get(key, exc.value), exc.expected) from None

    _check_plausible(source, vehicle, mass, geometry, raw_of, allow)
    info = {k: v for k, v in geometry.items() if k in _GEOMETRY_INFO}
    return VehicleData(
        vehicle=vehicle,
        name=name,
        source=cite,
        geometry=MappingProxyType(info),
        notes=MappingProxyType(notes),
        extra=MappingProxyType(extra),
        path=path,
    )


def _check_plausible(
    source: str,
    vehicle: Vehicle,
    mass: Mapping[str, float],
    geometry: Mapping[str, float],
    raw_of: Mapping[str, Any],
    allow: list[str],
) -> None:
    """Physical plausibility of a vehicle file beyond what the model itself requires."""
    values = {
        **{f"mass_properties.{k}": v for k, v in mass.items()},
        **{f"geometry.{k}": v for k, v in geometry.items()},
    }
    for key, (lo, hi, unit) in _RANGES.items():
        if key in values and not lo <= values[key] <= hi:
            raise ConfigError(
                source,
                key,
                raw_of.get(key, values[key]),
                f"a value from {lo:g} to {hi:g} {unit} (a physical vehicle)",
            )
    if vehicle.aero.CA < 0 and "negative_CA" not in allow:
        raise ConfigError(
            source,
            "aero.CA",
            raw_of.get("aero.CA"),
            "a non-negative axial-force coefficient (drag); list "
            "'negative_CA' in the top-level 'allow' to use thrust",
        )
    radius = 0.5 * geometry.get("base_diameter", vehicle.d)
    offset = math.hypot(vehicle.y_cg, vehicle.z_cg)
    if not offset < radius:
        key = (
            "mass_properties.z_cg"
            if abs(vehicle.z_cg) >= abs(vehicle.y_cg)
            else "mass_properties.y_cg"
        )
        raise ConfigError(
            source,
            key,
            raw_of.get(key),
            f"a c.g. offset inside the body: √(y_cg² + z_cg²) = {offset:.4g} m "
            f"must be below the body radius {radius:.4g} m",
        )
    if "x_cg" in geometry and "length" in geometry and not geometry["x_cg"] <= geometry["length"]:
        raise ConfigError(
            source,
            "geometry.x_cg",
            raw_of.get("geometry.x_cg"),
            f"a c.g. station within the body length ({geometry['length']:.4g} m)",
        )


def vehicle_from_mapping(data: Mapping[str, Any], source: str = "<mapping>") -> Vehicle:
    """Validate a parsed vehicle file and return its :class:`Vehicle`.

    Parameters
    ----------
    data : Mapping
        The parsed TOML document (layout in the module docstring).
    source : str
        Label of the origin (file name) used in error messages.

    Returns
    -------
    Vehicle

    Raises
    ------
    ConfigError
        For any invalid content.
    """
    return vehicle_data_from_mapping(data, source).vehicle


def _resolve(name_or_path: str | os.PathLike[str]) -> Path:
    from symrv import vehicles

    if isinstance(name_or_path, os.PathLike):
        return Path(name_or_path)
    if not isinstance(name_or_path, str):
        raise ConfigError(
            str(name_or_path),
            "(argument)",
            name_or_path,
            "a catalogue name or a path to a .toml file",
        )
    catalogue = vehicles.names()
    if name_or_path in catalogue:
        return vehicles.path(name_or_path)
    candidate = Path(name_or_path)
    if candidate.suffix == ".toml" or os.sep in name_or_path or candidate.exists():
        return candidate
    close = difflib.get_close_matches(name_or_path, catalogue, n=1, cutoff=0.5)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise ConfigError(
        name_or_path,
        "(catalogue name)",
        name_or_path,
        f"a catalogue name ({', '.join(catalogue)}) or a path to a .toml file{hint}",
    )


def load_vehicle_data(name_or_path: str | os.PathLike[str]) -> VehicleData:
    """Read a vehicle file with everything it holds.

    Parameters
    ----------
    name_or_path : str or os.PathLike
        A catalogue name (:func:`symrv.vehicles.names`) or a path to a TOML file.

    Returns
    -------
    VehicleData

    Raises
    ------
    ConfigError
        For an unknown name, a missing or unreadable file, invalid TOML or
        invalid content.
    """
    path = _resolve(name_or_path)
    return vehicle_data_from_mapping(read_toml(path), str(path), path)


def read_toml(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a TOML file (vehicle files, studies), as a :class:`ConfigError` if it cannot be.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    dict
        Its content.

    Raises
    ------
    ConfigError
        For a missing or unreadable file or invalid TOML (docs/api.md data model).
    """
    label = str(path)
    data = _read_capped(label)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            label,
            "(encoding)",
            data[max(exc.start - 10, 0) : exc.end + 10],
            f"UTF-8 text (byte {exc.start} is not)",
        ) from None
    for run in _NOT_KEY_TEXT.split(text):  # linear time, unlike TOML's dotted keys
        if run.count(".") >= _MAX_KEY_PARTS:
            raise ConfigError(
                label,
                "(structure)",
                run.strip()[:60],
                f"keys of at most {_MAX_KEY_PARTS} dotted parts",
            )
    try:
        parsed = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(label, "(syntax)", str(exc), "valid TOML") from None
    except ValueError as exc:  # an integer literal of more than 4300 digits
        raise ConfigError(
            label, "(syntax)", _clip(str(exc), 80), "numbers of a sensible size"
        ) from None
    except RecursionError:
        raise ConfigError(
            label,
            "(structure)",
            "deeply nested arrays or tables",
            f"nesting of at most {_MAX_DEPTH} levels",
        ) from None
    if _depth(parsed) > _MAX_DEPTH:
        raise ConfigError(
            label,
            "(structure)",
            "deeply nested arrays or tables",
            f"nesting of at most {_MAX_DEPTH} levels",
        )
    return parsed


#: Largest vehicle or study file read (the catalogue's are under 5 KiB).
MAX_FILE_BYTES = 256 * 1024
_MAX_DEPTH = 8
_MAX_KEY_PARTS = 16
# Text that cannot be part of a dotted key: a run between two such characters with more
# dots than any symrv file's keys is refused before TOML parses it (in quadratic time).
_NOT_KEY_TEXT = re.compile(r"[^A-Za-z0-9_\-\"'. \t]+")


def _read_capped(label: str) -> bytes:
    """Bytes of the regular file ``label``, refusing devices, FIFOs and files over the cap."""
    try:
        return read_capped(label, MAX_FILE_BYTES)
    except FileNotFoundError:
        raise ConfigError(label, "(file)", label, "an existing TOML file") from None
    except NotRegularFileError:
        raise ConfigError(
            label, "(file)", label, "a regular file (not a directory, device or pipe)"
        ) from None
    except FileTooLargeError as exc:
        size = "more bytes" if exc.size is None else f"{exc.size} bytes"
        raise ConfigError(
            label, "(file)", size, f"a file of at most {MAX_FILE_BYTES} bytes"
        ) from None
    except OSError as exc:
        raise ConfigError(
            label, "(file)", label, f"a readable TOML file ({exc.strerror or exc})"
        ) from None


def _depth(value: Any, level: int = 0) -> int:
    """Nesting depth of tables and arrays (stops counting past the limit)."""
    if level > _MAX_DEPTH:
        return level
    if isinstance(value, dict):
        items = value.values()
    elif isinstance(value, list):
        items = value
    else:
        return level
    return max((_depth(v, level + 1) for v in items), default=level + 1)


def load_vehicle(name_or_path: str | os.PathLike[str]) -> Vehicle:
    """Load a vehicle from the catalogue or from a TOML file.

    Parameters
    ----------
    name_or_path : str or os.PathLike
        A catalogue name (:func:`symrv.vehicles.names`, e.g. ``"rvrtv"``) or
        a path to a TOML file in the layout of the module docstring.

    Returns
    -------
    Vehicle
        SI units.

    Raises
    ------
    ConfigError
        Naming the file, the key, the value and what was expected.
    """
    return load_vehicle_data(name_or_path).vehicle
