"""All matplotlib lives here: figures a paper could print.

Every function takes computed data (never computes physics itself) and
returns the :class:`matplotlib.figure.Figure`; :func:`save` writes it
atomically and deterministically (no timestamps in the PNG metadata).
"""

from __future__ import annotations

import io
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["figure", "plot_curves", "plot_region_map", "plot_trajectory", "save"]


def figure(width: float = 6.0, height: float = 4.0) -> Any:
    """Return a new figure with one axes, on the Agg canvas (no display needed).

    Parameters
    ----------
    width, height : float
        Size in inches.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; ``fig.axes[0]`` is its axes.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), dpi=120)
    fig.add_subplot(1, 1, 1)
    return fig


def plot_curves(
    x: np.ndarray,
    curves: Mapping[str, np.ndarray],
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
    hlines: Sequence[tuple[float, str]] = (),
    ylim: tuple[float, float] | None = None,
    annotations: Sequence[tuple[float, float, str]] = (),
) -> Any:
    """Plot a family of curves ``y(x)`` with optional reference lines.

    Parameters
    ----------
    x : numpy.ndarray
        Abscissa.
    curves : mapping
        Label → ordinate array.
    xlabel, ylabel, title : str
        Axis labels and title.
    hlines : sequence of (float, str)
        Horizontal reference lines with labels.
    ylim : tuple, optional
        Ordinate limits.
    annotations : sequence of (x, y, text)
        Text placed in data coordinates.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = figure()
    ax = fig.axes[0]
    for label, y in curves.items():
        ax.plot(x, y, label=label)
    for value, label in hlines:
        ax.axhline(value, color="k", lw=0.8, ls="--", label=label)
    for xa, ya, text in annotations:
        ax.text(xa, ya, text, fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig


def plot_region_map(
    x: np.ndarray,
    y: np.ndarray,
    unstable: np.ndarray,
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
    boundaries: Mapping[str, Sequence[tuple[np.ndarray, np.ndarray]]] | None = None,
    vlines: Sequence[tuple[float, str]] = (),
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]] | None = None,
) -> Any:
    """Shade a region (``unstable`` True) of a 2-D parameter grid and draw boundaries.

    Parameters
    ----------
    x, y : numpy.ndarray
        1-D grid axes.
    unstable : numpy.ndarray
        Boolean array of shape ``(len(y), len(x))``.
    xlabel, ylabel, title : str
        Labels.
    boundaries : mapping, optional
        Label → list of (x, y) segments of exact boundary curves.
    vlines : sequence of (float, str)
        Vertical reference lines (e.g. resonance λ = 1).
    curves : mapping, optional
        Further labelled curves (e.g. the other resonance Gλ = 1).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = figure()
    ax = fig.axes[0]
    ax.contourf(x, y, unstable.astype(float), levels=[0.5, 1.5], colors=["#f4a582"], alpha=0.8)
    for label, segments in (boundaries or {}).items():
        for k, (bx, by) in enumerate(segments):
            ax.plot(bx, by, "k-", lw=1.2, label=label if k == 0 else None)
    for label, (cx, cy) in (curves or {}).items():
        ax.plot(cx, cy, "b:", lw=1.0, label=label)
    for value, label in vlines:
        ax.axvline(value, color="b", lw=0.8, ls="--", label=label)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    return fig


def plot_trajectory(t: np.ndarray, states: Mapping[str, np.ndarray], *, title: str = "") -> Any:
    """Three stacked panels of a simulated trajectory against time.

    Total angle of attack (deg); roll rate with ``±p_cr`` (rad/s); altitude
    (km) where it is known.

    Parameters
    ----------
    t : numpy.ndarray
        Time, s.
    states : mapping
        Named histories (``total_alpha``, ``p``, ``p_cr``, ``altitude``).
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.0, 6.5), dpi=120)
    axes = fig.subplots(3, 1, sharex=True)
    axes[0].plot(t, np.degrees(states["total_alpha"]), "k-", lw=0.8)
    axes[0].set_ylabel("total angle of attack, deg")
    axes[1].plot(t, states["p"], "k-", lw=1.0, label="p")
    if np.any(np.isfinite(states["p_cr"])):
        axes[1].plot(t, states["p_cr"], "b--", lw=0.8, label="±p_cr")
        axes[1].plot(t, -states["p_cr"], "b--", lw=0.8)
    axes[1].set_ylabel("roll rate, rad/s")
    axes[1].legend(fontsize=8, loc="best")
    h = states["altitude"]
    if np.any(np.isfinite(h)):
        axes[2].plot(t, h / 1000.0, "k-", lw=1.0)
    axes[2].set_ylabel("altitude, km")
    axes[2].set_xlabel("time, s")
    if title:
        axes[0].set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def save(fig: Any, path: str | os.PathLike[str]) -> Path:
    """Write ``fig`` as PNG atomically, without time-dependent metadata.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : path-like
        Destination ``.png``.

    Returns
    -------
    pathlib.Path
        The written file.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from symrv.io import atomic_write_bytes

    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    return atomic_write_bytes(path, buf.getvalue())
