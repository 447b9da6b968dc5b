"""6-DOF re-entry: symrv's six_dof vs solve_ivp on an independent textbook right-hand side.

The RVRTV re-entry from 180,000 ft (21,600 ft/s, γ = −20.6°, α₀ = 10°, p =
18.85 rad/s) over 30 s, down to about 1.5 km through the peak dynamic
pressure, in the full 13-state flat-Earth flight equations with the
exponential atmosphere, is integrated by :func:`symrv.simulate.six_dof` (the
compiled extrapolation integrator, CVODES Adams and BDF, fixed-step RK4) and
by ``scipy.integrate.solve_ivp`` (DOP853, RK45, LSODA, Radau, BDF) on the
right-hand side of :mod:`benchmarks.scipy_baseline` — what a user would write
without symrv: 3-2-1 Euler angles, Newton and Euler equations and the linear
aerodynamics in scalar Python floating point, sharing no code with symrv —
over a sweep of tolerances (step counts for RK4), in one run. Tolerances mean
different things to different methods, so the methods are compared at matched
accuracy: each run's error is the largest relative state-group error
(position, quaternion, body velocity, body rates) of its final state against a
reference (the baseline's DOP853 at rtol 1e-13, cross-checked against CVODES
Adams at 1e-14 over the whole run: the printed agreement of the two
independent codes); for each method, the time needed for a given final error
is interpolated (log-log) on its error-vs-time front, and symrv's fastest
method is set against SciPy's fastest at final errors 1e-4, 1e-6 and 1e-8.
Target: symrv ≥ 20× faster than the best SciPy method.

Times are warm per-trajectory wall times (best of up to ``--repeats`` runs,
rounds interleaved over all methods so that they see the same machine load;
runs longer than a second are timed once); the one-time costs — symrv's
symbolic model and first call (CasADi set-up; for the extrapolation integrator
also the C compilation, or loading it from the disk cache), the baseline's
first call — are printed separately. A SciPy method's sweep stops after its
first run longer than ``--cap`` seconds. CPU/wall is the process CPU time over
the wall time of the best run (1.0: the single-threaded run had a core to
itself).
Run: ``python -m benchmarks.bench_simulate [--repeats 3] [--cap 4] [--check]``.
"""

from __future__ import annotations

import argparse
import itertools
import math
import platform
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import casadi
import numpy as np
import scipy
import sympy as sp

from benchmarks.cases import rvrtv_entry
from benchmarks.scipy_baseline import GROUPS, group_errors, solve_baseline
from symrv.simulate import six_dof
from symrv.symbolic.flight import flight_equations

TARGET = 20.0
T_END = 30.0
LEVELS = (1e-4, 1e-6, 1e-8)
ONCE = 1.0  # s: runs longer than this are timed once
N_AGREE = 61  # outputs (every 0.5 s) of the agreement check


@dataclass
class Method:
    """One integrator and its sweep.

    Attributes
    ----------
    label : str
        Name in the tables.
    family : str
        ``"symrv"`` or ``"scipy"``.
    settings : tuple of float
        Tolerances (loosest first) or step counts (fewest first).
    run : callable
        ``run(setting)`` → final state.
    setting_name : str
        ``"tol"`` or ``"steps"``.
    wall, cores, error : dict
        Best wall time, its CPU/wall and the final error, per setting.
    n_run : int
        Settings swept (the sweep stops after a run over the cap).
    capped : bool
        Whether the cap cut the sweep short.
    """

    label: str
    family: str  # "symrv" or "scipy"
    settings: tuple[float, ...]
    run: Callable[[float], np.ndarray]
    setting_name: str = "tol"
    wall: dict[float, float] = field(default_factory=dict)
    cores: dict[float, float] = field(default_factory=dict)
    error: dict[float, float] = field(default_factory=dict)
    n_run: int = 0
    capped: bool = False

    def __post_init__(self) -> None:
        self.n_run = len(self.settings)


def _timed(fn: Callable[[], np.ndarray]) -> tuple[np.ndarray, float, float]:
    t0, c0 = time.perf_counter(), time.process_time()
    x = fn()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return x, wall, cpu / wall


