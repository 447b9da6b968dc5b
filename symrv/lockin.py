"""Roll-rate-ratio equation and roll lock-in (thesis Ch. III, Eqs. 3-2 to 3-4).

Derived from the model:

* ``λ = p/p_cr`` ⇒ ``λ̇ = ṗ/p_cr − λ ṗ_cr/p_cr`` with ``ṗ = M_X/I_X`` of
  :func:`symrv.symbolic.reduce.roll_equation` (principal axes; the inertial
  roll torques of products of inertia, usually ≪ M_X, are left out as in
  the thesis) and the quasi-steady trim ``α(λ), β(λ)`` of
  :func:`symrv.trim.ratio_form` (thesis Eq. 3-2);
* the equilibria ``λ̇ = 0`` (roll lock-in) and their Liapunov stability from
  the linearisation ``δλ̇ = (∂λ̇/∂λ) δλ`` (thesis Eqs. 3-3, 3-4), with the
  trim derivatives ``∂α/∂λ``, ``∂β/∂λ`` obtained by differentiating the
  derived trim.

The ``λ ṗ_cr/p_cr`` term scales as ``Q̇/(2Q)`` while the torque terms scale
as ``Q^½``: exact lock-in (``λ̇ ≡ 0``) is impossible while the dynamic
pressure changes; "lock-in" is then a near-zero ``λ̇``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.symbolic.symbols import SYM

__all__ = [
    "LockIn",
    "lock_in_equilibria",
    "roll_ratio_equation",
    "roll_ratio_rate",
    "trim_derivatives",
]

LAM = sp.Symbol("lam", positive=True)
PCR_RATE = sp.Symbol("pcr_rate", real=True)  # ṗ_cr / p_cr, 1/s


@derived("the trim derivatives (thesis Eq. 3-4)")
def trim_derivatives() -> tuple[sp.Expr, sp.Expr]:
    """Derive ``∂α/∂λ`` and ``∂β/∂λ`` of the quasi-steady trim (thesis Eq. 3-4).

    Differentiates :func:`symrv.trim.ratio_form` at constant ``μ`` and
    reference trims.

    Returns
    -------
    tuple of sympy.Expr
        ``(∂α/∂λ, ∂β/∂λ)`` in the symbols of :func:`symrv.trim.ratio_symbols`.
    """
    from symrv.trim import ratio_form, ratio_symbols

    r = ratio_symbols()
    xi = ratio_form()
    re, im = xi.as_real_imag()
    dbeta = sp.simplify(sp.diff(re, r["lam"]))
    dalpha = sp.simplify(sp.diff(im, r["lam"]))
    return dalpha, dbeta


@derived("the roll-ratio equation (thesis Eq. 3-2)")
def roll_ratio_equation(with_trim: bool = True) -> sp.Expr:
    """Derive the roll-rate-ratio equation ``λ̇`` (thesis Eq. 3-2).

    ``λ̇ = M_X(α, β, p = λ p_cr)/(I_X p_cr) − λ ṗ_cr/p_cr``, with ``M_X`` the
    model's external roll moment (c.g. offset × lateral force, ``C_lp``,
    ``C_l0``); with ``with_trim`` the angles are the quasi-steady trim
    ``α_T(λ), β_T(λ)`` of the symmetric vehicle.

    Parameters
    ----------
    with_trim : bool, optional
        Substitute the trim (``λ̇(λ)``); ``False`` keeps ``alpha``, ``beta``.

    Returns
    -------
    sympy.Expr
        ``λ̇`` in the glossary symbols, ``lam`` (λ) and ``pcr_rate``
        (``ṗ_cr/p_cr``); ``p_cr = [−C_mα q'Sd/(I − I_X)]^½`` (p > 0).
    """
    from symrv.symbolic.aero import symmetric_substitutions
    from symrv.symbolic.reduce import roll_equation
    from symrv.trim import _definitions, ratio_form, ratio_symbols

    s = SYM
    defs = _definitions()
    r = ratio_symbols()
    p_cr = defs["p_cr"]
    xi = ratio_form().xreplace(
        {
            r["lam"]: LAM,
            r["mu"]: defs["mu"],
            r["alpha_TR"]: defs["alpha_TR"],
            r["beta_TR"]: defs["beta_TR"],
            r["delta_alpha"]: defs["delta_alpha"],
            r["delta_beta"]: defs["delta_beta"],
        }
    )
    beta_T, alpha_T = xi.as_real_imag()
    M_X = roll_equation().M_X.xreplace(symmetric_substitutions())
    M_X = M_X.xreplace({s.p: LAM * p_cr})
    if with_trim:
        M_X = M_X.xreplace({s.alpha: alpha_T, s.beta: beta_T})
    return M_X / (s.Ix * p_cr) - LAM * PCR_RATE


@derived("the compiled lock-in functions")
def _compiled():
    from symrv.numeric.bridge import to_casadi
    from symrv.symbolic.six_dof import parameter_symbols

    s = SYM
    lam_dot = roll_ratio_equation(True)
    slope = sp.diff(lam_dot, LAM)
    inputs = {
        "theta": [*parameter_symbols(), s.I, s.CN_alpha],
        "flight": [s.qbar, s.V],
        "lam": LAM,
        "pcr_rate": PCR_RATE,
    }
    return to_casadi({"lam_dot": lam_dot, "slope": slope}, inputs, name="roll_ratio")


def _theta(vehicle: Vehicle, density: float) -> list[float]:
    from symrv.numeric.models import parameter_vector

    if vehicle.Iy != vehicle.Iz:
        raise ValueError("the roll-rate-ratio equation (thesis Eq. 3-2) needs I_Y = I_Z")
    if not vehicle.aero.Cm_alpha < 0:
        raise ValueError(
            f"p_cr is imaginary for C_mα = {vehicle.aero.Cm_alpha} ≥ 0 (statically unstable)"
        )
    return [*parameter_vector(vehicle, density), vehicle.Iy, vehicle.aero.CN_alpha]


def roll_ratio_rate(
    vehicle: Vehicle,
    condition: FlightCondition,
    lam,
    pcr_rate: float = 0.0,
):
    """Evaluate ``λ̇`` of thesis Eq. 3-2 at roll-rate ratios ``lam`` (1/s).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle (``I_Y = I_Z``) with its asymmetries.
    condition : FlightCondition
        Speed and density (the roll rate is set by ``lam``).
    lam : float or array
        Roll-rate ratios ``λ ≥ 0`` (for p > 0).
    pcr_rate : float, optional
        ``ṗ_cr/p_cr`` (1/s); ``Q̇/(2Q)`` along a trajectory, 0 at frozen ``q'``.

    Returns
    -------
    float or numpy.ndarray
        ``λ̇``.
    """
    f = _compiled()
    lam_arr = np.atleast_1d(np.asarray(lam, dtype=float))
    fm = f.map(lam_arr.size)
    out = fm(
        _theta(vehicle, condition.density),
        [condition.dynamic_pressure, condition.velocity],
        lam_arr,
        pcr_rate,
    )
    res = np.array(out[0]).ravel()
    return res if np.ndim(lam) else float(res[0])


@dataclass(frozen=True)
class LockIn:
    """An equilibrium of the roll-rate ratio (thesis Eqs. 3-2, 3-3).

    Attributes
    ----------
    lam : float
        Equilibrium ``λ_eq`` (``λ̇ = 0``).
    slope : float
        ``∂λ̇/∂λ`` at ``λ_eq`` (1/s): the Liapunov coefficient of Eq. 3-4.
    stable : bool
        ``slope < 0``.
    """

    lam: float
    slope: float
    stable: bool


def lock_in_equilibria(
    vehicle: Vehicle,
    condition: FlightCondition,
    pcr_rate: float = 0.0,
    lam_max: float = 5.0,
    samples: int = 4001,
) -> list[LockIn]:
    """Find the roll lock-in equilibria ``λ̇(λ) = 0`` and their stability (thesis Eq. 3-4).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with asymmetries.
    condition : FlightCondition
        Speed and density.
    pcr_rate : float, optional
        ``ṗ_cr/p_cr`` (1/s).
    lam_max : float, optional
        Search ``0 < λ ≤ lam_max``.
    samples : int, optional
        Bracketing grid size; each sign change is refined by Brent's method.

    Returns
    -------
    list of LockIn
        Equilibria in increasing ``λ``.
    """
    from scipy.optimize import brentq

    lam = np.linspace(lam_max / samples, lam_max, samples)
    vals = roll_ratio_rate(vehicle, condition, lam, pcr_rate)
    out = []
    f = _compiled()
    theta = _theta(vehicle, condition.density)
    flight = [condition.dynamic_pressure, condition.velocity]
    for i in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0):
        root = brentq(
            lambda x: roll_ratio_rate(vehicle, condition, x, pcr_rate),
            lam[i],
            lam[i + 1],
            xtol=1e-14,
            rtol=1e-13,
        )
        slope = float(f(theta, flight, root, pcr_rate)[1])
        out.append(LockIn(lam=float(root), slope=slope, stable=slope < 0))
    return out
