"""`symrv report`: the whole report rebuilt from scratch, its index, atomicity.

The full build runs once (module fixture, about a minute and a half): the index
must list only files that exist, every PNG must open, every figure the issues ask
for must be there, and the build must reproduce the committed ``reports/`` byte
for byte (deterministic output, and a committed report that is up to date).
"""

from __future__ import annotations

import re
import sys
import types
from pathlib import Path

import pytest

from symrv.report import build_report

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "reports"

#: Figures the issues name (stability, trim, simulator, variable asymmetry, maps,
#: autorotation).
REQUIRED = (
    "seed004_fig3.png", "seed004_static_map.png", "seed004_table1.md", "seed004_routh.tex",
    "seed001_fig3a.png", "seed001_fig3b.png", "thesis_fig3.png", "seed000_fig3.png",
    "simulator_fig4.png", "simulator_eq21.png",
    "thesis_fig5.png", "thesis_fig6.png", "thesis_fig7.png", "thesis_fig8.png",
    "thesis_fig9.png", "thesis_histories.md", "map_rvrtv_static.png", "map_seed004_traced.png",
    "brunk_autorotation.md", "brunk_fig19.png", "brunk_fig20.png", "brunk_reentry.png",
    "derivations.tex", "errata.md", "benchmarks.md", "README.md",
)

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "reports"
    files = build_report(out, progress=False)
    return out, files


def _links(index: str) -> list[str]:
    return re.findall(r"\]\(([^)]+)\)", index)


def test_index_lists_only_existing_files_and_every_file(built):
    out, files = built
    links = _links((out / "README.md").read_text(encoding="utf-8"))
    assert links, "the index links no file"
    for link in links:
        assert (out / link).is_file(), link
    listed = set(links) | {"README.md"}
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


def test_rebuild_is_byte_identical_to_the_committed_report(built):
    out, files = built
    files = [p for p in files if p.name != "derivations.pdf"]  # only where TeX is installed
    committed = sorted(p.relative_to(COMMITTED).as_posix() for p in COMMITTED.rglob("*")
                       if p.is_file())
    assert committed == sorted(p.relative_to(out).as_posix() for p in files)
    for path in files:
        rel = path.relative_to(out)
        assert path.read_bytes() == (COMMITTED / rel).read_bytes(), rel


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
    out.mkdir()
    (out / "old.md").write_text("previous\n", encoding="utf-8")
    monkeypatch.setitem(sys.modules, "stub_ok", _stub("stub_ok", None))
    monkeypatch.setitem(sys.modules, "stub_fail", _stub("stub_fail", error))
    with pytest.raises(type(error)):
        build_report(out, ["stub_ok", "stub_fail"], progress=False)
    assert sorted(p.name for p in out.iterdir()) == ["old.md"]
    assert (out / "old.md").read_text(encoding="utf-8") == "previous\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["reports"]  # no temporary left
    # and a successful build replaces it as a whole
    build_report(out, ["stub_ok"], progress=False)
    assert sorted(p.name for p in out.iterdir()) == ["README.md", "errata.md", "stub.md"]


def test_derivations_pdf_is_compiled_when_a_tex_engine_exists(tmp_path, monkeypatch):
    """With a TeX engine on PATH (a stand-in that writes a PDF), derivations.pdf is made
    next to the .tex; with none, nothing is (tested by the full build on this machine)."""
    from tests.oracles.tex import compile_pdf

    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    engine = bin_dir / "pdflatex"
    engine.write_text('#!/bin/sh\nfor a; do f="$a"; done\nprintf "%%PDF-1.4 stand-in" > '
                      '"${f%.tex}.pdf"\n', encoding="utf-8")
    engine.chmod(0o755)
    monkeypatch.setenv("PATH", str(bin_dir))
    tex = tmp_path / "derivations.tex"
    tex.write_text("\\documentclass{article}\\begin{document}x\\end{document}\n",
                   encoding="utf-8")
    pdf = compile_pdf(tex)
    assert pdf == tmp_path / "derivations.pdf"
    assert pdf.read_bytes().startswith(b"%PDF")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bin", "derivations.pdf",
                                                           "derivations.tex"]
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    pdf.unlink()
    assert compile_pdf(tex) is None
    assert not pdf.exists()
