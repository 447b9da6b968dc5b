"""Printed numbers of seed 003 (Brunk 1963) checked by the claims table (issue 17, item 11).

References only, typed from the seed's OCR text (never used by symrv itself); imperial
units as printed, with the conversion factors below.  Places are the seed's sections,
tables and figures:

* Table I (R row) and Table IV: the cone-cylinder's flight conditions and Reynolds
  numbers; §VI.A: "R = 5 x 10^5, corresponding to a descent velocity of 229 ft/sec at
  15,200 feet";
* Tables I and II, §V.A (the small body of Table III): mass properties;
* §II.A, "Magnus Force": the two-dimensional Magnus lift coefficient "about 4 per
  radian at small values of pd/2V";
* §II.A, "Effect of Flaps on a Circular Cylinder": the Lockwood flap tests and the
  Newtonian canted flap; §III: flap chord and length;
* §VI.D: the re-entry conditions, the vertical-entry speed 4875 ft/s, the dynamic
  pressure maxima and the velocity profiles; Conclusion 3 (supercritical Reynolds
  numbers at terminal descent).
"""

from __future__ import annotations

FT = 0.3048  # m
SLUG = 14.593902937206364  # kg

#: Table I: body diameter (ft) of the fineness-ratio-eight cone-cylinder.
CONE_D_FT = 0.5
#: Table I: fineness ratio, mass (slug), I_x and I (slug·ft²).
CONE_FINENESS = 8.0
CONE_MASS_SLUG = 0.407
CONE_IX = 0.02115
CONE_I = 0.5430

#: Table I, R row ("Reynolds number, based on d and V"), by column: case 1, cases 2/3, case 4.
TABLE_I_REYNOLDS = {"1": 1.2e5, "23": 4.0e5, "4": 5.0e5}
#: Table IV: altitude (ft), vertical velocity (ft/s), roll rate p (rad/s) by the same columns.
TABLE_IV_ALTITUDE_FT = {"1": 54800.0, "23": 0.0, "4": 15200.0}
TABLE_IV_VELOCITY_FPS = {"1": 246.0, "23": 126.0, "4": 229.0}
TABLE_IV_ROLL_RATE = {"1": 98.3, "23": 50.4, "4": 91.7}
#: Table IV: surface speed ratio pd/2V of every case.
TABLE_IV_SURFACE_SPEED_RATIO = 0.1

#: Table II: booster diameter (ft), fineness ratio, mass (slug), I_x, I (slug·ft²);
#: §VI.B: basic c.g. 1.22 d from the base.
BOOSTER_D_FT = 33.0
BOOSTER_FINENESS = 3.97
BOOSTER_MASS_SLUG = 9580.0
BOOSTER_IX = 1.7e6
BOOSTER_I = 1.7e7
BOOSTER_CG_FROM_BASE_CALIBERS = 1.22
#: §VI.B: equilibrium descent speed at sea level (ft/s), the terminal descent.
BOOSTER_DESCENT_SL_FPS = 228.0

#: §V.A: the small body of Table III, "identical except that d = 0.5 ft,
#: ρ_B = 0.158 slugs/ft³, I = .096 slug-ft²".
SMALL_D_FT = 0.5
SMALL_RHO_B = 0.158  # slug/ft³
SMALL_I = 0.096  # slug·ft²

#: §II.A "Magnus Force": two-dimensional Magnus lift coefficient per pd/2V, "about 4 per
#: radian" at large supercritical Reynolds number; above Mach 1 "less than 0.05".
MAGNUS_CFP_SUBSONIC = 4.0
MAGNUS_CFP_SUPERSONIC_BOUND = 0.05

#: §II.A flaps: "with 45 degrees deflection, a Newtonian section lift coefficient of 0.1
#: would be obtained for a projected flap chord to diameter ratio of 0.1".
NEWTONIAN_FLAP_DEFLECTION_DEG = 45.0
NEWTONIAN_FLAP_PROJECTED_CHORD = 0.1  # c/d
NEWTONIAN_FLAP_CL = 0.1
#: §II.A flaps (Lockwood tests, Refs. 11-12): c/d ≈ 0.02 for C_L = 1.0 at low subsonic
#: speed; at M = 1.9 a flap of c/d = 0.1 gave C_L = 0.3.
FLAP_CL_LOW_SUBSONIC = (0.02, 1.0)
FLAP_CL_MACH_1_9 = (0.1, 0.3)
#: §III: "All of the spin propelling moments considered could be obtained with flaps of
#: no greater chord than 0.2 body diameters"; Table II footnote: single flap length
#: 0.8 diameter; Table II / §VI.D: C_Mzo = -3.02 (subsonic), 0.4 and 0.2 (supersonic).
FLAP_CHORD_MAX = 0.2
FLAP_LENGTH_CALIBERS = 0.8
FLAP_CMZO = {"subsonic": -3.02, "supersonic basic c.p.": 0.4, "supersonic modified c.p.": 0.2}

#: §VI.D: the 30-degree re-entry (ft/s, ft, deg) and the vertical re-entry speed chosen so
#: that the maximum deceleration ((dV/dt)/g)_max ∝ V² sin γ is the same.
REENTRY_VELOCITY_FPS = 6910.0
REENTRY_ALTITUDE_FT = 191000.0
REENTRY_GAMMA_DEG = 30.0
VERTICAL_REENTRY_VELOCITY_FPS = 4875.0

#: §VI.D: maximum dynamic pressure (lb/ft²) and its altitude (ft), tail-first and
#: autorotative, and the stated fraction ("only about 38 per cent").
QMAX_TAIL_FIRST_PSF = 1225.0
QMAX_TAIL_FIRST_ALT_FT = 65000.0
QMAX_AUTOROTATIVE_PSF = 460.0
QMAX_AUTOROTATIVE_ALT_FT = 90000.0
QMAX_FRACTION_PERCENT = 38.0
#: §VI.D (Fig. 33): "For all altitudes below about 70,000 feet, the autorotative re-entry
#: velocity is less than one-half the velocity corresponding to tail-first re-entry."
HALF_VELOCITY_BELOW_FT = 70000.0
HALF_VELOCITY_RATIO = 0.5
#: §VI.D: "the ratio of C_DS at 90 degrees angle of attack to the C_DS at 180 degrees
#: angle of attack is 6.2".
DRAG_AREA_RATIO_90_180 = 6.2

#: Table I / §V.B: the critical Reynolds number of the seed's own labels (cases 2/3 are
#: "critical" at 4 x 10^5, case 4 "supercritical" at 5 x 10^5).
CRITICAL_REYNOLDS = 4.0e5
SUPERCRITICAL_REYNOLDS = 5.0e5
