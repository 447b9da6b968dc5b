"""The thesis's printed forms for the mass in a race (seed 002 Ch. IV, App. A, X-9).

Reference forms typed from the thesis through docs/equations.md (TH-EQ-4-5
… 4-26, X-9), used only by tests and reports; symrv derives its own forms in
:mod:`symrv.symbolic.two_body`.  Where the printed form and a reading-aid
correction differ, both are available through a switch; the tests pin the one
the derivation gives.

Thesis → glossary: m_v → m (vehicle mass), m → m_r = m m_b/m_t (reduced
mass), m_t = m + m_b, x → x_b, ρ → rho_b, φ → phi_b, h → h_b, C_Nθ →
CN_alpha, C_Mθ → Cm_alpha, C_Mθ̇ → Cm_q, C_Mpθ → Cm_p_beta, C_xo → CA,
C_yo → CY0, C_zo → CZ0, C_mo → Cm0, C_no → Cn0, Y_M = δY → −y_cg, Z_M = δZ
→ −z_cg, Q → qbar, F^y → F_Y, F^z → F_Z.
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.symbols import SYM as s

I = sp.I  # noqa: E741 - imaginary unit, as in the thesis

MT = s.m + s.m_b  # m_t
MR = s.m * s.m_b / MT  # thesis m (reduced mass)


def _cs():
    return sp.cos(s.phi_b), sp.sin(s.phi_b)


# ---------------------------------------------------------------------------
# 4-5..4-10: moments about the vehicle c.g.
# ---------------------------------------------------------------------------
def thesis_moments_body(tangential_sign: int = 1) -> sp.Matrix:
    """Thesis Eqs. 4-5..4-7 (TH-EQ-4-5..4-7 [T]); ``tangential_sign=+1`` as printed.

    M_0^y = q̇I − pr(I − I_x) + xF_b^t cos φ − (xF_b^n − ρF_b^x) sin φ and
    M_0^z = ṙI + pq(I − I_x) + xF_b^t sin φ + (xF_b^n − ρF_b^x) cos φ.
    """
    c, sn = _cs()
    x, rho = s.x_b, s.rho_b
    Fx, Fn, Ft = s.Fb_x, s.Fb_n, s.Fb_t
    k = tangential_sign
    return sp.Matrix(
        [
            s.pdot * s.Ix + rho * Ft,
            s.qdot * s.It - s.p * s.r * (s.It - s.Ix) + k * x * Ft * c - (x * Fn - rho * Fx) * sn,
            s.rdot * s.It + s.p * s.q * (s.It - s.Ix) + k * x * Ft * sn + (x * Fn - rho * Fx) * c,
        ]
    )


def thesis_moments_ball_frame(tangential_sign: int = -1) -> sp.Matrix:
    """Thesis Eqs. 4-8..4-10; ``tangential_sign=−1`` is the OCR's "−xF_b^t" in 4-9.

    docs/equations.md (TH-EQ-4-8..4-10 [T/R]) changes it to ``+xF_b^t`` by rotating
    the printed 4-6/4-7 (``tangential_sign=+1``).
    """
    c, sn = _cs()
    x, rho = s.x_b, s.rho_b
    dI = s.It - s.Ix
    return sp.Matrix(
        [
            s.Ix * s.pdot + rho * s.Fb_t,
            s.It * (s.qdot * c + s.rdot * sn)
            + tangential_sign * x * s.Fb_t
            - s.p * dI * (s.r * c - s.q * sn),
            s.It * (-s.qdot * sn + s.rdot * c)
            + s.p * dI * (s.r * sn + s.q * c)
            + x * s.Fb_n
            - rho * s.Fb_x,
        ]
    )


# ---------------------------------------------------------------------------
# 4-11..4-13: race force per reduced mass
# ---------------------------------------------------------------------------
def thesis_ball_force(printed_qdot_sign: bool = False) -> sp.Matrix:
    """Thesis Eqs. 4-11..4-13 (TH-EQ-4-11..4-13 [T/R]): (F_b^x, F_b^n, F_b^t)/m.

    The OCR's dots restored (ρφ̇, ρφ̈, ρṗ, 2ρpφ̇).  ``printed_qdot_sign=True``
    gives 4-12's printed ``x(ṙ cos φ + q̇ sin φ)``; docs/equations.md recomputes
    ``x(ṙ cos φ − q̇ sin φ)``.
    """
    c, sn = _cs()
    x, rho, p, q, r = s.x_b, s.rho_b, s.p, s.q, s.r
    phd, phdd = s.phidot_b, s.phiddot_b
    Fn = s.F_Y * c + s.F_Z * sn
    Ft = -s.F_Y * sn + s.F_Z * c
    qs = 1 if printed_qdot_sign else -1
    fx = (
        s.F_X / s.m
        + 2 * rho * phd * (r * sn + q * c)
        - x * (r**2 + q**2)
        + rho * (s.qdot * sn - s.rdot * c)
        + rho * p * (q * c + r * sn)
    )
    fn = (
        Fn / s.m
        + 2 * rho * q * r * sn * c
        + x * (s.rdot * c + qs * s.qdot * sn)
        + p * x * (q * c + r * sn)
        - rho * phd**2
        - 2 * rho * p * phd
        - rho * (p**2 + q**2 * sn**2 + r**2 * c**2)
    )
    ft = (
        Ft / s.m
        + rho * phdd
        + rho * s.pdot
        - x * (s.qdot * c + s.rdot * sn)
        - rho * (q**2 - r**2) * sn * c
        - rho * q * r * (sn**2 - c**2)
        - x * p * (q * sn - r * c)
    )
    return sp.Matrix([fx, fn, ft])


# ---------------------------------------------------------------------------
# 4-15: G_Pb
# ---------------------------------------------------------------------------
def thesis_G_Pb() -> sp.Expr:
    """Thesis Eq. 4-15 (TH-EQ-4-15 [T]), with the thesis's m the reduced mass m_r."""
    c, sn = _cs()
    m, x, rho, p, q, r = s.m_r, s.x_b, s.rho_b, s.p, s.q, s.r
    e = c + I * sn
    return (
        m * p * x**2 * (q + I * r) / s.It
        - m * x * rho * p**2 * e / s.It
        - m * rho**2 * p * (q * c + r * sn) * e / s.It
    )


