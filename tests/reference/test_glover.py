"""Seed 000 (Glover 1965) roll amplification and the seed-001 roll torques tied to it.

The derived forms of :mod:`symrv.roll` against the printed ones
(tests/oracles/paper_forms_glover.py, from docs/equations.md GL-EQ-*,
HC-EQ-*, X-3), symbolically or at 200 seeded points to 1e-10; against
independent formulas (energy and momentum integrals, the printed seed-001
trim); and against numerical integration (torque-free Euler equations, the
full 6-DOF trim at frozen roll rate, the quasi-steady roll equation).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import symrv
from symrv import roll
from symrv.model import Aero, FlightCondition, Vehicle
from symrv.symbolic import roll as roll_derivation
from symrv.symbolic.reduce import complex_aoa_equation
from symrv.symbolic.symbols import SYM as s
from tests.oracles import paper_forms_glover as PG
from tests.oracles.glover_cases import (
    EQ21_CASE,
    density_for_D,
    euler_torque_free,
    glover_case_vehicle,
    physical_difference,
    six_dof_trim_roll,
    symbolically_equal,
)

NO_MAGNUS = {s.Cm_p_beta: 0}
#: Glover's configuration: offset in the XY plane, no products of inertia, no force
#: constants, no roll moments.
PLANE = {s.z_cg: 0, s.Jxy: 0, s.Jxz: 0, s.CY0: 0, s.CZ0: 0, s.Cl0: 0, s.Cl_p: 0}
P_POS = sp.Symbol("p_pos", positive=True)


def model(expr):
    return sp.sympify(expr).xreplace(PG.equivalent_vehicle())


def assert_same(derived, printed, seed=0, rtol=1e-10, symbolic=True):
    """Derived = printed at 200 physical points; symbolically when SymPy decides."""
    err = physical_difference(derived, printed, seed=seed)
    assert err <= rtol, f"relative difference {err:.3e}"
    if symbolic:
        assert symbolically_equal(derived, printed)


@pytest.fixture(scope="module")
def glover():
    return roll_derivation.trim_roll_symbolic()


@pytest.fixture(scope="module")
def first_order():
    return roll_derivation.trim_roll_symbolic(drag=False, second_order=False)


@pytest.fixture(scope="module")
def seed001():
    return roll_derivation.trim_roll_symbolic(drag=True, second_order=False)


@pytest.fixture(scope="module")
def amp():
    return roll_derivation.amplification_symbolic()


# ---------------------------------------------------------------------------
# Glover's variables (Eqs. 9, 12-15)
# ---------------------------------------------------------------------------
def test_eq12_B(glover):
    """Eq. 12: B = p²(1 − I_X/I), from E − Re B̄ of the derived complex equation."""
    assert symbolically_equal(glover.B, model(PG.eq12_B()))


def test_eq13_E_keeps_the_damping_lift_product(glover, first_order):
    """Eq. 13 (M_σ read as M_q, GL-EQ-13 [R]): E = ω² − F_α M_q/(MVI) = B̄(p = 0).

    The first-order truncation (seed 001) drops the product: E = ω² (X-3).
    """
    assert symbolically_equal(glover.E, model(PG.eq13_E()))
    assert symbolically_equal(first_order.E, model(PG.omega_squared()))
    product = -PG.F_alpha * PG.M_q / (PG.M * PG.V * PG.I_t)
    assert symbolically_equal(glover.E - first_order.E, model(product))


def test_eq14_D(glover):
    """Eq. 14: D = [F_α(1 − I_X/I)/(MV) − M_q/I]/[E(1 − I_X/I)]^½ (no Magnus)."""
    assert_same(glover.D.xreplace(NO_MAGNUS), model(PG.eq14_D()), seed=14)


def test_eq15_cot_psi0(glover):
    """Eq. 15: cot ψ0 = (δ C_A Δx/d − C_n0)/C_m0, the in-/out-of-plane p = 0 trim force."""
    assert symbolically_equal(glover.cot_psi0.xreplace(PLANE), model(PG.eq15_cot_psi0()))


def test_eq9_pdot0(glover, first_order):
    """Eq. 9: ṗ0 = −g_X W d C_m0 δ/(I_X C_A); exact with the p = 0 trim of Eq. 7.

    With Eq. 13's E in the trim the derived ṗ0 is Eq. 9 × ω²/E (erratum
    seed000-eq9-eq13-order).
    """
    printed = model(PG.eq9_pdot0())
    assert symbolically_equal(first_order.pdot0.xreplace(PLANE), printed)
    omega2 = model(PG.omega_squared())
    assert_same((glover.pdot0 * glover.E / omega2).xreplace(PLANE), printed, seed=9)


def test_theta_gives_no_p0_roll_torque(glover):
    """Eq. 8 / GL-T5: the principal-axis inclination adds no roll torque at p = 0."""
    pdot = glover.pdot.xreplace({s.Cl0: 0, s.Cl_p: 0, s.CY0: 0, s.CZ0: 0})
    at_rest = pdot.subs(s.p, 0)
    assert sp.simplify(sp.diff(at_rest, s.Jxy)) == 0
    assert sp.simplify(sp.diff(at_rest, s.Jxz)) == 0


# ---------------------------------------------------------------------------
# G (Eq. 11), its equilibrium (Eqs. 16, 17) and the C_m0 = 0 case (Eq. 18)
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("sign", [1, -1])
def test_eq11_dimensionless(amp, sign):
    """Eq. 11: G = [1 − B/E − (±D cot ψ0)(B/E)^½]/[(1 − B/E)² + D² B/E]."""
    printed = PG.eq11_G(amp.B_over_E, amp.D, amp.cot_psi0, sign)
    assert sp.cancel(amp.G.subs(amp.sign, sign) - printed) == 0


@pytest.mark.parametrize("sign", [1, -1])
def test_eq11_from_the_model(glover, sign):
    """Eqs. 10–15: ṗ/ṗ0 of the model's trim equals Eq. 11 with the printed B, E, D, cot ψ0."""
    derived = (glover.pdot / glover.pdot0).xreplace(PLANE).xreplace(NO_MAGNUS)
    derived = derived.subs(s.p, sign * P_POS)
    x = model(PG.eq12_B() / PG.eq13_E())
    printed = PG.eq11_G(x, model(PG.eq14_D()), model(PG.eq15_cot_psi0()), sign)
    assert_same(derived, printed.subs(s.p, sign * P_POS), seed=11 + sign, symbolic=False)


