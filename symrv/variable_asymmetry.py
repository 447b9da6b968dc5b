r"""Variable asymmetries, numerically: a mass in a race and a rotating flap (thesis Ch. IV–V).

The derivations are symbolic, in :mod:`symrv.symbolic.ball_race` (the ball's
equilibria, characteristic polynomial, real-``N`` regions, running rate and
physical coefficients) and :mod:`symrv.symbolic.flap` (App. C); this module
compiles them once through :mod:`symrv.numeric.bridge` and evaluates them.

**At a frozen flight condition**: :func:`ball_condition` (the structure
coefficients ``λ``, ``μ``, ``θ_T``, ``H``, ``K``, ``c_h``, ``E``, ``F`` of
a vehicle, ball and condition), :func:`ball_equilibria` (both branches, the
necessary condition, the full polynomial, its Routh verdict and roots) and
:func:`running_ball`.

**In ratio form**: :func:`ratio_parameters`, :func:`ratio_equilibria`,
:func:`real_N_boundaries` and :func:`max_damping_with_real_N` evaluate the
branch solution over arrays of ``λ``, ``μ`` for a fixed vehicle and ball:
``θ_T = θ_TR/(C + iD)`` and ``h_0 = h_a + h_b λ²`` (thesis Figs. 5–6 depend
on nothing else).  :func:`flap_equilibria` is the flap's (C-4/C-5).

The numerical reference is :func:`symrv.numeric.models.ball_state_equilibrium`
and :func:`~symrv.numeric.models.ball_state_jacobian` (unreduced, frozen
``V``, ``ρ``, ``p``).
"""

from __future__ import annotations

__all__ = [
    "BallCondition",
    "BallEquilibrium",
    "RatioParameters",
    "RunningBall",
    "ball_condition",
    "ball_equilibria",
    "flap_equilibria",
    "max_damping_with_real_N",
    "ratio_equilibria",
    "ratio_parameters",
    "real_N_boundaries",
    "running_ball",
]

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import BALL, check_ball

if TYPE_CHECKING:  # imported on first use: SymPy and the derivations on a cache miss
    import sympy as sp
    from scipy import integrate

    from symrv import stability
    from symrv.numeric import bridge
else:
    sp = lazy_import("sympy")
    integrate = lazy_import("scipy.integrate")
    stability = lazy_import("symrv.stability")
    bridge = lazy_import("symrv.numeric.bridge")

# --- Compiled coefficients of vehicle, ball and flight ---------------------------------------
_VEHICLE_FIELDS = tuple(
    "m Ix It d S CA CN_alpha Cm_alpha Cm_q Cm_p_beta Cm0 Cn0 CY0 CZ0 y_cg z_cg".split()
)
_BALL_FIELDS = ("m_b", "x_b", "rho_b", "h_b")
_FLIGHT_FIELDS = ("qbar", "V", "p")
_OUTPUTS = tuple(
    "lam mu p_cr beta_T alpha_T H h0 K c_h E_R E_I F_R F_I omega2 beta_TR alpha_TR h_a "
    "h_b I_A C_Mtheta".split()
)

#: The complex coefficients of :func:`symrv.symbolic.ball_race.physical_coefficients` and
#: the outputs that carry their real and imaginary parts (CasADi is real).
_COMPLEX = {
    "theta_T": ("beta_T", "alpha_T"),
    "E": ("E_R", "E_I"),
    "F": ("F_R", "F_I"),
    "theta_TR": ("beta_TR", "alpha_TR"),
}


@derived("the compiled ball coefficients (thesis Ch. IV)")
def _compiled_coefficients():
    coeffs = symbolic.ball_race.physical_coefficients()
    real = {k: v for k, v in coeffs.items() if k not in _COMPLEX}
    for name, (re_name, im_name) in _COMPLEX.items():
        real[re_name], real[im_name] = bridge.split_complex(coeffs[name])
    S = symbolic.symbols.SYM
    inputs = {
        "vehicle": [S[n] for n in _VEHICLE_FIELDS],
        "ball": [S[n] for n in _BALL_FIELDS],
        "flight": [S[n] for n in _FLIGHT_FIELDS],
    }
    outputs = {"out": sp.Matrix([real[k] for k in _OUTPUTS])}
    return bridge.to_casadi(outputs, inputs, name="ball_coefficients")