# ---------------------------------------------------------------------------
# 4-16/4-17: stationary-ball trim
# ---------------------------------------------------------------------------
def system_pitch_stiffness() -> sp.Expr:
    """C_Mθ of the system: "changed by −x C_Nθ m_b/m_t" (per d), thesis p. 4-16 text."""
    return s.Cm_alpha - s.x_b * s.CN_alpha * s.m_b / (MT * s.d)


def inertia_IA() -> sp.Expr:
    """I_A = I + m x² (thesis Eq. 4-16 list)."""
    return s.It + MR * s.x_b**2


def thesis_p_cr_squared() -> sp.Expr:
    """p_cr² = (−C_Mθ + x C_Nθ m_b/(m_t d)) QSd/(I_A − I_x) (4-16, m_b restored)."""
    return -system_pitch_stiffness() * s.qbar * s.S * s.d / (inertia_IA() - s.Ix)


def thesis_mu_over_pcr() -> sp.Expr:
    """μ/p_cr of Eq. 3-1 with the system's C_Mθ, I_A and mass m_t."""
    CM = system_pitch_stiffness()
    return s.d * (s.Cm_p_beta + s.Cm_q) / (2 * s.V * CM) - (inertia_IA() - s.Ix) * s.CN_alpha / (
        MT * s.d * s.V * CM
    )


def thesis_ABCD(
    cm_shift: str = "m_b", principal_A: bool = False, stiffness: str = "system"
) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """A, B, C, D of Eq. 3-1 "but now" with the ball (Eqs. 4-16/4-17), in model symbols.

    Parameters
    ----------
    cm_shift : {"m_b", "reduced"}
        δY = Y_M − (mass) ρ cos φ/m_t with the text's m_b ("−m_b ρ/m_t") or
        the printed list's m (the reduced mass).
    principal_A : bool
        Keep Eq. 3-1's ``+β_J``, ``+α_J`` (principal-axis trim coefficients).
    stiffness : {"system", "vehicle"}
        C_Mθ in A and B.
    """
    c, sn = _cs()
    mass = {"m_b": s.m_b, "reduced": MR}[cm_shift]
    dY = -s.y_cg - mass * s.rho_b * c / MT
    dZ = -s.z_cg - mass * s.rho_b * sn / MT
    CM = system_pitch_stiffness() if stiffness == "system" else s.Cm_alpha
    dIA = inertia_IA() - s.Ix
    bJ = MR * s.x_b * s.rho_b * c / dIA
    aJ = MR * s.x_b * s.rho_b * sn / dIA
    lam2 = s.p**2 / thesis_p_cr_squared()
    A = (s.Cn0 + s.CA * dY / s.d) / CM - lam2 * bJ + (bJ if principal_A else 0)
    B = (-s.Cm0 + s.CA * dZ / s.d) / CM - lam2 * aJ + (aJ if principal_A else 0)
    C = 1 - lam2
    D = thesis_mu_over_pcr() * s.p  # μλ = (μ/p_cr) p
    return A, B, C, D


