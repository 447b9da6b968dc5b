"""A printed summary of a vehicle: mass properties, aerodynamics and what is asymmetric.

:func:`summary` is what ``symrv vehicles NAME`` prints: every field with its
unit, the derived quantities a flight dynamicist checks first (inertia
ratio, principal-axis tilt, ballistic coefficient, static margin, the
critical roll rate per √q'), and the list of asymmetries that can drive roll
resonance. Coefficients derived from a ``None`` default are marked.

Examples
--------
>>> import symrv
>>> from symrv.vehicles.summary import summary
>>> print(summary(symrv.load_vehicle("rvrtv")).splitlines()[0])
rvrtv
"""

from __future__ import annotations

__all__ = ["asymmetries", "summary"]

import math

from symrv.model import STANDARD_GRAVITY, Vehicle

#: Unit of each aerodynamic coefficient (derivatives per rad or per non-dimensional rate).
_AERO_UNITS = {
    "CA": "",
    "CN_alpha": "1/rad",
    "CY_beta": "1/rad",
    "CZ_alpha": "1/rad",
    "Cm_alpha": "1/rad",
    "Cn_beta": "1/rad",
    "Cm_q": "per qd/2V",
    "Cn_r": "per rd/2V",
    "Cm_alphadot": "per α̇d/2V",
    "Cn_betadot": "per β̇d/2V",
    "Cm_p_beta": "per (pd/2V)β",
    "Cn_p_alpha": "per (pd/2V)α",
    "Cl_p": "per pd/2V",
    "Cl0": "",
    "Cm0": "",
    "Cn0": "",
    "CY0": "",
    "CZ0": "",
}
_PSF = 47.88025898  # Pa per lb/ft²


def asymmetries(vehicle: Vehicle) -> list[str]:
    """What makes the vehicle asymmetric, one phrase each (empty when axisymmetric).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.

    Returns
    -------
    list of str
        E.g. ``"c.g. offset y_cg = 0.001 m"``, ``"I_Y ≠ I_Z"``, ``"trim moment C_m0"``.

    Examples
    --------
    >>> import symrv
    >>> asymmetries(symrv.load_vehicle("rvrtv"))
    []
    """
    a = vehicle.aero
    found = []
    for name in ("y_cg", "z_cg"):
        if getattr(vehicle, name):
            found.append(f"c.g. offset {name} = {getattr(vehicle, name):.4g} m")
    if vehicle.Iy != vehicle.Iz:
        found.append("I_Y ≠ I_Z")
    for name in ("Jxy", "Jxz", "Jyz"):
        if getattr(vehicle, name):
            found.append(f"product of inertia {name} = {getattr(vehicle, name):.4g} kg·m²")
    for name in ("Cl0", "Cm0", "Cn0", "CY0", "CZ0"):
        if getattr(a, name):
            found.append(f"trim coefficient {name} = {getattr(a, name):.4g}")
    found += [f"unequal pitch/yaw derivatives {pitch}, {yaw}" for pitch, yaw in a.unequal_pairs]
    return found


def summary(vehicle: Vehicle, source: str | None = None) -> str:
    """A plain-text summary of ``vehicle`` (SI units; the ballistic coefficient also in psf).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    source : str, optional
        One line saying where its numbers come from (the catalogue file's first line).

    Returns
    -------
    str
        Sections: mass properties, geometry, derived quantities, aerodynamic
        coefficients, asymmetries.
    """
    v, a = vehicle, vehicle.aero
    lines = [v.name or "(unnamed vehicle)"]
    if source:
        lines.append(f"  {source}")
    lines += [
        "",
        "mass properties",
        f"  mass m                {v.mass:.6g} kg",
        f"  I_X, I_Y, I_Z         {v.Ix:.6g}, {v.Iy:.6g}, {v.Iz:.6g} kg·m²",
        f"  J_XY, J_XZ, J_YZ      {v.Jxy:.6g}, {v.Jxz:.6g}, {v.Jyz:.6g} kg·m²",
        f"  c.g. offset y, z      {v.y_cg:.6g}, {v.z_cg:.6g} m",
        "geometry",
        f"  reference length d    {v.d:.6g} m",
        f"  reference area S      {v.S:.6g} m²" + ("  (π d²/4)" if "S" in v.defaulted else ""),
        "derived",
        f"  inertia ratio I_X/I   {v.axial_ratio:.6g}   (I = (I_Y + I_Z)/2)",
    ]
    tilt = v.principal_axis_inclination
    lines.append(
        f"  principal-axis tilt   δ_β = {math.degrees(tilt.real):.4g}°, "
        f"δ_α = {math.degrees(tilt.imag):.4g}°"
    )
    if a.CA:
        bc = v.ballistic_coefficient
        lines.append(
            f"  W/(C_A S)             {bc:.6g} Pa ({bc / _PSF:.5g} lb/ft², g0 = {STANDARD_GRAVITY})"
        )
    if a.CN_alpha:
        lines.append(f"  static margin         {v.static_margin:.4g} d   (−C_mα/C_Nα)")
    if a.Cm_alpha < 0 and v.transverse_inertia > v.Ix:
        rate = math.sqrt(-a.Cm_alpha * v.S * v.d / (v.transverse_inertia - v.Ix))
        lines.append(
            f"  critical roll rate    p_cr = {rate:.5g} √(q'/Pa) rad/s "
            f"({rate * math.sqrt(1e5):.4g} rad/s at q' = 100 kPa)"
        )
    lines.append("aerodynamic coefficients")
    for name, unit in _AERO_UNITS.items():
        mark = "  (axisymmetric default)" if name in a.defaulted else ""
        lines.append(f"  {name:<12} {getattr(a, name):>12.6g} {unit}{mark}".rstrip())
    found = asymmetries(v)
    lines.append("asymmetries" + ("" if found else ": none (axisymmetric)"))
    lines += [f"  {item}" for item in found]
    return "\n".join(lines)
