"""The report directory: what a report may write, its marker, the final swap.

A report directory replaces only what is its own: the output directory must be
absent, empty or a previous report, which every report marks with the file
:data:`MARKER` listing the report's files; the working directory, its ancestors,
the home directory and the file-system root are never written. Anything else is
refused, before any derivation runs, with :class:`ReportOutError`
(:func:`check_out`). The report is built in a temporary sibling
(:func:`new_sibling`) and swapped in at the end (:func:`swap`); siblings left by
killed runs are removed at the start of the next (:func:`remove_stale`).

Examples
--------
>>> import tempfile
>>> from pathlib import Path
>>> with tempfile.TemporaryDirectory() as tmp:
...     check_out(Path(tmp) / "reports").name
'reports'
"""

from __future__ import annotations

__all__ = [
    "INDEX_HEADING",
    "MARKER",
    "MARKER_FORMAT",
    "STALE_AGE",
    "ReportOutError",
    "check_out",
    "new_sibling",
    "remove_stale",
    "report_files",
    "swap",
    "write_marker",
]

import contextlib
import json
import os
import re
import secrets
import shutil
import stat
import time
import warnings
from collections.abc import Sequence
from pathlib import Path

from symrv.io import atomic_write_text

#: Name of the marker file every report carries at its top: a JSON object
#: ``{"generator": "symrv report", "format": 1, "files": [...]}`` whose ``files``
#: are the report-relative POSIX paths of the report's files (the marker excluded).
MARKER = ".symrv-report"
#: Version of the marker's format.
MARKER_FORMAT = 1
#: First line of the report's index (``README.md``); with ``errata.md`` beside it, it
#: identifies a report written before the marker existed (see :func:`build_report`).
INDEX_HEADING = "# symrv reports"
#: Temporary siblings of the report directory older than this (seconds) are stale even
#: when the process named in them still runs (its PID may have been reused).
STALE_AGE = 24 * 3600.0

_GENERATOR = "symrv report"
_MAX_MARKER_BYTES = 4 << 20
_EXPECTED = "an absent or empty directory or a previous symrv report"
_LINK = re.compile(r"\]\(([^)\s]+)\)")
_SCHEME = re.compile(r"[A-Za-z][A-Za-z0-9+.-]*:")


class ReportOutError(ValueError):
    """A report directory that :func:`build_report` must not write.

    Parameters
    ----------
    path : str
        The directory as given (control characters escaped).
    found : str
        What is there, e.g. ``"is a regular file"``.
    expected : str
        What would be accepted.

    Attributes
    ----------
    path, found, expected
        As given. ``str(error)`` is one line naming all three.
    """

    def __init__(self, path: str, found: str, expected: str) -> None:
        self.path = path
        self.found = found
        self.expected = expected
        super().__init__(f"{path}: {found}; expected {expected}")


def check_out(out: Path) -> Path:
    """Check, before any work, that a report may be written to ``out``.

    :func:`build_report` makes the same check itself; a caller that starts the
    build elsewhere (``symrv report`` runs the derivation scripts in a process of
    their own) makes it first, in its own working directory.

    Parameters
    ----------
    out : pathlib.Path
        Report directory: absent, empty or a previous report (see :func:`build_report`).

    Returns
    -------
    pathlib.Path
        ``out`` resolved.

    Raises
    ------
    ReportOutError
        ``out`` is not a directory the report may write.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     check_out(Path(tmp) / "reports") == (Path(tmp) / "reports").resolve()
    True
    """
    return _check_out(Path(out))[0]


def report_files(out: Path) -> list[Path]:
    """The files of the report in ``out`` as its marker lists them, the marker included.

    Parameters
    ----------
    out : pathlib.Path
        A report directory written by :func:`build_report`.

    Returns
    -------
    list of pathlib.Path
        Sorted, as :func:`build_report` returns them.

    Raises
    ------
    ValueError
        ``out`` holds no valid :data:`MARKER` (the reason).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = atomic_write_text(Path(tmp) / MARKER, _marker_text(["README.md"]))
    ...     [p.name for p in report_files(Path(tmp))]
    ['.symrv-report', 'README.md']
    """
    out = Path(out).resolve()
    return sorted(out / rel for rel in [*_marker_files(out / MARKER), MARKER])


