"""What the cache directory holds, and clearing it (``symrv cache info|clear``)."""

from __future__ import annotations

__all__ = ["CacheInfo", "clear", "info"]

import contextlib
import dataclasses
import os
from pathlib import Path

from symrv.cache.memo import _REGISTRY
from symrv.cache.store import _LOCK_DIR, _OWN_FILE, _insecure, _store


@dataclasses.dataclass(frozen=True)
class CacheInfo:
    """What the cache directory holds.

    Attributes
    ----------
    directory : pathlib.Path
        The cache directory.
    usable : bool
        Whether it is used (trusted and writable).
    reason : str
        Why not, when it is not.
    derivations : int
        Number of derivation entries.
    libraries : int
        Number of compiled libraries.
    size : int
        Total size of symrv's files in it, bytes.
    """

    directory: Path
    usable: bool
    reason: str
    derivations: int
    libraries: int
    size: int

    def __str__(self) -> str:
        state = "in use" if self.usable else f"not used: {self.reason}"
        return (
            f"cache directory: {self.directory} ({state})\n"
            f"derivations: {self.derivations}\n"
            f"compiled libraries: {self.libraries}\n"
            f"size: {self.size / 2**20:.1f} MiB"
        )


def _own_files(directory: Path) -> list[Path]:
    files = []
    for sub in (directory, directory / _LOCK_DIR):
        with contextlib.suppress(OSError):
            files += [p for p in sub.iterdir() if p.is_file() and _OWN_FILE.match(p.name)]
    return files


def info() -> CacheInfo:
    """Describe the cache directory.

    Returns
    -------
    CacheInfo
        Location, state and contents.

    Examples
    --------
    >>> from symrv.cache import cache_dir, info
    >>> state = info()  # what ``symrv cache info`` prints
    >>> state.directory == cache_dir() and state.derivations >= 0
    True
    """
    store = _store()
    files = _own_files(store.directory) if store.directory.is_dir() else []
    size = 0
    for p in files:
        with contextlib.suppress(OSError):
            size += p.stat().st_size
    return CacheInfo(
        directory=store.directory,
        usable=store.usable,
        reason=store.reason,
        derivations=sum(p.suffix == ".pkl" for p in files),
        libraries=sum(p.suffix == ".so" for p in files),
        size=size,
    )


def clear() -> int:
    """Remove symrv's files from the cache directory (nothing else in it).

    Returns
    -------
    int
        Number of files removed.

    Raises
    ------
    PermissionError
        If the directory is not the user's own (it is then left untouched).
    """
    store = _store()
    directory = store.directory
    if not directory.is_dir():
        return 0
    why = _insecure(os.stat(directory))
    if why:
        raise PermissionError(f"{directory} is {why}; not clearing it")
    removed = 0
    for path in _own_files(directory):
        with contextlib.suppress(OSError):
            path.unlink()
            removed += 1
    for fn in _REGISTRY:
        fn.cache_clear()  # type: ignore[attr-defined]
    return removed
