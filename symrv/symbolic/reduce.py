"""Reductions of the rigid-body model to the papers' angular-motion equations.

Every reduced equation is derived here from the same rigid body
(:mod:`symrv.symbolic.rigid_body`) and aerodynamics
(:mod:`symrv.symbolic.aero`); nothing is typed in.  The steps are visible
and each is a function:

1. **Kinematics** (:func:`kinematic_rates`).  Write the body velocity as
   ``V (sqrt(1 − α² − β²), β, α)`` so that ``α = w/V`` and ``β = v/V``
   exactly.  The Y and Z force equations are then solved *exactly* for the
   rates ``r`` and ``q`` in terms of ``α, β, α̇, β̇``.  The speed changes by
   the drag deceleration ``V̇ = v̂·F/m`` (tag ``eps``; switch ``drag``): this
   is where the ``C_A`` terms of seeds 001 and 004 come from.  The lateral
   forces divided by ``mV`` carry the tag ``eps``.
2. **Frozen coefficients.**  ``V`` and ``ρ`` are held constant when the
   rates are differentiated (the quasi-steady assumption of seeds 001, 002,
   004); ``ṗ`` is kept as a symbol with tag ``eps`` and ``p̈`` is dropped
   (second order in the slow variation).
3. **Euler's equations** with the full inertia tensor
   (:func:`symrv.symbolic.rigid_body.euler_residual`) after substituting the
   rates: the pitch and yaw rows become second-order equations in ``α`` and
   ``β``.
4. **Linearisation** in the amplitude tag ``amp``
   (:func:`symrv.symbolic.linearise.taylor_coefficients`): the zeroth order
   is the forcing, the first order the homogeneous part.
5. **Truncation** (:func:`truncate`) in the tags ``eps`` (aerodynamic rate
   terms), ``eta`` (asymmetries) and ``sigma`` (``J_YZ``), with a rule
   stated per paper, and every tag set to one.

The untruncated result of steps 1–4 is the exact small-amplitude
linearisation of the full model at frozen ``V``, ``ρ`` and ``p``; tests
check it against the CasADi Jacobian of :mod:`symrv.symbolic.six_dof`.
"""

from __future__ import annotations

__all__ = [
    "ComplexAngleEquation",
    "KinematicRates",
    "PitchYawEquations",
    "RollEquation",
    "complex_aoa_equation",
    "geometric_axis_equation",
    "geometric_axis_roll_equation",
    "kinematic_rates",
    "kinematic_relations",
    "linearised_pitch_yaw",
    "pitch_yaw_equations",
    "principal_axis_equation",
    "roll_equation",
    "truncate",
]

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import sympy as sp

from symrv.cache import derived
from symrv.symbolic.aero import aero_loads, symmetric_substitutions
from symrv.symbolic.linearise import taylor_coefficients
from symrv.symbolic.rigid_body import euler_residual, inertia_tensor
from symrv.symbolic.symbols import SYM

t = sp.Symbol("t", real=True)
TAGS = (SYM.eps, SYM.eta, SYM.sigma)
KeepRule = Callable[[Mapping[sp.Symbol, int]], bool]


# ---------------------------------------------------------------------------
# Truncation
# ---------------------------------------------------------------------------
def truncate(
    expr: sp.Expr,
    keep: KeepRule,
    tags: tuple[sp.Symbol, ...] = TAGS,
    *,
    keep_tags: bool = False,
) -> sp.Expr:
    """Keep the terms of ``expr`` whose tag exponents satisfy ``keep``.

    This is the "neglect small terms" step of seeds 001 (assumptions a-d),
    002 (Eq. 2-20 ff.) and 004 (assumptions a-e) made explicit: ``expr`` is
    expanded as a polynomial in the bookkeeping tags, each monomial is kept
    or dropped by the rule, and the tags are then set to one.

    Parameters
    ----------
    expr : sympy.Expr
        Polynomial in the tags (any other dependence is allowed).
    keep : callable
        Receives ``{tag: exponent}`` for one monomial and returns whether
        to keep it, e.g. ``lambda e: e[eps] + e[sigma] <= 1 and e[eta] == 0``.
    tags : tuple of sympy.Symbol, optional
        The tags (default ``eps, eta, sigma``).
    keep_tags : bool, optional
        Leave the tags in the result (for a later, further truncation).

    Returns
    -------
    sympy.Expr
        The kept part, with every tag replaced by one unless ``keep_tags``.

    Examples
    --------
    >>> from symrv.symbolic.reduce import truncate
    >>> from symrv.symbolic.symbols import SYM
    >>> eps, eta = SYM.eps, SYM.eta
    >>> truncate(eps * SYM.alpha + eps**2 * SYM.beta + eta, lambda e: e[eps] <= 1 and e[eta] == 0)
    alpha
    """
    expanded = sp.expand(expr)
    if expanded == 0:
        return sp.Integer(0)
    poly = sp.Poly(expanded, *tags)
    kept = sp.Integer(0)
    for monom, coeff in poly.terms():
        if keep(dict(zip(tags, monom, strict=True))):
            tag_part = sp.Mul(*(g**k for g, k in zip(tags, monom, strict=True)))
            kept += coeff * tag_part if keep_tags else coeff
    return sp.expand(kept)


