"""Glover's roll amplification in dimensionless form (seed 000 Eqs. 10–18).

``G = ṗ/ṗ_0`` (Eq. 11), the factor ``G_∥`` of the in-plane ``p = 0`` torque
(Eq. 18) and the roll equilibrium ``(B/E)_e`` where ``G = 0`` (Eqs. 16,
17), evaluated from the expressions that
:func:`symrv.symbolic.roll.amplification_symbolic` derives.
"""

from __future__ import annotations

__all__ = ["amplification_G", "amplification_in_plane", "equilibrium_B_over_E"]

from collections.abc import Callable
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import

if TYPE_CHECKING:
    from symrv.numeric import bridge
else:
    bridge = lazy_import("symrv.numeric.bridge")

ArrayLike = Any


@lru_cache(maxsize=1)
def _amplification_numeric() -> dict[str, Callable[..., Any]]:
    to_numpy = bridge.to_numpy
    a = symbolic.roll.amplification_symbolic()
    X, D, c, sg, k = a.B_over_E, a.D, a.cot_psi0, a.sign, a.k
    g, v = to_numpy([a.G], [X, D, c, sg]), to_numpy([a.v], [X, D, sg])
    eq = to_numpy([a.equilibrium, a.equilibrium_stable, a.equilibrium_small], [k])
    return {"G": g, "v": v, "equilibrium": eq}


def _as_float_or_array(x: np.ndarray) -> float | np.ndarray:
    arr = np.asarray(x, dtype=float)
    return float(arr) if arr.ndim == 0 else arr


def _check_sign(sign: ArrayLike) -> np.ndarray:
    sg = np.asarray(sign, dtype=float)
    if not np.all((sg == 1.0) | (sg == -1.0)):
        raise ValueError(f"sign = {sign!r}: expected +1 (p > 0) or −1 (p < 0)")
    return sg


def _check_B_over_E(B_over_E: ArrayLike) -> np.ndarray:
    X = np.asarray(B_over_E, dtype=float)
    if not np.all(np.isfinite(X)) or np.any(X < 0):
        raise ValueError(f"B_over_E = {B_over_E!r}: expected finite values ≥ 0 (B/E = λ²)")
    return X


def _check_finite(name: str, value: ArrayLike) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {value!r}: expected finite values")
    return arr


def _check_resonance(X: np.ndarray, D: np.ndarray) -> None:
    X, D = np.broadcast_arrays(X, D)
    if np.any((X == 1.0) & (D == 0.0)):
        raise ValueError(
            "unbounded roll amplification: undamped (D = 0) roll-yaw resonance (B/E = 1)"
        )


