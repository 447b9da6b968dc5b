"""Monte Carlo dispersion studies of roll lock-in.

Asymmetries (c.g. offset, constant moments, principal-axis tilt, ...) and
initial conditions (roll rate, incidence, ...) are drawn from the
distributions of a :class:`~symrv.montecarlo_config.MonteCarloConfig`;
every sample is integrated by :func:`symrv.simulate.six_dof` and reduced
to a few numbers (:func:`trajectory_metrics`), and the study to statistics:
the probability of roll lock-in with a confidence interval, the peak total
angle of attack, the roll-rate excursion and the others of
:data:`METRICS`.

Roll lock-in
------------
``λ = p/p_cr`` is the roll-rate ratio, ``p_cr`` the pitch natural
frequency (``[−C_mα q'Sd/(I − I_X)]^½``). A spinning vehicle passes through
roll resonance (``|λ| = 1``) as the dynamic pressure rises; it *locks in*
when a roll torque of its asymmetries holds the roll rate near the pitch
frequency instead. A trajectory is **locked in** when some run of
consecutive output times, at all of which λ is defined and

    ``| |λ| − 1 | ≤ band``,

spans at least ``dwell`` seconds from its first to its last time
(:func:`detect_lock_in`; ``band`` = 0.1 and ``dwell`` = 3 s unless the
configuration says otherwise). A normal passage through resonance spends
``2 band / |λ̇|`` in the band — about 1.1 s for the nominal RVRTV entry at
γ = −20.6° — so the dwell separates capture from passage; the output grid
(``n_out``) sets the resolution of the dwell.

Reproducibility
---------------
All samples are drawn up front in the calling process
(:meth:`~symrv.montecarlo_config.MonteCarloConfig.draw`), chunks of
``chunk_size`` samples are integrated by an executor, and the results are
sorted by sample index: the samples, the statistics and the JSON output of
the same configuration and seed are bit-identical on every executor and
for any number of workers.

Executors
---------
``"serial"``
    In the calling thread.
``"processes"`` (default)
    A local pool of ``workers`` processes (start method ``spawn``); each
    process compiles the simulator's models once (they are cached).
``"threads"``
    A local thread pool; no process start-up, but the simulator's compiled
    integrators are shared within a process and not reentrant, so the
    threads integrate one sample at a time: no faster than ``"serial"``.
``"dask"``
    A Dask ``distributed`` cluster: the scheduler at ``scheduler=ADDRESS``
    (its workers need symrv installed; give them one thread each, e.g.
    ``dask worker ADDRESS --nworkers 8 --nthreads 1``, as the threads of a
    worker process integrate one at a time), or a ``LocalCluster`` of
    ``workers`` single-threaded worker processes started for the run.

Results on disk
---------------
With ``out_dir``, every finished chunk is written at once to
``out_dir/chunks/chunk-NNNNNN.json`` (atomically), after a
``manifest.json`` holding the configuration's hash
(:meth:`~symrv.montecarlo_config.MonteCarloConfig.digest`, which covers the
seed). A rerun of the same configuration into the same directory loads the
finished chunks and integrates only the others; a different configuration
is refused. ``result.json`` (:meth:`MonteCarloResult.to_json`) is written
when every chunk is done.
"""

from __future__ import annotations

import json
import math
import os
import sys
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from symrv.config import ConfigError
from symrv.montecarlo_config import LockInCriterion, MonteCarloConfig

__all__ = [
    "EXECUTORS",
    "METRICS",
    "LockIn",
    "MonteCarloConfig",
    "MonteCarloResult",
    "SampleFailure",
    "detect_lock_in",
    "dispersion_statistics",
    "run_montecarlo",
    "trajectory_metrics",
]

EXECUTORS = ("serial", "processes", "threads", "dask")

