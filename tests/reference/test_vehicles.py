"""Catalogue vehicles against their sources, and the Newtonian theory behind them.

Reference numbers come from the papers (seeds 000-004), from textbook closed
forms of Newtonian theory, and from the derivations written in each TOML
file's header; nothing here is copied from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from symrv import atmosphere, load_vehicle, vehicles
from symrv.config import load_vehicle_data
from symrv.vehicles.newtonian import (
    SphereCone,
    axial_force_coefficient,
    center_of_pressure,
    coefficients,
    normal_force_slope,
    pitch_damping,
    pitching_moment_slope,
    stagnation_pressure_coefficient,
)

FT = 0.3048
LB = 0.45359237
G0 = 9.80665
SLUG = LB * G0 / FT
PSF = LB * G0 / FT**2  # lbf/ft² in Pa
SLUG_FT2 = SLUG * FT**2
SLUG_FT3 = SLUG / FT**3

EXPECTED_NAMES = [
    "brunk_booster",
    "brunk_cone_cylinder",
    "glover_body",
    "rvrtv",
    "rvrtv_g115",
    "thesis_table1",
]


# ------------------------------------------------------------------ catalogue


def test_catalogue_names():
    assert vehicles.names() == EXPECTED_NAMES


@pytest.mark.parametrize("name", EXPECTED_NAMES)
def test_every_catalogue_vehicle_loads_and_cites_its_source(name):
    data = load_vehicle_data(name)
    assert data.name == name == data.vehicle.name
    assert data.source.strip()
    text = vehicles.path(name).read_text(encoding="utf-8")
    header = text.split("\nname = ")[0]
    assert text.startswith("# ")
    assert all(line.startswith("#") or not line.strip() for line in header.splitlines())
    assert "assum" in header.lower()  # the assumptions are stated
    assert load_vehicle(name) == data.vehicle
    assert load_vehicle(vehicles.path(name)) == data.vehicle


# ------------------------------------------------------ Newtonian theory itself


def test_stagnation_pressure_coefficient():
    # Anderson, Hypersonic and High-Temperature Gas Dynamics, ch. 3: C_pmax → 1.839
    # for γ = 1.4 as M → ∞; Newton's value is 2 (γ → 1).
    assert stagnation_pressure_coefficient() == pytest.approx(1.8394, abs=1e-4)
    assert stagnation_pressure_coefficient(1e6) == pytest.approx(
        stagnation_pressure_coefficient(), rel=1e-9
    )
    # the subsonic (isentropic) and normal-shock branches meet at M = 1
    assert stagnation_pressure_coefficient(1.0 - 1e-9) == pytest.approx(
        stagnation_pressure_coefficient(1.0 + 1e-9), rel=1e-7
    )
    # incompressible limit: C_p0 → 1
    assert stagnation_pressure_coefficient(1e-3) == pytest.approx(1.0, rel=1e-6)
    assert stagnation_pressure_coefficient(math.inf, gamma=1.0 + 1e-9) == pytest.approx(
        2.0, rel=1e-6
    )


@pytest.mark.parametrize("theta_deg", [5.0, 10.0, 20.0])
@pytest.mark.parametrize("alpha_deg", [1.0, 4.0])
def test_sharp_cone_quadrature_matches_textbook_closed_forms(theta_deg, alpha_deg):
    # Sharp cone, α < θ_c (Newtonian, Anderson ch. 3, with C_pmax):
    #   C_N = C_pmax cos²θ sin α cos α,
    #   C_A = C_pmax (sin²θ cos²α + ½ cos²θ sin²α),  both on the base area;
    # centre of pressure (2/3) L sec²θ at every α < θ.
    th, a = math.radians(theta_deg), math.radians(alpha_deg)
    body = SphereCone(half_angle=th, base_radius=0.5)
    cp = 2.0
    c = coefficients(body, a, cp_max=cp)
    assert c.CN == pytest.approx(cp * math.cos(th) ** 2 * math.sin(a) * math.cos(a), rel=1e-10)
    ca = cp * (math.sin(th) ** 2 * math.cos(a) ** 2 + 0.5 * math.cos(th) ** 2 * math.sin(a) ** 2)
    assert c.CA == pytest.approx(ca, rel=1e-10)
    x_cp = 2.0 / 3.0 * body.length / math.cos(th) ** 2
    assert -c.Cm * body.diameter / c.CN == pytest.approx(x_cp, rel=1e-10)
    assert center_of_pressure(body) == pytest.approx(x_cp, rel=1e-12)


@pytest.mark.parametrize("bluntness", [0.0, 0.0167, 0.1, 0.4])
def test_closed_forms_match_quadrature_of_the_pressure_law(bluntness):
    body = SphereCone.from_bluntness(math.radians(10.0), 0.381, bluntness)
    cp = stagnation_pressure_coefficient()
    x_ref = 0.62 * body.length
    h = 1e-4
    plus = coefficients(body, h, x_ref=x_ref, cp_max=cp)
    minus = coefficients(body, -h, x_ref=x_ref, cp_max=cp)
    zero = coefficients(body, 0.0, x_ref=x_ref, cp_max=cp)
    assert zero.CA == pytest.approx(axial_force_coefficient(body, cp), rel=1e-10)
    assert abs(zero.CN) < 1e-14 and abs(zero.Cm) < 1e-14
    # central differences: truncation O(h²) ≈ 1e-8 relative
    assert (plus.CN - minus.CN) / (2 * h) == pytest.approx(normal_force_slope(body, cp), rel=1e-7)
    assert (plus.Cm - minus.Cm) / (2 * h) == pytest.approx(
        pitching_moment_slope(body, x_ref, cp), rel=1e-7
    )
    qp = coefficients(body, 0.0, qhat=h, x_ref=x_ref, cp_max=cp)
    qm = coefficients(body, 0.0, qhat=-h, x_ref=x_ref, cp_max=cp)
    assert (qp.Cm - qm.Cm) / (2 * h) == pytest.approx(pitch_damping(body, x_ref, cp), rel=1e-7)
    # c.p. relation and damping sign
    cn = normal_force_slope(body, cp)
    assert pitching_moment_slope(body, x_ref, cp) == pytest.approx(
        -cn * (center_of_pressure(body) - x_ref) / body.diameter, rel=1e-12
    )
    assert pitch_damping(body, center_of_pressure(body), cp) < 0.0


def test_sphere_cap_normals_pass_through_the_centre():
    # A body that is almost all cap (θc → 0, base at the cap's edge, i.e. nearly a
    # hemisphere): every pressure normal passes through the sphere centre, so the
    # c.p. is at x = r_n and the moment about the centre vanishes.
    th = math.radians(1.0)
    body = SphereCone(half_angle=th, base_radius=math.cos(th) + 1e-9, nose_radius=1.0)
    assert center_of_pressure(body) == pytest.approx(1.0, rel=1e-6)
    assert abs(pitching_moment_slope(body, 1.0)) < 1e-6
    # Newtonian hemisphere (Anderson ch. 3): C_D = C_pmax/2, and the resultant stays
    # along the wind through the centre, so C_Nα = C_D.
    assert axial_force_coefficient(body, 2.0) == pytest.approx(1.0, rel=1e-3)
    assert normal_force_slope(body, 2.0) == pytest.approx(1.0, rel=1e-3)


def test_geometry_of_the_blunted_cone():
    # Hodapp & Clark 1971 RVRTV: L = r_n(1 − sin θ) + (r_b − r_n cos θ)/tan θ = 3.495 ft.
    body = SphereCone.from_bluntness(math.radians(10.0), 1.25 * FT, 0.0167)
    assert body.length / FT == pytest.approx(3.495, abs=5e-4)
    assert body.sharp_length / FT == pytest.approx(0.625 / math.tan(math.radians(10.0)))
    assert float(body.radius_at(body.length)) == pytest.approx(body.base_radius, rel=1e-12)
    assert float(body.radius_at(body.tangency_station)) == pytest.approx(
        body.tangency_radius, rel=1e-12
    )
    with pytest.raises(ValueError, match="half_angle"):
        SphereCone(half_angle=0.0, base_radius=1.0)
    with pytest.raises(ValueError, match="nose_radius"):
        SphereCone(half_angle=0.1, base_radius=1.0, nose_radius=2.0)


# ---------------------------------------------------------------- the RVRTV


def _slender_cone_design(d_ft, bluntness, beta_psf, margin=0.06):
    """The derivation stated in the rvrtv.toml / glover_body.toml headers."""
    body = SphereCone.from_bluntness(math.radians(10.0), d_ft * FT, bluntness)
    cp = stagnation_pressure_coefficient()
    L = body.length
    x_cp = center_of_pressure(body)
    x_cg = x_cp - margin * L
    CA = axial_force_coefficient(body, cp)
    m = beta_psf * PSF * CA * body.reference_area / G0
    # uniform solid (sharp) cone + point ballast at L/3 putting the c.g. at x_cg
    Ls = body.sharp_length
    x_c = body.apex_station + 0.75 * Ls
    x_b = L / 3.0
    m_b = m * (x_c - x_cg) / (x_c - x_b)
    m_c = m - m_b
    rb = body.base_radius
    Ix = 0.3 * m_c * rb**2
    Iy = 0.15 * m_c * (rb**2 + Ls**2 / 4) + m_c * (x_c - x_cg) ** 2 + m_b * (x_b - x_cg) ** 2
    return {
        "L": L,
        "x_cg": x_cg,
        "x_cp": x_cp,
        "CA": CA,
        "CN_alpha": normal_force_slope(body, cp),
        "Cm_alpha": pitching_moment_slope(body, x_cg, cp),
        "Cm_q": pitch_damping(body, x_cg, cp),
        "mass": m,
        "Ix": Ix,
        "Iy": Iy,
        "m_b": m_b,
    }


# The TOML files print 10 significant figures.
PRINTED = 1e-9


def _assert_newtonian_design(data, d_ft, bluntness, beta_psf) -> dict[str, float]:
    """The catalogue file's length, c.g., aerodynamic coefficients, mass and I_Y are the
    :func:`_slender_cone_design` values to the printed figures; returns the design."""
    v, g = data.vehicle, data.geometry
    ref = _slender_cone_design(d_ft, bluntness, beta_psf)
    assert g["length"] == pytest.approx(ref["L"], rel=PRINTED)
    assert g["x_cg"] == pytest.approx(ref["x_cg"], rel=PRINTED)
    for name in ("CA", "CN_alpha", "Cm_alpha", "Cm_q"):
        assert getattr(v.aero, name) == pytest.approx(ref[name], rel=PRINTED), name
    assert v.mass == pytest.approx(ref["mass"], rel=PRINTED)
    assert v.Iy == pytest.approx(ref["Iy"], rel=PRINTED)
    return ref


def test_rvrtv_geometry_from_the_papers():
    """Hodapp & Clark 1971 and Hodapp (unsymmetrical derivatives): 10° cone, 1.25 ft base,
    r_n/r_b = 0.0167."""
    data = load_vehicle_data("rvrtv")
    v, g = data.vehicle, data.geometry
    assert v.d == pytest.approx(1.25 * FT, rel=1e-12)
    assert v.d == pytest.approx(0.381, rel=1e-12)  # Hodapp prints 0.381 m
    assert v.S == pytest.approx(math.pi * v.d**2 / 4, rel=1e-12)
    assert g["half_angle"] == pytest.approx(math.radians(10.0), rel=1e-12)
    assert g["nose_radius"] / (0.5 * g["base_diameter"]) == pytest.approx(0.0167, rel=1e-12)


def test_rvrtv_values_recomputed_with_newtonian_theory():
    """The derivation in rvrtv.toml's header, redone with symrv.vehicles.newtonian."""
    data = load_vehicle_data("rvrtv")
    v = data.vehicle
    ref = _assert_newtonian_design(data, 1.25, 0.0167, 1100.0)
    assert data.extra["x_cp"] == pytest.approx(ref["x_cp"], rel=PRINTED)
    assert v.Ix == pytest.approx(ref["Ix"], rel=PRINTED)
    assert v.Iz == v.Iy
    assert data.extra["ballast_mass"] == pytest.approx(ref["m_b"], rel=PRINTED)
    assert v.aero.Cm_alphadot == 0.0 and v.is_axisymmetric


