"""Seed 004 Eqs. 25-26, 43, 44-45, the real slow pair and the biased-average example.

The derived forms (symrv.symbolic.modes) against the printed ones typed in
tests/oracles/paper_forms_seed004.py, and against an independent numerical path: numpy's
roots of the printed polynomials (Eq. 7, Eq. 25), with no symrv in that path.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

import symrv
from symrv.parameters import parameter_values
from symrv.stability import modes
from symrv.symbolic import modes as derivation
from symrv.symbolic.parameters import symbol_values
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.symbols import pair_symbols
from symrv.trajectory import StraightEntry
from tests.oracles import paper_forms as P
from tests.oracles import paper_forms_seed004 as P4
from tests.oracles.compare import assert_equal_at_random_points, assert_symbolically_equal

FT = 0.3048
LAM, Q, GAM = sp.symbols("Lambda Q Gamma")


def _rvrtv_g115():
    # Seed 004, text after Eq. 34: −C_mα = 0.353, C_nβ = 0.267 (G = 1.15, average 0.31).
    return symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)


# --- Eqs. 25-26 ---------------------------------------------------------------------------


def test_eq25_resolvent_cubic_from_the_ferrari_conditions():
    r = derivation.resolvent_root()
    assert_symbolically_equal(r["cubic"], P4.eq25_resolvent_cubic(r["symbol"], LAM, Q, GAM))


def test_eq26_perturbation_root_equals_the_print():
    r = derivation.resolvent_root()
    assert_symbolically_equal(r["a"], P4.eq26_resolvent_root(LAM, Q, GAM))


def _cubic_points(n: int = 100):
    """Λ = ω_f² + ω_s², Γ = ω_f²ω_s² for seeded ω_f > ω_s > 0 (two oscillatory modes, well
    apart: the perturbation parameter of Eq. 26 is Q²/(4Γ^½(ω_f − ω_s)⁴))."""
    rng = np.random.default_rng(26)
    wf, ws = rng.uniform(2.0, 3.0, n), rng.uniform(0.3, 0.8, n)
    return wf**2 + ws**2, (wf * ws) ** 2, rng.uniform(-1.0, 1.0, n)


def test_eq26_is_the_cubic_root_to_first_order_in_q_squared():
    """Eq. 26 against numpy's roots of the printed Eq. 25: the error is O(Q⁴).

    With Q = ε q the first-order root's error must fall 16-fold when ε halves (an error in
    the Q² coefficient would leave it falling 4-fold).
    """
    r = derivation.resolvent_root()
    approx = sp.lambdify((LAM, Q, GAM), r["a"], "numpy")
    lam, gam, q = _cubic_points()

    def worst(eps: float) -> float:
        err = []
        for L, G, qq in zip(lam, gam, eps * q, strict=True):
            roots = np.roots([1.0, 2 * L, L**2 - 4 * G, -(qq**2)])
            a = approx(L, qq, G)
            err.append(np.min(np.abs(roots - a)) / abs(a))
        return max(err)

    coarse, fine = worst(0.1), worst(0.05)
    assert fine <= 1e-5
    assert 12.0 <= coarse / fine <= 20.0, (coarse, fine)


def test_eqs23_25_give_the_roots_of_the_depressed_quartic():
    """A numpy root of the printed Eq. 25 in the printed Eqs. 23-24 gives numpy's roots of
    Eq. 20 (round-off: 1e-9 of the roots' scale, square roots of differences of O(1) terms)."""
    a_sym, L_sym, Q_sym = sp.symbols("a L q")
    ferrari = sp.lambdify((a_sym, L_sym, Q_sym), P4.eqs23_24_ferrari_roots(a_sym, L_sym, Q_sym))
    lam, gam, q = _cubic_points(40)
    for L, G, qq in zip(lam, gam, 0.5 * q, strict=True):
        a = complex(max(np.roots([1.0, 2 * L, L**2 - 4 * G, -(qq**2)]), key=abs))
        z = np.sort_complex(np.asarray(ferrari(a, L, qq), dtype=complex))
        exact = np.sort_complex(np.roots([1.0, 0.0, L, qq, G]))
        assert np.max(np.abs(z - exact)) <= 1e-9 * np.max(np.abs(exact))


# --- Eq. 43 -------------------------------------------------------------------------------


def _eq43_symbols(expr: sp.Expr) -> dict[str, sp.Symbol]:
    return {x.name: x for x in expr.free_symbols}


def test_eq43_derived_equals_the_reading_of_the_print():
    """ω_s² derived from the model equals the square of the (OCR-read) Eq. 43."""
    derived = derivation.slow_frequency_near_resonance()["omega_s2"]
    x = _eq43_symbols(derived)
    printed = P4.eq43_slow_frequency(s.p, x["lambda_p"], x["G"], s.Ix, s.Iy, s.Iz) ** 2
    assert_symbolically_equal(derived, printed)


@pytest.mark.parametrize("edge", ["pitch", "yaw"])
def test_eq43_against_the_quartic_roots_near_resonance(edge):
    """Eq. 43 vs the slow root of the printed undamped Eq. 7 (numpy), built from the printed
    Eqs. 8-9, on both sides of each resonance.

    The sign of ω_s² agrees (imaginary ω_s inside the band, real outside).  Eq. 43 keeps
    only −D_αD_β of Λ = B_α + B_β − D_αD_β, so its relative error is, to first order,
    (B_α + B_β)/(−D_αD_β) — not small at a resonance when G ≠ 1 (there only one of the B
    vanishes: 4-10 % at G = 1.15) — and the remainder is the second-order −Γ/Λ² of
    ω_s² = (Γ/Λ)(1 + Γ/Λ² + …): within 1.5 Γ/Λ², and falling with the distance δ to the
    resonance (ratio 2 ± 0.3 per halving; measured 1.9-2.2).
    """
    derived = derivation.slow_frequency_near_resonance()["omega_s2"]
    x = _eq43_symbols(derived)
    syms = (s.p, x["lambda_p"], x["G"], s.Ix, s.Iy, s.Iz)
    f43 = sp.lambdify(syms, derived, "numpy")
    p, G, Ix, Iy, Iz = 18.85, 1.15, 0.26, 2.56, 2.7
    edge_lam = 1.0 if edge == "pitch" else 1.0 / G
    for side in (-1, 1):
        remainders = []
        for delta in (0.02, 0.01, 0.005):
            lam_p = edge_lam * (1 + side * delta)
            c = {k: float(v) for k, v in P4.eqs8_9_stiffness(p, lam_p, G, Ix, Iy, Iz).items()}
            DD = -c["D_alpha"] * c["D_beta"]
            lam_sum = c["B_alpha"] + c["B_beta"] + DD
            gamma = c["B_alpha"] * c["B_beta"]
            slow = min(np.roots([1.0, 0.0, lam_sum, 0.0, gamma]), key=abs)
            exact = float(np.real(-(slow**2)))
            approx = f43(p, lam_p, G, Ix, Iy, Iz)
            inside = 1.0 / G < lam_p < 1.0
            assert (exact < 0) == inside and (approx < 0) == inside
            remainder = abs(approx / exact - 1 - (c["B_alpha"] + c["B_beta"]) / DD)
            assert remainder <= 1.5 * abs(gamma) / lam_sum**2
            remainders.append(remainder)
        for a, b in itertools.pairwise(remainders):
            assert 1.7 <= a / b <= 2.3, remainders


# --- Eqs. 44-45 ---------------------------------------------------------------------------


def test_eqs44_45_binomial_forms_equal_the_print():
    b = derivation.binomial_frequencies()
    printed = P4.eqs44_45_binomial(b["omega_0"], b["Delta_omega"], b["omega_A"])
    for name in ("omega_f", "omega_s"):
        assert_symbolically_equal(b[name], printed[name])


def test_eqs44_45_pair_forms_are_the_derived_parts():
    """The pair-symbol forms are Eqs. 44-45 with the printed ω_0, Δω, ω_A of Eqs. 31-34."""
    b = derivation.binomial_frequencies()
    parts = P.seed004_factored()
    printed = P4.eqs44_45_binomial(parts["omega_0"], parts["domega"], parts["omega_A"])
    pair = pair_symbols()
    region = {
        pair["D_alpha"]: sp.Symbol("Dap", positive=True),
        pair["D_beta"]: -sp.Symbol("Dbn", positive=True),
        pair["B_alpha"]: sp.Symbol("Bap", positive=True),
        pair["B_beta"]: sp.Symbol("Bbp", positive=True),
    }
    for name in ("omega_f", "omega_s"):
        assert_equal_at_random_points(
            b[f"{name}_pair"].subs(region), printed[name].subs(region), seed=44
        )


@pytest.mark.parametrize("regime", ["sub-resonant", "super-resonant"])
def test_eqs44_45_against_the_quartic_roots(regime):
    """Eqs. 44-45 vs numpy's roots of the printed undamped Eq. 7, outside the resonances.

    |ω| equals the roots' frequencies with an error O(ω_A²) ∝ (B_α − B_β)⁴: 16-fold per
    halving of the asymmetry (12-20 accepted); ω_f > 0 always, and ω_s has the sign of the
    stiffness B (> 0 sub-resonant, < 0 super-resonant), as the text after Eq. 45 says.
    """
    b = derivation.binomial_frequencies()
    pair = pair_symbols()
    names = ("B_alpha", "B_beta", "D_alpha", "D_beta")
    syms = [pair[n] for n in names]
    forms = sp.lambdify(syms, [b["omega_f_pair"], b["omega_s_pair"]], "numpy")
    rng = np.random.default_rng(45)
    n = 50
    sign = 1.0 if regime == "sub-resonant" else -1.0
    B = sign * rng.uniform(0.3, 0.6, n)
    Da, Db = rng.uniform(1.5, 2.5, n), -rng.uniform(1.5, 2.5, n)
    quartic = P.seed004_quartic()

    def worst(delta: float) -> float:
        Ba, Bb = B * (1 + delta), B * (1 - delta)
        wf, ws = forms(Ba, Bb, Da, Db)
        assert np.all(wf > 0) and np.all(np.sign(ws) == sign)
        err = 0.0
        for i in range(n):
            vals = {pair["A_alpha"]: 0, pair["A_beta"]: 0, pair["E_alpha"]: 0, pair["E_beta"]: 0}
            vals.update(dict(zip(syms, (Ba[i], Bb[i], Da[i], Db[i]), strict=True)))
            coeffs = [1.0] + [float(quartic[k].subs(vals)) for k in "cfkl"]
            freqs = np.sort(np.abs(np.roots(coeffs).imag))[::2]  # slow, fast
            err = max(err, abs(abs(ws[i]) - freqs[0]) / freqs[0], abs(wf[i] - freqs[1]) / freqs[1])
        return err

    coarse, fine = worst(0.2), worst(0.1)
    assert fine <= 1e-3
    assert 12.0 <= coarse / fine <= 20.0, (coarse, fine)


# --- the real slow pair of epicyclic_modes -------------------------------------------------


def _printed_quartic_roots(vehicle, condition) -> np.ndarray:
    """numpy roots of the printed Eq. 7 with the printed Eqs. 1-2 coefficients (J_YZ = 0)."""
    vals = symbol_values(parameter_values(vehicle, condition.density))
    vals.update({s.qbar: condition.dynamic_pressure, s.V: condition.velocity})
    vals[s.p] = condition.roll_rate
    pair = {k: float(v.subs(vals)) for k, v in P.seed004_pair().items()}
    names = pair_symbols()
    coeffs = [
        float(e.subs({names[k]: v for k, v in pair.items()})) for e in P.seed004_quartic().values()
    ]
    return np.roots([1.0, *coeffs])


@pytest.mark.parametrize("density", [1e-4, 1e-2, 0.3])
def test_real_slow_pair_between_the_resonances(density):
    """Between p_cry and p_crp the slow roots are real: epicyclic_modes returns them as
    lambda_s_plus/minus (exact: numpy's roots of the printed quartic to 1e-9 of the roots'
    scale, eigenvalues vs polynomial roots), keeps omega_s = 0 and lambda_s = their mean,
    and a positive lambda_s_plus exactly when ℓ < 0 (static divergence, Eq. 39)."""
    vehicle = _rvrtv_g115()
    base = symrv.FlightCondition(velocity=6500.0, density=density, roll_rate=1.0)
    cf = modes.critical_frequencies(vehicle, base)
    cond = base.replace(roll_rate=0.5 * (cf.p_crp + cf.p_cry))
    roots = _printed_quartic_roots(vehicle, cond)
    scale = np.max(np.abs(roots))
    real = np.sort(roots[np.abs(roots.imag) <= 1e-9 * scale].real)
    assert real.size == 2
    ex = modes.epicyclic_modes(vehicle, cond, "exact")
    assert ex.slow_pair_real and ex.omega_s == 0.0
    assert abs(ex.lambda_s_plus - real[1]) <= 1e-9 * scale
    assert abs(ex.lambda_s_minus - real[0]) <= 1e-9 * scale
    assert ex.lambda_s == pytest.approx(0.5 * (real[0] + real[1]), abs=1e-9 * scale)
    ell = np.real(np.prod(roots))
    assert (ex.lambda_s_plus > 0) == (ell < 0)
    # Eqs. 32 and 34 (first order in the damping): λ_s ± (−ω_s²)^½ to 1 % of the spread.
    ap = modes.epicyclic_modes(vehicle, cond, "approx")
    assert ap.slow_pair_real and ap.omega_s == 0.0
    spread = real[1] - real[0]
    assert abs(ap.lambda_s_plus - real[1]) <= 0.01 * spread
    assert abs(ap.lambda_s_minus - real[0]) <= 0.01 * spread


@pytest.mark.parametrize("method", ["exact", "approx"])
def test_oscillatory_slow_pair_has_equal_rates(method):
    """Outside the band both slow vectors decay at λ_s (a conjugate pair); the exact λ_s
    is the real part of numpy's slow root of the printed quartic."""
    vehicle = _rvrtv_g115()
    cond = symrv.FlightCondition(velocity=6500.0, density=0.05, roll_rate=18.85)
    m = modes.epicyclic_modes(vehicle, cond, method)
    assert not m.slow_pair_real
    assert m.lambda_s_plus == m.lambda_s_minus == m.lambda_s
    roots = _printed_quartic_roots(vehicle, cond)
    slow = min(roots, key=lambda r: abs(r.imag))
    assert m.lambda_s == pytest.approx(slow.real, rel=1e-5)  # Table 1: five figures


# --- the biased-average example ----------------------------------------------------------


def test_apparent_slope_bias_is_minus_omega_a():
    """The derived bias is −ω_A/(q'Sd/I) with the printed ω_A (Eq. 34) of the printed
    Eqs. 1-2 coefficients (I_Z = I_Y): what the symmetric model ignores."""
    bias = derivation.apparent_static_slope()["bias"]
    pair = {k: v.subs(s.Iz, s.Iy) for k, v in P.seed004_pair().items()}
    names = pair_symbols()
    omega_A = P.seed004_factored()["omega_A"].xreplace({names[k]: v for k, v in pair.items()})
    assert_symbolically_equal(bias, -omega_A * s.Iy / (s.qbar * s.S * s.d))


def _density_matching(vehicle, condition, omega_s: float) -> float:
    """The density at which the exact sub-resonant |ω_s| is the printed one (same V and p)."""
    cf = modes.critical_frequencies(vehicle, condition)
    # p_cr ∝ ρ^½: above rho_edge p < p_cry < p_crp (sub-resonant), where |ω_s| grows with ρ
    rho_edge = condition.density * (condition.roll_rate / cf.p_cry) ** 2

    def miss(rho: float) -> float:
        return abs(modes.epicyclic_modes(vehicle, condition.replace(density=rho)).omega_s) - omega_s

    lo = hi = rho_edge * 1.0001
    while miss(hi) < 0:  # expand until the printed ω_s is bracketed
        lo, hi = hi, 2 * hi
    return brentq(miss, lo, hi, xtol=1e-15, rtol=1e-14)


def test_biased_average_example_to_the_printed_digits():
    """Seed 004 (after Eq. 34): G = 1.15, average 0.31, Nelson's model gives 0.327, 22.5 %
    and 7.4 % off the two true slopes.

    The text gives no flight condition; at the paper's own Table 1 point of 75,000 ft
    (p = 18.85 rad/s, |ω_s| = 41.691 rad/s from its numerical roots, dynamic pressure
    fitted to that ω_s, catalogue RVRTV inertias) symrv's derived apparent slope is
    0.3269: 0.327 to the printed digits. The percentages are of the printed, rounded
    0.327 (22.47 % → 22.5); of the unrounded slope 22.44 % and 7.39 %, inside the ±0.19 and
    ±0.14 points the print's ±0.0005 on 0.327 allows.
    """
    ex = P4.BIASED_AVERAGE_EXAMPLE
    vehicle = _rvrtv_g115()
    cf0 = modes.critical_frequencies(
        vehicle, symrv.FlightCondition(velocity=6000.0, density=0.01, roll_rate=1.0)
    )
    assert cf0.G == pytest.approx(ex["G"], abs=5e-4)  # 1.1498 from the printed slopes
    average = 0.5 * (ex["Cn_beta"] + ex["minus_Cm_alpha"])
    assert average == pytest.approx(ex["average"], abs=5e-3)
    traj = StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)
    c75 = traj.condition(75e3 * FT, 18.85)
    table = {row[0]: row for row in P.SEED004_TABLE1}
    rho = _density_matching(vehicle, c75, abs(table[75e3][4]))
    C = modes.apparent_static_slope(vehicle, c75.replace(density=rho))
    assert round(C, 3) == ex["apparent"]
    over = 100 * (round(C, 3) / ex["Cn_beta"] - 1)
    under = 100 * (1 - round(C, 3) / ex["minus_Cm_alpha"])
    assert round(over, 1) == ex["overestimate_percent"]
    assert round(under, 1) == ex["underestimate_percent"]
    assert abs(100 * (C / ex["Cn_beta"] - 1) - ex["overestimate_percent"]) <= 0.19
    assert abs(100 * (1 - C / ex["minus_Cm_alpha"]) - ex["underestimate_percent"]) <= 0.14


def test_only_the_75kft_table_point_gives_the_printed_slope():
    """At the other sub-resonant Table 1 points the same reduction is ≥ 0.005 away from 0.327
    (the bias grows as q'/p²): 75,000 ft is the condition the example uses."""
    vehicle = _rvrtv_g115()
    traj = StraightEntry(vehicle, 21600 * FT, np.radians(-20.6), 180000 * FT)
    table = {row[0]: row for row in P.SEED004_TABLE1}
    for h_ft in (100e3, 50e3, 25e3, 5e3):
        cond = traj.condition(h_ft * FT, 18.85)
        rho = _density_matching(vehicle, cond, abs(table[h_ft][4]))
        C = modes.apparent_static_slope(vehicle, cond.replace(density=rho))
        assert abs(C - P4.BIASED_AVERAGE_EXAMPLE["apparent"]) >= 0.005, (h_ft, C)


def test_apparent_slope_refuses_unequal_lateral_inertias():
    vehicle = _rvrtv_g115().replace(Iz=2.7)
    cond = symrv.FlightCondition(velocity=6000.0, density=0.01, roll_rate=18.85)
    with pytest.raises(ValueError, match="I_Y = I_Z"):
        modes.apparent_static_slope(vehicle, cond)
