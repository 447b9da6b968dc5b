"""The cases of Brunk 1963 (seed 003) as read from the vehicle files.

Shared by the report's seed 003 section (``derivations/brunk_autorotation.py``)
and ``tests/reference/test_autorotation.py``, so that both speak about the same
bodies, coefficients and flight conditions:

* :func:`cone_case` — the cone-cylinder Table IV/V cases 1 and 3;
* :func:`booster`, :func:`booster_aero` and :func:`booster_series` — the
  booster's Table II subsonic data (Magnus or flap spin, power-series C_N);
* :func:`equilibrium_speed` — the speed at which the normal force at α = π/2
  carries the weight, the start of the 6-DOF runs.

What the report and the tests compute from these cases (the steady states,
the runs, the settled averages) each computes for itself.
"""

from __future__ import annotations

import math
from typing import Any

from symrv import atmosphere
from symrv import autorotation as A
from symrv.config import load_vehicle_data
from symrv.model import Vehicle
from tests.oracles import paper_forms_brunk as P

FT = P.FT


def cone_case(case: int) -> tuple[Any, ...]:
    """Cone-cylinder Table IV/V case: vehicle, large-angle moments, series, ρ, V (Table IV), p."""
    data = load_vehicle_data("brunk_cone_cylinder")
    e = data.extra
    body = data.vehicle
    if case == 1:
        aero = A.LargeAngleMoments(
            Cnr=e["Cnr_1"],
            CMq=e["CMq_1"],
            CM_pi2=e["CM_pi2_1"],
            CMp_pi2=e["CMp_pi2_1"],
            CMpr=e["CMpr_1"],
        )
        col, alt, V, p = "1", e["altitude_ft_1"], e["velocity_fps_1"], e["roll_rate_1"]
    else:
        aero = A.LargeAngleMoments(
            Cnr=e["Cnr_3"],
            CMq=e["CMq_3"],
            CM_pi2=e["CM_pi2_23_candidate"],
            CMp_pi2=e["CMp_pi2_3"],
            CMpr=e["CMpr_3"],
        )
        col, alt, V, p = "23", e["altitude_ft_23"], e["velocity_fps_23"], e["roll_rate_23"]
    series = A.SeriesAero(
        CN1=e[f"CN_a1_{col}"],
        CN3=e[f"CN_a3_{col}"],
        CN5=e[f"CN_a5_{col}"],
        Cx0=e["Cx0"],
        Cx2=e["Cx2"],
        CNp1=e[f"CNp_1_{col}"],
        CNp3=e[f"CNp_3_{col}"],
        CNp5=e[f"CNp_5_{col}"],
    )
    return body, aero, series, atmosphere.density(alt * FT), V * FT, p


def booster() -> tuple[Any, Vehicle, Any]:
    """Booster vehicle data, vehicle and extra table."""
    data = load_vehicle_data("brunk_booster")
    return data, data.vehicle, data.extra


def booster_aero(e: Any, kind: str) -> A.LargeAngleMoments:
    """The booster's subsonic spin coefficients: ``"magnus"`` (C_Mpπ/2, C_Mpr) or
    ``"flap"`` (C_Mzo = C_Mzo_flap_sub, C_Mπ/2 of the flap)."""
    if kind == "magnus":
        return A.LargeAngleMoments(
            Cnr=e["Cnr_sub"],
            CMq=e["CMq_sub"],
            CM_pi2=e["CM_pi2_sub"],
            CMp_pi2=e["CMp_pi2_sub"],
            CMpr=e["CMpr"],
        )
    return A.LargeAngleMoments(
        Cnr=e["Cnr_sub"], CMq=e["CMq_sub"], CM_pi2=e["CM_pi2_flap"], CMzo=e["CMzo_flap_sub"]
    )


def booster_series(e: Any) -> A.SeriesAero:
    """The booster's subsonic power-series normal and axial force (Table II)."""
    return A.SeriesAero(
        CN1=e["CN_a1_sub"],
        CN3=e["CN_a3_sub"],
        CN5=e["CN_a5_sub"],
        Cx0=e["Cx0_sub"],
        Cx2=e["Cx2_sub"],
    )


def equilibrium_speed(body: Vehicle, series: A.SeriesAero, rho: float) -> float:
    """Speed (m/s) at which the normal force at α = π/2 carries the weight (g = 9.80665)."""
    return math.sqrt(2 * body.mass * 9.80665 / (rho * series.normal_force_pi2() * body.S))
