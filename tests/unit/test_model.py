"""Unit tests of symrv.model: Aero defaults, Vehicle validation and copies, FlightCondition."""

from __future__ import annotations

import dataclasses
import math
import pickle

import numpy as np
import pint
import pytest
from numpy.testing import assert_allclose

from symrv.model import Aero, FlightCondition, ParameterError, Vehicle

# ------------------------------------------------------------------------ Aero


def test_aero_none_defaults_make_an_axisymmetric_body():
    # docs/api.md: CY_beta, CZ_alpha -> -CN_alpha; Cn_beta -> -Cm_alpha; Cn_r -> Cm_q;
    # Cn_betadot -> -Cm_alphadot; Cn_p_alpha -> Cm_p_beta.
    a = Aero(CN_alpha=2.0, Cm_alpha=-0.3, Cm_q=-1.5, Cm_alphadot=-0.25, Cm_p_beta=0.01)
    assert a.CY_beta == -2.0
    assert a.CZ_alpha == -2.0
    assert a.Cn_beta == 0.3
    assert a.Cn_r == -1.5
    assert a.Cn_betadot == 0.25
    assert a.Cn_p_alpha == 0.01
    assert a.defaulted == {"CY_beta", "CZ_alpha", "Cn_beta", "Cn_r", "Cn_betadot", "Cn_p_alpha"}
    assert a.is_axisymmetric


def test_aero_explicit_values_are_kept():
    a = Aero(CN_alpha=2.0, CY_beta=-2.1, Cm_alpha=-0.3, Cn_beta=0.39)
    assert a.CY_beta == -2.1
    assert a.CZ_alpha == -2.0
    assert a.Cn_beta == 0.39
    assert "CY_beta" not in a.defaulted and "CZ_alpha" in a.defaulted
    assert not a.is_axisymmetric


def test_aero_all_zero_by_default_and_floats():
    a = Aero()
    for name in Aero.field_names():
        value = getattr(a, name)
        assert type(value) is float and value == 0.0 and math.copysign(1.0, value) == 1.0
    assert Aero(CA=1).CA == 1.0 and type(Aero(CA=1).CA) is float


def test_aero_replace_rederives_defaulted_fields_only():
    a = Aero(CN_alpha=2.0, Cm_alpha=-0.3, Cn_beta=0.4)
    b = a.replace(CN_alpha=3.0, Cm_alpha=-0.5)
    assert b.CY_beta == -3.0 and b.CZ_alpha == -3.0  # derived again
    assert b.Cn_beta == 0.4  # explicit, kept
    c = b.replace(Cn_beta=None)
    assert c.Cn_beta == 0.5
    assert a.CY_beta == -2.0  # original unchanged


def test_aero_resolved_freezes_derived_values():
    a = Aero(CN_alpha=2.0).resolved()
    assert a.defaulted == frozenset()
    assert a.replace(CN_alpha=3.0).CY_beta == -2.0


def test_aero_equality_ignores_how_a_value_was_obtained():
    assert Aero(CN_alpha=2.0) == Aero(CN_alpha=2.0, CY_beta=-2.0, CZ_alpha=-2.0)
    assert hash(Aero(CN_alpha=2.0)) == hash(Aero(CN_alpha=2.0).resolved())


def test_aero_replace_unknown_field():
    with pytest.raises(TypeError, match="Cm_alpha"):
        Aero().replace(Cm_alfa=1.0)


@pytest.mark.parametrize("bad", [math.nan, math.inf, "fast", "0.1 m", True, None, 1j])
def test_aero_rejects_non_finite_or_non_numeric(bad):
    with pytest.raises(ParameterError) as info:
        Aero(Cm_alpha=bad)
    message = str(info.value)
    assert "Cm_alpha" in message and repr(bad) in message and "expected" in message
    assert isinstance(info.value, ValueError)


def test_aero_is_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Aero().CA = 1.0  # type: ignore[misc]


# --------------------------------------------------------------------- Vehicle


def _vehicle(**kw) -> Vehicle:
    base = dict(
        mass=30.0, Ix=0.3, Iy=3.0, Iz=3.0, d=0.4, aero=Aero(CA=0.06, CN_alpha=1.8, Cm_alpha=-0.3)
    )
    base.update(kw)
    return Vehicle(**base)


def test_vehicle_reference_area_default_and_explicit():
    v = _vehicle()
    assert v.S == pytest.approx(math.pi * 0.4**2 / 4, rel=1e-15)
    assert v.defaulted == {"S"}
    w = _vehicle(S=0.2)
    assert w.S == 0.2 and w.defaulted == frozenset()


