"""All matplotlib lives here: figures a paper could print.

Every function takes computed data (never computes physics itself) and
returns the :class:`matplotlib.figure.Figure` on the Agg canvas; write it with
:func:`save` (deterministic PNG, PDF or SVG, and on request the plotted data,
:func:`figure_data`).

The package exports the shared machinery of :mod:`symrv.plotting.common`
(:func:`figure`, the generic :func:`plot_curves`, :func:`plot_region_map` and
:func:`plot_trajectory`, :func:`save`, :func:`figure_data`); the figures of one
study are in its topic module, imported by name:

- :mod:`symrv.plotting.autorotation` — large-angle autorotation (seed 003);
- :mod:`symrv.plotting.maps` — stability maps (:meth:`symrv.maps.StabilityMap.plot`);
- :mod:`symrv.plotting.roll` — roll analyses, curve families with marked roots (seed 000);
- :mod:`symrv.plotting.simulation` — time histories of the simulator checks;
- :mod:`symrv.plotting.variable` — variable asymmetry (thesis Ch. VI).
"""

from __future__ import annotations

from symrv.plotting import common
from symrv.plotting.common import *  # noqa: F403 (the names of common.__all__)

# The data constants stay importable from the package (not star-exported, as before).
from symrv.plotting.common import DATA_DIGITS as DATA_DIGITS
from symrv.plotting.common import DATA_MAX_POINTS as DATA_MAX_POINTS

__all__ = list(common.__all__)