#: Per-sample numbers (SI: s, rad, rad/s, m, m/s) and their meaning.
METRICS: dict[str, str] = {
    "t_final": "last time of the trajectory, s",
    "lock_in_duration": "longest time spent in the lock-in band, s",
    "lock_in_start": "start of that longest stay in the band, s (NaN: never in the band)",
    "lambda_closest": "closest approach to resonance, min | |λ| − 1 |",
    "peak_total_alpha": "peak total angle of attack, rad",
    "t_peak_total_alpha": "time of the peak total angle of attack, s",
    "roll_rate_min": "least roll rate p, rad/s",
    "roll_rate_max": "greatest roll rate p, rad/s",
    "roll_rate_final": "roll rate at the last time, rad/s",
    "roll_rate_excursion": "greatest departure of p from its initial value, max |p − p(0)|, rad/s",
    "altitude_final": "altitude at the last time, m",
    "velocity_final": "speed at the last time, m/s",
}

_FORMAT = "symrv-montecarlo/1"
#: The compiled extrapolation integrator runs trajectories in parallel threads
#: (it releases the GIL); CasADi's own integrators and functions are only
#: evaluated one at a time per process, to be safe with threads executors
#: and multi-threaded Dask workers. Uncontended in a single-threaded process.
_SIMULATOR_LOCK = threading.Lock()
_TERMINATIONS = ("t_end", "altitude", "divergence", "failure")
#: Relative tolerance of the dwell comparison (output grids are rounded).
_DWELL_RTOL = 1e-9


# ------------------------------------------------------------------ lock-in


@dataclass(frozen=True)
class LockIn:
    """Result of :func:`detect_lock_in`.

    Attributes
    ----------
    locked : bool
        The longest stay in the band lasts at least the dwell.
    duration : float
        Duration of the longest stay in the band, s (0 if never in it).
    start, end : float
        First and last output time of that stay, s (NaN if never in the band).
    """

    locked: bool
    duration: float
    start: float
    end: float


def detect_lock_in(
    t: Sequence[float] | np.ndarray,
    lam: Sequence[float] | np.ndarray,
    band: float = 0.1,
    dwell: float = 3.0,
) -> LockIn:
    """Detect roll lock-in in a roll-rate-ratio history λ(t).

    The output times ``t_k`` with λ finite and ``| |λ_k| − 1 | ≤ band`` are
    *in the band*; a stay is a maximal run of consecutive such times, its
    duration the time from its first to its last output. The history is
    locked in if the longest stay lasts at least ``dwell`` (to a relative
    1e-9, so that grid rounding does not matter). NaN (statically unstable,
    ``p_cr`` undefined) ends a stay.

    Parameters
    ----------
    t : array_like
        Output times, s, increasing.
    lam : array_like
        ``λ = p/p_cr`` at those times (either sign of spin).
    band : float, optional
        Half-width of the band, 0 < band < 1 (default 0.1).
    dwell : float, optional
        Least duration of a stay, s (> 0; default 3).

    Returns
    -------
    LockIn
        Whether locked in, and the longest stay.

    Raises
    ------
    ValueError
        For arrays of different shapes or an invalid band or dwell.
    """
    criterion = LockInCriterion(band, dwell)
    t = np.asarray(t, dtype=float)
    lam = np.asarray(lam, dtype=float)
    if t.ndim != 1 or t.shape != lam.shape:
        raise ValueError(
            f"detect_lock_in: t and lam must be 1-D arrays of one length, got shapes "
            f"{t.shape} and {lam.shape}"
        )
    with np.errstate(invalid="ignore"):
        inside = np.isfinite(lam) & (np.abs(np.abs(lam) - 1.0) <= criterion.band)
    if not inside.any():
        return LockIn(False, 0.0, math.nan, math.nan)
    edges = np.diff(np.concatenate([[0], inside.astype(np.int8), [0]]))
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    durations = t[ends] - t[starts]
    k = int(np.argmax(durations))
    duration = float(durations[k])
    locked = duration >= criterion.dwell * (1.0 - _DWELL_RTOL)
    return LockIn(bool(locked), duration, float(t[starts[k]]), float(t[ends[k]]))


