"""Monte Carlo dispersion studies of roll lock-in.

Asymmetries (c.g. offset, constant moments, principal-axis tilt, ...) and
initial conditions (roll rate, incidence, ...) are drawn from the
distributions of a :class:`~symrv.montecarlo.study.MonteCarloConfig`;
every sample is integrated by :func:`symrv.simulate.six_dof` and reduced
to a few numbers (:func:`~symrv.montecarlo.metrics.trajectory_metrics`),
and the study to statistics: the probability of roll lock-in with a
confidence interval, the peak total angle of attack, the roll-rate
excursion and the others of :data:`~symrv.montecarlo.metrics.METRICS`.

The stages, each in its module (every public name is re-exported here):

- :mod:`symrv.montecarlo.study` — the study file (TOML) and its validation
  (:class:`MonteCarloConfig`); :mod:`~symrv.montecarlo.parsing` reads its
  tables, :mod:`~symrv.montecarlo.sampling` holds the dispersible
  parameters and their random streams (:class:`Dispersion`),
  :mod:`~symrv.montecarlo.settings` the integration settings, the lock-in
  criterion and the limits.
- :mod:`symrv.montecarlo.metrics` — lock-in detection and the per-sample
  metrics of a trajectory.
- :mod:`symrv.montecarlo.store` — the output directory: manifest, chunk
  files with digests, the checks of a resume.
- :mod:`symrv.montecarlo.result` — the per-sample table, the statistics and
  the result JSON.
- :mod:`symrv.montecarlo.run` — :func:`run_montecarlo`: executors, worker
  processes, interrupts.

Reproducibility
---------------
All samples are drawn up front in the calling process
(:meth:`~symrv.montecarlo.study.MonteCarloConfig.draw`), chunks of
``chunk_size`` samples are integrated by an executor, and the results are
sorted by sample index: the samples, the statistics and the JSON output of
the same configuration and seed are bit-identical on every executor and
for any number of workers.
"""

from __future__ import annotations

__all__ = [
    "DISTRIBUTIONS",
    "EXECUTORS",
    "LIMITS",
    "METRICS",
    "PARAMETERS",
    "Dispersion",
    "LockIn",
    "LockInCriterion",
    "MonteCarloConfig",
    "MonteCarloFailedError",
    "MonteCarloInterrupted",
    "MonteCarloResult",
    "ResultFileWarning",
    "SampleFailure",
    "SampleWarning",
    "SimulationSettings",
    "chunk_digest",
    "detect_lock_in",
    "dispersion_statistics",
    "run_montecarlo",
    "trajectory_metrics",
]

from symrv.montecarlo.metrics import METRICS, LockIn, detect_lock_in, trajectory_metrics
from symrv.montecarlo.result import MonteCarloResult, SampleFailure, dispersion_statistics
from symrv.montecarlo.run import (
    EXECUTORS,
    MonteCarloFailedError,
    MonteCarloInterrupted,
    SampleWarning,
    run_montecarlo,
)
from symrv.montecarlo.store import ResultFileWarning, chunk_digest
from symrv.montecarlo.study import (
    DISTRIBUTIONS,
    LIMITS,
    PARAMETERS,
    Dispersion,
    LockInCriterion,
    MonteCarloConfig,
    SimulationSettings,
)
