"""Modules imported on first use, declared at the top of the module that needs them.

The warm paths of symrv (a command whose compiled functions are in the cache)
never need SymPy, the derivations or the plotting stack: those are needed only
to build a missing artefact or to draw. A module declares such a dependency
once, at its top, in two lines that tools and readers see::

    from typing import TYPE_CHECKING

    from symrv._lazy import lazy_import

    if TYPE_CHECKING:  # the layering contract and type checkers see the import
        import sympy as sp
        from symrv.symbolic import reduce
    else:
        sp = lazy_import("sympy")
        reduce = lazy_import("symrv.symbolic.reduce")

``reduce.pitch_yaw_equations`` then imports :mod:`symrv.symbolic.reduce` the
first time it is read.

A package that is one stage as a whole (:mod:`symrv.symbolic`) loads its
modules on first use instead (PEP 562, :func:`submodule_loader`): its
importers write ``from symrv import symbolic`` and ``symbolic.reduce.…``,
one import line that names the stage. The import itself is :func:`importlib.import_module`,
which takes the import lock, so threads that touch a lazy module at the same
time import it once.
"""

from __future__ import annotations

__all__ = ["lazy_import", "submodule_loader"]

import importlib
import importlib.machinery
import importlib.util
import pkgutil
import sys
import types
from collections.abc import Callable, Iterable
from typing import Any


class _LazyModule(types.ModuleType):
    """Stand-in for a module that is imported when one of its attributes is read."""

    def __getattr__(self, attr: str) -> Any:
        return getattr(importlib.import_module(self.__name__), attr)

    def __dir__(self) -> list[str]:
        return dir(importlib.import_module(self.__name__))

    def __repr__(self) -> str:
        return f"<lazy module {self.__name__!r}>"


def lazy_import(name: str) -> types.ModuleType:
    """Return ``name`` as a module that is imported on first attribute access.

    Parameters
    ----------
    name : str
        Absolute dotted module name.

    Returns
    -------
    types.ModuleType
        The module itself if it is already imported, else a stand-in that
        forwards every attribute read to the module, importing it the first
        time.

    Examples
    --------
    >>> from symrv._lazy import lazy_import
    >>> fractions = lazy_import("fractions")
    >>> fractions.Fraction(1, 3) + fractions.Fraction(1, 6)
    Fraction(1, 2)
    """
    module = sys.modules.get(name)
    if isinstance(module, types.ModuleType):
        return module
    if _find_spec(name) is None:  # fail here, not at first use
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)
    return _LazyModule(name)


def submodule_loader(
    package: str, path: Iterable[str]
) -> tuple[Callable[[str], types.ModuleType], Callable[[], list[str]]]:
    """Module ``__getattr__`` and ``__dir__`` that import a package's modules on first use.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    path : iterable of str
        The package's ``__path__``: its modules are the files found there.

    Returns
    -------
    tuple of callable
        ``(__getattr__, __dir__)`` for the package's ``__init__`` (PEP 562).

    Examples
    --------
    >>> from symrv import symbolic
    >>> symbolic.symbols.SYM.V
    V
    >>> symbolic.no_such_module
    Traceback (most recent call last):
    ...
    AttributeError: module 'symrv.symbolic' has no attribute 'no_such_module'
    """
    names = frozenset(info.name for info in pkgutil.iter_modules(list(path)))

    def getattr_(name: str) -> types.ModuleType:
        if name not in names:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return importlib.import_module(f"{package}.{name}")

    def dir_() -> list[str]:
        return sorted(names | set(vars(sys.modules[package])))

    return getattr_, dir_


def _find_spec(name: str) -> importlib.machinery.ModuleSpec | None:
    """The spec of ``name``, found without running the ``__init__`` of a package above it.

    :func:`importlib.util.find_spec` imports the parent packages, which for
    ``symrv.plotting.maps`` would import matplotlib at declaration.
    """
    parent = name.rpartition(".")[0]
    if not parent:
        return importlib.util.find_spec(name)
    if parent in sys.modules:
        locations = getattr(sys.modules[parent], "__path__", None)
    else:
        parent_spec = _find_spec(parent)
        locations = None if parent_spec is None else parent_spec.submodule_search_locations
    if locations is None:
        return None
    return importlib.machinery.PathFinder.find_spec(name, list(locations))
