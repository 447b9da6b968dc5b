r"""Roll torque of asymmetric rolling vehicles: amplification, lock-in, inertia difference.

The numbers of seed 000 (Glover 1965) Eqs. 9–21 and of the roll torques of
seed 001 (Hodapp & Clark 1971, Eq. 6 and the mass-asymmetry result
HC-EQ-8), evaluated from the forms that :mod:`symrv.symbolic.roll` derives
from symrv's symbolic model (nothing here is typed from the papers):

* the roll amplification ``G = ṗ/ṗ_0`` (Eq. 11, :func:`amplification_G`),
  its in-plane counterpart (Eq. 18, :func:`amplification_in_plane`) and the
  roll equilibrium ``G = 0`` (Eqs. 16, 17, :func:`equilibrium_B_over_E`),
  from :func:`symrv.symbolic.roll.amplification_symbolic`;
* Glover's ``B``, ``E``, ``D``, ``ṗ_0``, ``cot ψ_0`` and the roll
  acceleration at the quasi-steady trim of a vehicle
  (:func:`roll_acceleration`, :func:`amplification_parameters`), compiled
  from :func:`symrv.symbolic.roll.trim_roll_symbolic`;
* the roll oscillation of unequal pitch and yaw inertias (Eqs. 19–21,
  :func:`roll_oscillation`), from
  :func:`symrv.symbolic.roll.roll_oscillation_symbolic`.

Conventions: SI units, and those of the derived forms (:mod:`symrv.symbolic.roll`):
``D > 0`` for a damped body, Glover's ``±`` is the argument ``sign`` = sign(p),
``B/E = λ²`` (X-3) and his lateral offset ``δΔx`` is the model's ``y_cg``.

Modules
-------
- :mod:`symrv.roll.amplification` — ``G``, ``G_∥`` and ``(B/E)_e`` in
  dimensionless form.
- :mod:`symrv.roll.torque` — the quantities of a vehicle at a flight
  condition.
- :mod:`symrv.roll.oscillation` — the ``I_Y ≠ I_Z`` roll oscillation.

The names below are re-exported here.
"""

from __future__ import annotations

__all__ = [
    "AmplificationParameters",
    "RollOscillation",
    "amplification_G",
    "amplification_in_plane",
    "amplification_parameters",
    "cot_psi0",
    "damping_D",
    "equilibrium_B_over_E",
    "equilibrium_roll_rate",
    "pdot0",
    "pdot0_in_plane",
    "resonance_roll_rate",
    "roll_acceleration",
    "roll_oscillation",
    "spin_stiffness_B",
    "stiffness_E",
]

from symrv.roll.amplification import amplification_G, amplification_in_plane, equilibrium_B_over_E
from symrv.roll.oscillation import RollOscillation, roll_oscillation
from symrv.roll.torque import (
    AmplificationParameters,
    amplification_parameters,
    cot_psi0,
    damping_D,
    equilibrium_roll_rate,
    pdot0,
    pdot0_in_plane,
    resonance_roll_rate,
    roll_acceleration,
    spin_stiffness_B,
    stiffness_E,
)
