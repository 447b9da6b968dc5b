"""Printed forms of seed 000 (Glover 1965) and the seed-001 roll forms it is tied to.

References only: typed from the papers through the reading aid (GL-EQ-*,
HC-EQ-*, X-3 of docs/equations.md) and never used by symrv itself.  Each
function cites the equation it transcribes.

Glover writes his equations in his own quantities (``F_α`` in force per
radian, ``M_q`` the damping moment per unit rate, ``Δx``, ``δ``, ``g_X``,
``W``, ``M``, ``ω``); they are symbols of their own here.
:func:`equivalent_vehicle` is the correspondence with symrv's model
symbols, read off Glover's moment equations (Eqs. 4–6) term by term:

* ``F_α = C_Nα q'S`` and ``M_q = q'S d² C_mq /(2V)`` (nomenclature);
* ``F_Z Δx`` is the pitching moment of the normal force, so
  ``C_Nα Δx = −C_mα d``;
* ``F_{X_B} Δx δ`` in Eq. 6 and ``−F_Z Δx δ`` in Eq. 4 are the yaw and roll
  moments of the axial and normal forces acting ``δΔx`` off the c.g. in
  ``Y``: the model's c.g. offset ``y_cg = δΔx``;
* ``g_X W = −C_A q'S`` (the text before Eq. 9; ``g_X`` in g's).
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.symbols import SYM as s

I = sp.I  # noqa: E741 - imaginary unit

# --- Glover's own quantities (seed 000 nomenclature) -------------------------
F_alpha = sp.Symbol("F_alpha", positive=True)  # normal force per rad, N/rad
M_q = sp.Symbol("M_q", real=True)  # pitch damping moment per unit rate (< 0)
Delta_x = sp.Symbol("Delta_x", positive=True)  # axial c.g. -> c.p. distance
delta = sp.Symbol("delta", real=True)  # ε + Δy/Δx
g_X = sp.Symbol("g_X", real=True)  # axial acceleration in g's (< 0)
W = sp.Symbol("W", positive=True)  # weight
M = sp.Symbol("M", positive=True)  # mass
I_X = sp.Symbol("I_X", positive=True)
I_t = sp.Symbol("I", positive=True)  # I_Y = I_Z
q_D = sp.Symbol("q_D", positive=True)
V = sp.Symbol("V", positive=True)
S = sp.Symbol("S", positive=True)
d = sp.Symbol("d", positive=True)
C_A = sp.Symbol("C_A", positive=True)
C_m0 = sp.Symbol("C_m0", real=True)
C_n0 = sp.Symbol("C_n0", real=True)
p = sp.Symbol("p", real=True)

GLOVER_SYMBOLS = (
    F_alpha,
    M_q,
    Delta_x,
    delta,
    g_X,
    W,
    M,
    I_X,
    I_t,
    q_D,
    V,
    S,
    d,
    C_A,
    C_m0,
    C_n0,
    p,
)


def omega_squared() -> sp.Expr:
    """Nomenclature: ``ω² = F_α Δx / I`` (undamped planar aerodynamic frequency)."""
    return F_alpha * Delta_x / I_t


def eq9_pdot0() -> sp.Expr:
    """Eq. 9 (GL-EQ-9 [T]): ``ṗ_0 = −g_X W d C_m0 δ / (I_X C_A)``."""
    return -g_X * W * d * C_m0 * delta / (I_X * C_A)


def eq11_G(B_over_E, D, cot_psi0, sign) -> sp.Expr:
    """Eq. 11 (GL-EQ-11 [T]): the roll amplification factor; ``sign`` is the ±."""
    x = B_over_E
    return (1 - x - (sign * D * cot_psi0) * sp.sqrt(x)) / ((1 - x) ** 2 + D**2 * x)


def eq12_B() -> sp.Expr:
    """Eq. 12 (GL-EQ-12 [T]): ``B = p²(1 − I_X/I)``."""
    return p**2 * (1 - I_X / I_t)


def eq13_E() -> sp.Expr:
    """Eq. 13 (GL-EQ-13 [R], ``M_σ`` read as ``M_q``): ``E = ω² − F_α M_q/(M V I)``."""
    return omega_squared() - F_alpha * M_q / (M * V * I_t)


def eq14_D() -> sp.Expr:
    """Eq. 14 (GL-EQ-14 [T]): ``D = [F_α(1 − I_X/I)/(MV) − M_q/I]/[E(1 − I_X/I)]^½``."""
    chi = I_X / I_t
    return (F_alpha * (1 - chi) / (M * V) - M_q / I_t) / sp.sqrt(eq13_E() * (1 - chi))


def eq15_cot_psi0() -> sp.Expr:
    """Eq. 15 (GL-EQ-15 [T]): ``cot ψ_0 = (δ C_A Δx/d − C_n0)/C_m0``."""
    return (delta * C_A * Delta_x / d - C_n0) / C_m0


def eq16_equilibrium(D, cot_psi0, sign) -> sp.Expr:
    """Eq. 16 (GL-EQ-16 [T]): ``(B/E)_e = ¼{[(D cot ψ_0)² + 4]^½ − (±D cot ψ_0)}²``."""
    k = sign * D * cot_psi0
    return sp.Rational(1, 4) * (sp.sqrt((D * cot_psi0) ** 2 + 4) - k) ** 2


def eq17_equilibrium(D, cot_psi0, sign) -> sp.Expr:
    """Eq. 17 (GL-EQ-17 [T]): ``(B/E)_e ≈ 1 − (±D cot ψ_0)`` for small ``D cot ψ_0``."""
    return 1 - sign * D * cot_psi0


def eq18_pdot(B_over_E, D, sign) -> sp.Expr:
    """Eq. 18 (GL-EQ-18 [T]): ṗ for ``C_m0 = 0`` (in Glover's quantities)."""
    x = B_over_E
    bracket = delta**2 * Delta_x / d - delta * C_n0 / C_A
    return g_X * W * d / I_X * bracket * (sign * D) * sp.sqrt(x) / ((1 - x) ** 2 + D**2 * x)


def eq19_20_rates(t, p_i, R, Ix, Iy) -> tuple[sp.Expr, sp.Expr]:
    """Eqs. 19–20 (GL-EQ-19,20 [T]): ``q = −R sin[p_i(1 − I_X/I_Y)t]``, ``r = −R cos[...]``."""
    w = p_i * (1 - Ix / Iy)
    return -R * sp.sin(w * t), -R * sp.cos(w * t)


def eq21_roll(t, p_i, R, Ix, Iy, Iz) -> sp.Expr:
    """Eq. 21 (GL-EQ-21 [T]): ``p − p_i`` from the ``(I_Y − I_Z)qr`` torque."""
    return R**2 / (2 * p_i) * (Iy - Iz) / (Iy - Ix) * Iy / Ix * sp.sin(p_i * (1 - Ix / Iy) * t) ** 2


def eq21_period(p_i, Ix, Iy) -> sp.Expr:
    """Text after Eq. 20: the roll oscillation has the period ``π/[p_i(1 − I_X/I_Y)]``."""
    return sp.pi / (p_i * (1 - Ix / Iy))


def equivalent_vehicle() -> dict[sp.Symbol, sp.Expr]:
    """Glover's quantities in symrv's model symbols (module docstring; X-3).

    ``δ`` is replaced through ``y_cg = δΔx``; ``g_X`` through
    ``g_X W = −C_A q'S``.
    """
    dx = -s.Cm_alpha * s.d / s.CN_alpha
    return {
        F_alpha: s.CN_alpha * s.qbar * s.S,
        M_q: s.qbar * s.S * s.d**2 * s.Cm_q / (2 * s.V),
        Delta_x: dx,
        delta: s.y_cg / dx,
        g_X: -s.CA * s.qbar * s.S / W,
        M: s.m,
        I_X: s.Ix,
        I_t: s.It,
        q_D: s.qbar,
        V: s.V,
        S: s.S,
        d: s.d,
        C_A: s.CA,
        C_m0: s.Cm0,
        C_n0: s.Cn0,
        p: s.p,
    }


# --- seed 001 (Hodapp & Clark 1971) ------------------------------------------
def seed001_p_cr_squared() -> sp.Expr:
    """HC-EQ-5 [T]: ``p_cr² = −C_mα q'S d/(I − I_X)``."""
    return -s.Cm_alpha * s.qbar * s.S * s.d / (s.It - s.Ix)


def seed001_mu_magnitude() -> sp.Expr:
    """HC-EQ-5 [T]: ``|μ|``, the braces of Eq. 5 (μ carries the sign of ``p``).

    ``ρ`` is written through ``q' = ρV²/2``.
    """
    rho = 2 * s.qbar / s.V**2
    num = (
        -sp.sqrt(rho)
        * s.S
        * ((s.CA - s.CN_alpha) / (2 * s.m) + s.d**2 / 4 * (s.Cm_q + s.Cm_p_beta) / (s.It - s.Ix))
    )
    return num / sp.sqrt(-s.Cm_alpha * s.S * s.d / (2 * (s.It - s.Ix)))


def seed001_trim(lam, mu, beta_TR, alpha_TR, delta_beta=0, delta_alpha=0):
    """HC-EQ-3/4 [T]: ``(|ξ_T|, φ)`` of the quasi-steady trim, with atan2 (HC-EQ-4 [D]).

    ``ξ_T = |ξ_T|(sin φ + i cos φ)`` (HC-EQ-2a); numeric (NumPy) inputs.
    """
    import numpy as np

    b = beta_TR - lam**2 * delta_beta
    a = alpha_TR - lam**2 * delta_alpha
    mag = np.sqrt((b**2 + a**2) / ((1 - lam**2) ** 2 + (mu * lam) ** 2))
    phi = np.arctan2(b, a) + np.arctan2(mu * lam, 1 - lam**2)
    return mag, phi


def seed001_mass_asymmetry_pdot(lam, mu) -> sp.Expr:
    """HC-EQ-8 [D]: ṗ for a ``z_cg`` offset alone (``|C_mα| = −C_mα``)."""
    return (
        -s.qbar
        * s.S
        * s.CN_alpha
        * s.CA
        * s.z_cg**2
        / (s.Ix * (-s.Cm_alpha) * s.d)
        * lam
        * mu
        / ((1 - lam**2) ** 2 + (mu * lam) ** 2)
    )


# --- seed 000, Sec. "Combined mass and aerodynamic asymmetries" --------------
#: Near t = 34 s (text after Fig. 9): D ≈ 0.06, cot ψ0 ≈ 1.74, Eq. 17 gives 0.893, "p ≈ ω".
TEXT_D = 0.06
TEXT_COT_PSI0 = 1.74
TEXT_EQUILIBRIUM = 0.893
#: "roll yaw resonance (B/E = 1 or p = 1.05 ω for this body)", I_X/I_Y = 0.10.
TEXT_RESONANCE_P_OVER_OMEGA = 1.05
TEXT_INERTIA_RATIO = 0.10


def seed001_reference_trim() -> tuple[sp.Expr, sp.Expr]:
    """HC-EQ-5a [T/R]: ``(β_TR, α_TR)`` of mass and aerodynamic asymmetry at ``p = 0``.

    ``α_TR = α_0 − C_A z_cg/(C_mα d)``, ``β_TR = β_0 − C_A y_cg/(C_mα d)`` with
    ``α_0 = −C_m0/C_mα`` and ``β_0 = C_n0/C_mα``.
    """
    alpha0 = -s.Cm0 / s.Cm_alpha
    beta0 = s.Cn0 / s.Cm_alpha
    return (beta0 - s.CA * s.y_cg / (s.Cm_alpha * s.d), alpha0 - s.CA * s.z_cg / (s.Cm_alpha * s.d))


def seed001_roll_moment(alpha, beta) -> sp.Expr:
    """HC-EQ-6 [D]: ``M_X = q'S C_Nα (y_cg α − z_cg β)`` for a symmetric body."""
    return s.qbar * s.S * s.CN_alpha * (s.y_cg * alpha - s.z_cg * beta)
