"""Linear pitch/yaw motion of a rolling vehicle and its characteristic quartic, in numbers.

The model is the derived coupled pitch/yaw pair of seed 004 (Eqs. 1–2) at
frozen speed, density and roll rate in the state ``(α, β, q, r)``, and its
characteristic quartic ``m⁴ + c m³ + f m² + k m + ℓ`` (seed 004 Eq. 7), both
derived in :mod:`symrv.symbolic.pitch_yaw`
(:func:`~symrv.symbolic.pitch_yaw.symbolic_linear_model`,
:func:`~symrv.symbolic.pitch_yaw.characteristic_quartic`), compiled once and
evaluated for a vehicle (:func:`linear_model`): the exact determinant is the
characteristic polynomial of :attr:`LinearModel.A` for any ``J_YZ``; seed
004's form neglects the products containing ``C_α = J_YZ/I_Y``,
``C_β = J_YZ/I_Z``.
"""

from __future__ import annotations

__all__ = ["Damping", "LinearModel", "damping", "linear_model"]

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import parameter_vector

if TYPE_CHECKING:
    import control
    import sympy as sp

    from symrv.numeric import bridge
else:
    control = lazy_import("control")
    sp = lazy_import("sympy")
    bridge = lazy_import("symrv.numeric.bridge")

STATE_NAMES = ("alpha", "beta", "q", "r")
#: Names of seed 004's pair coefficients, the keys of :func:`symrv.symbolic.symbols.pair_symbols`.
_PAIR = tuple(f"{k}_{ax}" for ax in ("alpha", "beta") for k in "ABCDEF")


@derived("the compiled linear model")
def _compiled():
    sm = symbolic.pitch_yaw.symbolic_linear_model()
    s = symbolic.symbols.SYM
    q4 = sm.quartic
    paper = symbolic.pitch_yaw.characteristic_quartic(False)
    pair = symbolic.reduce.pitch_yaw_equations().coefficients
    outputs = {
        "A": sm.A,
        "B": sm.B,
        "quartic": sp.Matrix([q4[n] for n in "cfkl"]),
        "quartic_paper": sp.Matrix([paper[n] for n in "cfkl"]),
        "pair": sp.Matrix([pair[n] for n in _PAIR]),
    }
    inputs = {"theta": list(symbolic.parameters.parameter_symbols()), "flight": [s.qbar, s.V, s.p]}
    return bridge.to_casadi(outputs, inputs, name="linear_model")


@dataclass(frozen=True)
class Damping:
    """Natural frequency, damping ratio and amplitude time of each root.

    Attributes
    ----------
    roots : numpy.ndarray
        The roots ``m = σ + iω``, 1/s.
    wn : numpy.ndarray
        Natural frequencies ``|m|``, rad/s.
    zeta : numpy.ndarray
        Damping ratios ``−σ/|m|`` (negative: growing).
    t_half : numpy.ndarray
        Time to half amplitude ``ln 2/(−σ)``, s (NaN where the mode grows or is neutral).
    t_double : numpy.ndarray
        Time to double amplitude ``ln 2/σ``, s (NaN where the mode decays or is neutral).
    """

    roots: np.ndarray
    wn: np.ndarray
    zeta: np.ndarray
    t_half: np.ndarray
    t_double: np.ndarray


def damping(roots: np.ndarray) -> Damping:
    """The :class:`Damping` of a set of roots (``control.damp``'s ω_n and ζ, and amplitude times).

    Parameters
    ----------
    roots : array_like of complex
        Roots ``σ + iω``, 1/s.

    Returns
    -------
    Damping
        In the order of ``roots``.
    """
    m = np.asarray(roots, dtype=complex)
    wn = np.abs(m)
    sigma = m.real
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(wn > 0, -sigma / wn, np.nan)
        t_half = np.where(sigma < 0, np.log(2.0) / -sigma, np.nan)
        t_double = np.where(sigma > 0, np.log(2.0) / sigma, np.nan)
    return Damping(roots=m, wn=wn, zeta=zeta, t_half=t_half, t_double=t_double)


