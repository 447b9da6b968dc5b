"""Every symbol of the symbolic model, defined once, with its LaTeX and unit.

The glossary is the single place where a physical quantity gets its SymPy
symbol.  Modules ask for symbols by name (``SYM.Cm_alpha``) so that every
derived expression speaks the same language, and :mod:`symrv.report.latex` prints
them with the LaTeX given here.

Conventions (seeds 001, 002, 004; docs/api.md)
------------------------------------------------------
* Body axes X (roll), Y, Z at the centre of gravity, parallel to the
  geometric axes.  Rates p, q, r about X, Y, Z.
* ``alpha = w/V`` and ``beta = v/V``: the components of the complex angle of
  attack ``xi = beta + i alpha``.
* Static stability: ``Cm_alpha < 0`` and ``Cn_beta > 0``.  Force slopes
  ``CY_beta``, ``CZ_alpha`` are negative (``-CN_alpha`` for a symmetric body).
* Products of inertia ``J = +∫xy dm``; the inertia tensor has ``-J`` off the
  diagonal.
* ``y_cg, z_cg``: position of the c.g. relative to the geometric axis.
* Rate derivatives are per ``(q d / 2V)`` etc.

Bookkeeping tags
----------------
The reductions of :mod:`symrv.symbolic.reduce` make "neglecting small terms"
an explicit step.  Each small effect is multiplied by a tag symbol at the
place where it enters the model; the truncation then keeps terms up to a
stated total order in the tags and finally sets every tag to one.

``eps``
    Aerodynamic rate terms: the translational lift and drag-deceleration
    terms ``q'S C/(mV)``, the damping and Magnus moments ``q'S d^2 C/(2VI)``
    and the roll acceleration ``pdot``.  Small against the pitch frequency.
``eta``
    Asymmetries: ``Cm0, Cn0, CY0, CZ0, Cl0``, ``y_cg, z_cg``, ``Jxy, Jxz``.
``sigma``
    Small structural coupling ``Jyz`` (seed 004 keeps it to first order).
``amp``
    Amplitude of the angular motion (alpha, beta and their rates).
``tau``
    Lateral inertia ``m_r rho_b^2`` of a ball in a race (thesis Ch. IV):
    the ``I_yz`` and ``I_Y ≠ I_Z`` terms behind the thesis's ``alpha_c``,
    ``beta_c`` corrections.
"""

from __future__ import annotations

__all__ = [
    "GLOSSARY",
    "SYM",
    "SymbolInfo",
    "amplification_symbols",
    "characteristic_root",
    "flap_symbols",
    "latex_names",
    "pair_symbols",
    "quartic_symbols",
    "ratio_symbols",
    "roll_oscillation_symbols",
    "roll_ratio_symbols",
    "structure_symbols",
    "tags",
    "trim_working_symbols",
]

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class SymbolInfo:
    """One entry of the glossary.

    Parameters
    ----------
    name : str
        Python name and SymPy symbol name.
    latex : str
        LaTeX used when printing derived equations.
    unit : str
        SI unit ("1" for dimensionless).
    description : str
        What the symbol means and where it comes from.
    positive : bool
        Whether the symbol is declared positive to SymPy.
    real : bool
        Whether the symbol is declared real to SymPy.
    """

    name: str
    latex: str
    unit: str
    description: str
    positive: bool = False
    real: bool = True

    def symbol(self) -> sp.Symbol:
        """Return the SymPy symbol with the declared assumptions."""
        if self.positive:
            return sp.Symbol(self.name, positive=True)
        return sp.Symbol(self.name, real=self.real)


