"""SymPy → CasADi (and SymPy → NumPy) conversion.

This is the only module of :mod:`symrv` that imports both SymPy and CasADi.
Symbolic results derived with SymPy cross over to the numerical side here:

* :func:`to_casadi` turns named SymPy expressions (scalars or matrices) of
  named inputs into a :class:`casadi.Function` with named inputs and outputs;
* :func:`to_sx` exposes the converter for callers that assemble larger CasADi
  graphs (integrators, root finders) from several SymPy pieces;
* :func:`jacobian_function` builds the exact Jacobian of the outputs with
  respect to chosen inputs;
* :func:`split_complex` rewrites a complex expression as its real and
  imaginary parts (CasADi is real), so that complex results such as the
  complex angle of attack ξ = β + iα can be exported as two real outputs;
* :func:`to_numpy` is the vectorised NumPy fallback (``sympy.lambdify``).

The converter walks the expression as a directed acyclic graph: every distinct
sub-expression is converted once (memoised on the SymPy node), so common
sub-expressions stay shared in the CasADi graph instead of being expanded into
a tree. The walk uses an explicit stack, so deep expressions do not hit
Python's recursion limit.

Derivatives
-----------
Besides :func:`jacobian_function`, any converted graph can be differentiated
with CasADi directly::

    f = to_casadi({"y": expr_matrix}, {"x": [x0, x1]}, "f")
    J = f.jacobian()            # inputs (x, y), output "jac_y_x"

or, on the expressions, ``casadi.jacobian(to_sx(expr, symbol_map), x_sx)``.
"""

from __future__ import annotations

import functools
import math
import operator
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import casadi
import sympy
from sympy.core.function import AppliedUndef
from sympy.matrices import MatrixBase

__all__ = [
    "jacobian_function",
    "split_complex",
    "to_casadi",
    "to_numpy",
    "to_sx",
]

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


@dataclass(frozen=True)
class _Graph:
    """Named CasADi inputs and outputs built from SymPy."""

    in_names: list[str]
    in_syms: list[Any]
    out_names: list[str]
    out_exprs: list[Any]


def _normalise_inputs(
    inputs: Mapping[str, sympy.Basic | Sequence[sympy.Basic]],
) -> dict[str, list[sympy.Basic]]:
    if not isinstance(inputs, Mapping):
        raise TypeError(
            f"inputs must be a mapping name -> Symbol or sequence of Symbols, got {type(inputs)}"
        )
    result: dict[str, list[sympy.Basic]] = {}
    owner: dict[sympy.Basic, str] = {}
    for name, value in inputs.items():
        if not isinstance(name, str) or not name:
            raise TypeError(f"input names must be non-empty strings, got {name!r}")
        if isinstance(value, MatrixBase):
            elements = list(value)
        elif isinstance(value, sympy.Basic):
            elements = [value]
        elif isinstance(value, Sequence) and not isinstance(value, str):
            elements = list(value)
        else:
            raise TypeError(f"input {name!r}: expected a Symbol or a sequence of Symbols")
        for element in elements:
            if not isinstance(element, sympy.Basic) or not _is_leaf(element):
                raise TypeError(
                    f"input {name!r}: {element!r} is not a Symbol, an applied undefined "
                    "function or a Derivative"
                )
            if element in owner:
                raise ValueError(
                    f"symbol {element} appears in inputs {owner[element]!r} and {name!r}"
                )
            owner[element] = name
        result[name] = elements
    return result


def _normalise_outputs(outputs: Any) -> dict[str, sympy.Basic | MatrixBase]:
    if isinstance(outputs, sympy.Basic | MatrixBase):
        outputs = [outputs]
    if isinstance(outputs, Mapping):
        items = list(outputs.items())
    elif isinstance(outputs, Sequence) and not isinstance(outputs, str):
        items = [(f"out{i}", value) for i, value in enumerate(outputs)]
    else:
        raise TypeError(
            f"outputs must be a mapping name -> expression or a sequence, got {type(outputs)}"
        )
    result: dict[str, sympy.Basic | MatrixBase] = {}
    for name, value in items:
        if not isinstance(name, str) or not name:
            raise TypeError(f"output names must be non-empty strings, got {name!r}")
        result[name] = _as_sympy(value, f"output {name!r}")
    return result


