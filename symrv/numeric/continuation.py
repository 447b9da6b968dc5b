"""Pseudo-arclength continuation of the zero set of a function of two parameters.

A stability boundary is the zero set ``F(x, y) = 0`` of a criterion (seed 004
Eq. 39: a Routh element; Eq. 40: ``ℓ``) in two parameters. Contouring a grid
locates it only to the interpolation error of the grid; here it is traced as
a curve and each point solved to a requested tolerance:

* **start** — sign changes of ``F`` on the edges of a grid
  (:func:`grid_crossings`), each projected onto the zero set by
  minimum-norm Newton steps ``u ← u − F ∇F/|∇F|²``;
* **predictor** — a step ``h`` along the unit tangent ``t ⊥ ∇F``;
* **corrector** — Newton on ``F(u) = 0`` together with the pseudo-arclength
  constraint ``t · (u − u_pred) = 0`` (a 2 × 2 linear system per iteration),
  so turning points need no special treatment: the curve is parametrised by
  arc length, not as a graph ``y(x)`` or ``x(y)``;
* **step control** — the step is halved when the corrector fails, the
  tangent turns by more than ``max_angle`` or the point jumps, and grown by
  1.5 after an easy step, within ``[min_step, max_step]``;
* **ends** — a curve that returns to its start is closed; one leaving the
  box is cut at the box edge (the crossing solved on the edge); otherwise a
  stalled step (e.g. a singular point, ``∇F = 0``) ends it;
* **polish** — every point gets final minimum-norm Newton steps until the
  first-order distance ``|F|/|∇F|`` to the zero set is below ``tol``;
* **turning points** — where a tangent component changes sign, the point
  with ``∂F/∂y = 0`` (``x`` extremal) or ``∂F/∂x = 0`` (``y`` extremal) is
  located on the curve by bisection;
* **several curves** — :func:`trace_zero_set` starts from every grid
  crossing not already crossed by a traced curve, so each curve is traced
  once whichever crossing it starts from.

All work is done in coordinates scaled to the unit square of the box, so
parameters of very different magnitudes (altitude in m, roll rate in rad/s)
are treated alike; ``tol`` and the steps are fractions of the box size.
"""

from __future__ import annotations

__all__ = ["Curve", "ZeroSetFunction", "grid_crossings", "trace_curve", "trace_zero_set"]

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

#: ``f(x, y) -> (F, ∂F/∂x, ∂F/∂y)`` at one point, in the parameters' own units.
ZeroSetFunction = Callable[[float, float], tuple[float, float, float]]


@dataclass(frozen=True)
class Curve:
    """One traced branch of a zero set ``F(x, y) = 0`` (seed 004 Eq. 40 boundaries).

    Attributes
    ----------
    points : numpy.ndarray
        ``(n, 2)`` points ``(x, y)`` along the curve, in order; for a closed
        curve the first point is repeated at the end.
    closed : bool
        The curve returned to its start.
    ends : tuple of str
        Why each end stopped: ``"closed"``, ``"box"`` (cut at the box edge),
        ``"stalled"`` (the step fell below the minimum) or ``"max_points"``.
    distance : numpy.ndarray
        First-order distance ``|F|/|∇F|`` of each point to the zero set, as
        a fraction of the box size (after the final polish).
    turning_points : numpy.ndarray
        ``(m, 2)`` points where ``x`` or ``y`` is extremal along the curve.
    turning_axes : tuple of str
        For each turning point, the extremal coordinate, ``"x"`` or ``"y"``.
    evaluations : int
        Evaluations of the function spent on this curve.
    """

    points: np.ndarray
    closed: bool
    ends: tuple[str, str]
    distance: np.ndarray
    turning_points: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    turning_axes: tuple[str, ...] = ()
    evaluations: int = 0

    @property
    def max_distance(self) -> float:
        """Largest point distance to the zero set, as a fraction of the box size.

        Returns
        -------
        float
            ``max(distance)`` (0 for an empty curve).
        """
        return float(self.distance.max()) if self.distance.size else 0.0