@pytest.mark.parametrize("sign", [1, -1])
def test_eq16_eq17_symbolic(amp, sign):
    """Eq. 16 (positive root of the numerator of G) and Eq. 17 (its first order in D cot ψ0)."""
    D, c = amp.D, amp.cot_psi0
    k = sign * D * c
    assert_same(amp.equilibrium.subs(amp.k, k), PG.eq16_equilibrium(D, c, sign), seed=16)
    assert_same(amp.equilibrium_stable.subs(amp.k, k), PG.eq16_equilibrium(D, c, sign), seed=17)
    assert sp.expand(amp.equilibrium_small.subs(amp.k, k) - PG.eq17_equilibrium(D, c, sign)) == 0


def test_eq16_numeric_is_a_zero_of_G():
    """Eq. 16 at 200 points with |D cot ψ0| up to 1e6 (no cancellation either way); G = 0 there."""
    rng = np.random.default_rng(16)
    D = rng.uniform(0.001, 0.5, 200)
    cot = rng.choice([-1, 1], 200) * 10 ** rng.uniform(-3, 6.5, 200)
    sign = rng.choice([-1, 1], 200)
    got = roll.equilibrium_B_over_E(D, cot, sign)
    k = sign * D * cot
    # Independent: x = 2/(k + sqrt(k² + 4)) is the positive root of x² + kx − 1 (Vieta).
    x = np.where(k >= 0, 2 / (k + np.sqrt(k**2 + 4)), (np.sqrt(k**2 + 4) - k) / 2)
    np.testing.assert_allclose(got, x**2, rtol=1e-12)
    num = 1 - got - k * np.sqrt(got)  # numerator of Eq. 11
    assert np.max(np.abs(num) / (1 + got + np.abs(k) * np.sqrt(got))) < 1e-14
    small = roll.equilibrium_B_over_E(D, cot, sign, exact=False)
    np.testing.assert_allclose(small, 1 - k, rtol=0, atol=1e-12)


@pytest.mark.parametrize("sign", [1, -1])
def test_eq18_cm0_zero(glover, amp, sign):
    """Eq. 18: ṗ for C_m0 = 0 is the in-plane torque times G_∥ (× ω²/E as for Eq. 9)."""
    x_model = (glover.B / glover.E).subs(s.p, sign * P_POS)
    G_in = amp.v.subs({amp.B_over_E: x_model, amp.D: glover.D, amp.sign: sign})
    derived = G_in * glover.pdot0_in_plane * glover.E / model(PG.omega_squared())
    derived = derived.xreplace({**PLANE, s.Cm0: 0, **NO_MAGNUS})
    printed = model(PG.eq18_pdot(PG.eq12_B() / PG.eq13_E(), PG.eq14_D(), sign))
    printed = printed.xreplace({s.Cm0: 0}).subs(s.p, sign * P_POS)
    assert_same(derived, printed, seed=18 + sign, symbolic=False)


