"""Comparison of a rebuilt report with the committed one, within stated tolerances.

The report's meaning must be the same on every machine, its bytes need not be:
PNG pixels and round-off digits change with the CPU, the BLAS kernel and the
thread count. So a rebuilt report is compared with the committed ``reports/``

* file by file: the same set of files (the report compiles nothing with
  optional tools, so the set is the same on every machine);
* text (``.md``, ``.tex``, ``.txt``) exactly;
* JSON (the plotted data ``data/<figure>.json`` and any other) with the same
  keys, list lengths, strings, ``null``s and booleans, and numbers within the
  tolerance stated for that file (:func:`compare_data`);
* CSV with the same header and number of rows, cells within the tolerance;
* figures (``.png``, ``.pdf``, ``.svg``) never by their bytes: what they draw is
  in their data file.

Every JSON and CSV file needs a tolerance stated by the caller (no default), so
a new figure cannot be compared loosely by accident.

This module uses only the standard library and NumPy: it is an oracle of the
tests and does not share code with the report it checks.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["compare_data", "compare_reports", "curve_distance", "report_files"]

#: Files compared by their text.
TEXT_SUFFIXES = (".md", ".tex", ".txt")
#: Files whose bytes are never compared (their data file is).
FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
#: At most this many differences are listed per file.
MAX_MESSAGES = 20


def report_files(root: Path) -> list[str]:
    """Report-relative POSIX paths of the files under ``root``.

    Parameters
    ----------
    root : pathlib.Path
        A report directory.

    Returns
    -------
    list of str
        Sorted relative paths.
    """
    return sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())


def _is_number(x: Any) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def _numeric_positions(values: list[Any]) -> np.ndarray:
    return np.array([_is_number(v) for v in values], dtype=bool)


def curve_distance(
    new: tuple[np.ndarray, np.ndarray],
    old: tuple[np.ndarray, np.ndarray],
    scale: tuple[float, float],
) -> float:
    """Largest distance of a vertex of either polyline from the other polyline.

    Coordinates are divided by ``scale`` first (per axis), so the distance is
    relative to the curve's magnitude, like the pointwise comparison of
    :func:`compare_data`. Used where the two curves have different numbers of
    points (an adaptive step or a traced boundary chooses them); points with a
    non-finite coordinate are left out.

    Parameters
    ----------
    new, old : tuple of numpy.ndarray
        ``(x, y)`` vertices of the two polylines.
    scale : tuple of float
        Positive scales of x and y.

    Returns
    -------
    float
        The symmetric vertex-to-polyline distance (``inf`` if a curve is empty).
    """

    def points(xy: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        pts = np.column_stack(
            [np.asarray(xy[0], float) / scale[0], np.asarray(xy[1], float) / scale[1]]
        )
        return pts[np.all(np.isfinite(pts), axis=1)]

    a, b = points(new), points(old)
    if not len(a) or not len(b):
        return math.inf

    def one_way(p: np.ndarray, q: np.ndarray) -> float:
        if len(q) == 1:
            return float(np.max(np.linalg.norm(p - q[0], axis=1)))
        start, seg = q[:-1], np.diff(q, axis=0)
        length2 = np.maximum(np.einsum("ij,ij->i", seg, seg), np.finfo(float).tiny)
        worst = 0.0
        for chunk in np.array_split(p, max(1, len(p) * len(seg) // 2_000_000 + 1)):
            d = chunk[:, None, :] - start[None, :, :]
            t = np.clip(np.einsum("kij,ij->ki", d, seg) / length2, 0.0, 1.0)
            nearest = d - t[..., None] * seg[None, :, :]
            worst = max(worst, float(np.max(np.min(np.linalg.norm(nearest, axis=2), axis=1))))
        return worst

    return max(one_way(a, b), one_way(b, a))


def _array_scale(values: list[Any]) -> float:
    finite = [abs(float(v)) for v in values if _is_number(v) and math.isfinite(float(v))]
    return max(finite, default=0.0)


def _compare_list(new: list[Any], old: list[Any], rtol: float, where: str, out: list[str]) -> None:
    """A list of scalars: the same non-numbers, numbers within rtol × the series' scale."""
    if len(new) != len(old):
        out.append(f"{where}: {len(new)} values, committed {len(old)}")
        return
    num_new, num_old = _numeric_positions(new), _numeric_positions(old)
    for k in np.flatnonzero(~num_new | ~num_old):
        if new[k] != old[k]:
            out.append(f"{where}[{k}]: {new[k]!r}, committed {old[k]!r}")
            return
    if not num_old.any():
        return
    a = np.array([float(v) for v, n in zip(new, num_new, strict=True) if n])
    b = np.array([float(v) for v, n in zip(old, num_old, strict=True) if n])
    scale = _array_scale(old)
    err = np.abs(a - b)
    bad = np.flatnonzero(err > rtol * scale) if scale > 0 else np.flatnonzero(err > 0)
    if bad.size:
        k = int(bad[np.argmax(err[bad])])
        out.append(
            f"{where}: {bad.size} of {b.size} values differ beyond {rtol:g} × "
            f"{scale:.6g} (the series' largest magnitude); worst at {k}: {a[k]!r}, "
            f"committed {b[k]!r}"
        )


