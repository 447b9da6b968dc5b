"""Roll oscillation of a vehicle with unequal pitch and yaw inertias (seed 000 Eqs. 19–21).

Evaluated from :func:`symrv.symbolic.roll.roll_oscillation_symbolic`, the
torque-free Euler equations to first order in ``(I_Y − I_Z)`` and ``R²``.
"""

from __future__ import annotations

__all__ = ["RollOscillation", "roll_oscillation"]

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.roll.amplification import _as_float_or_array

if TYPE_CHECKING:
    from symrv.numeric import bridge
else:
    bridge = lazy_import("symrv.numeric.bridge")

ArrayLike = Any


@lru_cache(maxsize=1)
def _oscillation_numeric() -> dict[str, Callable[..., list[Any]]]:
    to_numpy = bridge.to_numpy
    d = symbolic.roll.roll_oscillation_symbolic()
    args = [d.p_i, d.R, d.Ix, d.Iy, d.Iz]
    return {
        "constants": to_numpy([d.amplitude, d.period], args),
        "p": to_numpy([d.p_i + d.delta_p], [d.t, *args]),
    }


@dataclass(frozen=True)
class RollOscillation:
    """Roll oscillation of a vehicle with ``I_Y ≠ I_Z`` in torque-free coning (seed 000 Eq. 21).

    ``p(t) = p_i + amplitude · sin²[p_i(1 − I_X/I_Y)t]``, ``t = 0`` when
    ``r`` is at its negative maximum (Eqs. 19, 20).  Call the instance with
    times (s) to evaluate ``p(t)``.

    Attributes
    ----------
    p_i : float
        Initial roll rate, rad/s.
    R : float
        Lateral angular rate ``(q² + r²)^½``, rad/s.
    Ix, Iy, Iz : float
        Principal moments of inertia, kg·m².
    amplitude : float
        ``(R²/2p_i)[(I_Y − I_Z)/(I_Y − I_X)](I_Y/I_X)``, rad/s: ``p`` ranges
        between ``p_i`` and ``p_i + amplitude`` (negative for ``I_Z > I_Y``,
        ``p_i > 0``).
    period : float
        ``π/[p_i(1 − I_X/I_Y)]``, s.
    """

    p_i: float
    R: float
    Ix: float
    Iy: float
    Iz: float
    amplitude: float
    period: float

    def __call__(self, t: ArrayLike) -> float | np.ndarray:
        """Return ``p(t)``, rad/s."""
        out = _oscillation_numeric()["p"](
            np.asarray(t, dtype=float), self.p_i, self.R, self.Ix, self.Iy, self.Iz
        )[0]
        return _as_float_or_array(np.broadcast_to(out, np.shape(t)))


def roll_oscillation(p_i: float, R: float, Ix: float, Iy: float, Iz: float) -> RollOscillation:
    """Roll oscillation from the ``(I_Y − I_Z)qr`` torque (seed 000 Eq. 21).

    Evaluated from :func:`roll_oscillation_symbolic`.  First order in
    ``(I_Y − I_Z)``: against the exact torque-free motion the amplitude is
    low by a few percent for a 2 % inertia difference (``I_Z`` instead of
    ``I_Y`` and the change of ``p`` in the coning rate are dropped).

    Parameters
    ----------
    p_i : float
        Initial roll rate, rad/s (non-zero).
    R : float
        Lateral rate ``(q² + r²)^½``, rad/s (≥ 0).
    Ix, Iy, Iz : float
        Principal moments of inertia, kg·m² (``I_X < I_Y``).

    Returns
    -------
    RollOscillation
        Amplitude, period and ``p(t)``.

    Raises
    ------
    ValueError
        For ``p_i = 0``, ``R < 0``, non-positive inertias or ``I_X ≥ I_Y``.

    Examples
    --------
    >>> from symrv.roll import roll_oscillation
    >>> osc = roll_oscillation(p_i=20.0, R=1.0, Ix=1.0, Iy=10.0, Iz=10.2)
    >>> round(osc.amplitude, 6), round(osc.period, 6)
    (-0.005556, 0.174533)
    >>> osc([0.0, osc.period / 2]).round(6)
    array([20.      , 19.994444])
    """
    vals = {"p_i": p_i, "R": R, "Ix": Ix, "Iy": Iy, "Iz": Iz}
    for name, value in vals.items():
        if not math.isfinite(value):
            raise ValueError(f"{name} = {value!r}: expected a finite number")
    if p_i == 0:
        raise ValueError("p_i = 0: the roll oscillation needs a rolling body")
    if R < 0:
        raise ValueError(f"R = {R!r}: expected R ≥ 0")
    if min(Ix, Iy, Iz) <= 0:
        raise ValueError("moments of inertia must be positive")
    if not Ix < Iy:
        raise ValueError(f"Ix = {Ix}, Iy = {Iy}: the coning solution (Eqs. 19, 20) needs I_X < I_Y")
    amplitude, period = _oscillation_numeric()["constants"](p_i, R, Ix, Iy, Iz)
    return RollOscillation(
        p_i=float(p_i),
        R=float(R),
        Ix=float(Ix),
        Iy=float(Iy),
        Iz=float(Iz),
        amplitude=float(amplitude),
        period=float(period),
    )