def test_G_limits_numeric():
    """GL-EQ-11 limits: G(0) = 1, G(1) = −(±cot ψ0)/D, G((B/E)_e) = 0, G → −E/B → 0⁻."""
    rng = np.random.default_rng(11)
    D = rng.uniform(0.01, 0.5, 200)
    cot = rng.uniform(-3, 3, 200)
    sign = rng.choice([-1, 1], 200)
    np.testing.assert_allclose(roll.amplification_G(0.0, D, cot, sign), 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(roll.amplification_G(1.0, D, cot, sign), -sign * cot / D, rtol=1e-12)
    X_e = roll.equilibrium_B_over_E(D, cot, sign)
    assert np.max(np.abs(roll.amplification_G(X_e, D, cot, sign))) < 1e-9
    for big in (1e6, 1e10):
        G = roll.amplification_G(big, D, cot, sign)
        assert np.all(G < 0)
        np.testing.assert_allclose(G * big, -1.0, rtol=5 * np.max(np.abs(D * cot)) / big**0.5)


def test_G_limits_symbolic(amp):
    """G → 0 and (B/E)·G → −1 as B/E → ∞ (GL-EQ-11), from the derived expression."""
    X = amp.B_over_E
    assert sp.limit(amp.G, X, sp.oo) == 0
    assert sp.limit(X * amp.G, X, sp.oo) == -1
    assert amp.G.subs(X, 0) == 1


def test_undamped_resonance_raises():
    """D = 0 at B/E = 1: G is unbounded (0/0, ±∞ on approach); the functions raise."""
    with pytest.raises(ValueError, match="unbounded"):
        roll.amplification_G(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="unbounded"):
        roll.amplification_G(np.array([0.5, 1.0]), 0.0, 0.3, -1)
    with pytest.raises(ValueError, match="unbounded"):
        roll.amplification_in_plane(1.0, 0.0)
    # Undamped, off resonance: G = 1/(1 − B/E) (numerator and denominator of Eq. 11).
    x = np.array([0.0, 0.5, 0.999, 1.001, 2.0])
    np.testing.assert_allclose(roll.amplification_G(x, 0.0, 1.7), 1 / (1 - x), rtol=1e-12)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((-0.1, 0.06, 1.0, 1), "B_over_E"),
        ((np.nan, 0.06, 1.0, 1), "B_over_E"),
        ((0.5, 0.06, 1.0, 0), "sign"),
        ((0.5, 0.06, 1.0, 2), "sign"),
        ((0.5, np.inf, 1.0, 1), "D"),
        ((0.5, 0.06, np.nan, 1), "cot_psi0"),
    ],
)
def test_amplification_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        roll.amplification_G(*args)


def test_amplification_vectorised_and_scalar():
    """Scalars give floats; arrays broadcast (docs/api.md: -> float, vectorised welcome)."""
    assert isinstance(roll.amplification_G(0.5, 0.06, 1.74), float)
    assert isinstance(roll.equilibrium_B_over_E(0.06, 1.74), float)
    out = roll.amplification_G(np.linspace(0, 3, 7)[:, None], np.array([0.05, 0.1]), 1.0, -1)
    assert out.shape == (7, 2)
    x, D, c = 0.7, 0.1, 0.8
    assert roll.amplification_G(x, D, c, -1) == pytest.approx(
        float(PG.eq11_G(sp.Float(x), D, c, -1)), rel=1e-14
    )


# ---------------------------------------------------------------------------
# The text's numbers
# ---------------------------------------------------------------------------
def test_text_eq17_value():
    """Text after Fig. 9: D ≈ 0.06, cot ψ0 ≈ 1.74 ⇒ (B/E)_e from Eq. 17 (printed 0.893).

    With the printed (rounded) inputs Eq. 17 gives 1 − 0.1044 = 0.8956; the
    printed 0.893 lies inside the range the rounding of D (one figure) and cot ψ0
    (three figures) allows.
    """
    assert roll.equilibrium_B_over_E(0.06, 1.74, exact=False) == pytest.approx(0.8956, abs=1e-12)
    lo = roll.equilibrium_B_over_E(0.065, 1.745, exact=False)
    hi = roll.equilibrium_B_over_E(0.055, 1.735, exact=False)
    assert lo < PG.TEXT_EQUILIBRIUM < hi
    exact = roll.equilibrium_B_over_E(0.06, 1.74)
    assert exact == pytest.approx(0.25 * (math.sqrt(0.1044**2 + 4) - 0.1044) ** 2, rel=1e-14)


def _omega(vehicle, cond):
    """Nomenclature: ω = (F_α Δx/I)^½ = (−C_mα q'S d/I)^½ (independent of symrv.roll)."""
    return math.sqrt(
        -vehicle.aero.Cm_alpha * cond.dynamic_pressure * vehicle.S * vehicle.d / vehicle.Iy
    )


def test_text_equilibrium_p_is_omega_and_resonance_is_1_05_omega():
    """Text: at D ≈ 0.06, cot ψ0 ≈ 1.74 'p ≈ ω'; resonance 'p = 1.05 ω for this body'.

    The catalogue glover_body (I_X/I_Y = 0.10) with C_m0 = 0.01, Δy/d = 0.00834,
    ε = 1° and the C_n0 that makes cot ψ0 = 1.74, at the density where D = 0.06.
    """
    base = glover_case_vehicle()
    dx = base.static_margin * base.d
    delta = base.y_cg / dx
    Cn0 = delta * base.aero.CA * dx / base.d - PG.TEXT_COT_PSI0 * base.aero.Cm0  # Eq. 15
    body = base.replace(aero__Cn0=Cn0)
    rho = density_for_D(body, PG.TEXT_D)
    cond = FlightCondition(velocity=5000.0, density=rho, roll_rate=1.0)
    assert roll.damping_D(body, cond) == pytest.approx(PG.TEXT_D, rel=1e-10)
    assert roll.cot_psi0(body, cond) == pytest.approx(PG.TEXT_COT_PSI0, rel=1e-10)
    w = _omega(body, cond)
    p_e = roll.equilibrium_roll_rate(body, cond, exact=False)
    assert p_e / w == pytest.approx(1.0, abs=0.005)  # "p ≈ ω" (0.998)
    p_res = roll.resonance_roll_rate(body, cond)
    assert round(p_res / w, 2) == PG.TEXT_RESONANCE_P_OVER_OMEGA
    # Resonance from Eq. 12 with E = ω²: (1 − I_X/I)^−½ = 1.0541; Eq. 13's product adds
    # E/ω² − 1 ≈ 1e-3 (the catalogue body at this density).
    assert p_res / w == pytest.approx(1 / math.sqrt(1 - PG.TEXT_INERTIA_RATIO), rel=1e-3)
    assert roll.equilibrium_roll_rate(body, cond.replace(roll_rate=-2.0)) < 0


