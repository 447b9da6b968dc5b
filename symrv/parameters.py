"""The named parameters of the model: their names and their order, without SymPy.

Every compiled function of symrv that takes the vehicle's parameters takes
them as one vector (CVODES and the compiled extrapolation integrator need a
single parameter input ``p``, and one vector is the cheapest call). That
vector is built and read only through a :class:`ParameterLayout`, by name::

    theta = SIX_DOF.vector(parameter_values(vehicle, density))
    SIX_DOF.index("rho")                      # where rho sits
    par = SIX_DOF.unpack(theta_sx)            # {"m": SX, ..., "CZ0": SX}
    casadi.vertcat(*SIX_DOF.substitute(theta_sx, rho=rho_of_h))

so that no code indexes a parameter vector by position.  The names are the
names of the glossary symbols (:mod:`symrv.symbolic.symbols`, which also
holds their units); :mod:`symrv.symbolic.parameters` turns them into SymPy
symbols where a derivation needs them.

Layouts
-------
``SIX_DOF``
    The 29 parameters of the 6-DOF model (:mod:`symrv.symbolic.six_dof`):
    mass properties, geometry, density and the :class:`symrv.model.Aero`
    coefficients (SI).
``BALL``
    A ball in a circular race (thesis Ch. IV): ``m_b`` (kg), ``x_b`` (m),
    ``rho_b`` (m), ``h_b`` (N·s).
``TWO_BODY``
    ``SIX_DOF`` then ``BALL``, the parameters of the vehicle + ball equations.
    :func:`check_ball` checks a ball's values against the vehicle.
``SYMMETRIC``
    ``SIX_DOF`` then ``I`` (``= I_Y = I_Z``) and ``CN_alpha``: the symbols of
    the symmetric forms (seed 001 trim, the roll-ratio equation).
"""

from __future__ import annotations

__all__ = [
    "BALL",
    "SIX_DOF",
    "SYMMETRIC",
    "TWO_BODY",
    "ParameterLayout",
    "check_ball",
    "parameter_values",
    "parameter_vector",
]

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from symrv.model import Vehicle


@dataclass(frozen=True)
class ParameterLayout:
    """An ordered list of parameter names: the layout of a parameter vector.

    Parameters
    ----------
    names : iterable of str
        The parameter names in their vector order (unique).

    Examples
    --------
    >>> layout = ParameterLayout(("V", "p")).extend("rho")
    >>> layout.index("rho")
    2
    >>> layout.vector({"rho": 1.2, "p": 3.0, "V": 100.0, "unused": 0.0})
    array([100. ,   3. ,   1.2])
    >>> layout.unpack([100.0, 3.0, 1.2])["p"]
    3.0
    """

    names: tuple[str, ...]
    _index: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        names = tuple(self.names)
        if not all(isinstance(n, str) and n for n in names):
            raise TypeError(f"parameter names must be non-empty strings, got {names!r}")
        seen: set[str] = set()
        twice = sorted({n for n in names if n in seen or seen.add(n)})
        if twice:
            raise ValueError(f"parameter names given twice: {', '.join(twice)}")
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "_index", {n: i for i, n in enumerate(names)})

    def __len__(self) -> int:
        return len(self.names)

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __contains__(self, name: object) -> bool:
        return name in self._index

    def extend(self, *names: str) -> ParameterLayout:
        """Return the layout followed by ``names``."""
        return ParameterLayout((*self.names, *names))

    def index(self, name: str) -> int:
        """Position of ``name`` in the vector.

        Raises
        ------
        KeyError
            If ``name`` is not a parameter of the layout.
        """
        try:
            return self._index[name]
        except KeyError:
            raise KeyError(
                f"{name!r} is not a parameter of this layout ({', '.join(self.names)})"
            ) from None

    def ordered(self, values: Mapping[str, Any]) -> list[Any]:
        """The values of the layout's parameters in its order (other keys are ignored).

        Parameters
        ----------
        values : mapping
            Name → value (a number or a CasADi expression).

        Returns
        -------
        list
            ``[values[name] for name in names]``.

        Raises
        ------
        KeyError
            Listing every parameter without a value.
        """
        missing = [n for n in self.names if n not in values]
        if missing:
            raise KeyError(f"no value given for the parameters {', '.join(missing)}")
        return [values[n] for n in self.names]

    def substitute(self, vector: Any, **values: Any) -> list[Any]:
        """The elements of ``vector`` in order, with those named in ``values`` replaced.

        ``casadi.vertcat(*SIX_DOF.substitute(theta, rho=rho_of_h))`` is the
        parameter vector ``theta`` with the density replaced by an expression.

        Raises
        ------
        KeyError
            If a name in ``values`` is not a parameter of the layout.
        """
        for name in values:
            self.index(name)
        return self.ordered({**self.unpack(vector), **values})

    def vector(self, values: Mapping[str, float]) -> np.ndarray:
        """The parameter vector of ``values`` (name → number), as floats.

        Raises
        ------
        KeyError
            Listing every parameter without a value.
        """
        return np.array(self.ordered(values), dtype=float)

    def unpack(self, vector: Any) -> dict[str, Any]:
        """Name → element of a parameter vector (NumPy array, list or CasADi ``SX``/``MX``).

        Raises
        ------
        ValueError
            If the vector's length is not the layout's.
        """
        size = vector.numel() if hasattr(vector, "numel") else len(vector)
        if size != len(self.names):
            raise ValueError(f"a parameter vector of {size} elements for a layout of {len(self)}")
        return {n: vector[i] for n, i in self._index.items()}


