"""Damping rates and frequencies of the rotating vectors of a vehicle (seed 004, Eqs. 12–45).

The forms are derived in :mod:`symrv.symbolic.modes` from the characteristic
quartic (the depressed quartic, its first-order roots, the factored forms of
Eqs. 31–34, the critical roll rates and damping ratios of Eqs. 12–18, the
static boundary of Eqs. 40–42).  Here they are evaluated for a vehicle:
:func:`epicyclic_modes` returns the fast and slow modes either from the exact
quartic roots or from the closed-form approximations, and
:func:`critical_frequencies` the critical roll rates and ratios.
Frequencies are signed as in seed 004 Eqs. 44–45: the fast vector turns in
the positive (roll) sense, the slow one in the positive sense below
resonance and the negative sense above it.  Between the resonances the slow
pair is real (seed 004 Eq. 43): :attr:`Modes.lambda_s_plus` and
:attr:`Modes.lambda_s_minus` are its two rates.  :func:`apparent_static_slope`
is the biased average static-moment slope a symmetric-vehicle data reduction
infers (seed 004, after Eq. 34).
"""

from __future__ import annotations

__all__ = [
    "CriticalFrequencies",
    "Modes",
    "apparent_static_slope",
    "critical_frequencies",
    "epicyclic_modes",
]

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.linear import linear_model
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import parameter_vector

if TYPE_CHECKING:
    from symrv.numeric import bridge
else:
    bridge = lazy_import("symrv.numeric.bridge")


@dataclass(frozen=True)
class Modes:
    """Damping rates and signed circular frequencies of the fast and slow modes.

    Seed 004 Eqs. 27–34, 44–45 (1/s and rad/s).

    Attributes
    ----------
    lambda_f, omega_f : float
        Fast mode damping rate and frequency (ω_f > 0).
    lambda_s, omega_s : float
        Slow mode damping rate and signed frequency (> 0 below resonance,
        < 0 above; 0 with a real root pair between the resonances, where
        ``lambda_s`` is the mean of the two real roots).
    method : str
        ``"exact"`` or ``"approx"``.
    terms : dict
        For ``"approx"``: ``lambda_0, dlambda, lambda_A, omega_0, domega,
        omega_A, omega_s2``; for ``"exact"``: the four roots.
    lambda_s_plus, lambda_s_minus : float
        The rates (1/s) of the two slow vectors, ``λ_s ± κ_s``.  Between the
        undamped resonances ``ω_s²`` is negative (seed 004 Eq. 43) and the
        slow pair ``m₂, m₃`` is real: ``κ_s = (−ω_s²)^½`` and
        ``lambda_s_plus`` is the larger root (the growth rate: positive for
        the static divergence of ``ℓ < 0``), ``lambda_s_minus`` the smaller
        (the vector that "converges exponentially at a higher rate").
        Elsewhere the slow pair is a complex conjugate pair and both equal
        ``lambda_s``.  NaN when not computed.
    """

    lambda_f: float
    omega_f: float
    lambda_s: float
    omega_s: float
    method: str
    terms: dict[str, complex]
    lambda_s_plus: float = float("nan")
    lambda_s_minus: float = float("nan")

    @property
    def slow_pair_real(self) -> bool:
        """True between the resonances, where the slow roots are real (seed 004 Eq. 43)."""
        return bool(self.lambda_s_plus != self.lambda_s_minus)


#: Pair coefficients the closed-form approximations depend on (seed 004 Eqs. 31-34).
_APPROX_INPUTS = tuple(f"{k}_{ax}" for k in "ABDE" for ax in ("alpha", "beta"))


@derived("the compiled mode approximations (seed 004)")
def _approx_function():
    sym = symbolic.modes.approximate_modes_symbolic()
    P = symbolic.symbols.pair_symbols()
    names = ("lambda_0", "dlambda", "lambda_A", "omega_0", "domega", "omega_A")
    inputs = [P[n] for n in _APPROX_INPUTS]
    f = bridge.to_casadi({n: sym[n] for n in names}, {"pair": inputs}, name="approx_modes")
    return f, names


def _rotation_sense(vec: np.ndarray) -> float:
    """+1 if the mode's ξ = β + iα turns positively (co-rotating part dominates)."""
    va, vb = vec[0], vec[1]
    return 1.0 if abs(vb + 1j * va) >= abs(vb - 1j * va) else -1.0


