"""Vehicle + ball in a circular race (thesis Ch. IV, App. A): the model and its reductions.

Part 1 checks the exact model of :mod:`symrv.symbolic.two_body` against its
definition (the nine Newton/Euler equations solved numerically), its limits
(``m_b = 0`` is the 6-DOF rigid body), conservation laws and the locked-ball
equivalence with one rigid body.  Part 2 compares each reduced equation of
:mod:`symrv.symbolic.ball_reductions` with the thesis's printed form
(tests/oracles/paper_forms_ball.py).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

import symrv
from symrv import trim
from symrv.numeric.models import fixed_ball_vehicle
from symrv.parameters import check_ball, parameter_values, parameter_vector
from symrv.symbolic import ball_reductions as BR
from symrv.symbolic import two_body as TB
from symrv.symbolic.aero import aero_loads
from symrv.symbolic.parameters import parameter_symbols, symbol_values
from symrv.symbolic.rigid_body import euler_residual, inertia_tensor, translation_residual
from symrv.symbolic.six_dof import six_dof
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.symbols import ratio_symbols
from tests.oracles import paper_forms_ball as PB
from tests.oracles.compare import (
    assert_equal_at_random_points,
    assert_symbolically_equal,
    random_points,
)

N_POINTS = 200


# ---------------------------------------------------------------------------
# helpers: seeded random physical points, compiled (cse) expressions
# ---------------------------------------------------------------------------
def _symbols() -> list[sp.Symbol]:
    tb = TB.two_body_equations()
    return [*tb.state, *tb.parameters]


def random_state_parameters(n: int = N_POINTS, seed: int = 0) -> dict[sp.Symbol, np.ndarray]:
    """Seeded random states and parameters with a positive-definite vehicle inertia.

    Angles, rates and coefficients in [-2, 2]; masses, radii and inertias of
    order one; speeds of order ten so that α = w/V, β = v/V are not small
    (the model is exact, nothing is linearised).
    """
    rng = np.random.default_rng(seed)
    vals = {sym: rng.uniform(-2.0, 2.0, n) for sym in _symbols()}
    vals[s.u] = rng.uniform(5.0, 15.0, n)
    for sym in (s.m, s.d, s.S, s.rho, s.rho_b):
        vals[sym] = rng.uniform(0.5, 2.0, n)
    vals[s.m_b] = rng.uniform(0.05, 1.0, n)
    vals[s.h_b] = rng.uniform(0.0, 2.0, n)
    for sym in (s.Ix, s.Iy, s.Iz):
        vals[sym] = rng.uniform(2.0, 4.0, n)
    for sym in (s.Jxy, s.Jxz, s.Jyz):
        vals[sym] = rng.uniform(-0.3, 0.3, n)
    return vals


@lru_cache(maxsize=16)
def _compiled(key: str):
    """lambdify(cse) of a named expression in (state, parameters)."""
    tb = TB.two_body_equations()
    inv = TB.two_body_invariants()
    exprs = {
        "rhs": tb.rhs,
        "rhs_vacuum": tb.rhs.subs(s.rho, 0),
        "P": inv.linear_momentum,
        "H": inv.angular_momentum,
        "T": sp.Matrix([inv.kinetic_energy]),
        "dP": inv.linear_momentum.jacobian(tb.state),
        "dH": inv.angular_momentum.jacobian(tb.state),
        "dT": sp.Matrix([inv.kinetic_energy]).jacobian(tb.state),
        "diss": sp.Matrix([inv.dissipation]),
    }
    return sp.lambdify(_symbols(), exprs[key], "numpy", cse=True)


def _eval(key: str, vals: dict, j: int) -> np.ndarray:
    args = [vals[sym][j] for sym in _symbols()]
    return np.array(_compiled(key)(*args), dtype=float)


def _linear_solve(system: TB.LinearSystem, vals: dict, n: int) -> np.ndarray:
    A, b = system.matrix, -system.offset  # residual = A x − b
    fA = sp.lambdify(_symbols(), A, "numpy", cse=True)
    fb = sp.lambdify(_symbols(), b, "numpy", cse=True)
    out = []
    for j in range(n):
        args = [vals[sym][j] for sym in _symbols()]
        out.append(np.linalg.solve(np.array(fA(*args), float), np.array(fb(*args), float).ravel()))
    return np.array(out)


# ---------------------------------------------------------------------------
# Part 1: the model
# ---------------------------------------------------------------------------
def test_api_state_parameters_and_ball_position():
    tb = TB.two_body_equations()
    assert tb.state == (s.u, s.v, s.w, s.p, s.q, s.r, s.phi_b, s.phidot_b)
    assert tb.parameters == (*parameter_symbols(), s.m_b, s.x_b, s.rho_b, s.h_b)
    assert tb.rhs.shape == (8, 1)
    assert tb.rhs[6] == s.phidot_b
    assert tb.ball_position == sp.Matrix(
        [s.x_b, s.rho_b * sp.cos(s.phi_b), s.rho_b * sp.sin(s.phi_b)]
    )
    assert tb.rhs.free_symbols <= set(tb.state) | set(tb.parameters)


def test_rhs_solves_the_newton_euler_system():
    """The explicit rhs equals the numerical solution of the nine equations (App. A-1..A-6)."""
    n = 60
    vals = random_state_parameters(n, seed=1)
    sol = _linear_solve(TB.two_body_system(), vals, n)
    for j in range(n):
        rhs = _eval("rhs", vals, j).ravel()
        got = np.r_[rhs[:6], rhs[7]]
        np.testing.assert_allclose(got, sol[j, :7], rtol=1e-11, atol=1e-11 * np.abs(sol[j]).max())


def test_massless_ball_is_the_six_dof_rigid_body_and_a_free_bead():
    """m_b = 0, h_b = 0: rows u..r are six_dof().rhs; φ̈ keeps the bead free of tangential force."""
    tb = TB.two_body_equations()
    rhs0 = tb.rhs.xreplace({s.h_b: 0}).xreplace({s.m_b: 0})
    sd = six_dof().rhs
    f = TB.ball_frame()
    omega = sp.Matrix([s.p, s.q, s.r])
    vel = sp.Matrix([s.u, s.v, s.w])
    a_v = sp.Matrix(sd[:3]) + omega.cross(vel)
    a_b = TB.ball_acceleration(a_v, omega, sp.Matrix(sd[3:6]), f)
    # massless bead: no tangential force, t·a_b = 0 (a_b is affine in φ̈ with slope ρ_b)
    phiddot = -(a_b.T * f.t)[0].xreplace({s.phiddot_b: 0}) / s.rho_b
    assert sp.simplify((a_b.T * f.t)[0].diff(s.phiddot_b) - s.rho_b) == 0
    syms = _symbols()
    got = sp.lambdify(syms, rhs0, "numpy", cse=True)
    ref = sp.lambdify(syms, sp.Matrix([*sd, s.phidot_b, phiddot]), "numpy", cse=True)
    vals = random_state_parameters(N_POINTS, seed=2)
    for j in range(N_POINTS):
        args = [vals[sym][j] for sym in syms]
        a = np.array(got(*args), float).ravel()
        b = np.array(ref(*args), float).ravel()
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * np.abs(b).max())


def _inertial_rate(key: str, vals: dict, j: int, vector: bool) -> np.ndarray:
    """d/dt of an invariant along the torque-free rhs (body derivative + ω ×)."""
    xdot = _eval("rhs_vacuum", vals, j).ravel()
    rate = _eval("d" + key, vals, j) @ xdot
    if vector:
        omega = np.array([vals[s.p][j], vals[s.q][j], vals[s.r][j]])
        rate = rate + np.cross(omega, _eval(key, vals, j).ravel())
    return np.atleast_1d(rate)


def test_torque_free_momenta_are_conserved_and_energy_dissipates():
    """ρ = 0 (no air): P and H about the system c.g. constant; dT/dt = −ρ_b h_b φ̇_b² (4-19)."""
    vals = random_state_parameters(N_POINTS, seed=3)
    for j in range(N_POINTS):
        for key in ("P", "H"):
            xdot = _eval("rhs_vacuum", vals, j)
            scale = np.abs(_eval(key, vals, j)).max() * (1 + np.abs(xdot).max())
            assert np.abs(_inertial_rate(key, vals, j, True)).max() <= 1e-12 * scale
        dT = _inertial_rate("T", vals, j, False)[0]
        diss = _eval("diss", vals, j).ravel()[0]
        scale = _eval("T", vals, j).ravel()[0] * (1 + np.abs(_eval("rhs_vacuum", vals, j)).max())
        assert abs(dT + diss) <= 1e-12 * scale
    # without race damping the energy is conserved too
    vals[s.h_b] = np.zeros(N_POINTS)
    for j in range(0, N_POINTS, 10):
        dT = _inertial_rate("T", vals, j, False)[0]
        assert abs(dT) <= 1e-12 * _eval("T", vals, j).ravel()[0] * 10


@lru_cache(maxsize=1)
def _combined_rigid_body_function():
    """Residual of one rigid body with the combined mass properties (docs/equations.md X-9).

    Mass m_t at the system c.g. r_c = (m_b/m_t) s; inertia about r_c =
    I + m_r(|s|² E − s sᵀ) (parallel axes with the reduced mass); the aerodynamic
    loads act on the vehicle (incidence of the vehicle c.g.) and their moment is
    transferred to r_c.
    """
    vel = sp.Matrix([s.u, s.v, s.w])
    omega = sp.Matrix([s.p, s.q, s.r])
    vd = sp.Matrix(sp.symbols("vd0:3"))
    wd = sp.Matrix(sp.symbols("wd0:3"))
    m_t = s.m + s.m_b
    m_r = s.m * s.m_b / m_t
    x, rho_b, phi = s.x_b, s.rho_b, s.phi_b
    sv = sp.Matrix([x, rho_b * sp.cos(phi), rho_b * sp.sin(phi)])
    r_c = s.m_b / m_t * sv
    inertia = inertia_tensor(
        s.Ix + m_r * rho_b**2,
        s.Iy + m_r * (x**2 + rho_b**2 * sp.sin(phi) ** 2),
        s.Iz + m_r * (x**2 + rho_b**2 * sp.cos(phi) ** 2),
        s.Jxy + m_r * x * rho_b * sp.cos(phi),
        s.Jxz + m_r * x * rho_b * sp.sin(phi),
        s.Jyz + m_r * rho_b**2 * sp.sin(phi) * sp.cos(phi),
    )
    V = sp.sqrt(vel.dot(vel))
    Vdot = vel.dot(vd) / V
    ad = (vd[2] * V - vel[2] * Vdot) / V**2
    bd = (vd[1] * V - vel[1] * Vdot) / V**2
    loads = aero_loads(vel[2] / V, vel[1] / V, s.p, s.q, s.r, ad, bd, V, tagged=False)
    v_c = vel + omega.cross(r_c)
    vd_c = vd + wd.cross(r_c)
    res = sp.Matrix(
        [
            *translation_residual(m_t, v_c, vd_c, omega, loads.force),
            *euler_residual(inertia, omega, wd, loads.moment - r_c.cross(loads.force)),
        ]
    )
    return sp.lambdify([*_symbols(), *vd, *wd], res, "numpy", cse=True)


def _combined_rigid_body_residual(vals: dict, j: int, accel: np.ndarray) -> np.ndarray:
    args = [vals[sym][j] for sym in _symbols()]
    return np.array(_combined_rigid_body_function()(*args, *accel), float).ravel()


def test_locked_ball_is_one_rigid_body_with_combined_mass_properties():
    """Ball held in the race (φ̇ = φ̈ = 0, tangential constraint force): the vehicle's
    accelerations are those of one rigid body with the combined mass, c.g. shift
    (m_b/m_t) s and products of inertia m_r x ρ e^{iφ}, m_r ρ² sin φ cos φ (X-9)."""
    n = 40
    vals = random_state_parameters(n, seed=4)
    vals[s.phidot_b] = np.zeros(n)
    sol = _linear_solve(TB.two_body_system(locked=True), vals, n)
    for j in range(n):
        res = _combined_rigid_body_residual(vals, j, sol[j, :6])
        assert np.abs(res).max() <= 1e-11 * (1 + np.abs(sol[j]).max())


# ---------------------------------------------------------------------------
# Part 2: the thesis's reduced equations (Ch. IV), derived vs printed
# ---------------------------------------------------------------------------
REDUCED = TB.mass_substitutions()


def _mr(expr):
    """Derived forms in m_r, m_t → the vehicle and ball masses."""
    return sp.sympify(expr).xreplace(REDUCED)


def relative_difference_large(derived, reference, n: int = N_POINTS, seed: int = 0) -> float:
    """Max relative difference at seeded random points (compare.random_points) for large
    rational expressions: compiled with common subexpressions and scaled by the larger
    magnitude (compare.max_relative_difference expands the expression term by term to
    build its scale, which is prohibitive for the Cramer's-rule trims)."""
    syms, values = random_points(
        sp.sympify(derived).free_symbols | sp.sympify(reference).free_symbols, n, seed
    )
    fd = sp.lambdify(syms, derived, "numpy", cse=True)
    fr = sp.lambdify(syms, reference, "numpy", cse=True)
    a = np.broadcast_to(np.asarray(fd(*values), dtype=complex), (n,))
    b = np.broadcast_to(np.asarray(fr(*values), dtype=complex), (n,))
    scale = np.maximum(np.maximum(np.abs(a), np.abs(b)), np.finfo(float).tiny)
    return float(np.max(np.abs(a - b) / scale))


def test_moments_body_axes_eqs_4_5_to_4_7_tangential_sign():
    """4-5..4-7: the derived M_0 = Iω̇ + ω×Iω + s×F_b has −xF_b^t cos φ, −xF_b^t sin φ.

    The printed 4-6/4-7 carry +xF_b^t (s × t = ρ e_x − x n: its y, z parts are
    −x cos φ, −x sin φ).  Errata: 4-6/4-7 tangential terms.
    """
    derived = BR.moment_equations().body
    for k in range(3):
        assert_symbolically_equal(derived[k], PB.thesis_moments_body(tangential_sign=-1)[k])
    printed = PB.thesis_moments_body(tangential_sign=+1)
    assert sp.expand(derived[1] - printed[1]) == sp.expand(-2 * s.x_b * s.Fb_t * sp.cos(s.phi_b))
    # 4-5 (roll) is as printed
    assert_symbolically_equal(derived[0], printed[0])


def test_moments_ball_frame_eqs_4_8_to_4_10_ocr_sign_is_right():
    """4-8..4-10: the OCR's M^n = … − xF_b^t is the derived one; the reading aid's
    "+xF_b^t" (obtained by rotating the printed 4-6/4-7) is not."""
    derived = BR.moment_equations().ball_frame
    ocr = PB.thesis_moments_ball_frame(tangential_sign=-1)
    for k in range(3):
        assert_symbolically_equal(derived[k], ocr[k])
    aid = PB.thesis_moments_ball_frame(tangential_sign=+1)
    assert sp.expand(derived[1] - aid[1]) == -2 * s.x_b * s.Fb_t


def test_moment_equations_hold_on_the_full_model():
    """The derived M_0 (4-5..4-7) evaluated on the full model's solution equals the
    aerodynamic moment, for the thesis's vehicle (principal axes, I_Y = I_Z)."""
    tb = TB.two_body_equations()
    n = 50
    vals = random_state_parameters(n, seed=20)
    vals[s.Iz] = vals[s.Iy]
    for sym in (s.Jxy, s.Jxz, s.Jyz):
        vals[sym] = np.zeros(n)
    f = TB.ball_frame()
    Fb = tb.ball_force
    comps = [(Fb.T * e)[0] for e in (sp.Matrix([1, 0, 0]), f.n, f.t)]
    M0 = BR.moment_equations().body.xreplace({s.It: s.Iy})
    rhs = tb.rhs
    M0 = M0.xreplace({s.Fb_x: comps[0], s.Fb_n: comps[1], s.Fb_t: comps[2]})
    M0 = M0.xreplace({s.pdot: rhs[3], s.qdot: rhs[4], s.rdot: rhs[5]})
    V = sp.sqrt(s.u**2 + s.v**2 + s.w**2)
    vd = sp.Matrix(rhs[:3])
    Vd = (s.u * vd[0] + s.v * vd[1] + s.w * vd[2]) / V
    ad = (vd[2] * V - s.w * Vd) / V**2
    bd = (vd[1] * V - s.v * Vd) / V**2
    M_aero = aero_loads(s.w / V, s.v / V, s.p, s.q, s.r, ad, bd, V, tagged=False).moment
    printed = PB.thesis_moments_body(tangential_sign=+1).xreplace({s.It: s.Iy})
    printed = printed.xreplace({s.Fb_x: comps[0], s.Fb_n: comps[1], s.Fb_t: comps[2]})
    printed = printed.xreplace({s.pdot: rhs[3], s.qdot: rhs[4], s.rdot: rhs[5]})
    fn = sp.lambdify(_symbols(), M0 - M_aero, "numpy", cse=True)
    fp = sp.lambdify(_symbols(), printed - M_aero, "numpy", cse=True)
    ref = sp.lambdify(_symbols(), M_aero, "numpy", cse=True)
    worst_printed = 0.0
    for j in range(n):
        args = [vals[sym][j] for sym in _symbols()]
        scale = 1 + np.abs(np.array(ref(*args), float)).max()
        assert np.abs(np.array(fn(*args), float)).max() <= 1e-11 * scale
        worst_printed = max(worst_printed, np.abs(np.array(fp(*args), float)).max() / scale)
    assert worst_printed > 1e-2  # the printed 4-6/4-7 do not hold on the model


def test_ball_force_components_eqs_4_11_to_4_13():
    """4-11..4-13 per reduced mass, with docs/equations.md's x(ṙ cos φ − q̇ sin φ) in 4-12."""
    derived = BR.ball_force().per_reduced_mass
    reference = PB.thesis_ball_force(printed_qdot_sign=False)
    for k in range(3):
        assert_symbolically_equal(derived[k], reference[k])
        assert_equal_at_random_points(derived[k], reference[k], seed=40 + k)
    printed = PB.thesis_ball_force(printed_qdot_sign=True)
    assert sp.simplify(derived[1] - printed[1] + 2 * s.x_b * s.qdot * sp.sin(s.phi_b)) == 0
    # and the total force is (m_b/m_t) F + m_r (...): "F_b/m = F/m_v + …"
    F = BR.ball_force().force
    assert_symbolically_equal(_mr(F[0]).diff(s.F_X), s.m_b / (s.m + s.m_b))


def test_G_Pb_eq_4_15():
    """4-15: the stationary ball's forcing of the principal-axis AoA equation."""
    derived = BR.ball_forcing().G_Pb
    assert_symbolically_equal(derived, PB.thesis_G_Pb())
    assert_equal_at_random_points(derived, PB.thesis_G_Pb(), seed=45)
    # the dropped q̇, ṙ terms are the ball's lateral inertia: −m_r(x² + ρ²…)ξ̈ …
    full = BR.ball_forcing().full
    assert s.qdot in full.free_symbols and s.pdot in full.free_symbols


@lru_cache(maxsize=2)
def _trim(drag: bool):
    return BR.stationary_ball_trim(drag)


def _theta_model(expr):
    return _mr(expr).xreplace({s.rho: 2 * s.qbar / s.V**2})


# random points for the trim: a statically stable system, I_A > I_x
_TRIM_REGION = {s.It: s.Ix + sp.Symbol("dI", positive=True)}


def test_stationary_trim_eqs_4_16_4_17_without_corrections():
    """4-16/4-17 with α_c = β_c = 0: A, B, C, D of 3-1 with δY = Y_M − m_b ρ cos φ/m_t,
    β_J + iα_J = m x ρ e^{iφ}/(I_A − I_x), I_A = I + m x², the system's C_Mθ (in p_cr, μ
    and in A, B), no "+β_J" (geometric axes) and no C_yo, C_zo (the axial c.g. shift
    transfers them into the trim moments: C_mo + (m_b/m_t) x C_zo/d)."""
    derived = _theta_model(_trim(False).theta0).xreplace({s.CY0: 0, s.CZ0: 0})
    theta0, _ = PB.thesis_stationary_trim(cm_shift="m_b")
    err = relative_difference_large(
        derived.xreplace(_TRIM_REGION), theta0.xreplace(_TRIM_REGION), seed=50
    )
    assert err <= 1e-10
    # literal readings that the derivation rejects
    for kwargs in ({"cm_shift": "reduced"}, {"principal_A": True}):
        other, _ = PB.thesis_stationary_trim(**kwargs)
        err = relative_difference_large(
            derived.xreplace(_TRIM_REGION), other.xreplace(_TRIM_REGION), n=50, seed=51
        )
        assert err > 1e-3, kwargs


def test_stationary_trim_axial_shift_transfers_the_force_asymmetry():
    """The system c.g. lies (m_b/m_t) x_b ahead of the vehicle's: C_yo, C_zo enter the trim
    moments as C_mo + (m_b/m_t) x_b C_zo/d, C_no − (m_b/m_t) x_b C_yo/d (not in 4-16)."""
    derived = _theta_model(_trim(False).theta0)
    k = s.m_b / (s.m + s.m_b)
    shifted = derived.xreplace({s.CY0: 0, s.CZ0: 0}).xreplace(
        {s.Cm0: s.Cm0 + k * s.x_b * s.CZ0 / s.d, s.Cn0: s.Cn0 - k * s.x_b * s.CY0 / s.d}
    )
    err = relative_difference_large(
        derived.xreplace(_TRIM_REGION), shifted.xreplace(_TRIM_REGION), seed=52
    )
    assert err <= 1e-10


def test_stationary_trim_corrections_alpha_c_beta_c():
    """4-16/4-17's β_c + iα_c is the first-order effect of the ball's lateral inertia
    (I_yz and I_Y ≠ I_Z, third G_Pb term); the OCR's α_c lacks the factor B."""
    derived = _theta_model(_trim(False).theta1).xreplace({s.CY0: 0, s.CZ0: 0})
    _, corr = PB.thesis_stationary_trim(cm_shift="m_b")
    err = relative_difference_large(
        derived.xreplace(_TRIM_REGION), corr.xreplace(_TRIM_REGION), seed=53
    )
    assert err <= 1e-10
    _, ocr = PB.thesis_stationary_trim(cm_shift="m_b", alpha_c_printed=True)
    err = relative_difference_large(
        derived.xreplace(_TRIM_REGION), ocr.xreplace(_TRIM_REGION), n=50, seed=54
    )
    assert err > 1e-3


def _ball_vehicle(k: float = 1.0):
    """RVRTV with resident asymmetries (no force asymmetries, principal axes)."""
    return symrv.load_vehicle("rvrtv").replace(
        z_cg=0.001 * k, y_cg=-0.0004 * k, aero__Cm0=0.0005 * k, aero__Cn0=-0.0002 * k
    )


@lru_cache(maxsize=1)
def _theta0_function_drag():
    th = _mr(_trim(True).theta0)
    syms = sorted(th.free_symbols, key=str)
    return syms, sp.lambdify(syms, th, "numpy")


@pytest.mark.parametrize("p", [5.0, 30.0, 36.0, 42.0, 80.0])
@pytest.mark.parametrize("phi", [0.3, 2.0, -2.5])
def test_fixed_ball_is_seed001_cg_offset_plus_product_of_inertia(p, phi):
    """X-9 (issue acceptance): the derived stationary-ball trim equals seed 001's trim
    (symrv.trim, Eqs. 3–5) of the vehicle with the c.g. shifted by −m_b ρ/m_t e^{iφ}
    (δY + iδZ), the products of inertia m x ρ e^{iφ} (β_J + iα_J = m x ρ e^{iφ}/(I_A − I_x)),
    I_A = I + m x², mass m_t and the system C_mα; relative difference ≤ 1e-10."""
    veh = _ball_vehicle()
    m_b, x_b, rho_b = 0.02 * veh.mass, -0.3, 0.12
    cond = symrv.FlightCondition(velocity=5000.0, density=0.0184, roll_rate=p)
    equiv = PB.x9_equivalent_vehicle(veh, m_b, x_b, rho_b, phi)
    tr = trim.trim_ratios(equiv, cond)
    ref = trim.trim_from_ratios(tr.lam, tr.mu, tr.ref_aero, tr.ref_inertia)
    vals = symbol_values(parameter_values(veh, cond.density))
    vals.update(
        {
            s.qbar: cond.dynamic_pressure,
            s.V: cond.velocity,
            s.p: p,
            s.It: veh.Iy,
            s.m_b: m_b,
            s.x_b: x_b,
            s.rho_b: rho_b,
            s.phi_b: phi,
        }
    )
    syms, fn = _theta0_function_drag()
    got = complex(fn(*[vals[x] for x in syms]))
    assert abs(got - ref) <= 1e-10 * abs(ref)
    # and the derived equivalent vehicle (numeric helper) gives the same trim
    w = fixed_ball_vehicle(veh, m_b, x_b, rho_b, phi, lateral_inertia=False)
    assert abs(trim.trim_angle(w, cond) - ref) <= 1e-10 * abs(ref)


def test_fixed_ball_vehicle_is_the_locked_two_body_system():
    """The numeric equivalent vehicle (exact combined inertia, transferred C_mα, C_nβ,
    C_m0, C_n0 and c.g. offset) in six_dof() gives the locked two-body accelerations at
    states where the vehicle and system c.g. have the same velocity (ω = 0) and without
    the α̇-damping terms (the two c.g.s' α̇ differ by ω̇ × r_c/V)."""
    sd = six_dof()
    f6 = sp.lambdify([*sd.state, *sd.parameters], sd.rhs, "numpy", cse=True)
    rng = np.random.default_rng(60)
    veh = _ball_vehicle(3.0).replace(
        Iz=2.7,
        Jxy=0.01,
        Jxz=-0.02,
        Jyz=0.005,
        aero__CY0=0.002,
        aero__CZ0=-0.001,
        aero__Cm_p_beta=0.1,
        aero__Cn_p_alpha=0.1,
        aero__Cl_p=-0.01,
        aero__Cl0=0.0001,
    )
    system = TB.two_body_system(locked=True)
    A, b = system.matrix, -system.offset
    fA = sp.lambdify(_symbols(), A, "numpy", cse=True)
    fb = sp.lambdify(_symbols(), b, "numpy", cse=True)
    for _ in range(20):
        m_b, x_b, rho_b, phi = 0.03 * veh.mass, rng.uniform(-1, 1), 0.15, rng.uniform(-3, 3)
        state = [rng.uniform(2000, 6000), *rng.uniform(-200, 200, 2), 0.0, 0.0, 0.0]
        rho = 0.02
        w = fixed_ball_vehicle(veh, m_b, x_b, rho_b, phi)
        xdot6 = np.array(f6(*state, *parameter_vector(w, rho)), float).ravel()
        theta = [*parameter_vector(veh, rho), m_b, x_b, rho_b, 0.0]
        args = [*state, phi, 0.0, *theta]
        sol = np.linalg.solve(np.array(fA(*args), float), np.array(fb(*args), float).ravel())
        r_c = m_b / (veh.mass + m_b) * np.array([x_b, rho_b * np.cos(phi), rho_b * np.sin(phi)])
        vdot_c = sol[:3] + np.cross(sol[3:6], r_c)
        np.testing.assert_allclose(
            xdot6, np.r_[vdot_c, sol[3:6]], rtol=1e-9, atol=1e-9 * np.abs(xdot6).max()
        )


def test_roll_with_stationary_mass_eq_4_18():
    """4-18: M^x = M_0^x − F^t ρ m_b/m_t = (I_x + ρ² m) ṗ − m x ρ p² (β sin φ − α cos φ)."""
    derived = BR.stationary_ball_roll().M_x
    assert_symbolically_equal(derived, PB.thesis_stationary_roll())


def test_race_friction_roll_torque_eqs_4_19_4_20():
    """4-19/4-20: the race friction is the only direct roll torque: I_x ṗ − M_0^x = ρ h φ̇;
    it holds exactly on the full model for the thesis's vehicle (no products of inertia)."""
    assert_symbolically_equal(BR.race_roll_torque(), PB.thesis_race_roll())
    tb = TB.two_body_equations()
    V = sp.sqrt(s.u**2 + s.v**2 + s.w**2)
    M_X = aero_loads(s.w / V, s.v / V, s.p, s.q, s.r, 0, 0, V, tagged=False).moment[0]
    resid = s.Ix * tb.rhs[3] - (s.Iy - s.Iz) * s.q * s.r - M_X - s.rho_b * s.h_b * s.phidot_b
    resid = resid.xreplace({s.Jxy: 0, s.Jxz: 0, s.Jyz: 0})
    fn = sp.lambdify(_symbols(), resid, "numpy", cse=True)
    vals = random_state_parameters(N_POINTS, seed=61)
    out = fn(*[vals[x] for x in _symbols()])
    assert np.abs(out).max() <= 1e-11 * (1 + np.abs(vals[s.h_b]).max())


def test_tangential_equation_eq_4_21_masses():
    """4-21: the derived tangential equation has h/m (reduced mass) and F/m_v where the
    printed form has h/m_b and F/m_t (App. A-10 takes the vehicle's acceleration as
    F/m_t; along t the vehicle is accelerated by F^t and pushed back by the race
    friction, its tangential acceleration is (F^t + hφ̇)/m_v).  Relative error O(m_b/m_v)."""
    derived = _mr(BR.tangential_equation())
    printed = PB.thesis_tangential()
    # the printed form with h/m_b → h/m_r and F/m_t → F/m is the derived one
    m_r = s.m * s.m_b / (s.m + s.m_b)
    F_t = -s.F_Y * sp.sin(s.phi_b) + s.F_Z * sp.cos(s.phi_b)
    fixed = (
        printed - s.h_b * s.phidot_b * (1 / m_r - 1 / s.m_b) - F_t * (1 / s.m - 1 / (s.m + s.m_b))
    )
    assert_symbolically_equal(derived, fixed)
    assert sp.simplify(derived - printed) != 0


def test_tangential_equation_holds_on_the_full_model_and_the_printed_one_does_not():
    """Evaluated on the full model's solution the derived 4-21 is exact (1e-12); the printed
    form misses by ≈ (m_b/m_v) × (its force and damping terms)."""
    tb = TB.two_body_equations()
    V = sp.sqrt(s.u**2 + s.v**2 + s.w**2)
    F = aero_loads(s.w / V, s.v / V, s.p, s.q, s.r, 0, 0, V, tagged=False).force
    on_model = {
        s.F_X: F[0],
        s.F_Y: F[1],
        s.F_Z: F[2],
        s.pdot: tb.rhs[3],
        s.qdot: tb.rhs[4],
        s.rdot: tb.rhs[5],
    }
    lhs = s.rho_b * tb.rhs[7]
    d = sp.lambdify(
        _symbols(), lhs - _mr(BR.tangential_equation()).xreplace(on_model), "numpy", cse=True
    )
    pr = sp.lambdify(_symbols(), lhs - PB.thesis_tangential().xreplace(on_model), "numpy", cse=True)
    sc = sp.lambdify(_symbols(), lhs, "numpy", cse=True)
    vals = random_state_parameters(N_POINTS, seed=62)
    args = [vals[x] for x in _symbols()]
    scale = 1 + np.abs(sc(*args))
    assert np.max(np.abs(d(*args)) / scale) <= 1e-11
    assert np.max(np.abs(pr(*args)) / scale) > 1e-2


def test_near_steady_ball_equation_eqs_4_22_4_23():
    """4-22/4-23: K = x p² − C_Nθ QS/m (vehicle mass, printed m_t), R_M's roll term
    ρ[δZ(C_Nθ β − C_yo) − δY(C_Nθ α − C_zo)]/I'_x (printed +C_yo, +C_zo), and the
    damping h(1/m + ρ²/I_x) (printed h/m_b: the reduced mass and the race-friction
    roll of 4-20 feeding back through ρṗ)."""
    b = BR.near_steady_ball_equation()
    mt = {s.m: s.m + s.m_b}  # the printed forms use m_t where the derivation has m (m_v)
    assert_symbolically_equal(b.K.xreplace(mt), PB.thesis_K())
    assert_symbolically_equal(b.R_22.xreplace(mt), PB.thesis_R_22())
    roll_part = sp.expand(b.R_M - b.R_22)  # ρ ṗ with ṗ = M_X/I_x (4-20, 2-10)
    assert_symbolically_equal(b.R_22.xreplace(mt) + roll_part, PB.thesis_R_M(printed_signs=False))
    assert sp.expand(b.R_22.xreplace(mt) + roll_part - PB.thesis_R_M(printed_signs=True)) != 0
    assert_symbolically_equal(
        _mr(b.damping), s.h_b * ((s.m + s.m_b) / (s.m * s.m_b) + s.rho_b**2 / s.Ix)
    )


def test_H_and_theta_T_eqs_4_25_4_26():
    """θ = θ_T + H(C − iD)e^{iφ}: H = −(m_b ρ C_xo/(m_t C_Mθ d) + λ² m x ρ/(I_A − I_x))/(C²+D²)
    with C_Mθ the system's (the printed H has the reduced mass m in the first term), and
    θ_T = (A_1 + iB_1)/(C + iD) with the resident asymmetries (C_yo = C_zo = 0)."""
    form = BR.ball_trim_form()
    lam, mu = ratio_symbols()["lam"], ratio_symbols()["mu"]
    assert_symbolically_equal(form.H, PB.thesis_H(lam, mu, cm_shift="m_b"))
    assert sp.simplify(form.H - PB.thesis_H(lam, mu, cm_shift="reduced")) != 0
    theta_T = form.theta_T.xreplace({s.CY0: 0, s.CZ0: 0})
    assert_symbolically_equal(theta_T, PB.thesis_theta_T(lam, mu))
    # μ is the thesis's (Eq. 3-1) with the system's C_Mθ, I_A and m_t: μ/p_cr rational
    assert_symbolically_equal(form.mu / form.p_cr, PB.thesis_mu_over_pcr())
    assert_symbolically_equal(form.p_cr**2, PB.thesis_p_cr_squared())
    assert_symbolically_equal(form.I_A, PB.inertia_IA())
    assert_symbolically_equal(form.C_Mtheta, PB.system_pitch_stiffness())


def test_ratio_form_reproduces_the_stationary_trim():
    """θ_T + H (C − iD) e^{iφ} with λ = p/p_cr, μ of ball_trim_form equals the derived θ₀."""
    form = BR.ball_trim_form()
    lam, mu = ratio_symbols()["lam"], ratio_symbols()["mu"]
    C, D = 1 - lam**2, mu * lam
    ratio = form.theta_T + form.H * (C - sp.I * D) * sp.exp(sp.I * s.phi_b)
    pos = {s.p: sp.Symbol("p_pos", positive=True)}
    ratio = ratio.xreplace({lam: s.p / form.p_cr, mu: form.mu}).xreplace(pos)
    derived = _theta_model(_trim(False).theta0).xreplace(pos)
    region = {s.Cm_alpha: -sp.Symbol("mCma", positive=True), **_TRIM_REGION, s.x_b: -s.d}
    err = relative_difference_large(derived.xreplace(region), ratio.xreplace(region), seed=70)
    assert err <= 1e-10


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"m_b": 40.0, "rho_b": 0.1}, "lighter than the vehicle"),
        ({"m_b": 0.3, "rho_b": 0.3, "body_radius": 0.19}, "outside the body"),
        ({"m_b": 0.3, "rho_b": 0.1, "h_b": -1.0}, "damping"),
        ({"m_b": -0.3, "rho_b": 0.1}, "mass must be > 0"),
        ({"m_b": 0.3, "rho_b": 0.0}, "radius must be > 0"),
        ({"m_b": float("nan"), "rho_b": 0.1}, "finite"),
    ],
)
def test_bad_ball_parameters_raise(kwargs, match):
    veh = symrv.load_vehicle("rvrtv")
    with pytest.raises(ValueError, match=match):
        check_ball(veh, **kwargs)
    if "h_b" not in kwargs:
        with pytest.raises(ValueError, match=match):
            fixed_ball_vehicle(
                veh,
                kwargs["m_b"],
                -0.3,
                kwargs["rho_b"],
                0.0,
                body_radius=kwargs.get("body_radius"),
            )