def test_vehicle_replace_rederives_defaulted_area():
    v = _vehicle()
    assert v.replace(d=0.8).S == pytest.approx(math.pi * 0.8**2 / 4, rel=1e-15)
    w = _vehicle(S=0.2)
    assert w.replace(d=0.8).S == 0.2


def test_vehicle_replace_nested_aero():
    v = _vehicle()
    w = v.replace(aero__Cm0=0.002, z_cg=1e-3)
    assert w.aero.Cm0 == 0.002 and w.z_cg == 1e-3
    assert v.aero.Cm0 == 0.0 and v.z_cg == 0.0  # original unchanged
    # every other field unchanged
    assert w.replace(aero__Cm0=0.0, z_cg=0.0) == v
    # nested changes follow Aero.replace: a derived yaw slope follows the pitch slope
    u = v.replace(aero__Cm_alpha=-0.5)
    assert u.aero.Cn_beta == 0.5
    # aero given and nested changes on top
    t = v.replace(aero=Aero(CA=0.1), aero__Cm0=0.01)
    assert t.aero.CA == 0.1 and t.aero.Cm0 == 0.01 and t.aero.CN_alpha == 0.0


def test_vehicle_replace_unknown_field_suggests():
    with pytest.raises(TypeError, match="aero__Cm0"):
        _vehicle().replace(aero_Cm0=0.1)
    with pytest.raises(TypeError):
        _vehicle().replace(aero__Cm_alfa=0.1)


@pytest.mark.parametrize(
    ("field", "value", "expectation"),
    [
        ("mass", -1.0, "positive"),
        ("mass", 0.0, "positive"),
        ("d", -0.1, "positive"),
        ("Ix", -0.3, "positive"),
        ("Iy", 0.0, "positive"),
        ("S", -1.0, "positive"),
        ("mass", math.nan, "finite"),
        ("z_cg", math.inf, "finite"),
        ("Jxy", "0", "a string needs a unit"),
        ("mass", True, "real number"),
    ],
)
def test_vehicle_rejects_bad_values(field, value, expectation):
    with pytest.raises(ParameterError) as info:
        _vehicle(**{field: value})
    message = str(info.value)
    assert f"Vehicle.{field}" in message
    assert repr(value) in message
    assert expectation in message
    assert info.value.field == field


def test_vehicle_diameter_whose_area_overflows_is_refused():
    with pytest.raises(ParameterError, match="disc area is finite") as info:
        Vehicle(mass=1.0, Ix=0.1, Iy=1.0, Iz=1.0, d=2e222)
    assert info.value.field == "d"


def test_vehicle_triangle_inequality():
    with pytest.raises(ParameterError) as info:
        _vehicle(Ix=6.5, Iy=3.0, Iz=3.0)
    assert info.value.field == "Ix"
    assert "Ix < Iy + Iz" in str(info.value) and "6.5" in str(info.value)
    with pytest.raises(ParameterError) as info:
        _vehicle(Ix=0.3, Iy=3.5, Iz=3.0)
    assert info.value.field == "Iy"
    # the limiting case Ix = Iy + Iz is a flat disc (∫x² dm = 0), not a re-entry body
    with pytest.raises(ParameterError, match="strict triangle inequality"):
        _vehicle(Ix=6.0, Iy=3.0, Iz=3.0)
    assert _vehicle(Ix=5.99, Iy=3.0, Iz=3.0).Ix == 5.99
    # an overflowing trace is refused before any matrix work
    with pytest.raises(ParameterError, match="sum is finite"):
        _vehicle(Ix=1e308, Iy=1.7e308, Iz=1.7e308)


def test_vehicle_products_of_inertia_must_be_realisable():
    # Second-moment matrix ½ tr(I)·1 − I must be positive semidefinite.
    with pytest.raises(ParameterError) as info:
        _vehicle(Jyz=3.1)
    assert info.value.field == "Jyz"
    assert _vehicle(Jxz=0.05).Jxz == 0.05


def test_parameter_error_pickles():
    err = ParameterError("Vehicle", "mass", -1.0, "a positive finite number (kg)")
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err) and again.field == "mass"


