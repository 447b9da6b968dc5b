r"""Stability of real polynomials: Routh array, Hurwitz conditions, quartic roots.

Generic tools for characteristic polynomials given **highest power first**,
``[a0, a1, ..., an]`` for :math:`a_0 s^n + a_1 s^{n-1} + \dots + a_n`. The
coefficients may be numbers or SymPy expressions (the Routh array and the
Hurwitz conditions work symbolically; :func:`is_stable` and
:func:`quartic_roots` need numbers).

- :func:`routh_array` — the Routh array with the two special cases handled
  and flagged: a zero first-column pivot (ε method, evaluated in the limit
  ε → 0⁺) and a vanishing row (auxiliary polynomial). Seed 004 (Hodapp,
  unsymmetrical stability derivatives) Eq. 39 is the quartic case.
- :func:`hurwitz_conditions` — the expressions that must all be positive for
  every root to lie in the open left half plane (seed 004 Eq. 39 for the
  quartic: c, f, k, ℓ > 0 and cfk − k² − c²ℓ > 0).
- :func:`is_stable` — the exact numeric verdict.
- :func:`quartic_roots` — the four roots of a real quartic in closed form by
  the depressed quartic and Ferrari's resolvent cubic (seed 004 Eqs. 19–25).

Exact arithmetic
----------------
Numeric coefficients are converted to exact rationals before any Routh or
Hurwitz computation: a Python or NumPy float ``x`` becomes
``sympy.Rational(x)``, the exact value of its binary representation (so
``0.1`` is :math:`3602879701896397/2^{55}`, not 1/10). Every "is this entry
zero?" decision and every sign is therefore exact for the polynomial whose
coefficients are exactly the given floating-point numbers: there is no
tolerance anywhere in the Routh array, the Hurwitz determinants or
:func:`is_stable`.

Validation
----------
Coefficients must be a non-empty one-dimensional sequence of real numbers
(``int``, ``float``, NumPy scalars, :class:`fractions.Fraction`,
:class:`decimal.Decimal`) or real SymPy expressions. An empty sequence, a
zero leading coefficient, NaN or infinite values and complex values raise
:class:`ValueError`; anything else (strings, ``None``, booleans, nested
sequences) raises :class:`TypeError`. The message names the offending
coefficient by its index. A complex value is accepted only when its
imaginary part is exactly zero.

A polynomial of degree 0 (one non-zero constant) has no roots: it is stable
vacuously, its Routh array is the single row ``[a0]`` with no sign change
and its list of Hurwitz conditions is empty.
"""

from __future__ import annotations

import cmath
import decimal
import fractions
import itertools
import math
import numbers
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy

__all__ = [
    "RouthArray",
    "epicyclic_modes",
    "hurwitz_conditions",
    "is_stable",
    "quartic_roots",
    "routh_array",
]

_NON_FINITE = (sympy.nan, sympy.zoo, sympy.oo, -sympy.oo)


# --------------------------------------------------------------------------- input


def _coerce_coefficient(value: Any, index: int, caller: str) -> sympy.Expr:
    """Return one coefficient as an exact SymPy expression, or raise."""
    where = f"{caller}: coefficient {index}"
    if isinstance(value, bool | np.bool_):
        raise TypeError(f"{where} is a boolean ({value!r}); expected a real number")
    if isinstance(value, sympy.Basic):
        if not isinstance(value, sympy.Expr):
            raise TypeError(
                f"{where} is a SymPy {type(value).__name__}, not an expression; "
                "expected a real number or a real SymPy expression"
            )
        if value.has(*_NON_FINITE):
            raise ValueError(f"{where} is not finite ({value})")
        if value.has(sympy.I) or value.is_extended_real is False:
            raise ValueError(
                f"{where} is complex ({value}); characteristic polynomials here have real "
                "coefficients"
            )
        if isinstance(value, sympy.Float):
            return sympy.Rational(value)
        return value
    if isinstance(value, int | np.integer):
        return sympy.Integer(int(value))
    if isinstance(value, float | np.floating):
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"{where} is not finite ({x!r})")
        return sympy.Rational(x)
    if isinstance(value, complex | np.complexfloating):
        z = complex(value)
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            raise ValueError(f"{where} is not finite ({z!r})")
        if z.imag != 0.0:
            raise ValueError(
                f"{where} is complex ({z!r}); characteristic polynomials here have real "
                "coefficients (pass the real part if the imaginary part is round-off)"
            )
        return sympy.Rational(z.real)
    if isinstance(value, fractions.Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, decimal.Decimal):
        if not value.is_finite():
            raise ValueError(f"{where} is not finite ({value!r})")
        num, den = value.as_integer_ratio()
        return sympy.Rational(num, den)
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"{where} is not finite ({x!r})")
        return sympy.Rational(x)
    raise TypeError(
        f"{where} is {type(value).__name__} ({value!r}); expected a real number or a real "
        "SymPy expression"
    )


def _coefficients(coeffs: Any, caller: str) -> tuple[list[sympy.Expr], bool]:
    """Validate a coefficient sequence; return exact coefficients and "all numeric"."""
    if isinstance(coeffs, str | bytes | Mapping | set | frozenset):
        raise TypeError(
            f"{caller}: coefficients must be a sequence of numbers or SymPy expressions, "
            f"got {type(coeffs).__name__}"
        )
    if isinstance(coeffs, sympy.Poly):
        items: list[Any] = list(coeffs.all_coeffs())
    elif isinstance(coeffs, np.ndarray):
        if coeffs.ndim != 1:
            raise ValueError(
                f"{caller}: coefficients must be one-dimensional, got an array of shape "
                f"{coeffs.shape}"
            )
        items = list(coeffs)
    elif isinstance(coeffs, Iterable):
        items = list(coeffs)
    else:
        raise TypeError(
            f"{caller}: coefficients must be a sequence (highest power first), got "
            f"{type(coeffs).__name__}"
        )
    if not items:
        raise ValueError(f"{caller}: empty coefficient list; a polynomial needs at least one")
    exact = [_coerce_coefficient(v, i, caller) for i, v in enumerate(items)]
    if _is_zero(exact[0]):
        raise ValueError(
            f"{caller}: leading coefficient (highest power, index 0) is zero; remove leading "
            "zeros so that the degree is unambiguous"
        )
    numeric = all(not e.free_symbols for e in exact)
    return exact, numeric


def _is_zero(e: sympy.Expr) -> bool:
    """Exact zero test for rationals; identical vanishing for expressions."""
    if e.is_Rational:
        return e == 0
    if e == 0:
        return True
    if e.is_number:
        z = e.is_zero
        if z is None:
            z = e.equals(0)
        return bool(z)
    return sympy.cancel(e) == 0


# --------------------------------------------------------------------------- Routh array