def front(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Pareto front of a method's runs.

    Parameters
    ----------
    points : list of (float, float)
        ``(time, error)`` of each run; non-finite errors (failed runs) are
        dropped.

    Returns
    -------
    list of (float, float)
        The runs that no faster run beats in accuracy: increasing time,
        strictly decreasing error.
    """
    out: list[tuple[float, float]] = []
    for t, e in sorted(p for p in points if np.isfinite(p[1])):
        if not out or e < out[-1][1]:
            out.append((t, e))
    return out


def time_at(points: list[tuple[float, float]], level: float) -> tuple[float, bool]:
    """Time a method needs for a final error ``level``.

    ``log t`` is interpolated linearly in ``log error`` between the two
    runs of the method's :func:`front` that bracket ``level``.

    Parameters
    ----------
    points : list of (float, float)
        ``(time, error)`` of each run.
    level : float
        Final error wanted.

    Returns
    -------
    time : float
        Seconds; NaN when no run reached ``level``.
    bounded : bool
        True when even the cheapest run was more accurate than ``level``:
        ``time`` is then that run's time, an upper bound.
    """
    f = front(points)
    if not f or f[-1][1] > level:
        return math.nan, False
    if f[0][1] <= level:
        return f[0][0], True
    for (t0, e0), (t1, e1) in itertools.pairwise(f):
        if e1 <= level < e0:
            w = (math.log(level) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0))), False
    return math.nan, False  # not reached (unreachable: f[-1] ≤ level)


def main(argv: list[str] | None = None) -> int:
    """Run the sweeps, print the tables; with ``--check``, 1 if below the target."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timing rounds (best of)")
    parser.add_argument(
        "--cap",
        type=float,
        default=4.0,
        help="s: stop a SciPy method's sweep after a run longer than this",
    )
    parser.add_argument("--check", action="store_true", help="exit 1 if below the target")
    args = parser.parse_args(argv)

    vehicle, initial = rvrtv_entry()
    common = dict(
        t_end=T_END,
        mode="full",
        atmosphere="exponential",
        earth="flat",
        stop_altitude=None,
        max_total_alpha=None,
        n_out=2,
    )
    print(
        f"machine: {platform.machine()}, {platform.python_implementation()} "
        f"{platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"sympy {sp.__version__}, casadi {casadi.__version__}"
    )
    print(
        f"RVRTV entry from {initial.altitude / 0.3048:,.0f} ft, {T_END:g} s, 13 states, "
        "flat Earth, exponential atmosphere; error = largest relative state-group error "
        "of the final state\n"
    )

    # one-time costs
    t0 = time.perf_counter()
    flight_equations("flat")
    t_symbolic = time.perf_counter() - t0
    t0 = time.perf_counter()
    six_dof(vehicle, initial, rtol=1e-8, atol=1e-8, **common)
    t_first = time.perf_counter() - t0
    _, t_warm, _ = _timed(lambda: six_dof(vehicle, initial, rtol=1e-8, atol=1e-8, **common).x[-1])
    t0 = time.perf_counter()
    six_dof(vehicle, initial, rtol=1e-8, atol=1e-8, integrator="extrapolation", **common)
    t_first_extrapolation = time.perf_counter() - t0
    _, t_first_scipy, _ = _timed(lambda: solve_baseline(vehicle, initial, 1e-3).x[-1])

    def scipy_final(method: str, tol: float) -> np.ndarray:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            run = solve_baseline(vehicle, initial, T_END, method=method, rtol=tol, atol=tol)
        return run.x[-1] if run.success else np.full(13, np.nan)

    def symrv_final(tol: float, method: str) -> np.ndarray:
        return six_dof(vehicle, initial, rtol=tol, atol=tol, method=method, **common).x[-1]

    def extrapolation_final(tol: float) -> np.ndarray:
        return six_dof(
            vehicle, initial, rtol=tol, atol=tol, integrator="extrapolation", **common
        ).x[-1]

    def rk_final(steps: float) -> np.ndarray:
        return six_dof(vehicle, initial, integrator="rk", steps_per_output=int(steps), **common).x[
            -1
        ]

    # reference, and the agreement of the two independent codes over the run
    grid = np.linspace(0.0, T_END, N_AGREE)
    ref_run, t_ref, _ = _timed(
        lambda: solve_baseline(vehicle, initial, T_END, grid, rtol=1e-13, atol=1e-13)
    )
    check_run, t_check, _ = _timed(
        lambda: six_dof(
            vehicle, initial, rtol=1e-14, atol=1e-14, method="adams", **dict(common, n_out=N_AGREE)
        )
    )
    if not ref_run.success or not np.allclose(check_run.t, ref_run.t, rtol=0, atol=1e-12):
        raise RuntimeError(f"reference runs failed or differ in output times: {ref_run.message}")
    reference, check = ref_run.x[-1], check_run.x[-1]
    along = group_errors(check_run.x, ref_run.x)
    cross = {k: float(v[-1]) for k, v in along.items()}
    worst = {k: float(v.max()) for k, v in along.items()}
    floor = max(cross.values())

    def error(x: np.ndarray) -> float:
        if not np.all(np.isfinite(x)):
            return math.nan
        return max(float(v[0]) for v in group_errors(x, reference).values())

    tols = tuple(10.0**-k for k in range(3, 13))
    methods = [
        Method("symrv extrapolation", "symrv", (*tols, 1e-13), extrapolation_final),
        Method(
            "symrv CVODES Adams", "symrv", (*tols, 1e-13), lambda tol: symrv_final(tol, "adams")
        ),
        Method("symrv CVODES BDF", "symrv", (*tols, 1e-13), lambda tol: symrv_final(tol, "bdf")),
        Method(
            "symrv RK4 fixed step",
            "symrv",
            tuple(2000.0 * 2**j for j in range(6)),
            rk_final,
            setting_name="steps",
        ),
        *(
            Method(f"SciPy {name}", "scipy", tols, lambda tol, name=name: scipy_final(name, tol))
            for name in ("DOP853", "RK45", "LSODA", "Radau", "BDF")
        ),
    ]

    t_sweep = time.perf_counter()
    for round_ in range(args.repeats):
        for m in methods:
            for i, s in enumerate(m.settings[: m.n_run]):
                if round_ and m.wall[s] > ONCE:
                    continue
                x, wall, cores = _timed(lambda m=m, s=s: m.run(s))
                if wall < m.wall.get(s, math.inf):
                    m.wall[s], m.cores[s] = wall, cores
                m.error.setdefault(s, error(x))
                if round_ == 0 and m.family == "scipy" and wall > args.cap:
                    m.n_run, m.capped = i + 1, i + 1 < len(m.settings)
                    break
    t_sweep = time.perf_counter() - t_sweep

    print(f"{'method':<24}{'setting':>12}{'wall s':>10}{'final error':>13}{'CPU/wall':>10}")
    for m in methods:
        for s in m.settings:
            if s not in m.wall:
                continue
            setting = f"{int(s)}" if m.setting_name == "steps" else f"{s:.0e}"
            err = m.error[s]
            shown = "failed" if not np.isfinite(err) else f"{err:.2e}"
            print(
                f"{m.label:<24}{m.setting_name + ' ' + setting:>12}{m.wall[s]:>10.4f}"
                f"{shown:>13}{m.cores[s]:>10.2f}"
            )
        if m.capped:
            print(f"{'':<24}(tighter tolerances skipped: the last run took over {args.cap:g} s)")
        print()

    print(
        f"one-time costs: symrv symbolic model {t_symbolic:.2f} s; symrv first call "
        f"{t_first:.2f} s (warm {t_warm:.3f} s, so set-up {t_first - t_warm:.2f} s), "
        f"extrapolation first call {t_first_extrapolation:.2f} s (compile or cache load); "
        f"first SciPy call {t_first_scipy * 1e3:.1f} ms"
    )
    print(
        f"agreement of the independent baseline with symrv: baseline DOP853 rtol 1e-13 "
        f"({t_ref:.1f} s) vs symrv CVODES Adams 1e-14 ({t_check:.2f} s), relative "
        "state-group difference, final state: "
        + ", ".join(f"{k} {v:.1e}" for k, v in cross.items())
        + f"; largest over the {N_AGREE} outputs: "
        + ", ".join(f"{k} {v:.1e}" for k, v in worst.items())
        + "; largest final |Δx|: "
        + ", ".join(
            f"{k} {np.abs(check[g] - reference[g]).max():.1e} {unit}".rstrip()
            for (k, g), unit in zip(GROUPS.items(), ("m", "", "m/s", "rad/s"), strict=True)
        )
        + f" (the reference is the baseline run; errors below ~{10 * floor:.0e} are not "
        "resolved)"
    )
    print(f"sweep: {t_sweep:.0f} s\n")

    print("time for a final error (log-log interpolation on each method's error-vs-time front)")
    print(f"{'method':<24}" + "".join(f"{level:>12.0e}" for level in LEVELS))
    for m in methods:
        pts = [(m.wall[s], m.error[s]) for s in m.wall]
        cells = []
        for level in LEVELS:
            t, bounded = time_at(pts, level)
            cells.append("—" if not np.isfinite(t) else f"{'≤' if bounded else ''}{t * 1e3:.1f} ms")
        print(f"{m.label:<24}" + "".join(f"{c:>12}" for c in cells))
    print()

    print(f"{'final error':>12}  {'best symrv':<34}{'best SciPy':<30}{'ratio':>8}")
    ratios = []
    for level in LEVELS:
        best: dict[str, tuple[float, str, bool]] = {}
        for m in methods:
            pts = [(m.wall[s], m.error[s]) for s in m.wall]
            t, bounded = time_at(pts, level)
            if np.isfinite(t) and (m.family not in best or t < best[m.family][0]):
                best[m.family] = (t, m.label, bounded)
        if len(best) < 2:
            print(f"{level:>12.0e}  (not reached by both)")
            continue
        ts, ls, bs = best["symrv"]
        tp, lp, bp = best["scipy"]
        ratio = tp / ts
        ratios.append(ratio)
        sym = f"{'≤' if bs else ''}{ts * 1e3:.1f} ms {ls.removeprefix('symrv ')}"
        sci = f"{'≤' if bp else ''}{tp * 1e3:.0f} ms {lp.removeprefix('SciPy ')}"
        print(f"{level:>12.0e}  {sym:<34}{sci:<30}{ratio:>7.1f}x")
    ok = bool(ratios) and min(ratios) >= TARGET
    verdict = "meets" if ok else "BELOW"
    print(
        "\nsymrv vs the best SciPy method at matched final-state accuracy: "
        + ", ".join(f"{r:.1f}x" for r in ratios)
        + f" ({verdict} the {TARGET:g}x target; ≤: the method's loosest run was already "
        "more accurate, its time is an upper bound)"
    )
    return 1 if args.check and not ok else 0


if __name__ == "__main__":
    raise SystemExit(main())