_ENTRIES: tuple[SymbolInfo, ...] = (
    # --- mass properties -------------------------------------------------
    SymbolInfo("m", "m", "kg", "vehicle mass", positive=True),
    SymbolInfo("Ix", "I_X", "kg*m**2", "axial moment of inertia", positive=True),
    SymbolInfo("Iy", "I_Y", "kg*m**2", "pitch moment of inertia", positive=True),
    SymbolInfo("Iz", "I_Z", "kg*m**2", "yaw moment of inertia", positive=True),
    SymbolInfo("I", "I", "kg*m**2", "lateral moment of inertia, I = I_Y = I_Z", positive=True),
    SymbolInfo("Jxy", "J_{XY}", "kg*m**2", "product of inertia +∫xy dm"),
    SymbolInfo("Jxz", "J_{XZ}", "kg*m**2", "product of inertia +∫xz dm"),
    SymbolInfo("Jyz", "J_{YZ}", "kg*m**2", "product of inertia +∫yz dm"),
    SymbolInfo("y_cg", "y_{cg}", "m", "c.g. position along +Y_g from the geometric axis"),
    SymbolInfo("z_cg", "z_{cg}", "m", "c.g. position along +Z_g from the geometric axis"),
    # --- geometry and flight condition ------------------------------------
    SymbolInfo("d", "d", "m", "reference length (base diameter)", positive=True),
    SymbolInfo("S", "S", "m**2", "reference area", positive=True),
    SymbolInfo("rho", r"\rho", "kg/m**3", "air density", positive=True),
    SymbolInfo("V", "V", "m/s", "air-relative speed of the c.g.", positive=True),
    SymbolInfo("qbar", "q'", "Pa", "dynamic pressure rho V^2/2", positive=True),
    # --- aerodynamic coefficients (Aero) ----------------------------------
    SymbolInfo("CA", "C_A", "1", "axial-force coefficient"),
    SymbolInfo("CY_beta", r"C_{Y_\beta}", "1/rad", "side-force slope (< 0)"),
    SymbolInfo("CZ_alpha", r"C_{Z_\alpha}", "1/rad", "Z-force slope (< 0)"),
    SymbolInfo("CN_alpha", r"C_{N_\alpha}", "1/rad", "normal-force slope (> 0)"),
    SymbolInfo("Cm_alpha", r"C_{m_\alpha}", "1/rad", "pitch-moment slope (< 0 stable)"),
    SymbolInfo("Cn_beta", r"C_{n_\beta}", "1/rad", "yaw-moment slope (> 0 stable)"),
    SymbolInfo("Cm_q", r"C_{m_q}", "1/rad", "pitch damping per q d/2V"),
    SymbolInfo("Cn_r", r"C_{n_r}", "1/rad", "yaw damping per r d/2V"),
    SymbolInfo("Cm_alphadot", r"C_{m_{\dot\alpha}}", "1/rad", "pitch damping per alphadot d/2V"),
    SymbolInfo("Cn_betadot", r"C_{n_{\dot\beta}}", "1/rad", "yaw damping per betadot d/2V"),
    SymbolInfo("Cm_p_beta", r"C_{m_{p\beta}}", "1/rad**2", "Magnus pitch moment per (pd/2V) beta"),
    SymbolInfo("Cn_p_alpha", r"C_{n_{p\alpha}}", "1/rad**2", "Magnus yaw moment per (pd/2V) alpha"),
    SymbolInfo("Cl_p", r"C_{l_p}", "1/rad", "roll damping per p d/2V"),
    SymbolInfo("Cl0", r"C_{l_0}", "1", "roll-moment asymmetry"),
    SymbolInfo("Cm0", r"C_{m_0}", "1", "pitch-moment asymmetry at zero incidence"),
    SymbolInfo("Cn0", r"C_{n_0}", "1", "yaw-moment asymmetry at zero incidence"),
    SymbolInfo("CY0", r"C_{Y_0}", "1", "side-force asymmetry"),
    SymbolInfo("CZ0", r"C_{Z_0}", "1", "Z-force asymmetry"),
    # --- state ---------------------------------------------------------------
    SymbolInfo("u", "u", "m/s", "body-axis velocity along X"),
    SymbolInfo("v", "v", "m/s", "body-axis velocity along Y"),
    SymbolInfo("w", "w", "m/s", "body-axis velocity along Z"),
    SymbolInfo("p", "p", "rad/s", "roll rate"),
    SymbolInfo("q", "q", "rad/s", "pitch rate"),
    SymbolInfo("r", "r", "rad/s", "yaw rate"),
    SymbolInfo("udot", r"\dot u", "m/s**2", "d u / d t"),
    SymbolInfo("vdot", r"\dot v", "m/s**2", "d v / d t"),
    SymbolInfo("wdot", r"\dot w", "m/s**2", "d w / d t"),
    SymbolInfo("pdot", r"\dot p", "rad/s**2", "roll acceleration"),
    SymbolInfo("qdot", r"\dot q", "rad/s**2", "pitch acceleration"),
    SymbolInfo("rdot", r"\dot r", "rad/s**2", "yaw acceleration"),
    SymbolInfo("alpha", r"\alpha", "rad", "angle of attack, w/V"),
    SymbolInfo("beta", r"\beta", "rad", "sideslip angle, v/V"),
    SymbolInfo("alphadot", r"\dot\alpha", "rad/s", "d alpha / d t"),
    SymbolInfo("betadot", r"\dot\beta", "rad/s", "d beta / d t"),
    SymbolInfo("alphaddot", r"\ddot\alpha", "rad/s**2", "d^2 alpha / d t^2"),
    SymbolInfo("betaddot", r"\ddot\beta", "rad/s**2", "d^2 beta / d t^2"),
    SymbolInfo("xi", r"\xi", "rad", "complex angle of attack beta + i alpha", real=False),
    SymbolInfo("xidot", r"\dot\xi", "rad/s", "d xi / d t", real=False),
    SymbolInfo("xiddot", r"\ddot\xi", "rad/s**2", "d^2 xi / d t^2", real=False),
    SymbolInfo("xibar", r"\xi^*", "rad", "complex conjugate of xi", real=False),
    SymbolInfo("xibardot", r"\dot\xi^*", "rad/s", "d xi* / d t", real=False),
    SymbolInfo("xibarddot", r"\ddot\xi^*", "rad/s**2", "d^2 xi* / d t^2", real=False),
    # --- trajectory state and Earth (full flight equations) ---------------------
    SymbolInfo("x_E", "x_E", "m", "c.g. position, first Earth axis (north, or Earth-centred X)"),
    SymbolInfo("y_E", "y_E", "m", "c.g. position, second Earth axis (east, or Earth-centred Y)"),
    SymbolInfo("z_E", "z_E", "m", "c.g. position, third Earth axis (down, or Earth-centred Z)"),
    SymbolInfo("e0", "e_0", "1", "attitude quaternion, scalar part (body to Earth axes)"),
    SymbolInfo("e1", "e_1", "1", "attitude quaternion, first vector component"),
    SymbolInfo("e2", "e_2", "1", "attitude quaternion, second vector component"),
    SymbolInfo("e3", "e_3", "1", "attitude quaternion, third vector component"),
    SymbolInfo("g0", "g_0", "m/s**2", "uniform gravity of the flat Earth", positive=True),
    SymbolInfo("mu_E", r"\mu_E", "m**3/s**2", "Earth's gravitational parameter", positive=True),
    SymbolInfo("R_E", "R_E", "m", "Earth's radius (altitude datum)", positive=True),
    SymbolInfo("k_q", "k_q", "1/s", "quaternion norm-control gain", positive=True),
    SymbolInfo("M_X", "M_X", "N*m", "external roll moment about the c.g."),
    SymbolInfo("M_Y", "M_Y", "N*m", "external pitch moment about the c.g."),
    SymbolInfo("M_Z", "M_Z", "N*m", "external yaw moment about the c.g."),
    # --- bookkeeping tags ------------------------------------------------------
    SymbolInfo("eps", r"\varepsilon", "1", "tag: aerodynamic rate terms"),
    SymbolInfo("eta", r"\eta", "1", "tag: asymmetries"),
    SymbolInfo("sigma", r"\sigma", "1", "tag: small product of inertia Jyz"),
    SymbolInfo("amp", "a", "1", "tag: amplitude of the angular motion"),
    # --- mass in a circular race (thesis Ch. IV, App. A) -----------------------
    SymbolInfo("m_b", "m_b", "kg", "ball (point-mass) mass", positive=True),
    SymbolInfo(
        "x_b", "x_b", "m", "race station along +X from the vehicle c.g. (thesis x; < 0 aft)"
    ),
    SymbolInfo(
        "rho_b",
        r"\rho_b",
        "m",
        "race radius about the X axis through the vehicle c.g.",
        positive=True,
    ),
    SymbolInfo(
        "h_b", "h_b", "N*s", "viscous race damping: tangential force -h_b phidot_b on the ball"
    ),
    SymbolInfo("phi_b", r"\varphi_b", "rad", "ball angle in the race, from +Y toward +Z"),
    SymbolInfo("phidot_b", r"\dot\varphi_b", "rad/s", "ball rate relative to the body"),
    SymbolInfo("phiddot_b", r"\ddot\varphi_b", "rad/s**2", "ball angular acceleration"),
    SymbolInfo("m_t", "m_t", "kg", "total mass m + m_b (vehicle and ball)", positive=True),
    SymbolInfo("m_r", r"m_r", "kg", "reduced mass m m_b/(m + m_b) (thesis m)", positive=True),
    SymbolInfo("Fb_x", "F_b^x", "N", "race force on the ball along X"),
    SymbolInfo("Fb_n", "F_b^n", "N", "race force on the ball along the race radius n"),
    SymbolInfo("Fb_t", "F_b^t", "N", "race force on the ball along the race tangent t"),
    SymbolInfo("F_X", "F_X", "N", "external (aerodynamic) force along X"),
    SymbolInfo("F_Y", "F_Y", "N", "external (aerodynamic) force along Y"),
    SymbolInfo("F_Z", "F_Z", "N", "external (aerodynamic) force along Z"),
    SymbolInfo("tau", r"\tau", "1", "tag: lateral inertia m_r rho_b^2 of a ball in the race"),
)