def trajectory_metrics(trajectory: Any, criterion: LockInCriterion | None = None) -> dict[str, Any]:
    """Reduce a trajectory to the numbers of a dispersion study.

    Parameters
    ----------
    trajectory : symrv.simulate.Trajectory
        A simulated trajectory.
    criterion : LockInCriterion, optional
        Lock-in definition (default: band 0.1, dwell 3 s).

    Returns
    -------
    dict
        ``termination`` (str), ``locked_in`` (bool) and the floats of
        :data:`METRICS` (SI units; NaN where undefined).
    """
    criterion = criterion or LockInCriterion()
    t = np.asarray(trajectory.t, dtype=float)
    s = trajectory.states
    lam = np.asarray(s["lambda"], dtype=float)
    lock = detect_lock_in(t, lam, criterion.band, criterion.dwell)
    total_alpha = np.asarray(s["total_alpha"], dtype=float)
    p = np.asarray(s["p"], dtype=float)

    def finite_extreme(values: np.ndarray, fn: Callable[[np.ndarray], Any]) -> float:
        ok = values[np.isfinite(values)]
        return float(fn(ok)) if ok.size else math.nan

    if np.isfinite(total_alpha).any():
        i_peak = int(np.nanargmax(total_alpha))
        peak, t_peak = float(total_alpha[i_peak]), float(t[i_peak])
    else:
        peak = t_peak = math.nan
    with np.errstate(invalid="ignore"):
        distance = np.abs(np.abs(lam) - 1.0)
    return {
        "termination": str(trajectory.termination),
        "locked_in": lock.locked,
        "t_final": float(t[-1]),
        "lock_in_duration": lock.duration,
        "lock_in_start": lock.start,
        "lambda_closest": finite_extreme(distance, np.min),
        "peak_total_alpha": peak,
        "t_peak_total_alpha": t_peak,
        "roll_rate_min": finite_extreme(p, np.min),
        "roll_rate_max": finite_extreme(p, np.max),
        "roll_rate_final": float(p[-1]),
        "roll_rate_excursion": finite_extreme(np.abs(p - p[0]), np.max),
        "altitude_final": float(s["altitude"][-1]),
        "velocity_final": float(s["velocity"][-1]),
    }


# ------------------------------------------------------------------ samples


@dataclass(frozen=True)
class SampleFailure:
    """A sample whose integration (or set-up) failed.

    Attributes
    ----------
    index : int
        Sample index.
    parameters : dict of str to float
        Its drawn parameter values (SI).
    error : str
        Exception type, e.g. ``"IntegrationError"`` or ``"ParameterError"``.
    message : str
        The exception's message (first line).
    t : float or None
        Time reached by the integrator, s (``IntegrationError`` only).
    """

    index: int
    parameters: dict[str, float]
    error: str
    message: str
    t: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "index": self.index,
            "parameters": dict(self.parameters),
            "error": self.error,
            "message": self.message,
            "t": self.t,
        }


def _simulate_sample(config: MonteCarloConfig, index: int, values: dict[str, float]) -> dict:
    """Integrate one sample; a failure becomes a record, never an exception."""
    from symrv.simulate import IntegrationError, six_dof

    record: dict[str, Any] = {"index": index, "parameters": values}
    try:
        vehicle, initial = config.sample_inputs(values)
        kwargs = config.simulation.kwargs()
        if kwargs.get("integrator") == "extrapolation":
            trajectory = six_dof(vehicle, initial, **kwargs)
        else:
            with _SIMULATOR_LOCK:
                trajectory = six_dof(vehicle, initial, **kwargs)
        record["metrics"] = trajectory_metrics(trajectory, config.lock_in)
    except IntegrationError as exc:
        record["failure"] = _failure(exc, exc.t)
    except Exception as exc:  # any failure of the sample is reported, not raised
        record["failure"] = _failure(exc, None)
    return record


def _failure(exc: BaseException, t: float | None) -> dict[str, Any]:
    text = str(exc).strip()
    return {
        "error": type(exc).__name__,
        "message": text.splitlines()[0] if text else type(exc).__name__,
        "t": None if t is None else float(t),
    }


def _run_chunk(
    config: MonteCarloConfig, chunk: int, indices: list[int], values: dict[str, list[float]]
) -> dict[str, Any]:
    """Integrate one chunk of samples (the unit of work of every executor)."""
    records = [
        _simulate_sample(config, index, {k: v[j] for k, v in values.items()})
        for j, index in enumerate(indices)
    ]
    return {"chunk": chunk, "indices": list(indices), "records": records}


# ---------------------------------------------------------------- executors


