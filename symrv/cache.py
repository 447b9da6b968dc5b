"""Persistent, validated cache of derived and compiled artefacts.

Deriving the reduced equations from the symbolic 6-DOF model takes seconds
to minutes of SymPy work; compiling the generated C takes seconds more.
Both are done once per source version and kept on disk, shared by every
entry point (Python API, command line, report, tests):

* :func:`derived` memoises a derivation (any picklable result: SymPy
  expressions, CasADi functions, dataclasses of them) in memory and on disk;
* :func:`load_bytes` / :func:`store_bytes` keep opaque blobs;
* :func:`library_path` / :func:`record_library` / :func:`trusted_library`
  keep compiled shared libraries and their digests.

An entry's key is a digest of the source files it comes from (the module
that defines the derivation and every symrv module it imports, found by
reading their import statements), of the call's arguments and of the
versions of Python, SymPy, CasADi and NumPy; a source change makes the old
entry invisible.

Trust. A cache entry is code (a pickle, a shared library), so it is used
only if the cache directory and the file belong to the invoking user, are
not writable by group or others, the file is a regular file (not a link)
and its stored SHA-256 matches its content. A directory that fails the
check, or cannot be written, is not used: the process then keeps its
entries in memory (libraries in a private temporary directory) and says so
once with a :class:`CacheWarning`. A damaged entry (truncated, altered, or
unreadable) is rebuilt with a one-line warning.

Concurrency. A derivation is built under an exclusive lock on its entry, so
two processes asking for the same entry at once build it once; every file
is written to a temporary file and renamed into place.

The directory is ``$SYMRV_CACHE_DIR`` if set, else the user cache directory
of :mod:`platformdirs` (``~/.cache/symrv`` on Linux). ``SYMRV_CACHE=off``
disables the disk cache (memory only).
"""

from __future__ import annotations

import atexit
import contextlib
import dataclasses
import errno
import fcntl
import functools
import hashlib
import inspect
import json
import logging
import os
import pickle
import platform
import re
import shutil
import stat
import sys
import tempfile
import threading
import time
import warnings
from collections.abc import Callable, Iterator
from importlib import metadata
from pathlib import Path
from typing import Any, ParamSpec, TypeVar

__all__ = [
    "CacheInfo",
    "CacheWarning",
    "cache_dir",
    "clear",
    "derived",
    "info",
    "library_dir",
    "library_path",
    "load_bytes",
    "private_directory",
    "record_library",
    "source_digest",
    "store_bytes",
    "trusted_library",
]

logger = logging.getLogger("symrv.cache")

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

P = ParamSpec("P")
R = TypeVar("R")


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
    import platformdirs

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


def _write_private(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically, readable by the owner only."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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
        _write_private(path, _pack(name, payload))
    except OSError as exc:
        store.fall_back(f"cannot write {path.name} ({exc.strerror or exc})")
        return False
    if replaces:
        for old in store.directory.glob(replaces):
            if old.name != name:
                with contextlib.suppress(OSError):
                    old.unlink()
    return True


# --------------------------------------------------------------------------- libraries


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
    _write_private(_digest_file(path), f"{digest}\n".encode())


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


# --------------------------------------------------------------------------- source digests


_PACKAGE_ROOT = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=1)
def _module_files() -> dict[str, Path]:
    files = {}
    for path in _PACKAGE_ROOT.rglob("*.py"):
        rel = path.relative_to(_PACKAGE_ROOT.parent).with_suffix("")
        parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
        files[".".join(parts)] = path
    return files


_IMPORT = re.compile(
    r"^[ \t]*(?:from[ \t]+(?P<base>\.*[\w.]*)[ \t]+import[ \t]+(?P<names>\([^)]*\)|[^\n#]+)"
    r"|import[ \t]+(?P<modules>[^\n#]+))",
    re.MULTILINE,
)


