"""Reading a study file: its tables validated key by key into a study's fields.

Every problem — an unknown key or distribution (with the closest valid name
suggested), a missing key, a wrong unit or type, a non-finite or too large
number (an integer too large for a float included), a value outside its
limits (:data:`~symrv.montecarlo.settings.LIMITS`), a negative width
(``sd < 0``, ``high < low``), a nominal initial altitude at or below
``stop_altitude`` — raises :class:`~symrv.config.ConfigError` naming the
file, the key, the value (its representation cut to 80 characters) and what
was expected, before any integration. The layout is in
:mod:`symrv.montecarlo.study`.
"""

from __future__ import annotations

__all__ = ["study_fields"]

import difflib
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from symrv import vehicles
from symrv.config import ConfigError, load_vehicle, parse_quantity
from symrv.config.files import _document, _table, _unknown
from symrv.model import ParameterError, Vehicle, echo
from symrv.montecarlo.sampling import (
    _INITIAL_KINDS,
    _TILTS,
    DISTRIBUTIONS,
    PARAMETERS,
    Dispersion,
    _apply,
)
from symrv.montecarlo.settings import _MODES, LIMITS, LockInCriterion, SimulationSettings
from symrv.simulate import ATMOSPHERES, EARTH_MODELS, INTEGRATORS, US1976_TOP, InitialState
from symrv.units import _KINDS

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


def _describe(kind: str) -> str:
    return _KINDS[kind].describe()


def _expected(exc: Exception) -> str:
    """The expectation of a model error ``"Owner.field = value: expected ..."``."""
    text = str(exc)
    return text.split(": expected ", 1)[1] if ": expected " in text else text


def _value(source: str, key: str, value: object, kind: str) -> float:
    try:
        return parse_quantity(value, kind)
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


def study_fields(data: Mapping[str, Any], source: str, base_dir: Path | None) -> dict[str, Any]:
    """Validate a parsed study file into the fields of a :class:`MonteCarloConfig`.

    Parameters
    ----------
    data : Mapping
        The parsed TOML document (layout in :mod:`symrv.montecarlo.study`).
    source : str
        Label of the origin used in error messages.
    base_dir : pathlib.Path or None
        Directory against which a relative vehicle file is resolved (``None``:
        the working directory).

    Returns
    -------
    dict
        Keyword arguments of :class:`~symrv.montecarlo.study.MonteCarloConfig`.

    Raises
    ------
    ConfigError
        For any invalid content.
    """
    _document(source, data, _TOP_LEVEL, "a table of Monte Carlo settings")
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
    if simulation.atmosphere == "us1976" and initial.altitude > US1976_TOP:
        raise ConfigError(
            source,
            "initial.altitude",
            data["initial"].get("altitude"),
            f"an altitude ≤ {US1976_TOP:.0f} m, the top of the us1976 atmosphere "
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
    return dict(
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
