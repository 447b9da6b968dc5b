"""Vehicle and point mass in a circular race (thesis Ch. IV, App. A), derived.

The model
---------
The vehicle is the rigid body of :mod:`symrv.symbolic.rigid_body` with the
aerodynamic loads of :mod:`symrv.symbolic.aero` (forces, and moments about
the vehicle c.g.; ``α = w/V``, ``β = v/V`` of the vehicle-c.g. air
velocity).  A point mass ``m_b`` (the "ball") is held on the body-fixed
circle (thesis Eqs. 4-1..4-4, App. A)::

    s = (x_b, ρ_b cos φ_b, ρ_b sin φ_b)        (ball relative to the vehicle c.g.)
    n = (0, cos φ_b, sin φ_b),  t = (0, −sin φ_b, cos φ_b)

The race pushes the ball along ``X`` and along ``n`` (constraint forces) and
along ``t`` with the viscous force ``−h_b φ̇_b`` (thesis Eq. 4-19).  With
``a_v = v̇ + ω × v`` the inertial acceleration of the vehicle c.g. (body
components) and ``F_b`` the race force on the ball:

* vehicle, Newton: ``m a_v = F − F_b``;
* ball, Newton (App. A-1): ``m_b a_b = F_b``, ``a_b = a_v + ω̇ × s + ω × (ω ×
  s) + s̈_rel + 2 ω × ṡ_rel``, ``ṡ_rel = ρ_b φ̇_b t``, ``s̈_rel = −ρ_b φ̇_b² n +
  ρ_b φ̈_b t``;
* vehicle, Euler about its c.g.: ``I ω̇ + ω × I ω = M − s × F_b``.

Here ``m`` is the vehicle mass (the thesis's ``m_v``) and ``I``, ``y_cg``,
``z_cg`` are the vehicle's own.  The unknowns ``v̇`` (3), ``ω̇`` (3),
``φ̈_b`` and the two constraint forces enter linearly.  The aerodynamic
damping moments depend on ``α̇``, ``β̇``, i.e. on ``v̇``, which depends on
``ω̇`` and ``φ̈_b``: this coupling is kept exactly (``α̇`` is the time
derivative of ``w/V`` along the solution, as in
:func:`symrv.symbolic.six_dof.body_dynamics`).

Solution (exact, no small-angle step)
-------------------------------------
Total linear momentum eliminates ``a_v``: ``m_t a_v = F − m_b (ω̇ × s + ρ_b
φ̈_b t + c)``, with ``m_t = m + m_b`` and ``c = ω × (ω × s) − ρ_b φ̇_b² n + 2
ρ_b φ̇_b ω × t``.  Hence ``F_b = (m_b/m_t) F + m_r (ω̇ × s + ρ_b φ̈_b t +
c)`` with the reduced mass ``m_r = m m_b/m_t`` (the thesis's ``m``, Eqs.
4-11..4-13).  Projecting on ``t`` removes the constraint forces::

    m_r (g · ω̇ + ρ_b φ̈_b) = −h_b φ̇_b − (m_b/m_t) F · t − m_r c · t,
    g = s × t = ρ_b e_x − x_b n.

Substituting ``ρ_b φ̈_b`` into Euler's equations leaves a 3×3 system whose
matrix is a rank-one update of the vehicle's inertia tensor,
``I + u tᵀ`` with ``u = m_r |s|² t − (m_b/m_t) W g`` (``W = ∂M/∂v̇``, the
``α̇``, ``β̇`` damping coupling); it is inverted with the Sherman–Morrison
formula.  No gravity (thesis App. B).

Reductions and the equivalent rigid body
----------------------------------------
A stationary ball makes vehicle + ball one rigid body:
:func:`fixed_ball_body` (c.g. shift ``(m_b/m_t) s``, inertia ``I + m_r (|s|²
E − s sᵀ)``, aerodynamic coefficients referred to the system c.g., X-9;
numeric form :func:`symrv.numeric.models.fixed_ball_vehicle`).  The thesis's
reduced equations (Eqs. 4-5..4-26) are derived from this model in
:mod:`symrv.symbolic.ball_reductions`.
"""

from __future__ import annotations