def _vehicle_values(vehicle: Vehicle) -> list[float]:
    a = vehicle.aero
    symmetric = (
        vehicle.Iy == vehicle.Iz
        and vehicle.Jxy == vehicle.Jxz == vehicle.Jyz == 0
        and a.CY_beta == a.CZ_alpha == -a.CN_alpha
        and a.Cn_beta == -a.Cm_alpha
        and a.Cn_r == a.Cm_q
        and a.Cn_p_alpha == a.Cm_p_beta
        and a.Cm_alphadot == 0
        and a.Cn_betadot == 0
    )
    if not symmetric:
        raise ValueError(
            "the thesis's ball analysis (Ch. IV) needs the thesis vehicle: principal axes, "
            "I_Y = I_Z, axisymmetric aerodynamics and no alphadot damping"
        )
    # the mass properties and geometry by name; the rest are the aerodynamic coefficients
    body = {"m": vehicle.mass, "Ix": vehicle.Ix, "It": vehicle.Iy, "d": vehicle.d, "S": vehicle.S}
    values = {**body, "y_cg": vehicle.y_cg, "z_cg": vehicle.z_cg}
    values |= {n: getattr(a, n) for n in _VEHICLE_FIELDS if n not in values}
    return [float(values[n]) for n in _VEHICLE_FIELDS]


def _ball_values(vehicle: Vehicle, ball: Any) -> list[float]:

    params = np.asarray(ball.parameters() if hasattr(ball, "parameters") else ball, dtype=float)
    if params.shape != (4,):
        raise ValueError(
            f"ball = {ball!r}: expected a symrv.simulate.Ball or (m_b, x_b, rho_b, h_b)"
        )
    b = BALL.unpack(params)
    check_ball(vehicle, b["m_b"], b["rho_b"], b["h_b"])
    return [float(v) for v in params]


# --- Numeric: frozen-condition coefficients and equilibria -----------------------------------
@dataclass(frozen=True)
class BallCondition:
    """Coefficients of the reduced ball model at a frozen flight condition (thesis Ch. IV).

    Attributes
    ----------
    lam, mu, p_cr : float
        Roll-rate ratio, damping parameter and critical roll rate of vehicle
        + ball (4-16; ``p_cr`` with the sign of ``p``).
    C, D : float
        ``1 − λ²`` and ``μλ``.
    theta_T : complex
        Resident trim ``β_T + iα_T`` (4-25/4-26).
    H, h0 : float
        Ball trim factor and ``h_0 = H(C² + D²)``.
    K : float
        Ball stiffness ``x_b p² − C_Nα q'S/m``, m/s² (4-23).
    c_h : float
        Race damping per unit reduced mass (with the race-friction roll),
        m/s per rad/s.
    rho_b : float
        Race radius, m.
    E, F : complex
        Coefficients of the system's angle-of-attack equation (1/s, 1/s²).
    omega2 : float
        ``F`` at ``p = 0``, 1/s².
    """

    lam: float
    mu: float
    p_cr: float
    C: float
    D: float
    theta_T: complex
    H: float
    h0: float
    K: float
    c_h: float
    rho_b: float
    E: complex
    F: complex
    omega2: float

    @property
    def N_squared(self) -> float:
        """``α_T² + β_T² − H²D²`` (thesis Eq. 4-28)."""
        return abs(self.theta_T) ** 2 - (self.H * self.D) ** 2


