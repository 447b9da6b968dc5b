"""``symrv montecarlo --samples/--seed/--plot``: the options override the study file."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from symrv.cli import main
from symrv.montecarlo import run_montecarlo

EXAMPLE = "symrv/examples/montecarlo_rvrtv.toml"


@pytest.fixture(scope="module")
def study(tmp_path_factory, request):
    root = request.config.rootpath
    text = (root / EXAMPLE).read_text(encoding="utf-8")
    edited = re.sub(r"(?m)^samples = \d+", "samples = 6", text)
    edited = re.sub(r"(?m)^seed = \d+", "seed = 42", edited)
    edited = re.sub(r"(?m)^chunk_size = \d+", "chunk_size = 3", edited)
    path = tmp_path_factory.mktemp("study") / "study.toml"
    path.write_text(edited, encoding="utf-8")
    original = tmp_path_factory.mktemp("original") / "study.toml"
    original.write_text(re.sub(r"(?m)^chunk_size = \d+", "chunk_size = 3", text), encoding="utf-8")
    return original, path


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_samples_and_seed_override_the_file(study, capsys, tmp_path):
    original, edited = study
    common = ["--executor", "serial", "--no-progress", "--json"]
    plot = tmp_path / "mc.png"
    overridden = _json(
        capsys,
        [
            "montecarlo",
            str(original),
            "--samples",
            "6",
            "--seed",
            "42",
            "--plot",
            str(plot),
            *common,
        ],
    )
    from_file = _json(capsys, ["montecarlo", str(edited), *common])
    assert overridden["seed"] == 42 and overridden["statistics"]["samples"] == 6
    assert overridden["samples"] == from_file["samples"]  # the same draws and trajectories
    assert plot.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")


def test_a_bad_override_is_refused(study, capsys):
    original, _ = study
    assert main(["montecarlo", str(original), "--samples", "0", "--no-progress"]) == 2
    assert "samples" in capsys.readouterr().err


def test_the_convergence_curve_ends_at_the_studys_estimate(study):
    result = run_montecarlo(study[1], executor="serial", progress=False)
    n, fraction, low, high = result.lock_in_convergence()
    locked = np.asarray(result.samples["locked_in"], dtype=bool)
    assert n[-1] == locked.size
    np.testing.assert_array_equal(fraction, np.cumsum(locked)[n.astype(int) - 1] / n)
    stats = result.statistics["lock_in"]
    assert fraction[-1] == stats["probability"]
    assert [low[-1], high[-1]] == stats["interval"]
    assert np.all((low <= fraction) & (fraction <= high))
