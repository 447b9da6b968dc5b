"""Deterministic LaTeX of the derived equations.

Every equation here is produced by :mod:`symrv.symbolic.reduce` at the
moment the LaTeX is written; nothing is typed in.  The output depends only
on the expressions, so re-running gives byte-identical files.
"""

from __future__ import annotations

__all__ = [
    "DerivedEquation",
    "aligned_equation",
    "derived_equations",
    "document",
    "expression_latex",
    "standalone",
    "text_latex",
    "write_document",
]

import os
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from symrv import symbolic
from symrv.io import atomic_write_text
from symrv.report.latex_text import text_latex
from symrv.symbolic.symbols import SYM, latex_names


@dataclass(frozen=True)
class DerivedEquation:
    """One derived equation ready for printing.

    Attributes
    ----------
    key : str
        Stable identifier (also the LaTeX label).
    title : str
        What the equation is.
    source : str
        The paper and equation it reproduces.
    lhs : sympy.Expr
        Left-hand side.
    rhs : sympy.Expr
        Right-hand side, as derived.
    """

    key: str
    title: str
    source: str
    lhs: sp.Expr
    rhs: sp.Expr


def _names() -> dict[sp.Symbol, str]:
    names = latex_names()
    names[sp.Symbol("beta_J", real=True)] = r"\beta_J"
    names[sp.Symbol("alpha_J", real=True)] = r"\alpha_J"
    return names


def expression_latex(expr: sp.Expr) -> str:
    r"""Return the LaTeX of ``expr`` with the glossary's symbol names.

    Complex expressions are printed as real part plus ``i`` times the
    imaginary part, each with common factors pulled out.

    Parameters
    ----------
    expr : sympy.Expr
        Expression of glossary symbols.

    Returns
    -------
    str
        LaTeX (no surrounding math delimiters).

    Examples
    --------
    >>> print(expression_latex(SYM.Cm_alpha * SYM.d / 2))
    \frac{C_{m_\alpha} d}{2}
    """
    expr = sp.sympify(expr)
    names = _names()
    if expr.has(sp.I):
        expanded = sp.expand(expr)
        re_part = sp.factor_terms(expanded.subs(sp.I, 0))
        im_part = sp.factor_terms(sp.expand((expanded - expanded.subs(sp.I, 0)) / sp.I))
        parts = []
        if re_part != 0:
            parts.append(sp.latex(re_part, symbol_names=names))
        if im_part != 0:
            parts.append(r"i\left(" + sp.latex(im_part, symbol_names=names) + r"\right)")
        return " + ".join(parts) if parts else "0"
    return sp.latex(sp.factor_terms(expr), symbol_names=names)


def _terms_latex(expr: sp.Expr, names: dict[sp.Symbol, str]) -> list[str]:
    """LaTeX of the additive terms of ``expr``, each with its sign (none on the first)."""
    out = []
    for term in sp.Add.make_args(expr):
        coeff, rest = term.as_coeff_Mul()
        sign = "-" if coeff < 0 else "+"
        out.append(f"{sign} {sp.latex(abs(coeff) * rest, symbol_names=names)}")
    if out and out[0].startswith("+ "):
        out[0] = out[0][2:]
    return out


#: Width of a display line in the units of :func:`_width` (about one glyph of 10 pt
#: math each): the 17 cm text of the document's 2 cm margins, less the ``\quad`` of a
#: continued line and a margin for the estimate.
LINE_WIDTH = 62.0

_LATEX_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|.", re.S)
_ZERO_WIDTH = {r"\left", r"\right", r"\bigl", r"\bigr", r"\,", r"\!", r"\;", r"\displaystyle"}


def _group(tokens: list[str], i: int) -> tuple[list[str], int]:
    """The tokens of the ``{…}`` group (or the single token) at ``i`` and the index after it."""
    if tokens[i] != "{":
        return [tokens[i]], i + 1
    depth, j = 1, i + 1
    while depth:
        depth += {"{": 1, "}": -1}.get(tokens[j], 0)
        j += 1
    return tokens[i + 1 : j - 1], j