def thesis_stationary_trim(
    cm_shift: str = "m_b",
    principal_A: bool = False,
    alpha_c_printed: bool = False,
) -> tuple[sp.Expr, sp.Expr]:
    """Thesis Eqs. 4-16/4-17: (θ₀, θ_c) with θ = θ₀ + θ_c, θ = β + iα.

    θ₀ = [(AC + BD) + i(BC − AD)]/(C² + D²) and θ_c = β_c + iα_c.
    ``alpha_c_printed=True`` gives the OCR's α_c with "(−ACD − D²)" (docs/equations.md
    restores the factor B: "(−ACD − BD²)").
    """
    A, B, C, D = thesis_ABCD(cm_shift, principal_A)
    c, sn = _cs()
    S2 = C**2 + D**2
    theta0 = ((A * C + B * D) + I * (B * C - A * D)) / S2
    lam2 = s.p**2 / thesis_p_cr_squared()
    pre = -lam2 * MR * s.rho_b**2 / ((inertia_IA() - s.Ix) * S2**2)
    beta_c = pre * (
        (A * C**2 + B * C * D) * c**2 + (B * C * D - A * D**2) * sn**2 + B * S2 * sn * c
    )
    first = -(A * C * D + D**2) if alpha_c_printed else -(A * C * D + B * D**2)
    alpha_c = pre * (first * c**2 + (B * C - A * D) * C * sn**2 + A * S2 * sn * c)
    return theta0, beta_c + I * alpha_c


# ---------------------------------------------------------------------------
# 4-18..4-23: roll and ball motion
# ---------------------------------------------------------------------------
def thesis_stationary_roll() -> sp.Expr:
    """Thesis Eq. 4-18 (TH-EQ-4-18 [T]): M^x = (I_x + ρ² m) ṗ − m x ρ p² (β sin φ − α cos φ)."""
    c, sn = _cs()
    return (s.Ix + s.rho_b**2 * s.m_r) * s.pdot - s.m_r * s.x_b * s.rho_b * s.p**2 * (
        s.beta * sn - s.alpha * c
    )


def thesis_race_roll() -> sp.Expr:
    """Thesis Eqs. 4-19/4-20 (TH-EQ-4-19/4-20 [R]): I_x ṗ − M_0^x = ρ h φ̇."""
    return s.rho_b * s.h_b * s.phidot_b


def thesis_tangential() -> sp.Expr:
    """Thesis Eq. 4-21 (TH-EQ-4-21 [T]): ρ φ̈ (with F^y = F_Y, F^z = F_Z)."""
    c, sn = _cs()
    x, rho, p, q, r = s.x_b, s.rho_b, s.p, s.q, s.r
    return (
        -s.h_b * s.phidot_b / s.m_b
        - rho * s.pdot
        + x * (s.rdot * sn + s.qdot * c)
        + x * p * (q * sn - r * c)
        - rho * r**2 * c * sn
        + rho * q**2 * sn * c
        + rho * q * r * (sn**2 - c**2)
        + s.F_Y * sn / MT
        - s.F_Z * c / MT
    )


def thesis_K() -> sp.Expr:
    """K = x p² − C_Nθ QS/m_t (Eqs. 4-22, 4-23)."""
    return s.x_b * s.p**2 - s.CN_alpha * s.qbar * s.S / MT


def thesis_R_22() -> sp.Expr:
    """Eq. 4-22 rearranged: ρφ̈ + hφ̇/m_b + R_22 = −ρṗ with R_22 the printed angle terms."""
    c, sn = _cs()
    K, QS = thesis_K(), s.qbar * s.S
    return -(K * s.beta + s.CY0 * QS / MT) * sn + (K * s.alpha + s.CZ0 * QS / MT) * c