def epicyclic_modes(
    vehicle: Vehicle,
    condition: FlightCondition,
    method: Literal["exact", "approx"] = "exact",
) -> Modes:
    """Fast and slow mode damping rates and frequencies (seed 004 Eqs. 27–34).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    condition : FlightCondition
        Frozen speed, density and roll rate.
    method : {"exact", "approx"}
        ``"exact"``: from the roots of the characteristic quartic (the
        eigenvalues of :func:`symrv.linear.linear_model`), the slow pair
        being the one of smaller ``|ω|``; the rotation sense of each pair
        from its eigenvector.  ``"approx"``: the seed's closed forms
        (Eqs. 31–34) with the signed slow frequency of Eq. 45,
        ``sign(ω_0 − Δω)``.

    Returns
    -------
    Modes
        ``lambda_f, omega_f, lambda_s, omega_s`` and the slow vectors' rates
        ``lambda_s_plus``, ``lambda_s_minus``: between the resonances, where
        the slow roots are real, ``omega_s = 0`` and these two are the roots
        (``"exact"``) or ``λ_s ± (−ω_s²)^½`` of Eqs. 32, 34 (``"approx"``).

    Examples
    --------
    >>> import symrv
    >>> from symrv.stability import epicyclic_modes
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> m = epicyclic_modes(symrv.load_vehicle("rvrtv"), condition)
    >>> round(m.lambda_f, 4), round(m.omega_f, 4), round(m.lambda_s, 4), round(m.omega_s, 4)
    (-0.3504, 62.888, -0.3504, 27.1048)
    >>> m.slow_pair_real, m.lambda_s_plus == m.lambda_s_minus == m.lambda_s
    (False, True)

    Between the resonances of an unsymmetrical vehicle (``G = 1.15``, roll rate
    between ``p_cry`` and ``p_crp``, thin air) the slow pair is real, and one
    root is positive: static divergence.

    >>> from symrv.stability.modes import critical_frequencies
    >>> g115 = symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)
    >>> thin = symrv.FlightCondition(velocity=6500.0, density=1e-4, roll_rate=1.0)
    >>> cf = critical_frequencies(g115, thin)
    >>> inside = thin.replace(roll_rate=0.5 * (cf.p_crp + cf.p_cry))
    >>> m = epicyclic_modes(g115, inside)
    >>> m.slow_pair_real, m.omega_s, m.lambda_s_minus < 0 < m.lambda_s_plus
    (True, 0.0, True)
    """
    lm = linear_model(vehicle, condition)
    if method == "approx":
        f, names = _approx_function()
        c = lm.coefficients
        out = f(pair=[c[n] for n in _APPROX_INPUTS])
        t = {n: float(out[n]) for n in names}
        sgn = 1.0 if t["omega_0"] >= t["domega"] else -1.0
        omega_f2 = (t["omega_0"] + t["domega"]) ** 2 + t["omega_A"]
        omega_s2 = (t["omega_0"] - t["domega"]) ** 2 + t["omega_A"]
        lambda_s = t["lambda_0"] + t["dlambda"] + t["lambda_A"]
        if omega_s2 < 0:
            # between the resonances: a real root pair λ_s ± |ω_s| (seed 004 Eq. 43)
            omega_s, kappa_s = 0.0, float(np.sqrt(-omega_s2))
        else:
            omega_s, kappa_s = sgn * np.sqrt(omega_s2), 0.0
        return Modes(
            lambda_f=t["lambda_0"] - t["dlambda"] - t["lambda_A"],
            omega_f=float(np.sqrt(omega_f2)),
            lambda_s=lambda_s,
            omega_s=float(omega_s),
            method="approx",
            terms={**t, "omega_s2": omega_s2},
            lambda_s_plus=lambda_s + kappa_s,
            lambda_s_minus=lambda_s - kappa_s,
        )
    if method != "exact":
        raise ValueError(f"method must be 'exact' or 'approx', got {method!r}")
    ev, vec = np.linalg.eig(lm.A)
    # Seed 004's signs (Eqs. 44-45), relative to the roll direction: ω_f > 0 always;
    # ω_s = Im of the slow root of the complex ξ = β + iα motion times sign(p), which is
    # > 0 below resonance and < 0 above.  The fast vector turns against ξ's positive sense.
    roll_sense = 1.0 if condition.roll_rate >= 0 else -1.0
    upper = [i for i in range(4) if ev[i].imag > 0]
    if len(upper) == 2:
        fast, slow = sorted(upper, key=lambda i: -abs(ev[i].imag))
        lam_f, w_f = ev[fast].real, abs(ev[fast].imag)
        lam_s = ev[slow].real
        slow_rates = (lam_s, lam_s)
        if condition.roll_rate == 0:
            w_s = abs(ev[slow].imag)  # planar modes: no rotation sense (ω_0 ± 0)
        else:
            w_s = abs(ev[slow].imag) * _rotation_sense(vec[:, slow]) * roll_sense
    else:
        # one complex pair (fast) and two real roots (slow pair between the resonances)
        reals = sorted(x.real for x in ev if x.imag == 0)
        if len(upper) != 1 or len(reals) != 2:
            raise ValueError(f"characteristic roots not of the fast/slow form: {ev}")
        fast = upper[0]
        lam_f, w_f = ev[fast].real, abs(ev[fast].imag)
        lam_s, w_s = 0.5 * (reals[0] + reals[1]), 0.0
        slow_rates = (reals[1], reals[0])
    return Modes(
        lambda_f=float(lam_f),
        omega_f=float(w_f),
        lambda_s=float(lam_s),
        omega_s=float(w_s),
        method="exact",
        terms={f"m{j + 1}": complex(x) for j, x in enumerate(ev)},
        lambda_s_plus=float(slow_rates[0]),
        lambda_s_minus=float(slow_rates[1]),
    )


