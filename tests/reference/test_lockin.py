"""Roll-rate-ratio equation and lock-in (thesis Eqs. 3-2 to 3-4)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import symrv
from symrv import lockin, roll
from symrv.symbolic import lockin as lockin_derivation
from symrv.symbolic import trim as trim_derivation
from symrv.symbolic.symbols import SYM as s
from symrv.symbolic.symbols import ratio_symbols, roll_ratio_symbols
from symrv.trim import trim_ratios
from tests.oracles import paper_forms as P
from tests.oracles.compare import assert_equal_at_random_points

LAM, PCR_RATE = roll_ratio_symbols()["lam"], roll_ratio_symbols()["pcr_rate"]
REGION = {
    s.Cm_alpha: -sp.Symbol("mCma", positive=True),
    s.It: s.Ix + sp.Symbol("dI", positive=True),
}


def test_eq3_2_roll_ratio_equation():
    """λ̇ = ṗ/p_cr − λṗ_cr/p_cr with the model's roll torque equals thesis Eq. 3-2."""
    derived = lockin_derivation.roll_ratio_equation(with_trim=False)
    ref = P.thesis_roll_ratio(LAM, PCR_RATE)
    assert_equal_at_random_points(derived.subs(REGION), ref.subs(REGION), seed=32)


def test_eq3_4_trim_derivatives_corrected():
    """∂α/∂λ, ∂β/∂λ from differentiating the derived trim equal the corrected Eq. 3-4;
    the printed pair (labels swapped, +2λβ_J D) does not."""
    r = ratio_symbols()
    da, db = lockin_derivation.trim_derivatives()
    lam, mu = r["lam"], r["mu"]
    # Thesis A, B at λ = 0 are the reference trims; β_J, α_J are δ_β, δ_α.
    ref_a, ref_b = P.thesis_trim_derivatives(
        lam, mu, r["beta_TR"], r["alpha_TR"], r["delta_beta"], r["delta_alpha"]
    )
    assert_equal_at_random_points(da, ref_a, seed=34)
    assert_equal_at_random_points(db, ref_b, seed=35)
    printed_a, printed_b = P.thesis_trim_derivatives(
        lam, mu, r["beta_TR"], r["alpha_TR"], r["delta_beta"], r["delta_alpha"], printed=True
    )
    with pytest.raises(AssertionError):
        assert_equal_at_random_points(da, printed_a, seed=36)
    with pytest.raises(AssertionError):
        assert_equal_at_random_points(db, printed_b, seed=37)


def test_eq3_4_liapunov_coefficient():
    """∂λ̇/∂λ = [C_Nθ/(I'_x p_cr)](−δY ∂α/∂λ + δZ ∂β/∂λ) + C_lp d/(2V I'_x) − ṗ_cr/p_cr."""
    defs = trim_derivation.ratio_definitions()
    lam_dot = lockin_derivation.roll_ratio_equation()
    slope = sp.diff(lam_dot, LAM)
    r = ratio_symbols()
    da, db = lockin_derivation.trim_derivatives()
    # the ratio symbols back in the model's (λ stays the symbol LAM of the printed form)
    back = {r[k]: defs[k] for k in ("mu", "alpha_TR", "beta_TR", "delta_alpha", "delta_beta")}
    back[r["lam"]] = LAM
    QS = s.qbar * s.S
    p_cr = defs["p_cr"]
    Ixp = s.Ix / (QS * s.d)
    dY, dZ = -s.y_cg / s.d, -s.z_cg / s.d
    ref = (s.CN_alpha / (Ixp * p_cr)) * (-dY * da.xreplace(back) + dZ * db.xreplace(back)) + (
        s.Cl_p * s.d / (2 * s.V * Ixp) - PCR_RATE
    )
    fixed = {s.Jxy: 0, s.Jxz: 0}
    assert_equal_at_random_points(
        slope.subs(fixed).subs(REGION), ref.subs(fixed).subs(REGION), seed=38
    )


def _vehicle(**asym):
    return symrv.load_vehicle("rvrtv").replace(**asym)


COND = symrv.FlightCondition(velocity=5000.0, density=0.0184, roll_rate=1.0)


def test_out_of_plane_asymmetry_locks_in_near_resonance():
    """z_cg with a yaw-moment asymmetry: λ̇ > 0 below resonance, < 0 above ⇒ a stable
    equilibrium close to λ = 1 (lock-in; thesis Fig. 3 discussion)."""
    eqs = lockin.lock_in_equilibria(_vehicle(z_cg=0.002, aero__Cn0=0.001), COND)
    assert len(eqs) == 1
    assert eqs[0].stable and abs(eqs[0].lam - 1) < 0.01
    # the same torque reversed gives an unstable equilibrium (λ is repelled)
    eqs = lockin.lock_in_equilibria(_vehicle(z_cg=0.002, aero__Cn0=-0.001), COND)
    assert len(eqs) == 1 and not eqs[0].stable


