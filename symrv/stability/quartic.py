r"""The four roots of a real quartic in closed form (Ferrari, seed 004 Eqs. 19–25).

:func:`quartic_roots` solves :math:`a_0 m^4 + c m^3 + f m^2 + k m + \ell`
(coefficients highest power first) by the depressed quartic and Ferrari's
resolvent cubic, evaluated with the numerical care described in its Notes
(scaling by a power of two, cancellation-free quadratics, the reversed
quartic for small roots, Newton/Bairstow polishing). Not numpy.roots.
"""

from __future__ import annotations

__all__ = ["quartic_roots"]

import cmath
import itertools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from symrv.stability._coefficients import _float_coefficients


def _quadratic_roots(b: float, c: float) -> tuple[complex, complex]:
    """Roots of z² + b z + c (real b, c) without cancellation."""
    disc = b * b - 4.0 * c
    if disc >= 0.0:
        q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
        if q == 0.0:
            return 0j, 0j
        return complex(q), complex(c / q)
    re = -0.5 * b
    im = 0.5 * math.sqrt(-disc)
    return complex(re, im), complex(re, -im)


def _cubic_roots(B: float, C: float, D: float) -> list[complex]:
    """Roots of x³ + B x² + C x + D (real coefficients), Cardano / trigonometric form."""
    q = (B * B - 3.0 * C) / 9.0
    r = (B * (2.0 * B * B - 9.0 * C) + 27.0 * D) / 54.0
    shift = B / 3.0
    if q > 0.0 and r * r < q * q * q:
        # three real roots: Viète's trigonometric form
        sq = math.sqrt(q)
        cos_arg = max(-1.0, min(1.0, r / (sq * sq * sq)))
        theta = math.acos(cos_arg)
        return [
            complex(-2.0 * sq * math.cos((theta + 2.0 * math.pi * j) / 3.0) - shift)
            for j in range(3)
        ]
    # one real root (or a multiple one): Cardano
    big = -math.copysign(1.0, r) * (abs(r) + math.sqrt(max(r * r - q * q * q, 0.0))) ** (1 / 3)
    small = q / big if big != 0.0 else 0.0
    re = -0.5 * (big + small) - shift
    im = 0.5 * math.sqrt(3.0) * (big - small)
    return [complex(big + small - shift), complex(re, im), complex(re, -im)]


def _resolvent_root(lam: float, Q: float, gam: float) -> tuple[float, float]:
    """Largest real root a of seed 004 Eq. 25 and the product P of the other two.

    a³ + 2Λa² + (Λ² − 4Γ)a − Q² = 0 (Q ≠ 0). Returns (a, P), Q² = a·P.
    The root of largest modulus comes from the closed form (refined by guarded
    Newton steps); the other two from Vieta (product Q²/a_big, sum −2Λ − a_big)
    by the cancellation-free quadratic formula, so that every root keeps its
    relative accuracy when the roots differ widely in size.
    """
    B, C, D = 2.0 * lam, lam * lam - 4.0 * gam, -Q * Q
    roots = _cubic_roots(B, C, D)
    big = max(roots, key=abs)
    scale = abs(big)
    if abs(big.imag) > 1e-7 * scale:
        # two complex roots of equal modulus and one real root: a = Q²/|big|²
        norm2 = big.real * big.real + big.imag * big.imag
        return -D / norm2, norm2
    x = big.real

    def cubic(y: float) -> tuple[float, float]:
        return ((y + B) * y + C) * y + D, (3.0 * y + 2.0 * B) * y + C

    for _ in range(2):
        val, der = cubic(x)
        if val == 0.0 or der == 0.0:
            break
        cand = x - val / der
        if abs(cubic(cand)[0]) < abs(val):
            x = cand
        else:
            break
    if x == 0.0:
        return 0.0, 0.0
    # the other two roots: y² − S y + P = 0
    S, P = -B - x, -D / x
    y1, y2 = _quadratic_roots(-S, P)
    if x > 0.0:
        return x, P
    # x < 0: the non-negative root is one of y1, y2 (complex only by round-off)
    y_hi, y_lo = (y1, y2) if y1.real >= y2.real else (y2, y1)
    if abs(y_hi.imag) > 0.0:
        # a near-double pair split by round-off: both ≈ its real part
        return max(y_hi.real, 0.0), max(x * y_hi.real, 0.0)
    return max(y_hi.real, 0.0), max(x * y_lo.real, 0.0)