def _build_graph(outputs: Any, inputs: Mapping[str, Any], *, sx: bool) -> _Graph:
    in_map = _normalise_inputs(inputs)
    out_map = _normalise_outputs(outputs)
    clash = set(in_map) & set(out_map)
    if clash:
        raise ValueError(f"names used for both an input and an output: {_names(clash)}")
    sym_type = casadi.SX if sx else casadi.MX
    in_syms = []
    symbol_map: dict[sympy.Basic, Any] = {}
    for name, elements in in_map.items():
        sym = sym_type.sym(name, len(elements))
        in_syms.append(sym)
        for i, element in enumerate(elements):
            symbol_map[element] = sym[i]
    converter = _Converter(symbol_map, sym_type)
    out_exprs = [converter.matrix(value) for value in out_map.values()]
    if converter.missing:
        raise ValueError(f"free symbols not covered by the inputs: {_names(converter.missing)}")
    return _Graph(list(in_map), in_syms, list(out_map), out_exprs)


def to_casadi(
    outputs: Mapping[str, Any] | Sequence[Any] | sympy.Basic | MatrixBase,
    inputs: Mapping[str, sympy.Basic | Sequence[sympy.Basic]],
    name: str = "f",
    *,
    sx: bool = True,
    options: Mapping[str, Any] | None = None,
) -> casadi.Function:
    """Build a CasADi Function with named inputs and outputs from SymPy expressions.

    Parameters
    ----------
    outputs : Mapping, Sequence, sympy.Basic or sympy.MatrixBase
        Mapping output name → SymPy expression or Matrix (a list of
        expressions is taken as a column vector). A sequence names its
        outputs ``out0``, ``out1``, ...; a single expression or Matrix is
        ``out0``. Matrix outputs keep their shape.
    inputs : Mapping
        Mapping input name → ``Symbol`` (a 1×1 input) or sequence / Matrix of
        Symbols (a column vector input of that length, in that order). Applied
        undefined functions (``alpha(t)``) and their ``Derivative`` may stand
        where a Symbol does.
    name : str, default "f"
        Name of the Function (and of its generated C entry point).
    sx : bool, default True
        Build an ``SX`` graph (scalar operations, fastest to evaluate and to
        generate C from). With ``False`` the graph is ``MX``.
    options : Mapping, optional
        Options passed to ``casadi.Function``.

    Returns
    -------
    casadi.Function
        Function with ``name_in()`` equal to the keys of ``inputs`` and
        ``name_out()`` equal to the output names; all outputs dense.

    Raises
    ------
    TypeError
        For a SymPy node without a CasADi counterpart (named in the message),
        or malformed ``outputs``/``inputs``.
    ValueError
        If the outputs have free symbols not covered by ``inputs`` (listed in
        the message), a symbol appears in two inputs, or a name is both an
        input and an output.

    See Also
    --------
    to_sx : the converter, for assembling larger graphs.
    split_complex : export a complex expression as two real outputs.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> f = to_casadi({"r": sp.sqrt(x**2 + y**2)}, {"x": x, "y": y}, "radius")
    >>> f.name_in(), f.name_out()
    (['x', 'y'], ['r'])
    >>> float(f(3.0, 4.0))
    5.0
    """
    graph = _build_graph(outputs, inputs, sx=sx)
    return casadi.Function(
        name,
        graph.in_syms,
        graph.out_exprs,
        graph.in_names,
        graph.out_names,
        dict(options or {}),
    )


