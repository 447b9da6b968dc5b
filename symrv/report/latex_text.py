r"""Titles and sources as LaTeX text that pdfLaTeX and LuaLaTeX both typeset.

Plain text with a few symbols (``λ_p``, ``ψ̇``, ``N²``, ``§``) becomes LaTeX
text with inline math; LaTeX's special characters are escaped, and any other
character outside ASCII is refused by name, so a new title cannot break the
document.

Examples
--------
>>> from symrv.report.latex_text import text_latex
>>> print(text_latex("Ball equilibria: N²"))
Ball equilibria: $N^{2}$
"""

from __future__ import annotations

__all__ = ["text_latex"]

import re
import unicodedata

#: Text characters outside ASCII that titles and sources may use, as LaTeX that both
#: pdfLaTeX and LuaLaTeX typeset with the document's fonts.
_TEXT_CHARACTERS = {
    "−": "$-$",
    "–": "--",
    "—": "---",
    "§": r"\S{}",
    "×": r"$\times$",
    "≠": r"$\neq$",
    "≈": r"$\approx$",
    "≤": r"$\leq$",
    "≥": r"$\geq$",
    "·": r"$\cdot$",
    "′": "$'$",
    "°": r"$^\circ$",
}
_TEXT_ESCAPES = {
    "&": r"\&",
    "%": r"\%",
    "#": r"\#",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
    "\\": r"\textbackslash{}",
}
_SUPERSCRIPTS = {"²": "2", "³": "3"}
#: A symbol written in a title: a Latin or Greek letter with an optional dot above it
#: (U+0307), a subscript after ``_`` and a superscript digit.
_TEXT_SYMBOL = re.compile(
    r"(?P<base>[A-Za-z\u0391-\u03a9\u03b1-\u03c9])(?P<dot>\u0307)?"
    r"(?P<sub>_[A-Za-z0-9]+)?(?P<sup>[²³])?"
)


def _greek_latex(letter: str) -> str:
    name = unicodedata.name(letter).split()[-1].lower()  # GREEK SMALL LETTER LAMDA -> lamda
    name = {"lamda": "lambda"}.get(name, name)
    return "\\" + (name.capitalize() if letter.isupper() else name)


def _symbol_latex(match: re.Match[str]) -> str:
    base, dot, sub, sup = match.group("base", "dot", "sub", "sup")
    greek = not base.isascii()
    if not (greek or dot or sub or sup):
        return base
    body = _greek_latex(base) if greek else base
    if dot:
        body = rf"\dot{{{body}}}"
    if sub:
        body += f"_{{{sub[1:]}}}"
    if sup:
        body += f"^{{{_SUPERSCRIPTS[sup]}}}"
    return f"${body}$"


def text_latex(text: str) -> str:
    r"""Return a title or source line as LaTeX text.

    ``$…$`` spans are kept as written; outside them LaTeX's special
    characters are escaped, Greek letters, symbols with a subscript
    (``λ_p``), a dot (``ψ̇``) or a superscript (``N²``) become inline math, and
    the few other characters titles use (− – § × ≠ …) their LaTeX.

    Parameters
    ----------
    text : str
        Plain text, with optional ``$…$`` math.

    Returns
    -------
    str
        Text that pdfLaTeX and LuaLaTeX typeset without a Unicode font.

    Raises
    ------
    ValueError
        On a character outside ASCII that has no LaTeX here, or an unclosed ``$``.

    Examples
    --------
    >>> print(text_latex("Criterion in (λ_p, G), p = −ψ̇ sin θ, N² (seed 003 §VI)"))
    Criterion in ($\lambda_{p}$, G), p = $-\dot{\psi}$ sin $\theta$, $N^{2}$ (seed 003 \S{}VI)
    """
    parts = text.split("$")
    if len(parts) % 2 == 0:
        raise ValueError(f"unclosed $ in {text!r}")
    out = []
    for i, part in enumerate(parts):
        if i % 2:
            out.append(f"${part}$")
            continue
        end = 0
        for match in _TEXT_SYMBOL.finditer(part):
            out.append(_plain_latex(part[end : match.start()], text))
            out.append(_symbol_latex(match))
            end = match.end()
        out.append(_plain_latex(part[end:], text))
    return "".join(out).replace("$$", "")  # adjacent math spans as one


def _plain_latex(text: str, whole: str) -> str:
    """Text without symbols: LaTeX's special characters escaped, the others mapped."""
    out = []
    for c in text:
        if c in _TEXT_ESCAPES or c == "_":
            out.append(_TEXT_ESCAPES.get(c, r"\_"))
        elif c in _TEXT_CHARACTERS:
            out.append(_TEXT_CHARACTERS[c])
        elif c.isascii():
            out.append(c)
        else:
            raise ValueError(
                f"no LaTeX for {c!r} (U+{ord(c):04X}) in {whole!r}; "
                "write it as $…$ math or add it to symrv.report.latex_text._TEXT_CHARACTERS"
            )
    return "".join(out)