@dataclass(frozen=True)
class RouthArray:
    r"""Routh array of a real polynomial, with the special cases flagged.

    Behaves like the list of rows: ``len(array)``, ``array[i]`` (a tuple, row
    ``i`` belonging to the power :math:`s^{n-i}`), iteration over rows and
    :meth:`tolist`. Every row has ``n // 2 + 1`` entries, padded with zeros.

    Attributes
    ----------
    rows : tuple of tuple of sympy.Expr
        The array. Numeric input gives exact SymPy rationals, or rational
        functions of the ε symbols below after a zero pivot.
    coefficients : tuple of sympy.Expr
        The polynomial's coefficients as used (exact), highest power first.
    degree : int
        Degree n of the polynomial (the array has n + 1 rows).
    first_column : tuple of sympy.Expr
        ``rows[i][0]`` for every row, after the special-case replacements.
    epsilon_pivots : tuple of int
        Rows whose first entry was exactly zero (the rest of the row not all
        zero) and was replaced by a positive symbol ε (ε method).
    epsilons : tuple of sympy.Symbol
        The symbols used, in the order of ``epsilon_pivots``: the first is
        ``Symbol('epsilon', positive=True)`` (or the ``eps`` argument), later
        ones ``epsilon_2``, ``epsilon_3``, ...
    auxiliary_rows : tuple of int
        Rows that vanished entirely and were replaced by the coefficients of
        the derivative of the auxiliary polynomial formed from the row above.
        A vanishing row means that the polynomial has roots placed
        symmetrically about the origin (pairs ±r: on the imaginary axis, or
        real or complex pairs one of which is in the right half plane).
    auxiliary_polynomials : tuple of tuple of sympy.Expr
        For each entry of ``auxiliary_rows``, the auxiliary polynomial (all
        its coefficients, highest power first). It divides the polynomial, and
        its roots are symmetric about the origin.
    first_column_signs : tuple of int or None
        Numeric input: the sign (±1) of every first-column entry, in the limit
        ε → 0⁺ where ε occurs (iterated: the newest ε goes to zero first).
        ``None`` for symbolic input.
    sign_changes : int or None
        Numeric input: the number of sign changes in ``first_column_signs``;
        ``None`` for symbolic input. It equals ``rhp_roots`` when there is no
        special case, when only auxiliary rows occur, and when ε pivots occur
        and no root lies on the imaginary axis. (When ε pivots and
        imaginary-axis roots occur together the ε perturbation moves those
        roots off the axis and the count includes some of them.)
    rhp_roots, imaginary_axis_roots : int or None
        Numeric input: the exact numbers of roots (with multiplicity) in the
        open right half plane and on the imaginary axis (0 included). Without
        special cases they follow from the first column; otherwise from the
        exact factorisation P = G·H with G = gcd(P(s), P(−s)) (the roots
        symmetric about the origin; H has none, so its ε-method count is
        exact) and the negative real roots of G as a polynomial in s².
        ``None`` for symbolic input, and for irrational SymPy numbers when a
        special case occurs.
    """

    rows: tuple[tuple[sympy.Expr, ...], ...]
    coefficients: tuple[sympy.Expr, ...]
    degree: int
    first_column: tuple[sympy.Expr, ...]
    epsilon_pivots: tuple[int, ...] = ()
    epsilons: tuple[sympy.Symbol, ...] = ()
    auxiliary_rows: tuple[int, ...] = ()
    auxiliary_polynomials: tuple[tuple[sympy.Expr, ...], ...] = ()
    first_column_signs: tuple[int, ...] | None = None
    sign_changes: int | None = None
    rhp_roots: int | None = None
    imaginary_axis_roots: int | None = None

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, index: Any) -> Any:
        return self.rows[index]

    def __iter__(self) -> Iterator[tuple[sympy.Expr, ...]]:
        return iter(self.rows)

    @property
    def numeric(self) -> bool:
        """True when the coefficients were numbers (signs and counts are available)."""
        return self.sign_changes is not None

    @property
    def powers(self) -> tuple[int, ...]:
        """The power of s each row belongs to: ``(n, n - 1, ..., 0)``."""
        return tuple(range(self.degree, -1, -1))

    @property
    def lhp_roots(self) -> int | None:
        """Numeric input: the number of roots in the open left half plane."""
        if self.rhp_roots is None or self.imaginary_axis_roots is None:
            return None
        return self.degree - self.rhp_roots - self.imaginary_axis_roots

    @property
    def special_cases(self) -> bool:
        """True when a zero pivot or a vanishing row occurred (the polynomial is not stable)."""
        return bool(self.epsilon_pivots or self.auxiliary_rows)

    def tolist(self) -> list[list[sympy.Expr]]:
        """The rows as a list of lists."""
        return [list(row) for row in self.rows]


class _ExprArithmetic:
    """Routh-array arithmetic on SymPy expressions (symbolic or irrational input)."""

    def __init__(self, symbols: Sequence[sympy.Symbol]) -> None:
        self.symbols = list(symbols)

    @staticmethod
    def convert(e: sympy.Expr) -> sympy.Expr:
        return e

    @staticmethod
    def is_zero(x: sympy.Expr) -> bool:
        return _is_zero(x)

    @staticmethod
    def entry(p: sympy.Expr, a: sympy.Expr, q: sympy.Expr, b: sympy.Expr) -> sympy.Expr:
        if p.is_Rational and a.is_Rational and q.is_Rational and b.is_Rational:
            return (p * a - q * b) / p
        return sympy.cancel((p * a - q * b) / p)

    def epsilon(self, index: int) -> sympy.Expr:
        return self.symbols[index]

    @staticmethod
    def lift(x: sympy.Expr) -> sympy.Expr:
        return x

    @staticmethod
    def to_expr(x: sympy.Expr) -> sympy.Expr:
        return x

    def sign(self, x: sympy.Expr, used: int) -> int:
        return _limit_sign(x, self.symbols[:used])


class _RationalArithmetic:
    """Exact Routh-array arithmetic for rational input.

    Entries are :class:`fractions.Fraction` until a zero pivot is replaced by
    ε; from then on they are elements of the rational function field
    QQ(ε₁, …, ε_n), whose canonical form makes the zero test exact.
    """

    def __init__(self, symbols: Sequence[sympy.Symbol]) -> None:
        self.symbols = list(symbols)
        self._field: Any = None
        self._gens: tuple[Any, ...] = ()

    @staticmethod
    def convert(e: sympy.Expr) -> fractions.Fraction:
        return fractions.Fraction(int(e.p), int(e.q))

    @staticmethod
    def is_zero(x: Any) -> bool:
        return x == 0

    @staticmethod
    def entry(p: Any, a: Any, q: Any, b: Any) -> Any:
        return (p * a - q * b) / p

    def epsilon(self, index: int) -> Any:
        if len(self._gens) <= index:
            # a field with exactly the symbols in use (fewer generators: faster gcds)
            from sympy.polys.fields import field

            self._field, *gens = field(self.symbols[: index + 1], sympy.QQ)
            self._gens = tuple(gens)
        return self._gens[index]

    def lift(self, x: Any) -> Any:
        if isinstance(x, fractions.Fraction) or x.field == self._field:
            return x
        return self._field.from_expr(x.as_expr())

    @staticmethod
    def to_expr(x: Any) -> sympy.Expr:
        if isinstance(x, fractions.Fraction):
            return sympy.Rational(x.numerator, x.denominator)
        return x.as_expr()

    @staticmethod
    def _poly_sign(poly: Any) -> int:
        # dominant term as ε_n → 0⁺ first, then ε_(n−1), ...: the smallest
        # monomial in lexicographic order of the reversed exponent vector
        _, coeff = min(poly.terms(), key=lambda term: term[0][::-1])
        return 1 if coeff > 0 else -1

    def sign(self, x: Any, used: int) -> int:
        if isinstance(x, fractions.Fraction):
            return 1 if x > 0 else -1
        return self._poly_sign(x.numer) * self._poly_sign(x.denom)


