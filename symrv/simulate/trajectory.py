"""The result of a simulation: :class:`Trajectory`, its CSV, JSON and plot output.

:class:`IntegrationError` carries the partial trajectory of a failed run;
``_trajectory`` assembles a :class:`Trajectory` from the integrated states
of a run (:class:`symrv.simulate.models._Run`) and its compiled outputs.
"""

from __future__ import annotations

__all__ = ["UNITS", "IntegrationError", "Trajectory"]

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.io import atomic_write_text

if TYPE_CHECKING:
    from symrv import plotting
    from symrv.plotting import units as plotting_units
    from symrv.simulate.models import _Run
    from symrv.simulate.state import InitialState
else:
    # matplotlib only for figures: importing symrv.simulate (the CLI, every Monte Carlo
    # worker) does not load it
    plotting = lazy_import("symrv.plotting")
    plotting_units = lazy_import("symrv.plotting.units")


class IntegrationError(RuntimeError):
    """The integrator failed; the partial trajectory is kept.

    Attributes
    ----------
    t : float
        Last time reached, s.
    state : dict
        Integrated state at ``t`` (name → value).
    trajectory : Trajectory
        Everything computed up to ``t``.
    """

    def __init__(self, message: str, t: float, state: dict[str, float], trajectory: Trajectory):
        self.t = t
        self.state = state
        self.trajectory = trajectory
        super().__init__(message)


#: SI unit of every named history of a :class:`Trajectory` ("1": dimensionless).
UNITS = {
    "t": "s",
    "alpha": "rad",
    "beta": "rad",
    "total_alpha": "rad",
    "p": "rad/s",
    "q": "rad/s",
    "r": "rad/s",
    "altitude": "m",
    "velocity": "m/s",
    "dynamic_pressure": "Pa",
    "p_cr": "rad/s",
    "lambda": "1",
    "density": "kg/m^3",
    "x": "m",
    "y": "m",
    "z": "m",
    "u": "m/s",
    "v": "m/s",
    "w": "m/s",
    "e0": "1",
    "e1": "1",
    "e2": "1",
    "e3": "1",
    "quaternion_norm": "1",
    "flight_path_angle": "rad",
    "phi": "rad",
    "theta": "rad",
    "psi": "rad",
    "phi_b": "rad",
    "phidot_b": "rad/s",
}