def _one_line(text: str) -> str:
    """``text`` with control characters (a newline in a file name) escaped."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def _home() -> Path | None:
    try:
        return Path.home().resolve()
    except (OSError, RuntimeError, KeyError):
        return None


def _check_out(given: Path) -> tuple[Path, frozenset[str]]:
    """Resolve ``given`` and check that a report may be written there.

    Returns
    -------
    tuple of (pathlib.Path, frozenset of str)
        The resolved directory and the report-relative paths of the files it owns
        (empty when the directory is absent or empty).

    Raises
    ------
    ReportOutError
        See :func:`build_report`.
    """
    label = _one_line(str(given))
    if given.is_symlink():
        try:
            target = _one_line(os.readlink(given))
        except OSError:
            target = "?"
        raise ReportOutError(
            label,
            f"is a symbolic link (to {target})",
            "a directory, not a link (give the link's target itself)",
        )
    try:
        out = given.resolve()
    except (OSError, RuntimeError) as exc:
        raise ReportOutError(label, f"cannot be resolved ({exc})", _EXPECTED) from None
    where = label if str(given) == str(out) else f"{label} ({_one_line(str(out))})"
    if out == Path(out.anchor):
        raise ReportOutError(where, "is the root of the file system", _EXPECTED)
    for place, path in (("working directory", _cwd()), ("home directory", _home())):
        if path is not None and path.is_relative_to(out):
            what = "is" if path == out else "contains"
            raise ReportOutError(
                where,
                f"{what} the {place}",
                f"a directory that does not contain the {place} "
                "(a report directory is replaced as a whole)",
            )
    try:
        mode = out.lstat().st_mode
    except FileNotFoundError:
        return out, frozenset()
    except OSError as exc:
        raise ReportOutError(
            label, f"cannot be examined ({exc.strerror or exc})", _EXPECTED
        ) from None
    if not stat.S_ISDIR(mode):
        kind = "a regular file" if stat.S_ISREG(mode) else "a special file"
        raise ReportOutError(label, f"is {kind}, not a directory", _EXPECTED)
    try:
        if not os.listdir(out):
            return out, frozenset()
        owned, source = _owned(out, label)
        if owned is None:
            raise ReportOutError(
                label, f"is not empty and not a symrv report (no {MARKER} marker)", _EXPECTED
            )
        foreign = _first_foreign(out, owned)
    except OSError as exc:
        raise ReportOutError(label, f"cannot be read ({exc.strerror or exc})", _EXPECTED) from None
    if foreign is not None:
        name = _one_line(foreign)
        raise ReportOutError(
            label,
            f"contains {name}, which is not a file of the previous report ({source})",
            f"only the report's own files (move {name} out of the directory)",
        )
    return out, owned


def _cwd() -> Path | None:
    try:
        return Path.cwd().resolve()
    except OSError:  # the working directory was removed
        return None


def _owned(directory: Path, label: str) -> tuple[frozenset[str] | None, str]:
    """The files a report directory owns and where the list comes from.

    Returns
    -------
    tuple of (frozenset of str or None, str)
        The report-relative paths (the marker and the index included), or None when
        the directory is no report; and a phrase naming the list's source.

    Raises
    ------
    ReportOutError
        A :data:`MARKER` that is not symrv's.
    """
    marker = directory / MARKER
    try:
        marker.lstat()
    except FileNotFoundError:
        pass
    else:
        try:
            files = _marker_files(marker)
        except ValueError as exc:
            raise ReportOutError(
                label, f"has a {MARKER} that is not a symrv report marker ({exc})", _EXPECTED
            ) from None
        return frozenset(files) | {MARKER}, f"not listed in its {MARKER}"
    index, errata = directory / "README.md", directory / "errata.md"
    if not (_is_regular(index) and _is_regular(errata)):
        return None, ""
    try:
        text = _read_limited(index).decode("utf-8", errors="replace")
    except ValueError:  # too large for an index
        return None, ""
    if text.splitlines()[:1] != [INDEX_HEADING]:
        return None, ""
    links = {link.split("#", 1)[0] for link in _LINK.findall(text)}
    files = {link for link in links if not _SCHEME.match(link) and _is_relative(link)}
    return frozenset(files | {"README.md", "errata.md"}), "not linked from its README.md"


def _is_regular(path: Path) -> bool:
    try:
        return stat.S_ISREG(path.lstat().st_mode)
    except OSError:
        return False


def _read_limited(path: Path) -> bytes:
    with open(path, "rb") as fh:
        data = fh.read(_MAX_MARKER_BYTES + 1)
    if len(data) > _MAX_MARKER_BYTES:
        raise ValueError(f"larger than {_MAX_MARKER_BYTES} bytes")
    return data


def _is_relative(rel: str) -> bool:
    """Whether ``rel`` is a clean report-relative POSIX path (no ``..``, not absolute)."""
    parts = rel.split("/")
    return bool(rel) and all(part not in ("", ".", "..") for part in parts) and "\0" not in rel


def _marker_text(files: Sequence[str]) -> str:
    doc = {"generator": _GENERATOR, "format": MARKER_FORMAT, "files": sorted(files)}
    return json.dumps(doc, indent=1, ensure_ascii=False) + "\n"


def _marker_files(marker: Path) -> list[str]:
    """The files a marker lists.

    Raises
    ------
    ValueError
        The marker is not a regular file or its content is not symrv's marker.
    """
    if not _is_regular(marker):
        raise ValueError("not a regular file")
    try:
        doc = json.loads(_read_limited(marker).decode("utf-8"))
    except OSError as exc:
        raise ValueError(f"cannot be read: {exc.strerror or exc}") from None
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise ValueError("not JSON") from None
    if not isinstance(doc, dict) or doc.get("generator") != _GENERATOR:
        raise ValueError(f'no "generator": "{_GENERATOR}"')
    version = doc.get("format")
    if version != MARKER_FORMAT or isinstance(version, bool):
        raise ValueError(f"format {_echo(version)}; this symrv writes format {MARKER_FORMAT}")
    files = doc.get("files")
    if not isinstance(files, list) or not all(
        isinstance(f, str) and _is_relative(f) for f in files
    ):
        raise ValueError('"files" is not a list of report-relative paths')
    return files


def _echo(value: object) -> str:
    """A short ``repr`` of a value read from a file, for one-line messages."""
    text = _one_line(repr(value))
    return text if len(text) <= 40 else text[:37] + "..."


def write_marker(root: Path) -> list[str]:
    """Write the marker :data:`MARKER` of the report in ``root``, listing its files.

    Parameters
    ----------
    root : pathlib.Path
        A finished report directory (the marker is written last).

    Returns
    -------
    list of str
        The report-relative POSIX paths of its files, sorted (the marker excluded).
    """
    files = _files_under(root)
    atomic_write_text(root / MARKER, _marker_text(files))
    return files


def _files_under(root: Path) -> list[str]:
    """Report-relative POSIX paths of the regular files under ``root`` (links not followed)."""
    files = []
    for dirpath, _dirnames, filenames in os.walk(root):
        for name in filenames:
            path = Path(dirpath, name)
            if _is_regular(path):
                files.append(path.relative_to(root).as_posix())
    return sorted(files)


def _first_foreign(root: Path, owned: frozenset[str]) -> str | None:
    """The first entry under ``root`` (sorted, depth first) that the report does not own.

    Owned are the regular files listed in ``owned`` and the directories leading to them;
    empty directories are ignored; links and special files are never owned.
    """

    def scan(directory: str, prefix: str) -> str | None:
        with os.scandir(directory) as it:
            entries = sorted(it, key=lambda e: e.name)
        for entry in entries:
            rel = prefix + entry.name
            if entry.is_dir(follow_symlinks=False):
                found = scan(entry.path, rel + "/")
                if found is not None:
                    return found
            elif not (rel in owned and entry.is_file(follow_symlinks=False)):
                return rel
        return None

    return scan(str(root), "")


def _remove_owned(root: Path, owned: frozenset[str]) -> bool:
    """Delete the files of ``root`` listed in ``owned``, then its empty directories.

    Links are never followed (a listed path under a linked directory is not deleted).

    Returns
    -------
    bool
        Whether ``root`` is gone (False: something not owned is left in it).
    """
    for dirpath, dirnames, filenames in os.walk(root, topdown=False):
        for name in filenames:
            path = Path(dirpath, name)
            if path.relative_to(root).as_posix() in owned and _is_regular(path):
                path.unlink(missing_ok=True)
        for name in dirnames:
            with contextlib.suppress(OSError):
                os.rmdir(Path(dirpath, name))  # only empty directories (links fail)
    with contextlib.suppress(OSError):
        os.rmdir(root)
    return not os.path.lexists(root)


def _sibling_patterns(out: Path) -> tuple[re.Pattern[str], re.Pattern[str]]:
    """Name patterns of the build and old-report siblings; group 1 is the PID."""
    name = re.escape(out.name)
    return (
        re.compile(rf"\.{name}\.build\.([0-9]+)\.[0-9a-f]{{8}}"),
        re.compile(rf"\.{name}\.old\.([0-9]+)\.[0-9a-f]{{8}}"),
    )


def new_sibling(out: Path, kind: str) -> Path:
    """A new directory ``.<name>.<kind>.<pid>.<8 hex digits>`` beside ``out``.

    Parameters
    ----------
    out : pathlib.Path
        The report directory (resolved).
    kind : str
        ``"build"`` (the report being built) or ``"old"`` (the previous report, moved
        aside by :func:`swap`).

    Returns
    -------
    pathlib.Path
        The new, empty directory.
    """
    for _ in range(100):
        path = out.with_name(f".{out.name}.{kind}.{os.getpid()}.{secrets.token_hex(4)}")
        try:
            path.mkdir()
        except FileExistsError:
            continue
        return path
    raise FileExistsError(f"cannot create a temporary directory beside {out}")


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists (a process of another user counts)."""
    if pid <= 0 or pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    except (OverflowError, OSError):
        return False
    return True


