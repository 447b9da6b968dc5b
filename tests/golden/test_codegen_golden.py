"""Golden files of the generated C (regenerate with ``--update-golden``).

symrv compiles C from two generators, both through
:func:`symrv.numeric.codegen.build.compile_cached`: its own block-vectorised grid
C (:func:`symrv.numeric.codegen.emit._block_source`, the ``"c"`` back end of
:class:`~symrv.numeric.codegen.GridEvaluator`) and CasADi's
``CodeGenerator`` (the ``"c-scalar"`` grid back end and the simulator's
:class:`~symrv.numeric.extrapolation.ExtrapolationIntegrator`), each followed
by a small symrv driver. A few representative sources are kept in
``tests/golden/codegen/``, one file each, so that a change of the generated
code shows up as a reviewable diff:

``grid_block_static.c``
    block C of the map criterion ``static`` (ℓ, the last Routh element, and
    its two resonances), every input an array: the library
    ``GridEvaluator`` builds at construction;
``grid_block_static_V_p.c``
    the same specialised to ``V`` and ``p`` varying along the grid, the 17
    other inputs fixed (hoisted out of the loop over points): the library a
    velocity × roll-rate map compiles;
``grid_scalar_static.c``
    CasADi's per-point C of the same criterion with the grid driver;
``ode_full_flat_constant.c``
    CasADi's C of the simulator's full 6-DOF right-hand side (mode
    ``"full"``, flat Earth, constant density: no atmosphere table) and of its
    outputs, with the extrapolation integrator's driver.

Each source is captured as it is handed to ``compile_cached`` (that
function is replaced by a recorder while the production code builds the
library, so nothing is compiled or cached), with the flag sets production
would try. The golden file is a do-not-edit header (a C comment) followed by
that source, unchanged: CasADi 3.8's output holds nothing machine- or
version-specific (no version, date, path or host; ``casadi_int`` and
``casadi_real`` are set explicitly by symrv), so no normalisation is applied.
A different CasADi version may still generate different code: the diff then
shows it.

Compilation (``cc``/``gcc``, as :func:`~symrv.numeric.codegen.find_c_compiler`
finds it) uses ``-std=c99 -Wall -Wextra -Werror -c`` and, for the library
form, production's first working flag set (``-O3 -shared -fPIC ...``,
OpenMP and target clones where the compiler has them) plus ``-Wall -Wextra
-Werror``. symrv's own grid C compiles with no warning and no exception. CasADi's
C has one kind of warning under ``-Wextra``, which no ``CodeGenerator``
option avoids: ``-Wunused-parameter`` for the fixed evaluation signature
``casadi_f0(arg, res, iw, w, mem)`` (``iw``, ``w``, ``mem`` unused by an SX
function) and the empty ``<name>_release(int mem)``. The CasADi sources alone
get ``-Wno-unused-parameter``; ``test_casadi_warnings_are_only_unused_parameters``
checks that without it every warning is that one, inside CasADi's part of
the file, never in symrv's driver.
"""

from __future__ import annotations

import difflib
import os
import re
import subprocess
import sys
import unittest.mock
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import casadi
import pytest

from symrv.io import atomic_write_bytes
from symrv.numeric import extrapolation
from symrv.numeric.codegen import build, emit, grid, ir
from tests.golden.hash_seeds import outputs_under_hash_seeds

GOLDEN_DIR = Path(__file__).with_name("codegen")
ROOT = Path(__file__).resolve().parents[2]
REGENERATE = "pytest tests/golden/test_codegen_golden.py --update-golden"
HEADER_END = "/* ---- end of golden-file header; the generated code follows unchanged ---- */\n"
WARNINGS = ("-std=c99", "-Wall", "-Wextra", "-Werror")
# CasADi's fixed function signatures leave parameters unused (module docstring).
CASADI_ONLY = ("-Wno-unused-parameter",)
DIFF_LINES = 80


