"""Stability maps: criteria by name, CLI spellings, values against other paths, bad input."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import symrv
from symrv import maps, plotting
from symrv.linear import linear_model
from symrv.model import FlightCondition, ParameterError
from symrv.stability.modes import critical_frequencies


@pytest.fixture(scope="module")
def g115():
    """The RVRTV with seed 004's static-moment asymmetry (G = 1.15)."""
    return symrv.load_vehicle("rvrtv").replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267)


@pytest.fixture(scope="module")
def static_map(g115):
    return maps.stability_map(
        g115, "static", "altitude", "roll-rate", (20e3, 60e3), (0.0, 40.0), n=(41, 31), tol=1e-12
    )


def test_names_are_listed():
    expected = (
        "static c theta1 psi1 hurwitz max_real_eig roll_torque lock_in "
        "static_ratio trim_magnification ball_N2 roll_amplification"
    )
    assert list(maps.criteria()) == expected.split()
    p = maps.parameters("static")
    assert p["altitude"] == "m" and p["roll_rate"] == "rad/s" and p["velocity"] == "m/s"
    assert "Cm_alpha" in p and "mass" in p and "Iz" in p
    assert list(maps.parameters("static_ratio")) == ["lambda_p", "G", "mu_p", "mu_y"]


def test_static_values_equal_the_linear_model_quartic(g115, static_map):
    """ℓ on the grid vs ``linear_model(...).charpoly()`` (compiled 4×4 model, seed 004 Eq. 7)."""
    m = static_map
    for i, j in ((0, 0), (5, 17), (30, 40), (12, 3)):
        h, p = m.x[j], m.y[i]
        cond = FlightCondition.from_altitude(h, maps.DEFAULT_CONDITION["velocity"], p)
        ell = linear_model(g115, cond).charpoly()[4]
        assert m.values[i, j] == pytest.approx(ell, rel=1e-9, abs=1e-12 * abs(ell) + 1e-300)


def test_routh_and_eigenvalue_criteria_against_numpy(g115):
    h = np.array([25e3, 40e3, 55e3])
    p = np.array([5.0, 15.0, 35.0])
    values = {
        c: maps.criterion_values(g115, c, "altitude", "roll_rate", h, p)
        for c in ("c", "theta1", "psi1", "max_real_eig")
    }
    for k in range(3):
        cond = FlightCondition.from_altitude(h[k], maps.DEFAULT_CONDITION["velocity"], p[k])
        lm = linear_model(g115, cond)
        _, c, f, kk, ell = lm.charpoly()
        theta1 = f - kk / c
        assert values["c"][k] == pytest.approx(c, rel=1e-10)
        assert values["theta1"][k] == pytest.approx(theta1, rel=1e-9)
        assert values["psi1"][k] == pytest.approx(kk - c * ell / theta1, rel=1e-8)
        assert values["max_real_eig"][k] == pytest.approx(lm.eigenvalues().real.max(), abs=1e-10)


def test_static_boundary_lies_between_the_resonances(g115, static_map):
    """Seed 004 H4-T2: ℓ < 0 only between λ_p = 1 and λ_y = Gλ_p = 1; ℓ = 0 on the curve."""
    m = static_map
    assert 0.0 < m.region_fraction < 0.5
    assert len(m.boundaries) == 2
    V = maps.DEFAULT_CONDITION["velocity"]
    for curve in m.boundaries:
        assert curve.max_distance < 1e-11
        for h, p in curve.points[::7]:
            cond = FlightCondition.from_altitude(h, V, p)
            cf = critical_frequencies(g115, cond)
            assert min(cf.lambda_p, cf.lambda_y) <= 1.0 + 1e-9
            assert max(cf.lambda_p, cf.lambda_y) >= 1.0 - 1e-9
            # ℓ vanishes to rounding relative to its terms B_αB_β (seed 004 Eq. 7)
            lm = linear_model(g115, cond)
            scale = abs(lm.coefficients["B_alpha"] * lm.coefficients["B_beta"]) + 1e-300
            assert abs(lm.charpoly()[4]) / scale < 1e-8


def test_symmetric_vehicle_is_never_statically_unstable():
    """Seed 004 X-5: for symmetric derivatives ℓ = |B̄|² > 0, so no region and no boundary."""
    m = maps.stability_map("rvrtv", "static", "altitude", "roll_rate", n=21)
    assert m.region_fraction == 0.0 and m.boundaries == ()
    assert np.all(m.values > 0)


