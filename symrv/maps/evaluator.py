"""A criterion compiled for one map: its inputs, grid evaluation and point function.

The grid goes through :class:`symrv.numeric.codegen.GridEvaluator` (generated C
over NumPy buffers); the boundary tracer asks for the value and the exact
gradient at single points, from a CasADi function of the same expression.
"""

from __future__ import annotations

__all__ = ["criterion_values"]

import math
from collections.abc import Mapping
from functools import cache
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.atmosphere import density
from symrv.cache import derived
from symrv.config import load_vehicle
from symrv.maps.axes import DEFAULT_CONDITION, Parameter, _finite, _parameter
from symrv.maps.catalogue import Criterion
from symrv.maps.expressions import _built, _criterion_axes, _parameter_table, criterion_expressions
from symrv.model import Vehicle
from symrv.parameters import parameter_values

if TYPE_CHECKING:
    import casadi

    from symrv.numeric import bridge, codegen
else:
    casadi = lazy_import("casadi")
    bridge = lazy_import("symrv.numeric.bridge")
    codegen = lazy_import("symrv.numeric.codegen")


def _resolve_vehicle(vehicle: Vehicle | str | None, criterion: Criterion) -> Vehicle | None:
    if criterion.space != "vehicle":
        return None
    if vehicle is None:
        raise ValueError(
            f"criterion {criterion.name!r} needs a vehicle (a Vehicle or a catalogue name)"
        )
    if isinstance(vehicle, str):
        return load_vehicle(vehicle)
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle must be a Vehicle or a name, got {type(vehicle).__name__}")
    return vehicle


class _Evaluator:
    """Inputs, compiled grid evaluation and point function of one criterion for one map."""

    def __init__(
        self,
        criterion: Criterion,
        vehicle: Vehicle | None,
        fixed: Mapping[str, float],
        atmosphere: str,
        backend: str,
        resonances: bool = True,
        threads: int | None = None,
    ) -> None:
        self.criterion = criterion
        self.built = _built(criterion.name)
        self.table = _parameter_table(criterion)
        self.atmosphere = atmosphere
        self.grid = _grid_evaluator(criterion.name, backend, resonances, threads)
        parameters = {k: _parameter(k, self.table, criterion) for k in fixed}
        self.fixed = {parameters[k].name: _finite(k, v, parameters[k]) for k, v in fixed.items()}
        self.base = self._base_inputs(vehicle)

    def _base_inputs(self, vehicle: Vehicle | None) -> dict[str, float]:
        if self.criterion.space == "vehicle":
            assert vehicle is not None
            cond = {
                **DEFAULT_CONDITION,
                **{k: v for k, v in self.fixed.items() if k in DEFAULT_CONDITION},
            }
            rho = self.fixed.get("density", float(density(cond["altitude"], self.atmosphere)))
            base = {k: float(v) for k, v in parameter_values(vehicle, rho).items()}
            base.update(V=cond["velocity"], p=cond["roll_rate"])
            base.update(
                {
                    p.symbol: float(p.default)
                    for p in self.table.values()
                    if p.default is not None and p.symbol not in base
                }
            )
        else:
            base = {
                p.symbol: float(p.default) for p in self.table.values() if p.default is not None
            }
        for name, value in self.fixed.items():
            p = self.table[name]
            if name not in ("altitude", "density"):
                base[p.symbol] = float(p.to_input(value, self.atmosphere))
        return base

    def inputs(self, px: Parameter, x: Any, py: Parameter, y: Any) -> dict[str, Any]:
        values: dict[str, Any] = {k: v for k, v in self.base.items() if k in self.grid.input_names}
        for p, v in ((px, x), (py, y)):
            if p.symbol in self.grid.input_names:
                values[p.symbol] = p.to_input(v, self.atmosphere)
        return values

    def evaluate(self, px: Parameter, x: Any, py: Parameter, y: Any) -> dict[str, np.ndarray]:
        out = self.grid(self.inputs(px, x, py, y))
        if self.built.post is not None:
            out = {**out, "value": self.built.post(out)}
        return out

    def point_function(self, px: Parameter, py: Parameter, level: float):
        """``(x, y) -> (F − level, ∂F/∂x, ∂F/∂y)``, compiled, or by differences for ``post``."""
        if self.built.post is not None:
            box_step: dict[str, float] = {}

            def fd(x: float, y: float) -> tuple[float, float, float]:
                hx, hy = box_step["x"], box_step["y"]
                xs = np.array([x, x + hx, x - hx, x, x])
                ys = np.array([y, y, y, y + hy, y - hy])
                try:
                    v = self.evaluate(px, xs, py, ys)["value"]
                except ValueError:  # e.g. an altitude outside the atmosphere model
                    return math.nan, math.nan, math.nan
                return (
                    float(v[0]) - level,
                    float(v[1] - v[2]) / (2 * hx),
                    float(v[3] - v[4]) / (2 * hy),
                )

            fd.box_step = box_step  # type: ignore[attr-defined]
            return fd
        f, names = _gradient_function(self.criterion.name)
        index = {n: i for i, n in enumerate(names)}
        vector = np.array([self.base.get(n, np.nan) for n in names], dtype=float)
        ix, iy = index.get(px.symbol), index.get(py.symbol)

        def fun(x: float, y: float) -> tuple[float, float, float]:
            try:
                return guarded(x, y)
            except ValueError:  # e.g. an altitude outside the atmosphere model
                return math.nan, math.nan, math.nan

        def guarded(x: float, y: float) -> tuple[float, float, float]:
            v = vector.copy()
            if ix is not None:
                v[ix] = px.to_input(x, self.atmosphere)
            if iy is not None:
                v[iy] = py.to_input(y, self.atmosphere)
            F, g = f(v)
            g = np.asarray(g).ravel()
            gx = 0.0 if ix is None else g[ix] * px.input_derivative(x, self.atmosphere)
            gy = 0.0 if iy is None else g[iy] * py.input_derivative(y, self.atmosphere)
            return float(F) - level, float(gx), float(gy)

        return fun


