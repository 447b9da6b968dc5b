"""The cases of the simulator checks, and the references that do not use the simulator.

Shared by the report's simulator section and
``tests/reference/test_simulation_theory.py``, so that both speak about the same
vehicles, flight conditions and initial states:

1. frozen conditions, small perturbation (:func:`frozen_case`), and a
   multichannel matrix-pencil fit of damped exponentials
   (:func:`matrix_pencil`, NumPy only) to read decay rates and frequencies off
   an integrated record;
2. asymmetric vehicles for the settled trim (:func:`trim_vehicles`);
3. seed 004 Fig. 4: the RVRTV with the static-moment asymmetry ``G``
   (:func:`vehicle_with_G`) on the paper's reference entry
   (:func:`fig4_initial`);
4. seed 000 Eq. 21: the printed amplitude and period (:func:`eq21_printed`),
   the exact extreme of the roll rate from the energy and momentum integrals
   (:func:`exact_roll_extreme`) and the torque-free run (:func:`eq21_case`);
5. torque-free motion of a triaxial body with products of inertia
   (:func:`conservation_vehicle`, the run :func:`conservation_case`), and the
   body → Earth rotation of a quaternion (:func:`rotation_matrices`).

What the report and the tests compute from these cases (the runs, the fits,
the trims, the measures of a history) each computes for itself.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import symrv
from symrv.model import FlightCondition, Vehicle
from symrv.simulate import InitialState, Trajectory
from symrv.stability import modes

FT = 0.3048


# ---------------------------------------------------------------------------
# Fitting damped exponentials (independent of symrv)
# ---------------------------------------------------------------------------
def matrix_pencil(
    t: np.ndarray,
    channels: Sequence[np.ndarray],
    *,
    rel_tol: float = 1e-4,
    max_order: int = 8,
    pencil: int = 40,
) -> np.ndarray:
    """Exponents ``s_k`` of ``y_c(t) = Σ_k a_ck exp(s_k t)`` (multichannel matrix pencil).

    Hua & Sarkar's matrix-pencil method on the stacked Hankel matrices of all
    channels (``pencil`` columns, at most half the record): the model order is the
    number of singular values above ``rel_tol`` times the largest, the
    exponents the logarithms of the eigenvalues of the shift-invariance
    pencil of the dominant right singular vectors, divided by the sample
    interval.

    Parameters
    ----------
    t : numpy.ndarray
        Equally spaced sample times.
    channels : sequence of numpy.ndarray
        Signals sampled at ``t`` that share the exponents.
    rel_tol : float, optional
        Relative singular-value threshold of the model order.
    max_order : int, optional
        Upper bound of the model order.
    pencil : int, optional
        Pencil parameter ``L`` (Hankel columns − 1); the records here are
        noise-free, so a short pencil loses nothing and keeps the SVD small.

    Returns
    -------
    numpy.ndarray
        The exponents (complex, 1/s).
    """
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0]
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0.0):
        raise ValueError("matrix_pencil needs equally spaced samples")
    L = min(pencil, t.size // 2)
    H = np.vstack(
        [np.lib.stride_tricks.sliding_window_view(np.asarray(y, float), L + 1) for y in channels]
    )
    _, sv, vh = np.linalg.svd(H, full_matrices=False)
    order = min(int(np.sum(sv > rel_tol * sv[0])), max_order)
    V = vh[:order].T  # columns span the exponential vectors (1, z, …, z^L)
    z = np.linalg.eigvals(np.linalg.pinv(V[:-1]) @ V[1:])
    return np.log(z.astype(complex)) / dt


def nearest(reference: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """For each reference value, the nearest candidate (complex plane)."""
    candidates = np.asarray(candidates)
    return np.array([candidates[np.argmin(np.abs(candidates - x))] for x in reference])


# ---------------------------------------------------------------------------
# Vehicles
# ---------------------------------------------------------------------------
#: Seed 004's average static-moment slope (−C_mα + C_nβ)/2 (text after Eq. 34).
AVERAGE_SLOPE = 0.31


def rvrtv() -> Vehicle:
    """The catalogue RVRTV (symmetric, C_lp = 0)."""
    return symrv.load_vehicle("rvrtv")


def vehicle_with_G(G: float) -> Vehicle:
    """RVRTV with seed 004's static-moment asymmetry G at the average slope 0.31.

    For ``I_Y = I_Z`` Eq. 12 gives ``G² = −C_mα/C_nβ``; with ``(−C_mα +
    C_nβ)/2 = 0.31`` this is ``−C_mα = 0.62 G²/(1 + G²)``, ``C_nβ = 0.62/(1 +
    G²)`` (G = 1.15: 0.3531, 0.2669; the text's 0.353, 0.267).
    """
    total = 2.0 * AVERAGE_SLOPE
    return rvrtv().replace(
        aero__Cm_alpha=-total * G**2 / (1 + G**2), aero__Cn_beta=total / (1 + G**2)
    )


# ---------------------------------------------------------------------------
# Check 1: frozen small-perturbation modes
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class FrozenCase:
    """A frozen flight condition and the perturbation that excites its modes."""

    vehicle: Vehicle
    altitude: float
    velocity: float
    roll_rate: float
    amplitude: float = 1e-3
    t_end: float = 5.0

    @property
    def condition(self) -> FlightCondition:
        """The frozen condition (US 1976 density)."""
        return FlightCondition.from_altitude(self.altitude, self.velocity, self.roll_rate)


def _band_roll_rate(vehicle: Vehicle, altitude: float, velocity: float, lam_p: float) -> float:
    cond = FlightCondition.from_altitude(altitude, velocity, 1.0)
    return lam_p * modes.critical_frequencies(vehicle, cond).p_crp


#: Names of the frozen conditions of check 1 (:func:`frozen_case`).
FROZEN_CASE_NAMES = (
    "RVRTV, 30 km, 5000 m/s, p = 0",
    "RVRTV, 30 km, 5000 m/s, p = 18.85",
    "G = 1.15, 30 km, 5000 m/s, p = 18.85",
    "G = 1.15, 30 km, 5000 m/s, λ_p = 0.95 (ℓ < 0)",
    "G = 1.15, I_Z = 2.7, J_YZ = 0.03, C_nr = −1.2, C_Yβ = −1.5, 20 km, 4000 m/s, p = 30",
)


def frozen_case(name: str) -> FrozenCase:
    """One of the frozen conditions of check 1, by name (:data:`FROZEN_CASE_NAMES`)."""
    g115 = vehicle_with_G(1.15)
    k = FROZEN_CASE_NAMES.index(name)
    if k == 0:
        return FrozenCase(rvrtv(), 30000.0, 5000.0, 0.0)
    if k == 1:
        return FrozenCase(rvrtv(), 30000.0, 5000.0, 18.85)
    if k == 2:
        return FrozenCase(g115, 30000.0, 5000.0, 18.85)
    if k == 3:
        return FrozenCase(
            g115,
            30000.0,
            5000.0,
            _band_roll_rate(g115, 30000.0, 5000.0, 0.95),
            amplitude=1e-6,
            t_end=2.0,
        )
    unsym = g115.replace(Iz=2.7, Jyz=0.03, aero__Cn_r=-1.2, aero__CY_beta=-1.5)
    return FrozenCase(unsym, 20000.0, 4000.0, 30.0)


def frozen_cases() -> dict[str, FrozenCase]:
    """The frozen conditions of check 1."""
    return {name: frozen_case(name) for name in FROZEN_CASE_NAMES}


# ---------------------------------------------------------------------------
# Check 2: settled trim
# ---------------------------------------------------------------------------
TRIM_ALTITUDE, TRIM_VELOCITY = 30000.0, 5000.0
TRIM_ROLL_RATES = (0.0, 15.0, 25.0, 60.0)
TRIM_T_END, TRIM_AVERAGE = 40.0, 2.0


#: Names of the vehicles of check 2 (:func:`trim_vehicles`).
TRIM_VEHICLE_NAMES = (
    "z_cg/d = 0.00333",
    "C_m0 = 0.002, C_n0 = −0.001",
    "z_cg, C_m0, C_n0, J_XZ = 0.003, J_XY = −0.002",
    "the same with G = 1.15",
)


def trim_vehicles() -> dict[str, Vehicle]:
    """Asymmetric vehicles of check 2 (seed 001's z_cg/d = 0.00333 among them)."""
    rv = rvrtv()
    zcg = 0.00333 * rv.d
    every = {"z_cg": zcg, "aero__Cm0": 0.001, "aero__Cn0": 0.0005, "Jxz": 0.003, "Jxy": -0.002}
    vehicles = (
        rv.replace(z_cg=zcg),
        rv.replace(aero__Cm0=0.002, aero__Cn0=-0.001),
        rv.replace(**every),
        vehicle_with_G(1.15).replace(**every),
    )
    return dict(zip(TRIM_VEHICLE_NAMES, vehicles, strict=True))


# ---------------------------------------------------------------------------
# Check 3: seed 004 Fig. 4
# ---------------------------------------------------------------------------
FIG4_G = (1.0, 1.15, 1.20)
FIG4_ROLL_RATE = 18.85
FIG4_T_END = 12.0
FIG4_N_OUT = 4801


def fig4_initial(orientation: float = 0.0) -> InitialState:
    """Seed 004's reference entry: 21,600 ft/s, γ = −20.6°, 180,000 ft, p = 18.85, 10°.

    The initial 10° total angle of attack lies in the pitch plane (``α_i =
    10°``) for ``orientation = 0``; ``ξ_i = β_i + iα_i`` is turned by
    ``orientation`` (rad) towards the yaw plane otherwise.
    """
    s = math.sin(math.radians(10.0))
    return InitialState(
        180000 * FT,
        21600 * FT,
        flight_path_angle=math.radians(-20.6),
        alpha=s * math.cos(orientation),
        beta=s * math.sin(orientation),
        p=FIG4_ROLL_RATE,
    )


# ---------------------------------------------------------------------------
# Checks 4 and 5: torque-free runs
# ---------------------------------------------------------------------------
#: six_dof settings of the torque-free runs: the unreduced equations in vacuum without
#: gravity, integrated to the end (no stop on the angle of attack or the altitude).
TORQUE_FREE = {
    "mode": "full",
    "atmosphere": 0.0,
    "earth": "none",
    "max_total_alpha": None,
    "stop_altitude": None,
}


@dataclass(frozen=True)
class TorqueFreeCase:
    """A torque-free run: ``six_dof(vehicle, initial, t_end, **settings)``."""

    vehicle: Vehicle
    initial: InitialState
    t_end: float
    settings: dict


# ---------------------------------------------------------------------------
# Check 4: seed 000 Eq. 21
# ---------------------------------------------------------------------------
EQ21_CASE = {"p_i": 10.0, "R": math.radians(150.0), "Ix": 0.1, "Iy": 1.0, "Iz": 1.02}
EQ21_PERIODS = 6


def eq21_vehicle() -> Vehicle:
    """The RVRTV rescaled to seed 000's inertias I_X = 0.1, I_Y = 1, I_Z = 1.02."""
    c = EQ21_CASE
    return rvrtv().replace(Ix=c["Ix"], Iy=c["Iy"], Iz=c["Iz"])


def eq21_printed() -> tuple[float, float]:
    """Seed 000 Eq. 21 as printed: ``(R²/2p_i)[(I_Y − I_Z)/(I_Y − I_X)](I_Y/I_X)`` and period."""
    c = EQ21_CASE
    amp = (
        c["R"] ** 2 / (2 * c["p_i"]) * (c["Iy"] - c["Iz"]) / (c["Iy"] - c["Ix"]) * c["Iy"] / c["Ix"]
    )
    return amp, math.pi / (c["p_i"] * (1 - c["Ix"] / c["Iy"]))


def eq21_case() -> TorqueFreeCase:
    """Torque-free coning of the Eq. 21 body from ``q = 0, r = −R`` for ``EQ21_PERIODS``
    printed periods (6001 outputs, rtol 1e-11)."""
    c = EQ21_CASE
    return TorqueFreeCase(
        eq21_vehicle(),
        InitialState(1000.0, 100.0, p=c["p_i"], q=0.0, r=-c["R"]),
        EQ21_PERIODS * eq21_printed()[1],
        {**TORQUE_FREE, "n_out": 6001, "rtol": 1e-11, "atol": 1e-12},
    )


def exact_roll_extreme() -> float:
    """``p − p_i`` at the extreme where ``r = 0``, from the energy and momentum integrals.

    At ``t = 0``: ``q = 0, r = −R``; at ``r = 0``: ``2T = I_X p² + I_Y q²``,
    ``H² = I_X² p² + I_Y² q²``, so ``p² = (H² − I_Y 2T)/(I_X(I_X − I_Y))``.
    """
    c = EQ21_CASE
    Ix, Iy, Iz, p, R = c["Ix"], c["Iy"], c["Iz"], c["p_i"], c["R"]
    two_T = Ix * p**2 + Iz * R**2
    H2 = Ix**2 * p**2 + Iz**2 * R**2
    return math.copysign(math.sqrt((H2 - Iy * two_T) / (Ix * (Ix - Iy))), p) - p


# ---------------------------------------------------------------------------
# Check 5: torque-free conservation
# ---------------------------------------------------------------------------
CONSERVATION_PERIODS = 10_000
#: Work limit of the conservation run: 10⁴ periods (7511 s) at rtol 1e-12 take about 1.3×10⁶ CVODES
#: steps, beyond six_dof's default limit for interactive use (MAX_STEPS = 2×10⁵).
CONSERVATION_MAX_STEPS = 3_000_000


def conservation_vehicle() -> Vehicle:
    """A triaxial body with products of inertia, ``I_X/I ≈ 0.83``."""
    return rvrtv().replace(Ix=0.85, Iy=1.0, Iz=1.05, Jxy=0.03, Jxz=-0.02, Jyz=0.04)


CONSERVATION_RATES = (10.0, 1.5, -1.0)


def coning_period(vehicle: Vehicle) -> float:
    """``2π I/|H|``: the period of the body axis about ``H`` (``I`` the mean transverse inertia)."""
    H = vehicle.inertia_tensor @ np.array(CONSERVATION_RATES)
    return 2 * math.pi * vehicle.transverse_inertia / float(np.linalg.norm(H))


def conservation_case() -> TorqueFreeCase:
    """Torque-free motion of :func:`conservation_vehicle` from :data:`CONSERVATION_RATES` over
    ``CONSERVATION_PERIODS`` coning periods (2001 outputs, rtol 1e-12)."""
    vehicle = conservation_vehicle()
    p, q, r = CONSERVATION_RATES
    return TorqueFreeCase(
        vehicle,
        InitialState(1000.0, 100.0, p=p, q=q, r=r),
        CONSERVATION_PERIODS * coning_period(vehicle),
        {
            **TORQUE_FREE,
            "n_out": 2001,
            "rtol": 1e-12,
            "atol": 1e-12,
            "max_steps": CONSERVATION_MAX_STEPS,
        },
    )


def rotation_matrices(traj: Trajectory) -> np.ndarray:
    """Body → Earth rotation matrices of the integrated quaternions, shape ``(n, 3, 3)``."""
    s = traj.states
    e = np.stack([s["e0"], s["e1"], s["e2"], s["e3"]], axis=1)
    e0, e1, e2, e3 = (e / np.linalg.norm(e, axis=1, keepdims=True)).T
    return np.stack(
        [
            np.stack(
                [e0**2 + e1**2 - e2**2 - e3**2, 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
                axis=1,
            ),
            np.stack(
                [2 * (e1 * e2 + e0 * e3), e0**2 - e1**2 + e2**2 - e3**2, 2 * (e2 * e3 - e0 * e1)],
                axis=1,
            ),
            np.stack(
                [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), e0**2 - e1**2 - e2**2 + e3**2],
                axis=1,
            ),
        ],
        axis=1,
    )
