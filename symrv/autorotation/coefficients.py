"""What the large-angle theory needs beside a :class:`~symrv.model.Vehicle` (seed 003).

The mass properties and size come from the vehicle; :func:`axisymmetric_inertia`
refuses a vehicle the fixed-plane theory cannot represent.  The aerodynamic data
of the theory are large-angle values that :class:`~symrv.model.Aero` (the linear,
small-angle model) does not carry; they accompany the vehicle:

* :class:`LargeAngleMoments` -- the moment coefficients at α = 90° of the
  two-moment theory (Eqs. 1-8);
* :class:`SeriesAero` -- the power-series force coefficients of the report's
  6-DOF (Tables I-II);
* :func:`strip_coefficients` -- strip-theory derivatives of a cylinder in cross
  flow (App. I), from which such coefficients can be built.
"""

from __future__ import annotations

__all__ = [
    "LargeAngleMoments",
    "SeriesAero",
    "axisymmetric_inertia",
    "strip_coefficients",
]

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import Vehicle, real_value

if TYPE_CHECKING:
    import sympy as sp
else:
    sp = lazy_import("sympy")


def axisymmetric_inertia(vehicle: Vehicle, *, rtol: float = 1e-9) -> tuple[float, float]:
    """Axial and transverse moments of inertia of a vehicle the fixed-plane theory can model.

    The two-moment theory and the large-angle 6-DOF of seed 003 (App. II-III)
    describe an axisymmetric body: ``I_y = I_z = I``, no products of inertia,
    the c.g. on the axis of symmetry.  Their aerodynamics are the large-angle data
    (:class:`LargeAngleMoments`, :class:`SeriesAero`); the vehicle's small-angle
    :class:`~symrv.model.Aero` is not used.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    rtol : float, optional
        Relative tolerance of the checks (of ``I_y`` for the inertia, of ``d``
        for the c.g.).

    Returns
    -------
    tuple of float
        ``(I_x, I)`` in kg·m², ``I = I_y``.

    Raises
    ------
    ValueError
        If ``I_z ≠ I_y``, a product of inertia or a lateral c.g. offset is not
        zero; the message names the field, its value and the expectation.

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import axisymmetric_inertia
    >>> v = symrv.load_vehicle("brunk_cone_cylinder")
    >>> Ix, I = axisymmetric_inertia(v)
    >>> round(Ix / I, 4)
    0.039
    """
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"expected a symrv.model.Vehicle, got {vehicle!r}")
    if abs(vehicle.Iz - vehicle.Iy) > rtol * vehicle.Iy:
        raise ValueError(
            f"Vehicle.Iz = {vehicle.Iz!r} kg·m² differs from Iy = {vehicle.Iy!r} kg·m²: "
            "the fixed-plane autorotation theory (seed 003) needs an axisymmetric body "
            "with Iy = Iz"
        )
    for n in ("Jxy", "Jxz", "Jyz"):
        value = getattr(vehicle, n)
        if abs(value) > rtol * vehicle.Iy:
            raise ValueError(
                f"Vehicle.{n} = {value!r} kg·m²: the fixed-plane autorotation theory "
                "(seed 003) needs an axisymmetric body without products of inertia (0 expected)"
            )
    for n in ("y_cg", "z_cg"):
        value = getattr(vehicle, n)
        if abs(value) > rtol * vehicle.d:
            raise ValueError(
                f"Vehicle.{n} = {value!r} m: the fixed-plane autorotation theory (seed 003) "
                "needs the c.g. on the axis of symmetry (0 expected)"
            )
    return vehicle.Ix, vehicle.Iy


_MOMENT_FIELDS = ("Cnr", "CMq", "CM_pi2", "CMp_pi2", "CMpr", "CMzo")


@dataclass(frozen=True)
class LargeAngleMoments:
    """Moment coefficients at α = 90° of the two-moment theory (seed 003 Tables I-II, Eqs. 1-8).

    Large-angle data that accompany a :class:`~symrv.model.Vehicle`: its
    :class:`~symrv.model.Aero` holds the small-angle derivatives (``Cm_q``,
    ``Cn_r`` about body axes at α ≈ 0), these the flat-spin values in
    fixed-plane axes.

    Parameters
    ----------
    Cnr : float
        Fixed-plane yaw damping per ``rd/2V`` (negative is damping).
    CMq : float
        Pitch damping per ``qd/2V``.
    CM_pi2 : float
        Pitching moment at α = 90° (positive nose up).
    CMp_pi2 : float
        Magnus moment derivative per ``pd/2V`` at α = 90° (module docstring
        of :mod:`symrv.symbolic.fixed_plane` for the sign).
    CMpr : float
        Pitching moment per ``(pd/2V)(rd/2V)``.
    CMzo : float
        Fixed-plane yawing moment (flap).
    alpha_law : str
        Which coefficients are ``sin α`` times their 90° value:
        ``"magnus"`` (C_Mπ/2 and C_Mpπ/2, the default) or ``"all"``
        (:data:`symrv.symbolic.fixed_plane.ALPHA_LAWS`).

    Examples
    --------
    >>> from symrv.autorotation import LargeAngleMoments
    >>> m = LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=14.14)
    >>> m.replace(CMzo=0.2).CMzo
    0.2
    """

    Cnr: float
    CMq: float
    CM_pi2: float = 0.0
    CMp_pi2: float = 0.0
    CMpr: float = 0.0
    CMzo: float = 0.0
    alpha_law: str = "magnus"

    def __post_init__(self) -> None:
        for n in _MOMENT_FIELDS:
            object.__setattr__(self, n, real_value("LargeAngleMoments", n, getattr(self, n)))
        if self.alpha_law not in ("magnus", "all"):
            raise ValueError(
                f"LargeAngleMoments.alpha_law = {self.alpha_law!r}: expected 'magnus' or "
                "'all' (seed 003 sin α laws)"
            )
        if self.Cnr == 0.0:
            raise ValueError(
                "LargeAngleMoments.Cnr = 0.0: the steady yaw rate is forcing/damping, "
                "a non-zero C_nr is required (seed 003 Eqs. 1, 3)"
            )

    def replace(self, **changes: Any) -> LargeAngleMoments:
        """Return a copy with some coefficients changed.

        Parameters
        ----------
        **changes
            Coefficient values.

        Returns
        -------
        LargeAngleMoments
            The modified copy.
        """
        values = {n: getattr(self, n) for n in (*_MOMENT_FIELDS, "alpha_law")}
        values.update(changes)
        return LargeAngleMoments(**values)


