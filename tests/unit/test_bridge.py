"""SymPy → CasADi bridge: values, derivatives, graph size, errors, complex splitting."""

from __future__ import annotations

import time

import casadi
import numpy as np
import pytest
import sympy as sp

from symrv.numeric.bridge import jacobian_function, split_complex, to_casadi, to_numpy, to_sx

N_POINTS = 256  # ≥ 200 seeded random points per check

x, y, z = sp.symbols("x y z")  # drawn in [0.5, 2]
w = sp.Symbol("w")  # drawn in [-0.9, 0.9] (asin, acos, atanh)
u = sp.Symbol("u")  # drawn in [-2, 2] (signs, branches)
SYMBOLS = (x, y, z, w, u)


@pytest.fixture
def points() -> dict[sp.Symbol, np.ndarray]:
    rng = np.random.default_rng(20240611)
    return {
        x: rng.uniform(0.5, 2.0, N_POINTS),
        y: rng.uniform(0.5, 2.0, N_POINTS),
        z: rng.uniform(0.5, 2.0, N_POINTS),
        w: rng.uniform(-0.9, 0.9, N_POINTS),
        # A few exact zeros and integers exercise sign, Heaviside(0) and Eq.
        u: np.concatenate([rng.uniform(-2.0, 2.0, N_POINTS - 8), [0.0, 0.0, 1.0, -1.0] * 2]),
    }


def casadi_values(f: casadi.Function, columns: list[np.ndarray]) -> list[np.ndarray]:
    """Evaluate a Function of scalar inputs at many points (one call through map)."""
    n = len(columns[0]) if columns else 1
    result = f.map(n)(*[c.reshape(1, -1) for c in columns])
    if f.n_out() == 1:
        result = (result,)
    return [np.asarray(r).ravel() for r in result]


def reference(expr: sp.Expr, pts: dict[sp.Symbol, np.ndarray]) -> np.ndarray:
    fn = sp.lambdify(SYMBOLS, expr, modules="numpy")
    with np.errstate(all="ignore"):
        value = fn(*(pts[s] for s in SYMBOLS))
    return np.broadcast_to(np.asarray(value, dtype=float), (N_POINTS,))


# One expression per supported node (several per line where they combine
# without cancellation, so that 1e-12 relative is meaningful everywhere).
BATTERY = {
    "add_mul_div": x + y - z / 3 + 2 * x * y / z,
    "int_powers": x**3 + y**-2 + z**7 - x**-5 * y,
    "large_int_power": x**70 / y**67,
    "sqrt": sp.sqrt(x) + 1 / sp.sqrt(y) + sp.sqrt(x + y) * z,
    "rational_float_powers": x ** sp.Rational(3, 2) + y ** sp.Rational(-1, 3) + z**0.7,
    "symbolic_power": x**y + 2**z,
    "numbers": sp.Rational(1, 3) * x + sp.Float(0.1) * y + sp.pi * z + sp.E + 7,
    "trig": sp.sin(x) + sp.cos(y) ** 2 + sp.tan(w) + 3,
    "inverse_trig": sp.asin(w) + sp.acos(w) + sp.atan(u) + 2,
    "atan2": sp.atan2(u, w),
    "atan2_quadrants": sp.atan2(u - w, u + w) + 4,
    "exp_log": sp.exp(w) + sp.log(x) + sp.log(y * z + 1),
    "hyperbolic": sp.sinh(u) + sp.cosh(u) + sp.tanh(w) + 4,
    "inverse_hyperbolic": sp.asinh(u) + sp.acosh(x + 1) + sp.atanh(w) + 4,
    "abs_sign": sp.Abs(u) * sp.sign(w) + sp.sign(u),
    "floor_ceiling": sp.floor(3 * u) + sp.ceiling(2 * w),
    "min_max": sp.Min(x, y, z) + sp.Max(u, w),
    "piecewise": sp.Piecewise((x, u < -1), (y**2, u <= 0.5), (sp.sin(z), True)),
    "piecewise_logic": sp.Piecewise(
        (x, sp.And(u > 0, w <= 0.2)),
        (y, sp.Or(u < -1, sp.Not(sp.And(u >= 1, w > 0)))),
        (z, True),
    ),
    "piecewise_eq_ne": sp.Piecewise(
        (1.5, sp.Eq(sp.floor(u), 0)), (x, sp.Ne(sp.floor(u), 1)), (0, True)
    ),
    "piecewise_no_default": sp.Piecewise((x, u > 0)),  # NaN where no branch matches
    "heaviside": sp.Heaviside(u) + 2 * sp.Heaviside(u, 0) + 4 * sp.Heaviside(sp.floor(u), 1),
    "combined": (
        sp.sqrt(x**2 + y**2) * sp.cos(sp.atan2(y, x) - z) / (1 + sp.exp(-(u**2)))
        + sp.Piecewise((sp.log(x), u > 0), (sp.Abs(w), True))
        + sp.Max(sp.sin(u), w) ** 2
        + 5
    ),
}