# ---------------------------------------------------------------------------
# Step 1: kinematics
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class KinematicRates:
    """Body rates in terms of the incidence angles (step 1).

    Attributes
    ----------
    q, r : sympy.Expr
        Pitch and yaw rates from the Z and Y force equations, exact in
        ``α(t), β(t)`` at frozen ``V``.
    Vdot : sympy.Expr
        Drag deceleration ``v̂·F/m`` (tagged ``eps``).
    alpha, beta, p : sympy.Function
        The time functions used.
    """

    q: sp.Expr
    r: sp.Expr
    Vdot: sp.Expr
    alpha: sp.Expr
    beta: sp.Expr
    p: sp.Expr


@derived("the kinematic rates q, r")
def kinematic_rates(drag: bool = True) -> KinematicRates:
    """Solve the lateral force equations for ``q`` and ``r`` (step 1).

    Seed 004 Sec. "Equations of motion": ``α̇ = q − pβ + (q'S/mU)(C_A +
    C_Zα)α`` and ``β̇ = −r + pα + (q'S/mU)(C_A + C_Yβ)β`` are the
    small-amplitude form of the result; thesis Eqs. 2-13..2-15 neglect the
    ``V̇`` terms (``drag=False``).

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration ``V̇`` in ``α̇, β̇`` (seeds 001, 004).

    Returns
    -------
    KinematicRates
        The rates as functions of ``α(t), β(t), p(t)``.
    """
    s = SYM
    alpha = sp.Function("alpha", real=True)(t)
    beta = sp.Function("beta", real=True)(t)
    p = sp.Function("p", real=True)(t)
    q, r = sp.symbols("q_, r_", real=True)
    n = sp.Matrix([sp.sqrt(1 - alpha**2 - beta**2), beta, alpha])  # unit velocity
    vel = s.V * n
    loads = aero_loads(alpha, beta, p, q, r, 0, 0, s.V)
    F = loads.force
    Vdot = (s.eps * (n.T * F)[0] / s.m) if drag else sp.Integer(0)
    vel_dot = s.V * n.diff(t) + Vdot * n
    omega = sp.Matrix([p, q, r])
    # Lateral forces over mV are the translational (lift) terms: tag eps.
    F_tr = sp.Matrix([F[0], s.eps * F[1], s.eps * F[2]])
    res = s.m * (vel_dot + omega.cross(vel)) - F_tr
    sol = sp.solve([res[1], res[2]], [q, r], dict=True)
    if len(sol) != 1:
        raise RuntimeError("the lateral force equations did not give one solution for q, r")
    return KinematicRates(q=sol[0][q], r=sol[0][r], Vdot=Vdot, alpha=alpha, beta=beta, p=p)


@derived("the linear kinematic relations")
def kinematic_relations(drag: bool = True) -> tuple[sp.Expr, sp.Expr]:
    """Linearised rates ``q(α, β, α̇, β̇)`` and ``r(...)`` with the paper's truncation.

    Seed 004 (the kinematics of Eqs. 1–2): ``α̇ = q − pβ + (q'S/mU)(C_A +
    C_Zα)α`` and ``β̇ = −r + pα + (q'S/mU)(C_A + C_Yβ)β``, solved for ``q`` and
    ``r``: step 1 linearised in amplitude, first order in the rate tag, no
    asymmetry.

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration.

    Returns
    -------
    tuple of sympy.Expr
        ``(q, r)`` in the glossary symbols, ``ρ`` written through ``q'``.

    Examples
    --------
    >>> from symrv.symbolic.reduce import kinematic_relations
    >>> q, r = kinematic_relations(drag=False)
    >>> q
    -CZ_alpha*S*alpha*qbar/(V*m) + alphadot + beta*p
    """
    kin = kinematic_rates(drag)
    out = []
    for rate in (kin.q, kin.r):
        _, lin = taylor_coefficients(_to_symbols(rate, kin), SYM.amp)
        out.append(_present(truncate(lin, _keep_first_order)))
    return out[0], out[1]


