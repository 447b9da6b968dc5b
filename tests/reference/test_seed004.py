"""Seed 004 (Hodapp, unsymmetrical stability derivatives): quartic and its solution.

Derived forms (symrv.symbolic.pitch_yaw, symrv.symbolic.modes) against the printed ones
(tests/oracles/paper_forms.py), and the closed forms against the exact roots.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symrv
from symrv.linear import linear_model
from symrv.stability import modes
from symrv.symbolic import modes as modes_derivation
from symrv.symbolic import reduce as R
from symrv.symbolic.pitch_yaw import characteristic_quartic, quartic_in_pair_coefficients
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.symbols import pair_symbols
from symrv.trajectory import StraightEntry
from tests.oracles import paper_forms as P
from tests.oracles.compare import assert_equal_at_random_points, assert_symbolically_equal

FT = 0.3048


@pytest.mark.parametrize("name", ["c", "f", "k", "l"])
def test_eq7_quartic_from_the_determinant(name):
    """Seed 004 Eq. 7: c, f, k, ℓ from the 2×2 determinant, C_α, C_β products dropped."""
    assert_symbolically_equal(quartic_in_pair_coefficients(False)[name], P.seed004_quartic()[name])


def test_exact_quartic_reduces_to_eq7_without_jyz():
    pair = pair_symbols()
    for name in "cfkl":
        exact = quartic_in_pair_coefficients(True)[name].subs(
            {pair["C_alpha"]: 0, pair["C_beta"]: 0}
        )
        assert_symbolically_equal(exact, P.seed004_quartic()[name])


def _rvrtv_g115():
    # Seed 004: −C_mα = 0.353, C_nβ = 0.267 (G = 1.15, average 0.31), text after Eq. 34.
    return symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)


CASES = {
    "rvrtv-G1.15": (_rvrtv_g115(), 30000.0, 5000.0, 18.85),
    "jyz-unsym": (
        _rvrtv_g115().replace(Iz=2.7, Jyz=0.03, aero__Cn_r=-1.2, aero__CY_beta=-1.5),
        20000.0,
        4000.0,
        30.0,
    ),
    "negative-roll": (_rvrtv_g115(), 45000.0, 6000.0, -18.85),
}


@pytest.mark.parametrize("case", list(CASES))
def test_charpoly_equals_symbolic_quartic_and_eigenvalues(case):
    vehicle, h, V, p = CASES[case]
    cond = symrv.FlightCondition.from_altitude(h, V, p)
    lm = linear_model(vehicle, cond)
    from symrv.parameters import parameter_values
    from symrv.symbolic.parameters import symbol_values

    vals = symbol_values(parameter_values(vehicle, cond.density))
    vals.update({s.qbar: cond.dynamic_pressure, s.V: V, s.p: p})
    for inertia_coupling in (True, False):
        quartic = characteristic_quartic(inertia_coupling)
        expected = [1.0] + [float(quartic[n].subs(vals)) for n in "cfkl"]
        np.testing.assert_allclose(
            lm.charpoly(inertia_coupling=inertia_coupling), expected, rtol=1e-12
        )
    np.testing.assert_allclose(np.poly(lm.A), lm.charpoly(), rtol=1e-9)
    roots = np.roots(lm.charpoly())
    ev = lm.eigenvalues()
    scale = np.max(np.abs(ev))
    assert max(np.min(np.abs(roots - x)) for x in ev) <= 1e-9 * scale


def test_linear_model_matches_the_6dof_jacobian_untruncated_terms_aside():
    """Eigenvalues of linear_model vs the CasADi linearisation of the full 6-DOF."""
    from symrv.numeric.models import angle_state_jacobian

    vehicle, h, V, p = CASES["rvrtv-G1.15"]
    cond = symrv.FlightCondition.from_altitude(h, V, p)
    ev = linear_model(vehicle, cond).eigenvalues()
    ev_j = np.linalg.eigvals(angle_state_jacobian(vehicle, V, cond.density, p))
    assert max(np.min(np.abs(ev_j - x)) for x in ev) <= 1e-2 * np.min(np.abs(ev.real))


def test_statespace_interop():
    vehicle, h, V, p = CASES["rvrtv-G1.15"]
    lm = linear_model(vehicle, symrv.FlightCondition.from_altitude(h, V, p))
    sys = lm.to_statespace()
    np.testing.assert_array_equal(sys.A, lm.A)
    assert sys.ninputs == 2 and sys.noutputs == 4
    poles = np.sort_complex(np.asarray(sys.poles()))
    np.testing.assert_allclose(poles, np.sort_complex(lm.eigenvalues()), rtol=1e-9)


def test_eq20_depressed_quartic():
    c, f, k, ell = sp.symbols("c f k l")
    derived = modes_derivation.depressed_quartic()
    assert derived["cubic"] == 0
    for name, ref in P.seed004_depressed(c, f, k, ell).items():
        assert_symbolically_equal(derived[name], ref)


def test_eqs27_30_perturbation_roots():
    c, Lam, Q, Gam = sp.symbols("c Lambda Q Gamma")
    derived = modes_derivation.perturbation_roots()
    for name, ref in P.seed004_roots(c, Lam, Q, Gam).items():
        assert_symbolically_equal(derived[name], ref)


@pytest.mark.parametrize("name", ["lambda_0", "dlambda", "lambda_A"])
def test_eqs31_34_damping_split(name):
    """Seed 004 Eqs. 31-34: the derived split of the modal damping (the truncated Q of the
    depressed quartic) equals the printed λ_0, Δλ and λ_A.

    ω_0, Δω and ω_A are not compared here: symrv.symbolic.modes writes them in the printed form, so
    such a comparison could not fail; they are checked against the exact roots below.
    """
    derived = modes_derivation.approximate_modes_symbolic()[name]
    reference = P.seed004_factored()[name]
    # Physical region: D_α > 0 > D_β (p > 0) and positive stiffness terms B.
    pair = pair_symbols()
    region = {
        pair["D_alpha"]: sp.Symbol("Dap", positive=True),
        pair["D_beta"]: -sp.Symbol("Dbn", positive=True),
        pair["B_alpha"]: sp.Symbol("Bap", positive=True),
        pair["B_beta"]: sp.Symbol("Bbp", positive=True),
    }
    assert_equal_at_random_points(derived.subs(region), reference.subs(region), seed=31)


def _modes_against_exact_roots(forms: dict[str, sp.Expr], eps: float) -> np.ndarray:
    """Largest |error| of λ_f, λ_s, ω_f, ω_s against the exact roots of the printed Eq. 7.

    200 seeded points with B_α, B_β, D_α in [0.5, 2], D_β in [−2, −0.5] and the damping
    terms A_α, A_β, E_α, E_β in ε·[−1, 1]; the exact roots are numpy's roots of the
    printed quartic (no symrv in this path); the fast mode is the one of larger frequency.
    """
    quartic = P.seed004_quartic()
    syms = sorted(set().union(*(e.free_symbols for e in quartic.values())), key=str)
    rng = np.random.default_rng(3134)
    n = 200
    values = []
    for x in syms:
        if x.name.startswith(("A_", "E_")):
            values.append(eps * rng.uniform(-1.0, 1.0, n))
        elif x.name == "D_beta":
            values.append(-rng.uniform(0.5, 2.0, n))
        else:
            values.append(rng.uniform(0.5, 2.0, n))
    names = ("lambda_f", "lambda_s", "omega_f", "omega_s")
    assert set().union(*(forms[k].free_symbols for k in names)) <= set(syms)
    approx = [
        np.broadcast_to(np.asarray(a, float), (n,))
        for a in sp.lambdify(syms, [forms[k] for k in names], "numpy")(*values)
    ]
    coeffs = [
        np.broadcast_to(np.asarray(a, float), (n,))
        for a in sp.lambdify(syms, [quartic[k] for k in "cfkl"], "numpy")(*values)
    ]
    err = np.zeros((n, 4))
    for i in range(n):
        roots = np.roots([1.0, *(c[i] for c in coeffs)])
        upper = roots[roots.imag > 0]
        assert upper.size == 2  # two oscillatory modes at these points
        fast, slow = sorted(upper, key=lambda r: -r.imag)
        exact = (fast.real, slow.real, fast.imag, slow.imag)
        err[i] = [abs(a[i] - e) for a, e in zip(approx, exact, strict=True)]
    return err.max(axis=0)


@pytest.mark.parametrize("source", ["derived", "printed"])
def test_eqs31_34_are_the_quartic_roots_to_their_order(source):
    """Seed 004 Eqs. 31-34 against the exact roots of Eq. 7, for the derived forms
    (symrv.symbolic.modes) and the printed ones alike.

    Without damping (ε = 0) the factored frequencies are exact: ω_f,s² = (ω_0 ± Δω)² + ω_A
    are the roots of m⁴ + (B_α + B_β − D_αD_β)m² + B_αB_β.  With the damping terms of
    size ε the forms are first order in them: the damping errors fall as ε³ (measured:
    1.7e-7 and 1.7e-10 at ε = 1e-2, 1e-3) and the frequency errors as ε² (3e-5, 3e-7).
    An error in a first-order term would leave errors falling as ε (ratio 10), an error
    in a frequency term errors that do not fall at all.
    """
    forms = (
        modes_derivation.approximate_modes_symbolic()
        if source == "derived"
        else P.seed004_factored()
    )
    undamped = _modes_against_exact_roots(forms, 0.0)
    assert np.all(undamped <= 1e-12), undamped
    coarse, fine = _modes_against_exact_roots(forms, 1e-2), _modes_against_exact_roots(forms, 1e-3)
    assert np.all(fine[:2] <= 1e-9) and np.all(fine[2:] <= 1e-6), fine
    assert np.all(coarse[:2] >= 300 * fine[:2]), (coarse, fine)  # damping: O(ε³)
    assert np.all(coarse[2:] >= 50 * fine[2:]), (coarse, fine)  # frequencies: O(ε²)


def test_discriminant_is_four_omega0_domega_squared():
    a = modes_derivation.approximate_modes_symbolic()
    assert_symbolically_equal(a["disc0"], (4 * a["omega_0"] * a["domega"]) ** 2)


def test_eqs8_11_identities_with_the_critical_parameters():
    """B_α = (I_Z−I_X)/I_Y p_crp²(1−λ_p²) etc., and μ from E equals Eqs. 17-18 (no Magnus)."""
    pair = R.pitch_yaw_equations().coefficients
    cp = modes_derivation.critical_parameters()
    no = {s.Jyz: 0, s.Cm_p_beta: 0, s.Cn_p_alpha: 0}
    kp, ky = (s.Iz - s.Ix) / s.Iy, (s.Iy - s.Ix) / s.Iz
    identities = {
        "B_alpha": kp * cp["p_crp"] ** 2 * (1 - cp["lambda_p"] ** 2),
        "B_beta": ky * cp["p_cry"] ** 2 * (1 - cp["lambda_y"] ** 2),
        "E_alpha": s.p * kp * cp["p_crp"] * cp["mu_p"],
        "E_beta": -s.p * ky * cp["p_cry"] * cp["mu_y"],
    }
    region = {
        s.Cm_alpha: -sp.Symbol("mCma", positive=True),
        s.Iz: s.Ix + sp.Symbol("dIz", positive=True),
        s.Iy: s.Ix + sp.Symbol("dIy", positive=True),
        s.Cn_beta: sp.Symbol("Cnb", positive=True),
    }
    for name, ident in identities.items():
        assert_equal_at_random_points(
            pair[name].subs(no).subs(region), ident.subs(no).subs(region), seed=8
        )
    ref = P.seed004_critical()
    q_rho = {s.qbar: s.rho * s.V**2 / 2}
    for name in ("mu_p", "mu_y"):
        assert_equal_at_random_points(
            cp[name].subs(no).subs(q_rho).subs(region), ref[name].subs(region), seed=17
        )
    assert_symbolically_equal(cp["G"], ref["G"])


def test_eqs40_41_static_boundary():
    b = modes_derivation.static_boundary()
    quartic, roots = P.seed004_static_boundary(b["lambda_p"], b["G"], b["mu_p"], b["mu_y"])
    assert_symbolically_equal(b["quartic"], quartic)
    derived_roots = sorted(b["roots"], key=lambda r: str(r))
    for r in roots:
        assert any(
            sp.simplify(sp.expand(r - d)) == 0
            or abs(complex((r - d).subs({b["G"]: 1.3, b["mu_p"]: 0.05, b["mu_y"]: 0.07}))) < 1e-12
            for d in derived_roots
        )


def test_static_instability_band_between_the_resonances():
    """Seed 004 Eqs. 40-42: ℓ < 0 with one positive real root exactly inside Eq. 41's band."""
    base = _rvrtv_g115().replace(
        aero__Cm_q=-0.05, aero__Cn_r=-0.05, aero__CA=0.0, aero__CN_alpha=0.05
    )
    cond0 = symrv.FlightCondition.from_altitude(30000.0, 5000.0, 1.0)
    cf = modes.critical_frequencies(base, cond0)
    G, mm = cf.G, cf.mu_p * cf.mu_y
    a = G**2 - G * mm + 1
    lo, hi = [np.sqrt((a + sgn * np.sqrt(a**2 - 4 * G**2)) / (2 * G**2)) for sgn in (-1, 1)]
    assert 1 / G < lo < hi < 1.0 or 1.0 < lo < hi < 1 / G
    for lam in np.linspace(0.5, 1.5, 401):
        cond = cond0.replace(roll_rate=lam * cf.p_crp)
        lm = linear_model(base, cond)
        ell = lm.charpoly()[-1]
        ev = lm.eigenvalues()
        inside = lo < lam < hi
        if abs(lam - lo) < 1e-3 or abs(lam - hi) < 1e-3:
            continue
        assert (ell < 0) == inside, lam
        n_pos_real = sum(1 for x in ev if x.real > 0 and abs(x.imag) < 1e-9)
        assert n_pos_real == (1 if inside else 0), lam
        if not inside:
            assert np.all(ev.real < 0)