def _number_sign(x: sympy.Expr) -> int:
    if x.is_Rational:
        return 1 if x > 0 else -1
    if x.is_positive:
        return 1
    if x.is_negative:
        return -1
    raise ValueError(f"cannot decide the sign of {x}")


def _polynomial_limit_sign(expr: sympy.Expr, symbols: Sequence[sympy.Symbol]) -> int:
    """Sign of a non-zero polynomial in ``symbols`` as they → 0⁺, the last one first."""
    if not symbols:
        return _number_sign(expr)
    poly = sympy.Poly(expr, symbols[-1])
    lowest = poly.terms()[-1][1]  # lowest-order coefficient dominates
    return _polynomial_limit_sign(sympy.expand(lowest), symbols[:-1])


def _limit_sign(expr: sympy.Expr, symbols: Sequence[sympy.Symbol]) -> int:
    """Sign of a non-zero rational function of ``symbols`` in the iterated limit → 0⁺."""
    if expr.is_Rational:
        return 1 if expr > 0 else -1
    present = [s for s in symbols if expr.has(s)]
    if not present:
        return _number_sign(expr)
    num, den = sympy.fraction(sympy.cancel(expr))
    return _polynomial_limit_sign(sympy.expand(num), present) * _polynomial_limit_sign(
        sympy.expand(den), present
    )


def _root_location_counts(
    coeffs: Sequence[sympy.Expr], sign_changes: int | None = None
) -> tuple[int, int]:
    """Exact (open right-half-plane, imaginary-axis) root counts of a rational polynomial."""
    s = sympy.Dummy("s")
    p = sympy.Poly(list(coeffs), s, domain=sympy.QQ)
    g = sympy.gcd(p, p.compose(sympy.Poly(-s, s, domain=sympy.QQ)))
    if g.degree() == 0 and sign_changes is not None:
        # no roots symmetric about the origin (none on the axis): the ε count is exact
        return sign_changes, 0
    h = sympy.div(p, g)[0]
    rhp_h = 0
    if h.degree() > 0:
        arr = _routh(h.all_coeffs(), numeric=True, eps=None, counts=False)
        rhp_h = arr.sign_changes or 0  # h has no roots symmetric about 0: the count is exact
    # g(s) = s^z · K(s²): roots ±√x for every root x of K; x < 0 gives an
    # imaginary-axis pair, any other x one root in each half plane
    g_coeffs = g.all_coeffs()
    z = 0
    while g_coeffs and g_coeffs[-1] == 0:
        g_coeffs.pop()
        z += 1
    x = sympy.Dummy("x")
    k_poly = sympy.Poly(g_coeffs[::-2][::-1], x, domain=sympy.QQ)
    negative = 0
    if k_poly.degree() > 0:
        for factor, multiplicity in k_poly.sqf_list()[1]:
            negative += multiplicity * factor.count_roots(-sympy.oo, 0)
    rhp_g = k_poly.degree() - negative
    return rhp_h + rhp_g, z + 2 * negative


def _routh(a: list[sympy.Expr], *, numeric: bool, eps: Any, counts: bool) -> RouthArray:
    """Build the Routh array of validated coefficients (see :func:`routh_array`)."""
    n = len(a) - 1
    width = n // 2 + 1
    used_names = {sym.name for e in a for sym in e.free_symbols}
    base = eps if eps is not None else sympy.Symbol("epsilon", positive=True)
    while eps is None and base.name in used_names:
        base = sympy.Symbol(base.name + "_", positive=True)
    symbols = [base] + [sympy.Symbol(f"{base.name}_{j}", positive=True) for j in range(2, n + 1)]
    rational = numeric and all(e.is_Rational for e in a)
    ar: _ExprArithmetic | _RationalArithmetic = (
        _RationalArithmetic(symbols) if rational else _ExprArithmetic(symbols)
    )
    c = [ar.convert(e) for e in a]
    zero = ar.convert(sympy.S.Zero)

    def pad(entries: list[Any]) -> list[Any]:
        return entries + [zero] * (width - len(entries))

    rows: list[list[Any]] = [pad(c[0::2])]
    if n >= 1:
        rows.append(pad(c[1::2]))
    eps_rows: list[int] = []
    aux_rows: list[int] = []
    aux_polys: list[tuple[sympy.Expr, ...]] = []

    for i in range(1, n + 1):
        if i >= 2:
            above, prev = rows[i - 2], rows[i - 1]
            p = prev[0]
            rows.append(
                [ar.entry(p, above[j + 1], above[0], prev[j + 1]) for j in range(width - 1)]
                + [zero]
            )
        row = rows[i]
        if all(ar.is_zero(e) for e in row):
            # auxiliary polynomial of the row above (power q), replaced by its derivative
            q = n - (i - 1)
            prev = rows[i - 1]
            full = [sympy.S.Zero] * (q + 1)
            for j, e in enumerate(prev):
                if q - 2 * j >= 0:
                    full[2 * j] = ar.to_expr(e)
            aux_polys.append(tuple(full))
            rows[i] = pad([(q - 2 * j) * prev[j] for j in range(width) if q - 2 * j >= 1])
            aux_rows.append(i)
        elif ar.is_zero(row[0]):
            symbol = ar.epsilon(len(eps_rows))
            rows = [[ar.lift(e) for e in r] for r in rows]
            rows[i] = [symbol, *rows[i][1:]]
            eps_rows.append(i)

    signs: tuple[int, ...] | None = None
    changes = rhp = axis = None
    if numeric:
        signs = tuple(ar.sign(r[0], len(eps_rows)) for r in rows)
        changes = sum(1 for s0, s1 in itertools.pairwise(signs) if s0 != s1)
        if not (eps_rows or aux_rows):
            rhp, axis = changes, 0
        elif counts and rational:
            rhp, axis = (int(x) for x in _root_location_counts(a, changes))
    expr_rows = tuple(tuple(ar.to_expr(e) for e in r) for r in rows)
    return RouthArray(
        rows=expr_rows,
        coefficients=tuple(a),
        degree=n,
        first_column=tuple(r[0] for r in expr_rows),
        epsilon_pivots=tuple(eps_rows),
        epsilons=tuple(symbols[: len(eps_rows)]),
        auxiliary_rows=tuple(aux_rows),
        auxiliary_polynomials=tuple(aux_polys),
        first_column_signs=signs,
        sign_changes=changes,
        rhp_roots=rhp,
        imaginary_axis_roots=axis,
    )


