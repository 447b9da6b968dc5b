"""Property tests of symrv.stability: Routh/Hurwitz verdicts against the roots.

Three families of polynomials, degrees 1–10:

- random coefficients, compared with the signs of numpy's roots;
- chosen roots (real roots and complex pairs off the imaginary axis),
  compared with numpy's roots and with the construction;
- products of small integer factors, whose root locations are known exactly
  by construction (including roots on the imaginary axis, roots symmetric
  about the origin, zero pivots and vanishing rows).

numpy's roots are eigenvalues of the companion matrix and carry rounding
errors of about eps·‖C‖·κ (κ the eigenvalue condition number, large for
clustered roots). Polynomials with a root whose real part is within that
error (times a safety factor) of the imaginary axis are excluded from the
comparisons with numpy: there the sign of a floating-point root means
nothing. The integer family needs no exclusion.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from symrv.stability import hurwitz_conditions, is_stable, routh_array

EPS = np.finfo(float).eps


def _numpy_roots_with_reliable_signs(coeffs):
    """numpy.roots, or None when the sign of some root's real part is not reliable.

    The error bound of each root is the first-order eigenvalue perturbation
    bound eps·‖B‖_F·κ_i of the companion matrix B scaled to roots of order
    one, times 10³ for safety, plus 1e-9 of the largest root (a floor for the
    relative distance to the axis).
    """
    coeffs = np.asarray(coeffs, dtype=float)
    roots = np.roots(coeffs)
    n = len(coeffs) - 1
    if n == 0:
        return roots
    # companion matrix of the polynomial in w = s/σ, σ a power of two near the
    # root magnitude (a diagonal similarity, like LAPACK's balancing)
    monic = coeffs[1:] / coeffs[0]
    nonzero = [np.log2(abs(a)) / i for i, a in enumerate(monic, start=1) if a != 0]
    sigma = 2.0 ** round(max(nonzero)) if nonzero else 1.0
    companion = np.diag(np.ones(n - 1), -1)
    companion[0, :] = -monic / sigma ** np.arange(1, n + 1)
    w, vl, vr = scipy.linalg.eig(companion, left=True, right=True)
    w = w * sigma
    dots = np.abs(np.sum(vl.conj() * vr, axis=0))  # eigenvectors have unit 2-norm
    kappa = 1.0 / np.maximum(dots, 1e-300)
    bound = 1e3 * EPS * np.linalg.norm(companion) * kappa * sigma
    scale = max(1.0, float(np.max(np.abs(w))))
    for r in roots:
        i = int(np.argmin(np.abs(w - r)))
        if abs(r.real) <= bound[i] + 1e-9 * scale:
            return None
    return roots


def _check_against_roots(coeffs, roots):
    rhp = int(np.sum(roots.real > 0))
    stable = rhp == 0
    arr = routh_array(coeffs)
    assert is_stable(coeffs) == stable
    assert all(x > 0 for x in hurwitz_conditions(coeffs)) == stable
    assert arr.rhp_roots == rhp and arr.imaginary_axis_roots == 0
    if not arr.special_cases:
        assert arr.sign_changes == rhp
    return arr


# ------------------------------------------------------------------ random coefficients

_magnitudes = st.floats(min_value=1e-3, max_value=1e3, allow_nan=False, allow_infinity=False)
# zeros come from the small-integer branch (zero pivots and vanishing rows are
# exercised exhaustively by the integer-factor family below)
_coefficient = st.one_of(
    _magnitudes,
    _magnitudes.map(lambda x: -x),
    st.integers(min_value=-5, max_value=5).map(float),
)


@st.composite
def random_polynomials(draw):
    degree = draw(st.integers(min_value=1, max_value=10))
    lead = draw(_coefficient.filter(lambda x: x != 0.0))
    return [lead, *draw(st.lists(_coefficient, min_size=degree, max_size=degree))]


@settings(max_examples=1200, deadline=None)
@given(random_polynomials())
def test_verdicts_agree_with_numpy_roots_random_coefficients(coeffs):
    roots = _numpy_roots_with_reliable_signs(coeffs)
    assume(roots is not None)
    _check_against_roots(coeffs, roots)


# ------------------------------------------------------------------ chosen roots

_real_part = st.floats(min_value=0.05, max_value=10.0).flatmap(lambda x: st.sampled_from([x, -x]))
_imag_part = st.floats(min_value=0.0, max_value=10.0)


@st.composite
def polynomials_from_roots(draw):
    """(coefficients, constructed roots): real roots and conjugate pairs off the axis."""
    degree = draw(st.integers(min_value=1, max_value=10))
    roots: list[complex] = []
    while len(roots) < degree:
        re = draw(_real_part)
        if degree - len(roots) >= 2 and draw(st.booleans()):
            im = draw(_imag_part)
            roots += [complex(re, im), complex(re, -im)]
        else:
            roots.append(complex(re))
    scale = draw(st.sampled_from([1e-2, 1.0, 1e2]))
    lead = draw(st.sampled_from([1.0, -1.0, 3.5, -0.25]))
    roots_arr = np.array(roots) * scale
    coeffs = lead * np.real(np.poly(roots_arr))
    return [float(x) for x in coeffs], roots_arr


@settings(max_examples=1000, deadline=None)
@given(polynomials_from_roots())
def test_verdicts_agree_with_numpy_roots_chosen_roots(data):
    coeffs, constructed = data
    roots = _numpy_roots_with_reliable_signs(coeffs)
    assume(roots is not None)
    # where numpy's signs are reliable they are those of the construction
    assert int(np.sum(roots.real > 0)) == int(np.sum(constructed.real > 0))
    _check_against_roots(coeffs, roots)


# ------------------------------------------------------------------ exact integer factors


def _polymul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


_linear = st.integers(min_value=-3, max_value=3).map(lambda r: ("lin", r))
_quadratic = st.tuples(
    st.integers(min_value=-3, max_value=3), st.integers(min_value=-4, max_value=4)
).map(lambda bc: ("quad", *bc))


@st.composite
def integer_factor_polynomials(draw):
    """Integer polynomial and its exact (rhp, imaginary-axis) root counts.

    Factors s − r (r = 0 is a root on the axis) and s² + b s + c: for c < 0 one
    root in each half plane; c = 0 roots 0 and −b; c > 0 both roots with real
    part of the sign of −b (b = 0: ±i√c on the axis).
    """
    degree = draw(st.integers(min_value=1, max_value=10))
    poly, rhp, axis = [1], 0, 0
    while len(poly) - 1 < degree:
        kind = draw(_linear if len(poly) == degree else st.one_of(_linear, _quadratic))
        if kind[0] == "lin":
            r = kind[1]
            poly = _polymul(poly, [1, -r])
            rhp += r > 0
            axis += r == 0
        else:
            _, b, c = kind
            poly = _polymul(poly, [1, b, c])
            if c < 0:
                rhp += 1
            elif c == 0:
                rhp += b < 0
                axis += 1 + (b == 0)
            elif b < 0:
                rhp += 2
            elif b == 0:
                axis += 2
    lead = draw(st.sampled_from([1, -1, 2, -3]))
    return [lead * x for x in poly], rhp, axis


@settings(max_examples=1500, deadline=None)
@given(integer_factor_polynomials())
def test_exact_root_counts_integer_factors(data):
    coeffs, rhp, axis = data
    stable = rhp == 0 and axis == 0
    arr = routh_array(coeffs)
    assert (arr.rhp_roots, arr.imaginary_axis_roots) == (rhp, axis)
    assert is_stable(coeffs) == stable
    assert all(x > 0 for x in hurwitz_conditions(coeffs)) == stable
    if axis:
        # roots on the axis are symmetric about the origin: always a special case
        assert arr.special_cases
    if not arr.special_cases or not arr.epsilon_pivots or axis == 0:
        # the sign-change count is the number of right-half-plane roots, also
        # with ε pivots unless those meet imaginary-axis roots
        assert arr.sign_changes == rhp
    # the same polynomial as floats gives the same exact answers
    assert routh_array([float(x) for x in coeffs]).rhp_roots == rhp


@settings(max_examples=300, deadline=None)
@given(integer_factor_polynomials())
def test_auxiliary_polynomials_divide_the_polynomial(data):
    coeffs, _, _ = data
    arr = routh_array(coeffs)
    for aux in arr.auxiliary_polynomials:
        aux_f = np.array([float(x) for x in aux])
        assert aux_f[0] != 0
        # roots of the auxiliary polynomial are symmetric about the origin:
        # A(−s) = ±A(s), i.e. every other coefficient vanishes
        assert all(x == 0 for x in aux[1::2])
        _, remainder = np.polydiv(np.array(coeffs, dtype=float), aux_f)
        assert np.allclose(remainder, 0.0, atol=1e-6 * np.max(np.abs(coeffs)))


# ------------------------------------------------------------------ constructed special cases

SPECIAL_CASES = [
    # (coefficients, expected epsilon_pivots, expected auxiliary_rows, rhp, axis)
    # s⁴ + s³ + 2s² + 2s + 3: row 2 pivot 2 − 2/1 = 0; two roots in Re s > 0
    ([1, 1, 2, 2, 3], (2,), (), 2, 0),
    # s⁵ + 2s⁴ + 24s³ + 48s² − 25s − 50 = (s + 2)(s² − 1)(s² + 25): row 2 vanishes
    ([1, 2, 24, 48, -25, -50], (), (2,), 1, 2),
    # s⁴ + 5s² + 4 = (s² + 1)(s² + 4): row 1 vanishes, four roots on the axis
    ([1, 0, 5, 0, 4], (), (1,), 0, 4),
]


@pytest.mark.parametrize(("coeffs", "eps_rows", "aux_rows", "rhp", "axis"), SPECIAL_CASES)
def test_constructed_special_cases_are_flagged_and_decided(coeffs, eps_rows, aux_rows, rhp, axis):
    roots = np.roots(coeffs)
    # the reference counts, from numpy's roots (these roots are simple and far
    # from ambiguous: |Re| is 0 to round-off or ≥ 0.1)
    assert int(np.sum(roots.real > 1e-9)) == rhp
    assert int(np.sum(np.abs(roots.real) <= 1e-9)) == axis
    arr = routh_array(coeffs)
    assert arr.epsilon_pivots == eps_rows
    assert arr.auxiliary_rows == aux_rows
    assert arr.special_cases
    assert arr.sign_changes == rhp
    assert (arr.rhp_roots, arr.imaginary_axis_roots) == (rhp, axis)
    assert not is_stable(coeffs)
    assert not all(x > 0 for x in hurwitz_conditions(coeffs))


def test_zero_row_auxiliary_polynomial_is_the_symmetric_factor():
    arr = routh_array([1, 2, 24, 48, -25, -50])
    # row 1 = [2, 48, −50]: A(s) = 2s⁴ + 48s² − 50 = 2(s² − 1)(s² + 25)
    assert arr.auxiliary_polynomials == ((2, 0, 48, 0, -50),)
    assert np.allclose(
        np.sort_complex(np.roots([2, 0, 48, 0, -50])), np.sort_complex([-5j, -1, 1, 5j])
    )
    # replaced by A'(s) = 8s³ + 96s
    assert arr[2] == (8, 96, 0)
    arr = routh_array([1, 0, 5, 0, 4])
    assert arr.auxiliary_polynomials == ((1, 0, 5, 0, 4),)
    assert arr[1] == (4, 10, 0)


def test_zero_pivot_epsilon_limit():
    arr = routh_array([1, 1, 2, 2, 3])
    eps = arr.epsilons[0]
    assert arr[2][0] == eps
    # ψ = (2ε − 3)/ε → −∞ as ε → 0⁺: the signs are + + + − +
    assert arr.first_column_signs == (1, 1, 1, -1, 1)
    assert float(arr[3][0].subs(eps, 1e-6)) < 0