def test_equilibrium_is_zero_of_roll_rate_and_slope_sign():
    vehicle = _vehicle(z_cg=0.002, aero__Cn0=0.001)
    for eq in lockin.lock_in_equilibria(vehicle, COND):
        assert abs(lockin.roll_ratio_rate(vehicle, COND, eq.lam)) < 1e-9
        h = 1e-6
        fd = (
            lockin.roll_ratio_rate(vehicle, COND, eq.lam + h)
            - lockin.roll_ratio_rate(vehicle, COND, eq.lam - h)
        ) / (2 * h)
        assert eq.slope == pytest.approx(fd, rel=1e-5)


def test_pcr_rate_moves_the_equilibrium_off_zero_torque():
    """With ṗ_cr ≠ 0 the lock-in sits where the torque balances λṗ_cr/p_cr (thesis Eq. 3-2)."""
    vehicle = _vehicle(z_cg=0.002, aero__Cn0=0.001)
    base = lockin.lock_in_equilibria(vehicle, COND)[0]
    moved = lockin.lock_in_equilibria(vehicle, COND, pcr_rate=0.5)[0]
    assert moved.lam != pytest.approx(base.lam, abs=1e-6)
    torque = lockin.roll_ratio_rate(vehicle, COND, moved.lam)  # λ̇ with ṗ_cr = 0
    assert torque == pytest.approx(moved.lam * 0.5, rel=1e-9)


def test_torque_scales_as_sqrt_q():
    """The torque terms of Eq. 3-2 scale as Q^½ at fixed λ (with μ held at zero so that the
    trim does not change with density); the λṗ_cr/p_cr term does not depend on Q."""
    rv = symrv.load_vehicle("rvrtv")
    a = rv.aero
    cm_q = -2 * (a.CA - a.CN_alpha) * (rv.Iy - rv.Ix) / (rv.mass * rv.d**2)  # μ = 0
    vehicle = rv.replace(z_cg=0.002, aero__Cn0=0.001, aero__Cm_q=cm_q)  # out-of-plane
    lam = np.array([0.3, 0.7, 1.5, 2.5])
    c4 = COND.replace(density=4 * COND.density)
    ratio = lockin.roll_ratio_rate(vehicle, c4, lam) / lockin.roll_ratio_rate(vehicle, COND, lam)
    np.testing.assert_allclose(ratio, 2.0, rtol=1e-9)
    d1 = lockin.roll_ratio_rate(vehicle, COND, lam, 0.3) - lockin.roll_ratio_rate(
        vehicle, COND, lam
    )
    d4 = lockin.roll_ratio_rate(vehicle, c4, lam, 0.3) - lockin.roll_ratio_rate(vehicle, c4, lam)
    np.testing.assert_allclose(d1, -0.3 * lam, rtol=1e-9)
    np.testing.assert_allclose(d4, d1, rtol=1e-9)


def test_refuses_unstable_vehicle():
    with pytest.raises(ValueError, match="imaginary"):
        lockin.roll_ratio_rate(_vehicle(aero__Cm_alpha=0.01), COND, 0.5)


@pytest.mark.parametrize(
    "asym",
    [
        {"z_cg": 0.002, "aero__Cn0": 0.001},
        {"z_cg": 0.002, "aero__Cn0": 0.001, "aero__Cm0": 0.0005},
        {"y_cg": -0.001, "aero__Cm0": 0.001, "aero__Cn0": -0.0004},
    ],
)
def test_glover_equilibrium_equals_thesis_lock_in_at_frozen_q(asym):
    """X-14: with q' frozen (ṗ_cr = 0) the thesis's λ̇ = 0 equilibrium is Glover's G = 0
    roll equilibrium (B/E)_e for the same asymmetry.  Without drag deceleration the two
    differ only by Glover's damping × lift product in E (O(ε²); 3e-5 here)."""
    vehicle = _vehicle(**asym).replace(aero__CA=0.0)
    eqs = lockin.lock_in_equilibria(vehicle, COND)
    assert eqs, "no lock-in equilibrium"
    p_cr = trim_ratios(vehicle, COND.replace(roll_rate=1.0)).p_cr
    p_glover = roll.equilibrium_roll_rate(vehicle, COND.replace(roll_rate=eqs[0].lam * p_cr))
    assert eqs[0].lam * p_cr == pytest.approx(p_glover, rel=2e-4)  # measured 3e-5
