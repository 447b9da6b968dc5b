"""What a study draws: the dispersible parameters, their distributions and streams.

The parameters (:data:`PARAMETERS`: the vehicle's mass properties, every
field of :class:`~symrv.model.Aero`, the principal-axis tilts and the initial
state) and the distributions (:data:`DISTRIBUTIONS`) are listed, with what
each takes, in the study-file layout of :mod:`symrv.montecarlo.study`. A
drawn value replaces the nominal one.

Random numbers: each dispersed parameter draws from its own stream,
``numpy.random.default_rng(SeedSequence(seed, spawn_key=(k,)))`` with ``k``
a fixed hash of the parameter's name (:meth:`Dispersion.draw`). The draws
therefore depend only on the seed, the parameter and its distribution: not
on the order of the file, on the other dispersions, on the chunking or on
the executor.
"""

from __future__ import annotations

__all__ = ["DISTRIBUTIONS", "PARAMETERS", "Dispersion"]

import dataclasses
import hashlib
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from symrv.config.vehicle import _MASS_FIELDS
from symrv.model import Aero, Vehicle
from symrv.simulate import InitialState

#: Distribution name → its parameters, in order.
DISTRIBUTIONS: dict[str, tuple[str, ...]] = {
    "normal": ("mean", "sd"),
    "uniform": ("low", "high"),
    "fixed": ("value",),
}

_CONSTANT_COEFFICIENTS = ("CA", "Cl0", "Cm0", "Cn0", "CY0", "CZ0")
_VEHICLE_KINDS: dict[str, str] = dict(_MASS_FIELDS)  # the vehicle file's mass properties
_AERO_KINDS: dict[str, str] = {
    name: ("coefficient" if name in _CONSTANT_COEFFICIENTS else "per_radian")
    for name in Aero.field_names()
}
#: Principal-axis tilt → (product of inertia it sets, lateral moment).
_TILTS: dict[str, tuple[str, str]] = {
    "principal_axis_tilt_xz": ("Jxz", "Iz"),
    "principal_axis_tilt_xy": ("Jxy", "Iy"),
}
_INITIAL_KINDS: dict[str, str] = {
    "altitude": "length",
    "velocity": "speed",
    "flight_path_angle": "angle",
    "heading": "angle",
    "bank": "angle",
    "alpha": "angle",
    "beta": "angle",
    "p": "angular_rate",
    "q": "angular_rate",
    "r": "angular_rate",
}

#: Dispersible parameter → (group ``"vehicle"`` or ``"initial"``, kind of quantity).
PARAMETERS: dict[str, tuple[str, str]] = {
    **{k: ("vehicle", v) for k, v in _VEHICLE_KINDS.items()},
    **{k: ("vehicle", v) for k, v in _AERO_KINDS.items()},
    **{k: ("vehicle", "angle") for k in _TILTS},
    **{k: ("initial", v) for k, v in _INITIAL_KINDS.items()},
}


@dataclass(frozen=True)
class Dispersion:
    """One dispersed parameter and its distribution (SI values).

    Parameters
    ----------
    parameter : str
        A name of :data:`PARAMETERS`.
    distribution : str
        ``"normal"``, ``"uniform"`` or ``"fixed"``.
    arguments : tuple of float
        The distribution's parameters in the order of :data:`DISTRIBUTIONS`
        (``(mean, sd)``, ``(low, high)`` or ``(value,)``), SI units.
    """

    parameter: str
    distribution: str
    arguments: tuple[float, ...]

    def __post_init__(self) -> None:
        if self.parameter not in PARAMETERS:
            raise ValueError(f"Dispersion.parameter = {self.parameter!r}: unknown parameter")
        names = DISTRIBUTIONS.get(self.distribution)
        if names is None:
            raise ValueError(
                f"Dispersion.distribution = {self.distribution!r}: expected one of "
                f"{', '.join(DISTRIBUTIONS)}"
            )
        args = tuple(float(a) for a in self.arguments)
        if len(args) != len(names) or not all(math.isfinite(a) for a in args):
            raise ValueError(
                f"Dispersion.arguments = {self.arguments!r}: expected finite ({', '.join(names)})"
            )
        if self.distribution == "normal" and args[1] < 0:
            raise ValueError(f"Dispersion.arguments = {args!r}: expected sd ≥ 0")
        if self.distribution == "uniform" and args[1] < args[0]:
            raise ValueError(f"Dispersion.arguments = {args!r}: expected high ≥ low")
        object.__setattr__(self, "arguments", args)

    @property
    def parameters(self) -> dict[str, float]:
        """The distribution's parameters by name."""
        return dict(zip(DISTRIBUTIONS[self.distribution], self.arguments, strict=True))

    def draw(self, seed: int, n: int) -> np.ndarray:
        """Draw ``n`` values from this parameter's own stream of ``seed``.

        Parameters
        ----------
        seed : int
            The study's seed (≥ 0).
        n : int
            Number of values.

        Returns
        -------
        numpy.ndarray
            ``n`` float64 values.
        """
        if self.distribution == "fixed":
            return np.full(n, self.arguments[0])
        stream = np.random.SeedSequence(seed, spawn_key=(_stream(self.parameter),))
        rng = np.random.default_rng(stream)
        if self.distribution == "normal":
            return rng.normal(self.arguments[0], self.arguments[1], n)
        return rng.uniform(self.arguments[0], self.arguments[1], n)


def _stream(name: str) -> int:
    """A fixed 64-bit key of a parameter name (independent of Python's hash seed)."""
    return int.from_bytes(hashlib.sha256(name.encode("utf-8")).digest()[:8], "little")


def _apply(
    vehicle: Vehicle, initial: InitialState, values: Mapping[str, float]
) -> tuple[Vehicle, InitialState]:
    changes: dict[str, float] = {}
    tilts: dict[str, float] = {}
    state: dict[str, float] = {}
    for name, value in values.items():
        group, _ = PARAMETERS[name]
        if group == "initial":
            state[name] = float(value)
        elif name in _TILTS:
            tilts[name] = float(value)
        elif name in _AERO_KINDS:
            changes[f"aero__{name}"] = float(value)
        else:
            changes[name] = float(value)
    # a tilt's product of inertia follows the sample's moments: one Vehicle (one
    # validation) for the sample, not one with its moments and one with its products
    for name, eps in tilts.items():
        product, lateral = _TILTS[name]
        if not abs(eps) < 0.25 * math.pi:
            raise ValueError(f"{name} = {eps!r}: expected |ε| < 45 deg")
        moment = changes.get(lateral, getattr(vehicle, lateral))
        ix = changes.get("Ix", vehicle.Ix)
        changes[product] = 0.5 * (moment - ix) * math.tan(2 * eps)
    if changes:
        vehicle = vehicle.replace(**changes)
    if state:
        initial = dataclasses.replace(initial, **state)
    return vehicle, initial
