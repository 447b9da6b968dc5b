"""Shared figure machinery of :mod:`symrv.plotting`: new figures, generic plots, saving, data.

Every function takes computed data (never computes physics itself) and
returns the :class:`matplotlib.figure.Figure`; :func:`save` writes it
atomically and deterministically for a given machine (no software name or
date in the PNG, PDF or SVG metadata) and, on request, the data it draws
(:func:`figure_data`): the PNG's pixels depend on the machine's floating
point, the plotted series are what can be compared between machines. The
topic modules (:mod:`symrv.plotting.maps` and the others) build on
:func:`figure` and :func:`plot_curves`, and finish every axes with
:func:`finish_axes`.
"""

from __future__ import annotations

__all__ = [
    "figure",
    "figure_data",
    "figure_data_json",
    "math_subscripts",
    "plot_curves",
    "plot_region_map",
    "plot_trajectory",
    "save",
]

import io
import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PathCollection, QuadMesh
from matplotlib.contour import ContourSet
from matplotlib.figure import Figure
from matplotlib.path import Path as MPath

from symrv.io import atomic_write_bytes, atomic_write_text
from symrv.plotting.units import display

#: Significant digits kept in the plotted data (far beyond what a figure shows,
#: and beyond the reproducibility of any integrated series).
DATA_DIGITS = 10
#: Points kept per plotted series; longer series are thinned to every k-th point
#: (the last one always kept), deterministically for a given length.
DATA_MAX_POINTS = 2000
#: Grid of the curve plots (keyword arguments of :meth:`matplotlib.axes.Axes.grid`).
GRID = {"lw": 0.3}
#: Legend of the curve plots (keyword arguments of :meth:`matplotlib.axes.Axes.legend`).
LEGEND = {"fontsize": 8, "loc": "best"}
#: Metadata per output format: no software name, no date.
_METADATA = {
    "png": {"Software": None},
    "pdf": {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None},
    "svg": {"Creator": None, "Date": None},
}


def figure(width: float = 6.0, height: float = 4.0, rows: int = 1) -> Any:
    """Return a new figure with ``rows`` axes above each other, on the Agg canvas.

    Parameters
    ----------
    width, height : float
        Size in inches.
    rows : int, optional
        Number of axes, stacked (no display needed).

    Returns
    -------
    matplotlib.figure.Figure
        The figure; ``fig.axes`` are its axes, top first.
    """
    fig = Figure(figsize=(width, height), dpi=120)
    for k in range(rows):
        fig.add_subplot(rows, 1, k + 1)
    return fig


