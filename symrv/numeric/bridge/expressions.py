"""SymPy → CasADi expressions: the converter behind :mod:`symrv.numeric.bridge`.

The converter walks the expression as a directed acyclic graph: every distinct
sub-expression is converted once (memoised on the SymPy node), so common
sub-expressions stay shared in the CasADi graph instead of being expanded into
a tree. The walk uses an explicit stack, so deep expressions do not hit
Python's recursion limit. The helpers shared by the walkers of the bridge
(leaves, names, error excerpts) live here too.
"""

from __future__ import annotations

__all__ = ["to_sx"]

import functools
import math
import operator
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import casadi
import sympy
from sympy.core.function import AppliedUndef
from sympy.matrices import MatrixBase

#: SymPy classes mapped one-to-one onto a CasADi function of one argument.
_UNARY: dict[type, Callable[[Any], Any]] = {
    sympy.sin: casadi.sin,
    sympy.cos: casadi.cos,
    sympy.tan: casadi.tan,
    sympy.asin: casadi.asin,
    sympy.acos: casadi.acos,
    sympy.atan: casadi.atan,
    sympy.sinh: casadi.sinh,
    sympy.cosh: casadi.cosh,
    sympy.tanh: casadi.tanh,
    sympy.asinh: casadi.asinh,
    sympy.acosh: casadi.acosh,
    sympy.atanh: casadi.atanh,
    sympy.exp: casadi.exp,
    sympy.log: casadi.log,
    sympy.Abs: casadi.fabs,
    sympy.sign: casadi.sign,
    sympy.floor: casadi.floor,
    sympy.ceiling: casadi.ceil,
    sympy.Not: casadi.logic_not,
}

#: SymPy classes folded left over their arguments with a binary CasADi operation.
_NARY: dict[type, Callable[[Any, Any], Any]] = {
    sympy.Add: operator.add,
    sympy.Mul: operator.mul,
    sympy.Min: casadi.fmin,
    sympy.Max: casadi.fmax,
    sympy.And: casadi.logic_and,
    sympy.Or: casadi.logic_or,
}

#: SymPy relations and their CasADi counterparts (true → 1, false → 0).
_RELATIONAL: dict[type, Callable[[Any, Any], Any]] = {
    sympy.StrictLessThan: casadi.lt,
    sympy.LessThan: casadi.le,
    sympy.StrictGreaterThan: casadi.gt,
    sympy.GreaterThan: casadi.ge,
    sympy.Equality: casadi.eq,
    sympy.Unequality: casadi.ne,
}

#: Integer exponents up to this magnitude are expanded into multiplications.
_MAX_EXPANDED_POWER = 64

_SUPPORTED = (
    "Symbol, Integer, Rational, Float, pi, E, oo, nan, Add, Mul, Pow, "
    "Piecewise, Heaviside, atan2, Min, Max, relations, And, Or, Not, "
    + ", ".join(sorted(cls.__name__ for cls in _UNARY if cls is not sympy.Not))
)

# A conversion plan for one node: the SymPy nodes it needs converted first and
# a function combining their converted values into the node's value.
_Plan = tuple[tuple[sympy.Basic, ...], Callable[[list[Any]], Any]]


# ---------------------------------------------------------------------------
# Helpers shared by the walkers
# ---------------------------------------------------------------------------


def _is_leaf(node: sympy.Basic) -> bool:
    """Return True for nodes that may stand for an input variable."""
    return isinstance(node, sympy.Symbol | AppliedUndef | sympy.Derivative)


def _short(node: sympy.Basic, depth: int = 2) -> str:
    """Return a bounded-size text of ``node`` (printing a shared DAG in full may explode)."""
    if node.is_Atom or isinstance(node, AppliedUndef) or depth <= 0:
        if node.is_Atom:
            return str(node)
        return f"{_node_name(node)}(…)"
    inner = ", ".join(_short(arg, depth - 1) for arg in node.args[:4])
    more = ", …" if len(node.args) > 4 else ""
    return f"{_node_name(node)}({inner}{more})"


def _node_name(node: sympy.Basic) -> str:
    """Return the name of a node's SymPy class (or of an undefined function)."""
    if isinstance(node, AppliedUndef):
        return str(node.func)
    return type(node).__name__


def _leaves(exprs: Iterable[sympy.Basic]) -> set[sympy.Basic]:
    """Collect the free leaves (symbols, undefined functions, derivatives) of a DAG.

    Unlike ``expr.free_symbols``, each shared sub-expression is visited once,
    so the cost is linear in the number of distinct nodes.
    """
    seen: set[sympy.Basic] = set()
    found: set[sympy.Basic] = set()
    stack = list(exprs)
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if _is_leaf(node):
            found.add(node)
        elif not node.is_Atom:
            stack.extend(node.args)
    return found


