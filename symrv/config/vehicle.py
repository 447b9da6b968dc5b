"""Vehicle files: the layout of :mod:`symrv.config`, validated into a :class:`~symrv.model.Vehicle`.

Every problem (a missing required key, an unknown key, a wrong unit, a negative
mass or inertia, an implausible value) raises a :class:`~symrv.config.ConfigError`
naming the file, the key, the value found and what was expected.
"""

from __future__ import annotations

__all__ = [
    "VehicleData",
    "load_vehicle",
    "load_vehicle_data",
    "vehicle_data_from_mapping",
    "vehicle_from_mapping",
]

import difflib
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from symrv import vehicles
from symrv.config.files import ConfigError, _document, _table, _unknown, read_toml
from symrv.model import Aero, ParameterError, Vehicle, finite_real
from symrv.units import _KINDS, parse_quantity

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
    """Validate a parsed vehicle file (the layout of :mod:`symrv.config`).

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
        The validated vehicle and the file's other tables.

    Raises
    ------
    ConfigError
        For any invalid content.
    """
    _document(source, data, _TOP_LEVEL, "a table of vehicle data")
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
        The parsed TOML document (layout in :mod:`symrv.config`).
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
        The vehicle and everything else the file holds.

    Raises
    ------
    ConfigError
        For an unknown name, a missing or unreadable file, invalid TOML or
        invalid content.

    Examples
    --------
    >>> from symrv.config import load_vehicle_data
    >>> data = load_vehicle_data("rvrtv")
    >>> sorted(data.geometry)  # informative geometry, SI
    ['base_diameter', 'half_angle', 'length', 'nose_radius', 'x_cg']
    """
    path = _resolve(name_or_path)
    return vehicle_data_from_mapping(read_toml(path), str(path), path)


def load_vehicle(name_or_path: str | os.PathLike[str]) -> Vehicle:
    """Load a vehicle from the catalogue or from a TOML file.

    Parameters
    ----------
    name_or_path : str or os.PathLike
        A catalogue name (:func:`symrv.vehicles.names`, e.g. ``"rvrtv"``) or
        a path to a TOML file in the layout of :mod:`symrv.config`.

    Returns
    -------
    Vehicle
        SI units.

    Raises
    ------
    ConfigError
        Naming the file, the key, the value and what was expected.

    Examples
    --------
    >>> from symrv.config import load_vehicle
    >>> rvrtv = load_vehicle("rvrtv")
    >>> rvrtv.name, round(rvrtv.d / 0.3048, 6)  # the file gives d = "1.25 ft"
    ('rvrtv', 1.25)
    """
    return load_vehicle_data(name_or_path).vehicle
