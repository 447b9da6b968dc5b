r"""Steady autorotation of a spinning body at large angle of attack (seed 003, Brunk 1963).

Numerical side of :mod:`symrv.symbolic.fixed_plane` (whose docstring states
the axes and sign conventions).  Every closed form used here is the one the
symbolic model derives; it is compiled once with ``sympy.lambdify``.

* :func:`steady_state` -- steady azimuth rate ``ψ̇_ss``, fixed-plane yaw rate
  ``r_ss = ψ̇_ss cos θ_ss`` and attitude ``θ_ss`` of Magnus spins (constant
  roll rate, Eqs. 1-2), flap spins (the body rolls with the azimuth,
  ``p = −ψ̇ sin θ``, Eqs. 3-5) and the special Magnus case with
  ``p = −ψ̇ sin θ``; a spin condition without a steady state returns a
  :class:`NoAutorotation` (never NaN).
* :func:`descent_velocity` -- equilibrium vertical descent
  ``V = (2W/ρ S_p C_DC)^½`` (BR-EQ-9).
* :func:`similarity_parameters` -- the groups that fix the steady state.
* :func:`stability` -- the characteristic cubic at the steady spin, its Routh
  criteria (static ``c3 > 0``; dynamic ``c1 > 0``, ``c1 c2 − c3 > 0``), exact
  roots and the approximate roots of Eqs. 7-8.
* :func:`simulate_large_angle` / :func:`settled_average` -- the large-angle
  6-DOF with the report's power-series aerodynamics (CasADi cvodes).
* :func:`strip_coefficients` -- strip-theory derivatives (App. I).
* :func:`reentry_trajectory` -- tail-first, tumbling and autorotative re-entries
  (§VI.D).

Units: SI (kg, m, s, rad).  ``K = ρV²Sd/(2I)``, ``L = d/2V``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy

from symrv.cache import derived
from symrv.model import STANDARD_GRAVITY, Vehicle
from symrv.stability import hurwitz_conditions
from symrv.symbolic import fixed_plane

__all__ = [
    "NoAutorotation",
    "ReentryResult",
    "SeriesAero",
    "SimilarityParameters",
    "SpinAero",
    "SpinBody",
    "SpinHistory",
    "SpinStability",
    "SteadyAutorotation",
    "descent_velocity",
    "oscillation_fit",
    "reentry_trajectory",
    "routh_criteria",
    "settled_average",
    "similarity_parameters",
    "simulate_large_angle",
    "stability",
    "steady_state",
    "strip_coefficients",
]


def routh_criteria(law: str = "magnus") -> list[sympy.Expr]:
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
    """
    return [
        sympy.expand(e) for e in hurwitz_conditions(list(fixed_plane.characteristic_cubic(law)))
    ]


def _finite(owner: str, name: str, value: Any, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"{owner}.{name}: expected a real number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{owner}.{name} = {value!r}: expected a finite number")
    if positive and x <= 0:
        raise ValueError(f"{owner}.{name} = {value!r}: expected a positive number")
    return x