def finish_axes(
    ax: Any,
    *,
    xlabel: str | None = None,
    ylabel: str | None = None,
    title: str = "",
    xlim: tuple[float, float] | None = None,
    ylim: tuple[float, float] | None = None,
    grid: Mapping[str, Any] | None = None,
    legend: Mapping[str, Any] | None = None,
) -> None:
    """Finish one axes of a figure: axis labels, title, limits, grid and legend.

    Each is drawn only where it is given; the title at 10 pt. The figure's
    layout is left to the caller (``fig.tight_layout()`` once every axes of the
    figure is finished).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes, with its data already drawn.
    xlabel, ylabel : str, optional
        Axis labels.
    title : str, optional
        Title of the axes (none where empty).
    xlim, ylim : tuple of float, optional
        Axis limits.
    grid : mapping, optional
        Keyword arguments of :meth:`matplotlib.axes.Axes.grid` (e.g. :data:`GRID`);
        no grid where None.
    legend : mapping, optional
        Keyword arguments of :meth:`matplotlib.axes.Axes.legend` (e.g.
        :data:`LEGEND`); no legend where None.
    """
    if xlabel is not None:
        ax.set_xlabel(xlabel)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    if xlim is not None:
        ax.set_xlim(*xlim)
    if ylim is not None:
        ax.set_ylim(*ylim)
    if grid is not None:
        ax.grid(True, **grid)
    if legend is not None:
        ax.legend(**legend)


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
        One axes: the curves, the reference lines and texts, and the legend.
    """
    fig = figure()
    ax = fig.axes[0]
    for label, y in curves.items():
        ax.plot(x, y, label=label)
    for value, label in hlines:
        ax.axhline(value, color="k", lw=0.8, ls="--", label=label)
    for xa, ya, text in annotations:
        ax.text(xa, ya, text, fontsize=8)
    finish_axes(ax, xlabel=xlabel, ylabel=ylabel, title=title, ylim=ylim, grid=GRID, legend=LEGEND)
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
        One axes: the shaded region, the boundaries and lines, and the legend.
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
    finish_axes(
        ax,
        xlabel=xlabel,
        ylabel=ylabel,
        title=title,
        xlim=(x[0], x[-1]),
        ylim=(y[0], y[-1]),
        legend={"fontsize": 8, "loc": "upper right"},
    )
    fig.tight_layout()
    return fig


def plot_trajectory(
    t: np.ndarray, states: Mapping[str, np.ndarray], *, title: str = "", units: str = "si"
) -> Any:
    """Three stacked panels of a simulated trajectory against time.

    Total angle of attack (deg); roll rate with ``±p_cr`` (rad/s); altitude
    (km, or kft in imperial units) where it is known.

    Parameters
    ----------
    t : numpy.ndarray
        Time, s.
    states : mapping
        Named histories (``total_alpha``, ``p``, ``p_cr``, ``altitude``).
    title : str, optional
        Figure title.
    units : str, optional
        ``"si"`` (default) or ``"imperial"`` (:mod:`symrv.plotting.units`).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = Figure(figsize=(6.0, 6.5), dpi=120)
    axes = fig.subplots(3, 1, sharex=True)
    axes[0].plot(t, np.degrees(states["total_alpha"]), "k-", lw=0.8)
    axes[1].plot(t, states["p"], "k-", lw=1.0, label="p")
    if np.any(np.isfinite(states["p_cr"])):
        axes[1].plot(t, states["p_cr"], "b--", lw=0.8, label=r"$\pm p_{cr}$")
        axes[1].plot(t, -states["p_cr"], "b--", lw=0.8)
    h = states["altitude"]
    scale, h_unit = display("m", [1e6], units)  # km or kft whatever the range
    if np.any(np.isfinite(h)):
        axes[2].plot(t, h * scale, "k-", lw=1.0)
    finish_axes(axes[0], ylabel="total angle of attack, deg", title=title)
    finish_axes(axes[1], ylabel="roll rate, rad/s", legend=LEGEND)
    finish_axes(axes[2], xlabel="time, s", ylabel=f"altitude, {h_unit}")
    fig.tight_layout()
    return fig


#: A one-letter symbol (Latin or Greek) with a subscript: ``p_cr``, ``λ_p``, ``δ_α``, ``C_{Mq}``
#: (a Greek subscript is one letter: ``μ_pμ_y`` is two symbols).
_SUBSCRIPT = re.compile(r"([A-Za-zΑ-Ωα-ω])_(\{[^{}$]*\}|[A-Za-z0-9]+|[Α-Ωα-ω])")


def _subscripts_outside_math(text: str) -> str:
    out, done, last = [], 0, -1
    for m in _SUBSCRIPT.finditer(text):
        before = text[m.start() - 1] if m.start() else ""
        if m.start() != last and (before.isalnum() or before == "_"):
            continue  # inside a word or identifier: thesis_table1, Cm_alpha, roll_rate
        sub = m.group(2).strip("{}")
        sub = rf"\mathrm{{{sub}}}" if len(sub) > 1 else sub  # words upright, symbols italic
        out += [text[done : m.start()], f"${m.group(1)}_{{{sub}}}$"]
        done = last = m.end()
    return "".join([*out, text[done:]])


def math_subscripts(text: str) -> str:
    r"""Typeset the subscripts of a figure text as mathtext: ``p_cr`` → ``$p_{\mathrm{cr}}$``.

    A one-letter symbol (Latin or Greek) followed by ``_`` and a subscript becomes
    mathtext; a subscript of several letters is set upright. Identifiers are left
    as they are (``Cm_alpha``, ``rvrtv_g115``: the ``_`` follows a longer word), and
    so is text already between ``$`` signs.

    Parameters
    ----------
    text : str
        A title, axis label or legend entry.

    Returns
    -------
    str
        The text with its subscripts as mathtext.

    Examples
    --------
    >>> from symrv.plotting import math_subscripts
    >>> print(math_subscripts("λ = p/p_cr, μ_pμ_y = 0.02"))
    λ = p/$p_{\mathrm{cr}}$, $μ_{p}$$μ_{y}$ = 0.02
    >>> print(math_subscripts(r"rvrtv_g115: Cm_alpha = -0.3, $G\lambda_p = 1$"))
    rvrtv_g115: Cm_alpha = -0.3, $G\lambda_p = 1$
    """
    parts = re.split(r"(\$[^$]*\$)", text)
    return "".join(p if k % 2 else _subscripts_outside_math(p) for k, p in enumerate(parts))


