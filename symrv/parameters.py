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
``SYMMETRIC``
    ``SIX_DOF`` then ``I`` (``= I_Y = I_Z``) and ``CN_alpha``: the symbols of
    the symmetric forms (seed 001 trim, the roll-ratio equation).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from symrv.model import Vehicle

__all__ = [
    "BALL",
    "SIX_DOF",
    "SYMMETRIC",
    "TWO_BODY",
    "ParameterLayout",
    "parameter_values",
    "parameter_vector",
]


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
SYMMETRIC = SIX_DOF.extend("I", "CN_alpha")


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
        values["I"] = vehicle.Iy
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
