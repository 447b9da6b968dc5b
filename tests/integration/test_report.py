"""`symrv report`: the whole report rebuilt from scratch, its index, atomicity.

The full build runs once (module fixture, about two minutes), in a subprocess whose
floating-point environment differs from the default one: one OpenMP/BLAS thread,
another OpenBLAS kernel, another hash seed. The index must list only files that
exist, every figure must come with its plotted data, every PNG must open, every
figure the issues ask for must be there, and the build must reproduce the
committed ``reports/``: text exactly (the numbers in it are printed at the
precision that survives such changes) and the plotted data within the
tolerances stated below. PNG bytes are never compared (they change with the
CPU, the BLAS kernel and the thread count; what a figure draws is in its data).
"""

from __future__ import annotations

import os
import platform
import re
import subprocess
import sys
import time
import types
from pathlib import Path

import pytest

from symrv.report import build_report, pdf
from tests.oracles.report_data import compare_reports

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "reports"

#: Figures the issues name (stability, trim, simulator, variable asymmetry, maps,
#: autorotation).
REQUIRED = (
    "seed004_fig3.png",
    "seed004_static_map.png",
    "seed004_table1.md",
    "seed004_routh.tex",
    "seed001_fig3a.png",
    "seed001_fig3b.png",
    "thesis_fig3.png",
    "seed000_fig3.png",
    "simulator_fig4.png",
    "simulator_eq21.png",
    "thesis_fig5.png",
    "thesis_fig6.png",
    "thesis_fig7.png",
    "thesis_fig8.png",
    "thesis_fig9.png",
    "thesis_histories.md",
    "map_rvrtv_static.png",
    "map_seed004_traced.png",
    "brunk_autorotation.md",
    "brunk_fig19.png",
    "brunk_fig20.png",
    "brunk_reentry.png",
    "derivations.tex",
    "errata.md",
    "benchmarks.md",
    "README.md",
)

# Tolerances of the plotted data: every value of a series within the tolerance times the
# series' largest magnitude (tests/oracles/report_data.py). The data are written with 10
# significant digits, so nothing is compared below 1e-9. Each tolerance is justified by
# how the series is computed; "measured" is the largest change of the series when every
# integrator tolerance is made 3 times looser (a change of the integrators' step
# sequences, the most another machine's floating point can do to them).
#
# Closed forms, root solves and eigenvalues evaluated in double precision on fixed grids
# (their round-off, ≤ 1e4 eps ≈ 2e-12 of the scale even with a condition of 1e4, changes
# with the CPU's SIMD kernels and the BLAS): 1e-9, the resolution of the written data.
CLOSED_FORM = 1e-9
# Integrations at rtol 1e-10 (CVODES or extrapolation) over a few to 60 s with moderate
# growth (thesis Figs. 5-9: measured 3e-9; Eq. 21 run at rtol 1e-11: 1e-10): 1e-7.
INTEGRATED = 1e-7
# The roll histories of seed 001 (quasi-steady and 3-DOF, CVODES rtol 1e-10 over 35 s,
# through resonance): measured 1.2e-7; 1e-6.
ROLL_HISTORIES = 1e-6
# Seed 004 Fig. 4 (CVODES rtol 1e-10, the slow vector amplified 6× in the statically
# unstable band) and the re-entries (CVODES rtol 1e-10, resampled by cubic splines):
# measured 1.2e-6 and 4.1e-8; 1e-5.
AMPLIFIED = 1e-5
# Brunk Fig. 15 (the large-angle 6-DOF spinning at 27 rad/s for 12 s, CVODES rtol 1e-10:
# the phase error grows with the number of turns): measured 3.7e-6; 1e-4.
SPINNING = 1e-4

DATA_TOLERANCES = {
    f"data/{stem}.json": tol
    for tol, stems in (
        (
            CLOSED_FORM,
            (
                "seed004_fig3",
                "seed004_static_map",
                "seed001_fig3a",
                "seed001_fig3b",
                "thesis_fig3",
                "seed000_fig3",
                "brunk_fig19",
                "brunk_fig20",
                "brunk_fig37",
                "map_rvrtv_static",
                "map_seed004_traced",
                "thesis_run9_stability",
            ),
        ),
        (
            INTEGRATED,
            (
                "simulator_eq21",
                "thesis_fig5",
                "thesis_fig6",
                "thesis_fig7",
                "thesis_fig8",
                "thesis_fig9",
            ),
        ),
        (ROLL_HISTORIES, ("seed001_roll_in_plane", "seed001_roll_out_of_plane")),
        (AMPLIFIED, ("simulator_fig4", "brunk_reentry")),
        (SPINNING, ("brunk_fig15",)),
    )
    for stem in stems
}


def _other_coretype() -> str | None:
    """An OpenBLAS kernel other than the one in use (None where there is no x86 choice)."""
    if platform.machine().lower() not in ("x86_64", "amd64"):
        return None
    current = os.environ.get("OPENBLAS_CORETYPE", "").lower()
    return "Nehalem" if current == "prescott" else "Prescott"  # both run on any x86-64


