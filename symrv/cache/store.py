"""The cache directory: its location, its trust checks, locks and the blobs it holds.

A file is used only if the directory and the file belong to the invoking user, are
not writable by group or others, the file is a regular file (not a link) and its
stored SHA-256 matches its content (:func:`load_bytes`). A directory that fails
the check is not used: :class:`_Store` then keeps the process in memory and says
so once with a :class:`CacheWarning`.
"""

from __future__ import annotations

__all__ = [
    "CacheWarning",
    "cache_dir",
    "load_bytes",
    "private_directory",
    "store_bytes",
    "warn_if_unusable",
]

import atexit
import contextlib
import errno
import fcntl
import hashlib
import json
import os
import re
import shutil
import stat
import tempfile
import threading
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from symrv._lazy import lazy_import
from symrv.io import atomic_replace

if TYPE_CHECKING:
    import platformdirs
else:
    platformdirs = lazy_import("platformdirs")

_MAGIC = b"SYMRV-CACHE 1\n"
#: Entries larger than this are not read (a cache entry of symrv is a few MB at most).
_MAX_ENTRY_BYTES = 256 * 2**20
#: File names symrv writes in its cache directory (and the only ones ``clear`` removes).
_OWN_FILE = re.compile(
    r"^(?:[A-Za-z0-9_.]+--[0-9a-f]{16}--[0-9a-f]{16}\.(?:pkl|bin)"
    r"|[A-Za-z0-9_]+-[0-9a-f]{64}\.(?:so|c|so\.sha256)"
    r"|[A-Za-z0-9_.-]+\.lock"
    r"|\..+\.tmp)$"
)
_LOCK_DIR = "locks"


class CacheWarning(RuntimeWarning):
    """The disk cache cannot be used as asked (falls back) or an entry was rebuilt."""


# --------------------------------------------------------------------------- location


def cache_dir() -> Path:
    """Return the cache directory.

    Returns
    -------
    pathlib.Path
        ``$SYMRV_CACHE_DIR`` if set, else the user cache directory of
        :func:`platformdirs.user_cache_dir` for ``symrv``. It is not
        created here.

    Examples
    --------
    >>> from symrv.cache import cache_dir
    >>> cache_dir().is_absolute()
    True
    """
    explicit = os.environ.get("SYMRV_CACHE_DIR")
    if explicit:
        return Path(explicit).expanduser()
    return Path(platformdirs.user_cache_dir("symrv", appauthor=False))


def _disabled() -> bool:
    return os.environ.get("SYMRV_CACHE", "").strip().lower() in {"0", "off", "no", "false"}


# --------------------------------------------------------------------------- trust


def _insecure(st: os.stat_result) -> str | None:
    """Why a file or directory with status ``st`` is not trusted, or None."""
    if st.st_uid != os.geteuid():
        return f"owned by uid {st.st_uid}, not by uid {os.geteuid()}"
    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        return f"writable by group or others (mode {stat.filemode(st.st_mode)})"
    return None


def _directory_problem(directory: Path, st: os.stat_result) -> str | None:
    """Why ``directory`` (status ``st``) is not the user's private writable directory, or None."""
    if not stat.S_ISDIR(st.st_mode):
        return "it is not a directory"
    why = _insecure(st)
    if why:
        return why
    if not os.access(directory, os.W_OK | os.X_OK):
        return "it is not writable"
    return None


def private_directory(directory: Path) -> str | None:
    """Create ``directory`` (mode 0700) if needed; why it cannot hold cache files, or None.

    Parameters
    ----------
    directory : pathlib.Path
        A directory for symrv's files (compiled libraries, say).

    Returns
    -------
    str or None
        None if it is a directory of the invoking user, not writable by group
        or others, and writable; else the reason, as the cache gives it.

    Raises
    ------
    OSError
        If it cannot be created or examined.
    """
    directory.mkdir(mode=0o700, parents=True, exist_ok=True)
    return _directory_problem(directory, os.stat(directory))


