"""Roll-rate-ratio equation and roll lock-in, in numbers (thesis Ch. III, Eqs. 3-2 to 3-4).

The roll-rate-ratio equation ``λ̇(λ)`` (thesis Eq. 3-2) and its slope
``∂λ̇/∂λ`` are derived in :mod:`symrv.symbolic.lockin` from the model's roll
moment and the quasi-steady trim; here they are compiled and evaluated
(:func:`roll_ratio_rate`), and the equilibria ``λ̇ = 0`` (roll lock-in) are
found with their Liapunov stability from the linearisation ``δλ̇ = (∂λ̇/∂λ)
δλ`` (thesis Eqs. 3-3, 3-4, :func:`lock_in_equilibria`).

The ``λ ṗ_cr/p_cr`` term scales as ``Q̇/(2Q)`` while the torque terms scale
as ``Q^½``: exact lock-in (``λ̇ ≡ 0``) is impossible while the dynamic
pressure changes; "lock-in" is then a near-zero ``λ̇``.
"""

from __future__ import annotations

__all__ = [
    "LockIn",
    "lock_in_equilibria",
    "roll_ratio_rate",
]

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import SYMMETRIC, parameter_values

if TYPE_CHECKING:
    import scipy.optimize as optimize

    from symrv.numeric import bridge
else:
    optimize = lazy_import("scipy.optimize")
    bridge = lazy_import("symrv.numeric.bridge")


@derived("the compiled lock-in functions")
def _compiled():
    s = symbolic.symbols.SYM
    rr = symbolic.symbols.roll_ratio_symbols()
    lam_dot = symbolic.lockin.roll_ratio_equation(True)
    slope = symbolic.lockin.roll_ratio_slope(True)
    inputs = {
        "theta": list(symbolic.parameters.parameter_symbols(SYMMETRIC)),
        "flight": [s.qbar, s.V],
        "lam": rr["lam"],
        "pcr_rate": rr["pcr_rate"],
    }
    return bridge.to_casadi({"lam_dot": lam_dot, "slope": slope}, inputs, name="roll_ratio")


def _theta(vehicle: Vehicle, density: float) -> list[float]:
    if vehicle.Iy != vehicle.Iz:
        raise ValueError("the roll-rate-ratio equation (thesis Eq. 3-2) needs I_Y = I_Z")
    if not vehicle.aero.Cm_alpha < 0:
        raise ValueError(
            f"p_cr is imaginary for C_mα = {vehicle.aero.Cm_alpha} ≥ 0 (statically unstable)"
        )
    return list(SYMMETRIC.vector(parameter_values(vehicle, density)))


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

    Examples
    --------
    >>> import symrv
    >>> from symrv.lockin import roll_ratio_rate
    >>> body = symrv.load_vehicle("rvrtv").replace(z_cg=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(roll_ratio_rate(body, condition, 1.0), 6)
    -0.205484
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

    Examples
    --------
    >>> import symrv
    >>> from symrv.lockin import lock_in_equilibria
    >>> body = symrv.load_vehicle("rvrtv").replace(z_cg=0.001, aero__Cn0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> [(round(e.lam, 6), e.stable) for e in lock_in_equilibria(body, condition)]
    [(0.99886, True)]
    """
    lam = np.linspace(lam_max / samples, lam_max, samples)
    vals = roll_ratio_rate(vehicle, condition, lam, pcr_rate)
    out = []
    f = _compiled()
    theta = _theta(vehicle, condition.density)
    flight = [condition.dynamic_pressure, condition.velocity]
    for i in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0):
        root = optimize.brentq(
            lambda x: roll_ratio_rate(vehicle, condition, x, pcr_rate),
            lam[i],
            lam[i + 1],
            xtol=1e-14,
            rtol=1e-13,
        )
        slope = float(f(theta, flight, root, pcr_rate)[1])
        out.append(LockIn(lam=float(root), slope=slope, stable=slope < 0))
    return out
