"""Compare a program's printed output with the output a document shows.

Words and punctuation must match exactly (whitespace runs are folded);
numbers must agree to a relative tolerance, or to one unit of the last digit
the document prints, because the last digits of a floating-point result
differ between CPUs, BLAS kernels and thread counts while the physics does
not.
"""

from __future__ import annotations

import re

__all__ = ["NUMBER", "compare_printed", "last_digit_unit", "split_numbers"]

#: A decimal number as Python and NumPy print it (sign, digits, fraction, exponent).
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def last_digit_unit(token: str) -> float:
    """The value of one unit in the last printed place of ``token``, a match of
    :data:`NUMBER` (``"0.0308"`` → 1e-4, ``"1.5e-3"`` → 1e-4, ``"12"`` → 1)."""
    mantissa, _, exponent = token.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (int(exponent or 0) - decimals)


def split_numbers(text: str) -> tuple[list[str], list[float]]:
    """Split ``text`` into its non-numeric pieces (whitespace folded) and its numbers.

    Parameters
    ----------
    text : str
        Printed output.

    Returns
    -------
    tuple
        ``(pieces, numbers)``: ``len(pieces) == len(numbers) + 1``.
    """
    pieces, tokens = _split(text)
    return pieces, [float(t) for t in tokens]


def _split(text: str) -> tuple[list[str], list[str]]:
    pieces, tokens, last = [], [], 0
    for match in NUMBER.finditer(text):
        pieces.append(" ".join(text[last : match.start()].split()))
        tokens.append(match.group())
        last = match.end()
    pieces.append(" ".join(text[last:].split()))
    return pieces, tokens


def compare_printed(got: str, expected: str, *, rtol: float, atol: float = 0.0) -> list[str]:
    """Differences between printed output ``got`` and the documented ``expected``.

    Parameters
    ----------
    got, expected : str
        Printed outputs.
    rtol : float
        Relative tolerance on each number; a number also matches within one
        unit of the last digit the document prints (a rounded value whose
        true value moved across a rounding boundary).
    atol : float, optional
        Absolute tolerance on each number (for values printed near zero).

    Returns
    -------
    list of str
        One line per difference; empty when the outputs agree.
    """
    gp, gn = split_numbers(got)
    ep, tokens = _split(expected)
    en = [float(t) for t in tokens]
    if gp != ep:
        for k, (a, b) in enumerate(zip(gp, ep, strict=False)):
            if a != b:
                return [f"text differs after number {k}: printed {a!r}, documented {b!r}"]
        return [f"printed {len(gn)} numbers, documented {len(en)}"]
    problems = []
    for k, (a, b, token) in enumerate(zip(gn, en, tokens, strict=True)):
        if abs(a - b) > atol + rtol * abs(b) + last_digit_unit(token):
            problems.append(f"number {k}: printed {a!r}, documented {b!r}")
    return problems