def test_stable_range_of_G():
    """Eq. 42: the derived roots λ_p² are real iff 2G/(G² − Gμ_pμ_y + 1) ≤ 1; the stable
    range of G is (G₋, G₊) with G± = 1 + M/2 ± (M + M²/4)^½, M = μ_pμ_y, G₊G₋ = 1 [D]."""
    b = modes_derivation.static_boundary()
    G, mup, muy = b["G"], b["mu_p"], b["mu_y"]
    M = sp.Symbol("M", positive=True)
    band = b["band_condition"].subs(mup * muy, M)
    G_edges = sorted(sp.solve(sp.Eq(band, 1), G), key=lambda e: float(e.subs(M, 0.05)))
    closed = [1 + M / 2 - sp.sqrt(M + M**2 / 4), 1 + M / 2 + sp.sqrt(M + M**2 / 4)]
    for edge, ref in zip(G_edges, closed, strict=True):
        assert_equal_at_random_points(edge, ref, seed=42)
    assert sp.simplify(G_edges[0] * G_edges[1] - 1) == 0
    rng = np.random.default_rng(42)
    for _ in range(200):
        g, mp, my = rng.uniform(0.5, 2.0), rng.uniform(0, 0.4), rng.uniform(0, 0.4)
        vals = {G: g, mup: mp, muy: my}
        real_roots = all(
            abs(complex(r.subs(vals)).imag) < 1e-12 and complex(r.subs(vals)).real > 0
            for r in b["roots"]
        )
        assert real_roots == (float(b["band_condition"].subs(vals)) <= 1.0)