__all__ = [
    "EQUIVALENT_NAMES",
    "BallFrame",
    "FixedBallBody",
    "Invariants",
    "LinearSystem",
    "TwoBody",
    "ball_acceleration",
    "ball_frame",
    "ball_parameter_symbols",
    "fixed_ball_body",
    "mass_substitutions",
    "two_body_equations",
    "two_body_invariants",
    "two_body_system",
]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.aero import aero_loads
from symrv.symbolic.linearise import linearise
from symrv.symbolic.parameters import parameter_symbols
from symrv.symbolic.rigid_body import euler_residual, inertia_tensor, translation_residual
from symrv.symbolic.symbols import SYM

_EX = sp.Matrix([1, 0, 0])


# ---------------------------------------------------------------------------
# Kinematics of a point on a body-fixed circle (thesis Eqs. 4-4, App. A)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class BallFrame:
    """Position of the ball and its race frame in body axes (thesis Eq. 4-4, Fig. 4).

    Attributes
    ----------
    s : sympy.Matrix
        Ball position relative to the vehicle c.g., ``(x_b, ρ_b cos φ_b, ρ_b sin φ_b)``.
    n, t : sympy.Matrix
        Unit radial and tangential vectors of the race at the ball.
    g : sympy.Matrix
        ``s × t = ρ_b e_x − x_b n``: the lever of the tangential direction.
    v_rel, a_rel : sympy.Matrix
        Ball velocity and acceleration relative to the body,
        ``ρ_b φ̇_b t`` and ``−ρ_b φ̇_b² n + ρ_b φ̈_b t``.
    """

    s: sp.Matrix
    n: sp.Matrix
    t: sp.Matrix
    g: sp.Matrix
    v_rel: sp.Matrix
    a_rel: sp.Matrix


def ball_frame(phi: sp.Expr | None = None) -> BallFrame:
    """Return the ball position and race frame (thesis Eq. 4-4, App. A).

    Parameters
    ----------
    phi : sympy.Expr, optional
        Ball angle from +Y toward +Z (default: the glossary ``phi_b``).

    Returns
    -------
    BallFrame
        ``s``, ``n``, ``t``, ``g = s × t`` and the relative kinematics
        (``x_b``, ``ρ_b`` constant: the App. A constraints).

    Examples
    --------
    >>> from symrv.symbolic.two_body import ball_frame
    >>> ball_frame().s.T
    Matrix([[x_b, rho_b*cos(phi_b), rho_b*sin(phi_b)]])
    """
    S = SYM
    phi = S.phi_b if phi is None else phi
    c, sn = sp.cos(phi), sp.sin(phi)
    n = sp.Matrix([0, c, sn])
    t = sp.Matrix([0, -sn, c])
    s = S.x_b * _EX + S.rho_b * n
    g = S.rho_b * _EX - S.x_b * n
    v_rel = S.rho_b * S.phidot_b * t
    a_rel = -S.rho_b * S.phidot_b**2 * n + S.rho_b * S.phiddot_b * t
    return BallFrame(s=s, n=n, t=t, g=g, v_rel=v_rel, a_rel=a_rel)


def ball_acceleration(
    a_vehicle: sp.Matrix, omega: sp.Matrix, omega_dot: sp.Matrix, frame: BallFrame | None = None
) -> sp.Matrix:
    """Inertial acceleration of the ball in body axes (thesis App. A-1).

    ``a_b = a_0 + ω̇ × s + ω × (ω × s) + (a_b/0)_rel + 2 ω × (v_b/0)_rel``.

    Parameters
    ----------
    a_vehicle : sympy.Matrix
        Inertial acceleration of the vehicle c.g. (point 0), body components.
    omega, omega_dot : sympy.Matrix
        Angular velocity and its body-frame derivative.
    frame : BallFrame, optional
        Ball kinematics (default :func:`ball_frame`).

    Returns
    -------
    sympy.Matrix
        The ball's inertial acceleration, body components.
    """
    f = ball_frame() if frame is None else frame
    return (
        a_vehicle
        + omega_dot.cross(f.s)
        + omega.cross(omega.cross(f.s))
        + f.a_rel
        + 2 * omega.cross(f.v_rel)
    )


def ball_parameter_symbols() -> tuple[sp.Symbol, ...]:
    """Return the ball's parameter symbols ``(m_b, x_b, rho_b, h_b)`` (thesis Table I/II).

    Returns
    -------
    tuple of sympy.Symbol
        Ball mass, race station, race radius, race damping.
    """
    S = SYM
    return (S.m_b, S.x_b, S.rho_b, S.h_b)


