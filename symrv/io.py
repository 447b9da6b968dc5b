"""Atomic file output, and size-capped input of regular files.

Every file symrv writes (reports, LaTeX, CSV, caches) goes to a temporary
file in the target directory and is renamed into place with
:func:`os.replace`, which is atomic on POSIX file systems.
:func:`read_capped` reads a file symrv did not necessarily write (a vehicle
or study file, a chunk of a dispersion study): only a regular file, and
never more than a given number of bytes.
"""

from __future__ import annotations

__all__ = [
    "FileTooLargeError",
    "NotRegularFileError",
    "atomic_replace",
    "atomic_write_bytes",
    "atomic_write_text",
    "read_capped",
]

import os
import stat
import tempfile
from pathlib import Path


def _umask() -> int:
    """The process's file-mode creation mask, read without changing it where possible."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # no /proc: set and restore (not atomic across threads)
    os.umask(mask)
    return mask


def atomic_replace(path: Path, data: bytes, *, fsync: bool = True, mode: int | None = None) -> None:
    """Write ``data`` to a new file beside ``path`` and rename it onto ``path``.

    The new file gets ``mode``, or by default the mode :func:`open` would
    give a new file (0666 less the umask, so 0644 under the usual umask
    022). Its directory must exist. On any error the temporary file is
    removed and ``path`` is left as it was.

    Parameters
    ----------
    path : pathlib.Path
        Destination, in an existing directory.
    data : bytes
        Content.
    fsync : bool, optional
        Flush the content to the disk before the rename (a report that must
        survive a crash); the cache, whose entries carry their own digest,
        skips it.
    mode : int, optional
        Permission bits of the file (the cache writes its entries 0600: readable
        and writable by their owner only).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from symrv.io import atomic_replace
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = Path(tmp) / "entry.bin"
    ...     atomic_replace(path, b"payload", fsync=False, mode=0o600)
    ...     (path.read_bytes(), oct(path.stat().st_mode & 0o777))
    (b'payload', '0o600')
    """
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, (0o666 & ~_umask()) if mode is None else mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            if fsync:
                fh.flush()
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (:func:`atomic_replace`, flushed to the disk).

    Parameters
    ----------
    path : path-like
        Destination; its directory is created if needed.
    data : bytes
        Content.

    Returns
    -------
    pathlib.Path
        The destination path.

    Raises
    ------
    OSError
        Naming the destination (not the temporary file) and the reason.
    """
    dest = Path(path)
    try:
        dest.parent.mkdir(parents=True, exist_ok=True)
        atomic_replace(dest, data)
    except OSError as exc:  # name the destination, not a temporary file
        raise OSError(exc.errno, f"cannot write {dest} ({exc.strerror or exc})") from None
    return dest


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically (see :func:`atomic_write_bytes`).

    Parameters
    ----------
    path : path-like
        Destination.
    text : str
        Content.

    Returns
    -------
    pathlib.Path
        The destination path.
    """
    return atomic_write_bytes(path, text.encode("utf-8"))


class NotRegularFileError(OSError):
    """A path that names a directory, device, FIFO or socket, not a regular file."""


class FileTooLargeError(OSError):
    """A file larger than the cap of :func:`read_capped`.

    Attributes
    ----------
    size : int or None
        Its size in bytes as ``fstat`` gave it, or ``None`` when it grew
        past the cap while being read.
    limit : int
        The cap.
    """

    def __init__(self, path: str, size: int | None, limit: int) -> None:
        super().__init__(f"{path}: larger than {limit} bytes")
        self.size = size
        self.limit = limit


def read_capped(path: str | os.PathLike[str], limit: int) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them.

    The file is opened without blocking (a FIFO is never waited on) and
    checked on the open descriptor, so nothing can be swapped in between
    the check and the read.

    Parameters
    ----------
    path : path-like
        The file.
    limit : int
        Largest size read, bytes.

    Returns
    -------
    bytes
        Its content.

    Raises
    ------
    NotRegularFileError
        ``path`` is a directory, device, FIFO or socket.
    FileTooLargeError
        The file has more than ``limit`` bytes.
    OSError
        It cannot be opened or read (``FileNotFoundError`` for a missing file).

    Examples
    --------
    >>> import tempfile
    >>> from symrv.io import FileTooLargeError, read_capped
    >>> with tempfile.NamedTemporaryFile(suffix=".toml") as fh:
    ...     _ = fh.write(b'name = "demo"')
    ...     fh.flush()
    ...     print(read_capped(fh.name, 100), end=" ")
    ...     try:
    ...         read_capped(fh.name, 4)
    ...     except FileTooLargeError as exc:
    ...         print(exc.size, exc.limit)
    b'name = "demo"' 13 4
    """
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise NotRegularFileError(f"{os.fspath(path)}: not a regular file")
        if st.st_size > limit:
            raise FileTooLargeError(os.fspath(path), st.st_size, limit)
        with os.fdopen(fd, "rb") as fh:
            fd = -1
            data = fh.read(limit + 1)
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > limit:
        raise FileTooLargeError(os.fspath(path), None, limit)
    return data
