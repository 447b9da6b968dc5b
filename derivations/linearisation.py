"""Derived pitch/yaw pair vs the numerical linearisation of the full 6-DOF.

Seed 004 Eqs. 1-2 (derived) against the CasADi Jacobian of the 6-DOF model
in (α, β, q, r) at frozen V and p, for the RVRTV at 30 km and 5 km/s.
"""

from __future__ import annotations

import numpy as np

import symrv
from symrv.numeric.models import angle_state_jacobian, pair_state_matrix, parameter_values
from symrv.report import ReportContext
from symrv.symbolic import reduce as R
from symrv.symbolic.symbols import SYM as s

V = 5000.0
RHO = 0.0184
ROLL_RATES = (0.0, 5.0, 18.85, 40.0, 60.0)


def _sorted(ev):
    return ev[np.lexsort((ev.imag, ev.real))]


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
        "",
        "| p [rad/s] | 6-DOF Jacobian | untruncated − Jacobian | paper − Jacobian |",
        "|---|---|---|---|",
    ]
    for p in ROLL_RATES:
        vals = parameter_values(rv, RHO)
        vals.update({s.qbar: 0.5 * RHO * V**2, s.V: V, s.p: p})
        ev_j = _sorted(np.linalg.eigvals(angle_state_jacobian(rv, V, RHO, p)))
        ev_f = _sorted(np.linalg.eigvals(pair_state_matrix(full, vals)))
        ev_p = _sorted(np.linalg.eigvals(pair_state_matrix(paper, vals)))
        ev_txt = ", ".join(f"{z.real:.5f}{z.imag:+.4f}i" for z in ev_j)
        lines.append(
            f"| {p:g} | {ev_txt} | {np.max(np.abs(ev_f - ev_j)):.1e} | "
            f"{np.max(np.abs(ev_p - ev_j)):.1e} |"
        )
    return "\n".join(lines) + "\n"


def run(ctx: ReportContext) -> None:
    """Write the eigenvalue comparison table."""
    ctx.write_text(
        "linearisation.md",
        table(),
        title="6-DOF linearisation vs derived pitch/yaw pair",
        group="seed 004 (unsymmetrical stability derivatives)",
        description="eigenvalues of the CasADi Jacobian vs the derived quartic's system",
    )
