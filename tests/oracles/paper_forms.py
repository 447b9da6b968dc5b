"""The papers' printed forms, as reconstructed in docs/equations.md.

These are the *references* the derived expressions are compared with: they
are typed from the papers (through the reading aid), never used by symrv
itself.  Each function cites the equation it transcribes.  Where a printed
form is wrong, both the printed and the corrected form are given and the
tests pin the derived one (reports/errata.md records the evidence).
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.symbols import SYM as s

I = sp.I  # noqa: E741 - imaginary unit, as in the papers


def seed004_pair() -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 1-2 coefficients (H4-EQ-1/2 [R]), no Magnus terms."""
    q, S, U, m, d = s.qbar, s.S, s.V, s.m, s.d
    Ix, Iy, Iz, Jyz = s.Ix, s.Iy, s.Iz, s.Jyz
    p = s.p
    delta_alpha = s.Jxz / (Iz - Ix)
    delta_beta = s.Jxy / (Iy - Ix)
    return {
        "A_alpha": -q
        * S
        / (m * U)
        * (s.CA + s.CZ_alpha + m * d**2 / (2 * Iy) * (s.Cm_q + s.Cm_alphadot)),
        "A_beta": -q
        * S
        / (m * U)
        * (s.CA + s.CY_beta + m * d**2 / (2 * Iz) * (s.Cn_r - s.Cn_betadot)),
        "B_alpha": -q * S * d / Iy * s.Cm_alpha - (Iz - Ix) / Iy * p**2,
        "B_beta": q * S * d / Iz * s.Cn_beta - (Iy - Ix) / Iz * p**2,
        "C_alpha": Jyz / Iy,
        "C_beta": Jyz / Iz,
        "D_alpha": p * (1 + (Iz - Ix) / Iy),
        "D_beta": -p * (1 + (Iy - Ix) / Iz),
        "E_alpha": -p
        * q
        * S
        / U
        * ((Iz - Ix) / (m * Iy) * (s.CA + s.CY_beta) + d**2 / (2 * Iy) * s.Cm_q)
        + Jyz / Iy * p**2,
        "E_beta": p
        * q
        * S
        / U
        * ((Iy - Ix) / (m * Iz) * (s.CA + s.CZ_alpha) + d**2 / (2 * Iz) * s.Cn_r)
        + Jyz / Iz * p**2,
        "F_alpha": q * S * d / Iy * (s.Cm0 + s.CA * s.z_cg / d)
        - (Iz - Ix) / Iy * delta_alpha * p**2,
        "F_beta": -q * S * d / Iz * (s.Cn0 - s.CA * s.y_cg / d)
        - (Iy - Ix) / Iz * delta_beta * p**2,
    }


