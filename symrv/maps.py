"""Stability maps: criteria over two named parameters, with traced exact boundaries.

A *criterion* is a SymPy expression derived elsewhere in symrv, compiled once
(:class:`symrv.numeric.codegen.GridEvaluator`, generated C over NumPy
buffers) and evaluated over a grid of two parameters chosen by name; its
zero set (or level set) is then traced by pseudo-arclength continuation
(:mod:`symrv.numeric.continuation`) to a requested tolerance, instead of
being interpolated from the grid.

Criteria (:func:`criteria` lists them):

* vehicle criteria, functions of the vehicle's fields and the flight
  condition (altitude or density, velocity, roll rate): the Routh first
  column of the characteristic quartic ``m⁴ + cm³ + fm² + km + ℓ`` (seed 004
  Eqs. 7, 39, from :func:`symrv.linear.characteristic_quartic` and
  :func:`symrv.stability.routh_array`): ``c``, ``theta1``, ``psi1``
  (dynamic), ``static`` (``θ₂ = ℓ``), the Hurwitz determinant
  ``cfk − k² − c²ℓ``; ``max_real_eig``, the largest real part of the
  quartic's roots (the compiled coefficients, then the eigenvalues of the
  companion matrices, batched by :func:`numpy.linalg.eigvals`; the tracer
  takes its gradient by central differences); ``roll_torque``, the
  quasi-steady roll acceleration of seed 001 Eq. 6
  (:func:`symrv.roll.quasi_steady_pdot`, symmetric vehicle, ``I = I_Y``,
  ``C_Nα = −C_Zα``); ``lock_in``, the roll-rate-ratio rate ``λ̇`` of the thesis's
  Eq. 3-2 at ``λ = p/p_cr`` (:func:`symrv.lockin.roll_ratio_equation`, with
  ``ṗ_cr/p_cr`` the parameter ``pcr_rate``, default 0): lock-in lies on ``λ̇ = 0``;
* ratio criteria, in the dimensionless parameters of a seed: ``static_ratio``
  (seed 004 Eq. 40, ``ℓ`` over its positive factor in ``λ_p, G, μ_p, μ_y``,
  :func:`symrv.stability.modes.static_boundary`), ``trim_magnification``
  (``|ξ_T/ξ_TR|``, seed 001 Eqs. 3–4, :func:`symrv.trim.ratio_form`),
  ``ball_N2`` (the sign of ``N²``, thesis Ch. VI:
  :func:`symrv.variable_asymmetry.real_N_polynomial`; ball equilibria exist
  where ``N² ≥ 0``), ``roll_amplification`` (Glover's ``G``, seed 000
  Eq. 11, :func:`symrv.roll.amplification_symbolic`; the roll torque turns
  against the roll where ``G < 0``).

Physical parameters reach the criterion's inputs through a thin NumPy layer:
the altitude gives the density (:func:`symrv.atmosphere.density`), the
dynamic pressure is ``½ρV²`` inside the compiled expression. SI units
throughout (altitude m, roll rate rad/s, velocity m/s, density kg/m³).
Parameter names accept CLI spellings (``"roll-rate"`` for ``"roll_rate"``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING, Any

import numpy as np

from symrv.cache import derived
from symrv.model import ParameterError, Vehicle
from symrv.numeric.continuation import Curve, trace_zero_set

if TYPE_CHECKING:
    import sympy

__all__ = [
    "DEFAULT_CONDITION",
    "Criterion",
    "Parameter",
    "StabilityMap",
    "criteria",
    "criterion_expressions",
    "criterion_values",
    "parameters",
    "stability_map",
    "trace_boundary",
]

#: Flight condition used for the parameters not mapped or fixed: seed 004's
#: reference entry (21,600 ft/s, p_i = 18.85 rad/s) at 30 km.
DEFAULT_CONDITION = {"altitude": 30_000.0, "velocity": 21_600 * 0.3048, "roll_rate": 18.85}


@dataclass(frozen=True)
class Parameter:
    """A map axis or fixed input, by name (docs/api.md units).

    Attributes
    ----------
    name : str
        Canonical name (``"roll_rate"``, ``"Cm_alpha"``, ``"lambda_p"``).
    symbol : str
        Name of the criterion input it sets (``"p"``, ``"rho"``, ...).
    unit : str
        SI unit (``""`` for ratios).
    label : str
        Axis label.
    default_range : tuple of float or None
        Range used when none is given (``None``: a range must be given).
    default : float or None
        Value when neither mapped nor fixed (ratio parameters; vehicle
        fields come from the vehicle).
    """

    name: str
    symbol: str
    unit: str
    label: str
    default_range: tuple[float, float] | None = None
    default: float | None = None

    def to_input(self, value: Any, atmosphere: str) -> Any:
        """Map a parameter value to the criterion input (the density for an altitude).

        Parameters
        ----------
        value : float or numpy.ndarray
            Parameter value(s), SI.
        atmosphere : str
            Atmosphere model for ``"altitude"`` (:func:`symrv.atmosphere.density`).

        Returns
        -------
        float or numpy.ndarray
            Input value(s).
        """
        if self.name == "altitude":
            from symrv.atmosphere import density

            return density(np.asarray(value, dtype=float), atmosphere)
        return value

    def input_derivative(self, value: float, atmosphere: str) -> float:
        """Derivative of :meth:`to_input` (``dρ/dh`` by central differences; 1 otherwise).

        Parameters
        ----------
        value : float
            Parameter value, SI.
        atmosphere : str
            Atmosphere model.

        Returns
        -------
        float
            d input / d parameter.
        """
        if self.name == "altitude":
            from symrv.atmosphere import density

            dh = 0.5
            return float(
                (density(value + dh, atmosphere) - density(value - dh, atmosphere)) / (2 * dh)
            )
        return 1.0


@dataclass(frozen=True)
class Criterion:
    """A named stability criterion (seed 004 Eq. 39, seed 001 Eq. 3, thesis Ch. VI …).

    Attributes
    ----------
    name : str
        Canonical name.
    description : str
        What it is and where it comes from.
    unit : str
        Unit of its value.
    region : str
        Label of the shaded region.
    region_when : str
        ``"<"``: the region is ``value < level``; ``">"``: ``value > level``.
    level : float
        Default level of the boundary.
    space : str
        ``"vehicle"`` (vehicle fields and flight condition) or ``"ratio"``.
    """

    name: str
    description: str
    unit: str
    region: str
    region_when: str
    level: float
    space: str


_VEHICLE_FIELDS = {
    "mass": ("m", "kg"),
    "Ix": ("Ix", "kg·m²"),
    "Iy": ("Iy", "kg·m²"),
    "Iz": ("Iz", "kg·m²"),
    "Jxy": ("Jxy", "kg·m²"),
    "Jxz": ("Jxz", "kg·m²"),
    "Jyz": ("Jyz", "kg·m²"),
    "y_cg": ("y_cg", "m"),
    "z_cg": ("z_cg", "m"),
    "d": ("d", "m"),
    "S": ("S", "m²"),
}
_AERO_FIELDS = (
    "CA CY_beta CZ_alpha Cm_alpha Cn_beta Cm_q Cn_r Cm_alphadot Cn_betadot "
    "Cm_p_beta Cn_p_alpha Cl_p Cl0 Cm0 Cn0 CY0 CZ0"
).split()
_ALIASES = {
    "h": "altitude",
    "p": "roll_rate",
    "roll": "roll_rate",
    "v": "velocity",
    "speed": "velocity",
    "rho": "density",
    "m": "mass",
    "lambda": "lambda_p",
    "lam_p": "lambda_p",
}


@derived("the map parameters")
def _vehicle_parameters() -> dict[str, Parameter]:
    out = {
        "altitude": Parameter("altitude", "rho", "m", "altitude h, m", (0.0, 60_000.0)),
        "density": Parameter("density", "rho", "kg/m³", "density ρ, kg/m³", (1e-4, 1.2)),
        "velocity": Parameter("velocity", "V", "m/s", "velocity V, m/s", (1000.0, 7000.0)),
        "roll_rate": Parameter("roll_rate", "p", "rad/s", "roll rate p, rad/s", (0.0, 40.0)),
    }
    for name, (sym, unit) in _VEHICLE_FIELDS.items():
        out[name] = Parameter(name, sym, unit, f"{name}, {unit}")
    for name in _AERO_FIELDS:
        out[name] = Parameter(name, name, "", name)
    return out


def _ratio(name: str, label: str, rng: tuple[float, float], default: float) -> Parameter:
    return Parameter(name, name, "", label, rng, default)


@dataclass(frozen=True)
class _Built:
    """A criterion's compiled ingredients."""

    outputs: dict[str, Any]  # name → SymPy expression ("value" or the quartic c, f, k, l)
    parameters: dict[str, Parameter]
    resonances: dict[str, Any]  # label → expression that equals 1 on the resonance
    post: Callable[[Mapping[str, np.ndarray]], np.ndarray] | None = None