def test_rvrtv_ballistic_coefficient():
    """Hodapp: Newtonian ballistic coefficient ≈ 1100 lb/ft² (5.267×10⁴ N/m²)."""
    v = load_vehicle("rvrtv")
    assert v.ballistic_coefficient / PSF == pytest.approx(1100.0, rel=1e-9)
    assert v.ballistic_coefficient == pytest.approx(5.267e4, rel=1e-3)  # 4 printed figures


def test_rvrtv_static_stability_against_the_papers():
    v = load_vehicle("rvrtv")
    # Hodapp: average static-moment slope (−C_mα + C_nβ)/2 = 0.31 for this vehicle
    # (with G = 1.15). Modified Newtonian theory with a 6 % L margin gives 0.299;
    # 5 % covers Newtonian theory's accuracy for a slender cone.
    assert -v.aero.Cm_alpha == pytest.approx(0.31, rel=0.05)
    # Hodapp & Clark: z_cg/d = 0.00333 gives a reference trim α_TR = 0.04°
    # (α_TR = −C_A z_cg/(C_mα d), their Eq. 3 definitions; one printed figure).
    alpha_tr = -v.aero.CA * 0.00333 / v.aero.Cm_alpha
    assert round(math.degrees(alpha_tr), 2) == 0.04
    # their wind-tunnel model: c.p. at 55 % + 14 % = 69 % of the body length
    data = load_vehicle_data("rvrtv")
    assert data.extra["x_cp"] / data.geometry["length"] == pytest.approx(0.69, abs=0.01)
    # 6 % static margin in body lengths
    margin = v.static_margin * v.d / data.geometry["length"]
    assert margin == pytest.approx(0.06, rel=1e-8)
    assert 0.09 < v.axial_ratio < 0.11


