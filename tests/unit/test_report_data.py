"""The report's plotted data and the comparison of a rebuilt report with the committed one.

``symrv.plotting.figure_data`` reads back what a figure draws; the oracle
``tests.oracles.report_data`` compares two reports (text exactly, data within a
tolerance). These tests show the comparison fails where it must: a series moved
beyond the tolerance, a changed label, a missing series, changed text, a new file
without a stated tolerance; and passes within the tolerance.
"""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from symrv import plotting
from symrv.plotting.simulation import plot_histories
from tests.oracles.report_data import compare_data, compare_reports, curve_distance

RTOL = 1e-6


def _figure():
    x = np.linspace(0.0, 10.0, 201)
    fig = plotting.plot_curves(
        x,
        {"sin": np.sin(x), "decay": 3.0 * np.exp(-x / 4)},
        xlabel="time, s",
        ylabel="angle, deg",
        title="test figure",
        hlines=[(0.5, "reference")],
        annotations=[(1.0, 2.0, "note")],
    )
    return fig


@pytest.fixture
def data():
    return json.loads(plotting.figure_data_json(_figure()))


def _line(doc, label):
    return next(ln for ln in doc["axes"][0]["lines"] if ln["label"] == label)


def test_figure_data_holds_every_series_label_and_text(data):
    ax = data["axes"][0]
    assert (ax["xlabel"], ax["ylabel"], ax["title"]) == ("time, s", "angle, deg", "test figure")
    assert ax["legend"] == ["sin", "decay", "reference"]
    assert [ln["label"] for ln in ax["lines"]] == ["sin", "decay", "reference"]
    sin = _line(data, "sin")
    np.testing.assert_allclose(sin["x"], np.linspace(0.0, 10.0, 201), rtol=1e-10)
    np.testing.assert_allclose(sin["y"], np.sin(np.linspace(0.0, 10.0, 201)), atol=1e-10)
    assert ax["texts"] == [{"text": "note", "position": [1.0, 2.0]}]


def test_figure_data_of_bands_contours_and_meshes():
    fig = plot_histories(
        {"G = 1": (np.arange(4.0), np.arange(4.0) ** 2)},
        xlabel="t, s",
        ylabel="α, deg",
        spans=[(0.5, 1.5, "band")],
        vlines=[(1.0, "t_p")],
    )
    ax = plotting.figure_data(fig)["axes"][0]
    assert ax["patches"] == [
        {
            "type": "Rectangle",
            "label": "band",
            "vertices": [{"x": [0.5, 1.5, 1.5, 0.5], "y": [0.0, 0.0, 1.0, 1.0]}],
        }
    ]
    g = np.linspace(0.0, 1.0, 5)
    fig = plotting.plot_region_map(
        g, g, np.add.outer(g, g) > 1.0, xlabel="a", ylabel="b", boundaries={"B": [(g, 1 - g)]}
    )
    ax = plotting.figure_data(fig)["axes"][0]
    (contour,) = ax["collections"]
    assert contour["type"] == "QuadContourSet" and contour["filled"]
    assert contour["levels"] == [0.5, 1.5]
    assert sum(len(seg["x"]) for level in contour["paths"] for seg in level) > 3
    assert _line({"axes": [ax]}, "B")["y"] == [1.0, 0.75, 0.5, 0.25, 0.0]


def test_long_series_are_thinned_deterministically_and_keep_their_end():
    x = np.linspace(0.0, 1.0, 2 * plotting.DATA_MAX_POINTS + 7)
    fig = plotting.plot_curves(x, {"y": x}, xlabel="x", ylabel="y")
    (line,) = [ln for ln in plotting.figure_data(fig)["axes"][0]["lines"] if ln["label"] == "y"]
    assert len(line["x"]) <= plotting.DATA_MAX_POINTS + 1
    assert line["x"][0] == 0.0 and line["x"][-1] == 1.0
    assert line == plotting.figure_data(fig)["axes"][0]["lines"][0]


def test_non_finite_values_are_json_null_and_inf_strings():
    fig = plotting.plot_curves(
        np.arange(3.0), {"y": np.array([np.nan, np.inf, -1.0])}, xlabel="x", ylabel="y"
    )
    text = plotting.figure_data_json(fig)
    assert "NaN" not in text
    assert json.loads(text)["axes"][0]["lines"][0]["y"] == [None, "inf", -1.0]


def test_save_writes_png_and_data_atomically_without_software_metadata(tmp_path):
    from PIL import Image

    png = plotting.save(_figure(), tmp_path / "f.png", data=tmp_path / "data" / "f.json")
    with Image.open(png) as im:
        assert "Software" not in im.info
    assert json.loads((tmp_path / "data" / "f.json").read_text(encoding="utf-8"))["axes"]
    leftovers = [p.name for p in tmp_path.rglob("*") if p.name.startswith(".")]
    assert leftovers == []
    again = plotting.save(_figure(), tmp_path / "g.png")
    assert again.read_bytes() == png.read_bytes()
    assert not (tmp_path / "data" / "g.json").exists()


def test_save_pdf_has_no_date_or_producer(tmp_path):
    pdf = plotting.save(_figure(), tmp_path / "f.pdf").read_bytes()
    assert pdf.startswith(b"%PDF") and b"CreationDate" not in pdf and b"Producer" not in pdf
    assert plotting.save(_figure(), tmp_path / "g.pdf").read_bytes() == pdf


def test_identical_data_agree(data):
    assert compare_data(data, copy.deepcopy(data), RTOL) == []


