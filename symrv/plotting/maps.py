"""Figures of stability maps (seed 004 static-instability map and the other criteria).

Draws a computed :class:`symrv.maps.StabilityMap` (never computes physics):
the region shaded, the traced boundaries in black, the undamped resonances
(``λ_p = 1``, ``Gλ_p = 1``, or ``λ = 1``) as dashed lines where they lie in
the map, and a trajectory when one was given. Write the figure with
:func:`symrv.plotting.save` (deterministic PNG).
"""

from __future__ import annotations

__all__ = ["plot_stability_map"]

from typing import Any

import numpy as np

from symrv.plotting.common import figure, finish_axes
from symrv.plotting.units import check_units, display, relabel

_RESONANCE_STYLES = ("--", ":", "-.")
#: The resonance lines' labels as mathtext.
_MATH_LABELS = {
    "λ_p = 1": r"$\lambda_p = 1$",
    "Gλ_p = 1": r"$G\lambda_p = 1$",
    "λ = 1": r"$\lambda = 1$",
}


def _title(m: Any, units: str) -> str:
    """What the map shows: vehicle (or ratio form), region, and the inputs held fixed.

    The fixed values given and the defaults of the inputs neither mapped nor fixed
    (the flight condition, a ratio form's parameters), three to a line, in ``units``.
    """
    head = f"{m.vehicle}: " if m.vehicle else "ratio form: "
    shown = []
    for name, value in sorted({**m.held, **m.fixed}.items()):
        scale, unit = display(m.parameter_units.get(name, ""), value, units)
        shown.append(f"{name} = {value * scale:.5g}" + (f" {unit}" if unit else ""))
    lines = [", ".join(shown[i : i + 3]) for i in range(0, len(shown), 3)]
    return "\n".join([head + m.criterion.region, *lines])


def plot_stability_map(stability_map: Any, ax: Any = None, *, units: str = "si") -> Any:
    """Draw a stability map (seed 004 Eq. 40 map style).

    Parameters
    ----------
    stability_map : symrv.maps.StabilityMap
        The computed map.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure otherwise.
    units : str, optional
        Unit system of the axes and the title's fixed values: ``"si"`` (lengths
        of kilometres in km) or ``"imperial"`` (ft, kft, ft/s, psf, ...).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    m = stability_map
    units = check_units(units)
    if ax is None:
        fig = figure()
        ax = fig.axes[0]
    else:
        fig = ax.figure
    sx, x_unit = display(m.x_unit, m.x, units)
    sy, y_unit = display(m.y_unit, m.y, units)
    x_label, y_label = relabel(m.x_label, m.x_unit, x_unit), relabel(m.y_label, m.y_unit, y_unit)
    x, y = m.x * sx, m.y * sy
    region = m.region.astype(float)
    if np.any(m.region):  # legend entries only for what is drawn
        ax.contourf(x, y, region, levels=[0.5, 1.5], colors=["#f4a582"], alpha=0.8)
        ax.plot([], [], "s", color="#f4a582", label=m.criterion.region)
    for k, curve in enumerate(m.boundaries):
        ax.plot(
            curve.points[:, 0] * sx,
            curve.points[:, 1] * sy,
            "k-",
            lw=1.2,
            zorder=3,
            label="traced boundary" if k == 0 else None,
        )
    for (label, field), style in zip(m.resonances.items(), _RESONANCE_STYLES * 4, strict=False):
        finite = field[np.isfinite(field)]
        if finite.size and finite.min() < 1.0 < finite.max():
            # above the traced boundary, which they may coincide with (the static band)
            ax.contour(
                x,
                y,
                field,
                levels=[1.0],
                colors=["#2166ac"],
                linewidths=1.0,
                linestyles=[style],
                zorder=4,
            )
            ax.plot([], [], color="#2166ac", ls=style, lw=1.0, label=_MATH_LABELS.get(label, label))
    if m.trajectory is not None:
        tx, ty = m.trajectory
        ax.plot(
            np.asarray(tx) * sx,
            np.asarray(ty) * sy,
            "-",
            color="#1b7837",
            lw=1.2,
            label="trajectory",
        )
    finish_axes(
        ax,
        xlabel=x_label,
        ylabel=y_label,
        title=_title(m, units),
        xlim=(x[0], x[-1]),
        ylim=(y[0], y[-1]),
        legend={"fontsize": 7, "loc": "best"},
    )
    fig.tight_layout()
    return fig