def amplification_G(
    B_over_E: ArrayLike, D: ArrayLike, cot_psi0: ArrayLike, sign: ArrayLike = 1
) -> float | np.ndarray:
    r"""Roll amplification factor ``G = ṗ/ṗ_0`` (seed 000 Eq. 11; docs/api.md).

    .. math:: G = \frac{1 - B/E - (\pm D\cot\psi_0)(B/E)^{1/2}}{(1 - B/E)^2 + D^2 B/E}

    evaluated from the derived expression of :func:`amplification_symbolic`.
    ``G(0) = 1``; ``G(1) = −(±cot ψ_0)/D``; ``G → −E/B → 0⁻`` for
    ``B/E → ∞``.

    Parameters
    ----------
    B_over_E : float or array_like
        ``B/E = p²(1 − I_X/I)/E`` (``= λ²`` of seed 001), ≥ 0, finite.
    D : float or array_like
        Damping ratio (Eq. 14; ``> 0`` for a damped body).
    cot_psi0 : float or array_like
        In-plane over out-of-plane ``p = 0`` trim force (Eq. 15).
    sign : int or array_like, optional
        Glover's ``±``: ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.

    Returns
    -------
    float or numpy.ndarray
        ``G``; arrays broadcast.

    Raises
    ------
    ValueError
        For ``B/E < 0`` or non-finite input, ``sign`` not ±1, and at the
        undamped resonance ``D = 0``, ``B/E = 1``, where ``G`` is unbounded
        (``0/0`` in Eq. 11, ``→ ±∞`` on every approach): the function raises
        there rather than return an infinity of undetermined sign.

    Examples
    --------
    >>> from symrv.roll import amplification_G
    >>> amplification_G(0.0, 0.1, 0.5)  # no roll: the p = 0 torque
    1.0
    >>> round(amplification_G(1.0, 0.2, 0.5), 12)  # resonance: −cot ψ_0 / D
    -2.5
    >>> amplification_G([0.0, 0.5, 4.0], 0.1, 0.5).round(4)
    array([ 1.    ,  1.8221, -0.3429])
    """
    X = _check_B_over_E(B_over_E)
    Dv = _check_finite("D", D)
    c = _check_finite("cot_psi0", cot_psi0)
    sg = _check_sign(sign)
    _check_resonance(X, Dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = _amplification_numeric()["G"](X, Dv, c, sg)[0]
    shape = np.broadcast_shapes(X.shape, Dv.shape, c.shape, sg.shape)
    return _as_float_or_array(np.broadcast_to(out, shape))


def amplification_in_plane(
    B_over_E: ArrayLike, D: ArrayLike, sign: ArrayLike = 1
) -> float | np.ndarray:
    r"""Factor of the in-plane ``p = 0`` torque: ``ṗ = G_∥ ṗ_0∥`` if ``C_m0 = 0`` (seed 000 Eq. 18).

    .. math:: G_\parallel = -\frac{(\pm D)(B/E)^{1/2}}{(1 - B/E)^2 + D^2 B/E}

    the imaginary part of ``E/B̄`` (:func:`amplification_symbolic`); in
    general ``ṗ = ṗ_0 G(cot ψ_0 = 0) + ṗ_0∥ G_∥``.  With ``ṗ_0∥ = −g_X (Wd/I_X)
    δ(δΔx/d − C_n0/C_A)`` it is Glover's Eq. 18, and with ``B/E = λ²``,
    ``±D = μ`` seed 001's mass-asymmetry roll (HC-EQ-8).  Its sign is
    ``−sign`` for ``D > 0``: the in-plane torque always opposes ``p``.

    Parameters
    ----------
    B_over_E : float or array_like
        ``B/E`` (≥ 0, finite).
    D : float or array_like
        Damping ratio (Eq. 14).
    sign : int or array_like, optional
        ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.

    Returns
    -------
    float or numpy.ndarray
        ``G_∥``.

    Raises
    ------
    ValueError
        As :func:`amplification_G` (also unbounded at ``D = 0``, ``B/E = 1``).

    Examples
    --------
    >>> from symrv.roll import amplification_in_plane
    >>> round(amplification_in_plane(1.0, 0.2), 12)  # at resonance: −1/D
    -5.0
    """
    X = _check_B_over_E(B_over_E)
    Dv = _check_finite("D", D)
    sg = _check_sign(sign)
    _check_resonance(X, Dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = _amplification_numeric()["v"](X, Dv, sg)[0]
    shape = np.broadcast_shapes(X.shape, Dv.shape, sg.shape)
    return _as_float_or_array(np.broadcast_to(out, shape))


def equilibrium_B_over_E(
    D: ArrayLike, cot_psi0: ArrayLike, sign: ArrayLike = 1, exact: bool = True
) -> float | np.ndarray:
    r"""Roll equilibrium ``(B/E)_e`` where ``G = 0`` (seed 000 Eqs. 16, 17; docs/api.md).

    Exact (Eq. 16): the positive root ``x`` of ``1 − x² − kx = 0``,
    ``x = (B/E)^½``, ``k = ±D cot ψ_0``, i.e.
    ``(B/E)_e = ¼{[(D cot ψ_0)² + 4]^½ − (±D cot ψ_0)}²``, derived from the
    numerator of ``G`` and evaluated without cancellation for either sign of
    ``k``.  ``exact=False`` gives the first-order expansion
    ``1 − (±D cot ψ_0)`` (Eq. 17), which is only meaningful for small
    ``|D cot ψ_0|`` (it is negative for ``k > 1``).

    Parameters
    ----------
    D : float or array_like
        Damping ratio (Eq. 14).
    cot_psi0 : float or array_like
        Eq. 15.
    sign : int or array_like, optional
        ``+1`` for ``p > 0``, ``−1`` for ``p < 0``.
    exact : bool, optional
        Eq. 16 (default) or Eq. 17.

    Returns
    -------
    float or numpy.ndarray
        ``(B/E)_e``; the roll rate there is ``p_e² = (B/E)_e E/(1 − I_X/I)``.

    Raises
    ------
    ValueError
        For non-finite input or ``sign`` not ±1.

    Examples
    --------
    >>> from symrv.roll import equilibrium_B_over_E
    >>> round(equilibrium_B_over_E(0.2, 0.5), 6)
    0.904875
    >>> round(equilibrium_B_over_E(0.2, 0.5, exact=False), 12)  # 1 − D cot ψ_0
    0.9
    """
    Dv = _check_finite("D", D)
    c = _check_finite("cot_psi0", cot_psi0)
    sg = _check_sign(sign)
    k = sg * Dv * c
    full, stable, small = _amplification_numeric()["equilibrium"](k)
    if not exact:
        out = small
    else:
        out = np.where(k >= 0, stable, full)
    return _as_float_or_array(np.broadcast_to(out, np.shape(k)))