def _names(symbols: Iterable[sympy.Basic]) -> str:
    """Return a sorted, comma-separated list of the symbols' names."""
    return ", ".join(sorted(str(s) for s in symbols))


def _as_sympy(value: Any, what: str) -> sympy.Basic | MatrixBase:
    """Convert a number, SymPy object or list of them to SymPy without parsing text."""
    if isinstance(value, sympy.Basic | MatrixBase):
        return value
    if isinstance(value, list | tuple):
        return sympy.Matrix(value)
    try:
        return sympy.sympify(value, strict=True)
    except sympy.SympifyError as exc:
        raise TypeError(f"{what}: expected a SymPy expression or Matrix, got {value!r}") from exc


# ---------------------------------------------------------------------------
# SymPy → CasADi
# ---------------------------------------------------------------------------


class _Converter:
    """Memoised SymPy → CasADi walker over one symbol map."""

    def __init__(
        self,
        symbol_map: Mapping[sympy.Basic, Any],
        sym_type: type,
        memo: dict[sympy.Basic, Any] | None = None,
    ) -> None:
        self.sym_type = sym_type
        self.memo: dict[sympy.Basic, Any] = {} if memo is None else memo
        self.memo.update(symbol_map)
        self.missing: set[sympy.Basic] = set()

    # -- driving -------------------------------------------------------------

    def scalar(self, root: sympy.Basic) -> Any:
        """Convert one scalar SymPy expression; floats stay floats."""
        memo = self.memo
        if root in memo:
            return memo[root]
        stack: list[tuple[sympy.Basic, _Plan | None]] = [(root, None)]
        while stack:
            node, plan = stack.pop()
            if plan is None:
                if node in memo:
                    continue
                plan = self._plan(node)
                stack.append((node, plan))
                stack.extend((child, None) for child in plan[0] if child not in memo)
            else:
                children, combine = plan
                memo[node] = combine([memo[child] for child in children])
        return memo[root]

    def matrix(self, expr: sympy.Basic | MatrixBase) -> Any:
        """Convert a scalar or Matrix to a dense CasADi matrix of the same shape."""
        sym = self.sym_type
        if isinstance(expr, MatrixBase):
            rows, cols = expr.shape
            if rows == 0 or cols == 0:
                return sym(rows, cols)
            blocks = [
                [self._wrap(self.scalar(expr[i, j])) for j in range(cols)] for i in range(rows)
            ]
            return casadi.densify(casadi.blockcat(blocks))
        return casadi.densify(self._wrap(self.scalar(expr)))

    def _wrap(self, value: Any) -> Any:
        """Turn a Python number into a 1×1 CasADi matrix of the walker's type."""
        if isinstance(value, casadi.SX | casadi.MX):
            return value
        return self.sym_type(float(value))

    # -- planning ------------------------------------------------------------

    def _plan(self, node: sympy.Basic) -> _Plan:
        """Return the children of ``node`` and how to combine their values."""
        if node.is_Number:  # Integer, Rational, Float, ±oo, nan (not zoo)
            value = float(node)
            return (), lambda _: value
        if isinstance(node, sympy.NumberSymbol):
            value = float(node)
            return (), lambda _: value
        if node is sympy.I:
            raise TypeError(
                "cannot convert the imaginary unit I to CasADi (real only); "
                "use split_complex() and export the real and imaginary parts"
            )
        if node is sympy.true or node is sympy.false:
            value = 1.0 if node is sympy.true else 0.0
            return (), lambda _: value
        if _is_leaf(node):
            if isinstance(node, sympy.Symbol):
                self.missing.add(node)
                return (), lambda _: math.nan
            raise self._unsupported(node)

        cls = type(node)
        args = tuple(node.args)
        if cls in _UNARY:
            unary = _UNARY[cls]
            return args, lambda v: unary(v[0])
        if cls in _NARY:
            binary = _NARY[cls]
            return args, lambda v: functools.reduce(binary, v)
        if cls in _RELATIONAL:
            relation = _RELATIONAL[cls]
            return args, lambda v: relation(v[0], v[1])
        if cls is sympy.Pow:
            return self._plan_pow(node)
        if cls is sympy.atan2:
            return args, lambda v: casadi.atan2(v[0], v[1])
        if cls is sympy.Piecewise:
            flat = tuple(part for pair in args for part in pair.args)
            return flat, self._piecewise
        if cls is sympy.Heaviside:
            return args, self._heaviside
        raise self._unsupported(node)

    def _unsupported(self, node: sympy.Basic) -> TypeError:
        return TypeError(
            f"unsupported SymPy node {_node_name(node)!r} in {_short(node)}; "
            f"the converter handles: {_SUPPORTED}"
        )

    def _plan_pow(self, node: sympy.Basic) -> _Plan:
        base, expo = node.args
        if expo.is_Integer:
            n = int(expo)
            return (base,), lambda v: _int_pow(v[0], n)
        if expo == sympy.S.Half:
            return (base,), lambda v: casadi.sqrt(v[0])
        if expo == -sympy.S.Half:
            return (base,), lambda v: 1.0 / casadi.sqrt(v[0])
        if expo.is_Number:
            q = float(expo)
            return (base,), lambda v: casadi.power(v[0], q)
        return (base, expo), lambda v: casadi.power(v[0], v[1])

    def _piecewise(self, values: list[Any]) -> Any:
        """First matching branch wins; no match gives NaN (as SymPy/NumPy do)."""
        result: Any = math.nan
        pairs = list(zip(values[0::2], values[1::2], strict=True))
        for expr, cond in reversed(pairs):
            if isinstance(cond, bool | int | float):
                result = expr if cond else result
            else:
                result = casadi.if_else(cond, expr, result)
        return result

    def _heaviside(self, values: list[Any]) -> Any:
        """Heaviside(x, H0): 0 for x < 0, H0 at 0, 1 for x > 0, NaN for NaN."""
        x = values[0]
        h0 = values[1] if len(values) > 1 else 0.5
        if isinstance(x, int | float):
            return math.nan if math.isnan(x) else (0.0 if x < 0 else 1.0 if x > 0 else h0)
        at_zero = casadi.if_else(x == 0, h0, math.nan)
        return casadi.if_else(x < 0, 0.0, casadi.if_else(x > 0, 1.0, at_zero))