def jacobian_function(
    outputs: Mapping[str, Any] | Sequence[Any] | sympy.Basic | MatrixBase,
    inputs: Mapping[str, sympy.Basic | Sequence[sympy.Basic]],
    wrt: str | Sequence[str],
    name: str = "jacobian",
    *,
    sx: bool = True,
    with_outputs: bool = False,
) -> casadi.Function:
    """Build a CasADi Function returning exact Jacobians of SymPy outputs.

    Parameters
    ----------
    outputs : Mapping, Sequence, sympy.Basic or sympy.MatrixBase
        As for :func:`to_casadi`.
    inputs : Mapping
        As for :func:`to_casadi`; the Function takes all of these inputs.
    wrt : str or sequence of str
        Names of the inputs to differentiate with respect to.
    name : str, default "jacobian"
        Name of the Function.
    sx : bool, default True
        Build an ``SX`` graph (else ``MX``).
    with_outputs : bool, default False
        Also return the outputs themselves, ahead of the Jacobians.

    Returns
    -------
    casadi.Function
        For each output ``y`` and each ``x`` in ``wrt``, an output
        ``jac_y_x`` of shape ``(numel(y), numel(x))``: the derivative of
        ``vec(y)`` (CasADi's column-major order; for a column vector simply
        ``y``) with respect to ``x``. Outputs are dense.

    Raises
    ------
    ValueError
        If a name in ``wrt`` is not an input; otherwise as :func:`to_casadi`.
    """
    graph = _build_graph(outputs, inputs, sx=sx)
    wrt_names = [wrt] if isinstance(wrt, str) else list(wrt)
    unknown = [w for w in wrt_names if w not in graph.in_names]
    if unknown:
        raise ValueError(f"wrt names {unknown} are not inputs; inputs are {graph.in_names}")
    sym_of = dict(zip(graph.in_names, graph.in_syms, strict=True))
    out_names: list[str] = list(graph.out_names) if with_outputs else []
    out_exprs: list[Any] = list(graph.out_exprs) if with_outputs else []
    for out_name, out_expr in zip(graph.out_names, graph.out_exprs, strict=True):
        for w in wrt_names:
            out_names.append(f"jac_{out_name}_{w}")
            out_exprs.append(casadi.densify(casadi.jacobian(casadi.vec(out_expr), sym_of[w])))
    return casadi.Function(name, graph.in_syms, out_exprs, graph.in_names, out_names)


# ---------------------------------------------------------------------------
# Complex → real and imaginary parts
# ---------------------------------------------------------------------------

_Parts = tuple[sympy.Basic, sympy.Basic]
_ZERO = sympy.S.Zero


def _cmul(x: _Parts, y: _Parts) -> _Parts:
    a, b = x
    c, d = y
    if b is _ZERO:
        return a * c, a * d
    if d is _ZERO:
        return a * c, b * c
    return a * c - b * d, a * d + b * c


def _cpow_int(z: _Parts, n: int) -> _Parts:
    if n == 0:
        return sympy.S.One, _ZERO
    if n < 0:
        a, b = _cpow_int(z, -n)
        den = a**2 + b**2
        return a / den, -b / den
    result: _Parts | None = None
    square = z
    while n:
        if n & 1:
            result = square if result is None else _cmul(result, square)
        n >>= 1
        if n:
            square = _cmul(square, square)
    assert result is not None
    return result


def _cexp(z: _Parts) -> _Parts:
    a, b = z
    scale = sympy.exp(a)
    return scale * sympy.cos(b), scale * sympy.sin(b)


def _clog(z: _Parts) -> _Parts:
    a, b = z
    return sympy.log(a**2 + b**2) / 2, sympy.atan2(b, a)


def _cpow(base: _Parts, expo: _Parts, expo_node: sympy.Basic) -> _Parts:
    if expo_node.is_Integer:
        return _cpow_int(base, int(expo_node))
    a, b = base
    c, d = expo
    theta = sympy.atan2(b, a)
    if d is _ZERO:
        # Principal branch |z|^c (cos cθ + i sin cθ).
        magnitude = (a**2 + b**2) ** (c / 2)
        return magnitude * sympy.cos(c * theta), magnitude * sympy.sin(c * theta)
    log_abs = sympy.log(a**2 + b**2) / 2
    return _cexp((c * log_abs - d * theta, d * log_abs + c * theta))


def _ctrig(cls: type, z: _Parts) -> _Parts:
    a, b = z
    sin, cos, sinh, cosh = sympy.sin, sympy.cos, sympy.sinh, sympy.cosh
    if cls is sympy.sin:
        return sin(a) * cosh(b), cos(a) * sinh(b)
    if cls is sympy.cos:
        return cos(a) * cosh(b), -sin(a) * sinh(b)
    if cls is sympy.sinh:
        return sinh(a) * cos(b), cosh(a) * sin(b)
    if cls is sympy.cosh:
        return cosh(a) * cos(b), sinh(a) * sin(b)
    if cls is sympy.tan:
        den = cos(2 * a) + cosh(2 * b)
        return sin(2 * a) / den, sinh(2 * b) / den
    # tanh
    den = cosh(2 * a) + cos(2 * b)
    return sinh(2 * a) / den, sin(2 * b) / den


