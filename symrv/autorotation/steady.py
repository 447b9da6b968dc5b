r"""Steady autorotation in vertical descent and its stability (seed 003 §V, Brunk 1963).

Numerical side of :mod:`symrv.symbolic.fixed_plane` (whose docstring states the
axes and sign conventions): every closed form used here is the one the symbolic
model derives, compiled once with ``sympy.lambdify``.  The body is a
:class:`~symrv.model.Vehicle` (axisymmetric,
:func:`~symrv.autorotation.coefficients.axisymmetric_inertia`), the moments a
:class:`~symrv.autorotation.coefficients.LargeAngleMoments`.

Units: SI (kg, m, s, rad).  ``K = ρV²Sd/(2I)``, ``L = d/2V``.
"""

from __future__ import annotations

__all__ = [
    "NoAutorotation",
    "SimilarityParameters",
    "SpinStability",
    "SteadyAutorotation",
    "descent_velocity",
    "routh_criteria",
    "similarity_parameters",
    "stability",
    "steady_state",
]

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.autorotation.coefficients import LargeAngleMoments, axisymmetric_inertia
from symrv.cache import derived
from symrv.model import STANDARD_GRAVITY, Vehicle, real_value
from symrv.stability import hurwitz_conditions, is_stable, routh_array

if TYPE_CHECKING:
    import sympy as sp
    from scipy import optimize
else:
    sp = lazy_import("sympy")
    optimize = lazy_import("scipy.optimize")


def routh_criteria(law: str = "magnus") -> list[sp.Expr]:
    """Routh/Hurwitz conditions (each > 0) of the characteristic cubic (seed 003 §V.B).

    The cubic is :func:`symrv.symbolic.fixed_plane.characteristic_cubic`. Static:
    ``c3 > 0``; dynamic: ``c1 > 0`` and ``c1 c2 − c3 > 0``; from
    :func:`symrv.stability.hurwitz_conditions`.

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`symrv.symbolic.fixed_plane.ALPHA_LAWS`).

    Returns
    -------
    list of sympy.Expr
        The expressions that must all be positive.

    Examples
    --------
    >>> from symrv.autorotation import routh_criteria
    >>> len(routh_criteria())  # c1, c2, c3 and c1 c2 - c3
    4
    """
    return [
        sp.expand(e)
        for e in hurwitz_conditions(list(symbolic.fixed_plane.characteristic_cubic(law)))
    ]


# ---------------------------------------------------------------------------
# Compiled derived forms
# ---------------------------------------------------------------------------
_PARAMS = ("It", "Ix", "K", "L", "CM", "CMp", "Cnr", "CMq", "CMpr", "CMzo")


@derived("the compiled autorotation functions (seed 003)")
def _compiled(law: str = "magnus") -> dict[str, Any]:
    s = symbolic.fixed_plane.FP
    args = [getattr(s, n) for n in _PARAMS]
    mag = symbolic.fixed_plane.steady_state_magnus(law)
    flap = symbolic.fixed_plane.steady_state_flap(law)
    ali = symbolic.fixed_plane.steady_state_aligned(law)
    pitch_c, yaw_c = symbolic.fixed_plane.steady_state_residuals(law=law)
    pitch_a, yaw_a = symbolic.fixed_plane.steady_state_residuals(p=-s.psidot * s.s, law=law)
    coeffs = symbolic.fixed_plane.characteristic_cubic(law)
    A = symbolic.fixed_plane.linearised_matrix(law)
    lam1, lam2 = symbolic.fixed_plane.approximate_roots(law)
    closed = law == "magnus"  # otherwise sin θ_ss is implicit (depends on cos θ_ss)

    def fn(expr: Any, extra: list[Any]) -> Any:
        return sp.lambdify([*args, *extra], expr, "numpy")

    psidot_yaw_c = sp.solve(yaw_c, s.psidot)[0]
    psidot_yaw_a = sp.solve(yaw_a, s.psidot)[0]
    out = {
        "closed": closed,
        "flap_r": fn(flap.r, []),
        "psidot_c": fn(psidot_yaw_c, [s.p, s.s, s.c]),
        "pitch_c": fn(pitch_c, [s.p, s.s, s.c, s.psidot]),
        "psidot_a": fn(psidot_yaw_a, [s.s, s.c]),
        "pitch_a": fn(pitch_a, [s.s, s.c, s.psidot]),
        "cubic": fn(sp.Matrix(coeffs), [s.p, s.theta, s.r]),
        "A": fn(A, [s.p, s.theta, s.r]),
        "lam1": fn(lam1, [s.p, s.theta, s.r]),
        "lam2": fn(lam2, [s.p, s.theta, s.r]),
        "ali_sin_c": fn(ali.sin_theta, [s.c]),
        "ali_psidot2_c": fn(ali.psidot**2, [s.c]),
    }
    if closed:
        out.update(
            {
                "mag_psidot": fn(mag.psidot, [s.p]),
                "mag_sin": fn(mag.sin_theta, [s.p]),
                "flap_sin": fn(
                    sp.Matrix(sp.solve(sp.expand(flap.relation.subs(s.c**2, 1 - s.s**2)), s.s)), []
                ),
                "ali_sin": fn(ali.sin_theta, []),
                "ali_psidot2": fn(ali.psidot**2, []),
            }
        )
    return out


