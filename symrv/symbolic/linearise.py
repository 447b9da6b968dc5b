"""The one linearisation of symrv: equations of motion to a linear model about a point.

The equations of motion of the symbolic layer are linearised here, in one of
three forms (in the spirit of :class:`sympy.physics.mechanics.Linearizer`, which also
takes equations of motion, a state, inputs and an operating point and returns
Jacobians):

* **Jacobians** (:func:`linearise`).  Equations ``f(x, u)`` (explicit
  right-hand sides or residuals) about an operating point ``(x_0, u_0)``:
  ``f ≈ f_0 + A (x − x_0) + B (u − u_0)``.  Used for the fixed-plane
  equations at a steady spin (seed 003,
  :func:`symrv.symbolic.fixed_plane.linearised_matrix`) and for the two-body
  Newton–Euler residual, which is affine in the accelerations and constraint
  forces, so that its linear model is exact
  (:func:`symrv.symbolic.two_body.two_body_system`).
* **Taylor coefficients in a bookkeeping tag** (:func:`taylor_coefficients`,
  :func:`taylor_polynomial`).  When every state of ``f`` carries the
  amplitude tag ``a`` (``α → aα``, ``β → aβ``, …), the coefficient of ``a⁰``
  is ``f`` at the operating point and the coefficient of ``a¹`` is ``A δx``:
  the same linear model, written without naming the state.  This is the
  linearisation step of the reductions (:mod:`symrv.symbolic.reduce`,
  :mod:`symrv.symbolic.ball_reductions`), where the state (``α``, ``β`` and
  their derivatives, after the rates are eliminated) is scattered through
  the expressions.
* **Laplace form of a second-order residual** (:func:`laplace_matrix`).
  ``r(q, q̇, q̈)`` about a point: ``M(s) = ∂r/∂q + s ∂r/∂q̇ + s² ∂r/∂q̈``,
  whose determinant is the characteristic polynomial (the ball equilibrium of
  thesis 4-29/4-30,
  :func:`symrv.symbolic.ball_race.characteristic_polynomial`).

The numerical counterpart is :func:`symrv.numeric.models.angle_state_jacobian`,
the CasADi Jacobian of the compiled, unreduced equations: the independent
check of the symbolic linearisation (``tests/integration/test_linearisation.py``).
"""

from __future__ import annotations

__all__ = [
    "Linearisation",
    "laplace_matrix",
    "linearise",
    "taylor_coefficients",
    "taylor_polynomial",
]

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Linearisation:
    """Equations ``f(x, u)`` linearised about a point: ``f ≈ f_0 + A δx + B δu``.

    Attributes
    ----------
    state : tuple of sympy.Symbol
        ``x``, the order of the columns of ``A``.
    inputs : tuple of sympy.Symbol
        ``u``, the order of the columns of ``B`` (may be empty).
    point : dict
        The operating point, symbol → value (symbols not listed keep their
        names: the linear model is then general in them).
    f0 : sympy.Matrix
        ``f`` at the point (a column).
    A : sympy.Matrix
        ``∂f/∂x`` at the point.
    B : sympy.Matrix
        ``∂f/∂u`` at the point (no columns without inputs).
    """

    state: tuple[sp.Symbol, ...]
    inputs: tuple[sp.Symbol, ...]
    point: dict[sp.Symbol, sp.Expr]
    f0: sp.Matrix
    A: sp.Matrix
    B: sp.Matrix


def _at(matrix: sp.Matrix, point: Mapping[sp.Symbol, sp.Expr]) -> sp.Matrix:
    return matrix.subs(dict(point)) if point else matrix


def linearise(
    f: sp.Matrix | Sequence[sp.Expr],
    state: Sequence[sp.Symbol],
    inputs: Sequence[sp.Symbol] = (),
    point: Mapping[sp.Symbol, sp.Expr] | None = None,
) -> Linearisation:
    """Linearise equations of motion about an operating point (Jacobians).

    The steady-spin matrix of seed 003 §V.B and the two-body Newton–Euler
    system of thesis Eqs. 4-1..4-4 (App. A) are linearised here.

    Parameters
    ----------
    f : sympy.Matrix or sequence of sympy.Expr
        Right-hand sides ``ẋ = f(x, u)`` or residuals ``f(…) = 0``.
    state : sequence of sympy.Symbol
        The variables ``x`` to linearise in (for a residual: the unknowns).
    inputs : sequence of sympy.Symbol, optional
        Further variables ``u`` (controls, forcing), for ``B``.
    point : mapping, optional
        The operating point, symbol → value, substituted (with
        :meth:`sympy.Basic.subs`) after differentiation; default none, i.e.
        the Jacobians in general.

    Returns
    -------
    Linearisation
        ``f_0``, ``A = ∂f/∂x`` and ``B = ∂f/∂u`` at the point.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.linearise import linearise
    >>> x, v, u, k = sp.symbols("x v u k")
    >>> lin = linearise([v, -k * sp.sin(x) + u], (x, v), (u,), point={x: 0, v: 0, u: 0})
    >>> lin.A
    Matrix([
    [ 0, 1],
    [-k, 0]])
    >>> lin.B.T, lin.f0.T
    (Matrix([[0, 1]]), Matrix([[0, 0]]))
    """
    f = f if isinstance(f, sp.MatrixBase) else sp.Matrix(f)
    state = tuple(state)
    inputs = tuple(inputs)
    point = dict(point or {})
    A = _at(f.jacobian(sp.Matrix(state)), point)
    B = _at(f.jacobian(sp.Matrix(inputs)), point) if inputs else sp.zeros(f.rows, 0)
    return Linearisation(state=state, inputs=inputs, point=point, f0=_at(f, point), A=A, B=B)


