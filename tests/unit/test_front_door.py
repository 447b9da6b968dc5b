"""The front door: ``symrv --version``, ``symrv vehicles NAME``, ``symrv.vehicles`` on import."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from importlib import metadata

import pytest

import symrv
from symrv.cli import main
from symrv.model import Aero, Vehicle
from symrv.vehicles.summary import asymmetries


def test_version(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out.strip() == f"symrv {metadata.version('symrv')}"


def test_the_stages_are_attributes_of_the_package():
    """``import symrv; symrv.vehicles.names()`` in a fresh interpreter (the API reference)."""
    code = "import symrv; print(symrv.vehicles.names()[0]); print(symrv.Vehicle.__name__)"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == [symrv.vehicles.names()[0], "Vehicle"]
    with pytest.raises(AttributeError, match="module 'symrv' has no attribute 'vehicle'"):
        symrv.vehicle  # noqa: B018


def test_vehicle_summary_of_the_rvrtv(capsys):
    """The RVRTV's ballistic coefficient is the value Hodapp quotes for it, "approximately
    1100 lb/ft² (5.267×10⁴ N/m²)" (seed 004, Numerical Analysis)."""
    assert main(["vehicles", "rvrtv"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("rvrtv\n  Sandia Re-entry Vehicle Resonance Test Vehicle (RVRTV).")
    pa, psf = map(float, re.search(r"W/\(C_A S\)\s+(\S+) Pa \((\S+) lb/ft²", out).groups())
    assert pa == pytest.approx(5.267e4, rel=2e-3)
    assert psf == pytest.approx(1100, rel=2e-3)
    assert "asymmetries: none (axisymmetric)" in out
    assert re.search(r"Cn_beta\s+0\.299218 1/rad  \(axisymmetric default\)", out)


def test_vehicle_summary_json_is_the_vehicle(capsys):
    assert main(["vehicles", "thesis_table1", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["vehicle"] == symrv.load_vehicle("thesis_table1").to_dict()
    assert doc["asymmetries"] == ["c.g. offset z_cg = -0.0004587 m", "trim coefficient Cm0 = 0.001"]


def test_every_asymmetry_is_named():
    vehicle = Vehicle(
        10.0, 1.0, 5.0, 5.5, Jxy=0.01, d=0.3, y_cg=0.002,
        aero=Aero(CN_alpha=2.0, Cm_alpha=-0.3, Cn_beta=0.25, Cl0=1e-4),
    )  # fmt: skip
    assert asymmetries(vehicle) == [
        "c.g. offset y_cg = 0.002 m",
        "I_Y ≠ I_Z",
        "product of inertia Jxy = 0.01 kg·m²",
        "trim coefficient Cl0 = 0.0001",
        "unequal pitch/yaw derivatives Cm_alpha, Cn_beta",
    ]


def test_an_unknown_vehicle_is_one_line(capsys):
    assert main(["vehicles", "rvrvt"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'rvrvt'" in err[0] and "rvrtv" in err[0]