def _vehicle_substitutions() -> dict[Any, Any]:
    from symrv.symbolic.symbols import SYM as s

    return {s.qbar: s.rho * s.V**2 / 2}


def _vehicle_resonances() -> dict[str, Any]:
    import sympy as sp

    from symrv.stability.modes import critical_parameters

    cp = critical_parameters()
    sub = _vehicle_substitutions()
    return {
        "λ_p = 1": sp.Abs(cp["lambda_p"].xreplace(sub)),
        "Gλ_p = 1": sp.Abs(cp["lambda_y"].xreplace(sub)),
    }


@derived("the Routh elements of the quartic")
def _routh_elements() -> dict[str, Any]:
    import sympy as sp

    from symrv.linear import characteristic_quartic
    from symrv.stability import routh_array
    from symrv.symbolic.symbols import SYM as s

    sub = _vehicle_substitutions()
    quartic = {}
    for name, expr in characteristic_quartic(True).items():
        # a polynomial in ρ and p with factored coefficients of the other inputs: on a map
        # over (ρ or h, p) the coefficients are computed once per call (scalar inputs)
        poly = sp.Poly(sp.expand(expr.xreplace(sub)), s.rho, s.p)
        quartic[name] = sum(sp.factor(a) * s.rho**i * s.p**j for (i, j), a in poly.terms())
    c, f, k, ell = sp.symbols("c f k l")
    first = routh_array([1, c, f, k, ell]).first_column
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
    from symrv.symbolic.symbols import SYM as s

    params = _vehicle_parameters()
    if name == "max_real_eig":
        r = _routh_elements()
        outputs = {f"coeff_{n}": r[f"coeff_{n}"] for n in "cfkl"}
        return _Built(outputs, params, _vehicle_resonances(), _max_real_part)
    if name == "lock_in":
        from symrv.lockin import LAM, roll_ratio_equation
        from symrv.trim import _definitions

        symmetric = {s.I: s.Iy, s.CN_alpha: -s.CZ_alpha}
        p_cr = _definitions()["p_cr"]
        expr = (
            roll_ratio_equation(True)
            .xreplace({LAM: s.p / p_cr})
            .xreplace(symmetric)
            .xreplace(_vehicle_substitutions())
        )
        return _Built(
            {"value": expr}, {**params, **_extra_vehicle_parameters(name)}, _vehicle_resonances()
        )
    if name == "roll_torque":
        from symrv.roll import quasi_steady_pdot

        symmetric = {s.I: s.Iy, s.CN_alpha: -s.CZ_alpha}
        expr = quasi_steady_pdot().xreplace(symmetric).xreplace(_vehicle_substitutions())
        return _Built({"value": expr}, params, _vehicle_resonances())
    return _Built({"value": _routh_elements()[name]}, params, _vehicle_resonances())


