"""The README's and the user guide's Python examples run as written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = (ROOT / "README.md", ROOT / "docs" / "guide.md")
BLOCKS = [
    (doc.relative_to(ROOT).as_posix(), k, code)
    for doc in DOCS
    for k, code in enumerate(
        re.findall(r"```python\n(.*?)```", doc.read_text(encoding="utf-8"), flags=re.S))
]


def test_docs_have_python_examples():
    for doc in DOCS:
        assert sum(1 for name, _k, _c in BLOCKS if name == doc.relative_to(ROOT).as_posix()) >= 2


@pytest.mark.parametrize(("doc", "index", "code"), BLOCKS, ids=[f"{d}[{k}]" for d, k, _ in BLOCKS])
def test_example_runs(doc, index, code, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    exec(compile(code, f"{doc}[python block {index}]", "exec"), {})
    assert capsys.readouterr().out.strip()  # every example prints something
