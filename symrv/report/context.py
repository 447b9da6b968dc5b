"""What a derivation script writes to: :class:`ReportContext`, and how it prints numbers.

Each script of the report exposes ``run(ctx: ReportContext)`` and adds its files,
comparisons and errata to the context. Figures are registered with
:meth:`ReportContext.add_figure`, which writes the PNG and the plotted data
(``data/<figure stem>.json``, see :func:`symrv.plotting.figure_data`); the data
file is what the rebuild test compares, within stated tolerances, because PNG
bytes depend on the machine.

Numbers in the text are printed at the precision that carries information:
:func:`residual` prints a round-off residual as a bound (``"< 1e-12"``),
:func:`significant` a physical value to the digits its accuracy supports.

Examples
--------
>>> significant(0.00123456, 2), residual(3.6e-14)
('0.0012', '< 1e-12')
"""

from __future__ import annotations

__all__ = [
    "FIGURE_SUFFIXES",
    "Erratum",
    "ReportContext",
    "ReportItem",
    "data_path",
    "residual",
    "significant",
]

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from symrv._lazy import lazy_import
from symrv.io import atomic_write_text

if TYPE_CHECKING:
    from symrv import plotting
else:
    plotting = lazy_import("symrv.plotting")


@dataclass(frozen=True)
class ReportItem:
    """One file of the report.

    Attributes
    ----------
    path : str
        Path relative to the report directory.
    title : str
        One-line title for the index.
    group : str
        Index group (e.g. "seed 004").
    description : str
        What the file shows and how it compares with the paper.
    data : str
        Path of the figure's plotted data (``data/<stem>.json``), empty for other files.
    vector : str
        Path of the figure's PDF beside its PNG (for print), empty for other files.
    """

    path: str
    title: str
    group: str
    description: str = ""
    data: str = ""
    vector: str = ""


@dataclass(frozen=True)
class Erratum:
    """A disagreement between a paper (or the reading aid) and the derivation.

    Attributes
    ----------
    key : str
        Stable identifier.
    source : str
        Paper and equation.
    printed : str
        What is printed (or reconstructed).
    derived : str
        What the derivation gives.
    evidence : str
        How the derivation (and integration) decides.
    """

    key: str
    source: str
    printed: str
    derived: str
    evidence: str


@dataclass
class ReportContext:
    """Collects what the derivation scripts write.

    Attributes
    ----------
    out : pathlib.Path
        Directory being written (a temporary directory during the build).
    items : list of ReportItem
        Files for the index.
    errata : list of Erratum
        Disagreements with the papers.

    Examples
    --------
    What a derivation script's ``run(ctx)`` does with it:

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     ctx = ReportContext(out=Path(tmp))
    ...     _ = ctx.write_text("check.md", "# check", title="A check", group="demo")
    ...     ctx.add_erratum(Erratum("eq-1", "seed 004 Eq. 1", "a + b", "a - b", "the sign"))
    ...     [item.path for item in ctx.items], [e.key for e in ctx.errata]
    (['check.md'], ['eq-1'])
    """

    out: Path
    items: list[ReportItem] = field(default_factory=list)
    errata: list[Erratum] = field(default_factory=list)

    def write_text(
        self, relpath: str, text: str, *, title: str, group: str, description: str = ""
    ) -> Path:
        """Write a text file of the report atomically and index it."""
        path = atomic_write_text(self.out / relpath, text)
        self.items.append(ReportItem(relpath, title, group, description))
        return path

    def add_file(self, relpath: str, *, title: str, group: str, description: str = "") -> None:
        """Index a file the script wrote itself (not a figure: see :meth:`add_figure`)."""
        if Path(relpath).suffix.lower() in FIGURE_SUFFIXES:
            raise ValueError(
                f"report file {relpath} is a figure: register it with "
                "ReportContext.add_figure, which also writes its plotted data"
            )
        if not (self.out / relpath).is_file():
            raise FileNotFoundError(f"report file {relpath} was not written")
        self.items.append(ReportItem(relpath, title, group, description))

    def add_figure(
        self, fig: Any, relpath: str, *, title: str, group: str, description: str = ""
    ) -> Path:
        """Write a figure (PNG, and a PDF beside it) and its plotted data atomically; index them.

        The PNG is for the screen, the PDF (vector, same stem) for print.

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            The figure.
        relpath : str
            PNG path relative to the report directory, e.g. ``"seed004_fig3.png"``.
        title, group, description : str
            Index entry (see :class:`ReportItem`).

        Returns
        -------
        pathlib.Path
            The written PNG; the data are in ``data/<stem>.json`` (:func:`data_path`),
            the PDF is ``<stem>.pdf``.
        """
        data = data_path(relpath)
        vector = Path(relpath).with_suffix(".pdf").as_posix()
        path = plotting.save(fig, self.out / relpath, data=self.out / data)
        if path.suffix.lower() != ".pdf":
            plotting.save(fig, self.out / vector)
        self.items.append(ReportItem(relpath, title, group, description, data, vector))
        return path

    def add_erratum(self, erratum: Erratum) -> None:
        """Record a disagreement with a paper."""
        self.errata.append(erratum)


