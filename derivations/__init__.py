"""The report's derivation scripts: one module per topic, each with ``run(ctx)``.

Each script derives its topic with symrv, compares it with the papers and with
the independent oracles of ``tests/oracles/``, and writes its files, comparisons
and errata into the :class:`symrv.report.ReportContext` it is given. The report
is built by running them in the order of :data:`DERIVATIONS`:
``python -m derivations --out reports`` from the repository root (what
``symrv report`` and ``make report`` run). They belong to the repository, not
to the installed ``symrv`` package, which never imports them; no test imports
them either (``tests/unit/test_test_layout.py``).
"""

from __future__ import annotations

#: Derivation modules run by the report, in order.
DERIVATIONS: tuple[str, ...] = (
    "derivations.reductions",
    "derivations.linearisation",
    "derivations.seed004_stability",
    "derivations.seed004_printed",
    "derivations.seed001_trim",
    "derivations.seed000_roll",
    "derivations.simulator_checks",
    "derivations.thesis_ball",
    "derivations.thesis_histories",
    "derivations.thesis_reduced",
    "derivations.brunk_autorotation",
    "derivations.brunk_claims",
    "derivations.maps_report",
    "derivations.benchmarks_report",
)
