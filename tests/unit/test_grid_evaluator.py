"""GridEvaluator: C and NumPy back ends agree; broadcasting; disk cache; errors."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symrv.numeric import functions
from symrv.numeric.functions import (
    CompilationError,
    GridEvaluator,
    default_cache_dir,
    find_c_compiler,
)

needs_cc = pytest.mark.skipif(find_c_compiler() is None, reason="no C compiler on this machine")

lam, mu, d = sp.symbols("lambda mu d")

EXPRESSIONS = {
    "a0": (1 - lam**2) ** 2 + (2 * d * lam) ** 2 + mu**2,
    "h2": sp.sqrt(lam**2 + mu**2) * sp.cos(sp.atan2(mu, lam) - d) + 3,
    "branch": sp.Piecewise((sp.exp(-lam), lam < mu), (sp.log(1 + mu**2), True)),
    "bounds": sp.Max(lam, mu) - sp.Min(lam, d) + sp.Heaviside(lam - 0.5) + 5,
    "ratio": (lam**3 + mu) / (1 + d**2 + lam**2),
}


@pytest.fixture(autouse=True)
def cache_dir(tmp_path, monkeypatch) -> Path:
    """Every test compiles into its own directory, never the user's cache."""
    path = tmp_path / "cache"
    monkeypatch.setenv("SYMRV_CACHE_DIR", str(path))
    return path


@pytest.fixture
def grid() -> dict[str, np.ndarray]:
    """A 200×300 grid in (λ, μ) at one damping value."""
    rng = np.random.default_rng(31)
    return {
        "lambda": np.sort(rng.uniform(-2.0, 2.0, 200)).reshape(-1, 1),
        "mu": np.linspace(-1.5, 1.5, 300).reshape(1, -1),
        "d": 0.3,
    }


@needs_cc
def test_c_and_numpy_back_ends_agree_on_a_grid(grid):
    c = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c")
    n = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="numpy")
    assert c.backend == "c" and n.backend == "numpy"
    got, want = c(grid), n(grid)
    assert set(got) == set(want) == set(EXPRESSIONS)
    for name in EXPRESSIONS:
        assert got[name].shape == (200, 300) and got[name].dtype == np.float64
        # Same operations on the same doubles: agreement to rounding.
        np.testing.assert_allclose(got[name], want[name], rtol=1e-12, atol=0)


@needs_cc
def test_results_do_not_depend_on_thread_count(grid):
    one = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c", threads=1)(grid)
    two = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c", threads=2)(grid)
    for name in EXPRESSIONS:
        np.testing.assert_array_equal(one[name], two[name])


@pytest.mark.parametrize("backend", [pytest.param("c", marks=needs_cc), "numpy"])
def test_broadcasting_a_scalar_with_an_array(backend):
    evaluator = GridEvaluator(
        {"s": lam * mu + d, "k": sp.Integer(2)}, [lam, mu, d], backend=backend
    )
    values = np.array([0.5, 1.0, 2.0, 4.0])
    out = evaluator(**{"lambda": values}, mu=3.0, d=np.array(1.0))
    assert out["s"].shape == (4,)
    np.testing.assert_array_equal(out["s"], values * 3.0 + 1.0)
    np.testing.assert_array_equal(out["k"], np.full(4, 2.0))
    scalars = evaluator({"lambda": 2.0, "mu": 3.0, "d": 1.0})
    assert scalars["s"].shape == () and float(scalars["s"]) == 7.0
    empty = evaluator({"lambda": np.zeros((0, 3)), "mu": 1.0, "d": 1.0})
    assert empty["s"].shape == (0, 3)


@pytest.mark.parametrize("backend", [pytest.param("c", marks=needs_cc), "numpy"])
def test_out_buffers_are_reused(backend, grid):
    evaluator = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend=backend)
    buffers = {name: np.empty((200, 300)) for name in EXPRESSIONS}
    out = evaluator.evaluate(grid, out=buffers)
    assert all(out[name] is buffers[name] for name in EXPRESSIONS)
    fresh = evaluator(grid)
    for name in EXPRESSIONS:
        np.testing.assert_array_equal(out[name], fresh[name])
    with pytest.raises(ValueError, match="shape"):
        evaluator.evaluate(grid, out={name: np.empty((3, 3)) for name in EXPRESSIONS})
    with pytest.raises(ValueError, match="exactly the outputs"):
        evaluator.evaluate(grid, out={"a0": buffers["a0"]})
    full = {"lambda": np.ones((2, 2)), "mu": 1.0, "d": 1.0}
    aliased = {name: np.empty((2, 2)) for name in EXPRESSIONS}
    aliased["ratio"] = full["lambda"]
    with pytest.raises(ValueError, match="overlaps an input"):
        evaluator.evaluate(full, out=aliased)


@needs_cc
def test_second_construction_loads_from_cache(cache_dir, grid):
    first = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c")
    assert first.compiled
    assert first.library_path is not None and first.library_path.parent == cache_dir
    mtime = first.library_path.stat().st_mtime_ns
    second = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c")
    assert not second.compiled
    assert second.library_path == first.library_path
    assert second.library_path.stat().st_mtime_ns == mtime
    np.testing.assert_array_equal(second(grid)["h2"], first(grid)["h2"])
    other = GridEvaluator({"other": lam + 1}, [lam], backend="c")
    assert other.compiled and other.library_path != first.library_path