@functools.cache
def _imports(module: str) -> frozenset[str]:
    """Return the symrv modules that ``module`` imports anywhere in its text.

    Read from the import statements (at any indentation, so imports inside
    functions count; one inside a string is counted too, which can only
    make the key more cautious).
    """
    files = _module_files()
    path = files[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found: set[str] = set()
    for match in _IMPORT.finditer(path.read_text(encoding="utf-8")):
        if match["modules"]:
            names = [part.split()[0] for part in match["modules"].split(",") if part.strip()]
        else:
            base = match["base"]
            level = len(base) - len(base.lstrip("."))
            base = base.lstrip(".")
            if level:
                anchor = package.split(".")[: len(package.split(".")) - (level - 1)]
                base = ".".join([*anchor, base] if base else anchor)
            members = match["names"].strip("()").replace("\n", " ").split(",")
            names = [base, *(f"{base}.{m.split()[0]}" for m in members if m.strip())]
        for name in names:
            # a module and the packages above it (their __init__ runs on import)
            parts = name.split(".")
            for k in range(1, len(parts) + 1):
                candidate = ".".join(parts[:k])
                if candidate in files:
                    found.add(candidate)
    return frozenset(found)


@functools.cache
def _library_versions() -> str:
    versions = [f"python {sys.version_info[0]}.{sys.version_info[1]}", platform.machine()]
    for dist in ("sympy", "casadi", "numpy", "mpmath", "pint"):
        try:
            versions.append(f"{dist} {metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{dist} -")
    return "\n".join(versions)


@functools.cache
def source_digest(module: str) -> str:
    """SHA-256 of ``module``'s source, of every symrv module it imports and of the library versions.

    Parameters
    ----------
    module : str
        A symrv module name, e.g. ``"symrv.linear"``.

    Returns
    -------
    str
        Hex digest; it changes whenever any source file the module can
        reach by its imports changes, or SymPy, CasADi, NumPy or Python do.
    """
    files = _module_files()
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen or name not in files:
            continue
        seen.add(name)
        todo.extend(_imports(name))
    h = hashlib.sha256(_library_versions().encode())
    for name in sorted(seen):
        h.update(b"\0" + name.encode() + b"\0")
        h.update(files[name].read_bytes())
    return h.hexdigest()


# --------------------------------------------------------------------------- derivations


_ARG_TYPES = (bool, int, float, str, type(None))
_depth = threading.local()


def _argument_key(args: tuple[Any, ...], kwargs: dict[str, Any]) -> str | None:
    """Stable text key of a call, or None if an argument has no stable identity (a lambda).

    Raises
    ------
    TypeError
        For an argument type a derivation cannot be keyed by.
    """

    def key(value: Any) -> Any:
        if isinstance(value, tuple):
            return tuple(key(v) for v in value)
        if isinstance(value, _ARG_TYPES):
            return value
        if callable(value) and hasattr(value, "__module__") and hasattr(value, "__qualname__"):
            if "<" in value.__qualname__:  # lambda or local function: no name across processes
                raise _NoStableKeyError
            return f"function {value.__module__}.{value.__qualname__}"
        raise TypeError(
            "a cached derivation takes only bool, int, float, str, None, named functions or "
            f"tuples of them, got {type(value).__name__}"
        )

    try:
        return repr((key(args), sorted((k, key(v)) for k, v in kwargs.items())))
    except _NoStableKeyError:
        return None


_EXACT_TYPES = frozenset({bool, int, str, type(None)})


def _call_key(args: tuple[Any, ...], kwargs: dict[str, Any]) -> Any:
    """Hashable key of a call as written, or None if it is not safe to key by.

    Safe: every argument is a bool, int, str, None or a float other than zero
    and NaN, and the key carries each argument's type, so that two keys are
    equal only for the same call (``1``, ``True`` and ``1.0`` are equal in
    Python but three different entries; so are ``0.0`` and ``-0.0``).
    Tuples, functions and anything else take the full path every call.
    """
    if not args and not kwargs:
        return ()
    values = (*args, *kwargs.values()) if kwargs else args
    for value in values:
        kind = type(value)
        if kind is float:
            if value == 0.0 or value != value:
                return None
        elif kind not in _EXACT_TYPES:
            return None
    return (args, tuple(map(type, values)), tuple(kwargs.items()) if kwargs else ())


class _NoStableKeyError(Exception):
    """An argument (a lambda) that cannot key a disk entry."""


def derived(description: str, *, log: bool = True) -> Callable[[Callable[P, R]], Callable[P, R]]:
    """Memoise a derivation in memory and in the persistent cache.

    The decorated function must be deterministic in its arguments (bool,
    int, float, str, None or tuples of them) and the symrv source it can
    import. Its result is pickled to the cache directory; later calls, in
    this or any process, load it instead of deriving again. A result that
    cannot be pickled is kept in memory only.

    Parameters
    ----------
    description : str
        What is derived, for the progress log (``"the linear pitch/yaw model"``).
    log : bool, optional
        Log the derivation at INFO level (the command line shows these as
        its stages); ``False`` logs at DEBUG level, for quick derivations.

    Returns
    -------
    callable
        The decorator. The wrapped function has ``cache_clear()`` (memory)
        and ``cache_entry(*args)`` (the disk file name).

    Examples
    --------
    >>> from symrv.cache import derived
    >>> @derived("a square")
    ... def square(n: int) -> int:
    ...     return n * n
    >>> square(12)
    144
    """

    def decorate(fn: Callable[P, R]) -> Callable[P, R]:
        qualname = f"{fn.__module__}.{fn.__qualname__}".replace("<", "").replace(">", "")
        memory: dict[Any, Any] = {}
        locks: dict[Any, threading.Lock] = {}
        guard = threading.Lock()

        def entry_name(key: str) -> str:
            arg_digest = hashlib.sha256(key.encode()).hexdigest()[:16]
            src = source_digest(fn.__module__)[:16]
            return f"{qualname}--{arg_digest}--{src}.pkl"

        signature = inspect.signature(fn)

        def normalised(args: tuple[Any, ...], kwargs: dict[str, Any]) -> tuple[Any, Any]:
            if not signature.parameters:
                signature.bind(*args, **kwargs)  # no arguments allowed: TypeError
                return args, kwargs
            bound = signature.bind(*args, **kwargs)
            bound.apply_defaults()  # f() and f(default) are one entry
            return bound.args, bound.kwargs

        # Warm hits by the call as written (a plain dict lookup): filled after a call
        # has been resolved once through binding and keying, for calls whose raw key
        # cannot confuse two different calls (see _call_key).
        hits: dict[Any, Any] = {}

        @functools.wraps(fn)
        def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
            call = _call_key(args, kwargs)
            if call is not None:
                try:
                    return hits[call]
                except KeyError:
                    pass
            result = resolve(args, kwargs)
            if call is not None:
                hits[call] = result
            return result

        def resolve(args: tuple[Any, ...], kwargs: dict[str, Any]) -> Any:
            args, kwargs = normalised(args, kwargs)
            key = _argument_key(args, kwargs)
            memory_key = key if key is not None else (args, tuple(sorted(kwargs.items())))
            if memory_key in memory:
                return memory[memory_key]
            with guard:
                lock = locks.setdefault(memory_key, threading.Lock())
            with lock:
                if memory_key in memory:
                    return memory[memory_key]
                if key is None:  # memory only
                    result = fn(*args, **kwargs)
                else:
                    result = _load_or_build(
                        fn,
                        args,
                        kwargs,
                        entry_name(key),
                        description,
                        logging.INFO if log else logging.DEBUG,
                    )
                memory[memory_key] = result
                return result

        def cache_entry(*args: Any, **kwargs: Any) -> str | None:
            key = _argument_key(*normalised(args, kwargs))
            return None if key is None else entry_name(key)

        def cache_clear() -> None:
            hits.clear()
            memory.clear()

        wrapper.cache_clear = cache_clear  # type: ignore[attr-defined]
        wrapper.cache_entry = cache_entry  # type: ignore[attr-defined]
        wrapper.description = description  # type: ignore[attr-defined]
        _REGISTRY.append(wrapper)
        return wrapper

    return decorate


_REGISTRY: list[Callable[..., Any]] = []


def _shown_arguments(fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any]) -> str:
    if not args and not kwargs:
        return ""
    try:
        bound = inspect.signature(fn).bind(*args, **kwargs)
        items = [f"{k}={getattr(v, '__name__', v)!s}" for k, v in bound.arguments.items()]
    except (TypeError, ValueError):
        items = [str(a) for a in args]
    return f" ({', '.join(items)})"


