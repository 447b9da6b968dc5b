"""The thesis's printed characteristic equation of a ball equilibrium (seed 002, Eq. 4-30).

Typed from the OCR of thesis Eq. 4-30 (with 4-29's definitions), in the
structure symbols of :data:`symrv.symbolic.symbols.SYM`::

    (s² + E_R s + F_R)² (ρ s² + (h/m_b) s − KN) + (E_I s − F_I)² (ρ s² + (h/m_b) s − KN)
        + K H' (s² + E_R s + F_R) = 0,

with ``F = F_R + iF_I = ω²(C + iD)``, ``C = 1 − λ²``, ``D = μλ`` (thesis
3-1) and ``H' = −mρ(xp²/I + C_xo/(I' m_t d))``, which is ``−ω² h_0`` with
``h_0 = H(C² + D²)`` (thesis 4-25/4-29).  ``h/m_b`` is written ``c_h``.
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.symbols import SYM

#: Symbols not in the glossary: the Laplace variable and the ball's structure coefficients.
s, K, N, H = sp.symbols("s K N H", real=True)
lam, mu = SYM["lam"], SYM["mu"]
C = 1 - lam**2
D = mu * lam
F_R = SYM["omega2"] * C
F_I = SYM["omega2"] * D
P = s**2 + SYM["E_R"] * s + F_R
BALL = SYM["rho_b"] * s**2 + SYM["c_h"] * s - K * N
H_PRIME = -SYM["omega2"] * H * (C**2 + D**2)

#: Thesis Eq. 4-30 as printed.
PRINTED_4_30 = P**2 * BALL + (SYM["E_I"] * s - F_I) ** 2 * BALL + K * H_PRIME * P
