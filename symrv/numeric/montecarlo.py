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
``out_dir/chunks/chunk-NNNNNN.json`` (atomically: a temporary file renamed
into place), after a ``manifest.json`` holding the configuration's hash
(:meth:`~symrv.montecarlo_config.MonteCarloConfig.digest`, which covers the
seed). A rerun of the same configuration into the same directory loads the
finished chunks and integrates only the others; a different configuration
is refused. ``result.json`` (:meth:`MonteCarloResult.to_json`) is written
when every chunk is done.

A chunk file holds the study's hash, its chunk number and sample indices,
the records and the SHA-256 of their canonical JSON (:func:`chunk_digest`).
On resume a chunk is used only if all of it checks: the format, the study's
hash, the indices, every index exactly once and in order, the parameters
equal to the values drawn from the seed, every metric present with its type
(``locked_in`` a boolean agreeing with ``lock_in_duration`` and the dwell,
the others finite floats or ``null``), every failure well-formed, and the
digest. Any other chunk file — truncated, corrupt, edited, of another study
or of an older format — is integrated again, with one
:class:`ResultFileWarning`; a corrupt manifest is rewritten likewise. The
digest detects damage and edits, not a forger who recomputes it: results that
must hold against deliberate edits are computed into a fresh directory.

A chunk in which some sample failed for a reason of the environment, not of
the sample (``OSError``, ``MemoryError``, ``ImportError``: an unwritable
cache, a full disk), is not written: a rerun integrates it again.

Before integrating, every sample to integrate is checked for a valid vehicle
and initial state (:meth:`~symrv.montecarlo_config.MonteCarloConfig.invalid_samples`):
invalid ones are counted as failed with one :class:`SampleWarning`; if every
sample of the study is invalid, the dispersions are refused with a
:class:`~symrv.config.ConfigError`.

Interrupts and failures
-----------------------
An interrupt (Ctrl-C, ``SIGINT``) is never recorded as a sample failure. In
the main thread, :func:`run_montecarlo` handles ``SIGINT`` itself for the
length of the run: with the ``"serial"`` executor it lets the sample being
integrated finish (CasADi would otherwise turn the ``KeyboardInterrupt``
into an integrator failure such as ``CV_RHSFUNC_FAIL``) and then stops; a
second ``SIGINT`` stops at once, and a sample that fails after an interrupt
is not recorded. With the other executors the main thread only waits and
stops at once; threads stop after their current sample, worker processes
(which ignore ``SIGINT`` themselves) are terminated. The finished chunks
are kept and :class:`MonteCarloInterrupted` (a ``KeyboardInterrupt``) is
raised; ``symrv montecarlo`` reports it and exits with status 130.

Worker processes die with their parent: on Linux they ask the kernel for
``SIGKILL`` when it dies (``prctl(PR_SET_PDEATHSIG)``), and on every
system a daemon thread in each worker exits it when its parent process
changes.

A study whose every sample fails raises :class:`MonteCarloFailedError` (its
``result`` attribute holds the result, also written to ``result.json``);
``symrv montecarlo`` exits with status 1.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import signal
import sys
import threading
import time
import warnings
from collections import Counter
from collections.abc import Callable, Iterator, Mapping, Sequence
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
    "MonteCarloFailedError",
    "MonteCarloInterrupted",
    "MonteCarloResult",
    "ResultFileWarning",
    "SampleFailure",
    "SampleWarning",
    "chunk_digest",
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
#: Format of a chunk file (2: with the digest of its records).
_CHUNK_FORMAT = "symrv-montecarlo-chunk/2"
#: The compiled extrapolation integrator runs trajectories in parallel threads
#: (it releases the GIL); CasADi's own integrators and functions are only
#: evaluated one at a time per process, to be safe with threads executors
#: and multi-threaded Dask workers. Uncontended in a single-threaded process.
_SIMULATOR_LOCK = threading.Lock()
_TERMINATIONS = ("t_end", "altitude", "divergence", "failure")
#: Failures of the environment, not of the sample: their chunks are not kept.
_ENVIRONMENT_ERRORS = (OSError, MemoryError, ImportError)
#: Set by the SIGINT handler of a run; checked before and after every sample.
_INTERRUPTED = threading.Event()
#: Relative tolerance of the dwell comparison (output grids are rounded).
_DWELL_RTOL = 1e-9