def _int_pow(base: Any, n: int) -> Any:
    """Integer power by binary exponentiation (CasADi ``constpow`` beyond 64)."""
    if n == 0:
        return 1.0
    if n < 0:
        return 1.0 / _int_pow(base, -n)
    if n > _MAX_EXPANDED_POWER:
        if isinstance(base, int | float):
            return float(base) ** n
        return casadi.constpow(base, n)
    result: Any = None
    square = base
    while n:
        if n & 1:
            result = square if result is None else result * square
        n >>= 1
        if n:
            square = square * square
    return result


def to_sx(
    expr: sympy.Basic | MatrixBase,
    symbol_map: Mapping[sympy.Basic, Any],
    *,
    memo: dict[sympy.Basic, Any] | None = None,
) -> Any:
    """Convert a SymPy expression or Matrix into a CasADi expression.

    Parameters
    ----------
    expr : sympy.Basic or sympy.MatrixBase
        The expression (scalar or matrix) to convert.
    symbol_map : Mapping
        Maps each free SymPy leaf of ``expr`` (a ``Symbol``, an applied
        undefined function such as ``alpha(t)``, or a ``Derivative`` of one)
        to a scalar CasADi ``SX`` or ``MX`` expression, e.g. ``x[i]`` of a
        ``casadi.SX.sym("x", n)``. The kind of graph built (SX or MX) follows
        the values of the map (SX when the map is empty).
    memo : dict, optional
        Conversion cache shared across calls. Pass the same dict (with the
        same ``symbol_map``) when converting several pieces of one graph, so
        that sub-expressions common to the pieces are converted once and
        shared.

    Returns
    -------
    casadi.SX or casadi.MX
        A dense matrix of the shape of ``expr`` (1×1 for a scalar).

    Raises
    ------
    TypeError
        If ``expr`` contains a SymPy node without a CasADi counterpart (the
        message names the node), e.g. the imaginary unit (see
        :func:`split_complex`) or an undefined function missing from the map.
    ValueError
        If ``expr`` has free symbols that ``symbol_map`` does not cover.

    Notes
    -----
    Supported nodes: numbers (Integer, Rational, Float, pi, E, ±oo, nan),
    Add, Mul, Pow (integer powers by repeated multiplication, exponent 1/2 as
    ``sqrt``, other exponents as ``pow``), sin, cos, tan, asin, acos, atan,
    atan2, sinh, cosh, tanh, asinh, acosh, atanh, exp, log, Abs (``fabs``),
    sign, floor, ceiling, Min/Max (``fmin``/``fmax``, which ignore a NaN
    argument where NumPy's ``minimum`` propagates it), Piecewise (a chain of
    ``if_else``; no matching branch gives NaN), Heaviside, relations,
    And/Or/Not (true → 1, false → 0).
    """
    sym_type = casadi.SX
    if any(isinstance(v, casadi.MX) for v in symbol_map.values()):
        sym_type = casadi.MX
    converter = _Converter(symbol_map, sym_type, memo)
    result = converter.matrix(_as_sympy(expr, "expr"))
    if converter.missing:
        raise ValueError(f"free symbols not covered by the inputs: {_names(converter.missing)}")
    return result
