"""Run the benchmarks (``make bench``, ``symrv bench``): each prints its times and ratios.

Every benchmark's output is also recorded in ``benchmarks/results/NAME.txt``
(written atomically, with the date and the machine), from which ``symrv
report`` builds ``reports/benchmarks.md``.

Usage: ``python -m benchmarks [NAME ...]`` (names with or without ``bench_``).
"""

from __future__ import annotations

import contextlib
import datetime
import importlib
import io
import os
import pkgutil
import platform
import sys
from pathlib import Path

HERE = Path(__file__).parent
RESULTS = HERE / "results"


def available() -> list[str]:
    """Names of the benchmark modules (``bench_*``), sorted."""
    return sorted(m.name for m in pkgutil.iter_modules([str(HERE)]) if m.name.startswith("bench_"))


def resolve(names: list[str]) -> list[str]:
    """Benchmark module names from ``names`` (``maps`` or ``bench_maps``); all if empty."""
    known = available()
    if not names:
        return known
    out = []
    for name in names:
        full = name if name.startswith("bench_") else f"bench_{name}"
        if full not in known:
            raise ValueError(f"unknown benchmark {name!r}: expected one of {', '.join(known)}")
        out.append(full)
    return out


class _Tee(io.TextIOBase):
    def __init__(self, *streams: io.TextIOBase) -> None:
        self.streams = streams

    def write(self, text: str) -> int:
        for s in self.streams:
            s.write(text)
            s.flush()
        return len(text)


def _record(name: str, text: str, status: int) -> Path:
    RESULTS.mkdir(exist_ok=True)
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    header = (
        f"# {name}: run {stamp} on {platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {platform.python_version()}; exit status {status}\n"
    )
    path = RESULTS / f"{name}.txt"
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(header + text, encoding="utf-8")
    os.replace(tmp, path)
    return path


def run(names: list[str] | None = None, record: bool = True) -> int:
    """Run the named benchmarks (all by default); return the worst exit status."""
    status = 0
    for name in resolve(list(names or [])):
        print(f"== {name}", flush=True)
        module = importlib.import_module(f"benchmarks.{name}")
        captured = io.StringIO()
        with contextlib.redirect_stdout(_Tee(sys.stdout, captured)):
            result = int(module.main([]) or 0) if hasattr(module, "main") else 0
        if record:
            _record(name, captured.getvalue(), result)
        status = status or result
    return status


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python -m benchmarks [NAME ...]``."""
    args = sys.argv[1:] if argv is None else argv
    try:
        return run(args)
    except ValueError as exc:
        print(f"benchmarks: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
