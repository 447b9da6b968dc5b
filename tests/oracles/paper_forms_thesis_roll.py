"""The thesis's roll equation about the geometric axes (seed 002 Eq. 2-24), as printed.

Reference only: typed from the thesis "Dynamics of Ballistic Bodies with Variable
Asymmetries", Ch. II, never used by symrv itself.

Eq. 2-24 reads (OCR of the seed)::

    I'_x ṗ = (δZ (C_Nθ(β − β_J) − C_zo) − δY (C_Nθ(α − α_J) − C_yo))
             + (C_lp p d/2V + C_lo)

with ``I'_x = I_x/(QSd)`` (Eq. 2-21), δY, δZ the offsets of the geometric centre
from the centre of mass per unit length ``d`` (Table I gives them as Y_M/d, Z_M/d),
so ``δY = −y_cg/d``, ``δZ = −z_cg/d``, and ``β_J``, ``α_J`` the angles of
Eq. 2-22.  The printed form pairs δZ with C_zo and δY with C_yo; the thesis's own
Eq. 3-2 ("Equation (2-24) may be written in terms of roll-rate ratio as ...")
pairs δZ with C_yo and δY with C_zo.  Both are given; symbols as in
:data:`symrv.symbolic.symbols.SYM` (C_Nθ = CN_alpha, C_yo = CY0, C_zo = CZ0,
C_lp = Cl_p, C_lo = Cl0, Q = qbar).
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic.symbols import SYM as s


def _angles():
    """``β_J``, ``α_J`` (thesis Eq. 2-22), real symbols."""
    return sp.Symbol("beta_J", real=True), sp.Symbol("alpha_J", real=True)


def thesis_roll_geometric(printed_pairing: bool = False) -> sp.Expr:
    """Thesis Eq. 2-24 solved for ``ṗ``.

    Parameters
    ----------
    printed_pairing : bool, optional
        ``True``: the trim forces as printed in 2-24 (δZ with C_zo, δY with
        C_yo); ``False``: as in the thesis's Eq. 3-2 (δZ with C_yo, δY with C_zo).

    Returns
    -------
    sympy.Expr
        ``ṗ``.

    Examples
    --------
    >>> from tests.oracles.paper_forms_thesis_roll import thesis_roll_geometric
    >>> import sympy as sp
    >>> from symrv.symbolic.symbols import SYM
    >>> sp.expand(thesis_roll_geometric()).coeff(SYM.Cl0)
    S*d*qbar/Ix
    """
    beta_J, alpha_J = _angles()
    d, CN = s.d, s.CN_alpha
    dY, dZ = -s.y_cg / d, -s.z_cg / d
    Ixp = s.Ix / (s.qbar * s.S * d)
    c_z, c_y = (s.CZ0, s.CY0) if printed_pairing else (s.CY0, s.CZ0)
    rhs = (
        dZ * (CN * (s.beta - beta_J) - c_z)
        - dY * (CN * (s.alpha - alpha_J) - c_y)
        + s.Cl_p * s.p * d / (2 * s.V)
        + s.Cl0
    )
    return rhs / Ixp
