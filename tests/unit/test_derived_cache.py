"""numeric.functions.derived_function: derived CasADi functions kept on disk between processes."""

from __future__ import annotations

import casadi
import numpy as np
import pytest

from symrv.numeric.functions import derived_function


def _builder(calls: list[int]):
    def build():
        calls.append(1)
        x = casadi.SX.sym("x", 2)
        return casadi.Function("f", [x], [casadi.vertcat(x[0] ** 2 * x[1], casadi.sin(x[1]))])

    return build


def test_built_once_then_loaded_with_the_same_values(tmp_path):
    calls: list[int] = []
    f1 = derived_function("demo", _builder(calls), cache_dir=tmp_path)
    files = list(tmp_path.glob("demo-*.casadi"))
    assert calls == [1] and len(files) == 1
    f2 = derived_function("demo", _builder(calls), cache_dir=tmp_path)
    assert calls == [1]  # loaded, not derived again
    for x in ([1.5, -0.3], [2.0, 4.0]):
        np.testing.assert_array_equal(np.array(f1(x)), np.array(f2(x)))
    assert not list(tmp_path.glob(".*tmp"))  # written atomically, nothing left over


def test_an_unreadable_cache_file_is_rebuilt(tmp_path):
    calls: list[int] = []
    derived_function("demo", _builder(calls), cache_dir=tmp_path)
    (path,) = tmp_path.glob("demo-*.casadi")
    path.write_text("not a serialised function", encoding="utf-8")
    f = derived_function("demo", _builder(calls), cache_dir=tmp_path)
    assert calls == [1, 1]
    assert float(f([2.0, 3.0])[0]) == 12.0
    assert casadi.Function.deserialize(path.read_text(encoding="utf-8")).name() == "f"


def test_an_unwritable_cache_warns_and_still_returns_the_function(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    with pytest.warns(RuntimeWarning, match="cannot cache demo"):
        f = derived_function("demo", _builder([]), cache_dir=blocker / "sub")
    assert float(f([1.0, 2.0])[0]) == 2.0