# ---------------------------------------------------------------------------
# Roll oscillation of I_Y ≠ I_Z (Eqs. 19-21)
# ---------------------------------------------------------------------------
def test_eq19_21_symbolic():
    """Eqs. 19–21 and the period π/[p_i(1 − I_X/I_Y)] from the torque-free Euler equations."""
    d = roll_derivation.roll_oscillation_symbolic()
    q, r = PG.eq19_20_rates(d.t, d.p_i, d.R, d.Ix, d.Iy)
    assert sp.simplify(d.q - q) == 0
    assert sp.simplify(d.r - r) == 0
    assert sp.simplify(d.delta_p - PG.eq21_roll(d.t, d.p_i, d.R, d.Ix, d.Iy, d.Iz)) == 0
    p_pos = sp.Symbol("p_pos", positive=True)
    Ix = sp.Symbol("Ix_lt", positive=True)  # I_X = I_Y/(1 + w) < I_Y
    sub = {d.p_i: p_pos, d.Ix: d.Iy / (1 + Ix)}
    assert sp.simplify((d.period - PG.eq21_period(d.p_i, d.Ix, d.Iy)).subs(sub)) == 0


def test_eq21_against_integration():
    """GL-EQ-21: Eq. 21 vs the torque-free Euler equations (DOP853, rtol 1e-10).

    I_X = 0.1, I_Y = 1, I_Z = 1.02, p_i = 10 rad/s, R = 150°/s. Expected (docs/equations.md):
    Eq. 21 amplitude 0.0762 vs numeric 0.0780, period 0.3491 vs 0.3501 s. Tolerances 3 %
    on the amplitude and 0.5 % on the period: Eq. 21 is first order in (I_Y − I_Z) and holds
    p = p_i in the coning rate, a 2 % effect here.
    """
    case = EQ21_CASE
    sol = euler_torque_free(**case)
    t_min = sol.t_events[0]
    p_min = np.array([sol.sol(tk)[0] for tk in t_min])
    amp_num = case["p_i"] - p_min.mean()
    period_num = float(np.mean(np.diff(t_min)))
    # The integration itself, against the energy and momentum integrals: at r = 0,
    # I_X p² + I_Y q² = 2T and I_X² p² + I_Y² q² = H².
    Ix, Iy, Iz, p_i, R = case["Ix"], case["Iy"], case["Iz"], case["p_i"], case["R"]
    two_T, H2 = Ix * p_i**2 + Iz * R**2, Ix**2 * p_i**2 + Iz**2 * R**2
    p_exact = math.sqrt((H2 - Iy * two_T) / (Ix * (Ix - Iy)))
    assert p_min == pytest.approx(p_exact, rel=1e-9)
    assert np.all(sol.sol(np.linspace(0, sol.t[-1], 2001))[0] <= p_i + 1e-9)
    osc = roll.roll_oscillation(**case)
    assert osc.amplitude < 0  # p dips for I_Z > I_Y
    assert abs(osc.amplitude) == pytest.approx(amp_num, rel=0.03)
    assert osc.period == pytest.approx(period_num, rel=0.005)
    assert abs(osc.amplitude) == pytest.approx(0.0762, abs=5e-5)
    assert amp_num == pytest.approx(0.0780, abs=5e-5)
    assert osc.period == pytest.approx(0.3491, abs=5e-5)
    assert period_num == pytest.approx(0.3501, abs=5e-5)


def test_roll_oscillation_history_is_eq21():
    """RollOscillation(t) is Eq. 21 at arbitrary times and inertias."""
    rng = np.random.default_rng(21)
    for _ in range(20):
        Iy = rng.uniform(0.5, 2)
        case = {
            "p_i": rng.choice([-1, 1]) * rng.uniform(1, 30),
            "R": rng.uniform(0, 3),
            "Ix": Iy * rng.uniform(0.05, 0.5),
            "Iy": Iy,
            "Iz": Iy * rng.uniform(0.9, 1.1),
        }
        t = rng.uniform(0, 5, 30)
        printed = sp.lambdify(
            PG.p, PG.eq21_roll(PG.p, case["p_i"], case["R"], case["Ix"], case["Iy"], case["Iz"])
        )(t)
        np.testing.assert_allclose(
            roll.roll_oscillation(**case)(t), case["p_i"] + printed, rtol=1e-13, atol=1e-13
        )