_TRIG = (sympy.sin, sympy.cos, sympy.tan, sympy.sinh, sympy.cosh, sympy.tanh)


class _ComplexSplitter:
    """Memoised walker returning (real part, imaginary part) of each node."""

    def __init__(self, is_real: Callable[[sympy.Basic], bool]) -> None:
        self.is_real = is_real
        self.memo: dict[sympy.Basic, _Parts] = {}

    def split(self, root: sympy.Basic) -> _Parts:
        memo = self.memo
        stack: list[tuple[sympy.Basic, bool]] = [(root, False)]
        while stack:
            node, ready = stack.pop()
            if node in memo:
                continue
            children = self._children(node)
            if not ready:
                stack.append((node, True))
                stack.extend((child, False) for child in children if child not in memo)
                continue
            memo[node] = self._combine(node, children, [memo[c] for c in children])
        return memo[root]

    def _children(self, node: sympy.Basic) -> tuple[sympy.Basic, ...]:
        if node.is_Atom or _is_leaf(node):
            return ()
        if isinstance(node, sympy.Piecewise):
            return tuple(part for pair in node.args for part in pair.args)
        return tuple(node.args)

    def _combine(
        self, node: sympy.Basic, children: tuple[sympy.Basic, ...], parts: list[_Parts]
    ) -> _Parts:
        if node is sympy.I:
            return _ZERO, sympy.S.One
        if _is_leaf(node):
            if self.is_real(node):
                return node, _ZERO
            return sympy.re(node), sympy.im(node)
        if node.is_Atom:
            if node.is_extended_real is False:
                raise TypeError(f"split_complex: unsupported complex atom {node}")
            return node, _ZERO
        cls = type(node)
        if cls in (sympy.re, sympy.im, sympy.conjugate, sympy.Abs, sympy.arg):
            a, b = parts[0]
            if cls is sympy.re:
                return a, _ZERO
            if cls is sympy.im:
                return b, _ZERO
            if cls is sympy.conjugate:
                return a, -b
            if cls is sympy.Abs:
                return (sympy.Abs(a), _ZERO) if b is _ZERO else (sympy.sqrt(a**2 + b**2), _ZERO)
            return sympy.atan2(b, a), _ZERO
        if all(im is _ZERO for _, im in parts):
            # A function of real arguments is taken as real (documented rule).
            if all(re is child for child, (re, _) in zip(children, parts, strict=True)):
                return node, _ZERO
            reals = [re for re, _ in parts]
            if cls is sympy.Piecewise:
                return sympy.Piecewise(*zip(reals[0::2], reals[1::2], strict=True)), _ZERO
            return node.func(*reals), _ZERO
        if cls is sympy.Add:
            return sympy.Add(*(p[0] for p in parts)), sympy.Add(*(p[1] for p in parts))
        if cls is sympy.Mul:
            real_factor = sympy.Mul(*(re for re, im in parts if im is _ZERO))
            result: _Parts = (real_factor, _ZERO)
            for part in parts:
                if part[1] is not _ZERO:
                    result = _cmul(result, part)
            return result
        if cls is sympy.Pow:
            return _cpow(parts[0], parts[1], node.args[1])
        if cls is sympy.exp:
            return _cexp(parts[0])
        if cls is sympy.log:
            return _clog(parts[0])
        if cls in _TRIG:
            return _ctrig(cls, parts[0])
        if cls is sympy.Piecewise:
            exprs, conds = parts[0::2], parts[1::2]
            if any(im is not _ZERO for _, im in conds):
                raise TypeError("split_complex: Piecewise conditions must be real")
            pieces_re = [(e[0], c[0]) for e, c in zip(exprs, conds, strict=True)]
            pieces_im = [(e[1], c[0]) for e, c in zip(exprs, conds, strict=True)]
            return sympy.Piecewise(*pieces_re), sympy.Piecewise(*pieces_im)
        raise TypeError(
            f"split_complex: no rule for {_node_name(node)!r} of a complex argument "
            f"in {_short(node)}"
        )


