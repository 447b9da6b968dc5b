"""Every LaTeX document symrv writes compiles with pdfLaTeX and LuaLaTeX and fits the page.

The documents: the derived equations (``symrv derive --latex``, the report's
``derivations.tex``) and every ``.tex`` of the committed report (which the
rebuild test keeps equal to what the report scripts write). Each is compiled
with ``-halt-on-error``; the log may hold no overfull box wider than 5 pt (a
line running into the margin) and no missing character (a glyph the font
lacks, which LuaLaTeX reports without stopping).

A machine without the engines skips these tests, unless ``SYMRV_REQUIRE_TEX``
is set (as CI does, after installing them), when the missing engine fails.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from symrv.report import latex, pdf

ROOT = Path(__file__).resolve().parents[2]
REPORT_TEX = sorted((ROOT / "reports").glob("*.tex"))
TOLERATED_OVERFULL_PT = 5.0


def _engine(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        if os.environ.get("SYMRV_REQUIRE_TEX"):
            pytest.fail(f"{name} is not on PATH and SYMRV_REQUIRE_TEX is set")
        pytest.skip(f"{name} is not on PATH")
    return path


@pytest.fixture(scope="module")
def derivations_tex(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("derived") / "derivations.tex"
    path.write_text(latex.document(), encoding="utf-8")
    return path


def _check_log(build: pdf.PdfBuild) -> None:
    assert build.pdf.read_bytes().startswith(b"%PDF-")
    too_wide = [w for w in build.overfull if w > TOLERATED_OVERFULL_PT]
    assert not too_wide, f"{build.pdf.name}: lines too wide by {too_wide} pt ({build.engine})"
    assert "Missing character" not in build.log, f"{build.pdf.name}: a glyph is missing"


@pytest.mark.parametrize("engine", pdf.ENGINES)
def test_derived_equations_compile_and_fit_the_page(engine, derivations_tex, tmp_path):
    _engine(engine)
    _check_log(pdf.compile_pdf(derivations_tex, tmp_path / "derivations.pdf", engine=engine))


@pytest.mark.parametrize("engine", pdf.ENGINES)
@pytest.mark.parametrize("tex", REPORT_TEX, ids=[p.name for p in REPORT_TEX])
def test_every_report_document_compiles_and_fits_the_page(engine, tex, tmp_path):
    _engine(engine)
    assert tex.read_text(encoding="utf-8").count(r"\documentclass") == 1  # a whole document
    _check_log(pdf.compile_pdf(tex, tmp_path / tex.with_suffix(".pdf").name, engine=engine))


def test_the_report_writes_its_documents():
    assert {p.name for p in REPORT_TEX} == {"derivations.tex", "seed004_routh.tex"}


def test_the_width_check_sees_a_line_that_runs_off_the_page(tmp_path):
    """The document's own layout, given one equation LaTeX cannot break, is caught."""
    _engine("pdflatex")
    long = " + ".join(f"x_{{{i}}}" for i in range(120))
    tex = tmp_path / "wide.tex"
    tex.write_text(latex.standalone([rf"\[ {long} \]"], "Too wide"), encoding="utf-8")
    build = pdf.compile_pdf(tex, engine="pdflatex")
    assert max(build.overfull) > 100
    with pytest.raises(AssertionError, match="too wide"):
        _check_log(build)


def test_a_latex_error_is_reported_and_leaves_no_pdf(tmp_path):
    _engine("pdflatex")
    tex = tmp_path / "broken.tex"
    tex.write_text(latex.standalone([r"\undefinedmacro"], "Broken"), encoding="utf-8")
    with pytest.raises(pdf.LatexError, match=r"broken\.tex: pdflatex stopped: ! Undefined"):
        pdf.compile_pdf(tex, engine="pdflatex")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.tex"]


def _derive(*args: str, path: str | None = None) -> subprocess.CompletedProcess[str]:
    """``symrv derive ARGS`` in a process of its own (``path``: its PATH)."""
    env = os.environ if path is None else {**os.environ, "PATH": path}
    command = [sys.executable, "-m", "symrv.cli", "derive", *args]
    return subprocess.run(command, capture_output=True, text=True, check=False, env=env)


def test_derive_pdf_writes_a_pdf(tmp_path):
    _engine("pdflatex")
    out = tmp_path / "eqs.pdf"
    run = _derive("--pdf", str(out), "--engine", "pdflatex")
    assert run.returncode == 0, run.stderr
    assert out.read_bytes().startswith(b"%PDF-")
    count = sum(len(eqs) for _, eqs in latex.derived_equations())
    assert run.stdout.strip() == f"wrote {count} derived equations to {out}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["eqs.pdf"]


def test_derive_pdf_without_an_engine_fails_in_one_line(tmp_path):
    """No TeX on PATH: exit 1, one line saying what to install, no file written."""
    out = tmp_path / "eqs.pdf"
    run = _derive("--pdf", str(out), path=str(tmp_path / "empty"))
    assert run.returncode == 1
    assert run.stderr.strip().splitlines() == [
        "symrv derive: error: no TeX engine (pdflatex or lualatex) on PATH; on Debian: "
        "apt-get install texlive-latex-base texlive-luatex"
    ]
    assert not out.exists()


def test_an_unknown_engine_is_refused():
    with pytest.raises(ValueError, match="unknown TeX engine 'xetex'; valid: pdflatex, lualatex"):
        pdf.find_engine("xetex")
