"""Figures of the roll analyses (seed 000): curve families with marked roots.

Like :mod:`symrv.plotting`, the functions take computed data and return the
:class:`matplotlib.figure.Figure`; save it with :func:`symrv.plotting.save`.
"""

from __future__ import annotations

__all__ = ["plot_curves_with_roots"]

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from symrv.plotting.common import LEGEND, finish_axes, plot_curves


def plot_curves_with_roots(
    x: np.ndarray,
    curves: Mapping[str, np.ndarray],
    roots: Mapping[str, Sequence[float]],
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
    hlines: Sequence[tuple[float, str]] = (),
    vlines: Sequence[tuple[float, str]] = (),
    ylim: tuple[float, float] | None = None,
) -> Any:
    """Plot a family of curves ``y(x)`` and mark given zeros of each on the axis.

    Used for seed 000 Fig. 3 (``G`` against ``B/E`` with the roll equilibria
    ``(B/E)_e`` of Eq. 16 marked).

    Parameters
    ----------
    x, curves, xlabel, ylabel, title, hlines, ylim
        Passed to :func:`symrv.plotting.plot_curves` (abscissa, label → ordinate
        array, labels, horizontal reference lines, ordinate limits).
    roots : mapping
        Label (of ``curves``) → abscissae of its zeros, drawn as markers on
        ``y = 0`` in the curve's colour.
    vlines : sequence of (float, str)
        Vertical reference lines (e.g. resonance ``B/E = 1``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = plot_curves(
        x, curves, xlabel=xlabel, ylabel=ylabel, title=title, hlines=hlines, ylim=ylim
    )
    ax = fig.axes[0]
    colours = {line.get_label(): line.get_color() for line in ax.get_lines()}
    for label, xs in roots.items():
        xs = np.asarray(xs, dtype=float)
        ax.plot(xs, np.zeros_like(xs), "o", ms=5, mfc="none", color=colours.get(label, "k"))
    for value, label in vlines:
        ax.axvline(value, color="0.4", lw=0.8, ls=":", label=label)
    ax.axhline(0.0, color="k", lw=0.5)
    finish_axes(ax, xlim=(float(x[0]), float(x[-1])), legend=LEGEND if vlines else None)
    fig.tight_layout()
    return fig
