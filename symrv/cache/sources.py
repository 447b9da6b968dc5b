"""Source digests: the key that makes an entry invisible when its source changes.

An entry's key is a digest of the source files it comes from (the module that
defines the derivation and every symrv module it imports, found by reading their
import statements) and of the versions of Python, SymPy, CasADi and NumPy.
"""

from __future__ import annotations

__all__ = ["imports_in_text", "source_digest"]

import functools
import hashlib
import platform
import re
import sys
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path

#: The directory of the symrv package (this file is symrv/cache/sources.py).
_PACKAGE_ROOT = Path(__file__).resolve().parents[1]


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
    make the key more cautious). A package that loads its modules on first
    use (:func:`symrv._lazy.submodule_loader`, e.g. :mod:`symrv.symbolic`)
    imported as ``name`` counts with every module ``name.X`` the text reads.
    """
    files = _module_files()
    path = files[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    return imports_in_text(path.read_text(encoding="utf-8"), package, files)


def imports_in_text(text: str, package: str, files: Mapping[str, Path]) -> frozenset[str]:
    """The modules of ``files`` that the Python source ``text`` imports.

    Parameters
    ----------
    text : str
        Source of a module of ``package``.
    package : str
        The package the module is in (relative imports resolve against it).
    files : mapping of str to pathlib.Path
        Module name to source file, of every module that counts.

    Returns
    -------
    frozenset of str
        Each imported module and the packages above it (their ``__init__``
        runs on import), and the modules read through a package that loads
        them on first use.

    Examples
    --------
    >>> from pathlib import Path
    >>> files = {m: Path("/nonexistent") for m in ("symrv", "symrv.model", "symrv.linear")}
    >>> sorted(imports_in_text("from symrv.model import Vehicle", "symrv", files))
    ['symrv', 'symrv.model']
    """
    found: set[str] = set()
    aliases: dict[str, str] = {}  # local name -> module it binds
    for match in _IMPORT.finditer(text):
        if match["modules"]:
            parts = [part.split() for part in match["modules"].split(",") if part.strip()]
            names = [p[0] for p in parts]
            aliases.update({p[2]: p[0] for p in parts if len(p) == 3 and p[1] == "as"})
        else:
            base = match["base"]
            level = len(base) - len(base.lstrip("."))
            base = base.lstrip(".")
            if level:
                anchor = package.split(".")[: len(package.split(".")) - (level - 1)]
                base = ".".join([*anchor, base] if base else anchor)
            members = [m.split() for m in match["names"].strip("()").replace("\n", " ").split(",")]
            members = [m for m in members if m]
            names = [base, *(f"{base}.{m[0]}" for m in members)]
            aliases.update({m[-1]: f"{base}.{m[0]}" for m in members})
        for name in names:
            parts = name.split(".")
            for k in range(1, len(parts) + 1):
                candidate = ".".join(parts[:k])
                if candidate in files:
                    found.add(candidate)
    for alias, target in aliases.items():
        if target in files and _loads_on_first_use(files[target]):
            for attr in re.findall(rf"(?<![\w.]){re.escape(alias)}\.(\w+)", text):
                if f"{target}.{attr}" in files:
                    found.add(f"{target}.{attr}")
    return frozenset(found)


@functools.cache
def _loads_on_first_use(path: Path) -> bool:
    """Whether the package ``__init__`` at ``path`` loads its modules on first use."""
    return path.name == "__init__.py" and "submodule_loader(" in path.read_text(encoding="utf-8")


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
