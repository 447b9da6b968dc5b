"""symrv.simulate and symrv.stability as packages: the names of the former single modules,
the modules that define the API, the import closure of the source digest."""

from __future__ import annotations

import pytest

import symrv.simulate
import symrv.stability
from symrv.cache import sources
from symrv.simulate import integrators, models, run, state, trajectory
from symrv.stability import modes, quartic, routh

# dir() of the single modules symrv.simulate and symrv.stability, before the split
SINGLE_MODULE_NAMES = {
    "symrv.simulate": [
        "ATMOSPHERES", "Any", "Ball", "Callable", "EARTH_MODELS", "G0", "INTEGRATORS",
        "InitialState", "IntegrationError", "MAX_N_OUT", "MAX_SPEED", "MAX_STEPS", "MODES",
        "MU_EARTH", "Mapping", "Path", "R_EARTH", "Sequence", "Trajectory", "Vehicle",
        "annotations", "body_to_ned", "body_velocity", "casadi", "dataclass", "derived", "field",
        "math", "np", "quaternion_from_matrix", "six_dof", "threading",
        "US1976_TOP",  # public since symrv.montecarlo checks study altitudes against it
    ],
    "symrv.stability": [
        "Any", "Iterable", "Iterator", "Mapping", "RouthArray", "Sequence", "annotations",
        "cmath", "dataclass", "decimal", "epicyclic_modes", "fractions", "hurwitz_conditions",
        "is_stable", "itertools", "math", "np", "numbers", "quartic_roots", "routh_array",
        "sympy",
    ],
}  # fmt: skip
SUBMODULES = {
    "symrv.simulate": ["integrators", "models", "run", "state", "trajectory"],
    "symrv.stability": ["modes", "quartic", "routh"],
}
PACKAGES = {"symrv.simulate": symrv.simulate, "symrv.stability": symrv.stability}

#: The topic module that defines each name of a package's API.
TOPIC_MODULE = {
    "symrv.simulate": {
        "six_dof": run,
        "MAX_N_OUT": run,
        "InitialState": state,
        "Ball": state,
        "body_velocity": state,
        "body_to_ned": state,
        "quaternion_from_matrix": state,
        "Trajectory": trajectory,
        "IntegrationError": trajectory,
        "INTEGRATORS": integrators,
        "MAX_STEPS": integrators,
        **dict.fromkeys(
            ("MODES", "EARTH_MODELS", "ATMOSPHERES", "G0", "MU_EARTH", "R_EARTH", "US1976_TOP"),
            models,
        ),
    },
    "symrv.stability": {
        "routh_array": routh,
        "hurwitz_conditions": routh,
        "is_stable": routh,
        "RouthArray": routh,
        "quartic_roots": quartic,
        "epicyclic_modes": modes,
    },
}
ALL = {
    "symrv.simulate": [
        "ATMOSPHERES", "EARTH_MODELS", "INTEGRATORS", "MODES", "Ball", "InitialState",
        "IntegrationError", "Trajectory", "US1976_TOP", "six_dof",
    ],
    "symrv.stability": [
        "RouthArray", "epicyclic_modes", "hurwitz_conditions", "is_stable", "quartic_roots",
        "routh_array",
    ],
}  # fmt: skip


@pytest.mark.parametrize("package", list(PACKAGES))
def test_public_names_of_the_single_module_remain(package):
    public = [n for n in dir(PACKAGES[package]) if not n.startswith("_")]
    assert public == sorted(SINGLE_MODULE_NAMES[package] + SUBMODULES[package])


@pytest.mark.parametrize("package", list(PACKAGES))
def test_api_names_come_from_the_topic_modules(package):
    pkg = PACKAGES[package]
    for name, module in TOPIC_MODULE[package].items():
        assert module.__name__.startswith(f"{package}.")
        assert getattr(pkg, name) is getattr(module, name), name
    assert sorted(pkg.__all__) == sorted(ALL[package])


def test_simulate_source_digest_follows_the_package():
    """The compiled models are keyed by the whole package, as by the single module before."""
    files = sources._module_files()
    package = {"symrv.simulate", *(f"symrv.simulate.{m}" for m in SUBMODULES["symrv.simulate"])}
    assert package <= set(files)
    # the package's __init__ runs on import and imports every submodule
    assert package - {"symrv.simulate"} <= sources._imports("symrv.simulate")
    assert "symrv.simulate" in sources._imports("symrv.simulate.models")
    assert {"symrv.symbolic.flight", "symrv.numeric.models", "symrv.quasi_steady"} <= (
        sources._imports("symrv.simulate.models")
    )
    digest = sources.source_digest("symrv.simulate.models")[:16]
    for fn, args in (
        (models._full_model, ("flat", "us1976")),
        (models._straight_model, ("exponential",)),
        (models._frozen_model, ()),
    ):
        entry = fn.cache_entry(*args)
        assert entry.startswith(f"symrv.simulate.models.{fn.__name__}--")
        assert entry.endswith(f"--{digest}.pkl")


def test_stability_source_digest_follows_the_package():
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
