"""The outcome of a study: the per-sample table, its statistics and the result JSON.

:func:`dispersion_statistics` sums a per-sample table up: the probability
of roll lock-in and of divergence over the completed samples with
Clopper–Pearson intervals (also counting each failed sample either way),
the terminations, and a summary of every metric and dispersed parameter.
:meth:`MonteCarloResult.to_json` is deterministic for a configuration and
seed.
"""

from __future__ import annotations

__all__ = ["MonteCarloResult", "SampleFailure", "dispersion_statistics"]

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.montecarlo.metrics import _TERMINATIONS, METRICS
from symrv.montecarlo.settings import LockInCriterion
from symrv.montecarlo.store import _FORMAT, _dumps, _jsonable
from symrv.montecarlo.study import MonteCarloConfig

if TYPE_CHECKING:
    import scipy.stats as stats

    from symrv import plotting
    from symrv.plotting import dispersion as dispersion_plot
else:
    stats = lazy_import("scipy.stats")  # its import costs ~0.3 s; only for the intervals
    plotting = lazy_import("symrv.plotting")
    dispersion_plot = lazy_import("symrv.plotting.dispersion")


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
    samples_computed : int
        Samples integrated by this run (not those resumed), for its rate.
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
    samples_computed: int = 0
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

    def lock_in_convergence(self, points: int = 100) -> tuple[np.ndarray, ...]:
        """The lock-in fraction of the first n samples, with its confidence band, against n.

        Failed samples are left out (as in :attr:`statistics`); the band is the
        Clopper–Pearson interval at the study's confidence level.

        Parameters
        ----------
        points : int, optional
            Number of sample counts, spaced evenly on a log scale from 1 to all.

        Returns
        -------
        tuple of numpy.ndarray
            ``(n, fraction, low, high)``.
        """
        ok = ~np.asarray(self.samples["failed"], dtype=bool)
        locked = np.asarray(self.samples["locked_in"], dtype=bool)[ok]
        total = locked.size
        if total == 0:
            empty = np.zeros(0)
            return empty, empty, empty, empty
        n = np.unique(np.geomspace(1, total, num=min(points, total)).round().astype(int))
        hits = np.cumsum(locked)[n - 1]
        level = self.config.confidence
        bands = np.array([_interval(int(k), int(m), level) for k, m in zip(hits, n, strict=True)])
        return n.astype(float), hits / n, bands[:, 0], bands[:, 1]

    def plot(self, path: str | Path | None = None, *, dpi: float | None = None) -> Any:
        """The peak total angle of attack and the convergence of P(lock-in) (two panels).

        Parameters
        ----------
        path : str or pathlib.Path, optional
            Save the figure there as well (PNG, PDF or SVG by the suffix).
        dpi : float, optional
            Resolution of a PNG, dots per inch.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (:func:`symrv.plotting.dispersion.plot_dispersion`).
        """
        n, fraction, low, high = self.lock_in_convergence()
        s = self.statistics
        title = f"{self.config.title or 'dispersion study'}: {s['completed']} samples"
        fig = dispersion_plot.plot_dispersion(
            self.samples["peak_total_alpha"],
            n,
            fraction,
            (low, high),
            confidence=self.config.confidence,
            title=title,
        )
        if path is not None:
            plotting.save(fig, path, dpi=dpi)
        return fig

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
    """Clopper–Pearson (exact binomial) interval of a proportion ``k/n`` (SciPy's binomtest)."""
    if n == 0:
        return None
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=confidence, method="exact")
    return [float(ci.low), float(ci.high)]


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