def _build_ratio(name: str) -> _Built:
    import sympy as sp

    if name == "static_ratio":
        from symrv.stability.modes import static_boundary

        b = static_boundary()
        params = {
            "lambda_p": _ratio("lambda_p", "λ_p = p/p_crp", (0.6, 1.4), 1.0),
            "G": _ratio("G", "G = p_crp/p_cry", (0.6, 1.6), 1.15),
            "mu_p": _ratio("mu_p", "μ_p", (0.0, 0.5), math.sqrt(0.02)),
            "mu_y": _ratio("mu_y", "μ_y", (0.0, 0.5), math.sqrt(0.02)),
        }
        res = {"λ_p = 1": b["lambda_p"], "Gλ_p = 1": b["G"] * b["lambda_p"]}
        return _Built({"value": b["ell_over_factor"]}, params, res)
    if name == "trim_magnification":
        from symrv.trim import ratio_form, ratio_symbols

        r = ratio_symbols()
        re, im = ratio_form().as_real_imag()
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
        from symrv.variable_asymmetry import real_N_polynomial, structure_symbols

        y = structure_symbols()
        params = {
            "lam": _ratio("lam", "λ = p/p_cr", (0.0, 3.0), 1.0),
            "mu": _ratio("mu", "μ", (0.0, 1.0), 0.1),
            "beta_TR": _ratio("beta_TR", "β_TR, rad", (-0.05, 0.05), 0.0),
            "alpha_TR": _ratio("alpha_TR", "α_TR, rad", (-0.05, 0.05), 0.01),
            "h_a": _ratio("h_a", "h_a", (-0.05, 0.05), 0.0),
            "h_b": _ratio("h_b", "h_b", (-0.05, 0.05), 0.02),
        }
        return _Built({"value": real_N_polynomial()}, params, {"λ = 1": y["lam"]})
    if name == "roll_amplification":
        from symrv.roll import amplification_symbolic

        a = amplification_symbolic()
        params = {
            "B_over_E": _ratio("B_over_E", "B/E = λ²", (0.0, 3.0), 1.0),
            "D": _ratio("D", "D (damping ratio)", (0.01, 1.0), 0.1),
            "cot_psi0": _ratio("cot_psi0", "cot ψ_0", (-5.0, 5.0), 0.5),
            "sign": _ratio("sign", "sign(p)", (-1.0, 1.0), 1.0),
        }
        return _Built({"value": a.G}, params, {"B/E = 1": a.B_over_E})
    raise AssertionError(name)


