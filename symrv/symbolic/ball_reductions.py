"""The thesis's reduced equations of vehicle + ball (thesis Ch. IV), derived.

Every form here is derived from the exact two-body model of
:mod:`symrv.symbolic.two_body` (vehicle Newton and Euler with the race force,
ball Newton, App. A) and, for the angle of attack, from the reductions of
:mod:`symrv.symbolic.reduce`; nothing is typed in.  The thesis's vehicle is
axisymmetric with principal axes (``I_Y = I_Z = I``, thesis Eq. 4-1); the
forms are written in the reduced mass ``m_r = m m_b/m_t`` where the thesis
writes its ``m`` (:func:`symrv.symbolic.two_body.mass_substitutions`).

The reduced equations
---------------------
* :func:`moment_equations` — Eqs. 4-5..4-10 (Euler about the vehicle c.g.
  with the race force, body and race axes);
* :func:`ball_force` — Eqs. 4-11..4-13 (race force per reduced mass);
* :func:`ball_forcing` — ``G_Pb`` of Eq. 4-15, through the derived ``G_P``
  of :func:`symrv.symbolic.reduce.principal_axis_equation`;
* :func:`stationary_ball_trim` — Eqs. 4-16/4-17 with ``α_c``, ``β_c``
  (the reduction of :mod:`symrv.symbolic.reduce` applied to the rigid body
  equivalent to a stationary ball, :func:`symrv.symbolic.two_body.fixed_ball_body`,
  X-9);
* :func:`stationary_ball_roll` — Eq. 4-18; :func:`race_roll_torque` —
  Eqs. 4-19/4-20;
* :func:`tangential_equation` — Eq. 4-21 (App. A-8);
  :func:`near_steady_ball_equation` — Eqs. 4-22/4-23, ``K``, ``R_M``;
* :func:`ball_trim_form` — ``θ = θ_T + H (C − iD) e^{iφ_b}`` of Eqs.
  4-25/4-26 in ``λ``, ``μ``.

Where the derivation differs from the printed thesis (each pinned by a test
in ``tests/reference/test_two_body.py``): the tangential terms of Eqs.
4-6/4-7 have the sign ``−x F_b^t`` (4-9 as printed is right); the c.g.
shift in Eqs. 4-16 and ``H`` (4-25) is ``m_b ρ/m_t`` (the text's), not
``m ρ/m_t`` with the reduced mass; Eq. 4-16's ``A``, ``B`` are the
geometric-axis ones (no ``+β_J``, ``+α_J``); ``α_c`` needs the factor
``B``; Eq. 4-21 has ``h/m_r`` and ``F/m`` (vehicle mass) where the thesis
has ``h/m_b`` and ``F/m_t``, so ``K = x_b p² − C_Nθ Q S/m``; the roll term
of ``R_M`` (4-23) has ``−C_yo``, ``−C_zo`` (Eqs. 2-10, 3-2) and the
damping ``h_b (1/m_r + ρ_b²/I_x)`` once 4-20 is substituted.
"""

from __future__ import annotations

__all__ = [
    "BallEquation",
    "BallForce",
    "BallForcing",
    "BallTrimForm",
    "MomentEquations",
    "QuasiSteadyBallSystem",
    "StationaryBallRoll",
    "StationaryBallTrim",
    "ball_force",
    "ball_forcing",
    "ball_trim_form",
    "moment_equations",
    "near_steady_ball_equation",
    "quasi_steady_ball_system",
    "race_roll_torque",
    "stationary_ball_roll",
    "stationary_ball_trim",
    "tangential_equation",
]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.aero import aero_loads, symmetric_substitutions
from symrv.symbolic.linearise import linearise, taylor_coefficients, taylor_polynomial
from symrv.symbolic.reduce import (
    kinematic_relations,
    linearised_pitch_yaw,
    principal_axis_equation,
    truncate,
)
from symrv.symbolic.rigid_body import euler_residual, inertia_tensor
from symrv.symbolic.symbols import SYM, ratio_symbols
from symrv.symbolic.two_body import (
    BallFrame,
    ball_acceleration,
    ball_frame,
    fixed_ball_body,
    mass_substitutions,
)

_EX = sp.Matrix([1, 0, 0])


def _rates() -> tuple[sp.Matrix, sp.Matrix]:
    S = SYM
    return sp.Matrix([S.p, S.q, S.r]), sp.Matrix([S.pdot, S.qdot, S.rdot])


def _principal_symmetric_inertia() -> sp.Matrix:
    """The thesis's vehicle: principal axes, ``I_Y = I_Z = I`` (thesis Eq. 4-1)."""
    S = SYM
    return inertia_tensor(S.Ix, S.It, S.It)


def _race_force(frame: BallFrame) -> sp.Matrix:
    S = SYM
    return S.Fb_x * _EX + S.Fb_n * frame.n + S.Fb_t * frame.t


def _in_reduced_mass(expr: sp.Expr) -> sp.Expr:
    """Write ``expr`` in ``m`` and ``m_r`` (``m_b = m m_r/(m − m_r)``), expanded."""
    S = SYM
    e = sp.sympify(expr).subs(S.m_b, S.m * S.m_r / (S.m - S.m_r))
    return sp.expand(sp.cancel(sp.together(e)))


def _trig_tidy(expr: sp.Expr, over: tuple[sp.Symbol, ...]) -> sp.Expr:
    """Collect in ``over`` and simplify each coefficient's trigonometry (sin² + cos² = 1)."""
    e = sp.collect(sp.expand(expr), list(over), evaluate=False)
    return sp.expand(sum(sp.trigsimp(c) * (1 if k == 1 else k) for k, c in e.items()))


