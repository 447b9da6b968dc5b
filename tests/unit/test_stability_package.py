"""symrv.stability as a package: the names of the former single module, the import closure."""

from __future__ import annotations

import symrv.stability
from symrv.cache import sources

# dir(symrv.stability) of the single module symrv.stability, before the split
SINGLE_MODULE_NAMES = [
    "Any", "Iterable", "Iterator", "Mapping", "RouthArray", "Sequence", "annotations", "cmath",
    "dataclass", "decimal", "epicyclic_modes", "fractions", "hurwitz_conditions", "is_stable",
    "itertools", "math", "np", "numbers", "quartic_roots", "routh_array", "sympy",
]  # fmt: skip
SUBMODULES = ["modes", "quartic", "routh"]


def test_public_names_of_the_single_module_remain():
    public = [n for n in dir(symrv.stability) if not n.startswith("_")]
    assert public == sorted(SINGLE_MODULE_NAMES + SUBMODULES)


def test_api_names_come_from_the_topic_modules():
    from symrv.stability import modes, quartic, routh

    s = symrv.stability
    assert s.routh_array is routh.routh_array
    assert s.hurwitz_conditions is routh.hurwitz_conditions
    assert s.is_stable is routh.is_stable
    assert s.RouthArray is routh.RouthArray
    assert s.quartic_roots is quartic.quartic_roots
    assert s.epicyclic_modes is modes.epicyclic_modes
    assert sorted(s.__all__) == sorted(
        ["RouthArray", "epicyclic_modes", "hurwitz_conditions", "is_stable", "quartic_roots",
         "routh_array"]
    )  # fmt: skip


def test_source_digest_follows_the_package():
    """The digest of a submodule covers the package files it reaches by its imports."""
    files = sources._module_files()
    for name in ("symrv.stability", "symrv.stability.routh", "symrv.stability.quartic",
                 "symrv.stability._coefficients", "symrv.stability.modes"):  # fmt: skip
        assert name in files
    assert "symrv.stability._coefficients" in sources._imports("symrv.stability.routh")
    assert "symrv.stability._coefficients" in sources._imports("symrv.stability.quartic")
    assert {"symrv.stability.routh", "symrv.stability.quartic", "symrv.stability.modes"} <= (
        sources._imports("symrv.stability")
    )
