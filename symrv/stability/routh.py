r"""Routh array, its special cases, Hurwitz conditions and the Routh verdict.

Characteristic polynomials are given **highest power first**,
``[a0, a1, ..., an]`` for :math:`a_0 s^n + a_1 s^{n-1} + \dots + a_n`; the
coefficients may be numbers or SymPy expressions.

- :func:`routh_array` — the Routh array with the two special cases handled
  and flagged: a zero first-column pivot (ε method, evaluated in the limit
  ε → 0⁺) and a vanishing row (auxiliary polynomial), with the counts of
  roots in the left and right half planes and on the imaginary axis. Seed
  004 (Hodapp, unsymmetrical stability derivatives) Eq. 39 is the quartic
  case.
- :func:`hurwitz_conditions` — the expressions that must all be positive for
  every root to lie in the open left half plane (seed 004 Eq. 39 for the
  quartic: c, f, k, ℓ > 0 and cfk − k² − c²ℓ > 0).
- :func:`is_stable` — the exact numeric verdict.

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
"""

from __future__ import annotations

__all__ = ["RouthArray", "hurwitz_conditions", "is_stable", "routh_array"]

import fractions
import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import sympy
from sympy.polys.fields import field

from symrv.stability._coefficients import _coefficients, _is_zero, _to_float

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

    def __repr__(self) -> str:
        """Short form: numbers to 6 significant digits (the exact values are the attributes)."""
        column = ", ".join(_shown(x) for x in self.first_column)
        counts = (
            f", sign_changes={self.sign_changes}, rhp_roots={self.rhp_roots}, "
            f"imaginary_axis_roots={self.imaginary_axis_roots}"
            if self.numeric
            else ""
        )
        return f"RouthArray(degree={self.degree}, first_column=({column}){counts})"

    def __str__(self) -> str:
        """The array as a table, one row per power of s, numbers to 6 significant digits."""
        cells = [[_shown(x) for x in row] for row in self.rows]
        width = max(len(c) for row in cells for c in row)
        lines = [
            f"s^{power:<3} " + "  ".join(c.rjust(width) for c in row)
            for power, row in zip(self.powers, cells, strict=True)
        ]
        if self.numeric:
            lines.append(
                f"{self.sign_changes} sign change(s) in the first column; roots: "
                f"{self.rhp_roots} in the right half plane, {self.imaginary_axis_roots} on "
                f"the imaginary axis"
            )
        return "\n".join(lines)


def _shown(x: sympy.Expr) -> str:
    """A number to 6 significant digits; anything symbolic as SymPy prints it."""
    x = sympy.sympify(x)
    if x.is_number and x.is_real:
        return f"{float(x):.6g}"
    return str(x)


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

    Examples
    --------
    >>> from symrv.stability import is_stable
    >>> is_stable([1, 2, 3, 1]), is_stable([1, 1, -1])
    (True, False)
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