class _Scaled:
    """The function in unit-square coordinates ``u = (x − x0)/(x1 − x0)``, counting calls."""

    def __init__(self, fun: ZeroSetFunction, box: np.ndarray) -> None:
        self.fun = fun
        self.lo = box[:, 0]
        self.width = box[:, 1] - box[:, 0]
        self.calls = 0

    def __call__(self, u: np.ndarray) -> tuple[float, np.ndarray]:
        x = self.lo + u * self.width
        self.calls += 1
        F, Fx, Fy = self.fun(float(x[0]), float(x[1]))
        return float(F), np.array([Fx * self.width[0], Fy * self.width[1]], dtype=float)

    def to_box(self, u: np.ndarray) -> np.ndarray:
        return self.lo + np.asarray(u) * self.width

    def to_unit(self, x: np.ndarray) -> np.ndarray:
        return (np.asarray(x, dtype=float) - self.lo) / self.width


def _tangent(g: np.ndarray) -> np.ndarray:
    n = math.hypot(g[0], g[1])
    return np.array([-g[1], g[0]]) / n


def _project(f: _Scaled, u: np.ndarray, tol: float, max_iter: int = 30) -> tuple[np.ndarray, bool]:
    """Minimum-norm Newton steps onto ``F = 0`` until the step is below ``tol``."""
    u = np.array(u, dtype=float)
    for _ in range(max_iter):
        F, g = f(u)
        gg = g @ g
        if not (np.isfinite(F) and np.isfinite(gg)) or gg == 0.0:
            return u, False
        step = F / gg * g
        u = u - step
        if math.hypot(step[0], step[1]) <= tol:
            return u, True
    return u, False


def _distance(f: _Scaled, u: np.ndarray) -> float:
    F, g = f(u)
    n = math.hypot(g[0], g[1])
    return abs(F) / n if n > 0 else math.inf


def _polish(f: _Scaled, u: np.ndarray, tol: float) -> tuple[np.ndarray, float]:
    """Final Newton steps: stop when ``|F|/|∇F| ≤ tol`` or it no longer decreases."""
    best, best_d = np.array(u, dtype=float), math.inf
    current = best
    for _ in range(6):
        F, g = f(current)
        gg = g @ g
        if not (np.isfinite(F) and gg > 0):
            break
        d = abs(F) / math.sqrt(gg)
        if d < best_d:
            best, best_d = current, d
        if d <= tol:
            break
        current = current - F / gg * g
    return best, best_d


def _corrector(
    f: _Scaled, u_pred: np.ndarray, t: np.ndarray, tol: float, max_iter: int
) -> tuple[np.ndarray, np.ndarray, int] | None:
    """Newton on ``[F(u), t·(u − u_pred)] = 0``; returns (point, gradient, iterations)."""
    u = u_pred.copy()
    for it in range(1, max_iter + 1):
        F, g = f(u)
        det = g[0] * t[1] - g[1] * t[0]
        if not (np.isfinite(F) and np.isfinite(det)) or det == 0.0:
            return None
        r2 = t @ (u - u_pred)
        # Cramer's rule for [[g0, g1], [t0, t1]] du = −[F, r2]
        du = np.array([(-F * t[1] + r2 * g[1]) / det, (-r2 * g[0] + F * t[0]) / det])
        u = u + du
        if math.hypot(du[0], du[1]) <= tol:
            _, g = f(u)
            return u, g, it
    return None


def _box_exit(f: _Scaled, inside: np.ndarray, outside: np.ndarray, tol: float) -> np.ndarray:
    """The point where the curve leaves the unit square between two traced points."""
    d = outside - inside
    s_best, axis, value = 1.0, 0, 0.0
    for k in (0, 1):
        for edge, beyond in ((0.0, outside[k] < 0.0), (1.0, outside[k] > 1.0)):
            if beyond and d[k] != 0.0:
                s = max((edge - inside[k]) / d[k], 0.0)
                if s < s_best:
                    s_best, axis, value = s, k, edge
    u = inside + s_best * d
    u[axis] = value
    other = 1 - axis
    # Newton along the edge (the crossing of the zero set with the edge line)
    for _ in range(30):
        F, g = f(u)
        if g[other] == 0.0 or not np.isfinite(F):
            break
        step = F / g[other]
        u[other] -= step
        if abs(step) <= tol:
            break
    if not (-1e-12 <= u[other] <= 1.0 + 1e-12) or abs(u[other] - (inside + s_best * d)[other]) > (
        2.0 * math.hypot(d[0], d[1])
    ):
        u = inside + s_best * d  # the edge solve left the step: keep the chord's crossing
        u[axis] = value
    return u


