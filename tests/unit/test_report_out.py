"""`symrv report --out`: a report writes only an absent, empty or its own directory.

The derivations are replaced by a tiny fake module (written into ``tmp_path`` and
put on ``sys.path``) that records every call in ``calls.log`` beside itself, so
"refused before any derivation ran" is checked, and each build takes milliseconds.
"""

from __future__ import annotations

import itertools
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from symrv.cli import main, project
from symrv.report import (
    INDEX_HEADING,
    MARKER,
    MARKER_FORMAT,
    ReportOutError,
    build_report,
    report_files,
)
from symrv.report.directory import STALE_AGE

ROOT = Path(__file__).resolve().parents[2]

FAKE = '''"""A fake derivation for the tests of the report's output directory."""

import os
import time
from pathlib import Path

CALLS = Path(__file__).with_name("calls.log")


def run(ctx):
    with open(CALLS, "a", encoding="utf-8") as fh:
        fh.write(f"{os.getpid()}\\n")
    ctx.write_text("{name}.md", "{name} report\\n", title="{name}", group="fake")
    ctx.write_text("data/{name}.json", "{{}}\\n", title="{name} data", group="fake")
    drop = os.environ.get("SYMRV_FAKE_DROP")
    if drop:  # a user's file appears in the report directory during the build
        Path(drop).write_text("dropped meanwhile\\n", encoding="utf-8")
    delay = os.environ.get("SYMRV_FAKE_SLEEP")
    if delay:
        Path(os.environ["SYMRV_FAKE_STARTED"]).write_text("started", encoding="utf-8")
        time.sleep(float(delay))
'''

_COUNTER = itertools.count()


class Fake:
    """A fake derivation module: its name, and how often it ran."""

    def __init__(self, directory: Path, stem: str) -> None:
        self.name = f"fake_derivation_{os.getpid()}_{next(_COUNTER)}_{stem}"
        self.stem = stem
        self.directory = directory
        (directory / f"{self.name}.py").write_text(FAKE.replace("{name}", stem), "utf-8")

    @property
    def calls(self) -> int:
        log = self.directory / "calls.log"
        return len(log.read_text(encoding="utf-8").splitlines()) if log.exists() else 0

    def build(self, out: Path) -> list[Path]:
        return build_report(out, [self.name], progress=False)


@pytest.fixture
def fakes(tmp_path, monkeypatch):
    """Make fake derivation modules: ``fakes("stem")``; each writes ``stem.md``."""
    directory = tmp_path / "mods"
    directory.mkdir()
    monkeypatch.syspath_prepend(str(directory))
    made: list[Fake] = []

    def make(stem: str = "fake") -> Fake:
        made.append(Fake(directory, stem))
        return made[-1]

    yield make
    for fake in made:
        sys.modules.pop(fake.name, None)


@pytest.fixture
def work(tmp_path):
    """The directory the reports go into (kept apart from the fake modules)."""
    path = tmp_path / "work"
    path.mkdir()
    return path


def _tree(root: Path) -> dict[str, str]:
    """Every file under ``root`` (links not followed) with its content."""
    out = {}
    for path in sorted(root.rglob("*")):
        if path.is_symlink():
            out[path.relative_to(root).as_posix()] = f"-> {os.readlink(path)}"
        elif path.is_file():
            out[path.relative_to(root).as_posix()] = path.read_text(encoding="utf-8")
    return out


def _marker(out: Path) -> dict:
    return json.loads((out / MARKER).read_text(encoding="utf-8"))


def _files_of(stem: str) -> list[str]:
    return sorted(["README.md", "errata.md", f"{stem}.md", f"data/{stem}.json"])


def _build_refused(fake: Fake, out: Path, *fragments: str) -> None:
    """Building into ``out`` raises ReportOutError with one line holding every fragment."""
    with pytest.raises(ReportOutError) as exc:
        fake.build(out)
    message = str(exc.value)
    assert "\n" not in message
    assert "; expected " in message
    for fragment in fragments:
        assert fragment in message, message


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", ""])
    proc.wait()
    return proc.pid


