"""Regenerate ``reports/`` from scratch (the main job of ``make report``).

The report is built by derivation scripts, modules that each expose
``run(ctx: ReportContext)`` and add their files, comparisons and errata to the
context. The repository's scripts are in ``derivations/`` (one per topic, listed
in ``derivations/__init__.py``) and are run as ``python -m derivations`` from the
repository root, which is what ``symrv report`` does in a source checkout: they
belong to the repository, not to the installed package, which never imports
them (nor the oracles in ``tests/oracles/`` they show). :func:`build_report`
runs the modules it is given. The whole directory is built in a
temporary sibling and swapped into place at the end, so an interrupted run
leaves the previous ``reports/`` intact.

A report directory replaces only what is its own (:func:`build_report`): the
output directory must be absent, empty or a previous report, which every
report marks with the file :data:`MARKER` listing the report's files; the
working directory, its ancestors, the home directory and the file-system root
are never written. Anything else is refused, before any derivation runs, with
:class:`ReportOutError`.

Figures are registered with :meth:`ReportContext.add_figure`, which writes the
PNG and the plotted data (``data/<figure stem>.json``, see
:func:`symrv.plotting.figure_data`); the data file is what the rebuild test
compares, within stated tolerances, because PNG bytes depend on the machine.

Numbers in the text are printed at the precision that carries information:
:func:`residual` prints a round-off residual as a bound (``"< 1e-12"``),
:func:`significant` a physical value to the digits its accuracy supports.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import math
import os
import re
import secrets
import shutil
import stat
import sys
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from symrv import __version__
from symrv._lazy import lazy_import
from symrv.io import atomic_write_text

if TYPE_CHECKING:
    from symrv import plotting
else:
    plotting = lazy_import("symrv.plotting")

__all__ = [
    "INDEX_HEADING",
    "MARKER",
    "MARKER_FORMAT",
    "Erratum",
    "ReportContext",
    "ReportItem",
    "ReportOutError",
    "build_report",
    "check_out",
    "report_files",
    "residual",
    "significant",
]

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


@dataclass(frozen=True)
class ReportItem:
    """One file of the report.

    Attributes
    ----------
    path : str
        Path relative to the report directory.
    title : str
        One-line title for the index.
    group : str
        Index group (e.g. "seed 004").
    description : str
        What the file shows and how it compares with the paper.
    data : str
        Path of the figure's plotted data (``data/<stem>.json``), empty for other files.
    """

    path: str
    title: str
    group: str
    description: str = ""
    data: str = ""


@dataclass(frozen=True)
class Erratum:
    """A disagreement between a paper (or the reading aid) and the derivation.

    Attributes
    ----------
    key : str
        Stable identifier.
    source : str
        Paper and equation.
    printed : str
        What is printed (or reconstructed).
    derived : str
        What the derivation gives.
    evidence : str
        How the derivation (and integration) decides.
    """

    key: str
    source: str
    printed: str
    derived: str
    evidence: str


@dataclass
class ReportContext:
    """Collects what the derivation scripts write.

    Attributes
    ----------
    out : pathlib.Path
        Directory being written (a temporary directory during the build).
    items : list of ReportItem
        Files for the index.
    errata : list of Erratum
        Disagreements with the papers.
    """

    out: Path
    items: list[ReportItem] = field(default_factory=list)
    errata: list[Erratum] = field(default_factory=list)

    def write_text(
        self, relpath: str, text: str, *, title: str, group: str, description: str = ""
    ) -> Path:
        """Write a text file of the report atomically and index it."""
        path = atomic_write_text(self.out / relpath, text)
        self.items.append(ReportItem(relpath, title, group, description))
        return path

    def add_file(self, relpath: str, *, title: str, group: str, description: str = "") -> None:
        """Index a file the script wrote itself (not a figure: see :meth:`add_figure`)."""
        if Path(relpath).suffix.lower() in FIGURE_SUFFIXES:
            raise ValueError(
                f"report file {relpath} is a figure: register it with "
                "ReportContext.add_figure, which also writes its plotted data"
            )
        if not (self.out / relpath).is_file():
            raise FileNotFoundError(f"report file {relpath} was not written")
        self.items.append(ReportItem(relpath, title, group, description))

    def add_figure(
        self, fig: Any, relpath: str, *, title: str, group: str, description: str = ""
    ) -> Path:
        """Write a figure (PNG) and its plotted data atomically, and index both.

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            The figure.
        relpath : str
            PNG path relative to the report directory, e.g. ``"seed004_fig3.png"``.
        title, group, description : str
            Index entry (see :class:`ReportItem`).

        Returns
        -------
        pathlib.Path
            The written PNG; the data are in ``data/<stem>.json`` (:func:`data_path`).
        """
        data = data_path(relpath)
        path = plotting.save(fig, self.out / relpath, data=self.out / data)
        self.items.append(ReportItem(relpath, title, group, description, data))
        return path

    def add_erratum(self, erratum: Erratum) -> None:
        """Record a disagreement with a paper."""
        self.errata.append(erratum)


#: Suffixes of figure files; they are written through :meth:`ReportContext.add_figure`
#: (a PDF may be a document, e.g. derivations.pdf, and is indexed with ``add_file``).
FIGURE_SUFFIXES = (".png", ".svg")


def data_path(relpath: str) -> str:
    """Report-relative path of a figure's plotted data: ``data/<stem>.json``.

    Parameters
    ----------
    relpath : str
        The figure's path relative to the report directory.

    Returns
    -------
    str
        ``data/<stem>.json`` (POSIX separators).
    """
    return (Path("data") / Path(relpath).with_suffix(".json")).as_posix()


def significant(x: float, digits: int) -> str:
    """``x`` rounded to ``digits`` significant digits.

    Plain decimals for ``1e-3 <= |x| < 1e6`` (trailing zeros kept to ``digits``
    digits, so the printed precision is visible), scientific notation otherwise
    (error sizes such as ``6e-05`` read better so); never ``-0``.

    Parameters
    ----------
    x : float
        The value.
    digits : int
        Significant digits (at least 1): the digits the value's accuracy supports.

    Returns
    -------
    str
        The formatted value; ``"nan"``, ``"inf"`` or ``"-inf"`` if not finite.

    Examples
    --------
    >>> significant(1798.1234, 3), significant(0.00123456, 2), significant(-2.5e-7, 2)
    ('1800', '0.0012', '-2.5e-07')
    """
    if digits < 1:
        raise ValueError(f"significant.digits = {digits}: expected at least 1")
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    if x == 0.0:
        return "0" if digits == 1 else "0." + "0" * (digits - 1)
    rounded = float(f"{x:.{digits - 1}e}")
    exponent = math.floor(math.log10(abs(rounded)))
    if not -3 <= exponent < 6:
        return f"{rounded:.{digits - 1}e}"
    decimals = max(digits - 1 - exponent, 0)
    text = f"{rounded:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def residual(x: float, bound: float = 1e-12, digits: int = 2) -> str:
    """A round-off residual printed as a bound: ``"< bound"`` when ``|x| < bound``.

    Residuals below the bound (differences of identical quantities computed two
    ways, conservation errors at round-off level) differ between machines, BLAS
    kernels and thread counts; only the bound carries information. The caller
    states next to the call why the bound holds (e.g. ``1e4 × machine epsilon ×
    the condition scale``). Above the bound the value is a finding and is printed
    with ``digits`` significant digits.

    Parameters
    ----------
    x : float
        The residual (its magnitude is used for the comparison).
    bound : float, optional
        Round-off bound, default ``1e-12``.
    digits : int, optional
        Significant digits of a value above the bound, default 2.

    Returns
    -------
    str
        ``"< 1e-12"`` (the bound as written, e.g. ``"< 3e-04"``), or
        :func:`significant` ``(x, digits)``.

    Examples
    --------
    >>> residual(3.6e-14), residual(2.5e-14, 1e-10), residual(0.0123)
    ('< 1e-12', '< 1e-10', '0.012')
    """
    if not bound > 0:
        raise ValueError(f"residual.bound = {bound}: expected a positive bound")
    if math.isfinite(float(x)) and abs(float(x)) < bound:
        return f"< {_shortest(bound)}"
    return significant(x, digits)


def _shortest(x: float) -> str:
    """The shortest :func:`significant` text that reads back as ``x`` exactly."""
    for digits in range(1, 18):
        text = significant(x, digits)
        if float(text) == x:
            return text
    return repr(x)


def _errata_markdown(errata: Sequence[Erratum]) -> str:
    lines = [
        "# Errata: where the papers and the derivation disagree",
        "",
        "Each entry is produced by the derivation scripts at report time: the",
        "evidence is recomputed on every run. The derivation from the symbolic",
        "6-DOF model (checked against numerical integration) decides.",
        "",
    ]
    for e in sorted(errata, key=lambda x: x.key):
        lines += [
            f"## {e.key}: {e.source}",
            "",
            f"- **Printed:** {e.printed}",
            f"- **Derived:** {e.derived}",
            f"- **Evidence:** {e.evidence}",
            "",
        ]
    if not errata:
        lines.append("No disagreements recorded.")
    return "\n".join(lines) + "\n"


def _index_markdown(items: Sequence[ReportItem], elapsed: float) -> str:
    groups: dict[str, list[ReportItem]] = {}
    for item in items:
        groups.setdefault(item.group, []).append(item)
    lines = [
        INDEX_HEADING,
        "",
        "Generated by `symrv report` (`make report`); do not edit by hand.",
        "",
        f"symrv {__version__}",
        "",
    ]
    for group in sorted(groups):
        lines += [f"## {group}", ""]
        for item in groups[group]:
            desc = f" — {item.description}" if item.description else ""
            data = f" ([plotted data]({item.data}))" if item.data else ""
            lines.append(f"- [{item.title}]({item.path}){data}{desc}")
        lines.append("")
    lines += ["## Errata", "", "- [Disagreements with the papers](errata.md)", ""]
    del elapsed  # timing goes to the console, not into the deterministic index
    return "\n".join(lines)


def build_report(out: Path, modules: Sequence[str], *, progress: bool = True) -> list[Path]:
    """Regenerate the report directory from scratch.

    The report is built in a temporary sibling, ``.<name>.build.<pid>.<8 hex digits>``,
    and swapped in by two renames at the end (an interrupted or killed run leaves the
    previous report intact); the previous report, renamed to
    ``.<name>.old.<pid>.<8 hex digits>``, is then removed. Every report carries the
    marker :data:`MARKER`, written last, which lists its files.

    Which ``out`` is written, checked before any derivation runs and again just before
    the swap:

    - absent (its parent directories are created), or an empty directory;
    - a previous report: a directory with a valid :data:`MARKER` (a regular file whose
      content is symrv's marker, not merely a file of that name), or a report written
      before the marker existed: no marker, a ``README.md`` whose first line is
      :data:`INDEX_HEADING` and an ``errata.md`` (its files are ``README.md`` and the
      files its index links to). Such a directory may hold only the report's own files
      (empty directories aside): a file the marker does not list (or the old index does
      not link to), a symbolic link or a special file is someone else's, and the build
      is refused naming the first one in sorted order; it is never deleted or moved.

    Refused with :class:`ReportOutError`: anything else, i.e. a non-empty directory
    that is not a report, a fake or unreadable marker, a file or other non-directory,
    a symbolic link (even to a report: give the link's target itself), the file-system
    root, the home directory and its ancestors, and the working directory and its
    ancestors (``--out .``). Removing the previous report deletes only the files it
    owns and then its empty directories; should anything else have appeared in it
    meanwhile, the renamed directory is kept with a warning.

    At the start, temporary siblings left by killed runs are removed: only
    directories owned by the current user whose names match the two patterns above
    exactly and whose process is gone (or which are older than :data:`STALE_AGE`). A
    build directory is removed as a whole, an old report by the rule above (its own
    files only). Siblings named otherwise, e.g. ``.reports.backup`` or those of symrv
    versions before the marker (``.reports.<8 characters>``), are never touched.

    Parameters
    ----------
    out : pathlib.Path
        Report directory: absent, empty or a previous report (see above).
    modules : sequence of str
        Derivation modules to run, in order, each importable as it stands (the
        repository's are ``derivations.DERIVATIONS``, importable from the repository
        root).
    progress : bool, optional
        Print one line per derivation script to standard error.

    Returns
    -------
    list of pathlib.Path
        The files of the new report, the marker included.

    Raises
    ------
    ReportOutError
        ``out`` is not a directory the report may write (one line: the path, what was
        found, what is expected).

    Examples
    --------
    A one-module report (``stub_report`` is any importable module with a ``run``):

    >>> import sys, tempfile, types
    >>> stub = types.ModuleType("stub_report")
    >>> stub.run = lambda ctx: ctx.write_text("a.md", "# a", title="A", group="demo")
    >>> sys.modules["stub_report"] = stub
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     files = build_report(Path(tmp) / "reports", ["stub_report"], progress=False)
    ...     [p.name for p in files]
    ['.symrv-report', 'README.md', 'a.md', 'errata.md']
    >>> del sys.modules["stub_report"]
    """
    out, _owned = _check_out(Path(out))
    out.parent.mkdir(parents=True, exist_ok=True)
    _remove_stale(out)
    tmp = _new_sibling(out, "build")
    start = time.perf_counter()
    try:
        ctx = ReportContext(out=tmp)
        for k, name in enumerate(modules, 1):
            t0 = time.perf_counter()
            importlib.import_module(name).run(ctx)
            if progress:
                print(
                    f"[{k}/{len(modules)}] {name} ({time.perf_counter() - t0:.1f} s)",
                    file=sys.stderr,
                )
        atomic_write_text(tmp / "errata.md", _errata_markdown(ctx.errata))
        atomic_write_text(
            tmp / "README.md", _index_markdown(ctx.items, time.perf_counter() - start)
        )
        files = _files_under(tmp)
        atomic_write_text(tmp / MARKER, _marker_text(files))
        _swap(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return sorted(out / rel for rel in [*files, MARKER])  # the marker's list: no second walk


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


def _new_sibling(out: Path, kind: str) -> Path:
    """A new directory ``.<name>.<kind>.<pid>.<8 hex digits>`` beside ``out``."""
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


def _remove_stale(out: Path) -> None:
    """Remove the siblings of ``out`` left by killed runs (see :func:`build_report`)."""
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


def _swap(new: Path, out: Path) -> None:
    """Replace ``out`` by ``new`` with two renames; remove the old report's own files.

    ``out`` (resolved) is checked again first: minutes may have passed since the build
    started.
    """
    _out, owned = _check_out(out)
    old = None
    if os.path.lexists(out):
        old = _new_sibling(out, "old")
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
