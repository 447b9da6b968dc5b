"""Command-line start-up: cold and warm wall times of every subcommand, beside python-control.

Each command runs as a new process, as a user runs it. *Cold* is the first run
with an empty cache directory (``SYMRV_CACHE_DIR`` pointing to a fresh
temporary directory): everything the command needs is derived from the
symbolic model and compiled. *Warm* is the median of the following runs with
that cache. The baseline is the equivalent eigenvalue computation a user could
write with python-control, given the 4×4 state matrix already (``python -c
"import control, numpy; control.ss(A, B, C, D).poles()"`` with ``A`` typed
in): the floor of a Python process that imports a control library and
answers the question. Targets (issue): warm ``stability``, ``trim`` and
``simulate`` < 1 s (0.3 s aimed for); cold no slower than before the cache.

Run: ``python -m benchmarks.bench_cli [--repeats 3] [--skip-derive]``.
"""

from __future__ import annotations

import argparse
import os
import shlex
import statistics
import subprocess
import sys
import tempfile
import time

#: Each command as a user types it after ``symrv``.
COMMAND_LINES = {
    "vehicles": "vehicles",
    "stability": 'stability rvrtv --altitude "100000 ft" --velocity "21600 ft/s" --roll-rate 18.85',
    "trim": 'trim thesis_table1 --altitude "30 km" --velocity 6583.7 --roll-rate "3 rad/s"',
    "simulate": 'simulate rvrtv --altitude "180000 ft" --velocity "21600 ft/s" '
    '--gamma "-20.6 deg" --alpha "10 deg" --roll-rate 18.85',
    "map": "map rvrtv --x altitude --y roll-rate --criterion static --n 41",
    "cache info": "cache info",
    "derive": "derive",
}
COMMANDS: dict[str, list[str]] = {name: shlex.split(line) for name, line in COMMAND_LINES.items()}


def _run(argv: list[str], env: dict[str, str]) -> float:
    start = time.perf_counter()
    proc = subprocess.run(argv, env=env, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed: {proc.stderr.strip()[-500:]}")
    return wall


def _baseline_code() -> str:
    """The python-control equivalent of ``symrv stability``: poles of the same 4×4 model."""
    import numpy as np

    import symrv
    from symrv.linear import linear_model
    from symrv.model import FlightCondition

    cond = FlightCondition.from_altitude(30480.0, 6583.68, 18.85)
    A = linear_model(symrv.load_vehicle("rvrtv"), cond).A
    rows = ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]" for row in A)
    code = (
        "import control, numpy as np; "
        f"A = np.array([{rows}]); "
        "print(control.ss(A, np.zeros((4, 1)), np.eye(4), np.zeros((4, 1))).poles())"
    )
    assert np.isfinite(A).all()
    return code


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="warm runs per command")
    parser.add_argument("--skip-derive", action="store_true", help="leave out `symrv derive`")
    args = parser.parse_args(argv)
    symrv_cmd = [sys.executable, "-m", "symrv.cli", "--quiet"]
    commands = {k: v for k, v in COMMANDS.items() if not (args.skip_derive and k == "derive")}
    baseline = [sys.executable, "-c", _baseline_code()]
    rows = []
    base = statistics.median(_run(baseline, dict(os.environ)) for _ in range(args.repeats))
    for name, cmd in commands.items():
        # A fresh cache per command: with one shared cache every command after the first
        # would start "cold" with the artefacts the previous commands derived.
        with tempfile.TemporaryDirectory(prefix="symrv-bench-cache-") as cache_dir:
            env = {**os.environ, "SYMRV_CACHE_DIR": cache_dir}
            cold = _run([*symrv_cmd, *cmd], env)
            warm = statistics.median(_run([*symrv_cmd, *cmd], env) for _ in range(args.repeats))
        rows.append((name, cold, warm))
        print(f"  {name}: cold {cold:.2f} s, warm {warm:.3f} s", flush=True)
    print()
    print(
        f"python-control baseline (import control, poles of the 4×4 A): {base:.3f} s wall, "
        f"median of {args.repeats}"
    )
    print()
    print(f"{'command':<12} {'cold, s':>9} {'warm, s':>9} {'warm / baseline':>16}")
    for name, cold, warm in rows:
        print(f"{name:<12} {cold:>9.2f} {warm:>9.3f} {warm / base:>16.2f}")
    targets = {"stability", "trim", "simulate"}
    ok = all(warm < 1.0 for name, _c, warm in rows if name in targets)
    print()
    print(f"target warm < 1 s for {', '.join(sorted(targets))}: {'met' if ok else 'NOT met'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
