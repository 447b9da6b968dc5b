"""The compiled extrapolation integrator against closed-form solutions."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import casadi
import numpy as np
import pytest

from symrv.numeric.codegen import find_c_compiler
from symrv.numeric.extrapolation import ExtrapolationIntegrator

pytestmark = pytest.mark.skipif(find_c_compiler() is None, reason="needs a C compiler")


@pytest.fixture(scope="module")
def oscillator():
    """``x'' = −ω² x`` with a time-dependent forcing ``cos(t)`` switched by theta[1]."""
    x = casadi.SX.sym("x", 2)
    th = casadi.SX.sym("theta", 2)
    t = casadi.SX.sym("t")
    f = casadi.Function(
        "osc", [x, th, t], [casadi.vertcat(x[1], -(th[0] ** 2) * x[0] + th[1] * casadi.cos(t))]
    )
    return ExtrapolationIntegrator(f)


def exact(t, w, forced):
    """Solution from x(0) = 1, x'(0) = 0 (forced: + (cos t − cos ωt)/(ω² − 1))."""
    x = np.cos(w * t)
    v = -w * np.sin(w * t)
    if forced:
        x = x + (np.cos(t) - np.cos(w * t)) / (w**2 - 1)
        v = v + (-np.sin(t) + w * np.sin(w * t)) / (w**2 - 1)
    return np.stack([x, v], 1)


@pytest.mark.parametrize("forced", [0.0, 1.0])
def test_error_follows_the_tolerance(oscillator, forced):
    t_out = np.linspace(0.0, 50.0, 51)[1:]
    errors = []
    for tol in (1e-6, 1e-9, 1e-12):
        res = oscillator.integrate(
            np.array([1.0, 0.0]), np.array([3.0, forced]), 0.0, t_out, rtol=tol, atol=tol
        )
        assert res.status == 0 and res.message == ""
        assert res.x.shape == (50, 2)
        err = np.max(np.abs(res.x - exact(t_out, 3.0, forced)))
        errors.append(err)
        assert err < 1e3 * tol
    assert errors[0] > errors[1] > errors[2]


def test_outputs_are_integration_points_and_repeated_times_copy_the_state(oscillator):
    t_out = np.array([0.0, 0.5, 0.5, 2.0])
    res = oscillator.integrate(
        np.array([1.0, 0.0]), np.array([2.0, 0.0]), 0.0, t_out, rtol=1e-12, atol=1e-12
    )
    np.testing.assert_array_equal(res.x[0], [1.0, 0.0])
    np.testing.assert_array_equal(res.x[1], res.x[2])
    np.testing.assert_allclose(res.x, exact(t_out, 2.0, 0.0), atol=1e-10)


def test_step_limit_reports_the_time_reached(oscillator):
    t_out = np.linspace(0.0, 100.0, 3)[1:]
    res = oscillator.integrate(
        np.array([1.0, 0.0]), np.array([20.0, 0.0]), 0.0, t_out, rtol=1e-12, atol=1e-12, max_steps=5
    )
    assert res.status == 1 and "maximum number of steps" in res.message
    assert 0.0 < res.t_reached < 50.0
    assert res.x.shape == (0, 2)
    np.testing.assert_allclose(
        res.x_reached, exact(np.array([res.t_reached]), 20.0, 0.0)[0], atol=1e-8
    )


def test_blow_up_stops_with_a_status():
    """``x' = x²`` from 1 blows up at t = 1."""
    x = casadi.SX.sym("x", 1)
    th = casadi.SX.sym("theta", 1)
    t = casadi.SX.sym("t")
    integ = ExtrapolationIntegrator(casadi.Function("blow", [x, th, t], [th[0] * x**2]))
    res = integ.integrate(
        np.array([1.0]), np.array([1.0]), 0.0, np.array([0.5, 2.0]), rtol=1e-10, atol=1e-10
    )
    assert res.status == 2
    assert res.x.shape == (1, 1)
    assert res.x[0, 0] == pytest.approx(2.0, rel=1e-9)  # 1/(1 − t) at t = 0.5
    assert 0.99 < res.t_reached < 1.0 + 1e-9


def test_threads_run_independent_trajectories_concurrently(oscillator):
    t_out = np.linspace(0.0, 10.0, 11)[1:]
    omegas = np.linspace(1.5, 4.0, 8)

    def run(w):
        return oscillator.integrate(
            np.array([1.0, 0.0]), np.array([w, 0.0]), 0.0, t_out, rtol=1e-11, atol=1e-11
        ).x

    serial = [run(w) for w in omegas]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(run, omegas))
    for a, b, w in zip(serial, threaded, omegas, strict=True):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_allclose(a, exact(t_out, w, 0.0), atol=1e-8)


def test_shape_errors_are_clear(oscillator):
    with pytest.raises(ValueError, match=r"expected x0 of shape \(2,\)"):
        oscillator.integrate(np.zeros(3), np.zeros(2), 0.0, np.array([1.0]))