# --------------------------------------------------------- warnings, errors


class ResultFileWarning(RuntimeWarning):
    """A file of the output directory that is not trusted: its chunk is integrated again."""


class SampleWarning(RuntimeWarning):
    """Drawn samples that make no valid vehicle or state: they are counted as failed."""


class MonteCarloInterrupted(KeyboardInterrupt):
    """A run stopped by an interrupt; the finished chunks are kept in ``out_dir``.

    Parameters
    ----------
    completed : int
        Samples finished (loaded or integrated) when the run stopped.
    samples : int
        Samples of the study.
    out_dir : pathlib.Path or None
        The output directory holding the finished chunks (``None``: nothing kept).
    """

    def __init__(self, completed: int, samples: int, out_dir: Path | None) -> None:
        self.completed = completed
        self.samples = samples
        self.out_dir = out_dir
        done = f"interrupted after {completed} of {samples} samples"
        if out_dir is None:
            super().__init__(f"{done} (not kept: no out_dir)")
        else:
            super().__init__(f"{done}; rerun with the same out_dir ({out_dir}) to resume")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.completed, self.samples, self.out_dir))


class MonteCarloFailedError(RuntimeError):
    """Every sample of a study failed: no statistics to speak of.

    Attributes
    ----------
    result : MonteCarloResult
        The result, with every failure (:attr:`MonteCarloResult.failures`).
    """

    def __init__(self, message: str, result: MonteCarloResult) -> None:
        self.result = result
        super().__init__(message)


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


def _simulate_sample(
    config: MonteCarloConfig, index: int, values: dict[str, float]
) -> tuple[dict[str, Any], bool]:
    """Integrate one sample; a failure becomes a record, never an exception.

    Returns the record and whether it may be kept (False: a failure of the
    environment). After an interrupt, a failure is not a sample's: it is
    raised as ``KeyboardInterrupt``.
    """
    from symrv.simulate import IntegrationError, six_dof

    record: dict[str, Any] = {"index": index, "parameters": values}
    keep = True
    try:
        vehicle, initial = config.sample_inputs(values)
        kwargs = config.simulation.kwargs()
        if kwargs.get("integrator") == "extrapolation":
            trajectory = six_dof(vehicle, initial, **kwargs)
        else:
            with _SIMULATOR_LOCK:
                trajectory = six_dof(vehicle, initial, **kwargs)
        record["metrics"] = trajectory_metrics(trajectory, config.lock_in)
    except Exception as exc:  # any failure of the sample is reported, not raised
        if _INTERRUPTED.is_set():  # e.g. CV_RHSFUNC_FAIL from a KeyboardInterrupt
            raise KeyboardInterrupt from None
        t = exc.t if isinstance(exc, IntegrationError) else None
        record["failure"] = _failure(exc, t)
        keep = not isinstance(exc, _ENVIRONMENT_ERRORS)
    return record, keep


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
    """Integrate one chunk of samples (the unit of work of every executor).

    ``keep`` is False when a sample failed for a reason of the environment.
    """
    records = []
    keep = True
    for j, index in enumerate(indices):
        if _INTERRUPTED.is_set():
            raise KeyboardInterrupt
        record, ok = _simulate_sample(config, index, {k: v[j] for k, v in values.items()})
        records.append(record)
        keep = keep and ok
    return {"chunk": chunk, "indices": list(indices), "records": records, "keep": keep}


# --------------------------------------------------------------- interrupts


class _InterruptGuard:
    """The SIGINT handler of a run (installed from the main thread only).

    The handler sets :data:`_INTERRUPTED`. It raises ``KeyboardInterrupt``
    as well when the main thread only waits for workers (``at_once``) and is
    not writing a chunk (:meth:`deferred`), or at a second interrupt.
    """

    def __init__(self, at_once: bool) -> None:
        self.at_once = at_once
        self.depth = 0
        self.previous: Any = None
        self.installed = False

    def __enter__(self) -> _InterruptGuard:
        _INTERRUPTED.clear()
        if threading.current_thread() is threading.main_thread():
            current = signal.getsignal(signal.SIGINT)
            if callable(current):  # not SIG_IGN, SIG_DFL or a handler set outside Python
                self.previous = signal.signal(signal.SIGINT, self._handler)
                self.installed = True
        return self

    def __exit__(self, *exc: object) -> None:
        if self.installed:
            signal.signal(signal.SIGINT, self.previous)
        _INTERRUPTED.clear()

    def _handler(self, signum: int, frame: Any) -> None:
        again = _INTERRUPTED.is_set()
        _INTERRUPTED.set()
        if again or (self.at_once and self.depth == 0):
            raise KeyboardInterrupt

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """Hold a first interrupt until the block is done (then raise it)."""
        self.depth += 1
        try:
            yield
        finally:
            self.depth -= 1
        if _INTERRUPTED.is_set():
            raise KeyboardInterrupt