def seed001_complex() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Seed 001 Eq. 1: Ā, B̄, C̄ (HC-EQ-1 [T])."""
    q, S, V, m, d, Iv, Ix, p = s.qbar, s.S, s.V, s.m, s.d, s.It, s.Ix, s.p
    CNa = s.CN_alpha
    A = -(
        q * S / (m * V) * (s.CA - CNa)
        + q * S * d**2 / (2 * V * Iv) * (s.Cm_q + s.Cm_alphadot)
        - I * p * (2 - Ix / Iv)
    )
    B = -(
        q * S * d / Iv * s.Cm_alpha
        + p**2 * (1 - Ix / Iv)
        + I
        * p
        * q
        * S
        / V
        * (1 / m * (1 - Ix / Iv) * (s.CA - CNa) + d**2 / (2 * Iv) * (s.Cm_q + s.Cm_p_beta))
    )
    delta_beta = s.Jxy / (Iv - Ix)
    delta_alpha = s.Jxz / (Iv - Ix)
    C = -(p**2) * (1 - Ix / Iv) * (delta_beta + I * delta_alpha) + I * q * S * d / Iv * (
        (s.Cm0 + s.CA * s.z_cg / d) + I * (s.Cn0 - s.CA * s.y_cg / d)
    )
    return A, B, C


def _thesis_shorthand():
    """Thesis notation: I' = I/(QSd), M' = mV/(QS), δY = −y_cg, δZ = −z_cg."""
    QS = s.qbar * s.S
    Ip = s.It / (QS * s.d)
    Mp = s.m * s.V / QS
    dY, dZ = -s.y_cg, -s.z_cg
    return QS, Ip, Mp, dY, dZ


def thesis_principal(printed_sign: bool = False) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Thesis Eq. 2-20: E_P, F_P, G_P (TH-EQ-2-20).

    ``C_Nθ = C_Nα``, ``C_Mθ = C_mα``, ``C_Mθ̇ = C_mq``, ``C_Mpθ = C_mpβ``,
    ``C_xo = C_A``, ``C_yo = C_Y0``, ``C_zo = C_Z0``.  ``printed_sign=True``
    gives the first G_P term with the OCR's ``+`` sign.
    """
    _, Ip, Mp, dY, dZ = _thesis_shorthand()
    d, V, p, Ix, Iv = s.d, s.V, s.p, s.Ix, s.It
    CN, CM, CMd, CMp = s.CN_alpha, s.Cm_alpha, s.Cm_q, s.Cm_p_beta
    E_P = -CMd * d / (2 * V * Ip) + CN / Mp + I * p * (2 - Ix / Iv)
    F_P = (
        -(CM + (I * p * (CMp + CMd) + CMd * CN / Mp) * d / (2 * V)) / Ip
        - p**2 * (1 - Ix / Iv)
        + I * p * (1 - Ix / Iv) * CN / Mp
        + I * s.pdot
    )
    sign = 1 if printed_sign else -1
    G_P = (
        sign * CMd * (s.CY0 + I * s.CZ0) * d / (2 * V * Mp * Ip)
        + I * (s.Cm0 + I * s.Cn0) / Ip
        - I * s.CA * (dZ - I * dY) / (Ip * d)
        + I * p * (1 - Ix / Iv) * (s.CY0 + I * s.CZ0) / Mp
    )
    return E_P, F_P, G_P


def thesis_geometric(beta_J: sp.Symbol, alpha_J: sp.Symbol) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Thesis Eq. 2-23: E, F, G with θ_J = β_J + iα_J (TH-EQ-2-23 [R])."""
    _, Ip, Mp, dY, dZ = _thesis_shorthand()
    d, V, p, Ix, Iv = s.d, s.V, s.p, s.Ix, s.It
    CN, CM, CMd, CMp = s.CN_alpha, s.Cm_alpha, s.Cm_q, s.Cm_p_beta
    theta_J = beta_J + I * alpha_J
    E = -d * CMd / (2 * V * Ip) + CN / Mp + I * p * (2 - Ix / Iv)
    F = (
        -(CM + I * p * (CMp + CMd) * d / (2 * V)) / Ip
        + I * s.pdot
        - p**2 * (1 - Ix / Iv)
        + I * p * (1 - Ix / Iv) * CN / Mp
    )
    FP_thetaJ = (
        -CM / Ip
        - I * p * (CMp + CMd) * d / (2 * V * Ip)
        - p**2 * (1 - Ix / Iv)
        + I * p * (1 - Ix / Iv) * CN / Mp
        + I * s.pdot
    ) * theta_J
    G = (
        I * (s.Cm0 + I * s.Cn0) / Ip
        - I * s.CA * (dZ - I * dY) / (Ip * d)
        + I * p * (1 - Ix / Iv) * (s.CY0 + I * s.CZ0) / Mp
        + FP_thetaJ
    )
    return E, F, G


def seed001_roll(M_X: sp.Expr) -> sp.Expr:
    """Seed 001 Eq. 6 as reconstructed (HC-EQ-6 [R])."""
    Ix, Iv, p, q, r = s.Ix, s.It, s.p, s.q, s.r
    return (M_X + (s.Jxy * (s.M_Y - Ix * p * r) + s.Jxz * (s.M_Z + Ix * p * q)) / Iv) / Ix


def seed001_roll_torque() -> sp.Expr:
    """HC-EQ-6 [D]: M_X = q'S C_Nα (y_cg α − z_cg β) for a symmetric body."""
    return s.qbar * s.S * s.CN_alpha * (s.y_cg * s.alpha - s.z_cg * s.beta)


