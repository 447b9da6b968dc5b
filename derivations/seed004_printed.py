"""Seed 004 Table 1 reproduced entry by entry, with the atmosphere and vehicle it implies.

Seed 004 does not publish its atmosphere, mass properties or damping
derivatives. They are inferred here from Table 1 itself:

* a six-parameter fit — exponential atmosphere ρ0 exp(−h/H) (ρ0, H), the
  transverse inertia I = I_Y = I_Z, χ = I_X/I, and the two damping brackets
  (through C_Nα and C_mq) — to the *numerical* λ_s, ω_s of four alternate rows
  (200, 100, 50, 5 kft); m and C_A are the catalogue RVRTV's, which only fix
  the printed ballistic coefficient W/(C_A S) = 1100 lb/ft², so ρ0 is pinned
  by the Allen–Eggers speed law of the straight entry;
* every other printed entry (the three held-out rows and all analytic
  entries) is a prediction, computed with symrv's derived quartic
  (:func:`symrv.stability.modes.epicyclic_modes`, ``"exact"``) and closed forms
  (``"approx"``, from :mod:`symrv.symbolic.modes`).

It also examines the band edges G < 0.986, G > 1.014 the text quotes for
Eq. 42 (issue 17 item 4) against the μ_pμ_y of the inferred vehicle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

import symrv
from symrv.atmosphere import ExponentialAtmosphere
from symrv.linear import linear_model
from symrv.report import Erratum, ReportContext, significant
from symrv.stability import modes
from symrv.symbolic import modes as modes_derivation
from symrv.trajectory import StraightEntry
from tests.oracles import seed004_table1 as T

FT = 0.3048  # m, exact
SLUG = 0.45359237 * 9.80665 / FT  # kg, exact
GROUP = "seed 004 (unsymmetrical stability derivatives)"
#: Rows whose numerical λ_s, ω_s are fitted; the other rows are predictions.
FIT_ALTITUDES_FT = (200e3, 100e3, 50e3, 5e3)
PARAMETERS = ("H", "rho0", "I", "chi", "CN_alpha", "Cm_q")


def base_vehicle() -> symrv.Vehicle:
    """The catalogue RVRTV with Table 1's static moments (−C_mα = 0.353, C_nβ = 0.267).

    Returns
    -------
    symrv.Vehicle
        Mass and C_A give the printed ballistic coefficient; the rest is refitted.
    """
    return symrv.load_vehicle("rvrtv").replace(
        d=T.BASE_DIAMETER_FT * FT, aero__Cm_alpha=T.CM_ALPHA, aero__Cn_beta=T.CN_BETA
    )


@dataclass(frozen=True)
class Inferred:
    """The atmosphere and vehicle a parameter vector stands for.

    Attributes
    ----------
    x : numpy.ndarray
        ``(H [m], ρ0 [kg/m³], I [kg·m²], χ, C_Nα, C_mq)``.
    atmosphere : str or None
        ``None`` for the exponential ρ0 exp(−h/H); ``"us1976"`` to test that
        alternative (then ``H``, ``ρ0`` are unused and ``x[1]`` scales C_A).
    """

    x: np.ndarray
    atmosphere: str | None = None

    def vehicle(self) -> symrv.Vehicle:
        """The vehicle: symmetric except for C_mα ≠ −C_nβ, as the seed states."""
        _, rho0, inertia, chi, cna, cmq = self.x
        changes = {}
        if self.atmosphere is not None:
            changes["aero__CA"] = base_vehicle().aero.CA * rho0
        return base_vehicle().replace(
            Ix=chi * inertia,
            Iy=inertia,
            Iz=inertia,
            aero__CN_alpha=cna,
            aero__CY_beta=-cna,
            aero__CZ_alpha=-cna,
            aero__Cm_q=cmq,
            aero__Cn_r=cmq,
            **changes,
        )

    def trajectory(self, vehicle: symrv.Vehicle | None = None) -> StraightEntry:
        """The straight, gravity-free entry of Table 1 (Allen–Eggers speed)."""
        if self.atmosphere is None:
            atm = ExponentialAtmosphere(rho0=float(self.x[1]), scale_height=float(self.x[0]))
        else:
            atm = self.atmosphere
        return StraightEntry(
            vehicle or self.vehicle(),
            T.V0_FPS * FT,
            np.radians(T.GAMMA_DEG),
            T.H0_FT * FT,
            atmosphere=atm,
        )

    def modes_at(self, h_ft: float, method: str = "exact") -> tuple[modes.Modes, object]:
        """Seed-004 modes at Table 1's roll rate and altitude ``h_ft`` (ft)."""
        vehicle = self.vehicle()
        cond = self.trajectory(vehicle).condition(h_ft * FT, T.ROLL_RATE)
        return modes.epicyclic_modes(vehicle, cond, method), cond