_CRITERIA: dict[str, Criterion] = {
    c.name: c
    for c in (
        Criterion(
            "static",
            "ℓ = θ₂, last Routh element of the quartic (seed 004 Eqs. 7, 39): "
            "static instability where ℓ < 0",
            "1/s⁴",
            "statically unstable (ℓ < 0)",
            "<",
            0.0,
            "vehicle",
        ),
        Criterion(
            "c", "c, second Routh element (seed 004 Eq. 39)", "1/s", "c < 0", "<", 0.0, "vehicle"
        ),
        Criterion(
            "theta1", "θ₁ = f − k/c (seed 004 Eq. 39)", "1/s²", "θ₁ < 0", "<", 0.0, "vehicle"
        ),
        Criterion(
            "psi1",
            "ψ₁ = k − cℓ/θ₁, the dynamic criterion (seed 004 Eq. 39)",
            "1/s³",
            "dynamically unstable (ψ₁ < 0)",
            "<",
            0.0,
            "vehicle",
        ),
        Criterion(
            "hurwitz",
            "cfk − k² − c²ℓ, Hurwitz determinant (seed 004 Eq. 39)",
            "1/s⁶",
            "cfk − k² − c²ℓ < 0",
            "<",
            0.0,
            "vehicle",
        ),
        Criterion(
            "max_real_eig",
            "largest real part of the quartic's roots (seed 004 Eq. 7)",
            "1/s",
            "unstable (max Re m > 0)",
            ">",
            0.0,
            "vehicle",
        ),
        Criterion(
            "roll_torque",
            "quasi-steady roll acceleration ṗ at the trim (seed 001 Eq. 6)",
            "rad/s²",
            "roll torque negative (ṗ < 0)",
            "<",
            0.0,
            "vehicle",
        ),
        Criterion(
            "lock_in",
            "roll-rate-ratio rate λ̇ at λ = p/p_cr, quasi-steady trim "
            "(thesis Eq. 3-2, ṗ_cr/p_cr = pcr_rate): roll lock-in (trajectory "
            "equilibrium) on λ̇ = 0",
            "1/s",
            "roll ratio falling (λ̇ < 0)",
            "<",
            0.0,
            "vehicle",
        ),
        Criterion(
            "static_ratio",
            "ℓ over its positive factor in λ_p, G, μ_p, μ_y (seed 004 Eq. 40)",
            "",
            "statically unstable (ℓ < 0)",
            "<",
            0.0,
            "ratio",
        ),
        Criterion(
            "trim_magnification",
            "trim magnification |ξ_T/ξ_TR| (seed 001 Eqs. 3-4)",
            "",
            "trim magnified (|ξ_T/ξ_TR| > level)",
            ">",
            1.0,
            "ratio",
        ),
        Criterion(
            "ball_N2",
            "polynomial with the sign of N² (thesis Ch. VI): ball equilibria exist where N² ≥ 0",
            "",
            "ball equilibria exist (N² > 0)",
            ">",
            0.0,
            "ratio",
        ),
        Criterion(
            "roll_amplification",
            "Glover's roll amplification G = ṗ/ṗ_0 (seed 000 "
            "Eq. 11); G = 0 is the roll (lock-in) equilibrium of Eq. 16, thesis Eq. 3-3 "
            "with ṗ_cr = 0 (X-14)",
            "",
            "roll torque reversed (G < 0)",
            "<",
            0.0,
            "ratio",
        ),
    )
}
_CRITERION_ALIASES = {
    "ell": "static",
    "theta2": "static",
    "l": "static",
    "dynamic": "psi1",
    "max_real_part": "max_real_eig",
    "eigenvalues": "max_real_eig",
    "lockin": "lock_in",
    "magnification": "trim_magnification",
    "n2": "ball_N2",
}


def criteria() -> dict[str, str]:
    """Valid criterion names and their descriptions (seed 004 Eq. 39 and the others).

    Returns
    -------
    dict of str to str
        Canonical name → description.
    """
    return {name: c.description for name, c in _CRITERIA.items()}


def _criterion(name: str) -> Criterion:
    if not isinstance(name, str):
        raise TypeError(f"criterion must be a name (str), got {type(name).__name__}")
    key = name.strip().replace("-", "_")
    for candidate in (key, _CRITERION_ALIASES.get(key.lower(), "")):
        if candidate in _CRITERIA:
            return _CRITERIA[candidate]
    lowered = {n.lower(): n for n in _CRITERIA}
    if key.lower() in lowered:
        return _CRITERIA[lowered[key.lower()]]
    raise ValueError(f"unknown criterion {name!r}; valid criteria: {', '.join(_CRITERIA)}")


@derived("the map criterion")
def _built(name: str) -> _Built:
    c = _CRITERIA[name]
    return _build_vehicle(name) if c.space == "vehicle" else _build_ratio(name)


def _extra_vehicle_parameters(name: str) -> dict[str, Parameter]:
    """Inputs a vehicle criterion has besides the vehicle and the flight condition."""
    if name == "lock_in":
        return {
            "pcr_rate": Parameter("pcr_rate", "pcr_rate", "1/s", "ṗ_cr/p_cr, 1/s", (-0.5, 0.5), 0.0)
        }
    return {}


