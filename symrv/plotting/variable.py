"""Figures of the variable-asymmetry analysis (thesis Ch. VI, Figs. 5–9).

Like :mod:`symrv.plotting`, every function takes computed data and returns a
:class:`matplotlib.figure.Figure`; write it with :func:`symrv.plotting.save`.
"""

from __future__ import annotations

__all__ = ["plot_equilibrium_ratios", "plot_roll_histories", "plot_stability_regions"]

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from symrv.plotting.common import GRID, figure, finish_axes

_COLOURS = ("C0", "C1", "C2", "C3", "C4", "C5", "C6")


def plot_equilibrium_ratios(
    lam: np.ndarray,
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
    *,
    endpoints: Mapping[str, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None,
    points: Sequence[tuple[float, float, float, str, bool]] = (),
    title: str = "",
    ratio_limit: float | None = None,
) -> Any:
    """Amplitude ratio and phase shift of the ball equilibrium against ``λ`` (thesis Figs. 5–6).

    Parameters
    ----------
    lam : numpy.ndarray
        Roll-rate ratio (abscissa).
    curves : mapping
        Label → ``(θ_eq/θ_T, φ_T − φ_eq in deg)``, NaN where no equilibrium.
    endpoints : mapping, optional
        Label (of ``curves``) → ``(λ, ratio, phase)`` of the end points of the
        real-``N`` regions, drawn as asterisks.
    points : sequence of (λ, ratio, phase, label, filled)
        Simulated or numerically solved equilibria: filled circles, or open
        squares for ``filled`` False (an unstable one).
    title : str, optional
        Figure title.
    ratio_limit : float, optional
        Upper limit of the ratio axis.

    Returns
    -------
    matplotlib.figure.Figure
        Two stacked panels.
    """
    fig = Figure(figsize=(6.4, 6.6), dpi=120)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    for k, (label, (ratio, phase)) in enumerate(curves.items()):
        colour = _COLOURS[k % len(_COLOURS)]
        ax1.plot(lam, ratio, "-", color=colour, lw=1.1, label=label)
        ax2.plot(lam, phase, "-", color=colour, lw=1.1, label=label)
        if endpoints and label in endpoints:
            el, er, ep = endpoints[label]
            ax1.plot(el, er, "*", color=colour, ms=9, mec="k", mew=0.4)
            ax2.plot(el, ep, "*", color=colour, ms=9, mec="k", mew=0.4)
    seen: set[str] = set()
    for lam_p, ratio_p, phase_p, label, filled in points:
        marker, face = ("o", "k") if filled else ("s", "none")
        kw = {"label": label} if label not in seen else {}
        seen.add(label)
        ax1.plot([lam_p], [ratio_p], marker, mfc=face, mec="k", ms=6, ls="none", **kw)
        ax2.plot([lam_p], [phase_p], marker, mfc=face, mec="k", ms=6, ls="none")
    for ax in (ax1, ax2):
        ax.axvline(1.0, color="0.5", lw=0.6, ls="--")
    finish_axes(
        ax1,
        ylabel="θ_eq / θ_T",
        title=title,
        ylim=None if ratio_limit is None else (0.0, ratio_limit),
        grid=GRID,
        legend={"fontsize": 7, "loc": "upper right", "ncol": 2},
    )
    finish_axes(
        ax2, xlabel="λ = p / p_cr", ylabel="φ_T − φ_eq, deg", ylim=(-180.0, 180.0), grid=GRID
    )
    ax2.set_yticks(np.arange(-180, 181, 60))
    fig.tight_layout()
    return fig


def plot_stability_regions(
    lam: np.ndarray,
    y: np.ndarray,
    necessary: np.ndarray,
    stable: np.ndarray,
    *,
    ylabel: str,
    title: str = "",
    checks: Sequence[tuple[float, float, bool]] = (),
) -> Any:
    """Map of the ``N > 0`` ball equilibrium: 4-31 against the full polynomial (thesis Ch. VI).

    Parameters
    ----------
    lam : numpy.ndarray
        Roll-rate ratio axis.
    y : numpy.ndarray
        Second axis (e.g. dynamic pressure).
    necessary, stable : numpy.ndarray
        Boolean grids of shape ``(len(y), len(lam))``: the necessary
        condition ``−KN > 0`` and the full polynomial's Routh verdict; NaN
        (as False in both) where ``N`` is imaginary.
    ylabel : str
        Label of the second axis.
    title : str, optional
        Figure title.
    checks : sequence of (λ, y, stable)
        Eigenvalues of the unreduced equations at single points (filled:
        stable, open: unstable).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: the coloured map and the single-point checks.
    """
    fig = figure(6.4, 4.4)
    ax = fig.axes[0]
    code = np.zeros(necessary.shape)
    code[necessary & stable] = 2.0
    code[necessary & ~stable] = 1.0
    cmap = ListedColormap(["#dddddd", "#f4a582", "#92c5de"])
    ax.pcolormesh(lam, y, code, cmap=cmap, vmin=-0.5, vmax=2.5, shading="nearest")
    for lam_p, y_p, ok in checks:
        ax.plot([lam_p], [y_p], "o", mfc="k" if ok else "none", mec="k", ms=6)
    ax.axvline(1.0, color="k", lw=0.6, ls="--")
    handles = [
        Patch(color="#92c5de", label="4-31 holds, full polynomial stable"),
        Patch(color="#f4a582", label="4-31 holds, full polynomial unstable"),
        Patch(color="#dddddd", label="no equilibrium (N imaginary)"),
    ]
    legend = {"handles": handles, "fontsize": 7, "loc": "upper right"}
    finish_axes(ax, xlabel="λ = p / p_cr", ylabel=ylabel, title=title, legend=legend)
    fig.tight_layout()
    return fig


def plot_roll_histories(
    histories: Mapping[str, tuple[np.ndarray, np.ndarray]],
    *,
    ylabel: str,
    extra: Mapping[str, tuple[np.ndarray, np.ndarray]] | None = None,
    title: str = "",
    hlines: Sequence[float] = (),
) -> Any:
    """Roll rate or roll-rate ratio of several runs against time (thesis Figs. 7–9).

    Parameters
    ----------
    histories : mapping
        Label → ``(t, y)`` of each run (solid lines).
    ylabel : str
        Label of the ordinate.
    extra : mapping, optional
        Label → ``(t, y)`` of reference curves (dashed black), e.g. ``p_cr`` or ``|μ|``.
    title : str, optional
        Figure title.
    hlines : sequence of float, optional
        Ordinates of thin reference lines (e.g. ``λ = ±1``).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: the runs and the reference curves.
    """
    fig = figure(6.4, 4.4)
    ax = fig.axes[0]
    for k, (label, (t, y)) in enumerate(histories.items()):
        ax.plot(t, y, color=_COLOURS[k % len(_COLOURS)], lw=1.0, label=label)
    styles = ("--", ":", "-.")
    for k, (label, (t, y)) in enumerate((extra or {}).items()):
        ax.plot(t, y, color="k", lw=0.9, ls=styles[k % len(styles)], label=label)
    for y0 in hlines:
        ax.axhline(y0, color="0.5", lw=0.5)
    legend = {"fontsize": 7, "loc": "best"}
    finish_axes(ax, xlabel="time, s", ylabel=ylabel, title=title, grid=GRID, legend=legend)
    fig.tight_layout()
    return fig
