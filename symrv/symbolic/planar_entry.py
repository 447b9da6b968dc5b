r"""Planar point-mass re-entry with an attitude law per motion type (seed 003 §VI.D).

Brunk (1963) §VI.D compares three ways a large booster can re-enter (Figs. 33-35):
tail first, tumbling, and autorotating in a flap spin.  The trajectory is that of a
point mass over a flat Earth in the vertical plane; the motion type only sets the
angle of attack α:

* ``"tail_first"`` -- α ≡ π (the stable trim of the basic c.g.);
* ``"tumbling"`` -- pitch dynamics ``I θ̈ = q′Sd (C_Mπ/2 sin α + C_Mq q d/2V)`` of the
  body attitude θ (``α = θ − γ``), no yaw;
* ``"autorotative"`` -- ``α = π/2 + θ_ss`` of the steady flap spin at the local density
  and speed: the root of smaller magnitude of the flap relation (Eq. 4,
  :func:`symrv.symbolic.fixed_plane.steady_state_flap`), a quadratic ``A s² + B s + C``
  in ``s = sin θ_ss`` whose roots have the product ``C/A = −1``, so that exactly one lies
  in ``[−1, 1]``.

Drag and lift: ``C_D = C_N(π/2) sin²α + C_A(π) cos²α`` and
``C_L = (C_N(π/2) − C_A(π)) sin α cos α`` (the ``sin α`` normal force with an axial force
``C_A(π) cos α``).  State ``(h, V, γ)`` (altitude, speed, flight-path angle, negative
down), with ``(θ, q)`` for the tumbling body::

    ḣ = V sin γ,   V̇ = −q′S C_D/m − g sin γ,   γ̇ = q′S C_L/(mV) − g cos γ/V.

The density ``ρ`` is a symbol: the numerical side sets it from the altitude.
"""

from __future__ import annotations

__all__ = [
    "ENTRY_KINDS",
    "ENTRY_PARAMETERS",
    "PlanarEntryEquations",
    "flap_spin_attitude",
    "planar_entry_equations",
]

from dataclasses import dataclass

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.fixed_plane import FP, steady_state_flap
from symrv.symbolic.symbols import SYM, compiled_parameter_symbols

#: Motion types of the re-entry comparison (seed 003 §VI.D).
ENTRY_KINDS = ("tail_first", "tumbling", "autorotative")

#: Parameter order of :attr:`PlanarEntryEquations.parameters`: mass, reference area and
#: length, transverse and axial inertia, gravity, ``C_N(π/2)``, ``C_A(π)``, the pitching
#: moment at 90° and pitch damping (of the tumbling body, or of the spin), and the spin's
#: ``C_nr``, ``C_Mpr``, ``C_Mzo``.
ENTRY_PARAMETERS = (
    "m",
    "S",
    "d",
    "It",
    "Ix",
    "g",
    "CN_pi2",
    "CA_pi",
    "CM_pi2",
    "CMq",
    "Cnr",
    "CMpr",
    "CMzo",
)


@dataclass(frozen=True)
class PlanarEntryEquations:
    """Planar point-mass re-entry equations of one motion type (seed 003 §VI.D).

    Attributes
    ----------
    kind : str
        One of :data:`ENTRY_KINDS`.
    state : tuple of sympy.Symbol
        ``(h, V, gamma)``, and ``(theta, q)`` for ``"tumbling"``.
    rhs : sympy.Matrix
        Time derivatives of the state.
    alpha : sympy.Expr
        Angle of attack.
    parameters : tuple of sympy.Symbol
        In the order :data:`ENTRY_PARAMETERS`
        (:func:`symrv.symbolic.symbols.compiled_parameter_symbols`).
    density : sympy.Symbol
        The air density ``rho`` (set from the altitude by the caller).
    """

    kind: str
    state: tuple[sp.Symbol, ...]
    rhs: sp.Matrix
    alpha: sp.Expr
    parameters: tuple[sp.Symbol, ...]
    density: sp.Symbol


