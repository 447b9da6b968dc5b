"""Imports are declared at the top of each module, where readers and the layering see them.

A function-level ``import`` hides a dependency from ``lint-imports`` and from the reader,
and in symrv it used to hold an import circle together. The only exception is an optional
dependency, a package that ``pyproject.toml`` does not require. Heavy modules needed only on
a slow path are declared at the top with :func:`symrv._lazy.lazy_import`.
"""

from __future__ import annotations

import ast
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from symrv._lazy import lazy_import

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "symrv"


def _required_distributions() -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    names = {re.split(r"[\s\[<>=!~;]", dep, maxsplit=1)[0] for dep in project["dependencies"]}
    return {name.lower().replace("-", "_") for name in names}


def _is_optional(module: str, required: set[str]) -> bool:
    top = module.split(".")[0]
    stdlib = top in sys.stdlib_module_names
    return not (stdlib or top == "symrv" or top.lower() in required or top == "distributed")


def function_level_imports(source: str, required: set[str]) -> list[tuple[int, str]]:
    """``(line, module)`` of every import inside a function that is not optional."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        for inner in ast.walk(node):
            if isinstance(inner, ast.Import):
                modules = [alias.name for alias in inner.names]
            elif isinstance(inner, ast.ImportFrom):
                modules = ["." * inner.level + (inner.module or "")]
            else:
                continue
            found += [(inner.lineno, m) for m in modules if not _is_optional(m, required)]
    return sorted(set(found))


def test_no_function_level_import_in_the_package():
    required = _required_distributions()
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        for line, module in function_level_imports(path.read_text(encoding="utf-8"), required):
            offenders.append(f"{path.relative_to(ROOT)}:{line}: import of {module}")
    assert not offenders, f"{len(offenders)} function-level imports:\n" + "\n".join(offenders)


def test_the_check_finds_a_function_level_import():
    required = _required_distributions()
    source = (
        "import math\n\ndef f():\n    import sympy\n    from symrv import trim\n    import numba\n"
    )
    assert function_level_imports(source, required) == [(4, "sympy"), (5, "symrv")]


def test_lazy_import_defers_until_first_use():
    name = "symrv.tests_lazy_probe"
    assert name not in sys.modules
    with pytest.raises(ModuleNotFoundError, match="tests_lazy_probe"):
        lazy_import(name)  # a missing module is reported where it is declared
    module = lazy_import("json.tool")
    assert module.main is sys.modules["json.tool"].main


def _run_fresh(*lines: str) -> None:
    """Run ``lines`` in a new interpreter (nothing imported yet); fail with its stderr."""
    code = "import sys\n" + "\n".join(lines) + "\n"
    run = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=False
    )
    assert run.returncode == 0, run.stderr


def test_lazy_import_of_a_submodule_runs_no_package_above_it():
    """Declaring ``symrv.plotting.maps`` imports neither ``symrv.plotting`` nor matplotlib."""
    _run_fresh(
        "from symrv._lazy import lazy_import",
        "maps = lazy_import('symrv.plotting.maps')",
        "assert 'symrv.plotting' not in sys.modules and 'matplotlib' not in sys.modules",
        "assert callable(maps.plot_stability_map) and 'matplotlib' in sys.modules",
    )


def test_the_symbolic_stage_loads_its_modules_on_first_use():
    """``from symrv import symbolic`` imports no SymPy; ``symbolic.roll`` is the module;
    an unknown name is an AttributeError naming the package."""
    _run_fresh(
        "from symrv import symbolic",
        "assert 'sympy' not in sys.modules and 'symrv.symbolic.roll' not in sys.modules",
        "import symrv.symbolic.roll as roll",
        "assert symbolic.roll is roll and 'roll' in dir(symbolic)",
        "try:",
        "    symbolic.casadi",
        "except AttributeError as e:",
        "    assert 'symrv.symbolic' in str(e) and 'casadi' in str(e)",
        "else:",
        "    raise SystemExit('no AttributeError')",
    )