# ---------------------------------------------------------------------------
# Steps 2-4: Euler's equations, frozen coefficients, linearisation
# ---------------------------------------------------------------------------
def _state_symbols() -> dict[str, sp.Symbol]:
    s = SYM
    return {
        "alpha": s.alpha,
        "beta": s.beta,
        "alphadot": s.alphadot,
        "betadot": s.betadot,
        "alphaddot": s.alphaddot,
        "betaddot": s.betaddot,
    }


def _to_symbols(expr: sp.Expr, kin: KinematicRates) -> sp.Expr:
    """Replace ``α(t)``, its derivatives and ``p(t)`` by tagged symbols (step 2)."""
    s = SYM
    a = s.amp
    reps = [
        (kin.alpha.diff(t, 2), a * s.alphaddot),
        (kin.beta.diff(t, 2), a * s.betaddot),
        (kin.p.diff(t, 2), sp.Integer(0)),
        (kin.alpha.diff(t), a * s.alphadot),
        (kin.beta.diff(t), a * s.betadot),
        (kin.p.diff(t), s.eps * s.pdot),
        (kin.alpha, a * s.alpha),
        (kin.beta, a * s.beta),
        (kin.p, s.p),
    ]
    for old, new in reps:
        expr = expr.subs(old, new)
    return expr


@dataclass(frozen=True)
class _Linearised:
    """Pitch and yaw rows split into forcing and homogeneous parts."""

    pitch0: sp.Expr
    pitch1: sp.Expr
    yaw0: sp.Expr
    yaw1: sp.Expr


@derived("the linearised pitch and yaw equations")
def linearised_pitch_yaw(drag: bool = True) -> _Linearised:
    """Pitch and yaw rows of Euler's equations, linearised in amplitude.

    Steps 1–4 of the module docstring, before any truncation in the small
    tags: the exact small-amplitude equations at frozen ``V``, ``ρ`` behind
    seed 004 Eqs. 1–2.

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration (see :func:`kinematic_rates`).

    Returns
    -------
    _Linearised
        Rows normalised so that ``α̈`` (pitch) and ``β̈`` (yaw) have unit
        coefficient at zeroth order in the tags; parts of order zero
        (``pitch0``, ``yaw0``: the negative forcing) and one (``pitch1``,
        ``yaw1``) in amplitude.
    """
    s = SYM
    kin = kinematic_rates(drag)
    q, r, p = kin.q, kin.r, kin.p
    omega = sp.Matrix([p, q, r])
    omega_dot = omega.diff(t)  # V and rho are constant symbols: frozen coefficients
    loads = aero_loads(kin.alpha, kin.beta, p, q, r, kin.alpha.diff(t), kin.beta.diff(t), s.V)
    inertia = inertia_tensor(s.Ix, s.Iy, s.Iz, s.eta * s.Jxy, s.eta * s.Jxz, s.sigma * s.Jyz)
    res = euler_residual(inertia, omega, omega_dot, loads.moment)
    pitch = _to_symbols(res[1], kin)
    yaw = _to_symbols(res[2], kin)
    p0, p1 = taylor_coefficients(pitch, s.amp)  # step 4
    y0, y1 = taylor_coefficients(yaw, s.amp)
    zero_tags = dict.fromkeys(TAGS, 0)
    cp = p1.coeff(s.alphaddot).subs(zero_tags)
    cy = y1.coeff(s.betaddot).subs(zero_tags)
    return _Linearised(
        pitch0=sp.expand(p0 / cp),
        pitch1=sp.expand(p1 / cp),
        yaw0=sp.expand(y0 / cy),
        yaw1=sp.expand(y1 / cy),
    )


# ---------------------------------------------------------------------------
# Coupled pitch/yaw pair (seed 004 Eqs. 1-2)
# ---------------------------------------------------------------------------
_PAIR_NAMES = ("A", "B", "C", "D", "E", "F")