def taylor_coefficients(
    expr: sp.Expr, tag: sp.Symbol, *, expand: bool = True
) -> tuple[sp.Expr, sp.Expr]:
    """Return the coefficients of ``tag⁰`` and ``tag¹`` of ``expr`` (first-order Taylor).

    With the amplitude tag on every state (``α → aα``, …) these are the
    value at the operating point and the linear part ``A δx`` of
    :func:`linearise` (the linearisation step of the reductions: seed 004
    Eqs. 1–2, thesis Eqs. 2-20, 4-16/4-17).

    Parameters
    ----------
    expr : sympy.Expr
        Expression in ``tag`` (differentiable at ``tag = 0``).
    tag : sympy.Symbol
        The bookkeeping parameter, e.g. ``SYM.amp``.
    expand : bool, optional
        Expand both coefficients (the reductions' form).

    Returns
    -------
    tuple of sympy.Expr
        ``(expr|_{tag=0}, ∂expr/∂tag|_{tag=0})``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.linearise import taylor_coefficients
    >>> a, al, V = sp.symbols("a alpha V")
    >>> taylor_coefficients(V * sp.sqrt(1 - (a * al) ** 2) + V * sp.sin(a * al), a)
    (V, V*alpha)
    """
    f0 = expr.subs(tag, 0)
    f1 = sp.diff(expr, tag).subs(tag, 0)
    if expand:
        return sp.expand(f0), sp.expand(f1)
    return f0, f1


def taylor_polynomial(expr: sp.Expr, tag: sp.Symbol) -> sp.Expr:
    """Return the first-order Taylor polynomial of ``expr`` in ``tag``, expanded.

    The ``τ`` tag of the ball's lateral inertia in thesis Eqs. 4-16/4-17.

    Parameters
    ----------
    expr : sympy.Expr
        Expression in ``tag``.
    tag : sympy.Symbol
        The small parameter (kept in the result).

    Returns
    -------
    sympy.Expr
        ``expr|_{tag=0} + tag ∂expr/∂tag|_{tag=0}``, expanded.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.linearise import taylor_polynomial
    >>> t, I, m = sp.symbols("tau I m")
    >>> taylor_polynomial(1 / (I + t * m), t)
    1/I - m*tau/I**2
    """
    f0, f1 = taylor_coefficients(expr, tag, expand=False)
    return sp.expand(f0 + tag * f1)


def laplace_matrix(
    residual: sp.Matrix | Sequence[sp.Expr],
    derivatives: Sequence[Sequence[sp.Symbol]],
    s: sp.Symbol,
    point: Mapping[sp.Symbol, sp.Expr] | None = None,
) -> sp.Matrix:
    """Linearise a residual ``r(q, q̇, q̈, …) = 0`` about a point in Laplace form.

    ``M(s) = Σ_k s^k ∂r/∂q^(k)`` at the point: ``M(s) δq̂ = 0`` for the
    perturbation ``δq = δq̂ e^{st}``, and ``det M(s)`` is the characteristic
    polynomial (the stability of a ball or flap equilibrium, thesis
    4-29/4-30).

    Parameters
    ----------
    residual : sympy.Matrix or sequence of sympy.Expr
        The equations, one per coordinate.
    derivatives : sequence of sequences of sympy.Symbol
        ``derivatives[k]`` are the symbols of the ``k``-th time derivatives
        of the coordinates, in the same order (``[q, q̇, q̈]``).
    s : sympy.Symbol
        The Laplace variable.
    point : mapping, optional
        The operating point, substituted after differentiation.

    Returns
    -------
    sympy.Matrix
        ``M(s)``, square when there is one equation per coordinate.

    Examples
    --------
    >>> import sympy as sp
    >>> from symrv.symbolic.linearise import laplace_matrix
    >>> x, xd, xdd, c, k, s = sp.symbols("x xdot xddot c k s")
    >>> laplace_matrix([xdd + c * xd + k * sp.sin(x)], [[x], [xd], [xdd]], s, point={x: 0})
    Matrix([[c*s + k + s**2]])
    """
    levels = [linearise(residual, q, point=point).A for q in derivatives]
    M = levels[0]
    for k, A in enumerate(levels[1:], start=1):
        M = M + s**k * A
    return M
