"""Stability of the Table II ball equilibria (thesis Table II, Figs. 5–6; issue 17 item 8).

The thesis plots the super-resonant low-μ points of Runs 1, 4, 6 and 7 as held ball
equilibria; with thesis_table1 (m_v, I assumed) and h read in lb·s the unreduced
two-body equations call them unstable (erratum thesis-table2-super-resonant-held).
These tests pin what is established about that instability.
"""

from __future__ import annotations

import pytest

from tests.oracles import thesis_cases as TC

SUB_RESONANT = ((1, 1), (2, 0), (3, 0), (5, 1), (8, 0), (9, 1), (10, 0))


@pytest.mark.parametrize("point", TC.SUPER_RESONANT_LOW_MU)
def test_super_resonant_low_mu_points_are_unstable_as_read(point):
    """Unreduced Jacobian and derived polynomial agree: unstable (growth > 0.2/s)."""
    exact, reduced = TC.point_growth(*point)
    assert exact > 0.2 and reduced > 0.2


@pytest.mark.parametrize("point", SUB_RESONANT)
def test_sub_resonant_points_are_held(point):
    """Below resonance (and Run 3 at λ = 1.02) the thesis's held points are stable."""
    exact, reduced = TC.point_growth(*point)
    assert exact < 0 and reduced < 0


def test_instability_is_not_dissipation_induced_and_race_damping_holds_it():
    """Run 4 (λ = 1.75, μ = 0.08): still unstable with h × 0.001 (so neither the race
    friction's dissipation nor the quasi-steady truncation is the cause); stable with
    h × 10 (more race damping per ball mass) or with C_Mθ̇ × 8 (more vehicle damping)."""
    assert TC.point_growth(4, 0, h_scale=1e-3)[0] > 1.0
    assert TC.point_growth(4, 0, h_scale=10.0)[0] < 0
    assert TC.point_growth(4, 0, cmq_scale=8.0)[0] < 0


def test_run3_high_mu_points_above_resonance_are_held():
    """Run 3 at λ = 1.35, μ = 0.9 (above resonance, high μ): the unreduced equilibrium
    is stable, as the thesis's point; the aerodynamic damping decides, not λ > 1 alone."""
    assert TC.point_growth(3, 3)[0] < 0
