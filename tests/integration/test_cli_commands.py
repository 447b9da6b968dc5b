"""``symrv stability | trim | map | bench``, run as subprocesses: output equals the Python API.

Every command of this file runs once, all of them concurrently, in a module-scoped
fixture (each subprocess pays the import and some symbolic work); the tests read
the results. ``symrv bench`` is pointed at a small fake benchmark directory through
``SYMRV_BENCHMARKS`` (the real benchmarks take minutes).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import symrv
from symrv.model import FlightCondition

FT = 0.3048
REPO = Path(__file__).resolve().parents[2]
SUBCOMMANDS = (
    "vehicles",
    "derive",
    "stability",
    "trim",
    "map",
    "simulate",
    "montecarlo",
    "report",
    "bench",
)
CONDITION = ["--altitude", "30 km", "--velocity", "21600 ft/s", "--roll-rate", "18.85"]
#: The trim condition of thesis Table 1 (30 km, 6583.7 m/s, 3 rad/s).
TRIM_CONDITION = ["--altitude", "30 km", "--velocity", "6583.7", "--roll-rate", "3 rad/s"]
DENSITY = 0.0184101  # kg/m³, a constant-density atmosphere
FAKE_BENCH = '''"""A fake benchmark for the command-line tests."""


def main(argv):
    print("fake benchmark ran with", list(argv))
    return 0
'''


def _map(vehicle: str, x: str, y: str, criterion: str, *extra: str) -> list[str]:
    """``symrv map VEHICLE --x X --y Y --criterion C [extra ...]``."""
    return ["map", vehicle, "--x", x, "--y", y, "--criterion", criterion, *extra]


def _static_map(*extra: str) -> list[str]:
    """The acceptance map: rvrtv's static criterion over altitude and roll rate."""
    return _map("rvrtv", "altitude", "roll-rate", "static", *extra)


def _commands(tmp: Path) -> dict[str, tuple[list[str], dict[str, str]]]:
    missing = {"SYMRV_BENCHMARKS": str(tmp / "no-such-dir")}
    fake = {"SYMRV_BENCHMARKS": str(tmp / "symrv_fake_benchmarks")}
    table1 = str(REPO / "symrv" / "vehicles" / "thesis_table1.toml")
    ratio = ("lambda_p", "G", "static_ratio", "--n", "21")
    cmds: dict[str, tuple[list[str], dict[str, str]]] = {
        "stability_json": (["stability", "rvrtv", *CONDITION, "--json"], {}),
        "stability_unstable": (
            [
                "stability",
                "brunk_booster",
                "--velocity",
                "2000",
                "--roll-rate",
                "1",
                "--atmosphere",
                str(DENSITY),
            ],
            {},
        ),
        "trim_json": (["trim", table1, *TRIM_CONDITION, "--json"], {}),
        "map_json": (_static_map("--json", "--n", "5"), {}),
        "map_ratio": (_map("-", *ratio, "--plot", str(tmp / "map.png"), "--json"), {}),
        "map_ratio_table": (_map("none", *ratio), {}),
        "bad_criterion": (_map("rvrtv", "altitude", "roll-rate", "bogus"), {}),
        "bad_parameter": (_map("rvrtv", "altitude", "spin", "static"), {}),
        "inverted_range": (_static_map("--x-range", "50 km", "10 km"), {}),
        "empty_range": (_static_map("--y-range", "5", "5"), {}),
        "bad_fixed": (_static_map("--fixed", "velocity=7 kg"), {}),
        "bad_velocity": (
            ["stability", "rvrtv", "--altitude", "30 km", "--velocity", "7 kg", "--roll-rate", "1"],
            {},
        ),
        "no_altitude": (["trim", "rvrtv", "--velocity", "6583.7", "--roll-rate", "1"], {}),
        "bench_list": (["bench", "--list"], {}),
        "bench_list_json": (["bench", "--list", "--json", "maps", "bench_routh"], {}),
        "bench_bad_name": (["bench", "--list", "nosuch"], {}),
        "bench_missing": (["bench", "--list"], missing),
        "bench_fake": (["bench", "fake"], fake),
        "help": (["--help"], {}),
    }
    for cmd in ("stability", "trim", "map"):
        cmds[f"unknown_vehicle_{cmd}"] = (
            _map("no_such_vehicle", "altitude", "roll-rate", "static")
            if cmd == "map"
            else [cmd, "no_such_vehicle", *CONDITION],
            {},
        )
    for cmd in SUBCOMMANDS:
        cmds[f"help_{cmd}"] = ([cmd, "--help"], {})
    return cmds


