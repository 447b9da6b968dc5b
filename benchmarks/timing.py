"""Timing helpers shared by the benchmarks."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np


def best_interleaved(
    fns: dict[str, Callable[[], object]], repeats: int
) -> tuple[dict[str, float], dict[str, float]]:
    """Best wall time of each function over ``repeats`` rounds, one call of each per round.

    Also returns, for that best call, the process CPU time over the wall time:
    the number of cores the call actually had (other work on a shared machine
    takes cores from a multi-threaded call). OpenMP's threads spin for a
    moment after a parallel call, which can lift the figure slightly above the
    thread count.
    """
    best = dict.fromkeys(fns, np.inf)
    cores = dict.fromkeys(fns, 0.0)
    for _ in range(repeats):
        for label, fn in fns.items():
            t0, c0 = time.perf_counter(), time.process_time()
            fn()
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            if wall < best[label]:
                best[label], cores[label] = wall, cpu / wall
    return best, cores