def _ratio_lam_mu() -> tuple[sp.Symbol, sp.Symbol]:
    r = ratio_symbols()
    return r["lam"], r["mu"]


# ---------------------------------------------------------------------------
# Moment equations about the vehicle c.g. (thesis Eqs. 4-5..4-10)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class MomentEquations:
    """Euler's equations of the vehicle with the race force (thesis Eqs. 4-4..4-10).

    Attributes
    ----------
    body : sympy.Matrix
        ``(M_0^x, M_0^y, M_0^z)``: the external moment about the vehicle c.g.
        that Euler's equations require, ``I ω̇ + ω × I ω + s × F_b`` (Eqs.
        4-5..4-7), with ``F_b = F_b^x e_x + F_b^n n + F_b^t t``.
    ball_frame : sympy.Matrix
        ``(M_0^x, M^n, M^t)``: the same along ``e_x``, ``n``, ``t`` (Eqs.
        4-8..4-10).
    """

    body: sp.Matrix
    ball_frame: sp.Matrix


@derived("the two-body moment equations (thesis Eqs. 4-4..4-9)")
def moment_equations() -> MomentEquations:
    """Derive the moment equations about the vehicle c.g. (thesis Eqs. 4-4..4-10).

    Euler's equation of :func:`~symrv.symbolic.two_body.two_body_system` with
    the race force in its components ``F_b^x``, ``F_b^n``, ``F_b^t`` and the
    thesis's vehicle (principal axes, ``I_Y = I_Z = I``), solved for the
    external moment ``M_0 = (M_X, M_Y, M_Z)``, then projected on the race
    frame.

    Returns
    -------
    MomentEquations
        Body-axis and ball-frame components.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import moment_equations
    >>> moment_equations().body[0]
    Fb_t*rho_b + Ix*pdot
    """
    S = SYM
    f = ball_frame()
    omega, omega_dot = _rates()
    M = sp.Matrix([S.M_X, S.M_Y, S.M_Z])
    res = euler_residual(
        _principal_symmetric_inertia(), omega, omega_dot, M - f.s.cross(_race_force(f))
    )
    sol = sp.solve(list(res), list(M), dict=True)[0]
    F_syms = (S.Fb_x, S.Fb_n, S.Fb_t)
    body = sp.Matrix([_trig_tidy(sol[x], F_syms) for x in M])
    frame = sp.Matrix(
        [body[0], _trig_tidy((body.T * f.n)[0], F_syms), _trig_tidy((body.T * f.t)[0], F_syms)]
    )
    return MomentEquations(body=body, ball_frame=frame)


# ---------------------------------------------------------------------------
# The race force on the ball (thesis Eqs. 4-11..4-13, App. A-2..A-4)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class BallForce:
    """Race force on the ball for given rates and accelerations (thesis Eqs. 4-11..4-13).

    Attributes
    ----------
    force : sympy.Matrix
        ``F_b`` in body axes, in the external force ``(F_X, F_Y, F_Z)``, the
        rates, ``ṗ, q̇, ṙ`` and ``φ̈_b``; masses ``m`` and ``m_r``
        (:func:`~symrv.symbolic.two_body.mass_substitutions`).
    per_reduced_mass : sympy.Matrix
        ``(F_b^x, F_b^n, F_b^t)/m_r`` with ``m_r = m m_b/m_t``.
    """

    force: sp.Matrix
    per_reduced_mass: sp.Matrix


@derived("the race force on the ball (thesis Eqs. 4-11..4-13)")
def ball_force(locked: bool = False) -> BallForce:
    """Derive the race force on the ball (thesis Eqs. 4-11..4-13, App. A-2..A-5).

    Vehicle Newton ``m a_v = F − F_b`` and ball Newton ``m_b a_b = F_b``
    (App. A-1) solved for ``F_b`` at given ``ω̇`` and ``φ̈_b``:
    ``F_b = (m_b/m_t) F + m_r (ω̇ × s + ω × (ω × s) + s̈_rel + 2 ω × ṡ_rel)``.

    Parameters
    ----------
    locked : bool, optional
        Stationary ball (``φ̇_b = φ̈_b = 0``), thesis Eqs. 4-15..4-18.

    Returns
    -------
    BallForce
        Body-axis force and its ``x, n, t`` components per reduced mass.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import ball_force
    >>> from symrv.symbolic.symbols import SYM
    >>> ball_force(locked=True).per_reduced_mass[0].coeff(SYM.F_X)
    1/m
    """
    S = SYM
    f = ball_frame()
    if locked:
        f = BallFrame(s=f.s, n=f.n, t=f.t, g=f.g, v_rel=sp.zeros(3, 1), a_rel=sp.zeros(3, 1))
    omega, omega_dot = _rates()
    F = sp.Matrix([S.F_X, S.F_Y, S.F_Z])
    Fb = sp.Matrix(sp.symbols("Fb0:3"))
    a_v = (F - Fb) / S.m
    res = S.m_b * ball_acceleration(a_v, omega, omega_dot, f) - Fb
    sol = sp.solve(list(res), list(Fb), dict=True)[0]
    force = sp.Matrix([_in_reduced_mass(sol[x]) for x in Fb])
    comps = [(force.T * e)[0] / S.m_r for e in (_EX, f.n, f.t)]
    over = (S.F_X, S.F_Y, S.F_Z, S.p, S.q, S.r, S.pdot, S.qdot, S.rdot, S.phidot_b, S.phiddot_b)
    per = sp.Matrix([_trig_tidy(_in_reduced_mass(c), over) for c in comps])
    return BallForce(force=force, per_reduced_mass=per)


