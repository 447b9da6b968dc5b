"""Files symrv writes for the user respect the umask; cache entries stay the owner's only.

Every output goes through a temporary file and a rename (atomic); a
temporary file from :func:`tempfile.mkstemp` is 0600 whatever the umask, so
the mode is set explicitly: 0666 less the umask, as :func:`open` gives.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import matplotlib.figure
import pytest

from symrv import io
from symrv.cache import store
from symrv.plotting import common


@pytest.fixture(params=[0o022, 0o077, 0o002])
def umask(request):
    previous = os.umask(request.param)
    try:
        yield request.param
    finally:
        os.umask(previous)


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_text_and_bytes_follow_the_umask(tmp_path, umask):
    text = io.atomic_write_text(tmp_path / "table.md", "x\n")
    data = io.atomic_write_bytes(tmp_path / "plot.png", b"\x89PNG")
    assert _mode(text) == _mode(data) == 0o666 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plot.png", "table.md"]


def test_a_figure_and_its_data_follow_the_umask(tmp_path, umask):
    fig = matplotlib.figure.Figure()
    fig.add_subplot().plot([0, 1], [1, 0])
    path = common.save(fig, tmp_path / "fig.pdf", data=tmp_path / "fig.json")
    assert path.read_bytes().startswith(b"%PDF")
    assert _mode(path) == _mode(tmp_path / "fig.json") == 0o666 & ~umask


def test_an_explicit_mode_is_kept(tmp_path, umask):
    path = tmp_path / "entry"
    io.atomic_replace(path, b"x", fsync=False, mode=0o600)
    assert _mode(path) == 0o600


def test_cache_entries_are_the_owners_only_under_any_umask(tmp_path, umask, monkeypatch):
    monkeypatch.setenv("SYMRV_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("SYMRV_CACHE", raising=False)
    monkeypatch.setattr(store, "_STORES", {})
    assert store.store_bytes("probe.pkl", b"payload")
    assert _mode(tmp_path / "cache" / "probe.pkl") == 0o600
    assert store.load_bytes("probe.pkl") == b"payload"


def test_the_umask_is_read_as_the_process_has_it(umask):
    assert io._umask() == umask