@pytest.mark.parametrize("name", list(BATTERY))
def test_bridge_agrees_with_lambdify(name, points):
    expr = BATTERY[name]
    f = to_casadi({"value": expr}, {str(s): s for s in SYMBOLS}, "battery")
    (got,) = casadi_values(f, [points[s] for s in SYMBOLS])
    want = reference(expr, points)
    # Same operations in (almost) the same order: agreement to rounding.
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=0, equal_nan=True)


def test_battery_covers_every_supported_node():
    expected = {
        sp.Add, sp.Mul, sp.Pow, sp.Integer, sp.Rational, sp.Float, type(sp.pi), type(sp.E),
        sp.sin, sp.cos, sp.tan, sp.asin, sp.acos, sp.atan, sp.atan2, sp.exp, sp.log,
        sp.sinh, sp.cosh, sp.tanh, sp.asinh, sp.acosh, sp.atanh, sp.Abs, sp.sign,
        sp.floor, sp.ceiling, sp.Min, sp.Max, sp.Piecewise, sp.Heaviside,
        sp.And, sp.Or, sp.Not, sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan,
        sp.GreaterThan, sp.Equality, sp.Unequality,
    }  # fmt: skip
    seen = set()
    for expr in BATTERY.values():
        seen.update(type(node) for node in sp.preorder_traversal(expr))
    missing = {cls for cls in expected if not any(issubclass(s, cls) for s in seen)}
    assert not missing


def test_vector_inputs_and_matrix_outputs_are_named():
    q = sp.symbols("q0:3")
    m = sp.Matrix([[q[0] * q[1], sp.sin(q[2])], [x, q[0] + x]])
    f = to_casadi({"m": m, "s": q[0] ** 2}, {"q": q, "x": x}, "shapes")
    assert f.name_in() == ["q", "x"]
    assert f.name_out() == ["m", "s"]
    assert f.size_in(0) == (3, 1) and f.size_in(1) == (1, 1)
    assert f.size_out(0) == (2, 2) and f.size_out(1) == (1, 1)
    out = f(q=[1.0, 2.0, 0.5], x=3.0)
    np.testing.assert_allclose(np.asarray(out["m"]), [[2.0, np.sin(0.5)], [3.0, 4.0]], rtol=1e-15)
    assert float(out["s"]) == 1.0


def test_sequence_outputs_are_numbered_and_constants_are_dense():
    f = to_casadi([x + 1, sp.Integer(0), sp.Matrix([2, x])], {"x": x})
    assert f.name_out() == ["out0", "out1", "out2"]
    assert f.sparsity_out(1).is_dense() and f.sparsity_out(2).is_dense()
    assert [float(v) for v in f(2.0)[:2]] == [3.0, 0.0]


def test_mx_graph_agrees_with_sx(points):
    expr = BATTERY["combined"]
    inputs = {str(s): s for s in SYMBOLS}
    cols = [points[s] for s in SYMBOLS]
    (sx,) = casadi_values(to_casadi([expr], inputs, sx=True), cols)
    f_mx = to_casadi([expr], inputs, sx=False)
    assert f_mx.is_a("MXFunction")
    (mx,) = casadi_values(f_mx, cols)
    np.testing.assert_allclose(mx, sx, rtol=1e-14, atol=0)


def test_shared_subexpressions_keep_the_graph_small():
    depth = 40
    expr = x + y
    for _ in range(depth):
        expr = sp.sin(expr) * expr + sp.cos(expr) ** 2
    # As a tree this has ~3**40 nodes; as a DAG a handful per level.
    start = time.perf_counter()
    f = to_casadi([expr], {"x": x, "y": y})
    assert time.perf_counter() - start < 5.0
    assert f.n_nodes() <= 8 * depth + 10

    rng = np.random.default_rng(7)
    xs, ys = rng.uniform(0.1, 0.6, N_POINTS), rng.uniform(0.1, 0.6, N_POINTS)
    want = xs + ys
    for _ in range(depth):
        want = np.sin(want) * want + np.cos(want) ** 2
    (got,) = casadi_values(f, [xs, ys])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=0)