@dataclass(frozen=True)
class PitchYawEquations:
    """The coupled pitch/yaw pair of seed 004 Eqs. 1–2.

    ``α̈ + A_α α̇ + B_α α + C_α β̈ + D_α β̇ + E_α β = F_α`` and
    ``β̈ + A_β β̇ + B_β β + C_β α̈ + D_β α̇ + E_β α = F_β``.

    Attributes
    ----------
    coefficients : dict
        ``A_alpha`` … ``F_beta`` as SymPy expressions.
    remainder : dict
        Terms of the truncated rows not of the paper's form (e.g. a ``β``
        term in the ``α`` row beyond the six coefficients); empty when the
        reduction has exactly the paper's structure.
    rule : str
        The truncation rule, in words.
    """

    coefficients: dict[str, sp.Expr]
    remainder: dict[str, sp.Expr] = field(default_factory=dict)
    rule: str = ""

    def __getitem__(self, name: str) -> sp.Expr:
        return self.coefficients[name]

    def equations(self) -> tuple[sp.Eq, sp.Eq]:
        """Return the two equations as :class:`sympy.Eq` in the state symbols."""
        c = self.coefficients

        def lhs(own: str, other: str) -> sp.Expr:
            return _pair_row(sp.Integer(1), {k: c[f"{k}_{own}"] for k in "ABCDE"}, own, other)

        return sp.Eq(lhs("alpha", "beta"), c["F_alpha"]), sp.Eq(lhs("beta", "alpha"), c["F_beta"])


def _pair_row(lead: sp.Expr, coeffs: Mapping[str, sp.Expr], own: str, other: str) -> sp.Expr:
    """Left side of one row of the pair: ``lead·ẍ + A ẋ + B x + C ÿ + D ẏ + E y``.

    Parameters
    ----------
    lead : sympy.Expr
        Coefficient of the row's own second derivative (1 in the pair's form).
    coeffs : mapping
        ``A`` … ``E`` of the row (seed 004 Eqs. 1–2).
    own, other : str
        ``"alpha"`` or ``"beta"``: the row's angle ``x`` and the other ``y``.

    Returns
    -------
    sympy.Expr
        The sum, in the glossary's angle-state symbols.
    """
    s = SYM
    return (
        lead * s[own + "ddot"]
        + coeffs["A"] * s[own + "dot"]
        + coeffs["B"] * s[own]
        + coeffs["C"] * s[other + "ddot"]
        + coeffs["D"] * s[other + "dot"]
        + coeffs["E"] * s[other]
    )


def _split_pair(row1: sp.Expr, row0: sp.Expr, own: str, other: str) -> dict[str, sp.Expr]:
    s = SYM
    coeffs = {
        "A": row1.coeff(s[own + "dot"]),
        "B": row1.coeff(s[own]),
        "C": row1.coeff(s[other + "ddot"]),
        "D": row1.coeff(s[other + "dot"]),
        "E": row1.coeff(s[other]),
        "F": -row0,
    }
    lead = row1.coeff(s[own + "ddot"])
    rebuilt = _pair_row(lead, coeffs, own, other)
    if sp.expand(row1 - rebuilt) != 0:
        raise RuntimeError(f"the {own} row is not linear in the angle states")
    if sp.expand(lead - 1) != 0:
        raise RuntimeError(f"the {own} row's leading coefficient is {lead}, not 1")
    return coeffs


def _keep_first_order(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eps] + e[s.sigma] <= 1 and e[s.eta] == 0


def _keep_forcing_leading(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eta] == 1 and e[s.eps] + e[s.sigma] == 0


def _present(expr: sp.Expr) -> sp.Expr:
    """Write ``ρ`` through the dynamic pressure ``q' = ρV²/2`` and tidy up."""
    s = SYM
    return sp.expand(expr.subs(s.rho, 2 * s.qbar / s.V**2))


