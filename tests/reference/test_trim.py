"""Quasi-steady trim (seed 001 Eqs. 2-5, thesis Eq. 3-1, seed 004 Ref. 7)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symrv
from symrv import trim
from symrv.linear import linear_model
from symrv.numeric.models import angle_state_equilibrium
from symrv.parameters import parameter_values
from symrv.symbolic import reduce as R
from symrv.symbolic import trim as trim_derivation
from symrv.symbolic.parameters import symbol_values
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.symbols import pair_symbols, ratio_symbols
from tests.oracles import paper_forms as P
from tests.oracles.compare import assert_equal_at_random_points, assert_symbolically_equal

RHO, V = 0.0184, 5000.0


def _asym_rvrtv(k: float = 1.0):
    """RVRTV with every kind of resident asymmetry, scaled by k."""
    return symrv.load_vehicle("rvrtv").replace(
        z_cg=0.001 * k,
        y_cg=-0.0004 * k,
        aero__Cm0=0.0005 * k,
        aero__Cn0=-0.0002 * k,
        Jxz=0.002 * k,
        Jxy=0.001 * k,
    )


def test_ratio_form_is_seed001_eqs3_4():
    """ξ_T = C̄/B̄ with λ, μ, α_TR, β_TR, δ eliminated gives seed 001 Eqs. 3-4 exactly."""
    r = ratio_symbols()
    ref = P.seed001_trim_ratio(
        r["lam"], r["mu"], r["alpha_TR"], r["beta_TR"], r["delta_alpha"], r["delta_beta"]
    )
    assert_symbolically_equal(trim_derivation.ratio_form(), ref)
    assert_equal_at_random_points(trim_derivation.ratio_form(), ref, seed=3)


def test_magnitude_and_orientation_eqs3_4():
    r = ratio_symbols()
    rng = np.random.default_rng(4)
    mag_ref = sp.lambdify(list(r.values()), P.seed001_trim_magnitude(*r.values()), "numpy")
    for _ in range(200):
        lam, mu = rng.uniform(0, 3), rng.uniform(0.01, 1)
        ra = complex(*rng.uniform(-0.01, 0.01, 2))
        ri = complex(*rng.uniform(-0.01, 0.01, 2))
        xi = trim.trim_from_ratios(lam, mu, ra, ri)
        assert abs(xi) == pytest.approx(
            mag_ref(lam, mu, ra.imag, ra.real, ri.imag, ri.real), rel=1e-12
        )
        phi = trim.trim_orientation(lam, mu, ra, ri)
        # ξ_T = |ξ_T| (sin φ + i cos φ) (seed 001 Fig. 2)
        assert np.exp(1j * 0) * abs(xi) * complex(np.sin(phi), np.cos(phi)) == pytest.approx(
            xi, rel=1e-12, abs=1e-15
        )


def test_orientation_runs_continuously_through_resonance():
    """The second term of Eq. 4 goes 0 → 90° (λ = 1) → 180° (atan2, no jump)."""
    lam = np.linspace(0, 6, 6001)
    phi = trim.trim_orientation(lam, 0.1, 0.01j, 0)
    assert phi[0] == pytest.approx(0.0, abs=1e-12)
    assert phi[1000] == pytest.approx(np.pi / 2)
    assert np.all(np.diff(phi) > 0)
    assert phi[-1] < np.pi and phi[-1] > np.radians(175)


def test_hc_eq7_identities():
    """Seed 001 Fig. 3 facts (HC-EQ-7): ratio λ², 180° apart, δ/μ at λ = 1, thresholds."""
    delta = np.radians(0.5)
    for mu in (0.05, 0.1, 0.3):
        lam = np.linspace(0.01, 4, 400)
        aero = trim.trim_from_ratios(lam, mu, 1j * delta, 0)
        inertia = trim.trim_from_ratios(lam, mu, 0, 1j * delta)
        np.testing.assert_allclose(np.abs(inertia) / np.abs(aero), lam**2, rtol=1e-12)
        dphi = trim.trim_orientation(lam, mu, 0, 1j * delta) - trim.trim_orientation(
            lam, mu, 1j * delta, 0
        )
        np.testing.assert_allclose(np.abs(dphi), np.pi, rtol=1e-12)
        at1 = trim.trim_from_ratios(1.0, mu, 1j * delta, 0)
        assert abs(at1) == pytest.approx(delta / mu)
        assert abs(trim.trim_from_ratios(1.0, mu, 0, 1j * delta)) == pytest.approx(delta / mu)
        above = lam**2 >= 1 / (2 - mu**2)
        assert np.all((np.abs(inertia) >= delta * (1 - 1e-12))[above])
        assert np.all((np.abs(inertia) < delta)[~above])
        below = lam**2 <= 2 - mu**2
        assert np.all((np.abs(aero) >= delta * (1 - 1e-12))[below])
    assert trim.trim_from_ratios(0.0, 0.1, 0, 1j * delta) == 0
    assert abs(trim.trim_from_ratios(1e6, 0.1, 1j * delta, 0)) < 1e-12


@pytest.mark.parametrize("row", P.SEED001_FIG3_SAMPLES, ids=lambda r: f"lam={r[0]}")
def test_seed001_fig3_sample_values(row):
    lam, a_ref, i_ref, phase_ref = row
    delta = 1.0
    a = abs(trim.trim_from_ratios(lam, 0.1, 1j * delta, 0))
    i = abs(trim.trim_from_ratios(lam, 0.1, 0, 1j * delta))
    phase = np.degrees(trim.trim_orientation(lam, 0.1, 1j * delta, 0))
    assert a == pytest.approx(a_ref, abs=6e-5)
    assert i == pytest.approx(i_ref, abs=6e-5)
    assert phase == pytest.approx(phase_ref, abs=6e-3)


def test_unbounded_trim_at_undamped_resonance_warns():
    with pytest.warns(RuntimeWarning, match="unbounded"):
        xi = trim.trim_from_ratios(1.0, 0.0, 0.01j, 0)
    assert np.isinf(abs(xi))
    with pytest.raises(ValueError, match="lam"):
        trim.trim_from_ratios(-0.5, 0.1, 0.01j, 0)


def test_pair_trim_matches_seed004_ref7():
    a_T, b_T = trim_derivation.pair_trim_symbolic()
    P_ = pair_symbols()
    ell = P_["B_alpha"] * P_["B_beta"] - P_["E_alpha"] * P_["E_beta"]
    assert_symbolically_equal(
        a_T, (P_["F_alpha"] * P_["B_beta"] - P_["E_alpha"] * P_["F_beta"]) / ell
    )
    assert_symbolically_equal(
        b_T, (P_["B_alpha"] * P_["F_beta"] - P_["E_beta"] * P_["F_alpha"]) / ell
    )


@pytest.mark.parametrize("p", [5.0, 18.85, 30.0, 36.0, 40.0, 60.0])
def test_trim_angle_equals_complex_equation_and_ratios(p):
    vehicle = _asym_rvrtv()
    cond = symrv.FlightCondition(velocity=V, density=RHO, roll_rate=p)
    xi = trim.trim_angle(vehicle, cond)
    tr = trim.trim_ratios(vehicle, cond)
    assert trim.trim_from_ratios(tr.lam, tr.mu, tr.ref_aero, tr.ref_inertia) == pytest.approx(
        xi, rel=1e-12
    )
    vals = symbol_values(parameter_values(vehicle, RHO))
    vals.update({s.qbar: cond.dynamic_pressure, s.V: V, s.p: p, s.It: vehicle.Iy})
    assert complex(trim_derivation.trim_symbolic().subs(vals)) == pytest.approx(xi, rel=1e-12)


def _static_system(coeffs):
    K = np.array([[coeffs["B_alpha"], coeffs["E_alpha"]], [coeffs["E_beta"], coeffs["B_beta"]]])
    F = np.array([coeffs["F_alpha"], coeffs["F_beta"]])
    return K, F


def _full_linear_trim(vehicle, cond):
    full = R.pitch_yaw_equations(homogeneous=lambda e: True, forcing=lambda e: True)
    vals = symbol_values(parameter_values(vehicle, RHO))
    vals.update({s.qbar: cond.dynamic_pressure, s.V: V, s.p: cond.roll_rate})
    return _static_system({k: float(v.subs(vals)) for k, v in full.coefficients.items()})


@pytest.mark.parametrize("p", [5.0, 18.85, 30.0, 35.0, 36.0, 40.0, 60.0])
def test_trim_within_the_neglected_terms_of_the_linear_system(p):
    """Truncated trim vs the steady state of the untruncated linear pair.

    Bound (first-order perturbation of K x = F): ‖δx‖ ≤ 1.5 ‖K⁻¹‖ (‖ΔF‖ + ‖ΔK‖ ‖x‖), with
    ΔK, ΔF exactly the terms the paper's truncation neglects (products of two aerodynamic
    rates, rate × asymmetry)."""
    vehicle = _asym_rvrtv()
    cond = symrv.FlightCondition(velocity=V, density=RHO, roll_rate=p)
    K, F = _static_system(linear_model(vehicle, cond).coefficients)
    Kf, Ff = _full_linear_trim(vehicle, cond)
    x = np.linalg.solve(K, F)
    xf = np.linalg.solve(Kf, Ff)
    assert complex(x[1], x[0]) == pytest.approx(trim.trim_angle(vehicle, cond), rel=1e-12)
    Kinv = np.linalg.norm(np.linalg.inv(K), 2)
    bound = 1.5 * Kinv * (np.linalg.norm(Ff - F) + np.linalg.norm(Kf - K, 2) * np.linalg.norm(x))
    assert np.linalg.norm(xf - x) <= bound


@pytest.mark.parametrize("p", [5.0, 18.85, 36.0, 60.0])
def test_linear_trim_is_the_first_order_limit_of_the_6dof_trim(p):
    """The untruncated linear trim differs from the nonlinear 6-DOF equilibrium (CasADi Newton
    on the full model) by terms quadratic in the asymmetry: scaling every asymmetry by 1/10
    shrinks the relative difference by 100."""
    cond = symrv.FlightCondition(velocity=V, density=RHO, roll_rate=p)
    rel = []
    for k in (1.0, 0.1):
        vehicle = _asym_rvrtv(k)
        Kf, Ff = _full_linear_trim(vehicle, cond)
        xf = np.linalg.solve(Kf, Ff)
        z = angle_state_equilibrium(vehicle, V, RHO, p, (xf[0], xf[1], 0.0, 0.0))
        rel.append(np.linalg.norm(z[:2] - xf) / np.linalg.norm(xf))
    assert 60.0 <= rel[0] / rel[1] <= 140.0
    if abs(p - 36.0) > 1.0:  # away from resonance the difference is already small at k = 1
        assert rel[0] < 1e-3


def test_thesis_eq3_1_particular_solution():
    """Thesis Eq. 3-1 (R terms deleted) is G/F of the derived geometric-axis equation."""
    eq = R.geometric_axis_equation()
    beta_J, alpha_J = R.principal_axis_angles()
    # R terms: drop the rate-tag parts of G (they are O(ε η)), as the thesis does.
    G0 = eq.C.subs({s.CY0: 0, s.CZ0: 0, s.Cm_q: 0, s.Cm_p_beta: 0, s.pdot: 0})
    G0 = G0.subs(s.CN_alpha, 0)
    xi = G0 / eq.B.subs(s.pdot, 0)
    lam = s.p / sp.sqrt(-s.Cm_alpha * s.qbar * s.S * s.d / (s.It - s.Ix))
    b_ref, a_ref = P.thesis_particular_solution(
        lam,
        P.thesis_mu(),
        s.Cn0,
        s.Cm0,
        s.CA,
        -s.y_cg / s.d,
        -s.z_cg / s.d,
        s.Cm_alpha,
        beta_J,
        alpha_J,
    )
    region = {
        s.Cm_alpha: -sp.Symbol("mCma", positive=True),
        s.It: s.Ix + sp.Symbol("dI", positive=True),
    }
    assert_equal_at_random_points(xi.subs(region), (b_ref + sp.I * a_ref).subs(region), seed=31)


def test_trim_ratios_refuse_unstable_and_unsymmetric():
    cond = symrv.FlightCondition(velocity=V, density=RHO, roll_rate=10.0)
    with pytest.raises(ValueError, match="imaginary"):
        trim.trim_ratios(symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=0.01), cond)
    with pytest.raises(ValueError, match="I_Y = I_Z"):
        trim.trim_ratios(symrv.load_vehicle("rvrtv").replace(Iz=2.7), cond)


def test_thesis_principal_axis_formulation_equals_seed001_products_of_inertia():
    """X-1/X-2: the thesis says Hodapp & Clark's products-of-inertia formulation is the same as
    its principal-axis one.  A geometrically symmetric body with principal axes tilted by θ_J:
    seed 001 (geometric axes, J_XY = (I − I_X)β_J, J_XZ = (I − I_X)α_J) and the thesis
    (principal-axis trim coefficients of the tilted body, C_no = −C_Mθ β_J, C_mo = C_Mθ α_J,
    C_yo + iC_zo = −C_Nθ θ_J, then θ = θ_P + θ_J, Eq. 2-23) give the same trim.  The thesis
    deletes the O(ε η) rate terms ("R terms") that seed 001's C̄ never has, so the identity is
    exact for the stiffness and gyroscopic terms: compared with the damping and lift rates off
    (no C_A: the thesis has no drag deceleration)."""
    beta_J, alpha_J = R.principal_axis_angles()
    rates_off = {s.CA: 0, s.Cm_q: 0, s.Cm_p_beta: 0, s.Cm_alphadot: 0, s.CN_alpha: 0, s.pdot: 0}
    hc = (
        trim_derivation.trim_symbolic()
        .subs(
            {
                s.Jxy: (s.It - s.Ix) * beta_J,
                s.Jxz: (s.It - s.Ix) * alpha_J,
                s.Cm0: 0,
                s.Cn0: 0,
                s.y_cg: 0,
                s.z_cg: 0,
            }
        )
        .subs(rates_off)
    )
    eq = R.geometric_axis_equation()
    principal_trim = {
        s.Cn0: -s.Cm_alpha * beta_J,
        s.Cm0: s.Cm_alpha * alpha_J,
        s.CY0: 0,
        s.CZ0: 0,
        s.y_cg: 0,
        s.z_cg: 0,
    }
    thesis = (eq.C.subs(principal_trim) / eq.B).subs(rates_off)
    region = {
        s.Cm_alpha: -sp.Symbol("mCma", positive=True),
        s.It: s.Ix + sp.Symbol("dI", positive=True),
    }
    assert_symbolically_equal(hc.subs(region), thesis.subs(region))
    assert_equal_at_random_points(hc.subs(region), thesis.subs(region), seed=12)
    # and the reference values: zero at p = 0, θ_J as p → ∞ (X-2 (b))
    assert sp.simplify(hc.subs(s.p, 0)) == 0
    assert sp.simplify(sp.limit(hc.subs(region), s.p, sp.oo) - (beta_J + sp.I * alpha_J)) == 0
