"""``symrv bench``: the benchmarks of the source repository (``benchmarks/bench_*.py``).

``symrv bench`` looks for ``benchmarks/`` next to the ``symrv`` package (a
source checkout); the environment variable ``SYMRV_BENCHMARKS`` names another
directory. The benchmarks ship with the repository, not with the package, and
run in a process of their own from the directory that holds them: ``python -m
benchmarks NAME ...`` (the repository's runner, which records each output),
or each module's ``main([])`` when the directory has no ``__main__.py``.

Examples
--------
::

    symrv bench --list             # the repository's benchmarks
    symrv bench maps               # run one
"""

from __future__ import annotations

__all__ = ["add_commands", "cmd_bench"]

import argparse
import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import symrv
from symrv.cli.common import add_command, json_option

#: What runs one benchmark module without a runner: its ``main([])``, if it has one.
_RUN_MAIN = (
    "import importlib, sys; m = importlib.import_module(sys.argv[1]); "
    "sys.exit(int(m.main([]) or 0) if hasattr(m, 'main') else 0)"
)


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``bench`` command.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser; ``bench`` takes the names of benchmarks.
    """
    p = add_command(
        sub,
        "bench",
        cmd_bench,
        "run the benchmarks of the source repository",
        description=(
            "Run the benchmark modules (benchmarks/bench_*.py of the source repository, next "
            "to the symrv package; $SYMRV_BENCHMARKS overrides the directory): all, or the "
            "named ones (bench_maps or maps). Each prints its times and ratios; they take "
            "minutes. Not available in an installation without the repository."
        ),
        epilog="example: symrv bench --list; symrv bench maps routh",
    )
    p.add_argument("names", nargs="*", metavar="NAME", help="benchmarks to run (default all)")
    p.add_argument("--list", action="store_true", help="list the benchmarks, do not run them")
    json_option(p, "with --list: print one JSON document")


def _benchmarks_dir() -> Path:
    """The repository's ``benchmarks/`` (or ``$SYMRV_BENCHMARKS``), which the package lacks."""
    env = os.environ.get("SYMRV_BENCHMARKS")
    path = Path(env) if env else Path(symrv.__file__).resolve().parents[1] / "benchmarks"
    if not path.is_dir():
        origin = "SYMRV_BENCHMARKS" if env else "next to the symrv package"
        raise ValueError(
            f"no benchmarks directory at {path} ({origin}): the benchmarks ship with the "
            "source repository, not with the installed package; set SYMRV_BENCHMARKS to "
            "the repository's benchmarks/ directory"
        )
    if not path.name.isidentifier():
        raise ValueError(
            f"benchmarks directory {path}: its name must be a Python identifier "
            "(it is imported as a package)"
        )
    return path


def _benchmarks(root: Path) -> dict[str, tuple[Path, str]]:
    """``bench_*.py`` modules of ``root``: name → (file, first docstring line), not imported."""
    out = {}
    for path in sorted(root.glob("bench_*.py")):
        try:
            doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""
        except SyntaxError as exc:
            raise ValueError(f"benchmark {path}: {exc}") from None
        out[path.stem] = (path, doc.strip().splitlines()[0] if doc.strip() else "")
    if not out:
        raise ValueError(f"no bench_*.py module in the benchmarks directory {root}")
    return out


def cmd_bench(args: argparse.Namespace) -> int:
    """``symrv bench``: list or run the benchmarks of the source repository.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_commands`): ``names``, ``list`` and ``json``.

    Returns
    -------
    int
        Exit status 0 after ``--list``; else 0, or that of the first benchmark process that
        fails (128 + N when killed by signal N). Bad input raises :class:`ValueError`.
    """
    root = _benchmarks_dir()
    found = _benchmarks(root)
    chosen = []
    for name in args.names:
        key = name.strip().removesuffix(".py")
        key = key if key in found else f"bench_{key}"
        if key not in found:
            raise ValueError(f"unknown benchmark {name!r}; valid benchmarks: {', '.join(found)}")
        chosen.append(key)
    chosen = chosen or list(found)
    if args.list:
        rows = [{"name": n, "path": str(found[n][0]), "summary": found[n][1]} for n in chosen]
        if args.json:
            print(json.dumps(rows, indent=2))
        else:
            width = max(len(n) for n in chosen)
            for r in rows:
                print(f"{r['name']:<{width}}  {r['summary']}")
        return 0
    if args.json:
        raise ValueError("--json needs --list (the benchmarks print their own reports)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONSAFEPATH"}  # cwd on sys.path
    if (root / "__main__.py").is_file():  # the runner records each output in results/
        command = [sys.executable, "-m", root.name, *chosen]
        return _status(subprocess.run(command, cwd=root.parent, env=env, check=False))
    status = 0
    for name in chosen:
        print(f"== {name}", flush=True)
        command = [sys.executable, "-c", _RUN_MAIN, f"{root.name}.{name}"]
        status = status or _status(subprocess.run(command, cwd=root.parent, env=env, check=False))
    return status


def _status(run: subprocess.CompletedProcess) -> int:
    """The exit status of a benchmark process (128 + N when killed by signal N)."""
    return run.returncode if run.returncode >= 0 else 128 - run.returncode
