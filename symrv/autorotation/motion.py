"""Motion histories of a spinning body at large angle of attack (seed 003 §IV, App. II).

* :func:`simulate_large_angle` -- the large-angle 6-DOF with the report's power-series
  aerodynamics: the equations of :func:`symrv.symbolic.fixed_plane.large_angle_equations`
  compiled through :mod:`symrv.numeric.bridge` and integrated by CasADi's CVODES.  (The
  simulator :func:`symrv.simulate.six_dof` integrates the linear
  :class:`~symrv.model.Aero` model, which cannot carry the power series in α nor moments
  about the cross-flow axes.)
* :func:`settled_average` -- time averages once the spin has settled (Fig. 15).
* :func:`oscillation_fit` -- a curve fit of the damping and frequency of a decaying
  oscillation (Table V).
"""

from __future__ import annotations

__all__ = ["SpinHistory", "oscillation_fit", "settled_average", "simulate_large_angle"]

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import casadi
import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.autorotation.coefficients import LargeAngleMoments, SeriesAero, axisymmetric_inertia
from symrv.cache import derived
from symrv.model import STANDARD_GRAVITY, Vehicle

if TYPE_CHECKING:
    from scipy import signal

    from symrv.numeric import bridge
else:
    signal = lazy_import("scipy.signal")
    bridge = lazy_import("symrv.numeric.bridge")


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
def _six_dof_function() -> tuple[Any, Any, tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
    """CVODES problem, output function, output, state and parameter names."""
    eq = symbolic.fixed_plane.large_angle_equations()
    x = casadi.SX.sym("x", len(eq.state))
    par = casadi.SX.sym("par", len(eq.parameters))
    mapping = {
        **{s: x[i] for i, s in enumerate(eq.state)},
        **{s: par[i] for i, s in enumerate(eq.parameters)},
    }
    rhs = bridge.to_sx(eq.rhs, mapping)
    names = tuple(eq.outputs)
    out = casadi.vertcat(*[bridge.to_sx(eq.outputs[n], mapping) for n in names])
    f_out = casadi.Function("outputs", [x, par], [out], ["x", "par"], ["y"])
    dae = {"x": x, "p": par, "ode": rhs}
    state_names = tuple(str(s) for s in eq.state)
    return dae, f_out, names, state_names, symbolic.fixed_plane.PARAMETER_NAMES


def simulate_large_angle(
    vehicle: Vehicle,
    moments: LargeAngleMoments,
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
    vehicle : Vehicle
        Mass properties and size (axisymmetric,
        :func:`~symrv.autorotation.coefficients.axisymmetric_inertia`).
    moments : LargeAngleMoments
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

    Examples
    --------
    >>> import symrv
    >>> from symrv.autorotation import LargeAngleMoments, SeriesAero, simulate_large_angle
    >>> cone = symrv.load_vehicle("brunk_cone_cylinder")
    >>> moments = LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CM_pi2=0.071, CMp_pi2=14.14)
    >>> series = SeriesAero(CN1=7.55, CN3=-1.25, CN5=0.057)
    >>> h = simulate_large_angle(cone, moments, series, 0.0948, theta0=0.1427, r0=-26.66,
    ...                          p0=98.3, velocity0=75.0, t_end=1.0, n_out=101)
    >>> round(float(h.states["r_fp"][-1]), 2)
    -26.66
    """
    Ix, I = axisymmetric_inertia(vehicle)  # noqa: E741 - the report's transverse inertia
    dae, f_out, names, state_names, parameter_names = _six_dof_function()
    a3, a5 = series.CN3 / series.CN1, series.CN5 / series.CN1
    values = {
        "m": vehicle.mass,
        "It": I,
        "Ix": Ix,
        "d": vehicle.d,
        "S": float(vehicle.S),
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
        "CM": moments.CM_pi2,
        "CMp": moments.CMp_pi2,
        "Cnr": moments.Cnr,
        "CMq": moments.CMq,
        "CMpr": moments.CMpr,
        "CMzo": moments.CMzo,
        "k_q": k_q,
    }
    flag = 1.0 if moments.alpha_law == "all" else 0.0
    values.update({"sCnr": flag, "sCMq": flag, "sCMpr": flag, "sCMzo": flag})
    par = np.array([values[n] for n in parameter_names], dtype=float)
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

    Examples
    --------
    >>> import numpy as np
    >>> from symrv.autorotation import SpinHistory, settled_average
    >>> t = np.linspace(0.0, 2.0, 201)
    >>> ones = np.ones_like(t)
    >>> h = SpinHistory(t, {"theta": 0 * t, "r_fp": 2 * ones, "alpha": ones, "speed": ones})
    >>> settled_average(h, 1.0)["psidot"]
    2.0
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


def oscillation_fit(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Curve fit of the damping exponent and frequency of a decaying oscillation (seed 003 Table V).

    A fit to a history, not a derived result.  The report took the damping of the θ
    oscillation and its frequency from the 6-DOF histories; here the damping is the slope
    of a least-squares straight line through the logarithms of successive peak-to-trough
    half-amplitudes (extrema refined by a parabola through three samples), the frequency
    2π over the mean peak spacing.

    Parameters
    ----------
    t, y : numpy.ndarray
        Uniformly sampled history with at least four oscillation periods.

    Returns
    -------
    tuple of float
        ``(Re λ, Im λ)`` in 1/s and rad/s.

    Examples
    --------
    >>> import numpy as np
    >>> from symrv.autorotation import oscillation_fit
    >>> t = np.linspace(0.0, 10.0, 2001)
    >>> [round(x, 6) for x in oscillation_fit(t, np.exp(-0.3 * t) * np.cos(5.0 * t))]
    [-0.3, 5.0]
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    peaks, _ = signal.find_peaks(y)
    troughs, _ = signal.find_peaks(-y)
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
