"""The flight cases the simulator's benchmark and reference test run (symrv's own objects).

Kept apart from :mod:`benchmarks.scipy_baseline`, which must not import the
simulator: the baseline reads only the numbers of these objects.
"""

from __future__ import annotations

import math

import symrv
from symrv.model import Vehicle
from symrv.simulate import InitialState

__all__ = ["FT", "rvrtv_entry"]

#: One foot, m (exact).
FT = 0.3048


def rvrtv_entry() -> tuple[Vehicle, InitialState]:
    """The RVRTV and its reference entry: 21,600 ft/s, γ = −20.6°, 180,000 ft, α = 10°.

    Returns
    -------
    tuple of (Vehicle, InitialState)
        The symmetric RVRTV and the initial state (roll rate 18.85 rad/s).
    """
    return symrv.load_vehicle("rvrtv"), InitialState(
        altitude=180000 * FT,
        velocity=21600 * FT,
        flight_path_angle=math.radians(-20.6),
        alpha=math.radians(10.0),
        p=18.85,
    )