def test_quadrant_rule_of_fig4():
    """GL-T6 / OI-9: the text's rule (roll torque positive with R in quadrants I and III for
    I_Z > I_Y, negative in II and IV) and 'R rotates counterclockwise' (Eqs. 19, 20) both
    hold for the derived motion in a drawing with +Y to the right and +Z downward."""
    d = roll_derivation.roll_oscillation_symbolic()
    args = (d.t, d.p_i, d.R, d.Ix, d.Iy, d.Iz)
    qr = sp.lambdify(args, (d.q, d.r))
    pdot = sp.lambdify(args, sp.diff(d.delta_p, d.t))
    case = (10.0, 1.0, 0.1, 1.0, 1.02)
    t = np.linspace(0.0, 0.7, 1401)
    q, r = qr(t, *case)
    angle = np.unwrap(np.arctan2(-r, q))  # drawing coordinates (Y, −Z)
    assert np.all(np.diff(angle) > 0)  # counterclockwise
    quadrant = np.floor(np.mod(angle, 2 * np.pi) / (np.pi / 2)).astype(int)  # 0 = I ... 3 = IV
    rate = pdot(t, *case)
    inside = np.abs(np.sin(2 * angle)) > 1e-3  # away from the axes
    assert np.all(rate[inside & np.isin(quadrant, (0, 2))] > 0)
    assert np.all(rate[inside & np.isin(quadrant, (1, 3))] < 0)


@pytest.mark.parametrize(
    "kwargs",
    [{"p_i": 0.0}, {"R": -1.0}, {"Ix": 1.0}, {"Iz": 0.0}, {"p_i": math.nan}],
)
def test_roll_oscillation_bad_input(kwargs):
    case = {"p_i": 10.0, "R": 1.0, "Ix": 0.1, "Iy": 1.0, "Iz": 1.02, **kwargs}
    with pytest.raises(ValueError):
        roll.roll_oscillation(**case)


# ---------------------------------------------------------------------------
# Seed 001: the truncation, λ and μ, mass asymmetry alone (HC-EQ-8)
# ---------------------------------------------------------------------------
def test_seed001_truncation_is_complex_aoa_equation(seed001):
    """With drag and first order, the trim uses exactly seed 001 Eq. 1 (complex_aoa_equation)."""
    eq = complex_aoa_equation()
    assert sp.expand(seed001.B_bar - eq.B) == 0
    assert sp.expand(seed001.C_bar - eq.C) == 0
    assert sp.expand(seed001.A_bar - eq.A) == 0


def test_x3_B_over_E_is_lambda_squared(glover, first_order):
    """X-3: Glover's B/E ≡ λ² with p_cr² = E/(1 − χ); without the Eq. 13 product, seed 001's λ²."""
    chi = s.Ix / s.It
    assert sp.cancel(glover.B / glover.E - s.p**2 / (glover.E / (1 - chi))) == 0
    assert sp.cancel(first_order.B / first_order.E - s.p**2 / PG.seed001_p_cr_squared()) == 0


def test_x3_D_is_mu(first_order, seed001):
    """X-3: D ≡ |μ| of HC-EQ-5 with C_A and Magnus neglected; with drag, D is |μ| in full."""
    no_drag = PG.seed001_mu_magnitude().xreplace({s.CA: 0, **NO_MAGNUS})
    assert_same(first_order.D.xreplace(NO_MAGNUS), no_drag, seed=31)
    assert_same(seed001.D, PG.seed001_mu_magnitude(), seed=32)


@pytest.mark.parametrize("sign", [1, -1])
def test_hc_eq8_mass_asymmetry_alone(seed001, sign):
    """HC-EQ-8: z_cg alone, ṗ = −q'S C_Nα C_A z_cg² λμ /(I_X |C_mα| d [(1 − λ²)² + (μλ)²])."""
    only_z = {
        s.y_cg: 0,
        s.Cm0: 0,
        s.Cn0: 0,
        s.Jxy: 0,
        s.Jxz: 0,
        s.CY0: 0,
        s.CZ0: 0,
        s.Cl0: 0,
        s.Cl_p: 0,
    }
    derived = seed001.pdot.xreplace(only_z).subs(s.p, sign * P_POS)
    lam = P_POS / sp.sqrt(PG.seed001_p_cr_squared())
    mu = sign * PG.seed001_mu_magnitude()
    assert_same(derived, PG.seed001_mass_asymmetry_pdot(lam, mu), seed=80 + sign, symbolic=False)


def _random_vehicle(rng, **extra):
    m = rng.uniform(20, 500)
    d = rng.uniform(0.2, 1.0)
    It = m * d**2 * rng.uniform(0.3, 1.5)
    aero = Aero(
        CA=rng.uniform(0.03, 0.3),
        CN_alpha=rng.uniform(1.5, 3.0),
        Cm_alpha=-rng.uniform(0.05, 1.0),
        Cm_q=-rng.uniform(0.5, 10.0),
        Cm_alphadot=-rng.uniform(0.0, 2.0),
        Cm_p_beta=rng.uniform(-0.1, 0.1),
        **extra.pop("aero", {}),
    )
    return Vehicle(m, It * rng.uniform(0.05, 0.5), It, It, d=d, aero=aero, **extra)


def _p_cr(vehicle, cond):
    """HC-EQ-5: p_cr = [−C_mα q'S d/(I − I_X)]^½ (independent of symrv.roll)."""
    return math.sqrt(
        -vehicle.aero.Cm_alpha
        * cond.dynamic_pressure
        * vehicle.S
        * vehicle.d
        / (vehicle.Iy - vehicle.Ix)
    )