def test_symmetric_limit_factors_into_the_complex_quadratics():
    """X-4: with symmetric derivatives and I_Y = I_Z the quartic is |m² + Ā m + B̄|²."""
    m = sp.Symbol("m_root")
    sym = R.symmetric_vehicle_substitutions()
    quartic = {
        k: sp.expand(v.subs({s.Jxy: 0, s.Jxz: 0}).xreplace(sym).subs({s.Jyz: 0}))
        for k, v in characteristic_quartic(False).items()
    }
    poly = m**4 + quartic["c"] * m**3 + quartic["f"] * m**2 + quartic["k"] * m + quartic["l"]
    eq = R.complex_aoa_equation()
    conj = {sp.I: -sp.I}
    product = (m**2 + eq.A * m + eq.B) * (m**2 + eq.A.xreplace(conj) * m + eq.B.xreplace(conj))
    assert_equal_at_random_points(sp.expand(poly), sp.expand(product), seed=44)


def test_zero_aerodynamics_limit_is_torque_free_coning():
    """X-10: q' → 0 gives ω_f = p and ω_s = −(1 − I_X/I) p (Glover Eqs. 19-20)."""
    rv = symrv.load_vehicle("rvrtv")
    cond = symrv.FlightCondition(velocity=5000.0, density=0.0, roll_rate=18.85)
    modes_exact = modes.epicyclic_modes(rv, cond)
    chi = rv.Ix / rv.Iy
    assert modes_exact.omega_f == pytest.approx(18.85, rel=1e-12)
    assert modes_exact.omega_s == pytest.approx(-(1 - chi) * 18.85, rel=1e-12)
    assert modes_exact.lambda_f == pytest.approx(0.0, abs=1e-12)


