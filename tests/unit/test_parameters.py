"""Named parameters: every parameter vector is built and read by name, in one order.

A parameter read from the wrong position would make these fail: the compiled
functions are evaluated at random values, distinct for every parameter, through
their layout and compared with the same equations given each parameter as its own
named input (or with the SymPy expression).
"""

from __future__ import annotations

import ast
from pathlib import Path

import casadi
import numpy as np
import pytest
import sympy as sp

import symrv
from symrv.numeric.bridge import to_casadi
from symrv.numeric.models import ball_state_function, six_dof_function
from symrv.parameters import (
    BALL,
    SIX_DOF,
    TWO_BODY,
    ParameterLayout,
    parameter_values,
    parameter_vector,
)
from symrv.simulate.models import FROZEN, STRAIGHT, _frozen_model, _full_model, _straight_model
from symrv.symbolic.flight import flight_equations
from symrv.symbolic.parameters import layout_of, parameter_symbols, symbol_values
from symrv.symbolic.six_dof import six_dof
from symrv.symbolic.symbols import SYM
from symrv.symbolic.two_body import two_body_equations


def _random_values(rng: np.random.Generator, names) -> dict[str, float]:
    """Distinct values of the physical size of each parameter (positive where it must be)."""
    scale = {"m": 100.0, "Ix": 2.0, "Iy": 20.0, "Iz": 22.0, "d": 0.5, "S": 0.2, "rho": 0.02}
    scale |= {"m_b": 1.0, "rho_b": 0.1, "h_b": 0.5, "V": 3000.0, "p": 10.0, "altitude": 3e4}
    return {n: scale.get(n, 0.1) * rng.uniform(0.5, 1.5) for n in names}


def test_layout_reads_and_writes_by_name():
    layout = ParameterLayout(("a", "b")).extend("c")
    assert layout.names == ("a", "b", "c") and len(layout) == 3 and "b" in layout
    assert layout.index("c") == 2
    np.testing.assert_array_equal(
        layout.vector({"c": 3.0, "a": 1.0, "b": 2.0, "x": 9.0}), [1, 2, 3]
    )
    assert layout.unpack(np.array([1.0, 2.0, 3.0])) == {"a": 1.0, "b": 2.0, "c": 3.0}
    assert layout.substitute([1.0, 2.0, 3.0], b=5.0) == [1.0, 5.0, 3.0]
    with pytest.raises(KeyError, match="no value given for the parameters b, c"):
        layout.vector({"a": 1.0})
    with pytest.raises(KeyError, match="'z' is not a parameter"):
        layout.index("z")
    with pytest.raises(KeyError, match="'z' is not a parameter"):
        layout.substitute([1.0, 2.0, 3.0], z=0.0)
    with pytest.raises(ValueError, match="2 elements for a layout of 3"):
        layout.unpack([1.0, 2.0])
    with pytest.raises(ValueError, match="given twice: a"):
        ParameterLayout(("a", "b", "a"))


def test_a_permuted_layout_round_trips_every_value():
    rng = np.random.default_rng(11)
    names = list(TWO_BODY)
    permuted = ParameterLayout(tuple(rng.permutation(names)))
    values = _random_values(rng, names)
    assert permuted.unpack(permuted.vector(values)) == values
    sx = casadi.SX.sym("theta", len(permuted))
    par = permuted.unpack(sx)
    assert all(str(par[n]) == f"theta_{permuted.index(n)}" for n in names)


def test_the_layouts_are_the_symbolic_models_parameters():
    assert parameter_symbols(SIX_DOF) == six_dof().parameters
    assert parameter_symbols(TWO_BODY) == two_body_equations().parameters
    assert TWO_BODY.names == (*SIX_DOF, *BALL)
    constants = {"spherical": ("mu_E", "R_E"), "flat": ("g0",), "none": ()}
    for earth, names in constants.items():
        assert layout_of(flight_equations(earth).parameters) == SIX_DOF.extend(*names, "k_q")
    with pytest.raises(ValueError, match="not glossary symbols"):
        layout_of([SYM.m, sp.Symbol("m")])


def test_parameter_values_name_every_vehicle_field():
    vehicle = symrv.load_vehicle("rvrtv").replace(
        Jxy=0.011, Jxz=0.012, Jyz=0.013, y_cg=0.0021, z_cg=0.0022, aero__Cl0=0.00031
    )
    values = parameter_values(vehicle, 0.0123)
    theta = parameter_vector(vehicle, 0.0123)
    fields = {"m": vehicle.mass, "rho": 0.0123}
    for name in SIX_DOF:
        expected = fields.get(name, getattr(vehicle.aero, name, None))
        if expected is None:
            expected = getattr(vehicle, name)
        assert values[name] == expected, name
        assert theta[SIX_DOF.index(name)] == expected, name
    assert values["CN_alpha"] == vehicle.aero.CN_alpha
    assert ("It" in values) == (vehicle.Iy == vehicle.Iz)
    assert symbol_values(values)[SYM.Cl0] == 0.00031


