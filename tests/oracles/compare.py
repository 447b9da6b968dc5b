"""Comparison of derived expressions with reference forms (tests and reports)."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import sympy as sp


def _term_scale(expr: sp.Expr, symbols: list[sp.Symbol], values: np.ndarray) -> np.ndarray:
    """Sum of the magnitudes of the additive terms (the scale of round-off)."""
    terms = sp.Add.make_args(sp.expand(expr))
    total = np.zeros(values.shape[1])
    for term in terms:
        f = sp.lambdify(symbols, term, modules="numpy")
        total = total + np.abs(np.broadcast_to(f(*values), total.shape))
    return total


def random_points(
    symbols: Iterable[sp.Symbol], n: int = 200, seed: int = 0
) -> tuple[list[sp.Symbol], np.ndarray]:
    """Seeded random values: positive symbols in [0.5, 2], others in [-2, 2]."""
    syms = sorted(set(symbols), key=lambda x: x.name)
    rng = np.random.default_rng(seed)
    values = np.empty((len(syms), n))
    for k, x in enumerate(syms):
        if x.is_positive:
            values[k] = rng.uniform(0.5, 2.0, n)
        else:
            values[k] = rng.uniform(-2.0, 2.0, n)
    return syms, values


def max_relative_difference(
    derived: sp.Expr,
    reference: sp.Expr,
    n: int = 200,
    seed: int = 0,
    fixed: dict[sp.Symbol, float] | None = None,
) -> float:
    """Largest relative difference of two expressions at ``n`` seeded random points.

    Relative to the sum of the magnitudes of the derived expression's terms,
    so that cancellation does not make the comparison vacuous.
    """
    fixed = fixed or {}
    derived = sp.sympify(derived).subs(fixed)
    reference = sp.sympify(reference).subs(fixed)
    syms, values = random_points(derived.free_symbols | reference.free_symbols, n, seed)
    fd = sp.lambdify(syms, derived, modules="numpy")
    fr = sp.lambdify(syms, reference, modules="numpy")
    a = np.broadcast_to(np.asarray(fd(*values), dtype=complex), (n,))
    b = np.broadcast_to(np.asarray(fr(*values), dtype=complex), (n,))
    scale = np.maximum(_term_scale(derived, syms, values), np.abs(a)) if syms else np.abs(a)
    scale = np.maximum(scale, np.finfo(float).tiny)
    return float(np.max(np.abs(a - b) / scale))


def assert_equal_at_random_points(
    derived: sp.Expr,
    reference: sp.Expr,
    n: int = 200,
    seed: int = 0,
    rtol: float = 1e-10,
    fixed: dict[sp.Symbol, float] | None = None,
) -> None:
    """Assert two expressions agree at ``n`` seeded random points.

    The tolerance is relative to the sum of the magnitudes of the derived
    expression's terms, so that cancellation does not make it vacuous.
    """
    err = max_relative_difference(derived, reference, n, seed, fixed)
    assert err <= rtol, f"derived and reference differ by {err:.3e} (relative), tolerance {rtol}"


def symbolic_difference(derived: sp.Expr, reference: sp.Expr) -> sp.Expr:
    """Return ``derived − reference`` simplified (zero when they are identical)."""
    return sp.simplify(sp.together(sp.expand(derived - reference)))


def assert_symbolically_equal(derived: sp.Expr, reference: sp.Expr) -> None:
    """Assert ``derived − reference`` simplifies to zero."""
    diff = symbolic_difference(derived, reference)
    assert diff == 0, f"difference does not vanish: {diff}"


def matched_roots(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(a_i, b_j)`` paired by the one-to-one matching of least total distance ``|a_i − b_j|``."""
    from scipy.optimize import linear_sum_assignment

    i, j = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    return a[i], b[j]