@dataclass(frozen=True)
class LinearModel:
    """Linear pitch/yaw motion about the non-rolling trim, roll rate frozen.

    Seed 004 Eqs. 1–7 at one flight condition.  Angles in rad, rates in
    rad/s.

    Attributes
    ----------
    vehicle : Vehicle
        The vehicle.
    condition : FlightCondition
        Speed, density and roll rate.
    state_names : tuple of str
        ``("alpha", "beta", "q", "r")``.
    A : numpy.ndarray
        4×4 state matrix.
    B : numpy.ndarray
        4×2 input matrix of the generalised forcing ``(F_α, F_β)``, rad/s².
    forcing : numpy.ndarray
        The vehicle's own forcing ``(F_α, F_β)`` (asymmetries), rad/s².
    coefficients : dict
        Numerical ``A_alpha`` … ``F_beta``.
    """

    vehicle: Vehicle
    condition: FlightCondition
    state_names: tuple[str, ...]
    A: np.ndarray
    B: np.ndarray
    forcing: np.ndarray
    coefficients: dict[str, float]
    _quartic: np.ndarray = field(repr=False)
    _quartic_paper: np.ndarray = field(repr=False)

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of :attr:`A` (1/s), sorted by imaginary then real part.

        Returns
        -------
        numpy.ndarray
            Four complex roots of the characteristic quartic (seed 004 Eq. 7).
        """
        ev = np.linalg.eigvals(self.A)
        return ev[np.lexsort((ev.real, ev.imag))]

    def damp(self) -> Damping:
        """Natural frequency, damping ratio and amplitude time of each root (as ``control.damp``).

        Returns
        -------
        Damping
            Per root of :meth:`eigenvalues`, in its order.

        Examples
        --------
        >>> import symrv
        >>> from symrv.linear import linear_model
        >>> cond = symrv.FlightCondition(velocity=6000.0, density=0.02, roll_rate=10.0)
        >>> d = linear_model(symrv.load_vehicle("rvrtv"), cond).damp()
        >>> bool(all(0 < z < 1 for z in d.zeta))
        True
        """
        return damping(self.eigenvalues())

    def charpoly(self, *, inertia_coupling: bool = True) -> np.ndarray:
        """Coefficients ``[1, c, f, k, ℓ]`` of the characteristic quartic (seed 004 Eq. 7).

        Parameters
        ----------
        inertia_coupling : bool, optional
            ``True``: exact determinant (the characteristic polynomial of
            :attr:`A`); ``False``: seed 004's form with the ``C_α, C_β``
            products neglected (identical when ``J_YZ = 0``).

        Returns
        -------
        numpy.ndarray
            Five real coefficients, highest power first.
        """
        q = self._quartic if inertia_coupling else self._quartic_paper
        return np.concatenate([[1.0], q])

    def to_statespace(self) -> Any:
        """Return a :class:`control.StateSpace` (outputs: the four states).

        Inputs are the generalised forcing ``(F_α, F_β)`` of seed 004
        Eqs. 1–2; outputs ``(α, β, q, r)``.

        Returns
        -------
        control.StateSpace
            The system ``ẋ = A x + B u``, ``y = x``.
        """
        return control.ss(
            self.A,
            self.B,
            np.eye(4),
            np.zeros((4, 2)),
            inputs=["F_alpha", "F_beta"],
            outputs=list(self.state_names),
            states=list(self.state_names),
        )

    def symbolic(self) -> symbolic.pitch_yaw.SymbolicLinearModel:
        """Return the same model as SymPy expressions of named symbols (seed 004 Eqs. 1–7).

        Returns
        -------
        symrv.symbolic.pitch_yaw.SymbolicLinearModel
            State, ``A``, ``B``, forcing and quartic.
        """
        return symbolic.pitch_yaw.symbolic_linear_model()

    def trim(self) -> np.ndarray:
        """Steady state ``x_T = −A⁻¹ B F`` under the vehicle's own forcing.

        Seed 004 Eqs. 35–38 (``α_T``, ``β_T``); the quasi-steady trim of
        the frozen linear system.

        Returns
        -------
        numpy.ndarray
            ``(α_T, β_T, q_T, r_T)``.
        """
        return -np.linalg.solve(self.A, self.B @ self.forcing)


def linear_model(vehicle: Vehicle, condition: FlightCondition) -> LinearModel:
    """Linear pitch/yaw model of ``vehicle`` at ``condition`` (seed 004 Eqs. 1–7).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (SI).
    condition : FlightCondition
        Speed, density and roll rate (frozen).

    Returns
    -------
    LinearModel
        State matrix, input matrix, quartic and coefficients.

    Examples
    --------
    >>> import symrv
    >>> from symrv.linear import linear_model
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> model = linear_model(symrv.load_vehicle("rvrtv"), condition)
    >>> [round(float(a), 4) for a in model.charpoly()[:3]]  # [1, c, f]
    [1.0, 1.4015, 4690.3067]
    >>> model.eigenvalues()[:2].round(4)
    array([-0.3504-62.888j , -0.3504-27.1048j])
    """
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle must be a symrv.Vehicle, got {type(vehicle).__name__}")
    if not isinstance(condition, FlightCondition):
        raise TypeError(
            f"condition must be a symrv.FlightCondition, got {type(condition).__name__}"
        )
    f = _compiled()
    out = f(
        theta=parameter_vector(vehicle, condition.density),
        flight=[condition.dynamic_pressure, condition.velocity, condition.roll_rate],
    )
    pair = np.array(out["pair"]).ravel()
    coeffs = dict(zip(_PAIR, (float(x) for x in pair), strict=True))
    return LinearModel(
        vehicle=vehicle,
        condition=condition,
        state_names=STATE_NAMES,
        A=np.array(out["A"]),
        B=np.array(out["B"]),
        forcing=np.array([coeffs["F_alpha"], coeffs["F_beta"]]),
        coefficients=coeffs,
        _quartic=np.array(out["quartic"]).ravel(),
        _quartic_paper=np.array(out["quartic_paper"]).ravel(),
    )