def _worker_init(parent: int) -> None:
    """Initialise a worker process: ignore SIGINT (the parent stops the run), die with it.

    A cache the worker cannot use is not reported again: the parent has warned once.
    """
    from symrv.cache import CacheWarning

    warnings.simplefilter("ignore", CacheWarning)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _die_with_parent(parent)


def _die_with_parent(parent: int, interval: float = 0.5) -> None:
    """Exit this process when process ``parent`` dies (even by SIGKILL).

    Linux: ``prctl(PR_SET_PDEATHSIG, SIGKILL)``. Everywhere: a daemon thread
    that exits the process when its parent process id is no longer ``parent``.
    """
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # 1: PR_SET_PDEATHSIG
        except (OSError, AttributeError):  # no prctl: the watchdog remains
            pass
    if os.getppid() != parent:  # the parent died before the request
        os._exit(1)

    def watch() -> None:
        while True:
            time.sleep(interval)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="symrv-parent-watchdog", daemon=True).start()


def _terminate_workers(pool: Any) -> None:
    """Stop the worker processes of a process pool at once."""
    terminate = getattr(pool, "terminate_workers", None)  # Python ≥ 3.14
    if terminate is not None:
        terminate()
        return
    processes = list((getattr(pool, "_processes", None) or {}).values())
    for process in processes:
        with contextlib.suppress(OSError, ValueError):
            process.terminate()
    for process in processes:
        with contextlib.suppress(OSError, ValueError, AssertionError):
            process.join(5.0)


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
            if _INTERRUPTED.is_set():
                raise KeyboardInterrupt
        return
    if executor == "dask":
        _execute_dask(tasks, workers, scheduler, on_result)
        return
    import concurrent.futures as cf

    n = min(workers or os.cpu_count() or 1, len(tasks))
    if executor == "processes":
        import multiprocessing

        from symrv.cache import warn_if_unusable

        warn_if_unusable()  # once, here: the workers ignore their own cache warnings
        context = multiprocessing.get_context("spawn")
        pool: cf.Executor = cf.ProcessPoolExecutor(
            n, mp_context=context, initializer=_worker_init, initargs=(os.getpid(),)
        )
    else:
        pool = cf.ThreadPoolExecutor(n, thread_name_prefix="symrv-montecarlo")
    try:
        futures = [pool.submit(_run_chunk, *task) for task in tasks]
        for future in cf.as_completed(futures):
            on_result(future.result())
    except BaseException:
        if executor == "processes":  # do not wait for the chunks being integrated
            _terminate_workers(pool)
        raise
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


def _canonical(obj: Any) -> str:
    """Canonical JSON of plain data: sorted keys, no spaces, no NaN."""
    return json.dumps(_jsonable(obj), sort_keys=True, separators=(",", ":"), allow_nan=False)


def chunk_digest(config_hash: str, chunk: int, indices: Sequence[int], records: Any) -> str:
    """SHA-256 (hex) of a chunk's canonical JSON: the check of a chunk file.

    Parameters
    ----------
    config_hash : str
        The study's :meth:`~symrv.montecarlo_config.MonteCarloConfig.digest`.
    chunk : int
        Chunk number.
    indices : sequence of int
        Its sample indices.
    records : list
        Its sample records (JSON form: NaN as ``None``).

    Returns
    -------
    str
        64 hexadecimal digits.
    """
    doc = {"config_hash": config_hash, "chunk": chunk, "indices": list(indices), "records": records}
    return hashlib.sha256(_canonical(doc).encode("utf-8")).hexdigest()


def _is_hash(value: object) -> bool:
    return (
        isinstance(value, str) and len(value) == 64 and all(c in "0123456789abcdef" for c in value)
    )


def _optional_float(value: object) -> bool:
    """A finite float or ``None`` (JSON null, NaN when written)."""
    return value is None or (type(value) is float and math.isfinite(value))