def _parameter_table(criterion: Criterion) -> dict[str, Parameter]:
    if criterion.space == "vehicle":
        return {**_vehicle_parameters(), **_extra_vehicle_parameters(criterion.name)}
    return _built(criterion.name).parameters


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
    """
    return {n: p.unit for n, p in _parameter_table(_criterion(criterion)).items()}


def _parameter(name: str, table: Mapping[str, Parameter], criterion: Criterion) -> Parameter:
    if not isinstance(name, str):
        raise TypeError(f"parameter must be a name (str), got {type(name).__name__}")
    key = name.strip().replace("-", "_")
    if key in table:
        return table[key]
    lowered = {n.lower(): n for n in table}
    alias = _ALIASES.get(key.lower(), key.lower())
    for candidate in (alias, key.lower()):
        if candidate in table:
            return table[candidate]
        if candidate in lowered:
            return table[lowered[candidate]]
    raise ValueError(
        f"unknown parameter {name!r} for criterion {criterion.name!r}; valid parameters: "
        f"{', '.join(table)}"
    )


def _check_axis(field: str, rng: Any, n: Any, p: Parameter) -> tuple[float, float, int]:
    unit = f" ({p.unit})" if p.unit else ""
    if rng is None:
        if p.default_range is None:
            raise ParameterError(
                "stability_map",
                field,
                rng,
                f"a range (lo, hi) for {p.name!r}{unit}: it has no default",
            )
        rng = p.default_range
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise ParameterError(
            "stability_map", field, rng, f"a pair (lo, hi) of finite numbers{unit}"
        ) from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ParameterError("stability_map", field, rng, f"finite lo and hi{unit}")
    if not lo < hi:
        raise ParameterError(
            "stability_map", field, rng, f"lo < hi{unit} (an empty or inverted range)"
        )
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ParameterError("stability_map", f"n ({p.name})", n, "an integer ≥ 2 (grid points)")
    return lo, hi, int(n)


def _resolve_vehicle(vehicle: Vehicle | str | None, criterion: Criterion) -> Vehicle | None:
    if criterion.space != "vehicle":
        return None
    if vehicle is None:
        raise ValueError(
            f"criterion {criterion.name!r} needs a vehicle (a Vehicle or a catalogue name)"
        )
    if isinstance(vehicle, str):
        from symrv.config import load_vehicle

        return load_vehicle(vehicle)
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle must be a Vehicle or a name, got {type(vehicle).__name__}")
    return vehicle


class _Evaluator:
    """Inputs, compiled grid evaluation and point function of one criterion for one map."""

    def __init__(
        self,
        criterion: Criterion,
        vehicle: Vehicle | None,
        fixed: Mapping[str, float],
        atmosphere: str,
        backend: str,
        resonances: bool = True,
        threads: int | None = None,
    ) -> None:
        self.criterion = criterion
        self.built = _built(criterion.name)
        self.table = _parameter_table(criterion)
        self.atmosphere = atmosphere
        self.grid = _grid_evaluator(criterion.name, backend, resonances, threads)
        self.fixed = {
            _parameter(k, self.table, criterion).name: _finite(k, v) for k, v in fixed.items()
        }
        self.base = self._base_inputs(vehicle)

    def _base_inputs(self, vehicle: Vehicle | None) -> dict[str, float]:
        if self.criterion.space == "vehicle":
            from symrv.atmosphere import density
            from symrv.numeric.models import parameter_values

            assert vehicle is not None
            cond = {
                **DEFAULT_CONDITION,
                **{k: v for k, v in self.fixed.items() if k in DEFAULT_CONDITION},
            }
            rho = self.fixed.get("density", float(density(cond["altitude"], self.atmosphere)))
            base = {str(k): float(v) for k, v in parameter_values(vehicle, rho).items()}
            base.update(V=cond["velocity"], p=cond["roll_rate"])
            base.update(
                {
                    p.symbol: float(p.default)
                    for p in self.table.values()
                    if p.default is not None and p.symbol not in base
                }
            )
        else:
            base = {
                p.symbol: float(p.default) for p in self.table.values() if p.default is not None
            }
        for name, value in self.fixed.items():
            p = self.table[name]
            if name not in ("altitude", "density"):
                base[p.symbol] = float(p.to_input(value, self.atmosphere))
        return base

    def inputs(self, px: Parameter, x: Any, py: Parameter, y: Any) -> dict[str, Any]:
        values: dict[str, Any] = {k: v for k, v in self.base.items() if k in self.grid.input_names}
        for p, v in ((px, x), (py, y)):
            if p.symbol in self.grid.input_names:
                values[p.symbol] = p.to_input(v, self.atmosphere)
        return values

    def evaluate(self, px: Parameter, x: Any, py: Parameter, y: Any) -> dict[str, np.ndarray]:
        out = self.grid(self.inputs(px, x, py, y))
        if self.built.post is not None:
            out = {**out, "value": self.built.post(out)}
        return out

    def point_function(self, px: Parameter, py: Parameter, level: float):
        """``(x, y) -> (F − level, ∂F/∂x, ∂F/∂y)``, compiled, or by differences for ``post``."""
        if self.built.post is not None:
            box_step: dict[str, float] = {}

            def fd(x: float, y: float) -> tuple[float, float, float]:
                hx, hy = box_step["x"], box_step["y"]
                xs = np.array([x, x + hx, x - hx, x, x])
                ys = np.array([y, y, y, y + hy, y - hy])
                try:
                    v = self.evaluate(px, xs, py, ys)["value"]
                except ValueError:  # e.g. an altitude outside the atmosphere model
                    return math.nan, math.nan, math.nan
                return (
                    float(v[0]) - level,
                    float(v[1] - v[2]) / (2 * hx),
                    float(v[3] - v[4]) / (2 * hy),
                )

            fd.box_step = box_step  # type: ignore[attr-defined]
            return fd
        f, names = _gradient_function(self.criterion.name)
        index = {n: i for i, n in enumerate(names)}
        vector = np.array([self.base.get(n, np.nan) for n in names], dtype=float)
        ix, iy = index.get(px.symbol), index.get(py.symbol)

        def fun(x: float, y: float) -> tuple[float, float, float]:
            try:
                return guarded(x, y)
            except ValueError:  # e.g. an altitude outside the atmosphere model
                return math.nan, math.nan, math.nan

        def guarded(x: float, y: float) -> tuple[float, float, float]:
            v = vector.copy()
            if ix is not None:
                v[ix] = px.to_input(x, self.atmosphere)
            if iy is not None:
                v[iy] = py.to_input(y, self.atmosphere)
            F, g = f(v)
            g = np.asarray(g).ravel()
            gx = 0.0 if ix is None else g[ix] * px.input_derivative(x, self.atmosphere)
            gy = 0.0 if iy is None else g[iy] * py.input_derivative(y, self.atmosphere)
            return float(F) - level, float(gx), float(gy)

        return fun


def _finite(name: str, value: Any) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise ParameterError(
            "stability_map", f"fixed[{name!r}]", value, "a finite number"
        ) from None
    if not math.isfinite(out):
        raise ParameterError("stability_map", f"fixed[{name!r}]", value, "a finite number")
    return out


@cache
def _grid_evaluator(name: str, backend: str, resonances: bool = True, threads: int | None = None):
    from symrv.numeric.codegen import GridEvaluator

    outputs = criterion_expressions(name)
    if not resonances:
        outputs = {k: v for k, v in outputs.items() if not k.startswith("resonance ")}
    symbols = sorted(set().union(*(e.free_symbols for e in outputs.values())), key=str)
    return GridEvaluator(outputs, {str(s): s for s in symbols}, backend=backend, threads=threads)


@derived("the criterion gradient")
def _gradient_function(name: str):
    """CasADi ``v -> (F, ∇F)`` over all inputs of the criterion's value (exact Jacobian)."""
    import casadi

    from symrv.numeric.bridge import to_casadi

    expr = _built(name).outputs["value"]
    symbols = sorted(expr.free_symbols, key=str)
    f = to_casadi({"F": expr}, {"v": symbols}, name=f"map_{name}")
    v = casadi.SX.sym("v", len(symbols))
    F = f(v)
    g = casadi.gradient(F, v)
    return casadi.Function(f"map_{name}_grad", [v], [F, g], ["v"], ["F", "grad"]), tuple(
        str(s) for s in symbols
    )