def _is_series_pair(new: Mapping[str, Any], old: Mapping[str, Any]) -> bool:
    return all(
        isinstance(d.get(k), list) and all(not isinstance(v, dict | list) for v in d[k])
        for d in (new, old)
        for k in ("x", "y")
    )


def _walk(new: Any, old: Any, rtol: float, where: str, out: list[str]) -> None:
    if isinstance(old, dict):
        if not isinstance(new, dict):
            out.append(f"{where}: {type(new).__name__}, committed an object")
            return
        if list(new) != list(old):
            missing = [k for k in old if k not in new]
            extra = [k for k in new if k not in old]
            out.append(
                f"{where}: keys differ (missing {missing}, new {extra}"
                + (", order" if not missing and not extra else "")
                + ")"
            )
            return
        if (
            _is_series_pair(new, old)
            and len(new["x"]) == len(new["y"])
            and len(old["x"]) == len(old["y"])
            and len(new["x"]) != len(old["x"])
        ):
            # The number of points is the computation's choice (adaptive steps, traced
            # curves): compare the curves, relative to the committed magnitudes.
            sx, sy = _array_scale(old["x"]) or 1.0, _array_scale(old["y"]) or 1.0

            def arr(v: list[Any]) -> np.ndarray:
                return np.array([float(x) if _is_number(x) else math.nan for x in v])

            dist = curve_distance(
                (arr(new["x"]), arr(new["y"])), (arr(old["x"]), arr(old["y"])), (sx, sy)
            )
            if not dist <= rtol:
                out.append(
                    f"{where}: curve of {len(new['x'])} points, committed "
                    f"{len(old['x'])}; they are {dist:.3g} apart (relative), "
                    f"tolerance {rtol:g}"
                )
            for key in [k for k in old if k not in ("x", "y")]:
                _walk(new[key], old[key], rtol, f"{where}.{key}", out)
            return
        for key in old:
            _walk(new[key], old[key], rtol, f"{where}.{key}", out)
        return
    if isinstance(old, list):
        if not isinstance(new, list):
            out.append(f"{where}: {type(new).__name__}, committed a list")
            return
        if any(isinstance(v, dict | list) for v in old + new):
            if len(new) != len(old):
                out.append(f"{where}: {len(new)} entries, committed {len(old)}")
                return
            for k, (a, b) in enumerate(zip(new, old, strict=True)):
                _walk(a, b, rtol, f"{where}[{k}]", out)
            return
        _compare_list(new, old, rtol, where, out)
        return
    if _is_number(old) and _is_number(new):
        _compare_list([new], [old], rtol, where, out)
    elif new != old or type(new) is not type(old):
        out.append(f"{where}: {new!r}, committed {old!r}")


