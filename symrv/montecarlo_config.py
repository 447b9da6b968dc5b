"""Alias of :mod:`symrv.montecarlo.study` (the dispersion-study file), kept for its import path.

The study's records and validation live in :mod:`symrv.montecarlo`; this
module only re-exports the names it held (docs/api.md).
"""

from __future__ import annotations

from symrv.montecarlo.study import (
    DISTRIBUTIONS,
    LIMITS,
    PARAMETERS,
    Dispersion,
    LockInCriterion,
    MonteCarloConfig,
    SimulationSettings,
    parse_value,
)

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