@dataclass(frozen=True)
class StabilityMap:
    """A criterion over a grid of two parameters, its region and its traced boundary.

    The map of seed 004 (Eq. 40) generalised to any criterion and any two
    parameters (docs/api.md units).

    Attributes
    ----------
    criterion : Criterion
        The criterion.
    x_name, y_name : str
        Parameter names of the axes.
    x, y : numpy.ndarray
        1-D grid axes, SI.
    values : numpy.ndarray
        Criterion values, shape ``(len(y), len(x))``.
    level : float
        Level of the boundary (``value = level``).
    region : numpy.ndarray
        Boolean region of :attr:`Criterion.region` on the grid.
    boundaries : tuple of Curve
        Traced boundaries (empty when not traced or absent).
    resonances : dict of str to numpy.ndarray
        Fields equal to 1 on the undamped resonances (``λ_p``, ``Gλ_p``, ``λ``).
    x_unit, y_unit, x_label, y_label : str
        Units and axis labels.
    vehicle : str or None
        Vehicle name (vehicle criteria).
    fixed : dict of str to float
        Fixed parameter values given.
    trajectory : tuple of numpy.ndarray or None
        ``(x, y)`` of a trajectory to overlay.
    tol : float
        Boundary tolerance (fraction of the box size).
    """

    criterion: Criterion
    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    values: np.ndarray
    level: float
    region: np.ndarray
    boundaries: tuple[Curve, ...]
    resonances: dict[str, np.ndarray]
    x_unit: str
    y_unit: str
    x_label: str
    y_label: str
    vehicle: str | None = None
    fixed: dict[str, float] = field(default_factory=dict)
    trajectory: tuple[np.ndarray, np.ndarray] | None = None
    tol: float = 1e-10

    @property
    def region_fraction(self) -> float:
        """Fraction of the defined grid points inside the region.

        Returns
        -------
        float
            In ``[0, 1]`` (NaN if no value is defined).
        """
        ok = np.isfinite(self.values)
        return float(self.region[ok].mean()) if ok.any() else math.nan

    def plot(self, ax: Any = None) -> Any:
        """Draw the map: region shaded, traced boundaries, resonance lines, trajectory.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw into; a new figure otherwise.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (write it with :func:`symrv.plotting.save`).
        """
        from symrv.plotting.maps import plot_stability_map

        return plot_stability_map(self, ax=ax)

    def to_dict(self) -> dict[str, Any]:
        """JSON-able summary: axes, criterion, region fractions, boundary points, units.

        Returns
        -------
        dict
            Plain Python types only (docs/api.md: ``--json`` output).
        """
        ok = np.isfinite(self.values)
        n = self.values.size
        inside = int(np.count_nonzero(self.region & ok))

        def axis(name: str, unit: str, v: np.ndarray) -> dict[str, Any]:
            return {
                "name": name,
                "unit": unit,
                "lo": float(v[0]),
                "hi": float(v[-1]),
                "n": int(v.size),
                "values": [float(t) for t in v],
            }

        return {
            "criterion": self.criterion.name,
            "description": self.criterion.description,
            "unit": self.criterion.unit,
            "level": float(self.level),
            "vehicle": self.vehicle,
            "fixed": {k: float(v) for k, v in self.fixed.items()},
            "x": axis(self.x_name, self.x_unit, self.x),
            "y": axis(self.y_name, self.y_unit, self.y),
            "region": self.criterion.region,
            "fractions": {
                "region": inside / n,
                "outside": int(np.count_nonzero(~self.region & ok)) / n,
                "undefined": int(np.count_nonzero(~ok)) / n,
            },
            "tolerance": float(self.tol),
            "boundaries": [
                {
                    "closed": bool(c.closed),
                    "ends": list(c.ends),
                    "max_distance": float(c.max_distance),
                    "points": [[float(a), float(b)] for a, b in c.points],
                    "turning_points": [
                        {"axis": ax, "point": [float(a), float(b)]}
                        for ax, (a, b) in zip(c.turning_axes, c.turning_points, strict=True)
                    ],
                }
                for c in self.boundaries
            ],
        }