_METRIC_KEYS = frozenset({"termination", "locked_in", *METRICS})
_RECORD_KEYS = (
    frozenset({"index", "parameters", "metrics"}),
    frozenset({"index", "parameters", "failure"}),
)
_FAILURE_KEYS = frozenset({"error", "message", "t"})


def _record_problem(
    rec: object, index: int, parameters: dict[str, Any], criterion: LockInCriterion
) -> str | None:
    """What is wrong with one loaded record (``None``: nothing)."""
    if not isinstance(rec, dict):
        return f"a record is a {type(rec).__name__}, not an object"
    if frozenset(rec) not in _RECORD_KEYS:
        return f"the record of sample {index} has the keys {sorted(map(str, rec))}"
    if type(rec["index"]) is not int or rec["index"] != index:
        return f"a record has index {_short(rec['index'])} where sample {index} belongs"
    if rec["parameters"] != parameters:
        return f"the parameters of sample {index} are not the values drawn from the seed"
    if "failure" in rec:
        f = rec["failure"]
        if (
            not isinstance(f, dict)
            or frozenset(f) != _FAILURE_KEYS
            or not isinstance(f["error"], str)
            or not f["error"]
            or not isinstance(f["message"], str)
            or not _optional_float(f["t"])
        ):
            return f"the failure of sample {index} is malformed"
        return None
    m = rec["metrics"]
    if not isinstance(m, dict) or frozenset(m) != _METRIC_KEYS:
        keys = sorted(map(str, m)) if isinstance(m, dict) else type(m).__name__
        return f"the metrics of sample {index} are {_short(keys)}"
    if m["termination"] not in _TERMINATIONS[:-1]:
        return f"sample {index} has termination {_short(m['termination'])}"
    if type(m["locked_in"]) is not bool:
        return f"sample {index} has locked_in = {_short(m['locked_in'])}, not a boolean"
    for name in METRICS:
        if not _optional_float(m[name]):
            return f"sample {index} has {name} = {_short(m[name])}, not a finite float or null"
    duration = m["lock_in_duration"]
    if duration is None or duration < 0 or m["t_final"] is None:
        return f"sample {index} has lock_in_duration = {duration!r}"
    if m["locked_in"] != (duration >= criterion.dwell * (1.0 - _DWELL_RTOL)):
        return (
            f"sample {index} has locked_in = {m['locked_in']} with lock_in_duration = "
            f"{duration!r} s and the dwell {criterion.dwell!r} s"
        )
    return None


def _short(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 3]}..."


