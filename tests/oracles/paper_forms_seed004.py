"""Seed 004's printed forms of Eqs. 8-9, 23-26, 43-45 and the biased-average example.

Typed from the seed (Hodapp, unsymmetrical stability derivatives), never used by symrv
itself; each function cites the equation it transcribes.  Symbols are passed in by the
caller, so this module imports nothing from symrv.

OCR notes (seed 004 text file): Eq. 25 reads "a³ + 2Λa² + [Λ² − 4Γ]a − Q² = 0"; Eq. 26
"−Λ + 2Γ^½ + Q²/(4Γ^½(−Λ + 2Γ^½))" (fragments "A+2T'" + ... (— At 20%)"); Eqs. 44-45
"ω_f = (ω_0 + Δω) + ω_A/[2(ω_0 + Δω)]", "ω_s = (ω_0 − Δω) + ω_A/[2(ω_0 − Δω)]".  Eq. 43 is
garbled beyond a literal reading: the legible fragments are "ω_s = ±p{", "(1 − λ_p²)",
"(I_Z − I_X)(I_Y − I_X)", "G" and "(I_Y − I_X)", and the text says it follows from
Eq. 34 with Eqs. 12-16 substituted and λ_p, λ_y ≈ 1.  :func:`eq43_slow_frequency` is the
reading consistent with those fragments (the report records it as an OCR erratum).
"""

from __future__ import annotations

import sympy as sp


def eq25_resolvent_cubic(a, Lam, Q, Gam) -> sp.Expr:
    """Seed 004 Eq. 25: ``a³ + 2Λa² + (Λ² − 4Γ)a − Q²``."""
    return a**3 + 2 * Lam * a**2 + (Lam**2 - 4 * Gam) * a - Q**2


def eq26_resolvent_root(Lam, Q, Gam) -> sp.Expr:
    """Seed 004 Eq. 26: ``a ≈ −Λ + 2Γ^½ + Q²/[4Γ^½(−Λ + 2Γ^½)]``."""
    g = sp.sqrt(Gam)
    return -Lam + 2 * g + Q**2 / (4 * g * (-Lam + 2 * g))


def eqs23_24_ferrari_roots(a, Lam, Q) -> list[sp.Expr]:
    """Seed 004 Eqs. 23-24: the four roots of Eq. 20 from a root ``a`` of Eq. 25."""
    ra = sp.sqrt(a)
    z12 = [(ra + sgn * sp.I * sp.sqrt(a + 2 * Lam + 2 * Q / ra)) / 2 for sgn in (1, -1)]
    z34 = [(-ra + sgn * sp.I * sp.sqrt(a + 2 * Lam - 2 * Q / ra)) / 2 for sgn in (1, -1)]
    return z12 + z34


def eq43_slow_frequency(p, lam_p, G, Ix, Iy, Iz) -> sp.Expr:
    """Seed 004 Eq. 43 (reading of the garbled print, see the module docstring), upper sign.

    ``ω_s ≈ ±(p/(Gλ_p²)) [(1 − λ_p²)(1 − G²λ_p²)(I_Z − I_X)(I_Y − I_X)]^½ / (I_Y + I_Z − I_X)``.
    """
    radicand = (1 - lam_p**2) * (1 - G**2 * lam_p**2) * (Iz - Ix) * (Iy - Ix)
    return p / (G * lam_p**2) * sp.sqrt(radicand) / (Iy + Iz - Ix)


def eqs44_45_binomial(omega_0, domega, omega_A) -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 44-45: ``ω_f,s ≈ (ω_0 ± Δω) + ω_A/[2(ω_0 ± Δω)]`` (signed)."""
    return {
        "omega_f": (omega_0 + domega) + omega_A / (2 * (omega_0 + domega)),
        "omega_s": (omega_0 - domega) + omega_A / (2 * (omega_0 - domega)),
    }


def eqs8_9_stiffness(p, lam_p, G, Ix, Iy, Iz) -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 8-9 with Eqs. 13-14 and the D coefficients of Eqs. 1-2 (no damping).

    ``B_α = (I_Z − I_X)/I_Y p_crp²(1 − λ_p²)``, ``B_β = (I_Y − I_X)/I_Z p_cry²(1 − λ_y²)``
    with ``p_crp = p/λ_p``, ``p_cry = p_crp/G``, ``λ_y = Gλ_p``;
    ``D_α = p[1 + (I_Z − I_X)/I_Y]``, ``D_β = −p[1 + (I_Y − I_X)/I_Z]``.
    """
    p_crp = p / lam_p
    p_cry = p_crp / G
    return {
        "B_alpha": (Iz - Ix) / Iy * p_crp**2 * (1 - lam_p**2),
        "B_beta": (Iy - Ix) / Iz * p_cry**2 * (1 - (G * lam_p) ** 2),
        "D_alpha": p * (1 + (Iz - Ix) / Iy),
        "D_beta": -p * (1 + (Iy - Ix) / Iz),
    }


#: Seed 004, the biased-averages paragraph after Eqs. 31-34: a vehicle with G = 1.15 and
#: (−C_mα + C_nβ)/2 = 0.31 reduced with Nelson's symmetric model gives −C_mα = C_nβ = 0.327,
#: "which overestimates the minimum static margin by 22.5% (C_nβ = 0.267) and
#: underestimates the maximum static margin by 7.4% (C_mα = −0.353)".
BIASED_AVERAGE_EXAMPLE = {
    "G": 1.15,
    "average": 0.31,
    "apparent": 0.327,
    "Cn_beta": 0.267,
    "minus_Cm_alpha": 0.353,
    "overestimate_percent": 22.5,
    "underestimate_percent": 7.4,
}
