"""Stability of real polynomials (package; being split into topic modules)."""

from symrv.stability.routh import (
    RouthArray,
    epicyclic_modes,
    hurwitz_conditions,
    is_stable,
    quartic_roots,
    routh_array,
)

__all__ = [
    "RouthArray",
    "epicyclic_modes",
    "hurwitz_conditions",
    "is_stable",
    "quartic_roots",
    "routh_array",
]
