"""symrv.simulate as a package: the names of the former single module, the import closure."""

from __future__ import annotations

import symrv.simulate
from symrv.cache import sources

# dir(symrv.simulate) of the single module symrv.simulate, before the split
SINGLE_MODULE_NAMES = [
    "ATMOSPHERES", "Any", "Ball", "Callable", "EARTH_MODELS", "G0", "INTEGRATORS",
    "InitialState", "IntegrationError", "MAX_N_OUT", "MAX_SPEED", "MAX_STEPS", "MODES",
    "MU_EARTH", "Mapping", "Path", "R_EARTH", "Sequence", "Trajectory", "Vehicle", "annotations",
    "body_to_ned", "body_velocity", "casadi", "dataclass", "derived", "field", "math", "np",
    "quaternion_from_matrix", "six_dof", "threading",
    "US1976_TOP",  # public since symrv.montecarlo checks study altitudes against it
]  # fmt: skip
SUBMODULES = ["integrators", "models", "run", "state", "trajectory"]


def test_public_names_of_the_single_module_remain():
    public = [n for n in dir(symrv.simulate) if not n.startswith("_")]
    assert public == sorted(SINGLE_MODULE_NAMES + SUBMODULES)


def test_api_names_come_from_the_topic_modules():
    from symrv.simulate import integrators, models, run, state, trajectory

    s = symrv.simulate
    assert s.six_dof is run.six_dof
    assert s.MAX_N_OUT is run.MAX_N_OUT
    assert s.InitialState is state.InitialState
    assert s.Ball is state.Ball
    assert s.body_velocity is state.body_velocity
    assert s.body_to_ned is state.body_to_ned
    assert s.quaternion_from_matrix is state.quaternion_from_matrix
    assert s.Trajectory is trajectory.Trajectory
    assert s.IntegrationError is trajectory.IntegrationError
    assert s.INTEGRATORS is integrators.INTEGRATORS
    assert s.MAX_STEPS is integrators.MAX_STEPS
    for name in ("MODES", "EARTH_MODELS", "ATMOSPHERES", "G0", "MU_EARTH", "R_EARTH", "US1976_TOP"):
        assert getattr(s, name) is getattr(models, name)
    assert sorted(s.__all__) == sorted(
        ["ATMOSPHERES", "EARTH_MODELS", "INTEGRATORS", "MODES", "Ball", "InitialState",
         "IntegrationError", "Trajectory", "US1976_TOP", "six_dof"]
    )  # fmt: skip


def test_source_digest_follows_the_package():
    """The compiled models are keyed by the whole package, as by the single module before."""
    from symrv.simulate import models

    files = sources._module_files()
    package = {"symrv.simulate", *(f"symrv.simulate.{m}" for m in SUBMODULES)}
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