def routh_array(coeffs: Sequence[Any], *, eps: sympy.Symbol | None = None) -> RouthArray:
    r"""Routh array of a real polynomial, highest power first.

    Row 0 holds :math:`a_0, a_2, a_4, \dots`, row 1 :math:`a_1, a_3, \dots`
    and every later entry is

    .. math:: r_{i,j} = \frac{r_{i-1,0}\,r_{i-2,j+1} - r_{i-2,0}\,r_{i-1,j+1}}{r_{i-1,0}}.

    For the quartic :math:`m^4 + c m^3 + f m^2 + k m + \ell` this gives seed
    004 Eq. 39: rows ``[1, f, ℓ]``, ``[c, k, 0]``, ``[θ₁, θ₂, 0]``,
    ``[ψ₁, 0, 0]``, ``[θ₂, 0, 0]`` with θ₁ = f − k/c, θ₂ = ℓ and
    ψ₁ = k − cℓ/θ₁.

    Parameters
    ----------
    coeffs : sequence of number or sympy.Expr
        Coefficients :math:`a_0, \dots, a_n`, highest power first; real
        numbers (converted exactly to rationals, see the module notes) or real
        SymPy expressions. The leading coefficient must not be zero.
    eps : sympy.Symbol, optional
        Symbol that replaces the first zero pivot (default
        ``Symbol('epsilon', positive=True)``, renamed if the coefficients
        already use that name). Later zero pivots get ``<name>_2``, ... .

    Returns
    -------
    RouthArray
        The rows with the flags ``epsilon_pivots``, ``auxiliary_rows``,
        ``first_column`` and, for numeric input, ``first_column_signs``,
        ``sign_changes``, ``rhp_roots`` and ``imaginary_axis_roots``.

    Raises
    ------
    ValueError
        Empty input, zero leading coefficient, NaN/infinite or complex values.
    TypeError
        Coefficients that are not real numbers or SymPy expressions, or an
        ``eps`` that is not a SymPy symbol.

    Notes
    -----
    *Zero pivot* (first entry of a row zero, the row not entirely zero): the
    entry is replaced by a positive symbol ε and the array continued; the
    signs of the first column are those of the dominant terms as ε → 0⁺.
    Each further zero pivot gets its own symbol, and the limits are taken in
    the reverse order of introduction (the newest first), the limit of
    successive small perturbations. A zero pivot means that some Hurwitz
    determinant vanishes, so the polynomial is not stable.

    *Zero row* (every entry zero): the row above, belonging to the power
    :math:`s^q`, defines the auxiliary polynomial
    :math:`A(s) = r_{i-1,0}s^q + r_{i-1,1}s^{q-2} + \dots`, a divisor of the
    polynomial whose roots are symmetric about the origin (imaginary-axis
    pairs, or pairs ±r with one root in the right half plane). The row is
    replaced by the coefficients of :math:`A'(s)` and the array continued;
    the sign changes still count the open right-half-plane roots, and the
    roots on the imaginary axis are not counted.

    The ε method miscounts when roots on the imaginary axis meet a zero
    pivot before their zero row appears (the ε perturbation moves them off
    the axis and the zero row never forms): for
    :math:`(s^2 + 1)(s - 1)(s^2 + s + 2) = s^5 + 2s^3 - 2s^2 + s - 2` the
    first column has 3 sign changes but one root lies in the right half
    plane. The exact counts ``rhp_roots`` and ``imaginary_axis_roots`` are
    therefore computed separately whenever a special case occurs (see
    :class:`RouthArray`); without special cases they are read off the first
    column.

    Numeric input is computed in exact rational arithmetic (rational
    functions of the ε symbols after a zero pivot), so "zero" means exactly
    zero for the given coefficients. For symbolic input a pivot counts as
    zero only when it vanishes identically (it cancels to zero); entries are
    kept in cancelled form (:func:`sympy.cancel`), signs are not decided and
    ``sign_changes`` is ``None``.

    A degree-0 polynomial gives the single row ``[a0]`` and no sign change.

    Examples
    --------
    >>> arr = routh_array([1, 1, 2, 2, 3])   # s⁴ + s³ + 2s² + 2s + 3
    >>> arr.epsilon_pivots, arr.sign_changes
    ((2,), 2)
    >>> routh_array([1, 0, 5, 0, 4]).auxiliary_rows   # (s² + 1)(s² + 4)
    (1,)
    """
    a, numeric = _coefficients(coeffs, "routh_array")
    if eps is not None and not isinstance(eps, sympy.Symbol):
        raise TypeError(f"routh_array: eps must be a SymPy Symbol, got {type(eps).__name__}")
    return _routh(a, numeric=numeric, eps=eps, counts=True)


# --------------------------------------------------------------------------- Hurwitz


def _hurwitz_matrix(a: Sequence[Any], size: int) -> list[list[Any]]:
    """Leading ``size``×``size`` block of the Hurwitz matrix, ``H[i][j] = a[2j − i + 1]``."""
    n = len(a) - 1
    out = []
    for i in range(size):
        row = []
        for j in range(size):
            idx = 2 * j - i + 1
            row.append(a[idx] if 0 <= idx <= n else 0)
        out.append(row)
    return out


def _fraction_det(m: list[list[fractions.Fraction]]) -> fractions.Fraction:
    """Exact determinant by Gaussian elimination over the rationals."""
    m = [row[:] for row in m]
    size = len(m)
    det = fractions.Fraction(1)
    for col in range(size):
        pivot = next((r for r in range(col, size) if m[r][col] != 0), None)
        if pivot is None:
            return fractions.Fraction(0)
        if pivot != col:
            m[col], m[pivot] = m[pivot], m[col]
            det = -det
        piv = m[col][col]
        det *= piv
        for r in range(col + 1, size):
            factor = m[r][col] / piv
            if factor:
                row_r, row_c = m[r], m[col]
                for c in range(col + 1, size):
                    row_r[c] -= factor * row_c[c]
    return det


def _to_float(x: Any) -> float:
    try:
        return float(x)
    except OverflowError:
        return math.copysign(math.inf, x)


def hurwitz_conditions(coeffs: Sequence[Any]) -> list[Any]:
    r"""Expressions that must all be positive for every root to lie in Re s < 0.

    For the polynomial normalised to a positive leading coefficient
    (:math:`a_0 > 0`) the list is

    - every coefficient :math:`a_1, \dots, a_n`, followed by
    - the Hurwitz determinants :math:`\Delta_k` of order
      :math:`k = n-1, n-3, \dots` down to 2 or 3, in increasing order of k,

    where :math:`\Delta_k` is the leading k×k minor of the Hurwitz matrix
    :math:`H_{ij} = a_{2j-i}` (1-based; :math:`a_m = 0` outside 0..n). This
    is the Liénard–Chipart criterion with all coefficient conditions kept:
    the coefficients being positive is necessary, and together with
    :math:`\Delta_{n-1}, \Delta_{n-3}, \dots > 0` sufficient. The other
    determinants are then implied and left out.

    For the quartic :math:`m^4 + c m^3 + f m^2 + k m + \ell` the list is
    ``[c, f, k, ℓ, c f k − k² − c² ℓ]``, seed 004 Eq. 39 (the last entry is
    :math:`\Delta_3 = c\,\theta_1\psi_1`); for the cubic
    :math:`a_0 s^3 + a_1 s^2 + a_2 s + a_3` it is
    ``[a1, a2, a3, a1 a2 − a0 a3]``.

    Parameters
    ----------
    coeffs : sequence of number or sympy.Expr
        Coefficients highest power first (see :func:`routh_array`).

    Returns
    -------
    list
        Floats for numeric input (exact rational values rounded once to
        float), SymPy expressions (polynomials in the coefficients) for
        symbolic input. Empty for degree 0 (no roots: vacuously stable).

    Raises
    ------
    ValueError
        Empty input, zero leading coefficient, NaN/infinite or complex values.
    TypeError
        Coefficients that are not real numbers or SymPy expressions.

    Notes
    -----
    A numeric negative leading coefficient is normalised by negating every
    coefficient (the roots are unchanged); so is a symbolic one that SymPy
    knows to be negative. When the sign of a symbolic leading coefficient is
    unknown, each condition is multiplied by a positive-equivalent factor so
    that it holds for either sign: coefficient conditions become
    :math:`a_0 a_i > 0` and odd-order determinants :math:`a_0\Delta_k > 0`
    (the conditions of :math:`p/a_0`, cleared of the even powers of
    :math:`a_0`).

    Examples
    --------
    >>> import sympy
    >>> c, f, k, l = sympy.symbols("c f k l")
    >>> hurwitz_conditions([1, c, f, k, l])[-1]
    -c**2*l + c*f*k - k**2
    """
    a, numeric = _coefficients(coeffs, "hurwitz_conditions")
    n = len(a) - 1
    if n == 0:
        return []
    lead = a[0]
    multiply_by_lead = False
    if numeric:
        if _number_sign(lead) < 0:
            a = [-e for e in a]
    elif lead.is_positive:
        pass
    elif lead.is_negative:
        a = [-e for e in a]
    else:
        multiply_by_lead = True
    orders = sorted(range(n - 1, 1, -2))

    if numeric and all(e.is_Rational for e in a):
        fr = [fractions.Fraction(int(e.p), int(e.q)) for e in a]
        dets = [_fraction_det(_hurwitz_matrix(fr, k)) for k in orders]
        return [_to_float(x) for x in fr[1:]] + [_to_float(d) for d in dets]

    # Determinants as polynomials in the coefficients: work with placeholder
    # symbols, expand, then put the coefficient expressions back.
    placeholders = sympy.symbols(f"_h0:{n + 1}", cls=sympy.Dummy)
    back = dict(zip(placeholders, a, strict=True))
    dets_expr = []
    for k in orders:
        det = sympy.Matrix(_hurwitz_matrix(list(placeholders), k)).det(method="berkowitz")
        det = sympy.expand(det)
        if multiply_by_lead and k % 2 == 1:
            det = sympy.expand(placeholders[0] * det)
        dets_expr.append(det.xreplace(back))
    coeff_conds = [lead * e if multiply_by_lead else e for e in a[1:]]
    if numeric:
        return [_to_float(sympy.N(e, 30)) for e in coeff_conds + dets_expr]
    return coeff_conds + dets_expr


