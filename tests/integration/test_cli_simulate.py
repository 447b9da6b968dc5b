"""``symrv simulate``: the command line equals the Python API; bad input exits 2."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import symrv
from symrv.simulate import InitialState, six_dof

FT = 0.3048
ARGS = [
    "--altitude",
    "180000 ft",
    "--velocity",
    "21600 ft/s",
    "--gamma",
    "-20.6 deg",
    "--alpha",
    "5 deg",
    "--roll-rate",
    "3 revolution/s",
    "--t-end",
    "2",
    "--n-out",
    "21",
]


def _symrv(*args):
    return subprocess.run(
        [sys.executable, "-m", "symrv.cli", *args], capture_output=True, text=True, check=False
    )


def test_simulate_json_matches_the_api(tmp_path):
    out = _symrv("simulate", "rvrtv", *ARGS, "--json", "--csv", str(tmp_path / "r.csv"))
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    init = InitialState(
        altitude=180000 * FT,
        velocity=21600 * FT,
        flight_path_angle=math.radians(-20.6),
        alpha=math.radians(5.0),
        p=6 * math.pi,
    )
    traj = six_dof(symrv.load_vehicle("rvrtv"), init, 2.0, n_out=21)
    assert doc["vehicle"] == "rvrtv" and doc["termination"] == "t_end"
    # unit conversion changes the inputs in the last bit, hence the step sequence: compare
    # at the integrator's tolerance
    for name in ("altitude", "velocity", "alpha", "p", "q", "r"):
        assert doc["final"][name] == pytest.approx(traj.states[name][-1], rel=1e-7, abs=1e-9)
    header, *rows = (tmp_path / "r.csv").read_text(encoding="utf-8").splitlines()
    columns = header.split(",")
    assert columns[:3] == ["t [s]", "alpha [1]", "beta [1]"] or columns[0] == "t [s]"
    assert {"altitude [m]", "velocity [m/s]", "p [rad/s]", "dynamic_pressure [Pa]"} <= set(columns)
    data = np.array([[float(x) for x in row.split(",")] for row in rows])
    altitude = data[:, columns.index("altitude [m]")]
    np.testing.assert_allclose(altitude, traj.states["altitude"], rtol=1e-9)


def test_simulate_text_and_plot(tmp_path):
    out = _symrv("simulate", "rvrtv", *ARGS, "--plot", str(tmp_path / "r.png"))
    assert out.returncode == 0, out.stderr
    assert "run ended by t_end at t = 2.000 s" in out.stdout
    assert (tmp_path / "r.png").stat().st_size > 1000


@pytest.mark.parametrize(
    ("change", "words"),
    [
        (["--altitude", "-100"], "InitialState.altitude = -100.0: expected an altitude ≥ 0 m"),
        (["--velocity", "7 kg"], "--velocity '7 kg': expected a speed"),
        (["--atmosphere", "venus"], "--atmosphere 'venus': expected a density"),
        (["--rtol", "0"], "six_dof.rtol = 0.0: expected a positive finite number"),
        (["--alpha", "nan"], "InitialState.alpha = nan"),
    ],
)
def test_simulate_bad_input_exits_2_with_one_line(change, words):
    args = list(ARGS)
    for k in range(0, len(change), 2):
        if change[k] in args:
            args[args.index(change[k]) + 1] = change[k + 1]
        else:
            args += change[k : k + 2]
    out = _symrv("simulate", "rvrtv", *args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("symrv simulate: error: ")
    assert words in lines[0]
    assert out.stdout == ""


def test_an_integrator_failure_exits_1_with_one_line_and_no_traceback():
    out = _symrv("simulate", "rvrtv", *ARGS, "--pitch-rate", "1e7", "--integrator", "rk")
    assert out.returncode == 1, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert lines[0].startswith("symrv simulate: integration failed: ") and "non-finite" in lines[0]


def test_a_cvodes_work_limit_leaves_json_stdout_empty():
    """SUNDIALS prints its own "mxstep steps taken" message to stdout (C stdio), which
    would corrupt a --json document: it is turned off, the failure is the one line."""
    out = _symrv("simulate", "rvrtv", *ARGS, "--pitch-rate", "1e7", "--json")
    assert out.returncode == 1, out.stderr
    assert out.stdout == ""
    (line,) = out.stderr.strip().splitlines()
    assert line.startswith("symrv simulate: integration failed: ") and "max_steps" in line


@pytest.mark.parametrize("option", ["--csv", "--plot"])
def test_an_unwritable_output_is_refused_before_the_run(tmp_path, option):
    target = tmp_path / "missing-dir" / "out.file"
    out = _symrv("simulate", "rvrtv", *ARGS, option, str(target))
    assert out.returncode == 2
    (line,) = out.stderr.strip().splitlines()
    assert line == (
        f"symrv simulate: error: {option} {target}: the directory {target.parent} does not exist"
    )
    assert ".tmp" not in line  # names the destination, never a temporary file


def test_derive_checks_its_latex_path_before_deriving():
    out = _symrv("derive", "--latex", "/proc/x.tex")
    assert out.returncode == 2
    (line,) = out.stderr.strip().splitlines()
    assert line.startswith("symrv derive: error: --latex /proc/x.tex: cannot write in /proc")


def test_prescribed_mode_reads_the_history_a_run_wrote(tmp_path):
    """A full run's --csv is a q'(t), V(t) history; the prescribed mode flown on it gives the
    full run's angle-of-attack history to the size of the effects it leaves out (gravity and
    the turning of the flight path: a few per cent over 2 s)."""
    history = tmp_path / "full.csv"
    common = ["rvrtv_g115", *ARGS, "--n-out", "41"]
    full = _symrv("simulate", *common, "--csv", str(history), "--json")
    assert full.returncode == 0, full.stderr
    out = _symrv("simulate", *common, "--mode", "prescribed", "--history", str(history), "--json")
    assert out.returncode == 0, out.stderr
    a, b = json.loads(full.stdout), json.loads(out.stdout)
    assert b["mode"] == "prescribed"
    assert b["max_total_alpha"] == pytest.approx(a["max_total_alpha"], rel=0.05)
    assert b["final"]["velocity"] == pytest.approx(a["final"]["velocity"], rel=1e-6)


@pytest.mark.parametrize(
    ("content", "words"),
    [
        ("t [s],velocity [m/s]\n0,1\n1,1\n", "no column dynamic_pressure [Pa]"),
        ("t [s],dynamic_pressure [psf],velocity [m/s]\n0,1,1\n1,1,1\n", "expected the unit [Pa]"),
        ("t,dynamic_pressure,velocity\n0,1,1\n1,x,1\n", ":3: dynamic_pressure"),
        ("t,dynamic_pressure,velocity\n0,1,1\n", "at least two rows"),
    ],
)
def test_a_bad_history_is_one_line_naming_the_file(tmp_path, content, words):
    path = tmp_path / "h.csv"
    path.write_text(content, encoding="utf-8")
    out = _symrv("simulate", "rvrtv", *ARGS, "--mode", "prescribed", "--history", str(path))
    assert out.returncode == 2
    assert len(out.stderr.strip().splitlines()) == 1
    assert str(path) in out.stderr and words in out.stderr


def test_history_and_prescribed_mode_go_together():
    out = _symrv("simulate", "rvrtv", *ARGS, "--mode", "prescribed")
    assert out.returncode == 2 and "--history FILE.csv goes with --mode prescribed" in out.stderr