# ---------------------------------------------------------------------------
# The ball's forcing of the angle-of-attack equation (thesis Eq. 4-15)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class BallForcing:
    """Extra forcing ``G_Pb`` of the principal-axis equation by a stationary ball (Eq. 4-15).

    Attributes
    ----------
    G_Pb : sympy.Expr
        The thesis's truncation: quasi-steady (``ṗ = q̇ = ṙ = 0``) and first
        order in the transverse rates ``q``, ``r``.
    full : sympy.Expr
        The same forcing before truncation (exact in the rates and
        accelerations).
    moment : sympy.Matrix
        The perturbation moment on the vehicle, ``−m_r s × (ω̇ × s + ω × (ω ×
        s))``: the ball's moment minus the transfer of the aerodynamic force
        to the system c.g.
    """

    G_Pb: sp.Expr
    full: sp.Expr
    moment: sp.Matrix


@derived("the ball forcing G_Pb (thesis Eq. 4-15)")
def ball_forcing() -> BallForcing:
    """Derive ``G_Pb`` of thesis Eq. 4-15 from the stationary-ball model.

    The vehicle's Euler equation carries ``−s × F_b``; with the locked
    :func:`ball_force`, ``F_b − (m_b/m_t) F`` is the perturbation (the
    ``(m_b/m_t) F`` part moves the moment reference to the system c.g.:
    Eqs. 4-16/4-17's c.g. shift and system ``C_Mθ``).  Its pitch and yaw
    components enter the principal-axis equation exactly as a trim moment
    does: the transfer factor is read off the derived ``G_P`` of
    :func:`symrv.symbolic.reduce.principal_axis_equation` (``∂G_P/∂C_m0``
    per ``q'Sd``, i.e. ``i/I``).  The truncation is the thesis's
    "perturbation terms containing ṗ, q̇, ṙ, qr, q², r² are small": tag
    ``amp`` on ``q, r`` (and ``q̇, ṙ``, which vanish in the quasi-steady
    state), tag ``eps`` on ``ṗ``; keep first order in ``amp``, zeroth in
    ``eps``.

    Returns
    -------
    BallForcing
        ``G_Pb``, the untruncated forcing and the perturbation moment.
    """
    S = SYM
    locked = ball_force(locked=True)
    F = sp.Matrix([S.F_X, S.F_Y, S.F_Z])
    pert = locked.force - S.m_r / S.m * F  # m_b/m_t = m_r/m
    moment = sp.Matrix([_in_reduced_mass(x) for x in -ball_frame().s.cross(pert)])
    G_P = sp.expand(principal_axis_equation().C)
    qSd = S.qbar * S.S * S.d
    to_y = sp.simplify(G_P.coeff(S.Cm0) / qSd)
    to_z = sp.simplify(G_P.coeff(S.Cn0) / qSd)
    full = sp.expand(to_y * moment[1] + to_z * moment[2])
    a, eps = S.amp, S.eps
    tagged = full.xreplace({S.q: a * S.q, S.r: a * S.r, S.qdot: 0, S.rdot: 0, S.pdot: eps * S.pdot})
    G_Pb = truncate(tagged, lambda e: e[a] <= 1 and e[eps] == 0, tags=(a, eps))
    return BallForcing(G_Pb=sp.expand(G_Pb), full=full, moment=moment)


@dataclass(frozen=True)
class StationaryBallTrim:
    """Quasi-steady trim with a stationary ball (thesis Eqs. 4-16/4-17).

    Attributes
    ----------
    theta0 : sympy.Expr
        ``β + iα`` without the ``m_r ρ_b²`` lateral-inertia terms: the
        particular solution ``(AC + BD)/(C² + D²) + i(BC − AD)/(C² + D²)`` of
        the equivalent rigid body (c.g. shift, ball products of inertia,
        ``I_A = I + m_r x_b²``, system ``C_Mθ``).
    theta1 : sympy.Expr
        The first-order correction of the lateral-inertia terms (``I_yz`` and
        the ``I_Y ≠ I_Z`` asymmetry of the ball): the thesis's
        ``β_c + iα_c``.
    coefficients : dict
        Static pair coefficients ``B_alpha, E_alpha, F_alpha, B_beta, E_beta,
        F_beta`` (seed 004 Eqs. 1–2 notation), tag ``tau`` kept.
    rule : str
        The truncation, in words.
    """

    theta0: sp.Expr
    theta1: sp.Expr
    coefficients: dict[str, sp.Expr]
    rule: str


def _thesis_vehicle() -> dict[sp.Symbol, sp.Expr]:
    """The thesis's vehicle: principal axes, ``I_Y = I_Z = I`` (thesis Eq. 4-1)."""
    S = SYM
    return {S.Iy: S.It, S.Iz: S.It, S.Jxy: 0, S.Jxz: 0, S.Jyz: 0}


