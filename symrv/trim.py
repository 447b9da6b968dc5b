"""Quasi-steady trim of a rolling vehicle, in numbers (seeds 001, 002 Ch. III, 004 Ref. 7).

The forms are derived in :mod:`symrv.symbolic.trim`: the particular solution
``ξ_T = C̄/B̄`` of the complex angle-of-attack equation (seed 001 Eq. 2) and
its ratio form (seed 001 Eqs. 3–5), ``ξ_T = [(β_TR − λ²δ_β) + i(α_TR −
λ²δ_α)] / [(1 − λ²) + iμλ]`` in the roll-rate ratio ``λ = p/p_cr``, the
damping ratio ``μ`` and the reference trims of mass/aerodynamic asymmetry
``β_TR + iα_TR`` and of inertia asymmetry ``δ_β + iδ_α``
(:func:`trim_from_ratios`, :func:`trim_ratios`).

For a vehicle with unsymmetrical derivatives or ``I_Y ≠ I_Z`` the complex
equation does not hold; :func:`trim_angle` then solves the static part of
the coupled pair (seed 004 Eqs. 1–2, ``α_T = (F_αB_β − E_αF_β)/ℓ``,
``β_T = (B_αF_β − E_βF_α)/ℓ``), which equals ``C̄/B̄`` in the symmetric
limit.
"""

from __future__ import annotations

__all__ = [
    "TrimRatios",
    "trim_angle",
    "trim_from_ratios",
    "trim_orientation",
    "trim_ratios",
]

import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.linear import linear_model
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import parameter_values

if TYPE_CHECKING:
    from symrv.numeric import bridge
else:
    bridge = lazy_import("symrv.numeric.bridge")


def trim_angle(vehicle: Vehicle, condition: FlightCondition) -> complex:
    """Quasi-steady complex trim ``ξ_T = β_T + iα_T`` (rad), seed 001 Eq. 2.

    Solves the static part of the derived coupled pitch/yaw pair (equal to
    ``C̄/B̄`` of the complex equation for a symmetric vehicle; valid for
    unsymmetrical derivatives too, seed 004 Ref. 7).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its asymmetries produce the trim).
    condition : FlightCondition
        Frozen speed, density and roll rate.

    Returns
    -------
    complex
        ``β_T + iα_T``.

    Raises
    ------
    ZeroDivisionError
        If the static determinant ``ℓ`` vanishes (unbounded trim: undamped
        resonance, or the static-instability boundary of seed 004 Eq. 40).

    Examples
    --------
    >>> import symrv
    >>> from symrv.trim import trim_angle
    >>> body = symrv.load_vehicle("rvrtv").replace(z_cg=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> xi = trim_angle(body, condition)  # β_T + iα_T, rad
    >>> round(xi.real, 9), round(xi.imag, 7)
    (4.267e-06, 0.0005801)
    """
    c = linear_model(vehicle, condition).coefficients
    ell = c["B_alpha"] * c["B_beta"] - c["E_alpha"] * c["E_beta"]
    if ell == 0:
        raise ZeroDivisionError(
            "trim is unbounded: the static determinant B_α B_β − E_α E_β is zero "
            "(undamped resonance or the static-instability boundary)"
        )
    alpha = (c["F_alpha"] * c["B_beta"] - c["E_alpha"] * c["F_beta"]) / ell
    beta = (c["B_alpha"] * c["F_beta"] - c["E_beta"] * c["F_alpha"]) / ell
    return complex(beta, alpha)