#: The :class:`symrv.model.Aero` coefficients of the 6-DOF model.
_AERO = (
    "CA CY_beta CZ_alpha Cm_alpha Cn_beta Cm_q Cn_r Cm_alphadot Cn_betadot "
    "Cm_p_beta Cn_p_alpha Cl_p Cl0 Cm0 Cn0 CY0 CZ0"
).split()
#: The parameters of the 6-DOF model, in the order of its compiled functions: mass
#: properties, geometry, density, then the aerodynamic coefficients.
SIX_DOF = ParameterLayout((*"m Ix Iy Iz Jxy Jxz Jyz y_cg z_cg d S rho".split(), *_AERO))
#: A ball in a circular race (thesis Ch. IV): mass, station, race radius, race damping.
BALL = ParameterLayout(("m_b", "x_b", "rho_b", "h_b"))
#: Vehicle + ball (:mod:`symrv.symbolic.two_body`).
TWO_BODY = SIX_DOF.extend(*BALL)
#: The 6-DOF parameters and those of the symmetric forms: ``I = I_Y = I_Z``, ``CN_alpha``.
SYMMETRIC = SIX_DOF.extend("It", "CN_alpha")


def parameter_values(vehicle: Vehicle, density: float) -> dict[str, float]:
    """The model's parameters for a vehicle and a density, by name (SI).

    The data model of docs/api.md: the :data:`SIX_DOF` parameters, and besides
    them ``CN_alpha`` and, for equal lateral inertias, ``I`` (the symbols of
    the symmetric forms, seed 001).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle; its aerodynamic ``None`` defaults are already resolved.
    density : float
        Air density, kg/m³.

    Returns
    -------
    dict
        Parameter name → value.
    """
    a = vehicle.aero
    values = {
        "m": vehicle.mass,
        "Ix": vehicle.Ix,
        "Iy": vehicle.Iy,
        "Iz": vehicle.Iz,
        "Jxy": vehicle.Jxy,
        "Jxz": vehicle.Jxz,
        "Jyz": vehicle.Jyz,
        "y_cg": vehicle.y_cg,
        "z_cg": vehicle.z_cg,
        "d": vehicle.d,
        "S": vehicle.S,
        "rho": float(density),
        "CN_alpha": a.CN_alpha,
    }
    for name in _AERO:
        values[name] = float(getattr(a, name))
    if vehicle.Iy == vehicle.Iz:
        values["It"] = vehicle.Iy
    return values


def parameter_vector(vehicle: Vehicle, density: float) -> np.ndarray:
    """The :data:`SIX_DOF` parameter vector of a vehicle at a density.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (docs/api.md data model).
    density : float
        Air density, kg/m³.

    Returns
    -------
    numpy.ndarray
        ``SIX_DOF.vector(parameter_values(vehicle, density))``.
    """
    return SIX_DOF.vector(parameter_values(vehicle, density))


def check_ball(
    vehicle: Vehicle,
    m_b: float,
    rho_b: float,
    h_b: float = 0.0,
    *,
    body_radius: float | None = None,
) -> None:
    """Check ball parameters against the vehicle (thesis Ch. IV: ``m_v ≫ m_b``, race inside).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle carrying the race.
    m_b : float
        Ball mass, kg (> 0 and less than the vehicle mass).
    rho_b : float
        Race radius, m (> 0; at most ``body_radius`` when given).
    h_b : float, optional
        Race damping, N·s (≥ 0).
    body_radius : float or None, optional
        Body radius at the race station, m; the race must lie inside it.

    Raises
    ------
    ValueError
        For a ball at least as heavy as the vehicle, a race outside the body
        or of non-positive radius, negative damping, or non-finite input.

    Examples
    --------
    >>> import symrv
    >>> from symrv.parameters import check_ball
    >>> check_ball(symrv.load_vehicle("thesis_table1"), m_b=0.5, rho_b=0.1)
    >>> check_ball(symrv.load_vehicle("thesis_table1"), m_b=0.5, rho_b=-0.1)
    Traceback (most recent call last):
    ...
    ValueError: rho_b = -0.1 m: the race radius must be > 0
    """
    for name, value in (("m_b", m_b), ("rho_b", rho_b), ("h_b", h_b)):
        if not math.isfinite(float(value)):
            raise ValueError(f"{name} = {value!r}: expected a finite number")
    if not m_b > 0:
        raise ValueError(f"m_b = {m_b!r} kg: the ball mass must be > 0")
    if m_b >= vehicle.mass:
        raise ValueError(
            f"m_b = {m_b!r} kg: the ball must be lighter than the vehicle "
            f"(mass {vehicle.mass!r} kg; the thesis takes m_b/m_v ≤ 0.03)"
        )
    if not rho_b > 0:
        raise ValueError(f"rho_b = {rho_b!r} m: the race radius must be > 0")
    if body_radius is not None:
        if not body_radius > 0:
            raise ValueError(f"body_radius = {body_radius!r} m: expected a radius > 0")
        if rho_b > body_radius:
            raise ValueError(
                f"rho_b = {rho_b!r} m: the race lies outside the body (radius "
                f"{body_radius!r} m at the race station)"
            )
    if h_b < 0:
        raise ValueError(f"h_b = {h_b!r} N*s: the race damping must be ≥ 0")