def _width(latex: str | list[str]) -> float:
    """Rough printed width of inline LaTeX, in glyphs.

    A fraction is as wide as its wider part, scripts count 0.7, binary
    operators 2 (with their spacing).
    """
    tokens = _LATEX_TOKEN.findall(latex) if isinstance(latex, str) else latex
    width, i = 0.0, 0
    while i < len(tokens):
        t = tokens[i]
        if t == r"\frac":
            top, i = _group(tokens, i + 1)
            bottom, i = _group(tokens, i)
            width += max(_width(top), _width(bottom)) + 0.5
            continue
        if t in "^_":
            script, i = _group(tokens, i + 1)
            width += 0.7 * _width(script)
            continue
        if t in "{}" or t.isspace() or t in _ZERO_WIDTH:
            pass
        elif t in "+-=<>" or t == r"\cdot":
            width += 2.0
        elif t == r"\quad":
            width += 2.0
        else:
            width += 1.0
        i += 1
    return width


def _rows(chunks: Sequence[str], first: float) -> list[str]:
    """Chunks packed greedily into lines of :data:`LINE_WIDTH`.

    The first line has ``first`` used already (by the left-hand side).
    """
    rows: list[list[str]] = [[]]
    used = first
    for chunk in chunks:
        w = _width(chunk)
        if rows[-1] and used + w > LINE_WIDTH:
            rows.append([])
            used = 0.0
        rows[-1].append(chunk)
        used += w
    return [" ".join(row) for row in rows]


def _polynomial_chunks(expr: sp.Expr, names: dict[sp.Symbol, str]) -> list[str]:
    """Signed terms of an expression whose denominators are free of ``i``.

    The real part's terms come first, then ``+ i(…)`` around the imaginary part's.
    """
    expr = sp.expand(expr)
    re_part = expr.subs(sp.I, 0)
    im_part = sp.expand((expr - re_part) / sp.I)
    chunks = _terms_latex(re_part, names) if re_part != 0 else []
    if im_part != 0:
        im_terms = _terms_latex(im_part, names)
        im_terms[0] = r"+ i\bigl(" + im_terms[0]
        im_terms[-1] = im_terms[-1] + r"\bigr)"
        chunks.extend(im_terms)
    if chunks and chunks[0].startswith("+ "):
        chunks[0] = chunks[0][2:]
    return chunks or ["0"]


def aligned_equation(
    lhs: sp.Expr, rhs: sp.Expr, names: Mapping[sp.Symbol, str] | None = None
) -> list[str]:
    r"""An ``align*`` block of ``lhs = rhs``, its terms broken into lines that fit the page.

    A rational function whose denominator is a sum of more than two terms, or
    contains ``i``, is written as ``lhs = N/D`` with the expanded numerator and
    denominator on the lines that follow; a complex part is written as its
    real part plus ``i`` times its imaginary part.

    Parameters
    ----------
    lhs, rhs : sympy.Expr
        The two sides.
    names : mapping, optional
        LaTeX of symbols outside the glossary.

    Returns
    -------
    list of str
        The lines of the block.

    Examples
    --------
    >>> print("\n".join(aligned_equation(SYM.M_X, SYM.Cl0 * SYM.qbar * SYM.S * SYM.d)))
    \begin{align*}
    M_X &= C_{l_0} S d q'
    \end{align*}
    """
    rhs = sp.sympify(rhs)
    names = {**_names(), **(names or {})}
    head = sp.latex(lhs, symbol_names=names)
    num, den = sp.fraction(sp.together(rhs))
    den = sp.expand(den)
    if len(sp.Add.make_args(den)) > 2 or den.has(sp.I):
        body = [f"{head} &= N/D,"]
        for label, part in (("N", num), ("D", den)):
            rows = _rows(_polynomial_chunks(part, names), _width(label) + 2.0)
            body.append(f"{label} &= {rows[0]}")
            body.extend(f"&\\quad {row}" for row in rows[1:])
    else:
        rows = _rows(_polynomial_chunks(rhs, names), _width(head) + 2.0)
        body = [f"{head} &= {rows[0]}"] + [f"&\\quad {row}" for row in rows[1:]]
    return [r"\begin{align*}", " \\\\\n".join(body), r"\end{align*}"]


