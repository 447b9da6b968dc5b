"""Glover's roll torque of a vehicle at the quasi-steady trim (seed 000 Eqs. 9–17; seed 001 Eq. 6).

``B``, ``E``, ``D`` (Eqs. 12–14), ``ṗ_0``, ``ṗ_0∥``, ``cot ψ_0`` (Eqs. 9,
15), the roll acceleration at the trim and the resonance and equilibrium roll
rates, from the trim roll torque that
:func:`symrv.symbolic.roll.trim_roll_symbolic` derives, compiled once for
all vehicles.
"""

from __future__ import annotations

__all__ = [
    "AmplificationParameters",
    "amplification_parameters",
    "cot_psi0",
    "damping_D",
    "equilibrium_roll_rate",
    "pdot0",
    "pdot0_in_plane",
    "resonance_roll_rate",
    "roll_acceleration",
    "spin_stiffness_B",
    "stiffness_E",
]

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.model import FlightCondition, Vehicle
from symrv.roll.amplification import amplification_G, amplification_in_plane, equilibrium_B_over_E

if TYPE_CHECKING:
    import sympy as sp

    from symrv.numeric import bridge
else:
    sp = lazy_import("sympy")
    bridge = lazy_import("symrv.numeric.bridge")

#: Glossary names of the inputs of the compiled trim roll torque, in order.
_INPUTS = (
    "m Ix It d S qbar V p CA CN_alpha Cm_alpha Cm_q Cm_alphadot Cm_p_beta "
    "Cl_p Cl0 Cm0 Cn0 CY0 CZ0 y_cg z_cg Jxy Jxz"
).split()


def _input_symbols() -> tuple[sp.Symbol, ...]:
    return tuple(symbolic.symbols.SYM[n] for n in _INPUTS)


def _values(vehicle: Vehicle, condition: FlightCondition) -> list[float]:
    """Numbers for :data:`_INPUTS`; checks the symmetric-vehicle assumptions."""
    a = vehicle.aero
    if not math.isclose(vehicle.Iy, vehicle.Iz, rel_tol=1e-12):
        raise ValueError(
            f"Iy = {vehicle.Iy}, Iz = {vehicle.Iz}: the trim roll torque assumes I_Y = I_Z "
            "(seed 000, 'Aerodynamic trim conditions with I_Y = I_Z'; seed 001 assumption b)"
        )
    if vehicle.Jyz != 0.0:
        raise ValueError(f"Jyz = {vehicle.Jyz}: the symmetric complex equation needs J_YZ = 0")
    pairs = {
        "CY_beta": (a.CY_beta, -a.CN_alpha),
        "CZ_alpha": (a.CZ_alpha, -a.CN_alpha),
        "Cn_beta": (a.Cn_beta, -a.Cm_alpha),
        "Cn_r": (a.Cn_r, a.Cm_q),
        "Cn_betadot": (a.Cn_betadot, -a.Cm_alphadot),
        "Cn_p_alpha": (a.Cn_p_alpha, a.Cm_p_beta),
    }
    for name, (value, symmetric) in pairs.items():
        if not math.isclose(value, symmetric, rel_tol=1e-12, abs_tol=1e-15):
            raise ValueError(
                f"aero.{name} = {value}: the complex trim equation needs the axisymmetric "
                f"value {symmetric} (seed 001 assumption c)"
            )
    numbers = {
        "m": vehicle.mass,
        "Ix": vehicle.Ix,
        "It": vehicle.Iy,
        "d": vehicle.d,
        "S": vehicle.S,
        "qbar": condition.dynamic_pressure,
        "V": condition.velocity,
        "p": condition.roll_rate,
        "y_cg": vehicle.y_cg,
        "z_cg": vehicle.z_cg,
        "Jxy": vehicle.Jxy,
        "Jxz": vehicle.Jxz,
    }
    return [float(numbers[x]) if x in numbers else float(getattr(a, x)) for x in _INPUTS]