#: Suffixes of figure files; they are written through :meth:`ReportContext.add_figure`
#: (a PDF may be a document, e.g. derivations.pdf, and is indexed with ``add_file``).
FIGURE_SUFFIXES = (".png", ".svg")


def data_path(relpath: str) -> str:
    """Report-relative path of a figure's plotted data: ``data/<stem>.json``.

    Parameters
    ----------
    relpath : str
        The figure's path relative to the report directory.

    Returns
    -------
    str
        ``data/<stem>.json`` (POSIX separators).
    """
    return (Path("data") / Path(relpath).with_suffix(".json")).as_posix()


def significant(x: float, digits: int) -> str:
    """``x`` rounded to ``digits`` significant digits.

    Plain decimals for ``1e-3 <= |x| < 1e6`` (trailing zeros kept to ``digits``
    digits, so the printed precision is visible), scientific notation otherwise
    (error sizes such as ``6e-05`` read better so); never ``-0``.

    Parameters
    ----------
    x : float
        The value.
    digits : int
        Significant digits (at least 1): the digits the value's accuracy supports.

    Returns
    -------
    str
        The formatted value; ``"nan"``, ``"inf"`` or ``"-inf"`` if not finite.

    Examples
    --------
    >>> significant(1798.1234, 3), significant(0.00123456, 2), significant(-2.5e-7, 2)
    ('1800', '0.0012', '-2.5e-07')
    """
    if digits < 1:
        raise ValueError(f"significant.digits = {digits}: expected at least 1")
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    if x == 0.0:
        return "0" if digits == 1 else "0." + "0" * (digits - 1)
    rounded = float(f"{x:.{digits - 1}e}")
    exponent = math.floor(math.log10(abs(rounded)))
    if not -3 <= exponent < 6:
        return f"{rounded:.{digits - 1}e}"
    decimals = max(digits - 1 - exponent, 0)
    text = f"{rounded:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def residual(x: float, bound: float = 1e-12, digits: int = 2) -> str:
    """A round-off residual printed as a bound: ``"< bound"`` when ``|x| < bound``.

    Residuals below the bound (differences of identical quantities computed two
    ways, conservation errors at round-off level) differ between machines, BLAS
    kernels and thread counts; only the bound carries information. The caller
    states next to the call why the bound holds (e.g. ``1e4 × machine epsilon ×
    the condition scale``). Above the bound the value is a finding and is printed
    with ``digits`` significant digits.

    Parameters
    ----------
    x : float
        The residual (its magnitude is used for the comparison).
    bound : float, optional
        Round-off bound, default ``1e-12``.
    digits : int, optional
        Significant digits of a value above the bound, default 2.

    Returns
    -------
    str
        ``"< 1e-12"`` (the bound as written, e.g. ``"< 3e-04"``), or
        :func:`significant` ``(x, digits)``.

    Examples
    --------
    >>> residual(3.6e-14), residual(2.5e-14, 1e-10), residual(0.0123)
    ('< 1e-12', '< 1e-10', '0.012')
    """
    if not bound > 0:
        raise ValueError(f"residual.bound = {bound}: expected a positive bound")
    if math.isfinite(float(x)) and abs(float(x)) < bound:
        return f"< {_shortest(bound)}"
    return significant(x, digits)


def _shortest(x: float) -> str:
    """The shortest :func:`significant` text that reads back as ``x`` exactly."""
    for digits in range(1, 18):
        text = significant(x, digits)
        if float(text) == x:
            return text
    return repr(x)
