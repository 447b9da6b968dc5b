"""The :func:`derived` decorator: a derivation memoised in memory and on disk.

A derivation is built under an exclusive lock on its entry, so two processes
asking for the same entry at once build it once; its result is pickled into the
cache directory (:func:`symrv.cache.store.store_bytes`).
"""

from __future__ import annotations

__all__ = ["derived"]

import functools
import hashlib
import inspect
import logging
import pickle
import threading
import time
import warnings
from collections.abc import Callable
from typing import Any, ParamSpec, TypeVar

from symrv.cache.sources import source_digest
from symrv.cache.store import CacheWarning, _locked, _store, load_bytes, store_bytes

logger = logging.getLogger("symrv.cache")

P = ParamSpec("P")
R = TypeVar("R")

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
