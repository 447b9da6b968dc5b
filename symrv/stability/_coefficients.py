r"""Coefficient input shared by the Routh/Hurwitz tools and the quartic solver.

Coefficients are given **highest power first**. Numeric ones are converted to
exact SymPy rationals (a float ``x`` becomes ``sympy.Rational(x)``, the exact
value of its binary representation); see :mod:`symrv.stability` for the
validation rules (which inputs raise :class:`ValueError` and which
:class:`TypeError`).
"""

from __future__ import annotations

import decimal
import fractions
import math
import numbers
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
import sympy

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


def _to_float(x: Any) -> float:
    try:
        return float(x)
    except OverflowError:
        return math.copysign(math.inf, x)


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
