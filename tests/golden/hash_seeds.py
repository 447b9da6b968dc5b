"""Run a Python snippet under two string-hash seeds, for the determinism checks.

Both golden tests (the generated C and the derived LaTeX) check that what symrv
writes does not depend on Python's string hashing: the same snippet runs in two
interpreters at once, ``PYTHONHASHSEED`` 0 and 12345, each deriving afresh
(disk cache off, its own cache directory), from the repository root.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HASH_SEEDS = ("0", "12345")


def outputs_under_hash_seeds(code: str, tmp_path: Path, timeout: float = 1800) -> list[bytes]:
    """Standard output of ``python -c code`` under each of :data:`HASH_SEEDS`.

    The runs are concurrent; each must exit with status 0 (its standard error is the
    assertion message otherwise).
    """
    runs = []
    for seed in HASH_SEEDS:
        env = {
            **os.environ,
            "PYTHONHASHSEED": seed,
            "PYTHONIOENCODING": "utf-8",
            "SYMRV_CACHE": "off",
            "SYMRV_CACHE_DIR": str(tmp_path / f"cache-{seed}"),
        }
        runs.append(
            subprocess.Popen(
                [sys.executable, "-c", code],
                cwd=ROOT,
                env=env,
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
            )
        )
    outputs = []
    for proc in runs:
        out, err = proc.communicate(timeout=timeout)
        assert proc.returncode == 0, err.decode("utf-8", "replace")
        outputs.append(out)
    return outputs
