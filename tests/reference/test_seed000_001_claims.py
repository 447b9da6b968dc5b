"""Seed 000's c.g.-offset claims and seed 001's first-resonance drop bound (issue 17, 5 and 6).

Each test recomputes a claim of the text with symrv's public API (the derived
roll torque of :mod:`symrv.roll`, the quasi-steady and 3-DOF roll histories of
:mod:`symrv.quasi_steady`) and compares it with the printed number or the
printed form (:mod:`tests.oracles.seed000_001_claims`).  Claims that need the
papers' lost q(t) history are not tested (see the report's claims tables).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import symrv
from symrv import roll
from symrv.model import FlightCondition
from symrv.quasi_steady import roll_history_quasi_steady, roll_history_three_dof
from tests.oracles import seed000_001_claims as CL

RHO = 0.01  # kg/m³ at 5000 m/s: a lightly damped condition of glover_body (D ≈ 0.009)
LAM = 0.5  # B/E = 0.25 < (B/E)_e of every case, where G > 0


def offset_body(dx_over_d, dy_over_d, eps_deg, Cm0, Cn0=0.0):
    """glover_body with static margin Δx/d and Glover's lateral offset δΔx as y_cg."""
    body = symrv.load_vehicle("glover_body")
    cma = -dx_over_d * body.aero.CN_alpha  # C_Nα Δx = −C_mα d
    delta = CL.delta(math.radians(eps_deg), dy_over_d, dx_over_d)
    return body.replace(
        aero__Cm_alpha=cma,
        aero__Cn_beta=-cma,
        aero__Cm0=Cm0,
        aero__Cn0=Cn0,
        y_cg=delta * dx_over_d * body.d,
    )


def at(vehicle, lam, sign=1):
    base = FlightCondition(velocity=5000.0, density=RHO, roll_rate=float(sign))
    return base.replace(roll_rate=lam * roll.resonance_roll_rate(vehicle, base))


def pdot(vehicle, lam=LAM, sign=1):
    return roll.roll_acceleration(vehicle, at(vehicle, lam, sign))


def test_seed000_fig10_zero_offset_roll_acceleration_negative():
    """Seed 000, text after Fig. 10: Δy/d = 0 (δ = ε = −1°) and G > 0 give ṗ < 0 at every Δx."""
    for x in np.linspace(0.05, 1.0, 20):
        v = offset_body(x, 0.0, CL.FIG10_EPS_DEG, CL.FIG10_CM0)
        assert roll.amplification_parameters(v, at(v, LAM)).G > 0
        assert pdot(v) < 0


@pytest.mark.parametrize("dy_over_d", CL.FIG10_DY_OVER_D[1:])
def test_seed000_fig10_roll_acceleration_reverses_where_delta_vanishes(dy_over_d):
    """Seed 000, text after Fig. 10: with ε = −1° and Δy/d = 0.0050 or 0.00834 the roll
    acceleration changes sign where δ = ε + Δy/Δx does, negative for larger Δx/d and
    positive once the static stability (Δx) has decreased below it."""
    printed = CL.dx_over_d_where_delta_vanishes(math.radians(CL.FIG10_EPS_DEG), dy_over_d)

    def f(x):
        return pdot(offset_body(x, dy_over_d, CL.FIG10_EPS_DEG, CL.FIG10_CM0))

    # 1e-10: the zero of a torque linear in y_cg near y_cg = 0, found to xtol 1e-14
    assert brentq(f, 0.05, 1.0, xtol=1e-14) == pytest.approx(printed, rel=1e-10)
    assert f(1.2 * printed) < 0 < f(0.8 * printed)


