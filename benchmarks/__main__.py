"""Run every benchmark (``make bench``): each prints its times and ratios."""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path


def main() -> int:
    here = Path(__file__).parent
    status = 0
    for info in sorted(pkgutil.iter_modules([str(here)]), key=lambda m: m.name):
        if not info.name.startswith("bench_"):
            continue
        print(f"== {info.name}", flush=True)
        module = importlib.import_module(f"benchmarks.{info.name}")
        result = module.main([]) if hasattr(module, "main") else 0
        status = status or int(result or 0)
    return status


if __name__ == "__main__":
    sys.exit(main())
