"""Dispersion-study files: TOML with units, validated into :class:`MonteCarloConfig`.

A Monte Carlo configuration names a vehicle, its nominal initial state and
simulation settings, and the distributions from which asymmetries and
initial conditions are drawn. Quantities follow :mod:`symrv.config`: a
number is SI (kg, m, s, m/s, rad, rad/s), a string is ``"number unit"``
(``"0.5 mm"``, ``"0.1 deg"``, ``"1080 deg/s"``, ``"3 turn/s"``) and is never
evaluated as code.

Layout::

    title = "RVRTV roll lock-in"      # optional: label
    seed = 1971                       # required: integer ≥ 0
    samples = 500                     # required: number of trajectories
    chunk_size = 25                   # optional: trajectories per task and file

    [vehicle]                         # required table
    name = "rvrtv"                    # catalogue name or vehicle file (relative
                                      #   to this file)
    z_cg = "0.00125 m"                # optional nominal changes: any parameter
    Cm0 = 0.0                         #   of the vehicle group below

    [initial]                         # required: nominal initial state
    altitude = "180000 ft"            # required, length
    velocity = "21600 ft/s"           # required, speed
    flight_path_angle = "-20.6 deg"   # optional (default 0): γ, heading, bank,
    p = "1080 deg/s"                  #   alpha (w/V), beta (v/V), p, q, r

    [simulation]                      # six_dof settings
    t_end = "40 s"                    # required
    mode = "straight"                 # "full" (default), "straight" or "frozen"
    atmosphere = "us1976"             # "us1976", "exponential" or a density (kg/m³)
    earth = "flat"                    # "full" mode: "flat", "spherical", "none"
    integrator = "extrapolation"      # default (compiled, thread-parallel); or "cvodes" ...
    rtol = 1e-8                       # default 1e-8 (atol likewise)
    n_out = 401                       # output times (the lock-in test's grid)
    stop_altitude = 0.0               # length, or false: never
    max_total_alpha = "80 deg"        # angle, or false: never

    [lock_in]                         # optional: the lock-in criterion
    band = 0.1                        # | |λ| − 1 | ≤ band ...
    dwell = "3 s"                     # ... for at least this long

    [statistics]                      # optional
    confidence = 0.95                 # level of the confidence intervals

    [dispersions]                     # optional: one entry per drawn parameter
    z_cg = { distribution = "normal", mean = "0 mm", sd = "0.5 mm" }
    Cm0 = { distribution = "uniform", low = -5e-4, high = 5e-4 }
    principal_axis_tilt_xz = { distribution = "normal", mean = 0.0, sd = "0.2 deg" }
    p = { distribution = "fixed", value = "1100 deg/s" }

Distributions: ``normal`` (``mean``, ``sd`` ≥ 0), ``uniform`` (``low``,
``high`` ≥ ``low``) and ``fixed`` (``value``); each parameter takes the
dimension of the dispersed quantity. A drawn value replaces the nominal one.

Parameters (:data:`PARAMETERS`): of the vehicle — ``mass``, ``Ix``, ``Iy``,
``Iz``, ``Jxy``, ``Jxz``, ``Jyz``, ``y_cg``, ``z_cg``, every field of
:class:`~symrv.model.Aero` (``Cm0``, ``Cn0``, ``Cl0``, ``CY0``, ``CZ0``,
``Cm_alpha``, ``Cl_p``, ...) and the principal-axis tilts
``principal_axis_tilt_xz`` (ε in the X–Z plane, sets
``Jxz = ½ (Iz − Ix) tan 2ε``) and ``principal_axis_tilt_xy`` (sets
``Jxy = ½ (Iy − Ix) tan 2ε``); of the initial state — ``altitude``,
``velocity``, ``flight_path_angle``, ``heading``, ``bank``, ``alpha``,
``beta`` (the simulator's ``w/V`` and ``v/V``, given as angles), ``p``,
``q``, ``r``.

Random numbers: each dispersed parameter draws from its own stream,
``numpy.random.default_rng(SeedSequence(seed, spawn_key=(k,)))`` with ``k``
a fixed hash of the parameter's name, all up front. The draws therefore
depend only on the seed, the parameter and its distribution: not on the
order of the file, on the other dispersions, on the chunking or on the
executor.

Limits (:data:`LIMITS`): ``samples`` and ``chunk_size`` at most 10⁶ (the
per-sample records are held in memory, about 1 kB each), ``seed`` below
2⁶⁴, ``n_out`` at most 10⁵ (each trajectory holds ``n_out`` rows of every
output), ``t_end`` at most 10⁵ s, ``rtol`` in [1e-14, 0.1], ``atol`` in
(0, 1], a constant density at most 100 kg/m³, ``max_total_alpha`` at most
180°, the vehicle name at most 1024 characters and the title at most 200
(one line).

Every problem — an unknown key or distribution (with the closest valid name
suggested), a missing key, a wrong unit or type, a non-finite or too large
number (an integer too large for a float included), a value outside its
limits, a negative width (``sd < 0``, ``high < low``), a nominal initial
altitude at or below ``stop_altitude`` — raises
:class:`~symrv.config.ConfigError` naming the file, the key, the value
(its representation cut to 80 characters) and what was expected, before any
integration. :func:`symrv.numeric.montecarlo.run_montecarlo` then draws
the samples and checks every vehicle and initial state
(:meth:`MonteCarloConfig.invalid_samples`) before integrating: dispersions
that make every sample invalid are a :class:`~symrv.config.ConfigError`
naming the dispersion.
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from symrv.config import (
    _MASS_FIELDS,
    ConfigError,
    _table,
    _unknown,
    echo,
    load_vehicle,
    parse_quantity,
    read_toml,
)
from symrv.model import Aero, ParameterError, Vehicle
from symrv.simulate import ATMOSPHERES, EARTH_MODELS, INTEGRATORS, InitialState

__all__ = [
    "DISTRIBUTIONS",
    "LIMITS",
    "PARAMETERS",
    "Dispersion",
    "LockInCriterion",
    "MonteCarloConfig",
    "SimulationSettings",
    "parse_value",
]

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

_TOP_LEVEL = (
    "title",
    "seed",
    "samples",
    "chunk_size",
    "vehicle",
    "initial",
    "simulation",
    "lock_in",
    "statistics",
    "dispersions",
)
_SIMULATION_KEYS = (
    "t_end",
    "mode",
    "atmosphere",
    "earth",
    "integrator",
    "method",
    "rtol",
    "atol",
    "n_out",
    "stop_altitude",
    "max_total_alpha",
)
_MODES = ("full", "straight", "frozen")
_FORMAT = "symrv-montecarlo/1"

#: Bounds of a study's sizes and settings (module docstring).
LIMITS: dict[str, float] = {
    "samples": 10**6,
    "chunk_size": 10**6,
    "seed": 2**64 - 1,
    "n_out": 10**5,
    "t_end": 1e5,  # s
    "rtol_min": 1e-14,
    "rtol_max": 0.1,
    "atol_max": 1.0,
    "density": 100.0,  # kg/m³, a constant atmosphere
    "max_total_alpha": math.pi,  # rad
    "vehicle_name": 1024,  # characters
    "title": 200,  # characters
}


# ----------------------------------------------------------------- quantities


def parse_value(value: object, kind: str) -> float:
    """Convert a configuration value to its SI number.

    Parameters
    ----------
    value : object
        A number (taken as SI) or a string ``"number unit"``.
    kind : str
        A kind of :func:`symrv.config.parse_quantity` (``"length"``,
        ``"angle"``, ``"time"``, ``"speed"``, ``"angular_rate"`` — an angle
        per time such as ``"deg/s"``, ``"turn/s"`` or ``"rpm"``; ``Hz`` and
        ``1/s`` are ambiguous and refused — ...).

    Returns
    -------
    float
        The value in SI units.

    Raises
    ------
    ValueError
        With the expectation as its message.
    """
    return parse_quantity(value, kind)


def _describe(kind: str) -> str:
    from symrv.config import _KINDS

    return _KINDS[kind].describe()


# ------------------------------------------------------------------ records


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


def _real(x: object) -> bool:
    """A finite real number (not a boolean)."""
    if isinstance(x, bool) or not isinstance(x, int | float | np.integer | np.floating):
        return False
    try:
        return math.isfinite(x)
    except OverflowError:  # an integer too large for a float
        return False


def _stream(name: str) -> int:
    """A fixed 64-bit key of a parameter name (independent of Python's hash seed)."""
    return int.from_bytes(hashlib.sha256(name.encode("utf-8")).digest()[:8], "little")


@dataclass(frozen=True)
class LockInCriterion:
    """Roll lock-in: ``| |λ| − 1 | ≤ band`` for at least ``dwell`` seconds.

    ``λ = p/p_cr`` is the roll-rate ratio (``p_cr`` the pitch natural
    frequency, :attr:`symrv.simulate.Trajectory.states`). A trajectory is
    locked in when some run of consecutive output times at which λ is
    defined and ``| |λ| − 1 | ≤ band`` spans at least ``dwell`` seconds
    from its first to its last output time (see
    :func:`symrv.numeric.montecarlo.detect_lock_in`).

    Parameters
    ----------
    band : float, optional
        Half-width of the resonance band in λ (0 < band < 1; default 0.1).
    dwell : float, optional
        Least time in the band, s (> 0; default 3 s, about three times the
        time a nominal RVRTV entry, γ = −20.6°, takes to pass through a
        ±0.1 band).
    """

    band: float = 0.1
    dwell: float = 3.0

    def __post_init__(self) -> None:
        band, dwell = float(self.band), float(self.dwell)
        if not 0.0 < band < 1.0:
            raise ValueError(f"LockInCriterion.band = {self.band!r}: expected 0 < band < 1")
        if not (math.isfinite(dwell) and dwell > 0.0):
            raise ValueError(f"LockInCriterion.dwell = {self.dwell!r}: expected a time > 0 s")
        object.__setattr__(self, "band", band)
        object.__setattr__(self, "dwell", dwell)


@dataclass(frozen=True)
class SimulationSettings:
    """Settings of :func:`symrv.simulate.six_dof` for every sample.

    Parameters
    ----------
    t_end : float
        Final time, s.
    mode : str, optional
        ``"full"`` (default), ``"straight"`` or ``"frozen"``.
    atmosphere : str or float, optional
        ``"us1976"`` (default), ``"exponential"`` or a density in kg/m³.
    earth : str, optional
        ``"flat"`` (default), ``"spherical"`` or ``"none"`` (``"full"`` mode).
    integrator, method : str, optional
        ``"extrapolation"`` (the compiled integrator, which also runs in
        parallel threads) and ``"adams"`` (CVODES only) by default.
    rtol, atol : float, optional
        Tolerances (default 1e-8).
    n_out : int, optional
        Output times over ``[0, t_end]`` (default 401).
    stop_altitude : float or None, optional
        Ground event altitude, m (default 0; ``None``: never).
    max_total_alpha : float or None, optional
        Divergence bound of the total angle of attack, rad (default 80°).
    """

    t_end: float
    mode: str = "full"
    atmosphere: str | float = "us1976"
    earth: str = "flat"
    integrator: str = "extrapolation"
    method: str = "adams"
    rtol: float = 1e-8
    atol: float = 1e-8
    n_out: int = 401
    stop_altitude: float | None = 0.0
    max_total_alpha: float | None = math.radians(80.0)

    def __post_init__(self) -> None:
        def bad(name: str, expected: str) -> ValueError:
            value = echo(getattr(self, name))
            return ValueError(f"SimulationSettings.{name} = {value}: expected {expected}")

        if not _real(self.t_end) or not 0 < self.t_end <= LIMITS["t_end"]:
            raise bad("t_end", f"a time 0 < t_end ≤ {LIMITS['t_end']:g} s")
        n_out = self.n_out
        if (
            isinstance(n_out, bool)
            or not isinstance(n_out, int | np.integer)
            or not (2 <= n_out <= LIMITS["n_out"])
        ):
            raise bad("n_out", f"an integer 2 ≤ n_out ≤ {int(LIMITS['n_out'])}")
        atm = self.atmosphere
        if isinstance(atm, str):
            if atm not in ATMOSPHERES:
                raise bad("atmosphere", f"one of {', '.join(map(repr, ATMOSPHERES))}")
        elif not _real(atm) or not 0 <= atm <= LIMITS["density"]:
            raise bad("atmosphere", f"a model name or a density 0 ≤ ρ ≤ {LIMITS['density']:g}")
        if self.mode not in _MODES:
            raise bad("mode", f"one of {', '.join(map(repr, _MODES))}")
        for name in ("rtol", "atol"):
            if not _real(getattr(self, name)) or not getattr(self, name) > 0:
                raise bad(name, "a tolerance > 0")

    def kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :func:`symrv.simulate.six_dof` (all but vehicle, initial)."""
        return dataclasses.asdict(self)


# ------------------------------------------------------------------- config


@dataclass(frozen=True)
class MonteCarloConfig:
    """A validated dispersion study.

    Build it with :meth:`from_toml` or :meth:`from_mapping` (layout in the
    module docstring) or directly.

    Parameters
    ----------
    vehicle : Vehicle
        Nominal vehicle (nominal changes of the file applied).
    initial : InitialState
        Nominal initial state.
    simulation : SimulationSettings
        Integration settings.
    dispersions : tuple of Dispersion
        The drawn parameters.
    samples : int
        Number of trajectories.
    seed : int
        Seed of the random streams (≥ 0).
    chunk_size : int, optional
        Trajectories per task and per result file (default 25).
    lock_in : LockInCriterion, optional
        The lock-in definition.
    confidence : float, optional
        Level of the confidence intervals (default 0.95).
    title : str, optional
        Label.
    source : str, optional
        Origin (file name) for messages.
    """

    vehicle: Vehicle
    initial: InitialState
    simulation: SimulationSettings
    dispersions: tuple[Dispersion, ...]
    samples: int
    seed: int
    chunk_size: int = 25
    lock_in: LockInCriterion = field(default_factory=LockInCriterion)
    confidence: float = 0.95
    title: str = ""
    source: str = field(default="<mapping>", compare=False)

    def __post_init__(self) -> None:
        for name, low in (("samples", 1), ("chunk_size", 1), ("seed", 0)):
            value, high = getattr(self, name), int(LIMITS[name])
            if (
                isinstance(value, bool)
                or not isinstance(value, int | np.integer)
                or not low <= value <= high
            ):
                raise ValueError(
                    f"MonteCarloConfig.{name} = {echo(value)}: expected an integer "
                    f"{low} ≤ {name} ≤ {high}"
                )
        if not 0.0 < float(self.confidence) < 1.0:
            raise ValueError(
                f"MonteCarloConfig.confidence = {self.confidence!r}: expected 0 < confidence < 1"
            )
        object.__setattr__(self, "dispersions", tuple(self.dispersions))
        seen: set[str] = set()
        for d in self.dispersions:
            if d.parameter in seen:
                raise ValueError(f"MonteCarloConfig: {d.parameter!r} is dispersed twice")
            seen.add(d.parameter)
        for tilt, (product, _) in _TILTS.items():
            if tilt in seen and product in seen:
                raise ValueError(
                    f"MonteCarloConfig: {tilt!r} and {product!r} set the same product of inertia"
                )

    # ---------------------------------------------------------- constructors

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str]) -> MonteCarloConfig:
        """Read a configuration file.

        Parameters
        ----------
        path : str or os.PathLike
            The TOML file (layout in the module docstring).

        Returns
        -------
        MonteCarloConfig

        Raises
        ------
        ConfigError
            For a missing or unreadable file, invalid TOML or invalid content.
        """
        p = Path(path)
        return cls.from_mapping(read_toml(p), source=str(p), base_dir=p.resolve().parent)

    @classmethod
    def from_mapping(
        cls,
        data: Mapping[str, Any],
        source: str = "<mapping>",
        base_dir: str | os.PathLike[str] | None = None,
    ) -> MonteCarloConfig:
        """Validate a parsed configuration.

        Parameters
        ----------
        data : Mapping
            The parsed TOML document (layout in the module docstring).
        source : str, optional
            Label of the origin used in error messages.
        base_dir : path-like, optional
            Directory against which a relative vehicle file is resolved
            (default: the working directory).

        Returns
        -------
        MonteCarloConfig

        Raises
        ------
        ConfigError
            For any invalid content.
        """
        return _from_mapping(data, source, Path(base_dir) if base_dir is not None else None)

    # ------------------------------------------------------------- samples

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """Names of the dispersed parameters, sorted."""
        return tuple(sorted(d.parameter for d in self.dispersions))

    def draw(self) -> dict[str, np.ndarray]:
        """Draw every sample's parameters, up front.

        Returns
        -------
        dict of str to numpy.ndarray
            Parameter name → ``samples`` values (SI), in :attr:`parameter_names` order.
        """
        by_name = {d.parameter: d for d in self.dispersions}
        return {name: by_name[name].draw(self.seed, self.samples) for name in self.parameter_names}

    def sample_inputs(self, values: Mapping[str, float]) -> tuple[Vehicle, InitialState]:
        """The vehicle and initial state of one sample.

        Parameters
        ----------
        values : Mapping
            Drawn parameter values (SI) by name.

        Returns
        -------
        (Vehicle, InitialState)

        Raises
        ------
        ValueError
            If the values make an invalid vehicle or state (e.g. an inertia
            tensor that is not realisable, a negative altitude).
        """
        vehicle, initial = _apply(self.vehicle, self.initial, values)
        sim = self.simulation
        from symrv.simulate import _US1976_TOP

        if sim.atmosphere == "us1976" and initial.altitude > _US1976_TOP:
            raise ValueError(
                f"InitialState.altitude = {initial.altitude!r}: expected an altitude ≤ "
                f"{_US1976_TOP:.0f} m, the top of the us1976 atmosphere"
            )
        if sim.mode in ("full", "straight"):
            if sim.stop_altitude is not None and not initial.altitude > sim.stop_altitude:
                raise ValueError(
                    f"InitialState.altitude = {initial.altitude!r}: expected an altitude above "
                    f"simulation.stop_altitude = {sim.stop_altitude!r} m"
                )
        return vehicle, initial

    def invalid_samples(
        self, drawn: Mapping[str, np.ndarray], indices: Sequence[int] | None = None
    ) -> dict[int, str]:
        """The drawn samples that make no valid vehicle or initial state.

        Cheap (no integration; about 0.3 ms a sample): what
        :meth:`sample_inputs` refuses, each sample would fail at set-up.

        Parameters
        ----------
        drawn : Mapping
            :meth:`draw`'s values.
        indices : sequence of int, optional
            The samples to check (default all).

        Returns
        -------
        dict of int to str
            Sample index → ``"ErrorType: message"`` of each invalid sample.
        """
        invalid: dict[int, str] = {}
        for i in range(self.samples) if indices is None else indices:
            try:
                self.sample_inputs({k: float(v[i]) for k, v in drawn.items()})
            except (ValueError, ArithmeticError) as exc:
                invalid[int(i)] = f"{type(exc).__name__}: {str(exc).splitlines()[0]}"
        return invalid

    def _all_invalid_error(self, drawn: Mapping[str, np.ndarray], first: int) -> ConfigError:
        """The error of dispersions that leave no valid sample, naming the culprit.

        Parameters
        ----------
        drawn : Mapping
            :meth:`draw`'s values.
        first : int
            An invalid sample.

        Returns
        -------
        ConfigError
            Key ``dispersions.NAME`` of the first dispersed parameter that
            alone makes that sample invalid (``dispersions`` if only their
            combination does), its distribution as the value.
        """
        values = {k: float(v[first]) for k, v in drawn.items()}
        try:
            self.sample_inputs(values)
            reason = "valid"
        except (ValueError, ArithmeticError) as exc:
            reason = str(exc).splitlines()[0]
        culprit = None
        for name in self.parameter_names:
            try:
                self.sample_inputs({name: values[name]})
            except (ValueError, ArithmeticError):
                culprit = name
                break
        by_name = {d.parameter: d for d in self.dispersions}
        expected = (
            f"dispersions of which some drawn sample makes a valid vehicle and initial "
            f"state (all {self.samples} are invalid; sample {first}: {reason})"
        )
        if culprit is None:
            return ConfigError(self.source, "dispersions", values, expected)
        d = by_name[culprit]
        spec = {"distribution": d.distribution, **d.parameters}
        return ConfigError(self.source, f"dispersions.{culprit}", spec, expected)

    # -------------------------------------------------------------- identity

    def canonical(self) -> dict[str, Any]:
        """JSON-ready description of everything that determines the results.

        Returns
        -------
        dict
            Format tag, seed, samples, chunking, nominal vehicle and state,
            settings, criterion, confidence and dispersions (SI).
        """
        return {
            "format": _FORMAT,
            "seed": int(self.seed),
            "samples": int(self.samples),
            "chunk_size": int(self.chunk_size),
            "vehicle": self.vehicle.to_dict(),
            "initial": dataclasses.asdict(self.initial),
            "simulation": self.simulation.kwargs(),
            "lock_in": dataclasses.asdict(self.lock_in),
            "confidence": float(self.confidence),
            "dispersions": {
                d.parameter: {"distribution": d.distribution, **d.parameters}
                for d in sorted(self.dispersions, key=lambda d: d.parameter)
            },
        }

    def digest(self) -> str:
        """SHA-256 of :meth:`canonical` (hex): the identity of a study's results.

        Returns
        -------
        str
        """
        text = json.dumps(self.canonical(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()


# ------------------------------------------------------------------ parsing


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
    if changes:
        vehicle = vehicle.replace(**changes)
    if tilts:
        products = {}
        for name, eps in tilts.items():
            product, lateral = _TILTS[name]
            if not abs(eps) < 0.25 * math.pi:
                raise ValueError(f"{name} = {eps!r}: expected |ε| < 45 deg")
            products[product] = 0.5 * (getattr(vehicle, lateral) - vehicle.Ix) * math.tan(2 * eps)
        vehicle = vehicle.replace(**products)
    if state:
        initial = dataclasses.replace(initial, **state)
    return vehicle, initial


def _expected(exc: Exception) -> str:
    """The expectation of a model error ``"Owner.field = value: expected ..."``."""
    text = str(exc)
    return text.split(": expected ", 1)[1] if ": expected " in text else text


def _value(source: str, key: str, value: object, kind: str) -> float:
    try:
        return parse_value(value, kind)
    except (ValueError, ArithmeticError, TypeError) as exc:
        raise ConfigError(source, key, value, str(exc) or _describe(kind)) from None


def _integer(source: str, key: str, value: object, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        name = key.rsplit(".", 1)[-1]
        raise ConfigError(source, key, value, f"an integer {low} ≤ {name} ≤ {high}")
    return int(value)


def _choice(source: str, key: str, value: object, valid: tuple[str, ...]) -> str:
    if value not in valid:
        raise ConfigError(source, key, value, f"one of {', '.join(map(repr, valid))}")
    return str(value)


def _positive(
    source: str, key: str, value: object, kind: str, high: float = math.inf, unit: str = ""
) -> float:
    x = _value(source, key, value, kind)
    if not 0 < x <= high:
        bound = f" and ≤ {high:g}{unit}" if math.isfinite(high) else ""
        raise ConfigError(source, key, value, f"{_describe(kind)} > 0{bound}")
    return x


def _vehicle(source: str, table: Mapping[str, Any], base_dir: Path | None) -> Vehicle:
    from symrv import vehicles

    name = table.get("name")
    wanted = "a catalogue name or the path of a vehicle file"
    limit = int(LIMITS["vehicle_name"])
    if not isinstance(name, str) or not name.strip():
        raise ConfigError(source, "vehicle.name", name, wanted)
    if len(name) > limit or "\x00" in name:
        raise ConfigError(
            source, "vehicle.name", name, f"{wanted} of at most {limit} characters, no NUL"
        )
    try:
        if name not in vehicles.names() and base_dir is not None and not Path(name).is_absolute():
            candidate = base_dir / name
            if candidate.exists() or candidate.suffix == ".toml":
                name = str(candidate)
        vehicle = load_vehicle(name)
    except ConfigError as exc:
        if exc.key in ("(catalogue name)", "(file)"):
            where = f" ({exc.value})" if exc.key == "(file)" else ""
            raise ConfigError(
                source, "vehicle.name", table["name"], f"{exc.expected}{where}"
            ) from None
        raise
    except (OSError, ValueError) as exc:  # e.g. a file name too long for the system
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ConfigError(source, "vehicle.name", table["name"], f"{wanted} ({reason})") from None
    allowed = [k for k, (group, _) in PARAMETERS.items() if group == "vehicle"]
    values: dict[str, float] = {}
    for key, raw in table.items():
        if key == "name":
            continue
        if key not in allowed:
            raise _unknown(source, key, raw, ["name", *allowed], "vehicle")
        values[key] = _value(source, f"vehicle.{key}", raw, PARAMETERS[key][1])
    for tilt, (product, _) in _TILTS.items():
        if tilt in values and product in values:
            raise ConfigError(
                source, f"vehicle.{tilt}", table[tilt], f"either {tilt} or {product}, not both"
            )
    try:
        vehicle, _ = _apply(vehicle, InitialState(altitude=0.0, velocity=1.0), values)
    except ParameterError as exc:
        key = exc.field if exc.field in table else next(iter(values), "name")
        raise ConfigError(source, f"vehicle.{key}", table.get(key), exc.expected) from None
    except ValueError as exc:
        key = next((k for k in values if k in str(exc)), "name")
        raise ConfigError(source, f"vehicle.{key}", table.get(key), _expected(exc)) from None
    return vehicle


def _initial(source: str, table: Mapping[str, Any]) -> InitialState:
    values: dict[str, float] = {}
    for key, raw in table.items():
        if key not in _INITIAL_KINDS:
            raise _unknown(source, key, raw, list(_INITIAL_KINDS), "initial")
        values[key] = _value(source, f"initial.{key}", raw, _INITIAL_KINDS[key])
    for key in ("altitude", "velocity"):
        if key not in values:
            raise ConfigError(
                source, f"initial.{key}", None, f"{_describe(_INITIAL_KINDS[key])} (missing)"
            )
    try:
        return InitialState(**values)
    except ValueError as exc:
        key = next((k for k in values if f".{k}" in str(exc)), "altitude")
        raise ConfigError(source, f"initial.{key}", table.get(key), _expected(exc)) from None


def _simulation(source: str, table: Mapping[str, Any]) -> SimulationSettings:
    for key, raw in table.items():
        if key not in _SIMULATION_KEYS:
            raise _unknown(source, key, raw, list(_SIMULATION_KEYS), "simulation")
    if "t_end" not in table:
        raise ConfigError(source, "simulation.t_end", None, f"{_describe('time')} (missing)")
    kw: dict[str, Any] = {
        "t_end": _positive(
            source, "simulation.t_end", table["t_end"], "time", LIMITS["t_end"], " s"
        )
    }
    if "mode" in table:
        kw["mode"] = _choice(source, "simulation.mode", table["mode"], _MODES)
    if "atmosphere" in table:
        raw = table["atmosphere"]
        if isinstance(raw, str):
            kw["atmosphere"] = _choice(source, "simulation.atmosphere", raw, ATMOSPHERES)
        else:
            ok = isinstance(raw, (int, float)) and not isinstance(raw, bool)
            if not ok or not 0 <= raw <= LIMITS["density"]:  # NaN fails too
                raise ConfigError(
                    source,
                    "simulation.atmosphere",
                    raw,
                    f"one of {', '.join(map(repr, ATMOSPHERES))} or a constant density "
                    f"0 ≤ ρ ≤ {LIMITS['density']:g} kg/m³",
                )
            kw["atmosphere"] = float(raw)
    if "earth" in table:
        kw["earth"] = _choice(source, "simulation.earth", table["earth"], EARTH_MODELS)
    if "integrator" in table:
        kw["integrator"] = _choice(
            source, "simulation.integrator", table["integrator"], INTEGRATORS
        )
    if "method" in table:
        kw["method"] = _choice(source, "simulation.method", table["method"], ("adams", "bdf"))
    if "rtol" in table:
        rtol = _value(source, "simulation.rtol", table["rtol"], "coefficient")
        if not LIMITS["rtol_min"] <= rtol <= LIMITS["rtol_max"]:
            raise ConfigError(
                source,
                "simulation.rtol",
                table["rtol"],
                f"a relative tolerance {LIMITS['rtol_min']:g} ≤ rtol ≤ {LIMITS['rtol_max']:g}",
            )
        kw["rtol"] = rtol
    if "atol" in table:
        kw["atol"] = _positive(
            source, "simulation.atol", table["atol"], "coefficient", LIMITS["atol_max"]
        )
    if "n_out" in table:
        kw["n_out"] = _integer(source, "simulation.n_out", table["n_out"], 2, int(LIMITS["n_out"]))
    if "stop_altitude" in table:
        raw = table["stop_altitude"]
        kw["stop_altitude"] = (
            None if raw is False else _value(source, "simulation.stop_altitude", raw, "length")
        )
    if "max_total_alpha" in table:
        raw = table["max_total_alpha"]
        kw["max_total_alpha"] = (
            None
            if raw is False
            else _positive(
                source,
                "simulation.max_total_alpha",
                raw,
                "angle",
                LIMITS["max_total_alpha"],
                " rad (180°)",
            )
        )
    return SimulationSettings(**kw)


def _lock_in(source: str, table: Mapping[str, Any]) -> LockInCriterion:
    kw: dict[str, float] = {}
    for key, raw in table.items():
        if key not in ("band", "dwell"):
            raise _unknown(source, key, raw, ["band", "dwell"], "lock_in")
    if "band" in table:
        band = _value(source, "lock_in.band", table["band"], "coefficient")
        if not 0.0 < band < 1.0:
            raise ConfigError(source, "lock_in.band", table["band"], "a band 0 < band < 1 in λ")
        kw["band"] = band
    if "dwell" in table:
        kw["dwell"] = _positive(source, "lock_in.dwell", table["dwell"], "time")
    return LockInCriterion(**kw)


def _dispersion(source: str, name: str, spec: object) -> Dispersion:
    key = f"dispersions.{name}"
    if name not in PARAMETERS:
        raise _unknown(source, name, spec, list(PARAMETERS), "dispersions")
    if not isinstance(spec, Mapping):
        raise ConfigError(
            source,
            key,
            spec,
            'a table such as { distribution = "normal", mean = 0.0, sd = 1e-3 }',
        )
    dist = spec.get("distribution")
    if not isinstance(dist, str) or dist not in DISTRIBUTIONS:
        names = list(DISTRIBUTIONS)
        close = (
            difflib.get_close_matches(dist, names, n=1, cutoff=0.6) if isinstance(dist, str) else []
        )
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise ConfigError(
            source,
            f"{key}.distribution",
            dist,
            f"one of {', '.join(map(repr, names))}{hint}",
        )
    wanted = DISTRIBUTIONS[dist]
    for arg, raw in spec.items():
        if arg != "distribution" and arg not in wanted:
            raise _unknown(source, arg, raw, ["distribution", *wanted], key)
    kind = PARAMETERS[name][1]
    args: dict[str, float] = {}
    for arg in wanted:
        if arg not in spec:
            raise ConfigError(
                source,
                f"{key}.{arg}",
                None,
                f"the {dist} distribution's {arg}: {_describe(kind)} (missing)",
            )
        args[arg] = _value(source, f"{key}.{arg}", spec[arg], kind)
    if dist == "normal" and args["sd"] < 0:
        raise ConfigError(source, f"{key}.sd", spec["sd"], "a standard deviation ≥ 0")
    if dist == "uniform" and args["high"] < args["low"]:
        raise ConfigError(
            source,
            f"{key}.high",
            spec["high"],
            f"an upper bound ≥ low = {echo(spec['low'], 30)} (a width ≥ 0)",
        )
    if dist == "uniform" and not math.isfinite(args["high"] - args["low"]):
        raise ConfigError(
            source, f"{key}.high", spec["high"], "a width high − low that is a finite number"
        )
    return Dispersion(name, dist, tuple(args[a] for a in wanted))


def _from_mapping(data: Mapping[str, Any], source: str, base_dir: Path | None) -> MonteCarloConfig:
    if not isinstance(data, Mapping):
        raise ConfigError(source, "(document)", data, "a table of Monte Carlo settings")
    for key, value in data.items():
        if key not in _TOP_LEVEL:
            raise _unknown(source, key, value, list(_TOP_LEVEL), "")
    title = data.get("title", "")
    limit = int(LIMITS["title"])
    if not isinstance(title, str) or len(title) > limit or any(not c.isprintable() for c in title):
        raise ConfigError(source, "title", title, f"one line of text, at most {limit} characters")
    for key in ("seed", "samples"):
        if key not in data:
            raise ConfigError(source, key, None, "an integer (missing)")
    seed = _integer(source, "seed", data["seed"], 0, int(LIMITS["seed"]))
    samples = _integer(source, "samples", data["samples"], 1, int(LIMITS["samples"]))
    chunk_size = _integer(
        source, "chunk_size", data.get("chunk_size", 25), 1, int(LIMITS["chunk_size"])
    )

    vehicle = _vehicle(source, _table(source, data, "vehicle", True), base_dir)
    initial = _initial(source, _table(source, data, "initial", True))
    simulation = _simulation(source, _table(source, data, "simulation", True))
    lock_in = _lock_in(source, _table(source, data, "lock_in", False))
    from symrv.simulate import _US1976_TOP

    if simulation.atmosphere == "us1976" and initial.altitude > _US1976_TOP:
        raise ConfigError(
            source,
            "initial.altitude",
            data["initial"].get("altitude"),
            f"an altitude ≤ {_US1976_TOP:.0f} m, the top of the us1976 atmosphere "
            '(or simulation.atmosphere = "exponential")',
        )
    stop = simulation.stop_altitude
    if simulation.mode != "frozen" and stop is not None and not initial.altitude > stop:
        raise ConfigError(
            source,
            "simulation.stop_altitude",
            data["simulation"].get("stop_altitude", stop),
            f"a length below the initial altitude {initial.altitude:g} m (the ground event "
            "would end every trajectory at once), or false",
        )

    stats = _table(source, data, "statistics", False)
    for key, raw in stats.items():
        if key != "confidence":
            raise _unknown(source, key, raw, ["confidence"], "statistics")
    confidence = 0.95
    if "confidence" in stats:
        confidence = _value(source, "statistics.confidence", stats["confidence"], "coefficient")
        if not 0.0 < confidence < 1.0:
            raise ConfigError(
                source, "statistics.confidence", stats["confidence"], "a level 0 < confidence < 1"
            )

    table = _table(source, data, "dispersions", False)
    dispersions = tuple(_dispersion(source, name, spec) for name, spec in table.items())
    names = {d.parameter for d in dispersions}
    for tilt, (product, _) in _TILTS.items():
        if tilt in names and product in names:
            raise ConfigError(
                source,
                f"dispersions.{tilt}",
                table[tilt],
                f"either {tilt} or {product} dispersed, not both (both set {product})",
            )
    return MonteCarloConfig(
        vehicle=vehicle,
        initial=initial,
        simulation=simulation,
        dispersions=dispersions,
        samples=samples,
        seed=seed,
        chunk_size=chunk_size,
        lock_in=lock_in,
        confidence=confidence,
        title=title,
        source=source,
    )
