"""A stability map: a criterion over a grid of two parameters and its traced boundary.

:func:`stability_map` evaluates the compiled criterion
(:mod:`symrv.maps.evaluator`) on the grid, shades its region and traces the
boundary by pseudo-arclength continuation
(:func:`symrv.numeric.continuation.trace_zero_set`); :class:`StabilityMap` holds
the result, draws it (:mod:`symrv.plotting.maps`) and summarises it as JSON.
"""

from __future__ import annotations

__all__ = ["StabilityMap", "stability_map", "trace_boundary"]

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.maps.axes import DEFAULT_CONDITION, Parameter, _check_axis, _finite
from symrv.maps.catalogue import Criterion
from symrv.maps.evaluator import _Evaluator, _resolve_vehicle
from symrv.maps.expressions import _criterion_axes
from symrv.model import ParameterError, Vehicle
from symrv.numeric.continuation import Curve, trace_zero_set

if TYPE_CHECKING:
    from symrv.plotting import maps as plotting_maps
else:
    plotting_maps = lazy_import("symrv.plotting.maps")


@dataclass(frozen=True)
class StabilityMap:
    """A criterion over a grid of two parameters, its region and its traced boundary.

    The map of seed 004 (Eq. 40) generalised to any criterion and any two
    parameters (docs/api.md units).

    Attributes
    ----------
    criterion : Criterion
        The criterion.
    x_name, y_name : str
        Parameter names of the axes.
    x, y : numpy.ndarray
        1-D grid axes, SI.
    values : numpy.ndarray
        Criterion values, shape ``(len(y), len(x))``.
    level : float
        Level of the boundary (``value = level``).
    region : numpy.ndarray
        Boolean region of :attr:`Criterion.region` on the grid.
    boundaries : tuple of Curve
        Traced boundaries (empty when not traced or absent).
    resonances : dict of str to numpy.ndarray
        Fields equal to 1 on the undamped resonances (``λ_p``, ``Gλ_p``, ``λ``).
    x_unit, y_unit, x_label, y_label : str
        Units and axis labels.
    vehicle : str or None
        Vehicle name (vehicle criteria).
    fixed : dict of str to float
        Fixed parameter values given, SI.
    held : dict of str to float
        The inputs neither mapped nor fixed, at their default values, SI (the
        flight condition of :data:`symrv.maps.axes.DEFAULT_CONDITION`, the
        defaults of a ratio form); the vehicle's own fields are not listed.
    parameter_units : dict of str to str
        The SI units of the fixed and held parameters (``""`` for a ratio or
        coefficient).
    trajectory : tuple of numpy.ndarray or None
        ``(x, y)`` of a trajectory to overlay.
    tol : float
        Boundary tolerance (fraction of the box size).
    """

    criterion: Criterion
    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    values: np.ndarray
    level: float
    region: np.ndarray
    boundaries: tuple[Curve, ...]
    resonances: dict[str, np.ndarray]
    x_unit: str
    y_unit: str
    x_label: str
    y_label: str
    vehicle: str | None = None
    fixed: dict[str, float] = field(default_factory=dict)
    held: dict[str, float] = field(default_factory=dict)
    parameter_units: dict[str, str] = field(default_factory=dict)
    trajectory: tuple[np.ndarray, np.ndarray] | None = None
    tol: float = 1e-10

    @property
    def region_fraction(self) -> float:
        """Fraction of the defined grid points inside the region.

        Returns
        -------
        float
            In ``[0, 1]`` (NaN if no value is defined).
        """
        ok = np.isfinite(self.values)
        return float(self.region[ok].mean()) if ok.any() else math.nan

    def plot(self, ax: Any = None, *, units: str = "si") -> Any:
        """Draw the map: region shaded, traced boundaries, resonance lines, trajectory.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw into; a new figure otherwise.
        units : str, optional
            ``"si"`` (default; altitude in km) or ``"imperial"`` (ft/s, kft, psf,
            ...) for the axes and the fixed values of the title.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (write it with :func:`symrv.plotting.save`).
        """
        return plotting_maps.plot_stability_map(self, ax=ax, units=units)

    def to_dict(self) -> dict[str, Any]:
        """JSON-able summary: axes, criterion, region fractions, boundary points, units.

        Returns
        -------
        dict
            Plain Python types only (docs/api.md: ``--json`` output).
        """
        ok = np.isfinite(self.values)
        n = self.values.size
        inside = int(np.count_nonzero(self.region & ok))

        def axis(name: str, unit: str, v: np.ndarray) -> dict[str, Any]:
            return {
                "name": name,
                "unit": unit,
                "lo": float(v[0]),
                "hi": float(v[-1]),
                "n": int(v.size),
                "values": [float(t) for t in v],
            }

        return {
            "criterion": self.criterion.name,
            "description": self.criterion.description,
            "unit": self.criterion.unit,
            "level": float(self.level),
            "vehicle": self.vehicle,
            "fixed": {k: float(v) for k, v in self.fixed.items()},
            "x": axis(self.x_name, self.x_unit, self.x),
            "y": axis(self.y_name, self.y_unit, self.y),
            "region": self.criterion.region,
            "fractions": {
                "region": inside / n,
                "outside": int(np.count_nonzero(~self.region & ok)) / n,
                "undefined": int(np.count_nonzero(~ok)) / n,
            },
            "tolerance": float(self.tol),
            "boundaries": [
                {
                    "closed": bool(c.closed),
                    "ends": list(c.ends),
                    "max_distance": float(c.max_distance),
                    "points": [[float(a), float(b)] for a, b in c.points],
                    "turning_points": [
                        {"axis": ax, "point": [float(a), float(b)]}
                        for ax, (a, b) in zip(c.turning_axes, c.turning_points, strict=True)
                    ],
                }
                for c in self.boundaries
            ],
        }