@derived("the truncated pitch/yaw coefficients")
def _pair_tagged(
    homogeneous: KeepRule, forcing: KeepRule, drag: bool, constant_roll_rate: bool
) -> dict[str, sp.Expr]:
    """Truncated pitch/yaw coefficients with the tags still attached."""
    s = SYM
    lin = linearised_pitch_yaw(drag)
    pdot = {s.pdot: 0} if constant_roll_rate else {}
    rows = {}
    for name, row1, row0 in (("alpha", lin.pitch1, lin.pitch0), ("beta", lin.yaw1, lin.yaw0)):
        h = truncate(row1.subs(pdot), homogeneous, keep_tags=True)
        f = truncate(row0.subs(pdot), forcing, keep_tags=True)
        other = "beta" if name == "alpha" else "alpha"
        rows[name] = _split_pair(h, f, name, other)
    return {
        f"{k}_{name}": _present(rows[name][k]) for name in ("alpha", "beta") for k in _PAIR_NAMES
    }


def _untag(expr: sp.Expr) -> sp.Expr:
    return sp.expand(expr.subs(dict.fromkeys(TAGS, 1)))


def pitch_yaw_equations(
    homogeneous: KeepRule | None = None,
    forcing: KeepRule | None = None,
    drag: bool = True,
    constant_roll_rate: bool = True,
) -> PitchYawEquations:
    """Derive the coupled pitch/yaw pair of seed 004 (Eqs. 1–2).

    The default truncation is the paper's: homogeneous part to first order
    in the aerodynamic rate terms and in ``J_YZ`` (so the damping ×
    translation product in ``B_α`` and the ``J_YZ`` × damping terms go);
    forcing to first order in the asymmetries and zeroth order in the rate
    terms (seed 004 assumption (a): asymmetry-induced forces negligible).

    Parameters
    ----------
    homogeneous, forcing : callable, optional
        Truncation rules for the first- and zeroth-order parts in amplitude
        (see :func:`truncate`).  ``lambda e: True`` keeps everything.
    drag : bool, optional
        Keep the drag deceleration in ``α̇, β̇``.
    constant_roll_rate : bool, optional
        Set ``ṗ = 0`` (seed 004 holds ``p`` constant).

    Returns
    -------
    PitchYawEquations
        ``A_alpha`` … ``F_beta`` in terms of the glossary symbols, with
        ``ρ`` written through ``q'``.

    Examples
    --------
    >>> from symrv.symbolic.reduce import pitch_yaw_equations
    >>> pair = pitch_yaw_equations()
    >>> pair["B_alpha"]
    -Cm_alpha*S*d*qbar/Iy + Ix*p**2/Iy - Iz*p**2/Iy
    """
    homogeneous = homogeneous or _keep_first_order
    forcing = forcing or _keep_forcing_leading
    tagged = _pair_tagged(homogeneous, forcing, drag, constant_roll_rate)
    return PitchYawEquations(
        coefficients={k: _untag(v) for k, v in tagged.items()},
        rule=_describe(homogeneous, forcing),
    )


def _describe(homogeneous: KeepRule, forcing: KeepRule) -> str:
    names = {
        _keep_first_order: "first order in eps+sigma, no eta",
        _keep_forcing_leading: "first order in eta, zeroth in eps+sigma",
    }
    return (
        f"homogeneous: {names.get(homogeneous, homogeneous.__name__)}; "
        f"forcing: {names.get(forcing, forcing.__name__)}"
    )


# ---------------------------------------------------------------------------
# Complex angle of attack (seed 001 Eq. 1; thesis Eqs. 2-20, 2-23)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class ComplexAngleEquation:
    """``ξ̈ + Ā ξ̇ + B̄ ξ = C̄`` with ``ξ = β + iα`` (seed 001 Eq. 1).

    Attributes
    ----------
    A, B, C : sympy.Expr
        Complex coefficients (``I`` is the imaginary unit).
    conjugate_coupling : dict
        Coefficients of ``ξ̄̇`` and ``ξ̄`` (and ``ξ̄̈``); identically zero for
        an axisymmetric vehicle, non-zero for unsymmetrical derivatives or
        ``I_Y ≠ I_Z`` (seed 004's four-vector motion).
    """

    A: sp.Expr
    B: sp.Expr
    C: sp.Expr
    conjugate_coupling: dict[str, sp.Expr]

    def equation(self) -> sp.Eq:
        """Return the equation as a :class:`sympy.Eq` in ``ξ, ξ̇, ξ̈``."""
        s = SYM
        return sp.Eq(s.xiddot + self.A * s.xidot + self.B * s.xi, self.C)


