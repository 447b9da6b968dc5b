"""The output directory of a study: manifest, chunk files with digests, resume checks.

With ``out_dir``, every finished chunk is written at once to
``out_dir/chunks/chunk-NNNNNN.json`` (atomically: a temporary file renamed
into place), after a ``manifest.json`` holding the configuration's hash
(:meth:`~symrv.montecarlo.study.MonteCarloConfig.digest`, which covers the
seed). A rerun of the same configuration into the same directory loads the
finished chunks and integrates only the others; a different configuration
is refused. ``result.json`` (:meth:`MonteCarloResult.to_json`) is written
when every chunk is done.

A chunk file holds the study's hash, its chunk number and sample indices,
the records and the SHA-256 of their canonical JSON (:func:`chunk_digest`).
On resume a chunk is used only if all of it checks: the format, the study's
hash, the indices, every index exactly once and in order, the parameters
equal to the values drawn from the seed, every metric present with its type
(``locked_in`` a boolean agreeing with ``lock_in_duration`` and the dwell,
the others finite floats or ``null``), every failure well-formed, and the
digest. Any other chunk file — truncated, corrupt, edited, of another study
or of an older format — is integrated again, with one
:class:`ResultFileWarning`; a corrupt manifest is rewritten likewise. The
digest detects damage and edits, not a forger who recomputes it: results that
must hold against deliberate edits are computed into a fresh directory.

A chunk in which some sample failed for a reason of the environment, not of
the sample (``OSError``, ``MemoryError``, ``ImportError``: an unwritable
cache, a full disk), is not written: a rerun integrates it again.
"""

from __future__ import annotations

__all__ = ["ResultFileWarning", "chunk_digest"]

import hashlib
import json
import math
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from symrv import __version__
from symrv.config import ConfigError, echo
from symrv.io import FileTooLargeError, NotRegularFileError, atomic_write_text, read_capped
from symrv.montecarlo.metrics import _DWELL_RTOL, _TERMINATIONS, METRICS
from symrv.montecarlo.settings import LockInCriterion
from symrv.montecarlo.study import MonteCarloConfig

_FORMAT = "symrv-montecarlo/1"
#: Format of a chunk file (2: with the digest of its records).
_CHUNK_FORMAT = "symrv-montecarlo-chunk/2"


class ResultFileWarning(RuntimeWarning):
    """A file of the output directory that is not trusted: its chunk is integrated again."""


def _jsonable(obj: Any) -> Any:
    """Plain JSON types; NaN and infinities become ``null``."""
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        return x if math.isfinite(x) else None
    return obj


def _dumps(obj: Any) -> str:
    return _dumps_plain(_jsonable(obj))


def _dumps_plain(doc: Any) -> str:
    """The JSON text of a file symrv writes, of data already in plain JSON types."""
    return json.dumps(doc, indent=1, sort_keys=True, allow_nan=False) + "\n"


def chunk_digest(config_hash: str, chunk: int, indices: Sequence[int], records: Any) -> str:
    """SHA-256 (hex) of a chunk's canonical JSON: the check of a chunk file.

    Parameters
    ----------
    config_hash : str
        The study's :meth:`~symrv.montecarlo.study.MonteCarloConfig.digest`.
    chunk : int
        Chunk number.
    indices : sequence of int
        Its sample indices.
    records : list
        Its sample records (JSON form: NaN as ``None``).

    Returns
    -------
    str
        64 hexadecimal digits.
    """
    doc = {"config_hash": config_hash, "chunk": chunk, "indices": list(indices), "records": records}
    return _plain_digest(_jsonable(doc))


def _plain_digest(doc: dict[str, Any]) -> str:
    """:func:`chunk_digest` of a document already in plain JSON types (no second pass)."""
    keys = ("config_hash", "chunk", "indices", "records")
    text = json.dumps(
        {k: doc[k] for k in keys}, sort_keys=True, separators=(",", ":"), allow_nan=False
    )
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _is_hash(value: object) -> bool:
    return (
        isinstance(value, str) and len(value) == 64 and all(c in "0123456789abcdef" for c in value)
    )


def _optional_float(value: object) -> bool:
    """A finite float or ``None`` (JSON null, NaN when written)."""
    return value is None or (type(value) is float and math.isfinite(value))