def _residuals(x: np.ndarray, altitudes: tuple[float, ...], atmosphere: str | None) -> np.ndarray:
    model = Inferred(np.asarray(x), atmosphere)
    out = []
    for h in altitudes:
        m, _ = model.modes_at(h)
        row = T.ROWS[h]
        out += [
            m.lambda_s / row["lambda_numerical"] - 1,
            abs(m.omega_s) / abs(row["omega_numerical"]) - 1,
        ]
    return np.array(out)


def fit(atmosphere: str | None = None, altitudes: tuple[float, ...] = FIT_ALTITUDES_FT):
    """Least-squares fit of the parameters to the numerical λ_s, ω_s of ``altitudes``.

    Parameters
    ----------
    atmosphere : str or None
        ``None``: exponential atmosphere (ρ0, H fitted); ``"us1976"``: H unused,
        the second parameter scales C_A (ballistic coefficient free instead).
    altitudes : tuple of float
        Table 1 rows fitted, ft.

    Returns
    -------
    Inferred
        The fitted model; starts from the catalogue RVRTV and the thesis's
        exponential atmosphere (seed 002 App. B), so nothing of Table 1 enters
        the start.
    """
    from scipy.optimize import least_squares

    v = base_vehicle()
    start = np.array(
        [
            symrv.atmosphere.EXPONENTIAL_SCALE_HEIGHT,
            symrv.atmosphere.EXPONENTIAL_RHO0 if atmosphere is None else 1.0,
            v.Iy,
            v.Ix / v.Iy,
            v.aero.CN_alpha,
            v.aero.Cm_q,
        ]
    )
    free = np.ones(6, dtype=bool)
    if atmosphere is not None:
        free[0] = False

    def f(y):
        x = start.copy()
        x[free] = y * start[free]
        return _residuals(x, altitudes, atmosphere)

    sol = least_squares(f, np.ones(free.sum()), xtol=1e-12, ftol=1e-12, gtol=1e-12)
    x = start.copy()
    x[free] = sol.x * start[free]
    return Inferred(x, atmosphere)


def _combinations(model: Inferred) -> dict[str, float]:
    """The combinations λ, ω depend on, read from symrv's pair coefficients (ft-slug-s)."""
    vehicle = model.vehicle()
    cond = model.trajectory(vehicle).condition(100e3 * FT, T.ROLL_RATE)
    c = linear_model(vehicle, cond).coefficients
    cf = modes.critical_frequencies(vehicle, cond)
    qbar = cond.dynamic_pressure / (4.4482216152605 / FT**2)  # lb/ft²
    u = cond.velocity / FT
    return {
        "p_crp²/q′ = −C_mα S d/(I−I_X)": cf.p_crp**2 / qbar,
        "χ = I_X/I": vehicle.Ix / vehicle.Iy,
        "A_α U/q′ = −(S/m)[C_A + C_Zα + (md²/2I)(C_mq + C_mα̇)]": c["A_alpha"] * u / qbar,
        "E_α U/(p q′) = −S[(1−χ)(C_A+C_Yβ)/m + d²C_mq/(2I)]": c["E_alpha"]
        * u
        / (T.ROLL_RATE * qbar),
    }


def _rel(a: float, b: float) -> str:
    return f"{a / b - 1:+.1e}"