def _depressed_roots(lam: float, Q: float, gam: float) -> list[complex]:
    """Roots of z⁴ + Λz² + Qz + Γ (seed 004 Eq. 20) by Ferrari (Eqs. 21–25)."""
    if Q == 0.0:
        # biquadratic: w = z², w² + Λw + Γ = 0
        w1, w2 = _quadratic_roots(lam, gam)
        out = []
        for w in (w1, w2):
            r = cmath.sqrt(w)
            out.extend([r, -r])
        return out
    a, prod = _resolvent_root(lam, Q, gam)
    s = math.sqrt(a)
    # Q/(2√a) written as sign(Q)·√P/2 (P = Q²/a): finite as a → 0
    t = math.copysign(0.5 * math.sqrt(prod), Q)
    # h = (Λ + a)/2; when a ≈ −Λ this cancels, and h² = Γ + t² (the resolvent
    # cubic itself) gives its size without cancellation when Γ ≥ 0
    h = 0.5 * (lam + a)
    if gam >= 0.0 and abs(lam + a) < 0.5 * max(abs(lam), abs(a)):
        h = math.copysign(math.sqrt(gam + t * t), h)
    # z² + s z + β and z² − s z + γ with β = h − t, γ = h + t, βγ = Γ (Eqs. 21–24)
    if (h >= 0.0) == (t >= 0.0):
        gamma_ = h + t
        beta = gam / gamma_ if gamma_ != 0.0 else h - t
    else:
        beta = h - t
        gamma_ = gam / beta if beta != 0.0 else h + t
    return [*_quadratic_roots(s, beta), *_quadratic_roots(-s, gamma_)]


def _scale_exponent(coeffs: Sequence[float]) -> int | None:
    """Exponent e with 2**e ≈ max |a_i|^(1/i), a bound on the roots; None if all zero."""
    exps = [math.frexp(v)[1] / i for i, v in enumerate(coeffs, start=1) if v != 0.0]
    if not exps:
        return None
    return round(max(exps))


def _scaled(coeffs: Sequence[float], e: int) -> tuple[float, ...]:
    """Coefficients of the monic polynomial in w = x / 2**e (exact: powers of two)."""
    return tuple(math.ldexp(v, -e * i) for i, v in enumerate(coeffs, start=1))


def _ferrari(c: float, f: float, k: float, ell: float) -> list[complex]:
    """Closed-form roots of w⁴ + c w³ + f w² + k w + ℓ (seed 004 Eqs. 19–25)."""
    e = _scale_exponent((c, f, k, ell))
    if e is None:
        return [0j] * 4
    c, f, k, ell = _scaled((c, f, k, ell), e)
    # Eq. 19/20: m = z − c/4 removes the cubic term
    t = 0.25 * c
    lam = f - 6.0 * t * t
    Q = k - 2.0 * t * (f - 4.0 * t * t)
    gam = ell - t * (k - t * (f - 3.0 * t * t))
    z = _depressed_roots(lam, Q, gam)
    return [complex(math.ldexp((zi - t).real, e), math.ldexp((zi - t).imag, e)) for zi in z]


def _horner(w: complex, coeffs: Sequence[float]) -> tuple[complex, complex]:
    """Value and derivative of the monic polynomial w^n + a1 w^(n−1) + … + an."""
    p, dp = 1.0 + 0j, 0j
    for a in coeffs:
        dp = dp * w + p
        p = p * w + a
    return p, dp