_METRIC_KEYS = frozenset({"termination", "locked_in", *METRICS})
_RECORD_KEYS = (
    frozenset({"index", "parameters", "metrics"}),
    frozenset({"index", "parameters", "failure"}),
)
_FAILURE_KEYS = frozenset({"error", "message", "t"})


def _record_problem(
    rec: object, index: int, parameters: dict[str, Any], criterion: LockInCriterion
) -> str | None:
    """What is wrong with one loaded record (``None``: nothing)."""
    if not isinstance(rec, dict):
        return f"a record is a {type(rec).__name__}, not an object"
    if frozenset(rec) not in _RECORD_KEYS:
        return f"the record of sample {index} has the keys {sorted(map(str, rec))}"
    if type(rec["index"]) is not int or rec["index"] != index:
        return f"a record has index {echo(rec['index'])} where sample {index} belongs"
    if rec["parameters"] != parameters:
        return f"the parameters of sample {index} are not the values drawn from the seed"
    if "failure" in rec:
        f = rec["failure"]
        if (
            not isinstance(f, dict)
            or frozenset(f) != _FAILURE_KEYS
            or not isinstance(f["error"], str)
            or not f["error"]
            or not isinstance(f["message"], str)
            or not _optional_float(f["t"])
        ):
            return f"the failure of sample {index} is malformed"
        return None
    m = rec["metrics"]
    if not isinstance(m, dict) or frozenset(m) != _METRIC_KEYS:
        keys = sorted(map(str, m)) if isinstance(m, dict) else type(m).__name__
        return f"the metrics of sample {index} are {echo(keys)}"
    if m["termination"] not in _TERMINATIONS[:-1]:
        return f"sample {index} has termination {echo(m['termination'])}"
    if type(m["locked_in"]) is not bool:
        return f"sample {index} has locked_in = {echo(m['locked_in'])}, not a boolean"
    for name in METRICS:
        if not _optional_float(m[name]):
            return f"sample {index} has {name} = {echo(m[name])}, not a finite float or null"
    duration = m["lock_in_duration"]
    if duration is None or duration < 0 or m["t_final"] is None:
        return f"sample {index} has lock_in_duration = {duration!r}"
    if m["locked_in"] != (duration >= criterion.dwell * (1.0 - _DWELL_RTOL)):
        return (
            f"sample {index} has locked_in = {m['locked_in']} with lock_in_duration = "
            f"{duration!r} s and the dwell {criterion.dwell!r} s"
        )
    return None


