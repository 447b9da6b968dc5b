"""The layering of symrv: each stage imports only the stages below it.

The contracts are in ``pyproject.toml`` (``[tool.importlinter]``) and ``make test`` runs
``lint-imports``. Here the same check runs on the package as it is, and on copies of
it with one deliberately wrong import, to show that the contracts can fail.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: import-linter's command, installed with the dev extras beside this interpreter.
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")


def _lint(root: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(root)}  # the copy's symrv before the installed one
    return subprocess.run(
        [str(LINT_IMPORTS), "--no-cache", "--config", str(root / "pyproject.toml")],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )


def _copy_with(tmp_path: Path, module: str, line: str) -> Path:
    shutil.copytree(
        ROOT / "symrv",
        tmp_path / "symrv",
        ignore=shutil.ignore_patterns("__pycache__", "*.so", "*.c"),
    )
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    path = tmp_path / Path(*module.split(".")).with_suffix(".py")
    with path.open("a", encoding="utf-8") as fh:
        fh.write(f"\n{line}  # deliberately against the layering\n")
    return tmp_path


def test_the_package_keeps_every_contract():
    run = _lint(ROOT)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-2000:]
    assert "0 broken" in run.stdout


@pytest.mark.parametrize(
    ("module", "line", "contract", "names"),
    [
        (
            "symrv.linear",
            "import symrv.maps",
            "Stages depend only on the stages below them",
            "symrv.linear -> symrv.maps",
        ),
        (
            "symrv.numeric.bridge.functions",
            "from symrv import simulate",
            "Stages depend only on the stages below them",
            "symrv.numeric.bridge.functions -> symrv.simulate",
        ),
        (
            "symrv.symbolic.aero",
            "import casadi",
            "The symbolic model is SymPy only",
            "symrv.symbolic.aero -> casadi",
        ),
        (
            "symrv.model",
            "import sympy",
            "The physical data model knows no derivation",
            "symrv.model -> sympy",
        ),
        (
            "symrv.report.build",
            "import tests.oracles.compare",
            "The installed package never imports the repository's report scripts or tests",
            "symrv.report.build -> tests",
        ),
    ],
)
def test_an_import_against_the_layering_breaks_a_contract(tmp_path, module, line, contract, names):
    run = _lint(_copy_with(tmp_path, module, line))
    assert run.returncode != 0, run.stdout[-3000:]
    broken = run.stdout.split("Broken contracts", 1)[-1]
    assert contract in broken and names in broken, run.stdout[-3000:]