def test_an_absent_directory_is_built_with_the_marker(work, fakes):
    fake = fakes()
    out = work / "new" / "reports"
    written = fake.build(out)
    assert fake.calls == 1
    assert _marker(out) == {
        "generator": "symrv report",
        "format": MARKER_FORMAT,
        "files": _files_of("fake"),
    }
    assert written == sorted(out / f for f in [*_files_of("fake"), MARKER])
    assert (out / "README.md").read_text(encoding="utf-8").splitlines()[0] == INDEX_HEADING
    assert sorted(p.name for p in out.parent.iterdir()) == ["reports"]  # no temporary left


def test_an_empty_directory_is_built(work, fakes):
    fake = fakes()
    out = work / "reports"
    out.mkdir()
    fake.build(out)
    assert _marker(out)["files"] == _files_of("fake")
    assert sorted(p.name for p in work.iterdir()) == ["reports"]


def test_a_users_directory_is_refused_before_any_derivation(work, fakes):
    fake = fakes()
    out = work / "reports"
    out.mkdir()
    (out / "thesis.tex").write_text("my thesis\n", encoding="utf-8")
    _build_refused(
        fake, out, str(out), "is not empty and not a symrv report (no .symrv-report marker)"
    )
    assert fake.calls == 0
    assert _tree(out) == {"thesis.tex": "my thesis\n"}
    assert sorted(p.name for p in work.iterdir()) == ["reports"]


def test_out_dot_on_the_command_line_exits_2_with_one_line(work, fakes, monkeypatch, capsys):
    fake = fakes()
    (work / "notes.txt").write_text("mine\n", encoding="utf-8")
    monkeypatch.chdir(work)
    status = main(["report", "--out", "."])
    err = capsys.readouterr().err
    assert status == 2
    assert err.count("\n") == 1, err
    assert err.startswith("symrv report: error: . (")
    assert "is the working directory" in err
    assert fake.calls == 0
    assert _tree(work) == {"notes.txt": "mine\n"}


def test_report_outside_a_source_checkout_exits_2_with_one_line(work, monkeypatch, capsys):
    """An installed symrv has no derivation scripts: `symrv report` says so, writes nothing."""
    monkeypatch.setattr(project, "_CHECKOUT_MARKS", ("derivations/no-such-mark",))
    status = main(["report", "--out", str(work / "reports")])
    err = capsys.readouterr().err
    assert status == 2
    assert err.count("\n") == 1, err
    assert err.startswith("symrv report: error: the report is built by the derivation scripts")
    assert "no derivations/no-such-mark next to the symrv package" in err
    assert list(work.iterdir()) == []


FAKE_CHECKOUT_MAIN = """
import sys
from pathlib import Path

from symrv.report import build_report

out = Path(sys.argv[sys.argv.index("--out") + 1])
if out.name == "refused":
    print("symrv report: error: refused by the build", file=sys.stderr)
    sys.exit(2)
build_report(out, ["derivations.fake_topic"], progress=False)
"""


@pytest.fixture
def checkout(tmp_path, monkeypatch):
    """A source checkout whose derivation scripts are one fake topic."""
    root = tmp_path / "checkout"
    (root / "derivations").mkdir(parents=True)
    (root / "pyproject.toml").write_text("", encoding="utf-8")
    (root / "derivations" / "__init__.py").write_text("", encoding="utf-8")
    (root / "derivations" / "__main__.py").write_text(FAKE_CHECKOUT_MAIN, encoding="utf-8")
    (root / "derivations" / "fake_topic.py").write_text(
        FAKE.replace("{name}", "topic"), encoding="utf-8"
    )
    monkeypatch.setattr(project, "_checkout", lambda: root)
    return root