def split_complex(
    expr: sympy.Basic | MatrixBase,
    real_symbols: Iterable[sympy.Basic] | None = None,
) -> tuple[Any, Any]:
    """Split a complex SymPy expression into real and imaginary parts.

    Parameters
    ----------
    expr : sympy.Basic or sympy.MatrixBase
        Expression (or Matrix, split elementwise) possibly containing the
        imaginary unit ``I``.
    real_symbols : iterable of sympy.Basic, optional
        Leaves (Symbols, applied undefined functions) to be taken as real.
        By default every free leaf of ``expr`` is real. Leaves whose SymPy
        assumptions already say real count as real in any case; any other
        leaf ``z`` appears as ``re(z)``, ``im(z)`` in the result.

    Returns
    -------
    tuple
        ``(re, im)``, SymPy expressions (or Matrices) free of ``I`` when all
        leaves are real, ready for :func:`to_casadi`.

    Raises
    ------
    TypeError
        If a function without a complex rule is applied to a complex
        argument (supported: Add, Mul, Pow, exp, log, sin, cos, tan, sinh,
        cosh, tanh, re, im, conjugate, Abs, arg, Piecewise with real
        conditions).

    Notes
    -----
    The split is a memoised walk of the expression graph (linear in its
    number of distinct nodes), equivalent to ``expr.as_real_imag()`` with the
    leaves declared real, but it does not leave unevaluated ``re(...)``/
    ``im(...)`` of compound arguments behind and does not expand the
    expression. Sub-expressions free of ``I`` whose leaves are real are kept
    as they stand and taken as real (``sqrt(x)`` is its own real part; for
    ``x < 0`` it evaluates to NaN numerically, as in real NumPy).
    Non-integer powers and ``log`` use the principal branch
    (``atan2(im, re)`` for the argument), as NumPy does.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c = sp.symbols("a b c")
    >>> split_complex((a + sp.I * b) * (c + sp.I))
    (a*c - b, a + b*c)
    """
    extra = set(real_symbols) if real_symbols is not None else None

    def is_real(leaf: sympy.Basic) -> bool:
        return extra is None or leaf in extra or leaf.is_extended_real is True

    splitter = _ComplexSplitter(is_real)
    if isinstance(expr, MatrixBase):
        pairs = [splitter.split(e) for e in expr]
        rows, cols = expr.shape
        return (
            sympy.Matrix(rows, cols, [p[0] for p in pairs]),
            sympy.Matrix(rows, cols, [p[1] for p in pairs]),
        )
    return splitter.split(_as_sympy(expr, "expr"))


# ---------------------------------------------------------------------------
# SymPy → NumPy
# ---------------------------------------------------------------------------


def to_numpy(
    outputs: Sequence[sympy.Basic],
    inputs: Sequence[sympy.Basic],
    *,
    cse: bool = True,
) -> Callable[..., list[Any]]:
    """Vectorise SymPy expressions with ``sympy.lambdify`` for NumPy arrays.

    Parameters
    ----------
    outputs : sequence of sympy.Basic
        Scalar expressions.
    inputs : sequence of sympy.Basic
        The leaves, in the order of the returned function's arguments.
    cse : bool, default True
        Let ``lambdify`` extract common sub-expressions first.

    Returns
    -------
    callable
        ``fn(*arrays) -> list``: one NumPy array (or Python scalar, for an
        output not depending on the inputs) per output.

    Raises
    ------
    ValueError
        If the outputs have free symbols not among ``inputs``.
    TypeError
        If an output is a Matrix or not a SymPy expression.

    Notes
    -----
    ``lambdify`` prints the expressions as trees; with ``cse=True`` shared
    sub-expressions are extracted first, but SymPy's ``cse`` itself walks
    the tree, so expressions that are small only as a DAG (deeply nested
    repetitions) are slow to vectorise here, unlike :func:`to_casadi`.
    """
    exprs = []
    for i, value in enumerate(outputs):
        expr = _as_sympy(value, f"output {i}")
        if isinstance(expr, MatrixBase):
            raise TypeError(f"output {i}: expected a scalar expression, got a Matrix")
        exprs.append(expr)
    missing = _leaves(exprs) - set(inputs)
    if missing:
        raise ValueError(f"free symbols not covered by the inputs: {_names(missing)}")
    return sympy.lambdify(list(inputs), exprs, modules="numpy", cse=cse)
