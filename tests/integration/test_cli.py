"""The command line, run as a subprocess."""

from __future__ import annotations

import json
import subprocess
import sys

from symrv.report import latex


def _symrv(*args, check=True):
    return subprocess.run(
        [sys.executable, "-m", "symrv.cli", *args], capture_output=True, text=True, check=check
    )


def test_help_lists_subcommands():
    out = _symrv("--help").stdout
    for cmd in ("vehicles", "derive", "report"):
        assert cmd in out


def test_derive_latex_writes_every_equation(tmp_path):
    target = tmp_path / "eqs.tex"
    out = _symrv("derive", "--latex", str(target))
    n = sum(len(eqs) for _, eqs in latex.derived_equations())
    assert f"wrote {n} derived equations" in out.stdout
    assert target.read_text(encoding="utf-8") == latex.document()


def test_vehicles_json_lists_the_catalogue():
    from symrv.vehicles import names

    rows = json.loads(_symrv("vehicles", "--json").stdout)
    assert [r["name"] for r in rows] == list(names())


def test_bad_output_path_exits_2_with_one_line(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    out = _symrv("derive", "--latex", str(blocker / "eqs.tex"), check=False)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("symrv derive: error:")