def test_gyroscopic_stability_of_a_statically_unstable_spinning_body():
    """Cm_α > 0, no damping: stable iff (I_X p)² > 4 I q'Sd C_mα (classical criterion)."""
    rv = symrv.load_vehicle("rvrtv").replace(
        aero__Cm_alpha=0.05, aero__Cm_q=0.0, aero__CA=0.0, aero__CN_alpha=0.0
    )
    cond = symrv.FlightCondition(velocity=3000.0, density=0.01, roll_rate=1.0)
    p_crit = np.sqrt(4 * rv.Iy * cond.dynamic_pressure * rv.S * rv.d * 0.05) / rv.Ix
    for factor, stable in ((0.98, False), (1.02, True)):
        ev = linear_model(rv, cond.replace(roll_rate=factor * p_crit)).eigenvalues()
        assert (np.max(ev.real) <= 1e-9 * np.max(np.abs(ev))) == stable


def _table_trajectory(vehicle):
    return StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)


@pytest.mark.parametrize("h_ft", [200e3, 150e3, 100e3, 75e3, 50e3, 25e3, 5e3])
def test_table1_analytic_damping_to_five_figures(h_ft):
    """Seed 004 Table 1: analytic λ_s, λ_f equal the exact roots to > 5 significant figures."""
    vehicle = _rvrtv_g115()
    cond = _table_trajectory(vehicle).condition(h_ft * FT, 18.85)
    exact = modes.epicyclic_modes(vehicle, cond, "exact")
    approx = modes.epicyclic_modes(vehicle, cond, "approx")
    assert approx.lambda_s == pytest.approx(exact.lambda_s, rel=5e-6)
    assert approx.lambda_f == pytest.approx(exact.lambda_f, rel=5e-6)


