"""Bad input to the autorotation theory (seed 003): clear results and errors, never NaN."""

from __future__ import annotations

import math

import pytest

import symrv
from symrv import autorotation as A
from symrv.model import Vehicle

RHO, V = 0.15, 75.0


@pytest.fixture(scope="module")
def body():
    return symrv.load_vehicle("brunk_cone_cylinder")


def test_magnus_without_steady_state_is_a_clear_no_autorotation(body):
    """Seed 003 Eq. 6: |C_Mpπ/2| < |C_nr| I_x/I needs sin θ_ss > 1: a falsy NoAutorotation naming
    the required sin θ, not NaN."""
    aero = A.LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=1.0)
    res = A.steady_state(body, aero, RHO, V, 98.3)
    assert isinstance(res, A.NoAutorotation) and not res and not res.exists
    assert "sin θ" in res.reason and "> 1" in res.reason
    assert res.required_sin_theta == pytest.approx(51.6 / 1.0 * body.Ix / body.Iy, rel=1e-6)
    assert math.isfinite(res.required_sin_theta)
    with pytest.raises(TypeError, match="SteadyAutorotation"):
        A.stability(body, aero, res)


def test_aligned_spin_without_steady_state(body):
    """§V.A special case: sin θ = −C_nr/C_Mpπ/2 > 1 when |C_Mpπ/2| < |C_nr|; and the pitching
    moment must have the sign of sin θ."""
    res = A.steady_state(
        body, A.LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=20.0, CM_pi2=0.1), RHO, V, None
    )
    assert not res and res.required_sin_theta == pytest.approx(51.6 / 20.0)
    res = A.steady_state(
        body, A.LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=60.0, CM_pi2=-0.1), RHO, V, None
    )
    assert not res and "sign" in res.reason
    ok = A.steady_state(
        body, A.LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=60.0, CM_pi2=0.1), RHO, V, None
    )
    assert ok and math.sin(ok.theta) == pytest.approx(51.6 / 60.0, rel=1e-12)


def test_no_propelling_moment(body):
    """Eqs. 1, 3: without Magnus or flap moment there is no autorotation."""
    assert not A.steady_state(body, A.LargeAngleMoments(Cnr=-5, CMq=-5), RHO, V, 10.0)
    assert not A.steady_state(body, A.LargeAngleMoments(Cnr=-5, CMq=-5), RHO, V, None)


def test_non_axisymmetric_inertia_is_refused():
    """The two-moment theory (seed 003 App. III) needs I_y = I_z, no products of inertia and the
    c.g. on the axis: every entry point refuses such a Vehicle, naming field and value."""
    v = symrv.load_vehicle("brunk_cone_cylinder")
    with pytest.raises(ValueError, match=r"Iz = 0\.8.*Iy"):
        A.axisymmetric_inertia(v.replace(Iz=0.8))
    with pytest.raises(ValueError, match=r"Jxz = 0\.01"):
        A.axisymmetric_inertia(v.replace(Jxz=0.01))
    with pytest.raises(ValueError, match="z_cg"):
        A.axisymmetric_inertia(v.replace(z_cg=0.01))
    with pytest.raises(TypeError, match="Vehicle"):
        A.axisymmetric_inertia("brunk_cone_cylinder")  # type: ignore[arg-type]
    assert A.axisymmetric_inertia(v) == (v.Ix, v.Iy)
    assert isinstance(v, Vehicle)
    moments = A.LargeAngleMoments(Cnr=-51.6, CMq=-51.6, CMp_pi2=14.14)
    series = A.SeriesAero(CN1=7.55)
    bad = v.replace(Jxy=0.001)
    with pytest.raises(ValueError, match=r"Vehicle\.Jxy = 0\.001"):
        A.steady_state(bad, moments, RHO, V, 98.3)
    with pytest.raises(ValueError, match=r"Vehicle\.Jxy"):
        A.similarity_parameters(bad, RHO, V, 98.3)
    with pytest.raises(ValueError, match=r"Vehicle\.Jxy"):
        A.simulate_large_angle(
            bad, moments, series, RHO, theta0=0.0, r0=0.0, p0=98.3, velocity0=V, t_end=0.1
        )
    with pytest.raises(ValueError, match=r"Vehicle\.Jxy"):
        A.reentry_trajectory(
            bad, "tail_first", velocity0=2000.0, altitude0=5e4, gamma0=-0.5, CN_pi2=6.6, CA_pi=1.1
        )


def test_autorotative_reentry_needs_a_flap_spin(body):
    """§VI.D: the autorotative re-entry follows the steady flap spin (Eqs. 3-4)."""
    kw = dict(velocity0=2000.0, altitude0=5e4, gamma0=-0.5, CN_pi2=6.6, CA_pi=1.1)
    with pytest.raises(ValueError, match=r"spin = None"):
        A.reentry_trajectory(body, "autorotative", **kw)
    with pytest.raises(ValueError, match=r"CMp_pi2 = 14\.14"):
        A.reentry_trajectory(
            body,
            "autorotative",
            spin=A.LargeAngleMoments(Cnr=-25.0, CMq=-150.0, CMp_pi2=14.14, CMzo=0.2),
            **kw,
        )
    with pytest.raises(ValueError, match=r"CMzo = 0\.0"):
        A.reentry_trajectory(
            body, "autorotative", spin=A.LargeAngleMoments(Cnr=-25.0, CMq=-150.0), **kw
        )
    with pytest.raises(ValueError, match=r"kind = 'spinning'"):
        A.reentry_trajectory(body, "spinning", **kw)


def test_bad_numbers_are_named():
    """Field name and value in every message (docs/api.md)."""
    with pytest.raises(ValueError, match=r"LargeAngleMoments\.Cnr = 'fast': expected a"):
        A.LargeAngleMoments(Cnr="fast", CMq=-5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"Cnr = 0\.0"):
        A.LargeAngleMoments(Cnr=0.0, CMq=-5)
    with pytest.raises(ValueError, match=r"LargeAngleMoments\.CM_pi2 = nan"):
        A.LargeAngleMoments(Cnr=-5, CMq=-5, CM_pi2=float("nan"))
    b = Vehicle(mass=1, Ix=1, Iy=10, Iz=10, d=1, S=1)
    with pytest.raises(ValueError, match=r"density = 0"):
        A.steady_state(b, A.LargeAngleMoments(Cnr=-5, CMq=-5, CMp_pi2=5), 0, 10, 1)
    with pytest.raises(ValueError, match=r"velocity = -3"):
        A.steady_state(b, A.LargeAngleMoments(Cnr=-5, CMq=-5, CMp_pi2=5), 1, -3, 1)
    with pytest.raises(ValueError, match=r"roll_rate = inf"):
        A.steady_state(b, A.LargeAngleMoments(Cnr=-5, CMq=-5, CMp_pi2=5), 1, 3, float("inf"))
    with pytest.raises(ValueError, match=r"C_DC = -1"):
        A.descent_velocity(1.0, 1.0, 1.0, -1)
    with pytest.raises(ValueError, match="CN1"):
        A.SeriesAero(CN1=0.0)
