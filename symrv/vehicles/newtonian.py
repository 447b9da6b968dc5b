r"""Modified-Newtonian aerodynamics of a spherically blunted cone.

Hypersonic impact theory (Newton; modified by Lees, 1955) gives the surface
pressure coefficient on the windward side of a body as

.. math:: C_p = C_{p,\max} \sin^2\eta ,

where :math:`\eta` is the local incidence of the flow on the surface and
:math:`C_{p,\max}` the stagnation-point pressure coefficient behind a normal
shock (2 in Newton's original form, 1.839 for :math:`\gamma = 1.4`,
:math:`M \to \infty`). Leeward ("shadowed") surfaces carry :math:`C_p = 0`.
Skin friction and base pressure are neglected. See Anderson, *Hypersonic and
High-Temperature Gas Dynamics*, 2nd ed. (AIAA, 2006), ch. 3 (Newtonian
and modified Newtonian flow).

Body: a cone of half-angle :math:`\theta_c` and base radius :math:`r_b`
whose tip is replaced by a tangent spherical cap of radius :math:`r_n`. The
station :math:`x` runs aft along the axis from the nose tip. On a surface
element of local slope :math:`\delta` (:math:`\tan\delta = dr/dx`) the
pressure force acts along the normal, which meets the axis at

.. math:: X(r) = x + r\tan\delta .

For the cap every normal passes through the sphere centre, :math:`X = r_n`;
on the conical frustum :math:`X = x_a + r/(\sin\theta_c\cos\theta_c)`
with the virtual apex :math:`x_a = -r_n(1-\sin\theta_c)/\sin\theta_c`.

For :math:`\alpha < \theta_c` no part of the body is shadowed and the
integrals over the meridian angle are elementary. With
:math:`\varepsilon = r_n/r_b`, reference area :math:`S = \pi r_b^2` and
reference length :math:`d = 2 r_b` (the sharp-cone terms are the textbook
results, Anderson ch. 3; the cap terms follow from the same integrals):

.. math::

   C_A(0) &= C_{p,\max}\big[\sin^2\theta_c
             + \tfrac12\varepsilon^2\cos^4\theta_c\big] \\
   C_{N_\alpha} &= C_{p,\max}\cos^2\theta_c
             \big[1 - \tfrac12\varepsilon^2\cos^2\theta_c\big] \\
   C_{m_\alpha} &= -\frac{C_{p,\max}}{r_b^3}\int\cos^2\delta\,(X - x_{ref})\,r\,dr \\
   C_{m_q} &= -\frac{C_{p,\max}}{r_b^4}\int\cos^2\delta\,(X - x_{ref})^2\,r\,dr

the integrals running over the whole surface in :math:`r` (cap:
:math:`r\cos^2\delta\,dr` integrates to :math:`r_n^2\cos^4\theta_c/4`).
:math:`C_{m_q}` is per :math:`q d/2V`; it follows from the same pressure
law with the local incidence changed by the pitch rate,
:math:`\sin\eta = \sin\delta + (q/V)\cos\phi\,\cos\delta\,(X - x_{ref})`.
Newtonian theory is quasi-steady, so it gives no separate
:math:`C_{m_{\dot\alpha}}`: the value is the sum
:math:`C_{m_q} + C_{m_{\dot\alpha}}` that the seeds' damping terms use
(Hodapp & Clark 1971, Eq. 1). The centre of pressure at small angle,
:math:`x_{cp} = x_{ref} - C_{m_\alpha} d / C_{N_\alpha}`, does not depend on
:math:`C_{p,\max}`; for a sharp cone it is :math:`\tfrac23 L\sec^2\theta_c`.

:func:`coefficients` integrates the full (nonlinear, shadowed) pressure law
numerically at any angle of attack and pitch rate; it serves as the check of
the closed forms.

Sign conventions are those of symrv (docs/api.md): :math:`C_A > 0` aft,
:math:`C_N > 0` for :math:`\alpha > 0`, :math:`C_m < 0` restoring.
"""

from __future__ import annotations