def _trajectory_xy(trajectory: Any, px: Parameter, py: Parameter) -> tuple[np.ndarray, np.ndarray]:
    states = getattr(trajectory, "states", trajectory)
    if not isinstance(states, Mapping):
        raise TypeError("trajectory must be a mapping of named arrays or have .states")
    names = {
        "roll_rate": ("roll_rate", "p"),
        "velocity": ("velocity", "V"),
        "density": ("density", "rho"),
        "altitude": ("altitude", "h"),
    }

    def find(p: Parameter) -> np.ndarray:
        for key in (*names.get(p.name, ()), p.name, p.symbol):
            if key in states:
                return np.asarray(states[key], dtype=float)
        raise ValueError(f"trajectory has no {p.name!r} history (keys: {', '.join(states)})")

    return find(px), find(py)


def stability_map(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_range: Sequence[float] | None = None,
    y_range: Sequence[float] | None = None,
    *,
    n: int | tuple[int, int] = 201,
    fixed: Mapping[str, float] | None = None,
    level: float | None = None,
    trace: bool = True,
    tol: float = 1e-10,
    atmosphere: str = "us1976",
    trajectory: Any = None,
    backend: str = "auto",
) -> StabilityMap:
    """Evaluate a criterion over a grid of two named parameters and trace its boundary.

    Seed 004's static-instability map (Eqs. 39–41) for any criterion of
    :func:`criteria` and any two parameters of :func:`parameters`.

    Parameters
    ----------
    vehicle : Vehicle, str or None
        The vehicle or a catalogue name (vehicle criteria); ``None`` for
        ratio criteria.
    criterion : str
        Criterion name (:func:`criteria`; aliases like ``"dynamic"``).
    x, y : str
        Parameter names of the axes (:func:`parameters`; ``"roll-rate"``
        and ``"roll_rate"`` alike).
    x_range, y_range : sequence of 2 float, optional
        ``(lo, hi)``, SI; default the parameter's default range.
    n : int or (int, int), optional
        Grid points per axis (``(n_x, n_y)``), each ≥ 2.
    fixed : mapping, optional
        Values of other parameters (SI); the rest come from the vehicle,
        :data:`DEFAULT_CONDITION` or the ratio defaults.
    level : float, optional
        Boundary level (default the criterion's, usually 0).
    trace : bool, optional
        Trace the boundary by continuation (:func:`trace_boundary`).
    tol : float, optional
        Boundary tolerance, as a fraction of the box size.
    atmosphere : str, optional
        Atmosphere model for the altitude (:func:`symrv.atmosphere.density`).
    trajectory : mapping or object with ``.states``, optional
        Histories named like the parameters (``altitude``, ``p`` or
        ``roll_rate``, ...) to overlay.
    backend : str, optional
        :class:`~symrv.numeric.codegen.GridEvaluator` back end.

    Returns
    -------
    StabilityMap
        Grid values, region, boundaries, resonance fields.

    Raises
    ------
    ValueError
        Unknown criterion or parameter (the message lists the valid names),
        the same parameter on both axes, a missing vehicle.
    ParameterError
        Empty, inverted or non-finite ranges, grid sizes below 2, non-finite
        fixed values (the message names the field, the value and what is
        expected).

    Examples
    --------
    Seed 004's static-instability region (Eq. 40) in ``λ_p`` and ``G``, with
    its two boundary branches traced:

    >>> from symrv import maps
    >>> m = maps.stability_map(None, "static_ratio", "lambda_p", "G", (0.6, 1.4), (1.2, 1.6), n=41)
    >>> m.values.shape, len(m.boundaries)
    ((41, 41), 2)
    """
    crit, px, py = _criterion_axes(criterion, x, y)
    if px.name == py.name:
        raise ValueError(f"x and y are the same parameter {px.name!r}")
    if {px.symbol, py.symbol} == {"rho"}:
        raise ValueError("altitude and density both set the density: map one of them")
    if isinstance(n, (tuple, list)) and len(n) != 2:
        raise ParameterError("stability_map", "n", n, "an integer or a pair (n_x, n_y)")
    nx, ny = (n, n) if not isinstance(n, (tuple, list)) else tuple(n)
    x0, x1, nx = _check_axis("x_range", x_range, nx, px)
    y0, y1, ny = _check_axis("y_range", y_range, ny, py)
    if not (isinstance(tol, (int, float)) and math.isfinite(tol) and tol > 0):
        raise ParameterError("stability_map", "tol", tol, "a positive finite number")
    lev = crit.level if level is None else _finite("level", level)
    veh = _resolve_vehicle(vehicle, crit)
    ev = _Evaluator(crit, veh, dict(fixed or {}), atmosphere, backend)
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    out = ev.evaluate(px, xs[None, :], py, ys[:, None])
    values = np.broadcast_to(out["value"], (ny, nx)).copy()
    resonances = {
        k.removeprefix("resonance "): np.broadcast_to(v, (ny, nx)).copy()
        for k, v in out.items()
        if k.startswith("resonance ")
    }
    with np.errstate(invalid="ignore"):
        region = values < lev if crit.region_when == "<" else values > lev
    boundaries: tuple[Curve, ...] = ()
    if trace:
        boundaries = tuple(_trace(ev, px, py, xs, ys, values, lev, tol))
    traj = _trajectory_xy(trajectory, px, py) if trajectory is not None else None
    held = _held(ev, crit, {px.name, py.name})
    return StabilityMap(
        criterion=crit,
        x_name=px.name,
        y_name=py.name,
        x=xs,
        y=ys,
        values=values,
        level=lev,
        region=region,
        boundaries=boundaries,
        resonances=resonances,
        x_unit=px.unit,
        y_unit=py.unit,
        x_label=px.label,
        y_label=py.label,
        vehicle=None if veh is None else (veh.name or "vehicle"),
        fixed=dict(ev.fixed),
        held=held,
        parameter_units={name: ev.table[name].unit for name in [*ev.fixed, *held]},
        trajectory=traj,
        tol=float(tol),
    )


