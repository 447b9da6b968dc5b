"""The SymPy expressions a map compiles: the criteria, derived elsewhere in symrv.

Vehicle criteria come from the characteristic quartic
(:func:`symrv.symbolic.pitch_yaw.characteristic_quartic`, its Routh array
:func:`symrv.stability.routh_array`), the quasi-steady roll acceleration
(:func:`symrv.symbolic.roll.quasi_steady_pdot`) and the roll-rate-ratio equation
(:func:`symrv.symbolic.lockin.roll_ratio_equation`); ratio criteria from the closed forms
of :mod:`symrv.symbolic.modes`, :mod:`symrv.symbolic.trim`, :mod:`symrv.symbolic.ball_race`
and :mod:`symrv.symbolic.roll`. Each is derived once (:func:`symrv.cache.derived`).
"""

from __future__ import annotations

__all__ = ["criterion_expressions", "parameters"]

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv import symbolic
from symrv._lazy import lazy_import
from symrv.cache import derived
from symrv.maps.axes import (
    Parameter,
    _extra_vehicle_parameters,
    _parameter,
    _ratio,
    _vehicle_parameters,
)
from symrv.maps.catalogue import _CRITERIA, Criterion, _criterion

if TYPE_CHECKING:
    import sympy as sp

    from symrv import stability
else:
    sp = lazy_import("sympy")
    stability = lazy_import("symrv.stability")


@dataclass(frozen=True)
class _Built:
    """A criterion's compiled ingredients."""

    outputs: dict[str, Any]  # name → SymPy expression ("value" or the quartic c, f, k, l)
    parameters: dict[str, Parameter]
    resonances: dict[str, Any]  # label → expression that equals 1 on the resonance
    post: Callable[[Mapping[str, np.ndarray]], np.ndarray] | None = None


def _vehicle_substitutions() -> dict[Any, Any]:
    s = symbolic.symbols.SYM
    return {s.qbar: s.rho * s.V**2 / 2}


def _vehicle_resonances() -> dict[str, Any]:
    cp = symbolic.modes.critical_parameters()
    sub = _vehicle_substitutions()
    return {
        "λ_p = 1": sp.Abs(cp["lambda_p"].xreplace(sub)),
        "Gλ_p = 1": sp.Abs(cp["lambda_y"].xreplace(sub)),
    }


@derived("the Routh elements of the quartic")
def _routh_elements() -> dict[str, Any]:
    s = symbolic.symbols.SYM
    sub = _vehicle_substitutions()
    quartic = {}
    for name, expr in symbolic.pitch_yaw.characteristic_quartic(True).items():
        # a polynomial in ρ and p with factored coefficients of the other inputs: on a map
        # over (ρ or h, p) the coefficients are computed once per call (scalar inputs)
        poly = sp.Poly(sp.expand(expr.xreplace(sub)), s.rho, s.p)
        quartic[name] = sum(sp.factor(a) * s.rho**i * s.p**j for (i, j), a in poly.terms())
    c, f, k, ell = sp.symbols("c f k l")
    first = stability.routh_array([1, c, f, k, ell]).first_column
    coeffs = {c: quartic["c"], f: quartic["f"], k: quartic["k"], ell: quartic["l"]}
    out = {
        n: sp.sympify(e).xreplace(coeffs)
        for n, e in zip(("c", "theta1", "psi1", "static"), first[1:], strict=True)
    }
    out["hurwitz"] = (c * f * k - k**2 - c**2 * ell).xreplace(coeffs)
    out.update({f"coeff_{n}": quartic[n] for n in "cfkl"})
    return out


def _max_real_part(values: Mapping[str, np.ndarray]) -> np.ndarray:
    """Largest real part of the roots of ``m⁴ + cm³ + fm² + km + ℓ`` (companion eigenvalues)."""
    c, f, k, ell = (np.asarray(values[f"coeff_{n}"], dtype=float) for n in "cfkl")
    shape = np.broadcast_shapes(c.shape, f.shape, k.shape, ell.shape)
    comp = np.zeros((*shape, 4, 4))
    comp[..., 0, 0], comp[..., 0, 1], comp[..., 0, 2], comp[..., 0, 3] = -c, -f, -k, -ell
    comp[..., 1, 0] = comp[..., 2, 1] = comp[..., 3, 2] = 1.0
    ok = np.all(np.isfinite(comp), axis=(-2, -1))
    out = np.full(shape, np.nan)
    if np.any(ok):
        out[ok] = np.linalg.eigvals(comp[ok]).real.max(axis=-1)
    return out


def _build_vehicle(name: str) -> _Built:
    s = symbolic.symbols.SYM
    params = _vehicle_parameters()
    if name == "max_real_eig":
        r = _routh_elements()
        outputs = {f"coeff_{n}": r[f"coeff_{n}"] for n in "cfkl"}
        return _Built(outputs, params, _vehicle_resonances(), _max_real_part)
    if name == "lock_in":
        symmetric = {s.It: s.Iy, s.CN_alpha: -s.CZ_alpha}
        p_cr = symbolic.trim.ratio_definitions()["p_cr"]
        expr = (
            symbolic.lockin.roll_ratio_equation(True)
            .xreplace({symbolic.symbols.roll_ratio_symbols()["lam"]: s.p / p_cr})
            .xreplace(symmetric)
            .xreplace(_vehicle_substitutions())
        )
        return _Built(
            {"value": expr}, {**params, **_extra_vehicle_parameters(name)}, _vehicle_resonances()
        )
    if name == "roll_torque":
        symmetric = {s.It: s.Iy, s.CN_alpha: -s.CZ_alpha}
        expr = (
            symbolic.roll.quasi_steady_pdot().xreplace(symmetric).xreplace(_vehicle_substitutions())
        )
        return _Built({"value": expr}, params, _vehicle_resonances())
    return _Built({"value": _routh_elements()[name]}, params, _vehicle_resonances())