GLOSSARY: dict[str, SymbolInfo] = {e.name: e for e in _ENTRIES}


class _Symbols:
    """Attribute access to the glossary's SymPy symbols (created once)."""

    def __init__(self) -> None:
        self._cache = {name: info.symbol() for name, info in GLOSSARY.items()}

    def __getattr__(self, name: str) -> sp.Symbol:
        try:
            return self.__dict__["_cache"][name]
        except KeyError:
            raise AttributeError(f"no symbol {name!r} in the glossary") from None

    def __getitem__(self, name: str) -> sp.Symbol:
        return getattr(self, name)

    def all(self) -> dict[str, sp.Symbol]:
        """Return a copy of the name → symbol mapping."""
        return dict(self._cache)


SYM = _Symbols()


def _named(names: str, **assumptions: bool) -> dict[str, sp.Symbol]:
    """Name → symbol of each space-separated name, all with the same assumptions.

    Parameters
    ----------
    names : str
        Symbol names separated by white space (no :func:`sympy.symbols` ranges).
    **assumptions : bool
        SymPy assumptions of every symbol (``real=True``, ``positive=True``, ...).

    Returns
    -------
    dict
        Name → :class:`sympy.Symbol`, in the order of ``names``.
    """
    return {name: sp.Symbol(name, **assumptions) for name in names.split()}