def _load_or_build(
    fn: Callable[..., Any],
    args: tuple[Any, ...],
    kwargs: dict[str, Any],
    name: str,
    description: str,
    level: int,
) -> Any:
    store = _store()
    glob = name.rsplit("--", 2)[0] + "--" + name.rsplit("--", 2)[1] + "--*.pkl"

    def load() -> tuple[bool, Any]:
        payload = load_bytes(name) if store.usable else None
        if payload is None:
            return False, None
        try:
            return True, pickle.loads(payload)  # trusted entry, digest checked
        except Exception as exc:  # a class renamed since: rebuild
            warnings.warn(
                f"symrv cache entry {name} cannot be loaded ({exc}); rebuilding",
                CacheWarning,
                stacklevel=4,
            )
            return False, None

    found, value = load()
    if found:
        return value
    with _locked(store, name.rsplit(".", 1)[0]):
        found, value = load()  # another process may have built it meanwhile
        if found:
            return value
        depth = getattr(_depth, "value", 0)
        _depth.value = depth + 1
        shown = description + _shown_arguments(fn, args, kwargs)
        logger.log(level, "%sderiving %s …", "  " * depth, shown)
        start = time.perf_counter()
        try:
            value = fn(*args, **kwargs)
        finally:
            _depth.value = depth
        elapsed = time.perf_counter() - start
        if elapsed >= 0.5:
            logger.log(level, "%s%s: %.1f s", "  " * depth, shown, elapsed)
        if store.usable:
            try:
                payload = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
            except Exception as exc:  # lambdified callables and the like
                logger.debug("%s kept in memory only: %s", name, exc)
            else:
                store_bytes(name, payload, replaces=glob)
        else:
            store.warn_once()
        return value


# --------------------------------------------------------------------------- maintenance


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
