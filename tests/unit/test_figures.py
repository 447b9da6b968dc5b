"""Figures for print: the file suffix picks the format, --dpi the resolution, and a map's
title and legend say what is drawn."""

from __future__ import annotations

import json
import re
import struct

import matplotlib.figure
import numpy as np
import pytest

import symrv
from symrv import maps, plotting
from symrv.cli import main
from symrv.simulate import InitialState, six_dof

MAGIC = {".png": b"\x89PNG\r\n\x1a\n", ".pdf": b"%PDF-", ".svg": b"<?xml"}


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()
    return struct.unpack(">II", data[16:24])  # IHDR width, height


@pytest.fixture(scope="module")
def band():
    """The seed 004 static band of rvrtv_g115 (coarse grid: the figure, not the numbers)."""
    vehicle = symrv.load_vehicle("rvrtv_g115")
    return maps.stability_map(vehicle, "static", "altitude", "roll_rate", (0, 6e4), (0, 40), n=41)


@pytest.mark.parametrize("suffix", sorted(MAGIC))
def test_the_suffix_picks_the_format(tmp_path, band, suffix):
    path = plotting.save(band.plot(), tmp_path / f"map{suffix}")
    assert path.read_bytes().startswith(MAGIC[suffix])
    if suffix == ".svg":
        assert b"<svg" in path.read_bytes()[:1000]


def test_dpi_sets_the_png_resolution(tmp_path):
    fig = matplotlib.figure.Figure(figsize=(4.0, 3.0), dpi=120)
    fig.add_subplot().plot([0, 1])
    assert _png_size(plotting.save(fig, tmp_path / "a.png")) == (480, 360)
    assert _png_size(plotting.save(fig, tmp_path / "b.png", dpi=300)) == (1200, 900)
    with pytest.raises(ValueError, match=r"save\.dpi = 5: expected a resolution from 10 to 2400"):
        plotting.save(fig, tmp_path / "c.png", dpi=5)


def test_a_map_names_its_vehicle_and_lists_only_what_it_draws(band):
    ax = band.plot().axes[0]
    assert ax.get_title() == "rvrtv_g115: statically unstable (ℓ < 0)\nvelocity = 6583.7 m/s"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == [
        "statically unstable (ℓ < 0)",
        "traced boundary",
        r"$\lambda_p = 1$",
        r"$G\lambda_p = 1$",
    ]
    symmetric = maps.stability_map(
        symrv.load_vehicle("rvrtv"), "static", "altitude", "roll_rate", (0, 6e4), (0, 40), n=21
    )
    legend = symmetric.plot().axes[0].get_legend()
    assert legend is None or "statically unstable (ℓ < 0)" not in [
        t.get_text() for t in legend.get_texts()
    ]


def test_the_resonance_lines_are_drawn_above_the_boundary(band):
    ax = band.plot().axes[0]
    boundary = max(
        line.get_zorder() for line in ax.get_lines() if line.get_label() == "traced boundary"
    )
    contours = [c for c in ax.collections if c.get_zorder() > boundary]
    assert contours, "the λ_p = 1 lines lie under the traced boundary"


@pytest.mark.parametrize("suffix", [".pdf", ".svg"])
def test_map_plot_option_writes_the_format_of_its_suffix(tmp_path, suffix, capsys):
    out = tmp_path / f"map{suffix}"
    argv = ["map", "-", "--x", "lambda_p", "--y", "G", "--criterion", "static_ratio"]
    assert main([*argv, "--n", "21", "--plot", str(out), "--dpi", "200"]) == 0
    assert out.read_bytes().startswith(MAGIC[suffix])


