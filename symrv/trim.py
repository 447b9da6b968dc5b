"""Quasi-steady trim of a rolling vehicle (seeds 001, 002 Ch. III, 004 Ref. 7).

Derived from the complex angle-of-attack equation of
:func:`symrv.symbolic.reduce.complex_aoa_equation` with frozen
coefficients: the particular solution ``ξ_T = C̄/B̄`` (seed 001 Eq. 2).

The ratio form of seed 001 Eqs. 3–5 is *derived* by eliminating the
vehicle parameters in favour of the roll-rate ratio ``λ = p/p_cr``, the
damping ratio ``μ``, the reference trims of mass/aerodynamic asymmetry
``β_TR + iα_TR`` and of inertia asymmetry ``δ_β + iδ_α``
(:func:`ratio_form`): ``ξ_T = [(β_TR − λ²δ_β) + i(α_TR − λ²δ_α)] /
[(1 − λ²) + iμλ]``.

For a vehicle with unsymmetrical derivatives or ``I_Y ≠ I_Z`` the complex
equation does not hold; :func:`trim_angle` then solves the static part of
the coupled pair (seed 004 Eqs. 1–2, ``α_T = (F_αB_β − E_αF_β)/ℓ``,
``β_T = (B_αF_β − E_βF_α)/ℓ``), which equals ``C̄/B̄`` in the symmetric
limit.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.symbolic.symbols import SYM, ratio_symbols

__all__ = [
    "TrimRatios",
    "pair_trim_symbolic",
    "ratio_form",
    "ratio_symbols",
    "trim_angle",
    "trim_from_ratios",
    "trim_orientation",
    "trim_ratios",
    "trim_symbolic",
]


@derived("the quasi-steady trim (seed 001 Eq. 2)")
def trim_symbolic() -> sp.Expr:
    """Derive the quasi-steady complex trim ``ξ_T = C̄/B̄`` (seed 001 Eq. 2).

    Returns
    -------
    sympy.Expr
        ``β_T + iα_T`` in the glossary symbols (symmetric vehicle).
    """
    from symrv.symbolic.reduce import complex_aoa_equation

    eq = complex_aoa_equation()
    return eq.C / eq.B


@derived("the reference trims (seed 001 Eq. 5)")
def _definitions() -> dict[str, sp.Expr]:
    """Seed 001 Eq. 5 and the text's reference trims, as definitions of new variables."""
    s = SYM
    chi_I = s.I - s.Ix
    p_cr = sp.sqrt(-s.Cm_alpha * s.qbar * s.S * s.d / chi_I)  # p > 0
    rho = 2 * s.qbar / s.V**2
    mu = (
        -sp.sqrt(rho)
        * s.S
        * ((s.CA - s.CN_alpha) / (2 * s.m) + s.d**2 / 4 * (s.Cm_q + s.Cm_p_beta) / chi_I)
        / sp.sqrt(-s.Cm_alpha * s.S * s.d / (2 * chi_I))
    )
    return {
        "p_cr": p_cr,
        "lam": s.p / p_cr,
        "mu": mu,
        "alpha_TR": -s.Cm0 / s.Cm_alpha - s.CA * s.z_cg / (s.Cm_alpha * s.d),
        "beta_TR": s.Cn0 / s.Cm_alpha - s.CA * s.y_cg / (s.Cm_alpha * s.d),
        "delta_alpha": s.Jxz / chi_I,
        "delta_beta": s.Jxy / chi_I,
    }


