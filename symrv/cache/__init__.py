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

The modules: :mod:`~symrv.cache.store` (the directory, its trust checks,
locks and blobs), :mod:`~symrv.cache.sources` (source digests, the keys),
:mod:`~symrv.cache.memo` (:func:`derived`), :mod:`~symrv.cache.libraries`
(compiled libraries and their digests), :mod:`~symrv.cache.maintenance`
(:func:`info`, :func:`clear`).
"""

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
    "warn_if_unusable",
]

from symrv.cache.libraries import library_dir, library_path, record_library, trusted_library
from symrv.cache.maintenance import CacheInfo, clear, info
from symrv.cache.memo import derived
from symrv.cache.sources import source_digest
from symrv.cache.store import (
    CacheWarning,
    cache_dir,
    load_bytes,
    private_directory,
    store_bytes,
    warn_if_unusable,
)