@dataclass(frozen=True)
class Generated:
    """One generated C source, as handed to ``compile_cached``."""

    name: str  # golden file stem
    generator: str  # what wrote it, for the header
    what: str  # what it is, for the header
    source: str
    attempts: tuple[tuple[str, ...], ...]  # production's flag sets, in order
    casadi_chars: int  # length of CasADi's part at the start of the source (0: none)

    @property
    def path(self) -> Path:
        return GOLDEN_DIR / f"{self.name}.c"

    def header(self) -> str:
        return (
            "/* DO NOT EDIT: golden file of generated C, checked by\n"
            "   tests/golden/test_codegen_golden.py.\n"
            f"   Generator: {self.generator}.\n"
            f"   Content: {self.what}.\n"
            f"   Regenerate: {REGENERATE}\n"
            f"   (written with CasADi {casadi.__version__}; only the text below the header is\n"
            "   compared). */\n"
            f"{HEADER_END}"
        )

    def text(self) -> str:
        return self.header() + self.source


class _Recorder:
    """Stands in for ``compile_cached``: records the source and flags, compiles nothing."""

    def __init__(self) -> None:
        self.calls: list[tuple[str, tuple[tuple[str, ...], ...]]] = []

    def __call__(self, source, compiler, cache_dir, attempts, **kwargs):
        self.calls.append((source, tuple(tuple(a) for a in attempts)))
        return unittest.mock.MagicMock(), True

    def only(self) -> tuple[str, tuple[tuple[str, ...], ...]]:
        assert len(self.calls) == 1, f"expected one compile_cached call, got {len(self.calls)}"
        return self.calls[0]


def _captured(make) -> tuple[str, tuple[tuple[str, ...], ...]]:
    recorder = _Recorder()
    # build.compile_cached is the name both callers look up: build._load_or_compile (the
    # grid libraries) and ExtrapolationIntegrator (imports it from build when constructed).
    with unittest.mock.patch.object(build, "compile_cached", recorder):
        make()
    return recorder.only()


def _literal_prefix(template: str) -> str:
    """The text of a ``str.format`` template before its first field."""
    return template.split("{", 1)[0]


@cache
def _criterion_function() -> tuple[casadi.Function, tuple[str, ...]]:
    """The CasADi Function ``GridEvaluator`` builds for the map criterion ``static``."""
    from symrv.maps import evaluator as map_evaluator

    evaluator = map_evaluator._grid_evaluator.__wrapped__("static", "numpy")  # not the cached one
    return evaluator.function, evaluator.input_names


def _grid_block(name: str, varying_names: tuple[str, ...] | None) -> Generated:
    function, names = _criterion_function()
    program = ir._read_algorithm(function)
    varying = tuple(varying_names is None or n in varying_names for n in names)
    source, attempts = _captured(
        lambda: grid._build_block_library(program, function.n_out(), varying, "cc", None)
    )
    which = (
        "every input an array"
        if varying_names is None
        else (
            f"specialised: {', '.join(varying_names)} varying along the grid, "
            "the other inputs fixed"
        )
    )
    return Generated(
        name=name,
        generator="symrv.numeric.codegen.emit._block_source (symrv's block-vectorised grid C)",
        what=f"the map criterion 'static' (symrv.maps), {which}",
        source=source,
        attempts=attempts,
        casadi_chars=0,
    )


def _grid_scalar() -> Generated:
    function, _ = _criterion_function()
    source, attempts = _captured(lambda: grid._build_scalar_library(function, "cc", None))
    return Generated(
        name="grid_scalar_static",
        generator="casadi.CodeGenerator, then symrv.numeric.codegen.emit._DRIVER "
        "(GridEvaluator backend 'c-scalar')",
        what="the map criterion 'static' (symrv.maps), one point per call",
        source=source,
        attempts=attempts,
        casadi_chars=source.rindex(_literal_prefix(emit._DRIVER)),
    )