@dataclass(frozen=True)
class SpinBody:
    """Mass properties and size of an axisymmetric body (seed 003 Tables I-II).

    Parameters
    ----------
    Ix : float
        Axial moment of inertia, kg·m².
    I : float
        Transverse moment of inertia (``I_y = I_z``), kg·m².
    d : float
        Reference diameter, m.
    S : float
        Reference area, m².
    mass : float
        Mass, kg.
    name : str
        Label.
    """

    Ix: float
    I: float  # noqa: E741 - the report's transverse inertia
    d: float
    S: float
    mass: float
    name: str = ""

    def __post_init__(self) -> None:
        for n in ("Ix", "I", "d", "S", "mass"):
            object.__setattr__(self, n, _finite("SpinBody", n, getattr(self, n), positive=True))

    @classmethod
    def from_vehicle(cls, vehicle: Vehicle, *, rtol: float = 1e-9) -> SpinBody:
        """The axisymmetric body of a :class:`~symrv.model.Vehicle` (seed 003 theory needs one).

        Parameters
        ----------
        vehicle : Vehicle
            Vehicle with ``Iy = Iz`` and no products of inertia.
        rtol : float, optional
            Relative tolerance of the axisymmetry check.

        Returns
        -------
        SpinBody
            The body.

        Raises
        ------
        ValueError
            If ``Iz ≠ Iy`` or a product of inertia is non-zero (names the
            field and its value).
        """
        if abs(vehicle.Iz - vehicle.Iy) > rtol * vehicle.Iy:
            raise ValueError(
                f"Vehicle.Iz = {vehicle.Iz!r} kg·m² differs from Iy = {vehicle.Iy!r} kg·m²: "
                "the fixed-plane autorotation theory (seed 003) needs an axisymmetric body "
                "with Iy = Iz"
            )
        for n in ("Jxy", "Jxz", "Jyz"):
            value = getattr(vehicle, n)
            if abs(value) > rtol * vehicle.Iy:
                raise ValueError(
                    f"Vehicle.{n} = {value!r} kg·m²: the fixed-plane autorotation theory "
                    "(seed 003) needs an axisymmetric body without products of inertia (0 expected)"
                )
        for n in ("y_cg", "z_cg"):
            value = getattr(vehicle, n)
            if abs(value) > rtol * vehicle.d:
                raise ValueError(
                    f"Vehicle.{n} = {value!r} m: the fixed-plane autorotation theory (seed 003) "
                    "needs the c.g. on the axis of symmetry (0 expected)"
                )
        return cls(
            Ix=vehicle.Ix,
            I=vehicle.Iy,
            d=vehicle.d,
            S=float(vehicle.S),
            mass=vehicle.mass,
            name=vehicle.name,
        )

    def replace(self, **changes: Any) -> SpinBody:
        """Return a copy with some fields changed.

        Parameters
        ----------
        **changes
            Field values.

        Returns
        -------
        SpinBody
            The modified copy.
        """
        values = {n: getattr(self, n) for n in ("Ix", "I", "d", "S", "mass", "name")}
        values.update(changes)
        return SpinBody(**values)


@dataclass(frozen=True)
class SpinAero:
    """Large-angle moment coefficients of the two-moment theory (seed 003 Tables I-II, Eqs. 1-8).

    Parameters
    ----------
    Cnr : float
        Fixed-plane yaw damping per ``rd/2V`` (negative is damping).
    CMq : float
        Pitch damping per ``qd/2V``.
    CM_pi2 : float
        Pitching moment at α = 90° (positive nose up).
    CMp_pi2 : float
        Magnus moment derivative per ``pd/2V`` at α = 90° (module docstring
        of :mod:`symrv.symbolic.fixed_plane` for the sign).
    CMpr : float
        Pitching moment per ``(pd/2V)(rd/2V)``.
    CMzo : float
        Fixed-plane yawing moment (flap).
    alpha_law : str
        Which coefficients are ``sin α`` times their 90° value:
        ``"magnus"`` (C_Mπ/2 and C_Mpπ/2, the default) or ``"all"``
        (:data:`symrv.symbolic.fixed_plane.ALPHA_LAWS`).
    """

    Cnr: float
    CMq: float
    CM_pi2: float = 0.0
    CMp_pi2: float = 0.0
    CMpr: float = 0.0
    CMzo: float = 0.0
    alpha_law: str = "magnus"

    def __post_init__(self) -> None:
        for n in ("Cnr", "CMq", "CM_pi2", "CMp_pi2", "CMpr", "CMzo"):
            object.__setattr__(self, n, _finite("SpinAero", n, getattr(self, n)))
        if self.alpha_law not in ("magnus", "all"):
            raise ValueError(
                f"SpinAero.alpha_law = {self.alpha_law!r}: expected 'magnus' or "
                "'all' (seed 003 sin α laws)"
            )
        if self.Cnr == 0.0:
            raise ValueError(
                "SpinAero.Cnr = 0.0: the steady yaw rate is forcing/damping, "
                "a non-zero C_nr is required (seed 003 Eqs. 1, 3)"
            )

    def replace(self, **changes: Any) -> SpinAero:
        """Return a copy with some coefficients changed.

        Parameters
        ----------
        **changes
            Coefficient values.

        Returns
        -------
        SpinAero
            The modified copy.
        """
        values = {
            n: getattr(self, n)
            for n in ("Cnr", "CMq", "CM_pi2", "CMp_pi2", "CMpr", "CMzo", "alpha_law")
        }
        values.update(changes)
        return SpinAero(**values)