def table(model: Inferred, us: Inferred) -> tuple[str, dict]:
    """The report text and the numbers the errata quote."""
    x = model.x
    H_ft, rho0 = x[0] / FT, x[1] / SLUG * FT**3
    rows = {}
    for h in (r[0] for r in T.TABLE1):
        ex, cond = model.modes_at(h, "exact")
        ap, _ = model.modes_at(h, "approx")
        cf = modes.critical_frequencies(model.vehicle(), cond)
        rows[h] = (ex, ap, cond, cf)
    every = tuple(r[0] for r in T.TABLE1)
    us_res = np.abs(_residuals(us.x, every, "us1976"))
    full = fit(altitudes=every)
    full_res = _residuals(full.x, every, None)
    fit_res = np.abs(_residuals(x, FIT_ALTITUDES_FT, None))
    held = tuple(h for h in rows if h not in FIT_ALTITUDES_FT)
    L = [
        "# Seed 004 Table 1 reproduced with the atmosphere and vehicle it implies",
        "",
        "Seed 004 publishes neither its atmosphere nor the RVRTV's mass properties and damping",
        "(reports/seed004_table1.md, with the catalogue RVRTV on the US 1976 atmosphere, differs",
        "from Table 1 by 20–35 %). Everything below is inferred from Table 1 and the text",
        "(seed 004, 'Numerical Analysis': 21,600 ft/s, γ = −20.6°, 180,000 ft, p = 18.85 rad/s,",
        "ballistic coefficient ≈ 1100 lb/ft², −C_mα = 0.353, C_nβ = 0.267 after Eq. 34).",
        "",
        "## Inference (a fit, not a check)",
        "",
        "Six parameters — exponential atmosphere ρ0 e^(−h/H), transverse inertia I = I_Y = I_Z,",
        "χ = I_X/I and the two damping brackets (carried by C_Nα and C_mq with m, C_A of the",
        "catalogue, which only fix W/(C_A S) = 1100 lb/ft²) — fitted by least squares to the",
        "*numerical* λ_s, ω_s of the rows "
        + ", ".join(f"{h / 1e3:.0f}" for h in FIT_ALTITUDES_FT)
        + " kft (8 numbers, max |residual| "
        f"{fit_res.max():.1e}). Straight gravity-free entry, Allen–Eggers speed "
        "(symrv.trajectory.StraightEntry); modes from symrv's derived quartic.",
        "",
        "| inferred | value | evidence |",
        "|---|---|---|",
        f"| scale height H | {H_ft:,.0f} ft | λ, ω at 200/100/50 kft scale as ρ(h); ≈ 23,500 ft |",
        f"| sea-level density ρ0 | {rho0:.5f} slug/ft³ | fixed only by the speed law V(h) "
        "with the printed 1100 lb/ft² (frequencies and damping absorb ρ0 into I, C_Nα, "
        "C_mq); ≈ 0.0027 slug/ft³ |",
        f"| all 14 numerical entries fitted | H = {full.x[0] / FT:,.0f} ft, ρ0 = "
        f"{full.x[1] / SLUG * FT**3:.5f} slug/ft³ | the same atmosphere; max residual "
        f"{np.abs(full_res).max():.1e} (λ {np.abs(full_res[::2]).max():.1e}, ω "
        f"{np.abs(full_res[1::2]).max():.1e}): the model's floor |\n"
        f"| US 1976 instead | max residual {us_res.max():.0%} | the same fit (ballistic "
        "coefficient free instead of H, ρ0) cannot follow the table: not the atmosphere used |",
        f"| I = I_Y = I_Z | {x[2]:.3f} kg·m² ({x[2] / (SLUG * FT**2):.3f} slug·ft²) | "
        "with the printed C_mα, S, d |",
        f"| χ = I_X/I | {x[3]:.4f} | ω_s at 200 kft ≈ −(1−χ)p + … |",
        f"| C_Nα (with C_A = {model.vehicle().aero.CA:.4f}) | {x[4]:.3f} /rad | damping "
        "bracket, see below |",
        f"| C_mq + C_mα̇ (all in C_mq) | {x[5]:.3f} /rad | damping bracket, see below |",
        "",
        "What λ and ω actually depend on (only these are identified; from symrv's pair",
        "coefficients, ft-slug-s, q′ in lb/ft²):",
        "",
        "| combination | value |",
        "|---|---|",
    ]
    for k, v in _combinations(model).items():
        L.append(f"| {k} | {v:.5g} |")
    L += [
        "",
        "## Table 1: printed vs symrv",
        "",
        "'analytic' is symrv's closed form (Eqs. 31–34 derived in symrv.symbolic.modes),",
        "'numerical' the roots of symrv's derived quartic. Residual = symrv/printed − 1;",
        "for ω also the difference Δ in rad/s, the scale that matters because ω_s = ω0 − Δω",
        "is a difference of ≈ 17 rad/s terms. ω is given in Table 1's sign convention",
        "(symrv signs ω_s by Eq. 45: > 0 below resonance; see erratum seed004-table1-omega-sign).",
        "Role: **fit** rows were used for the inference (numerical columns only); "
        "**predicted** rows were not.",
        "",
        "| h [ft] | role | V [ft/s] | ρ [slug/ft³] | λ_p | λ_s analytic: printed | symrv"
        " | res. | λ_s numerical: printed | symrv | res. |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for h, (ex, ap, cond, cf) in rows.items():
        r = T.ROWS[h]
        role = "fit" if h in FIT_ALTITUDES_FT else "predicted"
        L.append(
            f"| {h:,.0f} | {role} | {cond.velocity / FT:,.0f} | "
            f"{cond.density / SLUG * FT**3:.4e} | {cf.lambda_p:.3f} | "
            f"{r['lambda_analytic']} | {ap.lambda_s:.5g} | "
            f"{_rel(ap.lambda_s, r['lambda_analytic'])} | {r['lambda_numerical']} | "
            f"{ex.lambda_s:.5g} | {_rel(ex.lambda_s, r['lambda_numerical'])} |"
        )
    L += [
        "",
        "| h [ft] | role | ω_s analytic: printed | symrv | res. | Δ [rad/s] |"
        " ω_s numerical: printed | symrv | res. | Δ [rad/s] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for h, (ex, ap, _cond, _cf) in rows.items():
        r = T.ROWS[h]
        role = "fit" if h in FIT_ALTITUDES_FT else "predicted"
        wa, we = -ap.omega_s, -ex.omega_s  # Table 1's sign convention
        L.append(
            f"| {h:,.0f} | {role} | {r['omega_analytic']} | {wa:.5g} | "
            f"{_rel(wa, r['omega_analytic'])} | {wa - r['omega_analytic']:+.3f} | "
            f"{r['omega_numerical']} | {we:.5g} | {_rel(we, r['omega_numerical'])} | "
            f"{we - r['omega_numerical']:+.3f} |"
        )
    pred_lam = max(abs(rows[h][0].lambda_s / T.ROWS[h]["lambda_numerical"] - 1) for h in held)
    pred_w = max(abs(-rows[h][0].omega_s - T.ROWS[h]["omega_numerical"]) for h in held)
    L += [
        "",
        f"Held-out rows ({', '.join(f'{h / 1e3:.0f}' for h in held)} kft, numerical "
        f"columns): |λ_s residual| ≤ {pred_lam:.1e}, |Δω_s| ≤ {pred_w:.3f} rad/s. "
        "The residual floor of the model (about 1e-3 in λ, a few 0.01 rad/s in ω, also on the",
        "fitted rows when all 14 numerical entries are fitted) is what is not reproduced: the",
        "paper's trajectory is not exactly an exponential atmosphere with Allen–Eggers speed",
        "(gravity, a tabulated atmosphere, or its integration are candidates; the seed does",
        "not say).",
        "",
        "## Analytic − numerical: the paper's differences vs symrv's",
        "",
        "The analytic and numerical columns share the model, so their difference cancels the",
        "residual floor and tests the closed form alone. |ω_s| analytic − |ω_s| numerical:",
        "",
        "| h [ft] | printed | symrv (approx − exact) | ratio | λ_f rel. (symrv) |"
        " ω_f rel. (symrv) |",
        "|---|---|---|---|---|---|",
    ]
    ratios = {}
    for h, (ex, ap, _c, _f) in rows.items():
        r = T.ROWS[h]
        dp = abs(r["omega_analytic"]) - abs(r["omega_numerical"])
        ds = abs(ap.omega_s) - abs(ex.omega_s)
        ratios[h] = dp / ds if abs(ds) > 1e-4 else float("nan")
        L.append(
            f"| {h:,.0f} | {dp:+.4f} | {ds:+.4f} | "
            f"{'—' if np.isnan(ratios[h]) else f'{ratios[h]:.1f}'} | "
            f"{significant(ap.lambda_f / ex.lambda_f - 1, 1)} | "
            f"{ap.omega_f / ex.omega_f - 1:+.1e} |"
        )
    ex75, ap75 = rows[75e3][0], rows[75e3][1]
    others = [ratios[h] for h in (100e3, 50e3, 25e3, 5e3)]
    lam_agree = max(abs(ap.lambda_s / ex.lambda_s - 1) for ex, ap, _c, _f in rows.values())
    alt75 = -41.701
    L += [
        "",
        f"λ_s: analytic and numerical agree in symrv to {lam_agree:.0e} at every row, as the "
        "paper's",
        "identical columns say ('more than five significant figures'). ω_s: the paper's",
        f"differences are {min(others):.1f}–{max(others):.1f}× symrv's at 100, 50, 25, 5 kft "
        "(the paper's arithmetic or",
        "its Eq. 34 evaluation is not recoverable from the seed) but "
        f"{ratios[75e3]:.0f}× at 75 kft:",
        f"the printed −41.770 lies {abs(ap75.omega_s) - 41.770:+.3f} rad/s from symrv's "
        "analytic value while the",
        f"printed numerical −41.691 lies {abs(ex75.omega_s) - 41.691:+.3f} rad/s from symrv's "
        "exact one. The OCR token is",
        f"'{T.OCR_75KFT_OMEGA_ANALYTIC}'; reading it −41.701 (doubled 7) gives an "
        f"analytic − numerical difference {alt75 - -41.691:+.3f}",
        f"({abs(alt75 + 41.691) / 41.691:.1e}), between the 100 and 50 kft values, as the "
        "smooth growth of the closed form's error requires. Erratum seed004-table1-75kft-omega.",
        "The fast mode is not printed; symrv's ω_f closed form is within the text's 0.04 % "
        "only down to",
        "50 kft (see erratum seed004-omega-f-accuracy).",
        "",
    ]
    return "\n".join(L), {"ratios": ratios, "others": others, "ap75": ap75, "ex75": ex75}


# ---------------------------------------------------------------- item 4: Eq. 42


def band_edges(M: float) -> tuple[float, float]:
    """G₋ < 1 < G₊ where ℓ = 0 has a double root in λ_p², for μ_pμ_y = M.

    Derived from :func:`symrv.symbolic.modes.static_boundary`: the discriminant
    of its Eq. 40 quartic, as a quadratic in λ_p², vanishes at the band edges.
    """
    b = modes_derivation.static_boundary()
    lam, G, mup, muy = b["lambda_p"], b["G"], b["mu_p"], b["mu_y"]
    x = sp.Symbol("x", positive=True)
    quad = sp.expand(b["quartic"].subs(lam**2, x).subs(lam, sp.sqrt(x)))
    disc = sp.numer(sp.together(sp.discriminant(quad, x)))
    disc = sp.expand(disc.subs(muy, sp.Float(M, 30) / mup))
    roots = [complex(r) for r in sp.Poly(sp.numer(sp.together(disc)), G).nroots(n=30)]
    real = sorted(r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0)
    lo = max(r for r in real if r < 1)
    hi = min(r for r in real if r > 1)
    return lo, hi


def _resonance(model: Inferred, vehicle: symrv.Vehicle, which: str) -> float:
    from scipy.optimize import brentq

    traj = model.trajectory(vehicle)

    def f(h):
        cf = modes.critical_frequencies(vehicle, traj.condition(h, T.ROLL_RATE))
        return getattr(cf, which) - 1.0

    return brentq(f, 60e3 * FT, 200e3 * FT, xtol=1e-3)


def band_section(model: Inferred) -> tuple[str, dict]:
    """Item 4: which μ reproduces the quoted Eq. 42 band edges (0.986, 1.014)."""
    edges = T.BAND_EDGES_G
    # the M the quoted edges need: G₊ + 1/G₊ = 2 + M (the derived edges satisfy G₊G₋ = 1)
    need = [e + 1 / e - 2 for e in edges]
    v115 = model.vehicle()
    c = T.AVERAGE_STATIC_SLOPE
    v1 = v115.replace(aero__Cm_alpha=-c, aero__Cn_beta=c)
    cases = {
        "G = 1 (−C_mα = C_nβ = 0.31), at λ_p = 1": (v1, "lambda_p"),
        "G = 1.15, at λ_p = 1 (pitch resonance)": (v115, "lambda_p"),
        "G = 1.15, at λ_y = 1 (yaw resonance)": (v115, "lambda_y"),
    }
    L = [
        "## Item 4: the Eq. 42 band edges G < 0.986, G > 1.014",
        "",
        "Seed 004 (Numerical Analysis) quotes, for the Fig. 4 high-altitude resonance on the",
        "Table-1 trajectory, instability for G < 0.986 and G > 1.014 by Eq. 42. The derived",
        "boundary (ℓ = 0 of symrv's quartic, symrv.symbolic.modes.static_boundary) has its",
        "band edges where the Eq. 40 quadratic in λ_p² has a double root; they satisfy",
        "G₊G₋ = 1, so the quoted edges need μ_pμ_y = G + 1/G − 2 = "
        f"{need[0]:.3e} (from 0.986) / {need[1]:.3e} (from 1.014).",
        "μ_pμ_y is evaluated for the inferred vehicle on the inferred trajectory at the",
        "resonance (μ varies as ρ^½ along the entry):",
        "",
        "| where | h [ft] | μ definition | μ_pμ_y | G₋ | G₊ | reproduces 0.986 / 1.014 |",
        "|---|---|---|---|---|---|---|",
    ]
    found = {}
    for label, (veh, which) in cases.items():
        h = _resonance(model, veh, which)
        cond = model.trajectory(veh).condition(h, T.ROLL_RATE)
        cf = modes.critical_frequencies(veh, cond)
        co = linear_model(veh, cond).coefficients
        kp = (veh.Iz - veh.Ix) / veh.Iy
        ky = (veh.Iy - veh.Ix) / veh.Iz
        # candidate normalisations of the damping ratio
        defs = {
            "Eq. 17–18 (symrv)": cf.mu_p * cf.mu_y,
            "total damping A/ω_a (001's μ = 2ζ)": (co["A_alpha"] / (np.sqrt(kp) * cf.p_crp))
            * (co["A_beta"] / (np.sqrt(ky) * cf.p_cry)),
            "2 × Eq. 17–18 (E_α = 2p k_p p_crp μ_p)": 4 * cf.mu_p * cf.mu_y,
        }
        for name, M in defs.items():
            lo, hi = band_edges(M)
            ok = (round(lo, 3), round(hi, 3)) == edges
            found[(label, name)] = (h / FT, M, lo, hi, ok)
            L.append(
                f"| {label} | {h / FT:,.0f} | {name} | {M:.3e} | {lo:.4f} | {hi:.4f} | "
                f"{'**yes**' if ok else 'no'} |"
            )
    key = ("G = 1 (−C_mα = C_nβ = 0.31), at λ_p = 1", "Eq. 17–18 (symrv)")
    ratio = np.mean(need) / found[key][1]

    def twice(plane: str) -> str:
        label = next(k for k in cases if f"({plane} resonance)" in k)
        _, _, lo, hi, _ = found[(label, "2 × Eq. 17–18 (E_α = 2p k_p p_crp μ_p)")]
        return f"{lo:.3f}/{hi:.3f}"

    L += [
        "",
        "The project's μ_pμ_y (Eqs. 17–18 as derived; the total-damping form agrees with it",
        "to 1 %) is, anywhere between the resonances, a quarter to a third of what the",
        f"quoted edges need (ratio {ratio:.2f} at the G = 1 resonance): it gives edges "
        f"{found[key][2]:.3f} / {found[key][3]:.3f}.",
        "A damping ratio twice Eq. 17–18's — the normalisation (1 − λ²) + 2iμλ, i.e.",
        "E_α = 2p k_p p_crp μ_p instead of Eq. 10's p k_p p_crp μ_p — reproduces the quoted",
        "0.986 / 1.014 at the resonance of the G = 1 vehicle with the paper's average slope",
        "0.31 (the reference curve of Fig. 4); evaluated instead at the G = 1.15 vehicle's",
        f"pitch or yaw resonance it gives {twice('pitch')} or {twice('yaw')}, so the text's",
        "numbers need the doubled μ near the G = 1 resonance. Eq. 40 with Eq. 10's μ",
        "(what the seed prints) cannot give them for this vehicle: the quoted edges need a",
        "μ_pμ_y about four",
        "times the printed definition's. The conclusion rests on the damping bracket fitted",
        "from Table 1's λ_s (μ_pμ_y ∝ E_α²); the factor 4 is far outside that fit's",
        "residual floor (≈ 1e-3).",
        "",
    ]
    return "\n".join(L), {"found": found, "need": need, "ratio": ratio}


def run(ctx: ReportContext) -> None:
    """Write seed004_table1_printed.md and its errata."""
    model = fit()
    us = fit("us1976")
    text, info = table(model, us)
    band_text, band = band_section(model)
    ctx.write_text(
        "seed004_table1_printed.md",
        text + "\n" + band_text,
        title="Table 1 reproduced with the inferred atmosphere and vehicle",
        group=GROUP,
        description=(
            "exponential atmosphere (H ≈ 23,500 ft, ρ0 ≈ 0.0027 slug/ft³), inertia and damping "
            "brackets fitted to four rows of Table 1; the other printed entries predicted; "
            "the Eq. 42 band edges and the μ they need"
        ),
    )
    ap75, ex75 = info["ap75"], info["ex75"]
    ctx.add_erratum(
        Erratum(
            key="seed004-table1-75kft-omega",
            source="seed 004 Table 1, 75,000 ft, analytical ω_s",
            printed=f"−41.770 (OCR '{T.OCR_75KFT_OMEGA_ANALYTIC}')",
            derived=f"{-ap75.omega_s:.3f} (symrv closed form on the inferred vehicle; exact "
            f"{-ex75.omega_s:.3f})",
            evidence=(
                "the printed analytic − numerical difference at 75 kft is "
                f"{info['ratios'][75e3]:.0f}× symrv's, against {min(info['others']):.1f}–"
                f"{max(info['others']):.1f}× at 100, 50, 25 and 5 kft, and it breaks the "
                "monotone growth of the closed form's error with decreasing altitude ("
                + ", ".join(
                    f"{abs(abs(r[2]) / abs(r[4]) - 1):.1e}" for r in T.TABLE1 if r[0] <= 100e3
                )
                + " as printed, 100 → 5 kft); "
                "the numerical entry −41.691 and λ_s at 75 kft fit the neighbouring rows. "
                "Reading the token as −41.701 (a doubled 7) restores the trend."
            ),
        )
    )
    key = ("G = 1 (−C_mα = C_nβ = 0.31), at λ_p = 1", "Eq. 17–18 (symrv)")
    h, M, lo, hi, _ = band["found"][key]
    ctx.add_erratum(
        Erratum(
            key="seed004-eq42-band-edges-mu",
            source="seed 004, Numerical Analysis: Eq. 42 'predicts the vehicle to be unstable "
            "for G < 0.986 and G > 1.014' (Fig. 4 resonance)",
            printed=f"G₋ = 0.986, G₊ = 1.014, i.e. μ_pμ_y ≈ {np.mean(band['need']):.2e}",
            derived=f"G₋ = {lo:.3f}, G₊ = {hi:.3f} with Eqs. 17–18's μ (μ_pμ_y = {M:.2e} at "
            f"the resonance, {h:,.0f} ft, inferred vehicle)",
            evidence=(
                f"the quoted edges need μ_pμ_y {band['ratio']:.1f}× Eq. 17–18's; a μ twice "
                "Eq. 17–18's (damping-ratio normalisation (1−λ²) + 2iμλ, E_α = 2p k_p p_crp "
                "μ_p) reproduces 0.986 / 1.014 to the printed digits; the printed Eq. 10 and "
                "Eq. 40 use the single μ, so the text's numbers and its equations disagree by "
                "that factor (reports/seed004_table1_printed.md)."
            ),
        )
    )