def _args(
    vehicle: Vehicle, moments: LargeAngleMoments, density: float, velocity: float
) -> list[float]:
    """Values of the compiled forms' arguments ``_PARAMS`` (checks the vehicle's symmetry)."""
    Ix, I = axisymmetric_inertia(vehicle)  # noqa: E741 - the report's transverse inertia
    S, d = float(vehicle.S), vehicle.d
    K = density * velocity**2 * S * d / (2.0 * I)
    L = d / (2.0 * velocity)
    return [
        I,
        Ix,
        K,
        L,
        moments.CM_pi2,
        moments.CMp_pi2,
        moments.Cnr,
        moments.CMq,
        moments.CMpr,
        moments.CMzo,
    ]


# ---------------------------------------------------------------------------
# Steady states
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class SteadyAutorotation:
    """A steady autorotative spin in vertical descent (seed 003 Eqs. 1-5).

    Attributes
    ----------
    kind : str
        ``"magnus"`` (constant p, no flap), ``"flap"`` (no Magnus moment,
        ``p = −ψ̇ sin θ``), ``"aligned"`` (Magnus, ``p = −ψ̇ sin θ``) or
        ``"general"`` (both moments, solved numerically).
    psidot : float
        Azimuth rate ψ̇_ss, rad/s.
    r : float
        Fixed-plane yaw rate ``ψ̇_ss cos θ_ss``, rad/s.
    theta : float
        Elevation θ_ss of the body axis (nose up positive), rad.
    alpha : float
        Angle of attack ``π/2 + θ_ss``, rad.
    p : float
        Roll rate, rad/s.
    density, velocity : float
        Flight condition, kg/m³ and m/s.
    K, L : float
        ``ρV²Sd/(2I)`` (1/s²) and ``d/2V`` (s).
    """

    kind: str
    psidot: float
    r: float
    theta: float
    alpha: float
    p: float
    density: float
    velocity: float
    K: float
    L: float
    exists: bool = field(default=True, init=False)

    def __bool__(self) -> bool:
        return True


@dataclass(frozen=True)
class NoAutorotation:
    """The spin condition has no steady autorotation (seed 003: requires sin θ_ss ≤ 1).

    Attributes
    ----------
    kind : str
        As in :class:`SteadyAutorotation`.
    reason : str
        Why there is no steady state.
    required_sin_theta : float or None
        The ``sin θ_ss`` the steady equations ask for, when that is the reason.
    """

    kind: str
    reason: str
    required_sin_theta: float | None = None
    exists: bool = field(default=False, init=False)

    def __bool__(self) -> bool:
        return False


