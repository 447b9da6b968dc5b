"""CasADi's instruction list read into the block back end's single-assignment form.

:func:`_read_algorithm` walks the algorithm of a scalar-input SX Function
(``instruction_id``/``instruction_input``/``instruction_output``) into a
list of :class:`_Instruction`, each operand named by its position in the
list; :mod:`~symrv.numeric.codegen.emit` writes C from that list.
"""

from __future__ import annotations

__all__ = ["UnsupportedOperationError"]

from dataclasses import dataclass
from typing import Any

import casadi

from symrv.numeric.codegen.ops import _BLOCK_OPS, _COMMUTATIVE, _op_name


@dataclass(frozen=True)
class _Instruction:
    """One step of a CasADi SX algorithm, its operands named by their position in it."""

    op: int
    args: tuple[int, ...] = ()
    index: int = -1  # the input (OP_INPUT) or output (OP_OUTPUT) number
    value: float = 0.0  # OP_CONST


class UnsupportedOperationError(NotImplementedError):
    """The block-vectorised C back end cannot emit an operation of the Function."""


def _read_algorithm(function: casadi.Function) -> list[_Instruction]:
    """Return the algorithm of a scalar-input SX ``function`` in single-assignment form.

    CasADi reuses work-vector entries; here each result is named by its
    position in the returned list instead, so that whether a value varies
    along the grid is a property of the value. Repeated operations on the
    same operands (up to the order of the operands of ``+``, ``*``, ``==``,
    ``!=``, which IEEE arithmetic makes exactly commutative) are kept once:
    the values are the same bit for bit.

    Raises
    ------
    UnsupportedOperationError
        For an operation outside :func:`~symrv.numeric.codegen.ops._block_ops` (e.g. a call node).
    """
    if not function.is_a("SXFunction"):
        raise UnsupportedOperationError(f"{function.name()} is not an SX Function")
    program: list[_Instruction] = []
    current: dict[int, int] = {}  # work-vector entry -> position of the value it holds
    seen: dict[tuple[Any, ...], int] = {}
    for k in range(function.n_instructions()):
        op = function.instruction_id(k)
        ins = list(function.instruction_input(k))
        outs = list(function.instruction_output(k))
        if op == casadi.OP_OUTPUT:
            program.append(_Instruction(op, (current[ins[0]],), index=outs[0]))
            continue
        if op == casadi.OP_INPUT:
            if ins[1] != 0:
                raise UnsupportedOperationError("inputs must be scalars")
            instruction = _Instruction(op, index=ins[0])
        elif op == casadi.OP_CONST:
            instruction = _Instruction(op, value=float(function.instruction_constant(k)))
        else:
            spec = _BLOCK_OPS.get(op)
            if spec is None or len(ins) != spec.arity:
                raise UnsupportedOperationError(
                    f"the block-vectorised C back end does not support {_op_name(op)} "
                    f"(instruction {k} of {function.name()})"
                )
            args = tuple(current[w] for w in ins)
            if op in _COMMUTATIVE:
                args = tuple(sorted(args))
            instruction = _Instruction(op, args)
        key = (instruction.op, instruction.args, instruction.index, float.hex(instruction.value))
        if key not in seen:
            seen[key] = len(program)
            program.append(instruction)
        current[outs[0]] = seen[key]
    return program