def test_six_dof_function_equals_the_model_with_one_named_input_per_parameter():
    """The compiled 6-DOF through SIX_DOF against the same SymPy right-hand side compiled
    with every parameter a named input, given in a shuffled order, and against SymPy."""
    rng = np.random.default_rng(3)
    model = six_dof()
    shuffled = list(rng.permutation(list(SIX_DOF)))
    named = to_casadi(
        {"xdot": model.rhs}, {"x": list(model.state), **{n: SYM[n] for n in shuffled}}
    )
    f = six_dof_function()
    for _ in range(3):
        values = _random_values(rng, SIX_DOF)
        x = np.array([3000.0, *rng.normal(0, 50, 2), *rng.normal(0, 2, 3)])
        got = np.array(f(x, SIX_DOF.vector(values))).ravel()
        expected = np.array(named(x=x, **values)["xdot"]).ravel()
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13)
        subs = {**symbol_values(values), **dict(zip(model.state, x, strict=True))}
        symbolic = np.array(model.rhs.xreplace(subs).evalf(), dtype=float).ravel()
        np.testing.assert_allclose(got, symbolic, rtol=1e-10, atol=1e-12)


def test_frozen_model_with_a_ball_reads_its_parameters_by_name():
    """_frozen_model(ball) (layout FROZEN + BALL) against ball_state_function (V, p as
    their own inputs, the parameters in TWO_BODY order)."""
    rng = np.random.default_rng(5)
    model = _frozen_model(True, False)
    assert model.parameters == FROZEN.extend(*BALL)
    g = ball_state_function()
    values = _random_values(rng, model.parameters)
    z = np.array([0.02, -0.01, 0.1, -0.2, 0.7, 0.3])
    got = np.array(model.ode(z, model.parameters.vector(values), 0.0)).ravel()
    expected = g(z=z, V=values["V"], p=values["p"], theta=TWO_BODY.vector(values))["zdot"]
    np.testing.assert_allclose(got, np.array(expected).ravel(), rtol=1e-13, atol=1e-15)
    y = np.array(model.outputs(z, model.parameters.vector(values), 0.0)).ravel()
    out = dict(zip(model.output_names, y, strict=True))
    assert out["altitude"] == values["altitude"] and out["velocity"] == values["V"]
    assert out["density"] == values["rho"] and out["phi_b"] == z[4]


def test_straight_model_reads_gamma_drag_and_critical_roll_rate_by_name():
    rng = np.random.default_rng(8)
    model = _straight_model("exponential", False)
    assert model.parameters == STRAIGHT
    values = _random_values(rng, model.parameters) | {"gamma": -0.3, "Cm_alpha": -0.2}
    theta = model.parameters.vector(values)
    x = np.array([3e4, 5000.0, 0.01, 0.02, 10.0, 0.1, 0.2])
    xdot = np.array(model.ode(x, theta, 0.0)).ravel()
    out = dict(zip(model.output_names, np.array(model.outputs(x, theta, 0.0)).ravel(), strict=True))
    rho, V = out["density"], x[1]
    qbar = 0.5 * rho * V**2
    assert xdot[0] == pytest.approx(V * np.sin(values["gamma"]), rel=1e-15)
    assert xdot[1] == pytest.approx(-values["CA"] * qbar * values["S"] / values["m"], rel=1e-14)
    v = values
    p_cr = np.sqrt(-v["Cm_alpha"] * qbar * v["S"] * v["d"] / ((v["Iy"] + v["Iz"]) / 2 - v["Ix"]))
    assert out["p_cr"] == pytest.approx(p_cr, rel=1e-14)


def test_full_model_layout_is_its_flight_equations():
    for earth, atmosphere in (("flat", "us1976"), ("spherical", "exponential")):
        model = _full_model(earth, atmosphere)
        assert model.parameters == layout_of(flight_equations(earth).parameters)


def _unnamed_functions(source: str) -> list[int]:
    """Lines of ``casadi.Function(name, inputs, outputs)`` calls that give no input and
    output names (neither two more positional arguments nor a ``name_in`` keyword)."""
    lines = []
    for node in ast.walk(ast.parse(source)):
        if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)):
            continue
        if node.func.attr != "Function" or getattr(node.func.value, "id", None) != "casadi":
            continue
        named = len(node.args) >= 5 or {"name_in", "name_out"} <= {k.arg for k in node.keywords}
        if not named:
            lines.append(node.lineno)
    return lines


def test_every_compiled_function_names_its_inputs_and_outputs():
    """CasADi names (``f(x=..., theta=...)``) on every function the package builds."""
    package = Path(symrv.__file__).parent
    found = {
        str(path.relative_to(package)): lines
        for path in sorted(package.rglob("*.py"))
        if (lines := _unnamed_functions(path.read_text(encoding="utf-8")))
    }
    assert found == {}


def test_the_check_finds_an_unnamed_function():
    source = (
        "import casadi\n"
        "f = casadi.Function('f', [x], [y])\n"
        "g = casadi.Function('g', [x], [y], ['x'], ['y'])\n"
        "h = casadi.Function('h', [x], [y], name_in=['x'], name_out=['y'])\n"
    )
    assert _unnamed_functions(source) == [2]
