"""Named CasADi Functions and NumPy callables built from SymPy expressions.

:func:`to_casadi` and :func:`jacobian_function` compile named SymPy outputs of
named inputs with the converter of :mod:`symrv.numeric.bridge.expressions`;
:func:`to_numpy` is the vectorised NumPy fallback (``sympy.lambdify``).
"""

from __future__ import annotations

__all__ = ["jacobian_function", "to_casadi", "to_numpy"]

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import casadi
import sympy
from sympy.matrices import MatrixBase

from symrv.numeric.bridge.expressions import _as_sympy, _Converter, _is_leaf, _leaves, _names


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
# SymPy → NumPy
# ---------------------------------------------------------------------------


def to_numpy(
    outputs: Sequence[sympy.Basic],
    inputs: Sequence[sympy.Basic],
    *,
    cse: bool = True,
    modules: str = "numpy",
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
    modules : str, default "numpy"
        ``lambdify``'s numerical module: ``"math"`` evaluates scalar floats
        with Python's :mod:`math` instead of NumPy arrays.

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
    return sympy.lambdify(list(inputs), exprs, modules=modules, cse=cse)