__all__ = [
    "NewtonianCoefficients",
    "SphereCone",
    "axial_force_coefficient",
    "center_of_pressure",
    "coefficients",
    "normal_force_slope",
    "pitch_damping",
    "pitching_moment_slope",
    "stagnation_pressure_coefficient",
]

import math
from dataclasses import dataclass

import numpy as np


def stagnation_pressure_coefficient(mach: float = math.inf, gamma: float = 1.4) -> float:
    r"""Stagnation pressure coefficient :math:`C_{p,\max}` of modified Newtonian theory.

    For :math:`M > 1` the stagnation pressure behind a normal shock
    (Rayleigh pitot formula); for :math:`M < 1` the isentropic value; for
    :math:`M \to \infty` the limit
    :math:`\frac{4}{\gamma+1}\big[\frac{(\gamma+1)^2}{4\gamma}\big]^{\gamma/(\gamma-1)}`
    (Anderson, *Hypersonic and High-Temperature Gas Dynamics*, ch. 3).

    Parameters
    ----------
    mach : float
        Free-stream Mach number (> 0), ``math.inf`` for the hypersonic limit.
    gamma : float
        Ratio of specific heats (> 1).

    Returns
    -------
    float
        :math:`C_{p,\max}` (1.8394 for γ = 1.4, M → ∞).
    """
    if not gamma > 1.0 or not math.isfinite(gamma):
        raise ValueError(f"gamma = {gamma!r}: expected a finite number > 1")
    if not mach > 0.0 or math.isnan(mach):
        raise ValueError(f"mach = {mach!r}: expected a number > 0 (or math.inf)")
    g = gamma
    e = g / (g - 1.0)
    if math.isinf(mach):
        return 4.0 / (g + 1.0) * ((g + 1.0) ** 2 / (4.0 * g)) ** e
    m2 = mach * mach
    if mach <= 1.0:
        p0_over_p = (1.0 + 0.5 * (g - 1.0) * m2) ** e
    else:
        p0_over_p = ((g + 1.0) ** 2 * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))) ** e * (
            (1.0 - g + 2.0 * g * m2) / (g + 1.0)
        )
    return 2.0 / (g * m2) * (p0_over_p - 1.0)


_CP_MAX_HYPERSONIC = 4.0 / 2.4 * (2.4**2 / 5.6) ** 3.5