class _Store:
    """The output directory: manifest, chunk files, result.

    Opening reads an existing manifest (a manifest of another study is
    refused, a corrupt one rewritten); :meth:`begin` writes the manifest
    when there is none, just before the first chunk is integrated.
    """

    def __init__(self, out_dir: Path, config: MonteCarloConfig, n_chunks: int) -> None:
        self.dir = out_dir
        self.chunks = out_dir / "chunks"
        self.config = config
        self.n_chunks = n_chunks
        self.digest = config.digest()
        self.manifest_path = out_dir / "manifest.json"
        self.has_manifest = False
        if self.manifest_path.exists():
            found, problem = self._read_manifest()
            if problem is None and found != self.digest:
                raise ConfigError(
                    str(self.manifest_path),
                    "config_hash",
                    found,
                    f"{self.digest} (this configuration and seed): the directory holds the "
                    "results of another study; use another output directory or remove it",
                )
            if problem is not None:
                warnings.warn(
                    f"{self.manifest_path}: {problem}; it is written again",
                    ResultFileWarning,
                    stacklevel=3,
                )
            self.has_manifest = problem is None
        elif self.chunks.is_dir() and any(self.chunks.glob("chunk-*.json")):
            raise ConfigError(
                str(self.manifest_path),
                "(file)",
                None,
                "a manifest next to the chunk files (the directory was not written by "
                "this program); use another output directory",
            )

    def _read_manifest(self) -> tuple[Any, str | None]:
        text, problem = _read_text(self.manifest_path, _MAX_MANIFEST_BYTES)
        if problem is not None:
            return None, problem
        try:
            manifest = json.loads(text)
        except (ValueError, RecursionError) as exc:
            return None, f"not a readable JSON file ({_first_line(exc)})"
        found = manifest.get("config_hash") if isinstance(manifest, dict) else None
        if not _is_hash(found):
            return None, "no study hash (config_hash)"
        return found, None

    def begin(self) -> None:
        """Write the manifest if there is none (atomically)."""
        if self.has_manifest:
            return
        from symrv import __version__
        from symrv.io import atomic_write_text

        config = self.config
        atomic_write_text(
            self.manifest_path,
            _dumps(
                {
                    "format": _FORMAT,
                    "config_hash": self.digest,
                    "title": config.title,
                    "source": config.source,
                    "seed": config.seed,
                    "samples": config.samples,
                    "chunk_size": config.chunk_size,
                    "chunks": self.n_chunks,
                    "symrv_version": __version__,
                    "config": config.canonical(),
                }
            ),
        )
        self.has_manifest = True

    def path(self, chunk: int) -> Path:
        return self.chunks / f"chunk-{chunk:06d}.json"

    def load(
        self, chunk: int, indices: list[int], drawn: dict[str, np.ndarray]
    ) -> tuple[list[dict[str, Any]] | None, str | None]:
        """The records of a chunk file if every check passes (module docstring).

        Returns
        -------
        (records, problem)
            ``(records, None)``; ``(None, None)`` without a file; ``(None,
            problem)`` for a file that is not trusted.
        """
        path = self.path(chunk)
        if not path.exists():
            return None, None
        text, problem = _read_text(path, _MAX_RECORD_BYTES * len(indices) + _MAX_MANIFEST_BYTES)
        if problem is not None:
            return None, problem
        try:
            data = json.loads(text)
        except (ValueError, RecursionError) as exc:
            return None, f"not a readable JSON file ({_first_line(exc)})"
        if not isinstance(data, dict):
            return None, f"a JSON {type(data).__name__}, not a chunk"
        if data.get("format") != _CHUNK_FORMAT:
            return None, f"format {_short(data.get('format'))}, not {_CHUNK_FORMAT!r}"
        if data.get("config_hash") != self.digest:
            return None, (
                f"the chunk of another study (config_hash {_short(data.get('config_hash'))}, "
                f"not {self.digest})"
            )
        if type(data.get("chunk")) is not int or data["chunk"] != chunk:
            return None, f"chunk number {_short(data.get('chunk'))}, not {chunk}"
        if data.get("indices") != indices:
            return None, f"the sample indices {_short(data.get('indices'))}, not {indices}"
        records = data.get("records")
        if not isinstance(records, list):
            return None, "no list of records"
        if len(records) != len(indices):
            return None, f"{len(records)} records for the {len(indices)} samples {indices}"
        for j, (rec, i) in enumerate(zip(records, indices, strict=True)):
            params = _jsonable({k: float(v[i]) for k, v in drawn.items()})
            problem = _record_problem(rec, i, params, self.config.lock_in)
            if problem is not None:
                return None, f"records[{j}]: {problem}"
        if data.get("sha256") != chunk_digest(self.digest, chunk, indices, records):
            return None, "the digest (sha256) does not match the records: edited or damaged"
        return records, None

    def save(self, result: dict[str, Any]) -> None:
        from symrv.io import atomic_write_text

        records = _jsonable(result["records"])
        doc = {
            "format": _CHUNK_FORMAT,
            "config_hash": self.digest,
            "chunk": result["chunk"],
            "indices": list(result["indices"]),
            "records": records,
            "sha256": chunk_digest(self.digest, result["chunk"], result["indices"], records),
        }
        atomic_write_text(self.path(result["chunk"]), _dumps(doc))


#: Largest manifest read, and the largest size of a chunk file per record (the files
#: written are about 1 kB per record): anything larger is not read.
_MAX_MANIFEST_BYTES = 1 << 20
_MAX_RECORD_BYTES = 16 << 10


def _read_text(path: Path, limit: int) -> tuple[str, str | None]:
    """The UTF-8 text of a regular file of at most ``limit`` bytes, or the problem."""
    try:
        if not path.is_file():  # a directory, FIFO or device: never opened
            return "", "not a regular file"
        with path.open("rb") as fh:
            data = fh.read(limit + 1)
    except OSError as exc:
        return "", f"not readable ({_first_line(exc)})"
    if len(data) > limit:
        return "", f"larger than {limit} bytes"
    try:
        return data.decode("utf-8"), None
    except UnicodeDecodeError as exc:
        return "", f"not a readable JSON file (not UTF-8: {exc.reason} at byte {exc.start})"