@derived("the compiled trim roll torque (seed 001)")
def _vehicle_numeric(drag: bool, second_order: bool) -> Any:
    s = symbolic.symbols.SYM
    tr = symbolic.roll.trim_roll_symbolic(drag, second_order)
    roll_moments = {s.Cl0: 0, s.Cl_p: 0}
    outputs = [
        tr.E,
        tr.B,
        tr.pdot0,
        tr.pdot0_in_plane,
        tr.pdot.xreplace(roll_moments),
        (tr.pdot - tr.pdot.xreplace(roll_moments)),
        tr.alpha_T,
        tr.beta_T,
        sp.expand(tr.B / s.p**2),
        sp.expand(symbolic.roll.real_imag(tr.B_bar)[1] / s.p),  # Im B̄ / p = D [E(1 − I_X/I)]^½
    ]
    inputs = {"x": list(_input_symbols())}
    return bridge.to_casadi({"out": sp.Matrix(outputs)}, inputs, name="trim_roll")


#: Names of the outputs of the compiled trim roll torque, in order.
_OUT = "E B pdot0 pdot0_in_plane pdot pdot_roll_moments alpha_T beta_T spin damping".split()


def _evaluate(
    vehicle: Vehicle, condition: FlightCondition, drag: bool = False, second_order: bool = True
) -> dict[str, float]:
    values = np.asarray(_values(vehicle, condition), dtype=float)
    # IEEE semantics: a division by zero gives inf or nan, as NumPy's would
    out = np.asarray(_vehicle_numeric(drag, second_order)(x=values)["out"]).ravel()
    return {name: float(v) for name, v in zip(_OUT, out, strict=True)}


def _glover_inputs(vehicle: Vehicle) -> None:
    a = vehicle.aero
    if a.CY0 != 0.0 or a.CZ0 != 0.0:
        raise ValueError(
            f"aero.CY0 = {a.CY0}, aero.CZ0 = {a.CZ0}: constant force asymmetries are not part "
            "of Glover's Eqs. 9–15 (use roll_acceleration for the model's full torque)"
        )


def _glover_evaluate(vehicle: Vehicle, condition: FlightCondition) -> dict[str, float]:
    """:func:`_evaluate` for a vehicle of Glover's Eqs. 9–15 (no ``C_Y0``, ``C_Z0``; seed 000).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle without constant force asymmetries (checked first).
    condition : FlightCondition
        Speed, density and roll rate.

    Returns
    -------
    dict
        The compiled outputs by name (:data:`_OUT`).
    """
    _glover_inputs(vehicle)
    return _evaluate(vehicle, condition)


def _unit_roll_rate(vehicle: Vehicle, condition: FlightCondition, refusal: str) -> dict[str, float]:
    """:func:`_evaluate` at ``p = 1`` rad/s, refused unless ``E > 0`` and ``I_X < I`` (seed 000).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density (its roll rate is replaced by 1).
    refusal : str
        End of the error message, after ``E`` and ``1 − I_X/I``.

    Returns
    -------
    dict
        The compiled outputs by name; ``spin`` is ``1 − I_X/I``.

    Raises
    ------
    ValueError
        If ``E ≤ 0`` or ``1 − I_X/I ≤ 0`` (or either is NaN).
    """
    out = _evaluate(vehicle, condition.replace(roll_rate=1.0))
    if not out["E"] > 0 or not out["spin"] > 0:
        raise ValueError(f"E = {out['E']}, 1 − I_X/I = {out['spin']}: {refusal}")
    return out


