r"""Data model: aerodynamic coefficients, vehicle, flight condition (SI units).

Three frozen dataclasses describe everything the analyses need:

- :class:`Aero` — the linear aerodynamic model of the seeds (Hodapp & Clark
  1971, Eq. 1; thesis Eqs. 2-7..2-12; Hodapp, unsymmetrical derivatives,
  Eqs. 1–2): force and moment slopes, damping and Magnus derivatives and the
  constant (asymmetry) terms. Rate derivatives are per (q d / 2V),
  (p d / 2V) etc.
- :class:`Vehicle` — mass, the full inertia tensor about the c.g., reference
  length and area, the lateral c.g. offset from the geometric axis and the
  :class:`Aero` model.
- :class:`FlightCondition` — velocity, air density and roll rate.

Conventions (docs/api.md): body axes X (roll), Y, Z at the c.g.; static
stability means ``Cm_alpha < 0`` and ``Cn_beta > 0``; products of inertia
are the positive integrals :math:`J_{xy} = \int xy\,dm` etc., so the
inertia tensor carries :math:`-J` off the diagonal (thesis Eqs. 2-4..2-6).

Defaults that depend on other fields (``None`` → derived value):

================  ===================  =====================================
field             ``None`` means       reason
================  ===================  =====================================
``CY_beta``       ``-CN_alpha``        body of revolution (thesis Eq. 2-16)
``CZ_alpha``      ``-CN_alpha``        body of revolution
``Cn_beta``       ``-Cm_alpha``        body of revolution
``Cn_r``          ``Cm_q``             body of revolution
``Cn_betadot``    ``-Cm_alphadot``     body of revolution
``Cn_p_alpha``    ``Cm_p_beta``        symmetric Magnus pair
``Vehicle.S``     ``π d² / 4``         base area of diameter d
================  ===================  =====================================

**How the defaults are resolved.** ``__post_init__`` replaces every
``None`` by its derived value, so the attribute always holds a number
(``aero.CY_beta`` is a float, ``vehicle.S`` is a float), and records which
fields were derived in the read-only attribute ``defaulted``. The
``replace`` methods (:meth:`Aero.replace`, :meth:`Vehicle.replace`)
re-derive those fields from the changed values, e.g.
``aero.replace(CN_alpha=2.0)`` also changes ``CY_beta`` unless ``CY_beta``
was given explicitly. :meth:`Aero.resolved` returns a copy in which every
value counts as explicit. Use these ``replace`` methods rather than
:func:`dataclasses.replace`, which sees only the resolved numbers and would
therefore keep derived values unchanged.

Invalid input raises :class:`ParameterError` (a :class:`ValueError`) that
names the field, the value and what was expected.
"""

from __future__ import annotations

__all__ = [
    "STANDARD_GRAVITY",
    "Aero",
    "FlightCondition",
    "ParameterError",
    "Vehicle",
    "echo",
    "finite_real",
    "real_value",
]

import difflib
import math
import reprlib
from collections.abc import Mapping
from dataclasses import KW_ONLY, dataclass, field, fields
from typing import Any

import numpy as np

from symrv.atmosphere import ExponentialAtmosphere
from symrv.atmosphere import density as air_density
from symrv.units import _is_real, finite_real, si_value

#: Largest airspeed of a flight condition, m/s: 100 km/s is above any entry speed
#: (interplanetary returns reach about 15 km/s); beyond it ½ρV² is no aerodynamics, and
#: squares of larger numbers leave the float range.
MAX_SPEED = 1e5
#: Largest air density of a flight condition, kg/m³ (ten times water's).
MAX_DENSITY = 1e4
#: Largest |roll rate| of a flight condition, rad/s (about 160 kHz).
MAX_ROLL_RATE = 1e6
#: Standard gravity g0, m/s² (exact; used to convert weights to masses).
STANDARD_GRAVITY = 9.80665


def _clip(text: str, limit: int) -> str:
    return text if len(text) <= limit else f"{text[: limit - 1]}…"