def _bairstow(coeffs: Sequence[float], u: float, v: float) -> tuple[float, float]:
    """At most two Bairstow steps refining the real factor x² + u x + v of ``coeffs``.

    Newton's method on the remainder of the division of the monic polynomial
    by the factor; it converges quadratically to the factor even when its two
    roots coincide (where Newton's method on single roots slows down). A step
    is kept only when it lowers the remainder.
    """
    a = [1.0, *coeffs]
    n = len(a) - 1

    def divide(u: float, v: float) -> tuple[list[float], list[float], float]:
        b = [0.0] * (n + 1)
        c = [0.0] * (n + 1)
        for j in range(n + 1):
            b[j] = a[j] - u * (b[j - 1] if j >= 1 else 0.0) - v * (b[j - 2] if j >= 2 else 0.0)
        for j in range(n):
            c[j] = b[j] - u * (c[j - 1] if j >= 1 else 0.0) - v * (c[j - 2] if j >= 2 else 0.0)
        size = sum(abs(x) for x in a)
        return b, c, (abs(b[n - 1]) + abs(b[n])) / size

    b, c, res = divide(u, v)
    for _ in range(2):
        if res == 0.0:
            break
        det = c[n - 2] * c[n - 2] - c[n - 3] * c[n - 1]
        if det == 0.0:
            break
        du = (b[n - 1] * c[n - 2] - b[n] * c[n - 3]) / det
        dv = (b[n] * c[n - 2] - b[n - 1] * c[n - 1]) / det
        b2, c2, res2 = divide(u + du, v + dv)
        if not res2 < res:
            break
        u, v, b, c, res = u + du, v + dv, b2, c2, res2
    return u, v


def _polish(roots: list[complex], coeffs: Sequence[float]) -> list[complex]:
    """At most two guarded Newton steps per root on the monic polynomial ``coeffs``.

    A step is kept only when it lowers |P| and is shorter than half the
    distance to the nearest other root; conjugate pairs stay exactly
    conjugate (the upper root is polished, the lower one is its conjugate).
    Two roots closer than 10⁻⁵ of their size that form a real quadratic
    factor (two real roots, or a conjugate pair) are refined together as that
    factor by Bairstow's method (:func:`_bairstow`) instead.
    """
    n = len(roots)
    out = list(roots)
    done = [False] * n
    for i in range(n):
        for j in range(i + 1, n):
            x, y = out[i], out[j]
            real_pair = x.imag == 0.0 and y.imag == 0.0
            conjugate_pair = x.imag != 0.0 and y == x.conjugate()
            if done[i] or done[j] or not (real_pair or conjugate_pair):
                continue
            if abs(x - y) > 1e-5 * max(abs(x), abs(y)) or n < 3:
                continue
            u, v = _bairstow(coeffs, -(x + y).real, (x * y).real)
            out[i], out[j] = _quadratic_roots(u, v)
            done[i] = done[j] = True
    for i in range(n):
        if done[i]:
            continue
        w = out[i]
        partner = None
        if w.imag != 0.0:
            conj = w.conjugate()
            partner = min(
                (j for j in range(n) if j != i and not done[j]),
                key=lambda j: abs(out[j] - conj),
                default=None,
            )
            if partner is not None and abs(out[partner] - conj) > 1e-8 * abs(w):
                partner = None
        gap = min((abs(w - out[j]) for j in range(n) if j not in (i, partner)), default=math.inf)
        for _ in range(2):
            p, dp = _horner(w, coeffs)
            if p == 0 or dp == 0:
                break
            step = p / dp
            cand = w - step
            if w.imag == 0.0:
                cand = complex(cand.real, 0.0)
            if abs(step) < 0.5 * gap and abs(_horner(cand, coeffs)[0]) < abs(p):
                w = cand
            else:
                break
        out[i] = w
        done[i] = True
        if partner is not None:
            out[partner] = w.conjugate()
            done[partner] = True
    return out


def _vieta_error(roots: Sequence[complex], coeffs: Sequence[float]) -> float:
    """Backward error of a root set: how well Π(w − r) reproduces each coefficient.

    For j = 1..n the elementary symmetric function e_j of the roots must equal
    (−1)^j a_j; the mismatch is measured relative to the sum of the moduli of
    the products that form e_j (the size of its rounding error).
    """
    if not all(cmath.isfinite(x) for x in roots):
        return math.inf
    worst = 0.0
    for j, a in enumerate(coeffs, start=1):
        total, size = 0j, 0.0
        for subset in itertools.combinations(roots, j):
            prod = math.prod(subset)
            total += prod
            size += abs(prod)
        mismatch = abs(total - (-1) ** j * a)
        if mismatch == 0.0:
            continue
        if size == 0.0 or not math.isfinite(mismatch / size):
            return math.inf
        worst = max(worst, mismatch / size)
    return worst


