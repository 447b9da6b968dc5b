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
* Seed 003 (Brunk 1963, large angles) keeps its own notation where its
  quantities are not those above: the moments at α = 90° (``CM_pi2``,
  ``CMp_pi2``, ``Cnr``, ``CMq``, ``CMpr``, ``CMzo``, the spellings of
  :class:`symrv.autorotation.LargeAngleMoments`, not the small-angle
  ``Cm_alpha``, ``Cn_r``, ``Cm_q``) and the rates about the non-rolling
  fixed-plane axes (``q_fp``, ``r_fp``).  Its ``V``, ``p``, ``It``, ``I_X`` are
  the glossary's (:func:`fixed_plane_symbols`).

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
    "compiled_parameter_symbols",
    "fixed_plane_symbols",
    "fixed_plane_working_symbols",
    "flap_symbols",
    "latex_names",
    "pair_symbols",
    "quartic_symbols",
    "ratio_symbols",
    "roll_oscillation_symbols",
    "roll_ratio_symbols",
    "strip_theory_symbols",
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
    real : bool or None
        Whether the symbol is declared real to SymPy; ``None`` declares
        nothing (an unknown of a solve, a root of a polynomial).
    """

    name: str
    latex: str
    unit: str
    description: str
    positive: bool = False
    real: bool | None = True

    def symbol(self) -> sp.Symbol:
        """Return the SymPy symbol with the declared assumptions."""
        if self.positive:
            return sp.Symbol(self.name, positive=True)
        if self.real is None:
            return sp.Symbol(self.name)
        return sp.Symbol(self.name, real=self.real)


_ENTRIES: tuple[SymbolInfo, ...] = (
    # --- mass properties -------------------------------------------------
    SymbolInfo("m", "m", "kg", "vehicle mass", positive=True),
    SymbolInfo("Ix", "I_X", "kg*m**2", "axial moment of inertia", positive=True),
    SymbolInfo("Iy", "I_Y", "kg*m**2", "pitch moment of inertia", positive=True),
    SymbolInfo("Iz", "I_Z", "kg*m**2", "yaw moment of inertia", positive=True),
    SymbolInfo("It", "I", "kg*m**2", "transverse moment of inertia, I = I_Y = I_Z", positive=True),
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
    # --- ratio forms (seed 001 Eqs. 3-5; thesis Ch. III-IV, App. C) -------------
    SymbolInfo("lam", r"\lambda", "1", "roll-rate ratio p/p_cr (seed 001 Eq. 5)", positive=True),
    SymbolInfo("mu", r"\mu", "1", "damping parameter of the ratio form (seed 001 Eq. 5)"),
    SymbolInfo(
        "theta_p",
        r"\theta'",
        "rad",
        "signed trim at a ball equilibrium, beta + i alpha = theta' e^(i phi)",
    ),
    SymbolInfo(
        "omega2",
        r"\omega^2",
        "1/s**2",
        "omega^2 = F at p = 0 of the angle equation thetaddot + E thetadot + F theta",
        positive=True,
    ),
    SymbolInfo("E_R", "E_R", "1/s", "real part of the damping coefficient E of that equation"),
    SymbolInfo("E_I", "E_I", "1/s", "imaginary part of the damping coefficient E"),
    SymbolInfo(
        "c_h", "c_h", "m/s", "race damping per unit reduced mass, h_b/m_r (4-22)", positive=True
    ),
    # --- flap (thesis App. C) ------------------------------------------------------
    SymbolInfo("m_f", "m_{f}", "kg", "flap mass (in place of the ball's m_b)", positive=True),
    SymbolInfo(
        "rho_g",
        r"\rho_{g}",
        "m",
        "flap radius of gyration about X (in place of the ball's race radius rho_b)",
        positive=True,
    ),
    SymbolInfo(
        "rho_f", r"\rho_{f}", "m", "radius of the flap surface's normal force (C-6)", positive=True
    ),
    SymbolInfo(
        "C_Nf", "C_{Nf}", "1/rad", "flap surface normal-force coefficient, > 0 into the wind (C-6)"
    ),
    # --- time, attitude and flight path (seed 003) ---------------------------------
    SymbolInfo("t", "t", "s", "time"),
    SymbolInfo("psi", r"\psi", "rad", "azimuth of the body axis about the vertical (Euler angle)"),
    SymbolInfo(
        "theta",
        r"\theta",
        "rad",
        "elevation of the body axis above the horizontal, nose up; alpha = pi/2 + theta "
        "in vertical descent (seed 003), alpha = theta - gamma in the planar re-entry",
    ),
    SymbolInfo("psidot", r"\dot\psi", "rad/s", "azimuth rate d psi / d t"),
    SymbolInfo("h", "h", "m", "altitude (planar re-entry)"),
    SymbolInfo("gamma", r"\gamma", "rad", "flight-path angle, negative down (planar re-entry)"),
    # --- fixed-plane two-moment theory (seed 003, Brunk 1963) ----------------------
    # Its own notation: the moments at alpha = 90 deg in non-rolling axes.  V, p, I,
    # Ix are the glossary's (the same quantities, the same assumptions).
    SymbolInfo(
        "K_fp",
        "K",
        "1/s**2",
        "Brunk's K = rho V^2 S d/(2 I), so that q'S d = I K",
        positive=True,
    ),
    SymbolInfo("L_fp", "L", "s", "Brunk's L = d/(2 V), so that p d/2V = L p", positive=True),
    SymbolInfo(
        "q_fp",
        "q",
        "rad/s",
        "pitch rate about the fixed-plane (non-rolling) y axis, thetadot; not the body-axis "
        "q, from which it differs by the roll angle phi",
    ),
    SymbolInfo(
        "r_fp",
        "r",
        "rad/s",
        "yaw rate about the fixed-plane z axis, psidot cos theta; not the body-axis r",
    ),
    SymbolInfo("qdot_fp", r"\dot q", "rad/s**2", "d q_fp / d t (an unknown)", real=None),
    SymbolInfo("rdot_fp", r"\dot r", "rad/s**2", "d r_fp / d t (an unknown)", real=None),
    # (sin theta)^2 printed as \sin\theta^{2} would read sin(theta^2): hence the parentheses
    SymbolInfo("sin_theta", r"(\sin\theta)", "1", "sin theta of a steady spin, as a variable"),
    SymbolInfo(
        "cos_theta",
        r"(\cos\theta)",
        "1",
        "cos theta of a steady spin, as a variable (> 0: |theta| < pi/2)",
        positive=True,
    ),
    SymbolInfo(
        "lambda_fp",
        r"\lambda",
        "1/s",
        "root of the characteristic cubic of the linearised fixed-plane equations",
        real=None,
    ),
    SymbolInfo(
        "eps_fp",
        r"\epsilon",
        "1",
        "tag: small theta_s, K and Ix of the approximate cubic roots (seed 003 Eqs. 7-8)",
        positive=True,
    ),
    SymbolInfo(
        "CM_pi2",
        r"C_{M\pi/2}",
        "1",
        "pitching moment at alpha = 90 deg, > 0 nose up (Brunk's C_M pi/2; not Cm_alpha)",
    ),
    SymbolInfo(
        "CMp_pi2",
        r"C_{Mp\pi/2}",
        "1/rad",
        "Magnus moment at alpha = 90 deg per p d/2V, > 0 for a classical Magnus force "
        "ahead of the c.g. (its yawing moment about z is -C_Mp pi/2 p d/2V)",
    ),
    SymbolInfo(
        "Cnr",
        "C_{nr}",
        "1/rad",
        "yaw damping at alpha = 90 deg per r_fp d/2V (< 0); not the small-angle Cn_r",
    ),
    SymbolInfo(
        "CMq",
        "C_{Mq}",
        "1/rad",
        "pitch damping at alpha = 90 deg per q_fp d/2V (< 0); not the small-angle Cm_q",
    ),
    SymbolInfo(
        "CMpr", "C_{Mpr}", "1/rad**2", "pitching moment per (p d/2V)(r_fp d/2V) at alpha = 90 deg"
    ),
    SymbolInfo("CMzo", "C_{Mzo}", "1", "fixed-plane yawing moment of a flap (Brunk's C_Mzo)"),
    SymbolInfo(
        "mu_fp",
        r"\mu",
        "1",
        "similarity (density) parameter K L^2 = rho S d^3/(8 I); not the mu of the ratio form",
    ),
    SymbolInfo("phat", r"\hat p", "rad", "nondimensional roll rate p d/2V"),
    SymbolInfo("qhat", r"\hat q", "rad", "nondimensional fixed-plane pitch rate q_fp d/2V"),
    SymbolInfo("rhat", r"\hat r", "rad", "nondimensional fixed-plane yaw rate r_fp d/2V"),
    SymbolInfo("omegahat", r"\hat\omega", "rad", "nondimensional azimuth rate psidot d/2V"),
    SymbolInfo("W", "W", "N", "weight of the body in vertical descent", positive=True),
    SymbolInfo("S_p", "S_{p}", "m**2", "planform area (length times diameter)", positive=True),
    SymbolInfo(
        "C_DC",
        "C_{DC}",
        "1",
        "cross-flow drag coefficient (of the body; of a section in the strip theory)",
        positive=True,
    ),
    # --- strip theory at alpha = 90 deg (seed 003 App. I) ---------------------------
    SymbolInfo("x_axial", "x", "m", "axial station of a section, from the c.g. toward the nose"),
    SymbolInfo("x_n", "x_n", "m", "distance of the nose ahead of the c.g.", positive=True),
    SymbolInfo(
        "x_base",
        "x_b",
        "m",
        "distance of the base behind the c.g. (the base is at x = -x_b); not the race x_b",
        positive=True,
    ),
    SymbolInfo(
        "eta_fl",
        r"\eta",
        "1",
        "finite-length factor of the cross-flow drag (Fig. 10); not the tag eta",
        positive=True,
    ),
    SymbolInfo(
        "C_Fp", "C_{Fp}", "1/rad", "section Magnus force coefficient per p d/2V (> 0 classical)"
    ),
    # --- large-angle 6-DOF series and planar re-entry (seed 003 App. II, §VI.D) ----
    SymbolInfo("CN1", "C_{N1}", "1/rad", "normal-force series CN1 alpha + CN3 alpha^3 + ..."),
    SymbolInfo("CN3", "C_{N3}", "1/rad**3", "normal-force series, cubic term"),
    SymbolInfo("CN5", "C_{N5}", "1/rad**5", "normal-force series, fifth-power term"),
    SymbolInfo(
        "Cx0", "C_{x0}", "1", "axial-force series Cx0 + Cx2 alpha^2 (force Q S C_x along X)"
    ),
    SymbolInfo("Cx2", "C_{x2}", "1/rad**2", "axial-force series, quadratic term"),
    SymbolInfo("CNp1", "C_{Np1}", "1/rad", "Magnus-force series in phat: linear term"),
    SymbolInfo("CNp3", "C_{Np3}", "1/rad**3", "Magnus-force series in phat: cubic term"),
    SymbolInfo("CNp5", "C_{Np5}", "1/rad**5", "Magnus-force series in phat: fifth-power term"),
    SymbolInfo("a3", "a_3", "1/rad**2", "sin alpha fit alpha + a3 alpha^3 + a5 alpha^5: CN3/CN1"),
    SymbolInfo("a5", "a_5", "1/rad**4", "sin alpha fit: CN5/CN1"),
    SymbolInfo("sCnr", "s_{nr}", "1", "law flag: 1 scales Cnr by the sin alpha fit, 0 not"),
    SymbolInfo("sCMq", "s_{Mq}", "1", "law flag of CMq"),
    SymbolInfo("sCMpr", "s_{Mpr}", "1", "law flag of CMpr"),
    SymbolInfo("sCMzo", "s_{Mzo}", "1", "law flag of CMzo"),
    SymbolInfo("CN_pi2", r"C_{N\pi/2}", "1", "normal-force coefficient at alpha = 90 deg"),
    SymbolInfo("CA_pi", r"C_{A\pi}", "1", "axial-force coefficient at alpha = 180 deg"),
    # --- real parameters of the compiled seed 003 models (compiled_parameter_symbols) -
    # m, I, Ix, d, S, rho, g0, k_q above are positive; with positive symbols SymPy orders
    # some products of the large-angle 6-DOF and of the planar re-entry otherwise (p d for
    # d p), their compiled right-hand sides round differently and the CVODES histories
    # move by up to ~1e-8 relative.  These models are compiled, never simplified, so their
    # parameter vectors keep these real symbols, named apart from the glossary's.
    SymbolInfo("m_real", "m", "kg", "vehicle mass, real parameter of the compiled models"),
    SymbolInfo("It_real", "I", "kg*m**2", "transverse inertia I, real compiled parameter"),
    SymbolInfo("Ix_real", "I_X", "kg*m**2", "axial inertia I_X, real compiled parameter"),
    SymbolInfo("d_real", "d", "m", "reference length, real compiled parameter"),
    SymbolInfo("S_real", "S", "m**2", "reference area, real compiled parameter"),
    SymbolInfo("rho_real", r"\rho", "kg/m**3", "air density, real compiled 6-DOF parameter"),
    SymbolInfo("g_real", "g", "m/s**2", "uniform gravity, real compiled parameter"),
    SymbolInfo("k_q_real", "k_q", "1/s", "quaternion norm-control gain, real compiled parameter"),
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
        "lam": SYM.lam,
        "mu": SYM.mu,
        **_named("alpha_TR beta_TR delta_alpha delta_beta", real=True),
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
    return {"lam": SYM.lam, "pcr_rate": sp.Symbol("pcr_rate", real=True)}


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
        (``h_0 = h_a + h_b λ²``); the working symbols ``c_phi``, ``s_phi``
        (``cos φ``, ``sin φ`` on the unit circle), ``beta_e``, ``alpha_e``
        (an equilibrium's ``β``, ``α``) and ``mu2`` (``μ²``, positive).
        ``lam``, ``mu``, ``rho_b``, ``phi``, ``omega2``, ``c_h``, ``theta_p``,
        ``E_R``, ``E_I`` are the glossary's.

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
        "omega2": SYM.omega2,
        "c_h": SYM.c_h,
        **_named("beta_T alpha_T H K N", real=True),
        "theta_p": SYM.theta_p,
        "E_R": SYM.E_R,
        "E_I": SYM.E_I,
        **_named("C_Tf phi_f N_f h_a h_b", real=True),
        **_named("c_phi s_phi beta_e alpha_e", real=True),
        "mu2": sp.Symbol("mu2", positive=True),
    }


def flap_symbols() -> tuple[sp.Symbol, sp.Symbol]:
    """Return the flap moment ``C_Mf`` and its phase ``phi_f`` (thesis App. C, Eq. C-1).

    Returns
    -------
    tuple of sympy.Symbol
        ``(C_Mf, phi_f)``, both real.
    """
    return sp.Symbol("C_Mf", real=True), sp.Symbol("phi_f", real=True)


def fixed_plane_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the fixed-plane two-moment theory (seed 003), by Brunk's short names.

    The keys are the attributes of :data:`symrv.symbolic.fixed_plane.FP`.  Where
    the quantity is the glossary's it is the glossary's symbol, with the same
    assumptions: ``t``, ``V`` (positive), ``p`` (the axial spin ``φ̇ − ψ̇ sin θ``
    is the roll rate about the body X axis, which the fixed-plane x axis is),
    ``It`` (``I = I_Y = I_Z``, positive), ``Ix``, ``Iy``, ``Iz``.  The rates
    ``q``, ``r`` are about the non-rolling y, z axes, not the body's, hence
    ``q_fp``, ``r_fp``; the coefficients are Brunk's moments at α = 90°, not the
    small-angle derivatives (module docstring).

    Returns
    -------
    dict
        ``t, It, Iy, Iz, Ix, K, L, V, p, q, r, theta, psidot, s`` (``sin θ``),
        ``c`` (``cos θ``, positive), ``lam`` (a root of the cubic), ``eps``
        (the tag of the approximate roots), ``CM, CMp, Cnr, CMq, CMpr, CMzo``.

    Examples
    --------
    >>> from symrv.symbolic.symbols import SYM, fixed_plane_symbols
    >>> fp = fixed_plane_symbols()
    >>> fp["V"] is SYM.V, fp["q"].name, fp["CM"].name
    (True, 'q_fp', 'CM_pi2')
    """
    glossary = {
        "t": "t",
        "It": "It",
        "Iy": "Iy",
        "Iz": "Iz",
        "Ix": "Ix",
        "K": "K_fp",
        "L": "L_fp",
        "V": "V",
        "p": "p",
        "q": "q_fp",
        "r": "r_fp",
        "theta": "theta",
        "psidot": "psidot",
        "s": "sin_theta",
        "c": "cos_theta",
        "lam": "lambda_fp",
        "eps": "eps_fp",
        "CM": "CM_pi2",
        "CMp": "CMp_pi2",
        "Cnr": "Cnr",
        "CMq": "CMq",
        "CMpr": "CMpr",
        "CMzo": "CMzo",
    }
    return {key: SYM[name] for key, name in glossary.items()}


