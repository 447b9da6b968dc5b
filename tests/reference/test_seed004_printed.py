"""Seed 004 Table 1 from an atmosphere and vehicle inferred from four of its rows.

The reference is the printed table (tests/oracles/seed004_table1.py). Six
parameters (exponential atmosphere ρ0, H; inertia I; χ = I_X/I; C_Nα, C_mq for
the two damping brackets) are fitted here, independently of the report
script, to the numerical λ_s, ω_s of the 200, 100, 50 and 5 kft rows; the
tests check the rows *not* fitted, and the Eq. 42 band edges the text quotes.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq, least_squares

import symrv
from symrv.atmosphere import EXPONENTIAL_RHO0, EXPONENTIAL_SCALE_HEIGHT, ExponentialAtmosphere
from symrv.linear import linear_model
from symrv.stability import modes
from symrv.trajectory import StraightEntry
from tests.oracles import seed004_table1 as T

FT = 0.3048
FITTED = (200e3, 100e3, 50e3, 5e3)
HELD_OUT = (150e3, 75e3, 25e3)

# Tolerances. Fitting all 14 numerical entries leaves residuals up to 2.3e-3 in λ_s and
# 0.043 rad/s in ω_s (at 200 kft): the floor of an exponential atmosphere with the
# Allen–Eggers speed against the paper's trajectory. A prediction is held to that floor
# with a margin of 1.3–1.5: λ_s to 3e-3 relative, ω_s to 0.06 rad/s absolute (ω_s = ω0 − Δω
# is a difference of ≈ 17 rad/s terms, so its error scales with Δω, not with ω_s; 0.06 rad/s
# is 0.36 % of (1 − χ)p). The catalogue RVRTV on the US 1976 atmosphere misses by 20–35 %.
LAMBDA_RTOL = 3e-3
OMEGA_ATOL = 0.06


def _vehicle(x):
    _, _, inertia, chi, cna, cmq = x
    return symrv.load_vehicle("rvrtv").replace(
        d=T.BASE_DIAMETER_FT * FT,
        Ix=chi * inertia,
        Iy=inertia,
        Iz=inertia,
        aero__Cm_alpha=T.CM_ALPHA,
        aero__Cn_beta=T.CN_BETA,
        aero__CN_alpha=cna,
        aero__CY_beta=-cna,
        aero__CZ_alpha=-cna,
        aero__Cm_q=cmq,
        aero__Cn_r=cmq,
    )


def _trajectory(x, vehicle):
    atm = ExponentialAtmosphere(rho0=float(x[1]), scale_height=float(x[0]))
    return StraightEntry(
        vehicle, T.V0_FPS * FT, np.radians(T.GAMMA_DEG), T.H0_FT * FT, atmosphere=atm
    )


def _slow(x, h_ft, method="exact"):
    v = _vehicle(x)
    cond = _trajectory(x, v).condition(h_ft * FT, T.ROLL_RATE)
    return modes.epicyclic_modes(v, cond, method)


@pytest.fixture(scope="module")
def fitted():
    """Parameters fitted to the numerical columns of FITTED only, from a neutral start."""
    base = symrv.load_vehicle("rvrtv")
    start = np.array(
        [
            EXPONENTIAL_SCALE_HEIGHT,
            EXPONENTIAL_RHO0,
            base.Iy,
            base.Ix / base.Iy,
            base.aero.CN_alpha,
            base.aero.Cm_q,
        ]
    )

    def residuals(y):
        x = y * start
        out = []
        for h in FITTED:
            m, row = _slow(x, h), T.ROWS[h]
            out += [
                m.lambda_s / row["lambda_numerical"] - 1,
                abs(m.omega_s) / abs(row["omega_numerical"]) - 1,
            ]
        return out

    sol = least_squares(residuals, np.ones(6), xtol=1e-12, ftol=1e-12, gtol=1e-12)
    return sol.x * start


@pytest.mark.parametrize("h", HELD_OUT)
def test_held_out_rows_are_predicted(fitted, h):
    """λ_s, ω_s numerical at rows not fitted; Table 1's ω sign is opposite to Eq. 45's."""
    row = T.ROWS[h]
    m = _slow(fitted, h)
    assert m.lambda_s == pytest.approx(row["lambda_numerical"], rel=LAMBDA_RTOL)
    assert -m.omega_s == pytest.approx(row["omega_numerical"], abs=OMEGA_ATOL)


@pytest.mark.parametrize("h", [r[0] for r in T.TABLE1 if r[0] != 75e3])
def test_analytic_columns_agree_with_the_closed_form(fitted, h):
    """Printed analytic λ_s, ω_s vs symrv's closed form (Eqs. 31–34), every row but 75 kft.

    The closed form adds its own error to the floor; the paper's analytic − numerical ω_s
    difference is up to 0.19 rad/s (5 kft) where symrv's is 0.06, so ω gets 0.06 + 0.13.
    """
    row = T.ROWS[h]
    m = _slow(fitted, h, "approx")
    assert m.lambda_s == pytest.approx(row["lambda_analytic"], rel=LAMBDA_RTOL)
    assert -m.omega_s == pytest.approx(row["omega_analytic"], abs=OMEGA_ATOL + 0.13)


def test_75kft_analytic_frequency_is_off_trend(fitted):
    """The printed 75 kft analytic − numerical ω_s gap is far larger than the closed form's.

    Elsewhere (100, 50, 25, 5 kft) the printed gap is at most 3.0× symrv's; at 75 kft
    the printed −41.770 makes it 15×. A reproduction that loses the closed form's error
    law, or a correct 75 kft entry, makes the ratio fall below 5.
    """

    def ratio(h):
        row = T.ROWS[h]
        printed = abs(row["omega_analytic"]) - abs(row["omega_numerical"])
        ours = abs(_slow(fitted, h, "approx").omega_s) - abs(_slow(fitted, h).omega_s)
        return printed / ours

    assert all(ratio(h) < 4 for h in (100e3, 50e3, 25e3, 5e3))
    assert ratio(75e3) > 5


def _mu_product_at_resonance(x, factor):
    c = T.AVERAGE_STATIC_SLOPE
    v = _vehicle(x).replace(aero__Cm_alpha=-c, aero__Cn_beta=c)
    traj = _trajectory(x, v)
    h = brentq(
        lambda h: modes.critical_frequencies(v, traj.condition(h, T.ROLL_RATE)).lambda_p - 1,
        60e3 * FT,
        200e3 * FT,
    )
    cf = modes.critical_frequencies(v, traj.condition(h, T.ROLL_RATE))
    # μ read independently off the derived pair coefficient E_α = p k_p p_crp μ_p (Eq. 10)
    lm = linear_model(v, traj.condition(h, T.ROLL_RATE))
    kp = (v.Iz - v.Ix) / v.Iy
    mu = lm.coefficients["E_alpha"] / (T.ROLL_RATE * kp * cf.p_crp)
    assert mu == pytest.approx(cf.mu_p, rel=1e-9)
    return (factor * mu) ** 2


def _edges(M):
    # ℓ ∝ G²x² − (G² − GM + 1)x + 1 in x = λ_p² (Eq. 40) has a double root when
    # (G² − GM + 1)² = 4G², i.e. G² − (2 + M)G + 1 = 0.
    r = np.roots([1.0, -(2.0 + M), 1.0])
    return tuple(sorted(np.round(r.real, 3)))


def test_quoted_band_edges_need_twice_the_eq17_mu(fitted):
    """Item 4: Eq. 17–18's μ gives edges 0.993/1.007; twice that μ gives the quoted 0.986/1.014."""
    assert _edges(_mu_product_at_resonance(fitted, 1.0)) != T.BAND_EDGES_G
    assert _edges(_mu_product_at_resonance(fitted, 2.0)) == T.BAND_EDGES_G
