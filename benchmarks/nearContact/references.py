"""Reference resistances of a sphere near a wall and of two equal spheres, in
Stokes flow, as dimensionless factors of the Stokes drag.

Conventions (every function): a the sphere radius, h the gap (surface to wall,
or surface to surface for two spheres), eps = h / a.

Sources
- Brenner, H. (1961) The slow motion of a sphere through a viscous fluid
  towards a plane surface. Chem. Eng. Sci. 16, 242-251: eq (2.19) (no-slip
  wall) and eq (3.13) (free surface), lambda = F / (6 pi mu a U), alpha =
  acosh(1 + h/a). His Table 1 (wall) is tabulated below as BRENNER_WALL_TABLE
  and reproduced by the series (tests/benchmarks/testNearContactReferences.py).
- Two equal spheres approaching each other along their line of centres at
  +-U: by symmetry the mid-plane is a plane of zero normal velocity and zero
  shear stress, so each sphere moves as one approaching a free surface at the
  gap h/2 (Brenner's eq (3.13); Stimson & Jeffery 1926, Maude 1961).
- Smallest gaps, equal spheres: Jeffrey, D.J. (1982) Mathematika 29, 58-66 and
  Jeffrey & Onishi (1984) J. Fluid Mech. 139, 261-290: X11A = g1/xi + g2
  ln(1/xi) + O(1), X12A = -(g1/xi + g2 ln(1/xi)) + O(1), xi = h/a, with
  g1 = 2 l^2/(1+l)^3 = 1/4 and g2 = l(1 + 7l + l^2)/(5(1+l)^3) = 9/40 for
  l = a2/a1 = 1 (the forms of the lubrication expansion as kichiki/libstokes
  twobody.c writes them); so lambda = X11A - X12A = 1/(2 xi) + (9/20) ln(1/xi)
  + C. Cooley & O'Neill (1969) Mathematika 16, 37-49 give the same singular
  terms. The constant C is fitted here from Brenner's exact series
  (two_spheres_asymptotic), not quoted.
- Tangential, equal spheres sliding at +-U without rotation: Jeffrey & Onishi
  (1984) J. Fluid Mech. 139, 261-290: lambda = Y11A - Y12A (at l = 1 their
  scalings of the 11 and 12 functions agree). Near contact Y11A = g2
  ln(1/xi) + A11, Y12A = -g2 ln(1/xi) + A12, g2 = 4 l (2 + l + 2 l^2)/(15
  (1+l)^3) = 1/6 at l = 1, and the constants A11 = 0.998317, A12 = -0.273652
  (Townsend 2018, arXiv:1802.08226, Phys. Fluids 35 (2023) 127126, who
  corrects Jeffrey & Onishi's forms), so lambda = (1/3) ln(1/xi) + 1.271969
  + O(xi). At the study's gaps the values are Jeffrey & Onishi's series
  summed with the singular terms removed (130 terms, as kichiki/libstokes
  twobody.c twobody_YA_lub does; 100 and 120 terms agree to 3e-5), which
  match Wilson's Lamb's-method values that Townsend tabulates at xi = 0.05
  and 0.1 to 1e-6 and the near-contact form to 0.05% at xi = 0.01.
- Sphere parallel to a wall, smallest gaps: Goldman, Cox & Brenner (1967a)
  Chem. Eng. Sci. 22, 637-651, eqs for the translating (O'Neill 1964) and the
  rotating (Dean & O'Neill 1963) sphere:
      F_t* = 8/15 ln(eps) - 0.9588,  T_t* = -1/10 ln(eps) - 0.1895
      F_r* = -2/15 ln(eps) - 0.2526, T_r* = 2/5 ln(eps) - 0.3817
  with F_t* = F_x / (6 pi mu a U_x), T_t* = T_y / (8 pi mu a^2 U_x), F_r* =
  F_x / (6 pi mu a^2 Omega_y), T_r* = T_y / (8 pi mu a^3 Omega_y); the wall
  is the plane z = 0 below the sphere, F and T the hydrodynamic force and
  torque on the sphere about its centre. Checked here: F_r* = 4/3 T_t* (the
  symmetry of the resistance matrix: 6 pi mu a^2 F_r* = 8 pi mu a^2 T_t*).
- Sphere parallel to a wall, at every gap: Chaoui, M. & Feuillebois, F. (2003)
  Creeping flow around a sphere in a shear flow close to a wall. Q. J. Mech.
  Appl. Math. 56, 381-410: their near-contact expansions (Tables 11 and 13,
  f = sum_k (A_k ln eps + B_k) eps^k, fitted to the exact bispherical
  solution) up to 0.2 a and their Pade approximants in a/d (Tables 9 and 12)
  above. The two agree to 1e-5 over 0.05-1 a, the expansions meet GCB's
  asymptotics at 0.001 a and the Pade forms Faxen's reflections at 5-10 a
  (tests/benchmarks/testNearContactReferences.py), which is how the copied
  coefficients are checked.
- Sphere parallel to a wall, far from it: Faxen's method of reflections,
  F_t* = -1 / (1 - 9/16 q + 1/8 q^3 - 45/256 q^4 - 1/16 q^5), q = a/d, d the
  centre-to-wall distance (Faucheux & Libchaber 1994, Phys. Rev. E 49, 5158),
  and T_r* = -1 / (1 - 5/16 q^3) (Goldman, Cox & Brenner 1967a, the leading
  reflection for rotation): a check of the Pade forms.
"""