def _evaluate(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> dict[str, float]:
    f = _compiled_coefficients()
    p = float(condition.roll_rate)
    if not p > 0:
        raise ValueError(
            f"roll_rate = {p!r}: the ball analysis is written for p > 0 (λ = p/p_cr > 0, "
            "μ > 0); for p < 0 mirror the vehicle and the ball"
        )
    if not condition.density > 0:
        raise ValueError("p_cr vanishes in vacuum (density 0): λ is undefined")
    flight = [condition.dynamic_pressure, condition.velocity, p]
    out = np.array(f(_vehicle_values(vehicle), _ball_values(vehicle, ball), flight)).ravel()
    values = dict(zip(_OUTPUTS, (float(v) for v in out), strict=True))
    if not np.isfinite(values["p_cr"]) or values["p_cr"] <= 0:
        raise ValueError("vehicle + ball is statically unstable (system C_Mθ ≥ 0): p_cr imaginary")
    return values


def ball_condition(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> BallCondition:
    """Evaluate the reduced ball model's coefficients (thesis Eqs. 4-15..4-30).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (principal axes, ``I_Y = I_Z``, axisymmetric
        aerodynamics, thesis Ch. IV).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)`` (kg, m, m, N·s).
    condition : FlightCondition
        Frozen speed, density and roll rate (``p ≠ 0``).

    Returns
    -------
    BallCondition
        ``λ, μ, θ_T, H, K, c_h, E, F`` … at the condition.

    Raises
    ------
    ValueError
        For a non-thesis vehicle, bad ball parameters, ``p = 0``, vacuum or a
        statically unstable system.

    Examples
    --------
    >>> from symrv.variable_asymmetry import ball_condition
    >>> import symrv
    >>> vehicle = symrv.load_vehicle("thesis_table1")
    >>> ball = (0.01 * vehicle.mass, -0.762, 0.3048, 1.33)  # m_b, x_b, rho_b, h_b (SI)
    >>> cond = symrv.FlightCondition.from_altitude(30000.0, 7300.0, 20.0, atmosphere="exponential")
    >>> c = ball_condition(vehicle, ball, cond)
    >>> round(c.lam, 4), round(c.mu, 4), round(c.N_squared, 5)
    (1.4355, 0.1222, 0.00308)
    """
    v = _evaluate(vehicle, ball, condition)
    lam, mu = v["lam"], v["mu"]
    return BallCondition(
        lam=lam,
        mu=mu,
        p_cr=v["p_cr"],
        C=1 - lam**2,
        D=mu * lam,
        theta_T=complex(v["beta_T"], v["alpha_T"]),
        H=v["H"],
        h0=v["h0"],
        K=v["K"],
        c_h=v["c_h"],
        rho_b=float(_ball_values(vehicle, ball)[2]),
        E=complex(v["E_R"], v["E_I"]),
        F=complex(v["F_R"], v["F_I"]),
        omega2=v["omega2"],
    )


@dataclass(frozen=True)
class BallEquilibrium:
    """One ball equilibrium and its stability (thesis Eqs. 4-24..4-31, 5-1).

    Attributes
    ----------
    branch : int
        Sign of ``N`` (+1, −1).
    N, theta_prime : float
        ``N`` and ``θ' = HC + N`` (signed amplitude, rad).
    phi : float
        Ball angle, rad, in ``(−π, π]``.
    alpha, beta : float
        ``α_eq``, ``β_eq`` (4-27/4-28), rad.
    stiffness : float
        ``dR_M/dφ|_eq = −KN`` (4-31), m/s².
    necessary : bool
        ``−KN > 0``: the thesis's necessary condition.
    coefficients : numpy.ndarray
        Characteristic polynomial (:func:`symrv.symbolic.ball_race.characteristic_polynomial`),
        highest power first.
    roots : numpy.ndarray
        Its roots (1/s), sorted by real part then imaginary part.
    stable : bool
        Routh's verdict (exact, :func:`symrv.stability.is_stable`).
    hurwitz : tuple of float
        The Hurwitz conditions (all > 0 ⇔ stable).
    """

    branch: int
    N: float
    theta_prime: float
    phi: float
    alpha: float
    beta: float
    stiffness: float
    necessary: bool
    coefficients: np.ndarray = field(repr=False)
    roots: np.ndarray = field(repr=False)
    stable: bool
    hurwitz: tuple[float, ...] = field(repr=False)

    def state_guess(self, roll_rate: float) -> np.ndarray:
        """Initial guess ``(α, β, q, r, φ_b, φ̇_b)`` for the unreduced equilibrium.

        Parameters
        ----------
        roll_rate : float
            ``p``, rad/s (``q ≅ βp``, ``r ≅ αp``, thesis Eq. 4-22).

        Returns
        -------
        numpy.ndarray
            Guess for :func:`symrv.numeric.models.ball_state_equilibrium`.
        """
        return np.array(
            [self.alpha, self.beta, roll_rate * self.beta, roll_rate * self.alpha, self.phi, 0.0]
        )


@derived("the compiled ball characteristic polynomial (thesis App. C)")
def _compiled_polynomial():

    y = symbolic.symbols.structure_symbols()
    cp = symbolic.ball_race.characteristic_polynomial()
    names = ("lam", "mu", "H", "K", "theta_p", "omega2", "E_R", "E_I", "c_h", "rho_b")
    return bridge.to_casadi(
        {"c": sp.Matrix(cp.coefficients)}, {n: y[n] for n in names}, name="ball_characteristic"
    )


def _polynomial_coefficients(cond: BallCondition, theta_p: float) -> np.ndarray:
    c = _compiled_polynomial()(
        cond.lam,
        cond.mu,
        cond.H,
        cond.K,
        theta_p,
        cond.omega2,
        cond.E.real,
        cond.E.imag,
        cond.c_h,
        cond.rho_b,
    )
    return np.array(c).ravel()


def _sorted_roots(coeffs: np.ndarray) -> np.ndarray:
    r = np.roots(coeffs)
    return r[np.lexsort((r.imag, r.real))]


def ball_equilibria(
    vehicle: Vehicle, ball: Any, condition: FlightCondition
) -> tuple[BallEquilibrium, ...]:
    """Both ball equilibria and their stability at a frozen condition (thesis 4-24..4-31).

    ``N = ±(θ_T² − H²D²)^½`` (:func:`~symrv.symbolic.ball_race.equilibrium_solution`), the position
    from ``e^{iφ} = θ_T(N − iHD)/|θ_T|²``, the amplitude ``θ' = HC + N``; the
    necessary condition ``−KN > 0`` (4-31) and the full characteristic
    polynomial (:func:`~symrv.symbolic.ball_race.characteristic_polynomial`) with its exact Routh
    verdict and roots.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle, :func:`ball_condition`).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.
    condition : FlightCondition
        Frozen speed, density and roll rate.

    Returns
    -------
    tuple of BallEquilibrium
        ``(N < 0, N > 0)``; empty when ``N`` is imaginary (the ball runs,
        :func:`running_ball`).

    Examples
    --------
    >>> from symrv.variable_asymmetry import ball_equilibria
    >>> import symrv
    >>> vehicle = symrv.load_vehicle("thesis_table1")
    >>> ball = (0.01 * vehicle.mass, -0.762, 0.3048, 1.33)  # m_b, x_b, rho_b, h_b (SI)
    >>> cond = symrv.FlightCondition.from_altitude(30000.0, 7300.0, 20.0, atmosphere="exponential")
    >>> [(e.branch, e.necessary, e.stable) for e in ball_equilibria(vehicle, ball, cond)]
    [(-1, False, False), (1, True, False)]
    """
    cond = ball_condition(vehicle, ball, condition)
    n2 = cond.N_squared
    if not n2 >= 0:
        return ()
    D, theta_T = cond.D, cond.theta_T
    out = []
    for sign in (-1, 1):
        N = sign * math.sqrt(n2)
        theta_p = cond.H * cond.C + N
        e_phi = theta_T * complex(N, -cond.H * D) / abs(theta_T) ** 2
        theta = theta_p * e_phi
        coeffs = _polynomial_coefficients(cond, theta_p)
        out.append(
            BallEquilibrium(
                branch=sign,
                N=N,
                theta_prime=theta_p,
                phi=math.atan2(e_phi.imag, e_phi.real),
                alpha=theta.imag,
                beta=theta.real,
                stiffness=-cond.K * N,
                necessary=bool(-cond.K * N > 0),
                coefficients=coeffs,
                roots=_sorted_roots(coeffs),
                stable=bool(stability.is_stable(list(coeffs))),
                hurwitz=tuple(float(h) for h in stability.hurwitz_conditions(list(coeffs))),
            )
        )
    return tuple(out)


# --- Numeric: running ball (N imaginary) -----------------------------------------------------
@dataclass(frozen=True)
class RunningBall:
    """The ball driven round the race when no equilibrium exists (thesis Eqs. 4-20, 4-32, 4-33).

    Attributes
    ----------
    direction : int
        Sign of the ball's mean rate, ``sign(KHD)`` (4-32 corrected).
    rate_overdamped : float
        ``⟨φ̇⟩`` without the ball's inertia
        (:func:`~symrv.symbolic.ball_race.running_rate_expression`), rad/s.
    rate_fast : float
        The light-damping limit ``KHD/c_h``, rad/s.
    rate : float
        ``⟨φ̇⟩`` of the reduced ball equation ``ρφ̈ + c_hφ̇ + R(φ) = 0`` on its
        periodic orbit (integrated), rad/s.
    roll_torque : float
        Mean race-friction roll torque ``ρ_b h_b ⟨φ̇⟩`` on the vehicle, N·m
        (4-20).
    lambda_rate : float
        Its term in ``λ̇``, ``ρ_b h_b ⟨φ̇⟩/(I_x p_cr)`` (4-33 corrected), 1/s.
    """

    direction: int
    rate_overdamped: float
    rate_fast: float
    rate: float
    roll_torque: float
    lambda_rate: float


def _running_orbit_rate(rho: float, c_h: float, K: float, HD: float, theta_T: float) -> float:
    """Mean rate of ``ρφ̈ + c_hφ̇ − K(HD + θ_T sin ψ) = 0`` on its periodic orbit."""

    def rhs(_t, y):
        return [y[1], (K * (HD + theta_T * math.sin(y[0])) - c_h * y[1]) / rho]

    def lap(_t, y):
        return y[0] - target[0]

    lap.direction = 1.0 if K * HD > 0 else -1.0  # type: ignore[attr-defined]
    w0 = K * HD / c_h
    state = [0.0, w0]
    period = 2 * math.pi / abs(w0)
    for _ in range(60):  # laps until the rate at ψ ≡ 0 (mod 2π) repeats
        target = [state[0] + (2 * math.pi if w0 > 0 else -2 * math.pi)]
        sol = integrate.solve_ivp(
            rhs, (0.0, 50 * period), state, events=lap, rtol=1e-11, atol=1e-12, method="DOP853"
        )
        t_lap = float(sol.t_events[0][0])
        new = [float(v) for v in sol.y_events[0][0]]
        converged = abs(new[1] - state[1]) <= 1e-10 * abs(w0)
        state, period = new, t_lap
        if converged:
            break
    return 2 * math.pi / period * (1.0 if w0 > 0 else -1.0)


def running_ball(vehicle: Vehicle, ball: Any, condition: FlightCondition) -> RunningBall | None:
    """The running ball and its race-friction roll torque (thesis Eqs. 4-20, 4-32, 4-33).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.
    condition : FlightCondition
        Frozen speed, density and roll rate.

    Returns
    -------
    RunningBall or None
        ``None`` when ``N`` is real (an equilibrium exists,
        :func:`ball_equilibria`).
    """
    cond = ball_condition(vehicle, ball, condition)
    if cond.N_squared >= 0:
        return None
    _m_b, _x, rho, h = _ball_values(vehicle, ball)
    HD = cond.H * cond.D
    direction = 1 if cond.K * HD > 0 else -1
    over = direction * abs(cond.K) * math.sqrt(HD**2 - abs(cond.theta_T) ** 2) / cond.c_h
    fast = cond.K * HD / cond.c_h
    rate = _running_orbit_rate(rho, cond.c_h, cond.K, HD, abs(cond.theta_T))
    torque = rho * h * rate
    return RunningBall(
        direction=direction,
        rate_overdamped=over,
        rate_fast=fast,
        rate=rate,
        roll_torque=torque,
        lambda_rate=torque / (vehicle.Ix * cond.p_cr),
    )


# --- Numeric: ratio form over arrays (Figs. 5-6) ---------------------------------------------
@dataclass(frozen=True)
class RatioParameters:
    """Vehicle + ball parameters of the ratio form (thesis Figs. 5–6).

    Attributes
    ----------
    theta_TR : complex
        ``θ_T (C + iD) = A_1 + iB_1``, rad (resident asymmetries).
    h_a, h_b : float
        ``h_0 = h_a + h_b λ²``: the c.g. shift × drag and the ball's product
        of inertia terms.
    """

    theta_TR: complex
    h_a: float
    h_b: float


def ratio_parameters(vehicle: Vehicle, ball: Any) -> RatioParameters:
    """Evaluate ``θ_TR``, ``h_a``, ``h_b`` of a vehicle and ball (thesis 4-25/4-26).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle alone (thesis vehicle).
    ball : symrv.simulate.Ball or sequence
        The ball, or ``(m_b, x_b, rho_b, h_b)``.

    Returns
    -------
    RatioParameters
        Independent of the flight condition.
    """
    f = _compiled_coefficients()
    out = np.array(f(_vehicle_values(vehicle), _ball_values(vehicle, ball), [1.0, 1.0, 1.0]))
    v = dict(zip(_OUTPUTS, out.ravel(), strict=True))
    return RatioParameters(
        theta_TR=complex(v["beta_TR"], v["alpha_TR"]), h_a=float(v["h_a"]), h_b=float(v["h_b"])
    )


@derived("the compiled ball ratio functions (thesis)")
def _compiled_ratio():

    y = symbolic.symbols.structure_symbols()
    sol = symbolic.ball_race.equilibrium_solution()
    sub = symbolic.ball_race.ratio_substitution()
    C, D = symbolic.ball_race.trim_denominator()
    outputs = {"N2": sp.expand(sol.N_squared.xreplace(sub))}
    for b in sol.branches:
        tag = "p" if b["sign"] > 0 else "m"
        outputs[f"cos_{tag}"] = b["cos"].xreplace(sub)
        outputs[f"sin_{tag}"] = b["sin"].xreplace(sub)
        outputs[f"thp_{tag}"] = b["theta_p"].xreplace(sub)
    outputs["theta_T"] = sp.sqrt(sub[y["beta_T"]] ** 2 + sub[y["alpha_T"]] ** 2)
    outputs["beta_T"], outputs["alpha_T"] = sub[y["beta_T"]], sub[y["alpha_T"]]
    outputs["HD"] = sub[y["H"]] * D
    outputs["HC"] = sub[y["H"]] * C
    names = ("lam", "mu", "beta_TR", "alpha_TR", "h_a", "h_b", "N")
    return bridge.to_casadi(outputs, {n: y[n] for n in names}, name="ball_ratio")


def ratio_equilibria(
    lam: Any, mu: Any, params: RatioParameters, branch: int = 1
) -> dict[str, np.ndarray]:
    """Ball equilibria over arrays of ``λ``, ``μ`` (thesis Figs. 5–6, Eqs. 4-27/4-28).

    Parameters
    ----------
    lam, mu : float or array
        Roll-rate ratio (> 0) and damping parameter (broadcast together).
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).
    branch : int, optional
        Sign of ``N`` (+1: the branch 4-31 allows for ``K < 0``).

    Returns
    -------
    dict of numpy.ndarray
        ``N2``; ``theta_prime`` (signed amplitude), ``amplitude_ratio``
        (``|θ_eq|/|θ_T|``), ``phase_shift`` (``φ_T − φ_eq`` of the angle of
        attack, rad in ``(−π, π]``), ``ball_phase`` (``φ_ball − φ_T``, rad)
        and ``theta_T`` (``|θ_T|``); NaN where ``N`` is imaginary.

    Examples
    --------
    >>> from symrv.variable_asymmetry import ratio_equilibria, ratio_parameters
    >>> import symrv
    >>> vehicle = symrv.load_vehicle("thesis_table1")
    >>> ball = (0.01 * vehicle.mass, -0.762, 0.3048, 1.33)  # m_b, x_b, rho_b, h_b (SI)
    >>> r = ratio_equilibria([0.5, 2.5], 0.3, ratio_parameters(vehicle, ball))
    >>> [round(float(x), 4) for x in r["amplitude_ratio"]]
    [1.2884, 1.5362]
    """
    lam_a, mu_a = np.broadcast_arrays(np.asarray(lam, float), np.asarray(mu, float))
    shape = lam_a.shape
    lam_f, mu_f = lam_a.ravel(), mu_a.ravel()
    n = lam_f.size
    f = _compiled_ratio()
    tag = "p" if branch > 0 else "m"
    fm = f.map(n)
    base = [
        lam_f[None, :],
        mu_f[None, :],
        np.full((1, n), params.theta_TR.real),
        np.full((1, n), params.theta_TR.imag),
        np.full((1, n), params.h_a),
        np.full((1, n), params.h_b),
    ]
    inputs = dict(zip(("lam", "mu", "beta_TR", "alpha_TR", "h_a", "h_b"), base, strict=True))
    N2 = np.array(fm.call({**inputs, "N": np.zeros((1, n))})["N2"]).ravel()
    with np.errstate(invalid="ignore"):
        N = branch * np.sqrt(N2)
    res = fm.call({**inputs, "N": N[None, :]})
    get = {k: np.array(v).ravel() for k, v in res.items()}
    thp = get[f"thp_{tag}"]
    cos_b, sin_b = get[f"cos_{tag}"], get[f"sin_{tag}"]
    tT = get["theta_T"]
    phi_T = np.arctan2(get["alpha_T"], get["beta_T"])
    ball_phase = np.angle(np.exp(1j * (np.arctan2(sin_b, cos_b) - phi_T)))
    aoa = np.arctan2(thp * sin_b, thp * cos_b)
    phase = np.angle(np.exp(1j * (phi_T - aoa)))
    out = {
        "N2": N2,
        "theta_prime": thp,
        "amplitude_ratio": np.abs(thp) / tT,
        "phase_shift": phase,
        "ball_phase": ball_phase,
        "theta_T": tT,
    }
    bad = ~(N2 >= 0)
    for k in ("theta_prime", "amplitude_ratio", "phase_shift", "ball_phase"):
        out[k] = np.where(bad, np.nan, out[k])
    return {k: v.reshape(shape) for k, v in out.items()}


@derived("the compiled real-N coefficients (thesis)")
def _real_N_coefficients():

    y = symbolic.symbols.structure_symbols()
    poly = sp.Poly(symbolic.ball_race.real_N_polynomial(), y["lam"])
    coeffs = sp.Matrix(poly.all_coeffs())
    names = ("mu", "beta_TR", "alpha_TR", "h_a", "h_b")
    return bridge.to_casadi({"c": coeffs}, {n: y[n] for n in names}, name="real_N_polynomial")


def real_N_boundaries(mu: float, params: RatioParameters, lam_max: float = 10.0) -> np.ndarray:
    """End points of the ``λ`` regions with real ``N`` (thesis Figs. 5–6 asterisks).

    Parameters
    ----------
    mu : float
        Damping parameter.
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).
    lam_max : float, optional
        Largest ``λ`` of interest.

    Returns
    -------
    numpy.ndarray
        Sorted positive roots of :func:`~symrv.symbolic.ball_race.real_N_polynomial`
        below ``lam_max`` (simple roots: ``N²`` changes sign there).
    """
    c = np.array(
        _real_N_coefficients()(
            mu, params.theta_TR.real, params.theta_TR.imag, params.h_a, params.h_b
        )
    ).ravel()
    c = np.trim_zeros(c, "f")
    r = np.roots(c)
    tol = 1e-9 * max(1.0, float(np.max(np.abs(r)))) if r.size else 0.0
    real = np.sort(r[(np.abs(r.imag) <= tol) & (r.real > 0)].real)
    return real[real < lam_max]


def max_damping_with_real_N(lam: Any, params: RatioParameters) -> np.ndarray:
    """Largest ``μ`` with a real ``N`` at ``λ`` (thesis Ch. VI, Figs. 5–6).

    Parameters
    ----------
    lam : float or array
        Roll-rate ratio.
    params : RatioParameters
        Vehicle + ball (:func:`ratio_parameters`).

    Returns
    -------
    numpy.ndarray
        ``μ_max`` (:func:`~symrv.symbolic.ball_race.max_damping_expression`); ``inf`` where ``h_0² ≤
        |θ_TR|²`` (real ``N`` for every ``μ``).
    """
    lam = np.asarray(lam, float)
    h0 = params.h_a + params.h_b * lam**2
    t2 = abs(params.theta_TR) ** 2
    C = 1 - lam**2
    with np.errstate(divide="ignore", invalid="ignore"):
        m2 = t2 * C**2 / (lam**2 * (h0**2 - t2))
    return np.where(h0**2 > t2, np.sqrt(np.where(m2 > 0, m2, 0.0)), np.inf)


# --- Numeric: flap ---------------------------------------------------------------------------
@derived("the compiled flap functions (thesis)")
def _compiled_flap():

    y = symbolic.symbols.structure_symbols()
    sol = symbolic.flap.flap_equilibrium_solution()
    outputs = {"Nf2": sol.Nf_squared}
    for b in sol.branches:
        tag = "p" if b["sign"] > 0 else "m"
        outputs[f"cos_{tag}"] = b["cos"]
        outputs[f"sin_{tag}"] = b["sin"]
        outputs[f"amp_{tag}"] = b["amplitude"]
    names = ("lam", "mu", "beta_T", "alpha_T", "C_Tf", "phi_f", "N_f")
    return bridge.to_casadi(
        {k: sp.sympify(v) for k, v in outputs.items()},
        {n: y[n] for n in names},
        name="flap_equilibria",
    )


def flap_equilibria(
    lam: float, mu: float, theta_T: complex, C_Tf: float, phi_f: float
) -> tuple[dict[str, float], ...]:
    """Flap equilibria (thesis Eqs. C-4/C-5 corrected) for given ratios.

    Parameters
    ----------
    lam, mu : float
        Roll-rate ratio and damping parameter.
    theta_T : complex
        Resident trim ``β_T + iα_T`` at ``λ``.
    C_Tf : float
        ``C_Mf/(C_Mθ(C² + D²))`` (non-zero).
    phi_f : float
        Phase of the flap moment from the flap position, rad.

    Returns
    -------
    tuple of dict
        ``(N_f < 0, N_f > 0)`` with ``N_f``, ``amplitude`` (signed ``|θ|``,
        ``C_Tf(C sin φ_f − D cos φ_f + N_f)``), ``beta``, ``alpha``, ``phi``
        (flap position, rad); empty when ``N_f`` is imaginary.

    Examples
    --------
    >>> import math
    >>> from symrv.variable_asymmetry import flap_equilibria
    >>> eqs = flap_equilibria(0.5, 0.1, complex(0.01, 0.02), 0.013, math.pi / 2)
    >>> [(round(e["N_f"], 6), round(e["amplitude"], 6)) for e in eqs]
    [(-1.719325, -0.012601), (1.719325, 0.032101)]
    """
    f = _compiled_flap()
    args = [float(lam), float(mu), theta_T.real, theta_T.imag, float(C_Tf), float(phi_f)]
    nf2 = float(f(*args, 0.0)[0])
    if not nf2 >= 0:
        return ()
    out = []
    for sign, tag in ((-1, "m"), (1, "p")):
        nf = sign * math.sqrt(nf2)
        names = ("lam", "mu", "beta_T", "alpha_T", "C_Tf", "phi_f", "N_f")
        res = f.call(dict(zip(names, [*args, nf], strict=True)))
        c, s_, amp = (float(res[f"{k}_{tag}"]) for k in ("cos", "sin", "amp"))
        out.append(
            {
                "N_f": nf,
                "amplitude": amp,
                "beta": amp * c,
                "alpha": amp * s_,
                "phi": math.atan2(s_, c),
            }
        )
    return tuple(out)
