"""symrv: angular motion of rolling ballistic re-entry vehicles.

One symbolic rigid-body model (SymPy) from which the reduced equations of the
roll-resonance literature are derived, compiled with CasADi into fast
functions and integrators, and checked against numerical integration.

Importing :mod:`symrv` is cheap: no derivation, compilation or heavy import
happens until a name is used.
"""

from __future__ import annotations

__all__ = ["Aero", "ConfigError", "FlightCondition", "Vehicle", "__version__", "load_vehicle"]

import importlib
from typing import Any

from symrv._lazy import submodule_loader

__version__ = "0.1.0"

_EXPORTS: dict[str, str] = {
    "Aero": "symrv.model",
    "Vehicle": "symrv.model",
    "FlightCondition": "symrv.model",
    "ConfigError": "symrv.config",
    "load_vehicle": "symrv.config",
}


#: The stage packages and modules: ``symrv.vehicles`` and the like import on first use.
_submodule, _ = submodule_loader(__name__, __path__)


def __getattr__(name: str) -> Any:
    """Import a public name, or a stage, on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        return _submodule(name)  # or AttributeError
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