def trim_from_ratios(lam, mu, ref_aero, ref_inertia):
    """Trim from the ratios of seed 001 Eqs. 3–4 (vectorised over numpy arrays).

    ``ξ_T = (ref_aero − λ² ref_inertia) / ((1 − λ²) + iμλ)``, the form
    derived by :func:`symrv.symbolic.trim.ratio_form`.

    Parameters
    ----------
    lam : float or array
        Roll-rate ratio ``λ = p/p_cr`` (≥ 0).
    mu : float or array
        Damping ratio (seed 001 Eq. 5; sign of ``p``).
    ref_aero : complex or array
        Reference trim of mass and aerodynamic asymmetry ``β_TR + iα_TR``.
    ref_inertia : complex or array
        Reference trim of inertia asymmetry ``δ_β + iδ_α``.

    Returns
    -------
    complex or numpy.ndarray
        ``β_T + iα_T``.  At ``λ = 1`` with ``μ = 0`` the trim is unbounded:
        the result is ``inf`` (complex) and a :class:`RuntimeWarning` is
        issued.

    Examples
    --------
    >>> from symrv.trim import trim_from_ratios
    >>> trim_from_ratios(0.0, 0.1, 0.01j, 0)  # λ = 0: the reference trim
    0.01j
    >>> xi = trim_from_ratios(0.5, 0.1, 0.01j, 0)
    >>> round(xi.real, 6), round(xi.imag, 6)
    (0.000885, 0.013274)
    """
    lam = np.asarray(lam, dtype=float)
    mu = np.asarray(mu, dtype=float)
    if np.any(lam < 0):
        raise ValueError(f"lam must be ≥ 0 (λ = p/p_cr has the sign of p/p_cr), got {lam}")
    den = (1 - lam**2) + 1j * mu * lam
    num = np.asarray(ref_aero, dtype=complex) - lam**2 * np.asarray(ref_inertia, dtype=complex)
    zero = den == 0
    if np.any(zero):
        warnings.warn(
            "undamped resonance (λ = 1, μ = 0): the quasi-steady trim is unbounded",
            RuntimeWarning,
            stacklevel=2,
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(zero, complex(np.inf, np.inf), num / np.where(zero, 1, den))
    return complex(out) if out.ndim == 0 else out


def trim_orientation(lam, mu, ref_aero, ref_inertia):
    """Aerodynamic roll angle ``φ`` of the trim (seed 001 Eq. 4, Fig. 2), rad.

    ``ξ_T = |ξ_T| (sin φ + i cos φ)``; ``φ = atan2(Re N, Im N) + atan2(μλ,
    1 − λ²)`` with ``N = ref_aero − λ² ref_inertia``: the second term runs
    continuously 0 → π/2 (λ = 1) → π (λ → ∞) for ``μλ > 0``.  Arrays along
    ``lam`` are unwrapped so the curve is continuous.

    Parameters
    ----------
    lam, mu, ref_aero, ref_inertia
        As in :func:`trim_from_ratios`.

    Returns
    -------
    float or numpy.ndarray
        ``φ`` in rad.

    Examples
    --------
    >>> from symrv.trim import trim_orientation
    >>> round(float(trim_orientation(0.5, 0.1, 0.01j, 0)), 6)
    0.066568
    """
    lam = np.asarray(lam, dtype=float)
    mu = np.asarray(mu, dtype=float)
    num = np.asarray(ref_aero, dtype=complex) - lam**2 * np.asarray(ref_inertia, dtype=complex)
    phi = np.arctan2(num.real, num.imag) + np.arctan2(mu * lam, 1 - lam**2)
    if phi.ndim:
        phi = np.unwrap(phi)
    return float(phi) if phi.ndim == 0 else phi


@dataclass(frozen=True)
class TrimRatios:
    """Seed 001 Eq. 5 quantities of a vehicle at one condition.

    Attributes
    ----------
    p_cr : float
        Critical roll rate, rad/s (sign of ``p``).
    lam : float
        ``p/p_cr`` (≥ 0).
    mu : float
        Damping ratio (sign of ``p``).
    ref_aero : complex
        ``β_TR + iα_TR``.
    ref_inertia : complex
        ``δ_β + iδ_α``.
    """

    p_cr: float
    lam: float
    mu: float
    ref_aero: complex
    ref_inertia: complex


def trim_ratios(vehicle: Vehicle, condition: FlightCondition) -> TrimRatios:
    """Evaluate seed 001 Eq. 5 and the reference trims for a symmetric vehicle.

    Parameters
    ----------
    vehicle : Vehicle
        Axisymmetric aerodynamics and ``I_Y = I_Z`` (seed 001 assumptions
        (b), (c)).
    condition : FlightCondition
        Speed, density and roll rate.

    Returns
    -------
    TrimRatios
        ``p_cr, λ, μ`` and the reference trims.

    Raises
    ------
    ValueError
        For ``I_Y ≠ I_Z``, non-axisymmetric aerodynamics, or a statically
        unstable vehicle (``C_mα ≥ 0``: ``p_cr`` imaginary).

    Examples
    --------
    >>> import symrv
    >>> from symrv.trim import trim_ratios
    >>> body = symrv.load_vehicle("rvrtv").replace(z_cg=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> r = trim_ratios(body, condition)
    >>> round(r.p_cr, 4), round(r.lam, 6), round(r.mu, 6)
    (47.4656, 0.39713, 0.0156)
    """
    a = vehicle.aero
    symmetric_derivatives = (
        a.CY_beta == a.CZ_alpha == -a.CN_alpha
        and a.Cn_beta == -a.Cm_alpha
        and a.Cn_r == a.Cm_q
        and a.Cn_betadot == -a.Cm_alphadot
        and a.Cn_p_alpha == a.Cm_p_beta
    )
    if vehicle.Iy != vehicle.Iz or not symmetric_derivatives or vehicle.Jyz != 0:
        raise ValueError(
            "seed 001's ratios need I_Y = I_Z, J_YZ = 0 and axisymmetric aerodynamics; "
            "use trim_angle() for an unsymmetrical vehicle"
        )
    if not a.Cm_alpha < 0:
        raise ValueError(
            f"p_cr = [−C_mα q'Sd/(I − I_X)]^½ is imaginary for C_mα = {a.Cm_alpha} ≥ 0 "
            "(statically unstable vehicle)"
        )
    if condition.density <= 0:
        raise ValueError("p_cr vanishes in vacuum (density 0): λ is undefined")
    vals = parameter_values(vehicle, condition.density)
    vals.update(
        {
            "qbar": condition.dynamic_pressure,
            "V": condition.velocity,
            "p": abs(condition.roll_rate),
            "It": vehicle.Iy,
        }
    )
    sign = -1.0 if condition.roll_rate < 0 else 1.0
    f, inputs = _ratio_function()
    num = {k: float(v) for k, v in f(x=[float(vals[x]) for x in inputs]).items()}
    return TrimRatios(
        p_cr=sign * num["p_cr"],
        lam=num["lam"],
        mu=sign * num["mu"],
        ref_aero=complex(num["beta_TR"], num["alpha_TR"]),
        ref_inertia=complex(num["delta_beta"], num["delta_alpha"]),
    )


@derived("the compiled seed 001 ratios (Eq. 5)")
def _ratio_function() -> tuple[Any, tuple[str, ...]]:
    """The compiled definitions of seed 001 Eq. 5 and the names of their inputs, in order."""
    defs = symbolic.trim.ratio_definitions()
    free = set().union(*(e.free_symbols for e in defs.values()))
    inputs = sorted(free, key=lambda x: x.name)
    f = bridge.to_casadi(dict(defs), {"x": inputs}, name="trim_ratios")
    return f, tuple(x.name for x in inputs)