def test_inertia_tensor_from_point_masses():
    # J = +∫xy dm convention: the tensor of a point-mass cloud,
    # I = Σ m (|r|² 1 − r rᵀ), has −J off the diagonal.
    rng = np.random.default_rng(12345)
    r = rng.normal(size=(50, 3)) * [1.0, 0.3, 0.25]
    m = rng.uniform(0.5, 1.5, size=50)
    r -= np.average(r, axis=0, weights=m)
    tensor = sum(mi * (ri @ ri * np.eye(3) - np.outer(ri, ri)) for mi, ri in zip(m, r, strict=True))
    J = {
        "Jxy": float(np.sum(m * r[:, 0] * r[:, 1])),
        "Jxz": float(np.sum(m * r[:, 0] * r[:, 2])),
        "Jyz": float(np.sum(m * r[:, 1] * r[:, 2])),
    }
    v = Vehicle(float(m.sum()), tensor[0, 0], tensor[1, 1], tensor[2, 2], d=0.5, **J)
    assert_allclose(v.inertia_tensor, tensor, rtol=1e-13, atol=1e-13 * np.abs(tensor).max())
    assert_allclose(np.sort(v.principal_moments), np.sort(np.linalg.eigvalsh(tensor)), rtol=1e-12)


def test_principal_axis_inclination_matches_eigenvector():
    # Hodapp & Clark 1971 / thesis Eq. 2-22: the principal roll axis is tilted by
    # δ_β = J_xy/(I_y − I_x), δ_α = J_xz/(I_z − I_x) (to first order in J).
    Jxy, Jxz = 3e-4, -5e-4
    v = _vehicle(Ix=0.3, Iy=3.0, Iz=3.2, Jxy=Jxy, Jxz=Jxz)
    w, vecs = np.linalg.eigh(v.inertia_tensor)
    e = vecs[:, np.argmin(w)]
    e = e / e[0]
    tilt = v.principal_axis_inclination
    assert tilt.real == pytest.approx(Jxy / 2.7, rel=1e-15)
    assert tilt.imag == pytest.approx(Jxz / 2.9, rel=1e-15)
    # first-order agreement: error O(J²/ΔI²) relative
    assert e[1] == pytest.approx(tilt.real, rel=1e-3)
    assert e[2] == pytest.approx(tilt.imag, rel=1e-3)


def test_vehicle_derived_quantities():
    v = _vehicle(Iy=3.0, Iz=3.2)
    assert v.transverse_inertia == pytest.approx(3.1)
    assert v.axial_ratio == pytest.approx(0.3 / 3.1)
    assert v.static_margin == pytest.approx(0.3 / 1.8)
    assert v.ballistic_coefficient == pytest.approx(30.0 * 9.80665 / (0.06 * v.S))
    assert v.cg_offset == 0j
    assert not v.is_axisymmetric
    assert _vehicle().is_axisymmetric
    with pytest.raises(ValueError, match="CA"):
        _ = _vehicle(aero=Aero()).ballistic_coefficient
    with pytest.raises(ValueError, match="CN_alpha"):
        _ = _vehicle(aero=Aero()).static_margin


def test_vehicle_requires_keyword_reference_length():
    with pytest.raises(TypeError):
        Vehicle(30.0, 0.3, 3.0, 3.0, 0.4)  # type: ignore[misc]
    with pytest.raises(TypeError):
        Vehicle(30.0, 0.3, 3.0, 3.0)  # type: ignore[call-arg]


def test_vehicle_aero_must_be_aero():
    with pytest.raises(ParameterError, match="aero"):
        _vehicle(aero={"CA": 0.1})


def test_vehicle_to_dict_roundtrip():
    v = _vehicle(Jxz=0.01, y_cg=1e-3, name="x")
    data = v.to_dict()
    data["aero"] = Aero(**data["aero"])
    assert Vehicle(**data) == v


# -------------------------------------------------------------- FlightCondition


def test_flight_condition_dynamic_pressure():
    fc = FlightCondition(velocity=6584.0, density=3.0e-4, roll_rate=18.85)
    assert fc.dynamic_pressure == pytest.approx(0.5 * 3.0e-4 * 6584.0**2, rel=1e-15)


@pytest.mark.parametrize(
    ("kw", "field"),
    [
        (dict(velocity=0.0, density=1.0, roll_rate=0.0), "velocity"),
        (dict(velocity=-5.0, density=1.0, roll_rate=0.0), "velocity"),
        (dict(velocity=100.0, density=-1e-3, roll_rate=0.0), "density"),
        (dict(velocity=100.0, density=math.nan, roll_rate=0.0), "density"),
        (dict(velocity=100.0, density=1.0, roll_rate=math.inf), "roll_rate"),
        # beyond the float range as squares: a traceback from ½ρV² before the bounds
        (dict(velocity=1e200, density=0.02, roll_rate=1.0), "velocity"),
        (dict(velocity=10**400, density=0.02, roll_rate=1.0), "velocity"),
        (dict(velocity=100.0, density=1e300, roll_rate=1.0), "density"),
        (dict(velocity=100.0, density=1.0, roll_rate=-1e200), "roll_rate"),
    ],
)
def test_flight_condition_validation(kw, field):
    with pytest.raises(ParameterError) as info:
        FlightCondition(**kw)
    assert info.value.field == field and field in str(info.value)