@dataclass(frozen=True)
class SphereCone:
    """A cone of half-angle ``half_angle`` with a tangent spherical nose cap.

    Stations are measured aft along the axis from the nose tip (the
    stagnation point at zero angle of attack). SI units.

    Parameters
    ----------
    half_angle : float
        Cone half-angle θ_c, rad, in (0, π/2).
    base_radius : float
        Base radius r_b, m (> 0). The reference diameter is ``2 * base_radius``.
    nose_radius : float
        Nose-cap radius r_n, m (≥ 0; 0 is a sharp cone). The cap must end
        before the base: r_n cos θ_c < r_b.
    """

    half_angle: float
    base_radius: float
    nose_radius: float = 0.0

    def __post_init__(self) -> None:
        for name in ("half_angle", "base_radius", "nose_radius"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"SphereCone.{name} = {value!r}: expected a real number")
            if not math.isfinite(value):
                raise ValueError(f"SphereCone.{name} = {value!r}: expected a finite number")
            object.__setattr__(self, name, float(value))
        if not 0.0 < self.half_angle < 0.5 * math.pi:
            raise ValueError(
                f"SphereCone.half_angle = {self.half_angle!r}: expected an angle in (0, π/2) rad"
            )
        if not self.base_radius > 0.0:
            raise ValueError(
                f"SphereCone.base_radius = {self.base_radius!r}: expected a positive length (m)"
            )
        if self.nose_radius < 0.0 or self.nose_radius * math.cos(self.half_angle) >= (
            self.base_radius
        ):
            raise ValueError(
                f"SphereCone.nose_radius = {self.nose_radius!r}: expected 0 ≤ r_n and "
                f"r_n cos θ_c < base_radius = {self.base_radius!r} m"
            )

    @classmethod
    def from_bluntness(
        cls, half_angle: float, base_diameter: float, bluntness: float
    ) -> SphereCone:
        """Build from the base diameter and the nose-to-base radius ratio r_n/r_b.

        Parameters
        ----------
        half_angle : float
            Cone half-angle, rad.
        base_diameter : float
            Base diameter, m.
        bluntness : float
            r_n / r_b (e.g. 0.0167 for the RVRTV, Hodapp & Clark 1971).

        Returns
        -------
        SphereCone
        """
        rb = 0.5 * base_diameter
        return cls(half_angle=half_angle, base_radius=rb, nose_radius=bluntness * rb)

    @property
    def diameter(self) -> float:
        """Reference (base) diameter d = 2 r_b, m."""
        return 2.0 * self.base_radius

    @property
    def reference_area(self) -> float:
        """Reference (base) area S = π r_b², m²."""
        return math.pi * self.base_radius**2

    @property
    def bluntness(self) -> float:
        """Nose-to-base radius ratio r_n / r_b."""
        return self.nose_radius / self.base_radius

    @property
    def tangency_radius(self) -> float:
        """Radius r_t = r_n cos θ_c where the cap meets the cone, m."""
        return self.nose_radius * math.cos(self.half_angle)

    @property
    def tangency_station(self) -> float:
        """Station x_t = r_n (1 − sin θ_c) of the cap–cone tangency, m aft of the nose."""
        return self.nose_radius * (1.0 - math.sin(self.half_angle))

    @property
    def apex_station(self) -> float:
        """Station of the virtual sharp apex, x_a = −r_n (1 − sin θ_c)/sin θ_c, m (≤ 0)."""
        s = math.sin(self.half_angle)
        return -self.nose_radius * (1.0 - s) / s

    @property
    def length(self) -> float:
        """Body length L = x_t + (r_b − r_t)/tan θ_c from nose tip to base, m."""
        return self.tangency_station + (self.base_radius - self.tangency_radius) / math.tan(
            self.half_angle
        )

    @property
    def sharp_length(self) -> float:
        """Length r_b / tan θ_c of the sharp cone with the same base, m."""
        return self.base_radius / math.tan(self.half_angle)

    def radius_at(self, x: np.ndarray | float) -> np.ndarray:
        """Body radius r(x) at stations ``x``.

        Parameters
        ----------
        x : float or numpy.ndarray
            Stations, m aft of the nose tip (0 ≤ x ≤ L).

        Returns
        -------
        numpy.ndarray
            Radius, m, with the shape of ``x``.
        """
        x = np.asarray(x, dtype=float)
        rn, th = self.nose_radius, self.half_angle
        cap = np.sqrt(np.clip(rn**2 - (rn - x) ** 2, 0.0, None))
        cone = self.tangency_radius + (x - self.tangency_station) * math.tan(th)
        return np.where(x < self.tangency_station, cap, cone)


def _cone_moment(body: SphereCone, x_ref: float, power: int) -> float:
    """∫ cos²δ (X − x_ref)^power r dr over the whole surface (cap + frustum)."""
    th = body.half_angle
    rn, rt, rb = body.nose_radius, body.tangency_radius, body.base_radius
    c2 = math.cos(th) ** 2
    cap = rn**2 * math.cos(th) ** 4 / 4.0 * (rn - x_ref) ** power
    # frustum: X(r) = a + k r with a = x_apex − x_ref, k = 1/(sin θ cos θ)
    a = body.apex_station - x_ref
    k = 1.0 / (math.sin(th) * math.cos(th))

    def prim(r: float) -> float:
        if power == 0:
            return r**2 / 2.0
        if power == 1:
            return a * r**2 / 2.0 + k * r**3 / 3.0
        if power == 2:
            return a * a * r**2 / 2.0 + 2.0 * a * k * r**3 / 3.0 + k * k * r**4 / 4.0
        raise ValueError(power)

    return cap + c2 * (prim(rb) - prim(rt))


