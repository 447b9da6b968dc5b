"""Figures of the large-angle autorotation study (seed 003, Brunk 1963 Figs. 15, 19, 20, 33-37).

Like :mod:`symrv.plotting`, every function takes computed data and returns a
:class:`matplotlib.figure.Figure` on the Agg canvas; save it with
:func:`symrv.plotting.save` (deterministic PNG).
"""

from __future__ import annotations

__all__ = [
    "plot_attitude_vs_yaw_rate",
    "plot_cg_effect",
    "plot_reentry",
    "plot_spin_history",
    "plot_yaw_damping",
]

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from symrv.plotting.common import finish_axes

# Grid and legend of the autorotation figures (keyword arguments of finish_axes).
_GRID = {"alpha": 0.3}
_LEGEND = {"fontsize": 8}


def _figure(rows: int, cols: int, width: float, height: float) -> tuple[Any, Any]:
    fig = Figure(figsize=(width, height), dpi=120)
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, axes


def plot_attitude_vs_yaw_rate(
    magnus: Mapping[str, np.ndarray],
    flap: Mapping[str, np.ndarray],
    *,
    title: str = "",
) -> Any:
    """Steady attitude against steady yaw rate, Magnus and flap spins (seed 003 Fig. 19).

    Parameters
    ----------
    magnus : Mapping
        ``r`` (rad/s), ``theta`` (deg) and ``spin_ratio`` (pd/2V) of Magnus spins.
    flap : Mapping
        ``r``, ``theta`` and ``flap_length`` (calibers) of flap spins.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: θ_ss vs r_ss, and the parameter (pd/2V, l_F/d) vs r_ss.
    """
    fig, ax = _figure(2, 1, 6.0, 6.0)
    a, b = ax[0, 0], ax[1, 0]
    a.plot(magnus["r"], magnus["theta"], "-", label="Magnus (roll rate parameter)")
    a.plot(flap["r"], flap["theta"], "--", label="flap (flap length parameter)")
    b.plot(magnus["r"], magnus["spin_ratio"], "-", label="pd/2V (Magnus)")
    b.plot(flap["r"], flap["flap_length"], "--", label="l_F/d (flap)")
    finish_axes(
        a, ylabel="autorotation attitude θ_ss, deg", title=title, grid=_GRID, legend=_LEGEND
    )
    finish_axes(
        b,
        xlabel="steady-state yaw rate |r_ss|, rad/s",
        ylabel="parameter",
        grid=_GRID,
        legend=_LEGEND,
    )
    fig.tight_layout()
    return fig


def plot_cg_effect(
    x_cg: np.ndarray,
    curves: Mapping[str, Mapping[str, np.ndarray]],
    *,
    title: str = "",
) -> Any:
    """Steady attitude and yaw rate against c.g. position (seed 003 Fig. 20).

    Parameters
    ----------
    x_cg : numpy.ndarray
        c.g. distance from the end of the cylinder, body lengths.
    curves : Mapping
        Per spin type, ``theta`` (deg) and ``r`` (rad/s) arrays (nan where there
        is no autorotation).
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the c.g. axis.
    """
    fig, ax = _figure(2, 1, 6.0, 6.0)
    a, b = ax[0, 0], ax[1, 0]
    for (name, c), style in zip(curves.items(), ("-", "--", ":", "-."), strict=False):
        a.plot(x_cg, c["theta"], style, label=name)
        b.plot(x_cg, c["r"], style, label=name)
    xlabel = "c.g. distance from the end of the cylinder, body lengths"
    finish_axes(a, ylabel="θ_ss, deg", title=title, grid=_GRID, legend=_LEGEND)
    finish_axes(b, xlabel=xlabel, ylabel="|r_ss|, rad/s", grid=_GRID, legend=_LEGEND)
    fig.tight_layout()
    return fig


def plot_reentry(
    runs: Mapping[str, Mapping[str, np.ndarray]],
    *,
    title: str = "",
) -> Any:
    """Velocity, dynamic pressure and ρ^½V³ against altitude (seed 003 Figs. 33-35).

    Parameters
    ----------
    runs : Mapping
        Per motion type, ``altitude_kft``, ``velocity_fps``, ``q_psf`` and
        ``heating`` (ρ^½V³, lb-sec²/ft⁴ and ft/s) arrays.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels.
    """
    fig, ax = _figure(1, 3, 11.0, 4.0)
    for (name, r), style in zip(runs.items(), ("-", "--", ":", "-."), strict=False):
        ax[0, 0].plot(r["velocity_fps"], r["altitude_kft"], style, label=name)
        ax[0, 1].plot(r["q_psf"], r["altitude_kft"], style, label=name)
        ax[0, 2].plot(r["heating"] / 1e8, r["altitude_kft"], style, label=name)
    legend = {"fontsize": 7}
    finish_axes(
        ax[0, 0], xlabel="velocity, ft/s", ylabel="altitude, kft", grid=_GRID, legend=legend
    )
    finish_axes(ax[0, 1], xlabel="dynamic pressure, lb/ft²", grid=_GRID, legend=legend)
    finish_axes(ax[0, 2], xlabel="ρ^½ V³ × 10⁻⁸", grid=_GRID, legend=legend)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def plot_spin_history(
    t: np.ndarray,
    theta_deg: np.ndarray,
    r: np.ndarray,
    *,
    theta_ss_deg: float,
    r_ss: float,
    title: str = "",
) -> Any:
    """θ and fixed-plane r of a 6-DOF history with the steady state (seed 003 Fig. 15).

    Parameters
    ----------
    t : numpy.ndarray
        Time, s.
    theta_deg, r : numpy.ndarray
        Elevation (deg) and fixed-plane yaw rate (rad/s).
    theta_ss_deg, r_ss : float
        Steady state of the two-moment theory.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels.
    """
    fig, ax = _figure(2, 1, 6.0, 5.0)
    ax[0, 0].plot(t, theta_deg, lw=0.8, label="6-DOF")
    ax[0, 0].axhline(theta_ss_deg, color="k", ls="--", lw=0.8, label="steady state (Eq. 2)")
    ax[1, 0].plot(t, r, lw=0.8, label="6-DOF")
    ax[1, 0].axhline(r_ss, color="k", ls="--", lw=0.8, label="steady state (Eq. 1)")
    finish_axes(ax[0, 0], ylabel="θ, deg", title=title, grid=_GRID, legend=_LEGEND)
    finish_axes(ax[1, 0], xlabel="time, s", ylabel="r, rad/s", grid=_GRID, legend=_LEGEND)
    fig.tight_layout()
    return fig


def plot_yaw_damping(
    rhat: Sequence[float], curves: Mapping[str, np.ndarray], *, title: str = ""
) -> Any:
    """Strip-theory yaw damping against tip speed ratio (seed 003 Fig. 37).

    Parameters
    ----------
    rhat : sequence of float
        ``rd/2V``.
    curves : Mapping
        Named arrays of ``C_n / (rd/2V)``.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel.
    """
    fig, ax = _figure(1, 1, 6.0, 4.0)
    for (name, y), style in zip(curves.items(), ("-", "--", ":"), strict=False):
        ax[0, 0].plot(rhat, y, style, label=name)
    finish_axes(
        ax[0, 0], xlabel="rd/2V", ylabel="C_n / (rd/2V)", title=title, grid=_GRID, legend=_LEGEND
    )
    fig.tight_layout()
    return fig