def test_cli_spellings_and_json(static_map, g115):
    same = maps.stability_map(
        g115, "theta2", "Altitude", "roll_rate", (20e3, 60e3), (0.0, 40.0), n=(41, 31), trace=False
    )
    np.testing.assert_array_equal(same.values, static_map.values)
    d = json.loads(json.dumps(static_map.to_dict()))
    assert d["criterion"] == "static" and d["vehicle"] == "rvrtv"
    assert d["x"]["name"] == "altitude" and d["x"]["unit"] == "m" and d["x"]["n"] == 41
    assert d["y"]["name"] == "roll_rate" and d["y"]["unit"] == "rad/s" and d["y"]["n"] == 31
    fr = d["fractions"]
    assert fr["region"] + fr["outside"] + fr["undefined"] == pytest.approx(1.0)
    assert fr["region"] == pytest.approx(static_map.region_fraction)
    assert len(d["boundaries"]) == 2 and len(d["boundaries"][0]["points"]) > 10


def test_trim_magnification_level_one_closed_form():
    """Seed 001 Eq. 3 with δ = 0: |ξ_T/ξ_TR| = 1/|(1 − λ²) + iμλ| = 1 on λ² = 2 − μ²."""
    m = maps.stability_map(
        None, "magnification", "mu", "lam", (0.0, 1.2), (0.2, 2.0), n=25, tol=1e-13
    )
    assert len(m.boundaries) == 1
    mu, lam = m.boundaries[0].points.T
    np.testing.assert_allclose(lam, np.sqrt(2.0 - mu**2), rtol=0, atol=1e-11)
    # magnified below the curve (the quasi-static trim grows towards resonance)
    LAM = m.y[:, None] + 0 * m.x
    assert np.all(m.region[LAM < np.sqrt(2 - m.x[None, :] ** 2) - 0.05])


def test_ball_existence_boundary_against_polynomial_roots():
    """Thesis Ch. VI: traced N² = 0 points are roots of the N² polynomial (numpy.roots path)."""
    from symrv.variable_asymmetry import RatioParameters, real_N_boundaries

    fixed = {"alpha_TR": 0.01, "beta_TR": 0.004, "h_a": 0.003, "h_b": 0.02}
    m = maps.stability_map(
        None, "ball_N2", "lam", "mu", (0.2, 3.0), (0.05, 1.0), n=31, fixed=fixed, tol=1e-13
    )
    assert m.boundaries and 0.0 < m.region_fraction < 1.0
    params = RatioParameters(theta_TR=complex(0.004, 0.01), h_a=0.003, h_b=0.02)
    for curve in m.boundaries:
        for lam, mu in curve.points[::5]:
            roots = real_N_boundaries(mu, params, lam_max=10.0)
            assert np.min(np.abs(roots - lam)) < 1e-8


def test_roll_amplification_zero_is_glover_equilibrium():
    """Seed 000 Eq. 16: G = 0 at (B/E)_e = ¼{[(D cot ψ0)² + 4]^½ − D cot ψ0}² (p > 0)."""
    m = maps.stability_map(
        None,
        "roll_amplification",
        "D",
        "B_over_E",
        (0.05, 1.0),
        (0.2, 2.0),
        n=21,
        fixed={"cot_psi0": 1.5},
        tol=1e-13,
    )
    assert len(m.boundaries) == 1
    D, X = m.boundaries[0].points.T
    k = D * 1.5
    np.testing.assert_allclose(X, 0.25 * (np.sqrt(k**2 + 4) - k) ** 2, atol=1e-11)