@dataclass(frozen=True)
class CriticalFrequencies:
    """Critical roll rates and ratios of seed 004 Eqs. 12–18 at one condition.

    Attributes
    ----------
    p_crp, p_cry : float
        Pitch and yaw critical roll rates, rad/s, with the sign of ``p``.
    G : float
        Critical frequency ratio ``p_crp/p_cry``.
    lambda_p, lambda_y : float
        Roll-rate ratios ``p/p_crp``, ``p/p_cry`` (≥ 0).
    mu_p, mu_y : float
        Damping ratios (sign of ``p`` outside the bracket, Eqs. 17–18).
    """

    p_crp: float
    p_cry: float
    G: float
    lambda_p: float
    lambda_y: float
    mu_p: float
    mu_y: float


@derived("the compiled critical roll rates (seed 004 Eqs. 8-18)")
def _critical_function():
    s = symbolic.symbols.SYM
    cp = symbolic.modes.critical_parameters()
    # Magnitudes: the caller attaches sign(p) to p_cr and μ (Eqs. 15-18).
    outputs = {
        "p_crp": cp["p_crp"],
        "p_cry": cp["p_cry"],
        "mu_p_abs": cp["mu_p"],
        "mu_y_abs": cp["mu_y"],
    }
    inputs = {"theta": list(symbolic.parameters.parameter_symbols()), "flight": [s.qbar, s.V, s.p]}
    return bridge.to_casadi(outputs, inputs, name="critical_frequencies")


