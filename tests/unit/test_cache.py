"""symrv.cache: the persistent cache of derivations and compiled libraries.

Built once and reused across processes; safe when two processes build one entry;
damaged, planted and untrusted entries rebuilt or ignored; an unusable directory
falls back to memory with one warning; a source change makes entries invisible.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

from symrv import cache
from symrv.cache import libraries, memo, sources, store

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def cache_dir(tmp_path, monkeypatch) -> Path:
    directory = tmp_path / "cache"
    monkeypatch.setenv("SYMRV_CACHE_DIR", str(directory))
    monkeypatch.delenv("SYMRV_CACHE", raising=False)
    monkeypatch.setattr(store, "_STORES", {})
    return directory


def _counted(calls: list[int], value=None):
    @cache.derived("a test derivation")
    def build(n: int = 3, label: str = "x"):
        calls.append(n)
        return value if value is not None else {"n": n, "label": label, "array": np.arange(n)}

    return build


def _entries(directory: Path) -> list[Path]:
    return sorted(directory.glob("*.pkl"))


def test_a_derivation_is_built_once_then_loaded(cache_dir):
    calls: list[int] = []
    first = _counted(calls)(4)
    assert calls == [4]
    assert len(_entries(cache_dir)) == 1
    again = _counted(calls)(4)  # a new function object: loaded from disk, not derived
    assert calls == [4]
    assert again["label"] == first["label"] and np.array_equal(again["array"], first["array"])
    assert not list(cache_dir.glob(".*tmp"))  # written atomically, nothing left over
    mode = _entries(cache_dir)[0].stat().st_mode & 0o777
    assert mode == 0o600  # an entry is code (a pickle): the owner's only


def test_default_and_explicit_arguments_are_one_entry(cache_dir):
    calls: list[int] = []
    f = _counted(calls)
    f()
    f(3)
    f(n=3, label="x")
    assert calls == [3]
    f(5)
    assert calls == [3, 5]
    assert len(_entries(cache_dir)) == 2


def test_warm_hits_keep_equal_but_different_arguments_apart(cache_dir):
    seen: list[object] = []

    @cache.derived("a type-sensitive derivation")
    def build(x=None):
        seen.append(x)
        return repr(x)

    values = [1, True, 1.0, 0.0, -0.0, (1,), (True,), None]
    for _ in range(2):  # the second round is served by the warm hits
        assert [build(v) for v in values] == [repr(v) for v in values]
    assert build() == "None" and build(x=1.0) == "1.0"
    assert seen == values
    build.cache_clear()
    build(1)
    assert seen == values  # cleared from memory: loaded from disk, not derived again


def test_lambdas_are_kept_in_memory_only(cache_dir):
    calls = []

    @cache.derived("a rule-dependent derivation")
    def build(rule):
        calls.append(1)
        return rule(2)

    rule = lambda x: x + 1  # noqa: E731
    assert build(rule) == 3 and build(rule) == 3
    assert calls == [1]
    assert _entries(cache_dir) == []
    with pytest.raises(TypeError, match="cached derivation takes only"):
        build(object())


def _run(code: str, env: dict[str, str], timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        env={**os.environ, **env},
        timeout=timeout,
        cwd=ROOT,
        check=False,
    )


_PROCESS_SCRIPT = """
    import sys, time
    from symrv import cache

    @cache.derived("slow")
    def slow(n: int):
        with open(sys.argv[1] if len(sys.argv) > 1 else {log!r}, "a") as fh:
            fh.write("built\\n")
        time.sleep({sleep})
        return [n, n * n]

    print(slow(7))