def test_seed000_fig8_cot_psi0_positive_and_negative_torque_near_resonance():
    """Seed 000, text before Fig. 8 (C_m0 = 0.010, Δy/d = 0.00834, ε = +1°): cot ψ0 > 0;
    as B/E decreases to 1, G is large and negative (ṗ < 0); below (B/E)_e, G and ṗ0 > 0."""
    for x in np.linspace(0.05, 1.0, 20):
        v = offset_body(x, CL.FIG8_DY_OVER_D, CL.FIG8_EPS_DEG, CL.FIG8_CM0)
        assert roll.cot_psi0(v, at(v, 1.0)) > 0
    v = offset_body(0.5, CL.FIG8_DY_OVER_D, CL.FIG8_EPS_DEG, CL.FIG8_CM0)
    res = roll.amplification_parameters(v, at(v, 1.0))
    assert res.pdot0 > 0 and res.G < -5 and pdot(v, 1.0) < 0
    lam_e = math.sqrt(roll.equilibrium_B_over_E(res.D, res.cot_psi0, 1))
    sub = roll.amplification_parameters(v, at(v, 0.9 * lam_e))
    assert sub.G > 0 and sub.pdot0 > 0 and pdot(v, 0.9 * lam_e) > 0


def test_seed000_offset_alone_always_reduces_roll_rate():
    """Seed 000 Summary item 3 (and the negative Eq. 18 value of Fig. 11 for p > 0): Δy
    alone (C_m0 = C_n0 = 0) gives p ṗ < 0 at every roll rate of either sign."""
    for x in (0.1, 0.3, 0.6):
        v = offset_body(x, 0.00834, 0.0, 0.0)
        for sign in (1, -1):
            for lam in np.linspace(0.05, 3.0, 30):
                c = at(v, lam, sign)
                assert roll.roll_acceleration(v, c) * c.roll_rate < 0


def test_seed000_offset_alone_appreciable_at_low_stability_and_near_resonance():
    """Seed 000 Summary item 3: the Δy torque is larger at lower Δx/d (fixed B/E) and peaks
    at roll-yaw resonance."""
    mags = [abs(pdot(offset_body(x, 0.00834, 0.0, 0.0))) for x in np.linspace(0.05, 1.0, 20)]
    assert np.all(np.diff(mags) < 0)
    v = offset_body(0.3, 0.00834, 0.0, 0.0)
    lams = np.linspace(0.3, 2.0, 341)
    peak = lams[int(np.argmax([abs(pdot(v, lam)) for lam in lams]))]
    assert peak == pytest.approx(1.0, abs=0.01)  # the grid step is 0.005


def test_seed000_cn0_changes_sign_of_eq18_torque():
    """Seed 000 Summary item 5 and Eq. 18: with C_m0 = 0 the torque changes sign at the zero
    of the printed bracket δ²Δx/d − δC_n0/C_A, i.e. C_n0 = δ C_A Δx/d."""
    dx, dy = 0.3, 0.00834
    base = offset_body(dx, dy, 0.0, 0.0)
    cond = at(base, LAM)
    root = brentq(
        lambda c: roll.roll_acceleration(offset_body(dx, dy, 0.0, 0.0, Cn0=c), cond),
        -0.01,
        0.01,
        xtol=1e-16,
    )
    printed = CL.cn0_where_eq18_bracket_vanishes(CL.delta(0.0, dy, dx), base.aero.CA, dx)
    # 1e-8: a root of size 5e-4 found to xtol 1e-16, torque linear in C_n0
    assert root == pytest.approx(printed, rel=1e-8)


TREND_ENTRY = {"velocity0": 6700.0, "gamma_deg": -25.0, "altitude0": 60e3, "p0": 1.0}


def trend_body(dy_over_d=1e-4, Cm0=1e-4, dx_scale=1.0, mass_scale=1.0, Ix_scale=1.0):
    body = symrv.load_vehicle("glover_body")
    cma = -body.static_margin * dx_scale * body.aero.CN_alpha
    return body.replace(
        aero__Cm_alpha=cma,
        aero__Cn_beta=-cma,
        aero__Cm0=Cm0,
        mass=body.mass * mass_scale,
        Ix=body.Ix * Ix_scale,
        y_cg=dy_over_d * body.d,
    )