class _Store:
    """One cache directory, its trust state and the process's fall-back."""

    def __init__(self, directory: Path) -> None:
        self.directory = directory
        self.usable = False
        self.reason = ""
        self._fallback_dir: Path | None = None
        self._warned = False
        self._lock = threading.Lock()
        self._check()

    def _check(self) -> None:
        if _disabled():
            self.reason = "disabled by SYMRV_CACHE"
            return
        d = self.directory
        try:
            if not d.exists():
                d.parent.mkdir(parents=True, exist_ok=True)
                with contextlib.suppress(FileExistsError):
                    d.mkdir(mode=0o700)
            st = os.stat(d)
        except OSError as exc:
            self.reason = f"cannot create it ({exc.strerror or exc})"
            return
        why = _directory_problem(d, st)
        if why:
            self.reason = why
            return
        self.usable = True

    def fall_back(self, reason: str | None = None) -> None:
        """Stop using the directory for this process (one warning)."""
        with self._lock:
            if reason:
                self.reason = reason
            self.usable = False
            self.warn_once()

    def warn_once(self) -> None:
        if self._warned or _disabled():
            return
        self._warned = True
        warnings.warn(
            f"symrv cache {self.directory} not used ({self.reason}); working in memory "
            "(set SYMRV_CACHE_DIR to a private directory)",
            CacheWarning,
            stacklevel=4,
        )

    def library_dir(self) -> Path:
        """Directory for compiled libraries: the cache, else a private temporary one."""
        if self.usable:
            return self.directory
        self.warn_once()
        with self._lock:
            if self._fallback_dir is None:
                self._fallback_dir = Path(tempfile.mkdtemp(prefix="symrv-cache-"))
                atexit.register(shutil.rmtree, self._fallback_dir, ignore_errors=True)
            return self._fallback_dir


_STORES: dict[Path, _Store] = {}
_STORES_LOCK = threading.Lock()


def _store() -> _Store:
    directory = cache_dir()
    with _STORES_LOCK:
        store = _STORES.get(directory)
        if store is None or (store.usable and not directory.is_dir()):
            store = _STORES[directory] = _Store(directory)
        return store


def warn_if_unusable() -> bool:
    """Whether this process can use the cache directory; if not, warn once (CacheWarning).

    A process that starts workers calls it first, so that the warning is given once, by
    the parent, and the workers can ignore theirs.

    Returns
    -------
    bool
        True if derivations and libraries are kept in the cache directory.
    """
    store = _store()
    if not store.usable:
        store.warn_once()
    return store.usable


