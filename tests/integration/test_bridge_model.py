"""The bridge on the model's own expressions.

Every exported derived expression, converted to CasADi, agrees with
``sympy.lambdify`` at random points to 1e-12 relative; the CasADi Jacobian of
the full 6-DOF right-hand side agrees with SymPy's symbolic Jacobian.
"""

from __future__ import annotations

import casadi
import numpy as np
import pytest
import sympy as sp

from symrv.numeric.bridge import split_complex, to_casadi
from symrv.report import latex
from symrv.symbolic.six_dof import six_dof
from tests.oracles.compare import random_points

#: Keys of every exported derived equation, in the order of latex.derived_equations();
#: a static list so that collection derives nothing (test_exported_keys_are_the_static_list
#: fails when the two drift apart).
EXPORTED_KEYS = (
    "pair-A_alpha",
    "pair-B_alpha",
    "pair-C_alpha",
    "pair-D_alpha",
    "pair-E_alpha",
    "pair-F_alpha",
    "pair-A_beta",
    "pair-B_beta",
    "pair-C_beta",
    "pair-D_beta",
    "pair-E_beta",
    "pair-F_beta",
    "hc-barA",
    "hc-barB",
    "hc-barC",
    "thesis-principal-E_P",
    "thesis-principal-F_P",
    "thesis-principal-G_P",
    "thesis-geometric-E",
    "thesis-geometric-F",
    "thesis-geometric-G",
    "roll-pdot",
    "roll-MX",
    "trim-xi",
    "trim-ratio",
    "quartic-c",
    "quartic-f",
    "quartic-k",
    "quartic-l",
    "static-ell-ratio",
    "static-boundary-1",
    "static-boundary-2",
    "glover-G",
    "ball-H",
    "ball-K",
    "ball-damping",
    "ball-N2",
    "ball-restoring",
    "flap-K",
    "brunk-eq1",
    "brunk-eq2",
    "brunk-eq2a",
    "brunk-eq3",
    "brunk-eq4",
    "brunk-descent",
    "brunk-cubic-1",
    "brunk-cubic-2",
    "brunk-cubic-3",
    "brunk-eq7",
    "brunk-eq8",
)


@pytest.fixture(scope="module")
def exported():
    """Key → DerivedEquation of every exported equation (derived once per module)."""
    return {eq.key: eq for _, eqs in latex.derived_equations() for eq in eqs}


def test_exported_keys_are_the_static_list(exported):
    live = list(exported)
    assert live == list(EXPORTED_KEYS), (
        f"exported but not listed: {sorted(set(live) - set(EXPORTED_KEYS))}; "
        f"listed but not exported: {sorted(set(EXPORTED_KEYS) - set(live))}; "
        "update EXPORTED_KEYS (order included)"
    )


@pytest.mark.parametrize("key", EXPORTED_KEYS)
def test_bridge_matches_lambdify_on_every_exported_expression(exported, key):
    eq = exported[key]
    re, im = split_complex(eq.rhs)
    syms, values = random_points(eq.rhs.free_symbols, n=200, seed=len(eq.key))
    if eq.key.startswith("static-boundary"):  # Eq. 41 is real for μ_pμ_y ≪ (G − 1)²/G
        values = values * np.array([[0.05 if x.name.startswith("mu") else 1.0] for x in syms])
    f = to_casadi({"re": re, "im": im}, {"x": syms}, name="exported")
    out = f(x=values)
    got = np.array(out["re"]).ravel() + 1j * np.array(out["im"]).ravel()
    with np.errstate(invalid="ignore"):  # square roots of negative numbers: NaN in both
        ref = np.broadcast_to(sp.lambdify(syms, eq.rhs, modules="numpy")(*values), got.shape)
    real = np.isfinite(ref)
    np.testing.assert_array_equal(np.isfinite(got), real)
    assert real.sum() >= 50
    scale = np.maximum(np.abs(ref[real]), 1e-300)
    assert np.max(np.abs(got[real] - ref[real]) / scale) <= 1e-12


def test_bridge_jacobian_of_six_dof_matches_sympy():
    model = six_dof()
    x = list(model.state)
    theta = list(model.parameters)
    f = to_casadi({"xdot": model.rhs}, {"x": x, "theta": theta}, name="six_dof_rhs")
    xs, ts = casadi.SX.sym("x", len(x)), casadi.SX.sym("t", len(theta))
    jac = casadi.Function("six_dof_jac", [xs, ts], [casadi.jacobian(f(xs, ts), xs)])
    J_sym = model.rhs.jacobian(x)
    J_np = sp.lambdify([x, theta], J_sym, modules="numpy", cse=True)
    rng = np.random.default_rng(7)
    for _ in range(50):
        state = np.array(
            [rng.uniform(2000, 6000), *rng.uniform(-300, 300, 2), *rng.uniform(-20, 20, 3)]
        )
        params = rng.uniform(0.5, 2.0, len(theta))
        for k, sym in enumerate(theta):  # signed coefficients and asymmetries
            if not sym.is_positive:
                params[k] = rng.uniform(-2.0, 2.0)
        params[theta.index(model.parameters[1])] = rng.uniform(0.1, 0.5)  # Ix
        a = np.array(jac(state, params))
        b = np.array(J_np(state, params), dtype=float)
        assert np.allclose(a, b, rtol=1e-10, atol=1e-12 * np.max(np.abs(b)))
