"""Dispersion studies under interrupts and killed parents, run as subprocesses.

An interrupt (SIGINT) stops a study, keeps its finished chunks and exits 130; it is
never recorded as a failed sample, even when it arrives inside a CVODES integration
(CasADi turns a KeyboardInterrupt there into ``CV_RHSFUNC_FAIL``). Worker processes
die with their parent, SIGKILL included.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from symrv.montecarlo import run_montecarlo

pytestmark = pytest.mark.skipif(
    not Path("/proc/self/stat").exists() or os.name != "posix",
    reason="reads processes from /proc (Linux)",
)

# Samples of about 0.15 s each (CVODES, tight tolerances, frozen flight condition), one per
# chunk: the run is integrating when the first chunk file appears.
STUDY = """\
title = "faults"
seed = 11
samples = {samples}
chunk_size = 1
[vehicle]
name = "rvrtv"
[initial]
altitude = 54864.0
velocity = 6583.68
p = "3 turn/s"
alpha = "0.5 deg"
[simulation]
t_end = "60 s"
mode = "frozen"
atmosphere = "exponential"
integrator = "cvodes"
rtol = 1e-12
atol = 1e-12
n_out = 601
[dispersions]
z_cg = {{ distribution = "normal", mean = 0.0, sd = "0.5 mm" }}
"""
INTERRUPTED = re.compile(
    r"symrv montecarlo: interrupted after (\d+) of (\d+) samples; "
    r"rerun with the same --out to resume"
)


def _study(tmp_path: Path, samples: int) -> Path:
    path = tmp_path / "study.toml"
    path.write_text(STUDY.format(samples=samples), encoding="utf-8")
    return path


def _montecarlo(study: Path, *options: str) -> list[str]:
    """The command line of ``symrv montecarlo STUDY --no-progress OPTIONS``."""
    return [sys.executable, "-m", "symrv.cli", "montecarlo", str(study), "--no-progress", *options]


def _start(study: Path, out: Path, *options: str) -> subprocess.Popen:
    # a child inherits an ignored SIGINT: the test process must not have one
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler, signal.getsignal(
        signal.SIGINT
    )
    cmd = _montecarlo(study, "--out", str(out), *options)
    # a session of its own: a signal to its process group is what a terminal's Ctrl-C sends
    return subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def _wait_for_first_chunk(proc: subprocess.Popen, out: Path, timeout: float = 120.0) -> None:
    first = out / "chunks" / "chunk-000000.json"
    deadline = time.monotonic() + timeout
    while not first.exists():
        if proc.poll() is not None:
            pytest.fail(f"the run ended before its first chunk: {proc.communicate()}")
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail("no chunk written in time")
        time.sleep(0.01)


def _state(pid: int) -> str | None:
    """The /proc state letter of a process (None: gone)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[0]


def _alive(pid: int) -> bool:
    return _state(pid) not in (None, "Z", "X")  # a zombie has exited


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            fields = stat.rsplit(")", 1)[1].split()
            if int(fields[1]) == pid and fields[0] not in ("Z", "X"):
                found.append(int(entry.name))
    return found


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def _workers(proc: subprocess.Popen, n: int, timeout: float = 60.0) -> list[int]:
    """The parent's children once its ``n`` worker processes run (and the resource tracker)."""
    deadline = time.monotonic() + timeout
    while True:
        children = _children(proc.pid)
        workers = [c for c in children if b"spawn_main" in _cmdline(c)]
        if len(workers) >= n or time.monotonic() > deadline:
            return children
        time.sleep(0.02)


def _wait_gone(pids: list[int], timeout: float) -> list[int]:
    deadline = time.monotonic() + timeout
    while any(_alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.02)
    return [p for p in pids if _alive(p)]


def _kept(out: Path) -> list[dict]:
    chunks = sorted((out / "chunks").glob("chunk-*.json"))
    return [json.loads(p.read_text()) for p in chunks]


