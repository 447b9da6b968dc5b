"""The symbolic model (SymPy): rigid body, aerodynamics and their reductions.

Modules
-------
symbols
    Every symbol once, with LaTeX and unit.
rigid_body
    Newton's and Euler's equations with the full inertia tensor.
aero
    Linear aerodynamic model with unsymmetrical derivatives and asymmetries.
six_dof
    The full nonlinear 6-DOF right-hand side.
reduce
    Small-angle, frozen-coefficient reductions to the papers' equations.
linearise
    The one linearisation: Jacobians about an operating point, first-order
    Taylor coefficients in a bookkeeping tag, the Laplace matrix of a
    second-order residual.
two_body, ball_reductions
    The vehicle with a point mass in a race (thesis Ch. IV, App. A): the
    exact model, its invariants and the rigid body equivalent to a stationary
    ball; the thesis's reduced equations derived from it.
ball_race, flap
    The ball's equilibria, characteristic polynomial, real-``N`` regions and
    running rate, and the rotating flap (thesis Ch. IV–V, App. C; their
    numbers: :mod:`symrv.variable_asymmetry`).
pitch_yaw, modes
    The linear pitch/yaw model in state form, its characteristic quartic and
    the quartic's modes (seed 004; their numbers: :mod:`symrv.linear`,
    :mod:`symrv.stability`).
trim, roll, lockin
    The quasi-steady trim, the roll torque and amplification, and the
    roll-rate-ratio equation derived from the reductions (their numbers:
    :mod:`symrv.trim`, :mod:`symrv.roll`, :mod:`symrv.lockin`).

Importing the package imports none of them: ``from symrv import symbolic``
costs nothing, and ``symbolic.reduce`` imports :mod:`symrv.symbolic.reduce`
(and SymPy) the first time it is read.
"""

__all__: list[str] = []

from symrv._lazy import submodule_loader

__getattr__, __dir__ = submodule_loader(__name__, __path__)