@pytest.mark.parametrize("h_ft", [200e3, 150e3, 100e3, 75e3, 50e3, 25e3])
def test_table1_analytic_frequencies(h_ft):
    """Seed 004 Table 1: ω_s within 0.2 % down to 25,000 ft; ω_f within 0.04 % down to
    50,000 ft and, below, within its error law (λ_f/ω_f)² (the A_αA_β and (c/4)² terms
    Eqs. 33-34 drop from Λ); signs as in Eqs. 44-45."""
    vehicle = _rvrtv_g115()
    cond = _table_trajectory(vehicle).condition(h_ft * FT, 18.85)
    exact = modes.epicyclic_modes(vehicle, cond, "exact")
    approx = modes.epicyclic_modes(vehicle, cond, "approx")
    assert np.sign(approx.omega_s) == np.sign(exact.omega_s)
    assert approx.omega_s == pytest.approx(exact.omega_s, rel=2e-3)
    err_f = abs(approx.omega_f / exact.omega_f - 1)
    if h_ft >= 50e3:
        assert err_f <= 4e-4
    else:
        # Dense air: the error is the dropped damping term of Λ, ≈ ½ (λ_f/ω_f)².
        law = 0.5 * (exact.lambda_f / exact.omega_f) ** 2
        assert 0.5 * law <= err_f <= 2.0 * law