@derived("the flap-spin attitude (seed 003)")
def flap_spin_attitude() -> sp.Expr:
    """``sin θ_ss`` of the steady flap spin, the root of Eq. 4 in ``[−1, 1]`` (seed 003).

    The flap relation (``c² = 1 − s²``) is ``A s² + B s + C = 0`` with ``C = −A``; its
    root of smaller magnitude, written without cancellation, is
    ``−2C / (B + sign(B) √(B² − 4AC))`` (``−C/B`` when ``A = 0``).

    Returns
    -------
    sympy.Expr
        ``sin θ_ss`` in the symbols of :data:`symrv.symbolic.fixed_plane.FP`
        (``K``, ``L``, ``I``, ``Ix``, ``C_Mπ/2``, ``C_nr``, ``C_Mpr``, ``C_Mzo``).

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.fixed_plane import FP
    >>> from symrv.symbolic.planar_entry import flap_spin_attitude
    >>> sp.simplify(flap_spin_attitude().subs(FP.CM, 0))
    0
    """
    s = FP.s
    relation = sp.expand(steady_state_flap("magnus").relation.subs(FP.c**2, 1 - s**2))
    poly = sp.Poly(relation, s)
    if poly.degree() != 2:
        raise ValueError(f"the flap relation is not quadratic in sin θ: {relation}")
    A, B, C = poly.all_coeffs()
    if sp.simplify(A + C) != 0:
        raise ValueError("the flap relation's roots do not have the product −1")
    return -2 * C / (B + sp.sign(B) * sp.sqrt(B**2 - 4 * A * C))


@derived("the planar re-entry equations (seed 003)")
def planar_entry_equations(kind: str) -> PlanarEntryEquations:
    """Planar point-mass re-entry equations with the attitude law of ``kind`` (seed 003 §VI.D).

    Parameters
    ----------
    kind : str
        ``"tail_first"``, ``"tumbling"`` or ``"autorotative"`` (module docstring).

    Returns
    -------
    PlanarEntryEquations
        State, right-hand side, angle of attack and parameters.

    Examples
    --------
    >>> from symrv.symbolic.planar_entry import planar_entry_equations
    >>> eq = planar_entry_equations("tumbling")
    >>> [str(x) for x in eq.state]
    ['h', 'V', 'gamma', 'theta', 'q']
    """
    if kind not in ENTRY_KINDS:
        raise ValueError(f"planar_entry_equations.kind = {kind!r}: expected one of {ENTRY_KINDS}")
    par = {n: compiled_parameter_symbols()[n] for n in ENTRY_PARAMETERS}
    h, gamma, V, rho = SYM.h, SYM.gamma, SYM.V, SYM.rho
    m, S, d, I, g = (par[n] for n in ("m", "S", "d", "It", "g"))  # noqa: E741
    state: tuple[sp.Symbol, ...] = (h, V, gamma)
    extra: list[sp.Expr] = []
    if kind == "tail_first":
        alpha: sp.Expr = sp.pi
    elif kind == "tumbling":
        theta, q = SYM.theta, SYM.q  # pitch attitude and body pitch rate
        state = (*state, theta, q)
        alpha = theta - gamma
    else:
        spin = {  # FP.CM … FP.CMzo are these parameters already
            FP.K: rho * V**2 * S * d / (2 * I),
            FP.L: d / (2 * V),
            FP.It: I,
            FP.Ix: par["Ix"],
            FP.CM: par["CM_pi2"],
            FP.Cnr: par["Cnr"],
            FP.CMpr: par["CMpr"],
            FP.CMzo: par["CMzo"],
        }
        alpha = sp.pi / 2 + sp.asin(flap_spin_attitude().xreplace(spin))
    qbar = rho * V**2 / 2
    CD = par["CN_pi2"] * sp.sin(alpha) ** 2 + par["CA_pi"] * sp.cos(alpha) ** 2
    CL = (par["CN_pi2"] - par["CA_pi"]) * sp.sin(alpha) * sp.cos(alpha)
    if kind == "tumbling":
        moment = qbar * S * d * (par["CM_pi2"] * sp.sin(alpha) + par["CMq"] * q * d / (2 * V))
        extra = [q, moment / I]
    rhs = sp.Matrix(
        [
            V * sp.sin(gamma),
            -qbar * S * CD / m - g * sp.sin(gamma),
            qbar * S * CL / (m * V) - g * sp.cos(gamma) / V,
            *extra,
        ]
    )
    return PlanarEntryEquations(
        kind=kind,
        state=state,
        rhs=rhs,
        alpha=alpha,
        parameters=tuple(par[n] for n in ENTRY_PARAMETERS),
        density=rho,
    )