def is_stable(coeffs: Sequence[Any]) -> bool:
    """Whether every root lies strictly in the open left half plane.

    Parameters
    ----------
    coeffs : sequence of number
        Real coefficients, highest power first.

    Returns
    -------
    bool
        True when all roots have negative real part. Roots on the imaginary
        axis (including a root at 0) give False. A degree-0 polynomial (a
        non-zero constant) has no roots and is stable vacuously: True.

    Raises
    ------
    ValueError
        Empty input, zero leading coefficient, NaN/infinite or complex values.
    TypeError
        Non-numeric coefficients (use :func:`hurwitz_conditions` for symbolic
        ones).

    Notes
    -----
    The verdict is the Routh criterion (seed 004 Eq. 39 for the quartic)
    evaluated in exact rational arithmetic on the exact values of the given
    floats: stable if and only if no first-column pivot is zero, no row
    vanishes and the first column has no sign change. It is exact for the
    polynomial with exactly these coefficients; near the imaginary axis it
    can differ from floating-point roots, which are rounded.
    """
    a, numeric = _coefficients(coeffs, "is_stable")
    if not numeric:
        raise TypeError(
            "is_stable: coefficients must be numbers; use hurwitz_conditions for symbolic "
            "coefficients"
        )
    if all(e.is_Rational for e in a):
        return _stable_rational([fractions.Fraction(int(e.p), int(e.q)) for e in a])
    arr = _routh(a, numeric=True, eps=None, counts=False)
    return not arr.special_cases and arr.sign_changes == 0


def _stable_rational(a: list[fractions.Fraction]) -> bool:
    """Routh verdict in exact rational arithmetic, stopping at the first failure.

    A zero first-column entry (zero pivot, or the first entry of a vanishing
    row) or a sign change means not stable; the ε method is not needed.
    """
    n = len(a) - 1
    if n == 0:
        return True
    positive = a[0] > 0
    width = n // 2 + 1
    above = a[0::2] + [fractions.Fraction(0)] * (width - len(a[0::2]))
    row = a[1::2] + [fractions.Fraction(0)] * (width - len(a[1::2]))
    for _ in range(n):
        if row[0] == 0 or (row[0] > 0) != positive:
            return False
        p, q = row[0], above[0]
        above, row = row, [(p * above[j + 1] - q * row[j + 1]) / p for j in range(width - 1)]
        row.append(fractions.Fraction(0))
    return True


def _float_coefficients(coeffs: Any, caller: str, degree: int) -> list[float]:
    exact, numeric = _coefficients(coeffs, caller)
    if not numeric:
        raise TypeError(f"{caller}: coefficients must be numbers, not symbolic expressions")
    if len(exact) != degree + 1:
        raise ValueError(
            f"{caller}: expected {degree + 1} coefficients (degree {degree}, highest power "
            f"first), got {len(exact)}"
        )
    out = []
    for i, e in enumerate(exact):
        x = _to_float(e)
        if not math.isfinite(x):
            raise ValueError(f"{caller}: coefficient {i} overflows a float ({e})")
        out.append(x)
    return out


def _quadratic_roots(b: float, c: float) -> tuple[complex, complex]:
    """Roots of z² + b z + c (real b, c) without cancellation."""
    disc = b * b - 4.0 * c
    if disc >= 0.0:
        q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
        if q == 0.0:
            return 0j, 0j
        return complex(q), complex(c / q)
    re = -0.5 * b
    im = 0.5 * math.sqrt(-disc)
    return complex(re, im), complex(re, -im)


def _cubic_roots(B: float, C: float, D: float) -> list[complex]:
    """Roots of x³ + B x² + C x + D (real coefficients), Cardano / trigonometric form."""
    q = (B * B - 3.0 * C) / 9.0
    r = (B * (2.0 * B * B - 9.0 * C) + 27.0 * D) / 54.0
    shift = B / 3.0
    if q > 0.0 and r * r < q * q * q:
        # three real roots: Viète's trigonometric form
        sq = math.sqrt(q)
        cos_arg = max(-1.0, min(1.0, r / (sq * sq * sq)))
        theta = math.acos(cos_arg)
        return [
            complex(-2.0 * sq * math.cos((theta + 2.0 * math.pi * j) / 3.0) - shift)
            for j in range(3)
        ]
    # one real root (or a multiple one): Cardano
    big = -math.copysign(1.0, r) * (abs(r) + math.sqrt(max(r * r - q * q * q, 0.0))) ** (1 / 3)
    small = q / big if big != 0.0 else 0.0
    re = -0.5 * (big + small) - shift
    im = 0.5 * math.sqrt(3.0) * (big - small)
    return [complex(big + small - shift), complex(re, im), complex(re, -im)]