def _ode() -> Generated:
    from symrv.simulate.models import _full_model

    model = _full_model("flat", "constant")
    # Any executable passes the compiler look-up: the recorder compiles nothing.
    source, attempts = _captured(
        lambda: extrapolation.ExtrapolationIntegrator(
            model.ode, model.outputs, compiler=sys.executable
        )
    )
    return Generated(
        name="ode_full_flat_constant",
        generator="casadi.CodeGenerator, then symrv.numeric.extrapolation._DRIVER and "
        "_OUTPUT_DRIVER (ExtrapolationIntegrator)",
        what="the simulator's full 6-DOF right-hand side and outputs (symrv.simulate, "
        "mode 'full', flat Earth, constant density)",
        source=source,
        attempts=attempts,
        casadi_chars=source.rindex(_literal_prefix(extrapolation._DRIVER)),
    )


@cache
def generate_all() -> tuple[Generated, ...]:
    """Every golden source, freshly generated."""
    return (
        _grid_block("grid_block_static", None),
        _grid_block("grid_block_static_V_p", ("V", "p")),
        _grid_scalar(),
        _ode(),
    )


NAMES = (
    "grid_block_static",
    "grid_block_static_V_p",
    "grid_scalar_static",
    "ode_full_flat_constant",
)


def _generated(name: str) -> Generated:
    (item,) = (g for g in generate_all() if g.name == name)
    return item


def _split(text: str) -> tuple[str, str] | None:
    """The golden file's header (through :data:`HEADER_END`) and body; None without one."""
    head, sep, body = text.partition(HEADER_END)
    return (head + sep, body) if sep else None


def _diff_excerpt(header: str, old: str, new: str, name: str) -> str:
    """Unified diff of the bodies, numbered as lines of the golden file."""
    pad = header.splitlines(keepends=True)
    lines = list(
        difflib.unified_diff(
            pad + old.splitlines(keepends=True),
            pad + new.splitlines(keepends=True),
            f"golden/{name}",
            f"generated/{name}",
            n=3,
        )
    )
    excerpt = "".join(lines[:DIFF_LINES])
    if len(lines) > DIFF_LINES:
        excerpt += f"\n... {len(lines) - DIFF_LINES} more diff lines\n"
    return excerpt


@pytest.mark.parametrize("name", NAMES)
def test_generated_code_matches_golden(name, request):
    generated = _generated(name)
    path = generated.path
    if request.config.getoption("--update-golden"):
        current = path.read_bytes() if path.is_file() else None
        wanted = generated.text().encode("utf-8")
        if current != wanted:
            atomic_write_bytes(path, wanted)
            path.chmod(0o644)  # a file of the repository, not a private temporary
    assert path.is_file(), f"golden file {path} missing: run {REGENERATE}"
    with open(path, encoding="utf-8", newline="") as fh:
        parts = _split(fh.read())
    assert parts is not None, f"{path} has no golden-file header: run {REGENERATE}"
    header, golden = parts
    if golden != generated.source:
        pytest.fail(
            f"generated C of {name} differs from {path.relative_to(ROOT)}; if the change is "
            f"intended, run {REGENERATE} and review the diff:\n"
            + _diff_excerpt(header, golden, generated.source, f"{name}.c"),
            pytrace=False,
        )


def test_golden_directory_holds_only_the_cases():
    """One file per case and nothing stale (a renamed case leaves no orphan)."""
    files = sorted(p.name for p in GOLDEN_DIR.glob("*") if not p.name.startswith("."))
    assert files == sorted(f"{n}.c" for n in NAMES)


def test_generation_is_deterministic_within_a_process():
    """Generating again from scratch gives the same text (no state leaks between builds)."""
    first = {g.name: g.source for g in generate_all()}
    generate_all.cache_clear()
    _criterion_function.cache_clear()
    again = {g.name: g.source for g in generate_all()}
    assert again == first


# ---------------------------------------------------------------------------
# compilation
# ---------------------------------------------------------------------------

_DIAGNOSTIC = re.compile(
    r"^(?P<file>[^:\n]+):(?P<line>\d+):(?:\d+:)? (?P<kind>warning|error): "
    r"(?P<message>.*?)(?: \[(?P<flag>-W[^\]]+)\])?$",
    re.MULTILINE,
)


@pytest.fixture(scope="module")
def compiler():
    path = build.find_c_compiler()
    if path is None:
        pytest.skip("no C compiler")
    return path