def _closed_under_conjugation(roots: Sequence[complex]) -> bool:
    return all(x.imag == 0.0 or roots.count(x.conjugate()) == roots.count(x) for x in roots)


def _splices(
    large: Sequence[complex], small: Sequence[complex], coeffs: Sequence[float]
) -> list[list[complex]]:
    """Root sets that combine the direct and the reversed closed forms.

    ``large`` (from the direct form, accurate for the large roots) sorted by
    decreasing modulus, ``small`` (from the reversed form, accurate for the
    small roots) by increasing modulus. A splice takes the j largest roots of
    ``large`` and the i smallest of ``small``; when i + j < n the one or two
    roots in between (accurate in neither form when the roots span more than
    about 1/eps) follow by deflation with Vieta's formulas. For a remaining
    pair x² − σx + π next to chosen roots with sum S and product P (quartic):
    π = ℓ/P and σ from whichever of e1 = S + σ, e2 = P + Sσ + π or
    e3 = Pσ + Sπ is free of cancellation (all three are offered; the caller
    keeps the best set). A single remaining root is (−1)^n a_n / Π(chosen)
    or −a1 − Σ(chosen). Splices that would separate a conjugate pair are
    skipped.
    """
    n = len(coeffs)
    a1, an = coeffs[0], coeffs[-1]
    # elementary symmetric functions of all the roots
    e = [(-1) ** (j + 1) * coeffs[j] for j in range(n)]
    out = []
    for j in range(1, n):
        for i in range(1, n - j + 1):
            if n - i - j > 2:
                continue
            head, tail = list(large[:j]), list(small[:i])
            if not (_closed_under_conjugation(head) and _closed_under_conjugation(tail)):
                continue
            chosen = head + tail
            if not all(cmath.isfinite(x) for x in chosen):
                continue
            if len(chosen) == n:
                out.append(chosen)
                continue
            total = sum(chosen).real
            prod = math.prod(chosen).real
            if prod == 0.0:
                continue
            if len(chosen) == n - 1:
                out.append([*chosen, complex((-1) ** n * an / prod)])
                out.append([*chosen, complex(-a1 - total)])
                continue
            # n == 4, two chosen roots: the remaining factor x² − σx + π
            pi_ = an / prod
            sigmas = [e[0] - total, (e[2] - total * pi_) / prod]
            if total != 0.0:
                sigmas.append((e[1] - prod - pi_) / total)
            for sigma in sigmas:
                if math.isfinite(sigma):
                    out.append([*chosen, *_quadratic_roots(-sigma, pi_)])
    return out


def _reversed_roots(coeffs: tuple[float, ...]) -> list[complex]:
    """Roots x of the monic cubic or quartic ``coeffs`` from the reversed polynomial.

    The reversed polynomial a_n y^n + … + a1 y + 1 (roots y = 1/x) is made
    monic and scaled, y = 2^g u, with the quotients formed from mantissas and
    exponents so that nothing overflows; Ferrari's form gives u, and
    x = 2^(−g)/u. Accurate for the small roots x. A root lost to the range of
    floating point (u = 0) comes back as an infinite x, sorted last.
    """
    n = len(coeffs)
    an = coeffs[-1]
    m_an, e_an = math.frexp(an)
    # reversed monic coefficients r_i = coeffs[n-2-i]/an (i < n-1) and r_(n-1) = 1/an,
    # as (mantissa quotient, binary exponent)
    parts = []
    for i in range(n):
        num = coeffs[n - 2 - i] if i < n - 1 else 1.0
        m_num, e_num = math.frexp(num)
        parts.append((m_num / m_an, e_num - e_an))
    logs = [(math.log2(abs(m)) + e) / (i + 1) for i, (m, e) in enumerate(parts) if m != 0.0]
    g = round(max(logs))
    scaled = tuple(math.ldexp(m, e - g * (i + 1)) for i, (m, e) in enumerate(parts))
    inv = sorted(_ferrari(*(scaled + (0.0,) * (4 - n))), key=abs, reverse=True)[:n]
    out = []
    for u in inv:
        if u == 0:
            out.append(complex(math.inf, 0.0))
            continue
        y = 1.0 / u
        try:
            out.append(complex(math.ldexp(y.real, -g), math.ldexp(y.imag, -g)))
        except OverflowError:
            out.append(complex(math.inf, 0.0))
    return sorted(out, key=abs)


