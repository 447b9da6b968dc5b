"""Complex SymPy expressions split into real and imaginary parts (CasADi is real).

:func:`split_complex` rewrites a complex expression, such as the complex angle of
attack ξ = β + iα, as two real ones that :func:`symrv.numeric.bridge.to_casadi`
exports as two real outputs.
"""

from __future__ import annotations

__all__ = ["split_complex"]

from collections.abc import Callable, Iterable
from typing import Any

import sympy
from sympy.matrices import MatrixBase

from symrv.numeric.bridge.expressions import _as_sympy, _is_leaf, _node_name, _short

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
