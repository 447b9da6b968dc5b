r"""Fixed-plane two-moment equations of a spinning body at large angle of attack (seed 003).

Brunk (1963) §V and App. III: the pitching and yawing moment equations of an
axisymmetric body in vertical descent, written in *fixed-plane* (non-rolling)
axes with the roll rate ``p`` as a parameter, and the large-angle 6-DOF
equations of his §IV / App. II with the power-series aerodynamics.

Axes and angles (our convention; the report's cannot be recovered)
------------------------------------------------------------------
* Earth axes X, Y horizontal, Z down (vertical descent along +Z).
* Euler angles: azimuth ``psi`` about Z, then elevation ``theta`` about the
  new y axis (``theta > 0`` nose up).  The fixed-plane axes are this
  yaw-pitch frame: x along the body axis, y horizontal, z in the vertical
  plane through x.  Their angular velocity is *derived* from the rotation
  matrices (:func:`frame_rates`): ``(−ψ̇ sin θ, θ̇, ψ̇ cos θ)``.
* The body rolls relative to these axes by ``phi`` about x.  The body's
  angular velocity in fixed-plane components is ``(p, q, r)`` with
  ``p = φ̇ − ψ̇ sin θ`` (the axial spin), ``q = θ̇``, ``r = ψ̇ cos θ``.
* Angle of attack (vertical descent): ``α = π/2 + θ``, derived from the
  velocity ``(−V sin θ, 0, V cos θ)`` in fixed-plane axes.

Aerodynamic moments (``Q S d = I K`` with ``K = ρV²Sd/(2I)``, ``L = d/2V``)::

    M_y = I K [ C_Mπ/2 sin α + C_Mq L q + C_Mpr L² p r ]
    M_z = I K [ −C_Mpπ/2 L p sin α + C_nr L r + C_Mzo ]

By default only the static and Magnus moments vary as ``sin α`` (law
``"magnus"``, the report's 6-DOF comparison, §V.A); the law ``"all"`` scales every
coefficient (``C_Mq, C_nr, C_Mpr, C_Mzo`` too), which turns the derived Eq. 1 into
the printed one (:data:`ALPHA_LAWS`; the report script compares the two).

Signs: ``C_Mπ/2 > 0`` is a nose-up (overturning, for an unstable body)
moment at α = 90°; ``C_Mpπ/2 > 0`` for a positive (classical) Magnus force
whose centre of pressure lies ahead of the c.g. -- the Magnus yawing moment of
``p > 0`` is then negative about z (strip theory,
:mod:`symrv.symbolic.strip_theory`); ``C_nr < 0`` and ``C_Mq < 0`` are
damping; ``C_Mzo`` is a fixed-plane yawing moment (flap).  With these signs
every sign relation stated in the report holds (tests: BR-EQ-2, BR-T1..T4, T6, T7), the
special case p = −ψ̇ sin θ gives the printed ``C_Mpπ/2 sin θ = −C_nr``, and
Table IV's initial yaw rates have the signs of the derived steady states.

Everything here is derived: Euler's equations in the rolling body axes
(:func:`symrv.symbolic.rigid_body.euler_residual`) are rotated into the
fixed-plane axes, the steady states are solved for, the linearisation is a
Jacobian, the characteristic cubic a determinant, the approximate roots a
first-order perturbation expansion and the Routh criteria come from
:func:`symrv.stability.hurwitz_conditions`.
"""

from __future__ import annotations

__all__ = [
    "ALPHA_LAWS",
    "FP",
    "PARAMETER_NAMES",
    "LargeAngleEquations",
    "SteadyState",
    "TwoMomentEquations",
    "approximate_roots",
    "characteristic_cubic",
    "descent_velocity_expr",
    "euler_fixed_plane",
    "frame_rates",
    "large_angle_equations",
    "linearised_matrix",
    "magnus_static_condition",
    "similarity_forms",
    "sin_fit",
    "steady_state_aligned",
    "steady_state_flap",
    "steady_state_magnus",
    "steady_state_residuals",
    "two_moment_equations",
]

from dataclasses import dataclass, field
from types import SimpleNamespace

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.flight import quaternion_rate, rotation_matrix
from symrv.symbolic.linearise import linearise
from symrv.symbolic.rigid_body import euler_residual, inertia_tensor, rotational_acceleration
from symrv.symbolic.symbols import (
    SYM,
    compiled_parameter_symbols,
    fixed_plane_symbols,
    fixed_plane_working_symbols,
)