# ---------------------------------------------------------------------------
# Compiled derived forms
# ---------------------------------------------------------------------------
_PARAMS = ("I", "Ix", "K", "L", "CM", "CMp", "Cnr", "CMq", "CMpr", "CMzo")


@derived("the compiled autorotation functions (seed 003)")
def _compiled(law: str = "magnus") -> dict[str, Any]:
    import sympy as sp

    from symrv.symbolic import fixed_plane as F

    s = F.FP
    args = [getattr(s, n) for n in _PARAMS]
    mag = F.steady_state_magnus(law)
    flap = F.steady_state_flap(law)
    ali = F.steady_state_aligned(law)
    pitch_c, yaw_c = F.steady_state_residuals(law=law)
    pitch_a, yaw_a = F.steady_state_residuals(p=-s.psidot * s.s, law=law)
    coeffs = F.characteristic_cubic(law)
    A = F.linearised_matrix(law)
    lam1, lam2 = F.approximate_roots(law)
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


def _args(body: SpinBody, aero: SpinAero, density: float, velocity: float) -> list[float]:
    K = density * velocity**2 * body.S * body.d / (2.0 * body.I)
    L = body.d / (2.0 * velocity)
    return [
        body.I,
        body.Ix,
        K,
        L,
        aero.CM_pi2,
        aero.CMp_pi2,
        aero.Cnr,
        aero.CMq,
        aero.CMpr,
        aero.CMzo,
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
    rho = _finite("steady_state", "density", density, positive=True)
    V = _finite("steady_state", "velocity", velocity, positive=True)
    if roll_rate is not None:
        roll_rate = _finite("steady_state", "roll_rate", roll_rate)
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
    from scipy.optimize import brentq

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
            roots.append(float(brentq(g, xs[i], xs[i + 1], xtol=1e-15, rtol=1e-15)))
    return roots


def steady_state(
    body: SpinBody,
    aero: SpinAero,
    density: float,
    velocity: float,
    roll_rate: float | None = None,
) -> SteadyAutorotation | NoAutorotation:
    """Steady autorotation in vertical descent (seed 003 Eqs. 1-5 and §V.A special case).

    Parameters
    ----------
    body : SpinBody
        Mass properties.
    aero : SpinAero
        Moment coefficients.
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
    """
    rho, V, p = _validate_condition(density, velocity, roll_rate)
    f = _compiled(aero.alpha_law)
    a = _args(body, aero, rho, V)
    if p is not None and aero.CMzo == 0.0 and (aero.CMp_pi2 == 0.0 or p == 0.0):
        return NoAutorotation("magnus", "no propelling moment: C_Mpπ/2·p = 0 and C_Mzo = 0")
    if p is None and aero.CMp_pi2 == 0.0 and aero.CMzo == 0.0:
        return NoAutorotation("flap", "no propelling moment: C_Mzo = 0 and C_Mpπ/2 = 0")
    kind = (
        ("magnus" if aero.CMzo == 0.0 else "general")
        if p is not None
        else ("flap" if aero.CMp_pi2 == 0.0 else "aligned" if aero.CMzo == 0.0 else "general")
    )
    if not f["closed"]:
        return _general(kind, f, a, p, rho, V)
    if p is not None and aero.CMzo == 0.0:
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
    if p is None and aero.CMp_pi2 == 0.0:
        r = float(f["flap_r"](*a))
        with np.errstate(all="ignore"):
            cand = np.array(f["flap_sin"](*a), dtype=complex).ravel()
        roots = [float(z.real) for z in cand if abs(z.imag) < 1e-12 and abs(z.real) < 1.0]
        if aero.CM_pi2 == 0.0:
            roots = [0.0]  # the relation is then linear in sin θ with the root 0
        if not roots:
            return NoAutorotation("flap", "the flap relation (Eq. 4) has no root with |sin θ| < 1")
        s = min(roots, key=abs)
        psidot = r / math.sqrt(1.0 - s * s)
        return _state("flap", psidot, s, -psidot * s, rho, V, a)
    if p is None and aero.CMzo == 0.0:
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
    """
    m = _finite("descent_velocity", "mass", mass, positive=True)
    rho = _finite("descent_velocity", "density", density, positive=True)
    Sp = _finite("descent_velocity", "planform_area", planform_area, positive=True)
    C = _finite("descent_velocity", "C_DC", C_DC, positive=True)
    return float(_descent_compiled()(m * STANDARD_GRAVITY, rho, Sp, C))


@derived("the compiled descent model (seed 003)")
def _descent_compiled() -> Any:
    import sympy as sp

    from symrv.symbolic.fixed_plane import descent_velocity_expr

    expr, syms = descent_velocity_expr()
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
    body: SpinBody,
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
    body : SpinBody
        Mass properties.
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
    """
    rho = _finite("similarity_parameters", "density", density, positive=True)
    V = _finite("similarity_parameters", "velocity", velocity, positive=True)
    L = body.d / (2.0 * V)
    return SimilarityParameters(
        inertia_ratio=body.Ix / body.I,
        density_parameter=rho * body.S * body.d**3 / (8.0 * body.I),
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


def stability(body: SpinBody, aero: SpinAero, state: SteadyAutorotation) -> SpinStability:
    """Characteristic cubic, Routh criteria and roots at a steady spin (seed 003 Eqs. 6-8).

    Parameters
    ----------
    body : SpinBody
        Mass properties.
    aero : SpinAero
        Moment coefficients.
    state : SteadyAutorotation
        The steady spin (its ``p``, ``density``, ``velocity`` are used).

    Returns
    -------
    SpinStability
        Jacobian, cubic, exact and approximate roots and verdicts.
    """
    if not isinstance(state, SteadyAutorotation):
        raise TypeError(f"stability: expected a SteadyAutorotation, got {state!r}")
    from symrv.stability import is_stable, routh_array

    f = _compiled(aero.alpha_law)
    a = _args(body, aero, state.density, state.velocity)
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


# ---------------------------------------------------------------------------
# Large-angle 6-DOF
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class SeriesAero:
    """Power-series force coefficients of the report's 6-DOF (seed 003 Tables I-II).

    Parameters
    ----------
    CN1, CN3, CN5 : float
        Coefficients of α, α³, α⁵ in ``C_N``; their ratios also define the
        ``sin α`` fit ``σ(α)`` of the moments (Fig. 14).
    Cx0, Cx2 : float
        ``C_x = C_x0 + C_x2 α²`` along +x (the Table's convention).
    CNp1, CNp3, CNp5 : float
        Magnus force ``σ(α)(CNp1 ŝ + CNp3 ŝ³ + CNp5 ŝ⁵)``, ``ŝ = pd/2V``.
    """

    CN1: float
    CN3: float = 0.0
    CN5: float = 0.0
    Cx0: float = 0.0
    Cx2: float = 0.0
    CNp1: float = 0.0
    CNp3: float = 0.0
    CNp5: float = 0.0

    def __post_init__(self) -> None:
        for n in ("CN1", "CN3", "CN5", "Cx0", "Cx2", "CNp1", "CNp3", "CNp5"):
            object.__setattr__(self, n, _finite("SeriesAero", n, getattr(self, n)))
        if self.CN1 == 0.0:
            raise ValueError("SeriesAero.CN1 = 0.0: the sin α fit needs C_Nα ≠ 0 (Table I/II)")

    def normal_force_pi2(self) -> float:
        """``C_N(π/2)`` of the series (seed 003 Fig. 14 fit).

        Returns
        -------
        float
            The series at α = π/2.
        """
        a = 0.5 * math.pi
        return self.CN1 * a + self.CN3 * a**3 + self.CN5 * a**5


@dataclass(frozen=True)
class SpinHistory:
    """A large-angle 6-DOF motion history (seed 003 Figs. 15, 17).

    Attributes
    ----------
    t : numpy.ndarray
        Times, s.
    states : dict of numpy.ndarray
        ``theta``, ``psi``, ``r_fp``, ``q_fp``, ``p_axial``, ``alpha``, ``speed``,
        ``altitude``, ``qn`` (quaternion norm) and the 13 raw states.
    """

    t: np.ndarray
    states: Mapping[str, np.ndarray]


@derived("the compiled large-angle 6-DOF (seed 003)")
def _six_dof_function() -> tuple[Any, Any, tuple[str, ...], tuple[str, ...]]:
    import casadi

    from symrv.numeric.bridge import to_sx
    from symrv.symbolic.fixed_plane import large_angle_equations

    eq = large_angle_equations()
    x = casadi.SX.sym("x", len(eq.state))
    par = casadi.SX.sym("par", len(eq.parameters))
    mapping = {
        **{s: x[i] for i, s in enumerate(eq.state)},
        **{s: par[i] for i, s in enumerate(eq.parameters)},
    }
    rhs = to_sx(eq.rhs, mapping)
    names = tuple(eq.outputs)
    out = casadi.vertcat(*[to_sx(eq.outputs[n], mapping) for n in names])
    f_out = casadi.Function("outputs", [x, par], [out], ["x", "par"], ["y"])
    dae = {"x": x, "p": par, "ode": rhs}
    state_names = tuple(str(s) for s in eq.state)
    return dae, f_out, names, state_names


def simulate_large_angle(
    body: SpinBody,
    aero: SpinAero,
    series: SeriesAero,
    density: float,
    *,
    theta0: float,
    r0: float,
    p0: float,
    velocity0: float,
    q0: float = 0.0,
    t_end: float = 10.0,
    n_out: int = 2001,
    rtol: float = 1e-10,
    atol: float = 1e-10,
    gravity: float = STANDARD_GRAVITY,
    k_q: float = 1.0,
) -> SpinHistory:
    """Integrate the large-angle 6-DOF of seed 003 App. II at constant air density.

    The body starts at azimuth 0 and elevation ``theta0`` in vertical descent
    at ``velocity0`` with fixed-plane rates ``(p0, q0, r0)``.

    Parameters
    ----------
    body : SpinBody
        Mass properties.
    aero : SpinAero
        Moment coefficients (``sin α`` replaced by the fit of ``series``).
    series : SeriesAero
        Force series.
    density : float
        Air density (frozen altitude), kg/m³.
    theta0, r0, p0, velocity0, q0 : float
        Initial elevation (rad), fixed-plane yaw rate, roll rate, pitch rate
        (rad/s) and descent speed (m/s).
    t_end : float
        Duration, s.
    n_out : int
        Number of output points (uniform).
    rtol, atol : float
        cvodes tolerances.
    gravity : float
        Gravity, m/s².
    k_q : float
        Quaternion norm-control gain, 1/s.

    Returns
    -------
    SpinHistory
        The motion history.
    """
    import casadi

    dae, f_out, names, state_names = _six_dof_function()
    a3, a5 = series.CN3 / series.CN1, series.CN5 / series.CN1
    values = {
        "m": body.mass,
        "I": body.I,
        "Ix": body.Ix,
        "d": body.d,
        "S": body.S,
        "rho": density,
        "g": gravity,
        "CN1": series.CN1,
        "CN3": series.CN3,
        "CN5": series.CN5,
        "Cx0": series.Cx0,
        "Cx2": series.Cx2,
        "CNp1": series.CNp1,
        "CNp3": series.CNp3,
        "CNp5": series.CNp5,
        "a3": a3,
        "a5": a5,
        "CM": aero.CM_pi2,
        "CMp": aero.CMp_pi2,
        "Cnr": aero.Cnr,
        "CMq": aero.CMq,
        "CMpr": aero.CMpr,
        "CMzo": aero.CMzo,
        "k_q": k_q,
    }
    flag = 1.0 if aero.alpha_law == "all" else 0.0
    values.update({"sCnr": flag, "sCMq": flag, "sCMpr": flag, "sCMzo": flag})
    from symrv.symbolic.fixed_plane import PARAMETER_NAMES

    par = np.array([values[n] for n in PARAMETER_NAMES], dtype=float)
    c, s = math.cos(0.5 * theta0), math.sin(0.5 * theta0)
    quat = [c, 0.0, s, 0.0]
    vel = [-velocity0 * math.sin(theta0), 0.0, velocity0 * math.cos(theta0)]
    x0 = np.array([0.0, 0.0, 0.0, *quat, *vel, p0, q0, r0])
    grid = np.linspace(0.0, float(t_end), int(n_out))
    F = casadi.integrator(
        "brunk_6dof",
        "cvodes",
        dae,
        0.0,
        grid[1:],
        {"abstol": atol, "reltol": rtol, "max_num_steps": 10_000_000},
    )
    sol = F(x0=x0, p=par)
    X = np.hstack([x0[:, None], np.array(sol["xf"])])
    Y = np.array(f_out.map(X.shape[1])(X, np.tile(par[:, None], (1, X.shape[1]))))
    states = {n: Y[i] for i, n in enumerate(names)}
    states.update({n: X[i] for i, n in enumerate(state_names)})
    return SpinHistory(t=grid, states=states)


def settled_average(history: SpinHistory, t_from: float) -> dict[str, float]:
    """Time averages of the fixed-plane quantities after ``t_from`` (seed 003 Fig. 15 comparison).

    Parameters
    ----------
    history : SpinHistory
        Motion history.
    t_from : float
        Start of the averaging window, s.

    Returns
    -------
    dict
        Means of ``theta``, ``r_fp``, ``psidot`` (``r_fp/cos θ``), ``alpha``,
        ``speed``, and the window length ``window``.
    """
    t = history.t
    sel = t >= t_from
    if sel.sum() < 3:
        raise ValueError(f"settled_average: t_from = {t_from!r} leaves fewer than 3 samples")
    st = history.states

    def mean(y: np.ndarray) -> float:
        return float(np.trapezoid(y[sel], t[sel]) / (t[sel][-1] - t[sel][0]))

    return {
        "theta": mean(st["theta"]),
        "r_fp": mean(st["r_fp"]),
        "psidot": mean(st["r_fp"] / np.cos(st["theta"])),
        "alpha": mean(st["alpha"]),
        "speed": mean(st["speed"]),
        "window": float(t[sel][-1] - t[sel][0]),
    }


# ---------------------------------------------------------------------------
# Strip theory (App. I) and re-entry comparison (§VI.D)
# ---------------------------------------------------------------------------
@derived("the compiled strip theory (seed 003)")
def _strip_compiled() -> Any:
    import sympy as sp

    from symrv.symbolic.strip_theory import ST, strip_derivatives

    st = strip_derivatives()
    names = ("Cnr", "Cnr3", "CMq", "CMp_pi2", "CMpr", "CN_pi2", "CM_pi2")
    args = [ST.x_n, ST.x_b, ST.d, ST.S, ST.CDC, ST.eta, ST.CFp]
    return names, sp.lambdify(args, [getattr(st, n) for n in names], "math")


def strip_coefficients(
    length: float,
    d: float,
    S: float,
    x_cg_from_base: float,
    C_DC: float,
    eta: float = 1.0,
    C_Fp: float = 0.0,
) -> dict[str, float]:
    """Strip-theory derivatives of a circular cylinder at α = 90° (seed 003 App. I).

    Parameters
    ----------
    length : float
        Body length, m.
    d : float
        Diameter, m.
    S : float
        Reference area, m².
    x_cg_from_base : float
        c.g. distance from the base, m (the nose is the other end).
    C_DC : float
        Section cross-flow drag coefficient.
    eta : float, optional
        Finite-length factor (Fig. 10).
    C_Fp : float, optional
        Section Magnus force coefficient per ``pd/2V``.

    Returns
    -------
    dict
        ``Cnr``, ``Cnr3`` (per ``(rd/2V)³``), ``CMq``, ``CMp_pi2``, ``CMpr``, ``CN_pi2``,
        ``CM_pi2``.
    """
    for n, v in (("length", length), ("d", d), ("S", S), ("C_DC", C_DC), ("eta", eta)):
        _finite("strip_coefficients", n, v, positive=True)
    xb = _finite("strip_coefficients", "x_cg_from_base", x_cg_from_base)
    if not 0.0 < xb < length:
        raise ValueError(
            f"strip_coefficients.x_cg_from_base = {x_cg_from_base!r} m: expected "
            f"a station inside the body, 0 < x < length = {length!r} m"
        )
    names, f = _strip_compiled()
    values = f(length - xb, xb, d, S, C_DC, eta, _finite("strip_coefficients", "C_Fp", C_Fp))
    return {n: float(v) for n, v in zip(names, values, strict=True)}


@dataclass(frozen=True)
class ReentryResult:
    """A planar re-entry trajectory (seed 003 §VI.D, Figs. 33-35).

    Attributes
    ----------
    kind : str
        ``"tail_first"``, ``"tumbling"`` or ``"autorotative"``.
    t, altitude, velocity, alpha, dynamic_pressure, heating : numpy.ndarray
        Time (s), altitude (m), speed (m/s), angle of attack (rad), ½ρV² (Pa) and
        ``ρ^½ V³`` (SI).
    """

    kind: str
    t: np.ndarray
    altitude: np.ndarray
    velocity: np.ndarray
    alpha: np.ndarray
    dynamic_pressure: np.ndarray
    heating: np.ndarray

    def maxima(self) -> dict[str, float]:
        """Maximum q′ and ρ^½V³ with their altitudes (seed 003 §VI.D).

        Returns
        -------
        dict
            ``q_max`` (Pa), ``h_q_max`` (m), ``heating_max`` (SI), ``h_heating_max`` (m).
        """
        i = int(np.argmax(self.dynamic_pressure))
        j = int(np.argmax(self.heating))
        return {
            "q_max": float(self.dynamic_pressure[i]),
            "h_q_max": float(self.altitude[i]),
            "heating_max": float(self.heating[j]),
            "h_heating_max": float(self.altitude[j]),
        }


def reentry_trajectory(
    body: SpinBody,
    kind: str,
    *,
    velocity0: float,
    altitude0: float,
    gamma0: float,
    CN_pi2: float,
    CA_pi: float,
    CM_pi2: float = 0.0,
    CMq: float = 0.0,
    spin: SpinAero | None = None,
    mach_end: float = 1.2,
    max_step: float = 0.25,
) -> ReentryResult:
    """Planar point-mass re-entry with an attitude law per motion type (seed 003 §VI.D).

    Drag and lift: ``C_D = C_N(π/2) sin²α + C_A(π) cos²α`` and
    ``C_L = (C_N(π/2) − C_A(π)) sin α cos α`` (the sin α fit with an axial force
    ``C_A(π) cos α``).  ``"tail_first"``: α ≡ π (the stable trim);
    ``"tumbling"``: pitch dynamics ``I α̈ = q′Sd (C_Mπ/2 sin α + C_Mq q d/2V)`` from
    α = 90°, no yaw; ``"autorotative"``: α = π/2 + θ_ss of the steady flap spin
    (``spin``, Eqs. 3-4) at the local density and speed.  Flat Earth, U.S. 1976
    atmosphere; stops at ``mach_end``.

    Parameters
    ----------
    body : SpinBody
        Mass properties.
    kind : str
        Motion type.
    velocity0, altitude0, gamma0 : float
        Entry speed (m/s), altitude (m), flight-path angle (rad, negative down).
    CN_pi2, CA_pi : float
        Normal force at 90° and axial force at 180° (drag of the tail-first body).
    CM_pi2, CMq : float, optional
        Pitching moment at 90° and pitch damping (tumbling).
    spin : SpinAero or None
        Spin coefficients of the autorotative re-entry.
    mach_end : float, optional
        Final Mach number.
    max_step : float, optional
        Largest integration step, s.

    Returns
    -------
    ReentryResult
        The trajectory.
    """
    from scipy.integrate import solve_ivp

    from symrv import atmosphere

    kinds = ("tail_first", "tumbling", "autorotative")
    if kind not in kinds:
        raise ValueError(f"reentry_trajectory.kind = {kind!r}: expected one of {kinds}")
    if kind == "autorotative" and spin is None:
        raise ValueError(
            "reentry_trajectory.spin = None: the autorotative re-entry needs the "
            "spin coefficients (C_nr, C_Mzo, C_Mπ/2)"
        )
    g0 = STANDARD_GRAVITY
    m, S, d, Iy = body.mass, body.S, body.d, body.I

    def alpha_of(t: float, y: np.ndarray, rho: float, V: float) -> float:
        if kind == "tail_first":
            return math.pi
        if kind == "tumbling":
            return float(y[3] - y[2])
        ss = steady_state(body, spin, rho, V, None)  # type: ignore[arg-type]
        return 0.5 * math.pi + (ss.theta if ss else 0.0)

    def rhs(t: float, y: np.ndarray) -> list[float]:
        h, V, gam = y[0], y[1], y[2]
        rho = float(atmosphere.density(min(max(h, 0.0), 80000.0)))
        a = alpha_of(t, y, rho, V)
        qbar = 0.5 * rho * V * V
        CD = CN_pi2 * math.sin(a) ** 2 + CA_pi * math.cos(a) ** 2
        CL = (CN_pi2 - CA_pi) * math.sin(a) * math.cos(a)
        out = [
            V * math.sin(gam),
            -qbar * S * CD / m - g0 * math.sin(gam),
            qbar * S * CL / (m * V) - g0 * math.cos(gam) / V,
        ]
        if kind == "tumbling":
            q = y[4]
            M = qbar * S * d * (CM_pi2 * math.sin(a) + CMq * q * d / (2 * V))
            out += [q, M / Iy]
        return out

    def slow(t: float, y: np.ndarray) -> float:
        h = min(max(y[0], 0.0), 80000.0)
        return y[1] / float(atmosphere.speed_of_sound(h)) - mach_end

    slow.terminal = True  # type: ignore[attr-defined]
    y0 = [altitude0, velocity0, gamma0]
    if kind == "tumbling":
        y0 += [gamma0 + 0.5 * math.pi, 0.0]
    sol = solve_ivp(
        rhs,
        (0.0, 3000.0),
        y0,
        method="LSODA",
        max_step=max_step,
        rtol=1e-8,
        atol=1e-8,
        events=slow,
        dense_output=False,
    )
    h, V = sol.y[0], sol.y[1]
    rho = np.asarray(atmosphere.density(np.clip(h, 0.0, 80000.0)), dtype=float)
    alpha = np.array([alpha_of(t, sol.y[:, i], rho[i], V[i]) for i, t in enumerate(sol.t)])
    return ReentryResult(
        kind=kind,
        t=sol.t,
        altitude=h,
        velocity=V,
        alpha=alpha,
        dynamic_pressure=0.5 * rho * V**2,
        heating=np.sqrt(rho) * V**3,
    )


def oscillation_fit(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Damping exponent and circular frequency of a decaying oscillation (seed 003 Table V).

    The report took the damping of the θ oscillation and its frequency from the
    6-DOF histories; here from successive peak-to-trough half-amplitudes
    (log-linear fit) and the mean peak spacing.

    Parameters
    ----------
    t, y : numpy.ndarray
        Uniformly sampled history with at least four oscillation periods.

    Returns
    -------
    tuple of float
        ``(Re λ, Im λ)`` in 1/s and rad/s.
    """
    from scipy.signal import find_peaks

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    peaks, _ = find_peaks(y)
    troughs, _ = find_peaks(-y)
    if len(peaks) < 4 or len(troughs) < 4:
        raise ValueError("oscillation_fit: fewer than four oscillation periods in the history")

    def vertex(i: int) -> tuple[float, float]:
        # parabolic refinement of a sampled extremum
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        dx = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        h = t[1] - t[0]
        return t[i] + dx * h, y1 - 0.25 * (y0 - y2) * dx

    P = [vertex(i) for i in peaks if 0 < i < len(y) - 1]
    Tr = [vertex(i) for i in troughs if 0 < i < len(y) - 1]
    n = min(len(P), len(Tr))
    times = np.array([0.5 * (P[k][0] + Tr[k][0]) for k in range(n)])
    amps = np.array([0.5 * (P[k][1] - Tr[k][1]) for k in range(n)])
    slope = float(np.polyfit(times, np.log(np.abs(amps)), 1)[0])
    period = float(np.mean(np.diff([p[0] for p in P])))
    return slope, 2.0 * math.pi / period