def test_plot_is_deterministic_and_overlays_a_trajectory(tmp_path, static_map, g115):
    h = np.linspace(55e3, 25e3, 50)
    traj = {"altitude": h, "p": np.linspace(6.0, 30.0, 50)}
    m = maps.stability_map(
        g115,
        "static",
        "altitude",
        "roll_rate",
        (20e3, 60e3),
        (0.0, 40.0),
        n=(41, 31),
        trajectory=traj,
    )
    np.testing.assert_array_equal(m.trajectory[0], h)
    a = plotting.save(m.plot(), tmp_path / "a.png").read_bytes()
    b = plotting.save(m.plot(), tmp_path / "b.png").read_bytes()
    assert a == b and a[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="no 'roll_rate' history"):
        maps.stability_map(
            g115, "static", "altitude", "roll_rate", n=5, trace=False, trajectory={"altitude": h}
        )


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"x": "altitud"}, r"unknown parameter 'altitud'.*valid parameters: altitude, density"),
        ({"criterion": "stattic"}, r"unknown criterion 'stattic'; valid criteria: static, c,"),
        ({"x_range": (5.0, 5.0)}, r"x_range = \(5.0, 5.0\): expected lo < hi \(m\)"),
        ({"x_range": (6e4, 1e4)}, r"x_range = .*expected lo < hi"),
        ({"y_range": (0.0, math.inf)}, r"y_range = \(0.0, inf\): expected finite lo and hi"),
        ({"y_range": (0.0, math.nan)}, r"y_range = .*expected finite lo and hi"),
        ({"y_range": (1.0,)}, r"y_range = \(1.0,\): expected a pair"),
        ({"n": 1}, r"n \(altitude\) = 1: expected an integer ≥ 2"),
        ({"n": (10, 2.5)}, r"n \(roll_rate\) = 2.5: expected an integer ≥ 2"),
        ({"n": (10, 10, 10)}, r"n = \(10, 10, 10\): expected an integer or a pair"),
        ({"y": "altitude"}, r"same parameter 'altitude'"),
        ({"y": "density"}, r"both set the density"),
        ({"fixed": {"velocity": math.nan}}, r"fixed\['velocity'\] = nan: expected a finite"),
        ({"fixed": {"bogus": 1.0}}, r"unknown parameter 'bogus'"),
        ({"x": "Cm0"}, r"x_range = None: expected a range \(lo, hi\) for 'Cm0'"),
        ({"vehicle": None}, r"needs a vehicle"),
    ],
)
def test_bad_input_is_refused_with_a_clear_message(kwargs, match):
    args = {
        "vehicle": "rvrtv",
        "criterion": "static",
        "x": "altitude",
        "y": "roll-rate",
        "x_range": None,
        "y_range": None,
        "n": 5,
    }
    args.update(kwargs)
    with pytest.raises(ValueError, match=match) as info:
        maps.stability_map(**args, trace=False)
    if "range" in match or match.startswith("n ") or "fixed[" in match:
        assert isinstance(info.value, ParameterError)


def test_lock_in_criterion_is_the_roll_ratio_rate_of_thesis_eq_3_2():
    """λ̇ on the map (compiled grid evaluator) against symrv.lockin.roll_ratio_rate (its own
    CasADi function) at λ = p/p_cr, with and without a ṗ_cr/p_cr term; the traced λ̇ = 0
    locus holds lock_in_equilibria's λ_eq."""
    import symrv
    from symrv.lockin import lock_in_equilibria, roll_ratio_rate
    from symrv.model import FlightCondition
    from symrv.stability.modes import critical_frequencies

    rv = symrv.load_vehicle("rvrtv").replace(z_cg=0.001, aero__Cm0=0.0005)
    h = np.array([25e3, 30e3, 40e3])
    p = np.array([5.0, 12.0, 20.0])
    V = maps.DEFAULT_CONDITION["velocity"]
    for rate in (0.0, 0.05):
        got = maps.criterion_values(
            rv, "lock_in", "altitude", "roll_rate", h, p, fixed={"pcr_rate": rate}
        )
        for k in range(3):
            cond = FlightCondition.from_altitude(float(h[k]), V, float(p[k]))
            lam = p[k] / critical_frequencies(rv, cond).p_crp
            ref = roll_ratio_rate(rv, cond, lam, pcr_rate=rate)
            assert got[k] == pytest.approx(ref, rel=1e-9, abs=1e-12)
    locking = rv.replace(z_cg=0.002, aero__Cm0=0.0, aero__Cn0=0.001)  # out of plane: locks
    m = maps.stability_map(
        locking, "lock_in", "altitude", "roll_rate", (25e3, 35e3), (1.0, 80.0), n=41
    )
    assert m.boundaries
    # every traced vertex is a lock-in point: λ_eq · p_cr of lock_in_equilibria there
    points = np.concatenate([c.points for c in m.boundaries])
    for h_k, p_k in points[:: max(1, len(points) // 5)]:
        cond = FlightCondition.from_altitude(float(h_k), V, 1.0)
        p_cr = critical_frequencies(locking, cond).p_crp
        eq = lock_in_equilibria(locking, cond)
        assert eq
        assert min(abs(e.lam * p_cr - p_k) for e in eq) < 1e-6 * p_k
