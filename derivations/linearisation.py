"""Derived pitch/yaw pair vs the numerical linearisation of the full 6-DOF.

Seed 004 Eqs. 1-2 (derived) against the CasADi Jacobian of the 6-DOF model
in (α, β, q, r) at frozen V and p, for the RVRTV at 30 km and 5 km/s.
"""

from __future__ import annotations

import numpy as np

import symrv
from derivations.seed004_stability import GROUP
from symrv.numeric.models import angle_state_jacobian, pair_state_matrix
from symrv.parameters import parameter_values
from symrv.report import ReportContext, residual
from symrv.symbolic import reduce as R
from symrv.symbolic.parameters import symbol_values
from symrv.symbolic.symbols import SYM as s
from tests.oracles.compare import matched_roots

V = 5000.0
RHO = 0.0184
ROLL_RATES = (0.0, 5.0, 18.85, 40.0, 60.0)


def _sorted(ev):
    """Conjugate pairs together, slow pair first: by |Im m| (rounded, so that equal roots
    stay in one order whatever their round-off), then by Im m."""
    return ev[np.lexsort((ev.imag, np.round(np.abs(ev.imag), 6)))]


def _matched_difference(a: np.ndarray, b: np.ndarray) -> float:
    """Largest |a_i − b_j| over the one-to-one matching of nearest roots."""
    x, y = matched_roots(a, b)
    return float(np.abs(x - y).max())


def table() -> str:
    rv = symrv.load_vehicle("rvrtv")
    full = R.pitch_yaw_equations(homogeneous=lambda e: True).coefficients
    paper = R.pitch_yaw_equations().coefficients
    lines = [
        "# Linearised 6-DOF vs the derived pitch/yaw pair",
        "",
        f"RVRTV (catalogue), V = {V:g} m/s, ρ = {RHO} kg/m³, roll DOF frozen. Eigenvalues of",
        "the CasADi Jacobian of the full 6-DOF in (α, β, q, r); of the derived pair without",
        "truncation (exact small-amplitude linearisation); and of the pair with the paper's",
        "truncation (seed 004 Eqs. 1-2). The truncation drops products of two aerodynamic",
        "rates, so its eigenvalues move by O(ε²ω) (see tests/integration/test_linearisation.py).",
        "The untruncated pair is the Jacobian's system: their eigenvalues agree to round-off,",
        "printed as its bound (relative to the largest \\|m\\|).",
        "",
        "| p [rad/s] | 6-DOF Jacobian | untruncated − Jacobian, relative "
        "| paper − Jacobian [1/s] |",
        "|---|---|---|---|",
    ]
    for p in ROLL_RATES:
        vals = symbol_values(parameter_values(rv, RHO))
        vals.update({s.qbar: 0.5 * RHO * V**2, s.V: V, s.p: p})
        ev_j = _sorted(np.linalg.eigvals(angle_state_jacobian(rv, V, RHO, p)))
        ev_f = _sorted(np.linalg.eigvals(pair_state_matrix(full, vals)))
        ev_p = _sorted(np.linalg.eigvals(pair_state_matrix(paper, vals)))
        ev_txt = ", ".join(f"{z.real:.5f}{z.imag:+.4f}i" for z in ev_j)
        # 1e-12: a computed eigenvalue is exact to about eps × ‖A‖ ≈ 2.2e-16 × 1.2e3 1/s²
        # ≈ 3e-13 1/s (the stiffness entries ω² dominate ‖A‖); relative to max |m| ≥ 34 1/s
        # that is < 1e-14, so the bound leaves a factor 100 for another LAPACK kernel.
        untruncated = _matched_difference(ev_f, ev_j) / np.max(np.abs(ev_j))
        lines.append(
            f"| {p:g} | {ev_txt} | {residual(untruncated, 1e-12)} | "
            f"{_matched_difference(ev_p, ev_j):.1e} |"
        )
    return "\n".join(lines) + "\n"


def run(ctx: ReportContext) -> None:
    """Write the eigenvalue comparison table (in the report's seed-004 group)."""
    text = table()
    ctx.write_text(
        "linearisation.md",
        text,
        title="6-DOF linearisation vs derived pitch/yaw pair",
        group=GROUP,
        description="eigenvalues of the CasADi Jacobian vs the derived quartic's system",
    )
