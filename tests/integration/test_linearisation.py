"""Derived pitch/yaw pair vs the numerical linearisation of the full 6-DOF.

Two independent paths from one model: the symbolic reduction of
symrv.symbolic.reduce (elimination of q, r, Taylor expansion in amplitude,
truncation) and the exact CasADi Jacobian of the full nonlinear 6-DOF
written in (α, β, q, r) at frozen V and p (roll DOF frozen).

* Untruncated, the reduction is the exact small-amplitude linearisation, so
  the eigenvalues agree to round-off.
* With the paper's truncation the neglected terms are products of two
  aerodynamic rates (damping × lift, drag × lift) and J_YZ × rate.  Bauer-Fike
  bounds the eigenvalue shift by κ(V)·‖ΔA‖₂; the test checks that bound and
  that ‖ΔA‖ is of the size of the neglected products.

The one linearisation, symrv.symbolic.linearise, is checked in its three forms
against each other (Taylor coefficients in the amplitude tag = Jacobian at the
operating point; Laplace matrix = state-space Jacobian) and, where it is used,
against independent numbers: the fixed-plane Jacobian of seed 003 against
central differences of the equations, and the two-body linear system against
its residual (exact: the residual is affine in the accelerations).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

import symrv
from symrv.numeric.models import angle_state_jacobian, pair_state_matrix
from symrv.parameters import parameter_values
from symrv.symbolic import fixed_plane as FPM
from symrv.symbolic import reduce as R
from symrv.symbolic.linearise import (
    laplace_matrix,
    linearise,
    taylor_coefficients,
    taylor_polynomial,
)
from symrv.symbolic.parameters import symbol_values
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.two_body import two_body_system
from tests.oracles.compare import random_points

V = 5000.0  # m/s
RHO = 0.0184  # kg/m³, about 30 km


def _vehicles():
    rv = symrv.load_vehicle("rvrtv")
    yield "rvrtv", rv
    yield (
        "unsymmetric",
        rv.replace(
            Iz=1.06 * rv.Iy,
            aero__Cn_beta=-(1.15**2) * rv.aero.Cm_alpha,
            aero__CY_beta=-0.9 * rv.aero.CN_alpha,
            aero__Cn_r=0.8 * rv.aero.Cm_q,
            aero__Cm_alphadot=-0.4,
            aero__Cn_betadot=0.3,
            aero__Cm_p_beta=0.05,
            aero__Cn_p_alpha=0.07,
        ),
    )
    yield "with-Jyz", rv.replace(Iz=1.03 * rv.Iy, Jyz=0.01 * rv.Iy)


VEHICLES = dict(_vehicles())
ROLL_RATES = [0.0, 5.0, 18.85, 60.0]


def _values(vehicle, p):
    vals = symbol_values(parameter_values(vehicle, RHO))
    vals.update({s.qbar: 0.5 * RHO * V**2, s.V: V, s.p: p})
    return vals


def _sorted_eig(A):
    ev = np.linalg.eigvals(A)
    return ev[np.lexsort((ev.imag, ev.real))]


def _match(ev_a, ev_b):
    """Distance of each eigenvalue of a to its nearest of b."""
    return np.array([np.min(np.abs(ev_b - x)) for x in ev_a])


@pytest.fixture(scope="module")
def full_pair():
    return R.pitch_yaw_equations(homogeneous=lambda e: True)


@pytest.mark.parametrize("p", ROLL_RATES)
@pytest.mark.parametrize("name", list(VEHICLES))
def test_untruncated_reduction_is_the_exact_linearisation(full_pair, name, p):
    vehicle = VEHICLES[name]
    J = angle_state_jacobian(vehicle, V, RHO, p)
    A = pair_state_matrix(full_pair.coefficients, _values(vehicle, p))
    ev_j, ev_a = _sorted_eig(J), _sorted_eig(A)
    scale = np.max(np.abs(ev_j))
    assert np.max(_match(ev_j, ev_a)) <= 1e-10 * scale
    assert np.max(_match(ev_a, ev_j)) <= 1e-10 * scale


def _small_rates(vehicle, p):
    a = vehicle.aero
    qS = 0.5 * RHO * V**2 * vehicle.S
    I_lat = min(vehicle.Iy, vehicle.Iz)
    r_lift = qS * (abs(a.CA) + max(abs(a.CZ_alpha), abs(a.CY_beta))) / (vehicle.mass * V)
    damp = abs(a.Cm_q) + abs(a.Cm_alphadot) + abs(a.Cn_r) + abs(a.Cn_betadot)
    r_damp = qS * vehicle.d**2 * damp / (2 * V * I_lat)
    r_magnus = qS * vehicle.d**2 * abs(p) * (abs(a.Cm_p_beta) + abs(a.Cn_p_alpha)) / (2 * V * I_lat)
    sigma = abs(vehicle.Jyz) / I_lat
    return r_lift, r_damp + r_magnus, sigma


@pytest.mark.parametrize("p", ROLL_RATES)
@pytest.mark.parametrize("name", list(VEHICLES))
def test_paper_truncation_within_the_neglected_terms(full_pair, name, p):
    vehicle = VEHICLES[name]
    vals = _values(vehicle, p)
    A_full = pair_state_matrix(full_pair.coefficients, vals)
    A_paper = pair_state_matrix(R.pitch_yaw_equations().coefficients, vals)
    J = angle_state_jacobian(vehicle, V, RHO, p)
    # First-order perturbation theory (Wilkinson): the eigenvalue λ_k moves by at most
    # ‖ΔA‖₂ / s_k, s_k = |y_kᴴ x_k| / (‖y_k‖ ‖x_k‖), plus second-order terms (factor 2).
    ev, left, right = scipy.linalg.eig(A_full, left=True, right=True)
    s_k = np.abs(np.sum(left.conj() * right, axis=0)) / (
        np.linalg.norm(left, axis=0) * np.linalg.norm(right, axis=0)
    )
    dA = np.linalg.norm(A_paper - A_full, 2)
    ev_jac = np.linalg.eigvals(J)
    ev_paper = np.linalg.eigvals(A_paper)
    for lam, sk in zip(ev, s_k, strict=True):
        nearest_paper = ev_paper[np.argmin(np.abs(ev_paper - lam))]
        nearest_jac = ev_jac[np.argmin(np.abs(ev_jac - lam))]
        assert abs(nearest_jac - lam) <= 1e-10 * np.max(np.abs(ev))  # A_full is exact
        assert abs(nearest_paper - lam) <= 2.0 * dA / sk
    # The neglected terms are products of two small rates (or J_YZ × a rate) ...
    r_lift, r_damp, sigma = _small_rates(vehicle, p)
    omega = np.max(np.abs(ev))
    neglected = (r_lift + r_damp) ** 2 + sigma * (r_lift + r_damp) * (omega + abs(p))
    assert dA <= 4.0 * neglected
    # ... so the shift is a small fraction of the damping rates themselves.
    shift = np.max(_match(ev_paper, ev_jac))
    assert shift <= 1e-2 * np.min(np.abs(ev.real))


def test_truncation_drops_only_the_damping_lift_product_at_symmetric_trim(full_pair):
    """At J_YZ = 0 the paper drops exactly Glover's E term −(q'Sd²C_mq/2VI_Y)·a_α in B_α."""
    paper = R.pitch_yaw_equations().coefficients
    no_asym = {s.Jyz: 0, s.Jxy: 0, s.Jxz: 0, s.CY0: 0, s.CZ0: 0}
    dB = sp.expand((full_pair["B_alpha"] - paper["B_alpha"]).subs(no_asym))
    expected = (
        s.qbar
        * s.S
        * s.d**2
        * (s.Cm_q)
        / (2 * s.V * s.Iy)
        * s.qbar
        * s.S
        * (s.CA + s.CZ_alpha)
        / (s.m * s.V)
    )
    assert sp.simplify(dB - sp.expand(expected)) == 0
    for name in ("A_alpha", "D_alpha", "E_alpha", "A_beta", "D_beta", "E_beta"):
        assert sp.expand((full_pair[name] - paper[name]).subs(no_asym)) == 0


# ---------------------------------------------------------------------------
# symrv.symbolic.linearise: its forms agree, and its uses match independent numbers
# ---------------------------------------------------------------------------
def _fixed_plane_values(eq, n: int, seed: int):
    """Seeded points: parameters from random_points, the state at a steady-spin-like θ."""
    syms, vals = random_points(eq.rhs.free_symbols, n=n, seed=seed)
    k = syms.index(FPM.FP.theta)
    vals[k] = np.random.default_rng(seed + 1).uniform(-1.0, 1.0, n)  # |θ| < π/2
    return syms, vals


@pytest.mark.parametrize("law", list(FPM.ALPHA_LAWS))
def test_amplitude_coefficients_are_the_jacobian_at_the_operating_point(law):
    """f(x0 + a δx): the a⁰ coefficient is f(x0), the a¹ one A(x0) δx (seed 003 equations)."""
    eq = FPM.two_moment_equations(law)
    a = s.amp
    x0 = sp.symbols("theta0 q0 r0", real=True)
    dx = sp.symbols("dtheta dq dr", real=True)
    shifted = eq.rhs.xreplace({x: x_0 + a * d for x, x_0, d in zip(eq.state, x0, dx, strict=True)})
    lin = linearise(eq.rhs, eq.state, point=dict(zip(eq.state, x0, strict=True)))
    for row in range(3):
        c0, c1 = taylor_coefficients(shifted[row], a)
        assert sp.expand(c0 - lin.f0[row]) == 0
        jac = sum(lin.A[row, j] * dx[j] for j in range(3))
        syms, vals = random_points(sp.Matrix([c1, jac]).free_symbols, n=50, seed=row)
        f = sp.lambdify(syms, [c1, jac], "numpy")
        got, ref = (np.asarray(v, dtype=float) for v in f(*vals))
        assert np.max(np.abs(got - ref)) <= 1e-12 * (1 + np.max(np.abs(ref)))


@pytest.mark.parametrize("law", list(FPM.ALPHA_LAWS))
def test_fixed_plane_matrix_is_the_numerical_jacobian(law):
    """fixed_plane.linearised_matrix = central differences of the two-moment equations
    at q = 0 (seed 003 §V.B), at seeded random parameters and states."""
    eq = FPM.two_moment_equations(law)
    A = FPM.linearised_matrix(law)
    syms, vals = _fixed_plane_values(eq, n=40, seed=3)
    vals[syms.index(FPM.FP.q)] = 0.0
    f = sp.lambdify(syms, eq.rhs, "numpy")
    fA = sp.lambdify(syms, A, "numpy")
    state_index = [syms.index(x) for x in eq.state]
    h = 1e-6
    for j in range(vals.shape[1]):
        point = vals[:, j].copy()
        ref = np.array(fA(*point), dtype=float)
        num = np.empty((3, 3))
        for col, k in enumerate(state_index):
            up, down = point.copy(), point.copy()
            up[k] += h
            down[k] -= h
            num[:, col] = (np.ravel(f(*up)) - np.ravel(f(*down))) / (2 * h)
        assert np.max(np.abs(num - ref)) <= 1e-6 * (1 + np.max(np.abs(ref)))


@pytest.mark.parametrize("locked", [False, True])
def test_two_body_linear_system_is_exact(locked):
    """The two-body Newton–Euler residual (thesis Eqs. 4-1..4-4, A-1) is affine in its
    unknowns: residual = matrix · unknowns + offset at seeded random points."""
    system = two_body_system(locked)
    x = sp.Matrix(system.unknowns)
    gap = system.residual - (system.matrix * x + system.offset)
    syms, vals = random_points(system.residual.free_symbols, n=50, seed=int(locked))
    f = sp.lambdify(syms, [gap, system.residual], "numpy", cse=True)
    g, r = (np.asarray(v, dtype=float).reshape(9, -1) for v in f(*vals))
    assert np.max(np.abs(g)) <= 1e-12 * (1 + np.max(np.abs(r)))


def test_laplace_matrix_determinant_is_the_characteristic_polynomial():
    """det M(s) of a second-order residual = det(s·1 − A) of its first-order form
    (a pendulum-like pair with a nonlinear coupling, linearised about a point)."""
    q1, q2, d1, d2, dd1, dd2, c, k, g, s_ = sp.symbols("q1 q2 d1 d2 dd1 dd2 c k g s")
    r = [
        dd1 + c * d1 + g * sp.sin(q1) + k * (q1 - q2) ** 3 + k * (q1 - q2),
        dd2 + c * q1 * d2 + g * sp.sin(q2) - k * (q1 - q2),
    ]
    point = {q1: sp.Rational(1, 3), q2: sp.Rational(-1, 5), d1: 0, d2: 0}
    M = laplace_matrix(r, [[q1, q2], [d1, d2], [dd1, dd2]], s_, point=point)
    # the same equations as ẋ = f(x), x = (q1, q2, d1, d2)
    solved = sp.solve(r, [dd1, dd2], dict=True)[0]
    f = [d1, d2, solved[dd1], solved[dd2]]
    A = linearise(f, (q1, q2, d1, d2), point=point).A
    assert sp.expand(M.det() - (s_ * sp.eye(4) - A).det()) == 0


def test_taylor_polynomial_is_the_first_order_series():
    """taylor_polynomial(f, τ) = sympy's series to O(τ²) (the τ tag of thesis Eqs. 4-16/4-17)."""
    tau, I_, m, x = sp.symbols("tau I m x", positive=True)
    expr = sp.sqrt(I_ + tau * m * x**2) / (I_ - tau * m)
    series = sp.series(expr, tau, 0, 2).removeO()
    assert sp.simplify(taylor_polynomial(expr, tau) - series) == 0