def _pair_equations() -> list[DerivedEquation]:
    pair = symbolic.reduce.pitch_yaw_equations()
    out = []
    for name, expr in pair.coefficients.items():
        letter, axis = name.split("_")
        sym = sp.Symbol(f"{letter}_{{\\{axis}}}")
        out.append(
            DerivedEquation(
                key=f"pair-{name}",
                title=f"Coupled pitch/yaw coefficient ${sp.latex(sym)}$",
                source="seed 004 Eqs. 1-2",
                lhs=sym,
                rhs=expr,
            )
        )
    return out


def _complex_equations() -> list[DerivedEquation]:
    out = []
    groups = (
        (
            "hc",
            symbolic.reduce.complex_aoa_equation(),
            (r"\bar A", r"\bar B", r"\bar C"),
            "seed 001 Eq. 1",
        ),
        (
            "thesis-principal",
            symbolic.reduce.principal_axis_equation(),
            ("E_P", "F_P", "G_P"),
            "thesis Eq. 2-20",
        ),
        (
            "thesis-geometric",
            symbolic.reduce.geometric_axis_equation(),
            ("E", "F", "G"),
            "thesis Eq. 2-23",
        ),
    )
    for prefix, eq, names, source in groups:
        for label, expr in zip(names, (eq.A, eq.B, eq.C), strict=True):
            out.append(
                DerivedEquation(
                    key=f"{prefix}-{label.replace(chr(92), '').replace(' ', '')}",
                    title=f"Complex angle-of-attack coefficient ${label}$",
                    source=source,
                    lhs=sp.Symbol(label),
                    rhs=expr,
                )
            )
    return out


def _roll_equations() -> list[DerivedEquation]:
    equation = symbolic.reduce.roll_equation()
    return [
        DerivedEquation(
            key="roll-pdot",
            title="Roll acceleration with products of inertia",
            source="seed 001 Eq. 6",
            lhs=SYM.pdot,
            rhs=equation.pdot_generic,
        ),
        DerivedEquation(
            key="roll-MX",
            title="External roll moment about the c.g.",
            source="thesis Eq. 2-10; seed 001 Eq. 6",
            lhs=SYM.M_X,
            rhs=equation.M_X,
        ),
    ]


def _trim_equations() -> list[DerivedEquation]:
    return [
        DerivedEquation(
            key="trim-xi",
            title="Quasi-steady trim of the complex angle of attack",
            source="seed 001 Eqs. 2-3",
            lhs=sp.Symbol(r"\xi_T"),
            rhs=symbolic.trim.trim_symbolic(),
        ),
        DerivedEquation(
            key="trim-ratio",
            title="Trim in ratio form (λ, μ, reference trims)",
            source="seed 001 Eqs. 3-4; thesis Eq. 3-1",
            lhs=sp.Symbol(r"\xi_T"),
            rhs=symbolic.trim.ratio_form(),
        ),
    ]


def _quartic_equations() -> list[DerivedEquation]:
    q = symbolic.pitch_yaw.characteristic_quartic()
    names = {"c": "c", "f": "f", "k": "k", "l": r"\ell"}
    out = [
        DerivedEquation(
            key=f"quartic-{k}",
            title=f"Quartic coefficient ${names[k]}$",
            source="seed 004 Eq. 7",
            lhs=sp.Symbol(names[k]),
            rhs=v,
        )
        for k, v in q.items()
    ]
    b = symbolic.modes.static_boundary()
    out.append(
        DerivedEquation(
            key="static-ell-ratio",
            title="Static criterion in (λ_p, G)",
            source="seed 004 Eq. 40",
            lhs=sp.Symbol(r"\ell'"),
            rhs=b["ell_over_factor"],
        )
    )
    for k, root in enumerate(b["roots"], 1):
        out.append(
            DerivedEquation(
                key=f"static-boundary-{k}",
                title=f"Static-instability boundary, root {k}",
                source="seed 004 Eq. 41",
                lhs=sp.Symbol(f"\\lambda_{{p,{k}}}^2"),
                rhs=root,
            )
        )
    return out


def _amplification_equations() -> list[DerivedEquation]:
    a = symbolic.roll.amplification_symbolic()
    return [
        DerivedEquation(
            key="glover-G",
            title="Roll amplification factor G",
            source="seed 000 Eq. 11",
            lhs=sp.Symbol("G"),
            rhs=a.G,
        )
    ]