def _state() -> tuple[sp.Symbol, ...]:
    S = SYM
    return (S.u, S.v, S.w, S.p, S.q, S.r, S.phi_b, S.phidot_b)


def _vehicle_inertia() -> sp.Matrix:
    S = SYM
    return inertia_tensor(S.Ix, S.Iy, S.Iz, S.Jxy, S.Jxz, S.Jyz)


def _incidence_rates(vel: sp.Matrix, vel_dot: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """``α̇``, ``β̇`` of ``α = w/V``, ``β = v/V`` (as in ``six_dof.body_dynamics``)."""
    u, v, w = vel
    V = sp.sqrt(u**2 + v**2 + w**2)
    Vdot = (vel.T * vel_dot)[0] / V
    alphadot = (vel_dot[2] * V - w * Vdot) / V**2
    betadot = (vel_dot[1] * V - v * Vdot) / V**2
    return alphadot, betadot


# ---------------------------------------------------------------------------
# The linear system of the accelerations and constraint forces
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class LinearSystem:
    """Newton (vehicle, ball) and Euler (vehicle) as residuals in the unknowns.

    Attributes
    ----------
    unknowns : tuple of sympy.Symbol
        ``(udot, vdot, wdot, pdot, qdot, rdot, phiddot_b, Fb_x, Fb_n)``; for a
        locked ball ``phiddot_b`` is replaced by the tangential force ``Fb_t``.
    residual : sympy.Matrix
        Nine residuals (vehicle Newton, ball Newton, vehicle Euler), zero on
        a solution; affine in the unknowns.
    ball_force : sympy.Matrix
        Race force on the ball, body axes, in the unknowns.
    locked : bool
        Whether the ball is held fixed in the race (``φ̇_b = φ̈_b = 0``).
    matrix, offset : sympy.Matrix
        The residual's linear model in the unknowns
        (:func:`symrv.symbolic.linearise.linearise` at zero unknowns), exact
        because the residual is affine in them: ``residual = matrix ·
        unknowns + offset``, so the solution is ``−matrix⁻¹ offset``.
    """

    unknowns: tuple[sp.Symbol, ...]
    residual: sp.Matrix
    ball_force: sp.Matrix
    locked: bool
    matrix: sp.Matrix
    offset: sp.Matrix


def two_body_system(locked: bool = False) -> LinearSystem:
    """Build the two-body equations as residuals (thesis Eqs. 4-1..4-4, A-1, A-5, A-6).

    The definition of the model: vehicle Newton ``m a_v = F − F_b``, ball
    Newton ``m_b a_b = F_b`` (App. A-1, A-5, A-6) and vehicle Euler about
    its c.g. ``I ω̇ + ω × I ω = M − s × F_b`` (Eq. 4-4), with ``F_b = F_b^x
    e_x + F_b^n n + F_b^t t`` and the viscous race ``F_b^t = −h_b φ̇_b``
    (Eq. 4-19).  The aerodynamic damping moments use the ``α̇``, ``β̇`` of the
    unknown ``v̇``.

    Parameters
    ----------
    locked : bool, optional
        Hold the ball fixed in the race: ``φ̇_b = φ̈_b = 0`` and ``F_b^t`` is
        an unknown constraint force (the "stationary mass" of Eqs.
        4-15..4-18).

    Returns
    -------
    LinearSystem
        Unknowns, residuals and their (exact) linear form.

    Examples
    --------
    >>> from symrv.symbolic.two_body import two_body_system
    >>> system = two_body_system(locked=True)
    >>> system.unknowns[6], system.matrix.shape
    (Fb_t, (9, 9))
    """
    S = SYM
    vel = sp.Matrix([S.u, S.v, S.w])
    omega = sp.Matrix([S.p, S.q, S.r])
    vel_dot = sp.Matrix([S.udot, S.vdot, S.wdot])
    omega_dot = sp.Matrix([S.pdot, S.qdot, S.rdot])
    u, v, w = vel
    V = sp.sqrt(u**2 + v**2 + w**2)
    alphadot, betadot = _incidence_rates(vel, vel_dot)
    loads = aero_loads(w / V, v / V, S.p, S.q, S.r, alphadot, betadot, V, tagged=False)

    f = ball_frame()
    if locked:
        f = BallFrame(s=f.s, n=f.n, t=f.t, g=f.g, v_rel=sp.zeros(3, 1), a_rel=sp.zeros(3, 1))
        tangential = S.Fb_t
        unknowns = (S.udot, S.vdot, S.wdot, S.pdot, S.qdot, S.rdot, S.Fb_t, S.Fb_x, S.Fb_n)
    else:
        tangential = -S.h_b * S.phidot_b
        unknowns = (S.udot, S.vdot, S.wdot, S.pdot, S.qdot, S.rdot, S.phiddot_b, S.Fb_x, S.Fb_n)
    F_b = S.Fb_x * _EX + S.Fb_n * f.n + tangential * f.t

    a_v = vel_dot + omega.cross(vel)
    a_b = ball_acceleration(a_v, omega, omega_dot, f)
    newton_vehicle = translation_residual(S.m, vel, vel_dot, omega, loads.force - F_b)
    newton_ball = S.m_b * a_b - F_b
    euler = euler_residual(_vehicle_inertia(), omega, omega_dot, loads.moment - f.s.cross(F_b))
    residual = sp.Matrix([*newton_vehicle, *newton_ball, *euler])
    linear = linearise(residual, unknowns, point=dict.fromkeys(unknowns, 0))
    return LinearSystem(
        unknowns=unknowns,
        residual=residual,
        ball_force=F_b,
        locked=locked,
        matrix=linear.A,
        offset=linear.f0,
    )


# ---------------------------------------------------------------------------
# The explicit right-hand side
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class TwoBody:
    """Explicit equations of the vehicle with a ball in a race (thesis Ch. IV, App. A).

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(u, v, w, p, q, r, phi_b, phidot_b)``: air-relative velocity of the
        vehicle c.g. and inertial rates in body axes, ball angle from +Y
        toward +Z and its rate relative to the body.
    rhs : sympy.Matrix
        Time derivatives of the state, exact (no small-angle step).
    parameters : tuple of sympy.Symbol
        :func:`symrv.symbolic.parameters.parameter_symbols` (the vehicle alone:
        ``m`` its mass, ``Ix`` … ``Jyz`` about its own c.g., ``y_cg``,
        ``z_cg`` of its c.g.) followed by ``(m_b, x_b, rho_b, h_b)``.
    ball_position : sympy.Matrix
        ``(x_b, rho_b cos phi_b, rho_b sin phi_b)`` relative to the vehicle
        c.g., body axes.
    ball_force : sympy.Matrix
        Race force on the ball along the solution, body axes (its
        ``t``-component is ``−h_b φ̇_b``).
    system_cg : sympy.Matrix
        Position of the c.g. of vehicle and ball relative to the vehicle
        c.g., ``(m_b/m_t) s``.
    """

    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    parameters: tuple[sp.Symbol, ...]
    ball_position: sp.Matrix
    ball_force: sp.Matrix
    system_cg: sp.Matrix


@derived("the vehicle + ball equations (thesis Ch. IV)")
def two_body_equations() -> TwoBody:
    """Derive the explicit right-hand side of vehicle + ball (thesis Ch. IV, App. A).

    Solves the linear system of :func:`two_body_system` exactly (module
    docstring): linear momentum of the system, the tangential projection of
    the ball's equation, and Euler's equations with the rank-one inertia
    update inverted by Sherman–Morrison.  For ``m_b = 0`` (and ``h_b = 0``)
    the first six rows are :func:`symrv.symbolic.six_dof.six_dof`'s and the
    last is the kinematic tangential acceleration of a massless bead; with
    race damping the ball needs ``m_b > 0`` (``φ̈_b`` carries ``h_b/m_r``).

    Returns
    -------
    TwoBody
        State, right-hand side, parameter order, ball position.

    Examples
    --------
    >>> from symrv.symbolic.two_body import two_body_equations
    >>> two_body_equations().state
    (u, v, w, p, q, r, phi_b, phidot_b)
    """
    S = SYM
    vel = sp.Matrix([S.u, S.v, S.w])
    omega = sp.Matrix([S.p, S.q, S.r])
    u_, v_, w_ = vel
    V = sp.sqrt(u_**2 + v_**2 + w_**2)
    alpha, beta = w_ / V, v_ / V
    f = ball_frame()
    s_, n, t, g = f.s, f.n, f.t, f.g
    m_v, m_b, rho_b = S.m, S.m_b, S.rho_b
    m_t = m_v + m_b
    k = m_b / m_t  # ball share of the mass: system c.g. at k s
    m_r = m_v * m_b / m_t  # reduced mass (thesis m)

    # Aerodynamic force (independent of the rates) and the velocity-dependent
    # part of the ball's acceleration relative to the vehicle c.g.
    F = aero_loads(alpha, beta, S.p, S.q, S.r, 0, 0, V, tagged=False).force
    c = (
        omega.cross(omega.cross(s_))
        - rho_b * S.phidot_b**2 * n
        + 2 * rho_b * S.phidot_b * omega.cross(t)
    )
    # v̇ = v̇0 − k (ω̇ × s + ψ t), ψ = ρ_b φ̈_b (linear momentum of the system)
    vel_dot0 = F / m_t - k * c - omega.cross(vel)

    # Moments: M = M1 + W (v̇ − v̇0), exact because M is affine in α̇, β̇.
    ad, bd = sp.Dummy("alphadot"), sp.Dummy("betadot")
    M_sym = aero_loads(alpha, beta, S.p, S.q, S.r, ad, bd, V, tagged=False).moment
    ad0, bd0 = _incidence_rates(vel, vel_dot0)
    M1 = M_sym.xreplace({ad: ad0, bd: bd0})
    Da, Db = M_sym.diff(ad), M_sym.diff(bd)
    zdot = sp.Matrix([sp.Dummy(f"vdot{i}") for i in range(3)])
    ad_z, bd_z = _incidence_rates(vel, zdot)
    ea = sp.Matrix([[ad_z.diff(z) for z in zdot]])  # ∂α̇/∂v̇ (α̇ is linear in v̇)
    eb = sp.Matrix([[bd_z.diff(z) for z in zdot]])
    W = Da * ea + Db * eb

    inertia = _vehicle_inertia()
    b_omega = M1 - omega.cross(inertia * omega) - k * s_.cross(F) - m_r * s_.cross(c)
    Ft = (F.T * t)[0]
    ct = (c.T * t)[0]
    b_t = -S.h_b * S.phidot_b - k * Ft - m_r * ct
    u_vec = m_r * (s_.T * s_)[0] * t - k * (W * g)
    rhs_e = b_omega - (g + W * t / m_v) * b_t

    adj, det = inertia.adjugate(), inertia.det()
    y = adj * rhs_e / det
    z = adj * u_vec / det
    omega_dot = y - z * ((t.T * y)[0] / (1 + (t.T * z)[0]))
    # ψ = b_t/m_r − g·ω̇, written without 1/m_r factors that vanish with m_b
    psi = -S.h_b * S.phidot_b * (1 / m_b + 1 / m_v) - Ft / m_v - ct - (g.T * omega_dot)[0]
    vel_dot = vel_dot0 - k * (omega_dot.cross(s_) + psi * t)
    phiddot = psi / rho_b
    ball_force = k * F + m_r * (omega_dot.cross(s_) + psi * t + c)

    rhs = sp.Matrix([*vel_dot, *omega_dot, S.phidot_b, phiddot])
    return TwoBody(
        state=_state(),
        rhs=rhs,
        parameters=(*parameter_symbols(), *ball_parameter_symbols()),
        ball_position=s_,
        ball_force=ball_force,
        system_cg=k * s_,
    )


# ---------------------------------------------------------------------------
# Momenta and energy (conservation checks, simulator diagnostics)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Invariants:
    """Momenta and kinetic energy of vehicle + ball (thesis Eqs. 4-1, 4-2).

    Attributes
    ----------
    linear_momentum : sympy.Matrix
        ``m v + m_b (v + ω × s + ρ_b φ̇_b t)``, body components.
    angular_momentum : sympy.Matrix
        About the system c.g.: ``I ω + m_r s × (ω × s + ρ_b φ̇_b t)``.
    kinetic_energy : sympy.Expr
        ``½ m |v|² + ½ ωᵀ I ω + ½ m_b |v + ω × s + ρ_b φ̇_b t|²``.
    dissipation : sympy.Expr
        Power of the race friction, ``ρ_b h_b φ̇_b²`` (``dT/dt = P_aero −
        dissipation``).
    """

    linear_momentum: sp.Matrix
    angular_momentum: sp.Matrix
    kinetic_energy: sp.Expr
    dissipation: sp.Expr


def two_body_invariants() -> Invariants:
    """Return the momenta and kinetic energy of the two-body system (thesis Eq. 4-1).

    Without aerodynamic loads the linear momentum and the angular momentum
    about the system c.g. are conserved (their inertial derivatives, body
    derivative plus ``ω ×``, vanish), and the kinetic energy falls at the
    rate ``ρ_b h_b φ̇_b²``.

    Returns
    -------
    Invariants
        Expressions in the state of :func:`two_body_equations`.

    Examples
    --------
    >>> from symrv.symbolic.two_body import two_body_invariants
    >>> two_body_invariants().dissipation
    h_b*phidot_b**2*rho_b
    """
    S = SYM
    vel = sp.Matrix([S.u, S.v, S.w])
    omega = sp.Matrix([S.p, S.q, S.r])
    f = ball_frame()
    m_v, m_b = S.m, S.m_b
    m_r = m_v * m_b / (m_v + m_b)
    rel = omega.cross(f.s) + f.v_rel  # ball velocity relative to the vehicle c.g.
    v_ball = vel + rel
    inertia = _vehicle_inertia()
    P = m_v * vel + m_b * v_ball
    H = inertia * omega + m_r * f.s.cross(rel)
    T = (m_v * (vel.T * vel)[0] + (omega.T * inertia * omega)[0] + m_b * (v_ball.T * v_ball)[0]) / 2
    return Invariants(
        linear_momentum=P,
        angular_momentum=H,
        kinetic_energy=T,
        dissipation=S.rho_b * S.h_b * S.phidot_b**2,
    )


def mass_substitutions() -> dict[sp.Symbol, sp.Expr]:
    """Return the definitions of the total and reduced masses (thesis Eq. 4-3).

    ``m_t = m + m_b`` and ``m_r = m m_b/m_t`` (the thesis's ``m``; ``m`` is
    the vehicle mass, the thesis's ``m_v``).  The derived forms of this
    module are written in ``m_r`` where the thesis writes its ``m``.

    Returns
    -------
    dict
        ``{m_t: m + m_b, m_r: m m_b/(m + m_b)}``.

    Examples
    --------
    >>> from symrv.symbolic.two_body import mass_substitutions
    >>> mass_substitutions()
    {m_t: m + m_b, m_r: m*m_b/(m + m_b)}
    """
    S = SYM
    return {S.m_t: S.m + S.m_b, S.m_r: S.m * S.m_b / (S.m + S.m_b)}


# ---------------------------------------------------------------------------
# A stationary ball is one rigid body (thesis Eqs. 4-16, 4-17; docs/equations.md X-9)
# ---------------------------------------------------------------------------
#: Fields of the equivalent rigid vehicle of a fixed ball (:func:`fixed_ball_body`).
EQUIVALENT_NAMES = ("m Ix Iy Iz Jxy Jxz Jyz y_cg z_cg Cm_alpha Cn_beta Cm0 Cn0").split()


@dataclass(frozen=True)
class FixedBallBody:
    """The rigid body equivalent to vehicle + stationary ball (thesis Ch. IV, X-9).

    Attributes
    ----------
    cg : sympy.Matrix
        System c.g. relative to the vehicle c.g., ``(m_b/m_t) s``.
    inertia : sympy.Matrix
        Inertia tensor about the system c.g., ``∂H/∂ω`` of the system's
        angular momentum at ``φ̇_b = 0``: ``I + m_r (|s|² E − s sᵀ)``.
    parameters : dict
        Glossary symbol → expression: the vehicle parameters (``m, Ix … Jyz,
        y_cg, z_cg``) and aerodynamic coefficients (``Cm_alpha, Cn_beta,
        Cm0, Cn0``) of a single rigid body with the same equations of motion
        (moments about the system c.g.).  The ``m_r ρ_b²`` lateral-inertia
        terms carry the tag ``tau``.
    """

    cg: sp.Matrix
    inertia: sp.Matrix
    parameters: dict[sp.Symbol, sp.Expr]


@derived("the fixed-ball equivalent body")
def fixed_ball_body() -> FixedBallBody:
    """Derive the rigid body equivalent to a stationary ball (thesis Eqs. 4-16/4-17, X-9).

    * mass ``m_t`` and c.g. ``(m_b/m_t) s`` (the system c.g.);
    * inertia about the system c.g. from the angular momentum of
      :func:`two_body_invariants` at ``φ̇_b = 0``, ``I_c = ∂H/∂ω`` (products
      of inertia ``J = −`` off-diagonal terms);
    * the aerodynamic moment about the system c.g., ``M_0 − r_c × F``,
      matched coefficient by coefficient with the model's
      :func:`symrv.symbolic.aero.aero_loads`: this gives the c.g. offset
      from the geometric axis (``y_cg + (m_b/m_t) ρ_b cos φ_b``, i.e. the
      thesis's ``δY = Y_M − m_b ρ cos φ/m_t``) and the transfer of the
      lateral force by the axial shift ``(m_b/m_t) x_b`` (``C_mα`` changed by
      ``(m_b/m_t) x_b C_Zα/d``, the thesis's "−x C_Nθ m_b/m_t").

    The locked-ball equations of :func:`two_body_system` are those of this
    body with the aerodynamic incidence of the vehicle c.g. (verified in the
    tests); the reductions of this module take the incidence at the system
    c.g., as the thesis does.  The two differ by ``−(m_b/m_t) ω × s/V``, an
    ``O((m_b/m_t) ρ_b p/V)`` trim shift and ``O((m_b/m_t) x_b/V)`` rate terms.

    Returns
    -------
    FixedBallBody
        c.g., inertia and the parameter map.

    Examples
    --------
    >>> from symrv.symbolic.two_body import fixed_ball_body
    >>> fixed_ball_body().cg.T
    Matrix([[m_b*x_b/(m + m_b), m_b*rho_b*cos(phi_b)/(m + m_b), m_b*rho_b*sin(phi_b)/(m + m_b)]])
    """
    S = SYM
    f = ball_frame()
    m_t = S.m + S.m_b
    k = S.m_b / m_t
    r_c = k * f.s
    omega = sp.Matrix([S.p, S.q, S.r])
    H = two_body_invariants().angular_momentum.xreplace({S.phidot_b: 0})
    inertia = H.jacobian(omega).applyfunc(lambda e: sp.expand(sp.trigsimp(sp.expand(e))))

    # coefficient matching of the transferred aerodynamic moment
    alpha, beta, ad, bd = sp.symbols("alpha_ beta_ ad_ bd_", real=True)
    loads = aero_loads(alpha, beta, S.p, S.q, S.r, ad, bd, S.V, tagged=False)
    target = loads.moment - r_c.cross(loads.force)
    unknown_names = ("y_cg", "z_cg", "Cm_alpha", "Cn_beta", "Cm0", "Cn0")
    unknowns = {S[n]: sp.Dummy(n) for n in unknown_names}
    trial = loads.moment.xreplace(unknowns)
    eqs = []
    gens = (alpha, beta, S.p, S.q, S.r, ad, bd)
    for row in target - trial:
        eqs.extend(sp.Poly(sp.expand(row), *gens).coeffs())
    sol = sp.solve(eqs, list(unknowns.values()), dict=True)
    if len(sol) != 1:
        raise RuntimeError("the transferred aerodynamic moment is not of the model's form")
    params: dict[sp.Symbol, sp.Expr] = {
        sym: sym + sp.factor(sp.expand(sol[0][d] - sym)) for sym, d in unknowns.items()
    }

    tau = S.tau
    m_r = S.m_r
    rho2 = S.rho_b**2
    c, sn = sp.cos(S.phi_b), sp.sin(S.phi_b)
    lateral = {  # the m_r ρ_b² parts of the combined inertia, tagged
        S.Ix: S.Ix + tau * m_r * rho2,
        S.Iy: S.Iy + m_r * S.x_b**2 + tau * m_r * rho2 * sn**2,
        S.Iz: S.Iz + m_r * S.x_b**2 + tau * m_r * rho2 * c**2,
        S.Jxy: S.Jxy + m_r * S.x_b * S.rho_b * c,
        S.Jxz: S.Jxz + m_r * S.x_b * S.rho_b * sn,
        S.Jyz: S.Jyz + tau * m_r * rho2 * sn * c,
    }
    reduced = {S.m_r: S.m * S.m_b / m_t}
    tensor = inertia_tensor(*(lateral[x] for x in (S.Ix, S.Iy, S.Iz, S.Jxy, S.Jxz, S.Jyz)))
    check = (tensor.xreplace({tau: 1}).xreplace(reduced) - inertia).applyfunc(
        lambda e: sp.simplify(e)
    )
    if check != sp.zeros(3, 3):
        raise RuntimeError("combined inertia is not the parallel-axis form")
    params.update(lateral)
    params[S.m] = m_t
    return FixedBallBody(cg=r_c, inertia=inertia, parameters=params)
