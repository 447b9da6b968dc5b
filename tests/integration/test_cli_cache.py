"""`symrv cache` and the command line's use of the persistent cache.

A cold command prints the stages it derives (with ``--progress``; on a
terminal by default) and the warm rerun prints none and gives the same answer;
``cache info|build|clear`` report and manage the directory.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STABILITY = [
    "stability",
    "rvrtv",
    "--altitude",
    "100000 ft",
    "--velocity",
    "21600 ft/s",
    "--roll-rate",
    "18.85",
    "--json",
]

pytestmark = pytest.mark.slow


def _symrv(args: list[str], cache_dir: Path, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {**os.environ, "SYMRV_CACHE_DIR": str(cache_dir)}
    env.pop("SYMRV_CACHE", None)
    return subprocess.run(
        [sys.executable, "-m", "symrv.cli", *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=timeout,
        check=False,
    )


def test_cold_run_prints_its_stages_and_the_warm_run_the_same_answer(tmp_path):
    cache_dir = tmp_path / "cache"
    cold = _symrv(["--progress", *STABILITY], cache_dir)
    assert cold.returncode == 0, cold.stderr
    stages = [line for line in cold.stderr.splitlines() if line.startswith("symrv: ")]
    assert any("deriving the linear pitch/yaw model" in line for line in stages), cold.stderr
    warm = _symrv(["--progress", *STABILITY], cache_dir)
    assert warm.returncode == 0, warm.stderr
    assert warm.stderr == ""  # nothing left to derive
    assert json.loads(warm.stdout) == json.loads(cold.stdout)
    quiet = _symrv(["--quiet", *STABILITY], tmp_path / "other-cache")
    assert quiet.returncode == 0 and quiet.stderr == ""


def test_cache_info_and_clear(tmp_path):
    cache_dir = tmp_path / "cache"
    cache_dir.mkdir(mode=0o700)
    (cache_dir / "mine.txt").write_text("not symrv's", encoding="utf-8")
    out = _symrv(
        ["trim", "rvrtv", "--altitude", "30 km", "--velocity", "6000", "--roll-rate", "10"],
        cache_dir,
    )
    assert out.returncode == 0, out.stderr
    info = json.loads(_symrv(["cache", "info", "--json"], cache_dir).stdout)
    assert info["directory"] == str(cache_dir) and info["usable"] is True
    assert info["derivations"] > 0
    cleared = json.loads(_symrv(["cache", "clear", "--json"], cache_dir).stdout)
    assert cleared["removed"] >= info["derivations"]
    after = json.loads(_symrv(["cache", "info", "--json"], cache_dir).stdout)
    assert after["derivations"] == 0 and after["libraries"] == 0
    assert (cache_dir / "mine.txt").read_text(encoding="utf-8") == "not symrv's"


def test_an_unusable_cache_directory_still_answers_with_one_warning(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    out = _symrv(STABILITY, blocker / "cache")
    assert out.returncode == 0, out.stderr
    lines = out.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("symrv: warning: symrv cache"), out.stderr
    assert json.loads(out.stdout)["stable"] in (True, False)
