r"""LaTeX to PDF with the TeX engine the machine has, and what its log says.

:func:`compile_pdf` runs ``pdflatex`` or ``lualatex`` in a temporary
directory with ``-halt-on-error`` and moves the PDF into place only when the
run succeeded, so a failed or interrupted compilation leaves nothing behind.
:func:`overfull_boxes` reads a log for the lines set wider than the page.

Examples
--------
>>> from symrv.report.pdf import overfull_boxes
>>> overfull_boxes("Overfull \\hbox (12.5pt too wide) detected at line 167")
[12.5]
"""

from __future__ import annotations

__all__ = ["ENGINES", "LatexError", "PdfBuild", "compile_pdf", "find_engine", "overfull_boxes"]

import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from symrv.io import atomic_write_bytes

#: The engines symrv's documents are written for, in the order they are looked for.
ENGINES = ("pdflatex", "lualatex")

_ERROR = re.compile(r"^! ", re.M)
_OVERFULL = re.compile(r"Overfull \\[hv]box \(([0-9.]+)pt too (?:wide|high)\)")


class LatexError(RuntimeError):
    """A TeX engine is missing or stopped on an error (the message quotes the log)."""


@dataclass(frozen=True)
class PdfBuild:
    """A compiled document.

    Attributes
    ----------
    pdf : pathlib.Path
        The written PDF.
    engine : str
        The engine that compiled it.
    log : str
        The engine's log of the last run.
    """

    pdf: Path
    engine: str
    log: str

    @property
    def overfull(self) -> list[float]:
        """How far each overfull box sticks out, pt (:func:`overfull_boxes`)."""
        return overfull_boxes(self.log)


def overfull_boxes(log: str) -> list[float]:
    r"""How far each overfull box of a TeX log sticks out, in pt.

    Parameters
    ----------
    log : str
        The text of a ``.log`` file.

    Returns
    -------
    list of float
        One entry per ``Overfull \hbox`` or ``\vbox`` warning, in order.
    """
    return [float(m.group(1)) for m in _OVERFULL.finditer(log)]


def find_engine(engine: str | None = None) -> str:
    """The TeX engine to run: ``engine`` if given, else the first of :data:`ENGINES` on PATH.

    Parameters
    ----------
    engine : str, optional
        ``"pdflatex"`` or ``"lualatex"``.

    Returns
    -------
    str
        The path of the engine.

    Raises
    ------
    LatexError
        If no such engine is on PATH (the message says how to install one).
    ValueError
        If ``engine`` is not one of :data:`ENGINES`.
    """
    if engine is not None and engine not in ENGINES:
        raise ValueError(f"unknown TeX engine {engine!r}; valid: {', '.join(ENGINES)}")
    for name in (engine,) if engine else ENGINES:
        path = shutil.which(name)
        if path:
            return path
    wanted = engine or " or ".join(ENGINES)
    raise LatexError(
        f"no TeX engine ({wanted}) on PATH; on Debian: apt-get install "
        "texlive-latex-base texlive-luatex"
    )


def _read_log(path: Path) -> str:
    return path.read_text(encoding="utf-8", errors="replace") if path.exists() else ""


def _first_error(log: str) -> str:
    lines = log.splitlines()
    start = next((i for i, line in enumerate(lines) if line.startswith("!")), None)
    if start is None:
        return lines[-1] if lines else "(empty log)"
    return " ".join(line.strip() for line in lines[start : start + 3] if line.strip())


def compile_pdf(
    tex: str | os.PathLike[str],
    pdf: str | os.PathLike[str] | None = None,
    *,
    engine: str | None = None,
    runs: int = 2,
    timeout: float = 300.0,
) -> PdfBuild:
    """Compile a LaTeX document to PDF.

    Parameters
    ----------
    tex : path-like
        The ``.tex`` file (a complete document).
    pdf : path-like, optional
        Where to write the PDF (default: beside ``tex``).
    engine : str, optional
        ``"pdflatex"`` or ``"lualatex"`` (default: the first found).
    runs : int, optional
        Engine runs (two settle cross-references).
    timeout : float, optional
        Seconds allowed per run.

    Returns
    -------
    PdfBuild
        The PDF, the engine and the log of the last run.

    Raises
    ------
    LatexError
        If no engine is found, the engine stops on an error (the log's first
        error is quoted) or exceeds ``timeout``.
    """
    tex = Path(tex)
    target = tex.with_suffix(".pdf") if pdf is None else Path(pdf)
    path = find_engine(engine)
    name = Path(path).name
    with tempfile.TemporaryDirectory(prefix="symrv-tex-") as work:
        source = Path(work) / "document.tex"
        shutil.copyfile(tex, source)
        log_path = source.with_suffix(".log")
        for _ in range(runs):
            try:
                subprocess.run(
                    [path, "-interaction=nonstopmode", "-halt-on-error", source.name],
                    cwd=work,
                    stdin=subprocess.DEVNULL,
                    capture_output=True,
                    timeout=timeout,
                    check=False,
                )
            except subprocess.TimeoutExpired:
                raise LatexError(f"{tex}: {name} ran longer than {timeout:g} s") from None
            log = (
                log_path.read_text(encoding="utf-8", errors="replace") if log_path.exists() else ""
            )
            built = source.with_suffix(".pdf")
            if not built.exists() or _ERROR.search(log):
                raise LatexError(f"{tex}: {name} stopped: {_first_error(log)}")
        atomic_write_bytes(target, built.read_bytes())
    return PdfBuild(pdf=target, engine=name, log=log)
