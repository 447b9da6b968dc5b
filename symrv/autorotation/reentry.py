"""Re-entry comparison of the booster: tail first, tumbling, autorotating (seed 003 §VI.D).

The planar point-mass equations of :mod:`symrv.symbolic.planar_entry` compiled through
:mod:`symrv.numeric.bridge` (density from the altitude by
:func:`symrv.quasi_steady.density_expression`, the simulator's US 1976 model) and
integrated by CasADi's CVODES.  (:func:`symrv.simulate.six_dof` integrates the linear
:class:`~symrv.model.Aero` model, whose forces cannot represent the drag
``C_N(π/2) sin²α + C_A(π) cos²α`` of a body at α = 90°-180°.)  The run stops where the
Mach number falls to ``mach_end``, located between output times by Brent's method on
the integrated state.
"""

from __future__ import annotations

__all__ = ["ReentryResult", "reentry_trajectory"]

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import casadi
import numpy as np

from symrv import atmosphere, symbolic
from symrv._lazy import lazy_import
from symrv.autorotation.coefficients import LargeAngleMoments, axisymmetric_inertia
from symrv.cache import derived
from symrv.model import STANDARD_GRAVITY, Vehicle, real_value
from symrv.quasi_steady import density_expression

if TYPE_CHECKING:
    from scipy import optimize

    from symrv.numeric import bridge
else:
    optimize = lazy_import("scipy.optimize")
    bridge = lazy_import("symrv.numeric.bridge")

#: Motion types of the re-entry comparison (those of
#: :data:`symrv.symbolic.planar_entry.ENTRY_KINDS`, named here so that the check of the
#: argument needs no SymPy).
KINDS = ("tail_first", "tumbling", "autorotative")
#: Altitudes between which the density of the atmosphere is taken (m); outside, the
#: density of the nearer bound.
DENSITY_RANGE = (0.0, 80000.0)
#: Longest re-entry integrated, s.
T_MAX = 3000.0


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


@derived("the compiled planar re-entry (seed 003)")
def _entry_model(kind: str) -> tuple[dict[str, Any], casadi.Function, tuple[str, ...]]:
    """Time-scaled ODE ``dx/ds = T f(x)`` (parameters ``[θ, T]``), ``α(x, θ, ρ)``, θ's names."""
    eq = symbolic.planar_entry.planar_entry_equations(kind)
    x = casadi.SX.sym("x", len(eq.state))
    par = casadi.SX.sym("par", len(eq.parameters))
    T = casadi.SX.sym("T")
    rho_out = casadi.SX.sym("rho")
    lo, hi = DENSITY_RANGE
    rho = density_expression(casadi.fmin(casadi.fmax(x[0], lo), hi), "us1976")
    symbols = {
        **{s: x[i] for i, s in enumerate(eq.state)},
        **{s: par[i] for i, s in enumerate(eq.parameters)},
    }
    rhs = bridge.to_sx(eq.rhs, {**symbols, eq.density: rho})
    alpha = bridge.to_sx(eq.alpha, {**symbols, eq.density: rho_out})
    dae = {"x": x, "p": casadi.vertcat(par, T), "ode": T * rhs}
    f_alpha = casadi.Function("alpha", [x, par, rho_out], [alpha], ["x", "par", "rho"], ["alpha"])
    return dae, f_alpha, symbolic.planar_entry.ENTRY_PARAMETERS


