"""The named model parameters as SymPy symbols.

:mod:`symrv.parameters` holds the parameters' names and the order of every
parameter vector (:class:`~symrv.parameters.ParameterLayout`) without SymPy;
here those names become the glossary's symbols (:mod:`symrv.symbolic.symbols`,
each symbol defined once there), for the derivations and for substituting
numbers into derived expressions.
"""

from __future__ import annotations

__all__ = ["layout_of", "parameter_symbols", "symbol_values"]

from collections.abc import Iterable, Mapping

import sympy as sp

from symrv.parameters import SIX_DOF, ParameterLayout
from symrv.symbolic.symbols import GLOSSARY, SYM


def parameter_symbols(layout: ParameterLayout = SIX_DOF) -> tuple[sp.Symbol, ...]:
    """Return the symbols of a parameter layout, in its order (docs/api.md data model).

    Parameters
    ----------
    layout : ParameterLayout, optional
        The layout (default :data:`symrv.parameters.SIX_DOF`: ``m, Ix, Iy,
        Iz, Jxy, Jxz, Jyz, y_cg, z_cg, d, S, rho`` followed by the
        :class:`symrv.model.Aero` coefficients, docs/api.md data model).

    Returns
    -------
    tuple of sympy.Symbol
        One glossary symbol per name.
    """
    return tuple(SYM[name] for name in layout)


def layout_of(symbols: Iterable[sp.Symbol]) -> ParameterLayout:
    """Return the layout of a vector of glossary symbols (docs/api.md data model).

    Parameters
    ----------
    symbols : iterable of sympy.Symbol
        The parameters of a symbolic model (e.g. ``flight_equations().parameters``).

    Returns
    -------
    ParameterLayout
        Their names.

    Raises
    ------
    ValueError
        If a symbol is not the glossary's symbol of its name.
    """
    symbols = tuple(symbols)
    foreign = [str(s) for s in symbols if s.name not in GLOSSARY or SYM[s.name] != s]
    if foreign:
        raise ValueError(f"not glossary symbols: {', '.join(foreign)}")
    return ParameterLayout(tuple(s.name for s in symbols))


def symbol_values(values: Mapping[str, float]) -> dict[sp.Symbol, float]:
    """Turn name → value into symbol → value for a SymPy substitution (docs/api.md names).

    Parameters
    ----------
    values : mapping
        Parameter name → number (e.g. :func:`symrv.parameters.parameter_values`).

    Returns
    -------
    dict
        Glossary symbol → number.
    """
    return {SYM[name]: value for name, value in values.items()}