@derived("the stationary-ball trim (thesis Eqs. 4-16, 4-17)")
def stationary_ball_trim(drag: bool = False) -> StationaryBallTrim:
    """Derive the quasi-steady trim with a stationary ball (thesis Eqs. 4-16/4-17).

    The rigid body of :func:`~symrv.symbolic.two_body.fixed_ball_body`
    (thesis vehicle: principal axes, ``I_Y = I_Z = I``; axisymmetric
    aerodynamics) is reduced with the
    machinery of :mod:`symrv.symbolic.reduce`: the pitch and yaw rows of
    :func:`~symrv.symbolic.reduce.linearised_pitch_yaw` (steps 1–4) with the
    equivalent parameters substituted, the ``m_r ρ_b²`` terms (tag ``tau``)
    kept to first order and only at zeroth order in the aerodynamic rate
    tag (the thesis's ``q ≅ βp``, ``r ≅ αp`` in the third ``G_Pb`` term), the
    homogeneous part to first order in ``eps``, the forcing to first order
    in the asymmetries and zeroth in ``eps`` ("R terms" deleted), ``ṗ = 0``.
    The static pair is solved by Cramer's rule and expanded to first order
    in ``tau``.

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration in ``α̇, β̇`` (seed 001; the thesis's
        Eqs. 2-13..2-15 have none, ``False``).

    Returns
    -------
    StationaryBallTrim
        ``θ₀`` (Eqs. 4-16/4-17 with ``α_c = β_c = 0``) and ``θ₁ = β_c + iα_c``.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import stationary_ball_trim
    >>> sorted(stationary_ball_trim().coefficients)
    ['B_alpha', 'B_beta', 'E_alpha', 'E_beta', 'F_alpha', 'F_beta']
    """
    S = SYM
    eps, eta, sigma, tau = S.eps, S.eta, S.sigma, S.tau
    lin = linearised_pitch_yaw(drag)
    vehicle = _thesis_vehicle()
    params = {k: v.xreplace(vehicle) for k, v in fixed_ball_body().parameters.items()}
    extra = {} if drag else {S.Cm_alphadot: 0}
    sym_aero = symmetric_substitutions()
    tags = (eps, eta, sigma, tau)

    def keep_h(e):
        return e[eps] <= 1 and e[eta] == 0 and e[tau] <= 1 and e[tau] * e[eps] == 0

    def keep_f(e):
        return e[eta] == 1 and e[eps] == 0 and e[tau] == 0

    def prepare(row, scale):
        e = (row * scale).subs(S.pdot, 0)
        e = e.xreplace(params).xreplace(sym_aero).xreplace(extra).xreplace({sigma: 1})
        return taylor_polynomial(e, tau)

    coeffs: dict[str, sp.Expr] = {}
    for name, own, other, row1, row0, scale in (
        ("alpha", S.alpha, S.beta, lin.pitch1, lin.pitch0, S.Iy),
        ("beta", S.beta, S.alpha, lin.yaw1, lin.yaw0, S.Iz),
    ):
        h = truncate(prepare(row1, scale), keep_h, tags, keep_tags=True)
        f = truncate(prepare(row0, scale), keep_f, tags, keep_tags=True)
        coeffs[f"B_{name}"] = h.coeff(own).xreplace({eta: 1, eps: 1})
        coeffs[f"E_{name}"] = h.coeff(other).xreplace({eta: 1, eps: 1})
        coeffs[f"F_{name}"] = (-f).xreplace({eta: 1, eps: 1})
    c = coeffs
    ell = c["B_alpha"] * c["B_beta"] - c["E_alpha"] * c["E_beta"]
    alpha_T = (c["F_alpha"] * c["B_beta"] - c["E_alpha"] * c["F_beta"]) / ell
    beta_T = (c["B_alpha"] * c["F_beta"] - c["E_beta"] * c["F_alpha"]) / ell
    theta = beta_T + sp.I * alpha_T
    theta0, theta1 = taylor_coefficients(theta, tau, expand=False)
    rule = (
        "homogeneous: eps <= 1, no eta, tau <= 1 only at eps^0; forcing: eta == 1, eps^0, "
        "tau^0; pdot = 0; trim to first order in tau"
        + ("; drag deceleration kept" if drag else "; no drag deceleration (thesis 2-13..2-15)")
    )
    return StationaryBallTrim(theta0=theta0, theta1=theta1, coefficients=coeffs, rule=rule)


# ---------------------------------------------------------------------------
# Roll equations (thesis Eqs. 4-18, 4-19/4-20)
# ---------------------------------------------------------------------------
def _steady_rates() -> dict[sp.Symbol, sp.Expr]:
    """``q ≅ βp``, ``r ≅ αp``: the derived kinematics at zeroth order in the lift, steady.

    From :func:`symrv.symbolic.reduce.kinematic_relations` (no drag) with
    ``α̇ = β̇ = 0`` and the ``q'S/(mV)`` terms dropped (thesis Eq. 4-15 ff.).
    """
    S = SYM
    q, r = kinematic_relations(False)
    steady = {S.alphadot: 0, S.betadot: 0, S.qbar: 0}
    return {S.q: q.xreplace(steady), S.r: r.xreplace(steady)}


@dataclass(frozen=True)
class StationaryBallRoll:
    """Roll of the vehicle with a stationary ball (thesis Eq. 4-18).

    Attributes
    ----------
    M_x : sympy.Expr
        ``M^x = M_0^x − ρ_b (m_b/m_t) F^t`` as required by the model,
        quasi-steady, first order in the incidence (``q ≅ βp``, ``r ≅ αp``).
    exact : sympy.Expr
        The same before truncation, in ``p, q, r, ṗ, q̇, ṙ``.
    """

    M_x: sp.Expr
    exact: sp.Expr