def _distance_to_edge(u: np.ndarray, t: np.ndarray) -> float:
    """Distance from ``u`` along ``t`` to the edge of the unit square."""
    out = math.inf
    for k in (0, 1):
        if t[k] > 0:
            out = min(out, (1.0 - u[k]) / t[k])
        elif t[k] < 0:
            out = min(out, -u[k] / t[k])
    return max(out, 0.0)


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    ab = b - a
    L2 = ab @ ab
    s = 0.0 if L2 == 0 else float(np.clip((p - a) @ ab / L2, 0.0, 1.0))
    q = a + s * ab
    return math.hypot(*(p - q)), s


@dataclass
class _Branch:
    points: list[np.ndarray]
    tangents: list[np.ndarray]
    end: str


def _march(
    f: _Scaled,
    u0: np.ndarray,
    t0: np.ndarray,
    *,
    step: float,
    min_step: float,
    max_step: float,
    max_angle: float,
    tol: float,
    max_points: int,
    allow_close: bool,
) -> _Branch:
    """Trace from ``u0`` in the direction ``t0`` until the curve closes, leaves or stalls."""
    points, tangents = [u0], [t0]
    u, t, h = u0, t0, step
    arc = 0.0
    cos_max = math.cos(max_angle)
    while len(points) < max_points:
        if h < min_step:
            return _Branch(points, tangents, "stalled")
        to_edge = _distance_to_edge(u, t)
        if to_edge <= 10.0 * min_step:  # at the edge, heading out: solve the crossing on it
            points.append(_box_exit(f, u, u + (to_edge + 10.0 * min_step) * t, tol))
            tangents.append(t)
            return _Branch(points, tangents, "box")
        # predictor no further than the box edge: the function may be undefined outside
        result = _corrector(f, u + min(h, to_edge) * t, t, tol, 8)
        if result is None:
            h *= 0.5
            continue
        u_new, g_new, iterations = result
        t_new = _tangent(g_new) if (g_new @ g_new) > 0 else None
        if t_new is None:
            h *= 0.5
            continue
        if t_new @ t < 0:
            t_new = -t_new
        chord = u_new - u
        length = math.hypot(chord[0], chord[1])
        if t_new @ t < cos_max or length > 2.0 * h or chord @ t <= 0:
            h *= 0.5
            continue
        if np.any(u_new < 0.0) or np.any(u_new > 1.0):
            points.append(_box_exit(f, u, u_new, tol))
            tangents.append(t_new)
            return _Branch(points, tangents, "box")
        if allow_close and len(points) >= 3 and arc > 2.0 * length:
            dist, s = _segment_distance(u0, u, u_new)
            if dist <= 0.5 * length and 0.0 < s < 1.0 and chord @ t0 > 0:
                points.append(u0.copy())
                tangents.append(t0)
                return _Branch(points, tangents, "closed")
        points.append(u_new)
        tangents.append(t_new)
        arc += length
        u, t = u_new, t_new
        if iterations <= 2 and t_new @ t > math.cos(0.5 * max_angle):
            h = min(1.5 * h, max_step)
        h = min(h, max_step)
    return _Branch(points, tangents, "max_points")


def _turning_points(
    f: _Scaled, points: np.ndarray, tangents: np.ndarray, tol: float
) -> tuple[list[np.ndarray], list[str]]:
    """Locate the points of the curve where a tangent component vanishes (bisection)."""
    found, axes = [], []
    for k, axis in ((0, "x"), (1, "y")):
        comp = tangents[:, k]
        for i in np.flatnonzero(comp[:-1] * comp[1:] < 0):
            a, b = points[i], points[i + 1]
            chord = b - a
            t_chord = chord / math.hypot(chord[0], chord[1])

            def component(
                s: float,
                a: np.ndarray = a,
                chord: np.ndarray = chord,
                t_chord: np.ndarray = t_chord,
                k: int = k,
            ) -> tuple[float, np.ndarray] | None:
                res = _corrector(f, a + s * chord, t_chord, tol, 12)
                if res is None:
                    return None
                u, g, _ = res
                tg = _tangent(g)
                if tg @ t_chord < 0:
                    tg = -tg
                return float(tg[k]), u

            lo, hi = 0.0, 1.0
            c_lo = comp[i]
            best = None
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                res = component(mid)
                if res is None:
                    break
                c_mid, best = res
                if c_mid == 0.0:
                    break
                if (c_mid > 0) == (c_lo > 0):
                    lo, c_lo = mid, c_mid
                else:
                    hi = mid
                if (hi - lo) * math.hypot(chord[0], chord[1]) <= 0.1 * tol:
                    break
            if best is not None:
                found.append(best)
                axes.append(axis)
    return found, axes


