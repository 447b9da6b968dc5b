"""The papers' printed forms, as reconstructed in shared/EQUATIONS.md.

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
    q, S, V, m, d, Iv, Ix, p = s.qbar, s.S, s.V, s.m, s.d, s.I, s.Ix, s.p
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
    Ip = s.I / (QS * s.d)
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
    d, V, p, Ix, Iv = s.d, s.V, s.p, s.Ix, s.I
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
    d, V, p, Ix, Iv = s.d, s.V, s.p, s.Ix, s.I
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
    Ix, Iv, p, q, r = s.Ix, s.I, s.p, s.q, s.r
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