#: The symbols of this module by Brunk's short names (``FP.K``, ``FP.CMp`` …), from the
#: glossary (:func:`symrv.symbolic.symbols.fixed_plane_symbols`): ``FP.V``, ``FP.p``,
#: ``FP.It``, ``FP.Ix`` are ``SYM.V``, ``SYM.p``, ``SYM.It``, ``SYM.Ix``; ``FP.q``, ``FP.r``
#: are the fixed-plane rates ``SYM.q_fp``, ``SYM.r_fp``; ``FP.CM`` … ``FP.CMzo`` are
#: ``SYM.CM_pi2``, ``SYM.CMp_pi2``, ``SYM.Cnr``, ``SYM.CMq``, ``SYM.CMpr``, ``SYM.CMzo``.
FP = SimpleNamespace(**fixed_plane_symbols())

#: Angle-of-attack laws of the moment coefficients: which of them are ``sin α`` times
#: their 90° value.  ``"magnus"``: the static and Magnus moments only (the report's
#: 6-DOF comparison, §V.A: "the variations of C_M and C_Mp with angle of attack were
#: assumed to be directly proportional to sin α"); ``"all"``: every moment coefficient.
ALPHA_LAWS: dict[str, frozenset[str]] = {
    "magnus": frozenset({"CM", "CMp"}),
    "all": frozenset({"CM", "CMp", "Cnr", "CMq", "CMpr", "CMzo"}),
}


def _law(law: str) -> frozenset[str]:
    if law not in ALPHA_LAWS:
        raise ValueError(f"angle-of-attack law {law!r}: expected one of {sorted(ALPHA_LAWS)}")
    return ALPHA_LAWS[law]


def _rx(a: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def _ry(a: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])


def _rz(a: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])