@derived("the stationary-ball roll equation (thesis Eq. 4-18)")
def stationary_ball_roll() -> StationaryBallRoll:
    """Derive the roll equation with a stationary mass (thesis Eq. 4-18).

    The x-row of :func:`moment_equations`, ``M_0^x = I_x ṗ + ρ_b F_b^t``, with
    the tangential race force of the locked :func:`ball_force`; the
    aerodynamic part ``ρ_b (m_b/m_t) F^t`` is moved to the left (the moment
    about the system c.g.).  Truncation: ``q̇ = ṙ = 0`` (quasi-steady), first
    order in the amplitude (tag ``amp`` on ``α``, ``β``), ``ṗ`` kept.

    Returns
    -------
    StationaryBallRoll
        ``M^x`` truncated and exact.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import stationary_ball_roll
    >>> from symrv.symbolic.symbols import SYM
    >>> stationary_ball_roll().M_x.coeff(SYM.pdot)
    Ix + m_r*rho_b**2
    """
    S = SYM
    f = ball_frame()
    Fb_t = (ball_force(locked=True).force.T * f.t)[0]
    F_t = -S.F_Y * sp.sin(S.phi_b) + S.F_Z * sp.cos(S.phi_b)
    M0x = moment_equations().body[0].xreplace({S.Fb_t: Fb_t})
    exact = _in_reduced_mass(M0x - S.rho_b * S.m_r / S.m * F_t)
    a = S.amp
    rates = {
        k: v.xreplace({S.alpha: a * S.alpha, S.beta: a * S.beta})
        for k, v in _steady_rates().items()
    }
    tagged = exact.xreplace({S.qdot: 0, S.rdot: 0}).xreplace(rates)
    M_x = truncate(tagged, lambda e: e[a] <= 1, tags=(a,))
    return StationaryBallRoll(M_x=_trig_tidy(M_x, (S.pdot, S.p)), exact=exact)


def race_roll_torque() -> sp.Expr:
    """Return the roll torque of the race friction on the vehicle (thesis Eqs. 4-19/4-20).

    The x-row of :func:`moment_equations` with the viscous race, ``F_b^t =
    −h_b φ̇_b``: ``M_0^x = I_x ṗ − ρ_b h_b φ̇_b``, i.e. the vehicle feels
    ``+ρ_b h_b φ̇_b`` about its axis (exact for the thesis's vehicle; the
    constraint forces and the c.g. shift give no roll torque).

    Returns
    -------
    sympy.Expr
        ``I_x ṗ − M_0^x = ρ_b h_b φ̇_b``.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import race_roll_torque
    >>> race_roll_torque()
    h_b*phidot_b*rho_b
    """
    S = SYM
    M0x = moment_equations().body[0].xreplace({S.Fb_t: -S.h_b * S.phidot_b})
    return sp.expand(S.Ix * S.pdot - M0x)


# ---------------------------------------------------------------------------
# Ball motion in the race (thesis Eqs. 4-21..4-23, App. A-7..A-10)
# ---------------------------------------------------------------------------
@derived("the ball's tangential equation (thesis Eq. 4-21)")
def tangential_equation() -> sp.Expr:
    """Derive the ball's tangential equation ``ρ_b φ̈_b = …`` (thesis Eq. 4-21, App. A-8).

    Ball Newton along ``t`` (App. A-7), ``m_b t · a_b = −h_b φ̇_b``, with the
    vehicle's acceleration from vehicle Newton, ``t · a_v = (t · F − t ·
    F_b)/m = (F^t + h_b φ̇_b)/m`` (the race pushes the vehicle back; exact,
    in contrast with App. A-10's ``a_0^t = F^t/m_t``)::

        ρ_b φ̈_b = −h_b φ̇_b/m_r − F^t/m − g·ω̇ − t·(ω × (ω × s)).

    Returns
    -------
    sympy.Expr
        ``ρ_b φ̈_b`` in the external force ``(F_X, F_Y, F_Z)``, the rates and
        ``ṗ, q̇, ṙ`` (implicit, as printed); masses ``m`` and ``m_r``.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import tangential_equation
    >>> from symrv.symbolic.symbols import SYM
    >>> tangential_equation().coeff(SYM.h_b)
    -phidot_b/m_r
    """
    S = SYM
    f = ball_frame()
    omega, omega_dot = _rates()
    F = sp.Matrix([S.F_X, S.F_Y, S.F_Z])
    t_av = ((F.T * f.t)[0] + S.h_b * S.phidot_b) / S.m
    a_b_rest = ball_acceleration(sp.zeros(3, 1), omega, omega_dot, f)
    eq = S.m_b * (t_av + (a_b_rest.T * f.t)[0]) + S.h_b * S.phidot_b
    phiddot = sp.solve(eq, S.phiddot_b)[0]
    return _trig_tidy(
        _in_reduced_mass(S.rho_b * phiddot),
        (S.F_Y, S.F_Z, S.h_b, S.p, S.q, S.r, S.pdot, S.qdot, S.rdot),
    )


@dataclass(frozen=True)
class BallEquation:
    """Near-steady ball equation ``ρ_b φ̈_b + c_h φ̇_b + R_M = 0`` (thesis Eqs. 4-22/4-23).

    Attributes
    ----------
    damping : sympy.Expr
        ``c_h``: ``h_b/m_r`` with ``ṗ`` kept (Eq. 4-22), ``h_b (1/m_r +
        ρ_b²/I_x)`` once the race-friction roll (4-20) is substituted (4-23).
    K : sympy.Expr
        Gyroscopic plus aerodynamic stiffness ``x_b p² − C_Nα q'S/m``.
    R_M : sympy.Expr
        The position-sensitive force per unit ball mass (Eq. 4-23), ``ṗ``
        substituted.
    R_22 : sympy.Expr
        The same with ``ṗ`` kept: ``ρ_b φ̈_b + (h_b/m_r) φ̇_b + R_22 = 0``
        (Eq. 4-22 with ``ρ_b ṗ`` moved to the left).
    dropped : str
        The small terms dropped, in words.
    """

    damping: sp.Expr
    K: sp.Expr
    R_M: sp.Expr
    R_22: sp.Expr
    dropped: str


