"""The near-contact references (benchmarks/nearContact/references.py) against
the published numbers they stand for."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "benchmarks", "nearContact"))
import references as R  # noqa: E402


class Brenner(unittest.TestCase):
    def test_wall_series_reproduces_brenners_table(self):
        # Brenner (1961) Table 1, at the tabulated alpha (h/a = cosh alpha - 1)
        for alpha, eps, lam in R.BRENNER_WALL_TABLE:
            self.assertAlmostEqual(math.cosh(alpha) - 1.0, eps, delta=6e-5)
            self.assertAlmostEqual(R.brenner_wall(math.cosh(alpha) - 1.0), lam, delta=1.5e-4)

    def test_far_limits_are_stokes(self):
        self.assertAlmostEqual(R.brenner_wall(1e3), 1.0, delta=2e-3)
        self.assertAlmostEqual(R.brenner_free_surface(1e3), 1.0, delta=2e-3)
        # Both exceed 1 at every gap, the no-slip wall more than the free surface
        for eps in (0.01, 0.1, 1.0, 10.0):
            self.assertGreater(R.brenner_wall(eps), R.brenner_free_surface(eps))
            self.assertGreater(R.brenner_free_surface(eps), 1.0)

    def test_wall_lubrication_limit(self):
        # lambda -> a / h (Cox & Brenner 1967: 1/eps - 1/5 ln eps + O(1))
        for eps in (1e-3, 1e-4):
            self.assertAlmostEqual(R.brenner_wall(eps) / R.wall_approach_asymptotic(eps), 1.0,
                                   delta=2e-3 * 1e3 * eps + 1e-3)

    def test_two_spheres_asymptotics(self):
        # The singular terms 1/(2 xi) + 9/20 ln(1/xi) of Jeffrey (1982): the
        # remainder is the same constant at two small gaps (a wrong log
        # coefficient would move it by about 9/20 ln 10 = 1.04)
        c3, c4 = R.two_spheres_constant(1e-3), R.two_spheres_constant(1e-4)
        self.assertAlmostEqual(c3, c4, delta=0.02)
        self.assertAlmostEqual(R.two_spheres_asymptotic(0.01), R.two_spheres_approach(0.01),
                               delta=0.01 * R.two_spheres_approach(0.01))


class ParallelToWall(unittest.TestCase):
    def test_resistance_matrix_is_symmetric(self):
        # 6 pi mu a^2 F_r* = 8 pi mu a^2 T_t*: F_r* = 4/3 T_t*, in slope and constant
        self.assertAlmostEqual(R.GCB_ROTATION_FORCE[0], 4 / 3 * R.GCB_TRANSLATION_TORQUE[0])
        self.assertAlmostEqual(R.GCB_ROTATION_FORCE[1], 4 / 3 * R.GCB_TRANSLATION_TORQUE[1],
                               delta=2e-4)

    def test_signs(self):
        # Near the wall: drag on translation and rotation (negative), a torque
        # that rolls the translating sphere forward and a force that carries
        # the rotating one along its rolling direction (positive)
        eps = 0.01
        self.assertLess(R.parallel_translation_force(eps), -1.0)
        self.assertLess(R.parallel_rotation_torque(eps), -1.0)
        self.assertGreater(R.parallel_translation_torque(eps), 0.0)
        self.assertGreater(R.parallel_rotation_force(eps), 0.0)

    def test_far_forms(self):
        # Faxen: 1 + 9/16 a/d to first order, 1/(1 - 5/16 (a/d)^3) for rotation
        self.assertAlmostEqual(-R.faxen_translation_force(99.0), 1 + 9 / 16 / 100, delta=1e-4)
        self.assertAlmostEqual(-R.faxen_rotation_torque(1.0), 1 / (1 - 5 / 128), delta=1e-12)

    def test_chaoui_feuillebois_expansion_and_pade_agree(self):
        # Two independent tables of the same exact solution: a mistyped
        # coefficient in either shows as a disagreement in their overlap
        for eps in (0.05, 0.1, 0.2, 0.5, 1.0):
            for near, pade in ((R.CF_TRANSLATION_NEAR, R.CF_TRANSLATION_PADE),
                               (R.CF_ROTATION_NEAR, R.CF_ROTATION_PADE)):
                self.assertAlmostEqual(R._cf_near(near, eps), R._cf_pade(pade, eps), delta=2e-4)

    def test_chaoui_feuillebois_meets_the_asymptotes(self):
        # Goldman, Cox & Brenner (1967a) at the smallest gap (its constants
        # are to three digits), Faxen's reflections far from the wall
        self.assertAlmostEqual(R.parallel_translation_force(1e-3), R.gcb_translation_force(1e-3),
                               delta=5e-3)
        self.assertAlmostEqual(R.parallel_rotation_torque(1e-3), R.gcb_rotation_torque(1e-3),
                               delta=1e-2)
        for eps in (5.0, 10.0):
            self.assertAlmostEqual(R.parallel_translation_force(eps),
                                   R.faxen_translation_force(eps), delta=1e-4)
            self.assertAlmostEqual(R.parallel_rotation_torque(eps),
                                   R.faxen_rotation_torque(eps), delta=1e-4)
        # Between the asymptotic ranges neither asymptote holds (0.5 a: GCB
        # 1.328, Faxen 1.615 for translation): the Pade value is pinned
        self.assertAlmostEqual(-R.parallel_translation_force(0.5), 1.5957, delta=1e-3)
        self.assertAlmostEqual(-R.parallel_rotation_torque(0.5), 1.1105, delta=1e-3)

    def test_sliding_series_meets_its_near_contact_form(self):
        # Jeffrey & Onishi's series against Townsend's near-contact form:
        # 0.05% at 0.01 a, 0.3% at 0.05 a (the O(xi) term, about +0.135 xi)
        for eps, tolerance in ((0.01, 6e-4), (0.02, 1.2e-3), (0.05, 3.5e-3)):
            exact = R.two_spheres_sliding(eps)
            near = R.two_spheres_sliding_asymptotic(eps)
            self.assertLess(abs(near / exact - 1.0), tolerance, eps)
            self.assertGreater(exact, near, "the O(xi) term is positive")
        # Wilson's Lamb's-method values in Townsend's tables, 1e-6
        self.assertAlmostEqual(R.two_spheres_sliding(0.1), 1.39300628 + 0.65987526, delta=2e-6)
        # far apart each sphere tends to its Stokes drag (1) less the
        # interaction: monotone, above 1
        values = [R.two_spheres_sliding(e) for e in sorted(R.SLIDING_EXACT)]
        self.assertTrue(all(a > b for a, b in zip(values, values[1:])))
        self.assertGreater(values[-1], 1.0)
        self.assertTrue(math.isnan(R.two_spheres_sliding(0.3)))


if __name__ == "__main__":
    unittest.main()