def _validate_condition(density: Any, velocity: Any, roll_rate: Any) -> tuple[float, float, Any]:
    rho = real_value("steady_state", "density", density, "kg/m³", positive=True)
    V = real_value("steady_state", "velocity", velocity, "m/s", positive=True)
    if roll_rate is not None:
        roll_rate = real_value("steady_state", "roll_rate", roll_rate, "rad/s")
    return rho, V, roll_rate


def _state(
    kind: str, psidot: float, s: float, p: float, rho: float, V: float, a: list[float]
) -> SteadyAutorotation:
    theta = math.asin(s)
    return SteadyAutorotation(
        kind=kind,
        psidot=float(psidot),
        r=float(psidot * math.cos(theta)),
        theta=theta,
        alpha=0.5 * math.pi + theta,
        p=float(p),
        density=rho,
        velocity=V,
        K=a[2],
        L=a[3],
    )


def _roots_in(g: Any, lo: float, hi: float, n: int = 4001) -> list[float]:
    xs = np.linspace(lo, hi, n)
    with np.errstate(all="ignore"):
        gs = np.array([g(x) for x in xs])
    roots = []
    for i in range(n - 1):
        if not (np.isfinite(gs[i]) and np.isfinite(gs[i + 1])):
            continue
        if gs[i] == 0.0:
            roots.append(float(xs[i]))
        elif gs[i] * gs[i + 1] < 0:
            roots.append(float(optimize.brentq(g, xs[i], xs[i + 1], xtol=1e-15, rtol=1e-15)))
    return roots


def steady_state(
    vehicle: Vehicle,
    moments: LargeAngleMoments,
    density: float,
    velocity: float,
    roll_rate: float | None = None,
) -> SteadyAutorotation | NoAutorotation:
    """Steady autorotation in vertical descent (seed 003 Eqs. 1-5 and §V.A special case).

    Parameters
    ----------
    vehicle : Vehicle
        Mass properties and size (axisymmetric, :func:`axisymmetric_inertia`).
    moments : LargeAngleMoments
        Moment coefficients at α = 90°.
    density : float
        Air density, kg/m³.
    velocity : float
        Descent speed, m/s.
    roll_rate : float or None
        Constant roll rate p, rad/s (Magnus spin; with ``CMzo`` as well the
        combined spin is solved numerically).  ``None``: the body rolls with the
        azimuth, ``p = −ψ̇ sin θ`` (flap spin when ``CMp_pi2 = 0``; the special
        Magnus case when ``CMzo = 0``, returned with ``ψ̇ > 0`` -- its mirror image
        ``(−ψ̇, −p)`` is also a steady state).

    Returns
    -------
    SteadyAutorotation or NoAutorotation
        The steady state, or why there is none (falsy).

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import LargeAngleMoments, steady_state
    >>> cone = symrv.load_vehicle("brunk_cone_cylinder")
    >>> moments = LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CM_pi2=0.071, CMp_pi2=14.14)
    >>> spin = steady_state(cone, moments, density=0.0948, velocity=75.0, roll_rate=98.3)
    >>> round(spin.r, 2), round(math.degrees(spin.theta), 3)
    (-26.66, 8.177)
    """
    rho, V, p = _validate_condition(density, velocity, roll_rate)
    f = _compiled(moments.alpha_law)
    a = _args(vehicle, moments, rho, V)
    if p is not None and moments.CMzo == 0.0 and (moments.CMp_pi2 == 0.0 or p == 0.0):
        return NoAutorotation("magnus", "no propelling moment: C_Mpπ/2·p = 0 and C_Mzo = 0")
    if p is None and moments.CMp_pi2 == 0.0 and moments.CMzo == 0.0:
        return NoAutorotation("flap", "no propelling moment: C_Mzo = 0 and C_Mpπ/2 = 0")
    kind = (
        ("magnus" if moments.CMzo == 0.0 else "general")
        if p is not None
        else ("flap" if moments.CMp_pi2 == 0.0 else "aligned" if moments.CMzo == 0.0 else "general")
    )
    if not f["closed"]:
        return _general(kind, f, a, p, rho, V)
    if p is not None and moments.CMzo == 0.0:
        psidot = float(f["mag_psidot"](*a, p))
        s = float(f["mag_sin"](*a, p))
        if abs(s) > 1.0:
            return NoAutorotation(
                "magnus",
                f"the steady state requires sin θ_ss = {s:.6g}, |sin θ_ss| > 1 "
                "(Eq. 6 static condition |C_Mpπ/2| > |C_nr|(I_x/I − KL² C_Mpr) violated or "
                "overturning moment too large)",
                s,
            )
        return _state("magnus", psidot, s, p, rho, V, a)
    if p is None and moments.CMp_pi2 == 0.0:
        r = float(f["flap_r"](*a))
        with np.errstate(all="ignore"):
            cand = np.array(f["flap_sin"](*a), dtype=complex).ravel()
        roots = [float(z.real) for z in cand if abs(z.imag) < 1e-12 and abs(z.real) < 1.0]
        if moments.CM_pi2 == 0.0:
            roots = [0.0]  # the relation is then linear in sin θ with the root 0
        if not roots:
            return NoAutorotation("flap", "the flap relation (Eq. 4) has no root with |sin θ| < 1")
        s = min(roots, key=abs)
        psidot = r / math.sqrt(1.0 - s * s)
        return _state("flap", psidot, s, -psidot * s, rho, V, a)
    if p is None and moments.CMzo == 0.0:
        s = float(f["ali_sin"](*a))
        if abs(s) > 1.0:
            return NoAutorotation(
                "aligned",
                f"p = −ψ̇ sin θ requires sin θ_ss = −C_nr/C_Mpπ/2 = {s:.6g}, |sin θ_ss| > 1",
                s,
            )
        w2 = float(f["ali_psidot2"](*a))
        if not w2 > 0.0:
            return NoAutorotation(
                "aligned",
                f"p = −ψ̇ sin θ with sin θ_ss = {s:.6g} needs ψ̇² = {w2:.6g} > 0: the pitching "
                "moment C_Mπ/2 must have the sign of sin θ_ss",
            )
        psidot = math.sqrt(w2)
        return _state("aligned", psidot, s, -psidot * s, rho, V, a)
    return _general("general", f, a, p, rho, V)


