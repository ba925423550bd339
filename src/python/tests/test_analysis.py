"""Tests of ggemtools' analysis helpers against results known in closed form."""

import unittest

import numpy as np

from ggemtools import blake, capsules, study


class Analysis(unittest.TestCase):
    def test_late_mean(self):
        t = np.linspace(0, 10, 101)
        self.assertAlmostEqual(capsules.late_mean(t, t, 2), 9.0)

    def test_curve_deviation_of_a_scaled_curve(self):
        # y = 1.02 yr: the rms relative difference is 2% at every time
        t = np.linspace(0, 5, 51)
        yr = 1 + t**2
        self.assertAlmostEqual(capsules.curve_deviation(t, 1.02 * yr, t, yr), 0.02)
        self.assertTrue(np.isnan(capsules.curve_deviation(t[:2], yr[:2], t, yr)))

    def test_observed_order_of_a_second_order_error(self):
        h = np.array([0.4, 0.2, 0.1])
        orders = study.observed_orders(h, 3 * h**2)
        self.assertIsNone(orders[0])
        np.testing.assert_allclose(orders[1:], 2.0)

    def test_blake_solution(self):
        # Blake's image system: no slip on the wall, solenoidal
        slip, div = blake.self_check()
        self.assertLess(slip, 1e-12)
        self.assertLess(div, 1e-6)


if __name__ == "__main__":
    unittest.main()
