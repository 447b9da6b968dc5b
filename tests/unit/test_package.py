"""Package-level properties: cheap import, documented public API."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import subprocess
import sys
import time

import pytest

import symrv


def test_import_does_no_heavy_work():
    """`import symrv` loads neither SymPy nor CasADi and takes well under a second."""
    code = (
        "import sys, time; t0 = time.perf_counter(); import symrv; "
        "dt = time.perf_counter() - t0; "
        "mods = ('sympy', 'casadi', 'pint', 'matplotlib', 'scipy'); "
        "heavy = [m for m in mods if m in sys.modules]; "
        "print(dt, ','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    dt, heavy = out.stdout.split()[0], out.stdout.split()[1:]
    assert heavy == [], f"import symrv pulled in {heavy}"
    assert float(dt) < 0.5, f"import symrv took {dt} s"


def test_lazy_exports_resolve():
    for name in symrv.__all__:
        assert getattr(symrv, name) is not None
    with pytest.raises(AttributeError, match="no attribute"):
        symrv.does_not_exist  # noqa: B018


def _public_modules():
    skip = {"symrv.cli"}
    for info in pkgutil.walk_packages(symrv.__path__, "symrv."):
        if info.name not in skip and not info.name.split(".")[-1].startswith("_"):
            yield info.name


PHYSICS_PACKAGES = ("symrv.symbolic",)
CITATION_WORDS = ("seed", "thesis", "Eq.", "Eqs.", "docs/api.md", "Table")


@pytest.mark.parametrize("modname", sorted(_public_modules()))
def test_public_functions_have_numpydoc_docstrings(modname):
    """Every public function has a docstring whose Parameters list its arguments."""
    start = time.perf_counter()
    mod = importlib.import_module(modname)
    assert mod.__doc__, f"{modname} has no module docstring"
    names = getattr(mod, "__all__", None)
    assert names is not None, f"{modname} does not declare __all__"
    for name in names:
        obj = getattr(mod, name)
        if not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        doc = inspect.getdoc(obj)
        assert doc, f"{modname}.{name} has no docstring"
        if inspect.isfunction(obj):
            params = [
                p
                for p in inspect.signature(obj).parameters.values()
                if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
            ]
            if params:
                assert "Parameters\n----------" in doc, f"{modname}.{name}: no Parameters section"
                for p in params:
                    assert p.name in doc.split("Parameters\n----------")[1], (
                        f"{modname}.{name}: parameter {p.name!r} undocumented"
                    )
            if inspect.signature(obj).return_annotation not in (None, "None", inspect._empty):
                assert "Returns\n-------" in doc, f"{modname}.{name}: no Returns section"
            if modname.startswith(PHYSICS_PACKAGES):
                assert any(w in doc for w in CITATION_WORDS), (
                    f"{modname}.{name} does not cite the paper and equation it implements"
                )
    del start
