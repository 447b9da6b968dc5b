"""The layout of the test suite: tests never import the report scripts.

A report script in ``derivations/`` and the test of its claim must not share
the code that computes the claim, so no module under ``tests/`` (tests and
oracles alike) imports ``derivations``; the papers' printed forms import
nothing from symrv but its symbols.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parents[1]

#: What the typed-in printed forms and the comparison helpers may take from symrv.
SYMBOL_IMPORTS = {("symrv.symbolic.symbols", "SYM"), ("symrv.symbolic.fixed_plane", "FP")}


def _imports_of(source: str) -> list[tuple[str, tuple[str, ...], int]]:
    """(module, imported names, line) of every import, including import_module("...")."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(a.name, (), node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.module, tuple(a.name for a in node.names), node.lineno))
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in ("import_module", "__import__") and node.args:
                arg = node.args[0]
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    out.append((arg.value, (), node.lineno))
    return out


def _derivations_imports(source: str) -> list[int]:
    """Lines of ``source`` that import ``derivations`` or one of its modules."""
    return [
        line
        for module, _names, line in _imports_of(source)
        if module == "derivations" or module.startswith("derivations.")
    ]


def test_the_scanner_sees_every_form_of_import():
    """The check below can fail: each way of importing a report script is found."""
    source = "\n".join(
        [
            "import derivations",
            "import derivations.thesis_ball as T",
            "from derivations import seed000_roll",
            "from derivations.reductions import compile_pdf",
            "def f():",
            "    from derivations import simulator_checks",
            "    return importlib.import_module('derivations.thesis_histories')",
            "import derivations_extra",  # a different package: not flagged
            "from tests.oracles import paper_forms",
        ]
    )
    assert _derivations_imports(source) == [1, 2, 3, 4, 6, 7]


@pytest.mark.parametrize(
    "path", sorted(TESTS.rglob("*.py")), ids=lambda p: str(p.relative_to(TESTS))
)
def test_no_test_module_imports_derivations(path):
    lines = _derivations_imports(path.read_text(encoding="utf-8"))
    assert not lines, f"{path.relative_to(TESTS.parent)} imports derivations at lines {lines}"


@pytest.mark.parametrize(
    "path",
    sorted([*TESTS.glob("oracles/paper_forms*.py"), TESTS / "oracles" / "compare.py"]),
    ids=lambda p: p.name,
)
def test_printed_forms_take_only_symbols_from_symrv(path):
    """The printed forms are typed from the papers: no symrv computation in them."""
    imports = _imports_of(path.read_text(encoding="utf-8"))
    assert imports  # the file was read
    for module, names, line in imports:
        if module == "symrv" or module.startswith("symrv."):
            assert names and {(module, n) for n in names} <= SYMBOL_IMPORTS, (module, line)