#: The build's environment: one thread, another OpenBLAS kernel, another hash seed.
VARIED_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "PYTHONHASHSEED": "54321" if os.environ.get("PYTHONHASHSEED") == "12345" else "12345",
    "MPLBACKEND": "Agg",
}
if _other_coretype():
    VARIED_ENV["OPENBLAS_CORETYPE"] = _other_coretype()

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "reports"
    env = {**os.environ, **VARIED_ENV}
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "symrv.cli", "report", "--out", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=3600,
    )
    assert proc.returncode == 0, proc.stderr[-4000:]
    print(f"report built in {time.perf_counter() - start:.0f} s with {VARIED_ENV}", file=sys.stderr)
    files = sorted(p for p in out.rglob("*") if p.is_file())
    return out, files


def _links(index: str) -> list[str]:
    return re.findall(r"\]\(([^)]+)\)", index)


def test_index_lists_only_existing_files_and_every_file(built):
    out, files = built
    links = _links((out / "README.md").read_text(encoding="utf-8"))
    assert links, "the index links no file"
    for link in links:
        assert (out / link).is_file(), link
    listed = set(links) | {"README.md", ".symrv-report"}
    for path in files:
        assert path.relative_to(out).as_posix() in listed, path


def test_every_png_opens(built):
    from PIL import Image

    _out, files = built
    pngs = [p for p in files if p.suffix == ".png"]
    assert len(pngs) >= 15
    for path in pngs:
        with Image.open(path) as im:
            im.verify()
        with Image.open(path) as im:
            assert im.size[0] > 200 and im.size[1] > 150, path


def test_the_issues_figures_are_produced(built):
    out, _files = built
    for name in REQUIRED:
        assert (out / name).is_file(), name


def test_every_figure_has_its_plotted_data_on_its_index_line(built):
    out, files = built
    index = (out / "README.md").read_text(encoding="utf-8").splitlines()
    for png in (p for p in files if p.suffix == ".png"):
        data = f"data/{png.stem}.json"
        (line,) = [ln for ln in index if f"]({png.name})" in ln]
        assert f"]({data})" in line, line
        assert (out / data).is_file(), data


def test_rebuild_matches_the_committed_report(built):
    """Text exactly, plotted data within DATA_TOLERANCES, never PNG bytes; built with one
    thread, another OpenBLAS kernel and another hash seed (VARIED_ENV)."""
    out, _files = built
    assert set(DATA_TOLERANCES) == {f"data/{p.name}" for p in (out / "data").glob("*.json")}
    differences = compare_reports(out, COMMITTED, DATA_TOLERANCES)
    assert not differences, "\n".join(differences)


def _stub(name: str, fail: BaseException | None):
    module = types.ModuleType(name)

    def run(ctx):
        ctx.write_text("stub.md", "new\n", title="stub", group="stub")
        if fail is not None:
            raise fail

    module.run = run
    return module


@pytest.mark.parametrize("error", [KeyboardInterrupt(), RuntimeError("broken derivation")])
def test_interrupted_report_leaves_the_previous_one_intact(tmp_path, monkeypatch, error):
    out = tmp_path / "reports"
    monkeypatch.setitem(sys.modules, "stub_ok", _stub("stub_ok", None))
    monkeypatch.setitem(sys.modules, "stub_fail", _stub("stub_fail", error))
    build_report(out, ["stub_ok"], progress=False)  # the previous report
    previous = {p.name: p.read_bytes() for p in out.iterdir()}
    assert sorted(previous) == [".symrv-report", "README.md", "errata.md", "stub.md"]
    with pytest.raises(type(error)):
        build_report(out, ["stub_ok", "stub_fail"], progress=False)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == previous
    assert sorted(p.name for p in tmp_path.iterdir()) == ["reports"]  # no temporary left
    # and a successful build replaces it
    build_report(out, ["stub_ok"], progress=False)
    assert sorted(p.name for p in out.iterdir()) == sorted(previous)


def test_a_pdf_is_moved_into_place_only_after_the_engine_succeeds(tmp_path, monkeypatch):
    """With a stand-in pdflatex on PATH (it writes a PDF and a log), compile_pdf puts the
    PDF beside the .tex and leaves nothing else; a stand-in that stops on an error (a
    log line starting "! ") leaves no PDF."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    engine = bin_dir / "pdflatex"
    script = (
        '#!/bin/sh\nfor a; do f="$a"; done\nprintf "%%PDF-1.4 stand-in" > "${f%.tex}.pdf"\n'
        'printf "%s\\n" "$LOG_LINE" > "${f%.tex}.log"\n'
    )
    engine.write_text(script, encoding="utf-8")
    engine.chmod(0o755)
    monkeypatch.setenv("PATH", str(bin_dir))
    monkeypatch.setenv("LOG_LINE", "Overfull \\hbox (7.5pt too wide) detected at line 3")
    tex = tmp_path / "derivations.tex"
    tex.write_text("\\documentclass{article}\\begin{document}x\\end{document}\n", encoding="utf-8")
    build = pdf.compile_pdf(tex)
    assert build.pdf == tmp_path / "derivations.pdf"
    assert build.pdf.read_bytes().startswith(b"%PDF")
    assert (build.engine, build.overfull) == ("pdflatex", [7.5])
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "bin",
        "derivations.pdf",
        "derivations.tex",
    ]
    build.pdf.unlink()
    monkeypatch.setenv("LOG_LINE", "! Emergency stop.")
    with pytest.raises(pdf.LatexError, match=r"pdflatex stopped: ! Emergency stop\."):
        pdf.compile_pdf(tex)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bin", "derivations.tex"]