# ---------------------------------------------------------------- Glover


def test_glover_body_given_values():
    """Glover 1965: W/(C_A S) ≈ 640 (lb/ft²), I_X/I_Y = 0.10, resonance at p = 1.05 ω."""
    v = load_vehicle("glover_body")
    assert v.ballistic_coefficient / PSF == pytest.approx(640.0, rel=1e-9)
    assert v.Ix / v.Iy == pytest.approx(0.10, rel=1e-12)
    assert v.Iz == v.Iy
    # B/E = 1 ⇔ p²(1 − I_X/I_Y) = ω²  ⇒  p/ω = 1/sqrt(0.9) = 1.054 → "1.05"
    assert round(1.0 / math.sqrt(1.0 - v.Ix / v.Iy), 2) == 1.05
    assert v.aero.Cm_alpha < 0.0  # statically stable (Summary item 6)


def test_glover_body_values_recomputed_with_newtonian_theory():
    data = load_vehicle_data("glover_body")
    ref = _assert_newtonian_design(data, 1.5, 0.1, 640.0)
    assert data.vehicle.Ix == pytest.approx(0.1 * ref["Iy"], rel=PRINTED)


# ---------------------------------------------------------------- thesis


def test_thesis_table1_values():
    """Thesis Table I: C_xo = .07, C_Nθ = 0.7, C_Mθ̇ = −1.8, static margin .03 d,
    Y_M/d = 0, Z_M/d = 0.00043, C_Mo = 0.001, I/I_x = 10, d = vehicle length."""
    data = load_vehicle_data("thesis_table1")
    v = data.vehicle
    assert v.aero.CA == 0.07
    assert v.aero.CN_alpha == 0.7 and v.aero.CZ_alpha == -0.7 and v.aero.CY_beta == -0.7
    assert v.static_margin == pytest.approx(0.03, rel=1e-12)
    assert v.aero.Cm_alpha == pytest.approx(-0.7 * 0.03, rel=1e-12)
    assert v.aero.Cm_q == -1.8 and v.aero.Cn_r == -1.8 and v.aero.Cm_alphadot == 0.0
    assert v.aero.Cm0 == 0.001
    assert v.y_cg == 0.0
    assert v.z_cg / v.d == pytest.approx(-0.00043, rel=1e-9)  # z_cg = −Z_M
    assert v.Iy / v.Ix == pytest.approx(10.0, rel=1e-12) and v.Iz == v.Iy
    # d = vehicle length, S = maximum (base) area, hence S ≠ π d²/4
    assert data.geometry["length"] == v.d
    assert v.S == pytest.approx(math.pi * data.geometry["base_diameter"] ** 2 / 4, rel=1e-9)
    assert v.S < 0.5 * math.pi * v.d**2 / 4