def _resolvent_root(lam: float, Q: float, gam: float) -> tuple[float, float]:
    """Largest real root a of seed 004 Eq. 25 and the product P of the other two.

    a³ + 2Λa² + (Λ² − 4Γ)a − Q² = 0 (Q ≠ 0). Returns (a, P), Q² = a·P.
    The root of largest modulus comes from the closed form (refined by guarded
    Newton steps); the other two from Vieta (product Q²/a_big, sum −2Λ − a_big)
    by the cancellation-free quadratic formula, so that every root keeps its
    relative accuracy when the roots differ widely in size.
    """
    B, C, D = 2.0 * lam, lam * lam - 4.0 * gam, -Q * Q
    roots = _cubic_roots(B, C, D)
    big = max(roots, key=abs)
    scale = abs(big)
    if abs(big.imag) > 1e-7 * scale:
        # two complex roots of equal modulus and one real root: a = Q²/|big|²
        norm2 = big.real * big.real + big.imag * big.imag
        return -D / norm2, norm2
    x = big.real

    def cubic(y: float) -> tuple[float, float]:
        return ((y + B) * y + C) * y + D, (3.0 * y + 2.0 * B) * y + C

    for _ in range(2):
        val, der = cubic(x)
        if val == 0.0 or der == 0.0:
            break
        cand = x - val / der
        if abs(cubic(cand)[0]) < abs(val):
            x = cand
        else:
            break
    if x == 0.0:
        return 0.0, 0.0
    # the other two roots: y² − S y + P = 0
    S, P = -B - x, -D / x
    y1, y2 = _quadratic_roots(-S, P)
    if x > 0.0:
        return x, P
    # x < 0: the non-negative root is one of y1, y2 (complex only by round-off)
    y_hi, y_lo = (y1, y2) if y1.real >= y2.real else (y2, y1)
    if abs(y_hi.imag) > 0.0:
        # a near-double pair split by round-off: both ≈ its real part
        return max(y_hi.real, 0.0), max(x * y_hi.real, 0.0)
    return max(y_hi.real, 0.0), max(x * y_lo.real, 0.0)


def _depressed_roots(lam: float, Q: float, gam: float) -> list[complex]:
    """Roots of z⁴ + Λz² + Qz + Γ (seed 004 Eq. 20) by Ferrari (Eqs. 21–25)."""
    if Q == 0.0:
        # biquadratic: w = z², w² + Λw + Γ = 0
        w1, w2 = _quadratic_roots(lam, gam)
        out = []
        for w in (w1, w2):
            r = cmath.sqrt(w)
            out.extend([r, -r])
        return out
    a, prod = _resolvent_root(lam, Q, gam)
    s = math.sqrt(a)
    # Q/(2√a) written as sign(Q)·√P/2 (P = Q²/a): finite as a → 0
    t = math.copysign(0.5 * math.sqrt(prod), Q)
    # h = (Λ + a)/2; when a ≈ −Λ this cancels, and h² = Γ + t² (the resolvent
    # cubic itself) gives its size without cancellation when Γ ≥ 0
    h = 0.5 * (lam + a)
    if gam >= 0.0 and abs(lam + a) < 0.5 * max(abs(lam), abs(a)):
        h = math.copysign(math.sqrt(gam + t * t), h)
    # z² + s z + β and z² − s z + γ with β = h − t, γ = h + t, βγ = Γ (Eqs. 21–24)
    if (h >= 0.0) == (t >= 0.0):
        gamma_ = h + t
        beta = gam / gamma_ if gamma_ != 0.0 else h - t
    else:
        beta = h - t
        gamma_ = gam / beta if beta != 0.0 else h + t
    return [*_quadratic_roots(s, beta), *_quadratic_roots(-s, gamma_)]


def _scale_exponent(coeffs: Sequence[float]) -> int | None:
    """Exponent e with 2**e ≈ max |a_i|^(1/i), a bound on the roots; None if all zero."""
    exps = [math.frexp(v)[1] / i for i, v in enumerate(coeffs, start=1) if v != 0.0]
    if not exps:
        return None
    return round(max(exps))


def _scaled(coeffs: Sequence[float], e: int) -> tuple[float, ...]:
    """Coefficients of the monic polynomial in w = x / 2**e (exact: powers of two)."""
    return tuple(math.ldexp(v, -e * i) for i, v in enumerate(coeffs, start=1))


def _ferrari(c: float, f: float, k: float, ell: float) -> list[complex]:
    """Closed-form roots of w⁴ + c w³ + f w² + k w + ℓ (seed 004 Eqs. 19–25)."""
    e = _scale_exponent((c, f, k, ell))
    if e is None:
        return [0j] * 4
    c, f, k, ell = _scaled((c, f, k, ell), e)
    # Eq. 19/20: m = z − c/4 removes the cubic term
    t = 0.25 * c
    lam = f - 6.0 * t * t
    Q = k - 2.0 * t * (f - 4.0 * t * t)
    gam = ell - t * (k - t * (f - 3.0 * t * t))
    z = _depressed_roots(lam, Q, gam)
    return [complex(math.ldexp((zi - t).real, e), math.ldexp((zi - t).imag, e)) for zi in z]


def _horner(w: complex, coeffs: Sequence[float]) -> tuple[complex, complex]:
    """Value and derivative of the monic polynomial w^n + a1 w^(n−1) + … + an."""
    p, dp = 1.0 + 0j, 0j
    for a in coeffs:
        dp = dp * w + p
        p = p * w + a
    return p, dp


def _bairstow(coeffs: Sequence[float], u: float, v: float) -> tuple[float, float]:
    """At most two Bairstow steps refining the real factor x² + u x + v of ``coeffs``.

    Newton's method on the remainder of the division of the monic polynomial
    by the factor; it converges quadratically to the factor even when its two
    roots coincide (where Newton's method on single roots slows down). A step
    is kept only when it lowers the remainder.
    """
    a = [1.0, *coeffs]
    n = len(a) - 1

    def divide(u: float, v: float) -> tuple[list[float], list[float], float]:
        b = [0.0] * (n + 1)
        c = [0.0] * (n + 1)
        for j in range(n + 1):
            b[j] = a[j] - u * (b[j - 1] if j >= 1 else 0.0) - v * (b[j - 2] if j >= 2 else 0.0)
        for j in range(n):
            c[j] = b[j] - u * (c[j - 1] if j >= 1 else 0.0) - v * (c[j - 2] if j >= 2 else 0.0)
        size = sum(abs(x) for x in a)
        return b, c, (abs(b[n - 1]) + abs(b[n])) / size

    b, c, res = divide(u, v)
    for _ in range(2):
        if res == 0.0:
            break
        det = c[n - 2] * c[n - 2] - c[n - 3] * c[n - 1]
        if det == 0.0:
            break
        du = (b[n - 1] * c[n - 2] - b[n] * c[n - 3]) / det
        dv = (b[n] * c[n - 2] - b[n - 1] * c[n - 1]) / det
        b2, c2, res2 = divide(u + du, v + dv)
        if not res2 < res:
            break
        u, v, b, c, res = u + du, v + dv, b2, c2, res2
    return u, v