def _trajectory_xy(trajectory: Any, px: Parameter, py: Parameter) -> tuple[np.ndarray, np.ndarray]:
    states = getattr(trajectory, "states", trajectory)
    if not isinstance(states, Mapping):
        raise TypeError("trajectory must be a mapping of named arrays or have .states")
    names = {
        "roll_rate": ("roll_rate", "p"),
        "velocity": ("velocity", "V"),
        "density": ("density", "rho"),
        "altitude": ("altitude", "h"),
    }

    def find(p: Parameter) -> np.ndarray:
        for key in (*names.get(p.name, ()), p.name, p.symbol):
            if key in states:
                return np.asarray(states[key], dtype=float)
        raise ValueError(f"trajectory has no {p.name!r} history (keys: {', '.join(states)})")

    return find(px), find(py)


def stability_map(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_range: Sequence[float] | None = None,
    y_range: Sequence[float] | None = None,
    *,
    n: int | tuple[int, int] = 201,
    fixed: Mapping[str, float] | None = None,
    level: float | None = None,
    trace: bool = True,
    tol: float = 1e-10,
    atmosphere: str = "us1976",
    trajectory: Any = None,
    backend: str = "auto",
) -> StabilityMap:
    """Evaluate a criterion over a grid of two named parameters and trace its boundary.

    Seed 004's static-instability map (Eqs. 39–41) for any criterion of
    :func:`criteria` and any two parameters of :func:`parameters`.

    Parameters
    ----------
    vehicle : Vehicle, str or None
        The vehicle or a catalogue name (vehicle criteria); ``None`` for
        ratio criteria.
    criterion : str
        Criterion name (:func:`criteria`; aliases like ``"dynamic"``).
    x, y : str
        Parameter names of the axes (:func:`parameters`; ``"roll-rate"``
        and ``"roll_rate"`` alike).
    x_range, y_range : sequence of 2 float, optional
        ``(lo, hi)``, SI; default the parameter's default range.
    n : int or (int, int), optional
        Grid points per axis (``(n_x, n_y)``), each ≥ 2.
    fixed : mapping, optional
        Values of other parameters (SI); the rest come from the vehicle,
        :data:`DEFAULT_CONDITION` or the ratio defaults.
    level : float, optional
        Boundary level (default the criterion's, usually 0).
    trace : bool, optional
        Trace the boundary by continuation (:func:`trace_boundary`).
    tol : float, optional
        Boundary tolerance, as a fraction of the box size.
    atmosphere : str, optional
        Atmosphere model for the altitude (:func:`symrv.atmosphere.density`).
    trajectory : mapping or object with ``.states``, optional
        Histories named like the parameters (``altitude``, ``p`` or
        ``roll_rate``, ...) to overlay.
    backend : str, optional
        :class:`~symrv.numeric.codegen.GridEvaluator` back end.

    Returns
    -------
    StabilityMap
        Grid values, region, boundaries, resonance fields.

    Raises
    ------
    ValueError
        Unknown criterion or parameter (the message lists the valid names),
        the same parameter on both axes, a missing vehicle.
    ParameterError
        Empty, inverted or non-finite ranges, grid sizes below 2, non-finite
        fixed values (the message names the field, the value and what is
        expected).
    """
    crit = _criterion(criterion)
    table = _parameter_table(crit)
    px, py = _parameter(x, table, crit), _parameter(y, table, crit)
    if px.name == py.name:
        raise ValueError(f"x and y are the same parameter {px.name!r}")
    if {px.symbol, py.symbol} == {"rho"}:
        raise ValueError("altitude and density both set the density: map one of them")
    if isinstance(n, (tuple, list)) and len(n) != 2:
        raise ParameterError("stability_map", "n", n, "an integer or a pair (n_x, n_y)")
    nx, ny = (n, n) if not isinstance(n, (tuple, list)) else tuple(n)
    x0, x1, nx = _check_axis("x_range", x_range, nx, px)
    y0, y1, ny = _check_axis("y_range", y_range, ny, py)
    if not (isinstance(tol, (int, float)) and math.isfinite(tol) and tol > 0):
        raise ParameterError("stability_map", "tol", tol, "a positive finite number")
    lev = crit.level if level is None else _finite("level", level)
    veh = _resolve_vehicle(vehicle, crit)
    ev = _Evaluator(crit, veh, dict(fixed or {}), atmosphere, backend)
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    out = ev.evaluate(px, xs[None, :], py, ys[:, None])
    values = np.broadcast_to(out["value"], (ny, nx)).copy()
    resonances = {
        k.removeprefix("resonance "): np.broadcast_to(v, (ny, nx)).copy()
        for k, v in out.items()
        if k.startswith("resonance ")
    }
    with np.errstate(invalid="ignore"):
        region = values < lev if crit.region_when == "<" else values > lev
    boundaries: tuple[Curve, ...] = ()
    if trace:
        boundaries = tuple(_trace(ev, px, py, xs, ys, values, lev, tol))
    traj = _trajectory_xy(trajectory, px, py) if trajectory is not None else None
    return StabilityMap(
        criterion=crit,
        x_name=px.name,
        y_name=py.name,
        x=xs,
        y=ys,
        values=values,
        level=lev,
        region=region,
        boundaries=boundaries,
        resonances=resonances,
        x_unit=px.unit,
        y_unit=py.unit,
        x_label=px.label,
        y_label=py.label,
        vehicle=None if veh is None else (veh.name or "vehicle"),
        fixed=dict(ev.fixed),
        trajectory=traj,
        tol=float(tol),
    )