@dataclass(frozen=True)
class SeriesAero:
    """Power-series force coefficients of the report's 6-DOF (seed 003 Tables I-II).

    Parameters
    ----------
    CN1, CN3, CN5 : float
        Coefficients of α, α³, α⁵ in ``C_N``; their ratios also define the
        ``sin α`` fit ``σ(α)`` of the moments (Fig. 14).
    Cx0, Cx2 : float
        ``C_x = C_x0 + C_x2 α²`` along +x (the Table's convention).
    CNp1, CNp3, CNp5 : float
        Magnus force ``σ(α)(CNp1 ŝ + CNp3 ŝ³ + CNp5 ŝ⁵)``, ``ŝ = pd/2V``.

    Examples
    --------
    >>> from symrv.autorotation import SeriesAero
    >>> round(SeriesAero(CN1=6.57, CN3=-1.075, CN5=0.0442).normal_force_pi2(), 3)
    6.576
    """

    CN1: float
    CN3: float = 0.0
    CN5: float = 0.0
    Cx0: float = 0.0
    Cx2: float = 0.0
    CNp1: float = 0.0
    CNp3: float = 0.0
    CNp5: float = 0.0

    def __post_init__(self) -> None:
        for n in ("CN1", "CN3", "CN5", "Cx0", "Cx2", "CNp1", "CNp3", "CNp5"):
            object.__setattr__(self, n, real_value("SeriesAero", n, getattr(self, n)))
        if self.CN1 == 0.0:
            raise ValueError("SeriesAero.CN1 = 0.0: the sin α fit needs C_Nα ≠ 0 (Table I/II)")

    def normal_force_pi2(self) -> float:
        """``C_N(π/2)`` of the series (seed 003 Fig. 14 fit).

        Returns
        -------
        float
            The series at α = π/2.
        """
        a = 0.5 * math.pi
        return self.CN1 * a + self.CN3 * a**3 + self.CN5 * a**5


@derived("the compiled strip theory (seed 003)")
def _strip_compiled() -> Any:
    ST = symbolic.strip_theory.ST
    st = symbolic.strip_theory.strip_derivatives()
    names = ("Cnr", "Cnr3", "CMq", "CMp_pi2", "CMpr", "CN_pi2", "CM_pi2")
    args = [ST.x_n, ST.x_b, ST.d, ST.S, ST.CDC, ST.eta, ST.CFp]
    return names, sp.lambdify(args, [getattr(st, n) for n in names], "math")


def strip_coefficients(
    length: float,
    d: float,
    S: float,
    x_cg_from_base: float,
    C_DC: float,
    eta: float = 1.0,
    C_Fp: float = 0.0,
) -> dict[str, float]:
    """Strip-theory derivatives of a circular cylinder at α = 90° (seed 003 App. I).

    Parameters
    ----------
    length : float
        Body length, m.
    d : float
        Diameter, m.
    S : float
        Reference area, m².
    x_cg_from_base : float
        c.g. distance from the base, m (the nose is the other end).
    C_DC : float
        Section cross-flow drag coefficient.
    eta : float, optional
        Finite-length factor (Fig. 10).
    C_Fp : float, optional
        Section Magnus force coefficient per ``pd/2V``.

    Returns
    -------
    dict
        ``Cnr``, ``Cnr3`` (per ``(rd/2V)³``), ``CMq``, ``CMp_pi2``, ``CMpr``, ``CN_pi2``,
        ``CM_pi2``.

    Examples
    --------
    >>> from symrv.autorotation import strip_coefficients
    >>> c = strip_coefficients(4.0, 1.0, 0.785, 2.0, 1.15)
    >>> round(c["CMq"] / c["Cnr"], 12)  # strip theory: C_Mq = 2 C_nr
    2.0
    """
    length, d, S, C_DC, eta = (
        real_value("strip_coefficients", n, v, unit, positive=True)
        for n, v, unit in (
            ("length", length, "m"),
            ("d", d, "m"),
            ("S", S, "m²"),
            ("C_DC", C_DC, ""),
            ("eta", eta, ""),
        )
    )
    xb = real_value("strip_coefficients", "x_cg_from_base", x_cg_from_base, "m")
    if not 0.0 < xb < length:
        raise ValueError(
            f"strip_coefficients.x_cg_from_base = {x_cg_from_base!r} m: expected "
            f"a station inside the body, 0 < x < length = {length!r} m"
        )
    names, f = _strip_compiled()
    values = f(length - xb, xb, d, S, C_DC, eta, real_value("strip_coefficients", "C_Fp", C_Fp))
    return {n: float(v) for n, v in zip(names, values, strict=True)}
