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

The modules: :mod:`~symrv.config.files` (reading a TOML file within limits,
:class:`ConfigError`, the checks of tables and keys),
:mod:`symrv.units` (:func:`parse_quantity`: ``"number unit"`` to
SI), :mod:`~symrv.config.vehicle` (the layout above, validated into a
:class:`~symrv.model.Vehicle`). Monte Carlo study files
(:mod:`symrv.montecarlo.study`) use the first two.
"""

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

from symrv.config.files import ConfigError, read_toml
from symrv.config.vehicle import (
    VehicleData,
    load_vehicle,
    load_vehicle_data,
    vehicle_data_from_mapping,
    vehicle_from_mapping,
)
from symrv.model import echo
from symrv.units import parse_quantity