def test_thesis_assumed_size_reproduces_table2_damping_range():
    """Thesis Eq. 3-1 μ with the assumed m_v, I, d, S in the App. B atmosphere stays within
    Table II's μ values (0.07 … 1.0) between 100,000 ft and sea level."""
    v = load_vehicle("thesis_table1")
    a = v.aero
    I_t, Ix = v.transverse_inertia, v.Ix

    def mu(h_ft: float) -> float:
        rho = 0.0027 * math.exp(-0.000045 * h_ft) * SLUG_FT3  # Eq. B-1
        V = 7620.0  # cancels
        Q = 0.5 * rho * V**2
        p_cr = math.sqrt(-a.Cm_alpha * Q * v.S * v.d / (I_t - Ix))
        return p_cr * (
            v.d * (a.Cm_p_beta + a.Cm_q) / (2 * V * a.Cm_alpha)
            - (I_t - Ix) * a.CN_alpha / (v.mass * v.d * V * a.Cm_alpha)
        )

    assert 0.07 <= mu(100_000.0) <= 0.2
    assert mu(0.0) == pytest.approx(1.0, abs=0.05)


# ---------------------------------------------------------------- Brunk


def _sin_fit(c1: float, c3: float, c5: float, alpha: float = math.pi / 2) -> float:
    return c1 * alpha + c3 * alpha**3 + c5 * alpha**5


