"""The printed form of derived expressions is unambiguous.

``str()`` of a SymPy expression prints the imaginary unit as ``I``, Euler's
number as ``E`` and π as ``pi``. A glossary symbol of one of those names would
print the same as the constant (the transverse inertia was once ``I``), so a
user reading ``print(eq.B)`` could not tell ``I·CA`` (imaginary) from ``I·CA``
(inertia). Read back with the glossary's names, the printed text must give
the very expression printed.
"""

from __future__ import annotations

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from symrv.symbolic import reduce
from symrv.symbolic.symbols import GLOSSARY

#: Names SymPy's str printer gives to its own constants and singletons.
PRINTED_CONSTANTS = {"I", "E", "pi", "oo", "zoo", "nan", "EulerGamma", "GoldenRatio", "Catalan"}


def test_no_glossary_symbol_prints_like_a_sympy_constant():
    clashes = sorted(set(GLOSSARY) & PRINTED_CONSTANTS)
    assert not clashes, f"glossary names printed like SymPy constants: {clashes}"


def test_printed_complex_equation_reads_back_as_itself():
    eq = reduce.complex_aoa_equation()
    names = {info.name: info.symbol() for info in GLOSSARY.values()}
    for part in (eq.A, eq.B, eq.C):
        assert part.has(sp.I)  # each complex coefficient holds the imaginary unit
        text = str(part)
        back = parse_expr(text, local_dict=names)  # our own printed text, not user input
        assert sp.simplify(back - part) == 0, text
    # the transverse inertia prints under its own name
    assert "It" in str(eq.B)