def _ball_equations() -> list[DerivedEquation]:
    form = symbolic.ball_reductions.ball_trim_form()
    near = symbolic.ball_reductions.near_steady_ball_equation()
    sol = symbolic.ball_race.equilibrium_solution()
    flap_race = symbolic.flap.flap_stiffness()
    return [
        DerivedEquation(
            key="ball-H",
            title="Ball amplitude factor H",
            source="thesis Eq. 4-25",
            lhs=sp.Symbol("H"),
            rhs=form.H,
        ),
        DerivedEquation(
            key="ball-K",
            title="Ball stiffness K",
            source="thesis Eq. 4-23",
            lhs=sp.Symbol("K"),
            rhs=near.K,
        ),
        DerivedEquation(
            key="ball-damping",
            title="Race damping of the ball equation",
            source="thesis Eqs. 4-21, 4-23",
            lhs=sp.Symbol("c_h"),
            rhs=near.damping,
        ),
        DerivedEquation(
            key="ball-N2",
            title="Ball equilibria: N²",
            source="thesis Eq. 4-27",
            lhs=sp.Symbol("N^2"),
            rhs=sol.N_squared,
        ),
        DerivedEquation(
            key="ball-restoring",
            title="Ball restoring term at the equilibrium",
            source="thesis Eq. 4-31",
            lhs=sp.Symbol("R'_M"),
            rhs=sol.stiffness,
        ),
        DerivedEquation(
            key="flap-K",
            title="Ball-race stiffness with the flap term",
            source="thesis Eq. C-6",
            lhs=sp.Symbol("K_f"),
            rhs=flap_race["K"],
        ),
    ]


def _autorotation_equations() -> list[DerivedEquation]:
    x = symbolic.fixed_plane.FP
    magnus, flap, aligned = (
        symbolic.fixed_plane.steady_state_magnus(),
        symbolic.fixed_plane.steady_state_flap(),
        symbolic.fixed_plane.steady_state_aligned(),
    )
    V, _inputs = symbolic.fixed_plane.descent_velocity_expr()
    cubic = symbolic.fixed_plane.characteristic_cubic()
    lam1, lam2 = symbolic.fixed_plane.approximate_roots()
    psi, sin = sp.Symbol(r"\dot\psi_{ss}"), sp.Symbol(r"\sin\theta_{ss}")
    out = [
        DerivedEquation(
            key="brunk-eq1",
            title="Magnus autorotation: azimuth rate",
            source="seed 003 Eq. 1",
            lhs=psi,
            rhs=magnus.psidot,
        ),
        DerivedEquation(
            key="brunk-eq2",
            title="Magnus autorotation: attitude",
            source="seed 003 Eq. 2",
            lhs=sin,
            rhs=magnus.sin_theta,
        ),
        DerivedEquation(
            key="brunk-eq2a",
            title="Spin aligned with the velocity, p = −ψ̇ sin θ",
            source="seed 003 Eq. 2a",
            lhs=sin,
            rhs=aligned.sin_theta,
        ),
        DerivedEquation(
            key="brunk-eq3",
            title="Flap autorotation: yaw rate",
            source="seed 003 Eq. 3",
            lhs=sp.Symbol("r_{ss}"),
            rhs=flap.r,
        ),
        DerivedEquation(
            key="brunk-eq4",
            title="Flap autorotation: attitude",
            source="seed 003 Eq. 4",
            lhs=sin,
            rhs=flap.sin_theta,
        ),
        DerivedEquation(
            key="brunk-descent",
            title="Equilibrium vertical descent velocity",
            source="seed 003 §VI",
            lhs=x.V,
            rhs=V,
        ),
    ]
    for k, c in enumerate(cubic[1:], 1):
        out.append(
            DerivedEquation(
                key=f"brunk-cubic-{k}",
                title=f"Characteristic cubic, c_{k}",
                source="seed 003 App. III (linearised two-moment equations)",
                lhs=sp.Symbol(f"c_{k}"),
                rhs=c,
            )
        )
    out += [
        DerivedEquation(
            key="brunk-eq7",
            title="Approximate yaw-rate root",
            source="seed 003 Eq. 7",
            lhs=sp.Symbol(r"\lambda_1"),
            rhs=lam1,
        ),
        DerivedEquation(
            key="brunk-eq8",
            title="Approximate pitch roots",
            source="seed 003 Eq. 8",
            lhs=sp.Symbol(r"\lambda_{2,3}"),
            rhs=lam2,
        ),
    ]
    return out