def echo(value: object, limit: int = 80) -> str:
    """``repr(value)`` for an error message, at most ``limit`` characters.

    Never fails and never takes long: a huge integer is described by its
    number of digits (Python refuses to print more than 4300), a long
    string or container is cut.

    Parameters
    ----------
    value : object
        A value read from a file or given on the command line.
    limit : int, optional
        Longest text returned.

    Returns
    -------
    str
        A short representation.

    Examples
    --------
    >>> from symrv.model import echo
    >>> echo(10**5000)
    '<an integer of 5001 digits>'
    >>> echo("x" * 200, limit=12)
    "'xxxxxxxxxx…"
    """
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 200:
        # 2**(n-1) <= |value| < 2**n: it has the digits of 2**(n-1) or one more
        digits = math.floor((value.bit_length() - 1) * math.log10(2)) + 1
        digits += abs(value) >= 10**digits
        return f"<an integer of {digits} digits>"
    if isinstance(value, (list, tuple, dict)) and len(value) > 20:
        kind = type(value).__name__
        return f"<a {kind} of {len(value)} items>"
    try:
        text = reprlib.repr(value) if isinstance(value, (list, tuple, dict, set)) else repr(value)
    except Exception:  # a value whose repr fails
        text = f"<{type(value).__name__}>"
    return _clip(text, limit)