class _Store:
    """The output directory: manifest, chunk files, result.

    Opening reads an existing manifest (a manifest of another study is
    refused, a corrupt one rewritten); :meth:`begin` writes the manifest
    when there is none, just before the first chunk is integrated.
    """

    def __init__(self, out_dir: Path, config: MonteCarloConfig, n_chunks: int) -> None:
        self.dir = out_dir
        self.chunks = out_dir / "chunks"
        self.config = config
        self.n_chunks = n_chunks
        self.digest = config.digest()
        self.manifest_path = out_dir / "manifest.json"
        self.has_manifest = False
        if self.manifest_path.exists():
            found, problem = self._read_manifest()
            if problem is None and found != self.digest:
                raise ConfigError(
                    str(self.manifest_path),
                    "config_hash",
                    found,
                    f"{self.digest} (this configuration and seed): the directory holds the "
                    "results of another study; use another output directory or remove it",
                )
            if problem is not None:
                warnings.warn(
                    f"{self.manifest_path}: {problem}; it is written again",
                    ResultFileWarning,
                    stacklevel=3,
                )
            self.has_manifest = problem is None
        elif self.chunks.is_dir() and any(self.chunks.glob("chunk-*.json")):
            raise ConfigError(
                str(self.manifest_path),
                "(file)",
                None,
                "a manifest next to the chunk files (the directory was not written by "
                "this program); use another output directory",
            )

    def _read_manifest(self) -> tuple[Any, str | None]:
        manifest, problem = _read_json(self.manifest_path, _MAX_MANIFEST_BYTES)
        if problem is not None:
            return None, problem
        found = manifest.get("config_hash") if isinstance(manifest, dict) else None
        if not _is_hash(found):
            return None, "no study hash (config_hash)"
        return found, None

    def begin(self) -> None:
        """Write the manifest if there is none (atomically)."""
        if self.has_manifest:
            return
        config = self.config
        atomic_write_text(
            self.manifest_path,
            _dumps(
                {
                    "format": _FORMAT,
                    "config_hash": self.digest,
                    "title": config.title,
                    "source": config.source,
                    "seed": config.seed,
                    "samples": config.samples,
                    "chunk_size": config.chunk_size,
                    "chunks": self.n_chunks,
                    "symrv_version": __version__,
                    "config": config.canonical(),
                }
            ),
        )
        self.has_manifest = True

    def path(self, chunk: int) -> Path:
        return self.chunks / f"chunk-{chunk:06d}.json"

    def load(
        self, chunk: int, indices: list[int], drawn: dict[str, np.ndarray]
    ) -> tuple[list[dict[str, Any]] | None, str | None]:
        """The records of a chunk file if every check passes (module docstring).

        Returns
        -------
        (records, problem)
            ``(records, None)``; ``(None, None)`` without a file; ``(None,
            problem)`` for a file that is not trusted.
        """
        path = self.path(chunk)
        if not path.exists():
            return None, None
        data, problem = _read_json(path, _MAX_RECORD_BYTES * len(indices) + _MAX_MANIFEST_BYTES)
        if problem is not None:
            return None, problem
        if not isinstance(data, dict):
            return None, f"a JSON {type(data).__name__}, not a chunk"
        if data.get("format") != _CHUNK_FORMAT:
            return None, f"format {echo(data.get('format'))}, not {_CHUNK_FORMAT!r}"
        if data.get("config_hash") != self.digest:
            return None, (
                f"the chunk of another study (config_hash {echo(data.get('config_hash'))}, "
                f"not {self.digest})"
            )
        if type(data.get("chunk")) is not int or data["chunk"] != chunk:
            return None, f"chunk number {echo(data.get('chunk'))}, not {chunk}"
        if data.get("indices") != indices:
            return None, f"the sample indices {echo(data.get('indices'))}, not {indices}"
        records = data.get("records")
        if not isinstance(records, list):
            return None, "no list of records"
        if len(records) != len(indices):
            return None, f"{len(records)} records for the {len(indices)} samples {indices}"
        for j, (rec, i) in enumerate(zip(records, indices, strict=True)):
            params = _jsonable({k: float(v[i]) for k, v in drawn.items()})
            problem = _record_problem(rec, i, params, self.config.lock_in)
            if problem is not None:
                return None, f"records[{j}]: {problem}"
        # every field checked above is plain JSON (records: finite floats or null)
        if data.get("sha256") != _plain_digest(data):
            return None, "the digest (sha256) does not match the records: edited or damaged"
        return records, None

    def save(self, result: dict[str, Any]) -> None:
        doc = _jsonable(
            {
                "format": _CHUNK_FORMAT,
                "config_hash": self.digest,
                "chunk": result["chunk"],
                "indices": list(result["indices"]),
                "records": result["records"],
            }
        )
        doc["sha256"] = _plain_digest(doc)  # the records converted once, not three times
        atomic_write_text(self.path(result["chunk"]), _dumps_plain(doc))


#: Largest manifest read, and the largest size of a chunk file per record (the files
#: written are about 1 kB per record): anything larger is not read.
_MAX_MANIFEST_BYTES = 1 << 20
_MAX_RECORD_BYTES = 16 << 10


def _read_json(path: Path, limit: int) -> tuple[Any, str | None]:
    """The JSON document in a regular file of at most ``limit`` bytes, or ``(None, problem)``."""
    try:
        data = read_capped(path, limit)  # a directory, FIFO or device is never read
    except NotRegularFileError:
        return None, "not a regular file"
    except FileTooLargeError:
        return None, f"larger than {limit} bytes"
    except OSError as exc:
        return None, f"not readable ({_first_line(exc)})"
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        return None, f"not a readable JSON file (not UTF-8: {exc.reason} at byte {exc.start})"
    try:
        return json.loads(text), None
    except (ValueError, RecursionError) as exc:
        return None, f"not a readable JSON file ({_first_line(exc)})"


def _first_line(exc: BaseException | str, limit: int = 120) -> str:
    """The first line of an exception's message (or of a text), cut to ``limit`` characters."""
    text = str(exc).strip()
    if not text:
        return type(exc).__name__
    line = text.splitlines()[0]
    return line if len(line) <= limit else f"{line[: limit - 3]}..."
