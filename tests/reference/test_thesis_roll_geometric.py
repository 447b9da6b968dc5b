"""Thesis Eq. 2-24 (roll about the geometric axes) derived against its printed form.

The derivation (:func:`symrv.symbolic.reduce.geometric_axis_roll_equation`) starts
from the model's roll equation; the reference is typed from the thesis
(tests/oracles/paper_forms_thesis_roll.py).  Compared symbolically and at seeded
random points.
"""

from __future__ import annotations

import sympy as sp

from symrv.symbolic import reduce as R
from symrv.symbolic.aero import symmetric_substitutions
from symrv.symbolic.symbols import SYM as s
from tests.oracles import paper_forms_thesis_roll as P
from tests.oracles.compare import assert_equal_at_random_points, assert_symbolically_equal


def test_thesis_eq2_24_geometric_roll():
    """Derived 2-24 equals the thesis's form with the trim pairing of its Eq. 3-2."""
    derived = R.geometric_axis_roll_equation()
    reference = P.thesis_roll_geometric()
    assert_symbolically_equal(derived, reference)
    assert_equal_at_random_points(derived, reference, seed=2024)


def test_thesis_eq2_24_printed_pairing_differs():
    """The printed pairing (δZ·C_zo, δY·C_yo) is not what the model gives: the
    difference is the trim-force torque with C_yo and C_zo exchanged."""
    derived = R.geometric_axis_roll_equation()
    diff = sp.expand(derived - P.thesis_roll_geometric(printed_pairing=True))
    expected = s.qbar * s.S / s.Ix * (s.z_cg * (s.CY0 - s.CZ0) - s.y_cg * (s.CZ0 - s.CY0))
    assert sp.simplify(diff - sp.expand(expected)) == 0
    assert diff != 0


def test_thesis_eq2_24_is_eq2_21_in_principal_angles():
    """With θ_J = 0 the derived 2-24 is the derived 2-21 (principal axes), and the
    θ_J terms are the c.g.-offset torque of the normal force on −θ_J."""
    beta_J, alpha_J = R.principal_axis_angles()
    g = R.geometric_axis_roll_equation()
    principal = R.roll_equation().pdot.xreplace({s.Jxy: 0, s.Jxz: 0})
    principal = sp.expand(principal.xreplace(symmetric_substitutions()))
    assert sp.expand(g.xreplace({beta_J: 0, alpha_J: 0}) - principal) == 0
    shift = sp.expand(g - g.xreplace({beta_J: 0, alpha_J: 0}))
    QS = s.qbar * s.S
    assert sp.expand(shift - QS * s.CN_alpha * (s.z_cg * beta_J - s.y_cg * alpha_J) / s.Ix) == 0
