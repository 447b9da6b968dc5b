"""Point-mass reference trajectories in closed form.

Straight-line entry at a constant flight-path angle with gravity neglected
(the reference trajectories of seed 004 and thesis App. B): ``m dV/dt =
−C_A q' S`` and ``dh/dt = V sin γ`` give

    V(h) = V_i exp[ −C_A S / (2 m |sin γ|) ∫_h^{h_i} ρ(h') dh' ],

the Allen–Eggers solution for any atmosphere.  Altitudes above ``h_i`` are
allowed (the integral changes sign): seed 004's Table 1 starts at 200,000 ft
on a trajectory that enters at 180,000 ft.
"""

from __future__ import annotations

__all__ = ["StraightEntry"]

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from symrv._lazy import lazy_import
from symrv.atmosphere import density, us1976_kinks
from symrv.model import FlightCondition, Vehicle

if TYPE_CHECKING:
    import scipy.integrate as scipy_integrate
else:
    scipy_integrate = lazy_import("scipy.integrate")


@dataclass(frozen=True)
class StraightEntry:
    """Constant flight-path-angle entry without gravity (Allen–Eggers).

    Parameters
    ----------
    vehicle : Vehicle
        Supplies ``C_A S/m``.
    velocity0 : float
        Speed at ``altitude0``, m/s.
    gamma : float
        Flight-path angle, rad (negative descending).
    altitude0 : float
        Entry altitude, m.
    atmosphere : str
        Atmosphere model name (:func:`symrv.atmosphere.density`).
    """

    vehicle: Vehicle
    velocity0: float
    gamma: float
    altitude0: float
    atmosphere: str = "us1976"

    def __post_init__(self) -> None:
        if not np.isfinite(self.gamma) or np.sin(self.gamma) >= 0:
            raise ValueError(
                f"gamma must be a descending flight-path angle (< 0), got {self.gamma}"
            )
        if not self.velocity0 > 0:
            raise ValueError(f"velocity0 must be positive, got {self.velocity0}")

    def velocity(self, altitude: float | np.ndarray) -> np.ndarray:
        """Speed at ``altitude`` (m/s), by the closed form above.

        Parameters
        ----------
        altitude : float or array
            Geometric altitude, m.

        Returns
        -------
        numpy.ndarray
            Speed, m/s.
        """
        h = np.atleast_1d(np.asarray(altitude, dtype=float))
        v = self.vehicle
        k = v.aero.CA * v.S / (2 * v.mass * abs(np.sin(self.gamma)))
        out = np.empty_like(h)
        for i, hi in enumerate(h):
            lo, hi_ = sorted((hi, self.altitude0))
            kinks = [b for b in us1976_kinks() if lo < b < hi_]
            integral, _ = scipy_integrate.quad(
                lambda x: float(density(x, self.atmosphere)),
                lo,
                hi_,
                points=kinks or None,
                epsabs=0.0,
                epsrel=1e-10,
                limit=500,
            )
            sign = 1.0 if hi <= self.altitude0 else -1.0
            out[i] = self.velocity0 * np.exp(-k * sign * integral)
        return out if np.ndim(altitude) else out[0]

    def condition(self, altitude: float, roll_rate: float) -> FlightCondition:
        """Flight condition at ``altitude`` with the given roll rate.

        Parameters
        ----------
        altitude : float
            Geometric altitude, m.
        roll_rate : float
            Roll rate, rad/s.

        Returns
        -------
        FlightCondition
            Speed from :meth:`velocity`, density from the atmosphere.
        """
        return FlightCondition(
            velocity=float(self.velocity(altitude)),
            density=float(density(altitude, self.atmosphere)),
            roll_rate=roll_rate,
        )