def thesis_roll_principal() -> sp.Expr:
    """Thesis Eq. 2-21 as reconstructed (TH-EQ-2-21 [R]), solved for ṗ; δY, δZ per unit d."""
    _, _, _, dY, dZ = _thesis_shorthand()
    d, CN = s.d, s.CN_alpha
    Ixp = s.Ix / (s.qbar * s.S * d)
    rhs = (
        dZ / d * (CN * s.beta - s.CY0)
        - dY / d * (CN * s.alpha - s.CZ0)
        + s.Cl_p * s.p * d / (2 * s.V)
        + s.Cl0
    )
    return rhs / Ixp


# ---------------------------------------------------------------------------
# Seed 004: characteristic quartic and its solution (H4-EQ-7..45)
# ---------------------------------------------------------------------------
def _pair_syms():
    names = [f"{k}_{ax}" for ax in ("alpha", "beta") for k in "ABCDEF"]
    return {n: sp.Symbol(n) for n in names}


def seed004_quartic() -> dict[str, sp.Expr]:
    """Seed 004 Eq. 7 (H4-EQ-7 [T/R]) in the pair coefficients."""
    P = _pair_syms()
    Aa, Ab, Ba, Bb = P["A_alpha"], P["A_beta"], P["B_alpha"], P["B_beta"]
    Da, Db, Ea, Eb = P["D_alpha"], P["D_beta"], P["E_alpha"], P["E_beta"]
    return {
        "c": Aa + Ab,
        "f": Ba + Bb + Aa * Ab - Da * Db,
        "k": Aa * Bb + Ab * Ba - Da * Eb - Db * Ea,
        "l": Ba * Bb - Ea * Eb,
    }


def seed004_depressed(c, f, k, ell) -> dict[str, sp.Expr]:
    """Seed 004 Eq. 20 (H4-EQ-20 [R])."""
    q = c / 4
    return {
        "Lambda": f - 6 * q**2,
        "Q": 8 * q**3 - 2 * f * q + k,
        "Gamma": ell - k * q + f * q**2 - 3 * q**4,
    }


def seed004_roots(c, Lam, Q, Gam) -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 27-30 (H4-EQ-27..30 [R])."""
    disc = sp.sqrt(Lam**2 - 4 * Gam)
    return {
        "lambda_f": -c / 4 + Q / (2 * disc),
        "lambda_s": -c / 4 - Q / (2 * disc),
        "omega_f2": Lam / 2 + disc / 2,
        "omega_s2": Lam / 2 - disc / 2,
    }


def seed004_factored() -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 31-34 (H4-EQ-31..34 [R]): the parts ``λ_0, Δλ, λ_A, ω_0, Δω, ω_A``
    and the modes as the printed ± pair, ``λ_f,s = λ_0 ∓ (Δλ + λ_A)``,
    ``ω_f,s = [(ω_0 ± Δω)² + ω_A]^½`` (upper sign: the fast mode)."""
    P = _pair_syms()
    Aa, Ab, Ba, Bb = P["A_alpha"], P["A_beta"], P["B_alpha"], P["B_beta"]
    Da, Db, Ea, Eb = P["D_alpha"], P["D_beta"], P["E_alpha"], P["E_beta"]
    domega = sp.sqrt(-Da * Db) / 2
    omega_A = -((Ba - Bb) ** 2) / (16 * domega**2)
    omega_0 = sp.sqrt((Ba + Bb) / 2 - Da * Db / 4 - omega_A)
    lambda_0 = -(Aa + Ab) / 4
    dlambda = (-Da * Db * (Aa + Ab) + 2 * (Da * Eb + Db * Ea)) / (16 * omega_0 * domega)
    lambda_A = -(Ba - Bb) * (Ab - Aa) / (16 * omega_0 * domega)
    names = ("lambda_0", "dlambda", "lambda_A", "omega_0", "domega", "omega_A")
    out = dict(zip(names, (lambda_0, dlambda, lambda_A, omega_0, domega, omega_A), strict=True))
    for mode, sign in (("f", 1), ("s", -1)):
        out[f"lambda_{mode}"] = lambda_0 - sign * (dlambda + lambda_A)
        out[f"omega_{mode}"] = sp.sqrt((omega_0 + sign * domega) ** 2 + omega_A)
    return out