def _general(
    kind: str, f: dict[str, Any], a: list[float], p: float | None, rho: float, V: float
) -> SteadyAutorotation | NoAutorotation:
    """Yaw equation (linear in ψ̇) eliminated, pitch residual solved for sin θ."""
    if kind == "aligned":  # the yaw equation fixes sin θ, the pitch equation ψ̇²

        def h(x: float) -> float:
            return x - float(f["ali_sin_c"](*a, math.sqrt(1.0 - x * x)))

        roots = _roots_in(h, -1.0 + 1e-9, 1.0 - 1e-9)
        if not roots:
            return NoAutorotation(
                kind, "p = −ψ̇ sin θ: the yaw equation has no root with |sin θ| < 1"
            )
        s = min(roots, key=abs)
        w2 = float(f["ali_psidot2_c"](*a, math.sqrt(1.0 - s * s)))
        if not w2 > 0.0:
            return NoAutorotation(
                kind,
                f"p = −ψ̇ sin θ with sin θ_ss = {s:.6g} needs ψ̇² = "
                f"{w2:.6g} > 0: C_Mπ/2 must have the sign of sin θ_ss",
            )
        w = math.sqrt(w2)
        return _state(kind, w, s, -w * s, rho, V, a)
    if p is not None:

        def psid(x: float) -> float:
            return float(f["psidot_c"](*a, p, x, math.sqrt(1.0 - x * x)))

        def g(x: float) -> float:
            c = math.sqrt(1.0 - x * x)
            return float(f["pitch_c"](*a, p, x, c, psid(x)))
    else:

        def psid(x: float) -> float:
            return float(f["psidot_a"](*a, x, math.sqrt(1.0 - x * x)))

        def g(x: float) -> float:
            c = math.sqrt(1.0 - x * x)
            return float(f["pitch_a"](*a, x, c, psid(x)))

    roots = [x for x in _roots_in(g, -1.0 + 1e-9, 1.0 - 1e-9) if np.isfinite(psid(x))]
    if not roots:
        return NoAutorotation(
            kind, "the steady pitch and yaw equations have no solution with |sin θ| < 1"
        )
    s = min(roots, key=abs)
    w = psid(s)
    return _state(kind, w, s, p if p is not None else -w * s, rho, V, a)