def trace_curve(
    fun: ZeroSetFunction,
    start: Sequence[float],
    box: Sequence[Sequence[float]],
    *,
    tol: float = 1e-10,
    step: float = 0.02,
    min_step: float = 1e-7,
    max_step: float = 0.05,
    max_angle: float = 0.2,
    max_points: int = 20000,
) -> Curve:
    """Trace the branch of ``F(x, y) = 0`` through (near) ``start`` by arclength continuation.

    Used for the stability boundaries of the maps (seed 004 Eqs. 39–41).

    Parameters
    ----------
    fun : callable
        ``fun(x, y) -> (F, ∂F/∂x, ∂F/∂y)`` at one point.
    start : sequence of 2 float
        A point near the curve (projected onto it first).
    box : sequence of 2 (lo, hi) pairs
        ``((x_lo, x_hi), (y_lo, y_hi))``: the curve is cut where it leaves it.
    tol : float, optional
        Distance tolerance of the final points, as a fraction of the box size.
    step : float, optional
        Initial arclength step (fraction of the box size).
    min_step, max_step : float, optional
        Step bounds (fraction of the box size).
    max_angle : float, optional
        Largest tangent turn per step, rad.
    max_points : int, optional
        Safety limit on points per direction.

    Returns
    -------
    Curve
        The traced branch (both directions from the start unless closed).

    Raises
    ------
    ValueError
        For a malformed box or a start point from which no point of the zero
        set is reached (``∇F = 0`` or no convergence).
    """
    b = _check_box(box)
    f = _Scaled(fun, b)
    u0, ok = _project(f, f.to_unit(np.asarray(start, dtype=float)), min(tol, 1e-9))
    if not ok:
        raise ValueError(f"no point of the zero set found from start {tuple(start)}")
    return _trace_from(
        f,
        u0,
        tol=tol,
        step=step,
        min_step=min_step,
        max_step=max_step,
        max_angle=max_angle,
        max_points=max_points,
    )


def _trace_from(
    f: _Scaled,
    u0: np.ndarray,
    *,
    tol: float,
    step: float,
    min_step: float,
    max_step: float,
    max_angle: float,
    max_points: int,
) -> Curve:
    calls0 = f.calls
    _, g0 = f(u0)
    t0 = _tangent(g0)
    kw = dict(
        step=step,
        min_step=min_step,
        max_step=max_step,
        max_angle=max_angle,
        tol=max(tol, 1e-12),
        max_points=max_points,
    )
    forward = _march(f, u0, t0, allow_close=True, **kw)
    if forward.end == "closed":
        pts, tans, ends, closed = forward.points, forward.tangents, ("closed", "closed"), True
    else:
        backward = _march(f, u0, -t0, allow_close=False, **kw)
        pts = backward.points[::-1] + forward.points[1:]
        tans = [-t for t in backward.tangents[::-1]] + forward.tangents[1:]
        ends, closed = (backward.end, forward.end), False
    polished, dist = [], []
    for k, u in enumerate(pts):
        on_edge = (k == 0 and ends[0] == "box") or (k == len(pts) - 1 and ends[1] == "box")
        if on_edge:  # keep it on the box edge: it was solved along the edge
            polished.append(u)
            dist.append(_distance(f, u))
        else:
            p, d = _polish(f, u, tol)
            polished.append(p)
            dist.append(d)
    if closed:
        polished[-1], dist[-1] = polished[0], dist[0]
    P = np.array(polished)
    T = np.array(tans)
    turning, axes = _turning_points(f, P, T, tol)
    return Curve(
        points=f.to_box(P),
        closed=closed,
        ends=ends,
        distance=np.array(dist),
        turning_points=f.to_box(np.array(turning)) if turning else np.empty((0, 2)),
        turning_axes=tuple(axes),
        evaluations=f.calls - calls0,
    )