def ratio_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the ratio form: ``lam, mu, alpha_TR, beta_TR, delta_alpha, delta_beta``.

    Seed 001 Eqs. 3–5 notation.

    Returns
    -------
    dict
        Name → symbol (``lam`` positive; the others real).
    """
    return {
        "lam": sp.Symbol("lam", positive=True),
        **_named("mu alpha_TR beta_TR delta_alpha delta_beta", real=True),
    }


def tags() -> tuple[sp.Symbol, sp.Symbol, sp.Symbol, sp.Symbol]:
    """Return the bookkeeping tags ``(eps, eta, sigma, amp)`` (see the module, docs/api.md).

    Returns
    -------
    tuple of sympy.Symbol
        The four tags.
    """
    return SYM.eps, SYM.eta, SYM.sigma, SYM.amp


def latex_names() -> dict[sp.Symbol, str]:
    """Return the symbol → LaTeX mapping for :func:`sympy.latex` (docs/api.md names).

    Returns
    -------
    dict
        SymPy symbol → LaTeX string.
    """
    return {SYM[name]: info.latex for name, info in GLOSSARY.items()}


# ---------------------------------------------------------------------------
# Symbols of the derived forms (not physical quantities of the glossary)
# ---------------------------------------------------------------------------
def pair_symbols() -> dict[str, sp.Symbol]:
    """Plain symbols ``A_alpha`` … ``F_beta`` for seed 004's pair coefficients.

    The coefficients of ``α̈ + A_α α̇ + B_α α + C_α β̈ + D_α β̇ + E_α β = F_α``
    and of its ``β`` partner (seed 004 Eqs. 1–2), in the order ``A`` … ``F``
    of the ``α`` row, then of the ``β`` row.

    Returns
    -------
    dict
        Name → symbol (no assumptions).

    Examples
    --------
    >>> from symrv.symbolic.symbols import pair_symbols
    >>> list(pair_symbols())[:3]
    ['A_alpha', 'B_alpha', 'C_alpha']
    """
    return {f"{k}_{ax}": sp.Symbol(f"{k}_{ax}") for ax in ("alpha", "beta") for k in "ABCDEF"}


def characteristic_root() -> sp.Symbol:
    """The root ``m`` of the characteristic quartic (seed 004 Eq. 7), ``m_root``.

    Returns
    -------
    sympy.Symbol
        ``m_root`` (no assumptions: the roots are complex).
    """
    return sp.Symbol("m_root")


def roll_ratio_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the roll-rate-ratio equation (thesis Eq. 3-2): ``lam``, ``pcr_rate``.

    Returns
    -------
    dict
        ``lam`` (``λ = p/p_cr``, positive; the ``lam`` of :func:`ratio_symbols`)
        and ``pcr_rate`` (``ṗ_cr/p_cr``, 1/s, real).
    """
    return {"lam": sp.Symbol("lam", positive=True), "pcr_rate": sp.Symbol("pcr_rate", real=True)}