import math

#: Brenner (1961) Table 1, sphere approaching a no-slip wall: alpha, h/a, lambda
BRENNER_WALL_TABLE = [
    (0.5, 0.1276, 9.2518),
    (1.0, 0.5431, 3.0361),
    (1.5, 1.3524, 1.8375),
    (2.0, 2.7622, 1.4129),
    (2.5, 5.1323, 1.2220),
    (3.0, 9.0677, 1.1253),
]

#: Goldman, Cox & Brenner (1967a), small-gap asymptotics: (ln coefficient, constant)
GCB_TRANSLATION_FORCE = (8.0 / 15.0, -0.9588)
GCB_TRANSLATION_TORQUE = (-1.0 / 10.0, -0.1895)
GCB_ROTATION_FORCE = (-2.0 / 15.0, -0.2526)
GCB_ROTATION_TORQUE = (2.0 / 5.0, -0.3817)

#: Chaoui & Feuillebois (2003) Tables 11 and 13: the near-contact expansions
#: f = sum_k (A_k ln(eps) + B_k) eps^k, k = 0..5, as (A_k, B_k)
CF_TRANSLATION_NEAR = (
    (-8.0 / 15.0, 0.954293724783876),
    (-64.0 / 375.0, 0.429450132564500),
    (0.011595712294862, -0.001897844702304),
    (-0.002559314461340, 0.002058408405495),
    (0.002165777707452, 0.000096108639584),
    (0.000351260314552, -0.001248147281379),
)
CF_ROTATION_NEAR = (
    (-2.0 / 5.0, 0.370892565890165),
    (-0.528001276176667, 0.340079923061464),
    (-0.212879560114862, 0.225531274283815),
    (-0.035965644690736, 0.097897336215370),
    (-0.006385459746252, 0.005878696055717),
    (0.000167620439255, 0.001503759398496),
)

#: Gap (h/a) up to which the near-contact expansions are used, the Pade
#: approximants above (the two agree to 1e-5 over 0.05-1 a)
CF_NEAR_LIMIT = 0.2