def _check_box(box: Sequence[Sequence[float]]) -> np.ndarray:
    b = np.asarray(box, dtype=float)
    if b.shape != (2, 2) or not np.all(np.isfinite(b)) or not np.all(b[:, 1] > b[:, 0]):
        raise ValueError(f"box must be ((x_lo, x_hi), (y_lo, y_hi)) with lo < hi, got {box!r}")
    return b


def grid_crossings(x: np.ndarray, y: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Points where ``values`` changes sign along the edges of a grid (linear interpolation).

    The start points of the boundary traces (seed 004 Eq. 40 zero sets).

    Parameters
    ----------
    x, y : numpy.ndarray
        1-D grid axes (increasing).
    values : numpy.ndarray
        ``(len(y), len(x))`` function values; NaN edges are skipped.

    Returns
    -------
    numpy.ndarray
        ``(n, 2)`` points ``(x, y)``, horizontal edges first, row by row.
    """
    x, y, v = np.asarray(x, float), np.asarray(y, float), np.asarray(values, float)
    if v.shape != (y.size, x.size):
        raise ValueError(
            f"values must have shape (len(y), len(x)) = {(y.size, x.size)}, got {v.shape}"
        )
    out = []
    with np.errstate(invalid="ignore", divide="ignore"):
        a, b = v[:, :-1], v[:, 1:]
        i, j = np.nonzero((np.sign(a) * np.sign(b) < 0) | ((a == 0) & np.isfinite(b)))
        s = a[i, j] / (a[i, j] - b[i, j])
        out.append(np.column_stack([x[j] + s * (x[j + 1] - x[j]), y[i]]))
        a, b = v[:-1, :], v[1:, :]
        i, j = np.nonzero(np.sign(a) * np.sign(b) < 0)
        s = a[i, j] / (a[i, j] - b[i, j])
        out.append(np.column_stack([x[j], y[i] + s * (y[i + 1] - y[i])]))
    return np.concatenate(out)


def _crossing_edges(x: np.ndarray, y: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Edges ``(x_a, y_a, x_b, y_b)`` with a sign change, in the order of :func:`grid_crossings`."""
    with np.errstate(invalid="ignore"):
        a, b = v[:, :-1], v[:, 1:]
        i, j = np.nonzero((np.sign(a) * np.sign(b) < 0) | ((a == 0) & np.isfinite(b)))
        h = np.column_stack([x[j], y[i], x[j + 1], y[i]])
        a, b = v[:-1, :], v[1:, :]
        i, j = np.nonzero(np.sign(a) * np.sign(b) < 0)
        w = np.column_stack([x[j], y[i], x[j], y[i + 1]])
    return np.concatenate([h, w])


def _crosses(edges: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Which edges (in unit coordinates) the polyline intersects."""
    p, r = edges[:, None, :2], edges[:, None, 2:] - edges[:, None, :2]
    q, s = polyline[None, :-1], polyline[None, 1:] - polyline[None, :-1]
    cross = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        ta = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / cross
        tb = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / cross
    eps = 1e-12
    hit = (cross != 0) & (ta >= -eps) & (ta <= 1 + eps) & (tb >= -eps) & (tb <= 1 + eps)
    return hit.any(axis=1)


def trace_zero_set(
    fun: ZeroSetFunction,
    x: np.ndarray,
    y: np.ndarray,
    values: np.ndarray,
    *,
    tol: float = 1e-10,
    step: float | None = None,
    max_step: float = 0.05,
    max_angle: float = 0.2,
    max_curves: int = 100,
) -> list[Curve]:
    """Trace every branch of ``F = 0`` that crosses the edges of a grid (seed 004 Eq. 40).

    Each sign change of ``values`` on a grid edge is a start; a start whose
    edge is crossed by an already traced curve is skipped, so every branch is
    traced once. Branches that cross no grid edge (closed curves smaller
    than a cell) are not found.

    Parameters
    ----------
    fun : callable
        ``fun(x, y) -> (F, ∂F/∂x, ∂F/∂y)``.
    x, y : numpy.ndarray
        1-D increasing grid axes; their ends are the box.
    values : numpy.ndarray
        ``F`` on the grid, shape ``(len(y), len(x))``.
    tol : float, optional
        Distance tolerance of the points, as a fraction of the box size.
    step : float, optional
        Initial step (fraction of the box); default two grid cells, at most
        ``max_step``.
    max_step : float, optional
        Largest step (fraction of the box).
    max_angle : float, optional
        Largest tangent turn per step, rad.
    max_curves : int, optional
        Stop after this many curves.

    Returns
    -------
    list of Curve
        The branches, in the order of their first grid crossing.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.ndim != 1 or y.ndim != 1 or x.size < 2 or y.size < 2:
        raise ValueError("x and y must be 1-D axes of at least 2 points")
    if np.any(np.diff(x) <= 0) or np.any(np.diff(y) <= 0):
        raise ValueError("x and y must be strictly increasing")
    box = _check_box(((x[0], x[-1]), (y[0], y[-1])))
    f = _Scaled(fun, box)
    v = np.asarray(values, float)
    seeds = f.to_unit(grid_crossings(x, y, v))
    edges = _crossing_edges(x, y, v)
    edges = np.column_stack([f.to_unit(edges[:, :2]), f.to_unit(edges[:, 2:])])
    cell = min(np.min(np.diff(x)) / f.width[0], np.min(np.diff(y)) / f.width[1])
    h0 = min(2.0 * cell, max_step) if step is None else step
    open_ = np.ones(len(seeds), dtype=bool)
    curves: list[Curve] = []
    for k in range(len(seeds)):
        if not open_[k] or len(curves) >= max_curves:
            continue
        open_[k] = False
        u0, ok = _project(f, _edge_root(f, edges[k], seeds[k]), min(tol, 1e-9))
        if not ok or np.any(u0 < -1e-9) or np.any(u0 > 1 + 1e-9):
            continue
        # a start on a traced curve whose edge the polyline just missed (chord error)
        if curves and _distance_to_curves(u0, curves, f) <= min(
            0.25 * max_step * max_angle, 0.25 * cell
        ):
            continue
        curve = _trace_from(
            f,
            u0,
            tol=tol,
            step=h0,
            min_step=1e-7,
            max_step=max_step,
            max_angle=max_angle,
            max_points=20000,
        )
        curves.append(curve)
        idx = np.flatnonzero(open_)
        if idx.size:
            open_[idx[_crosses(edges[idx], f.to_unit(curve.points))]] = False
    return curves


def _edge_root(f: _Scaled, edge: np.ndarray, guess: np.ndarray, iterations: int = 60) -> np.ndarray:
    """The zero of ``F`` on a grid edge with a sign change (Illinois regula falsi).

    Brackets the start so that Newton's projection begins on the zero set even
    where ``F`` is steep or kinked near the edge (e.g. a largest real part).
    """
    a, b = edge[:2], edge[2:]
    fa, fb = f(a)[0], f(b)[0]
    if not (np.isfinite(fa) and np.isfinite(fb)) or fa * fb > 0:
        return guess
    if fa == 0.0:
        return a
    s0, f0, s1, f1 = 0.0, fa, 1.0, fb
    for _ in range(iterations):
        s2 = s1 - f1 * (s1 - s0) / (f1 - f0)
        f2 = f(a + s2 * (b - a))[0]
        if not np.isfinite(f2):
            break
        if f2 * f1 < 0:
            s0, f0 = s1, f1
        else:
            f0 *= 0.5
        s1, f1 = s2, f2
        if f2 == 0.0 or abs(s1 - s0) <= 1e-14:
            break
    return a + s1 * (b - a)


def _distance_to_curves(u: np.ndarray, curves: list[Curve], f: _Scaled) -> float:
    best = math.inf
    for c in curves:
        P = f.to_unit(c.points)
        for a, b in itertools.pairwise(P):
            best = min(best, _segment_distance(u, a, b)[0])
    return best