def _trace(
    ev: _Evaluator,
    px: Parameter,
    py: Parameter,
    xs: np.ndarray,
    ys: np.ndarray,
    values: np.ndarray,
    level: float,
    tol: float,
) -> list[Curve]:
    fun = ev.point_function(px, py, level)
    if hasattr(fun, "box_step"):
        fun.box_step.update(x=1e-6 * (xs[-1] - xs[0]), y=1e-6 * (ys[-1] - ys[0]))
    with np.errstate(all="ignore"):
        return trace_zero_set(fun, xs, ys, values - level, tol=tol)


def criterion_expressions(criterion: str) -> dict[str, sympy.Expr]:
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


def criterion_values(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_values: Any,
    y_values: Any,
    *,
    fixed: Mapping[str, float] | None = None,
    atmosphere: str = "us1976",
    backend: str = "auto",
    threads: int | None = None,
) -> np.ndarray:
    """Evaluate a criterion at arbitrary (broadcast) parameter values (seed 004 Eq. 39 …).

    Parameters
    ----------
    vehicle : Vehicle, str or None
        As :func:`stability_map`.
    criterion : str
        Criterion name.
    x, y : str
        Parameter names.
    x_values, y_values : array_like
        Values, SI; broadcast together.
    fixed : mapping, optional
        Other parameter values.
    atmosphere : str, optional
        Atmosphere model.
    backend : str, optional
        Grid evaluator back end.
    threads : int, optional
        Threads of the compiled evaluation (default: all cores).

    Returns
    -------
    numpy.ndarray
        Criterion values of the broadcast shape.
    """
    crit = _criterion(criterion)
    table = _parameter_table(crit)
    px, py = _parameter(x, table, crit), _parameter(y, table, crit)
    ev = _Evaluator(
        crit,
        _resolve_vehicle(vehicle, crit),
        dict(fixed or {}),
        atmosphere,
        backend,
        resonances=False,
        threads=threads,
    )
    xv, yv = np.asarray(x_values, dtype=float), np.asarray(y_values, dtype=float)
    shape = np.broadcast_shapes(xv.shape, yv.shape)
    value = ev.evaluate(px, xv, py, yv)["value"]
    # a criterion independent of x or y comes out smaller: broadcast it to the full shape
    return value if value.shape == shape else np.broadcast_to(value, shape).copy()


def trace_boundary(
    vehicle: Vehicle | str | None,
    criterion: str,
    x: str,
    y: str,
    x_range: Sequence[float] | None = None,
    y_range: Sequence[float] | None = None,
    *,
    n: int | tuple[int, int] = 41,
    fixed: Mapping[str, float] | None = None,
    level: float | None = None,
    tol: float = 1e-10,
    atmosphere: str = "us1976",
) -> list[Curve]:
    """Trace the boundary ``criterion = level`` in two parameters (seed 004 Eqs. 40–41).

    A coarse grid (``n`` points per axis) finds the crossings; each branch is
    traced by pseudo-arclength continuation and polished to ``tol``.

    Parameters
    ----------
    vehicle : Vehicle, str or None
        As :func:`stability_map`.
    criterion : str
        Criterion name.
    x, y : str
        Parameter names.
    x_range, y_range : sequence of 2 float, optional
        The box, SI.
    n : int or (int, int), optional
        Points per axis of the seeding grid.
    fixed : mapping, optional
        Other parameter values.
    level : float, optional
        Boundary level.
    tol : float, optional
        Tolerance, as a fraction of the box size.
    atmosphere : str, optional
        Atmosphere model.

    Returns
    -------
    list of Curve
        The boundary branches in the box.
    """
    m = stability_map(
        vehicle,
        criterion,
        x,
        y,
        x_range,
        y_range,
        n=n,
        fixed=fixed,
        level=level,
        trace=True,
        tol=tol,
        atmosphere=atmosphere,
    )
    return list(m.boundaries)