def compare_data(new: Any, old: Any, rtol: float, where: str = "") -> list[str]:
    """Differences between two JSON documents, numbers within a relative tolerance.

    Objects must have the same keys in the same order, lists the same length,
    strings, booleans and ``null`` must be equal. A list of numbers (a plotted
    series, a limit pair) agrees if every element is within ``rtol`` times the
    largest magnitude of the committed list: relative to the series' scale, not to
    each point, so that values near a zero crossing are not held to an absolute
    precision far below the series' accuracy. An object with ``x`` and ``y``
    lists of different lengths on the two sides (a curve whose points the
    computation chooses) is compared as a curve (:func:`curve_distance`).

    Parameters
    ----------
    new, old : object
        Decoded JSON of the rebuilt and of the committed file.
    rtol : float
        Relative tolerance (stated and justified by the caller).
    where : str, optional
        Prefix of the messages (e.g. the file name).

    Returns
    -------
    list of str
        One message per difference (at most :data:`MAX_MESSAGES`); empty if they agree.
    """
    if not rtol >= 0:
        raise ValueError(f"compare_data.rtol = {rtol}: expected a tolerance >= 0")
    out: list[str] = []
    _walk(new, old, rtol, where, out)
    return out[:MAX_MESSAGES]


def _csv_rows(text: str) -> list[list[str]]:
    return list(csv.reader(io.StringIO(text)))


def _cell(text: str) -> Any:
    try:
        return float(text)
    except ValueError:
        return text


def _compare_csv(new: str, old: str, rtol: float, where: str) -> list[str]:
    a, b = _csv_rows(new), _csv_rows(old)
    if not a or not b or a[0] != b[0]:
        return [f"{where}: header {a[:1]}, committed {b[:1]}"]
    if len(a) != len(b):
        return [f"{where}: {len(a) - 1} rows, committed {len(b) - 1}"]
    columns = list(zip(*a[1:], strict=True)) if len(a) > 1 else []
    old_columns = list(zip(*b[1:], strict=True)) if len(b) > 1 else []
    out: list[str] = []
    for name, col, old_col in zip(a[0], columns, old_columns, strict=True):
        _compare_list(
            [_cell(c) for c in col], [_cell(c) for c in old_col], rtol, f"{where}[{name}]", out
        )
    return out[:MAX_MESSAGES]


def _text_difference(new: str, old: str, where: str) -> list[str]:
    a, b = new.splitlines(), old.splitlines()
    for k, (x, y) in enumerate(zip(a, b, strict=False), 1):
        if x != y:
            return [f"{where}:{k}: {x!r}, committed {y!r}"]
    if len(a) != len(b) or new != old:
        return [f"{where}: {len(a)} lines, committed {len(b)} (or line endings differ)"]
    return []


def compare_reports(new_dir: Path, old_dir: Path, tolerances: Mapping[str, float]) -> list[str]:
    """Differences between a rebuilt report directory and the committed one.

    Parameters
    ----------
    new_dir, old_dir : pathlib.Path
        The rebuilt and the committed report directories.
    tolerances : mapping of str to float
        Relative tolerance (see :func:`compare_data`) of every JSON and CSV file,
        by report-relative path; a file without one is reported as a difference.

    Returns
    -------
    list of str
        One or more messages per differing file; empty if the reports agree.
    """
    new_dir, old_dir = Path(new_dir), Path(old_dir)
    out: list[str] = []
    files_new, files_old = report_files(new_dir), report_files(old_dir)
    if files_new != files_old:
        out.append(
            f"files differ: new {sorted(set(files_new) - set(files_old))}, missing "
            f"{sorted(set(files_old) - set(files_new))}"
        )
    for rel in files_old:  # the list just made: the committed tree is walked once
        new, old = new_dir / rel, old_dir / rel
        if not new.is_file():
            continue
        suffix = Path(rel).suffix.lower()
        if suffix in FIGURE_SUFFIXES:
            continue
        if suffix in (".json", ".csv"):
            if rel not in tolerances:
                out.append(f"{rel}: no tolerance stated for this file")
                continue
            text_new = new.read_text(encoding="utf-8")
            text_old = old.read_text(encoding="utf-8")
            if suffix == ".json":
                out += compare_data(
                    json.loads(text_new), json.loads(text_old), tolerances[rel], rel
                )
            else:
                out += _compare_csv(text_new, text_old, tolerances[rel], rel)
        elif suffix in TEXT_SUFFIXES:
            out += _text_difference(
                new.read_text(encoding="utf-8"), old.read_text(encoding="utf-8"), rel
            )
        elif new.read_bytes() != old.read_bytes():
            out.append(f"{rel}: differs (compared by its bytes: no rule for {suffix!r} files)")
    return out
