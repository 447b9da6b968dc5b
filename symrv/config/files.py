"""TOML documents: read with limits, their tables and keys checked, :class:`ConfigError`.

Every file symrv reads as input (a vehicle file, a Monte Carlo study) comes
through :func:`read_toml`: a regular file of at most :data:`MAX_FILE_BYTES`,
UTF-8, valid TOML of bounded nesting. :func:`_document`, :func:`_table` and
:func:`_unknown` check its layout and name the key at fault.
"""

from __future__ import annotations

__all__ = ["MAX_FILE_BYTES", "ConfigError", "read_toml"]

import difflib
import os
import re
import tomllib
from collections.abc import Mapping, Sequence
from typing import Any

from symrv.io import FileTooLargeError, NotRegularFileError, read_capped
from symrv.model import _clip, echo


class ConfigError(ValueError):
    """A vehicle file (or mapping) that cannot be turned into a :class:`Vehicle`.

    Parameters
    ----------
    path : str
        File name (or other label of the source).
    key : str
        Dotted key, e.g. ``"mass_properties.Ix"``.
    value : object
        The value found (as written in the file).
    expected : str
        What the key expects.

    Attributes
    ----------
    path, key, value, expected
        As given. ``str(error)`` names all four.
    """

    def __init__(self, path: str, key: str, value: object, expected: str) -> None:
        self.path = _clip(str(path), 200)
        self.key = _clip(str(key), 120)
        self.value = value
        self.expected = expected
        super().__init__(f"{self.path}: {self.key} = {echo(value)}: expected {expected}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.path, self.key, self.value, self.expected))


def _unknown(source: str, key: str, value: object, allowed: list[str], table: str) -> ConfigError:
    close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
    if not close:
        lower = {a.lower(): a for a in allowed}
        if key.lower() in lower:
            close = [lower[key.lower()]]
    hint = f"; did you mean {close[0]!r}?" if close else ""
    where = f"[{table}]" if table else "the top level"
    return ConfigError(
        source,
        f"{table}.{key}" if table else key,
        value,
        f"one of the keys of {where}: {', '.join(allowed)}{hint}",
    )


def _table(source: str, data: Mapping[str, Any], name: str, required: bool) -> Mapping[str, Any]:
    if name not in data:
        if required:
            raise ConfigError(source, name, None, f"the [{name}] table (missing)")
        return {}
    table = data[name]
    if not isinstance(table, Mapping):
        raise ConfigError(source, name, table, f"the [{name}] table")
    return table


def _document(source: str, data: object, allowed: Sequence[str], expected: str) -> None:
    """Check that ``data`` is a table whose top-level keys are all in ``allowed``.

    Raises
    ------
    ConfigError
        Naming ``expected`` when ``data`` is not a table, or the first unknown
        key with the closest allowed one.
    """
    if not isinstance(data, Mapping):
        raise ConfigError(source, "(document)", data, expected)
    for key, value in data.items():
        if key not in allowed:
            raise _unknown(source, key, value, list(allowed), "")


def read_toml(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a TOML file (vehicle files, studies), as a :class:`ConfigError` if it cannot be.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    dict
        Its content.

    Raises
    ------
    ConfigError
        For a missing or unreadable file or invalid TOML (docs/api.md data model).

    Examples
    --------
    >>> from symrv import vehicles
    >>> from symrv.config import read_toml
    >>> read_toml(vehicles.path("rvrtv"))["name"]
    'rvrtv'
    """
    label = str(path)
    data = _read_capped(label)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            label,
            "(encoding)",
            data[max(exc.start - 10, 0) : exc.end + 10],
            f"UTF-8 text (byte {exc.start} is not)",
        ) from None
    for run in _NOT_KEY_TEXT.split(text):  # linear time, unlike TOML's dotted keys
        if run.count(".") >= _MAX_KEY_PARTS:
            raise ConfigError(
                label,
                "(structure)",
                run.strip()[:60],
                f"keys of at most {_MAX_KEY_PARTS} dotted parts",
            )
    try:
        parsed = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(label, "(syntax)", str(exc), "valid TOML") from None
    except ValueError as exc:  # an integer literal of more than 4300 digits
        raise ConfigError(
            label, "(syntax)", _clip(str(exc), 80), "numbers of a sensible size"
        ) from None
    except RecursionError:
        raise ConfigError(
            label,
            "(structure)",
            "deeply nested arrays or tables",
            f"nesting of at most {_MAX_DEPTH} levels",
        ) from None
    if _depth(parsed) > _MAX_DEPTH:
        raise ConfigError(
            label,
            "(structure)",
            "deeply nested arrays or tables",
            f"nesting of at most {_MAX_DEPTH} levels",
        )
    return parsed


#: Largest vehicle or study file read (the catalogue's are under 5 KiB).
MAX_FILE_BYTES = 256 * 1024
_MAX_DEPTH = 8
_MAX_KEY_PARTS = 16
# Text that cannot be part of a dotted key: a run between two such characters with more
# dots than any symrv file's keys is refused before TOML parses it (in quadratic time).
_NOT_KEY_TEXT = re.compile(r"[^A-Za-z0-9_\-\"'. \t]+")


def _read_capped(label: str) -> bytes:
    """Bytes of the regular file ``label``, refusing devices, FIFOs and files over the cap."""
    try:
        return read_capped(label, MAX_FILE_BYTES)
    except FileNotFoundError:
        raise ConfigError(label, "(file)", label, "an existing TOML file") from None
    except NotRegularFileError:
        raise ConfigError(
            label, "(file)", label, "a regular file (not a directory, device or pipe)"
        ) from None
    except FileTooLargeError as exc:
        size = "more bytes" if exc.size is None else f"{exc.size} bytes"
        raise ConfigError(
            label, "(file)", size, f"a file of at most {MAX_FILE_BYTES} bytes"
        ) from None
    except OSError as exc:
        raise ConfigError(
            label, "(file)", label, f"a readable TOML file ({exc.strerror or exc})"
        ) from None


def _depth(value: Any, level: int = 0) -> int:
    """Nesting depth of tables and arrays (stops counting past the limit)."""
    if level > _MAX_DEPTH:
        return level
    if isinstance(value, dict):
        items = value.values()
    elif isinstance(value, list):
        items = value
    else:
        return level
    return max((_depth(v, level + 1) for v in items), default=level + 1)
