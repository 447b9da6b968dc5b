"""Brunk (1963, seed 003) printed/reconstructed forms, typed in for comparison.

Typed from the report's legible fragments through docs/equations.md §4
(BR-EQ-0 … BR-EQ-9); used only by tests and the report script.  symrv
derives its own forms in :mod:`symrv.symbolic.fixed_plane` and
:mod:`symrv.symbolic.strip_theory`.

The report's sign conventions cannot be recovered; the forms below are
written in symrv's fixed-plane convention (that module's docstring), i.e.
with the signs the report's *stated relations* require:

* Eq. 1 as the OCR prints it (no minus sign is visible):
  ``r_ss = (C_Mpπ/2 / C_nr) p``; docs/equations.md adds a minus (``sign=-1``);
* Eq. 2 as docs/equations.md rebuilds it (its second term carries ``cos θ``);
* the special case as printed, ``C_Mpπ/2 sin θ = −C_nr``;
* Eqs. 3-8 and BR-EQ-9 as in docs/equations.md.

Glossary: C_Mπ/2 → FP.CM, C_Mpπ/2 → FP.CMp, C_nr → FP.Cnr, C_Mq → FP.CMq,
C_Mpr → FP.CMpr, C_Mzo → FP.CMzo, I → FP.It, I_x → FP.Ix, θ_ss → FP.theta,
ψ̇_ss → FP.psidot.
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.fixed_plane import FP

FT = 0.3048
SLUG = 14.593902937206364
LBF = 4.4482216152605
PSF = LBF / FT**2


def J() -> sp.Expr:
    """Effective inertia ratio ``I_x/I − K L² C_Mpr`` of Eq. 2 and Eq. 6."""
    return FP.Ix / FP.It - FP.K * FP.L**2 * FP.CMpr


def eq1_yaw_rate(sign: int = 1) -> sp.Expr:
    """Eq. 1: ``r_ss = sign · (C_Mpπ/2/C_nr) p``.

    ``sign=+1`` as the OCR, −1 as docs/equations.md.
    """
    return sign * FP.CMp / FP.Cnr * FP.p


def eq1_azimuth_rate(sign: int = 1) -> sp.Expr:
    """Eq. 1, second form: ``ψ̇_ss = r_ss / cos θ_ss``."""
    return eq1_yaw_rate(sign) / sp.cos(FP.theta)


def eq2_before_eq1() -> sp.Expr:
    """Eq. 2 before Eq. 1 is used: ``sin θ = K C_Mπ/2/ψ̇² − J p/ψ̇`` (BR-EQ-2, our signs)."""
    return FP.K * FP.CM / FP.psidot**2 - J() * FP.p / FP.psidot


def eq2_attitude() -> sp.Expr:
    """Eq. 2 as rebuilt: ``sin θ = K C_Mπ/2/ψ̇² − (C_nr/C_Mpπ/2) J cos θ`` (BR-EQ-2, our signs)."""
    return FP.K * FP.CM / FP.psidot**2 - FP.Cnr / FP.CMp * J() * sp.cos(FP.theta)


def eq2a_special_case() -> sp.Expr:
    """§V.A special case p = −ψ̇ sin θ as printed: ``C_Mpπ/2 sin θ + C_nr = 0`` (residual)."""
    return FP.CMp * sp.sin(FP.theta) + FP.Cnr


def eq3_yaw_rate() -> sp.Expr:
    """Eq. 3: ``r_ss = −C_Mzo / (L C_nr)``."""
    return -FP.CMzo / (FP.L * FP.Cnr)


def eq4_attitude() -> sp.Expr:
    """Eq. 4, first form: ``sin θ = K C_Mπ/2 / (ψ̇² (1 − I_x/I))``."""
    return FP.K * FP.CM / (FP.psidot**2 * (1 - FP.Ix / FP.It))


def eq4_velocity_free() -> sp.Expr:
    """Eq. 4 with Eq. 3: ``sin θ/cos²θ = K L² C_Mπ/2 C_nr² / ((1 − I_x/I) C_Mzo²)`` (RHS)."""
    return FP.K * FP.L**2 * FP.CM * FP.Cnr**2 / ((1 - FP.Ix / FP.It) * FP.CMzo**2)


def eq5_flat_spin() -> sp.Expr:
    """Eq. 5, very flat spins: ``tan θ ≈ K C_Mπ/2 / (r_ss² (1 − I_x/I))``."""
    return FP.K * FP.CM / (FP.r**2 * (1 - FP.Ix / FP.It))


def eq6_static(CMp: float, Cnr: float, J_value: float) -> bool:
    """Eq. 6 (with ``C_nr < 0``): ``|C_Mpπ/2| > |C_nr| J`` (our sign: magnitude)."""
    return Cnr < 0 and abs(CMp) > abs(Cnr) * J_value


def eq7_real_root() -> sp.Expr:
    """Eq. 7: ``λ₁ ≈ K L C_nr``."""
    return FP.K * FP.L * FP.Cnr


def eq8_pitch_roots() -> tuple[sp.Expr, sp.Expr]:
    """Eq. 8: ``λ₂,₃ ≈ ½ K L C_Mq ± i r_ss``."""
    return FP.K * FP.L * FP.CMq / 2 + sp.I * FP.r, FP.K * FP.L * FP.CMq / 2 - sp.I * FP.r


def br_eq0_elevation() -> sp.Expr:
    """BR-EQ-0 (Lagrangian) ``I θ̈ + I ψ̇² sin θ cos θ − I_x p ψ̇ cos θ − M_θ`` with θ̈ → q̇.

    Its gyroscopic sign belongs to docs/equations.md's ``p``; in symrv's convention
    (``p = φ̇ − ψ̇ sin θ``) the same equation has ``+I_x p ψ̇ cos θ``.
    """
    qdot, M = sp.symbols("qdot M_theta")
    return (
        FP.It * qdot
        + FP.It * FP.psidot**2 * sp.sin(FP.theta) * sp.cos(FP.theta)
        - FP.Ix * FP.p * FP.psidot * sp.cos(FP.theta)
        - M
    )


def descent_velocity(W: float, rho: float, Sp: float, CDC: float) -> float:
    """BR-EQ-9 typed: ``V = (2W/(ρ S_p C_DC))^½``."""
    return (2.0 * W / (rho * Sp * CDC)) ** 0.5


def strip_cnr_typed(CDC_eta: float, x_n: float, x_b: float, S: float, d: float) -> float:
    """Cross-flow yaw damping typed from the linear strip integral (App. I, "Eq. 15").

    ``C_nr = −(2 C_DC η / (S d)) ∫ x² dx = −2 C_DC η (x_n³ + x_b³) / (3 S d)``.
    """
    return -2.0 * CDC_eta * (x_n**3 + x_b**3) / (3.0 * S * d)


# Table V (printed), cases 1 and 3: (approximation, exact, from 6-DOF histories).
TABLE_V = {
    1: {
        "lambda1": (-0.0840, -0.0840, None),
        "lambda23": (-0.0420 + 26.60j, -0.0434 + 27.0j, -0.042 + 26.9j),
    },
    3: {
        "lambda1": (-0.2933, -0.2935, -0.24),
        "lambda23": (-0.1469 + 51.02j, -0.1468 + 51.00j, -0.158 + 51.0j),
    },
}