def _build_ratio(name: str) -> _Built:
    if name == "static_ratio":
        b = symbolic.modes.static_boundary()
        params = {
            "lambda_p": _ratio("lambda_p", "λ_p = p/p_crp", (0.6, 1.4), 1.0),
            "G": _ratio("G", "G = p_crp/p_cry", (0.6, 1.6), 1.15),
            "mu_p": _ratio("mu_p", "μ_p", (0.0, 0.5), math.sqrt(0.02)),
            "mu_y": _ratio("mu_y", "μ_y", (0.0, 0.5), math.sqrt(0.02)),
        }
        res = {"λ_p = 1": b["lambda_p"], "Gλ_p = 1": b["G"] * b["lambda_p"]}
        return _Built({"value": b["ell_over_factor"]}, params, res)
    if name == "trim_magnification":
        r = symbolic.symbols.ratio_symbols()
        re, im = symbolic.trim.ratio_form().as_real_imag()
        mag = sp.sqrt(re**2 + im**2) / sp.sqrt(r["alpha_TR"] ** 2 + r["beta_TR"] ** 2)
        params = {
            "lam": _ratio("lam", "λ = p/p_cr", (0.0, 2.0), 1.0),
            "mu": _ratio("mu", "μ", (0.0, 1.0), 0.1),
            "alpha_TR": _ratio("alpha_TR", "α_TR, rad", (-0.01, 0.01), 1e-3),
            "beta_TR": _ratio("beta_TR", "β_TR, rad", (-0.01, 0.01), 0.0),
            "delta_alpha": _ratio("delta_alpha", "δ_α, rad", (-0.01, 0.01), 0.0),
            "delta_beta": _ratio("delta_beta", "δ_β, rad", (-0.01, 0.01), 0.0),
        }
        return _Built({"value": mag}, params, {"λ = 1": r["lam"]})
    if name == "ball_N2":
        y = symbolic.symbols.structure_symbols()
        params = {
            "lam": _ratio("lam", "λ = p/p_cr", (0.0, 3.0), 1.0),
            "mu": _ratio("mu", "μ", (0.0, 1.0), 0.1),
            "beta_TR": _ratio("beta_TR", "β_TR, rad", (-0.05, 0.05), 0.0),
            "alpha_TR": _ratio("alpha_TR", "α_TR, rad", (-0.05, 0.05), 0.01),
            "h_a": _ratio("h_a", "h_a", (-0.05, 0.05), 0.0),
            "h_b": _ratio("h_b", "h_b", (-0.05, 0.05), 0.02),
        }
        return _Built(
            {"value": symbolic.ball_race.real_N_polynomial()}, params, {"λ = 1": y["lam"]}
        )
    if name == "roll_amplification":
        a = symbolic.roll.amplification_symbolic()
        params = {
            "B_over_E": _ratio("B_over_E", "B/E = λ²", (0.0, 3.0), 1.0),
            "D": _ratio("D", "D (damping ratio)", (0.01, 1.0), 0.1),
            "cot_psi0": _ratio("cot_psi0", "cot ψ_0", (-5.0, 5.0), 0.5),
            "sign": _ratio("sign", "sign(p)", (-1.0, 1.0), 1.0),
        }
        return _Built({"value": a.G}, params, {"B/E = 1": a.B_over_E})
    raise AssertionError(name)


@derived("the map criterion")
def _built(name: str) -> _Built:
    c = _CRITERIA[name]
    return _build_vehicle(name) if c.space == "vehicle" else _build_ratio(name)


def _parameter_table(criterion: Criterion) -> dict[str, Parameter]:
    if criterion.space == "vehicle":
        return {**_vehicle_parameters(), **_extra_vehicle_parameters(criterion.name)}
    return _built(criterion.name).parameters


def _criterion_axes(criterion: str, x: str, y: str) -> tuple[Criterion, Parameter, Parameter]:
    """The criterion named ``criterion`` and its parameters named ``x`` and ``y``."""
    crit = _criterion(criterion)
    table = _parameter_table(crit)
    return crit, _parameter(x, table, crit), _parameter(y, table, crit)


def parameters(criterion: str = "static") -> dict[str, str]:
    """Valid parameter names of a criterion and their units (docs/api.md units).

    Parameters
    ----------
    criterion : str, optional
        Criterion name (:func:`criteria`).

    Returns
    -------
    dict of str to str
        Canonical parameter name → SI unit (``""`` for ratios).

    Examples
    --------
    >>> from symrv import maps
    >>> maps.parameters("static")["altitude"]
    'm'
    >>> list(maps.parameters("static_ratio"))
    ['lambda_p', 'G', 'mu_p', 'mu_y']
    """
    return {n: p.unit for n, p in _parameter_table(_criterion(criterion)).items()}


def criterion_expressions(criterion: str) -> dict[str, sp.Expr]:
    """The SymPy expressions a map of ``criterion`` compiles (seed 004 Eq. 39 …).

    Parameters
    ----------
    criterion : str
        Criterion name (:func:`criteria`).

    Returns
    -------
    dict of str to sympy.Expr
        ``"value"`` (or the quartic coefficients ``coeff_c`` … ``coeff_l`` for
        ``max_real_eig``) and the resonance fields ``"resonance <label>"``;
        the free symbols are named as the inputs (``rho``, ``V``, ``p``,
        vehicle fields, or the ratio parameters).
    """
    built = _built(_criterion(criterion).name)
    out = dict(built.outputs)
    out.update({f"resonance {k}": e for k, e in built.resonances.items()})
    return out
