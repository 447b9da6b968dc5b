"""Derived reduced equations vs the papers' printed forms.

Each test compares a coefficient derived by :mod:`symrv.symbolic.reduce`
from the 6-DOF model with the paper's form (tests/oracles/paper_forms.py,
typed from the papers), symbolically and at 200 seeded random points to
1e-10 relative (the seed of a coefficient is the CRC-32 of its name, the same
in every process).  The two paths are independent: the derivation never sees
the printed forms.
"""

from __future__ import annotations

import zlib

import pytest
import sympy as sp

from symrv.symbolic import reduce as R
from symrv.symbolic.symbols import SYM as s
from tests.oracles import paper_forms as P
from tests.oracles.compare import assert_equal_at_random_points, assert_symbolically_equal

NO_MAGNUS = {s.Cm_p_beta: 0, s.Cn_p_alpha: 0}  # seed 004 has no Magnus terms


@pytest.fixture(scope="module")
def pair():
    return R.pitch_yaw_equations()


@pytest.mark.parametrize("name", list(P.seed004_pair()))
def test_seed004_eq1_2_coefficient(pair, name):
    """Seed 004 Eqs. 1-2: A_α … F_β (H4-EQ-1/2)."""
    derived = pair[name].subs(NO_MAGNUS)
    reference = P.seed004_pair()[name]
    assert_symbolically_equal(derived, reference)
    assert_equal_at_random_points(derived, reference, seed=zlib.crc32(name.encode()))


def test_seed004_pair_has_magnus_terms_the_paper_omits(pair):
    """The derivation keeps the Magnus moments seed 004 leaves out; they enter E only."""
    for name in ("A_alpha", "B_alpha", "D_alpha", "F_alpha", "A_beta", "B_beta", "D_beta"):
        assert s.Cm_p_beta not in pair[name].free_symbols
        assert s.Cn_p_alpha not in pair[name].free_symbols
    magnus = sp.expand(pair["E_alpha"] - pair["E_alpha"].subs(NO_MAGNUS))
    assert_symbolically_equal(magnus, -s.p * s.qbar * s.S * s.d**2 * s.Cm_p_beta / (2 * s.V * s.Iy))


def test_seed004_pair_structure_is_exact(pair):
    """The truncated rows contain no term outside the paper's six coefficients."""
    assert pair.remainder == {}
    a_eq, b_eq = pair.equations()
    states = {s.alpha, s.beta, s.alphadot, s.betadot, s.alphaddot, s.betaddot}
    for eq in (a_eq, b_eq):
        poly = sp.Poly(sp.expand(eq.lhs), *sorted(states, key=str))
        assert poly.total_degree() == 1


def _assert_coefficient(eq, printed, k: int, seed: int) -> None:
    """Coefficient ``k`` (A, B, C) of a complex-angle equation against the printed one."""
    derived = (eq.A, eq.B, eq.C)[k]
    assert_symbolically_equal(derived, printed[k])
    assert_equal_at_random_points(derived, printed[k], seed=seed)


@pytest.mark.parametrize("k", [0, 1, 2], ids=["A", "B", "C"])
def test_seed001_eq1_complex_coefficients(k):
    """Seed 001 Eq. 1: Ā, B̄, C̄ (HC-EQ-1) from the symmetric limit of the pair."""
    _assert_coefficient(R.complex_aoa_equation(), P.seed001_complex(), k, seed=100 + k)


@pytest.mark.parametrize("k", [0, 1, 2], ids=["E_P", "F_P", "G_P"])
def test_thesis_eq2_20_principal_axes(k):
    """Thesis Eq. 2-20 (principal axes): E_P, F_P, G_P with the corrected G_P sign."""
    _assert_coefficient(R.principal_axis_equation(), P.thesis_principal(), k, seed=200 + k)


def test_thesis_eq2_20_printed_G_P_sign_is_wrong():
    """The OCR prints +C_Mθ̇(C_yo + iC_zo)d/(2VM'I'); the derivation gives − (errata)."""
    derived = R.principal_axis_equation().C
    printed = P.thesis_principal(printed_sign=True)[2]
    assert sp.expand(derived - printed) != 0
    diff = sp.expand(printed - derived)
    assert s.Cm_q in diff.free_symbols and (s.CY0 in diff.free_symbols)


@pytest.mark.parametrize("k", [0, 1, 2], ids=["E", "F", "G"])
def test_thesis_eq2_23_geometric_axes(k):
    """Thesis Eq. 2-23 (geometric axes): E, F, G = G_P + F_P θ_J, small terms deleted."""
    beta_J, alpha_J = R.principal_axis_angles()
    printed = P.thesis_geometric(beta_J, alpha_J)
    _assert_coefficient(R.geometric_axis_equation(), printed, k, seed=300 + k)


def test_seed001_eq6_roll_equation():
    """Seed 001 Eq. 6 (HC-EQ-6) from Euler's equations with products of inertia."""
    roll = R.roll_equation()
    reference = P.seed001_roll(s.M_X)
    assert_symbolically_equal(roll.pdot_generic, reference)
    assert_equal_at_random_points(roll.pdot_generic, reference, seed=400)


def test_roll_torque_of_cg_offset():
    """HC-EQ-6 [D]: the lateral trim force on the c.g. offset, symmetric body."""
    from symrv.symbolic.aero import symmetric_substitutions

    M_X = R.roll_equation().M_X.subs(symmetric_substitutions())
    M_X = M_X.subs({s.CY0: 0, s.CZ0: 0, s.Cl0: 0, s.Cl_p: 0})
    assert_symbolically_equal(M_X, P.seed001_roll_torque())


def test_thesis_eq2_21_principal_roll():
    """Thesis Eq. 2-21 (principal axes, J = 0): I'_x ṗ = δZ(...) − δY(...) + C_lp … + C_l0."""
    from symrv.symbolic.aero import symmetric_substitutions

    roll = R.roll_equation()
    derived = roll.pdot.subs({s.Jxy: 0, s.Jxz: 0}).subs(symmetric_substitutions())
    reference = P.thesis_roll_principal()
    assert_symbolically_equal(derived, reference)
    assert_equal_at_random_points(derived, reference, seed=401)
