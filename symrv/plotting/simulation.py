"""Figures of the simulator checks: time histories with marked instants and bands.

Like :mod:`symrv.plotting`, the functions take computed data and return the
:class:`matplotlib.figure.Figure`; save it with :func:`symrv.plotting.save`.
"""

from __future__ import annotations

__all__ = ["plot_histories"]

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from symrv.plotting.common import GRID, figure, finish_axes


def plot_histories(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
    vlines: Sequence[tuple[float, str]] = (),
    spans: Sequence[tuple[float, float, str] | tuple[float, float, str, str]] = (),
    ylim: tuple[float, float] | None = None,
) -> Any:
    """Plot curves that have their own abscissae, with marked times and shaded bands.

    Used for the seed 004 Fig. 4 reproduction: total angle of attack against
    time for several values of G (the runs may stop at different times),
    with the undamped resonance crossings as vertical lines and the
    statically unstable interval as a shaded band.

    Parameters
    ----------
    curves : mapping
        Label → ``(x, y)`` arrays.
    xlabel, ylabel, title : str
        Labels.
    vlines : sequence of (float, str)
        Vertical reference lines (e.g. resonance crossings) with labels; lines
        with an empty label are drawn without a legend entry.
    spans : sequence of (float, float, str) or (float, float, str, str)
        Shaded intervals ``[x0, x1]`` with labels and, optionally, a
        Matplotlib colour (default: one of the curve colours).
    ylim : tuple, optional
        Ordinate limits.

    Returns
    -------
    matplotlib.figure.Figure
        One axes: the curves, the marked times and bands, and the legend.
    """
    fig = figure(6.5, 4.2)
    ax = fig.axes[0]
    colours = ("0.55", "tab:blue", "tab:red", "tab:green", "tab:purple")
    for k, span in enumerate(spans):
        x0, x1, label = span[:3]
        colour = span[3] if len(span) > 3 else colours[(k + 2) % len(colours)]
        ax.axvspan(x0, x1, color=colour, alpha=0.12, lw=0, label=label or None)
    for k, (label, (x, y)) in enumerate(curves.items()):
        ax.plot(np.asarray(x), np.asarray(y), color=colours[k % len(colours)], lw=0.8, label=label)
    styles = (":", "--", "-.")
    for k, (value, label) in enumerate(vlines):
        ax.axvline(value, color="k", lw=0.7, ls=styles[k % len(styles)], label=label or None)
    legend = {"fontsize": 7, "loc": "upper left"}
    finish_axes(ax, xlabel=xlabel, ylabel=ylabel, title=title, ylim=ylim, grid=GRID, legend=legend)
    fig.tight_layout()
    return fig
