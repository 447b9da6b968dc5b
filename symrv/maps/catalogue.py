"""The criteria a map can show: their names, descriptions, regions and levels.

:func:`criteria` lists them; :func:`_criterion` finds one by name or alias (CLI
spellings such as ``"max-real-eig"`` or ``"dynamic"``).
"""

from __future__ import annotations

__all__ = ["Criterion", "criteria"]

from dataclasses import dataclass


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

    Examples
    --------
    >>> from symrv import maps
    >>> maps.criteria()["psi1"]
    'ψ₁ = k − cℓ/θ₁, the dynamic criterion (seed 004 Eq. 39)'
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
