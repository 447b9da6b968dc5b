"""Roll lock-in and the other numbers a dispersion study keeps of each trajectory.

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

:func:`trajectory_metrics` reduces a trajectory to the numbers of
:data:`METRICS`.
"""

from __future__ import annotations

__all__ = ["METRICS", "LockIn", "detect_lock_in", "trajectory_metrics"]

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from symrv.montecarlo.settings import LockInCriterion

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

_TERMINATIONS = ("t_end", "altitude", "divergence", "failure")

#: Relative tolerance of the dwell comparison (output grids are rounded).
_DWELL_RTOL = 1e-9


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