def _execute(
    tasks: list[tuple[Any, ...]],
    executor: str,
    workers: int | None,
    scheduler: str | None,
    on_result: Callable[[dict[str, Any]], None],
) -> None:
    """Run ``_run_chunk(*task)`` for every task, calling ``on_result`` as each finishes."""
    if not tasks:
        return
    if executor == "serial":
        for task in tasks:
            on_result(_run_chunk(*task))
        return
    if executor == "dask":
        _execute_dask(tasks, workers, scheduler, on_result)
        return
    import concurrent.futures as cf

    n = min(workers or os.cpu_count() or 1, len(tasks))
    if executor == "processes":
        import multiprocessing

        context = multiprocessing.get_context("spawn")
        pool: cf.Executor = cf.ProcessPoolExecutor(n, mp_context=context)
    else:
        pool = cf.ThreadPoolExecutor(n, thread_name_prefix="symrv-montecarlo")
    try:
        futures = [pool.submit(_run_chunk, *task) for task in tasks]
        for future in cf.as_completed(futures):
            on_result(future.result())
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _execute_dask(
    tasks: list[tuple[Any, ...]],
    workers: int | None,
    scheduler: str | None,
    on_result: Callable[[dict[str, Any]], None],
) -> None:
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
        )
    try:
        with Client(cluster if cluster is not None else scheduler) as client:
            futures = [client.submit(_run_chunk, *task, pure=False) for task in tasks]
            try:
                for future in as_completed(futures):
                    on_result(future.result())
            finally:
                client.cancel(futures)
    finally:
        if cluster is not None:
            cluster.close()


# ------------------------------------------------------------------ storage


def _jsonable(obj: Any) -> Any:
    """Plain JSON types; NaN and infinities become ``null``."""
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        return x if math.isfinite(x) else None
    return obj


def _dumps(obj: Any) -> str:
    return json.dumps(_jsonable(obj), indent=1, sort_keys=True, allow_nan=False) + "\n"


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ConfigError(str(path), "(file)", str(path), f"a readable JSON file ({exc})") from None


class _Store:
    """The output directory: manifest, chunk files, result."""

    def __init__(self, out_dir: Path, config: MonteCarloConfig, n_chunks: int) -> None:
        self.dir = out_dir
        self.chunks = out_dir / "chunks"
        self.digest = config.digest()
        manifest_path = out_dir / "manifest.json"
        if manifest_path.exists():
            manifest = _read_json(manifest_path)
            found = manifest.get("config_hash") if isinstance(manifest, dict) else None
            if found != self.digest:
                raise ConfigError(
                    str(manifest_path),
                    "config_hash",
                    found,
                    f"{self.digest} (this configuration and seed): the directory holds the "
                    "results of another study; use another output directory or remove it",
                )
        else:
            if self.chunks.is_dir() and any(self.chunks.glob("chunk-*.json")):
                raise ConfigError(
                    str(manifest_path),
                    "(file)",
                    None,
                    "a manifest next to the chunk files (the directory was not written by "
                    "this program); use another output directory",
                )
            from symrv import __version__
            from symrv.io import atomic_write_text

            atomic_write_text(
                manifest_path,
                _dumps(
                    {
                        "format": _FORMAT,
                        "config_hash": self.digest,
                        "title": config.title,
                        "source": config.source,
                        "seed": config.seed,
                        "samples": config.samples,
                        "chunk_size": config.chunk_size,
                        "chunks": n_chunks,
                        "symrv_version": __version__,
                        "config": config.canonical(),
                    }
                ),
            )

    def path(self, chunk: int) -> Path:
        return self.chunks / f"chunk-{chunk:06d}.json"

    def load(self, chunk: int, indices: list[int]) -> dict[str, Any] | None:
        path = self.path(chunk)
        if not path.exists():
            return None
        data = _read_json(path)
        if not isinstance(data, dict) or data.get("config_hash") != self.digest:
            found = data.get("config_hash") if isinstance(data, dict) else data
            raise ConfigError(str(path), "config_hash", found, f"{self.digest} (the manifest's)")
        if data.get("indices") != indices or not isinstance(data.get("records"), list):
            raise ConfigError(
                str(path), "indices", data.get("indices"), f"the sample indices {indices}"
            )
        return data

    def save(self, result: dict[str, Any]) -> None:
        from symrv.io import atomic_write_text

        doc = {"format": _FORMAT, "config_hash": self.digest, **result}
        atomic_write_text(self.path(result["chunk"]), _dumps(doc))