def test_a_series_within_the_tolerance_agrees_and_beyond_it_does_not(data):
    scale = max(abs(v) for v in _line(data, "decay")["y"])  # 3.0, at t = 0
    within = copy.deepcopy(data)
    _line(within, "decay")["y"][100] += 0.5 * RTOL * scale
    assert compare_data(within, data, RTOL) == []
    beyond = copy.deepcopy(data)
    _line(beyond, "decay")["y"][100] += 3.0 * RTOL * scale
    (message,) = compare_data(beyond, data, RTOL, "data/f.json")
    assert message.startswith("data/f.json.axes[0].lines[1].y: 1 of 201 values differ")


def test_the_tolerance_is_relative_to_the_series_not_to_each_point(data):
    """sin(x) crosses zero: a point near the crossing may move by rtol × max|sin|."""
    moved = copy.deepcopy(data)
    y = _line(moved, "sin")["y"]
    k = int(np.argmin(np.abs(y[1:]))) + 1
    y[k] += 0.5 * RTOL
    assert compare_data(moved, data, RTOL) == []


def test_a_changed_label_fails(data):
    changed = copy.deepcopy(data)
    changed["axes"][0]["lines"][0]["label"] = "cos"
    assert compare_data(changed, data, RTOL) == [".axes[0].lines[0].label: 'cos', committed 'sin'"]
    changed = copy.deepcopy(data)
    changed["axes"][0]["ylabel"] = "angle, rad"
    assert compare_data(changed, data, RTOL)


def test_a_missing_series_or_key_fails(data):
    fewer = copy.deepcopy(data)
    del fewer["axes"][0]["lines"][1]
    assert compare_data(fewer, data, RTOL) == [".axes[0].lines: 2 entries, committed 3"]
    no_key = copy.deepcopy(data)
    del no_key["axes"][0]["lines"][0]["y"]
    assert "keys differ" in compare_data(no_key, data, RTOL)[0]


def test_a_changed_nan_pattern_or_length_fails(data):
    nan = copy.deepcopy(data)
    _line(nan, "sin")["y"][5] = None
    assert compare_data(nan, data, RTOL)
    short = copy.deepcopy(data)
    _line(short, "reference")["y"].pop()
    assert compare_data(short, data, RTOL)


def test_curves_with_different_point_counts_are_compared_as_curves():
    t_old, t_new = np.linspace(0.0, 1.0, 2001), np.linspace(0.0, 1.0, 1733)
    old = {"x": list(np.cos(t_old)), "y": list(np.sin(t_old)), "label": "arc"}
    new = {"x": list(np.cos(t_new)), "y": list(np.sin(t_new)), "label": "arc"}
    # chord sag of the 2000-segment arc: (0.5e-3)² / 8 ≈ 3e-8 < RTOL
    assert compare_data(new, old, RTOL) == []
    shifted = dict(new, y=list(np.sin(t_new) + 3 * RTOL))
    (message,) = compare_data(shifted, old, RTOL)
    assert "curve of 1733 points, committed 2001" in message
    assert compare_data(dict(new, label="other"), old, RTOL)


def test_curve_distance_is_symmetric_and_relative():
    a = (np.array([0.0, 1.0, 2.0]), np.array([0.0, 0.0, 0.0]))
    b = (np.array([0.0, 2.0, 3.0]), np.array([0.0, 0.0, 0.0]))  # b extends beyond a
    assert curve_distance(a, b, (1.0, 1.0)) == pytest.approx(1.0)
    assert curve_distance(b, a, (1.0, 1.0)) == pytest.approx(1.0)
    assert curve_distance(b, a, (10.0, 1.0)) == pytest.approx(0.1)


def _report(root, text="# Title\n\nvalue < 1e-12\n", data=None):
    root.mkdir(parents=True, exist_ok=True)
    (root / "page.md").write_text(text, encoding="utf-8")
    (root / "fig.png").write_bytes(b"\x89PNG not compared")
    (root / "data").mkdir(exist_ok=True)
    (root / "data" / "fig.json").write_text(json.dumps(data or {"y": [1.0, 2.0]}), "utf-8")
    (root / "table.csv").write_text("h [m],V [m/s]\n1000,5000.0\n", encoding="utf-8")
    return root


TOLERANCES = {"data/fig.json": RTOL, "table.csv": RTOL}


def test_reports_agree_within_tolerance_and_never_compare_png_bytes(tmp_path):
    old = _report(tmp_path / "old")
    new = _report(tmp_path / "new", data={"y": [1.0, 2.0 * (1 + 0.4 * RTOL)]})
    (new / "fig.png").write_bytes(b"\x89PNG other pixels")
    assert compare_reports(new, old, TOLERANCES) == []


def test_reports_differ_on_text_data_files_and_missing_tolerances(tmp_path):
    old = _report(tmp_path / "old")
    text = _report(tmp_path / "text", text="# Title\n\nvalue 3.6e-14\n")
    assert compare_reports(text, old, TOLERANCES) == [
        "page.md:3: 'value 3.6e-14', committed 'value < 1e-12'"
    ]
    data = _report(tmp_path / "data", data={"y": [1.0, 2.0 * (1 + 3 * RTOL)]})
    assert compare_reports(data, old, TOLERANCES)[0].startswith("data/fig.json.y: 1 of 2")
    extra = _report(tmp_path / "extra")
    (extra / "new.md").write_text("x\n", encoding="utf-8")
    assert compare_reports(extra, old, TOLERANCES)[0].startswith("files differ: new ['new.md']")
    assert compare_reports(old, old, {"table.csv": RTOL}) == [
        "data/fig.json: no tolerance stated for this file"
    ]
    header = _report(tmp_path / "header")
    (header / "table.csv").write_text("h [ft],V [m/s]\n1000,5000.0\n", encoding="utf-8")
    assert "header" in compare_reports(header, old, TOLERANCES)[0]