#: Chaoui & Feuillebois (2003) Table 9: the Pade approximant of f_t^t,
#: (numerator, denominator) coefficients of (a/d)^k, k = 0, 1, ...
CF_TRANSLATION_PADE = (
    (1.0000000000000000, 1.0000000000000000),
    (0.4908044826583015, -0.0716955173416986),
    (-5.9089832134410898, -6.1850607349363846),
    (-3.5131616290239789, -0.0643585714633657),
    (15.8084387577986870, 17.6701614844569620),
    (11.3026454259591860, 1.5230014975500095),
    (-25.4204600037753040, -31.0142617248087940),
    (-22.1471886954821320, -4.9543202018606971),
    (27.7560683302883220, 37.7762831912656620),
    (29.9526704556636040, 8.6523092950119675),
    (-22.5314407803093640, -34.4875979228363790),
    (-29.8531751466299120, -9.7299979046697445),
    (15.1220023457727230, 25.1038379563044960),
    (22.7366718877015930, 7.4296786502390768),
    (-9.3218018365645854, -15.2740433268190130),
    (-13.5313752142074220, -3.8514631848696728),
    (5.3051235132574242, 7.9065568461965441),
    (6.4704436057717105, 1.3310163345710742),
    (-2.4665892743626681, -3.4254372671567435),
    (-2.6437641575552702, -0.3653047198870711),
    (0.7771314187961326, 1.2135904493519249),
    (1.0105989058549130, 0.1773693978765500),
    (-0.0982971888072048, -0.3562252726334449),
    (-0.3696484621597229, -0.1215738645617847),
    (-0.0388403557770505, 0.0924829508022898),
    (0.1178052153278498, 0.0570985338450345),
    (0.0239731345108428, -0.0223176692443156),
    (-0.0296092414452849, -0.0163260360921365),
    (-0.0051932812835911, 0.0049336345493305),
    (0.0051959782885691, 0.0024740275532692),
    (0.0004467306955688, -0.0007151856250505),
    (-0.0005090795488796, -0.0001540322172991),
    (-0.0002283634635380, -0.0000432110135947),
    (0.0001112835192454, 0.0001218740679878),
    (0.0001947778117732, 0.0000315676817145),
    (-0.0000777784823648, -0.0000901590239588),
    (-0.0000608432770399, 0.0000136958535388),
    (0.0000204062418828, 0.0000157506941068),
    (0.0000083269893273, -0.0000020983554747),
)

#: Chaoui & Feuillebois (2003) Table 12: the Pade approximant of c_r^r, as above
CF_ROTATION_PADE = (
    (1.0000000000000000, 1.0000000000000000),
    (-7.5838964357215906, -7.5838964357215906),
    (-4.5207915154522071, -4.5207915154522071),
    (67.1126014324299830, 66.8001014324299830),
    (36.4257465110401740, 38.7957141472031710),
    (-227.5434101958574600, -226.1306628472786400),
    (-148.8868387007147800, -169.9181203983491500),
    (425.6988546482454000, 414.7601777953258900),
    (322.9424771530482900, 394.3029642171122800),
    (-511.7610421660615400, -469.1169610571635100),
    (-433.3830394473827700, -568.1911141292858900),
    (435.5861115275547500, 347.3528087832515900),
    (393.9363791481090400, 559.5050863555197800),
    (-289.7726603465931700, -177.4883257131791400),
    (-257.2538676239515800, -401.8573592578553100),
    (169.8215795297231200, 74.3740852975847130),
    (127.1823575386862300, 223.4938946349586800),
    (-94.8269310329440460, -37.7348164935060740),
    (-50.9124722094202300, -103.2373672310176600),
    (48.3584924238158750, 22.7665029241817970),
    (18.1172702688163230, 42.6727488787292800),
    (-20.2524941264342860, -10.3674675169848310),
    (-6.1301321875823511, -16.2280741114435580),
    (6.4841086908589745, 2.4385277545819979),
    (1.8629524433630982, 5.2925499604112982),
    (-1.6546410482740759, 0.0727424296455357),
    (-0.4418054918716946, -1.2955329800216224),
    (0.4474639134552081, -0.1458737659618503),
    (0.0855305535945268, 0.2286349421460986),
    (-0.1492902692086656, -0.0234720672648906),
    (-0.0198209692030472, -0.0497699599389199),
    (0.0387758704005577, 0.0277057758052075),
    (-0.0004298844398339, 0.0127677985914393),
    (-0.0066929563118655, -0.0062955861393704),
    (0.0026047337056495, -0.0007922566399001),
    (0.0008666597716715, 0.0007258586021021),
    (-0.0005406029268510, 0.0000013255383408),
    (-0.0000112860358089, 0.0000755918974562),
)