def change_to_impact(vehicle, velocity0, gamma_deg, altitude0, p0):
    """Quasi-steady (p_f − p_i, V_i − V_f) at h = 0 of a straight entry."""
    t = np.linspace(0.0, 200.0, 4001)
    h = roll_history_quasi_steady(
        vehicle, p0, t, velocity0=velocity0, gamma=math.radians(gamma_deg), altitude0=altitude0
    )
    k = int(np.argmax(h.altitude <= 0))
    w = h.altitude[k - 1] / (h.altitude[k - 1] - h.altitude[k])
    p_f = h.p[k - 1] + w * (h.p[k] - h.p[k - 1])
    V_f = h.velocity[k - 1] + w * (h.velocity[k] - h.velocity[k - 1])
    return p_f - p0, velocity0 - V_f


def test_seed000_summary6_roll_change_matches_eq9_closed_form():
    """Seed 000 Summary item 6 regime (p ≪ ω): the quasi-steady roll change to impact is Eq. 9
    integrated with the drag equation, Δp = M d C_m0 δ (V_i − V_f)/(I_X C_A)."""
    body = trend_body()
    dp, dV = change_to_impact(body, **TREND_ENTRY)
    delta = body.y_cg / (body.static_margin * body.d)
    closed = CL.roll_change_low_roll_rate(
        body.mass, body.Ix, body.d, body.aero.Cm0, delta, body.aero.CA, dV
    )
    # 1 %: G = 1 + O(λ²), and λ = p/p_cr ≲ 0.15 over the drag pulse (measured 5e-4)
    assert dp == pytest.approx(closed, rel=0.01)


@pytest.mark.parametrize(
    ("item", "body_kw", "entry_kw"),
    [
        ("a) initial velocity up", {}, {"velocity0": 7000.0}),
        ("b) |flight-path angle| down", {}, {"gamma_deg": -20.0}),
        ("c) |Δy/d| up", {"dy_over_d": 1.2e-4}, {}),
        ("d) W/C_AS up", {"mass_scale": 1.2}, {}),
        ("e) I_X/C_m0Sd down", {"Ix_scale": 0.8}, {}),
        ("f) Δx/d down", {"dx_scale": 0.8}, {}),
    ],
)
def test_seed000_summary6_trends(item, body_kw, entry_kw):
    """Seed 000 Summary item 6 a)–f): the total roll change from entry to impact increases."""
    base, _ = change_to_impact(trend_body(), **TREND_ENTRY)
    changed, _ = change_to_impact(trend_body(**body_kw), **{**TREND_ENTRY, **entry_kw})
    assert base > 0
    assert changed > base, item


def drop_at_first_resonance(history):
    """p_i minus the mean p over 0.8 ≥ λ ≥ 0.6 after the first λ = 1 crossing (before max q')."""
    lam = history.p / history.p_cr
    assert lam[0] > 1.0
    k = int(np.argmax(lam <= 1.0))
    n = np.arange(lam.size)
    after = (n > k) & (lam <= 0.8) & (lam >= 0.6) & (n < np.argmax(history.p_cr))
    assert after.sum() > 10
    return history.p[0] - history.p[after].mean()


@pytest.mark.parametrize("method", [roll_history_quasi_steady, roll_history_three_dof])
@pytest.mark.parametrize("p0", [15.0, 45.0])
def test_seed001_mass_asymmetry_drop_at_first_resonance_below_bound(method, p0):
    """Seed 001, paragraph before the RVRTV description: z_cg/d = 0.00333 alone "would cause
    less than a 1.8 rad/sec reduction in roll rate at first resonance" (RVRTV, the paper's
    entry; its initial roll rates are not printed, these are the report's)."""
    rv = symrv.load_vehicle("rvrtv")
    veh = rv.replace(z_cg=CL.SEED001_ZCG_OVER_D * rv.d)
    t = np.linspace(0.0, 20.0, 4001)
    drop = drop_at_first_resonance(method(veh, p0, t, **CL.SEED001_ENTRY))
    assert 0.0 < drop < CL.SEED001_FIRST_RESONANCE_DROP_BOUND