def seed004_static_boundary(lam, G, mup, muy) -> tuple[sp.Expr, list[sp.Expr]]:
    """Seed 004 Eqs. 40-41 (H4-EQ-40 [T/R], H4-EQ-41 [R])."""
    a = G**2 - G * mup * muy + 1
    quartic = lam**4 - a / G**2 * lam**2 + 1 / G**2
    roots = [
        (a - sp.sqrt(a**2 - 4 * G**2)) / (2 * G**2),
        (a + sp.sqrt(a**2 - 4 * G**2)) / (2 * G**2),
    ]
    return quartic, roots


def seed004_critical() -> dict[str, sp.Expr]:
    """Seed 004 Eqs. 12, 15-18 (H4-EQ-12..18), magnitudes (p > 0), no Magnus terms."""
    rho, S, d, m = s.rho, s.S, s.d, s.m
    Ix, Iy, Iz = s.Ix, s.Iy, s.Iz
    mu_p = (
        -sp.sqrt(rho)
        * S
        * ((s.CA + s.CY_beta) / (2 * m) + d**2 / 4 * s.Cm_q / (Iz - Ix))
        / sp.sqrt(-s.Cm_alpha * S * d / (2 * (Iz - Ix)))
    )
    mu_y = (
        -sp.sqrt(rho)
        * S
        * ((s.CA + s.CZ_alpha) / (2 * m) + d**2 / 4 * s.Cn_r / (Iy - Ix))
        / sp.sqrt(s.Cn_beta * S * d / (2 * (Iy - Ix)))
    )
    return {
        "p_crp": sp.sqrt(-s.Cm_alpha * s.qbar * S * d / (Iz - Ix)),
        "p_cry": sp.sqrt(s.Cn_beta * s.qbar * S * d / (Iy - Ix)),
        "G": sp.sqrt(-s.Cm_alpha * (Iy - Ix) / (s.Cn_beta * (Iz - Ix))),
        "mu_p": mu_p,
        "mu_y": mu_y,
    }


#: Seed 004 Table 1 (G = 1.15): altitude (ft), analytic λ_s, ω_s, numerical λ_s, ω_s.
SEED004_TABLE1 = (
    (200e3, -0.0043350, 13.039, -0.0043350, 13.039),
    (150e3, -0.036301, 4.1384, -0.036301, 4.1381),
    (100e3, -0.29503, -19.794, -0.29503, -19.791),
    (75e3, -0.79642, -41.770, -0.79642, -41.691),
    (50e3, -1.8792, -64.432, -1.8792, -64.400),
    (25e3, -3.0028, -59.446, -3.0028, -59.354),
    (5e3, -2.0765, -17.256, -2.0765, -17.068),
)


# ---------------------------------------------------------------------------
# Quasi-steady trim (HC-EQ-2..7, TH-EQ-3-1, H4 Ref. 7)
# ---------------------------------------------------------------------------
def seed001_trim_ratio(lam, mu, aTR, bTR, dA, dB) -> sp.Expr:
    """Seed 001 Eqs. 3-4, complex: [(β_TR − λ²δ_β) + i(α_TR − λ²δ_α)]/[(1−λ²) + iμλ]."""
    return ((bTR - lam**2 * dB) + I * (aTR - lam**2 * dA)) / ((1 - lam**2) + I * mu * lam)


def seed001_trim_magnitude(lam, mu, aTR, bTR, dA, dB) -> sp.Expr:
    """Seed 001 Eq. 3."""
    return sp.sqrt(
        ((bTR - lam**2 * dB) ** 2 + (aTR - lam**2 * dA) ** 2)
        / ((1 - lam**2) ** 2 + (mu * lam) ** 2)
    )