def _values(vehicle, cond):
    a = vehicle.aero
    return {
        s.qbar: cond.dynamic_pressure,
        s.V: cond.velocity,
        s.p: cond.roll_rate,
        s.m: vehicle.mass,
        s.Ix: vehicle.Ix,
        s.It: vehicle.Iy,
        s.d: vehicle.d,
        s.S: vehicle.S,
        s.y_cg: vehicle.y_cg,
        s.z_cg: vehicle.z_cg,
        s.CA: a.CA,
        s.CN_alpha: a.CN_alpha,
        s.Cm_alpha: a.Cm_alpha,
        s.Cm_q: a.Cm_q,
        s.Cm_p_beta: a.Cm_p_beta,
        s.Cm0: a.Cm0,
        s.Cn0: a.Cn0,
    }


def _evaluate(expr, vehicle, cond):
    return float(sp.sympify(expr).xreplace(_values(vehicle, cond)))


def test_hc_t5_mass_asymmetry_always_opposes_p():
    """HC-EQ-8 / HC-T5: z_cg alone reduces |p| for 200 random vehicles and λ (seed 001 and
    Glover's truncations), with HC-EQ-8's magnitude (seed 001 truncation, 1e-10)."""
    rng = np.random.default_rng(8)
    lam_, mu_ = sp.symbols("lam mu")
    hc8 = sp.lambdify(
        (lam_, mu_, *_values(_random_vehicle(rng), FlightCondition(1, 1, 1))),
        PG.seed001_mass_asymmetry_pdot(lam_, mu_),
    )
    mu_abs = sp.lambdify(
        list(_values(_random_vehicle(rng), FlightCondition(1, 1, 1))), PG.seed001_mu_magnitude()
    )
    for _ in range(200):
        v = _random_vehicle(rng)
        v = v.replace(z_cg=rng.choice([-1, 1]) * rng.uniform(1e-3, 1e-2) * v.d)
        cond = FlightCondition(
            velocity=rng.uniform(1000, 7000), density=10 ** rng.uniform(-4, 0), roll_rate=1.0
        )
        sign = rng.choice([-1, 1])
        lam = rng.uniform(0.05, 3.0)
        cond = cond.replace(roll_rate=sign * lam * _p_cr(v, cond))
        pdot = roll.roll_acceleration(v, cond, drag=True, second_order=False)
        assert np.sign(pdot) == -sign
        assert np.sign(roll.roll_acceleration(v, cond)) == -sign
        vals = list(_values(v, cond).values())
        mu = sign * mu_abs(*vals)
        assert pdot == pytest.approx(hc8(lam, mu, *vals), rel=1e-10)


# ---------------------------------------------------------------------------
# G's λ-structure and ṗ of the equivalent vehicle
# ---------------------------------------------------------------------------
def test_x3_G_is_seed001_out_of_plane_torque():
    """X-3: α_T(λ)/α_T(0) of the printed seed-001 trim (HC-EQ-3/4) is G(λ², |μ|, β_TR/α_TR, ±)."""
    rng = np.random.default_rng(3)
    lam = rng.uniform(0, 3, 200)
    mu = rng.choice([-1, 1], 200) * rng.uniform(0.01, 0.5, 200)
    beta_TR, alpha_TR = rng.uniform(-1, 1, 200), rng.uniform(-1, 1, 200)
    mag, phi = PG.seed001_trim(lam, mu, beta_TR, alpha_TR)
    mag0, phi0 = PG.seed001_trim(0 * lam, mu, beta_TR, alpha_TR)
    ratio = mag * np.cos(phi) / (mag0 * np.cos(phi0))  # α_T = |ξ_T| cos φ (HC-EQ-2a)
    G = roll.amplification_G(lam**2, np.abs(mu), beta_TR / alpha_TR, np.sign(mu))
    np.testing.assert_allclose(G, ratio, rtol=1e-10, atol=1e-12)


def _glover_printed_pdot(vehicle, cond, E_expr):
    """ṗ = ṗ0 G from the printed Eqs. 9, 11, 12, 14, 15 with the given E (Eq. 13 or ω²)."""
    chi = PG.I_X / PG.I_t
    D = (PG.F_alpha * (1 - chi) / (PG.M * PG.V) - PG.M_q / PG.I_t) / sp.sqrt(E_expr * (1 - chi))
    sign = 1 if cond.roll_rate >= 0 else -1
    G = PG.eq11_G(PG.eq12_B() / E_expr, D, PG.eq15_cot_psi0(), sign)
    return _evaluate(model(PG.eq9_pdot0() * G), vehicle, cond)


def _seed001_printed_pdot(vehicle, cond):
    """ṗ = M_X/I_X (HC-EQ-6 [D]) at the printed trim HC-EQ-3/4, μ without C_A and Magnus."""
    lam = abs(cond.roll_rate) / _p_cr(vehicle, cond)
    mu = math.copysign(
        _evaluate(PG.seed001_mu_magnitude().xreplace({s.CA: 0, **NO_MAGNUS}), vehicle, cond),
        cond.roll_rate or 1.0,
    )
    beta_TR, alpha_TR = (_evaluate(x, vehicle, cond) for x in PG.seed001_reference_trim())
    mag, phi = PG.seed001_trim(lam, mu, beta_TR, alpha_TR)
    alpha, beta = mag * math.cos(phi), mag * math.sin(phi)
    return _evaluate(PG.seed001_roll_moment(alpha, beta) / s.Ix, vehicle, cond)