def _typeset(fig: Any) -> None:
    """Apply :func:`math_subscripts` to the titles, labels, legends and texts of a figure."""
    texts = [*fig.texts]
    if getattr(fig, "_suptitle", None) is not None:
        texts.append(fig._suptitle)
    for ax in fig.axes:
        texts += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
        texts += ax.texts
        legend = ax.get_legend()
        if legend is not None:
            texts += legend.get_texts()
    for t in texts:
        text = t.get_text()
        if "_" in text:
            t.set_text(math_subscripts(text))


def save(
    fig: Any,
    path: str | os.PathLike[str],
    *,
    data: str | os.PathLike[str] | None = None,
    dpi: float | None = None,
) -> Path:
    """Write ``fig`` atomically, without time- or software-dependent metadata.

    The format follows the suffix of ``path`` (PNG, PDF or SVG). With ``data``,
    the plotted data (:func:`figure_data`) are written there as JSON, also
    atomically (temporary file and :func:`os.replace`).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : path-like
        Destination ``.png`` (or ``.pdf``, ``.svg``).
    data : path-like, optional
        Destination ``.json`` of the plotted data.
    dpi : float, optional
        Resolution of a PNG (and of the raster parts of a PDF or SVG), dots per
        inch; default: the figure's.

    Returns
    -------
    pathlib.Path
        The written figure.
    """
    fmt = Path(path).suffix.lower().lstrip(".") or "png"
    if dpi is not None and not (isinstance(dpi, int | float) and 10 <= dpi <= 2400):
        raise ValueError(f"save.dpi = {dpi!r}: expected a resolution from 10 to 2400 dpi")
    if fmt not in _METADATA:
        raise ValueError(f"save.path = {os.fspath(path)!r}: expected a .png, .pdf or .svg file")
    FigureCanvasAgg(fig)
    _typeset(fig)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "symrv"}):
        fig.savefig(buf, format=fmt, metadata=_METADATA[fmt], dpi=dpi or "figure")
    if data is not None:
        atomic_write_text(data, figure_data_json(fig))
    return atomic_write_bytes(path, buf.getvalue())


# ---------------------------------------------------------------------------
# The data a figure draws
# ---------------------------------------------------------------------------
def _number(x: float) -> float | str | None:
    """A JSON value for one number: rounded to DATA_DIGITS; NaN → null, ±inf → "inf"."""
    x = float(x)
    if math.isnan(x):
        return None
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return float(f"{x:.{DATA_DIGITS - 1}e}") + 0.0  # + 0.0: no -0.0