#: Gaps (h/a) below which the cross terms' small-gap asymptotics are used
#: (their next terms are O(eps ln eps)), and the sliding spheres' near-contact
#: form (0.3% below the series at 0.05 a)
PARALLEL_NEAR_LIMIT = 0.1
SLIDING_NEAR_LIMIT = 0.05


def _brenner_sum(eps, term):
    alpha = math.acosh(1.0 + eps)
    total = 0.0
    n = 1
    while True:
        m = 2 * n + 1
        # exp(-(2n+1) alpha): the series' ratios of hyperbolic functions in
        # a form that does not overflow for large n alpha
        e = math.exp(-m * alpha)
        t = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (term(m, alpha, e) - 1.0)
        total += t
        if abs(t) < 1e-16 * abs(total) and n > 3:
            break
        n += 1
        if n > 200000:
            raise RuntimeError("Brenner series did not converge at h/a = %g" % eps)
    return 4.0 / 3.0 * math.sinh(alpha) * total


def _wall_term(m, alpha, e):
    # (2 sinh(m a) + m sinh(2a)) / (4 sinh^2(m a / 2) - m^2 sinh^2 a), divided
    # through by exp(m a)
    num = (1.0 - e * e) + m * math.sinh(2 * alpha) * e
    den = (1.0 - e) ** 2 - m * m * math.sinh(alpha) ** 2 * e
    return num / den


def _free_term(m, alpha, e):
    # (4 cosh^2(m a / 2) + m^2 sinh^2 a) / (2 sinh(m a) - m sinh(2a))
    num = (1.0 + e) ** 2 + m * m * math.sinh(alpha) ** 2 * e
    den = (1.0 - e * e) - m * math.sinh(2 * alpha) * e
    return num / den


def brenner_wall(eps):
    """Sphere approaching a no-slip plane wall at gap h = eps a: F / (6 pi mu a U)."""
    return _brenner_sum(eps, _wall_term)


def brenner_free_surface(eps):
    """Sphere approaching a plane free surface at gap eps a: F / (6 pi mu a U)."""
    return _brenner_sum(eps, _free_term)


def two_spheres_approach(eps):
    """Two equal spheres at surface gap eps a, each moving at U towards the
    other: the force on each / (6 pi mu a U) (the free surface at eps / 2)."""
    return brenner_free_surface(0.5 * eps)


def two_spheres_asymptotic(eps, constant=None):
    """1/(2 eps) + (9/20) ln(1/eps) + C (Jeffrey 1982; Jeffrey & Onishi 1984),
    with C fitted from the exact series at eps = 1e-3 unless given."""
    if constant is None:
        constant = two_spheres_constant()
    return 0.5 / eps + 0.45 * math.log(1.0 / eps) + constant


def two_spheres_constant(eps=1e-3):
    return two_spheres_approach(eps) - (0.5 / eps + 0.45 * math.log(1.0 / eps))


def wall_approach_asymptotic(eps):
    """Sphere-wall lubrication: 1/eps - (1/5) ln(eps) + O(1) (Cox & Brenner
    1967): the leading terms only."""
    return 1.0 / eps - 0.2 * math.log(eps)


def _gcb(coefficients, eps):
    slope, constant = coefficients
    return slope * math.log(eps) + constant


def _cf_near(coefficients, eps):
    log_eps = math.log(eps)
    return sum((A * log_eps + B) * eps ** k for k, (A, B) in enumerate(coefficients))


def _cf_pade(coefficients, eps):
    q = 1.0 / (1.0 + eps)
    numerator = sum(p * q ** k for k, (p, _) in enumerate(coefficients))
    denominator = sum(r * q ** k for k, (_, r) in enumerate(coefficients))
    return numerator / denominator