def spin_stiffness_B(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's ``B = p²(1 − I_X/I)`` (seed 000 Eq. 12), derived as ``E − Re B̄``.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle (``I_Y = I_Z``, axisymmetric derivatives).
    condition : FlightCondition
        Speed, density, roll rate.

    Returns
    -------
    float
        ``B``, rad²/s².

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import spin_stiffness_B
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(spin_stiffness_B(body, condition), 3)
    319.79
    """
    return _evaluate(vehicle, condition)["B"]


def stiffness_E(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's stiffness ``E = ω² − F_α M_q/(MVI)`` (seed 000 Eq. 13), derived as ``B̄(p = 0)``.

    ``ω² = −C_mα q'Sd/I``; the product of the pitch damping and the lift
    term makes ``E > ω²`` for ``C_mq < 0``.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``E``, rad²/s² (``> 0`` for a statically stable body).

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import stiffness_E
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(stiffness_E(body, condition), 3)
    2629.916
    """
    return _evaluate(vehicle, condition)["E"]


def damping_D(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Glover's damping ``D`` (seed 000 Eq. 14), derived as ``Im B̄/(p[E(1 − I_X/I)]^½)``.

    ``D = [F_α(1 − I_X/I)/(MV) − M_q/I]/[E(1 − I_X/I)]^½``, with the Magnus
    moment ``C_mpβ`` if the vehicle has one (Glover neglects it).  It equals
    ``|μ|`` of seed 001 with ``C_A`` and Magnus neglected (X-3).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``D`` (dimensionless, ``> 0`` when damped).

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions, ``E ≤ 0``
        (statically unstable) or ``I_X ≥ I``.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import damping_D
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(damping_D(body, condition), 6)
    0.021603
    """
    out = _unit_roll_rate(vehicle, condition, "D needs E > 0 and I_X < I")
    return out["damping"] / math.sqrt(out["E"] * out["spin"])


def pdot0(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll acceleration of the ``p = 0`` trim, ``−g_X W d C_m0 δ/(I_X C_A)`` (seed 000 Eq. 9).

    Derived as ``M_X/I_X`` at the ``p = 0`` trim ``ξ_T0 = C̄/E``: the trim
    force component perpendicular to the plane of the X axis and the c.g.
    offset, times the offset.  With the offset along Y (``y_cg = δΔx``) and
    ``g_X W = −C_A q'S`` it is Eq. 9; with ``C_A`` terms of ``C̄`` it is
    general.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle without constant force asymmetries ``C_Y0, C_Z0``.
    condition : FlightCondition
        Speed and density (the roll rate is not used).

    Returns
    -------
    float
        ``ṗ_0``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import pdot0
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(pdot0(body, condition), 6)
    1.333498
    """
    return _glover_evaluate(vehicle, condition)["pdot0"]


def pdot0_in_plane(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll acceleration of the in-plane ``p = 0`` trim force turned by 90° (seed 000 Eqs. 15, 18).

    ``ṗ_0∥ = ṗ_0 cot ψ_0``; finite when ``C_m0 = 0`` (``ṗ_0 = 0``), where
    ``ṗ = ṗ_0∥ G_∥`` (:func:`amplification_in_plane`, Eq. 18).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle without constant force asymmetries.
    condition : FlightCondition
        Speed and density.

    Returns
    -------
    float
        ``ṗ_0∥``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import pdot0_in_plane
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(pdot0_in_plane(body, condition), 6)
    0.187
    """
    return _glover_evaluate(vehicle, condition)["pdot0_in_plane"]


def cot_psi0(vehicle: Vehicle, condition: FlightCondition) -> float:
    """``cot ψ_0 = (δ C_A Δx/d − C_n0)/C_m0`` (seed 000 Eq. 15), derived as ``ṗ_0∥/ṗ_0``.

    The ratio of the in-plane to the out-of-plane component of the ``p = 0``
    trim force (plane of the X axis and the c.g. offset); independent of the
    flight condition.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with a c.g. offset.
    condition : FlightCondition
        Speed and density.

    Returns
    -------
    float
        ``cot ψ_0``; ``±inf`` when the ``p = 0`` trim force lies in the plane
        (``ṗ_0 = 0``, e.g. ``C_m0 = 0`` in Eq. 15).

    Raises
    ------
    ValueError
        If both components vanish (no c.g. offset or no trim force).

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import cot_psi0
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(cot_psi0(body, condition), 6)
    0.140233
    """
    out = _evaluate(vehicle, condition)
    _glover_inputs(vehicle)
    if out["pdot0"] == 0.0:
        if out["pdot0_in_plane"] == 0.0:
            raise ValueError("no roll torque at p = 0: the vehicle has no c.g. offset or trim")
        return math.copysign(math.inf, out["pdot0_in_plane"])
    return out["pdot0_in_plane"] / out["pdot0"]


def roll_acceleration(
    vehicle: Vehicle,
    condition: FlightCondition,
    *,
    drag: bool = False,
    second_order: bool = True,
    roll_moments: bool = False,
) -> float:
    """Roll acceleration ``M_X/I_X`` at the quasi-steady trim (seed 001 Eqs. 2, 6; seed 000 Eq. 10).

    The model's roll moment ``−y_cg F_z + z_cg F_y`` at ``ξ_T = C̄/B̄``
    (:func:`symrv.symbolic.roll.trim_roll_symbolic`), with every asymmetry of
    the model (c.g. offset, ``C_m0``, ``C_n0``, ``C_Y0``, ``C_Z0``, products of inertia in
    ``C̄``); the inertial roll torques of products of inertia (the bracket of
    seed 001 Eq. 6) are left out.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle (``I_Y = I_Z``, ``J_YZ = 0``, axisymmetric derivatives).
    condition : FlightCondition
        Speed, density and roll rate.
    drag : bool, optional
        Drag deceleration in ``ξ̇`` (seed 001; Glover neglects it).
    second_order : bool, optional
        Damping × lift products in ``B̄`` (Glover's ``E``).
    roll_moments : bool, optional
        Add the roll moments ``C_l0`` and ``C_lp p d/2V`` (Glover's Eq. 10
        neglects roll damping).

    Returns
    -------
    float
        ``ṗ``, rad/s².

    Raises
    ------
    ValueError
        For a vehicle outside the symmetric-vehicle assumptions.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import roll_acceleration
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(roll_acceleration(body, condition), 6)
    1.516157
    """
    out = _evaluate(vehicle, condition, drag, second_order)
    return out["pdot"] + (out["pdot_roll_moments"] if roll_moments else 0.0)


@dataclass(frozen=True)
class AmplificationParameters:
    """Glover's roll-amplification quantities at one flight condition (seed 000 Eqs. 9–18).

    Attributes
    ----------
    B, E : float
        Eqs. 12, 13, rad²/s².
    B_over_E : float
        ``B/E`` (``= λ²``).
    D : float
        Eq. 14.
    cot_psi0 : float
        Eq. 15 (``±inf`` when ``ṗ_0 = 0``).
    pdot0, pdot0_in_plane : float
        Eq. 9 and its in-plane counterpart, rad/s².
    sign : int
        Glover's ``±`` (``+1`` for ``p ≥ 0``).
    G : float
        Eq. 11 (``nan`` when ``ṗ_0 = 0``, where only ``pdot`` is defined).
    pdot : float
        ``ṗ = ṗ_0 G(cot ψ_0 = 0) + ṗ_0∥ G_∥`` (Eqs. 10, 11, 18), rad/s².
    """

    B: float
    E: float
    B_over_E: float
    D: float
    cot_psi0: float
    pdot0: float
    pdot0_in_plane: float
    sign: int
    G: float
    pdot: float


def amplification_parameters(
    vehicle: Vehicle, condition: FlightCondition
) -> AmplificationParameters:
    """Evaluate Glover's Eqs. 9–18 for a vehicle at a flight condition (seed 000).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with a c.g. offset, no ``C_Y0, C_Z0``.  Products
        of inertia give no ``p = 0`` roll torque (Eq. 8) and are not part of
        Eq. 11; :func:`roll_acceleration` includes their trim.
    condition : FlightCondition
        Speed, density and roll rate.

    Returns
    -------
    AmplificationParameters
        ``B, E, D, cot ψ_0, ṗ_0, G, ṗ``.

    Raises
    ------
    ValueError
        For a vehicle outside these assumptions or ``E ≤ 0``.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import amplification_parameters
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> par = amplification_parameters(body, condition)
    >>> round(par.G, 6), round(par.pdot, 6)
    (1.136977, 1.516157)
    """
    out = _glover_evaluate(vehicle, condition)
    D = damping_D(vehicle, condition)
    X = out["B"] / out["E"]
    sign = 1 if condition.roll_rate >= 0 else -1
    p0, p0_in = out["pdot0"], out["pdot0_in_plane"]
    G_plane = amplification_G(X, D, 0.0, sign)
    G_in = amplification_in_plane(X, D, sign)
    if p0 == 0.0:
        cot, G = (math.copysign(math.inf, p0_in) if p0_in else math.nan), math.nan
    else:
        cot = p0_in / p0
        G = amplification_G(X, D, cot, sign)
    return AmplificationParameters(
        B=out["B"],
        E=out["E"],
        B_over_E=X,
        D=D,
        cot_psi0=cot,
        pdot0=p0,
        pdot0_in_plane=p0_in,
        sign=sign,
        G=G,
        pdot=p0 * G_plane + p0_in * G_in,
    )


def resonance_roll_rate(vehicle: Vehicle, condition: FlightCondition) -> float:
    """Roll rate of roll-yaw resonance ``B/E = 1``: ``±[E/(1 − I_X/I)]^½`` (seed 000 Eqs. 12, 13).

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle.
    condition : FlightCondition
        Speed and density; the sign of its roll rate (``+`` for 0) is used.

    Returns
    -------
    float
        ``p`` at resonance, rad/s (``= p_cr`` of seed 001 with Glover's ``E``).

    Raises
    ------
    ValueError
        For ``E ≤ 0`` or ``I_X ≥ I``.

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import resonance_roll_rate
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(resonance_roll_rate(body, condition), 4)
    54.0567
    """
    out = _unit_roll_rate(vehicle, condition, "no resonance")
    return math.copysign(math.sqrt(out["E"] / out["spin"]), condition.roll_rate or 1.0)


def equilibrium_roll_rate(
    vehicle: Vehicle, condition: FlightCondition, exact: bool = True
) -> float:
    """Roll rate of the roll equilibrium ``G = 0`` (seed 000 Eqs. 16, 17).

    ``p_e = ±[(B/E)_e E/(1 − I_X/I)]^½`` on the branch of the sign of the
    condition's roll rate.

    Parameters
    ----------
    vehicle : Vehicle
        Symmetric vehicle with ``ṗ_0 ≠ 0``.
    condition : FlightCondition
        Speed, density and (through its sign) roll rate.
    exact : bool, optional
        Eq. 16 (default) or Eq. 17.

    Returns
    -------
    float
        ``p_e``, rad/s.

    Raises
    ------
    ValueError
        For ``ṗ_0 = 0`` (no equilibrium other than ``p = 0``, Eq. 18), ``E ≤ 0``
        or ``(B/E)_e < 0`` (Eq. 17 outside its range).

    Examples
    --------
    >>> import symrv
    >>> from symrv.roll import equilibrium_roll_rate
    >>> body = symrv.load_vehicle("glover_body").replace(y_cg=0.001, aero__Cm0=0.001)
    >>> condition = symrv.FlightCondition(velocity=6583.7, density=0.0184, roll_rate=18.85)
    >>> round(equilibrium_roll_rate(body, condition), 4)
    53.9749
    """
    par = amplification_parameters(vehicle, condition)
    if not math.isfinite(par.cot_psi0):
        raise ValueError("ṗ_0 = 0: the only roll equilibrium is p = 0 (seed 000 Eq. 18)")
    X_e = equilibrium_B_over_E(par.D, par.cot_psi0, par.sign, exact=exact)
    if X_e < 0:
        raise ValueError(f"(B/E)_e = {X_e} < 0: Eq. 17 is outside its small-D·cot ψ0 range")
    p_res = resonance_roll_rate(vehicle, condition)
    return p_res * math.sqrt(X_e)
