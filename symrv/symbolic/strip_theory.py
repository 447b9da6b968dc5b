r"""Strip-theory moments of a circular cylinder spinning in cross flow (seed 003 App. I).

Brunk (1963) App. I (missing from the file; rebuilt here from its stated
assumptions): at α = 90° the section forces depend only on the local cross
flow.  A station at ``x`` (from the c.g., positive towards the nose) of a body
descending at ``V`` with rates ``(p, q, r)`` (fixed-plane axes, z along the
descent) moves with ``v_s = (0, r x, V − q x)``.  Per unit length it carries

* cross-flow drag ``−½ ρ d C_DC η |v_s| v_s`` (``C_DC`` the section drag
  coefficient, ``η`` the finite-length factor of Fig. 10), and
* a Magnus force ``¼ ρ d² C_Fp p (x̂ × v_s)`` (section Magnus coefficient
  ``C_Fp`` per ``pd/2V_local``, positive for the classical Magnus force).

Integrating ``x x̂ × dF`` from the base (``x = −x_b``) to the nose
(``x = x_n``) and normalising by ``½ρV² S d`` gives the derivatives of the
two-moment theory (:mod:`symrv.symbolic.fixed_plane`), derived here by
differentiation: ``C_nr`` and its cubic term ``C_nr3`` (per ``(rd/2V)³``),
``C_Mq``, the Magnus moment ``C_Mpπ/2`` (sign of the fixed-plane module) and
``C_Mpr``, plus ``C_N(π/2)`` and ``C_Mπ/2`` of the cross-flow drag.
"""

from __future__ import annotations

__all__ = ["ST", "StripDerivatives", "strip_derivatives", "yaw_moment_exact"]

from dataclasses import dataclass
from types import SimpleNamespace

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.symbols import strip_theory_symbols

#: The strip-theory symbols by their short names (``ST.x_b``, ``ST.CDC`` …), from the
#: glossary (:func:`symrv.symbolic.symbols.strip_theory_symbols`): ``ST.x_b`` is
#: ``SYM.x_base``, ``ST.eta`` is ``SYM.eta_fl``; ``d, V, rho, S`` are the glossary's.
ST = SimpleNamespace(**strip_theory_symbols())


@dataclass(frozen=True)
class StripDerivatives:
    """Strip-theory derivatives at α = 90° (seed 003 App. I, Eq. 15 and Fig. 37).

    Attributes
    ----------
    Cnr, Cnr3, CMq, CMp_pi2, CMpr, CN_pi2, CM_pi2 : sympy.Expr
        In ``x_n, x_b, d, S, C_DC, η, C_Fp``.
    """

    Cnr: sp.Expr
    Cnr3: sp.Expr
    CMq: sp.Expr
    CMp_pi2: sp.Expr
    CMpr: sp.Expr
    CN_pi2: sp.Expr
    CM_pi2: sp.Expr


def _section_moment_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Integrands of ``(C_M, C_n)`` per unit ``x`` and the normal force, in p̂, q̂, r̂."""
    s = ST
    x = s.x
    p = 2 * s.V * s.phat / s.d
    q = 2 * s.V * s.qhat / s.d
    r = 2 * s.V * s.rhat / s.d
    v_s = sp.Matrix([0, r * x, s.V - q * x])
    speed = sp.sqrt(v_s.dot(v_s))
    ex = sp.Matrix([1, 0, 0])
    dF = (
        -s.rho * s.d * s.CDC * s.eta * speed * v_s / 2
        + s.rho * s.d**2 * s.CFp * p * ex.cross(v_s) / 4
    )
    dM = (x * ex).cross(dF)
    norm = s.rho * s.V**2 * s.S * s.d / 2
    return dM[1] / norm, dM[2] / norm, -dF[2] / (s.rho * s.V**2 * s.S / 2)


@derived("the strip-theory derivatives (seed 003)")
def strip_derivatives() -> StripDerivatives:
    """Derive the strip-theory derivatives by differentiation and integration (seed 003 App. I).

    Returns
    -------
    StripDerivatives
        ``C_nr``, ``C_nr3``, ``C_Mq``, ``C_Mpπ/2``, ``C_Mpr``, ``C_N(π/2)``, ``C_Mπ/2``.
    """
    s = ST
    cM, cn, cN = _section_moment_coefficients()
    zero = {s.phat: 0, s.qhat: 0, s.rhat: 0}

    def integral(e: sp.Expr) -> sp.Expr:
        e = sp.simplify(e)
        return sp.factor(sp.integrate(e, (s.x, -s.x_b, s.x_n)))

    def deriv(e: sp.Expr, *vars_: sp.Symbol) -> sp.Expr:
        out = e
        for v in vars_:
            out = out.diff(v)
        return out.subs(zero)

    Cnr = integral(deriv(cn, s.rhat))
    Cnr3 = integral(deriv(cn, s.rhat, s.rhat, s.rhat) / 6)
    CMq = integral(deriv(cM, s.qhat))
    CMp = integral(-deriv(cn, s.phat))  # M_z ∋ −C_Mpπ/2 (pd/2V) (fixed-plane convention)
    CMpr = integral(deriv(cM, s.phat, s.rhat))
    CN = integral(cN.subs(zero))
    CM = integral(cM.subs(zero))
    return StripDerivatives(
        Cnr=Cnr, Cnr3=Cnr3, CMq=CMq, CMp_pi2=CMp, CMpr=CMpr, CN_pi2=CN, CM_pi2=CM
    )


@derived("the strip-theory yawing moment (seed 003)")
def yaw_moment_exact() -> sp.Expr:
    """Exact strip-theory yawing moment coefficient ``C_n(r̂)`` at ``p = q = 0`` (seed 003 Fig. 37).

    Returns
    -------
    sympy.Expr
        ``C_n`` as a function of ``r̂ = rd/2V`` (non-linear: the local cross
        flow grows with ``|r x|``).
    """
    s = ST
    _, cn, _ = _section_moment_coefficients()
    cn = sp.simplify(cn.subs({s.phat: 0, s.qhat: 0}))
    return sp.simplify(sp.integrate(cn, (s.x, -s.x_b, s.x_n)))
