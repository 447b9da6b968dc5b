"""The CasADi SX operations the block-vectorised C back end supports.

For each operation code: its arity, the C expression the block back end
writes for it (as CasADi's own per-point C writes it), and whether it
compiles to vector instructions (fusable with its neighbours) or is a call
into libm. :mod:`~symrv.numeric.codegen.ir` reads a Function against this
table, :mod:`~symrv.numeric.codegen.emit` writes C from it.
"""

from __future__ import annotations

__all__: list[str] = []

from dataclasses import dataclass

import casadi


@dataclass(frozen=True)
class _Op:
    """How the block back end writes one CasADi operation in C."""

    arity: int
    template: str  # C expression of the operands {0} (and {1})
    inline: bool  # compiled to vector instructions, fusable with its neighbours


def _block_ops() -> dict[int, _Op]:
    """Return the CasADi SX operations the block back end emits, by operation code.

    Each is written as CasADi's own generated C writes it for one point
    (``casadi/core/calculus.hpp``), so the two C back ends perform the same
    IEEE operations; the comparisons and logic are written without branches
    (``x != 0`` is C's truth of a double: NaN is true) so that they vectorise.
    """
    c = casadi
    calls1 = {
        c.OP_EXP: "exp", c.OP_LOG: "log", c.OP_SIN: "sin", c.OP_COS: "cos", c.OP_TAN: "tan",
        c.OP_ASIN: "asin", c.OP_ACOS: "acos", c.OP_ATAN: "atan", c.OP_SINH: "sinh",
        c.OP_COSH: "cosh", c.OP_TANH: "tanh", c.OP_ASINH: "asinh", c.OP_ACOSH: "acosh",
        c.OP_ATANH: "atanh", c.OP_FLOOR: "floor", c.OP_CEIL: "ceil", c.OP_ERF: "erf",
        c.OP_LOG1P: "log1p", c.OP_EXPM1: "expm1",
    }  # fmt: skip
    calls2 = {
        c.OP_POW: "pow", c.OP_CONSTPOW: "pow", c.OP_ATAN2: "atan2", c.OP_FMIN: "fmin",
        c.OP_FMAX: "fmax", c.OP_HYPOT: "hypot", c.OP_FMOD: "fmod",
        c.OP_REMAINDER: "remainder",
    }  # fmt: skip
    ops = {op: _Op(1, f"{name}({{0}})", False) for op, name in calls1.items()}
    ops.update({op: _Op(2, f"{name}({{0}}, {{1}})", False) for op, name in calls2.items()})
    inline1 = {
        c.OP_NEG: "(-{0})",
        c.OP_SQ: "({0} * {0})",
        c.OP_TWICE: "(2. * {0})",
        c.OP_INV: "(1. / {0})",
        c.OP_SQRT: "sqrt({0})",
        c.OP_FABS: "fabs({0})",
        c.OP_SIGN: "({0} < 0 ? -1. : {0} > 0 ? 1. : {0})",
        c.OP_NOT: "(double) ({0} == 0.)",
    }
    inline2 = {
        c.OP_ADD: "({0} + {1})",
        c.OP_SUB: "({0} - {1})",
        c.OP_MUL: "({0} * {1})",
        c.OP_DIV: "({0} / {1})",
        c.OP_COPYSIGN: "copysign({0}, {1})",
        c.OP_LT: "(double) ({0} < {1})",
        c.OP_LE: "(double) ({0} <= {1})",
        c.OP_EQ: "(double) ({0} == {1})",
        c.OP_NE: "(double) ({0} != {1})",
        c.OP_AND: "(double) (({0} != 0.) & ({1} != 0.))",
        c.OP_OR: "(double) (({0} != 0.) | ({1} != 0.))",
        c.OP_IF_ELSE_ZERO: "({0} != 0. ? {1} : 0.)",
    }
    ops.update({op: _Op(1, text, True) for op, text in inline1.items()})
    ops.update({op: _Op(2, text, True) for op, text in inline2.items()})
    return ops


_BLOCK_OPS: dict[int, _Op] = _block_ops()

# Operations whose result does not depend on the order of the operands, bit for bit.
_COMMUTATIVE = frozenset(
    (casadi.OP_ADD, casadi.OP_MUL, casadi.OP_EQ, casadi.OP_NE, casadi.OP_AND, casadi.OP_OR)
)


def _op_name(op: int) -> str:
    """Return CasADi's name of an operation code (``OP_...``), for messages."""
    for name in dir(casadi):
        if name.startswith("OP_") and getattr(casadi, name) == op:
            return name
    return f"operation {op}"
