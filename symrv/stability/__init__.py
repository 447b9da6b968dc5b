r"""Stability of real polynomials: Routh array, Hurwitz conditions, quartic roots.

Generic tools for characteristic polynomials given **highest power first**,
``[a0, a1, ..., an]`` for :math:`a_0 s^n + a_1 s^{n-1} + \dots + a_n`. The
coefficients may be numbers or SymPy expressions (the Routh array and the
Hurwitz conditions work symbolically; :func:`is_stable` and
:func:`quartic_roots` need numbers).

- :func:`routh_array` — the Routh array with the two special cases handled
  and flagged: a zero first-column pivot (ε method, evaluated in the limit
  ε → 0⁺) and a vanishing row (auxiliary polynomial). Seed 004 (Hodapp,
  unsymmetrical stability derivatives) Eq. 39 is the quartic case.
- :func:`hurwitz_conditions` — the expressions that must all be positive for
  every root to lie in the open left half plane (seed 004 Eq. 39 for the
  quartic: c, f, k, ℓ > 0 and cfk − k² − c²ℓ > 0).
- :func:`is_stable` — the exact numeric verdict.
- :func:`quartic_roots` — the four roots of a real quartic in closed form by
  the depressed quartic and Ferrari's resolvent cubic (seed 004 Eqs. 19–25).
- :func:`epicyclic_modes` — the fast and slow modes of a vehicle
  (seed 004 Eqs. 27–34, 44–45), from :mod:`symrv.stability.modes`.

Modules
-------
- :mod:`symrv.stability.routh` — Routh array, special cases, Hurwitz
  conditions, root-location counts, :func:`is_stable`.
- :mod:`symrv.stability.quartic` — the closed-form quartic solver.
- :mod:`symrv.stability.modes` — :func:`epicyclic_modes` and the critical
  roll rates of a vehicle, from the seed 004 mode derivations of
  :mod:`symrv.symbolic.modes` (depressed quartic, perturbation roots,
  critical roll rates, static boundary).
- ``symrv.stability._coefficients`` — coefficient validation and exact
  conversion shared by the above.

The names above are re-exported here; the other names of the modules are
imported from them.

Exact arithmetic
----------------
The Routh array, the Hurwitz conditions and :func:`is_stable` work on the exact
rational values of numeric coefficients, with no tolerance anywhere
(:mod:`symrv.stability.routh`, "Exact arithmetic").

Validation
----------
Coefficients must be a non-empty one-dimensional sequence of real numbers
(``int``, ``float``, NumPy scalars, :class:`fractions.Fraction`,
:class:`decimal.Decimal`) or real SymPy expressions. An empty sequence, a
zero leading coefficient, NaN or infinite values and complex values raise
:class:`ValueError`; anything else (strings, ``None``, booleans, nested
sequences) raises :class:`TypeError`. The message names the offending
coefficient by its index. A complex value is accepted only when its
imaginary part is exactly zero.

A polynomial of degree 0 (one non-zero constant) has no roots: it is stable
vacuously, its Routh array is the single row ``[a0]`` with no sign change
and its list of Hurwitz conditions is empty.
"""

from __future__ import annotations

# Names the single module symrv.stability had at module level (its imports),
# kept so that dir(symrv.stability) still lists them; not part of the API.
__all__ = [
    "RouthArray",
    "epicyclic_modes",
    "hurwitz_conditions",
    "is_stable",
    "quartic_roots",
    "routh_array",
]

import cmath as cmath
import decimal as decimal
import fractions as fractions
import itertools as itertools
import math as math
import numbers as numbers
from collections.abc import Iterable as Iterable
from collections.abc import Iterator as Iterator
from collections.abc import Mapping as Mapping
from collections.abc import Sequence as Sequence
from dataclasses import dataclass as dataclass
from typing import Any as Any

import numpy as np  # noqa: F401
import sympy as sympy

from symrv.stability.modes import epicyclic_modes
from symrv.stability.quartic import quartic_roots
from symrv.stability.routh import RouthArray, hurwitz_conditions, is_stable, routh_array