def fixed_plane_working_symbols() -> dict[str, sp.Symbol]:
    """Working symbols of the fixed-plane derivations (seed 003), in no result.

    Returns
    -------
    dict
        ``theta_``, ``phi_`` (real: θ(t), φ(t) frozen while Euler's equations
        are reduced), ``s2_`` (``sin²`` of either, no assumptions) and ``w2``
        (``ψ̇²`` of the aligned spin, positive).
    """
    return {
        **_named("theta_ phi_", real=True),
        "s2_": sp.Symbol("s2_"),
        **_named("w2", positive=True),
    }


def strip_theory_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the strip theory at α = 90° (seed 003 App. I), by its short names.

    The keys are the attributes of :data:`symrv.symbolic.strip_theory.ST`;
    ``d``, ``V``, ``rho``, ``S`` are the glossary's, ``x_b`` is ``x_base``
    (the race station ``x_b`` is another quantity) and ``eta`` is ``eta_fl``
    (``eta`` is the asymmetry tag).

    Returns
    -------
    dict
        ``x`` (station), ``x_n``, ``x_b`` (positive), ``d``, ``V``, ``rho``,
        ``S``, ``CDC`` (positive), ``eta`` (positive), ``CFp``, ``phat``,
        ``qhat``, ``rhat`` (real).
    """
    glossary = {
        "x": "x_axial",
        "x_n": "x_n",
        "x_b": "x_base",
        "d": "d",
        "V": "V",
        "rho": "rho",
        "S": "S",
        "CDC": "C_DC",
        "eta": "eta_fl",
        "CFp": "C_Fp",
        "phat": "phat",
        "qhat": "qhat",
        "rhat": "rhat",
    }
    return {key: SYM[name] for key, name in glossary.items()}


def compiled_parameter_symbols() -> dict[str, sp.Symbol]:
    """Parameters of the compiled seed 003 models, by their names in the parameter vectors.

    The names are those of :data:`symrv.symbolic.fixed_plane.PARAMETER_NAMES` (the
    large-angle 6-DOF) and :data:`symrv.symbolic.planar_entry.ENTRY_PARAMETERS` (the
    planar re-entry).  The mass properties, size, density, gravity and gain are the
    real ``m_real`` … ``k_q_real`` (their glossary entries say why), the moments at
    α = 90° are those of :func:`fixed_plane_symbols` (``CM``, ``CMp`` are ``CM_pi2``,
    ``CMp_pi2``), and every other name is the glossary symbol of that name.

    Returns
    -------
    dict
        Parameter name → symbol.

    Examples
    --------
    >>> from symrv.symbolic.symbols import SYM, compiled_parameter_symbols
    >>> par = compiled_parameter_symbols()
    >>> par["m"].name, par["CM"] is par["CM_pi2"] is SYM.CM_pi2
    ('m_real', True)
    """
    real = {n: f"{n}_real" for n in ("m", "It", "Ix", "d", "S", "rho", "g", "k_q")}
    glossary = {
        **real,
        "CM": "CM_pi2",
        "CMp": "CMp_pi2",
        **{
            n: n
            for n in (
                "CN1 CN3 CN5 Cx0 Cx2 CNp1 CNp3 CNp5 a3 a5 CM_pi2 CMp_pi2 Cnr CMq CMpr CMzo "
                "sCnr sCMq sCMpr sCMzo CN_pi2 CA_pi"
            ).split()
        },
    }
    return {key: SYM[name] for key, name in glossary.items()}
