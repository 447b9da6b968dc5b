"""Titles and sources as LaTeX text: Unicode and LaTeX's special characters made safe."""

from __future__ import annotations

import pytest

from symrv.report.latex import text_latex


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "Trim in ratio form (λ, μ, reference trims)",
            r"Trim in ratio form ($\lambda$, $\mu$, reference trims)",
        ),
        ("Static criterion in (λ_p, G)", r"Static criterion in ($\lambda_{p}$, G)"),
        ("Ball equilibria: N²", r"Ball equilibria: $N^{2}$"),
        ("p = −ψ̇ sin θ", r"p = $-\dot{\psi}$ sin $\theta$"),
        ("Characteristic cubic, c_1", r"Characteristic cubic, $c_{1}$"),
        ("seed 003 §VI; Eqs. 3–4", r"seed 003 \S{}VI; Eqs. 3--4"),
        (
            "50% & #1 {x} ~ ^ \\",
            r"50\% \& \#1 \{x\} \textasciitilde{} \textasciicircum{} \textbackslash{}",
        ),
        ("coefficient $A_{\\alpha}$ of x_cg", r"coefficient $A_{\alpha}$ of $x_{cg}$"),
        ("Ω and Λ", r"$\Omega$ and $\Lambda$"),
        ("a lone _ stays text", r"a lone \_ stays text"),
    ],
)
def test_text_latex(text, expected):
    assert text_latex(text) == expected


def test_a_character_without_latex_is_refused_by_name():
    with pytest.raises(ValueError, match=r"no LaTeX for '∂' \(U\+2202\) in 'd∂'"):
        text_latex("d∂")


def test_an_unclosed_math_span_is_refused():
    with pytest.raises(ValueError, match="unclosed"):
        text_latex("a $x b")
