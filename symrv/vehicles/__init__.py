"""Catalogue of vehicle files shipped with symrv.

Each ``<name>.toml`` in this package is a vehicle in the layout of
:mod:`symrv.config`; its leading comments cite the source (paper, table,
page) and state every assumption made where the paper is silent.

============================  ===============================================
name                          vehicle
============================  ===============================================
``rvrtv``                     Sandia RVRTV, 10° cone (Hodapp & Clark 1971;
                              Hodapp, unsymmetrical stability derivatives)
``rvrtv_g115``                the RVRTV with seed 004's unequal static
                              moments, −C_mα = 0.353, C_nβ = 0.267 (G = 1.15)
``thesis_table1``             "Example parameters" of the variable-asymmetry
                              thesis, Table I (ball in a race left out)
``glover_body``               Glover (1965) re-entry body, W/(C_A S) ≈ 640 psf
``brunk_cone_cylinder``       Brunk (1963) fineness-8 cone-cylinder, Table I
``brunk_booster``             Brunk (1963) large booster, Table II
============================  ===============================================

Load one with :func:`symrv.load_vehicle`.
"""

from __future__ import annotations

__all__ = ["names", "path"]

import difflib
from pathlib import Path

_DIR = Path(__file__).resolve().parent


def names() -> list[str]:
    """Names of the catalogue vehicles, sorted.

    Returns
    -------
    list of str
    """
    return sorted(p.stem for p in _DIR.glob("*.toml"))


def path(name: str) -> Path:
    """Path of a catalogue vehicle file.

    Parameters
    ----------
    name : str
        A name from :func:`names`.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        For a name not in the catalogue (the message lists the names).
    """
    available = names()
    if name not in available:
        close = difflib.get_close_matches(str(name), available, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise ValueError(f"vehicle name = {name!r}: expected one of {', '.join(available)}{hint}")
    return _DIR / f"{name}.toml"