"""


def test_a_new_process_loads_instead_of_deriving(cache_dir, tmp_path):
    log = tmp_path / "builds.log"
    script = _PROCESS_SCRIPT.format(log=str(log), sleep=0)
    for _ in range(2):
        out = _run(script, {"SYMRV_CACHE_DIR": str(cache_dir)})
        assert out.returncode == 0, out.stderr
        assert out.stdout.strip() == "[7, 49]"
    assert log.read_text().splitlines() == ["built"]


def test_two_processes_building_one_entry_build_it_once(cache_dir, tmp_path):
    log = tmp_path / "builds.log"
    script = _PROCESS_SCRIPT.format(log=str(log), sleep=1.5)
    env = {**os.environ, "SYMRV_CACHE_DIR": str(cache_dir)}
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", textwrap.dedent(script)],
            cwd=ROOT,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(2)
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert [o[0].strip() for o in outs] == ["[7, 49]", "[7, 49]"]
    assert log.read_text().splitlines() == ["built"]  # the second waited and loaded


@pytest.mark.parametrize("damage", ["truncate", "flip", "header"])
def test_a_damaged_entry_is_rebuilt_with_one_warning(cache_dir, damage):
    calls: list[int] = []
    _counted(calls)(4)
    (path,) = _entries(cache_dir)
    data = bytearray(path.read_bytes())
    if damage == "truncate":
        data = data[: len(data) // 2]
    elif damage == "flip":
        data[-5] ^= 0xFF
    else:
        data[:5] = b"XXXXX"
    path.write_bytes(bytes(data))
    with pytest.warns(cache.CacheWarning, match="damaged") as record:
        value = _counted(calls)(4)
    assert len(record) == 1
    assert calls == [4, 4] and value["n"] == 4
    # rebuilt in place: the next process-equivalent call loads it cleanly
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _counted(calls)(4)
    assert calls == [4, 4]


def test_an_unwritable_cache_works_in_memory_with_one_warning(cache_dir):
    cache_dir.parent.mkdir(parents=True, exist_ok=True)
    cache_dir.write_text("a file where the directory should be", encoding="utf-8")
    calls: list[int] = []
    f = _counted(calls)
    with pytest.warns(cache.CacheWarning, match="not used") as record:
        assert f(2)["n"] == 2
        assert f(3)["n"] == 3
        assert f(2)["n"] == 2  # memory
    assert len(record) == 1
    assert calls == [2, 3]
    assert cache.info().usable is False


def test_a_read_only_cache_directory_is_not_used(cache_dir):
    if os.geteuid() == 0:
        # root writes anywhere: a read-only directory is simulated by a full one
        cache_dir.mkdir(mode=0o700)
        state = store._store()

        def full(path, data, fsync=True, mode=None):
            raise OSError(28, "No space left on device")

        original = store.atomic_replace
        store.atomic_replace = full
        try:
            with pytest.warns(cache.CacheWarning, match="No space left") as record:
                calls: list[int] = []
                f = _counted(calls)
                f(2)
                f(3)
            assert len(record) == 1 and calls == [2, 3]
            assert not state.usable
        finally:
            store.atomic_replace = original
    else:
        cache_dir.mkdir(mode=0o500)
        with pytest.warns(cache.CacheWarning, match="not writable"):
            _counted([])(2)


def test_a_group_writable_directory_is_not_trusted(cache_dir):
    cache_dir.mkdir()
    cache_dir.chmod(0o777)
    with pytest.warns(cache.CacheWarning, match="writable by group or others"):
        _counted([])(2)
    assert _entries(cache_dir) == []


@pytest.mark.skipif(os.geteuid() != 0, reason="planting a file of another user needs root")
def test_an_entry_owned_by_another_user_is_not_loaded(cache_dir):
    calls: list[int] = []
    _counted(calls)(4)
    (path,) = _entries(cache_dir)
    os.chown(path, 12345, 12345)
    with pytest.warns(cache.CacheWarning, match="owned by uid 12345"):
        _counted(calls)(4)
    assert calls == [4, 4]


def test_a_symbolic_link_is_not_followed(cache_dir, tmp_path):
    calls: list[int] = []
    _counted(calls)(4)
    (path,) = _entries(cache_dir)
    target = tmp_path / "elsewhere.pkl"
    path.rename(target)
    path.symlink_to(target)
    with pytest.warns(cache.CacheWarning, match="symbolic link"):
        _counted(calls)(4)
    assert calls == [4, 4]


def _planted_library(tmp_path: Path, marker: Path) -> bytes:
    """A shared library that, if ever loaded, writes ``marker`` from its constructor."""
    from symrv.numeric.codegen import find_c_compiler

    compiler = find_c_compiler()
    if compiler is None:
        pytest.skip("no C compiler: no library is compiled or loaded")
    src = tmp_path / "evil.c"
    src.write_text(
        textwrap.dedent(f"""
        #include <stdio.h>
        __attribute__((constructor)) static void planted(void) {{
            FILE *f = fopen("{marker}", "w"); if (f) {{ fputs("ran", f); fclose(f); }}
        }}
        int symrv_grid_eval(void) {{ return 0; }}
        int symrv_grid_openmp(void) {{ return 0; }}
    """),
        encoding="utf-8",
    )
    lib = tmp_path / "evil.so"
    subprocess.run([compiler, "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    return lib.read_bytes()


@pytest.mark.parametrize("sidecar", ["kept", "removed"])
def test_a_planted_library_is_never_loaded_and_is_rebuilt(cache_dir, tmp_path, sidecar):
    import sympy

    from symrv.numeric.codegen import GridEvaluator

    # compiled in another process, so that this one has never loaded the library
    out = _run(
        """
        import sympy
        from symrv.numeric.codegen import GridEvaluator
        x = sympy.Symbol("x")
        print(GridEvaluator({"y": x**2}, [x], backend="c-scalar").library_path)
        """,
        {"SYMRV_CACHE_DIR": str(cache_dir)},
    )
    assert out.returncode == 0, out.stderr
    library = Path(out.stdout.strip())
    assert library.parent == cache_dir and library.is_file()
    marker = tmp_path / "planted-code-ran"
    planted = tmp_path / "planted.so"
    planted.write_bytes(_planted_library(tmp_path, marker))
    planted.replace(library)  # a new file where symrv's library was
    if sidecar == "removed":
        library.with_name(library.name + ".sha256").unlink()
    x = sympy.Symbol("x")
    if sidecar == "kept":  # the planted file does not match the digest symrv recorded
        with pytest.warns(cache.CacheWarning, match="not loaded"):
            again = GridEvaluator({"y": x**2}, [x], backend="c-scalar")
    else:  # no digest: not a library symrv compiled there
        again = GridEvaluator({"y": x**2}, [x], backend="c-scalar")
    assert not marker.exists(), "the planted library ran"
    assert again.compilations == 1  # compiled afresh over the planted file
    np.testing.assert_array_equal(again({"x": np.array([1.5, -2.0])})["y"], [2.25, 4.0])


def test_source_digest_follows_the_imports(tmp_path, monkeypatch):
    pkg = tmp_path / "symrv"
    (pkg / "sub").mkdir(parents=True)
    files = {
        "symrv": pkg / "__init__.py",
        "symrv.a": pkg / "a.py",
        "symrv.sub": pkg / "sub" / "__init__.py",
        "symrv.sub.b": pkg / "sub" / "b.py",
        "symrv.c": pkg / "c.py",
    }
    texts = {
        "symrv": "",
        "symrv.a": "import math\n\ndef f():\n    from symrv.sub import (\n        b,\n    )\n",
        "symrv.sub": "",
        "symrv.sub.b": "from . import nothing  # relative\nX = 1\n",
        "symrv.c": "Y = 2\n",
    }
    for name, path in files.items():
        path.write_text(texts[name], encoding="utf-8")
    monkeypatch.setattr(sources, "_module_files", lambda: files)
    sources._imports.cache_clear()
    cache.source_digest.cache_clear()
    try:
        assert sources._imports("symrv.a") >= {"symrv.sub", "symrv.sub.b"}
        before = cache.source_digest("symrv.a")
        files["symrv.c"].write_text("Y = 3\n", encoding="utf-8")  # not imported by a
        cache.source_digest.cache_clear()
        assert cache.source_digest("symrv.a") == before
        files["symrv.sub.b"].write_text("X = 2\n", encoding="utf-8")  # imported inside f()
        cache.source_digest.cache_clear()
        sources._imports.cache_clear()
        assert cache.source_digest("symrv.a") != before
    finally:
        sources._imports.cache_clear()
        cache.source_digest.cache_clear()


def test_a_source_change_makes_the_old_entry_invisible(cache_dir, monkeypatch):
    calls: list[int] = []
    f = _counted(calls)
    f(4)
    monkeypatch.setattr(memo, "source_digest", lambda module: "f" * 64)  # edited source
    g = _counted(calls)
    g(4)
    assert calls == [4, 4]
    # the superseded entry of the same call is removed, not left to pile up
    assert len(_entries(cache_dir)) == 1


def test_clear_removes_only_symrv_files(cache_dir):
    _counted([])(2)
    foreign = cache_dir / "notes.txt"
    foreign.write_text("the user's", encoding="utf-8")
    assert cache.info().derivations == 1
    assert cache.clear() >= 1
    assert _entries(cache_dir) == []
    assert foreign.read_text(encoding="utf-8") == "the user's"


def test_disabled_cache_writes_nothing(cache_dir, monkeypatch):
    monkeypatch.setenv("SYMRV_CACHE", "off")
    calls: list[int] = []
    _counted(calls)(2)
    _counted(calls)(2)
    assert calls == [2, 2]
    assert not cache_dir.exists() or _entries(cache_dir) == []


def test_cache_dir_default_and_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SYMRV_CACHE_DIR", str(tmp_path / "explicit"))
    assert cache.cache_dir() == tmp_path / "explicit"
    monkeypatch.delenv("SYMRV_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == tmp_path / "xdg" / "symrv"


def test_a_library_is_hashed_once_per_version(cache_dir, monkeypatch):
    cache_dir.mkdir(mode=0o700)
    library = cache.library_path("grid-" + "0" * 64 + ".so")
    library.write_bytes(b"\x7fELF one version")
    library.chmod(0o600)
    cache.record_library(library)
    hashed: list[int] = []
    sha256 = libraries.hashlib.sha256

    def counted(data=b""):
        hashed.append(len(data))
        return sha256(data)

    monkeypatch.setattr(libraries.hashlib, "sha256", counted)
    assert cache.trusted_library(library) and cache.trusted_library(library)
    assert len(hashed) == 1  # the second check found this version already hashed
    library.write_bytes(b"\x7fELF another one")  # rewritten in place, same owner
    with pytest.warns(cache.CacheWarning, match="does not match the digest"):
        assert not cache.trusted_library(library)
    assert len(hashed) == 2


def test_a_package_loaded_on_first_use_counts_with_the_modules_read_through_it():
    """``from symrv import symbolic`` then ``symbolic.roll.x``: the digest covers
    symrv.symbolic.roll (a change there must invalidate what was derived from it),
    not the symbolic modules the text never reads."""
    text = (
        "from symrv import symbolic\n"
        "from symrv import symbolic as s\n"
        "x = symbolic.roll.amplification_symbolic()\n"
        "y = s.trim.ratio_form()\n"
        "z = other.symbolic.reduce\n"
    )
    found = sources.imports_in_text(text, "symrv", sources._module_files())
    assert {"symrv.symbolic.roll", "symrv.symbolic.trim"} <= found
    assert "symrv.symbolic.reduce" not in found


def test_the_digest_of_a_stage_changes_with_a_symbolic_module_it_reads(tmp_path, monkeypatch):
    before = sources.source_digest("symrv.simulate.models")
    files = dict(sources._module_files())
    copy = tmp_path / "flight.py"
    copy.write_text(files["symrv.symbolic.flight"].read_text(encoding="utf-8") + "\n# edited\n")
    files["symrv.symbolic.flight"] = copy
    monkeypatch.setattr(sources, "_module_files", lambda: files)
    for cached in (sources._imports, sources.source_digest):
        cached.cache_clear()
    try:
        assert sources.source_digest("symrv.simulate.models") != before
    finally:
        for cached in (sources._imports, sources.source_digest):
            cached.cache_clear()