def _complex_combination(coefficients: Mapping[str, sp.Expr]) -> ComplexAngleEquation:
    """Form (β row) + i (α row) and write it in ``ξ`` and ``ξ̄`` (exact)."""
    s = SYM
    a_eq, b_eq = PitchYawEquations(coefficients=dict(coefficients)).equations()
    resid = (b_eq.lhs - b_eq.rhs) + sp.I * (a_eq.lhs - a_eq.rhs)
    xi, xb = s.xi, s.xibar
    reps = {}
    for k, (z, zb) in enumerate(((xi, xb), (s.xidot, s.xibardot), (s.xiddot, s.xibarddot))):
        suffix = ("", "dot", "ddot")[k]
        reps[s["beta" + suffix]] = (z + zb) / 2
        reps[s["alpha" + suffix]] = (z - zb) / (2 * sp.I)
    zres = sp.expand(resid.xreplace(reps))
    states = (s.xiddot, s.xidot, xi, s.xibarddot, s.xibardot, xb)
    coeff = {str(v): sp.expand(zres.coeff(v)) for v in states}
    lead = coeff["xiddot"]
    if sp.expand(lead - 1) != 0:
        raise RuntimeError(f"complex equation leading coefficient is {lead}")
    forcing = -zres.subs(dict.fromkeys(states, 0))
    return ComplexAngleEquation(
        A=sp.expand(coeff["xidot"]),
        B=sp.expand(coeff["xi"]),
        C=sp.expand(forcing),
        conjugate_coupling={
            "xibarddot": coeff["xibarddot"],
            "xibardot": coeff["xibardot"],
            "xibar": coeff["xibar"],
        },
    )


def symmetric_vehicle_substitutions() -> dict[sp.Symbol, sp.Expr]:
    """Axisymmetric aerodynamics and equal lateral inertias, ``J_YZ = 0``.

    Seed 001 assumptions (b), (c): ``I = I_Y = I_Z``.

    Returns
    -------
    dict
        Symbol → replacement.
    """
    s = SYM
    subs = dict(symmetric_substitutions())
    subs.update({s.Iy: s.It, s.Iz: s.It, s.Jyz: 0})
    return subs


def _symmetric_tagged(
    homogeneous: KeepRule,
    forcing: KeepRule,
    drag: bool,
    constant_roll_rate: bool,
    extra: Mapping[sp.Symbol, sp.Expr] | None = None,
) -> ComplexAngleEquation:
    """Complex equation of the symmetric vehicle, tags still attached."""
    tagged = _pair_tagged(homogeneous, forcing, drag, constant_roll_rate)
    sym = symmetric_vehicle_substitutions()
    extra = dict(extra or {})
    eq = _complex_combination(
        {k: sp.expand(v.xreplace(sym).xreplace(extra)) for k, v in tagged.items()}
    )
    for name, c in eq.conjugate_coupling.items():
        if c != 0:
            raise RuntimeError(f"symmetric vehicle has conjugate coupling {name}: {c}")
    return eq


def _untag_complex(eq: ComplexAngleEquation) -> ComplexAngleEquation:
    return ComplexAngleEquation(
        A=_untag(eq.A), B=_untag(eq.B), C=_untag(eq.C), conjugate_coupling={}
    )


@derived("the complex angle-of-attack equation (seed 001 Eq. 1)")
def complex_aoa_equation(drag: bool = True) -> ComplexAngleEquation:
    """Derive seed 001 Eq. 1, ``ξ̈ + Ā ξ̇ + B̄ ξ = C̄``, in geometric body axes.

    The seed-004 pair in the symmetric limit
    (:func:`symmetric_vehicle_substitutions`) combined as (β row) + i (α
    row); the products of inertia ``J_XY``, ``J_XZ`` enter the forcing
    (principal-axis inclination).  Same truncation as
    :func:`pitch_yaw_equations`.

    Parameters
    ----------
    drag : bool, optional
        Keep the drag deceleration (seed 001 does).

    Returns
    -------
    ComplexAngleEquation
        ``Ā``, ``B̄``, ``C̄``; the conjugate coupling vanishes identically.

    Examples
    --------
    >>> from symrv.symbolic.reduce import complex_aoa_equation
    >>> from symrv.symbolic.symbols import SYM
    >>> complex_aoa_equation().A.coeff(SYM.CA)
    -S*qbar/(V*m)
    """
    eq = _symmetric_tagged(_keep_first_order, _keep_forcing_leading, drag, True)
    return _untag_complex(eq)


