"""Figures of a dispersion study: the spread of a metric and the convergence of P(lock-in).

Draws the numbers a :class:`symrv.montecarlo.MonteCarloResult` holds (never
computes physics): a histogram of the peak total angle of attack, and the
estimate of the lock-in probability with its confidence band as the samples
accumulate, so a reader sees whether the study has run long enough.
"""

from __future__ import annotations

__all__ = ["plot_dispersion"]

from collections.abc import Sequence

import numpy as np

from symrv.plotting.common import LEGEND, figure, finish_axes


def plot_dispersion(
    peak_total_alpha: Sequence[float],
    counts: Sequence[int],
    probability: Sequence[float],
    band: tuple[Sequence[float], Sequence[float]],
    *,
    confidence: float,
    title: str | None = None,
) -> object:
    """Two panels: the histogram of the peak total angle of attack and P(lock-in) against n.

    Parameters
    ----------
    peak_total_alpha : sequence of float
        Peak total angle of attack of each completed sample, rad (NaN left out).
    counts : sequence of int
        Numbers of samples at which the estimate is shown.
    probability : sequence of float
        The lock-in fraction of the first ``counts[i]`` samples.
    band : (sequence of float, sequence of float)
        Lower and upper confidence bounds at ``counts`` (Clopper–Pearson).
    confidence : float
        Their confidence level, e.g. 0.95.
    title : str, optional
        Figure title (the study, vehicle and sample count).

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel figure.
    """
    fig = figure(6.4, 6.0, rows=2)
    hist, conv = fig.axes
    values = np.degrees(np.asarray(peak_total_alpha, dtype=float))
    values = values[np.isfinite(values)]
    if values.size:
        hist.hist(values, bins=min(50, max(10, values.size // 10)), color="#4393c3")
    finish_axes(
        hist,
        xlabel="peak total angle of attack, deg",
        ylabel="samples",
        title=title or "",
    )
    n = np.asarray(counts, dtype=float)
    conv.fill_between(
        n, band[0], band[1], color="#fddbc7", label=f"{confidence:.0%} Clopper–Pearson band"
    )
    conv.plot(n, probability, color="#b2182b", lw=1.2, label="P(lock-in) estimate")
    finish_axes(
        conv,
        xlabel="samples n",
        ylabel="P(lock-in)",
        xlim=(n[0], n[-1]) if n.size else None,
        ylim=(0.0, 1.0),
        legend=LEGEND,
    )
    fig.tight_layout()
    return fig