@needs_cc
def test_cache_files_are_written_atomically(cache_dir, monkeypatch):
    moves: list[tuple[Path, Path]] = []
    real_replace = os.replace

    def recording_replace(src, dst):
        moves.append((Path(src), Path(dst)))
        real_replace(src, dst)

    monkeypatch.setattr(functions.os, "replace", recording_replace)
    evaluator = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c")
    assert evaluator.library_path in [dst for _, dst in moves]
    for src, dst in moves:
        # Written under a temporary name in the same directory, then renamed.
        assert src.parent == dst.parent == cache_dir
        assert src.name.startswith(".") and src.name.endswith(".tmp")
    names = sorted(p.name for p in cache_dir.iterdir())
    assert [Path(n).suffix for n in names] == [".c", ".so"]
    assert not [n for n in names if n.startswith(".") or n.endswith(".tmp")]


def test_failed_compilation_leaves_no_partial_library(cache_dir):
    failing = shutil.which("false")
    if failing is None:
        pytest.skip("no `false` command")
    with pytest.raises(CompilationError, match="failed"):
        GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c", compiler=failing)
    leftovers = [p.name for p in cache_dir.iterdir()]
    assert not [n for n in leftovers if n.endswith((".so", ".tmp")) or n.startswith(".")]


def test_auto_falls_back_to_numpy():
    failing = shutil.which("false")
    if failing is not None:
        with pytest.warns(RuntimeWarning, match="using NumPy"):
            evaluator = GridEvaluator(EXPRESSIONS, [lam, mu, d], compiler=failing)
        assert evaluator.backend == "numpy"
    missing = GridEvaluator(EXPRESSIONS, [lam, mu, d], compiler="symrv-no-such-compiler")
    assert missing.backend == "numpy" and missing.library_path is None
    with pytest.raises(CompilationError, match="no C compiler"):
        GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="c", compiler="symrv-no-such-compiler")


@needs_cc
def test_auto_picks_c_when_a_compiler_works():
    evaluator = GridEvaluator(EXPRESSIONS, [lam, mu, d])
    assert evaluator.backend == "c"
    assert evaluator.threads == (os.cpu_count() or 1)
    assert isinstance(evaluator.openmp, bool)


def test_numpy_back_end_when_asked(cache_dir, grid):
    evaluator = GridEvaluator(EXPRESSIONS, [lam, mu, d], backend="numpy")
    assert evaluator.backend == "numpy"
    assert evaluator.library_path is None and not evaluator.compiled
    assert not cache_dir.exists()  # nothing generated or compiled
    out = evaluator(grid)
    lam_, mu_ = np.broadcast_arrays(grid["lambda"], grid["mu"])
    np.testing.assert_allclose(
        out["a0"], (1 - lam_**2) ** 2 + (0.6 * lam_) ** 2 + mu_**2, rtol=1e-13
    )


def test_default_cache_dir_follows_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("SYMRV_CACHE_DIR", str(tmp_path / "explicit"))
    assert default_cache_dir() == tmp_path / "explicit"
    monkeypatch.delenv("SYMRV_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert default_cache_dir() == tmp_path / "xdg" / "symrv"


@pytest.mark.parametrize("backend", [pytest.param("c", marks=needs_cc), "numpy"])
def test_input_errors(backend):
    evaluator = GridEvaluator({"s": lam + mu}, {"lam": lam, "mu": mu}, backend=backend)
    with pytest.raises(ValueError, match="missing inputs: mu"):
        evaluator(lam=1.0)
    with pytest.raises(ValueError, match="unknown inputs: nu"):
        evaluator(lam=1.0, mu=2.0, nu=3.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        evaluator(lam=np.ones(3), mu=np.ones(4))
    with pytest.raises(ValueError, match="given twice"):
        evaluator({"lam": 1.0}, lam=1.0, mu=2.0)
    with pytest.raises(TypeError, match="complex"):
        evaluator(lam=np.ones(3) * 1j, mu=1.0)
    with pytest.raises(TypeError, match="not numeric"):
        evaluator(lam=np.array(["a"]), mu=1.0)


def test_construction_errors():
    with pytest.raises(ValueError, match="backend"):
        GridEvaluator({"s": lam}, [lam], backend="fortran")
    with pytest.raises(ValueError, match="not covered"):
        GridEvaluator({"s": lam + mu}, [lam], backend="numpy")
    with pytest.raises(TypeError, match="not scalar"):
        GridEvaluator({"m": sp.Matrix([lam, mu])}, [lam, mu], backend="numpy")
    with pytest.raises(ValueError, match="duplicate input names"):
        GridEvaluator({"s": lam}, [lam, sp.Symbol("lambda", real=True)], backend="numpy")
    with pytest.raises(TypeError, match="unsupported SymPy node"):
        GridEvaluator({"s": sp.gamma(lam)}, [lam], backend="numpy")


def test_names_need_not_be_identifiers():
    c_m = sp.Symbol(r"C_{m\alpha}")
    evaluator = GridEvaluator({"static margin": -c_m}, {"C_m alpha": c_m}, backend="numpy")
    assert evaluator.input_names == ("C_m alpha",)
    out = evaluator({"C_m alpha": np.array([-1.0, 2.0])})
    np.testing.assert_array_equal(out["static margin"], [1.0, -2.0])