def _keep_thesis_homogeneous(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eps] <= 2 and e[s.eta] == 0 and e[s.sigma] == 0


def _keep_thesis_forcing(e: Mapping[sp.Symbol, int]) -> bool:
    s = SYM
    return e[s.eta] == 1 and e[s.eps] <= 2 and e[s.sigma] == 0


def _principal_tagged() -> ComplexAngleEquation:
    s = SYM
    return _symmetric_tagged(
        _keep_thesis_homogeneous,
        _keep_thesis_forcing,
        False,
        False,
        extra={s.Jxy: 0, s.Jxz: 0, s.Cm_alphadot: 0},
    )


@derived("the principal-axis equation (thesis Eq. 2-20)")
def principal_axis_equation() -> ComplexAngleEquation:
    """Derive the thesis's principal-axis equation (2-20), ``E_P``, ``F_P``, ``G_P``.

    Principal axes (``J_XY = J_XZ = J_YZ = 0``), axisymmetric aerodynamics
    with the thesis's coefficient set (no ``C_mα̇``), no drag deceleration
    (thesis Eqs. 2-13..2-15 take ``α̇ ≈ ẇ/V``), the roll acceleration ``ṗ``
    kept, and terms to second order in the aerodynamic rate tag (the thesis
    keeps the damping × lift product ``C_Mθ̇ C_Nθ/M'`` in ``F_P`` and prints
    the ``O(1/(I'M'V))`` forcing term before deleting it).

    Returns
    -------
    ComplexAngleEquation
        ``A = E_P``, ``B = F_P``, ``C = G_P``.
    """
    return _untag_complex(_principal_tagged())


def principal_axis_angles() -> tuple[sp.Symbol, sp.Symbol]:
    """Return the symbols ``β_J``, ``α_J`` of thesis Eq. 2-22.

    ``α_J = J_XZ/(I − I_X)`` and ``β_J = J_XY/(I − I_X)`` (Vaughn): the
    rotation from the geometric to the principal axes.

    Returns
    -------
    tuple of sympy.Symbol
        ``(beta_J, alpha_J)``.
    """
    return sp.Symbol("beta_J", real=True), sp.Symbol("alpha_J", real=True)


@derived("the geometric-axis equation (thesis Eq. 2-23)")
def geometric_axis_equation() -> ComplexAngleEquation:
    """Derive the thesis's geometric-axis equation (2-23), ``E``, ``F``, ``G``.

    The thesis's transformation: with the principal-axis angle ``θ_P =
    θ − θ_J`` (``θ_J = β_J + iα_J``, Eq. 2-22) substituted into Eq. 2-20,
    ``E = E_P``, ``F = F_P`` and ``G = G_P + F_P θ_J``; the small terms are
    then deleted: first order in the rate tag in ``E`` and ``F``, and first
    order in the asymmetries and in the rate tag in ``G`` (which drops the
    ``O(1/(I'M'V))`` terms).  ``θ_J`` counts as an asymmetry.

    Returns
    -------
    ComplexAngleEquation
        ``A = E``, ``B = F``, ``C = G``, with ``θ_J`` through the symbols of
        :func:`principal_axis_angles`.

    Examples
    --------
    >>> from symrv.symbolic.reduce import geometric_axis_equation
    >>> from symrv.symbolic.symbols import SYM
    >>> geometric_axis_equation().A.coeff(SYM.CN_alpha)
    S*qbar/(V*m)
    """
    s = SYM
    P = _principal_tagged()
    beta_J, alpha_J = principal_axis_angles()
    theta_J = s.eta * (beta_J + sp.I * alpha_J)
    E = truncate(P.A, lambda e: e[s.eps] <= 1)
    F = truncate(P.B, lambda e: e[s.eps] <= 1)
    G = truncate(sp.expand(P.C + P.B * theta_J), lambda e: e[s.eta] == 1 and e[s.eps] <= 1)
    return ComplexAngleEquation(A=E, B=F, C=sp.expand(G), conjugate_coupling={})