def _open_trusted(path: Path) -> tuple[int, os.stat_result] | None:
    """Descriptor and status of ``path`` if it is a trusted regular file (missing: None).

    Raises
    ------
    _UntrustedError
        If the file exists but is not trusted.
    """
    try:
        flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
        fd = os.open(path, flags)
    except FileNotFoundError:
        return None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise _UntrustedError("is a symbolic link") from None
        raise _UntrustedError(exc.strerror or str(exc)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise _UntrustedError("is not a regular file")
        why = _insecure(st)
        if why:
            raise _UntrustedError(why)
        if st.st_size > _MAX_ENTRY_BYTES:
            raise _UntrustedError(f"is larger than {_MAX_ENTRY_BYTES} bytes")
    except BaseException:
        os.close(fd)
        raise
    return fd, st


def _read_opened(fd: int, st: os.stat_result) -> bytes:
    """Content of a file opened by :func:`_open_trusted` (capped as before); closes it."""
    with os.fdopen(fd, "rb") as fh:
        # Sized by the status: read(_MAX_ENTRY_BYTES + 1) would allocate that much each time.
        data = fh.read(st.st_size + 1)
        if len(data) > st.st_size:  # grown since: read on, to the same cap as before
            data += fh.read(_MAX_ENTRY_BYTES + 1 - len(data))
        return data


def _read_trusted(path: Path) -> bytes | None:
    """Content of ``path`` if it is a trusted regular file, else None (missing: None, silent).

    Raises
    ------
    _UntrustedError
        If the file exists but is not trusted.
    """
    opened = _open_trusted(path)
    return None if opened is None else _read_opened(*opened)


class _UntrustedError(Exception):
    """A cache file that exists but may not be used."""


def _pack(name: str, payload: bytes) -> bytes:
    header = {"name": name, "sha256": hashlib.sha256(payload).hexdigest(), "size": len(payload)}
    return _MAGIC + json.dumps(header, sort_keys=True).encode() + b"\n" + payload


def _unpack(data: bytes) -> bytes:
    """Payload of a packed entry; ValueError if it is damaged."""
    if not data.startswith(_MAGIC):
        raise ValueError("no symrv cache header")
    end = data.find(b"\n", len(_MAGIC))
    if end < 0:
        raise ValueError("truncated header")
    try:
        header = json.loads(data[len(_MAGIC) : end])
        size, digest = int(header["size"]), str(header["sha256"])
    except (ValueError, KeyError, TypeError):
        raise ValueError("unreadable header") from None
    payload = data[end + 1 :]
    if len(payload) != size:
        raise ValueError(f"truncated ({len(payload)} of {size} bytes)")
    if hashlib.sha256(payload).hexdigest() != digest:
        raise ValueError("content does not match its SHA-256")
    return payload


@contextlib.contextmanager
def _locked(store: _Store, name: str) -> Iterator[None]:
    """Hold an exclusive lock named ``name`` in the cache directory (no-op when unusable)."""
    if not store.usable:
        yield
        return
    lock_dir = store.directory / _LOCK_DIR
    try:
        lock_dir.mkdir(mode=0o700, exist_ok=True)
        fd = os.open(lock_dir / f"{name}.lock", os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o600)
    except OSError as exc:
        store.fall_back(f"cannot create a lock file ({exc.strerror or exc})")
        yield
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock


# --------------------------------------------------------------------------- blobs


def load_bytes(name: str) -> bytes | None:
    """Return the cached blob ``name``, or None if absent, untrusted or damaged.

    Parameters
    ----------
    name : str
        File name inside the cache directory (``[A-Za-z0-9_.-]``).

    Returns
    -------
    bytes or None
        The stored payload. A damaged entry is removed with a
        :class:`CacheWarning`; an untrusted one is left alone and ignored
        with a warning.
    """
    store = _store()
    if not store.usable:
        return None
    path = store.directory / name
    try:
        data = _read_trusted(path)
    except _UntrustedError as exc:
        warnings.warn(f"symrv cache entry {path} ignored: it {exc}", CacheWarning, stacklevel=2)
        return None
    except OSError:
        return None
    if data is None:
        return None
    try:
        return _unpack(data)
    except ValueError as exc:
        warnings.warn(
            f"symrv cache entry {path} is damaged ({exc}); rebuilding it",
            CacheWarning,
            stacklevel=2,
        )
        with contextlib.suppress(OSError):
            path.unlink()
        return None


def store_bytes(name: str, payload: bytes, *, replaces: str | None = None) -> bool:
    """Store ``payload`` as the blob ``name`` (atomically, owner-only).

    Parameters
    ----------
    name : str
        File name inside the cache directory.
    payload : bytes
        Content.
    replaces : str, optional
        Glob of older entries this one supersedes; they are removed.

    Returns
    -------
    bool
        Whether it was written (False: the cache is unusable; one warning).
    """
    store = _store()
    if not store.usable:
        store.warn_once()
        return False
    path = store.directory / name
    try:
        atomic_replace(path, _pack(name, payload), fsync=False, mode=0o600)
    except OSError as exc:
        store.fall_back(f"cannot write {path.name} ({exc.strerror or exc})")
        return False
    if replaces:
        for old in store.directory.glob(replaces):
            if old.name != name:
                with contextlib.suppress(OSError):
                    old.unlink()
    return True