def test_sigint_inside_cvodes_stops_keeps_the_chunks_and_resumes_bit_identically(tmp_path):
    study, out = _study(tmp_path, samples=4), tmp_path / "out"
    proc = _start(study, out, "--executor", "serial")
    _wait_for_first_chunk(proc, out)
    proc.send_signal(signal.SIGINT)  # lands inside the next sample's CVODES integration
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr  # nothing else: no "rhs failed: KeyboardInterrupt"
    match = INTERRUPTED.fullmatch(lines[0])
    assert match, lines[0]
    kept = _kept(out)
    assert int(match[1]) == len(kept) and 1 <= len(kept) < 4 and match[2] == "4"
    assert not any("failure" in r for doc in kept for r in doc["records"])
    assert not (out / "result.json").exists() and stdout == ""

    resumed = run_montecarlo(study, executor="serial", out_dir=out, progress=False)
    assert resumed.chunks_loaded == len(kept) and resumed.statistics["failed"] == 0
    clean = run_montecarlo(study, executor="serial", progress=False)
    assert resumed.to_json() == clean.to_json()


def test_ctrl_c_of_a_process_pool_stops_it_and_no_worker_survives(tmp_path):
    study, out = _study(tmp_path, samples=12), tmp_path / "out"
    proc = _start(study, out, "--executor", "processes", "--workers", "2")
    _wait_for_first_chunk(proc, out)
    children = _workers(proc, 2)
    os.killpg(proc.pid, signal.SIGINT)  # parent and workers alike, as a terminal does
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and INTERRUPTED.fullmatch(lines[0]), stderr
    kept = _kept(out)
    assert int(INTERRUPTED.fullmatch(lines[0])[1]) == len(kept) < 12
    assert not any("failure" in r for doc in kept for r in doc["records"])
    assert len(children) >= 2 and _wait_gone(children, 5.0) == []


def test_workers_die_when_their_parent_is_killed(tmp_path):
    study, out = _study(tmp_path, samples=12), tmp_path / "out"
    proc = _start(study, out, "--executor", "processes", "--workers", "2")
    _wait_for_first_chunk(proc, out)
    children = _workers(proc, 2)
    proc.kill()  # SIGKILL: no handler, no clean-up in the parent
    proc.communicate(timeout=30)
    assert len(children) >= 3  # two workers and the resource tracker
    assert _wait_gone(children, 5.0) == []


def test_the_watchdog_alone_ends_an_orphaned_worker():
    """Without prctl (not Linux), the worker's thread notices its parent has gone."""
    code = """
import os, sys, time
from symrv.montecarlo import run as mc
parent = os.getpid()
r, w = os.pipe()
child = os.fork()
if child == 0:
    os.close(r)
    sys.platform = "unknown"  # no PR_SET_PDEATHSIG: the watchdog thread only
    mc._die_with_parent(parent, interval=0.05)
    os.write(w, b"watching")
    time.sleep(30)
    os._exit(0)
os.close(w)
if os.read(r, 8) != b"watching":
    sys.exit("the child did not start its watchdog")
print(child, flush=True)
os._exit(0)  # the child is orphaned
"""
    run = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True
    )
    orphan = int(run.stdout.split()[0])
    assert _wait_gone([orphan], 5.0) == []


def test_an_unusable_cache_gives_every_sample_and_one_warning_line(tmp_path):
    """A cache directory that cannot be used (here a regular file) is no sample failure:
    the study completes in memory, exits 0, and the warning is printed once, by the
    parent, not once more by every worker process."""
    blocked = tmp_path / "not-a-directory"
    blocked.write_text("", encoding="utf-8")
    study = tmp_path / "study.toml"
    study.write_text(
        STUDY.format(samples=4)
        .replace('t_end = "60 s"', 't_end = "1 s"')
        .replace("chunk_size = 1", "chunk_size = 2"),
        encoding="utf-8",
    )
    env = {**os.environ, "SYMRV_CACHE_DIR": str(blocked)}
    proc = subprocess.run(
        _montecarlo(study, "--executor", "processes", "--workers", "2", "--json"),
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result["statistics"]["failed"] == 0 and result["statistics"]["completed"] == 4
    lines = proc.stderr.strip().splitlines()
    assert lines == [lines[0]] and lines[0].startswith("symrv: warning: symrv cache "), lines
    assert "not a directory" in lines[0]