def _chaoui_feuillebois(near, pade, eps):
    return _cf_near(near, eps) if eps <= CF_NEAR_LIMIT else _cf_pade(pade, eps)


def parallel_translation_force(eps):
    """F_t*: sphere translating parallel to a wall without rotating, at every
    gap (Chaoui & Feuillebois 2003)"""
    return -_chaoui_feuillebois(CF_TRANSLATION_NEAR, CF_TRANSLATION_PADE, eps)


def parallel_rotation_torque(eps):
    """T_r*: sphere rotating about an axis parallel to the wall, held in
    place, at every gap (Chaoui & Feuillebois 2003)"""
    return -_chaoui_feuillebois(CF_ROTATION_NEAR, CF_ROTATION_PADE, eps)


def faxen_translation_force(eps):
    """F_t* by Faxen's reflections, for gaps above a radius"""
    q = 1.0 / (1.0 + eps)
    return -1.0 / (1.0 - 9.0 / 16.0 * q + q ** 3 / 8.0 - 45.0 / 256.0 * q ** 4 - q ** 5 / 16.0)


def faxen_rotation_torque(eps):
    q = 1.0 / (1.0 + eps)
    return -1.0 / (1.0 - 5.0 / 16.0 * q ** 3)


def gcb_translation_force(eps):
    return _gcb(GCB_TRANSLATION_FORCE, eps)


def gcb_rotation_torque(eps):
    return _gcb(GCB_ROTATION_TORQUE, eps)


def parallel_translation_torque(eps):
    return _gcb(GCB_TRANSLATION_TORQUE, eps) if eps <= PARALLEL_NEAR_LIMIT else float("nan")


def parallel_rotation_force(eps):
    return _gcb(GCB_ROTATION_FORCE, eps) if eps <= PARALLEL_NEAR_LIMIT else float("nan")


#: Two equal spheres sliding at +-U, rotation locked: lambda = Y11A - Y12A
#: at the study's gaps xi, Jeffrey & Onishi's series summed (module docstring)
SLIDING_EXACT = {0.01: 2.808397, 0.02: 2.578700, 0.05: 2.277299, 0.1: 2.052882,
                 0.2: 1.834789, 0.5: 1.565944, 1.0: 1.389278, 2.0: 1.247780}
#: Townsend's (2018) near-contact constant of lambda, A11 - A12 at l = 1
SLIDING_CONSTANT = 0.998317 + 0.273652


def two_spheres_sliding_asymptotic(eps):
    """(1/3) ln(1/eps) + A11 - A12: the near-contact form"""
    return math.log(1.0 / eps) / 3.0 + SLIDING_CONSTANT


def two_spheres_sliding(eps):
    """Two equal spheres sliding past each other at +-U, rotation locked: the
    tangential force on each / (6 pi mu a U), from Jeffrey & Onishi's series
    at the tabulated gaps, the near-contact form below SLIDING_NEAR_LIMIT
    elsewhere; NaN otherwise"""
    for gap, value in SLIDING_EXACT.items():
        if abs(eps - gap) <= 1e-9 * gap:
            return value
    return two_spheres_sliding_asymptotic(eps) if eps <= SLIDING_NEAR_LIMIT else float("nan")


#: The reference of each study case: the resistance factor (positive: the
#: magnitude of the drag) as a function of eps
CASES = {
    "wallNormal": brenner_wall,
    "twoSpheres": two_spheres_approach,
    "wallParallel": lambda eps: -parallel_translation_force(eps),
    "wallRotation": lambda eps: -parallel_rotation_torque(eps),
    "sliding": two_spheres_sliding,
}


if __name__ == "__main__":
    for alpha, eps, lam in BRENNER_WALL_TABLE:
        print("h/a %.4f  wall %.4f (Brenner %.4f)  free %.4f" % (eps, brenner_wall(eps), lam,
                                                                   brenner_free_surface(eps)))
    print("two-sphere constant C =", two_spheres_constant())