#: HC-EQ-7 [D] sample values at μ = 0.1: λ, aero trim/δ, inertia trim/δ, phase (deg).
SEED001_FIG3_SAMPLES = (
    (0.5, 1.3304, 0.3326, 3.81),
    (0.9, 4.7565, 3.8528, 25.35),
    (1.0, 10.0, 10.0, 90.0),
    (1.1, 4.2182, 5.1041, 152.35),
    (2.0, 0.3326, 1.3304, 176.19),
)


def thesis_particular_solution(lam, mu_t, Cno, Cmo, Cxo, dY, dZ, CMt, bJ, aJ):
    """Thesis Eq. 3-1 (R terms deleted): (β, α) with A, B, C, D of the thesis (δY, δZ per d)."""
    A = (Cno + Cxo * dY) / CMt - lam**2 * bJ + bJ
    B = (-Cmo + Cxo * dZ) / CMt - lam**2 * aJ + aJ
    C = 1 - lam**2
    D = mu_t * lam
    return (A * C + B * D) / (C**2 + D**2), (B * C - A * D) / (C**2 + D**2)


def thesis_mu() -> sp.Expr:
    """Thesis Eq. 3-1 μ = p_cr[d(C_Mpθ + C_Mθ̇)/(2V C_Mθ) − (I − I_x)C_Nθ/(m d V C_Mθ)], p > 0."""
    p_cr = sp.sqrt(-s.Cm_alpha * s.qbar * s.S * s.d / (s.It - s.Ix))
    return p_cr * (
        s.d * (s.Cm_p_beta + s.Cm_q) / (2 * s.V * s.Cm_alpha)
        - (s.It - s.Ix) * s.CN_alpha / (s.m * s.d * s.V * s.Cm_alpha)
    )


def thesis_roll_ratio(lam, pcr_rate):
    """Thesis Eq. 3-2 (TH-EQ-3-2), δY, δZ per unit d, in the glossary symbols (p > 0)."""
    QS = s.qbar * s.S
    p_cr = sp.sqrt(-s.Cm_alpha * QS * s.d / (s.It - s.Ix))
    Ixp = s.Ix / (QS * s.d)
    dY, dZ = -s.y_cg / s.d, -s.z_cg / s.d
    CN = s.CN_alpha
    torque = (dZ * (CN * s.beta - s.CY0) - dY * (CN * s.alpha - s.CZ0)) / (Ixp * p_cr)
    return torque + (lam * s.Cl_p * s.d / (2 * s.V) + s.Cl0 / p_cr) / Ixp - lam * pcr_rate


def thesis_trim_derivatives(lam, mu, A0, B0, bJ, aJ, printed: bool = False):
    """Thesis Eq. 3-4 trim derivatives with A = A0 − λ²β_J, B = B0 − λ²α_J, C = 1−λ², D = μλ.

    ``printed=True`` returns the OCR's labels and sign (its "∂α/∂λ" is ∂β/∂λ and its
    "∂β/∂λ" has +2λβ_J D); the default is the corrected pair (docs/equations.md TH-EQ-3-3/3-4).
    Returns (∂α/∂λ, ∂β/∂λ).
    """
    A = A0 - lam**2 * bJ
    B = B0 - lam**2 * aJ
    C = 1 - lam**2
    D = mu * lam
    S2 = C**2 + D**2
    first = (
        -(2 * lam * A - mu * B + 2 * lam * bJ * C + 2 * lam * aJ * D) / S2
        + (A * C + B * D) * (4 * lam * C - 2 * mu * D) / S2**2
    )
    second_sign = 1 if printed else -1
    second = (
        -(2 * lam * B + mu * A + 2 * lam * aJ * C + second_sign * 2 * lam * bJ * D) / S2
        + (B * C - A * D) * (4 * lam * C - 2 * mu * D) / S2**2
    )
    if printed:
        return first, second  # printed labels: first is called ∂α/∂λ
    return second, first