def test_x3_glover_pdot_equals_seed001_trim_torque():
    """X-3: ṗ of Eqs. 9–15 equals M_X/I_X with ξ_T of HC-EQ-3 for the equivalent vehicle
    (both printed; E = ω², i.e. without the Eq. 13 product that seed 001 drops); and the
    derived ṗ equals Eqs. 9–15 (with Eq. 13) times ω²/E (erratum seed000-eq9-eq13-order)."""
    rng = np.random.default_rng(33)
    for _ in range(200):
        y = rng.choice([-1, 1]) * rng.uniform(1e-3, 1e-2)
        v = _random_vehicle(
            rng, aero={"Cm0": rng.uniform(-0.02, 0.02), "Cn0": rng.uniform(-0.02, 0.02)}
        )
        v = v.replace(y_cg=y * v.d, aero__Cm_p_beta=0.0)
        cond = FlightCondition(
            velocity=rng.uniform(1000, 7000), density=10 ** rng.uniform(-4, 0), roll_rate=1.0
        )
        lam = rng.uniform(0.0, 3.0)
        cond = cond.replace(roll_rate=rng.choice([-1, 1]) * lam * _p_cr(v, cond))
        omega2 = model(PG.omega_squared())
        g_printed = _glover_printed_pdot(v, cond, PG.omega_squared())
        assert g_printed == pytest.approx(_seed001_printed_pdot(v, cond), rel=1e-10)
        with_product = _glover_printed_pdot(v, cond, PG.eq13_E())
        factor = _evaluate(omega2 / model(PG.eq13_E()), v, cond)
        derived = roll.roll_acceleration(v, cond)
        assert derived == pytest.approx(with_product * factor, rel=1e-10)
        assert roll.amplification_parameters(v, cond).pdot == pytest.approx(derived, rel=1e-10)


def test_amplification_parameters_of_a_vehicle():
    """Eqs. 9–15 for one vehicle: consistency of the pieces and the C_m0 = 0 case (Eq. 18)."""
    v = glover_case_vehicle(Cm0=0.01, Cn0=0.002)
    cond = FlightCondition(velocity=5000.0, density=0.05, roll_rate=30.0)
    par = roll.amplification_parameters(v, cond)
    assert par.B == pytest.approx(cond.roll_rate**2 * (1 - v.Ix / v.Iy), rel=1e-14)
    assert par.E == pytest.approx(roll.stiffness_E(v, cond), rel=1e-14)
    assert par.cot_psi0 == pytest.approx(roll.cot_psi0(v, cond), rel=1e-14)
    assert par.pdot0 == pytest.approx(roll.pdot0(v, cond), rel=1e-14)
    G = roll.amplification_G(par.B_over_E, par.D, par.cot_psi0)
    assert par.G == pytest.approx(G, rel=1e-13)
    assert par.pdot == pytest.approx(par.G * par.pdot0, rel=1e-12)
    zero = v.replace(aero__Cm0=0.0)
    par0 = roll.amplification_parameters(zero, cond)
    assert par0.pdot0 == 0.0 and math.isnan(par0.G) and math.isinf(par0.cot_psi0)
    assert par0.pdot == pytest.approx(roll.roll_acceleration(zero, cond), rel=1e-12)
    with pytest.raises(ValueError, match="CY0"):
        roll.amplification_parameters(v.replace(aero__CY0=1e-3), cond)
    with pytest.raises(ValueError, match="no roll torque"):
        roll.cot_psi0(v.replace(y_cg=0.0), cond)
    with pytest.raises(ValueError, match="I_Y = I_Z"):
        roll.stiffness_E(v.replace(Iz=1.02 * v.Iy), cond)
    with pytest.raises(ValueError, match="axisymmetric"):
        roll.stiffness_E(v.replace(aero__Cn_beta=0.3), cond)


def test_gl_t4_offset_with_cm0_zero_opposes_p():
    """GL-T4 / Eq. 18: Δy with C_m0 = C_n0 = 0 always reduces |p| (g_X < 0)."""
    rng = np.random.default_rng(4)
    for _ in range(50):
        v = _random_vehicle(rng)
        v = v.replace(y_cg=rng.choice([-1, 1]) * rng.uniform(1e-3, 1e-2) * v.d, aero__Cm_p_beta=0.0)
        cond = FlightCondition(
            velocity=rng.uniform(1000, 7000), density=10 ** rng.uniform(-4, 0), roll_rate=1.0
        )
        sign = rng.choice([-1, 1])
        cond = cond.replace(roll_rate=sign * rng.uniform(0.05, 3) * _p_cr(v, cond))
        assert np.sign(roll.roll_acceleration(v, cond)) == -sign