def amplification_symbols() -> dict[str, sp.Symbol]:
    """Symbols of Glover's dimensionless roll amplification (seed 000 Eqs. 10–18).

    Returns
    -------
    dict
        ``B_over_E`` (``B/E = λ²``, non-negative), ``D``, ``cot_psi0``,
        ``sign`` (Glover's ``±``), ``k = ±D cot ψ_0`` (real), ``x = (B/E)^½``
        (positive), and the real working symbols ``a0``, ``b0`` (a trim
        ``β + iα``) and ``u_``, ``v_`` (a complex factor ``u + iv``).
    """
    return {
        "B_over_E": sp.Symbol("B_over_E", nonnegative=True),
        **_named("D cot_psi0 sign k", real=True),
        "x": sp.Symbol("x", positive=True),
        **_named("a0 b0 u_ v_", real=True),
    }


def roll_oscillation_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the torque-free roll oscillation of ``I_Y ≠ I_Z`` (seed 000 Eqs. 19–21).

    Returns
    -------
    dict
        ``t``, ``tau`` (time and integration variable, real), ``p_i``
        (initial roll rate, real), ``R`` (lateral rate, positive), ``I_X``,
        ``I_Y``, ``I_Z`` (positive), ``Delta_I`` (real) and its tag
        ``epsilon``, the rates ``p, q, r`` (real), their derivatives ``pdot,
        qdot, rdot`` and ``w`` (a positive coning rate).
    """
    return {
        **_named("t tau p_i", real=True),
        **_named("R I_X I_Y I_Z", positive=True),
        "Delta_I": sp.Symbol("Delta_I", real=True),
        "epsilon": sp.Symbol("epsilon"),
        **_named("p q r", real=True),
        **_named("pdot qdot rdot"),
        "w": sp.Symbol("w", positive=True),
    }


def trim_working_symbols() -> dict[str, sp.Symbol]:
    """Working symbols of the trim derivations (seed 001 Eqs. 3–5, seed 004 Ref. 7).

    Returns
    -------
    dict
        ``p_pos`` (``p > 0``), ``mCma`` (``−C_mα > 0``), ``dI`` (``I − I_X >
        0``), all positive, for the ratio form; ``a_T``, ``b_T`` (no
        assumptions), the unknowns ``α_T``, ``β_T`` of the pair's static part.
    """
    return {**_named("p_pos mCma dI", positive=True), **_named("a_T b_T")}


def quartic_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the seed 004 mode derivations (Eqs. 8–42).

    Returns
    -------
    dict
        The quartic's coefficients ``z, c, f, k, l`` and the depressed
        quartic's ``Lambda, Q, Gamma`` (no assumptions); ``tau``, the damping
        tag (no assumptions); ``lambda_p, G, mu_p, mu_y, p_crp, k_p, k_y``
        (the critical-roll-rate ratios, positive) and ``x`` (``λ_p²``,
        positive).
    """
    return {
        **_named("z c f k l Lambda Q Gamma tau"),
        **_named("lambda_p G mu_p mu_y p_crp k_p k_y x", positive=True),
    }