def descent_velocity(mass: float, density: float, planform_area: float, C_DC: float) -> float:
    """Equilibrium vertical descent speed at α = 90°, ``V = (2W/ρ S_p C_DC)^½`` (seed 003 BR-EQ-9).

    Parameters
    ----------
    mass : float
        Mass, kg (weight ``W = m g₀``).
    density : float
        Air density, kg/m³.
    planform_area : float
        Cross-flow area ``S_p = l d``, m².
    C_DC : float
        Cross-flow drag coefficient on ``S_p``.

    Returns
    -------
    float
        Descent speed, m/s.

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import descent_velocity
    >>> booster = symrv.load_vehicle("brunk_booster")
    >>> round(descent_velocity(booster.mass, 0.6527, 3.97 * booster.d**2, 1.15), 1)
    95.4
    """
    m = real_value("descent_velocity", "mass", mass, "kg", positive=True)
    rho = real_value("descent_velocity", "density", density, "kg/m³", positive=True)
    Sp = real_value("descent_velocity", "planform_area", planform_area, "m²", positive=True)
    C = real_value("descent_velocity", "C_DC", C_DC, positive=True)
    return float(_descent_compiled()(m * STANDARD_GRAVITY, rho, Sp, C))


@derived("the compiled descent model (seed 003)")
def _descent_compiled() -> Any:
    expr, syms = symbolic.fixed_plane.descent_velocity_expr()
    return sp.lambdify(syms, expr, "math")


@dataclass(frozen=True)
class SimilarityParameters:
    """Groups that fix the steady autorotation (seed 003 §V.A similarity parameters).

    Attributes
    ----------
    inertia_ratio : float
        ``I_x / I``.
    density_parameter : float
        ``KL² = ρ S d³ / (8 I)`` (∝ ρ_A/ρ_B for similar bodies).
    spin_ratio : float
        ``p d / 2V``.
    yaw_ratio : float
        Steady ``ψ̇ d / 2V`` (nan if there is no steady state).
    """

    inertia_ratio: float
    density_parameter: float
    spin_ratio: float
    yaw_ratio: float


def similarity_parameters(
    vehicle: Vehicle,
    density: float,
    velocity: float,
    roll_rate: float = 0.0,
    psidot: float = float("nan"),
) -> SimilarityParameters:
    """The similarity parameters of the steady spin (seed 003 §V.A).

    With ``ψ̇ = ω̂/L``, ``p = p̂/L`` and ``K = μ/L²`` the derived steady states
    depend on ``μ = KL²``, ``I_x/I``, ``p̂`` and the coefficients only
    (:func:`symrv.symbolic.fixed_plane.similarity_forms`).

    Parameters
    ----------
    vehicle : Vehicle
        Mass properties and size (axisymmetric, :func:`axisymmetric_inertia`).
    density, velocity : float
        Flight condition, kg/m³ and m/s.
    roll_rate : float, optional
        Roll rate, rad/s.
    psidot : float, optional
        Steady azimuth rate, rad/s, if known.

    Returns
    -------
    SimilarityParameters
        The groups.

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import similarity_parameters
    >>> cone = symrv.load_vehicle("brunk_cone_cylinder")
    >>> round(similarity_parameters(cone, 0.0948, 75.0, roll_rate=98.3).spin_ratio, 4)
    0.0999
    """
    rho = real_value("similarity_parameters", "density", density, "kg/m³", positive=True)
    V = real_value("similarity_parameters", "velocity", velocity, "m/s", positive=True)
    Ix, I = axisymmetric_inertia(vehicle)  # noqa: E741 - the report's transverse inertia
    d = vehicle.d
    L = d / (2.0 * V)
    return SimilarityParameters(
        inertia_ratio=Ix / I,
        density_parameter=rho * float(vehicle.S) * d**3 / (8.0 * I),
        spin_ratio=float(roll_rate) * L,
        yaw_ratio=float(psidot) * L,
    )