# ---------------------------------------------------------------------------
# Roll equation (seed 001 Eq. 6; thesis Eqs. 2-21, 2-24)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class RollEquation:
    """Roll acceleration ``ṗ`` (seed 001 Eq. 6).

    Attributes
    ----------
    pdot_generic : sympy.Expr
        ``ṗ`` in terms of generic external moments ``M_X, M_Y, M_Z`` and the
        rates (the inertial roll torques of products of inertia).
    pdot : sympy.Expr
        The same with the model's external roll moment ``M_X`` substituted
        (``M_Y``, ``M_Z`` stay generic).
    M_X : sympy.Expr
        External roll moment of the model about the c.g.
    """

    pdot_generic: sp.Expr
    pdot: sp.Expr
    M_X: sp.Expr


@derived("the roll equation (seed 001 Eq. 6)")
def roll_equation() -> RollEquation:
    """Derive the roll equation with products of inertia (seed 001 Eq. 6).

    Solve Euler's equations with ``I_Y = I_Z = I``, ``J_YZ = 0`` and small
    ``J_XY``, ``J_XZ`` (first order in ``eta``) for ``ṗ``, keeping terms to
    first order in the transverse rates:
    ``ṗ = {M_X + [J_XY (M_Y − I_X p r) + J_XZ (M_Z + I_X p q)]/I}/I_X``.
    The external roll torque of the model is ``M_X = −y_cg F_z + z_cg F_y``
    plus ``C_lp``, ``C_l0`` (thesis Eq. 2-10).

    Returns
    -------
    RollEquation
        Generic and aerodynamic forms.

    Examples
    --------
    >>> from symrv.symbolic.reduce import roll_equation
    >>> roll_equation().pdot_generic
    M_X/Ix - Jxy*p*r/It + Jxz*p*q/It + Jxy*M_Y/(It*Ix) + Jxz*M_Z/(It*Ix)
    """
    s = SYM
    a = s.amp
    omega = sp.Matrix([s.p, a * s.q, a * s.r])
    inertia = inertia_tensor(s.Ix, s.It, s.It, s.eta * s.Jxy, s.eta * s.Jxz, 0)
    moment = sp.Matrix([s.M_X, s.M_Y, s.M_Z])
    wdot = inertia.inv() * (moment - omega.cross(inertia * omega))
    pdot = wdot[0]
    series = sp.series(pdot, s.eta, 0, 2).removeO()
    series = sp.expand(series)
    f0, f1 = taylor_coefficients(series, a, expand=False)
    lin = f0 + f1
    generic = sp.expand(lin.subs(s.eta, 1))

    loads = aero_loads(s.alpha, s.beta, s.p, s.q, s.r, 0, 0, s.V, tagged=False)
    M_X = _present(loads.moment[0])
    pdot_aero = sp.expand(generic.subs(s.M_X, M_X))
    return RollEquation(pdot_generic=generic, pdot=pdot_aero, M_X=M_X)


@derived("the geometric-axis roll equation (thesis Eq. 2-24)")
def geometric_axis_roll_equation() -> sp.Expr:
    """Derive the thesis's roll equation about the geometric axes (2-24), ``ṗ``.

    The thesis's transformation of the principal-axis roll equation (2-21):
    that equation is :func:`roll_equation` with ``J_XY = J_XZ = 0`` and
    axisymmetric aerodynamics, written in the principal-axis angles; with
    ``θ_P = θ − θ_J`` (``θ_J = β_J + iα_J``, Eq. 2-22) the angles are
    ``α_P = α − α_J`` and ``β_P = β − β_J``, while ``p``, the c.g. offsets
    and the trim forces stay as they are (the thesis: "the value of p in the
    two sets of equations is the same"; the lateral axes of both systems are
    "virtually identical" for small ``θ_J``).

    Returns
    -------
    sympy.Expr
        ``ṗ`` in the geometric-axis angles ``α``, ``β`` and the symbols
        ``β_J``, ``α_J`` of :func:`principal_axis_angles`.

    Examples
    --------
    >>> from symrv.symbolic.reduce import geometric_axis_roll_equation, principal_axis_angles
    >>> beta_J, alpha_J = principal_axis_angles()
    >>> geometric_axis_roll_equation().coeff(alpha_J)
    -CN_alpha*S*qbar*y_cg/Ix
    """
    s = SYM
    beta_J, alpha_J = principal_axis_angles()
    principal = roll_equation().pdot.xreplace({s.Jxy: 0, s.Jxz: 0})
    principal = principal.xreplace(symmetric_substitutions())
    shifted = principal.xreplace({s.alpha: s.alpha - alpha_J, s.beta: s.beta - beta_J})
    return sp.expand(shifted)