def _run(args: list[str], env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "symrv.cli", *args],
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "MPLBACKEND": "Agg", **env},
        timeout=300,
    )


@pytest.fixture(scope="module")
def tmp(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("cli")
    fake = tmp / "symrv_fake_benchmarks"
    fake.mkdir()
    (fake / "__init__.py").write_text("", encoding="utf-8")
    (fake / "bench_fake.py").write_text(FAKE_BENCH, encoding="utf-8")
    return tmp


@pytest.fixture(scope="module")
def runs(tmp) -> dict[str, subprocess.CompletedProcess[str]]:
    with ThreadPoolExecutor(max_workers=8) as pool:
        futures = {name: pool.submit(_run, *spec) for name, spec in _commands(tmp).items()}
        return {name: f.result() for name, f in futures.items()}


def _ok(run: subprocess.CompletedProcess[str]) -> str:
    assert run.returncode == 0, run.stderr
    return run.stdout


def _error(run: subprocess.CompletedProcess[str], command: str) -> str:
    assert run.returncode == 2, (run.stdout, run.stderr)
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    assert lines[0].startswith(f"symrv {command}: error: ")
    assert run.stdout == ""
    return lines[0]


def test_stability_json_matches_the_api(runs):
    from symrv.linear import linear_model
    from symrv.stability import epicyclic_modes, is_stable
    from symrv.stability.modes import critical_frequencies

    doc = json.loads(_ok(runs["stability_json"]))
    vehicle = symrv.load_vehicle("rvrtv")
    cond = FlightCondition.from_altitude(30_000.0, 21_600 * FT, 18.85)
    lm = linear_model(vehicle, cond)
    expected = lm.charpoly()
    assert doc["vehicle"] == "rvrtv"
    assert doc["condition"]["altitude"] == pytest.approx(30_000.0, rel=1e-12)
    assert doc["condition"]["density"] == pytest.approx(cond.density, rel=1e-12)
    np.testing.assert_allclose(doc["quartic"], expected, rtol=1e-10)
    assert doc["stable"] is is_stable(list(expected)) is True

    def key(z: complex) -> tuple[float, float]:
        return round(z.real, 6), z.imag

    roots = sorted((complex(r["re"], r["im"]) for r in doc["roots"]), key=key)
    np.testing.assert_allclose(roots, sorted(lm.eigenvalues(), key=key), rtol=1e-8)
    first = doc["routh"]["first_column"]
    assert len(first) == 5 and first[0] == 1.0 and all(e > 0 for e in first)
    assert first[-1] == pytest.approx(expected[-1], rel=1e-10)  # θ₂ = ℓ
    assert doc["routh"]["sign_changes"] == 0
    modes = epicyclic_modes(vehicle, cond)
    for name in ("lambda_f", "omega_f", "lambda_s", "omega_s"):
        assert doc["modes"][name] == pytest.approx(getattr(modes, name), rel=1e-9)
    cf = critical_frequencies(vehicle, cond)
    assert doc["critical"]["p_crp"] == pytest.approx(cf.p_crp, rel=1e-10)
    assert doc["critical"]["lambda_p"] == pytest.approx(18.85 / cf.p_crp, rel=1e-10)


def test_stability_table_of_an_unstable_vehicle_at_a_constant_density(runs):
    from symrv.linear import linear_model
    from symrv.stability import is_stable

    text = _ok(runs["stability_unstable"])
    cond = FlightCondition(velocity=2000.0, density=DENSITY, roll_rate=1.0)
    expected = linear_model(symrv.load_vehicle("brunk_booster"), cond).charpoly()
    assert is_stable(list(expected)) is False
    assert f"ρ = {DENSITY:.6g} kg/m³ (constant density)" in text
    for name, value in zip("cfkℓ", expected[1:], strict=True):
        assert f"{name} = {value:.10g}" in text
    assert "UNSTABLE: 2 sign change(s); 2 root(s) in Re m > 0" in text
    # statically unstable: no real critical roll rate, reported instead of failing
    assert "critical roll rates: not available" in text and "statically unstable" in text


def test_trim_json_matches_the_api(runs):
    from symrv.roll import roll_acceleration
    from symrv.trim import trim_angle, trim_ratios

    doc = json.loads(_ok(runs["trim_json"]))
    vehicle = symrv.load_vehicle("thesis_table1")
    cond = FlightCondition.from_altitude(30_000.0, 6583.7, 3.0)
    xi = trim_angle(vehicle, cond)
    assert abs(xi) > 1e-3  # the test needs a vehicle with a trim
    t = doc["trim"]
    assert doc["vehicle"] == vehicle.name
    assert complex(t["beta_T"], t["alpha_T"]) == pytest.approx(xi, rel=1e-10)
    assert t["alpha_T_deg"] == pytest.approx(math.degrees(xi.imag), rel=1e-10)
    assert t["magnitude_deg"] == pytest.approx(math.degrees(abs(xi)), rel=1e-10)
    # ξ_T = |ξ_T| (sin φ + i cos φ)
    phi = math.radians(t["orientation_deg"])
    assert abs(xi) * complex(math.sin(phi), math.cos(phi)) == pytest.approx(xi, rel=1e-10)
    r = trim_ratios(vehicle, cond)
    assert doc["ratios"]["lambda"] == pytest.approx(r.lam, rel=1e-10)
    assert doc["ratios"]["mu"] == pytest.approx(r.mu, rel=1e-10)
    mag = 1 / abs(complex(1 - r.lam**2, r.mu * r.lam))
    assert doc["ratios"]["magnification"] == pytest.approx(mag, rel=1e-10)
    assert doc["roll_acceleration"]["pdot"] == pytest.approx(
        roll_acceleration(vehicle, cond), rel=1e-10
    )


def test_trim_table(capsys):
    # in-process: the subprocess path is tested above, the symbolic work is already paid
    from symrv.cli import main
    from symrv.trim import trim_angle

    xi = trim_angle(
        symrv.load_vehicle("thesis_table1"), FlightCondition.from_altitude(30_000.0, 6583.7, 3.0)
    )
    assert main(["trim", "thesis_table1", *TRIM_CONDITION]) == 0
    text = capsys.readouterr().out
    assert f"α_T = {math.degrees(xi.imag):.6g} deg, β_T = {math.degrees(xi.real):.6g} deg" in text
    assert "orientation φ" in text and "λ = p/p_cr" in text
    assert "quasi-steady roll acceleration ṗ" in text


def test_map_json_of_the_acceptance_command(runs):
    doc = json.loads(_ok(runs["map_json"]))
    assert doc["criterion"] == "static" and doc["vehicle"] == "rvrtv"
    assert (doc["x"]["name"], doc["x"]["unit"], doc["x"]["lo"], doc["x"]["hi"], doc["x"]["n"]) == (
        "altitude",
        "m",
        0.0,
        60_000.0,
        5,
    )
    assert (doc["y"]["name"], doc["y"]["unit"], doc["y"]["lo"], doc["y"]["hi"], doc["y"]["n"]) == (
        "roll_rate",
        "rad/s",
        0.0,
        40.0,
        5,
    )
    assert isinstance(doc["boundaries"], list)
    assert sum(doc["fractions"].values()) == pytest.approx(1.0)
    assert doc["region"]


def test_map_of_a_ratio_criterion_without_vehicle(runs, tmp):
    from symrv import maps

    doc = json.loads(_ok(runs["map_ratio"]))
    m = maps.stability_map(None, "static_ratio", "lambda_p", "G", n=21)
    assert doc["vehicle"] is None and doc["criterion"] == "static_ratio"
    assert doc["fractions"]["region"] == pytest.approx(m.region_fraction)
    assert len(doc["boundaries"]) == len(m.boundaries) >= 1
    for got, curve in zip(doc["boundaries"], m.boundaries, strict=True):
        assert got["closed"] == curve.closed
        np.testing.assert_allclose(got["points"], curve.points, rtol=1e-9, atol=1e-12)
    assert (tmp / "map.png").stat().st_size > 1000
    text = _ok(runs["map_ratio_table"])
    assert "ratio parameters: criterion static_ratio" in text
    assert "x: lambda_p from 0.6 to 1.4 (21 points)" in text
    assert (
        f"region statically unstable (ℓ < 0): {100 * m.region_fraction:.4g} % of the grid" in text
    )
    assert f"{len(m.boundaries)} curve(s) traced" in text
    for j, curve in enumerate(m.boundaries, 1):
        assert f"    {j}: {len(curve.points)} points, " in text


def test_bad_criterion_lists_the_valid_names(runs):
    from symrv import maps

    line = _error(runs["bad_criterion"], "map")
    assert "unknown criterion 'bogus'" in line
    for name in maps.criteria():
        assert name in line


def test_bad_parameter_lists_the_valid_names(runs):
    line = _error(runs["bad_parameter"], "map")
    assert "unknown parameter 'spin'" in line
    assert "altitude" in line and "roll_rate" in line and "velocity" in line


@pytest.mark.parametrize(
    ("key", "words"),
    [
        # the unit strings are converted to SI with the parameter's kind (a length)
        ("inverted_range", "--x-range '50 km' '10 km': expected LO < HI, got 50000 to 10000"),
        ("empty_range", "--y-range '5' '5': expected LO < HI, got 5 to 5"),
    ],
)
def test_empty_or_inverted_range_is_refused(runs, key, words):
    line = _error(runs[key], "map")
    assert words in line and "an empty or inverted range" in line


@pytest.mark.parametrize(
    ("key", "command", "words"),
    [
        ("bad_velocity", "stability", "--velocity '7 kg': expected a speed"),
        ("bad_fixed", "map", "--fixed velocity '7 kg': expected a speed"),
        ("no_altitude", "trim", "--altitude is required"),
    ],
)
def test_bad_quantities_exit_2(runs, key, command, words):
    assert words in _error(runs[key], command)


@pytest.mark.parametrize("command", ["stability", "trim", "map"])
def test_unknown_vehicle_exits_2(runs, command):
    line = _error(runs[f"unknown_vehicle_{command}"], command)
    assert "no_such_vehicle" in line and "rvrtv" in line


@pytest.mark.parametrize("command", SUBCOMMANDS)
def test_help_of_every_subcommand_has_an_example(runs, command):
    text = _ok(runs[f"help_{command}"])
    assert f"usage: symrv {command}" in text
    assert "example" in text


def test_top_level_help_and_map_help_list_everything(runs):
    from symrv import maps

    text = _ok(runs["help"])
    for command in SUBCOMMANDS:
        assert command in text
    helptext = " ".join(_ok(runs["help_map"]).split())
    for name in maps.criteria():
        assert name in helptext


def test_bench_list(runs):
    names = sorted(p.stem for p in (REPO / "benchmarks").glob("bench_*.py"))
    assert "bench_maps" in names
    listed = [line.split()[0] for line in _ok(runs["bench_list"]).splitlines()]
    assert listed == names
    rows = json.loads(_ok(runs["bench_list_json"]))
    assert [r["name"] for r in rows] == ["bench_maps", "bench_routh"]
    assert all(r["summary"] and Path(r["path"]).is_file() for r in rows)


def test_bench_bad_name_and_missing_directory(runs):
    line = _error(runs["bench_bad_name"], "bench")
    assert "unknown benchmark 'nosuch'" in line and "bench_maps" in line
    line = _error(runs["bench_missing"], "bench")
    assert "no benchmarks directory at" in line and "no-such-dir" in line
    assert "SYMRV_BENCHMARKS" in line


def test_bench_runs_a_module_main(runs):
    text = _ok(runs["bench_fake"])
    assert text.splitlines() == ["== bench_fake", "fake benchmark ran with []"]


def test_stability_json_in_vacuum_is_plain_json(capsys):
    """At zero density the quartic has repeated imaginary roots: the Routh array takes its
    ε and auxiliary-polynomial branch, whose root counts came back as SymPy integers that
    json cannot write."""
    from symrv.cli import main

    status = main(
        [
            "stability",
            "rvrtv",
            "--velocity",
            "6000",
            "--roll-rate",
            "1",
            "--atmosphere",
            "0",
            "--json",
        ]
    )
    assert status == 0
    routh = json.loads(capsys.readouterr().out)["routh"]
    assert (routh["rhp_roots"], routh["imaginary_axis_roots"]) == (0, 4)