def reentry_trajectory(
    vehicle: Vehicle,
    kind: str,
    *,
    velocity0: float,
    altitude0: float,
    gamma0: float,
    CN_pi2: float,
    CA_pi: float,
    CM_pi2: float = 0.0,
    CMq: float = 0.0,
    spin: LargeAngleMoments | None = None,
    mach_end: float = 1.2,
    output_step: float = 0.02,
    rtol: float = 1e-10,
    atol: float = 1e-10,
) -> ReentryResult:
    """Planar point-mass re-entry with an attitude law per motion type (seed 003 §VI.D).

    Drag and lift: ``C_D = C_N(π/2) sin²α + C_A(π) cos²α`` and
    ``C_L = (C_N(π/2) − C_A(π)) sin α cos α`` (the sin α fit with an axial force
    ``C_A(π) cos α``).  ``"tail_first"``: α ≡ π (the stable trim);
    ``"tumbling"``: pitch dynamics ``I θ̈ = q′Sd (C_Mπ/2 sin α + C_Mq q d/2V)`` from
    α = 90°, no yaw; ``"autorotative"``: α = π/2 + θ_ss of the steady flap spin
    (``spin``, Eqs. 3-4) at the local density.  Flat Earth, U.S. 1976 atmosphere;
    stops at ``mach_end`` (:mod:`symrv.symbolic.planar_entry`).

    Parameters
    ----------
    vehicle : Vehicle
        Mass properties and size (axisymmetric,
        :func:`~symrv.autorotation.coefficients.axisymmetric_inertia`).
    kind : str
        Motion type.
    velocity0, altitude0, gamma0 : float
        Entry speed (m/s), altitude (m), flight-path angle (rad, negative down).
    CN_pi2, CA_pi : float
        Normal force at 90° and axial force at 180° (drag of the tail-first body).
    CM_pi2, CMq : float, optional
        Pitching moment at 90° and pitch damping (tumbling).
    spin : LargeAngleMoments or None
        Spin coefficients of the autorotative re-entry: a flap spin
        (``CMp_pi2 = 0``, ``CMzo ≠ 0``, law ``"magnus"``).
    mach_end : float, optional
        Final Mach number.
    output_step : float, optional
        Time between output points, s (the end point is the Mach crossing).
    rtol, atol : float, optional
        CVODES tolerances.

    Returns
    -------
    ReentryResult
        The trajectory.

    Examples
    --------
    >>> import math
    >>> import symrv
    >>> from symrv.autorotation import reentry_trajectory
    >>> booster = symrv.load_vehicle("brunk_booster")
    >>> r = reentry_trajectory(booster, "tail_first", velocity0=2106.2, altitude0=58217.0,
    ...                        gamma0=math.radians(-30.0), CN_pi2=6.577, CA_pi=1.06)
    >>> round(r.maxima()["q_max"] / 47.880259)  # lb/ft²
    3276
    """
    if kind not in KINDS:
        raise ValueError(f"reentry_trajectory.kind = {kind!r}: expected one of {KINDS}")
    if kind == "autorotative":
        _check_flap_spin(spin)
    Ix, I = axisymmetric_inertia(vehicle)  # noqa: E741 - the report's transverse inertia
    V0 = real_value("reentry_trajectory", "velocity0", velocity0, "m/s", positive=True)
    h0 = real_value("reentry_trajectory", "altitude0", altitude0, "m")
    g0 = real_value("reentry_trajectory", "gamma0", gamma0, "rad")
    M_end = real_value("reentry_trajectory", "mach_end", mach_end, positive=True)
    dt = real_value("reentry_trajectory", "output_step", output_step, "s", positive=True)
    moments = spin if kind == "autorotative" else None
    values = {
        "m": vehicle.mass,
        "S": float(vehicle.S),
        "d": vehicle.d,
        "It": I,
        "Ix": Ix,
        "g": STANDARD_GRAVITY,
        "CN_pi2": real_value("reentry_trajectory", "CN_pi2", CN_pi2),
        "CA_pi": real_value("reentry_trajectory", "CA_pi", CA_pi),
        "CM_pi2": moments.CM_pi2 if moments else real_value("reentry_trajectory", "CM_pi2", CM_pi2),
        "CMq": moments.CMq if moments else real_value("reentry_trajectory", "CMq", CMq),
        "Cnr": moments.Cnr if moments else 0.0,
        "CMpr": moments.CMpr if moments else 0.0,
        "CMzo": moments.CMzo if moments else 0.0,
    }
    dae, f_alpha, names = _entry_model(kind)
    par = [values[n] for n in names]
    x0 = [h0, V0, g0] + ([g0 + 0.5 * math.pi, 0.0] if kind == "tumbling" else [])
    t, X = _integrate_to_mach(dae, np.array(x0), par, M_end, dt, rtol, atol)
    h, V = X[0], X[1]
    lo, hi = DENSITY_RANGE
    rho = np.asarray(atmosphere.density(np.clip(h, lo, hi)), dtype=float)
    n = t.size
    alpha = np.array(f_alpha.map(n)(X, np.tile(np.array(par)[:, None], (1, n)), rho)).ravel()
    return ReentryResult(
        kind=kind,
        t=t,
        altitude=h,
        velocity=V,
        alpha=alpha,
        dynamic_pressure=0.5 * rho * V**2,
        heating=np.sqrt(rho) * V**3,
    )


