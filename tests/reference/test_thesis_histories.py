"""Thesis Figs. 7–9: roll-rate histories with the ball against the thesis's statements.

The histories are 6-DOF runs with the ball's degree of freedom along the Table I entry
(derivations/thesis_histories.py; assumed vehicle, race units and p_0 stated there).
Each test checks one behaviour that Ch. VI describes in words, or a Table II point.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from derivations import thesis_histories as H
from tests.oracles import paper_forms_variable as P

pytestmark = pytest.mark.slow


def test_histories_reach_the_ground():
    for run in H.RUNS_FIG7 + H.RUNS_FIG9:
        h = H.history(run)
        assert h.termination == "altitude", (run, h.termination)
        assert h.altitude[-1] == pytest.approx(0.0, abs=1.0)


def test_run4_and_run11_lock_in_near_unity():
    # "decreasing λ value ... until λ = 1.03 at which point the roll ratio is in equilibrium.
    # This condition persists with a slow increase in λ"
    for run in (4, 11):
        duration, mean = H.longest_hold(H.history(run), 1.0, 0.1)
        assert duration >= 5.0, (run, duration)
        assert abs(mean - P.RUN4_LOCK_LAMBDA) < 0.05, (run, mean)
    # no ball: the resident asymmetry alone does not hold Run 13 near λ = 1
    assert H.longest_hold(H.history(13), 1.0, 0.1)[0] < 1.0


def test_run4_running_ball_drives_the_roll_ratio_down():
    # "no equilibrium condition exists after λ = 1.4 ... the ball will drive the roll ratio
    # down as given by Equation (4-32)"
    h = H.history(4)
    t_lost, lam_lost, _mu = H.equilibrium_lost(h)
    assert lam_lost > P.RUN4_RUNNING_LAMBDA
    fall = H.largest_fall(h)
    assert fall["t_start"] >= t_lost - 2.0
    assert fall["fall"] > 0.5
    assert fall["running_fraction"] > 0.0
    simulated, theory = H.running_direction(4, fall)
    assert theory == -1  # sign(KHD): against the roll (4-32 as corrected)
    assert simulated == theory


def test_run7_reverses_its_roll_and_run8_does_not():
    # "Run 7 has larger ball damping so that its roll rate is driven down further than
    # Run 8. In fact its roll rate goes negative"; then "an equilibrium condition ... for
    # λ = −.3"
    h7, h8 = H.history(7), H.history(8)
    assert h7.p.min() < -1.0
    assert h8.p.min() > 0.0
    duration, mean = H.longest_hold(h7, P.RUN7_NEGATIVE_LAMBDA, 0.3)
    assert duration > 3.0
    assert mean < 0.0


def test_run8_captures_and_loses_the_ball_equilibrium_repeatedly():
    # "This situation is repeated throughout the remainder of the trajectory"
    h = H.history(8)
    assert H.lock_unlock_cycles(h) >= 3
    late = h.t > 10.0
    assert np.all(h.lam[late] < 1.1)  # "possible equilibrium conditions end at λ = 1.1"


def test_fig9_the_ball_lowers_the_trajectory_equilibrium():
    # Run 12 (no ball): "a stable equilibrium point below λ = 1"; "The effect of a variable
    # mass is to significantly lower the λ for trajectory equilibrium"
    holds = {run: H.longest_hold(H.history(run), 0.75, 0.3) for run in H.RUNS_FIG9}
    assert all(d > 8.0 for d, _m in holds.values()), holds
    lam12, lam5, lam9 = (holds[r][1] for r in H.RUNS_FIG9)
    assert 0.9 < lam12 < 1.0
    assert lam9 < lam5 < lam12


@pytest.mark.parametrize(
    ("run", "lam", "mu"),
    [(8, 0.53, 0.30), (5, 0.92, 0.20), (9, 0.85, 0.20), (9, 0.67, 0.91)],
)
def test_table2_points_below_resonance(run, lam, mu):
    # Table II: λ at the plotted ball-equilibrium points; the simulated λ where the
    # system's μ takes the same value (the assumed p_0 is set above resonance, from the
    # Run 4/7 point, so these are not fitted)
    assert P.TABLE2[run][0][P.TABLE2[run][1].index(mu)] == lam
    simulated = H.lambda_at_mu(H.history(run), mu)
    assert math.isfinite(simulated)
    assert simulated == pytest.approx(lam, abs=0.05)