def test_brunk_cone_cylinder_table1():
    """Brunk 1963, Table I: d = 0.5 ft, S = 0.1963 ft², m = 0.407 slug, I_x = 0.02115,
    I = 0.5430 slug·ft², fineness ratio 8."""
    data = load_vehicle_data("brunk_cone_cylinder")
    v = data.vehicle
    assert v.d == pytest.approx(0.5 * FT, rel=1e-12)
    assert v.S == pytest.approx(0.1963 * FT**2, rel=1e-12)
    assert v.S == pytest.approx(math.pi * v.d**2 / 4, rel=3e-4)  # 4 printed figures
    assert v.mass == pytest.approx(0.407 * SLUG, rel=1e-12)
    assert v.Ix == pytest.approx(0.02115 * SLUG_FT2, rel=1e-12)
    assert v.Iy == v.Iz == pytest.approx(0.5430 * SLUG_FT2, rel=1e-12)
    assert round(v.axial_ratio, 4) == 0.0390
    assert data.geometry["length"] == pytest.approx(8 * v.d, rel=1e-12)
    # I ≈ m l²/12: a uniform slender rod (c.g. near mid-length)
    assert v.Iy == pytest.approx(v.mass * data.geometry["length"] ** 2 / 12, rel=1e-3)
    assert v.aero.CN_alpha == 7.55 and v.aero.Cm_q == -51.6


@pytest.mark.parametrize("case", ["1", "23", "4"])
def test_brunk_cone_cylinder_normal_force_series_fit_sin_alpha(case):
    """Brunk: the C_N series are fits of C_N(π/2) sin α (Fig. 14): the series at π/2
    returns its linear coefficient (to the rounding of the printed coefficients)."""
    e = load_vehicle_data("brunk_cone_cylinder").extra
    c1, c3, c5 = (e[f"CN_a{k}_{case}"] for k in (1, 3, 5))
    assert _sin_fit(c1, c3, c5) == pytest.approx(c1, rel=1.5e-2)
    assert c3 / c1 == pytest.approx(-1 / 6, rel=0.02)


def test_brunk_cone_cylinder_steady_yaw_rate_table5():
    """Brunk Eq. 1 / Table V case 1: r_ss = −(C_Mpπ/2 / C_nr) p = 26.6 … 27.0 rad/s."""
    e = load_vehicle_data("brunk_cone_cylinder").extra
    r_ss = -e["CMp_pi2_1"] / e["Cnr_1"] * e["roll_rate_1"]
    assert 26.6 <= r_ss <= 27.0
    # surface speed ratio pd/2V = 0.1 (Table IV)
    v = load_vehicle("brunk_cone_cylinder")
    pd2v = e["roll_rate_1"] * v.d / (2 * e["velocity_fps_1"] * FT)
    assert pd2v == pytest.approx(e["surface_speed_ratio"], rel=2e-3)


@pytest.mark.parametrize("case", ["1", "4"])
def test_brunk_cone_cylinder_equilibrium_descent_table4(case):
    """Brunk BR-EQ-9: equilibrium vertical descent V = [2W/(ρ C_N(π/2) S)]^½ reproduces the
    Table IV speeds (246 ft/s at 54,800 ft, 229 ft/s at 15,200 ft); US 1976 densities.
    1.5 %: the three-figure printed coefficients and Brunk's atmosphere table."""
    data = load_vehicle_data("brunk_cone_cylinder")
    v, e = data.vehicle, data.extra
    cn90 = _sin_fit(*(e[f"CN_a{k}_{case}"] for k in (1, 3, 5)))
    rho = atmosphere.density(e[f"altitude_ft_{case}"] * FT)
    speed = math.sqrt(2 * v.mass * G0 / (rho * cn90 * v.S))
    assert speed / FT == pytest.approx(e[f"velocity_fps_{case}"], rel=1.5e-2)