def critical_frequencies(vehicle: Vehicle, condition: FlightCondition) -> CriticalFrequencies:
    """Evaluate seed 004 Eqs. 12–18 (``p_crp``, ``p_cry``, ``G``, ``λ``, ``μ``).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (``J_YZ`` is ignored, as in the seed's definitions).
    condition : FlightCondition
        Speed, density and roll rate.

    Returns
    -------
    CriticalFrequencies
        The seed's ratios.

    Raises
    ------
    ValueError
        For a statically unstable vehicle (``C_mα ≥ 0`` or ``C_nβ ≤ 0``) or
        inertias with ``I_Z ≤ I_X`` or ``I_Y ≤ I_X``: the critical roll rates
        are then imaginary and the roll-rate ratios undefined.

    Examples
    --------
    >>> import symrv
    >>> from symrv.stability.modes import critical_frequencies
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> cf = critical_frequencies(symrv.load_vehicle("rvrtv"), condition)
    >>> round(cf.p_crp, 4), round(cf.lambda_p, 6), cf.G
    (47.4656, 0.39713, 1.0)
    """
    a = vehicle.aero
    problems = []
    if not a.Cm_alpha < 0:
        problems.append(f"Cm_alpha = {a.Cm_alpha} (needs < 0)")
    if not a.Cn_beta > 0:
        problems.append(f"Cn_beta = {a.Cn_beta} (needs > 0)")
    if not vehicle.Iz > vehicle.Ix or not vehicle.Iy > vehicle.Ix:
        problems.append(f"Ix = {vehicle.Ix} must be below Iy = {vehicle.Iy} and Iz = {vehicle.Iz}")
    if problems:
        raise ValueError(
            "critical roll rates p_crp, p_cry (seed 004 Eqs. 15-16) are imaginary for a "
            "statically unstable vehicle: " + "; ".join(problems)
        )
    if condition.density == 0:
        raise ValueError("critical roll rates vanish in vacuum (density 0): λ is undefined")
    out = _critical_function()(
        theta=parameter_vector(vehicle, condition.density),
        flight=[condition.dynamic_pressure, condition.velocity, condition.roll_rate],
    )
    sign = -1.0 if condition.roll_rate < 0 else 1.0
    p_crp = sign * float(out["p_crp"])
    p_cry = sign * float(out["p_cry"])
    p = condition.roll_rate
    # μ was read off E_α = p k_p p_crp μ_p with |p_crp|: multiply by sign(p) for Eqs. 17-18.
    mu_p = sign * float(out["mu_p_abs"])
    mu_y = sign * float(out["mu_y_abs"])
    return CriticalFrequencies(
        p_crp=p_crp,
        p_cry=p_cry,
        G=p_crp / p_cry,
        lambda_p=p / p_crp,
        lambda_y=p / p_cry,
        mu_p=mu_p,
        mu_y=mu_y,
    )


@derived("the compiled apparent static-moment slope (seed 004)")
def _apparent_slope_function():
    s = symbolic.symbols.SYM
    r = symbolic.modes.apparent_static_slope()
    inputs = {"theta": list(symbolic.parameters.parameter_symbols()), "flight": [s.qbar, s.V, s.p]}
    outputs = {"C_apparent": r["C_apparent"], "C_average": r["C_average"]}
    return bridge.to_casadi(outputs, inputs, name="apparent_static_slope")


def apparent_static_slope(vehicle: Vehicle, condition: FlightCondition) -> float:
    """The static-moment slope a symmetric-vehicle data reduction infers (seed 004, after Eq. 34).

    Seed 004's biased averages: Nelson's model for symmetrical rolling
    vehicles reads the vehicle's ``ω_0`` (Eq. 34, which contains ``ω_A``)
    as ``ω_0² = B − D_αD_β/4`` and so returns ``−C_mα = C_nβ = C`` above the
    true average ``(−C_mα + C_nβ)/2``; derived in
    :func:`symrv.symbolic.modes.apparent_static_slope`.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle, with equal lateral inertias ``I_Y = I_Z`` (the
        symmetric model's assumption).
    condition : FlightCondition
        Frozen speed, density and roll rate (``p ≠ 0``: ``ω_A`` diverges as
        ``p → 0``).

    Returns
    -------
    float
        The inferred slope ``C`` (per rad).

    Raises
    ------
    ValueError
        If ``I_Y ≠ I_Z`` or ``p = 0``.

    Examples
    --------
    >>> import symrv
    >>> from symrv.stability.modes import apparent_static_slope
    >>> rv = symrv.load_vehicle("rvrtv")
    >>> cond = symrv.FlightCondition(velocity=5000.0, density=0.1, roll_rate=18.85)
    >>> round(apparent_static_slope(rv, cond), 12) == round(-rv.aero.Cm_alpha, 12)  # no bias
    True
    >>> g115 = rv.replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)
    >>> apparent_static_slope(g115, cond) > 0.31  # biased above the average
    True
    """
    if vehicle.Iy != vehicle.Iz:
        raise ValueError(
            f"the symmetric data-reduction model needs I_Y = I_Z (got {vehicle.Iy}, {vehicle.Iz})"
        )
    if condition.roll_rate == 0:
        raise ValueError("the symmetric model's ω_A term diverges at p = 0")
    out = _apparent_slope_function()(
        theta=parameter_vector(vehicle, condition.density),
        flight=[condition.dynamic_pressure, condition.velocity, condition.roll_rate],
    )
    return float(out["C_apparent"])