@derived("the near-steady ball equation (thesis Eqs. 4-22, 4-23)")
def near_steady_ball_equation() -> BallEquation:
    """Derive the near-steady ball equation and ``K``, ``R_M`` (thesis Eqs. 4-22/4-23).

    :func:`tangential_equation` with the model's aerodynamic force
    (axisymmetric, small angles: ``F_Y = (−C_Nα β + C_Y0) q'S``), the
    quasi-steady kinematics ``q ≅ βp``, ``r ≅ αp``, ``q̇ = ṙ = 0`` and
    first order in ``α, β`` (tag ``amp``); then ``ṗ`` from the exact roll
    equation of the thesis's vehicle, ``I_x ṗ = M_X + ρ_b h_b φ̇_b`` (4-20),
    with the model's roll moment ``M_X`` (c.g. offset × lateral force;
    ``C_lp``, ``C_l0`` dropped as "small").

    Returns
    -------
    BallEquation
        Damping coefficient, ``K``, ``R_M`` and the 4-22 form.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import near_steady_ball_equation
    >>> near_steady_ball_equation().K
    -CN_alpha*S*qbar/m + p**2*x_b
    """
    S = SYM
    a = S.amp
    rho_air = 2 * S.qbar / S.V**2
    loads = aero_loads(a * S.alpha, a * S.beta, S.p, S.q, S.r, 0, 0, S.V, rho_air, tagged=False)
    sym_aero = symmetric_substitutions()
    F = loads.force.xreplace(sym_aero)
    rates = {
        k: v.xreplace({S.alpha: a * S.alpha, S.beta: a * S.beta})
        for k, v in _steady_rates().items()
    }
    rhs = tangential_equation().xreplace({S.qdot: 0, S.rdot: 0})
    rhs = rhs.xreplace({S.F_Y: F[1], S.F_Z: F[2]}).xreplace(rates)
    rhs = truncate(rhs, lambda e: e[a] <= 1, tags=(a,))
    # ρ_b φ̈_b = rhs  →  ρ_b φ̈_b + c φ̇_b + R = 0
    damping22 = sp.expand(-rhs.coeff(S.phidot_b))
    R_22 = sp.expand(-(rhs - rhs.coeff(S.phidot_b) * S.phidot_b) + S.rho_b * S.pdot)
    R_22 = sp.expand(R_22.xreplace({S.pdot: 0}))
    K = sp.simplify(sp.expand(R_22).coeff(S.alpha).coeff(sp.cos(S.phi_b)))
    M_X = loads.moment[0].xreplace(sym_aero).xreplace({S.Cl_p: 0, S.Cl0: 0})
    M_X = truncate(sp.expand(M_X), lambda e: e[a] <= 1, tags=(a,))
    pdot = (M_X + S.rho_b * S.h_b * S.phidot_b) / S.Ix
    R_M = sp.expand(R_22 + S.rho_b * pdot - S.rho_b**2 * S.h_b * S.phidot_b / S.Ix)
    damping = sp.expand(damping22 + S.rho_b**2 * S.h_b / S.Ix)
    dropped = (
        "q̇, ṙ (quasi-steady), products of α, β and of q, r; the lift terms of the "
        "kinematics (q ≅ βp, r ≅ αp); C_lp, C_l0 in ṗ; none of the mass ratios: the "
        "damping is h_b/m_r (+ ρ_b² h_b/I_x through 4-20) and the force terms go with 1/m"
    )
    return BallEquation(damping=damping, K=K, R_M=R_M, R_22=R_22, dropped=dropped)


# ---------------------------------------------------------------------------
# Ratio form of the stationary-ball trim: θ = θ_T + H (C − iD) e^{iφ} (4-25/4-26)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class BallTrimForm:
    """The stationary-ball trim in the thesis's ratio form (Eqs. 4-16, 4-25/4-26).

    ``θ = β + iα = θ_T + H (C − iD) e^{iφ_b}`` with ``C = 1 − λ²``, ``D =
    μλ`` (``λ``, ``μ`` the symbols ``lam``, ``mu`` of
    :func:`symrv.symbolic.symbols.ratio_symbols`).

    Attributes
    ----------
    theta_T : sympy.Expr
        Trim of the resident asymmetries, ``(A_1 + iB_1)/(C + iD)``.
    AB_T : sympy.Expr
        ``A_1 + iB_1`` (model symbols; the c.g. offset and trim moments of
        the vehicle, moments about the system c.g.).
    H : sympy.Expr
        ``h_0/(C² + D²)`` in ``λ``, ``μ`` and the vehicle and ball
        parameters.
    h0 : sympy.Expr
        ``−[(m_b/m_t) ρ_b C_A/(C_Mθ d) + λ² m_r x_b ρ_b/(I_A − I_x)]`` as
        derived (``C_Mθ`` the system's).
    p_cr : sympy.Expr
        ``[−C_Mθ q'Sd/(I_A − I_x)]^½`` of the system (``p > 0``).
    mu : sympy.Expr
        ``μ`` in the model symbols (``D = μλ``).
    C_Mtheta : sympy.Expr
        The system's pitch-moment slope ``C_mα + (m_b/m_t) x_b C_Zα/d``.
    I_A : sympy.Expr
        ``I + m_r x_b²``.
    """

    theta_T: sp.Expr
    AB_T: sp.Expr
    H: sp.Expr
    h0: sp.Expr
    p_cr: sp.Expr
    mu: sp.Expr
    C_Mtheta: sp.Expr
    I_A: sp.Expr