# ---------------------------------------------------------------------------
# Stability of the steady spin
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class SpinStability:
    """Linear stability of a steady spin (seed 003 §V.B, Eqs. 6-8, Table V).

    Attributes
    ----------
    A : numpy.ndarray
        3×3 Jacobian of ``(θ, q, r)`` at the steady spin (derived form).
    cubic : numpy.ndarray
        ``[1, c1, c2, c3]`` of ``det(λ − A)``.
    roots : numpy.ndarray
        Exact roots of the cubic: the real (yaw-rate) root first, then the
        pitch pair with positive imaginary part first.
    approximate : numpy.ndarray
        Eqs. 7-8: ``[KL C_nr, ½KL C_Mq ± i r_ss]``, ordered as ``roots``.
    static_stable : bool
        ``c3 > 0``.
    dynamic_stable : bool
        ``c1 > 0`` and ``c1 c2 − c3 > 0`` (Routh).
    stable : bool
        Both (and :func:`symrv.stability.is_stable`).
    routh : symrv.stability.RouthArray
        The Routh array of the cubic (exact arithmetic).
    """

    A: np.ndarray
    cubic: np.ndarray
    roots: np.ndarray
    approximate: np.ndarray
    static_stable: bool
    dynamic_stable: bool
    stable: bool
    routh: Any = None


def _sorted_roots(roots: np.ndarray) -> np.ndarray:
    roots = np.asarray(roots, dtype=complex)
    real = int(np.argmin(np.abs(roots.imag)))
    rest = [roots[i] for i in range(3) if i != real]
    rest.sort(key=lambda z: -z.imag)
    return np.array([roots[real].real + 0j, *rest])


def stability(
    vehicle: Vehicle, moments: LargeAngleMoments, state: SteadyAutorotation
) -> SpinStability:
    """Characteristic cubic, Routh criteria and roots at a steady spin (seed 003 Eqs. 6-8).

    Parameters
    ----------
    vehicle : Vehicle
        Mass properties and size (axisymmetric, :func:`axisymmetric_inertia`).
    moments : LargeAngleMoments
        Moment coefficients at α = 90°.
    state : SteadyAutorotation
        The steady spin (its ``p``, ``density``, ``velocity`` are used).

    Returns
    -------
    SpinStability
        Jacobian, cubic, exact and approximate roots and verdicts.

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import LargeAngleMoments, stability, steady_state
    >>> cone = symrv.load_vehicle("brunk_cone_cylinder")
    >>> moments = LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CM_pi2=0.071, CMp_pi2=14.14)
    >>> spin = steady_state(cone, moments, density=0.0948, velocity=75.0, roll_rate=98.3)
    >>> st = stability(cone, moments, spin)
    >>> st.stable, round(float(st.roots[1].imag), 2)
    (True, 26.94)
    """
    if not isinstance(state, SteadyAutorotation):
        raise TypeError(f"stability: expected a SteadyAutorotation, got {state!r}")
    f = _compiled(moments.alpha_law)
    a = _args(vehicle, moments, state.density, state.velocity)
    extra = (state.p, state.theta, state.r)
    A = np.array(f["A"](*a, *extra), dtype=float)
    cubic = np.array(f["cubic"](*a, *extra), dtype=float).ravel()
    roots = _sorted_roots(np.roots(cubic))
    l1 = complex(f["lam1"](*a, *extra))
    l2 = complex(f["lam2"](*a, *extra))
    approx = _sorted_roots(np.array([l1, l2, l2.conjugate()]))
    c1, c2, c3 = cubic[1:]
    static = bool(c3 > 0)
    dynamic = bool(c1 > 0 and c1 * c2 - c3 > 0)
    stable = is_stable(list(cubic))
    return SpinStability(
        A=A,
        cubic=cubic,
        roots=roots,
        approximate=approx,
        static_stable=static,
        dynamic_stable=dynamic,
        stable=bool(stable),
        routh=routh_array(list(cubic)),
    )
