"""Alias of :mod:`symrv.montecarlo` (dispersion studies), kept for its import path.

The runner, store and statistics live in :mod:`symrv.montecarlo`, above the
simulator; this module only re-exports the public names it held
(docs/api.md). Nothing in symrv imports it.
"""

from __future__ import annotations

from symrv.montecarlo import (
    EXECUTORS,
    METRICS,
    LockIn,
    MonteCarloConfig,
    MonteCarloFailedError,
    MonteCarloInterrupted,
    MonteCarloResult,
    ResultFileWarning,
    SampleFailure,
    SampleWarning,
    chunk_digest,
    detect_lock_in,
    dispersion_statistics,
    run_montecarlo,
    trajectory_metrics,
)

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