def test_to_sx_with_shared_memo_shares_pieces_across_calls():
    common = sp.exp(sp.sin(x) * y) + sp.sqrt(x**2 + y**2)
    v = casadi.SX.sym("v", 2)
    symbol_map = {x: v[0], y: v[1]}
    memo: dict = {}
    first = to_sx(common * 2, symbol_map, memo=memo)
    second = to_sx(common + x, symbol_map, memo=memo)
    shared = casadi.Function("shared", [v], [first, second])
    separate = casadi.Function(
        "separate", [v], [to_sx(common * 2, symbol_map), to_sx(common + x, symbol_map)]
    )
    assert shared.n_nodes() < separate.n_nodes()
    np.testing.assert_allclose(
        [float(r) for r in shared([0.3, 0.4])], [float(r) for r in separate([0.3, 0.4])]
    )


def test_to_sx_of_a_matrix_keeps_its_shape():
    v = casadi.SX.sym("v", 2)
    m = to_sx(sp.Matrix([[x, y, x * y]]), {x: v[0], y: v[1]})
    assert m.shape == (1, 3)


def test_undefined_functions_and_derivatives_may_be_inputs():
    t = sp.Symbol("t")
    alpha = sp.Function("alpha", real=True)(t)
    expr = sp.sin(alpha) * sp.Derivative(alpha, t) + t
    f = to_casadi({"rhs": expr}, {"state": [alpha, sp.Derivative(alpha, t)], "t": t})
    assert float(f(state=[0.5, 2.0], t=1.0)["rhs"]) == pytest.approx(np.sin(0.5) * 2.0 + 1.0)


def test_casadi_jacobian_matches_sympy(points):
    q = sp.Matrix([x, y, z])
    v = sp.Matrix(
        [
            x * y * sp.sin(z),
            sp.exp(x) / (1 + y**2),
            sp.atan2(y, x) + z**3 * sp.sqrt(x),
            sp.Piecewise((x**2, y > 1), (y * z, True)),
        ]
    )
    jac = jacobian_function({"v": v}, {"q": q}, "q", with_outputs=True)
    assert jac.name_out() == ["v", "jac_v_q"]
    sym_jac = sp.lambdify((x, y, z), v.jacobian(q), modules="numpy")
    # The CasADi Function's own jacobian() gives the same result.
    f_jac = to_casadi({"v": v}, {"q": q}).jacobian()
    for k in range(N_POINTS):
        qk = [points[x][k], points[y][k], points[z][k]]
        got = np.asarray(jac(qk)[1])
        want = np.asarray(sym_jac(*qk), dtype=float)
        np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(np.asarray(f_jac(qk, 0)), want, rtol=1e-10, atol=1e-12)


def test_jacobian_function_checks_wrt():
    with pytest.raises(ValueError, match="not inputs"):
        jacobian_function([x * y], {"x": x, "y": y}, ["x", "nope"])


def test_unsupported_node_raises_type_error_naming_it():
    with pytest.raises(TypeError, match="besselj"):
        to_casadi([sp.besselj(0, x) + 1], {"x": x})
    with pytest.raises(TypeError, match="'f'"):
        to_casadi([sp.Function("f")(x)], {"x": x})
    with pytest.raises(TypeError, match="split_complex"):
        to_casadi([x + sp.I], {"x": x})


def test_missing_symbols_raise_value_error_listing_them():
    a, b = sp.symbols("a b")
    with pytest.raises(ValueError, match="not covered by the inputs: a, b"):
        to_casadi({"out": x * b + a}, {"x": x})
    with pytest.raises(ValueError, match="a"):
        to_sx(x + a, {x: casadi.SX.sym("x")})
    with pytest.raises(ValueError, match="b"):
        to_numpy([x * b], [x])


def test_malformed_inputs_and_outputs():
    with pytest.raises(ValueError, match="appears in inputs"):
        to_casadi([x], {"a": x, "b": [x, y]})
    with pytest.raises(ValueError, match="both an input and an output"):
        to_casadi({"x": x + 1}, {"x": x})
    with pytest.raises(TypeError, match="not a Symbol"):
        to_casadi([x], {"x": [x + 1]})
    with pytest.raises(TypeError, match="expected a SymPy expression"):
        to_casadi({"y": "x + 1"}, {"x": x})  # text is never parsed


# ---------------------------------------------------------------------------
# split_complex
# ---------------------------------------------------------------------------

a, b, c, d, e, f_ = sp.symbols("a b c d e f")
COMPLEX_SYMBOLS = (a, b, c, d, e, f_)