def thesis_R_M(printed_signs: bool = True) -> sp.Expr:
    """Eq. 4-23's R_M (TH-EQ-4-22/4-23 [T]); δY, δZ per d and /I'_x → QS/I_x.

    Printed: ρ[δZ(C_Nθ β + C_yo) − δY(C_Nθ α + C_zo)]/I'_x; ``printed_signs=False``
    uses the signs of the thesis's own Eqs. 2-10, 2-21 (corrected) and 3-2,
    ρ[δZ(C_Nθ β − C_yo) − δY(C_Nθ α − C_zo)]/I'_x.
    """
    QS = s.qbar * s.S
    dY, dZ = -s.y_cg, -s.z_cg
    k = 1 if printed_signs else -1
    roll = s.rho_b * (
        dZ * (s.CN_alpha * s.beta + k * s.CY0) - dY * (s.CN_alpha * s.alpha + k * s.CZ0)
    )
    return thesis_R_22() + roll * QS / s.Ix


# ---------------------------------------------------------------------------
# 4-25/4-26: θ = θ_T + H (C − iD) e^{iφ}
# ---------------------------------------------------------------------------
def thesis_H(lam: sp.Expr, mu: sp.Expr, cm_shift: str = "m_b") -> sp.Expr:
    """H of Eqs. 4-25/4-26 (TH-EQ-4-25/4-26 [T]), C_Mθ the system's.

    Printed: −(m ρ C_xo/(m_t C_Mθ d) + λ² m x ρ/(I_A − I_x))/(C² + D²) with m the
    reduced mass (``cm_shift="reduced"``); the text's c.g. shift −m_b ρ/m_t gives
    m_b in the first term (``cm_shift="m_b"``).
    """
    mass = {"m_b": s.m_b, "reduced": MR}[cm_shift]
    CM = system_pitch_stiffness()
    h0 = -(
        mass * s.rho_b * s.CA / (MT * CM * s.d)
        + lam**2 * MR * s.x_b * s.rho_b / (inertia_IA() - s.Ix)
    )
    return h0 / ((1 - lam**2) ** 2 + (mu * lam) ** 2)


def thesis_theta_T(lam: sp.Expr, mu: sp.Expr) -> sp.Expr:
    """θ_T = β_T + iα_T of Eqs. 4-25/4-26 with A_1, B_1 (C_Mθ the system's)."""
    CM = system_pitch_stiffness()
    A1 = (s.Cn0 + s.CA * (-s.y_cg) / s.d) / CM
    B1 = -(s.Cm0 - s.CA * (-s.z_cg) / s.d) / CM
    C, D = 1 - lam**2, mu * lam
    return ((A1 * C + B1 * D) + I * (B1 * C - A1 * D)) / (C**2 + D**2)


# ---------------------------------------------------------------------------
# a stationary ball as a fixed c.g. offset and product-of-inertia asymmetry
# ---------------------------------------------------------------------------
def x9_equivalent_vehicle(vehicle, m_b: float, x_b: float, rho_b: float, phi_b: float):
    """The vehicle of docs/equations.md X-9 (seed 001's parameters for a ball fixed at φ).

    c.g. shift −m_b ρ/m_t e^{iφ} in δY + iδZ (so y_cg + m_b ρ cos φ/m_t, …),
    principal-axis tilt β_J + iα_J = m x ρ e^{iφ}/(I_A − I_x) (J_XY = m x ρ cos φ,
    J_XZ = m x ρ sin φ), I_A = I + m x² for I_Y = I_Z, I_x unchanged, mass m_t and
    C_mα of the system (4-16).  The vehicle must be axisymmetric (I_Y = I_Z,
    principal axes).
    """
    import math

    mv = vehicle.mass
    mt = mv + m_b
    mr = mv * m_b / mt
    IA = vehicle.Iy + mr * x_b**2
    a = vehicle.aero
    Cma = a.Cm_alpha - x_b * a.CN_alpha * m_b / (mt * vehicle.d)
    return vehicle.replace(
        mass=mt,
        Iy=IA,
        Iz=IA,
        Jxy=mr * x_b * rho_b * math.cos(phi_b),
        Jxz=mr * x_b * rho_b * math.sin(phi_b),
        y_cg=vehicle.y_cg + m_b * rho_b * math.cos(phi_b) / mt,
        z_cg=vehicle.z_cg + m_b * rho_b * math.sin(phi_b) / mt,
        aero__Cm_alpha=Cma,
        aero__Cn_beta=-Cma,
    )
