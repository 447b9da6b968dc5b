"""Seed 004 Eqs. 40–42: the traced static-instability boundary against its closed form.

The boundary ℓ = 0 in (λ_p, G) with μ_pμ_y = 0.02 (the map of
``derivations/seed004_stability.py``) is traced by :func:`symrv.maps.trace_boundary`
and compared, in λ_p at each traced point's G, with Eq. 41 evaluated in
40-digit arithmetic (the derived roots of :func:`symrv.symbolic.modes.static_boundary`,
themselves checked against Eq. 41 as printed in seed 004). A grid contour
(contourpy, as matplotlib draws it) that spends as many evaluations of ℓ as
the trace is at least 100 times further off.  The 40 digits are set for each
test and restored after it (the rest of the session keeps mpmath's precision).
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp

from symrv import maps
from symrv.symbolic import modes

MM = 0.02  # μ_pμ_y of the seed-004 map
MU = math.sqrt(MM)
BOX = ((0.6, 1.4), (0.6, 1.6))
FIXED = {"mu_p": MU, "mu_y": MU}
DIGITS = 40


@pytest.fixture(autouse=True)
def digits():
    """40-digit mpmath arithmetic for the test, and the precision restored after it."""
    before = mpmath.mp.dps
    with mpmath.workdps(DIGITS):
        yield
    assert mpmath.mp.dps == before, "mpmath precision not restored"


def eq41_printed(G):
    """Eq. 41 as printed (seed 004), mpmath."""
    b = G**2 - G * mpmath.mpf(MU) ** 2 + 1
    disc = b**2 - 4 * G**2
    if disc < 0:
        return []
    return [(b - mpmath.sqrt(disc)) / (2 * G**2), (b + mpmath.sqrt(disc)) / (2 * G**2)]


@pytest.fixture(scope="module")
def roots():
    """Eq. 41 as derived, at the μ_p = μ_y the map uses (the float MU, exactly).

    The functions evaluate in the precision current at the call (40 digits in a test).
    """
    b = modes.static_boundary()
    mu = mpmath.mpf(MU)  # exact at any precision: MU is a double
    functions = [sp.lambdify([b["G"], b["mu_p"], b["mu_y"]], r, "mpmath") for r in b["roots"]]
    return [lambda G, f=f: f(G, mu, mu) for f in functions]


def lambda_p_error(points: np.ndarray, roots) -> np.ndarray:
    """|λ_p − λ_p(Eq. 41 at the point's G)|, nearest root, in the current precision."""
    out = []
    for lam, G in points:
        Gm = mpmath.mpf(float(G))
        roots_at = [mpmath.sqrt(r(Gm)) for r in roots]
        real = [r for r in roots_at if abs(mpmath.im(r)) == 0]
        out.append(
            float(min(abs(mpmath.mpf(float(lam)) - mpmath.re(r)) for r in real))
            if real
            else math.inf
        )
    return np.array(out)


@pytest.fixture(scope="module")
def traced():
    return maps.stability_map(
        None, "static_ratio", "lambda_p", "G", *BOX, n=21, fixed=FIXED, tol=1e-13
    )


def test_the_tests_run_in_40_digits():
    """The precision is in force inside a test (its restoration is the fixture's check)."""
    assert mpmath.mp.dps == DIGITS
    assert mpmath.mpf(1) / 3 != mpmath.mpf(float(mpmath.mpf(1) / 3))


def test_importing_the_module_leaves_the_precision_alone():
    """Collection sets no precision for the session: a fresh interpreter that imports this
    module still has mpmath's default 15 digits."""
    code = f"import mpmath, {__name__}; print(mpmath.mp.dps)"
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run(
        [sys.executable, "-c", code],
        cwd=root,
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    )
    assert out.stdout.split() == ["15"]


def test_derived_roots_are_eq41_as_printed(roots):
    for G in ("0.61", "0.8", "0.86", "1.16", "1.5"):
        Gm = mpmath.mpf(G)
        derived = sorted(mpmath.re(r(Gm)) for r in roots)
        printed = sorted(mpmath.re(r) for r in eq41_printed(Gm))
        assert len(printed) == 2
        for a, b in zip(derived, printed, strict=True):
            assert abs(a - b) < mpmath.mpf("1e-35")


def test_traced_boundary_matches_eq41_to_1e_10(traced, roots):
    assert len(traced.boundaries) == 2  # the lobes G < G₋ and G > G₊, each cut by the box
    for curve in traced.boundaries:
        assert curve.ends == ("box", "box")
        err = lambda_p_error(curve.points, roots)
        assert err.max() < 1e-10, err.max()


def test_trace_covers_the_whole_closed_form_boundary(traced):
    """Every Eq. 41 point in the box lies on the traced polylines (chord error only)."""
    pts = np.concatenate([c.points for c in traced.boundaries])
    for G in np.linspace(0.6, 1.6, 101):
        for r in eq41_printed(mpmath.mpf(G)):
            lam = float(mpmath.sqrt(r))
            if BOX[0][0] <= lam <= BOX[0][1]:
                d = np.min(np.hypot(pts[:, 0] - lam, pts[:, 1] - G))
                assert d < 0.03, (lam, G, d)


def test_turning_points_are_the_closed_form_band_limits(traced):
    """Eq. 42 [D]: the band closes at G± = 1 + M/2 ± (M + M²/4)^½, where λ_p² = 1/G."""
    g_plus = 1 + MM / 2 + math.sqrt(MM + MM**2 / 4)
    g_minus = 1 + MM / 2 - math.sqrt(MM + MM**2 / 4)
    tips = sorted(
        tuple(p)
        for c in traced.boundaries
        for p, ax in zip(c.turning_points, c.turning_axes, strict=True)
        if ax == "y"
    )
    assert len(tips) == 2
    (lam_m, Gm), (lam_p, Gp) = sorted(tips, key=lambda t: t[1])
    assert Gm == pytest.approx(g_minus, abs=1e-12)
    assert Gp == pytest.approx(g_plus, abs=1e-12)
    assert lam_m == pytest.approx(1 / math.sqrt(g_minus), abs=1e-7)
    assert lam_p == pytest.approx(1 / math.sqrt(g_plus), abs=1e-7)


def test_grid_contour_at_equal_cost_misses_by_100_times_more(traced, roots):
    contourpy = pytest.importorskip("contourpy")
    n_seed = traced.x.size * traced.y.size
    cost = n_seed + sum(c.evaluations for c in traced.boundaries)
    trace_err = max(lambda_p_error(c.points, roots).max() for c in traced.boundaries)
    side = math.isqrt(cost)
    lam = np.linspace(*BOX[0], side)
    G = np.linspace(*BOX[1], side)
    ell = maps.criterion_values(
        None, "static_ratio", "lambda_p", "G", lam[None, :], G[:, None], fixed=FIXED
    )
    lines = contourpy.contour_generator(lam, G, ell).lines(0.0)
    vertices = np.concatenate(lines)
    # vertices on rows of constant G are interpolated in λ_p: their λ_p error is well posed
    on_rows = vertices[np.isin(vertices[:, 1], G)]
    assert len(on_rows) > 20
    grid_err = lambda_p_error(on_rows, roots).max()
    assert grid_err >= 100 * max(trace_err, 1e-10), (grid_err, trace_err, cost)
