"""Seed 000 (Glover 1965): the paper's cases, a reference path and the comparison helpers.

Shared by the seed-000 report script and ``tests/reference/test_glover.py``:

* :func:`glover_case_vehicle` and :func:`density_for_D` set a case up (the
  catalogue ``glover_body`` with one of the paper's asymmetry sets, and the
  density at which its ``D`` takes a stated value);
* :func:`six_dof_trim_roll` is the reference path for the reduced roll
  acceleration: the roll row of the *unreduced* 6-DOF equations at their trim
  (Newton's method), which shares nothing with :mod:`symrv.roll`'s
  quasi-steady reduction but the model's force and moment definitions;
* :data:`EQ21_CASE` and :func:`euler_torque_free` are the Eq. 21 case and its
  reference path: Euler's torque-free equations integrated by SciPy, which share
  nothing with symrv;
* :func:`physical`, :func:`physical_difference` and :func:`symbolically_equal`
  compare a derived expression with a printed one at points with the paper's
  physical signs.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

import symrv
from symrv.model import FlightCondition, Vehicle
from symrv.symbolic.symbols import SYM as s


def glover_case_vehicle(
    Cm0: float = 0.010, dy_over_d: float = 0.00834, eps_deg: float = 1.0, Cn0: float = 0.0
) -> Vehicle:
    """The catalogue ``glover_body`` with one of the paper's asymmetry sets.

    ``δ = ε + Δy/Δx`` with ``Δx`` the static margin; the lateral offset
    ``δΔx`` is the model's ``y_cg`` (:mod:`tests.oracles.paper_forms_glover`).

    Parameters
    ----------
    Cm0, Cn0 : float, optional
        Trim moment coefficients.
    dy_over_d : float, optional
        Lateral c.g. offset over the diameter.
    eps_deg : float, optional
        Inclination of the principal axis (deg).

    Returns
    -------
    symrv.model.Vehicle
        The vehicle.
    """
    body = symrv.load_vehicle("glover_body")
    dx = body.static_margin * body.d
    delta = math.radians(eps_deg) + dy_over_d * body.d / dx
    return body.replace(aero__Cm0=Cm0, aero__Cn0=Cn0, y_cg=delta * dx)


def density_for_D(vehicle: Vehicle, target: float, velocity: float = 5000.0) -> float:
    """Air density (kg/m³) at which Glover's ``D`` (Eq. 14) of ``vehicle`` equals ``target``.

    A case set-up (it picks the flight condition through
    :func:`symrv.roll.damping_D`), not a reference value.
    """
    from scipy.optimize import brentq

    from symrv import roll

    def f(log_rho: float) -> float:
        cond = FlightCondition(velocity=velocity, density=math.exp(log_rho), roll_rate=0.0)
        return roll.damping_D(vehicle, cond) - target

    return math.exp(brentq(f, math.log(1e-6), math.log(10.0), xtol=1e-14))


def six_dof_trim_roll(vehicle: Vehicle, condition: FlightCondition) -> tuple[float, float]:
    """Roll acceleration of the full nonlinear 6-DOF at its trim at frozen ``V`` and ``p``.

    The trim solves ``ż = 0`` of :func:`symrv.numeric.models.angle_state_function`
    by Newton's method (CasADi rootfinder, exact Jacobian); ``ṗ`` is the roll
    row of :func:`symrv.numeric.models.six_dof_function` there.

    Returns
    -------
    tuple of float
        ``(ṗ in rad/s², total trim angle in rad)``.
    """
    import casadi

    from symrv.numeric.models import angle_state_function, six_dof_function
    from symrv.parameters import parameter_vector

    g, f = angle_state_function(), six_dof_function()
    z = casadi.SX.sym("z", 4)
    theta = parameter_vector(vehicle, condition.density)
    V, p = condition.velocity, condition.roll_rate
    res = casadi.Function("trim", [z], [g(z, V, p, theta)])
    solver = casadi.rootfinder(
        "trim_newton", "newton", res, {"abstol": 1e-14, "error_on_fail": True}
    )
    a, b, q, r = np.array(solver(np.zeros(4))).ravel()
    x = [V * math.sqrt(1 - a * a - b * b), V * b, V * a, p, q, r]
    return float(f(x, theta)[3]), math.hypot(a, b)


#: Eq. 21's example body and start: I_X = 0.1, I_Y = 1, I_Z = 1.02, p_i = 10 rad/s, R = 150°/s.
EQ21_CASE = {"p_i": 10.0, "R": math.radians(150.0), "Ix": 0.1, "Iy": 1.0, "Iz": 1.02}


def euler_torque_free(p_i, R, Ix, Iy, Iz, periods: float = 6.0):
    """Euler's torque-free equations (seed 000 Eqs. 1–3, l = m = n = 0) integrated by SciPy.

    DOP853 (rtol 1e-10, atol 1e-12) from ``p = p_i, q = 0, r = −R`` (the ``t = 0`` of
    Eqs. 19, 20) for ``periods`` printed periods ``π/(|p_i|(1 − I_X/I_Y))``, with dense
    output; the events are the zeros of ``r``, where ``p`` has its extremes (``ṗ ∝ qr``).
    """

    def rhs(_t, x):
        p, q, r = x
        return [(Iy - Iz) * q * r / Ix, (Iz - Ix) * p * r / Iy, (Ix - Iy) * p * q / Iz]

    def r_zero(_t, x):
        return x[2]

    T = periods * math.pi / (abs(p_i) * (1 - Ix / Iy))
    return solve_ivp(
        rhs,
        (0.0, T),
        [p_i, 0.0, -R],
        method="DOP853",
        rtol=1e-10,
        atol=1e-12,
        events=r_zero,
        dense_output=True,
    )


def physical(expr: sp.Expr) -> sp.Expr:
    """Give the symbols their physical signs for a comparison at random points.

    ``C_mα`` and ``C_mq`` negative (statically stable, damped), ``C_Nα`` and
    ``C_A`` positive, ``I_X = χ I`` with ``χ`` sampled in [0.05, 0.5] by
    :func:`physical_difference`, and ``B/E`` positive.
    """
    cma, cmq, chi, cna, ca = sp.symbols("Cma_abs Cmq_abs chi CNa_pos CA_pos", positive=True)
    x_pos = sp.Symbol("B_over_E_pos", positive=True)
    reps = {s.Cm_alpha: -cma, s.Cm_q: -cmq, s.Ix: chi * s.It, s.CN_alpha: cna, s.CA: ca}
    reps.update({x: x_pos for x in sp.sympify(expr).free_symbols if x.name == "B_over_E"})
    return sp.sympify(expr).xreplace(reps)


def physical_difference(derived: sp.Expr, printed: sp.Expr, n: int = 200, seed: int = 0) -> float:
    """Largest relative difference of two expressions at ``n`` seeded physical points.

    After :func:`physical`: ``χ`` in [0.05, 0.5], other positive symbols in
    [0.5, 2], real symbols in [−2, 2]; relative to ``max(|derived|, |printed|)``.
    """
    a, b = physical(derived), physical(printed)
    syms = sorted(a.free_symbols | b.free_symbols, key=lambda x: x.name)
    rng = np.random.default_rng(seed)
    values = []
    for x in syms:
        if x.name == "chi":
            values.append(rng.uniform(0.05, 0.5, n))
        elif x.is_positive:
            values.append(rng.uniform(0.5, 2.0, n))
        else:
            values.append(rng.uniform(-2.0, 2.0, n))
    fa = np.broadcast_to(np.asarray(sp.lambdify(syms, a, "numpy")(*values), dtype=complex), (n,))
    fb = np.broadcast_to(np.asarray(sp.lambdify(syms, b, "numpy")(*values), dtype=complex), (n,))
    scale = np.maximum(np.maximum(np.abs(fa), np.abs(fb)), np.finfo(float).tiny)
    return float(np.max(np.abs(fa - fb) / scale))


def symbolically_equal(derived: sp.Expr, printed: sp.Expr, max_size: int = 400) -> bool | None:
    """Decide ``derived == printed`` symbolically after :func:`physical`.

    ``True`` if the difference cancels, or if the squares' difference cancels
    and the two have the same sign at a physical point (expressions with
    square roots); ``None`` when SymPy does not decide or the expressions
    are too large to try (the points of :func:`physical_difference` decide).
    """
    a, b = physical(derived), physical(printed)
    if sp.count_ops(a) + sp.count_ops(b) > max_size:
        return None
    if sp.cancel(sp.together(sp.expand(a - b))) == 0:
        return True
    if sp.cancel(sp.together(sp.expand(a**2 - b**2))) == 0:
        point = {
            x: sp.Rational(3, 4) if x.name == "chi" else sp.Rational(1, 5) * (k % 4 + 3)
            for k, x in enumerate(sorted(a.free_symbols | b.free_symbols, key=str))
        }
        va, vb = complex(a.xreplace(point)), complex(b.xreplace(point))
        if va != 0 and abs(va - vb) <= 1e-12 * abs(va):
            return True
    return None
