"""Linear pitch/yaw motion of a rolling vehicle and its characteristic quartic.

The model is the derived coupled pitch/yaw pair of seed 004 (Eqs. 1–2,
:func:`symrv.symbolic.reduce.pitch_yaw_equations`) at frozen speed, density
and roll rate, written in the state ``(α, β, q, r)`` through the derived
linear kinematics ``q = α̇ + pβ − a_α α``, ``r = −β̇ + pα + a_β β``
(:func:`symrv.symbolic.reduce.kinematic_relations`).  Its characteristic
polynomial is the determinant of the 2×2 second-order system (seed 004
Eq. 7), derived symbolically here, not typed.

The quartic ``m⁴ + c m³ + f m² + k m + ℓ``:

* ``characteristic_quartic()`` — the exact determinant, normalised by its
  leading coefficient ``1 − C_α C_β``: the characteristic polynomial of
  :attr:`LinearModel.A` for any ``J_YZ``;
* ``characteristic_quartic(inertia_coupling=False)`` — seed 004 Eq. 7, with
  the products containing ``C_α = J_YZ/I_Y``, ``C_β = J_YZ/I_Z`` neglected.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.parameters import parameter_vector

if TYPE_CHECKING:
    import control
    import sympy as sp

    from symrv.numeric import bridge
    from symrv.symbolic import parameters, reduce, symbols
else:
    control = lazy_import("control")
    sp = lazy_import("sympy")
    bridge = lazy_import("symrv.numeric.bridge")
    reduce = lazy_import("symrv.symbolic.reduce")
    parameters = lazy_import("symrv.symbolic.parameters")
    symbols = lazy_import("symrv.symbolic.symbols")

__all__ = [
    "LinearModel",
    "SymbolicLinearModel",
    "characteristic_quartic",
    "linear_model",
    "quartic_in_pair_coefficients",
]

STATE_NAMES = ("alpha", "beta", "q", "r")
#: Names of seed 004's pair coefficients, the keys of :func:`symrv.symbolic.symbols.pair_symbols`.
_PAIR = tuple(f"{k}_{ax}" for ax in ("alpha", "beta") for k in "ABCDEF")


@derived("the quartic in the pair coefficients (seed 004 Eq. 7)")
def quartic_in_pair_coefficients(inertia_coupling: bool = True) -> dict[str, sp.Expr]:
    """Derive seed 004 Eq. 7 in terms of the pair coefficients ``A_α`` … ``E_β``.

    ``det [[m² + A_α m + B_α, C_α m² + D_α m + E_α], [C_β m² + D_β m + E_β,
    m² + A_β m + B_β]]`` expanded in ``m`` and normalised by its ``m⁴``
    coefficient.

    Parameters
    ----------
    inertia_coupling : bool, optional
        Keep the products containing ``C_α``, ``C_β`` (exact); ``False``
        drops them as seed 004 does.

    Returns
    -------
    dict
        ``c``, ``f``, ``k``, ``l`` as expressions of the pair symbols.

    Examples
    --------
    >>> from symrv.linear import quartic_in_pair_coefficients
    >>> quartic_in_pair_coefficients(inertia_coupling=False)["c"]
    A_alpha + A_beta
    """
    P = symbols.pair_symbols()
    mm = symbols.characteristic_root()
    C_a, C_b = (P["C_alpha"], P["C_beta"]) if inertia_coupling else (0, 0)
    M = sp.Matrix(
        [
            [
                mm**2 + P["A_alpha"] * mm + P["B_alpha"],
                C_a * mm**2 + P["D_alpha"] * mm + P["E_alpha"],
            ],
            [C_b * mm**2 + P["D_beta"] * mm + P["E_beta"], mm**2 + P["A_beta"] * mm + P["B_beta"]],
        ]
    )
    poly = sp.Poly(sp.expand(M.det()), mm)
    coeffs = poly.all_coeffs()
    lead = coeffs[0]
    names = ("c", "f", "k", "l")
    return {
        n: sp.simplify(c / lead) if inertia_coupling else sp.expand(c / lead)
        for n, c in zip(names, coeffs[1:], strict=True)
    }


@derived("the characteristic quartic (seed 004 Eq. 7)")
def characteristic_quartic(inertia_coupling: bool = True) -> dict[str, sp.Expr]:
    """The characteristic quartic of the derived pitch/yaw pair (seed 004 Eq. 7).

    Parameters
    ----------
    inertia_coupling : bool, optional
        See :func:`quartic_in_pair_coefficients`.

    Returns
    -------
    dict
        ``c``, ``f``, ``k``, ``l`` as expressions of the glossary symbols.

    Examples
    --------
    >>> from symrv.linear import characteristic_quartic
    >>> from symrv.symbolic.symbols import SYM
    >>> q = characteristic_quartic()
    >>> sorted(q), SYM.p in q["f"].free_symbols
    (['c', 'f', 'k', 'l'], True)
    """
    pair = reduce.pitch_yaw_equations().coefficients
    subs = {symbols.pair_symbols()[n]: pair[n] for n in _PAIR}
    return {n: e.xreplace(subs) for n, e in quartic_in_pair_coefficients(inertia_coupling).items()}


@dataclass(frozen=True)
class SymbolicLinearModel:
    """The linear model as SymPy expressions of named symbols.

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``(alpha, beta, q, r)``.
    A : sympy.Matrix
        State matrix.
    B : sympy.Matrix
        Input matrix of the forcing ``(F_α, F_β)`` of seed 004 Eqs. 1–2.
    forcing : tuple of sympy.Expr
        ``F_α``, ``F_β`` in the glossary symbols.
    quartic : dict
        ``c, f, k, l`` (exact determinant).
    """

    state: tuple[sp.Symbol, ...]
    A: sp.Matrix
    B: sp.Matrix
    forcing: tuple[sp.Expr, sp.Expr]
    quartic: dict[str, sp.Expr]


@derived("the linear pitch/yaw model (seed 004 Eqs. 1-7)")
def _symbolic_model() -> SymbolicLinearModel:
    s = symbols.SYM
    pair = reduce.pitch_yaw_equations().coefficients
    q_lin, r_lin = reduce.kinematic_relations()
    # T maps (α, β, α̇, β̇) to (α, β, q, r).
    x2 = (s.alpha, s.beta, s.alphadot, s.betadot)
    T = sp.Matrix(
        [
            [1, 0, 0, 0],
            [0, 1, 0, 0],
            [sp.diff(q_lin, v) for v in x2],
            [sp.diff(r_lin, v) for v in x2],
        ]
    )
    Mmat = sp.Matrix([[1, pair["C_alpha"]], [pair["C_beta"], 1]])
    Cmat = sp.Matrix([[pair["A_alpha"], pair["D_alpha"]], [pair["D_beta"], pair["A_beta"]]])
    Kmat = sp.Matrix([[pair["B_alpha"], pair["E_alpha"]], [pair["E_beta"], pair["B_beta"]]])
    Minv = Mmat.inv()
    Ac = sp.zeros(4, 4)
    Ac[0, 2] = Ac[1, 3] = 1
    Ac[2:, :2] = -Minv * Kmat
    Ac[2:, 2:] = -Minv * Cmat
    Bc = sp.zeros(4, 2)
    Bc[2:, :] = Minv
    Tinv = T.inv()
    A = (T * Ac * Tinv).applyfunc(sp.simplify)
    B = (T * Bc).applyfunc(sp.simplify)
    return SymbolicLinearModel(
        state=(s.alpha, s.beta, s.q, s.r),
        A=A,
        B=B,
        forcing=(pair["F_alpha"], pair["F_beta"]),
        quartic=characteristic_quartic(True),
    )


@derived("the compiled linear model")
def _compiled():
    sm = _symbolic_model()
    s = symbols.SYM
    q4 = sm.quartic
    paper = characteristic_quartic(False)
    pair = reduce.pitch_yaw_equations().coefficients
    outputs = {
        "A": sm.A,
        "B": sm.B,
        "quartic": sp.Matrix([q4[n] for n in "cfkl"]),
        "quartic_paper": sp.Matrix([paper[n] for n in "cfkl"]),
        "pair": sp.Matrix([pair[n] for n in _PAIR]),
    }
    inputs = {"theta": list(parameters.parameter_symbols()), "flight": [s.qbar, s.V, s.p]}
    return bridge.to_casadi(outputs, inputs, name="linear_model")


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

    def symbolic(self) -> SymbolicLinearModel:
        """Return the same model as SymPy expressions of named symbols (seed 004 Eqs. 1–7).

        Returns
        -------
        SymbolicLinearModel
            State, ``A``, ``B``, forcing and quartic.
        """
        return _symbolic_model()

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
