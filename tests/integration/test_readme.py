"""The README's and the user guide's Python examples run and print what the documents show.

Each ```python block is followed by a ```text block with its printed output.
The test runs the block and compares: words exactly, numbers to a relative
1e-6 (see ``RTOL``) or one unit of the last digit shown.
``pytest tests/integration/test_readme.py --update-golden`` rewrites the output
blocks from a fresh run.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from symrv import plotting
from symrv.cli import main
from symrv.plotting import figure_data
from symrv.report.context import data_path
from tests.oracles.printed import compare_printed, last_digit_unit

ROOT = Path(__file__).resolve().parents[2]
DOCS = (ROOT / "README.md", ROOT / "docs" / "guide.md")
_BLOCK = re.compile(r"```python\n(?P<code>.*?)```\n(?:\n?```text\n(?P<out>.*?)```\n)?", re.S)

#: The examples print closed forms (round-off 1e-15) and integrations at the simulator's
#: default tolerances (rtol 1e-8): last digits differ between machines by far less than
#: 1e-6 relative, while any change of the physics or of a default moves them by more.
RTOL = 1e-6
#: Values printed near zero (e.g. a cancelling imaginary part), rad or 1/s.
ATOL = 1e-9


def _blocks():
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        for k, m in enumerate(_BLOCK.finditer(text)):
            yield doc.relative_to(ROOT).as_posix(), k, m["code"], m["out"]


BLOCKS = list(_blocks())


def test_docs_have_python_examples():
    for doc in DOCS:
        name = doc.relative_to(ROOT).as_posix()
        assert sum(1 for d, _k, _c, _o in BLOCKS if d == name) >= 2


def _run(code: str, where: str, tmp_path: Path, monkeypatch) -> str:
    monkeypatch.chdir(tmp_path)
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        exec(compile(code, where, "exec"), {})
    return buffer.getvalue()


@pytest.mark.parametrize(
    ("doc", "index", "code", "shown"), BLOCKS, ids=[f"{d}[{k}]" for d, k, _, _ in BLOCKS]
)
def test_example_prints_what_the_document_shows(
    doc, index, code, shown, tmp_path, monkeypatch, request
):
    printed = _run(code, f"{doc}[python block {index}]", tmp_path, monkeypatch)
    assert printed.strip(), "every example prints something"
    if request.config.getoption("--update-golden"):
        _update(ROOT / doc, index, printed)
        return
    assert shown is not None, f"{doc} block {index} has no ```text output block after it"
    problems = compare_printed(printed, shown, rtol=RTOL, atol=ATOL)
    assert not problems, "\n".join([f"{doc} block {index}:", *problems, "printed:", printed])


def _update(path: Path, index: int, printed: str) -> None:
    text = path.read_text(encoding="utf-8")
    m = list(_BLOCK.finditer(text))[index]
    new = f"```python\n{m['code']}```\n\n```text\n{printed.rstrip()}\n```\n"
    path.write_text(text[: m.start()] + new + text[m.end() :], encoding="utf-8")


#: A shell example with its output: one ``.venv/bin/symrv`` command per line.
_SHELL = re.compile(r"```sh\n(?P<code>(?:(?!```).)*)```\n\n```text\n(?P<out>.*?)```\n", re.S)
SHELL_BLOCKS = [
    (doc.relative_to(ROOT).as_posix(), m["code"], m["out"])
    for doc in DOCS
    for m in _SHELL.finditer(doc.read_text(encoding="utf-8"))
]


def test_the_readme_shows_a_command_with_its_output():
    assert any(d == "README.md" for d, _c, _o in SHELL_BLOCKS)


@pytest.mark.parametrize(("doc", "code", "shown"), SHELL_BLOCKS)
def test_shell_example_prints_what_the_document_shows(doc, code, shown, tmp_path):
    """The command runs as a user types it (in an empty directory) and prints what is shown;
    a figure it writes is in the format of its suffix."""
    printed = []
    for line in code.strip().splitlines():
        argv = shlex.split(line)
        assert argv[0] == ".venv/bin/symrv", line
        run = subprocess.run(
            [sys.executable, "-m", "symrv.cli", *argv[1:]],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            check=False,
        )
        assert run.returncode == 0, run.stderr
        printed.append(run.stdout)
    problems = compare_printed("".join(printed), shown, rtol=RTOL, atol=ATOL)
    assert not problems, "\n".join([f"{doc}: {code}", *problems, "printed:", *printed])
    magic = {".png": b"\x89PNG\r\n\x1a\n", ".pdf": b"%PDF-", ".svg": b"<?xml"}
    for figure in tmp_path.iterdir():
        if figure.suffix in magic:
            assert figure.read_bytes().startswith(magic[figure.suffix]), figure.name


def test_the_comparison_catches_a_changed_number_or_word():
    shown = "termination: altitude t = 12.3456 s, peak 0.174533 rad, 7.77231e-06"
    assert compare_printed(shown, shown, rtol=RTOL) == []
    assert compare_printed(shown.replace("12.3456", "12.3457"), shown, rtol=RTOL) == []
    assert compare_printed(shown.replace("12.3456", "12.3458"), shown, rtol=RTOL)
    assert compare_printed(shown.replace("12.3456", "12.3466"), shown, rtol=RTOL)
    assert compare_printed(shown.replace("e-06", "e-05"), shown, rtol=RTOL)
    assert last_digit_unit("0.00308") == pytest.approx(1e-5)
    assert last_digit_unit("7.77231e-06") == pytest.approx(1e-11)
    assert compare_printed(shown.replace("altitude", "divergence"), shown, rtol=RTOL)
    assert compare_printed(shown + " 1.0", shown, rtol=RTOL)


def _boundaries(axes: dict) -> list[np.ndarray]:
    """The traced boundary curves of a map's plotted data (the first is labelled, the rest not)."""
    lines = axes["lines"]
    start = next(i for i, line in enumerate(lines) if line["label"] == "traced boundary")
    out = []
    for line in lines[start:]:
        if line["label"] not in ("traced boundary", "") or not line["x"]:
            break
        out.append(np.column_stack([line["x"], line["y"]]).astype(float))
    return out