@pytest.fixture
def complex_points() -> dict[sp.Symbol, np.ndarray]:
    rng = np.random.default_rng(99)
    return {s: rng.uniform(-2.0, 2.0, N_POINTS) for s in COMPLEX_SYMBOLS}


def numpy_complex(expr: sp.Expr, pts: dict[sp.Symbol, np.ndarray]) -> np.ndarray:
    fn = sp.lambdify(COMPLEX_SYMBOLS, expr, modules="numpy")
    values = fn(*(pts[s].astype(complex) for s in COMPLEX_SYMBOLS))
    return np.broadcast_to(np.asarray(values, dtype=complex), (N_POINTS,))


def check_split(expr, pts, rtol=1e-12):
    re, im = split_complex(expr)
    assert not re.has(sp.I) and not im.has(sp.I)
    f = to_casadi({"re": re, "im": im}, {str(s): s for s in COMPLEX_SYMBOLS})
    got_re, got_im = casadi_values(f, [pts[s] for s in COMPLEX_SYMBOLS])
    want = numpy_complex(expr, pts)
    scale = np.abs(want)  # compare both parts relative to the modulus
    np.testing.assert_array_less(np.abs(got_re - want.real), rtol * scale + 1e-300)
    np.testing.assert_array_less(np.abs(got_im - want.imag), rtol * scale + 1e-300)


def test_split_complex_product_quotient_matches_numpy(complex_points):
    check_split((a + sp.I * b) * (c + sp.I * d) / (e + sp.I * f_), complex_points)


COMPLEX_BATTERY = {
    "exp_power_sqrt": sp.exp(sp.I * a) * (c + sp.I * d) ** 2 / sp.sqrt(1 + sp.I * e),
    "negative_power": (a + sp.I * b) ** -3 + 1,
    "rational_power": (a + sp.I * b) ** sp.Rational(1, 3) * c,
    "complex_exponent": (a + sp.I * b) ** (c + sp.I * d),
    "log": sp.log(a + sp.I * b),
    "trig": sp.sin(a + sp.I * b) + sp.cos(c - sp.I * d) * sp.tan(e / 2 + sp.I * f_ / 2),
    "hyperbolic": sp.sinh(a + sp.I * b) - sp.cosh(c * sp.I + d) + sp.tanh(e / 2 + sp.I * f_),
    "parts": sp.re((a + sp.I * b) ** 2)
    + sp.I * sp.im(c * (d + sp.I * e))
    + sp.conjugate(a + sp.I * f_) * sp.Abs(c + sp.I * d)
    + sp.arg(a + sp.I * b),
    "trim_like": (c + sp.I * d) * sp.exp(sp.I * a * e) / (-(e**2) + sp.I * e * f_ + 2 + b**2),
}


@pytest.mark.parametrize("name", list(COMPLEX_BATTERY))
def test_split_complex_battery_matches_numpy(name, complex_points):
    check_split(COMPLEX_BATTERY[name], complex_points)


def test_split_complex_piecewise_and_matrix(complex_points):
    m = sp.Matrix([sp.Piecewise((a + sp.I * b, c > 0), (sp.I * d, True)), a * b])
    re, im = split_complex(m)
    assert re.shape == im.shape == (2, 1)
    for k in range(2):
        check_split(m[k], complex_points)
    assert im[1] == 0 and re[1] == a * b


def test_split_complex_with_declared_real_symbols():
    z_ = sp.Symbol("z")
    re, im = split_complex(z_ * (a + sp.I), real_symbols=[a])
    assert sp.simplify(re - (a * sp.re(z_) - sp.im(z_))) == 0
    assert sp.simplify(im - (a * sp.im(z_) + sp.re(z_))) == 0
    real_by_assumption = sp.Symbol("r", real=True)
    assert split_complex(real_by_assumption * sp.I, real_symbols=[]) == (0, real_by_assumption)


def test_split_complex_keeps_functions_of_real_parts_real():
    assert split_complex(sp.sqrt(sp.Abs(c + sp.I * d))) == ((c**2 + d**2) ** sp.Rational(1, 4), 0)
    assert split_complex(sp.log(sp.re((c + sp.I * d) ** 2))) == (sp.log(c**2 - d**2), 0)


def test_split_complex_docstring_example():
    assert split_complex((a + sp.I * b) * (c + sp.I)) == (a * c - b, a + b * c)


def test_split_complex_rejects_unknown_complex_function():
    with pytest.raises(TypeError, match="asin"):
        split_complex(sp.asin(a + sp.I * b))