@derived("the ball trim form (thesis Eqs. 4-25, 4-26)")
def ball_trim_form() -> BallTrimForm:
    """Derive ``θ_T``, ``H`` of thesis Eqs. 4-25/4-26 from the stationary-ball trim.

    From the static pair of :func:`stationary_ball_trim` without the
    lateral-inertia terms: the pair is axisymmetric (``B_β = B_α``, ``E_β =
    −E_α``), so ``θ = (F_β + iF_α)/(B_α + iE_α)`` exactly.  With the scale
    ``ω̃ = B_α|_{p=0} = −C_Mθ q'Sd`` and ``I_A − I_x = −∂B_α/∂p²``,
    ``λ = p/p_cr``, ``p_cr² = ω̃/(I_A − I_x)`` and ``μ = E_α/(ω̃ λ)`` give
    ``(B_α + iE_α)/ω̃ = C + iD``; the forcing ``(F_β + iF_α)/ω̃ = A + iB``
    splits into the resident part ``A_1 + iB_1`` (``ρ_b = 0``) and the
    ball's ``h_0 e^{iφ_b}``.

    Returns
    -------
    BallTrimForm
        ``θ_T``, ``H``, ``h_0`` and the definitions of ``p_cr``, ``μ``.

    Raises
    ------
    RuntimeError
        If the pair is not axisymmetric or the ball part is not ``h_0
        e^{iφ_b}`` with a real, ``φ_b``-free ``h_0``.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import ball_trim_form
    >>> ball_trim_form().I_A
    (It*m + It*m_b + m*m_b*x_b**2)/(m + m_b)
    """
    S = SYM
    lam, mu = _ratio_lam_mu()
    c = {k: v.xreplace({S.tau: 0}) for k, v in stationary_ball_trim(False).coefficients.items()}
    reduced = mass_substitutions()
    c = {
        k: sp.expand(sp.cancel(v.xreplace(reduced).xreplace({S.rho: 2 * S.qbar / S.V**2})))
        for k, v in c.items()
    }
    if sp.expand(c["B_beta"] - c["B_alpha"]) != 0 or sp.expand(c["E_beta"] + c["E_alpha"]) != 0:
        raise RuntimeError("the stationary-ball pair without lateral inertia is not axisymmetric")
    B, E = c["B_alpha"], c["E_alpha"]
    scale = sp.factor(B.subs(S.p, 0))
    dI = sp.factor(-sp.expand(B).coeff(S.p, 2))
    p_cr = sp.sqrt(scale / dI)
    mu_def = sp.factor(sp.cancel(E / (scale * S.p / p_cr)))
    C_Mtheta = sp.factor(-scale / (S.qbar * S.S * S.d))
    I_A = sp.factor(dI + S.Ix)
    # B/ω̃ = 1 − λ² (only p⁰ and p² terms); E/ω̃ = μλ defines μ
    if sp.cancel(B / scale - (1 - S.p**2 * dI / scale)) != 0:
        raise RuntimeError("the static stiffness is not of the form ω̃ (1 − λ²)")
    # A + iB and its ball part
    AB = sp.expand(sp.cancel((c["F_beta"] + sp.I * c["F_alpha"]) / scale))
    AB_T = sp.factor_terms(AB.subs(S.rho_b, 0))
    ball = sp.expand(AB - AB.subs(S.rho_b, 0))
    h0_p = sp.factor(sp.simplify(sp.expand_complex(ball * sp.exp(-sp.I * S.phi_b))))
    if h0_p.has(S.phi_b) or h0_p.has(sp.I):
        raise RuntimeError(f"the ball's forcing is not h0 e^(i phi): h0 = {h0_p}")
    h0 = sp.factor(sp.expand(h0_p).subs(S.p**2, lam**2 * p_cr**2))
    if h0.has(S.p):
        raise RuntimeError("h0 depends on p other than through lambda^2")
    Cr, Di = 1 - lam**2, mu * lam
    H = h0 / (Cr**2 + Di**2)
    theta_T = AB_T / (Cr + sp.I * Di)
    return BallTrimForm(
        theta_T=theta_T, AB_T=AB_T, H=H, h0=h0, p_cr=p_cr, mu=mu_def, C_Mtheta=C_Mtheta, I_A=I_A
    )


# ===========================================================================
# The reduced characteristic polynomial derived from the two-body equations
# (issue 17 item 9; thesis Eqs. 4-29/4-30)
# ===========================================================================
@dataclass(frozen=True)
class QuasiSteadyBallSystem:
    """Vehicle + ball linearised at frozen speed and roll rate (thesis Eqs. 4-29/4-30).

    The residuals of :func:`~symrv.symbolic.two_body.two_body_system` with
    the race force eliminated by ball Newton (``F_b = m_b a_b``, App. A-1),
    written in the incidence ``α = w/V``, ``β = v/V`` at frozen ``V`` and
    linearised in Laplace form ``M(s) = M0 + s M1 + s² M2`` about a general
    state (the state symbols themselves are the operating point).

    Attributes
    ----------
    residual : sympy.Matrix
        Nine residuals: vehicle Newton (3), vehicle Euler (3), ball Newton
        along ``t``, and the definitions of ``α̇``, ``β̇``.
    coordinates : tuple of sympy.Symbol
        ``(α, β, q, r, φ_b)`` (dynamic) then ``(u̇, v̇, ẇ, ṗ)`` (algebraic
        at frozen ``V`` and ``p``).
    M0, M1, M2 : sympy.Matrix
        The Laplace coefficient matrices (9 × 9) at the general point; the
        tag ``eta`` marks the ball's load on the vehicle, ``sigma`` the
        drag deceleration in ``α̇``, ``β̇``.
    steps : tuple of str
        The assumptions, in the order applied.
    """

    residual: sp.Matrix
    coordinates: tuple[sp.Symbol, ...]
    M0: sp.Matrix
    M1: sp.Matrix
    M2: sp.Matrix
    steps: tuple[str, ...]


