"""The units a figure prints: SI (the default) or imperial, one system per figure.

symrv computes in SI. A figure converts only what it prints: an axis or a
value in a title is shown in the display unit of the chosen system, its label
names that unit ("altitude h, kft"). Altitudes and other lengths of
kilometres are printed in km (SI) or kft (imperial). Angles are printed in
degrees and angular rates in rad/s in both systems; a dimensionless number
stays as it is.

The conversion factors are the unit parser's (:func:`symrv.units.parse_quantity`,
pint's definitions), not typed-in constants.
"""

from __future__ import annotations

__all__ = ["UNIT_SYSTEMS", "check_units", "display", "relabel"]

import functools
from collections.abc import Iterable

import numpy as np

from symrv.units import UNIT_KINDS, parse_quantity

#: The unit systems a figure can print in; the first is the default.
UNIT_SYSTEMS = ("si", "imperial")

#: SI unit → imperial display unit (units not listed print as in SI).
_IMPERIAL = {
    "m": "ft",
    "m/s": "ft/s",
    "kg/m³": "slug/ft³",
    "Pa": "psf",
    "kg": "lb",
    "kg·m²": "slug·ft²",
    "m²": "ft²",
}
#: Display unit → the text the unit parser reads.
_PARSED = {
    "ft": "ft",
    "kft": "kft",
    "km": "km",
    "ft/s": "ft/s",
    "slug/ft³": "slug/ft**3",
    "psf": "lbf/ft**2",
    "lb": "lb",
    "slug·ft²": "slug*ft**2",
    "ft²": "ft**2",
}
#: A length axis whose largest value reaches this many display units prints in thousands.
_THOUSANDS_FROM = 5_000.0


def check_units(units: str) -> str:
    """Return ``units`` if it names a unit system, else raise a clear ValueError.

    Parameters
    ----------
    units : str
        ``"si"`` or ``"imperial"`` (any case).

    Returns
    -------
    str
        The system's name, lower case.

    Raises
    ------
    ValueError
        For any other value.

    Examples
    --------
    >>> from symrv.plotting.units import check_units
    >>> check_units("Imperial")
    'imperial'
    """
    name = units.lower() if isinstance(units, str) else units
    if name not in UNIT_SYSTEMS:
        raise ValueError(f"units = {units!r}: expected one of {', '.join(UNIT_SYSTEMS)}")
    return name


@functools.cache
def _si_per(unit: str, si_unit: str) -> float:
    """The SI value of one ``unit`` (a display unit of the SI unit ``si_unit``)."""
    return parse_quantity(f"1 {_PARSED[unit]}", UNIT_KINDS[si_unit])


def display(
    si_unit: str, values: Iterable[float] | float | None = None, units: str = "si"
) -> tuple[float, str]:
    """Scale and unit with which values in ``si_unit`` are printed in a unit system.

    Parameters
    ----------
    si_unit : str
        The SI unit of the values (``"m"``, ``"m/s"``, ``"kg/m³"``, ``"Pa"``, ...;
        ``""`` for a dimensionless number).
    values : array_like or float, optional
        The values, to print lengths of kilometres in km or kft.
    units : str, optional
        ``"si"`` (default) or ``"imperial"``.

    Returns
    -------
    tuple of (float, str)
        ``(scale, unit)``: print ``value * scale`` in ``unit``.

    Examples
    --------
    >>> from symrv.plotting.units import display
    >>> display("m", [0.0, 60e3])
    (0.001, 'km')
    >>> scale, unit = display("m", [0.0, 60e3], "imperial")
    >>> round(60e3 * scale, 3), unit
    (196.85, 'kft')
    >>> display("rad/s", [40.0], "imperial")
    (1.0, 'rad/s')
    """
    units = check_units(units)
    unit = _IMPERIAL.get(si_unit, si_unit) if units == "imperial" else si_unit
    if si_unit == "m" and values is not None:
        largest = np.nanmax(np.abs(np.asarray(values, dtype=float)), initial=0.0)
        per = 1.0 if unit == "m" else _si_per(unit, si_unit)
        if largest / per >= _THOUSANDS_FROM:
            unit = "km" if unit == "m" else "kft"
    if unit == si_unit:
        return 1.0, unit
    return 1.0 / _si_per(unit, si_unit), unit


def relabel(label: str, si_unit: str, unit: str) -> str:
    """An axis label ``"quantity, si_unit"`` with its unit replaced by ``unit``.

    Parameters
    ----------
    label : str
        The label, in the project's "quantity, unit" style.
    si_unit, unit : str
        The unit it names and the unit to name instead.

    Returns
    -------
    str
        The new label (``label`` itself when it does not end in ``si_unit``).

    Examples
    --------
    >>> from symrv.plotting.units import relabel
    >>> relabel("altitude h, m", "m", "kft")
    'altitude h, kft'
    """
    suffix = f", {si_unit}"
    if si_unit and label.endswith(suffix):
        return label[: -len(suffix)] + f", {unit}"
    return label