# ------------------------------------------------------------------- result


@dataclass(frozen=True, eq=False)
class MonteCarloResult:
    """The outcome of :func:`run_montecarlo`.

    Attributes
    ----------
    config : MonteCarloConfig
        The study.
    samples : dict of str to numpy.ndarray
        Per-sample table in index order: ``index``, every dispersed
        parameter (SI), ``failed``, ``termination`` (``"failure"`` for a
        failed sample), ``locked_in`` and the floats of :data:`METRICS`
        (NaN for a failed sample).
    failures : tuple of SampleFailure
        The failed samples, in index order.
    statistics : dict
        :func:`dispersion_statistics` of the samples.
    chunks_computed, chunks_loaded : int
        Chunks integrated by this run and loaded from ``out_dir``.
    elapsed : float
        Wall time of the run, s.
    out_dir : pathlib.Path or None
        The output directory.
    """

    config: MonteCarloConfig
    samples: dict[str, np.ndarray]
    failures: tuple[SampleFailure, ...]
    statistics: dict[str, Any]
    chunks_computed: int = 0
    chunks_loaded: int = 0
    elapsed: float = field(default=0.0, compare=False)
    out_dir: Path | None = field(default=None, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready document: identity, statistics, failures and the per-sample table.

        Returns
        -------
        dict
            Deterministic for a configuration and seed (no timings).
        """
        c = self.config
        return _jsonable(
            {
                "format": _FORMAT,
                "title": c.title,
                "config_hash": c.digest(),
                "seed": c.seed,
                "statistics": self.statistics,
                "failures": [f.to_dict() for f in self.failures],
                "samples": {k: v.tolist() for k, v in self.samples.items()},
            }
        )

    def to_json(self) -> str:
        """:meth:`to_dict` as a JSON string (NaN as ``null``).

        Returns
        -------
        str
        """
        return _dumps(self.to_dict())


def _table(
    config: MonteCarloConfig, drawn: dict[str, np.ndarray], records: list[dict[str, Any]]
) -> tuple[dict[str, np.ndarray], tuple[SampleFailure, ...]]:
    n = config.samples
    table: dict[str, np.ndarray] = {"index": np.arange(n, dtype=np.int64)}
    table.update({k: v.copy() for k, v in drawn.items()})
    table["failed"] = np.zeros(n, dtype=bool)
    table["termination"] = np.full(n, "failure", dtype=object)
    table["locked_in"] = np.zeros(n, dtype=bool)
    for name in METRICS:
        table[name] = np.full(n, np.nan)
    failures = []
    for rec in records:
        i = rec["index"]
        if "failure" in rec:
            f = rec["failure"]
            table["failed"][i] = True
            failures.append(
                SampleFailure(
                    index=i,
                    parameters={k: float(drawn[k][i]) for k in drawn},
                    error=f["error"],
                    message=f["message"],
                    t=f.get("t"),
                )
            )
            continue
        m = rec["metrics"]
        table["termination"][i] = m["termination"]
        table["locked_in"][i] = bool(m["locked_in"])
        for name in METRICS:
            value = m.get(name)
            table[name][i] = math.nan if value is None else float(value)
    return table, tuple(failures)


def _interval(k: int, n: int, confidence: float) -> list[float] | None:
    """Clopper–Pearson (exact binomial) interval of a proportion ``k/n``."""
    from scipy.special import betaincinv

    if n == 0:
        return None
    a = 1.0 - confidence
    low = 0.0 if k == 0 else float(betaincinv(k, n - k + 1, a / 2))
    high = 1.0 if k == n else float(betaincinv(k + 1, n - k, 1 - a / 2))
    return [low, high]


def _proportion(k: int, n: int, n_failed: int, confidence: float) -> dict[str, Any]:
    total = n + n_failed
    with_failures = None
    if total:
        low = _interval(k, total, confidence)
        high = _interval(k + n_failed, total, confidence)
        with_failures = [low[0], high[1]] if low and high else None
    return {
        "count": k,
        "probability": k / n if n else None,
        "interval": _interval(k, n, confidence),
        "interval_with_failures": with_failures,
    }


def _summary(values: np.ndarray) -> dict[str, Any]:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return {"count": 0, "mean": None, "std": None, "min": None, "p05": None, "p50": None,
                "p95": None, "p99": None, "max": None}
    p05, p50, p95, p99 = np.percentile(v, [5.0, 50.0, 95.0, 99.0])
    return {
        "count": int(v.size),
        "mean": float(np.mean(v)),
        "std": float(np.std(v, ddof=1)) if v.size > 1 else 0.0,
        "min": float(np.min(v)),
        "p05": float(p05),
        "p50": float(p50),
        "p95": float(p95),
        "p99": float(p99),
        "max": float(np.max(v)),
    }


def dispersion_statistics(
    samples: Mapping[str, np.ndarray],
    parameters: Sequence[str],
    lock_in: LockInCriterion,
    confidence: float = 0.95,
) -> dict[str, Any]:
    """Statistics of a per-sample table (:attr:`MonteCarloResult.samples`).

    Parameters
    ----------
    samples : Mapping
        The per-sample table.
    parameters : sequence of str
        The dispersed parameters (columns of ``samples``).
    lock_in : LockInCriterion
        The lock-in definition used (recorded).
    confidence : float, optional
        Level of the intervals (default 0.95).

    Returns
    -------
    dict
        ``samples``, ``completed``, ``failed``; ``lock_in`` and
        ``divergence`` (``count``, ``probability`` over the completed
        samples, its Clopper–Pearson ``interval`` and
        ``interval_with_failures``, the interval if each failed sample
        could go either way); ``terminations`` (counts);
        ``metrics`` and ``parameters`` (count, mean, sample std, min,
        5/50/95/99 % percentiles, max of each column; ``null`` when
        undefined).
    """
    failed = np.asarray(samples["failed"], dtype=bool)
    ok = ~failed
    n_ok, n_failed = int(ok.sum()), int(failed.sum())
    termination = np.asarray(samples["termination"], dtype=object)
    locked = np.asarray(samples["locked_in"], dtype=bool) & ok
    diverged = (termination == "divergence") & ok
    lock = _proportion(int(locked.sum()), n_ok, n_failed, confidence)
    lock.update({"band": lock_in.band, "dwell": lock_in.dwell})
    return {
        "samples": int(failed.size),
        "completed": n_ok,
        "failed": n_failed,
        "confidence": float(confidence),
        "lock_in": lock,
        "divergence": _proportion(int(diverged.sum()), n_ok, n_failed, confidence),
        "terminations": {name: int((termination == name).sum()) for name in _TERMINATIONS},
        "metrics": {name: _summary(np.asarray(samples[name])[ok]) for name in METRICS},
        "parameters": {name: _summary(np.asarray(samples[name])) for name in parameters},
    }


# ---------------------------------------------------------------------- run


def _check_records(
    path: Path, data: dict[str, Any], drawn: dict[str, np.ndarray]
) -> list[dict[str, Any]]:
    records = data["records"]
    for j, rec in enumerate(records):
        if not isinstance(rec, dict) or rec.get("index") != data["indices"][j]:
            raise ConfigError(str(path), f"records[{j}]", rec, "a sample record in index order")
        i = rec["index"]
        params = rec.get("parameters")
        expected = {k: float(v[i]) for k, v in drawn.items()}
        if params != expected:
            raise ConfigError(
                str(path),
                f"records[{j}].parameters",
                params,
                f"{expected} (the values drawn from the seed; the file was edited or "
                "written with another random-number generator)",
            )
        if "failure" not in rec and not isinstance(rec.get("metrics"), dict):
            raise ConfigError(str(path), f"records[{j}]", rec, "metrics or a failure")
    return records


def run_montecarlo(
    config: MonteCarloConfig | str | os.PathLike[str],
    *,
    executor: str | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    out_dir: str | os.PathLike[str] | None = None,
    progress: bool = True,
) -> MonteCarloResult:
    """Run a dispersion study.

    Parameters
    ----------
    config : MonteCarloConfig or path-like
        The study, or a TOML file of it
        (:meth:`MonteCarloConfig.from_toml`).
    executor : str, optional
        ``"processes"`` (default), ``"threads"``, ``"serial"`` or
        ``"dask"`` (module docstring); ``"dask"`` when ``scheduler`` is given.
    workers : int, optional
        Processes or threads of a local pool, or workers of the local Dask
        cluster (default: the number of CPUs). Not used with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler, e.g. ``"tcp://10.0.0.5:8786"``.
    out_dir : path-like, optional
        Directory for the manifest, one file per finished chunk and the
        result (module docstring); a rerun resumes from it.
    progress : bool, optional
        Show a progress bar on stderr (default True).

    Returns
    -------
    MonteCarloResult
        Per-sample table, failures and statistics.

    Raises
    ------
    ConfigError
        For an invalid configuration file, or an ``out_dir`` holding the
        results of another configuration or unreadable result files.
    ValueError
        For an invalid executor, workers or scheduler.
    """
    started = time.perf_counter()
    if not isinstance(config, MonteCarloConfig):
        config = MonteCarloConfig.from_toml(config)
    if executor is None:
        executor = "dask" if scheduler is not None else "processes"
    if executor not in EXECUTORS:
        raise ValueError(
            f"run_montecarlo: executor = {executor!r}: expected one of {', '.join(EXECUTORS)}"
        )
    if scheduler is not None:
        if executor != "dask":
            raise ValueError(
                f"run_montecarlo: scheduler = {scheduler!r} needs executor='dask', "
                f"got {executor!r}"
            )
        if not isinstance(scheduler, str) or not scheduler.strip():
            raise ValueError(f"run_montecarlo: scheduler = {scheduler!r}: expected an address")
        if workers is not None:
            raise ValueError(
                "run_montecarlo: workers applies to local executors and a local Dask "
                "cluster; the cluster at the scheduler address has its own workers"
            )
    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, int | np.integer) or workers < 1
    ):
        raise ValueError(f"run_montecarlo: workers = {workers!r}: expected an integer ≥ 1")

    drawn = config.draw()
    n, size = config.samples, config.chunk_size
    chunks = [list(range(start, min(start + size, n))) for start in range(0, n, size)]
    store = _Store(Path(out_dir), config, len(chunks)) if out_dir is not None else None

    records: list[dict[str, Any]] = []
    tasks = []
    loaded = 0
    for chunk, indices in enumerate(chunks):
        data = store.load(chunk, indices) if store is not None else None
        if data is not None:
            records.extend(_check_records(store.path(chunk), data, drawn))
            loaded += 1
            continue
        values = {k: [float(v[i]) for i in indices] for k, v in drawn.items()}
        tasks.append((config, chunk, indices, values))

    from tqdm import tqdm

    done = n - sum(len(task[2]) for task in tasks)
    with tqdm(
        total=n,
        initial=done,
        unit="traj",
        desc=config.title or "montecarlo",
        file=sys.stderr,
        disable=not progress,
        dynamic_ncols=True,
    ) as bar:

        def finished(result: dict[str, Any]) -> None:
            if store is not None:
                store.save(result)
            records.extend(result["records"])
            bar.update(len(result["indices"]))

        _execute(tasks, executor, workers, scheduler, finished)

    records.sort(key=lambda r: r["index"])
    # every record goes through its JSON form, so that a resumed run and an
    # uninterrupted one give bit-identical tables
    records = [json.loads(json.dumps(_jsonable(r))) for r in records]
    table, failures = _table(config, drawn, records)
    statistics = dispersion_statistics(
        table, config.parameter_names, config.lock_in, config.confidence
    )
    result = MonteCarloResult(
        config=config,
        samples=table,
        failures=failures,
        statistics=_jsonable(statistics),
        chunks_computed=len(tasks),
        chunks_loaded=loaded,
        elapsed=time.perf_counter() - started,
        out_dir=Path(out_dir) if out_dir is not None else None,
    )
    if store is not None:
        from symrv.io import atomic_write_text

        atomic_write_text(store.dir / "result.json", result.to_json())
    return result