@dataclass(frozen=True)
class Trajectory:
    """A simulated trajectory.

    Attributes
    ----------
    t : numpy.ndarray
        Output times, s.
    states : dict of str to numpy.ndarray
        Named histories: ``alpha`` (angle of attack ``atan2(w, u)``),
        ``beta`` (sideslip angle ``asin(v/V)``), ``total_alpha`` (angle
        between the velocity and the body axis),
        ``p``, ``q``, ``r``, ``altitude``, ``velocity``,
        ``dynamic_pressure``, ``p_cr`` (critical roll rate
        ``[−C_mα q'Sd/(I − I_X)]^½``, NaN where statically unstable),
        ``lambda`` (``p/p_cr``), ``density``; ``"full"`` mode adds the
        position, quaternion and its norm, ``flight_path_angle`` and (flat
        Earth) the Euler angles ``psi, theta, phi``.
    mode : str
        The trajectory mode.
    termination : str
        ``"t_end"``, ``"altitude"`` or ``"divergence"``.
    state_names : tuple of str
        Names of the integrated states (columns of :attr:`x`).
    x : numpy.ndarray
        Integrated states, shape ``(len(t), n)``.
    vehicle_name : str
        The vehicle flown (``""`` when not known).
    initial : InitialState or None
        The initial state of the run (:meth:`caption`).
    """

    t: np.ndarray
    states: dict[str, np.ndarray]
    mode: str
    termination: str
    state_names: tuple[str, ...]
    x: np.ndarray = field(repr=False)
    vehicle_name: str = field(default="", compare=False)
    initial: InitialState | None = field(default=None, compare=False, repr=False)

    def caption(self, units: str = "si") -> str:
        """What the run is: vehicle, mode and initial condition (the title of :meth:`plot`).

        Parameters
        ----------
        units : str, optional
            ``"si"`` (altitude in km, speed in m/s) or ``"imperial"`` (kft, ft/s).

        Returns
        -------
        str
            Two lines; the mode alone when the run's start is not known.
        """
        i = self.initial
        if i is None:
            return self.mode
        h_scale, h_unit = plotting_units.display("m", [1e6], units)
        v_scale, v_unit = plotting_units.display("m/s", None, units)
        start = [] if self.mode == "prescribed" else [f"h0 = {i.altitude * h_scale:.4g} {h_unit}"]
        start += [f"V0 = {i.velocity * v_scale:.5g} {v_unit}"]
        if self.mode in ("full", "straight"):
            start.append(f"γ0 = {math.degrees(i.flight_path_angle):.3g}°")
        start.append(f"p0 = {i.p:.4g} rad/s")
        return f"{self.vehicle_name or 'vehicle'}, {self.mode} mode\n" + ", ".join(start)

    @property
    def final(self) -> dict[str, float]:
        """The named states at the last time."""
        return {k: float(v[-1]) for k, v in self.states.items()}

    def to_csv(self, path: str | Path) -> Path:
        """Write ``t`` and every named state as CSV, atomically; each header names its SI unit.

        The header row reads ``t [s],alpha [rad],...,p [rad/s],...`` (:data:`UNITS`;
        ``[1]`` for a dimensionless state).

        Parameters
        ----------
        path : str or pathlib.Path
            Output file.

        Returns
        -------
        pathlib.Path
            The written file.
        """
        names = ["t", *self.states]
        columns = [self.t, *self.states.values()]
        lines = [",".join(f"{name} [{UNITS[name]}]" for name in names)]
        lines += [",".join(repr(float(c[i])) for c in columns) for i in range(self.t.size)]
        return atomic_write_text(path, "\n".join(lines) + "\n")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: mode, termination, final state, extremes."""
        s = self.states
        return {
            "mode": self.mode,
            "termination": self.termination,
            "t_final": float(self.t[-1]),
            "final": self.final,
            "max_total_alpha": float(np.nanmax(s["total_alpha"])),
            "p_min": float(np.nanmin(s["p"])),
            "p_max": float(np.nanmax(s["p"])),
        }

    def summary(self, name: str = "") -> str:
        """Three lines: how the run ended, the final state, the extremes.

        Parameters
        ----------
        name : str, optional
            The vehicle's name, to start the first line.

        Returns
        -------
        str
            What ``symrv simulate`` prints.
        """
        d = self.to_dict()
        f = d["final"]
        head = f"{name}: " if name else ""
        return "\n".join(
            [
                f"{head}{d['mode']} run ended by {d['termination']} at t = {d['t_final']:.3f} s",
                ("  " if math.isnan(f["altitude"]) else f"  altitude {f['altitude']:.1f} m, ")
                + f"speed {f['velocity']:.2f} m/s, "
                f"roll rate {f['p']:.4f} rad/s, total angle of attack "
                f"{math.degrees(f['total_alpha']):.4f} deg",
                f"  peak total angle of attack {math.degrees(d['max_total_alpha']):.4f} deg; "
                f"roll rate range [{d['p_min']:.4f}, {d['p_max']:.4f}] rad/s",
            ]
        )

    def to_dataframe(self) -> Any:
        """The histories as a :class:`pandas.DataFrame` indexed by ``t`` (pandas is optional).

        Returns
        -------
        pandas.DataFrame
            One column per named history, its unit in :attr:`DataFrame.attrs` ``["units"]``.

        Raises
        ------
        ModuleNotFoundError
            When pandas is not installed (``pip install pandas``).
        """
        try:
            import pandas as pd  # optional: only for this export
        except ModuleNotFoundError as exc:
            raise ModuleNotFoundError(
                "Trajectory.to_dataframe needs pandas: pip install pandas", name="pandas"
            ) from exc
        frame = pd.DataFrame(self.states, index=pd.Index(self.t, name="t"))
        frame.attrs["units"] = {n: UNITS[n] for n in ["t", *self.states]}
        return frame

    def plot(
        self, path: str | Path | None = None, *, dpi: float | None = None, units: str = "si"
    ) -> Any:
        """Plot total angle of attack, roll rate with ±p_cr, and altitude against time.

        Parameters
        ----------
        path : str or pathlib.Path, optional
            Save the figure there as well (PNG, PDF or SVG by the suffix).
        dpi : float, optional
            Resolution of a PNG, dots per inch.
        units : str, optional
            ``"si"`` (default; altitude in km) or ``"imperial"`` (altitude in kft).

        Returns
        -------
        matplotlib.figure.Figure
            The figure.
        """
        fig = plotting.plot_trajectory(self.t, self.states, title=self.caption(units), units=units)
        if path is not None:
            plotting.save(fig, path, dpi=dpi)
        return fig


def _trajectory(
    T: np.ndarray,
    X: np.ndarray,
    run: _Run,
    termination: str,
    outputs: Callable[[np.ndarray, np.ndarray], np.ndarray],
) -> Trajectory:
    """The :class:`Trajectory` of a run from its times ``T`` and integrated states ``X``."""
    Y = outputs(X, T)
    states = {name: Y[:, i] for i, name in enumerate(run.model.output_names)}
    if run.mode == "frozen":
        states["p"] = np.full(T.size, run.parameter("p"))
    return Trajectory(
        t=T,
        states=states,
        mode=run.mode,
        termination=termination,
        state_names=run.state_names,
        x=X,
    )
