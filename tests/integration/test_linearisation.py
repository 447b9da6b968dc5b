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
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

import symrv
from symrv.numeric.models import angle_state_jacobian, pair_state_matrix
from symrv.parameters import parameter_values
from symrv.symbolic import reduce as R
from symrv.symbolic.parameters import symbol_values
from symrv.symbolic.symbols import SYM as s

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
    import sympy as sp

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