def structure_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the ratio-level ball and flap equations (thesis 4-24..4-33, App. C).

    Used by :mod:`symrv.symbolic.ball_race` and :mod:`symrv.symbolic.flap`.

    Returns
    -------
    dict
        ``lam``, ``mu`` (:func:`ratio_symbols`); ``beta_T``, ``alpha_T``
        (resident trim at ``λ``, 4-25/4-26); ``H``; ``K`` (4-23); ``N``,
        ``theta_p`` (``θ'``, 4-28/5-1); ``omega2`` (``ω² = F|_{p=0}``);
        ``E_R``, ``E_I`` (``E``); ``c_h`` (race damping per unit reduced
        mass); ``rho_b`` (race radius); ``s`` (Laplace variable); ``phi``
        (ball angle); ``C_Tf``, ``phi_f``, ``N_f`` (flap, App. C);
        ``beta_TR``, ``alpha_TR`` (``θ_T (C + iD)``), ``h_a``, ``h_b``
        (``h_0 = h_a + h_b λ²``).

    Examples
    --------
    >>> from symrv.symbolic.symbols import structure_symbols
    >>> y = structure_symbols()
    >>> y["lam"], y["lam"].is_positive, y["phi"].name
    (lam, True, 'phi_b')
    """
    r = ratio_symbols()
    return {
        "lam": r["lam"],
        "mu": r["mu"],
        "beta_TR": r["beta_TR"],
        "alpha_TR": r["alpha_TR"],
        "rho_b": SYM.rho_b,
        "phi": SYM.phi_b,
        "s": sp.Symbol("s"),
        **_named("omega2 c_h", positive=True),
        **_named("beta_T alpha_T H K N theta_p E_R E_I C_Tf phi_f N_f h_a h_b", real=True),
    }


def flap_symbols() -> tuple[sp.Symbol, sp.Symbol]:
    """Return the flap moment ``C_Mf`` and its phase ``phi_f`` (thesis App. C, Eq. C-1).

    Returns
    -------
    tuple of sympy.Symbol
        ``(C_Mf, phi_f)``, both real.
    """
    return sp.Symbol("C_Mf", real=True), sp.Symbol("phi_f", real=True)
