"""Stability maps: criteria over two named parameters, with traced exact boundaries.

A *criterion* is a SymPy expression derived elsewhere in symrv, compiled once
(:class:`symrv.numeric.codegen.GridEvaluator`, generated C over NumPy
buffers) and evaluated over a grid of two parameters chosen by name; its
zero set (or level set) is then traced by pseudo-arclength continuation
(:mod:`symrv.numeric.continuation`) to a requested tolerance, instead of
being interpolated from the grid.

Criteria (:func:`criteria` lists them):

* vehicle criteria, functions of the vehicle's fields and the flight
  condition (altitude or density, velocity, roll rate): the Routh first
  column of the characteristic quartic ``m⁴ + cm³ + fm² + km + ℓ`` (seed 004
  Eqs. 7, 39, from :func:`symrv.symbolic.pitch_yaw.characteristic_quartic` and
  :func:`symrv.stability.routh_array`): ``c``, ``theta1``, ``psi1``
  (dynamic), ``static`` (``θ₂ = ℓ``), the Hurwitz determinant
  ``cfk − k² − c²ℓ``; ``max_real_eig``, the largest real part of the
  quartic's roots (the compiled coefficients, then the eigenvalues of the
  companion matrices, batched by :func:`numpy.linalg.eigvals`; the tracer
  takes its gradient by central differences); ``roll_torque``, the
  quasi-steady roll acceleration of seed 001 Eq. 6
  (:func:`symrv.symbolic.roll.quasi_steady_pdot`, symmetric vehicle, ``I = I_Y``,
  ``C_Nα = −C_Zα``); ``lock_in``, the roll-rate-ratio rate ``λ̇`` of the thesis's
  Eq. 3-2 at ``λ = p/p_cr`` (:func:`symrv.symbolic.lockin.roll_ratio_equation`, with
  ``ṗ_cr/p_cr`` the parameter ``pcr_rate``, default 0): lock-in lies on ``λ̇ = 0``;
* ratio criteria, in the dimensionless parameters of a seed: ``static_ratio``
  (seed 004 Eq. 40, ``ℓ`` over its positive factor in ``λ_p, G, μ_p, μ_y``,
  :func:`symrv.symbolic.modes.static_boundary`), ``trim_magnification``
  (``|ξ_T/ξ_TR|``, seed 001 Eqs. 3–4, :func:`symrv.symbolic.trim.ratio_form`),
  ``ball_N2`` (the sign of ``N²``, thesis Ch. VI:
  :func:`symrv.symbolic.ball_race.real_N_polynomial`; ball equilibria exist
  where ``N² ≥ 0``), ``roll_amplification`` (Glover's ``G``, seed 000
  Eq. 11, :func:`symrv.symbolic.roll.amplification_symbolic`; the roll torque turns
  against the roll where ``G < 0``).

Physical parameters reach the criterion's inputs through a thin NumPy layer:
the altitude gives the density (:func:`symrv.atmosphere.density`), the
dynamic pressure is ``½ρV²`` inside the compiled expression. SI units
throughout (altitude m, roll rate rad/s, velocity m/s, density kg/m³).
Parameter names accept CLI spellings (``"roll-rate"`` for ``"roll_rate"``).

The modules, in the order a map is made: :mod:`~symrv.maps.catalogue` (the
criteria, by name), :mod:`~symrv.maps.axes` (their parameters and the checks of
ranges and values), :mod:`~symrv.maps.expressions` (the SymPy expressions,
derived once), :mod:`~symrv.maps.evaluator` (compiled grid and point
evaluation), :mod:`~symrv.maps.mapping` (:class:`StabilityMap`, the traced
boundary).
"""

__all__ = [
    "DEFAULT_CONDITION",
    "Criterion",
    "Parameter",
    "StabilityMap",
    "criteria",
    "criterion_expressions",
    "criterion_values",
    "parameters",
    "stability_map",
    "trace_boundary",
]

from symrv.maps.axes import DEFAULT_CONDITION, Parameter
from symrv.maps.catalogue import Criterion, criteria
from symrv.maps.evaluator import criterion_values
from symrv.maps.expressions import criterion_expressions, parameters
from symrv.maps.mapping import StabilityMap, stability_map, trace_boundary
