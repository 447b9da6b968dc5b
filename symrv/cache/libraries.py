"""Compiled shared libraries in the cache: where they go, their digests, whether to load one.

A library is code: it is loaded only if it is a regular file of the invoking user,
not writable by group or others, in a directory that is the same, and matches the
SHA-256 recorded when it was compiled (:func:`trusted_library`).
"""

from __future__ import annotations

__all__ = ["library_dir", "library_path", "record_library", "trusted_library"]

import hashlib
import logging
import os
import warnings
from pathlib import Path

from symrv.cache.store import (
    CacheWarning,
    _insecure,
    _open_trusted,
    _read_opened,
    _read_trusted,
    _store,
    _UntrustedError,
)
from symrv.io import atomic_replace

logger = logging.getLogger("symrv.cache")


def library_dir() -> Path:
    """Directory where compiled libraries are kept.

    Returns
    -------
    pathlib.Path
        The cache directory, or a private temporary directory when the
        cache cannot be used (one warning).
    """
    return _store().library_dir()


def library_path(file_name: str) -> Path:
    """Path where the compiled library ``file_name`` is kept.

    Parameters
    ----------
    file_name : str
        ``prefix-<sha256>.so``.

    Returns
    -------
    pathlib.Path
        In the cache directory, or in a private temporary directory when
        the cache cannot be used.
    """
    return _store().library_dir() / file_name


def _digest_file(path: Path) -> Path:
    return path.with_name(path.name + ".sha256")


def record_library(path: Path) -> None:
    """Record the SHA-256 of the library just compiled at ``path``.

    Parameters
    ----------
    path : pathlib.Path
        A library written by symrv.
    """
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    atomic_replace(_digest_file(path), f"{digest}\n".encode(), fsync=False, mode=0o600)


#: SHA-256 of each library this process has hashed, by path: (file identity, digest).
_LIBRARY_DIGESTS: dict[Path, tuple[tuple[int, ...], str]] = {}


def _library_digest(path: Path, fd: int, st: os.stat_result) -> str:
    """SHA-256 of the opened library ``path``; hashed once per file version in a process.

    The version is the file's device, inode, size and modification and change
    times: a file replaced or rewritten since it was hashed is hashed again.
    Closes ``fd``.
    """
    identity = (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)
    known = _LIBRARY_DIGESTS.get(path)
    if known is not None and known[0] == identity:
        os.close(fd)
        return known[1]
    digest = hashlib.sha256(_read_opened(fd, st)).hexdigest()
    _LIBRARY_DIGESTS[path] = (identity, digest)
    return digest


def trusted_library(path: Path) -> bool:
    """Whether the library at ``path`` may be loaded.

    It must be a regular file owned by the user, not group- or
    world-writable, in a directory that is the same, and match the SHA-256
    recorded by :func:`record_library` when it was compiled.

    Parameters
    ----------
    path : pathlib.Path
        Library path.

    Returns
    -------
    bool
        False for a missing, planted, altered or unrecorded library (a
        warning is given for a library in an untrusted place, of another
        owner, or that no longer matches its digest).
    """
    try:
        dir_why = _insecure(os.stat(path.parent))
        if dir_why:
            raise _UntrustedError(f"is in a directory {dir_why}")
        opened = _open_trusted(path)
        if opened is None:
            return False
        digest = _library_digest(path, *opened)
        recorded = _read_trusted(_digest_file(path))
        if recorded is None:
            # In the user's own private directory only the user (or an older symrv,
            # which kept no digests) can have put it there: rebuilt, quietly.
            logger.debug("%s has no recorded digest; rebuilding it", path)
            return False
        if digest != recorded.decode(errors="replace").strip():
            raise _UntrustedError("does not match the digest recorded when it was compiled")
    except _UntrustedError as exc:
        warnings.warn(
            f"symrv cache library {path} not loaded: it {exc}; rebuilding",
            CacheWarning,
            stacklevel=2,
        )
        return False
    except OSError:
        return False
    return True