def axial_force_coefficient(body: SphereCone, cp_max: float = _CP_MAX_HYPERSONIC) -> float:
    r"""Newtonian axial-force coefficient at zero angle of attack.

    :math:`C_A = C_{p,\max}[\sin^2\theta_c + \tfrac12 (r_n/r_b)^2\cos^4\theta_c]`,
    on the base area; pressure drag only (module docstring).

    Parameters
    ----------
    body : SphereCone
    cp_max : float
        Stagnation pressure coefficient (default 1.8394: γ = 1.4, M → ∞).

    Returns
    -------
    float
    """
    th = body.half_angle
    eps = body.bluntness
    return cp_max * (math.sin(th) ** 2 + 0.5 * eps**2 * math.cos(th) ** 4)


def normal_force_slope(body: SphereCone, cp_max: float = _CP_MAX_HYPERSONIC) -> float:
    r"""Newtonian normal-force slope :math:`C_{N_\alpha}` at α = 0, per rad.

    :math:`C_{N_\alpha} = C_{p,\max}\cos^2\theta_c[1 - \tfrac12 (r_n/r_b)^2\cos^2\theta_c]`,
    on the base area (module docstring).

    Parameters
    ----------
    body : SphereCone
    cp_max : float
        Stagnation pressure coefficient.

    Returns
    -------
    float
    """
    th = body.half_angle
    eps = body.bluntness
    return cp_max * math.cos(th) ** 2 * (1.0 - 0.5 * eps**2 * math.cos(th) ** 2)


def center_of_pressure(body: SphereCone) -> float:
    r"""Small-angle Newtonian centre-of-pressure station x_cp, m aft of the nose tip.

    The normal-force-weighted mean of the normal intercepts X(r)
    (module docstring); independent of :math:`C_{p,\max}`.

    Parameters
    ----------
    body : SphereCone

    Returns
    -------
    float
    """
    return _cone_moment(body, 0.0, 1) / _cone_moment(body, 0.0, 0)


def pitching_moment_slope(
    body: SphereCone, x_ref: float, cp_max: float = _CP_MAX_HYPERSONIC
) -> float:
    r"""Newtonian pitching-moment slope :math:`C_{m_\alpha}` about station ``x_ref``, per rad.

    :math:`C_{m_\alpha} = -C_{N_\alpha}(x_{cp} - x_{ref})/d` with d the base
    diameter; negative (stable) when the reference point is ahead of the
    centre of pressure.

    Parameters
    ----------
    body : SphereCone
    x_ref : float
        Moment reference station (normally the c.g.), m aft of the nose tip.
    cp_max : float
        Stagnation pressure coefficient.

    Returns
    -------
    float
    """
    return -cp_max * _cone_moment(body, x_ref, 1) / body.base_radius**3


def pitch_damping(body: SphereCone, x_ref: float, cp_max: float = _CP_MAX_HYPERSONIC) -> float:
    r"""Newtonian pitch-damping derivative about station ``x_ref``, per (q d / 2V).

    :math:`C_{m_q} = -(C_{p,\max}/r_b^4)\int\cos^2\delta\,(X - x_{ref})^2 r\,dr`
    (module docstring). Newtonian theory is quasi-steady, so this is the sum
    :math:`C_{m_q} + C_{m_{\dot\alpha}}`.

    Parameters
    ----------
    body : SphereCone
    x_ref : float
        Rotation centre (the c.g.), m aft of the nose tip.
    cp_max : float
        Stagnation pressure coefficient.

    Returns
    -------
    float
        Always ≤ 0.
    """
    return -cp_max * _cone_moment(body, x_ref, 2) / body.base_radius**4


@dataclass(frozen=True)
class NewtonianCoefficients:
    """Force and moment coefficients from :func:`coefficients`.

    Attributes
    ----------
    CA : float
        Axial-force coefficient (positive aft).
    CN : float
        Normal-force coefficient (positive toward the windward crossflow,
        i.e. positive for α > 0).
    Cm : float
        Pitching-moment coefficient about the reference station (positive
        nose-up, i.e. increasing α).
    """

    CA: float
    CN: float
    Cm: float