def test_the_readme_map_picture_is_what_its_command_draws(monkeypatch, capsys):
    """The picture under "Stability maps" is the report's; the README's map command must draw
    the same band: axes, legend (the report adds the entry trajectory) and traced boundaries."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    (picture,) = re.findall(r"!\[[^\]]*\]\((reports/[^)]+\.png)\)", readme)
    shown = json.loads((ROOT / "reports" / data_path(picture.removeprefix("reports/"))).read_text())
    (command,) = [c for d, c, _o in SHELL_BLOCKS if d == "README.md" and " map " in c]
    drawn = {}
    monkeypatch.setattr(plotting, "save", lambda fig, path, **kw: drawn.setdefault("fig", fig))
    assert main(shlex.split(command)[1:]) == 0
    capsys.readouterr()
    (ours,) = figure_data(drawn["fig"])["axes"]
    (theirs,) = shown["axes"]
    for key in ("xlabel", "ylabel", "xlim", "ylim"):
        assert ours[key] == theirs[key], key
    assert set(ours["legend"]) <= set(theirs["legend"]) <= set(ours["legend"]) | {"trajectory"}
    mine, report = _boundaries(ours), _boundaries(theirs)
    assert len(mine) == len(report) == 2
    for a in mine:  # each of our curves lies on one of the report's (y of x, both monotone)
        errors = []
        for b in report:
            b = b[np.argsort(b[:, 0])]
            inside = (a[:, 0] >= b[0, 0]) & (a[:, 0] <= b[-1, 0])
            if inside.sum() > 10:
                errors.append(
                    np.max(np.abs(np.interp(a[inside, 0], b[:, 0], b[:, 1]) - a[inside, 1]))
                )
        assert errors and min(errors) < 0.05, errors  # rad/s, of a 40 rad/s axis