class ParameterError(ValueError):
    """An invalid value for a model field.

    Parameters
    ----------
    owner : str
        Class whose field is invalid (``"Aero"``, ``"Vehicle"``, ...).
    field : str
        Field name.
    value : object
        The offending value.
    expected : str
        What the field expects.

    Attributes
    ----------
    owner, field, value, expected
        As given.
    """

    def __init__(self, owner: str, field: str, value: object, expected: str) -> None:
        self.owner = owner
        self.field = field
        self.value = value
        self.expected = expected
        super().__init__(f"{owner}.{field} = {echo(value)}: expected {expected}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.owner, self.field, self.value, self.expected))


def real_value(
    owner: str, name: str, value: object, unit: str = "", *, positive: bool = False
) -> float:
    """The one check of a physical input: ``value`` as a finite float in the SI ``unit``.

    Every field of the data model and every physical argument of the simulator
    and the autorotation theory goes through it, so that all of them take the
    same inputs and word their errors alike.

    Parameters
    ----------
    owner, name : str
        The class or function and its field or argument (for the message).
    value : object
        A number in ``unit``, a ``"number unit"`` string or a pint quantity.
    unit : str, optional
        The SI unit the input is documented in (a key of
        :data:`symrv.units.UNIT_KINDS`; ``""`` for a dimensionless number).
    positive : bool, optional
        Refuse a value ≤ 0.

    Returns
    -------
    float
        The value in SI.

    Raises
    ------
    ParameterError
        Naming ``owner.name``, the value and what was expected.

    Examples
    --------
    >>> from symrv.model import real_value
    >>> round(real_value("InitialState", "altitude", "180000 ft", "m"), 9)
    54864.0
    >>> real_value("Ball", "mass", "-1 lb", "kg", positive=True)
    Traceback (most recent call last):
    ...
    symrv.model.ParameterError: Ball.mass = '-1 lb': expected a positive finite number (kg)
    """
    try:
        si = si_value(value, unit)
    except ValueError as exc:
        raise ParameterError(owner, name, value, str(exc)) from None
    out = finite_real(si)
    suffix = f" ({unit})" if unit else ""
    if out is None:
        expected = "a finite number" if _is_real(si) else "a real number"
        raise ParameterError(owner, name, value, f"{expected}{suffix}")
    if positive and not out > 0.0:
        raise ParameterError(owner, name, value, f"a positive finite number{suffix}")
    return out


def _suggest(name: str, candidates: list[str]) -> str:
    close = difflib.get_close_matches(name, candidates, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


# --------------------------------------------------------------------------- Aero

#: Derived defaults of :class:`Aero`: field -> (source field, sign).
_AERO_DERIVED: dict[str, tuple[str, float]] = {
    "CY_beta": ("CN_alpha", -1.0),
    "CZ_alpha": ("CN_alpha", -1.0),
    "Cn_beta": ("Cm_alpha", -1.0),
    "Cn_r": ("Cm_q", 1.0),
    "Cn_betadot": ("Cm_alphadot", -1.0),
    "Cn_p_alpha": ("Cm_p_beta", 1.0),
}


@dataclass(frozen=True)
class Aero:
    r"""Linear aerodynamic coefficients of a (nearly) axisymmetric body.

    The force and moment model is that of the seeds (thesis Eqs. 2-7..2-12;
    Hodapp & Clark 1971, Eq. 1; Hodapp, unsymmetrical stability derivatives,
    Eqs. 1–2), in body axes at the c.g.:

    - axial force :math:`-C_A qS`; side force :math:`(C_{Y_\beta}\beta + C_{Y_0}) qS`;
      normal-axis force :math:`(C_{Z_\alpha}\alpha + C_{Z_0}) qS`;
    - roll :math:`(C_{l_p} pd/2V + C_{l_0}) qSd`;
    - pitch :math:`(C_{m_\alpha}\alpha + C_{m_{p\beta}} p\beta d/2V + C_{m_q} qd/2V
      + C_{m_{\dot\alpha}}\dot\alpha d/2V + C_{m_0}) qSd`;
    - yaw :math:`(C_{n_\beta}\beta + C_{n_{p\alpha}} p\alpha d/2V + C_{n_r} rd/2V
      + C_{n_{\dot\beta}}\dot\beta d/2V + C_{n_0}) qSd`.

    All coefficients are dimensionless and default to 0, except the yaw-plane
    ones, whose ``None`` default makes the body axisymmetric (module
    docstring): ``CY_beta``, ``CZ_alpha`` → ``-CN_alpha``; ``Cn_beta`` →
    ``-Cm_alpha``; ``Cn_r`` → ``Cm_q``; ``Cn_betadot`` → ``-Cm_alphadot``;
    ``Cn_p_alpha`` → ``Cm_p_beta``. The instance stores the resolved numbers;
    :attr:`defaulted` lists the fields that were derived.

    Parameters
    ----------
    CA : float
        Axial-force coefficient (positive for drag).
    CN_alpha : float
        Normal-force slope, per rad (positive).
    CY_beta, CZ_alpha : float or None
        Side- and normal-axis force slopes, per rad (negative for a normal body).
    Cm_alpha : float
        Pitching-moment slope, per rad (negative: statically stable).
    Cn_beta : float or None
        Yawing-moment slope, per rad (positive: statically stable).
    Cm_q, Cn_r : float or None
        Pitch and yaw damping derivatives, per (q d/2V), (r d/2V).
    Cm_alphadot, Cn_betadot : float or None
        Moment derivatives with respect to α̇ d/2V and β̇ d/2V.
    Cm_p_beta, Cn_p_alpha : float or None
        Magnus-moment derivatives, per (p d/2V)·β and (p d/2V)·α.
    Cl_p : float
        Roll-damping derivative, per (p d/2V).
    Cl0, Cm0, Cn0 : float
        Constant roll, pitch and yaw moment coefficients (asymmetries).
    CY0, CZ0 : float
        Constant side- and normal-axis force coefficients (asymmetries).
    """

    CA: float = 0.0
    CN_alpha: float = 0.0
    CY_beta: float | None = None
    CZ_alpha: float | None = None
    Cm_alpha: float = 0.0
    Cn_beta: float | None = None
    Cm_q: float = 0.0
    Cn_r: float | None = None
    Cm_alphadot: float = 0.0
    Cn_betadot: float | None = None
    Cm_p_beta: float = 0.0
    Cn_p_alpha: float | None = None
    Cl_p: float = 0.0
    Cl0: float = 0.0
    Cm0: float = 0.0
    Cn0: float = 0.0
    CY0: float = 0.0
    CZ0: float = 0.0
    defaulted: frozenset[str] = field(init=False, repr=False, compare=False)
    """Names of the fields whose value was derived from a ``None`` default."""

    def __post_init__(self) -> None:
        derived: set[str] = set()
        for f in fields(self):
            if not f.init:
                continue
            value = getattr(self, f.name)
            if value is None:
                if f.name not in _AERO_DERIVED:
                    raise ParameterError("Aero", f.name, value, "a real number")
                derived.add(f.name)
                continue
            object.__setattr__(self, f.name, real_value("Aero", f.name, value))
        for name in derived:
            source, sign = _AERO_DERIVED[name]
            object.__setattr__(self, name, sign * getattr(self, source) + 0.0)
        object.__setattr__(self, "defaulted", frozenset(derived))

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of the coefficient fields, in declaration order."""
        return tuple(f.name for f in fields(cls) if f.init)

    def replace(self, **changes: float | None) -> Aero:
        """Return a copy with some coefficients changed.

        Fields that were derived from a ``None`` default (:attr:`defaulted`)
        and are not in ``changes`` are derived again from the new values;
        passing ``None`` for a derivable field makes it derived.

        Parameters
        ----------
        **changes : float or None
            New coefficient values by field name.

        Returns
        -------
        Aero

        Raises
        ------
        TypeError
            For an unknown field name.
        """
        names = self.field_names()
        for key in changes:
            if key not in names:
                raise TypeError(f"Aero has no field {key!r}{_suggest(key, list(names))}")
        values: dict[str, float | None] = {}
        for name in names:
            if name in changes:
                values[name] = changes[name]
            elif name in self.defaulted:
                values[name] = None
            else:
                values[name] = getattr(self, name)
        return Aero(**values)  # type: ignore[arg-type]

    def resolved(self) -> Aero:
        """Return a copy in which every coefficient counts as given explicitly.

        The values are the same; later :meth:`replace` calls no longer
        re-derive the yaw-plane coefficients.

        Returns
        -------
        Aero
        """
        return Aero(**self.to_dict())

    def to_dict(self) -> dict[str, float]:
        """Return the (resolved) coefficients as a plain ``dict``."""
        return {name: getattr(self, name) for name in self.field_names()}

    @property
    def unequal_pairs(self) -> tuple[tuple[str, str], ...]:
        """The ``(pitch-plane field, yaw-plane field)`` pairs off the axisymmetric relation.

        The relation is the yaw field's ``None`` default (``Cn_beta = −Cm_alpha`` …).
        """
        return tuple(
            (source, name)
            for name, (source, sign) in _AERO_DERIVED.items()
            if getattr(self, name) != sign * getattr(self, source) + 0.0
        )

    @property
    def is_axisymmetric(self) -> bool:
        """True if the yaw-plane terms are axisymmetric and the constant terms vanish."""
        constants = all(getattr(self, name) == 0.0 for name in ("Cl0", "Cm0", "Cn0", "CY0", "CZ0"))
        return not self.unequal_pairs and constants


# --------------------------------------------------------------------------- Vehicle

_VEHICLE_UNITS = {
    "mass": "kg",
    "Ix": "kg·m²",
    "Iy": "kg·m²",
    "Iz": "kg·m²",
    "Jxy": "kg·m²",
    "Jxz": "kg·m²",
    "Jyz": "kg·m²",
    "d": "m",
    "S": "m²",
    "y_cg": "m",
    "z_cg": "m",
}


@dataclass(frozen=True)
class Vehicle:
    r"""A rigid re-entry vehicle (SI units).

    Parameters
    ----------
    mass : float
        Mass, kg (> 0).
    Ix, Iy, Iz : float
        Moments of inertia about the body axes through the c.g., kg·m²
        (> 0; each at most the sum of the other two).
    Jxy, Jxz, Jyz : float, keyword-only
        Products of inertia :math:`\int xy\,dm` etc., kg·m² (default 0).
        The inertia tensor has −J off the diagonal (thesis Eqs. 2-4..2-6;
        Hodapp & Clark 1971).
    d : float, keyword-only
        Reference length, m (> 0). Usually the base diameter; the thesis
        (Table I) uses the body length.
    S : float or None, keyword-only
        Reference area, m² (> 0); ``None`` gives π d²/4.
    y_cg, z_cg : float, keyword-only
        Offset of the c.g. from the geometric (aerodynamic) axis, m (Hodapp &
        Clark 1971; the thesis's δY, δZ are −y_cg, −z_cg).
    aero : Aero, keyword-only
        Aerodynamic coefficients (default: all zero).
    name : str, keyword-only
        Label.

    Notes
    -----
    ``S`` is resolved in ``__post_init__``; ``defaulted`` is ``{"S"}`` when it
    was derived, and :meth:`replace` then re-derives it from a new ``d``.
    """

    mass: float
    Ix: float
    Iy: float
    Iz: float
    _: KW_ONLY
    Jxy: float = 0.0
    Jxz: float = 0.0
    Jyz: float = 0.0
    d: float
    S: float | None = None
    y_cg: float = 0.0
    z_cg: float = 0.0
    aero: Aero = field(default_factory=Aero)
    name: str = ""
    defaulted: frozenset[str] = field(init=False, repr=False, compare=False)
    """``{"S"}`` if the reference area was derived from ``d``, else empty."""

    def __post_init__(self) -> None:
        own = "Vehicle"
        for name in ("mass", "Ix", "Iy", "Iz", "d"):
            object.__setattr__(
                self,
                name,
                real_value(own, name, getattr(self, name), _VEHICLE_UNITS[name], positive=True),
            )
        for name in ("Jxy", "Jxz", "Jyz", "y_cg", "z_cg"):
            object.__setattr__(
                self, name, real_value(own, name, getattr(self, name), _VEHICLE_UNITS[name])
            )
        if self.S is None:
            area = 0.25 * math.pi * (self.d * self.d)  # a product overflows to inf, ** raises
            if not math.isfinite(area):
                raise ParameterError(own, "d", self.d, "a diameter whose disc area is finite (m)")
            object.__setattr__(self, "S", area)
            object.__setattr__(self, "defaulted", frozenset({"S"}))
        else:
            object.__setattr__(self, "S", real_value(own, "S", self.S, "m²", positive=True))
            object.__setattr__(self, "defaulted", frozenset())
        if not isinstance(self.aero, Aero):
            raise ParameterError(own, "aero", self.aero, "an Aero instance")
        if not isinstance(self.name, str):
            raise ParameterError(own, "name", self.name, "a string")
        self._check_inertia()

    def _check_inertia(self) -> None:
        """Physical realisability of the inertia tensor.

        Each moment of inertia is at most the sum of the other two (e.g.
        Iy + Iz − Ix = 2∫x² dm ≥ 0), and the second-moment matrix
        ∫ r rᵀ dm = ½ tr(I)·1 − I must be positive semidefinite.
        """
        moments = {"Ix": self.Ix, "Iy": self.Iy, "Iz": self.Iz}
        total = self.Ix + self.Iy + self.Iz
        products = abs(self.Jxy) + abs(self.Jxz) + abs(self.Jyz)
        if not math.isfinite(total + products):
            raise ParameterError(
                "Vehicle",
                "Ix",
                self.Ix,
                "moments and products of inertia whose sum is finite (kg·m²)",
            )
        tol = 1e-12 * total
        for name, value in moments.items():
            others = [k for k in moments if k != name]
            bound = moments[others[0]] + moments[others[1]]
            # strict: equality would put all mass in a plane through the c.g. (a flat disc)
            if not value < bound - tol:
                raise ParameterError(
                    "Vehicle",
                    name,
                    value,
                    f"{name} < {others[0]} + {others[1]} = {bound!r} kg·m² "
                    "(strict triangle inequality of moments of inertia: a body with volume)",
                )
        second = 0.5 * total * np.eye(3) - self.inertia_tensor
        lowest = float(np.linalg.eigvalsh(second)[0])
        if lowest < -tol:
            products = {"Jxy": self.Jxy, "Jxz": self.Jxz, "Jyz": self.Jyz}
            worst = max(products, key=lambda k: abs(products[k]))
            raise ParameterError(
                "Vehicle",
                worst,
                products[worst],
                "products of inertia small enough that the second-moment matrix "
                f"½ tr(I)·1 − I is positive semidefinite (its lowest eigenvalue is {lowest!r})",
            )

    # ------------------------------------------------------------------ copies

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of the constructor fields, in declaration order."""
        return tuple(f.name for f in fields(cls) if f.init and f.name != "_")

    def replace(self, **changes: Any) -> Vehicle:
        """Return a modified copy.

        Nested aerodynamic coefficients are given as ``aero__<field>``, e.g.
        ``vehicle.replace(aero__Cm0=0.002, z_cg=1e-3)``; they apply on top of
        ``aero`` if that is given too (:meth:`Aero.replace` semantics, so
        derived yaw-plane coefficients follow their pitch-plane values). A
        reference area derived from ``d`` is derived again unless ``S`` is
        changed.

        Parameters
        ----------
        **changes
            New field values.

        Returns
        -------
        Vehicle

        Raises
        ------
        TypeError
            For an unknown field name.
        """
        names = self.field_names()
        aero_changes: dict[str, Any] = {}
        own: dict[str, Any] = {}
        for key, value in changes.items():
            if key.startswith("aero__"):
                aero_changes[key[len("aero__") :]] = value
            elif key in names:
                own[key] = value
            else:
                candidates = list(names) + [f"aero__{n}" for n in Aero.field_names()]
                raise TypeError(f"Vehicle has no field {key!r}{_suggest(key, candidates)}")
        values = {name: getattr(self, name) for name in names}
        if "S" in self.defaulted:
            values["S"] = None
        values.update(own)
        if aero_changes:
            base = values["aero"]
            if not isinstance(base, Aero):
                raise ParameterError("Vehicle", "aero", base, "an Aero instance")
            values["aero"] = base.replace(**aero_changes)
        return Vehicle(**values)

    def to_dict(self) -> dict[str, Any]:
        """Return the fields as a plain ``dict`` (``aero`` as a nested ``dict``)."""
        out: dict[str, Any] = {name: getattr(self, name) for name in self.field_names()}
        out["aero"] = self.aero.to_dict()
        return out

    # ------------------------------------------------------------ derived data

    @property
    def inertia_tensor(self) -> np.ndarray:
        """Inertia tensor about the c.g. in body axes, kg·m² (3×3, −J off the diagonal)."""
        return np.array(
            [
                [self.Ix, -self.Jxy, -self.Jxz],
                [-self.Jxy, self.Iy, -self.Jyz],
                [-self.Jxz, -self.Jyz, self.Iz],
            ]
        )

    @property
    def transverse_inertia(self) -> float:
        """Mean transverse moment of inertia I = (Iy + Iz)/2, kg·m²."""
        return 0.5 * (self.Iy + self.Iz)

    @property
    def axial_ratio(self) -> float:
        """Inertia ratio χ = Ix / I with I = (Iy + Iz)/2 (the seeds' I_X/I)."""
        return self.Ix / self.transverse_inertia

    @property
    def principal_moments(self) -> np.ndarray:
        """Principal moments of inertia, ascending, kg·m²."""
        return np.linalg.eigvalsh(self.inertia_tensor)

    @property
    def principal_axis_inclination(self) -> complex:
        """Small-angle inclination δ_β + iδ_α of the principal roll axis, rad.

        δ_β = J_xy/(I_y − I_x), δ_α = J_xz/(I_z − I_x) (Hodapp,
        unsymmetrical derivatives; Hodapp & Clark 1971 with I_y = I_z;
        thesis Eq. 2-22): the principal X axis points along
        (1, δ_β, δ_α) in body axes.
        """
        return complex(self.Jxy / (self.Iy - self.Ix), self.Jxz / (self.Iz - self.Ix))

    @property
    def cg_offset(self) -> complex:
        """Lateral c.g. offset y_cg + i z_cg from the geometric axis, m."""
        return complex(self.y_cg, self.z_cg)

    @property
    def ballistic_coefficient(self) -> float:
        """W/(C_A S) = m g0 / (C_A S), Pa (Glover 1965; Hodapp, RVRTV ≈ 5.27e4 Pa)."""
        if self.aero.CA == 0.0:
            raise ValueError("ballistic coefficient undefined: aero.CA = 0")
        return self.mass * STANDARD_GRAVITY / (self.aero.CA * self.S)

    @property
    def static_margin(self) -> float:
        """Static margin −Cm_alpha / CN_alpha in units of d (c.p. aft of c.g. > 0)."""
        if self.aero.CN_alpha == 0.0:
            raise ValueError("static margin undefined: aero.CN_alpha = 0")
        return -self.aero.Cm_alpha / self.aero.CN_alpha

    @property
    def is_axisymmetric(self) -> bool:
        """True for Iy = Iz, no products of inertia or c.g. offset, axisymmetric aero."""
        return (
            self.Iy == self.Iz
            and self.Jxy == self.Jxz == self.Jyz == 0.0
            and self.y_cg == self.z_cg == 0.0
            and self.aero.is_axisymmetric
        )


# ------------------------------------------------------------------ FlightCondition


@dataclass(frozen=True)
class FlightCondition:
    """Velocity, air density and roll rate at one point of a trajectory.

    Parameters
    ----------
    velocity : float
        Speed relative to the air, m/s (> 0).
    density : float
        Air density, kg/m³ (≥ 0; 0 is the vacuum limit).
    roll_rate : float
        Body roll rate p, rad/s (either sign).
    """

    velocity: float
    density: float
    roll_rate: float

    def __post_init__(self) -> None:
        own = "FlightCondition"
        speed = real_value(own, "velocity", self.velocity, "m/s", positive=True)
        if speed > MAX_SPEED:
            raise ParameterError(own, "velocity", self.velocity, f"a speed ≤ {MAX_SPEED:g} m/s")
        object.__setattr__(self, "velocity", speed)
        rho = real_value(own, "density", self.density, "kg/m³")
        if not 0.0 <= rho <= MAX_DENSITY:
            raise ParameterError(
                own, "density", self.density, f"a density from 0 to {MAX_DENSITY:g} kg/m³"
            )
        object.__setattr__(self, "density", rho)
        p = real_value(own, "roll_rate", self.roll_rate, "rad/s")
        if abs(p) > MAX_ROLL_RATE:
            raise ParameterError(own, "roll_rate", self.roll_rate, f"|p| ≤ {MAX_ROLL_RATE:g} rad/s")
        object.__setattr__(self, "roll_rate", p)

    @property
    def dynamic_pressure(self) -> float:
        """Dynamic pressure q' = ½ ρ V², Pa."""
        return 0.5 * self.density * self.velocity**2

    @classmethod
    def from_altitude(
        cls,
        h: float,
        velocity: float,
        roll_rate: float,
        atmosphere: str | ExponentialAtmosphere = "us1976",
    ) -> FlightCondition:
        """Build a flight condition with the density of an atmosphere model.

        Parameters
        ----------
        h : float
            Geometric altitude, m.
        velocity : float
            Speed, m/s.
        roll_rate : float
            Roll rate, rad/s.
        atmosphere : str or ExponentialAtmosphere
            A name from :func:`symrv.atmosphere.names` (``"us1976"``,
            ``"exponential"`` — the thesis's ρ = ρ0 exp(−h/H), App. B) or an
            :class:`~symrv.atmosphere.ExponentialAtmosphere`.

        Returns
        -------
        FlightCondition
        """
        h = real_value("FlightCondition", "altitude", h, "m")
        return cls(
            velocity=velocity, density=float(air_density(h, atmosphere)), roll_rate=roll_rate
        )

    def replace(self, **changes: float) -> FlightCondition:
        """Return a copy with some fields changed.

        Parameters
        ----------
        **changes : float
            ``velocity``, ``density`` and/or ``roll_rate``.

        Returns
        -------
        FlightCondition
        """
        values: Mapping[str, float] = {
            "velocity": self.velocity,
            "density": self.density,
            "roll_rate": self.roll_rate,
        }
        for key in changes:
            if key not in values:
                raise TypeError(
                    f"FlightCondition has no field {key!r}{_suggest(key, list(values))}"
                )
        return FlightCondition(**{**values, **changes})
