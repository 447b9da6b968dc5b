"""Independent references the tests compare symrv with.

The modules here are the oracles of the test suite and of the report scripts
in ``derivations/``:

* the papers' printed forms, typed from the papers (``paper_forms*``), never
  derived with symrv;
* the comparison helpers (:mod:`tests.oracles.compare`);
* the case set-ups the report and its tests share, so that both speak about
  the same vehicle, flight condition and initial state (``*_cases``), and
  reference paths that do not go through the code under test (the unreduced
  equations, closed forms of conservation integrals, a NumPy matrix-pencil fit).

A report script may import from here; a test never imports ``derivations``
(``tests/unit/test_test_layout.py``), so a report's claim and the test of that
claim never share the code that computes the claim.
"""