def test_slow_frequency_changes_sign_through_first_resonance():
    """Eq. 45: ω_s < 0 super-resonant (high altitude) and > 0 sub-resonant."""
    vehicle = _rvrtv_g115()
    traj = _table_trajectory(vehicle)
    for h_ft, sign in ((200e3, -1), (150e3, -1), (100e3, 1), (50e3, 1)):
        cond = traj.condition(h_ft * FT, 18.85)
        lam = modes.critical_frequencies(vehicle, cond).lambda_p
        assert (lam > 1) == (sign < 0)
        assert np.sign(modes.epicyclic_modes(vehicle, cond).omega_s) == sign


def test_critical_frequencies_refuse_a_statically_unstable_vehicle():
    rv = symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=0.02)
    cond = symrv.FlightCondition.from_altitude(30000.0, 5000.0, 18.85)
    with pytest.raises(ValueError, match="imaginary"):
        modes.critical_frequencies(rv, cond)


def test_symmetric_limit_of_the_approximations_is_nelson():
    """X-4: symmetric pair ⇒ λ_A = ω_A = 0, ω_{f,s} = ω_0 ± Δω (Nelson, body axes)."""
    a = modes_derivation.approximate_modes_symbolic()
    pair = pair_symbols()
    Dp = sp.Symbol("Dp", positive=True)
    Bp = sp.Symbol("Bp", positive=True)
    sym = {
        pair["B_beta"]: Bp,
        pair["B_alpha"]: Bp,
        pair["A_beta"]: pair["A_alpha"],
        pair["D_alpha"]: Dp,
        pair["D_beta"]: -Dp,
        pair["E_beta"]: -pair["E_alpha"],
    }
    assert sp.simplify(a["lambda_A"].xreplace(sym)) == 0
    assert sp.simplify(a["omega_A"].xreplace(sym)) == 0
    w0, dw = a["omega_0"].xreplace(sym), a["domega"].xreplace(sym)
    assert sp.simplify(a["omega_f"].xreplace(sym) - (w0 + dw)) == 0
    # Nelson's slow/fast damping: λ_{f,s} = −A/2 ∓ (A D − 2E)/(4 ω_0) for the symmetric pair
    A, E = pair["A_alpha"], pair["E_alpha"]
    nelson_s = -A / 2 + (A * Dp - 2 * E) / (4 * w0)
    assert sp.simplify(a["lambda_s"].xreplace(sym) - nelson_s) == 0


def test_stability_entry_point_is_the_modes_function():
    """docs/api.md: symrv.stability.epicyclic_modes is symrv.stability.modes.epicyclic_modes."""
    from symrv import stability

    vehicle, h, V, p = CASES["rvrtv-G1.15"]
    cond = symrv.FlightCondition.from_altitude(h, V, p)
    for method in ("exact", "approx"):
        a = stability.epicyclic_modes(vehicle, cond, method)
        b = modes.epicyclic_modes(vehicle, cond, method)
        assert (a.lambda_f, a.omega_f, a.lambda_s, a.omega_s) == (
            b.lambda_f,
            b.omega_f,
            b.lambda_s,
            b.omega_s,
        )
    with pytest.raises(ValueError, match="method"):
        stability.epicyclic_modes(vehicle, cond, "guess")
