"""Every physical argument of the public Python API takes SI numbers, unit strings and pint.

The data model has its own test (``test_model``); these are the simulator, the
stability map and the large-angle theory, each run twice, once with SI
numbers and once with the same values in other units, and compared.
"""

from __future__ import annotations

import math

import numpy as np
import pint
import pytest

import symrv
from symrv import autorotation as A
from symrv import maps
from symrv.model import ParameterError
from symrv.simulate import Ball, InitialState, six_dof

FT = 0.3048  # exact, by definition of the foot
UREG = pint.UnitRegistry()


def test_initial_state_and_ball_take_quantities_and_angles_are_angles():
    by_units = InitialState(
        altitude="180 kft",
        velocity=UREG.Quantity(21600, "ft/s"),
        flight_path_angle="-20.6 deg",
        alpha="10 deg",
        beta=UREG.Quantity(2, "degree"),
        p="3 rev/s",
        q="30 rpm",
    )
    assert by_units.altitude == pytest.approx(180_000 * FT, rel=1e-14)
    assert by_units.velocity == pytest.approx(21600 * FT, rel=1e-14)
    assert by_units.alpha == pytest.approx(math.radians(10.0), rel=1e-14)
    assert by_units.beta == pytest.approx(math.radians(2.0), rel=1e-14)
    assert by_units.p == pytest.approx(6 * math.pi, rel=1e-14)
    assert by_units.q == pytest.approx(math.pi, rel=1e-14)
    ball = Ball(mass="1 lb", station="-2.5 ft", radius="1 ft", damping=0.5, phidot="1 rev/s")
    assert (ball.mass, ball.station) == pytest.approx((0.45359237, -2.5 * FT), rel=1e-14)
    assert ball.phidot == pytest.approx(2 * math.pi, rel=1e-14)


def test_six_dof_takes_t_end_and_stop_altitude_in_units():
    rv = symrv.load_vehicle("rvrtv")
    start = InitialState(altitude=30e3, velocity=5e3, alpha="5 deg", p=10.0)
    si = six_dof(rv, start, 0.5, mode="frozen", n_out=11)
    units = six_dof(rv, start, "500 ms", mode="frozen", n_out=11, max_total_alpha="80 deg")
    np.testing.assert_array_equal(si.t, units.t)
    np.testing.assert_allclose(units.states["alpha"], si.states["alpha"], rtol=1e-12, atol=0)
    with pytest.raises(ParameterError, match=r"six_dof\.t_end = '2 ft': expected a time"):
        six_dof(rv, start, "2 ft", mode="frozen")


def test_stability_map_ranges_and_fixed_values_take_units():
    kw = dict(n=9, trace=False)
    si = maps.stability_map(
        "rvrtv_g115",
        "static",
        "altitude",
        "roll_rate",
        (0.0, 200e3 * FT),
        (0.0, 12 * math.pi),
        fixed={"velocity": 21600 * FT},
        **kw,
    )
    units = maps.stability_map(
        "rvrtv_g115",
        "static",
        "altitude",
        "roll_rate",
        ("0 ft", "200 kft"),
        ("0 rpm", UREG.Quantity(6, "revolution/s")),
        fixed={"velocity": "21600 ft/s"},
        **kw,
    )
    np.testing.assert_allclose(units.x, si.x, rtol=1e-14)
    np.testing.assert_allclose(units.y, si.y, rtol=1e-14)
    np.testing.assert_allclose(units.values, si.values, rtol=1e-12)
    with pytest.raises(ParameterError, match=r"x_range = \('0 ft', '3 s'\): expected a pair"):
        maps.stability_map("rvrtv_g115", "static", "altitude", "roll_rate", ("0 ft", "3 s"))
    with pytest.raises(ParameterError, match=r"fixed\['velocity'\] = 'fast'.*'21600 ft/s'"):
        maps.stability_map(
            "rvrtv_g115", "static", "altitude", "roll_rate", fixed={"velocity": "fast"}
        )


def test_large_angle_theory_takes_units():
    body = symrv.load_vehicle("brunk_cone_cylinder")
    aero = A.LargeAngleMoments(Cnr=-25.0, CMq=-150.0, CMp_pi2=10.0)
    si = A.steady_state(body, aero, 0.01, 1500.0, 50.0)
    units = A.steady_state(
        body, aero, UREG.Quantity(0.01, "kg/m^3"), f"{1500.0 / FT!r} ft/s", "50 rad/s"
    )
    assert units.theta == pytest.approx(si.theta, rel=1e-12)
    c_si = A.strip_coefficients(4.0, 1.0, 0.785, 2.0, 1.15)
    c_ft = A.strip_coefficients(f"{4.0 / FT!r} ft", "100 cm", "0.785 m^2", "2 m", 1.15)
    assert c_ft == pytest.approx(c_si, rel=1e-12)
    with pytest.raises(ParameterError, match=r"steady_state\.velocity = '1 kg': expected a speed"):
        A.steady_state(body, aero, 0.01, "1 kg", 50.0)