@cache
def _grid_evaluator(name: str, backend: str, resonances: bool = True, threads: int | None = None):
    outputs = criterion_expressions(name)
    if not resonances:
        outputs = {k: v for k, v in outputs.items() if not k.startswith("resonance ")}
    symbols = sorted(set().union(*(e.free_symbols for e in outputs.values())), key=str)
    return codegen.GridEvaluator(
        outputs, {str(s): s for s in symbols}, backend=backend, threads=threads
    )


@derived("the criterion gradient")
def _gradient_function(name: str):
    """CasADi ``v -> (F, ∇F)`` over all inputs of the criterion's value (exact Jacobian)."""
    expr = _built(name).outputs["value"]
    symbols = sorted(expr.free_symbols, key=str)
    f = bridge.to_casadi({"F": expr}, {"v": symbols}, name=f"map_{name}")
    v = casadi.SX.sym("v", len(symbols))
    F = f(v)
    g = casadi.gradient(F, v)
    return casadi.Function(f"map_{name}_grad", [v], [F, g], ["v"], ["F", "grad"]), tuple(
        str(s) for s in symbols
    )


def criterion_values(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_values: Any,
    y_values: Any,
    *,
    fixed: Mapping[str, float] | None = None,
    atmosphere: str = "us1976",
    backend: str = "auto",
    threads: int | None = None,
) -> np.ndarray:
    """Evaluate a criterion at arbitrary (broadcast) parameter values (seed 004 Eq. 39 …).

    Parameters
    ----------
    vehicle, criterion, x, y, fixed, atmosphere, backend
        As :func:`~symrv.maps.stability_map`.
    x_values, y_values : array_like
        Values, SI; broadcast together.
    threads : int, optional
        Threads of the compiled evaluation (default: all cores).

    Returns
    -------
    numpy.ndarray
        Criterion values of the broadcast shape.

    Examples
    --------
    Seed 004's ``ℓ`` (Eq. 40) is negative, statically unstable, between the
    resonances ``λ_p = 1/G`` and ``λ_p = 1``:

    >>> from symrv import maps
    >>> ell = maps.criterion_values(None, "static_ratio", "lambda_p", "G", [0.8, 1.2], 1.4)
    >>> (ell < 0).tolist()
    [True, False]
    """
    crit, px, py = _criterion_axes(criterion, x, y)
    ev = _Evaluator(
        crit,
        _resolve_vehicle(vehicle, crit),
        dict(fixed or {}),
        atmosphere,
        backend,
        resonances=False,
        threads=threads,
    )
    xv, yv = np.asarray(x_values, dtype=float), np.asarray(y_values, dtype=float)
    shape = np.broadcast_shapes(xv.shape, yv.shape)
    value = ev.evaluate(px, xv, py, yv)["value"]
    # a criterion independent of x or y comes out smaller: broadcast it to the full shape
    return value if value.shape == shape else np.broadcast_to(value, shape).copy()