def _polish(roots: list[complex], coeffs: Sequence[float]) -> list[complex]:
    """At most two guarded Newton steps per root on the monic polynomial ``coeffs``.

    A step is kept only when it lowers |P| and is shorter than half the
    distance to the nearest other root; conjugate pairs stay exactly
    conjugate (the upper root is polished, the lower one is its conjugate).
    Two roots closer than 10⁻⁵ of their size that form a real quadratic
    factor (two real roots, or a conjugate pair) are refined together as that
    factor by Bairstow's method (:func:`_bairstow`) instead.
    """
    n = len(roots)
    out = list(roots)
    done = [False] * n
    for i in range(n):
        for j in range(i + 1, n):
            x, y = out[i], out[j]
            real_pair = x.imag == 0.0 and y.imag == 0.0
            conjugate_pair = x.imag != 0.0 and y == x.conjugate()
            if done[i] or done[j] or not (real_pair or conjugate_pair):
                continue
            if abs(x - y) > 1e-5 * max(abs(x), abs(y)) or n < 3:
                continue
            u, v = _bairstow(coeffs, -(x + y).real, (x * y).real)
            out[i], out[j] = _quadratic_roots(u, v)
            done[i] = done[j] = True
    for i in range(n):
        if done[i]:
            continue
        w = out[i]
        partner = None
        if w.imag != 0.0:
            conj = w.conjugate()
            partner = min(
                (j for j in range(n) if j != i and not done[j]),
                key=lambda j: abs(out[j] - conj),
                default=None,
            )
            if partner is not None and abs(out[partner] - conj) > 1e-8 * abs(w):
                partner = None
        gap = min((abs(w - out[j]) for j in range(n) if j not in (i, partner)), default=math.inf)
        for _ in range(2):
            p, dp = _horner(w, coeffs)
            if p == 0 or dp == 0:
                break
            step = p / dp
            cand = w - step
            if w.imag == 0.0:
                cand = complex(cand.real, 0.0)
            if abs(step) < 0.5 * gap and abs(_horner(cand, coeffs)[0]) < abs(p):
                w = cand
            else:
                break
        out[i] = w
        done[i] = True
        if partner is not None:
            out[partner] = w.conjugate()
            done[partner] = True
    return out


def _vieta_error(roots: Sequence[complex], coeffs: Sequence[float]) -> float:
    """Backward error of a root set: how well Π(w − r) reproduces each coefficient.

    For j = 1..n the elementary symmetric function e_j of the roots must equal
    (−1)^j a_j; the mismatch is measured relative to the sum of the moduli of
    the products that form e_j (the size of its rounding error).
    """
    if not all(cmath.isfinite(x) for x in roots):
        return math.inf
    worst = 0.0
    for j, a in enumerate(coeffs, start=1):
        total, size = 0j, 0.0
        for subset in itertools.combinations(roots, j):
            prod = math.prod(subset)
            total += prod
            size += abs(prod)
        mismatch = abs(total - (-1) ** j * a)
        if mismatch == 0.0:
            continue
        if size == 0.0 or not math.isfinite(mismatch / size):
            return math.inf
        worst = max(worst, mismatch / size)
    return worst


def _closed_under_conjugation(roots: Sequence[complex]) -> bool:
    return all(x.imag == 0.0 or roots.count(x.conjugate()) == roots.count(x) for x in roots)


def _splices(
    large: Sequence[complex], small: Sequence[complex], coeffs: Sequence[float]
) -> list[list[complex]]:
    """Root sets that combine the direct and the reversed closed forms.

    ``large`` (from the direct form, accurate for the large roots) sorted by
    decreasing modulus, ``small`` (from the reversed form, accurate for the
    small roots) by increasing modulus. A splice takes the j largest roots of
    ``large`` and the i smallest of ``small``; when i + j < n the one or two
    roots in between (accurate in neither form when the roots span more than
    about 1/eps) follow by deflation with Vieta's formulas. For a remaining
    pair x² − σx + π next to chosen roots with sum S and product P (quartic):
    π = ℓ/P and σ from whichever of e1 = S + σ, e2 = P + Sσ + π or
    e3 = Pσ + Sπ is free of cancellation (all three are offered; the caller
    keeps the best set). A single remaining root is (−1)^n a_n / Π(chosen)
    or −a1 − Σ(chosen). Splices that would separate a conjugate pair are
    skipped.
    """
    n = len(coeffs)
    a1, an = coeffs[0], coeffs[-1]
    # elementary symmetric functions of all the roots
    e = [(-1) ** (j + 1) * coeffs[j] for j in range(n)]
    out = []
    for j in range(1, n):
        for i in range(1, n - j + 1):
            if n - i - j > 2:
                continue
            head, tail = list(large[:j]), list(small[:i])
            if not (_closed_under_conjugation(head) and _closed_under_conjugation(tail)):
                continue
            chosen = head + tail
            if not all(cmath.isfinite(x) for x in chosen):
                continue
            if len(chosen) == n:
                out.append(chosen)
                continue
            total = sum(chosen).real
            prod = math.prod(chosen).real
            if prod == 0.0:
                continue
            if len(chosen) == n - 1:
                out.append([*chosen, complex((-1) ** n * an / prod)])
                out.append([*chosen, complex(-a1 - total)])
                continue
            # n == 4, two chosen roots: the remaining factor x² − σx + π
            pi_ = an / prod
            sigmas = [e[0] - total, (e[2] - total * pi_) / prod]
            if total != 0.0:
                sigmas.append((e[1] - prod - pi_) / total)
            for sigma in sigmas:
                if math.isfinite(sigma):
                    out.append([*chosen, *_quadratic_roots(-sigma, pi_)])
    return out


def _reversed_roots(coeffs: tuple[float, ...]) -> list[complex]:
    """Roots x of the monic cubic or quartic ``coeffs`` from the reversed polynomial.

    The reversed polynomial a_n y^n + … + a1 y + 1 (roots y = 1/x) is made
    monic and scaled, y = 2^g u, with the quotients formed from mantissas and
    exponents so that nothing overflows; Ferrari's form gives u, and
    x = 2^(−g)/u. Accurate for the small roots x. A root lost to the range of
    floating point (u = 0) comes back as an infinite x, sorted last.
    """
    n = len(coeffs)
    an = coeffs[-1]
    m_an, e_an = math.frexp(an)
    # reversed monic coefficients r_i = coeffs[n-2-i]/an (i < n-1) and r_(n-1) = 1/an,
    # as (mantissa quotient, binary exponent)
    parts = []
    for i in range(n):
        num = coeffs[n - 2 - i] if i < n - 1 else 1.0
        m_num, e_num = math.frexp(num)
        parts.append((m_num / m_an, e_num - e_an))
    logs = [(math.log2(abs(m)) + e) / (i + 1) for i, (m, e) in enumerate(parts) if m != 0.0]
    g = round(max(logs))
    scaled = tuple(math.ldexp(m, e - g * (i + 1)) for i, (m, e) in enumerate(parts))
    inv = sorted(_ferrari(*(scaled + (0.0,) * (4 - n))), key=abs, reverse=True)[:n]
    out = []
    for u in inv:
        if u == 0:
            out.append(complex(math.inf, 0.0))
            continue
        y = 1.0 / u
        try:
            out.append(complex(math.ldexp(y.real, -g), math.ldexp(y.imag, -g)))
        except OverflowError:
            out.append(complex(math.inf, 0.0))
    return sorted(out, key=abs)


def _roots_nonzero_constant(coeffs: tuple[float, ...]) -> list[complex]:
    """Roots of a monic cubic or quartic with a non-zero constant term, roots of order one.

    The direct Ferrari form, the same form on the reversed polynomial (roots
    1/x) and their splices are polished and the set that reproduces the
    coefficients best (:func:`_vieta_error`) is returned. A cubic is solved as
    the quartic x·(cubic), whose extra root (the one nearest 0) is dropped.
    """
    n = len(coeffs)
    quartic = coeffs + (0.0,) * (4 - n)
    direct = sorted(_ferrari(*quartic), key=abs, reverse=True)[:n]
    candidates = [direct] if _closed_under_conjugation(direct) else []
    reverse = _reversed_roots(coeffs)
    if all(cmath.isfinite(x) for x in reverse) and _closed_under_conjugation(reverse):
        candidates.append(reverse)
    candidates.extend(_splices(direct, reverse, coeffs))
    if not candidates:
        candidates = [direct]
    polished = [_polish(r, coeffs) for r in candidates]
    return min(polished, key=lambda r: _vieta_error(r, coeffs))


