"""Number formatting of the report and the registration of its figures (symrv.report)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from symrv import plotting
from symrv.report.build import _index_markdown
from symrv.report.context import ReportContext, data_path, residual, significant


@pytest.mark.parametrize(
    ("x", "digits", "text"),
    [
        (1798.1234, 3, "1800"),
        (3.14159, 3, "3.14"),
        (2.0, 3, "2.00"),
        (0.00123456, 2, "0.0012"),
        (0.000123456, 2, "1.2e-04"),
        (-2.5e-7, 2, "-2.5e-07"),
        (9.996, 3, "10.0"),
        (123456.7, 4, "123500"),
        (1.5e6, 2, "1.5e+06"),
        (-1e-20, 1, "-1e-20"),
        (0.0, 3, "0.00"),
        (-0.0004, 1, "-4e-04"),
        (math.nan, 3, "nan"),
    ],
)
def test_significant(x, digits, text):
    assert significant(x, digits) == text


def test_significant_needs_a_digit():
    with pytest.raises(ValueError, match="at least 1"):
        significant(1.0, 0)


def test_residual_is_a_bound_below_it_and_a_value_above():
    assert residual(3.6e-14) == residual(-2.5e-14) == residual(0.0) == "< 1e-12"
    assert residual(3.6e-14, bound=1e-10) == "< 1e-10"
    assert residual(2.3e-12) == "2.3e-12"
    assert residual(0.0123, 1e-12) == "0.012"
    assert residual(1e-6, 3e-4) == "< 3e-04" and residual(1e-4, 0.001) == "< 0.001"
    assert residual(2e-12, 2.5e-12) == "< 2.5e-12"
    assert residual(-1.23e-4, 1e-5, digits=1) == "-1e-04"
    assert residual(math.nan) == "nan"
    with pytest.raises(ValueError, match="positive"):
        residual(1e-14, bound=0.0)


def test_add_figure_writes_png_pdf_and_data_and_indexes_them_on_one_line(tmp_path):
    ctx = ReportContext(out=tmp_path)
    fig = plotting.plot_curves(np.arange(3.0), {"y": np.arange(3.0)}, xlabel="x, m", ylabel="y")
    ctx.add_figure(fig, "f.png", title="F", group="g", description="what it shows")
    assert data_path("f.png") == "data/f.json"
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "f.pdf").read_bytes()[:5] == b"%PDF-"  # the print copy, vector
    doc = json.loads((tmp_path / "data" / "f.json").read_text(encoding="utf-8"))
    assert doc["axes"][0]["xlabel"] == "x, m"
    (line,) = [ln for ln in _index_markdown(ctx.items, 0.0).splitlines() if "](f.png)" in ln]
    assert line == "- [F](f.png) ([PDF](f.pdf), [plotted data](data/f.json)) — what it shows"


def test_a_figure_cannot_be_indexed_without_its_data(tmp_path):
    ctx = ReportContext(out=tmp_path)
    plotting.save(plotting.figure(), tmp_path / "f.png")
    with pytest.raises(ValueError, match="add_figure"):
        ctx.add_file("f.png", title="F", group="g")
    (tmp_path / "doc.pdf").write_bytes(b"%PDF-1.4 a document")
    ctx.add_file("doc.pdf", title="D", group="g")  # a PDF may be a document
    assert [item.path for item in ctx.items] == ["doc.pdf"]
