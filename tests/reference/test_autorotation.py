"""Brunk 1963 (seed 003): large-angle autorotation theory, derived vs printed vs integrated.

References: the report's printed/reconstructed forms (tests/oracles/paper_forms_brunk.py,
docs/equations.md BR-EQ-0..9), its surviving numbers (Tables III-V, §VI), the vehicle
files, and independent numerical paths (scipy root finding, CasADi AD Jacobian,
quadrature, the 6-DOF integration).
"""

from __future__ import annotations

import math

import casadi
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad, solve_ivp
from scipy.optimize import fsolve

from symrv import atmosphere
from symrv import autorotation as A
from symrv.autorotation import motion as AM
from symrv.autorotation import steady as AS
from symrv.config import load_vehicle_data
from symrv.numeric.bridge import to_casadi
from symrv.symbolic import fixed_plane as F
from symrv.symbolic import strip_theory as T
from tests.oracles import brunk_cases as BC
from tests.oracles import paper_forms_brunk as P

FP = F.FP
FT = P.FT


# --------------------------------------------------------------------------- fixtures
def _booster():
    data = load_vehicle_data("brunk_booster")
    return data, data.vehicle


def _random_points(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield {
            FP.It: rng.uniform(0.5, 2.0),
            FP.Ix: rng.uniform(0.01, 0.3),
            FP.K: rng.uniform(0.1, 3),
            FP.L: rng.uniform(1e-3, 0.05),
            FP.CM: rng.uniform(-1, 1),
            FP.CMp: rng.uniform(2, 20) * rng.choice([-1, 1]),
            FP.Cnr: -rng.uniform(2, 60),
            FP.CMq: -rng.uniform(2, 60),
            FP.CMpr: rng.uniform(-20, 5),
            FP.CMzo: rng.uniform(-1, 1),
            FP.p: rng.uniform(-100, 100),
            FP.theta: rng.uniform(-1.2, 1.2),
            FP.psidot: rng.uniform(-30, 30),
            FP.r: rng.uniform(-30, 30),
        }


def _close(a: sp.Expr, b: sp.Expr, n: int = 200, seed: int = 3, rtol: float = 1e-10) -> bool:
    fa = sp.lambdify(list(FP.__dict__.values()), a, "math")
    fb = sp.lambdify(list(FP.__dict__.values()), b, "math")
    for pt in _random_points(n, seed):
        args = [pt.get(s, 0.37) for s in FP.__dict__.values()]
        args = [
            math.cos(pt[FP.theta]) if s is FP.c else math.sin(pt[FP.theta]) if s is FP.s else v
            for s, v in zip(FP.__dict__.values(), args, strict=True)
        ]
        x, y = complex(fa(*args)), complex(fb(*args))
        if abs(x - y) > rtol * max(1.0, abs(x), abs(y)):
            return False
    return True


# --------------------------------------------------------------------------- equations
def test_fixed_plane_euler_equations_match_steady_coning_dynamics_br_eq0():
    """BR-EQ-0: the derived pitch equation is I θ̈ + I ψ̇² sin θ cos θ ± I_x p ψ̇ cos θ = M_y;
    symrv's p = φ̇ − ψ̇ sin θ carries +I_x p ψ̇ cos θ (docs/equations.md's p the opposite sign)."""
    eq = F.two_moment_equations()
    qdot = eq.rhs[1] - eq.moments[0]  # inertial part of q̇
    derived = FP.It * (-qdot.subs(FP.r, FP.psidot * sp.cos(FP.theta)))
    typed = P.br_eq0_elevation().subs({sp.Symbol("qdot"): 0, sp.Symbol("M_theta"): 0})
    # same equation with p → −p (sign of the axial spin) and the moments moved across
    assert _close(derived, typed.subs(FP.p, -FP.p))
    assert not _close(derived, typed)


def test_roll_angle_drops_out_only_for_axisymmetric_bodies():
    """App. III: the two-moment theory needs I_y = I_z; otherwise the fixed-plane equations
    depend on the roll angle φ, with a φ-derivative proportional to I_y − I_z."""
    t = FP.t
    phi = sp.Function("phi", real=True)(t)
    sym = F.euler_fixed_plane(True)
    gen = F.euler_fixed_plane(False)
    assert not any(e.has(phi) for e in sym)
    dphi = gen.diff(phi)
    assert all(sp.simplify(e.subs(FP.Iz, FP.Iy)) == 0 for e in dphi)
    assert any(sp.simplify(e) != 0 for e in dphi)
    assert sp.simplify(gen.subs({FP.Iy: FP.It, FP.Iz: FP.It}) - sym) == sp.zeros(3, 1)


def test_sin_alpha_is_cos_theta_in_vertical_descent():
    """α = π/2 + θ (docs/equations.md §4.1): the derived sin α of the descent velocity is cos θ."""
    assert sp.simplify(F.two_moment_equations().sin_alpha - sp.cos(FP.theta)) == 0


# --------------------------------------------------------------------------- steady states
def test_magnus_yaw_rate_eq1_is_the_azimuth_rate():
    """Eq. 1 derived: ψ̇_ss = (C_Mpπ/2/C_nr) p exactly (the OCR form, no minus sign), and the
    fixed-plane r_ss = ψ̇_ss cos θ_ss -- the printed r_ss carries no cos θ (erratum E1)."""
    ss = F.steady_state_magnus()
    assert sp.simplify(ss.psidot - P.eq1_yaw_rate(+1)) == 0
    assert sp.simplify(ss.psidot - P.eq1_yaw_rate(-1)) != 0
    assert sp.simplify(ss.r - P.eq1_yaw_rate(+1) * FP.c) == 0


def test_magnus_attitude_eq2():
    """Eq. 2: the derived sin θ_ss equals the 'before Eq. 1' form at 200 random points, and the
    rebuilt closed form only without its cos θ factor (erratum E2)."""
    ss = F.steady_state_magnus()
    before = P.eq2_before_eq1().subs(FP.psidot, ss.psidot)
    assert _close(ss.sin_theta, before)
    rebuilt = P.eq2_attitude()
    assert _close(ss.sin_theta, rebuilt.subs(sp.cos(FP.theta), 1).subs(FP.psidot, ss.psidot))
    assert not _close(ss.sin_theta, rebuilt.subs(FP.psidot, ss.psidot))


def test_all_coefficients_sin_alpha_law_gives_the_printed_eq1_eq2_eq2a():
    """With every coefficient ∝ sin α (the 'all' law) the derived forms are the printed Eq. 1
    (r_ss = (C_Mpπ/2/C_nr) p, no cos θ), Eq. 3, the rebuilt Eq. 2 (with its cos θ; for
    C_Mpr = 0) and docs/equations.md's tan θ = −C_nr/C_Mpπ/2 for p = −ψ̇ sin θ; but then sin θ_ss
    never exceeds 1, so the report's remark 'Eq. 6 is equivalent to sin θ ≤ 1' holds only for
    the default law (only C_Mπ/2, C_Mpπ/2 ∝ sin α): evidence for that default (erratum E1)."""
    ss = F.steady_state_magnus("all")
    assert sp.simplify(ss.r - P.eq1_yaw_rate(+1)) == 0
    assert sp.simplify(F.steady_state_flap("all").r - P.eq3_yaw_rate()) == 0
    rebuilt = P.eq2_attitude().subs(FP.psidot, ss.psidot).subs(sp.cos(FP.theta), FP.c)
    assert sp.simplify((ss.sin_theta - rebuilt).subs(FP.CMpr, 0)) == 0
    assert sp.simplify(ss.sin_theta - rebuilt) != 0
    al = F.steady_state_aligned("all")
    assert sp.simplify(al.sin_theta / FP.c + FP.Cnr / FP.CMp) == 0
    body, aero, _, rho, V, p = BC.cone_case(1)
    weak = aero.replace(CMp_pi2=1.0)  # violates Eq. 6: |C_Mpπ/2| < |C_nr| I_x/I
    assert not A.steady_state(body, weak, rho, V, p)
    assert A.steady_state(body, weak.replace(alpha_law="all"), rho, V, p)
    spin = aero.replace(CMp_pi2=60.0, CM_pi2=0.1)
    for law, relation in (("magnus", math.sin), ("all", math.tan)):
        st = A.steady_state(body, spin.replace(alpha_law=law), rho, V, None)
        assert st.kind == "aligned"
        assert relation(st.theta) == pytest.approx(-spin.Cnr / spin.CMp_pi2, rel=1e-9)


def test_magnus_attitude_stated_sign_relations_br_t():
    """§V.A statements: C_Mπ/2 > 0 raises θ; C_nr < 0 with C_Mpπ/2 < 0 lowers α; C_Mpr < 0
    raises the effective I_x/I; p enters as p²; C_Mπ/2 = 0 makes θ independent of p,
    ∝ C_nr and ∝ 1/C_Mpπ/2; a large negative Magnus moment gives nose-down with C_Mπ/2 > 0."""
    s = F.steady_state_magnus().sin_theta
    assert sp.simplify(s.diff(FP.CM) - FP.K * FP.Cnr**2 / (FP.CMp**2 * FP.p**2)) == 0
    num = {FP.It: 1, FP.Ix: 0.1, FP.K: 1.0, FP.L: 0.01, FP.CMpr: 0, FP.CM: 0, FP.p: 5, FP.Cnr: -14}
    assert float(s.subs({**num, FP.CMp: -8})) < 0 < float(s.subs({**num, FP.CMp: 8}))
    assert sp.simplify(s.diff(FP.CMpr) * FP.CMp / FP.Cnr) == FP.K * FP.L**2
    assert sp.simplify(s - s.subs(FP.p, -FP.p)) == 0
    s0 = s.subs(FP.CM, 0)
    assert s0.diff(FP.p) == 0
    assert sp.simplify(s0 / FP.Cnr * FP.CMp).free_symbols.isdisjoint({FP.Cnr, FP.CMp})
    big = {**num, FP.CM: 0.5, FP.CMp: -1e4}
    assert float(s.subs(big)) < 0


def test_flap_spin_eqs_3_4_5():
    """Eq. 3 exactly; Eq. 4 with the derived factor (1 − I_x/I + KL² C_Mpr), which is the printed
    (1 − I_x/I) for C_Mpr = 0 (erratum E3); the combined form is V-independent (K, L only as KL²);
    Eq. 5 is its flat-spin limit (relative error O(θ²))."""
    ss = F.steady_state_flap()
    assert sp.simplify(ss.r - P.eq3_yaw_rate()) == 0
    assert sp.simplify(ss.sin_theta.subs(FP.CMpr, 0) - P.eq4_attitude()) == 0
    rel = ss.relation.subs(FP.CMpr, 0)
    rhs = P.eq4_velocity_free()
    s, c = FP.s, FP.c
    solved = sp.solve(rel, s)[0]
    assert sp.simplify(solved / c**2 - rhs) == 0
    mu = sp.Symbol("mu", positive=True)
    assert sp.simplify(ss.relation.subs(FP.K, mu / FP.L**2)).free_symbols.isdisjoint({FP.L})
    # Eq. 5: flat-spin limit of the derived flap steady state (booster at sea level).
    data, b = _booster()
    e = data.extra
    rho = atmosphere.density(0.0)
    V = e["descent_velocity_sl_fps"] * FT
    f5 = sp.lambdify([FP.K, FP.CM, FP.r, FP.Ix, FP.It], P.eq5_flat_spin())
    for CM in (0.02, 0.2, 1.0, 4.45):
        aero = A.LargeAngleMoments(Cnr=e["Cnr_sub"], CMq=e["CMq_sub"], CM_pi2=CM, CMzo=-3.02)
        ss = A.steady_state(b, aero, rho, V, None)
        flat = f5(ss.K, CM, ss.r, b.Ix, b.Iy)
        assert math.tan(ss.theta) == pytest.approx(flat, rel=2 * ss.theta**2 + 1e-12)
        assert abs(math.tan(ss.theta) / flat - 1) > 0.1 * ss.theta**2


def test_special_case_p_equals_minus_psidot_sin_theta():
    """§V.A: p = −ψ̇ sin θ gives the printed C_Mpπ/2 sin θ = −C_nr, so (C_nr < 0) sin θ > 0 needs
    C_Mpπ/2 > 0; the pitch equation needs C_Mπ/2 of the sign of sin θ for ψ̇² > 0."""
    ss = F.steady_state_aligned()
    assert sp.simplify(P.eq2a_special_case().subs(sp.sin(FP.theta), ss.sin_theta)) == 0
    w2 = ss.psidot**2
    pt = {FP.It: 1, FP.Ix: 0.1, FP.K: 1, FP.L: 0.01, FP.CMpr: 0, FP.Cnr: -14, FP.CMp: 20}
    assert float(w2.subs({**pt, FP.CM: 1})) > 0
    assert float((ss.psidot**2).subs({**pt, FP.CM: -1})) < 0


def test_closed_forms_solve_the_two_moment_equations_numerically():
    """Independent path: scipy root finding on the CasADi-compiled two-moment right-hand side
    recovers the closed-form Magnus and flap steady states (1e-10)."""
    body, aero, _, rho, V, p = BC.cone_case(1)
    f = _rhs_function(body, aero, rho, V, p)
    ss = A.steady_state(body, aero, rho, V, p)
    sol = fsolve(
        lambda z: np.array(f([z[0], 0.0, z[1]])).ravel()[1:],
        [ss.theta * 0.9, ss.r * 1.05],
        xtol=1e-14,
    )
    assert sol[0] == pytest.approx(ss.theta, rel=1e-10)
    assert sol[1] == pytest.approx(ss.r, rel=1e-10)
    data, b = _booster()
    e = data.extra
    fl = A.LargeAngleMoments(
        Cnr=e["Cnr_sub"], CMq=e["CMq_sub"], CM_pi2=e["CM_pi2_flap"], CMzo=e["CMzo_flap_sub"]
    )
    rho0 = atmosphere.density(0.0)
    Vb = e["descent_velocity_sl_fps"] * FT
    fs = A.steady_state(b, fl, rho0, Vb, None)
    g = _rhs_function(b, fl, rho0, Vb, fs.p)
    assert np.max(np.abs(np.array(g([fs.theta, 0.0, fs.r])).ravel())) < 1e-12


def _rhs_function(body, aero, rho, V, p, law="magnus"):
    eq = F.two_moment_equations(law)
    vals = dict(
        zip([getattr(FP, n) for n in AS._PARAMS], AS._args(body, aero, rho, V), strict=True)
    )
    vals[FP.p] = p
    rhs = eq.rhs.subs(vals)
    f = to_casadi({"f": rhs}, {"x": list(eq.state)}, "two_moment")
    x = casadi.SX.sym("x", 3)
    return casadi.Function("f", [x], [f(x)])


# --------------------------------------------------------------------------- stability
@pytest.mark.parametrize("law", ["magnus", "all"])
@pytest.mark.parametrize("case", [1, 3])
def test_cubic_roots_equal_numerical_jacobian_eigenvalues(case, law):
    """§V.B: roots of the derived cubic = eigenvalues of the CasADi (AD) Jacobian of the
    two-moment equations at the steady spin, to 1e-9 relative (both sin α laws)."""
    body, aero, _, rho, V, p = BC.cone_case(case)
    aero = aero.replace(alpha_law=law)
    ss = A.steady_state(body, aero, rho, V, p)
    st = A.stability(body, aero, ss)
    f = _rhs_function(body, aero, rho, V, p, law)
    x = casadi.SX.sym("x", 3)
    J = casadi.Function("J", [x], [casadi.jacobian(f(x), x)])
    eig = np.linalg.eigvals(np.array(J([ss.theta, 0.0, ss.r])))
    eig = AS._sorted_roots(eig)
    assert np.max(np.abs(eig - st.roots)) < 1e-9 * np.max(np.abs(eig))
    assert np.allclose(np.array(J([ss.theta, 0.0, ss.r])), st.A, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("law", ["magnus", "all"])
@pytest.mark.parametrize("case", [1, 3])
def test_approximate_roots_eqs_7_8_within_3_percent(case, law):
    """Eqs. 7-8 (derived by first-order perturbation, equal to the printed forms) are within 3 %
    of the exact roots for the report's Table V cases; case 1 (default law): λ₁ off by
    ≈ sin²θ_ss = 2 %."""
    l1, l2 = F.approximate_roots(law)
    assert sp.simplify(l1 - P.eq7_real_root()) == 0
    assert sp.simplify(l2 - P.eq8_pitch_roots()[0]) == 0
    body, aero, _, rho, V, p = BC.cone_case(case)
    aero = aero.replace(alpha_law=law)
    ss = A.steady_state(body, aero, rho, V, p)
    st = A.stability(body, aero, ss)
    err = np.abs(st.approximate - st.roots) / np.abs(st.roots)
    assert np.all(err < 0.03), err
    if law == "magnus":
        assert err[0] == pytest.approx(math.sin(ss.theta) ** 2, rel=0.05)


def test_table_v_root_values_and_structure():
    """Table V: case 1 exact Im λ₂,₃ = 27.0 (ours ≈ ψ̇_ss = 26.94; 0.5 %: printed 3 figures),
    Re λ₂,₃ ≈ λ₁/2 when C_Mq = C_nr, Im λ₂,₃ ≈ r_ss (1.1 %: r_ss = ψ̇ cos θ), approximations
    −0.0840/−0.0420 within 2 % (the 1963 atmosphere); case 3 (FIT: its C_nr, C_Mq and
    C_Mpπ/2 are inferred from the approximation column and r_ss, BC.FITTED_INPUTS; the exact
    roots derived from them are the check) exact −0.2935, −0.1468 ± 51.00i within 0.3 %."""
    e = load_vehicle_data("brunk_cone_cylinder").extra
    body, aero, _, rho, V, p = BC.cone_case(1)
    ss = A.steady_state(body, aero, rho, V, p)
    st = A.stability(body, aero, ss)
    assert st.roots[1].imag == pytest.approx(e["table_V_lambda23_im_exact_1"], rel=5e-3)
    assert st.roots[1].real == pytest.approx(st.roots[0].real / 2, rel=0.05)
    assert st.roots[1].imag == pytest.approx(abs(ss.r), rel=0.011)
    assert st.approximate[0].real == pytest.approx(e["table_V_lambda1_1"], rel=0.02)
    assert st.approximate[1].real == pytest.approx(e["table_V_lambda23_re_1"], rel=0.02)
    assert abs(ss.r) == pytest.approx(e["table_V_lambda23_im_approx_1"], rel=3e-3)
    body, aero, _, rho, V, p = BC.cone_case(3)
    ss = A.steady_state(body, aero, rho, V, p)
    st = A.stability(body, aero, ss)
    assert st.roots[0].real == pytest.approx(e["table_V_lambda1_exact_3"], rel=3e-3)
    assert st.roots[1].real == pytest.approx(e["table_V_lambda23_re_exact_3"], rel=3e-3)
    assert st.roots[1].imag == pytest.approx(e["table_V_lambda23_im_exact_3"], rel=3e-3)
    assert st.stable and st.static_stable and st.dynamic_stable


def test_fitted_inputs_are_in_the_vehicle_files():
    """The FIT labels name [extra] keys that exist, so that they cannot go stale."""
    for vehicle, key in BC.FITTED_INPUTS:
        assert key in load_vehicle_data(vehicle).extra, (vehicle, key)


def test_routh_verdicts_agree_with_roots():
    """Routh/Hurwitz of the derived cubic (static c3 > 0, dynamic c1 > 0 and c1c2 − c3 > 0) agree
    with the signs of the exact roots over 200 seeded random Magnus spins."""
    body, aero, _, rho, V, _ = BC.cone_case(1)
    rng = np.random.default_rng(11)
    n_unstable = 0
    for _ in range(200):
        a = aero.replace(
            CM_pi2=rng.uniform(-3, 3),
            CMp_pi2=rng.uniform(-40, 40),
            Cnr=rng.uniform(-60, 20),
            CMq=rng.uniform(-60, 20),
            CMpr=rng.uniform(-200, 200),
        )
        ss = A.steady_state(body, a, rho, V, rng.uniform(-150, 150))
        if not ss:
            continue
        st = A.stability(body, a, ss)
        assert st.stable == bool(np.all(st.roots.real < 0))
        assert st.stable == (st.static_stable and st.dynamic_stable)
        n_unstable += not st.stable
    assert n_unstable > 10
    crit = A.routh_criteria()
    c = F.characteristic_cubic()
    assert any(sp.expand(k - (c[1] * c[2] - c[3])) == 0 for k in crit)


def test_static_condition_eq6():
    """Eq. 6: at the Magnus steady state with C_Mπ/2 = 0 the derived static term is
    c3 = −KL C_nr ψ̇² cos²θ = −KL C_nr p²(C_Mpπ/2² − C_nr² J²)/C_nr², so c3 > 0 ⇔ C_nr < 0 and
    |C_Mpπ/2| > |C_nr| J, which is |sin θ_ss| < 1 (the report's remark)."""
    c3_theta, c3_coeff = F.magnus_static_condition()
    ss = F.steady_state_magnus()
    s0 = ss.sin_theta.subs(FP.CM, 0)
    target = -FP.K * FP.L * FP.Cnr * FP.psidot**2 * (1 - s0**2)
    assert sp.simplify(c3_theta.subs(sp.sin(FP.theta), s0) - target) == 0
    Jx = P.J()
    typed = -FP.K * FP.L * FP.Cnr * FP.p**2 * (FP.CMp**2 - FP.Cnr**2 * Jx**2) / FP.Cnr**2
    assert sp.simplify(c3_coeff - typed) == 0
    rng = np.random.default_rng(2)
    f = sp.lambdify([FP.K, FP.L, FP.Cnr, FP.p, FP.CMp, FP.Ix, FP.It, FP.CMpr], c3_coeff)
    g = sp.lambdify([FP.Cnr, FP.CMp, FP.Ix, FP.It, FP.K, FP.L, FP.CMpr], s0.subs(FP.p, 1))
    for _ in range(200):
        K, L = rng.uniform(0.1, 2), rng.uniform(1e-3, 0.05)
        Cnr, CMp = rng.uniform(-30, 10), rng.uniform(-5, 5)
        Ix, It, CMpr = rng.uniform(0.05, 0.5), 1.0, rng.uniform(-20, 5)
        Jv = Ix / It - K * L**2 * CMpr
        exists = abs(g(Cnr, CMp, Ix, It, K, L, CMpr)) < 1
        if exists:
            assert (f(K, L, Cnr, 3.0, CMp, Ix, It, CMpr) > 0) == (Cnr < 0)
        assert P.eq6_static(CMp, Cnr, Jv) == (Cnr < 0 and exists)


# --------------------------------------------------------------------------- surviving numbers
def test_booster_descent_velocities_228_and_313_fps():
    """§VI.B/C: V = (2W/ρ S_p C_DC)^½ with S_p = l d, C_DC = 1.15: 228 ft/s at sea level and
    313 ft/s at 20,000 ft to the printed figure (±0.5 ft/s); typed BR-EQ-9 agrees to 1e-12."""
    data, b = _booster()
    e, g = data.extra, data.geometry
    Sp = g["length"] * b.d
    for h_ft, printed in (
        (0.0, e["descent_velocity_sl_fps"]),
        (e["descent_altitude_ft"], e["descent_velocity_fps"]),
    ):
        rho = atmosphere.density(h_ft * FT)
        V = A.descent_velocity(b.mass, rho, Sp, e["C_DC"])
        assert abs(V / FT - printed) < 0.5
        assert V == pytest.approx(
            P.descent_velocity(b.mass * 9.80665, rho, Sp, e["C_DC"]), rel=1e-12
        )


def test_fit_booster_magnus_rate_3_15_at_20000_ft():
    """FIT, not a check (BC.FITTED_INPUTS): §VI.C / Table VI: ψ̇_ss = (C_Mpπ/2/C_nr) p =
    3.15 rad/s at 20,000 ft, V = 313 ft/s, pd/2V = 0.3 with C_nr = −14.1 needs
    C_Mpπ/2 ∈ [7.792, 7.817); the vehicle file's 7.796 (assumed, a Table II fragment, picked
    so that 3.15 comes out) gives 3.15, with Table VI's sign (r₀ = −3.15)."""
    assert ("brunk_booster", "CMp_pi2_sub") in BC.FITTED_INPUTS
    data, b = _booster()
    e = data.extra
    V = e["descent_velocity_fps"] * FT
    rho = atmosphere.density(e["descent_altitude_ft"] * FT)
    p = e["surface_speed_ratio_max"] * 2 * V / b.d
    aero = BC.booster_aero(e, "magnus")
    ss = A.steady_state(b, aero, rho, V, p)
    assert round(abs(ss.psidot), 2) == e["descent_rss_printed"]
    assert ss.psidot < 0
    lo, hi = (3.145 * 14.1 / p, 3.155 * 14.1 / p)
    assert lo <= e["CMp_pi2_sub"] < hi


def test_booster_flap_rate_3_4_at_reentry():
    """§VI.D: the theoretical steady yaw rate at the start of the 30° re-entry (6910 ft/s,
    191,000 ft) with C_Mzo = 0.2, C_nr = −25.0 is 'about 3.4 rad/s' (Eq. 3: 3.350)."""
    data, b = _booster()
    e = data.extra
    V = e["reentry_velocity_fps"] * FT
    rho = atmosphere.density(e["reentry_altitude_ft"] * FT)
    aero = BC.reentry_spin(e)
    assert (aero.CMzo, aero.Cnr) == (0.2, -25.0)
    ss = A.steady_state(b, aero, rho, V, None)
    assert round(ss.r, 1) == e["reentry_rss_printed"]
    assert ss.r == pytest.approx(2 * V / b.d * 0.2 / 25.0, rel=1e-12)


def _table3(body, aero_m, aero_f, rho, V, s_hat=0.3):
    """Magnus spin at pd/2V = s_hat and the flap spin with the same yawing moment at 90°."""
    p = s_hat * 2 * V / body.d
    m = A.steady_state(body, aero_m, rho, V, p)
    f = A.steady_state(body, aero_f.replace(CMzo=-aero_m.CMp_pi2 * s_hat), rho, V, None)
    return m, f


def test_table_iii_attitude_ordering():
    """Table III: the large body autorotates more nose-up than the small one for both types and
    the flap spins are flatter (9.5/0.7 and 20.0/4.9 deg); the flap attitudes scale with
    ρSd³/I (Eq. 4), 4.9/0.7 = 7.0 (0.7 printed to one figure: 6.5 … 7.5)."""
    data, b = _booster()
    e = data.extra
    rho = atmosphere.density(0.0)
    small = BC.small_body(b, e)
    assert small.Ix == pytest.approx(0.1 * small.Iy, rel=1e-12)
    Sp = lambda body: e["fineness_ratio"] * body.d**2  # noqa: E731
    am = BC.booster_aero(e, "magnus")
    af = A.LargeAngleMoments(Cnr=e["Cnr_sub"], CMq=e["CMq_sub"], CM_pi2=e["CM_pi2_sub"])
    res = {}
    for name, body in (("large", b), ("small", small)):
        V = A.descent_velocity(body.mass, rho, Sp(body), e["C_DC"])
        res[name] = _table3(body, am, af, rho, V)
    (ml, fl), (ms, fs) = res["large"], res["small"]
    assert ml.theta > ms.theta > 0 and fl.theta > fs.theta > 0
    assert ml.theta > fl.theta and ms.theta > fs.theta
    ratio = math.tan(fl.theta) / math.tan(fs.theta)
    assert 6.5 <= ratio <= 7.5
    assert e["table_III_flap_large_deg"] / e["table_III_flap_small_deg"] == pytest.approx(7.0)


def test_similarity_parameters_fix_the_steady_state():
    """§V.A: bodies/conditions with equal KL², I_x/I, pd/2V and coefficients have the same θ_ss
    and ψ̇ d/2V (a 10× larger, denser-air scaled body)."""
    body, aero, _, rho, V, p = BC.cone_case(1)
    a = A.steady_state(body, aero, rho, V, p)
    # ρ S d³/(8I) kept: d × 10, S × 100, ρ × 2, so I × 2e5; pd/2V kept with V × 3
    big = body.replace(
        d=10 * body.d, S=100 * body.S, Iy=2e5 * body.Iy, Iz=2e5 * body.Iz, Ix=2e5 * body.Ix
    )
    rho2 = 2 * rho
    V2 = 3 * V
    p2 = p * (body.d / V) / (big.d / V2)
    b_ = A.steady_state(big, aero, rho2, V2, p2)
    sa = A.similarity_parameters(body, rho, V, p, a.psidot)
    sb = A.similarity_parameters(big, rho2, V2, p2, b_.psidot)
    assert sa.density_parameter == pytest.approx(sb.density_parameter, rel=1e-12)
    assert sa.spin_ratio == pytest.approx(sb.spin_ratio, rel=1e-12)
    assert b_.theta == pytest.approx(a.theta, rel=1e-9)
    assert sb.yaw_ratio == pytest.approx(sa.yaw_ratio, rel=1e-9)
    forms = F.similarity_forms()
    assert all(FP.L not in ex.free_symbols and FP.K not in ex.free_symbols for ex in forms.values())


# --------------------------------------------------------------------------- strip theory
def test_strip_theory_derivatives():
    """App. I: the derived C_nr equals the typed cross-flow integral; C_Mq = 2 C_nr (Table II's
    subsonic pair −14.1/−28.2); C_Mπ/2 of C_DC = 1.15 at the planform centroid is Table II's
    4.45; C_nr3 and the exact C_n(r̂) match quadrature of the section loads (scipy)."""
    st = T.strip_derivatives()
    S = T.ST
    data, b = _booster()
    e = data.extra
    vals = {
        S.x_n: 2.75 * b.d,
        S.x_b: 1.22 * b.d,
        S.d: b.d,
        S.S: b.S,
        S.CDC: e["C_DC"],
        S.eta: 1.0,
        S.CFp: 2.0,
    }
    Cnr = float(st.Cnr.subs(vals))
    assert Cnr == pytest.approx(
        P.strip_cnr_typed(e["C_DC"], 2.75 * b.d, 1.22 * b.d, b.S, b.d), rel=1e-12
    )
    assert sp.simplify(st.CMq - 2 * st.Cnr) == 0
    assert e["CMq_sub"] == pytest.approx(2 * e["Cnr_sub"])
    assert round(float(st.CM_pi2.subs(vals)), 2) == e["CM_pi2_sub"]
    assert float(st.CN_pi2.subs(vals)) * b.S == pytest.approx(
        e["C_DC"] * e["fineness_ratio"] * b.d**2, rel=1e-12
    )
    # quadrature of the exact yawing moment at small r̂ vs the cubic series
    xn, xb, d, Sr = 2.75 * b.d, 1.22 * b.d, b.d, b.S
    cd = e["C_DC"]

    def cn(rh):
        f = lambda x: -cd * x**2 * rh * (2 / d) * math.sqrt(1 + (2 * rh * x / d) ** 2)  # noqa: E731
        return quad(f, -xb, xn, epsabs=0, epsrel=1e-13)[0] / (Sr * d) * d

    rh = 0.001  # next term of the series: O((2 r̂ x_n/d)⁴) ≈ 1e-10 relative
    series = Cnr * rh + float(st.Cnr3.subs(vals)) * rh**3
    assert cn(rh) == pytest.approx(series, rel=1e-9)
    assert cn(rh) != pytest.approx(Cnr * rh, rel=1e-7)
    exact = T.yaw_moment_exact().subs(vals)
    assert float(exact.subs(S.rhat, 0.4)) == pytest.approx(cn(0.4), rel=1e-10)
    CMpr = float(st.CMpr.subs(vals))
    assert CMpr == pytest.approx(-2 * 2.0 * (xn**3 + xb**3) / (3 * Sr * d), rel=1e-12)
    assert float(st.CMp_pi2.subs(vals)) == pytest.approx(
        2.0 * (xn**2 - xb**2) / (2 * Sr), rel=1e-12
    )


# --------------------------------------------------------------------------- 6-DOF
@pytest.mark.slow
@pytest.mark.parametrize(("case", "law"), [(1, "magnus"), (3, "magnus"), (1, "all")])
def test_six_dof_settled_average_matches_steady_state(case, law):
    """§V / Conclusion 1: steady θ_ss and r_ss of the two-moment theory agree with the settled
    averages of the full 6-DOF (power-series C_N, sin α-fit moments, translation free, frozen
    density) within 1 %, started at the steady state as the report did (Table IV)."""
    body, aero, series, rho, _, p = BC.cone_case(case)
    aero = aero.replace(alpha_law=law)
    Veq = BC.equilibrium_speed(body, series, rho)
    ss = A.steady_state(body, aero, rho, Veq, p)
    h = A.simulate_large_angle(
        body, aero, series, rho, **BC.run_start(ss, Veq), t_end=12.0, n_out=6001
    )
    avg = A.settled_average(h, 6.0)
    theory = A.steady_state(body, aero, rho, avg["speed"], p)
    assert avg["theta"] == pytest.approx(theory.theta, rel=0.01)
    assert avg["r_fp"] == pytest.approx(theory.r, rel=0.01)
    assert abs(h.states["qn"][-1] - 1) < 1e-6  # norm control k_q = 1/s
    assert np.ptp(h.states["p_axial"]) < 1e-8 * abs(p)


@pytest.mark.slow
def test_six_dof_casadi_integrator_matches_scipy():
    """The CasADi cvodes run equals scipy's DOP853 on the same right-hand side (1 s, case 3):
    a second integration path (θ to 1e-7 rad, r to 1e-7 relative; cvodes at rtol 1e-10)."""
    body, aero, series, rho, V, p = BC.cone_case(3)
    ss = A.steady_state(body, aero, rho, V, p)
    h = A.simulate_large_angle(
        body, aero, series, rho, **BC.run_start(ss, V, 0.05), t_end=1.0, n_out=3
    )
    dae, f_out, names, _, _ = AM._six_dof_function()
    f = casadi.Function("f", [dae["x"], dae["p"]], [dae["ode"]])
    par = np.array(BC.six_dof_parameters(body, aero, series, rho, F.PARAMETER_NAMES))
    x0 = np.array(
        [
            h.states[n][0]
            for n in ("x_E", "y_E", "z_E", "e0", "e1", "e2", "e3", "u", "v", "w", "p", "q", "r")
        ]
    )
    sol = solve_ivp(
        lambda t, x: np.array(f(x, par)).ravel(),
        (0, 1.0),
        x0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
    )
    y = np.array(f_out(sol.y[:, -1], par)).ravel()
    ref = dict(zip(names, y, strict=True))
    assert h.states["theta"][-1] == pytest.approx(ref["theta"], abs=1e-7)
    assert h.states["r_fp"][-1] == pytest.approx(ref["r_fp"], rel=1e-7)


@pytest.mark.slow
@pytest.mark.parametrize("case", [1, 3])
def test_six_dof_pitch_damping_and_frequency_match_cubic_roots(case):
    """Table V's 'from motion histories' check: with translation frozen (mass × 10⁶, g / 10⁶, so
    the rotational equations are unchanged) the θ oscillation of the 6-DOF after a 1° offset has
    the damping and frequency of the derived cubic's pitch roots (1 %); with translation free,
    plunging adds damping (report erratum E6), so the free run damps faster."""
    body, aero, series, rho, V, p = BC.cone_case(case)
    ss = A.steady_state(body, aero, rho, V, p)
    st = A.stability(body, aero, ss)
    T = 60.0 if case == 1 else 15.0
    kw = dict(BC.run_start(ss, V, math.radians(1.0)), t_end=T, n_out=30001)
    heavy, g = BC.translation(body, frozen=True)
    frozen = A.simulate_large_angle(heavy, aero, series, rho, gravity=g, **kw)
    re, im = A.oscillation_fit(frozen.t, frozen.states["theta"])
    assert re == pytest.approx(st.roots[1].real, rel=0.01)
    assert im == pytest.approx(st.roots[1].imag, rel=0.01)
    free = A.simulate_large_angle(body, aero, series, rho, **kw)
    re_free, _ = A.oscillation_fit(free.t, free.states["theta"])
    assert re_free < 1.2 * st.roots[1].real


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["flap", "magnus"])
def test_six_dof_booster_spins_settle_on_the_steady_state(kind):
    """Booster at sea level (Table II; flap C_Mzo = −3.02, C_Mπ/2 = 5.35; Magnus pd/2V = 0.3):
    with translation frozen the 6-DOF settles on the derived steady state (Eqs. 1-4) within
    1 %; with translation free the slow spin drives a helical c.g. motion that shifts θ by
    2-3 % (the translation the two-moment theory neglects, report)."""
    b, aero, ser, rho, V, p = BC.booster_case(kind)
    if kind == "magnus":
        assert p * b.d / (2 * V) == pytest.approx(0.3)
    else:
        assert p is None  # the flap spin sets its roll rate
    ss = A.steady_state(b, aero, rho, V, p)
    dev = {}
    for frozen in (True, False):
        body, g = BC.translation(b, frozen)
        h = A.simulate_large_angle(
            body, aero, ser, rho, **BC.run_start(ss, V), t_end=150.0, n_out=1501, gravity=g
        )
        avg = A.settled_average(h, 75.0)
        th = A.steady_state(b, aero, rho, avg["speed"], ss.p)
        dev[frozen] = abs(avg["theta"] / th.theta - 1)
        if frozen:
            assert avg["theta"] == pytest.approx(th.theta, rel=0.01)
            assert avg["r_fp"] == pytest.approx(th.r, rel=0.01)
    assert dev[False] > 0.01 > dev[True]


def test_trends_br_t1_t2_t7():
    """BR-T1/T2: in equilibrium descent (ρV² fixed) r_ss ∝ V ∝ ρ^-½ and sin θ_ss grows with ρ
    (booster at 20,000 ft and sea level); BR-T7: with the same C_nr, C_Mq and yaw rate the flap
    spin has less θ damping than the Magnus spin (gyroscopic coupling of the roll)."""
    data, b = _booster()
    e = data.extra
    Sp = data.geometry["length"] * b.d
    mag = BC.booster_aero(e, "magnus")
    flap = A.LargeAngleMoments(
        Cnr=e["Cnr_sub"], CMq=e["CMq_sub"], CM_pi2=e["CM_pi2_sub"], CMzo=-e["CMp_pi2_sub"] * 0.3
    )
    res = {}
    for h in (0.0, e["descent_altitude_ft"] * FT):
        rho = atmosphere.density(h)
        V = A.descent_velocity(b.mass, rho, Sp, e["C_DC"])
        m = A.steady_state(b, mag, rho, V, 0.3 * 2 * V / b.d)
        f = A.steady_state(b, flap, rho, V, None)
        res[h] = (rho, V, m, f)
    (r0, V0, m0, f0), (r1, V1, m1, f1) = res.values()
    assert m0.psidot / m1.psidot == pytest.approx(V0 / V1, rel=1e-9)  # Eq. 1, pd/2V fixed
    assert f0.r / f1.r == pytest.approx(V0 / V1, rel=1e-9)  # Eq. 3
    for a, c in ((m0, m1), (f0, f1)):
        assert math.sin(a.theta) > math.sin(c.theta)  # sea level (denser) is more nose-up
    assert V0 / V1 == pytest.approx(math.sqrt(r1 / r0), rel=1e-12)
    sm, sf = A.stability(b, mag, m0), A.stability(b, flap, f0)
    assert abs(f0.r) == pytest.approx(abs(m0.r), rel=0.1)
    assert sf.roots[1].real > sm.roots[1].real  # flap: less damped pitch oscillation


@pytest.mark.slow
def test_magnus_spin_from_zero_yaw_rate_first_yaws_the_wrong_way_br_t6():
    """§VI.C, Fig. 22 (20,000 ft, 313 ft/s, pd/2V = 0.2, r₀ = 0, α₀ = 90°): the nose first swings
    to positive ψ (printed: 140°) before yawing in the steady-state direction (ψ̇_ss < 0);
    ±10°: the excursion happens as the axis passes near the vertical, where ψ is sensitive."""
    data, b = _booster()
    e = data.extra
    ser = BC.booster_series(e)
    rho = atmosphere.density(e["descent_altitude_ft"] * FT)
    V = e["descent_velocity_fps"] * FT
    aero = BC.booster_aero(e, "magnus")
    p = 0.2 * 2 * V / b.d
    h = A.simulate_large_angle(
        b, aero, ser, rho, theta0=0.0, r0=0.0, p0=p, velocity0=V, t_end=30.0, n_out=3001
    )
    assert h.termination == "t_end"  # passes within 5° of the wind (α ≈ 175° at 2.9 s), returns
    psi = np.degrees(np.unwrap(h.states["psi"]))
    early = h.t < 12.0
    assert 130.0 <= psi[early].max() <= 150.0
    ss = A.steady_state(b, aero, rho, V, p)
    assert ss.psidot < 0 and psi[-1] < -500.0


# --------------------------------------------------------------------------- re-entry (§VI.D)
def _reentry_oracle(body, kind, *, velocity0, altitude0, gamma0, CN_pi2, CA_pi, CM_pi2, CMq, spin):
    """An independent planar point-mass re-entry (SciPy DOP853 at rtol 1e-9, exact U.S. 1976
    density, the autorotative attitude from :func:`steady_state` at every step) to Mach 1.2."""
    m, S, d, Iy, g0 = body.mass, body.S, body.d, body.Iy, 9.80665

    def alpha_of(y, rho, V):
        if kind == "tail_first":
            return math.pi
        if kind == "tumbling":
            return float(y[3] - y[2])
        return 0.5 * math.pi + A.steady_state(body, spin, rho, V, None).theta

    def rhs(t, y):
        h, V, gam = y[0], y[1], y[2]
        rho = float(atmosphere.density(min(max(h, 0.0), 80000.0)))
        a = alpha_of(y, rho, V)
        qbar = 0.5 * rho * V * V
        CD = CN_pi2 * math.sin(a) ** 2 + CA_pi * math.cos(a) ** 2
        CL = (CN_pi2 - CA_pi) * math.sin(a) * math.cos(a)
        out = [
            V * math.sin(gam),
            -qbar * S * CD / m - g0 * math.sin(gam),
            qbar * S * CL / (m * V) - g0 * math.cos(gam) / V,
        ]
        if kind == "tumbling":
            M = qbar * S * d * (CM_pi2 * math.sin(a) + CMq * y[4] * d / (2 * V))
            out += [y[4], M / Iy]
        return out

    def slow(t, y):
        return y[1] / float(atmosphere.speed_of_sound(min(max(y[0], 0.0), 80000.0))) - 1.2

    slow.terminal = True
    y0 = [altitude0, velocity0, gamma0] + (
        [gamma0 + 0.5 * math.pi, 0.0] if kind == "tumbling" else []
    )
    return solve_ivp(
        rhs,
        (0.0, 3000.0),
        y0,
        method="DOP853",
        rtol=1e-9,
        atol=1e-9,
        events=slow,
        dense_output=True,
    )


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["tail_first", "tumbling", "autorotative"])
def test_reentry_matches_an_independent_point_mass_integration(kind):
    """§VI.D (Figs. 33-35): the CasADi re-entry of the symbolic planar model equals a SciPy
    integration written out here, with the autorotative attitude taken from the steady flap
    spin at each step: end time, altitude and speed along the way, and max q′ to 2e-5 relative
    (the compiled model's US 1976 density is ln ρ interpolated on a 10 m grid, relative error
    below 5e-6, which the 25-90 s of drag integrate); α to 1e-9 rad at the same state."""
    b, spin, kw, tumbling = BC.reentry_case()
    tumble = tumbling if kind == "tumbling" else {}
    run = A.reentry_trajectory(
        b, kind, spin=spin if kind == "autorotative" else None, **tumble, **kw
    )
    ref = _reentry_oracle(b, kind, spin=spin, **tumbling, **kw)
    assert run.t[-1] == pytest.approx(ref.t[-1], rel=2e-5)
    y = ref.sol(np.clip(run.t, 0.0, ref.t[-1]))
    for got, want in ((run.altitude, y[0]), (run.velocity, y[1])):
        assert np.max(np.abs(got - want)) < 2e-5 * np.max(np.abs(want))
    rho = atmosphere.density(np.clip(y[0], 0.0, 80000.0))
    assert run.dynamic_pressure.max() == pytest.approx(np.max(0.5 * rho * y[1] ** 2), rel=2e-5)
    if kind == "autorotative":
        for i in (0, run.t.size // 2, -1):
            rho_i = atmosphere.density(run.altitude[i])
            theta = A.steady_state(b, spin, rho_i, run.velocity[i], None).theta
            assert run.alpha[i] == pytest.approx(0.5 * math.pi + theta, abs=1e-9)
    else:
        assert run.alpha[0] == pytest.approx(math.pi if kind == "tail_first" else 0.5 * math.pi)