def quartic_roots(coeffs: Sequence[Any]) -> np.ndarray:
    r"""The four roots of a real quartic in closed form (Ferrari).

    Follows seed 004: the substitution :math:`m = z - c/4` (Eq. 19) gives the
    depressed quartic :math:`z^4 + \Lambda z^2 + Qz + \Gamma = 0` (Eq. 20)
    with :math:`\Lambda = f - 6(c/4)^2`,
    :math:`Q = 8(c/4)^3 - 2f(c/4) + k`,
    :math:`\Gamma = \ell - k(c/4) + f(c/4)^2 - 3(c/4)^4`; a root a of
    Ferrari's resolvent cubic
    :math:`a^3 + 2\Lambda a^2 + (\Lambda^2 - 4\Gamma)a - Q^2 = 0` (Eq. 25)
    splits it into the quadratics
    :math:`z^2 \pm \sqrt a\,z + (\Lambda + a)/2 \mp Q/(2\sqrt a)`
    (Eqs. 21–24), whose roots are Eqs. 23–24.

    Parameters
    ----------
    coeffs : sequence of 5 numbers
        Real coefficients :math:`[a_0, c, f, k, \ell]` of
        :math:`a_0 m^4 + c m^3 + f m^2 + k m + \ell`, highest power first;
        :math:`a_0 \ne 0` (the polynomial is divided by it).

    Returns
    -------
    numpy.ndarray
        Four complex roots (complex128), ordered by decreasing modulus, the
        upper root of a conjugate pair first. Complex roots come in exactly
        conjugate pairs and real roots have a zero imaginary part.

    Raises
    ------
    ValueError
        Not exactly five coefficients, leading coefficient zero, NaN/infinite
        or complex values, or coefficients whose quotients by the leading one
        overflow a float.
    TypeError
        Non-numeric coefficients.

    Notes
    -----
    The roots come from the closed form; the numerical care is in how it is
    evaluated:

    - The polynomial is scaled by an exact power of two, :math:`m = 2^e w`,
      so that its roots are of order one (no overflow or underflow in Λ²,
      Q², Γ for very large or very small roots).
    - Resolvent cubic: its root of largest modulus comes from Viète's
      trigonometric form (three real roots) or Cardano's formula (one real
      root), refined by at most two guarded Newton steps on the cubic; the
      other two from Vieta (product :math:`Q^2/a_1`, sum
      :math:`-2\Lambda - a_1`) by the cancellation-free quadratic formula, so
      every resolvent root keeps its relative accuracy when the slow and fast
      modes are far apart. The root used is the largest real one, which is
      ≥ 0 for a real quartic (> 0 when Q ≠ 0).
    - :math:`Q/(2\sqrt a)` is evaluated as :math:`\operatorname{sign}(Q)\sqrt P/2`
      with P the product of the other two resolvent roots (equal, since
      :math:`Q^2 = aP`); it stays finite as a → 0. Q = 0 exactly is solved as
      a biquadratic in :math:`z^2`.
    - Of the quadratic constants β, γ (β + γ = Λ + a, βγ = Γ) the one without
      cancellation is computed directly and the other as Γ divided by it;
      when a ≈ −Λ, :math:`h = (\Lambda + a)/2` is taken from
      :math:`h^2 = \Gamma + Q^2/(4a)` instead. Each quadratic is solved by the
      cancellation-free formula.
    - The shift c/4 swamps roots much smaller than c. The same closed form is
      therefore also applied to the reversed quartic
      :math:`\ell w^4 + k w^3 + f w^2 + c w + 1` (roots 1/m, scaled without
      overflow), which is accurate for the small roots, and the large roots of
      the direct form are spliced with the small roots of the reversed one;
      roots in between (when the roots span more than about 1/eps) follow by
      deflation with Vieta's formulas. Of these candidate sets the one that
      reproduces the coefficients best (componentwise backward error of
      Vieta's formulas) is returned.
    - Exact zero roots (ℓ = 0, …) are split off exactly; the rest is solved as
      above (a cubic as the quartic x·cubic).
    - Polishing: every root gets at most two Newton steps on the original
      (scaled) quartic, kept only when they reduce the residual and stay well
      inside the distance to the nearest other root; two roots closer than
      10⁻⁵ of their size that form a real quadratic factor get at most two
      Bairstow steps on that factor instead (Newton's method slows down at a
      double root, Bairstow's does not). This removes round-off only: the
      closed form has already found the roots (without polishing they agree
      with numpy.roots to better than 1e-12 of the largest root on
      well-separated roots). Conjugate pairs stay exactly conjugate.

    Repeated roots are found to the accuracy the coefficients allow (about
    :math:`\epsilon^{1/j}` relative for a j-fold root, as for any method).

    Examples
    --------
    >>> import numpy as np
    >>> np.sort_complex(quartic_roots([1, 0, -5, 0, 4]))   # (m² − 1)(m² − 4)
    array([-2.+0.j, -1.+0.j,  1.+0.j,  2.+0.j])
    """
    a0, a1, a2, a3, a4 = _float_coefficients(coeffs, "quartic_roots", 4)
    # divide by a0 in two exact-then-rounded steps (power of two first), so
    # that a tiny or huge a0 alone does not overflow the quotients
    shift = -math.frexp(a0)[1]
    a0 = math.ldexp(a0, shift)
    normalised = []
    for name, v in zip(("c", "f", "k", "l"), (a1, a2, a3, a4), strict=True):
        try:
            q = math.ldexp(v, shift) / a0
        except OverflowError:
            q = math.inf
        if not math.isfinite(q):
            raise ValueError(
                f"quartic_roots: normalised coefficient {name} (divided by the leading "
                "coefficient) overflows a float"
            )
        normalised.append(q)
    e = _scale_exponent(normalised)
    if e is None:
        return np.zeros(4, dtype=complex)
    scaled = list(_scaled(normalised, e))
    zeros = 0
    while scaled and scaled[-1] == 0.0:
        scaled.pop()
        zeros += 1
    if len(scaled) == 1:
        w = [complex(-scaled[0])]
    elif len(scaled) == 2:
        w = list(_quadratic_roots(scaled[0], scaled[1]))
    else:
        w = _roots_nonzero_constant(tuple(scaled))
    w += [0j] * zeros
    roots = np.array([complex(math.ldexp(x.real, e) + 0.0, math.ldexp(x.imag, e) + 0.0) for x in w])
    order = sorted(range(4), key=lambda i: (-abs(roots[i]), -roots[i].imag, roots[i].real))
    return roots[order]


# --------------------------------------------------------------------------- modes


def epicyclic_modes(vehicle: Any, condition: Any, method: str = "exact") -> Any:
    """Fast and slow mode damping rates and frequencies (seed 004 Eqs. 27–34, 44–45).

    The docs/api.md entry point; the derivation lives in :mod:`symrv.modes`.

    Parameters
    ----------
    vehicle : symrv.Vehicle
        The vehicle.
    condition : symrv.FlightCondition
        Frozen speed, density and roll rate.
    method : {"exact", "approx"}
        Roots of the characteristic quartic, or the seed's closed forms.

    Returns
    -------
    symrv.modes.Modes
        ``lambda_f, omega_f, lambda_s, omega_s`` (1/s, rad/s).
    """
    from symrv.modes import epicyclic_modes as _modes

    return _modes(vehicle, condition, method)