def _unskew(m: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([m[2, 1], m[0, 2], m[1, 0]])


def frame_rates(C: sp.Matrix, t: sp.Symbol) -> sp.Matrix:
    """Angular velocity, in its own components, of a frame with rotation matrix ``C(t)``.

    Fixed-plane kinematics of seed 003 (Brunk App. III): ``Ω× = Cᵀ dC/dt``.

    Parameters
    ----------
    C : sympy.Matrix
        Rotation matrix frame → Earth as a function of ``t``.
    t : sympy.Symbol
        Time.

    Returns
    -------
    sympy.Matrix
        ``(Ω_x, Ω_y, Ω_z)``, simplified.
    """
    return _unskew(C.T * C.diff(t)).applyfunc(lambda e: sp.trigsimp(sp.expand(e)))


@derived("Euler's equations in fixed-plane axes")
def euler_fixed_plane(axisymmetric: bool = True) -> sp.Matrix:
    """Euler's equations of the rolling body rotated into fixed-plane axes (seed 003, App. III).

    Body axes are the fixed-plane axes rolled by ``φ(t)`` about x.  Euler's
    equations (:func:`~symrv.symbolic.rigid_body.euler_residual`) are written
    in body axes with the moment ``M = (0, M_y, M_z)`` given in fixed-plane
    axes, rotated back, and the Euler-angle rates replaced by the fixed-plane
    rates ``θ̇ = q``, ``ψ̇ = r / cos θ``, ``φ̇ = p + r tan θ``.

    Parameters
    ----------
    axisymmetric : bool, optional
        ``True`` sets ``I_y = I_z = I``; ``False`` keeps them apart, and the
        result then depends on the roll angle ``φ`` (why the two-moment
        theory needs an axisymmetric body).

    Returns
    -------
    sympy.Matrix
        Residual ``(I_x ṗ − M_x, …)`` in fixed-plane components; zero on a
        solution.  Functions of ``t``: ``p, q, r, θ, φ`` and their derivatives,
        moments ``M_x, M_y, M_z``.
    """
    t = FP.t
    theta, psi, phi = (sp.Function(n, real=True)(t) for n in ("theta", "psi", "phi"))
    p, q, r = (sp.Function(n, real=True)(t) for n in ("p", "q", "r"))
    Mx, My, Mz = (sp.Function(n, real=True)(t) for n in ("M_x", "M_y", "M_z"))
    C_fp = _rz(psi) * _ry(theta)
    R = _rx(phi)
    omega_b = frame_rates(C_fp * R, t)
    omega_b_dot = omega_b.diff(t)
    Iy, Iz = (FP.It, FP.It) if axisymmetric else (FP.Iy, FP.Iz)
    inertia = inertia_tensor(FP.Ix, Iy, Iz)
    M_fp = sp.Matrix([Mx, My, Mz])
    res_fp = R * euler_residual(inertia, omega_b, omega_b_dot, R.T * M_fp)
    # Euler-angle rates in terms of the fixed-plane rates.
    psi_d = r / sp.cos(theta)
    phi_d = p + r * sp.tan(theta)
    second = {
        theta.diff(t, 2): q.diff(t),
        psi.diff(t, 2): psi_d.diff(t),
        phi.diff(t, 2): phi_d.diff(t),
    }
    first = {theta.diff(t): q, psi.diff(t): psi_d, phi.diff(t): phi_d}
    res = res_fp.subs(second).subs(first).subs(first)
    # Polynomial in sin/cos of φ and θ: reduce with sin² = 1 − cos² (fast, exact).
    w = fixed_plane_working_symbols()
    th, ph, s2 = w["theta_"], w["phi_"], w["s2_"]
    res = res.subs({phi: ph}).subs({theta: th})

    def reduce(e: sp.Expr) -> sp.Expr:
        e = e.subs({sp.tan(a): sp.sin(a) / sp.cos(a) for a in (th, ph)})
        num, den = sp.fraction(sp.together(sp.expand(e)))
        num = sp.expand(num)
        for a in (th, ph):
            num = sp.expand(sp.Poly(num, sp.sin(a)).as_expr().subs(sp.sin(a) ** 2, s2))
            sa = sp.sin(a)
            num = sp.expand(
                num.replace(
                    lambda x, sa=sa: x.is_Pow and x.base == sa,
                    lambda x, sa=sa, s2=s2: sa ** (x.exp % 2) * s2 ** (x.exp // 2),
                )
            )
            num = sp.expand(num.subs(s2, 1 - sp.cos(a) ** 2))
        return sp.expand(sp.cancel(num / den))

    res = res.applyfunc(reduce)
    return res.subs({th: theta, ph: phi})


@dataclass(frozen=True)
class TwoMomentEquations:
    """The two-moment equations ``d(θ, q, r)/dt = f`` (Brunk App. III, seed 003).

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(θ, q, r)``.
    rhs : sympy.Matrix
        Their time derivatives; ``p`` is a parameter (``ṗ = 0``: no roll moment).
    moments : sympy.Matrix
        ``(M_y, M_z) / I`` used (module docstring).
    sin_alpha : sympy.Expr
        ``sin α`` derived from the descent velocity in fixed-plane axes.
    """

    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    moments: sp.Matrix
    sin_alpha: sp.Expr


@derived("the fixed-plane two-moment equations (seed 003)")
def two_moment_equations(law: str = "magnus") -> TwoMomentEquations:
    """Derive the pitching and yawing moment equations in fixed-plane axes (seed 003 §V).

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law of the coefficients (:data:`ALPHA_LAWS`).

    Returns
    -------
    TwoMomentEquations
        State ``(θ, q, r)``, right-hand side and the aerodynamic model.
    """
    t = FP.t
    res = euler_fixed_plane(True)
    names = ("p", "q", "r", "theta", "M_x", "M_y", "M_z")
    fn = {n: sp.Function(n, real=True)(t) for n in names}
    dq, dr = SYM.qdot_fp, SYM.rdot_fp
    plain = {fn["p"]: FP.p, fn["q"]: FP.q, fn["r"]: FP.r, fn["theta"]: FP.theta}
    res = res.subs({fn["q"].diff(t): dq, fn["r"].diff(t): dr, fn["p"].diff(t): 0})
    # Descent velocity in fixed-plane axes and the exact angle of attack.
    v_fp = (_rz(SYM.psi) * _ry(FP.theta)).T * sp.Matrix([0, 0, FP.V])
    v_fp = sp.simplify(v_fp)
    sin_alpha = sp.sqrt(sp.simplify(v_fp[1] ** 2 + v_fp[2] ** 2)) / FP.V
    sin_alpha = sp.simplify(sin_alpha.subs(sp.cos(FP.theta), FP.c)).subs(FP.c, sp.cos(FP.theta))
    scaled = _law(law)

    def f(name: str) -> sp.Expr:
        return sin_alpha if name in scaled else sp.Integer(1)

    My = (
        FP.It
        * FP.K
        * (
            FP.CM * f("CM")
            + FP.CMq * f("CMq") * FP.L * FP.q
            + FP.CMpr * f("CMpr") * FP.L**2 * FP.p * FP.r
        )
    )
    Mz = (
        FP.It
        * FP.K
        * (-FP.CMp * f("CMp") * FP.L * FP.p + FP.Cnr * f("Cnr") * FP.L * FP.r + FP.CMzo * f("CMzo"))
    )
    res = res.subs({fn["M_x"]: 0, fn["M_y"]: My, fn["M_z"]: Mz}).subs(plain)
    sol = sp.solve([res[1], res[2]], [dq, dr], dict=True)[0]
    rhs = sp.Matrix([FP.q, sp.expand(sol[dq]), sp.expand(sol[dr])])
    return TwoMomentEquations(
        state=(FP.theta, FP.q, FP.r),
        rhs=rhs,
        moments=sp.Matrix([My, Mz]) / FP.It,
        sin_alpha=sin_alpha,
    )


def steady_state_residuals(
    p: sp.Expr | None = None, law: str = "magnus"
) -> tuple[sp.Expr, sp.Expr]:
    """Steady spin (``q = 0``, ``ṙ = q̇ = 0``) in ``s = sin θ``, ``c = cos θ``, ``ψ̇`` (seed 003).

    Parameters
    ----------
    p : sympy.Expr or None
        Roll rate law; ``None`` keeps the parameter ``FP.p`` (Magnus spins,
        Eqs. 1-2), ``-FP.psidot*FP.s`` is the body rolling with the azimuth.

    Returns
    -------
    tuple of sympy.Expr
        ``(pitch, yaw)`` residuals, each divided by ``c`` where it factors.
    """
    eq = two_moment_equations(law)
    sub = {FP.q: 0, FP.r: FP.psidot * FP.c}
    pitch = eq.rhs[1].subs(sub)
    yaw = eq.rhs[2].subs(sub)
    trig = {sp.tan(FP.theta): FP.s / FP.c, sp.sin(FP.theta): FP.s, sp.cos(FP.theta): FP.c}
    pitch = sp.expand(pitch.subs(trig))
    yaw = sp.expand(yaw.subs(trig))
    if p is not None:
        pitch = sp.expand(pitch.subs(FP.p, p))
        yaw = sp.expand(yaw.subs(FP.p, p))
    pitch = sp.expand(sp.cancel(pitch / FP.c))
    yaw = sp.expand(sp.cancel(yaw / FP.c))
    return pitch, yaw


@dataclass(frozen=True)
class SteadyState:
    """Closed-form steady autorotation (seed 003 Eqs. 1-5), derived.

    Attributes
    ----------
    psidot : sympy.Expr
        Azimuth (yaw) rate ``ψ̇_ss``.
    r : sympy.Expr
        Fixed-plane yaw rate ``r_ss = ψ̇_ss cos θ_ss`` (in ``FP.c``).
    sin_theta : sympy.Expr
        ``sin θ_ss`` (may contain ``FP.psidot`` / ``FP.c``, see each function).
    relation : sympy.Expr
        A further relation equal to zero on the steady state (e.g. the
        ``V``-independent flap relation of Eq. 4), or 0.
    """

    psidot: sp.Expr
    r: sp.Expr
    sin_theta: sp.Expr
    relation: sp.Expr = field(default_factory=lambda: sp.Integer(0))


@derived("the steady Magnus spin (seed 003)")
def steady_state_magnus(law: str = "magnus") -> SteadyState:
    """Magnus autorotation, ``C_Mzo = 0`` and constant ``p`` (seed 003 Eqs. 1-2), derived.

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    SteadyState
        ``ψ̇_ss`` (in ``p``), ``r_ss = ψ̇_ss cos θ_ss`` and ``sin θ_ss``.
    """
    pitch, yaw = steady_state_residuals(law=law)
    yaw = yaw.subs(FP.CMzo, 0)
    psidot = sp.solve(yaw, FP.psidot)[0]
    sin_theta = sp.solve(pitch.subs(FP.psidot, psidot), FP.s)[0]
    return SteadyState(
        psidot=sp.simplify(psidot), r=sp.simplify(psidot) * FP.c, sin_theta=sp.simplify(sin_theta)
    )


@derived("the steady flap spin (seed 003)")
def steady_state_flap(law: str = "magnus") -> SteadyState:
    """Flap (non-Magnus) autorotation: ``C_Mpπ/2 = 0``, ``p = −ψ̇ sin θ`` (seed 003 Eqs. 3-5).

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    SteadyState
        ``r_ss`` (Eq. 3), ``ψ̇_ss = r_ss / cos θ``, ``sin θ_ss`` in terms of
        ``ψ̇`` (Eq. 4, first form) and ``relation`` = the ``V``-independent
        form ``s − A c²`` of Eq. 4 (zero on the steady state).
    """
    pitch, yaw = steady_state_residuals(p=-FP.psidot * FP.s, law=law)
    yaw = yaw.subs(FP.CMp, 0)
    psidot = sp.solve(yaw, FP.psidot)[0]
    r_ss = sp.simplify(psidot * FP.c)
    sin_theta = sp.solve(pitch.subs(FP.CMp, 0), FP.s)
    sin_theta = next(e for e in sin_theta if e != 0)
    relation = sp.numer(sp.together(FP.s - sin_theta.subs(FP.psidot, psidot)))
    return SteadyState(
        psidot=sp.simplify(psidot),
        r=r_ss,
        sin_theta=sp.simplify(sin_theta),
        relation=sp.expand(relation),
    )


@derived("the aligned Magnus spin (seed 003)")
def steady_state_aligned(law: str = "magnus") -> SteadyState:
    """Magnus spin with ``p = −ψ̇ sin θ`` (total rotation about the vertical; seed 003 §V.A).

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    SteadyState
        ``sin θ_ss`` from the yaw equation (the printed ``C_Mpπ/2 sin θ = −C_nr``)
        and ``ψ̇_ss`` from the pitch equation (positive root).
    """
    pitch, yaw = steady_state_residuals(p=-FP.psidot * FP.s, law=law)
    yaw = yaw.subs(FP.CMzo, 0)
    sols = [e for e in sp.solve(sp.factor(yaw), FP.s)]
    sin_theta = sols[0]
    psidot2 = sp.solve(pitch.subs(FP.s, sin_theta), FP.psidot**2)
    if not psidot2:
        w2 = fixed_plane_working_symbols()["w2"]
        psidot2 = sp.solve(pitch.subs(FP.s, sin_theta).subs(FP.psidot, sp.sqrt(w2)), w2)
    psidot = sp.sqrt(sp.simplify(psidot2[0]))
    return SteadyState(psidot=psidot, r=psidot * FP.c, sin_theta=sp.simplify(sin_theta))


@derived("the linearised fixed-plane equations (seed 003)")
def linearised_matrix(law: str = "magnus") -> sp.Matrix:
    """Jacobian of the two-moment equations at a steady spin ``(θ_s, 0, r_s)`` (seed 003 §V.B).

    The linear model of :func:`symrv.symbolic.linearise.linearise` at ``q = 0``,
    simplified.

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    sympy.Matrix
        3×3 matrix in ``FP.theta`` (= θ_s), ``FP.r`` (= r_s) and the parameters,
        evaluated at ``q = 0``.
    """
    eq = two_moment_equations(law)
    return sp.simplify(linearise(eq.rhs, eq.state, point={FP.q: 0}).A)


@derived("the characteristic cubic (seed 003 App.)")
def characteristic_cubic(law: str = "magnus") -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """Coefficients ``(1, c1, c2, c3)`` of ``det(λ·1 − A)`` (seed 003 App. III cubic).

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    tuple of sympy.Expr
        Highest power first, in ``θ_s``, ``r_s`` and the parameters.
    """
    A = linearised_matrix(law)
    poly = sp.Poly(sp.expand((FP.lam * sp.eye(3) - A).det()), FP.lam)
    coeffs = poly.all_coeffs()
    return tuple(sp.cancel(sp.expand(c)) for c in coeffs)  # type: ignore[return-value]


@derived("the Magnus static condition (seed 003)")
def magnus_static_condition(law: str = "magnus") -> tuple[sp.Expr, sp.Expr]:
    """Static term ``c3`` at the Magnus steady state with ``C_Mπ/2 = 0`` (seed 003 Eq. 6).

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    tuple of sympy.Expr
        ``(c3 in θ_s and ψ̇, c3 in the coefficients and p)``; the second is
        ``−KL C_nr p² (C_Mpπ/2² − C_nr² J²)/C_nr²`` with ``J = I_x/I − KL² C_Mpr``
        (tests compare with Eq. 6).
    """
    if law != "magnus":
        raise ValueError(
            f"magnus_static_condition: law {law!r} has an implicit steady state "
            "(sin θ_ss depends on cos θ_ss); evaluate c3 numerically "
            "(symrv.autorotation.stability)"
        )
    ss = steady_state_magnus(law)
    c3 = characteristic_cubic(law)[3]
    sub = {FP.CM: 0, FP.CMzo: 0}
    c3 = c3.subs(sub)
    s = ss.sin_theta.subs(sub)
    c3_theta = c3.subs(FP.r, ss.psidot * sp.cos(FP.theta)).subs(
        FP.p, sp.solve(ss.psidot - FP.psidot, FP.p)[0]
    )
    sn, cs = sp.sin(FP.theta), sp.cos(FP.theta)
    c3_theta = sp.expand(sp.together(c3_theta.subs(sp.tan(FP.theta), sn / cs)))
    c3_theta = sp.factor(sp.expand(c3_theta.subs(cs**2, 1 - sn**2)))
    c3_coeff = c3.subs(sp.tan(FP.theta), FP.s / FP.c).subs(
        {sp.sin(FP.theta): FP.s, sp.cos(FP.theta): FP.c}
    )
    c3_coeff = c3_coeff.subs(FP.r, ss.psidot * FP.c).subs(FP.s, s)
    c3_coeff = sp.factor(sp.simplify(c3_coeff.subs(FP.c, sp.sqrt(1 - s**2))))
    return c3_theta, c3_coeff


@derived("the approximate cubic roots (seed 003)")
def approximate_roots(law: str = "magnus") -> tuple[sp.Expr, sp.Expr]:
    """First-order roots of the cubic for small ``θ_s``, ``KL``, ``I_x/I`` (seed 003 Eqs. 7-8).

    Bookkeeping: ``θ_s → εθ_s``, ``K → εK``, ``I_x → εI_x``; at ``ε = 0`` the
    cubic is ``λ(λ² + r_s²)``; each root is expanded to first order,
    ``λ = λ₀ − ε P_ε(λ₀)/P_λ(λ₀)``, and ``ε`` set to one.

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    tuple of sympy.Expr
        ``(λ₁, λ₂)`` with ``λ₃ = conj(λ₂)``: the yaw-rate root and the pitch
        oscillation root (``+i r_s`` branch).
    """
    coeffs = characteristic_cubic(law)
    e = FP.eps
    scale = {FP.theta: e * FP.theta, FP.K: e * FP.K, FP.Ix: e * FP.Ix}
    P = sum(c.subs(scale, simultaneous=True) * FP.lam ** (3 - k) for k, c in enumerate(coeffs))
    P = sp.expand(P)
    P0 = P.subs(e, 0)
    Pe = P.diff(e).subs(e, 0)
    Pl = P0.diff(FP.lam)
    out = []
    for lam0 in (sp.Integer(0), sp.I * FP.r):
        corr = sp.simplify(-(Pe / Pl).subs(FP.lam, lam0))
        out.append(sp.simplify(lam0 + corr))
    return out[0], out[1]


def descent_velocity_expr() -> tuple[sp.Expr, tuple[sp.Symbol, ...]]:
    """Equilibrium vertical descent at α = 90°: solve W = ½ρV² S_p C_DC for V (seed 003 BR-EQ-9).

    Returns
    -------
    tuple
        ``(V, (W, ρ, S_p, C_DC))``.
    """
    W, rho, Sp, C = SYM.W, SYM.rho, SYM.S_p, SYM.C_DC
    V = sp.solve(sp.Eq(W, rho * FP.V**2 * Sp * C / 2), FP.V)[0]
    return V, (W, rho, Sp, C)


def similarity_forms(law: str = "magnus") -> dict[str, sp.Expr]:
    """Steady states in similarity variables (seed 003 §V.A similarity parameters).

    Substitutes ``K = μ/L²``, ``p = p̂/L``, ``ψ̇ = ω̂/L`` (``μ = KL² = ρSd³/8I``,
    ``p̂ = pd/2V``, ``ω̂ = ψ̇d/2V``) into Eqs. 1-4; ``L`` cancels, so the
    nondimensional spin depends on ``μ``, ``I_x/I``, ``p̂`` and the
    coefficients only.

    Parameters
    ----------
    law : str, optional
        Angle-of-attack law (:data:`ALPHA_LAWS`).

    Returns
    -------
    dict
        ``magnus_yaw`` (ω̂), ``magnus_sin`` (sin θ), ``flap_yaw`` (r L) and
        ``flap_relation`` (Eq. 4, zero on the steady state).
    """
    mu, ph, wh = SYM.mu_fp, SYM.phat, SYM.omegahat
    sub = {FP.K: mu / FP.L**2, FP.p: ph / FP.L, FP.psidot: wh / FP.L}
    mag = steady_state_magnus(law)
    flap = steady_state_flap(law)
    return {
        "magnus_yaw": sp.simplify(mag.psidot.subs(sub) * FP.L),
        "magnus_sin": sp.simplify(mag.sin_theta.subs(sub)),
        "flap_yaw": sp.simplify(flap.r.subs(sub) * FP.L),
        "flap_relation": sp.simplify(flap.relation.subs(sub)),
    }


# ---------------------------------------------------------------------------
# Full large-angle 6-DOF equations (Brunk §IV / App. II, body axes, quaternion)
# ---------------------------------------------------------------------------
def sin_fit(alpha: sp.Expr, a3: sp.Expr, a5: sp.Expr) -> sp.Expr:
    """Power series ``α + a3 α³ + a5 α⁵`` fitting ``sin α`` (seed 003 Fig. 14, Table I).

    Parameters
    ----------
    alpha : sympy.Expr
        Total angle of attack.
    a3, a5 : sympy.Expr
        Coefficient ratios ``C_Nα³/C_Nα``, ``C_Nα⁵/C_Nα`` of the report's series.

    Returns
    -------
    sympy.Expr
        The series.
    """
    return alpha + a3 * alpha**3 + a5 * alpha**5


@dataclass(frozen=True)
class LargeAngleEquations:
    """Large-angle 6-DOF equations in body axes with quaternion attitude (seed 003 App. II).

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(x_E, y_E, z_E, e0, e1, e2, e3, u, v, w, p, q, r)``: Earth (Z down)
        position, body→Earth quaternion, body velocity and rates.
    rhs : sympy.Matrix
        Time derivatives.
    parameters : tuple of sympy.Symbol
        Parameter order (see :func:`large_angle_equations`).
    outputs : dict
        Named expressions: ``alpha`` (exact, atan2), ``theta`` (elevation),
        ``psi``, ``r_fp``, ``q_fp`` (fixed-plane rates), ``p_axial``,
        ``speed``, ``altitude`` (``−z_E``), ``qn`` (quaternion norm).
    """

    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    parameters: tuple[sp.Symbol, ...]
    outputs: dict[str, sp.Expr]


PARAMETER_NAMES = (
    "m",
    "It",
    "Ix",
    "d",
    "S",
    "rho",
    "g",
    "CN1",
    "CN3",
    "CN5",
    "Cx0",
    "Cx2",
    "CNp1",
    "CNp3",
    "CNp5",
    "a3",
    "a5",
    "CM",
    "CMp",
    "Cnr",
    "CMq",
    "CMpr",
    "CMzo",
    "k_q",
    "sCnr",
    "sCMq",
    "sCMpr",
    "sCMzo",
)


@derived("the large-angle 6-DOF equations (seed 003)")
def large_angle_equations() -> LargeAngleEquations:
    """Build the large-angle 6-DOF equations with power-series aerodynamics (seed 003 App. II).

    Forces: normal ``−Q S C_N(α) ê_z`` with ``C_N = CN1 α + CN3 α³ + CN5 α⁵``
    (Table I/II series), Magnus ``−Q S σ(α) C_Np(pd/2V) ê_y`` with
    ``C_Np = CNp1 s + CNp3 s³ + CNp5 s⁵``, axial ``Q S (C_x0 + C_x2 α²) x̂``
    (the Table's ``C_x`` convention), gravity.  Moments as in the module
    docstring with ``sin α`` replaced by the fit ``σ(α)`` and the fixed-plane
    rates replaced by the rates about the cross-flow axes ``ê_y, ê_z``
    (``ê_z`` along the cross-flow velocity, ``ê_y = ê_z × x̂``); in vertical
    descent these are the fixed-plane axes.  ``α = atan2(√(v²+w²), u)``.  The
    flags ``sCnr, sCMq, sCMpr, sCMzo`` (0 or 1) scale those coefficients by ``σ(α)``
    too (the ``"all"`` law of :data:`ALPHA_LAWS`).

    Returns
    -------
    LargeAngleEquations
        State, right-hand side, parameter order ``PARAMETER_NAMES`` and outputs.  The
        parameters are :func:`symrv.symbolic.symbols.compiled_parameter_symbols` (``CM``
        is ``FP.CM``; ``m`` is the real ``SYM.m_real``), the state the glossary's
        ``x_E`` … ``e3``, ``u, v, w`` and the body-axis ``p, q, r``.
    """
    par = compiled_parameter_symbols()
    sy = {n: par[n] for n in PARAMETER_NAMES}
    pos = sp.Matrix([SYM.x_E, SYM.y_E, SYM.z_E])
    e = sp.Matrix([SYM.e0, SYM.e1, SYM.e2, SYM.e3])
    vel = sp.Matrix([SYM.u, SYM.v, SYM.w])
    om = sp.Matrix([SYM.p, SYM.q, SYM.r])  # body axes
    u, v, w = vel
    p = om[0]
    C = rotation_matrix(e)
    V = sp.sqrt(u**2 + v**2 + w**2)
    Vc = sp.sqrt(v**2 + w**2)
    alpha = sp.atan2(Vc, u)
    ex = sp.Matrix([1, 0, 0])
    ez = sp.Matrix([0, v, w]) / Vc
    ey = sp.Matrix([0, w, -v]) / Vc
    Q = sy["rho"] * V**2 / 2
    S, d = sy["S"], sy["d"]
    L = d / (2 * V)
    sigma = sin_fit(alpha, sy["a3"], sy["a5"])
    CN = sy["CN1"] * alpha + sy["CN3"] * alpha**3 + sy["CN5"] * alpha**5
    spin = p * L
    CNp = sy["CNp1"] * spin + sy["CNp3"] * spin**3 + sy["CNp5"] * spin**5
    Cx = sy["Cx0"] + sy["Cx2"] * alpha**2
    g_b = C.T * sp.Matrix([0, 0, sy["g"]])
    force = Q * S * (Cx * ex - CN * ez - sigma * CNp * ey) + sy["m"] * g_b
    q_a = om.dot(ey)
    r_a = om.dot(ez)

    def law(flag: str) -> sp.Expr:  # 1, or the sin α fit when the flag is 1 (ALPHA_LAWS)
        return 1 + sy[flag] * (sigma - 1)

    moment = (
        Q
        * S
        * d
        * (
            (
                sy["CM"] * sigma
                + sy["CMq"] * law("sCMq") * L * q_a
                + sy["CMpr"] * law("sCMpr") * L**2 * p * r_a
            )
            * ey
            + (
                -sy["CMp"] * sigma * spin
                + sy["Cnr"] * law("sCnr") * L * r_a
                + sy["CMzo"] * law("sCMzo")
            )
            * ez
        )
    )
    inertia = inertia_tensor(sy["Ix"], sy["It"], sy["It"])
    om_dot = rotational_acceleration(inertia, om, moment)
    vel_dot = force / sy["m"] - om.cross(vel)
    e_dot = quaternion_rate(e, om, sy["k_q"])
    rhs = sp.Matrix([*(C * vel), *e_dot, *vel_dot, *om_dot])
    # Fixed-plane outputs: body axis, horizontal y, z in the vertical plane.
    xb = C[:, 0]
    theta = sp.asin(-xb[2])
    psi = sp.atan2(xb[1], xb[0])
    yh = sp.Matrix([-xb[1], xb[0], 0]) / sp.sqrt(xb[0] ** 2 + xb[1] ** 2)
    zh = xb.cross(yh)
    om_E = C * om
    outputs = {
        "alpha": alpha,
        "theta": theta,
        "psi": psi,
        "q_fp": om_E.dot(yh),
        "r_fp": om_E.dot(zh),
        "p_axial": om_E.dot(xb),
        "speed": V,
        "altitude": -pos[2],
        "qn": e.dot(e),
    }
    return LargeAngleEquations(
        state=(*pos, *e, *vel, *om),
        rhs=rhs,
        parameters=tuple(sy[n] for n in PARAMETER_NAMES),
        outputs=outputs,
    )