_SECTIONS: tuple[tuple[str, Callable[[], list[DerivedEquation]]], ...] = (
    ("Coupled pitch and yaw equations", _pair_equations),
    ("Complex angle-of-attack equations", _complex_equations),
    ("Roll equation", _roll_equations),
    ("Quasi-steady trim", _trim_equations),
    ("Characteristic quartic and the static boundary", _quartic_equations),
    ("Roll amplification", _amplification_equations),
    ("Mass in a race and flap", _ball_equations),
    ("Large-angle autorotation", _autorotation_equations),
)


def derived_equations() -> list[tuple[str, list[DerivedEquation]]]:
    """Derive every equation symrv exports, grouped by section.

    Returns
    -------
    list of (str, list of DerivedEquation)
        Section title and its equations, in a fixed order.

    Examples
    --------
    >>> sections = derived_equations()  # doctest: +SKIP
    >>> [title for title, _ in sections][:2]  # doctest: +SKIP
    ['Coupled pitch and yaw equations', 'Complex angle-of-attack equations']
    """
    return [(title, build()) for title, build in _SECTIONS]


def standalone(body: Sequence[str], title: str, *, generator: str = "its symbolic model") -> str:
    r"""Return a complete LaTeX document around ``body``.

    The preamble is the one every document of symrv uses (article, 10 pt,
    ``amsmath``, ``amssymb``, 2 cm margins): it compiles with pdfLaTeX and
    LuaLaTeX alike.

    Parameters
    ----------
    body : sequence of str
        Lines of LaTeX between ``\begin{document}`` and ``\end{document}``.
    title : str
        The document's title (plain text, see :func:`text_latex`).
    generator : str, optional
        What wrote it, named in the do-not-edit header.

    Returns
    -------
    str
        The document source, ending in a newline.

    Examples
    --------
    >>> print(standalone([r"$x^2$"], "A square").splitlines()[-2])
    $x^2$
    """
    lines = [
        f"% Autogenerated by symrv from {generator} - do not edit.",
        r"\documentclass[10pt]{article}",
        r"\usepackage{amsmath,amssymb}",
        r"\usepackage[margin=2cm]{geometry}",
        r"\allowdisplaybreaks",
        rf"\title{{{text_latex(title)}}}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        *body,
        r"\end{document}",
    ]
    return "\n".join(lines) + "\n"


def document(sections: Sequence[tuple[str, Sequence[DerivedEquation]]] | None = None) -> str:
    r"""Return a complete, compilable LaTeX document of the derived equations.

    Parameters
    ----------
    sections : sequence, optional
        Output of :func:`derived_equations` (derived afresh when omitted).

    Returns
    -------
    str
        The document source; deterministic for the same expressions.

    Examples
    --------
    >>> document([]).splitlines()[1]
    '\\documentclass[10pt]{article}'
    """
    sections = derived_equations() if sections is None else sections
    body = [
        "Every equation below is derived by symrv from one symbolic 6-DOF rigid-body",
        "model with its aerodynamic and asymmetry terms; the reduction and its",
        "truncation rule are stated in the symrv.symbolic.reduce documentation.",
        "",
    ]
    for title, eqs in sections:
        body.append(rf"\section{{{text_latex(title)}}}")
        for eq in eqs:
            body.append(rf"\paragraph{{{text_latex(eq.title)}}} ({text_latex(eq.source)})")
            body.extend(aligned_equation(eq.lhs, eq.rhs))
            body.append("")
    return standalone(body, "Equations derived by symrv")


def write_document(path: str | os.PathLike[str]) -> Path:
    """Derive all equations and write the LaTeX document atomically.

    Parameters
    ----------
    path : path-like
        Destination ``.tex`` file.

    Returns
    -------
    pathlib.Path
        The written file.

    Examples
    --------
    >>> write_document("derivations.tex")  # doctest: +SKIP
    PosixPath('derivations.tex')
    """
    return atomic_write_text(path, document())