def _run(cmd: list[str]) -> subprocess.CompletedProcess:
    env = {**os.environ, "LC_ALL": "C"}  # plain quotes in the diagnostics
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False, env=env)


def _write(generated: Generated, directory: Path) -> Path:
    source = directory / f"{generated.name}.c"
    source.write_text(generated.text(), encoding="utf-8", newline="\n")
    return source


def _extra(generated: Generated) -> tuple[str, ...]:
    return CASADI_ONLY if generated.casadi_chars else ()


@pytest.mark.parametrize("name", NAMES)
def test_generated_code_compiles_without_warnings(name, compiler, tmp_path):
    """``-std=c99 -Wall -Wextra -Werror -c``, then the library as production builds it."""
    generated = _generated(name)
    source = _write(generated, tmp_path)
    obj = [
        compiler,
        *WARNINGS,
        *_extra(generated),
        "-c",
        str(source),
        "-o",
        str(tmp_path / "out.o"),
    ]
    proc = _run(obj)
    assert proc.returncode == 0, f"{' '.join(obj)}:\n{proc.stderr}"

    # Library form: production's flag sets in order; one the compiler does not
    # support (fails even without -Werror) is skipped, as production skips it.
    tried = []
    for flags in generated.attempts:
        lib = [
            compiler,
            *flags,
            *WARNINGS[1:],
            *_extra(generated),
            "-o",
            str(tmp_path / "out.so"),
            str(source),
            "-lm",
        ]
        proc = _run(lib)
        if proc.returncode == 0:
            return
        lenient = _run([a for a in lib if a != "-Werror"])
        assert lenient.returncode != 0, f"warnings from {' '.join(lib)}:\n{proc.stderr}"
        tried.append(f"{' '.join(lib)}:\n{proc.stderr}")
    pytest.fail("no production flag set compiles:\n" + "\n".join(tried))


@pytest.mark.parametrize("name", NAMES)
def test_casadi_warnings_are_only_unused_parameters(name, compiler, tmp_path):
    """Without ``-Wno-unused-parameter`` (and without ``-Werror``), every warning of
    CasADi's sources is ``-Wunused-parameter`` in CasADi's part of the file; symrv's
    own sources have none."""
    generated = _generated(name)
    source = _write(generated, tmp_path)
    cmd = [compiler, *WARNINGS[:-1], "-c", str(source), "-o", str(tmp_path / "out.o")]
    proc = _run(cmd)
    assert proc.returncode == 0, proc.stderr
    last_casadi_line = (
        generated.header().count("\n")
        + 1
        + (generated.source[: generated.casadi_chars].count("\n"))
    )
    unexpected = []
    for m in _DIAGNOSTIC.finditer(proc.stderr):
        allowed = (
            generated.casadi_chars
            and m["flag"] == "-Wunused-parameter"
            and int(m["line"]) <= last_casadi_line
        )
        if not allowed:
            unexpected.append(m.group(0))
    assert not unexpected, "\n".join(unexpected)
    if generated.casadi_chars:
        # Still needed; if a CasADi version stops leaving parameters unused, drop CASADI_ONLY.
        assert "[-Wunused-parameter]" in proc.stderr
    else:
        assert "warning" not in proc.stderr, proc.stderr


# ---------------------------------------------------------------------------
# determinism across processes
# ---------------------------------------------------------------------------

_DUMP = (
    "import sys\n"
    "from tests.golden.test_codegen_golden import generate_all\n"
    "for g in generate_all():\n"
    "    sys.stdout.write(f'=== {g.name}\\n' + g.source)\n"
)


@pytest.mark.slow
def test_generation_is_deterministic_across_hash_seeds(tmp_path):
    """Two interpreters with different string hashing (PYTHONHASHSEED 0 and 12345), each
    deriving the criterion and the model afresh (no disk cache), generate the same C, the
    golden C."""
    outputs = [out.decode("utf-8") for out in outputs_under_hash_seeds(_DUMP, tmp_path)]
    assert outputs[0] == outputs[1]
    assert outputs[0] == "".join(f"=== {g.name}\n" + g.source for g in generate_all())
