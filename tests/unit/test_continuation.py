"""Pseudo-arclength tracing of zero sets on curves known in closed form.

References are parametrisations or hand-solved turning points of the curves,
not the implicit equation the tracer solves.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from symrv.numeric.continuation import grid_crossings, trace_curve, trace_zero_set


def circle(cx: float, cy: float, r: float):
    def f(x, y):
        return (x - cx) ** 2 + (y - cy) ** 2 - r**2, 2 * (x - cx), 2 * (y - cy)

    return f


def test_circle_is_closed_with_four_turning_points():
    curve = trace_curve(circle(0.0, 0.0, 1.0), (1.1, 0.2), ((-2, 2), (-2, 2)), tol=1e-13)
    assert curve.closed and curve.ends == ("closed", "closed")
    np.testing.assert_array_equal(curve.points[0], curve.points[-1])
    assert np.max(np.abs(np.hypot(*curve.points.T) - 1.0)) < 1e-13
    # the curve goes all the way round: every quadrant of angle is visited
    angles = np.arctan2(curve.points[:, 1], curve.points[:, 0])
    assert np.histogram(angles, bins=8, range=(-np.pi, np.pi))[0].min() > 0
    expected = {"x": [(-1.0, 0.0), (1.0, 0.0)], "y": [(0.0, -1.0), (0.0, 1.0)]}
    for axis, points in expected.items():
        k = 0 if axis == "x" else 1
        got = sorted(
            (
                tuple(p)
                for p, a in zip(curve.turning_points, curve.turning_axes, strict=True)
                if a == axis
            ),
            key=lambda q: q[k],
        )
        assert len(got) == 2
        np.testing.assert_allclose(got, points, atol=1e-9)


def test_tilted_ellipse_turning_points_in_closed_form():
    """x² + xy + y² = 1: x is extremal where ∂F/∂y = x + 2y = 0, i.e. x = ±2/√3."""

    def f(x, y):
        return x * x + x * y + y * y - 1.0, 2 * x + y, x + 2 * y

    curve = trace_curve(f, (1.0, 0.0), ((-3, 3), (-3, 3)), tol=1e-13)
    assert curve.closed
    # polar closed form: r(θ)² = 1/(1 + cos θ sin θ)
    th = np.arctan2(curve.points[:, 1], curve.points[:, 0])
    r = 1.0 / np.sqrt(1.0 + np.cos(th) * np.sin(th))
    assert np.max(np.abs(np.hypot(*curve.points.T) - r)) < 1e-12
    a = 2.0 / math.sqrt(3.0)
    xs = sorted(
        p[0] for p, ax in zip(curve.turning_points, curve.turning_axes, strict=True) if ax == "x"
    )
    ys = sorted(
        p[1] for p, ax in zip(curve.turning_points, curve.turning_axes, strict=True) if ax == "y"
    )
    np.testing.assert_allclose(xs, [-a, a], atol=1e-12)  # extremal coordinate: quadratic accuracy
    np.testing.assert_allclose(ys, [-a, a], atol=1e-12)


def test_folium_open_branch_through_two_turning_points():
    """Folium of Descartes x³ + y³ = 3xy, parametrised x = 3t/(1 + t³), y = t x."""

    def f(x, y):
        return x**3 + y**3 - 3 * x * y, 3 * x * x - 3 * y, 3 * y * y - 3 * x

    box = ((0.3, 2.0), (0.3, 2.0))  # keeps the node at the origin outside
    curve = trace_curve(f, (1.5, 0.9), box, tol=1e-13)
    assert not curve.closed and curve.ends == ("box", "box")
    t = curve.points[:, 1] / curve.points[:, 0]
    x_param = 3 * t / (1 + t**3)
    assert np.max(np.abs(curve.points[:, 0] - x_param)) < 1e-12
    # both ends on the box edges (the loop leaves through y = 0.3 and x = 0.3)
    ends = curve.points[[0, -1]]
    assert sorted(np.round(np.min(np.abs(ends - 0.3), axis=1), 14)) == [0.0, 0.0]
    # x is largest at t³ = 1/2: (2^(2/3), 2^(1/3)); y largest at (2^(1/3), 2^(2/3))
    tp = dict(zip(curve.turning_axes, curve.turning_points, strict=True))
    np.testing.assert_allclose(tp["x"], [2 ** (2 / 3), 2 ** (1 / 3)], atol=1e-7)
    np.testing.assert_allclose(tp["x"][0], 2 ** (2 / 3), atol=1e-12)
    np.testing.assert_allclose(tp["y"][1], 2 ** (2 / 3), atol=1e-12)


def test_line_is_cut_exactly_at_the_box_edges():
    def f(x, y):
        return x - 0.3 * y - 0.2, 1.0, -0.3

    curve = trace_curve(f, (0.3, 0.2), ((0, 1), (0, 1)), tol=1e-14)
    assert curve.ends == ("box", "box")
    ends = sorted(map(tuple, curve.points[[0, -1]]))
    np.testing.assert_allclose(ends, [(0.2, 0.0), (0.5, 1.0)], atol=1e-14)
    assert curve.turning_points.shape == (0, 2)


def test_zero_set_traces_each_curve_once():
    """Two disjoint circles seen on a grid: every grid crossing leads to one of two curves."""
    f1, f2 = circle(-0.5, 0.0, 0.3), circle(0.6, 0.2, 0.25)

    def f(x, y):
        a, b = f1(x, y), f2(x, y)
        return a[0] * b[0], a[1] * b[0] + a[0] * b[1], a[2] * b[0] + a[0] * b[2]

    x, y = np.linspace(-1, 1, 41), np.linspace(-1, 1, 37)
    v = f(x[None, :], y[:, None])[0]
    assert len(grid_crossings(x, y, v)) > 20
    curves = trace_zero_set(f, x, y, v, tol=1e-12)
    assert len(curves) == 2 and all(c.closed for c in curves)
    centres = sorted(tuple(np.round(c.points.mean(axis=0), 1)) for c in curves)
    assert centres == [(-0.5, 0.0), (0.6, 0.2)]
    for c in curves:
        cx, cy, r = (-0.5, 0.0, 0.3) if c.points[0, 0] < 0 else (0.6, 0.2, 0.25)
        assert np.max(np.abs(np.hypot(c.points[:, 0] - cx, c.points[:, 1] - cy) - r)) < 1e-12


def test_grid_crossings_of_a_linear_function_are_exact():
    x, y = np.linspace(0, 1, 11), np.linspace(0, 2, 5)
    v = (x[None, :] - 0.537) + 0 * y[:, None]
    pts = grid_crossings(x, y, v)
    np.testing.assert_allclose(pts[:, 0], 0.537, atol=1e-15)
    np.testing.assert_array_equal(np.sort(pts[:, 1]), y)


def test_bad_input():
    with pytest.raises(ValueError, match="lo < hi"):
        trace_curve(circle(0, 0, 1), (1, 0), ((1, 1), (0, 1)))
    with pytest.raises(ValueError, match="lo < hi"):
        trace_curve(circle(0, 0, 1), (1, 0), ((0, np.inf), (0, 1)))
    with pytest.raises(ValueError, match="no point of the zero set"):
        trace_curve(
            lambda x, y: (x * x + y * y + 1.0, 2 * x, 2 * y), (0.0, 0.0), ((-1, 1), (-1, 1))
        )
    with pytest.raises(ValueError, match="shape"):
        grid_crossings(np.arange(3.0), np.arange(4.0), np.zeros((3, 4)))
    with pytest.raises(ValueError, match="increasing"):
        trace_zero_set(circle(0, 0, 1), np.array([0.0, 2.0, 1.0]), np.arange(3.0), np.zeros((3, 3)))