def test_flight_condition_vacuum_and_negative_roll_allowed():
    fc = FlightCondition(velocity=100.0, density=0.0, roll_rate=-10.0)
    assert fc.dynamic_pressure == 0.0 and fc.roll_rate == -10.0


def test_flight_condition_from_altitude_exponential_matches_thesis_formula():
    # Thesis App. B, Eq. B-1: ρ* = 0.0027 exp(−0.000045 Z) slug/ft³, Z in ft.
    ft = 0.3048
    slug_per_ft3 = 0.45359237 * 9.80665 / ft / ft**3  # kg/m³
    z_ft = 175000.0
    fc = FlightCondition.from_altitude(z_ft * ft, 7620.0, 5.0, atmosphere="exponential")
    expected = 0.0027 * math.exp(-0.000045 * z_ft) * slug_per_ft3
    assert fc.density == pytest.approx(expected, rel=1e-12)
    assert fc.velocity == 7620.0 and fc.roll_rate == 5.0


def test_flight_condition_from_altitude_us1976():
    # U.S. Standard Atmosphere 1976, Table I (geometric altitude): 50 km -> 1.0269e-3 kg/m³.
    fc = FlightCondition.from_altitude(50_000.0, 6000.0, 10.0)
    assert fc.density == pytest.approx(1.0269e-3, rel=1e-4)


def test_flight_condition_from_altitude_custom_and_unknown_atmosphere():
    from symrv.atmosphere import ExponentialAtmosphere

    fc = FlightCondition.from_altitude(
        7000.0, 100.0, 0.0, atmosphere=ExponentialAtmosphere(rho0=1.2, scale_height=7000.0)
    )
    assert fc.density == pytest.approx(1.2 / math.e, rel=1e-15)
    with pytest.raises(ValueError, match="us1976"):
        FlightCondition.from_altitude(1000.0, 100.0, 0.0, atmosphere="us1962")


def test_flight_condition_replace():
    fc = FlightCondition(velocity=100.0, density=1.0, roll_rate=2.0)
    assert fc.replace(roll_rate=3.0) == FlightCondition(100.0, 1.0, 3.0)
    with pytest.raises(TypeError):
        fc.replace(speed=3.0)


@pytest.mark.parametrize(
    ("value", "shown"),
    [
        (10**5000, "<an integer of 5001 digits>"),  # repr() would raise ValueError
        ("x" * 10_000, "'" + "x" * 78 + "…"),
    ],
    ids=["5001-digit-integer", "long-string"],
)
def test_parameter_errors_echo_huge_values_short(value, shown):
    with pytest.raises(ParameterError) as info:
        FlightCondition(velocity=value, density=1.0, roll_rate=0.0)
    assert str(info.value).startswith(f"FlightCondition.velocity = {shown}: expected")
    assert info.value.value is value


def test_physical_fields_take_unit_strings_and_pint_quantities():
    """The Python API takes what the command line and the files take (SI numbers stay SI)."""
    ureg = pint.UnitRegistry()
    cond = FlightCondition(velocity="21600 ft/s", density=ureg.Quantity(0.0018, "kg/m^3"),
                           roll_rate="3 rev/s")  # fmt: skip
    assert cond.velocity == pytest.approx(21600 * 0.3048)
    assert cond.density == pytest.approx(0.0018)
    assert cond.roll_rate == pytest.approx(6 * math.pi)
    v = Vehicle("75 lb", "0.2 slug*ft^2", 2.5, 2.5, d="1.25 ft")
    assert v.mass == pytest.approx(75 * 0.45359237)
    assert v.Ix == pytest.approx(0.2 * 14.59390294 * 0.3048**2, rel=1e-8)
    assert v.d == pytest.approx(0.381)
    assert Aero(Cm_alpha="-0.3").Cm_alpha == -0.3  # a coefficient needs no unit
    with pytest.raises(ParameterError, match=r"Vehicle.mass = '75 ft'.*dimension \[length\]"):
        Vehicle("75 ft", 1.0, 2.5, 2.5, d=0.3)