def _series(values: Any) -> list[Any]:
    """A 1-D series as a JSON list, thinned to at most DATA_MAX_POINTS points."""
    arr = np.ma.filled(np.ma.asarray(values, dtype=float), np.nan).ravel()
    if arr.size > DATA_MAX_POINTS:
        step = -(-arr.size // DATA_MAX_POINTS)
        keep = np.arange(0, arr.size, step)
        if keep[-1] != arr.size - 1:
            keep = np.append(keep, arr.size - 1)
        arr = arr[keep]
    return [_number(v) for v in arr]


def _xy(xy: Any) -> dict[str, list[Any]]:
    """An (n, 2) array of points as ``{"x": [...], "y": [...]}``."""
    arr = np.ma.filled(np.ma.asarray(xy, dtype=float), np.nan).reshape(-1, 2)
    return {"x": _series(arr[:, 0]), "y": _series(arr[:, 1])}


def _label(artist: Any) -> str:
    label = str(artist.get_label() or "")
    return "" if label.startswith("_") else label  # "_child3": Matplotlib's automatic name


def _path_segments(path: Any, transform: Any = None) -> list[dict[str, list[Any]]]:
    """Vertices of a Matplotlib path, one ``{"x", "y"}`` per connected segment."""
    if transform is not None:
        path = transform.transform_path(path)
    segments: list[dict[str, list[Any]]] = []
    current: list[Any] = []
    for vertex, code in path.iter_segments(simplify=False, curves=False):
        if code == MPath.MOVETO and current:
            segments.append(_xy(current))
            current = []
        if code == MPath.CLOSEPOLY:
            continue
        current.append(vertex[-2:])
    if current:
        segments.append(_xy(current))
    return segments


def _collection(c: Any) -> dict[str, Any]:
    out: dict[str, Any] = {"type": type(c).__name__, "label": _label(c)}
    if isinstance(c, ContourSet):
        out["levels"] = _series(c.levels)
        out["filled"] = bool(c.filled)
        out["paths"] = [_path_segments(p) for p in c.get_paths()]
        return out
    if isinstance(c, QuadMesh):
        coords = np.asarray(c.get_coordinates(), dtype=float)
        out["shape"] = list(coords.shape[:2])
        out["x"] = _series(coords[..., 0])
        out["y"] = _series(coords[..., 1])
    elif isinstance(c, PathCollection):  # scatter: the paths are the marker shape
        out["offsets"] = _xy(c.get_offsets())
    elif isinstance(c, LineCollection):
        out["segments"] = [_xy(seg) for seg in c.get_segments()]
    else:
        out["paths"] = [_path_segments(p) for p in c.get_paths()]
        offsets = np.asarray(c.get_offsets(), dtype=float).reshape(-1, 2)
        if offsets.size and np.any(offsets):
            out["offsets"] = _xy(offsets)
    array = c.get_array()
    if array is not None:
        out["array_shape"] = list(np.shape(array))
        out["array"] = _series(array)
    return out


def _axes(ax: Any) -> dict[str, Any]:
    legend = ax.get_legend()
    out: dict[str, Any] = {
        "title": ax.get_title(),
        "xlabel": ax.get_xlabel(),
        "ylabel": ax.get_ylabel(),
        "xscale": ax.get_xscale(),
        "yscale": ax.get_yscale(),
        "xlim": _series(ax.get_xlim()),
        "ylim": _series(ax.get_ylim()),
        "legend": [t.get_text() for t in legend.get_texts()] if legend is not None else [],
        "lines": [
            {
                "label": _label(line),
                "x": _series(line.get_xdata(orig=False)),
                "y": _series(line.get_ydata(orig=False)),
            }
            for line in ax.get_lines()
        ],
        "collections": [_collection(c) for c in ax.collections],
        "patches": [
            {
                "type": type(p).__name__,
                "label": _label(p),
                "vertices": _path_segments(p.get_path(), p.get_patch_transform()),
            }
            for p in ax.patches
        ],
        "images": [
            {
                "label": _label(im),
                "extent": _series(im.get_extent()),
                "shape": list(np.shape(im.get_array())),
                "array": _series(im.get_array()),
            }
            for im in ax.images
        ],
        "texts": [{"text": t.get_text(), "position": _series(t.get_position())} for t in ax.texts],
    }
    return out


def figure_data(fig: Any) -> dict[str, Any]:
    """The data a figure draws, read back from its artists.

    Every axes (in creation order) with its title, axis labels, scales and
    limits, legend labels, and the data of every artist: lines (x, y),
    collections (contour levels and vertices per level, scatter offsets,
    line-collection segments, mesh coordinates and arrays), patches (vertices
    in their own coordinates, e.g. data × axes fraction for ``axvspan``),
    images (extent and array) and texts (string and position). Numbers are
    rounded to :data:`DATA_DIGITS` significant digits and series longer than
    :data:`DATA_MAX_POINTS` thinned to every k-th point (the last kept); NaN is
    ``None``, infinities ``"inf"``/``"-inf"``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (any figure: the artists are walked generically).

    Returns
    -------
    dict
        ``{"suptitle", "texts", "axes": [...]}``, JSON-serialisable.
    """
    suptitle = getattr(fig, "_suptitle", None)
    return {
        "suptitle": suptitle.get_text() if suptitle is not None else "",
        "texts": [t.get_text() for t in fig.texts],
        "axes": [_axes(ax) for ax in fig.axes],
    }


def _dumps(obj: Any, indent: int = 0) -> str:
    """JSON with one line per list of numbers (readable diffs, modest size)."""
    pad, inner = " " * indent, " " * (indent + 1)
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {_dumps(v, indent + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list) and any(isinstance(v, dict | list) for v in obj):
        items = [inner + _dumps(v, indent + 1) for v in obj]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return json.dumps(obj, ensure_ascii=False, allow_nan=False)


def figure_data_json(fig: Any) -> str:
    """:func:`figure_data` as JSON text (UTF-8, lists of numbers on one line).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.

    Returns
    -------
    str
        The JSON document, ending in a newline.
    """
    return _dumps(figure_data(fig)) + "\n"
