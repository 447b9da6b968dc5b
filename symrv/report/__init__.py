"""The report: ``reports/`` regenerated from the derivation scripts, and LaTeX export.

- :mod:`symrv.report.build` — :func:`build_report` runs the derivation scripts
  into a fresh report directory and swaps it in.
- :mod:`symrv.report.context` — :class:`ReportContext`, what a script writes to;
  :func:`significant` and :func:`residual` print numbers at the precision they carry.
- :mod:`symrv.report.directory` — which directories a report may write
  (:func:`check_out`, :class:`ReportOutError`), its marker file :data:`MARKER`,
  the swap at the end.
- :mod:`symrv.report.latex` — deterministic LaTeX of every derived equation
  (``symrv derive``); not imported with the package, as it needs SymPy.
  :mod:`symrv.report.latex_text` — titles and sources as LaTeX text.
- :mod:`symrv.report.pdf` — a document compiled with pdfLaTeX or LuaLaTeX.

Examples
--------
>>> from symrv.report import residual, significant
>>> significant(6583.7, 3), residual(2e-15)
('6580', '< 1e-12')
"""

from __future__ import annotations

__all__ = [
    "INDEX_HEADING",
    "MARKER",
    "MARKER_FORMAT",
    "Erratum",
    "ReportContext",
    "ReportItem",
    "ReportOutError",
    "build_report",
    "check_out",
    "report_files",
    "residual",
    "significant",
]

from symrv.report.build import build_report
from symrv.report.context import Erratum, ReportContext, ReportItem, residual, significant
from symrv.report.directory import (
    INDEX_HEADING,
    MARKER,
    MARKER_FORMAT,
    ReportOutError,
    check_out,
    report_files,
)