def test_brunk_cone_cylinder_roots_table5():
    """Brunk Eqs. 7–8 / Table V case 1: λ₁ ≈ KL C_nr = −0.0840, Re λ₂,₃ ≈ ½ KL C_Mq = −0.0420,
    KL = ρVSd²/(4I); 2 %: Brunk's atmosphere and the printed three figures."""
    data = load_vehicle_data("brunk_cone_cylinder")
    v, e = data.vehicle, data.extra
    rho = atmosphere.density(e["altitude_ft_1"] * FT)
    KL = rho * e["velocity_fps_1"] * FT * v.S * v.d**2 / (4 * v.Iy)
    assert KL * e["Cnr_1"] == pytest.approx(e["table_V_lambda1_1"], rel=2e-2)
    assert 0.5 * KL * v.aero.Cm_q == pytest.approx(e["table_V_lambda23_re_1"], rel=2e-2)


def test_brunk_booster_table2():
    """Brunk 1963, Table II: d = 33 ft, S = 855.3 ft², m = 9,580 slug, I_x = 1.7e6,
    I = 1.7e7 slug·ft², fineness 3.97, basic c.g. 1.22 d from the base."""
    data = load_vehicle_data("brunk_booster")
    v, g, e = data.vehicle, data.geometry, data.extra
    assert v.d == pytest.approx(33 * FT, rel=1e-12)
    assert v.S == pytest.approx(855.3 * FT**2, rel=1e-12)
    assert v.S == pytest.approx(math.pi * v.d**2 / 4, rel=1e-4)
    assert v.mass == pytest.approx(9580 * SLUG, rel=1e-12)
    assert v.Ix == pytest.approx(1.7e6 * SLUG_FT2, rel=1e-12)
    assert v.Iy == v.Iz == pytest.approx(1.7e7 * SLUG_FT2, rel=1e-12)
    assert v.axial_ratio == pytest.approx(0.1, rel=1e-12)
    assert g["length"] == pytest.approx(3.97 * v.d, rel=1e-12)
    assert g["length"] - g["x_cg"] == pytest.approx(1.22 * v.d, rel=1e-12)
    # Cm_alpha = C_N (x_cg − x_cp)/d, c.p. at mid-length (header derivation)
    arm = (g["x_cg"] - 0.5 * g["length"]) / v.d
    assert v.aero.Cm_alpha == pytest.approx(v.aero.CN_alpha * arm, rel=1e-9)
    assert v.aero.Cm_alpha > 0.0  # unstable nose-first: tail-first is the stable trim
    assert e["CMzo_sup_basic"] == 0.4 and e["CMzo_sup_mod"] == 0.2 and e["Cnr_sup"] == -25.0


def test_brunk_booster_equilibrium_descent():
    """Brunk BR-EQ-9 with S_p = l·d and C_DC = 1.15: V = 313 ft/s at 20,000 ft (§VI, low
    altitude runs); US 1976 density; 0.5 %: three printed figures."""
    data = load_vehicle_data("brunk_booster")
    v, g, e = data.vehicle, data.geometry, data.extra
    rho = atmosphere.density(e["descent_altitude_ft"] * FT)
    speed = math.sqrt(2 * v.mass * G0 / (rho * g["length"] * v.d * e["C_DC"]))
    assert speed / FT == pytest.approx(e["descent_velocity_fps"], rel=5e-3)


@pytest.mark.parametrize("name", EXPECTED_NAMES)
def test_catalogue_vehicles_are_physical(name):
    v = load_vehicle(name)
    assert np.all(v.principal_moments > 0.0)
    assert v.aero.CA > 0.0 and v.aero.CN_alpha > 0.0 and v.aero.Cm_q < 0.0


def test_rvrtv_g115_is_the_rvrtv_with_seed004s_static_moments():
    """−C_mα = 0.353, C_nβ = 0.267 (seed 004, after Eq. 34): G = p_crp/p_cry = 1.150 as printed;
    everything else is the catalogue RVRTV."""
    g115 = load_vehicle("rvrtv_g115")
    base = load_vehicle("rvrtv")
    assert g115 == base.replace(aero__Cm_alpha=-0.353, aero__Cn_beta=0.267, name="rvrtv_g115")
    G = (-g115.aero.Cm_alpha / g115.aero.Cn_beta) ** 0.5  # I_Y = I_Z: the inertias cancel
    assert round(G, 3) == 1.150