# ---------------------------------------------------------------------------
# GL-T7: roll reversal with Δy and C_m0
# ---------------------------------------------------------------------------
def _case_with(k_target, Cm0=0.01, rho=0.05):
    """Glover's body with C_m0 and Δy, and the C_n0 giving ±D cot ψ0 = k_target at p > 0."""
    base = glover_case_vehicle(Cm0=Cm0)
    cond = FlightCondition(velocity=5000.0, density=rho, roll_rate=1.0)
    D = roll.damping_D(base, cond)
    dx = base.static_margin * base.d
    Cn0 = (base.y_cg / dx) * base.aero.CA * dx / base.d - k_target / D * Cm0  # Eq. 15
    return base.replace(aero__Cn0=Cn0), cond, D


def test_gl_t7_torque_reverses_near_resonance():
    """GL-T7 / GL-T1: with ±D cot ψ0 > 0 the torque ṗ0 G is positive below (B/E)_e and
    strongly negative at resonance, G(1) = −cot ψ0/D; the model's ṗ agrees (Eqs. 10, 11, 16)."""
    v, cond, D = _case_with(0.1)
    p_res = roll.resonance_roll_rate(v, cond)
    c = roll.cot_psi0(v, cond)
    p0 = roll.pdot0(v, cond)
    assert p0 > 0 and D * c == pytest.approx(0.1, rel=1e-12)
    X_e = float(PG.eq16_equilibrium(D, c, 1))  # printed Eq. 16
    for x, expect in ((0.5 * X_e, 1), (0.99 * X_e, 1), (1.01 * X_e, -1), (1.0, -1), (2.0, -1)):
        p = p_res * math.sqrt(x)
        got = roll.roll_acceleration(v, cond.replace(roll_rate=p))
        assert np.sign(got) == expect
        assert got == pytest.approx(p0 * float(PG.eq11_G(x, D, c, 1)), rel=1e-10)
    at_res = roll.roll_acceleration(v, cond.replace(roll_rate=p_res))
    assert at_res == pytest.approx(-p0 * c / D, rel=1e-10)
    assert roll.equilibrium_roll_rate(v, cond) == pytest.approx(p_res * math.sqrt(X_e), rel=1e-12)


def test_gl_t7_roll_rate_reversal_and_lock_in():
    """GL-T2/T3/T7: with ṗ0 < 0 and p > 0 below equilibrium the roll rate runs through zero
    and locks in at the negative-branch equilibrium of Eq. 16 (frozen flight condition)."""
    v, cond, D = _case_with(0.1, Cm0=-0.01)
    p_res = roll.resonance_roll_rate(v, cond)
    assert roll.pdot0(v, cond) < 0
    c = roll.cot_psi0(v, cond)

    def rhs(_t, y):
        return [roll.roll_acceleration(v, cond.replace(roll_rate=float(y[0])))]

    sol = solve_ivp(rhs, (0.0, 40.0), [0.5 * p_res], method="LSODA", rtol=1e-10, atol=1e-10)
    p_end = sol.y[0, -1]
    assert sol.y[0].min() < 0 < sol.y[0, 0]  # reversal
    X_e = float(PG.eq16_equilibrium(D, c, -1))  # printed Eq. 16, p < 0 branch
    assert p_end == pytest.approx(-p_res * math.sqrt(X_e), rel=1e-6)
    assert abs(rhs(0, [p_end])[0]) < 1e-6 * abs(roll.pdot0(v, cond))


# ---------------------------------------------------------------------------
# Against the full 6-DOF trim at frozen roll rate
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("lam", [0.3, 0.8, 1.5, 3.0])
def test_roll_acceleration_against_six_dof_trim(lam):
    """ṗ of the quasi-steady trim vs the roll row of the unreduced 6-DOF at its trim.

    Glover's body, C_m0 = 0.001, Δy/d = 0.00834, ε = 1°, V = 5000 m/s, ρ = 0.1 kg/m³.
    Tolerances from the neglected terms, which the amplification near resonance
    magnifies as 1/|1 − λ²|: Glover's truncation drops the drag deceleration
    (C_A against C_Nα in D; measured ≤ 2e-3 × 1/|1 − λ²|, tolerance 3e-3); with it
    kept the remainder is third order and small-angle (measured ≤ 5e-5, tolerance 2e-4).
    """
    v = glover_case_vehicle(Cm0=0.001)
    base = FlightCondition(velocity=5000.0, density=0.1, roll_rate=0.0)
    p = lam * roll.resonance_roll_rate(v, base)
    for sign in (1, -1):
        cond = base.replace(roll_rate=sign * p)
        ref, angle = six_dof_trim_roll(v, cond)
        assert angle < math.radians(1.0)
        amplification = 1 / abs(1 - lam**2)
        assert roll.roll_acceleration(v, cond) == pytest.approx(ref, rel=3e-3 * amplification)
        assert roll.roll_acceleration(v, cond, drag=True) == pytest.approx(
            ref, rel=2e-4 * amplification
        )


def test_catalogue_body_is_what_the_text_says():
    """GL-V1: the catalogue body has I_X/I_Y = 0.10 and is statically stable (E > 0)."""
    body = symrv.load_vehicle("glover_body")
    assert body.Ix / body.Iy == pytest.approx(PG.TEXT_INERTIA_RATIO)
    cond = FlightCondition(velocity=5000.0, density=0.1, roll_rate=0.0)
    assert roll.stiffness_E(body, cond) > _omega(body, cond) ** 2