def test_symrv_report_runs_the_checkouts_derivations_in_a_process_of_their_own(
    work, checkout, monkeypatch, capsys
):
    monkeypatch.chdir(work)
    status = main(["report", "--out", "reports"])
    assert status == 0
    assert capsys.readouterr().out == "wrote 5 files to reports\n"
    assert _marker(work / "reports")["files"] == _files_of("topic")
    assert "derivations.fake_topic" not in sys.modules  # run in the build's process only
    status = main(["report", "--out", "reports", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert status == 0 and doc["out"] == "reports"
    assert doc["files"] == [str(p) for p in report_files(work / "reports")]


def test_symrv_report_passes_on_the_status_of_a_failed_build(work, checkout, capfd):
    status = main(["report", "--out", str(work / "refused")])
    assert status == 2
    assert capfd.readouterr().err == "symrv report: error: refused by the build\n"  # the build's


def test_the_files_of_a_report_are_read_from_its_marker(work, fakes):
    fake = fakes()
    out = work / "reports"
    written = fake.build(out)
    assert report_files(out) == written


def test_the_working_directory_is_refused_even_when_it_is_a_report(work, fakes, monkeypatch):
    fake = fakes()
    out = work / "reports"
    fake.build(out)
    before = _tree(out)
    monkeypatch.chdir(out)
    _build_refused(fake, Path("."), "is the working directory")
    assert fake.calls == 1
    assert _tree(out) == before


def test_an_ancestor_of_the_working_directory_is_refused(work, fakes, monkeypatch):
    fake = fakes()
    out = work / "reports"
    fake.build(out)
    (out / "data" / "deeper").mkdir()  # an empty directory: no foreign file
    monkeypatch.chdir(out / "data" / "deeper")
    before = _tree(out)
    for given in (out, Path(".."), Path("../..")):
        _build_refused(fake, given, "contains the working directory")
    assert fake.calls == 1
    assert _tree(out) == before


def test_the_home_directory_its_ancestors_and_the_root_are_refused(work, fakes, monkeypatch):
    fake = fakes()
    home = work / "home"
    home.mkdir()  # empty: only the rule refuses it
    monkeypatch.setenv("HOME", str(home))
    _build_refused(fake, home, str(home), "is the home directory")
    _build_refused(fake, work, "contains the home directory")
    _build_refused(fake, Path("/"), "is the root of the file system")
    assert fake.calls == 0
    assert sorted(p.name for p in work.iterdir()) == ["home"]


def test_a_file_is_refused(work, fakes):
    fake = fakes()
    out = work / "reports"
    out.write_text("not a directory\n", encoding="utf-8")
    _build_refused(fake, out, str(out), "is a regular file, not a directory")
    assert fake.calls == 0
    assert out.read_text(encoding="utf-8") == "not a directory\n"
    assert sorted(p.name for p in work.iterdir()) == ["reports"]


def test_a_symbolic_link_is_refused_even_to_a_report(work, fakes):
    fake = fakes()
    target = work / "real"
    fake.build(target)
    before = _tree(target)
    link = work / "reports"
    link.symlink_to(target)
    _build_refused(fake, link, str(link), f"is a symbolic link (to {target})")
    assert fake.calls == 1
    assert link.is_symlink() and _tree(target) == before


def test_a_previous_report_is_replaced(work, fakes):
    first, second = fakes("first"), fakes("second")
    out = work / "reports"
    first.build(out)
    second.build(out)
    assert sorted(_tree(out)) == sorted([*_files_of("second"), MARKER])
    assert _marker(out)["files"] == _files_of("second")
    assert (out / "second.md").read_text(encoding="utf-8") == "second report\n"
    assert sorted(p.name for p in work.iterdir()) == ["reports"]


@pytest.mark.parametrize(
    ("foreign", "named"),
    [("notes.txt", "notes.txt"), ("data/mine.csv", "data/mine.csv"), ("link", "fake.md")],
)
def test_a_foreign_file_in_a_previous_report_is_refused(work, fakes, foreign, named):
    """A file the marker does not list, or a link where a report file was, is the user's:
    the rebuild is refused naming it, and nothing is deleted."""
    fake = fakes()
    out = work / "reports"
    fake.build(out)
    if foreign == "link":  # the user put a link to their own file in place of fake.md
        mine = work / "mine.md"
        mine.write_text("mine\n", encoding="utf-8")
        (out / "fake.md").unlink()
        (out / "fake.md").symlink_to(mine)
    else:
        (out / foreign).write_text("mine\n", encoding="utf-8")
    before = _tree(out)
    _build_refused(
        fake,
        out,
        str(out),
        f"contains {named}, which is not a file of the previous report",
        f"not listed in its {MARKER}",
        f"move {named} out",
    )
    assert fake.calls == 1
    assert _tree(out) == before
    assert sorted(p.name for p in work.iterdir()) == sorted(
        ["reports", *(["mine.md"] if foreign == "link" else [])]
    )


def test_a_foreign_file_appearing_during_the_build_is_refused_at_the_swap(work, fakes, monkeypatch):
    fake = fakes()
    out = work / "reports"
    fake.build(out)
    monkeypatch.setenv("SYMRV_FAKE_DROP", str(out / "notes.txt"))
    _build_refused(fake, out, "contains notes.txt")
    assert fake.calls == 2
    assert (out / "notes.txt").read_text(encoding="utf-8") == "dropped meanwhile\n"
    assert _marker(out)["files"] == _files_of("fake")
    assert sorted(p.name for p in work.iterdir()) == ["reports"]  # the build was removed


@pytest.mark.parametrize(
    "content",
    [
        "",
        "symrv report\n",
        '{"generator": "someone else", "format": 1, "files": []}',
        '{"generator": "symrv report", "format": 2, "files": []}',
        '{"generator": "symrv report", "format": true, "files": []}',
        '{"generator": "symrv report", "format": 1, "files": ["../thesis.tex"]}',
        '{"generator": "symrv report", "format": 1}',
        "directory",
        "link",
    ],
)
def test_a_fake_marker_is_refused(work, fakes, content):
    fake = fakes()
    out = work / "reports"
    out.mkdir()
    (out / "thesis.tex").write_text("my thesis\n", encoding="utf-8")
    if content == "directory":
        (out / MARKER).mkdir()
    elif content == "link":  # a link to a genuine marker elsewhere
        fake.build(work / "other")
        (out / MARKER).symlink_to(work / "other" / MARKER)
    else:
        (out / MARKER).write_text(content, encoding="utf-8")
    before = _tree(out)
    calls = fake.calls
    _build_refused(fake, out, str(out), f"has a {MARKER} that is not a symrv report marker")
    assert fake.calls == calls
    assert _tree(out) == before


def _legacy(out: Path, links: list[str]) -> None:
    """A report as written before the marker: README.md (the index) and errata.md."""
    out.mkdir()
    lines = [INDEX_HEADING, "", *(f"- [{link}]({link})" for link in links), ""]
    (out / "README.md").write_text("\n".join(lines), encoding="utf-8")
    (out / "errata.md").write_text("# Errata\n", encoding="utf-8")
    for link in links:
        (out / link).parent.mkdir(parents=True, exist_ok=True)
        (out / link).write_text("old\n", encoding="utf-8")


def test_a_report_without_marker_is_replaced_if_its_index_links_every_file(work, fakes):
    fake = fakes()
    out = work / "reports"
    _legacy(out, ["seed004_table1.md", "data/seed004_fig3.json", "seed004_fig3.png"])
    fake.build(out)
    assert sorted(_tree(out)) == sorted([*_files_of("fake"), MARKER])
    assert sorted(p.name for p in work.iterdir()) == ["reports"]


@pytest.mark.parametrize("case", ["unlinked file", "no errata", "other heading"])
def test_a_report_without_marker_is_refused_otherwise(work, fakes, case):
    fake = fakes()
    out = work / "reports"
    _legacy(out, ["seed004_table1.md"])
    if case == "unlinked file":
        (out / "notes.txt").write_text("mine\n", encoding="utf-8")
        expected = "contains notes.txt, which is not a file of the previous report (not linked"
    elif case == "no errata":
        (out / "errata.md").unlink()
        expected = "not a symrv report (no .symrv-report marker)"
    else:
        (out / "README.md").write_text("# My notes\n- [x](seed004_table1.md)\n", "utf-8")
        expected = "not a symrv report (no .symrv-report marker)"
    before = _tree(out)
    _build_refused(fake, out, expected)
    assert fake.calls == 0
    assert _tree(out) == before


def test_the_repositorys_committed_report_is_accepted(work, fakes):
    """The first run on the committed ``reports/`` (no marker yet) must replace it."""
    if not (ROOT / "reports" / "README.md").is_file():
        pytest.skip("no reports/ beside the package")
    fake = fakes()
    out = work / "reports"
    shutil.copytree(ROOT / "reports", out, symlinks=True)
    fake.build(out)
    assert sorted(_tree(out)) == sorted([*_files_of("fake"), MARKER])


def _stale_sibling(path: Path, *, marked: list[str] | None = None) -> Path:
    path.mkdir()
    if marked is None:
        (path / "partial.md").write_text("half a report\n", encoding="utf-8")
    else:
        for rel in marked:
            (path / rel).parent.mkdir(parents=True, exist_ok=True)
            (path / rel).write_text("old\n", encoding="utf-8")
        doc = {"generator": "symrv report", "format": MARKER_FORMAT, "files": marked}
        (path / MARKER).write_text(json.dumps(doc), encoding="utf-8")
    return path


@pytest.fixture
def live_pid():
    proc = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    yield proc.pid
    proc.kill()
    proc.wait()


def test_stale_siblings_of_killed_runs_are_removed_and_nothing_else(work, fakes, live_pid):
    fake = fakes()
    dead = _dead_pid()
    removed = [
        _stale_sibling(work / f".reports.build.{dead}.0123abcd"),
        _stale_sibling(work / f".reports.old.{dead}.89abcdef", marked=["a.md", "data/a.json"]),
        _stale_sibling(work / f".reports.build.{live_pid}.00ff00ff"),  # alive but too old
    ]
    day_ago = time.time() - STALE_AGE - 3600
    os.utime(removed[-1], (day_ago, day_ago))
    kept = [
        _stale_sibling(work / ".reports.backup"),
        _stale_sibling(work / f".reports.build.{live_pid}.0123abcd"),  # a running build
        _stale_sibling(work / f".reports.build.{dead}"),  # not the exact pattern
        _stale_sibling(work / f".reports.build.{dead}.0123ABCD"),
        _stale_sibling(work / f".reports.old.{dead}"),
        _stale_sibling(work / ".reports.a1b2c3d4"),  # symrv before the marker, or a user's
        _stale_sibling(work / f".other.build.{dead}.0123abcd"),  # another report's
        _stale_sibling(work / f"reports.build.{dead}.0123abcd"),
    ]
    not_dirs = [work / f".reports.build.{dead}.aaaaaaaa", work / f".reports.old.{dead}.bbbbbbbb"]
    not_dirs[0].write_text("a file\n", encoding="utf-8")
    not_dirs[1].symlink_to(kept[0])
    # an old report holding a file of the user's: its own files go, the user's stays
    mixed = _stale_sibling(work / f".reports.old.{dead}.fedcba98", marked=["a.md"])
    (mixed / "data").mkdir()
    (mixed / "data" / "mine.txt").write_text("mine\n", encoding="utf-8")
    trees = {p: _tree(p) for p in kept}

    fake.build(work / "reports")

    for path in removed:
        assert not os.path.lexists(path), path
    for path in kept:
        assert _tree(path) == trees[path], path
    assert not_dirs[0].read_text(encoding="utf-8") == "a file\n"
    assert not_dirs[1].is_symlink()
    assert _tree(mixed) == {"data/mine.txt": "mine\n"}
    assert _marker(work / "reports")["files"] == _files_of("fake")


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() != 0, reason="needs root")
def test_a_stale_sibling_of_another_user_is_kept(work, fakes):
    fake = fakes()
    dead = _dead_pid()
    other = _stale_sibling(work / f".reports.build.{dead}.0123abcd")
    os.chown(other, 65534, 65534)
    mine = _stale_sibling(work / f".reports.build.{dead}.4567cdef")
    fake.build(work / "reports")
    assert _tree(other) == {"partial.md": "half a report\n"}
    assert not os.path.lexists(mine)


KILLED_BUILD = """
import sys
from pathlib import Path

sys.path.insert(0, sys.argv[1])
from symrv.report import build_report

build_report(Path(sys.argv[3]), [sys.argv[2]], progress=False)
"""


def test_a_killed_build_leaves_the_previous_report_and_the_next_run_cleans_up(work, fakes):
    first, second = fakes("first"), fakes("second")
    out = work / "reports"
    first.build(out)
    before = _tree(out)
    started = work.parent / "started"
    env = {**os.environ, "SYMRV_FAKE_SLEEP": "120", "SYMRV_FAKE_STARTED": str(started)}
    proc = subprocess.Popen(
        [sys.executable, "-c", KILLED_BUILD, str(second.directory), second.name, str(out)],
        env=env,
        cwd=work.parent,
    )
    try:
        deadline = time.monotonic() + 60
        while not started.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        assert started.exists(), "the build did not start"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    leftovers = sorted(p.name for p in work.iterdir() if p.name != "reports")
    assert len(leftovers) == 1 and leftovers[0].startswith(f".reports.build.{proc.pid}.")
    assert _tree(out) == before  # the previous report intact

    second.build(out)
    assert sorted(p.name for p in work.iterdir()) == ["reports"]
    assert _marker(out)["files"] == _files_of("second")
