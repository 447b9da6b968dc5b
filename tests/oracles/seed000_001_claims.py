"""Printed numbers and forms of the seed-000 c.g.-offset claims and the seed-001 drop bound.

References only, typed from the papers (never used by symrv itself):

* seed 000 (Glover 1965), nomenclature and the text before Eq. 4: the
  lateral offset of the normal force from the c.g. in units of ``Δx`` is
  ``δ = ε + Δy/Δx`` (:func:`delta`);
* seed 000, the text after Fig. 10 (Fig. 10 and Fig. 8 asymmetry sets);
* seed 000 Eq. 18's bracket ``δ²Δx/d − δ C_n0/C_A`` (Summary item 5);
* seed 000 Eq. 9 ``ṗ_0 = −g_X W d C_m0 δ/(I_X C_A)`` with ``g_X W = −C_A q'S``
  and the drag equation ``M V̇ = −C_A q'S``, integrated once for ``G = 1``
  (Summary item 6's regime, roll rate low compared with ω):
  :func:`roll_change_low_roll_rate`;
* seed 001, the paragraph before the RVRTV description: the mass asymmetry
  ``z_cg/d = 0.00333`` causes "less than a 1.8 rad/sec reduction in roll rate
  at first resonance" (:data:`SEED001_FIRST_RESONANCE_DROP_BOUND`).
"""

from __future__ import annotations

import math

#: Seed 000, text after Fig. 10: C_m0 = 0.010 and ε = −1° for Δy/d = 0, 0.0050, 0.00834.
FIG10_CM0 = 0.010
FIG10_EPS_DEG = -1.0
FIG10_DY_OVER_D = (0.0, 0.0050, 0.00834)
#: Seed 000, text before Fig. 8: C_m0 = 0.010, Δy/d = 0.00834, ε = +1°
#: ("since p and cot ψ0 are positive").
FIG8_CM0 = 0.010
FIG8_DY_OVER_D = 0.00834
FIG8_EPS_DEG = 1.0

#: Seed 001, before the RVRTV paragraph: the mass asymmetry of Figs. 4 and 5.
SEED001_ZCG_OVER_D = 0.00333
#: Seed 001, same sentence: "less than a 1.8 rad/sec reduction in roll rate at first resonance".
SEED001_FIRST_RESONANCE_DROP_BOUND = 1.8
#: Seed 001, "The initial re-entry conditions ...": V_i = 21,600 fps, γ_i = −20.6°,
#: h_i = 180,000 ft (SI: ft × 0.3048).
SEED001_ENTRY = {
    "velocity0": 21600 * 0.3048,
    "gamma": math.radians(-20.6),
    "altitude0": 180000 * 0.3048,
}


def delta(eps_rad: float, dy_over_d: float, dx_over_d: float) -> float:
    """Glover's ``δ = ε + Δy/Δx`` (seed 000, text before Eq. 4).

    Parameters
    ----------
    eps_rad : float
        ``ε``, rad.
    dy_over_d, dx_over_d : float
        ``Δy/d`` and ``Δx/d``.

    Returns
    -------
    float
        ``δ``.
    """
    return eps_rad + dy_over_d / dx_over_d


def dx_over_d_where_delta_vanishes(eps_rad: float, dy_over_d: float) -> float:
    """``Δx/d`` where ``δ = ε + Δy/Δx`` changes sign, ``−(Δy/d)/ε`` (seed 000, after Fig. 10).

    Parameters
    ----------
    eps_rad : float
        ``ε`` (nonzero), rad.
    dy_over_d : float
        ``Δy/d``.

    Returns
    -------
    float
        ``Δx/d`` of ``δ = 0`` (positive when ``ε`` and ``Δy`` have opposite signs).
    """
    return -dy_over_d / eps_rad


def cn0_where_eq18_bracket_vanishes(delta_: float, CA: float, dx_over_d: float) -> float:
    """``C_n0`` at which Eq. 18's bracket ``δ²Δx/d − δC_n0/C_A`` vanishes: ``δ C_A Δx/d``.

    Seed 000 Eq. 18 and Summary item 5 (the torque "may either increase or
    decrease the roll rate, depending upon the sign and magnitude of C_n0").

    Parameters
    ----------
    delta_ : float
        ``δ`` (nonzero).
    CA : float
        Axial-force coefficient.
    dx_over_d : float
        ``Δx/d``.

    Returns
    -------
    float
        The ``C_n0`` of zero roll torque.
    """
    return delta_ * CA * dx_over_d


def roll_change_low_roll_rate(
    mass: float, Ix: float, d: float, Cm0: float, delta_: float, CA: float, dV: float
) -> float:
    """Roll-rate change for ``G = 1``: Eq. 9 integrated with ``M V̇ = −C_A q'S`` (seed 000).

    ``ṗ_0 = −g_X W d C_m0 δ/(I_X C_A) = q'S d C_m0 δ/I_X`` (Eq. 9 with
    ``g_X W = −C_A q'S``, text before Eq. 9) and ``q'S dt = −M dV/C_A`` give
    ``Δp = M d C_m0 δ (V_i − V_f)/(I_X C_A)``: the closed form behind
    Summary item 6 a)–f).

    Parameters
    ----------
    mass, Ix, d : float
        Mass (kg), roll inertia (kg m²), reference length (m).
    Cm0, delta_, CA : float
        ``C_m0``, ``δ``, ``C_A``.
    dV : float
        Speed lost, ``V_i − V_f`` (m/s).

    Returns
    -------
    float
        ``Δp``, rad/s.
    """
    return mass * d * Cm0 * delta_ * dV / (Ix * CA)