def _held(ev: _Evaluator, crit: Criterion, mapped: set[str]) -> dict[str, float]:
    """The inputs a map holds at their defaults: neither mapped nor fixed (for its title)."""
    given = mapped | set(ev.fixed)
    held: dict[str, float] = {}
    if crit.space == "vehicle":
        for name, value in DEFAULT_CONDITION.items():
            if name == "altitude" and "density" in given:
                continue  # the density is given: no altitude sets it
            if name not in given:
                held[name] = float(value)
    for p in ev.table.values():
        if p.default is not None and p.name not in given:
            held[p.name] = float(p.default)
    return held


def _trace(
    ev: _Evaluator,
    px: Parameter,
    py: Parameter,
    xs: np.ndarray,
    ys: np.ndarray,
    values: np.ndarray,
    level: float,
    tol: float,
) -> list[Curve]:
    fun = ev.point_function(px, py, level)
    if hasattr(fun, "box_step"):
        fun.box_step.update(x=1e-6 * (xs[-1] - xs[0]), y=1e-6 * (ys[-1] - ys[0]))
    with np.errstate(all="ignore"):
        return trace_zero_set(fun, xs, ys, values - level, tol=tol)


def trace_boundary(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_range: Sequence[float] | None = None,
    y_range: Sequence[float] | None = None,
    *,
    n: int | tuple[int, int] = 41,
    fixed: Mapping[str, float] | None = None,
    level: float | None = None,
    tol: float = 1e-10,
    atmosphere: str = "us1976",
) -> list[Curve]:
    """Trace the boundary ``criterion = level`` in two parameters (seed 004 Eqs. 40–41).

    A coarse grid (``n`` points per axis) finds the crossings; each branch is
    traced by pseudo-arclength continuation and polished to ``tol``.

    Parameters
    ----------
    vehicle, criterion, x, y, fixed, level, atmosphere
        As :func:`stability_map`.
    x_range, y_range : sequence of 2 float, optional
        The box, SI.
    n : int or (int, int), optional
        Points per axis of the seeding grid.
    tol : float, optional
        Tolerance, as a fraction of the box size.

    Returns
    -------
    list of Curve
        The boundary branches in the box.

    Examples
    --------
    >>> from symrv import maps
    >>> curves = maps.trace_boundary(None, "static_ratio", "lambda_p", "G", (0.6, 1.4), (1.2, 1.6))
    >>> len(curves), all(c.max_distance < 1e-10 for c in curves)
    (2, True)
    """
    m = stability_map(
        vehicle,
        criterion,
        x,
        y,
        x_range,
        y_range,
        n=n,
        fixed=fixed,
        level=level,
        trace=True,
        tol=tol,
        atmosphere=atmosphere,
    )
    return list(m.boundaries)