def coefficients(
    body: SphereCone,
    alpha: float,
    *,
    qhat: float = 0.0,
    x_ref: float = 0.0,
    cp_max: float = _CP_MAX_HYPERSONIC,
    n_s: int = 400,
    n_phi: int = 256,
) -> NewtonianCoefficients:
    r"""Integrate the Newtonian pressure law numerically over the body surface.

    :math:`C_p = C_{p,\max}\max(0, \sin\eta)^2` with the local incidence of
    the flow seen by a surface element of a body at angle of attack ``alpha``
    pitching at rate :math:`\hat q = q d / 2V` about ``x_ref`` (the pitch
    rate changes the local flow velocity by :math:`-\omega\times r`).
    Gauss–Legendre quadrature along the meridian (cap and frustum
    separately) and the trapezoidal rule (spectrally accurate for periodic
    integrands) around it; the shadow boundary makes the integrand
    non-smooth, so large-α results converge more slowly.

    Parameters
    ----------
    body : SphereCone
    alpha : float
        Angle of attack, rad.
    qhat : float
        Non-dimensional pitch rate q d / (2V).
    x_ref : float
        Moment reference and rotation centre, m aft of the nose tip.
    cp_max : float
        Stagnation pressure coefficient.
    n_s, n_phi : int
        Quadrature points along the meridian (per segment) and around it.

    Returns
    -------
    NewtonianCoefficients
    """
    th = body.half_angle
    rn, rb = body.nose_radius, body.base_radius
    d = body.diameter
    nodes, weights = np.polynomial.legendre.leggauss(n_s)

    # Surface parametrisation: points (x, r), slope δ, and ds-weights.
    segs = []
    if rn > 0.0:
        psi_t = 0.5 * math.pi - th  # polar angle of the tangency point from the axis
        psi = 0.5 * psi_t * (nodes + 1.0)
        w = 0.5 * psi_t * weights * rn  # ds = r_n dψ
        segs.append((rn * (1.0 - np.cos(psi)), rn * np.sin(psi), 0.5 * math.pi - psi, w))
    s_len = (rb - body.tangency_radius) / math.sin(th)  # slant length of the frustum
    s = 0.5 * s_len * (nodes + 1.0)
    w = 0.5 * s_len * weights
    segs.append(
        (
            body.tangency_station + s * math.cos(th),
            body.tangency_radius + s * math.sin(th),
            np.full_like(s, th),
            w,
        )
    )
    x = np.concatenate([seg[0] for seg in segs])
    r = np.concatenate([seg[1] for seg in segs])
    delta = np.concatenate([seg[2] for seg in segs])
    ws = np.concatenate([seg[3] for seg in segs])

    phi = np.linspace(0.0, 2.0 * math.pi, n_phi, endpoint=False)
    wphi = 2.0 * math.pi / n_phi
    X, PHI = np.meshgrid(x, phi, indexing="ij")
    R = np.broadcast_to(r[:, None], X.shape)
    D = np.broadcast_to(delta[:, None], X.shape)

    # Outward normal; body axes: x aft, y toward the crossflow (windward at φ = π).
    nx = -np.sin(D)
    ny = np.cos(D) * np.cos(PHI)
    # Air velocity relative to the body surface, per unit V: free stream
    # (cos α, sin α, 0) minus ω × ρ with ω = −q ẑ (q > 0 raises the nose,
    # i.e. increases α) and ρ = (x − x_ref, y, z).
    omega = qhat * 2.0 / d  # q / V, 1/m
    ux = math.cos(alpha) - omega * R * np.cos(PHI)
    uy = math.sin(alpha) + omega * (X - x_ref)
    sin_eta = -(ux * nx + uy * ny)  # component of the flow into the surface
    cp = cp_max * np.clip(sin_eta, 0.0, None) ** 2
    dA = (R * ws[:, None]) * wphi
    fx = np.sum(-cp * nx * dA)  # force / q∞, along +x (aft)
    fy = np.sum(-cp * ny * dA)  # along +y (crossflow direction)
    # Moment about +z through x_ref: (x − x_ref) F_y − y F_x; increasing α
    # means rotating the nose toward +y, i.e. a moment about −z.
    mz = np.sum(((X - x_ref) * (-cp * ny) - (R * np.cos(PHI)) * (-cp * nx)) * dA)
    S = body.reference_area
    return NewtonianCoefficients(CA=float(fx / S), CN=float(fy / S), Cm=float(-mz / (S * d)))