@derived("the quasi-steady linear two-body system (thesis Eqs. 4-29/4-30)")
def quasi_steady_ball_system(hold_roll: bool = False) -> QuasiSteadyBallSystem:
    """Derive the linearised vehicle + ball equations at frozen ``V`` and ``p`` (thesis Ch. IV).

    The system the thesis reduces by hand to its Eq. 4-30 (the characteristic
    equation of the ball equilibrium, from Eqs. 4-1 to 4-28), here derived.

    Steps, each explicit:

    1. the two-body equations (vehicle Newton ``m a_v = F − η F_b``, Euler
       ``I ω̇ + ω × I ω = M − η s × F_b``, ball Newton) with the race force
       eliminated by the ball's own Newton equation, ``F_b = m_b a_b`` (its
       ``t`` component is the ball equation ``m_b t·a_b + h_b φ̇_b = 0``);
       the tag ``eta`` marks the ball's load on the vehicle;
    2. frozen speed: ``u = V(1 − α² − β²)^½``, ``v = Vβ``, ``w = Vα``, and
       ``α̇ = (ẇV − wV̇)/V²``, ``β̇ = (v̇V − vV̇)/V²`` with ``V̇ = (u u̇ + v v̇
       + w ẇ)/V`` (the drag-deceleration part ``wV̇``, ``vV̇`` tagged
       ``sigma``), ``u̇, v̇, ẇ`` algebraic unknowns;
    3. quasi-steady roll: ``p`` is a constant parameter (``δp = 0``, the
       roll-rate-ratio dynamics of 4-33 decoupled); ``ṗ`` is the algebraic
       unknown of the roll row (the race-friction roll of 4-20 acts on the
       ball through ``ρ_b ṗ``), or, with ``hold_roll``, ``ṗ = 0`` and the
       roll row dropped (a holding torque);
    4. linearisation about a general state in Laplace form
       (:func:`symrv.symbolic.linearise.laplace_matrix`).

    Parameters
    ----------
    hold_roll : bool, optional
        Hold ``ṗ = 0`` by a roll torque (the roll row is replaced by ``ṗ =
        0``).

    Returns
    -------
    QuasiSteadyBallSystem
        Residuals, coordinates and ``M0, M1, M2``.

    Examples
    --------
    >>> from symrv.symbolic.ball_reductions import quasi_steady_ball_system
    >>> system = quasi_steady_ball_system()
    >>> system.coordinates
    (alpha, beta, q, r, phi_b, udot, vdot, wdot, pdot)
    >>> system.M2.shape, system.M2[7, 4]
    ((9, 9), 0)
    """
    S = SYM
    eta, sigma = S.eta, S.sigma
    V = S.V
    u = V * sp.sqrt(1 - S.alpha**2 - S.beta**2)
    vel = sp.Matrix([u, V * S.beta, V * S.alpha])
    vel_dot = sp.Matrix([S.udot, S.vdot, S.wdot])
    omega, omega_dot = _rates()
    f = ball_frame()
    loads = aero_loads(S.alpha, S.beta, S.p, S.q, S.r, S.alphadot, S.betadot, V, tagged=False)
    a_v = vel_dot + omega.cross(vel)
    a_b = ball_acceleration(a_v, omega, omega_dot, f)
    F_b = S.m_b * a_b
    newton = S.m * a_v - loads.force + eta * F_b
    inertia = inertia_tensor(S.Ix, S.Iy, S.Iz, S.Jxy, S.Jxz, S.Jyz)
    euler = euler_residual(inertia, omega, omega_dot, loads.moment - eta * f.s.cross(F_b))
    ball = S.m_b * (a_b.T * f.t)[0] + S.h_b * S.phidot_b
    Vdot = (vel.T * vel_dot)[0] / V
    rates = [
        S.alphadot * V**2 - (S.wdot * V - sigma * vel[2] * Vdot),
        S.betadot * V**2 - (S.vdot * V - sigma * vel[1] * Vdot),
    ]
    roll = S.pdot if hold_roll else euler[0]
    residual = sp.Matrix([*newton, roll, euler[1], euler[2], ball, *rates])
    dyn = (S.alpha, S.beta, S.q, S.r, S.phi_b)
    alg = (S.udot, S.vdot, S.wdot, S.pdot)
    d1 = (S.alphadot, S.betadot, S.qdot, S.rdot, S.phidot_b)
    dummies = [sp.Dummy(f"z{i}") for i in range(12)]
    coords = [
        [*dyn, *alg],
        [*d1, *dummies[:4]],
        [*dummies[4:8], S.phiddot_b, *dummies[8:12]],
    ]
    levels = [linearise(residual, list(c)).A for c in coords]
    steps = (
        "race force eliminated by ball Newton, F_b = m_b a_b (tag eta on its load on the vehicle)",
        "frozen speed V: u = V(1 - alpha^2 - beta^2)^(1/2), v = V beta, w = V alpha "
        "(drag deceleration in alphadot, betadot tagged sigma)",
        "quasi-steady roll: p a constant parameter (delta p = 0); "
        + ("pdot = 0 (roll held by a torque)" if hold_roll else "pdot from the roll row"),
        "linearised about a general state (Laplace form M0 + s M1 + s^2 M2)",
    )
    return QuasiSteadyBallSystem(
        residual=residual,
        coordinates=(*dyn, *alg),
        M0=levels[0],
        M1=levels[1],
        M2=levels[2],
        steps=steps,
    )