def remove_stale(out: Path) -> None:
    """Remove the siblings of ``out`` left by killed runs.

    Only directories owned by the current user whose names match the patterns of
    :func:`new_sibling` exactly and whose process is gone (or which are older than
    :data:`STALE_AGE`); a build directory as a whole, an old report by its own files.

    Parameters
    ----------
    out : pathlib.Path
        The report directory (resolved).
    """
    build, old = _sibling_patterns(out)
    uid = os.geteuid() if hasattr(os, "geteuid") else None
    try:
        with os.scandir(out.parent) as it:
            entries = list(it)
    except OSError:
        return
    now = time.time()
    for entry in entries:
        match_build, match_old = build.fullmatch(entry.name), old.fullmatch(entry.name)
        match = match_build or match_old
        if match is None:
            continue
        try:
            st = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if not stat.S_ISDIR(st.st_mode) or (uid is not None and st.st_uid != uid):
            continue
        if _alive(int(match[1])) and now - st.st_mtime < STALE_AGE:
            continue
        path = Path(entry.path)
        if match_build is not None:
            shutil.rmtree(path, ignore_errors=True)
            continue
        try:
            owned, _source = _owned(path, entry.name)
        except (ReportOutError, OSError, ValueError):
            owned = None
        _remove_owned(path, owned or frozenset())


def swap(new: Path, out: Path) -> None:
    """Replace ``out`` by ``new`` with two renames; remove the old report's own files.

    ``out`` (resolved) is checked again first: minutes may have passed since the build
    started. Should the old report hold anything else by then, it is kept, with a
    warning.

    Parameters
    ----------
    new : pathlib.Path
        The finished report (a sibling made by :func:`new_sibling`).
    out : pathlib.Path
        The report directory (resolved).

    Raises
    ------
    ReportOutError
        ``out`` may no longer be written.
    """
    _out, owned = _check_out(out)
    old = None
    if os.path.lexists(out):
        old = new_sibling(out, "old")
        os.replace(out, old)  # onto the empty directory just made
    try:
        os.replace(new, out)
    except BaseException:
        if old is not None:
            os.replace(old, out)
        raise
    if old is not None and not _remove_owned(old, owned):
        warnings.warn(
            f"{old}: kept: it holds files that are not the report's "
            f"(the first: {_first_foreign(old, owned)})",
            RuntimeWarning,
            stacklevel=3,
        )