@derived("the trim in lambda and mu (seed 001 Eqs. 3-4)")
def ratio_form() -> sp.Expr:
    """Derive seed 001 Eqs. 3–4: ``ξ_T`` in ``λ, μ`` and the reference trims.

    Each definition of Eq. 5 and the text (``λ = p/p_cr``, ``μ``, ``α_TR``,
    ``β_TR``, ``δ_α = J_XZ/(I − I_X)``, ``δ_β = J_XY/(I − I_X)``) is solved
    for one model parameter (``p``, ``C_mq``, ``C_m0``, ``C_n0``, ``J_XZ``,
    ``J_XY``), substituted into :func:`trim_symbolic`, and the result
    simplified; every other parameter cancels.

    Returns
    -------
    sympy.Expr
        ``ξ_T`` in the symbols of :func:`ratio_symbols` (``p > 0``,
        statically stable vehicle).

    Raises
    ------
    RuntimeError
        If a model parameter survives the elimination.
    """
    s = SYM
    r = ratio_symbols()
    # Work in the statically stable, p > 0 region so that the square roots simplify.
    p_pos = sp.Symbol("p_pos", positive=True)
    pos = {
        s.Cm_alpha: -sp.Symbol("mCma", positive=True),
        s.I: s.Ix + sp.Symbol("dI", positive=True),
        s.p: p_pos,
    }
    defs = {k: v.xreplace(pos) for k, v in _definitions().items()}
    solve_for = {
        "lam": p_pos,
        "mu": s.Cm_q,
        "alpha_TR": s.Cm0,
        "beta_TR": s.Cn0,
        "delta_alpha": s.Jxz,
        "delta_beta": s.Jxy,
    }
    subs: dict[sp.Symbol, sp.Expr] = {}
    for name, target in solve_for.items():
        sol = sp.solve(sp.Eq(r[name], defs[name]), target, dict=True)
        if len(sol) != 1:
            raise RuntimeError(f"cannot solve the definition of {name} for {target}")
        subs[target] = sol[0][target]
    xi = trim_symbolic().xreplace(pos).subs(subs)
    xi = sp.simplify(sp.factor(sp.together(xi)))
    leftover = xi.free_symbols - set(r.values())
    if leftover:
        raise RuntimeError(f"ratio form did not eliminate {sorted(map(str, leftover))}")
    return xi


@derived("the trim of the unsymmetrical pair (seed 004)")
def pair_trim_symbolic() -> tuple[sp.Expr, sp.Expr]:
    """Derive the trim of the unsymmetrical pair (seed 004 Ref. 7, docs/equations.md H4-EQ-35..38).

    The static part of seed 004 Eqs. 1–2, ``B_α α + E_α β = F_α`` and
    ``E_β α + B_β β = F_β``, solved by Cramer's rule.

    Returns
    -------
    tuple of sympy.Expr
        ``(α_T, β_T)`` in the pair symbols of :func:`symrv.linear.pair_symbols`.
    """
    from symrv.linear import pair_symbols

    P = pair_symbols()
    a, b = sp.symbols("a_T b_T")
    sol = sp.solve(
        [
            P["B_alpha"] * a + P["E_alpha"] * b - P["F_alpha"],
            P["E_beta"] * a + P["B_beta"] * b - P["F_beta"],
        ],
        [a, b],
        dict=True,
    )[0]
    return sp.factor(sol[a]), sp.factor(sol[b])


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
    """
    from symrv.linear import linear_model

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
    derived by :func:`ratio_form`.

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
    from symrv.numeric.models import parameter_values

    s = SYM
    vals = parameter_values(vehicle, condition.density)
    vals.update(
        {
            s.qbar: condition.dynamic_pressure,
            s.V: condition.velocity,
            s.p: abs(condition.roll_rate),
            s.I: vehicle.Iy,
        }
    )
    sign = -1.0 if condition.roll_rate < 0 else 1.0
    names, inputs = _ratio_inputs()
    out = _ratio_function()(x=[float(vals[x]) for x in inputs])
    num = {k: float(out[k]) for k in names}
    return TrimRatios(
        p_cr=sign * num["p_cr"],
        lam=num["lam"],
        mu=sign * num["mu"],
        ref_aero=complex(num["beta_TR"], num["alpha_TR"]),
        ref_inertia=complex(num["delta_beta"], num["delta_alpha"]),
    )


def _ratio_inputs() -> tuple[tuple[str, ...], tuple[sp.Symbol, ...]]:
    defs = _definitions()
    symbols = set().union(*(e.free_symbols for e in defs.values()))
    return tuple(defs), tuple(sorted(symbols, key=lambda x: x.name))


@derived("the compiled seed 001 ratios (Eq. 5)")
def _ratio_function() -> Any:
    from symrv.numeric.bridge import to_casadi

    names, inputs = _ratio_inputs()
    defs = _definitions()
    return to_casadi({n: defs[n] for n in names}, {"x": list(inputs)}, name="trim_ratios")