def _first_line(exc: BaseException | str, limit: int = 120) -> str:
    """The first line of an exception's message (or of a text), cut to ``limit`` characters."""
    text = str(exc).strip()
    if not text:
        return type(exc).__name__
    line = text.splitlines()[0]
    return line if len(line) <= limit else f"{line[: limit - 3]}..."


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
        return {
            "count": 0,
            "mean": None,
            "std": None,
            "min": None,
            "p05": None,
            "p50": None,
            "p95": None,
            "p99": None,
            "max": None,
        }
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
        For an invalid configuration file, dispersions of which every
        sample is an invalid vehicle or state, or an ``out_dir`` holding the
        results of another configuration.
    ValueError
        For an invalid executor, workers or scheduler.
    MonteCarloInterrupted
        On an interrupt (``KeyboardInterrupt``, SIGINT); the finished chunks
        are kept in ``out_dir``.
    MonteCarloFailedError
        When every sample failed (its ``result`` holds the result).

    Warns
    -----
    ResultFileWarning
        For each file of ``out_dir`` that is not trusted (its chunk is
        integrated again), and for chunks not kept after failures of the
        environment.
    SampleWarning
        When some drawn samples are invalid vehicles or states.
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
                f"run_montecarlo: scheduler = {scheduler!r} needs executor='dask', got {executor!r}"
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
        if store is not None:
            found, problem = store.load(chunk, indices, drawn)
            if found is not None:
                records.extend(found)
                loaded += 1
                continue
            if problem is not None:
                warnings.warn(
                    f"{store.path(chunk)}: {problem}; chunk {chunk} is integrated again",
                    ResultFileWarning,
                    stacklevel=2,
                )
        values = {k: [float(v[i]) for i in indices] for k, v in drawn.items()}
        tasks.append((config, chunk, indices, values))

    pending = [i for task in tasks for i in task[2]]
    invalid = config.invalid_samples(drawn, pending)
    if invalid and len(invalid) == n:
        raise config._all_invalid_error(drawn, min(invalid))
    if invalid:
        i = min(invalid)
        warnings.warn(
            f"{config.source}: {len(invalid)} of the {len(pending)} samples to integrate are "
            f"invalid vehicles or initial states, counted as failed (sample {i}: "
            f"{_first_line(invalid[i], 160)})",
            SampleWarning,
            stacklevel=2,
        )
    if store is not None:
        store.begin()

    from tqdm import tqdm

    done = n - len(pending)
    not_kept: list[int] = []
    with (
        _InterruptGuard(at_once=executor != "serial") as guard,
        tqdm(
            total=n,
            initial=done,
            unit="traj",
            desc=config.title or "montecarlo",
            file=sys.stderr,
            disable=not progress,
            dynamic_ncols=True,
        ) as bar,
    ):

        def finished(result: dict[str, Any]) -> None:
            nonlocal done
            with guard.deferred():
                if store is not None and result.get("keep", True):
                    store.save(result)
                elif store is not None:
                    not_kept.append(result["chunk"])
                records.extend(result["records"])
                done += len(result["indices"])
                bar.update(len(result["indices"]))

        try:
            _execute(tasks, executor, workers, scheduler, finished)
        except KeyboardInterrupt:
            kept = done - sum(len(chunks[c]) for c in not_kept)
            raise MonteCarloInterrupted(
                kept if store is not None else done, n, store.dir if store else None
            ) from None

    if not_kept:
        warnings.warn(
            f"{store.dir}: {len(not_kept)} chunks not written (first: chunk {not_kept[0]}): "
            "samples failed for a reason of the environment, not of the sample (OSError, "
            "MemoryError, ImportError); a rerun integrates them again",
            ResultFileWarning,
            stacklevel=2,
        )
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
    if failures and len(failures) == n:
        errors = Counter(f.error for f in failures)
        kinds = ", ".join(f"{count} {error}" for error, count in errors.most_common(3))
        first = failures[0]
        where = f"; see {store.dir / 'result.json'}" if store is not None else ""
        raise MonteCarloFailedError(
            f"{config.source}: every one of the {n} samples failed ({kinds}; sample "
            f"{first.index}: {first.error}: {_first_line(first.message, 160)})"
            f"{where}",
            result,
        )
    return result
