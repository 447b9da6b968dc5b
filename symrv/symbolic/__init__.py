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
trim, roll, lockin
    The quasi-steady trim, the roll torque and amplification, and the
    roll-rate-ratio equation derived from the reductions (their numbers:
    :mod:`symrv.trim`, :mod:`symrv.roll`, :mod:`symrv.lockin`).
"""

__all__: list[str] = []