def test_a_bad_dpi_is_refused_before_any_work(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(
            ["map", "-", "--x", "lambda_p", "--y", "G", "--criterion", "static_ratio", "--dpi", "0"]
        )
    assert exit_.value.code == 2
    assert "'0': expected a resolution from 10 to 2400 dpi" in capsys.readouterr().err


def test_a_trajectory_figure_says_what_was_flown():
    start = InitialState(altitude="180000 ft", velocity="21600 ft/s", flight_path_angle="-20.6 deg",
                         alpha=0.05, p="3 rev/s")  # fmt: skip
    fig = six_dof(symrv.load_vehicle("rvrtv_g115"), start, 0.5, n_out=11).plot()
    assert fig.axes[0].get_title() == (
        "rvrtv_g115, full mode\nh0 = 54.86 km, V0 = 6583.7 m/s, γ0 = -20.6°, p0 = 18.85 rad/s"
    )
    assert [t.get_text() for t in fig.axes[1].get_legend().get_texts()] == ["p", r"$\pm p_{cr}$"]


def test_every_report_figure_labels_its_axes_quantity_comma_unit(request):
    """One label style across the report ("roll rate p, rad/s", not "p [rad/s]"), read from
    the plotted data the report keeps beside each figure."""
    data = sorted((request.config.rootpath / "reports" / "data").glob("*.json"))
    assert len(data) > 10
    bracketed = []
    for path in data:
        for ax in json.loads(path.read_text(encoding="utf-8"))["axes"]:
            for key in ("xlabel", "ylabel"):
                if re.search(r"\[[^\]]+\]$", ax.get(key) or ""):
                    bracketed.append(f"{path.name}: {key} {ax[key]!r}")
    assert not bracketed


def test_a_map_over_altitude_prints_kilometres(band):
    """The grid is in SI (m); the printed axis reads km, the boundary scaled with it."""
    ax = band.plot().axes[0]
    assert ax.get_xlabel() == "altitude h, km" and ax.get_xlim() == (0.0, 60.0)
    boundary = next(line for line in ax.get_lines() if line.get_label() == "traced boundary")
    np.testing.assert_allclose(boundary.get_xdata(), band.boundaries[0].points[:, 0] / 1000)


def test_a_map_in_imperial_units_prints_kft_and_its_fixed_values_in_feet():
    """One unit system per figure: the axes and the title's fixed values alike."""
    m = maps.stability_map(
        symrv.load_vehicle("rvrtv_g115"),
        "static",
        "altitude",
        "velocity",
        ("0 kft", "200 kft"),
        ("10000 ft/s", "25000 ft/s"),
        n=21,
        fixed={"roll_rate": 18.85, "Cm_alpha": -0.3},
    )
    ax = m.plot(units="imperial").axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("altitude h, kft", "velocity V, ft/s")
    np.testing.assert_allclose(ax.get_xlim(), (0.0, 200.0), rtol=1e-12)
    np.testing.assert_allclose(ax.get_ylim(), (10000.0, 25000.0), rtol=1e-12)
    assert ax.get_title().endswith("\nCm_alpha = -0.3, roll_rate = 18.85 rad/s")
    si = m.plot().axes[0]  # the default: SI, altitude in km
    assert (si.get_xlabel(), si.get_ylabel()) == ("altitude h, km", "velocity V, m/s")
    np.testing.assert_allclose(si.get_ylim(), (3048.0, 7620.0), rtol=1e-12)
    fixed = maps.stability_map(
        "rvrtv_g115", "static", "altitude", "roll_rate", n=9, fixed={"velocity": "21600 ft/s"}
    )
    assert fixed.plot(units="imperial").axes[0].get_title().endswith("velocity = 21600 ft/s")
    assert fixed.plot().axes[0].get_title().endswith("velocity = 6583.7 m/s")
    # not mapped, not fixed: the title gives the default the map held it at
    held = maps.stability_map("rvrtv_g115", "static", "altitude", "roll_rate", n=9)
    assert held.held == {"velocity": 21600 * 0.3048}
    assert held.plot(units="imperial").axes[0].get_title() == (
        "rvrtv_g115: statically unstable (ℓ < 0)\nvelocity = 21600 ft/s"
    )
    ratio = maps.stability_map(None, "static_ratio", "lambda_p", "G", n=9)
    assert ratio.plot().axes[0].get_title().endswith("\nmu_p = 0.14142, mu_y = 0.14142")
    with pytest.raises(ValueError, match="units = 'cgs': expected one of si, imperial"):
        m.plot(units="cgs")


def test_a_trajectory_in_imperial_units_prints_kft_and_ft_per_s():
    start = InitialState(altitude="180000 ft", velocity="21600 ft/s", flight_path_angle="-20.6 deg",
                         alpha=0.05, p=18.85)  # fmt: skip
    traj = six_dof(symrv.load_vehicle("rvrtv_g115"), start, 0.5, n_out=11)
    fig = traj.plot(units="imperial")
    assert fig.axes[0].get_title() == (
        "rvrtv_g115, full mode\nh0 = 180 kft, V0 = 21600 ft/s, γ0 = -20.6°, p0 = 18.85 rad/s"
    )
    assert fig.axes[2].get_ylabel() == "altitude, kft"
    (line,) = fig.axes[2].get_lines()
    np.testing.assert_allclose(line.get_ydata(), traj.states["altitude"] / 304.8, rtol=1e-12)


def test_the_units_option_reaches_the_figures(tmp_path, monkeypatch, capsys):
    drawn = {}

    def keep(fig, path, dpi=None):
        drawn[str(path)] = fig
        return path

    monkeypatch.setattr(plotting, "save", keep)
    argv = ["map", "rvrtv_g115", "--x", "altitude", "--y", "roll-rate", "--criterion", "static"]
    argv += ["--n", "9"]
    assert main([*argv, "--plot", str(tmp_path / "m.pdf"), "--units", "imperial"]) == 0
    assert drawn[str(tmp_path / "m.pdf")].axes[0].get_xlabel() == "altitude h, kft"
    run = ["simulate", "rvrtv", "--altitude", "30 km", "--velocity", "5 km/s", "--t-end", "0.2"]
    assert (
        main([*run, "--mode", "frozen", "--plot", str(tmp_path / "t.svg"), "--units", "imperial"])
        == 0
    )
    traj_fig = next(f for p, f in drawn.items() if p.endswith("t.svg"))
    assert "V0 = 16404 ft/s" in traj_fig.axes[0].get_title()


def test_the_units_option_offers_the_plotting_unit_systems():
    import argparse

    from symrv.cli.common import plot_options
    from symrv.plotting.units import UNIT_SYSTEMS

    parser = argparse.ArgumentParser()
    plot_options(parser, "a figure", units=True)
    (option,) = [a for a in parser._actions if a.dest == "units"]
    assert tuple(option.choices) == UNIT_SYSTEMS and option.default == UNIT_SYSTEMS[0]


def test_every_report_figure_sets_its_subscripts_as_mathtext(request):
    """ "λ_p" printed with its underscore is not for print: every title, label and legend of
    the report's figures has its subscripts typeset (read from the plotted data)."""
    plain = re.compile(r"(?<![\w$])[A-Za-zΑ-Ωα-ω]_[A-Za-z0-9{Α-Ωα-ω]")
    found = []
    for path in sorted((request.config.rootpath / "reports" / "data").glob("*.json")):
        doc = json.loads(path.read_text(encoding="utf-8"))
        for ax in doc["axes"]:
            for text in [ax.get("title"), ax.get("xlabel"), ax.get("ylabel"), *ax["legend"]]:
                outside = re.sub(r"\$[^$]*\$", "", text or "")
                if plain.search(outside):
                    found.append(f"{path.name}: {text!r}")
    assert not found, "\n".join(found)


def test_save_typesets_subscripts_and_leaves_identifiers(tmp_path):
    fig = plotting.figure()
    ax = fig.axes[0]
    ax.plot([0, 1], [0, 1], label="p_cr (system)")
    plotting.common.finish_axes(
        ax,
        xlabel="altitude h, km",
        ylabel="θ_ss, deg",
        title="rvrtv_g115: m_b/m_v = 0.01, δ_α",
        legend={},
    )
    plotting.save(fig, tmp_path / "f.svg")
    assert ax.get_ylabel() == "$θ_{\\mathrm{ss}}$, deg"
    assert ax.get_title() == "rvrtv_g115: $m_{b}$/$m_{v}$ = 0.01, $δ_{α}$"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["$p_{\\mathrm{cr}}$ (system)"]