def _check_flap_spin(spin: Any) -> None:
    if not isinstance(spin, LargeAngleMoments):
        raise ValueError(
            f"reentry_trajectory.spin = {spin!r}: the autorotative re-entry needs the "
            "spin coefficients (C_nr, C_Mzo, C_Mπ/2) as LargeAngleMoments"
        )
    if spin.CMp_pi2 != 0.0:
        raise ValueError(
            f"LargeAngleMoments.CMp_pi2 = {spin.CMp_pi2!r}: the autorotative re-entry "
            "follows the steady flap spin (seed 003 Eqs. 3-4), 0 expected"
        )
    if spin.CMzo == 0.0:
        raise ValueError(
            "LargeAngleMoments.CMzo = 0.0: the flap spin of the autorotative re-entry needs "
            "a flap yawing moment (non-zero expected)"
        )
    if spin.alpha_law != "magnus":
        raise ValueError(
            f"LargeAngleMoments.alpha_law = {spin.alpha_law!r}: the autorotative re-entry "
            "uses the closed-form flap attitude of the law 'magnus' (expected)"
        )


def _mach(x: np.ndarray) -> np.ndarray:
    """Mach numbers of states (columns, or one state as a vector); U.S. 1976 speed of sound."""
    X = np.asarray(x, dtype=float).reshape(np.shape(x)[0], -1)
    lo, hi = DENSITY_RANGE
    return X[1] / np.asarray(atmosphere.speed_of_sound(np.clip(X[0], lo, hi)), dtype=float)


def _integrate_to_mach(
    dae: dict[str, Any],
    x0: np.ndarray,
    par: list[float],
    mach_end: float,
    dt: float,
    rtol: float,
    atol: float,
    chunk: int = 500,
) -> tuple[np.ndarray, np.ndarray]:
    """Output every ``dt`` until the Mach number falls to ``mach_end`` (or :data:`T_MAX`)."""
    opts = {"abstol": atol, "reltol": rtol, "max_num_steps": 1_000_000}
    grid = np.arange(1, chunk + 1) / chunk
    step_many = casadi.integrator("reentry", "cvodes", dae, 0.0, grid, opts)
    step_one = casadi.integrator("reentry_to", "cvodes", dae, 0.0, 1.0, opts)
    times, states = [0.0], [x0]
    t, x = 0.0, x0
    if _mach(x0)[0] <= mach_end:
        raise ValueError(
            f"reentry_trajectory: the entry Mach number {_mach(x0)[0]:.4g} is not above "
            f"mach_end = {mach_end!r}"
        )
    while t < T_MAX:
        X = np.array(step_many(x0=x, p=[*par, chunk * dt])["xf"])
        below = np.nonzero(_mach(X) - mach_end <= 0.0)[0]
        if below.size == 0:
            times += list(t + dt * np.arange(1, chunk + 1))
            states += list(X.T)
            t, x = t + chunk * dt, X[:, -1]
            continue
        k = int(below[0])
        times += list(t + dt * np.arange(1, k + 1))
        states += list(X[:, :k].T)
        start = states[-1]

        def excess(tau: float, start: np.ndarray = start) -> float:
            end = np.array(step_one(x0=start, p=[*par, tau])["xf"])
            return float(_mach(end)[0] - mach_end)

        tau = optimize.brentq(excess, 1e-9 * dt, dt, xtol=1e-12, rtol=1e-14)
        times.append(times[-1] + tau)
        states.append(np.array(step_one(x0=start, p=[*par, tau])["xf"]).ravel())
        break
    return np.array(times), np.array(states).T
