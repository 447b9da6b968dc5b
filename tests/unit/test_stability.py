"""Unit tests of symrv.stability: Routh array, Hurwitz conditions, closed-form quartic roots.

References are independent of the code under test: the printed forms of
seed 004 (Hodapp, unsymmetrical stability derivatives) Eq. 39 for the
Routh array and the stability conditions, numpy.roots, and polynomials
built from chosen roots.
"""

from __future__ import annotations

import dataclasses
import fractions

import control
import numpy as np
import pytest
import sympy
from scipy.optimize import linear_sum_assignment

import symrv
from symrv.linear import linear_model
from symrv.stability import RouthArray, hurwitz_conditions, is_stable, quartic_roots, routh_array

c, f, k, ell = sympy.symbols("c f k l")
EPS = np.finfo(float).eps


def _random_points(n, seed):
    """Seeded random values of (c, f, k, l) well away from the poles of the array."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        vals = rng.uniform(0.5, 3.0, size=4) * rng.choice([-1, 1], size=4)
        yield dict(zip((c, f, k, ell), (sympy.Rational(v) for v in vals), strict=True))


def _matched_error(roots, reference):
    """Largest distance between two root multisets under the best pairing."""
    roots, reference = np.asarray(roots), np.asarray(reference)
    cost = np.abs(roots[:, None] - reference[None, :])
    i, j = linear_sum_assignment(cost)
    return cost[i, j].max()


# ------------------------------------------------------------------ Routh array


def test_routh_array_of_general_quartic_is_seed004_eq39():
    # Seed 004 Eq. 39: rows [1, f, l], [c, k, 0], [θ1, θ2, 0], [ψ1, 0, 0], [θ2, 0, 0]
    # with θ1 = f − k/c, θ2 = l, ψ1 = k − c l/θ1.
    theta1 = f - k / c
    theta2 = ell
    psi1 = k - c * ell / theta1
    expected = [
        [1, f, ell],
        [c, k, 0],
        [theta1, theta2, 0],
        [psi1, 0, 0],
        [theta2, 0, 0],
    ]
    arr = routh_array([1, c, f, k, ell])
    assert len(arr) == 5 and arr.degree == 4 and arr.powers == (4, 3, 2, 1, 0)
    assert not arr.special_cases and arr.sign_changes is None and arr.rhp_roots is None
    for row, row_expected in zip(arr, expected, strict=True):
        assert len(row) == 3
        for got, want in zip(row, row_expected, strict=True):
            assert sympy.cancel(got - want) == 0
    # the same at seeded random points (not only by simplification)
    for point in _random_points(25, seed=4):
        for row, row_expected in zip(arr.tolist(), expected, strict=True):
            for got, want in zip(row, row_expected, strict=True):
                assert sympy.sympify(got).subs(point) == sympy.sympify(want).subs(point)
    assert arr.first_column == (1, c, arr[2][0], arr[3][0], ell)


def test_hurwitz_conditions_of_quartic_are_seed004_eq39():
    # Stable iff c, f, k, l > 0 and c f k − k² − c² l > 0 (seed 004, with Eq. 39)
    conds = hurwitz_conditions([1, c, f, k, ell])
    expected = [c, f, k, ell, c * f * k - k**2 - c**2 * ell]
    assert len(conds) == len(expected)
    for got, want in zip(conds, expected, strict=True):
        assert sympy.expand(got - want) == 0
    # Δ3 = c θ1 ψ1: the product of the Routh pivots below a0 = 1
    arr = routh_array([1, c, f, k, ell])
    assert sympy.cancel(conds[-1] - arr[1][0] * arr[2][0] * arr[3][0]) == 0


def test_hurwitz_conditions_of_cubic_and_unknown_sign_leading_coefficient():
    a0, a1, a2, a3 = sympy.symbols("a0:4")
    conds = hurwitz_conditions([a0, a1, a2, a3])
    # a0 of unknown sign: conditions of p/a0 cleared of even powers of a0
    expected = [a0 * a1, a0 * a2, a0 * a3, a1 * a2 - a0 * a3]
    for got, want in zip(conds, expected, strict=True):
        assert sympy.expand(got - want) == 0
    pos = sympy.Symbol("b", positive=True)
    assert [sympy.expand(x) for x in hurwitz_conditions([pos, a1, a2, a3])] == [
        a1,
        a2,
        a3,
        sympy.expand(a1 * a2 - pos * a3),
    ]
    # the symbolic conditions decide stability like the roots, either sign of a0
    rng = np.random.default_rng(12)
    for _ in range(300):
        vals = rng.normal(size=4)
        subs = dict(zip((a0, a1, a2, a3), vals, strict=True))
        verdict = all(float(x.subs(subs)) > 0 for x in conds)
        assert verdict == bool(np.all(np.roots(vals).real < 0))


def test_hurwitz_conditions_numeric_are_floats_and_normalise_the_sign():
    # s⁴ + s³ + 2s² + 2s + 3: c f k − k² − c² l = 4 − 4 − 3 = −3
    assert hurwitz_conditions([1, 1, 2, 2, 3]) == [1.0, 2.0, 2.0, 3.0, -3.0]
    assert hurwitz_conditions([-1, -1, -2, -2, -3]) == [1.0, 2.0, 2.0, 3.0, -3.0]
    conds = hurwitz_conditions(np.array([2.0, 3.0, 1.0]))
    assert conds == [3.0, 1.0] and all(type(x) is float for x in conds)
    assert hurwitz_conditions([3, 4]) == [4.0]


def test_degree_zero_is_vacuously_stable():
    arr = routh_array([5])
    assert arr.rows == ((5,),) and arr.sign_changes == 0 and arr.rhp_roots == 0
    assert is_stable([5]) and is_stable([-2.5])
    assert hurwitz_conditions([5]) == []
    assert hurwitz_conditions([sympy.Symbol("x")]) == []


def test_routh_array_behaves_like_a_list_of_rows_and_is_frozen():
    arr = routh_array([1, 2, 3, 4])
    assert isinstance(arr, RouthArray)
    assert arr.tolist() == [[1, 3], [2, 4], [1, 0], [4, 0]]
    assert [list(r) for r in arr] == arr.tolist()
    assert arr[2][0] == 1 and arr[-1] == (4, 0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        arr.degree = 7  # type: ignore[misc]


def test_float_coefficients_are_converted_exactly():
    arr = routh_array([1, 0.1, 0.2])
    assert arr[1][0] == sympy.Rational(0.1)  # the binary value of 0.1 ...
    assert arr[1][0] != sympy.Rational(1, 10)  # ... not one tenth
    assert arr.coefficients == (1, sympy.Rational(0.1), sympy.Rational(0.2))
    # Fractions, NumPy scalars and Decimals are accepted and exact too
    arr2 = routh_array([fractions.Fraction(1, 3), np.float32(0.5), np.int64(2)])
    assert arr2[0][0] == sympy.Rational(1, 3) and arr2[1][0] == sympy.Rational(1, 2)


@pytest.mark.parametrize("delta", [2.0**-45, -(2.0**-45)])
def test_is_stable_is_exact_next_to_the_imaginary_axis(delta):
    # (s² + 2δ s + 1)(s + 1) = s³ + (1 + 2δ)s² + (1 + 2δ)s + 1 with δ = ±2⁻⁴⁵,
    # exactly representable: roots −δ ± i√(1 − δ²) and −1, by construction
    coeffs = [1.0, 1.0 + 2 * delta, 1.0 + 2 * delta, 1.0]
    assert is_stable(coeffs) == (delta > 0)
    conds = hurwitz_conditions(coeffs)
    assert all(x > 0 for x in conds) == (delta > 0)
    assert routh_array(coeffs).rhp_roots == (0 if delta > 0 else 2)


def test_zero_pivot_with_imaginary_axis_roots_exact_counts():
    # (s² + 1)(s − 1)(s² + s + 2) = s⁵ + 2s³ − 2s² + s − 2: roots ±i, 1 and
    # (−1 ± i√7)/2. The zero pivot (a1 = 0) comes before the zero row would, so
    # the ε method counts three sign changes; the exact counts are kept apart.
    coeffs = [1, 0, 2, -2, 1, -2]
    assert np.allclose(np.polymul(np.polymul([1, 0, 1], [1, -1]), [1, 1, 2]), coeffs)
    arr = routh_array(coeffs)
    assert arr.epsilon_pivots == (1,) and arr.special_cases
    assert arr.sign_changes == 3
    assert (arr.rhp_roots, arr.imaginary_axis_roots, arr.lhp_roots) == (1, 2, 2)
    assert not is_stable(coeffs)


@pytest.mark.parametrize(
    ("coeffs", "eps_rows"),
    [
        ([1, 0, 2, 0, 0, 0, 0, -1, 1, -1, -1], (1, 3)),
        ([1, 0, 0, 0, 0, 0, 1, -1, 1, -1], (1, 2, 3)),
        ([1, 0, 0, 0, 0, 0, -1, 2, -1, 2], (1, 2, 3)),
    ],
)
def test_several_zero_pivots_take_the_iterated_limit(coeffs, eps_rows):
    # One ε per zero pivot, the newest going to zero first. (One shared ε, or
    # the limits in the other order, miscount the first two of these.) The
    # roots are ≥ 0.05 away from the imaginary axis, so numpy's signs are sure.
    roots = np.roots(coeffs)
    assert np.min(np.abs(roots.real)) > 0.05
    arr = routh_array(coeffs)
    assert arr.epsilon_pivots == eps_rows and len(arr.epsilons) == len(eps_rows)
    assert arr.sign_changes == arr.rhp_roots == int(np.sum(roots.real > 0))
    assert arr.imaginary_axis_roots == 0


def test_epsilon_symbol_names():
    d = sympy.Symbol("d", positive=True)
    assert routh_array([1, 0, 1, 1], eps=d).epsilons == (d,)
    eps = sympy.Symbol("epsilon", positive=True)
    arr = routh_array([1, 0, eps, 1])  # the coefficients already use "epsilon"
    assert arr.epsilon_pivots == (1,) and arr.epsilons[0] != eps
    # symbolic zero pivot: row 2 is (ε f − k)/ε
    sym = routh_array([1, 0, f, k, ell])
    e0 = sym.epsilons[0]
    assert sym.epsilon_pivots == (1,)
    assert sympy.cancel(sym[2][0] - (e0 * f - k) / e0) == 0
    with pytest.raises(TypeError, match="eps must be a SymPy Symbol"):
        routh_array([1, 0, 1, 1], eps=1e-9)


def test_irrational_sympy_numbers():
    coeffs = [1, sympy.sqrt(2), 2, sympy.sqrt(2), 3]
    arr = routh_array(coeffs)
    roots = np.roots([float(x) for x in coeffs])
    assert arr.sign_changes == int(np.sum(roots.real > 0)) == 2
    assert not is_stable(coeffs)
    # Δ3 = c f k − k² − c² l with c = k = √2, f = 2, l = 3: 4 − 2 − 6
    assert hurwitz_conditions(coeffs)[-1] == pytest.approx(-4.0, rel=1e-15)


# ------------------------------------------------------------------ input validation

BAD_INPUTS = [
    ([], ValueError, "empty"),
    ([0, 1, 2], ValueError, "leading coefficient"),
    ([0.0, 1.0], ValueError, "leading coefficient"),
    ([1, float("nan"), 2], ValueError, "coefficient 1 is not finite"),
    ([1, 2, float("inf")], ValueError, "coefficient 2 is not finite"),
    ([1, sympy.oo], ValueError, "not finite"),
    ([1, 1 + 2j, 3], ValueError, "coefficient 1 is complex"),
    ([1, np.complex128(1 + 1e-17j)], ValueError, "complex"),
    ([1, sympy.I], ValueError, "complex"),
    ([1, "2", 3], TypeError, "coefficient 1 is str"),
    ([1, None], TypeError, "coefficient 1 is NoneType"),
    ([1, [2, 3]], TypeError, "coefficient 1 is list"),
    ([True, 1], TypeError, "boolean"),
    ("123", TypeError, "sequence"),
    ({1: 2}, TypeError, "sequence"),
    (3.0, TypeError, "sequence"),
    (np.ones((2, 2)), ValueError, "one-dimensional"),
    ([1, sympy.Eq(sympy.Symbol("x"), 1)], TypeError, "not an expression"),
]


@pytest.mark.parametrize("func", [routh_array, hurwitz_conditions, is_stable])
@pytest.mark.parametrize(("coeffs", "error", "message"), BAD_INPUTS)
def test_bad_input_is_refused_clearly(func, coeffs, error, message):
    with pytest.raises(error, match=message):
        func(coeffs)


@pytest.mark.parametrize(("coeffs", "error", "message"), BAD_INPUTS)
def test_bad_input_is_refused_clearly_by_quartic_roots(coeffs, error, message):
    with pytest.raises(error, match=message):
        quartic_roots(coeffs)


def test_numeric_only_functions_refuse_symbols():
    with pytest.raises(TypeError, match="must be numbers"):
        is_stable([1, c, 1])
    with pytest.raises(TypeError, match="must be numbers"):
        quartic_roots([1, c, f, k, ell])


@pytest.mark.parametrize("coeffs", [[1, 2, 3, 4], [1, 2, 3, 4, 5, 6], [0, 1, 2, 3, 4]])
def test_quartic_roots_needs_a_quartic(coeffs):
    with pytest.raises(ValueError, match=r"expected 5 coefficients|leading coefficient"):
        quartic_roots(coeffs)


def test_complex_with_zero_imaginary_part_is_accepted():
    assert is_stable([1 + 0j, 2.0 + 0j, 1])


# ------------------------------------------------------------------ quartic roots


def _random_quartic(rng, kind):
    """Coefficients of a random quartic of one of five families."""
    if kind == 0:
        return rng.normal(size=5)
    if kind == 1:  # two complex pairs, magnitudes up to 10⁴ apart
        m1 = 10 ** rng.uniform(-3, 3)
        m2 = m1 * 10 ** rng.uniform(-4, 4)
        r1 = m1 * np.exp(1j * rng.uniform(0, np.pi))
        r2 = m2 * np.exp(1j * rng.uniform(0, np.pi))
        roots = [r1, r1.conjugate(), r2, r2.conjugate()]
    elif kind == 2:  # four real roots over six decades
        roots = 10 ** rng.uniform(-3, 3, size=4) * rng.choice([-1, 1], size=4)
    elif kind == 3:  # a complex pair and two real roots
        r1 = 10 ** rng.uniform(-3, 3) * np.exp(1j * rng.uniform(0, np.pi))
        reals = 10 ** rng.uniform(-3, 3, size=2) * rng.choice([-1, 1], size=2)
        roots = [r1, r1.conjugate(), *reals]
    else:  # re-entry-like slow and fast modes, frequency ratio 10..10⁴, any scale
        scale = 10 ** rng.uniform(-3, 3)
        lam_s, lam_f = rng.uniform(-0.2, 0.2, size=2)
        w_s = rng.uniform(1, 10)
        w_f = w_s * 10 ** rng.uniform(1, 4)
        roots = scale * np.array(
            [lam_s + 1j * w_s, lam_s - 1j * w_s, lam_f + 1j * w_f, lam_f - 1j * w_f]
        )
    return np.poly(roots).real * rng.uniform(0.1, 10) * rng.choice([-1, 1])


def _assert_conjugate_structure(roots):
    assert roots.shape == (4,) and roots.dtype == complex
    for r in roots:
        if r.imag != 0:
            assert np.sum(roots == r.conjugate()) == np.sum(roots == r)


def test_quartic_roots_match_numpy_on_2000_random_quartics():
    # Target: 1e-9 relative to the largest root magnitude. The families avoid
    # near-multiple roots, where numpy.roots itself is only accurate to
    # ≈ eps/separation; measured agreement is ≈ 1e-11 at worst.
    rng = np.random.default_rng(2024)
    worst = 0.0
    for n in range(2000):
        p = _random_quartic(rng, n % 5)
        ours, ref = quartic_roots(p), np.roots(p)
        _assert_conjugate_structure(ours)
        err = _matched_error(ours, ref) / np.max(np.abs(ref))
        worst = max(worst, err)
    assert worst < 1e-9


def _rv(slow, fast):
    return [slow, np.conj(slow), fast, np.conj(fast)]


HARD_CASES = {
    # re-entry vehicle: slow 0.1 ± 5i, fast −0.1 ± 500i, and scalings of it
    **{
        f"rv_x{s:g}": np.array(_rv(0.1 + 5j, -0.1 + 500j)) * s
        for s in (1e-6, 1e-3, 1.0, 1e3, 1e6, 1e30)
    },
    "rv_ratio_1e4": _rv(0.01 + 0.05j, -0.1 + 500j),  # magnitudes 10⁴ apart
    "rv_ratio_1e4_unstable_fast": _rv(-0.002 + 0.05j, 0.003 + 500j),
    "a_to_zero_same_real_parts": _rv(-0.1 + 5j, -0.1 + 500j),  # Q = 0 exactly
    "a_tiny_nearly_same_real_parts": _rv(-0.1 + 5j, -0.1 + 1e-9 + 500j),
    "biquadratic_real": [1, -1, 2, -2],
    "biquadratic_imaginary": [5j, -5j, 500j, -500j],
    "real_spread": [1e-3, 1, 10, 1e3],
    "real_spread_signs": [-1e-3, 2, -30, 4e3],
    "pair_and_reals": [-1 + 2j, -1 - 2j, 1e-2, -1e2],
    "huge_tiny_and_middle_pair": [-1.7e7, -2.4 + 0.8j, -2.4 - 0.8j, -3.4e-6],
    "one_huge_three_small": [6.7e5, -7.3e-3, -1.8e-6, 4e-5],
    "zero_root": [0, -1, -2, -3],
    "zero_root_spread": [0, 1e-6, 1, 1e6],
    "two_zero_roots_imaginary_pair": [0, 0, 1j, -1j],
}


@pytest.mark.parametrize("name", list(HARD_CASES))
def test_quartic_roots_hard_cases(name):
    roots = np.asarray(HARD_CASES[name], dtype=complex)
    p = np.poly(roots).real
    ours = quartic_roots(p)
    _assert_conjugate_structure(ours)
    scale = np.max(np.abs(roots))
    # Simple, well-separated roots: the rounded coefficients move them by only
    # a few eps, numpy.roots is accurate to ≈6e-16 of the largest root and
    # the closed form to ≈2e-16 (measured). The target is 1e-9; 1e-12 is
    # asserted so that a loss of accuracy shows long before the target is hit.
    assert _matched_error(ours, np.roots(p)) <= 1e-12 * scale
    assert _matched_error(ours, roots) <= 1e-12 * scale


def test_quartic_roots_keep_small_roots_relatively_accurate():
    # slow mode 10⁴ below the fast one: the slow damping 0.01 must come out to
    # many digits, not only to 1e-9 of the fast frequency
    roots = _rv(0.01 + 0.05j, -0.1 + 500j)
    ours = quartic_roots(np.poly(roots).real)
    slow = ours[np.argmin(np.abs(ours))]
    assert slow.real == pytest.approx(0.01, rel=1e-9)
    assert abs(slow.imag) == pytest.approx(0.05, rel=1e-9)


# Repeated roots. A j-fold root is determined only to about eps^(1/j)
# relative by floating-point coefficients (whatever the method), hence the
# tolerances; with small integer coefficients the closed form is exact.
REPEATED = [
    ([-0.3, -0.3, 1.7 + 0.9j, 1.7 - 0.9j], 2),
    ([0.1 + 5j, 0.1 - 5j, 0.1 + 5j, 0.1 - 5j], 2),
    ([-0.7, -0.7, -0.7, -0.7], 4),
    ([-1, -1, -1, -1], 4),
    ([-1, -1, -2, -2], 2),
    ([1j, -1j, 1j, -1j], 2),
    ([-1 + 2j, -1 - 2j, -1 + 2j, -1 - 2j], 2),
    ([0, 0, -1, -1], 2),
    ([0, 0, 0, 0], 4),
    ([-3, -3, -3, 2], 3),
]


@pytest.mark.parametrize(("roots", "multiplicity"), REPEATED)
def test_quartic_roots_repeated_roots(roots, multiplicity):
    roots = np.asarray(roots, dtype=complex)
    p = np.real(np.poly(roots))
    ours = quartic_roots(p)
    _assert_conjugate_structure(ours)
    scale = max(1.0, np.max(np.abs(roots)))
    assert _matched_error(ours, roots) <= 10 * EPS ** (1 / multiplicity) * scale


@pytest.mark.parametrize("lead", [1.0, -1.0, 3.7, -2e-8, 5e12])
def test_quartic_roots_leading_coefficient_is_normalised(lead):
    roots = np.array(_rv(0.1 + 5j, -0.1 + 500j))
    ours = quartic_roots(lead * np.poly(roots).real)
    assert _matched_error(ours, roots) <= 1e-12 * 500


def test_quartic_roots_order_and_types():
    ours = quartic_roots([1, 0, -5, 0, 4])  # (m² − 1)(m² − 4)
    assert list(ours) == [-2, 2, -1, 1]
    assert all(r.imag == 0 and np.signbit(r.imag) == 0 for r in ours)
    pair = quartic_roots(np.poly(_rv(-0.1 + 5j, -1 + 50j)).real)
    assert pair[0].imag > 0 and pair[1] == pair[0].conjugate()
    assert abs(pair[0]) > abs(pair[2])
    assert np.array_equal(quartic_roots([2, 0, 0, 0, 0]), np.zeros(4, dtype=complex))


def test_a_numeric_array_prints_as_numbers_not_rationals():
    """Float input is kept exact inside, but printed to 6 significant digits."""
    array = routh_array([1.0, 0.3, 2.5, 0.1, 0.7])
    shown = repr(array)
    assert "/" not in shown
    b1 = (0.3 * 2.5 - 0.1) / 0.3  # the s^2 pivot, by hand
    c1 = (b1 * 0.1 - 0.3 * 0.7) / b1
    assert f"first_column=(1, 0.3, {b1:.6g}, {c1:.6g}, 0.7)" in shown
    assert "rhp_roots=0" in shown
    table = str(array).splitlines()
    assert [line.split()[0] for line in table[:5]] == ["s^4", "s^3", "s^2", "s^1", "s^0"]
    assert table[2].split()[1:] == [f"{b1:.6g}", "0.7", "0"]
    assert table[-1].startswith("0 sign change(s)")


def test_a_symbolic_array_prints_its_expressions():
    c = sympy.Symbol("c")
    assert (
        repr(routh_array([1, c, 2, 1]))
        == "RouthArray(degree=3, first_column=(1, c, (2*c - 1)/c, 1))"
    )


def test_damping_agrees_with_python_control():
    """ω_n and ζ of every root against control.damp of the same state space (its own
    eigenvalue and damping code), and the amplitude times from σ by hand."""
    cond = symrv.FlightCondition(velocity=6000.0, density=0.02, roll_rate=10.0)
    model = linear_model(symrv.load_vehicle("rvrtv_g115"), cond)
    ours = model.damp()
    wn, zeta, poles = control.damp(model.to_statespace(), doprint=False)
    order = np.lexsort((poles.real, poles.imag))
    ref = np.lexsort((ours.roots.real, ours.roots.imag))
    np.testing.assert_allclose(ours.wn[ref], wn[order], rtol=1e-9)
    np.testing.assert_allclose(ours.zeta[ref], zeta[order], rtol=1e-8)
    sigma = ours.roots.real
    np.testing.assert_allclose(ours.t_half, np.where(sigma < 0, np.log(2) / -sigma, np.nan))
    assert np.all(np.isnan(ours.t_double[sigma < 0]))