def _roots_nonzero_constant(coeffs: tuple[float, ...]) -> list[complex]:
    """Roots of a monic cubic or quartic with a non-zero constant term, roots of order one.

    The direct Ferrari form, the same form on the reversed polynomial (roots
    1/x) and their splices are polished and the set that reproduces the
    coefficients best (:func:`_vieta_error`) is returned. A cubic is solved as
    the quartic x·(cubic), whose extra root (the one nearest 0) is dropped.
    """
    n = len(coeffs)
    quartic = coeffs + (0.0,) * (4 - n)
    direct = sorted(_ferrari(*quartic), key=abs, reverse=True)[:n]
    candidates = [direct] if _closed_under_conjugation(direct) else []
    reverse = _reversed_roots(coeffs)
    if all(cmath.isfinite(x) for x in reverse) and _closed_under_conjugation(reverse):
        candidates.append(reverse)
    candidates.extend(_splices(direct, reverse, coeffs))
    if not candidates:
        candidates = [direct]
    polished = [_polish(r, coeffs) for r in candidates]
    return min(polished, key=lambda r: _vieta_error(r, coeffs))


def quartic_roots(coeffs: Sequence[Any]) -> np.ndarray:
    r"""The four roots of a real quartic in closed form (Ferrari).

    Follows seed 004: the substitution :math:`m = z - c/4` (Eq. 19) gives the
    depressed quartic :math:`z^4 + \Lambda z^2 + Qz + \Gamma = 0` (Eq. 20)
    with :math:`\Lambda = f - 6(c/4)^2`,
    :math:`Q = 8(c/4)^3 - 2f(c/4) + k`,
    :math:`\Gamma = \ell - k(c/4) + f(c/4)^2 - 3(c/4)^4`; a root a of
    Ferrari's resolvent cubic
    :math:`a^3 + 2\Lambda a^2 + (\Lambda^2 - 4\Gamma)a - Q^2 = 0` (Eq. 25)
    splits it into the quadratics
    :math:`z^2 \pm \sqrt a\,z + (\Lambda + a)/2 \mp Q/(2\sqrt a)`
    (Eqs. 21–24), whose roots are Eqs. 23–24.

    Parameters
    ----------
    coeffs : sequence of 5 numbers
        Real coefficients :math:`[a_0, c, f, k, \ell]` of
        :math:`a_0 m^4 + c m^3 + f m^2 + k m + \ell`, highest power first;
        :math:`a_0 \ne 0` (the polynomial is divided by it).

    Returns
    -------
    numpy.ndarray
        Four complex roots (complex128), ordered by decreasing modulus, the
        upper root of a conjugate pair first. Complex roots come in exactly
        conjugate pairs and real roots have a zero imaginary part.

    Raises
    ------
    ValueError
        Not exactly five coefficients, leading coefficient zero, NaN/infinite
        or complex values, or coefficients whose quotients by the leading one
        overflow a float.
    TypeError
        Non-numeric coefficients.

    Notes
    -----
    The roots come from the closed form; the numerical care is in how it is
    evaluated:

    - The polynomial is scaled by an exact power of two, :math:`m = 2^e w`,
      so that its roots are of order one (no overflow or underflow in Λ²,
      Q², Γ for very large or very small roots).
    - Resolvent cubic: its root of largest modulus comes from Viète's
      trigonometric form (three real roots) or Cardano's formula (one real
      root), refined by at most two guarded Newton steps on the cubic; the
      other two from Vieta (product :math:`Q^2/a_1`, sum
      :math:`-2\Lambda - a_1`) by the cancellation-free quadratic formula, so
      every resolvent root keeps its relative accuracy when the slow and fast
      modes are far apart. The root used is the largest real one, which is
      ≥ 0 for a real quartic (> 0 when Q ≠ 0).
    - :math:`Q/(2\sqrt a)` is evaluated as :math:`\operatorname{sign}(Q)\sqrt P/2`
      with P the product of the other two resolvent roots (equal, since
      :math:`Q^2 = aP`); it stays finite as a → 0. Q = 0 exactly is solved as
      a biquadratic in :math:`z^2`.
    - Of the quadratic constants β, γ (β + γ = Λ + a, βγ = Γ) the one without
      cancellation is computed directly and the other as Γ divided by it;
      when a ≈ −Λ, :math:`h = (\Lambda + a)/2` is taken from
      :math:`h^2 = \Gamma + Q^2/(4a)` instead. Each quadratic is solved by the
      cancellation-free formula.
    - The shift c/4 swamps roots much smaller than c. The same closed form is
      therefore also applied to the reversed quartic
      :math:`\ell w^4 + k w^3 + f w^2 + c w + 1` (roots 1/m, scaled without
      overflow), which is accurate for the small roots, and the large roots of
      the direct form are spliced with the small roots of the reversed one;
      roots in between (when the roots span more than about 1/eps) follow by
      deflation with Vieta's formulas. Of these candidate sets the one that
      reproduces the coefficients best (componentwise backward error of
      Vieta's formulas) is returned.
    - Exact zero roots (ℓ = 0, …) are split off exactly; the rest is solved as
      above (a cubic as the quartic x·cubic).
    - Polishing: every root gets at most two Newton steps on the original
      (scaled) quartic, kept only when they reduce the residual and stay well
      inside the distance to the nearest other root; two roots closer than
      10⁻⁵ of their size that form a real quadratic factor get at most two
      Bairstow steps on that factor instead (Newton's method slows down at a
      double root, Bairstow's does not). This removes round-off only: the
      closed form has already found the roots (without polishing they agree
      with numpy.roots to better than 1e-12 of the largest root on
      well-separated roots). Conjugate pairs stay exactly conjugate.

    Repeated roots are found to the accuracy the coefficients allow (about
    :math:`\epsilon^{1/j}` relative for a j-fold root, as for any method).

    Examples
    --------
    >>> import numpy as np
    >>> np.sort_complex(quartic_roots([1, 0, -5, 0, 4]))   # (m² − 1)(m² − 4)
    array([-2.+0.j, -1.+0.j,  1.+0.j,  2.+0.j])
    """
    a0, a1, a2, a3, a4 = _float_coefficients(coeffs, "quartic_roots", 4)
    # divide by a0 in two exact-then-rounded steps (power of two first), so
    # that a tiny or huge a0 alone does not overflow the quotients
    shift = -math.frexp(a0)[1]
    a0 = math.ldexp(a0, shift)
    normalised = []
    for name, v in zip(("c", "f", "k", "l"), (a1, a2, a3, a4), strict=True):
        try:
            q = math.ldexp(v, shift) / a0
        except OverflowError:
            q = math.inf
        if not math.isfinite(q):
            raise ValueError(
                f"quartic_roots: normalised coefficient {name} (divided by the leading "
                "coefficient) overflows a float"
            )
        normalised.append(q)
    e = _scale_exponent(normalised)
    if e is None:
        return np.zeros(4, dtype=complex)
    scaled = list(_scaled(normalised, e))
    zeros = 0
    while scaled and scaled[-1] == 0.0:
        scaled.pop()
        zeros += 1
    if len(scaled) == 1:
        w = [complex(-scaled[0])]
    elif len(scaled) == 2:
        w = list(_quadratic_roots(scaled[0], scaled[1]))
    else:
        w = _roots_nonzero_constant(tuple(scaled))
    w += [0j] * zeros
    roots = np.array([complex(math.ldexp(x.real, e) + 0.0, math.ldexp(x.imag, e) + 0.0) for x in w])
    order = sorted(range(4), key=lambda i: (-abs(roots[i]), -roots[i].imag, roots[i].real))
    return roots[order]
