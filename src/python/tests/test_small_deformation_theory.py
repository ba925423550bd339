"""The small-deformation theory the shear validation compares with, derived
from scratch (Lamb's solution) and checked against published results:
Chaffey & Brenner's (1967) drop relaxation, Taylor's (1932) drop stresslet
and Schowalter, Chaffey & Brenner's (1968) drop N1 at every viscosity ratio,
and Barthes-Biesel & Rallison's (1981) capsule deformation."""

import math
import unittest

from ggemtools import smalldeformation as sd


class SmallDeformationTheory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.d = sd.derive()

    def test_drop_relaxation_time_is_chaffey_brenner(self):
        import sympy as sp
        self.assertEqual(sp.simplify(self.d["dropRelaxationTime"] - self.d["chaffeyBrenner"]), 0)

    def test_deformation_is_barthes_biesel_rallison_and_free_of_lambda(self):
        lam, K = self.d["symbols"]
        k = self.d["k"]
        self.assertNotIn(lam, k.free_symbols)
        self.assertAlmostEqual(float(k.subs(K, 3)), 25.0 / 12.0, places=14)
        for C in (1, 10):
            self.assertAlmostEqual(float(k.subs(K, 1 + 2 * C)),
                                   1.25 * (2 + 3 * C) / (1 + 2 * C), places=14)

    def test_drop_stresslet_is_taylor_and_its_n1_schowalter_chaffey_brenner(self):
        import sympy as sp
        self.assertEqual(sp.simplify(self.d["dropStresslet"] - self.d["taylor"]), 0)
        self.assertEqual(sp.simplify(self.d["dropN1"] - self.d["schowalter"]), 0)

    def test_capsule_stresslet_is_the_rigid_sphere_and_n1_free_of_lambda(self):
        import sympy as sp
        lam, K = self.d["symbols"]
        # Batchelor 1970: S = (20/3) pi eta a^3 E, S_xy = (10/3) pi eta a^3 gammaDot
        self.assertEqual(sp.simplify(self.d["rigidStresslet"] - sp.Rational(10, 3)), 0)
        self.assertNotIn(lam, self.d["n1"].free_symbols)
        for law, C in (("neoHookean", 0), ("Skalak", 1), ("Skalak", 10)):
            Kv = sd.area_modulus(law, C)
            self.assertAlmostEqual(float(self.d["n1"].subs(K, Kv)), sd.normal_stress_slope(Kv),
                                   places=12)
        self.assertAlmostEqual(sd.normal_stress_slope(3.0), 95.0 / 6.0, places=14)

    def test_mode_matrices_and_the_linear_response(self):
        import math
        lam, K = self.d["symbols"]
        for lv in (0.2, 1, 5, 10):
            for Kv in (3, 21):
                Q, cE = sd.mode_matrices(lv, Kv)
                for i in range(2):
                    self.assertAlmostEqual(float(self.d["cE"][i].subs({lam: lv})), cE[i],
                                           places=12)
                    for j in range(2):
                        self.assertAlmostEqual(float(self.d["Q"][i, j].subs({K: Kv, lam: lv})),
                                               Q[i][j], places=12)
        A, B = sorted((s for s in self.d["fr"].free_symbols if str(s) in ("A", "B")), key=str)
        for Kv in (3, 21):
            F = sd.membrane_load(Kv)
            for row, name in enumerate(("fr", "ft")):
                e = self.d[name].subs(K, Kv)
                self.assertAlmostEqual(float(e.coeff(A)), F[row][0], places=12)
                self.assertAlmostEqual(float(e.coeff(B)), F[row][1], places=12)
        # The linear stresslet tends to the rigid sphere's and to n1 Ca
        for lv in (0.2, 10):
            Sxy, n1 = sd.linear_stresslet(1e-5, lv, 3.0)
            self.assertAlmostEqual(Sxy, 10.0 / 3.0, places=6)
            self.assertAlmostEqual(n1 / sd.normal_stress_slope(3.0), 1, places=5)
        # The linear response's steady state tends to k Ca and pi/4 - c Ca
        for lv in (0.2, 10):
            Ca = 1e-4
            D, theta = sd.linear_response([1e4 * (2 * lv + 3)], Ca, lv, 3.0)
            self.assertAlmostEqual(D[0] / Ca / sd.deformation_slope(3.0), 1, places=5)
            self.assertAlmostEqual((math.pi / 4 - theta[0]) / Ca / sd.inclination_slope(lv, 3.0),
                                   1, places=3)

    def test_load_tends_to_the_rigid_sphere_traction(self):
        import numpy as np
        # The exact rigid-sphere solution: Stokes, at rest on the sphere, and
        # its traction 5 E.n, which is -(the linear load) as Ca -> 0
        for pt in ((0.3, -0.5, math.sqrt(0.66)), (0.0, 0.6, -0.8), (1.0, 0.0, 0.0)):
            t, residual, u = sd.rigid_sphere_traction(pt)
            self.assertEqual(max(abs(v) for v in residual + u), 0.0)
            En = (0.5 * pt[1], 0.5 * pt[0], 0.0)
            for i in range(3):
                self.assertAlmostEqual(t[i], 5 * En[i], places=12)
        for lv in (0.2, 1, 10):
            for Kv in (3.0, 21.0):
                a = sd.linear_load(1e-9, lv, Kv)
                for got, want in zip(a, (-2.5, -1.25, 0.0, 0.0)):
                    self.assertAlmostEqual(got, want, places=5)
        # The lag's part grows linearly with Ca and with the viscosity ratio
        self.assertLess(sd.linear_load(0.01, 1, 3.0)[2], -0.1)
        self.assertLess(sd.linear_load(0.01, 10, 3.0)[2], sd.linear_load(0.01, 1, 3.0)[2])

    def test_rigid_sphere_tension_carries_the_load_and_reaches_five_halves(self):
        import numpy as np
        import sympy as sp
        # Its surface divergence P_ik d_k tau_ij (tau extended as a function
        # of x/|x|) is the load -5 E.n at every point: equilibrium
        x, y, z = sp.symbols("x y z", real=True)
        X = sp.Matrix([x, y, z])
        n = X / sp.sqrt(x**2 + y**2 + z**2)
        P = sp.eye(3) - n * n.T
        E = sp.Matrix([[0, sp.Rational(1, 2), 0], [sp.Rational(1, 2), 0, 0], [0, 0, 0]])
        tau = 5 * (P * E * P + (n.T * E * n)[0] * P)
        div = [sum(P[i, k] * sp.diff(tau[i, j], X[k]) for i in range(3) for k in range(3))
               for j in range(3)]
        for pt in ((0.3, -0.5, math.sqrt(0.66)), (2 / 7, 3 / 7, 6 / 7), (0.0, 0.6, -0.8)):
            at = dict(zip((x, y, z), [sp.nsimplify(c) for c in pt]))
            En = (0.5 * pt[1], 0.5 * pt[0], 0.0)
            for j in range(3):
                self.assertAlmostEqual(float(div[j].subs(at)), -5 * En[j], places=12)
            # the numeric form is the same tensor
            num = sd.rigid_sphere_tension(np.array([pt]))[0]
            for i in range(3):
                for j in range(3):
                    self.assertAlmostEqual(num[i, j], float(tau[i, j].subs(at)), places=12)
        # Tangent to the sphere, and its principal values span -5/2 to 5/2
        rng = np.random.default_rng(1)
        v = rng.normal(size=(20000, 3))
        v /= np.linalg.norm(v, axis=1)[:, None]
        t = sd.rigid_sphere_tension(v)
        self.assertLess(np.abs(np.einsum("pij,pj->pi", t, v)).max(), 1e-12)
        w = np.linalg.eigvalsh(t)
        self.assertAlmostEqual(w.max(), 2.5, delta=2e-3)
        self.assertAlmostEqual(w.min(), -2.5, delta=2e-3)
        self.assertLess(w.max(), 2.5 + 1e-12)

    def test_fit_load_modes_recovers_the_modes_of_a_sampled_load(self):
        import numpy as np
        # A latitude-longitude triangulation of a sphere of radius 1.3 about
        # (1, 2, 3); the load sampled at its points with known coefficients
        nt, nphi = 40, 80
        th = (np.arange(nt) + 0.5) * math.pi / nt
        ph = np.arange(nphi) * 2 * math.pi / nphi
        T, P = np.meshgrid(th, ph, indexing="ij")
        n = np.stack([np.sin(T) * np.cos(P), np.sin(T) * np.sin(P), np.cos(T)], -1).reshape(-1, 3)
        n = np.vstack([n, [[0, 0, 1], [0, 0, -1]]])
        X = np.array([1.0, 2.0, 3.0]) + 1.3 * n
        tris = []
        N0, S0 = nt * nphi, nt * nphi + 1
        for j in range(nphi):
            jn = (j + 1) % nphi
            tris.append((N0, j, jn))
            tris.append((S0, (nt - 1) * nphi + jn, (nt - 1) * nphi + j))
        for i in range(nt - 1):
            for j in range(nphi):
                jn = (j + 1) % nphi
                a, b, c, d = i * nphi + j, i * nphi + jn, (i + 1) * nphi + j, (i + 1) * nphi + jn
                tris += [(a, c, d), (a, d, b)]
        want = np.array([-2.4, -1.3, -0.17, -0.02, 0.4])
        T1 = np.array([[0, 1, 0], [1, 0, 0], [0, 0, 0.]])
        T2 = np.diag([1.0, -1.0, 0.0])
        F = want[4] * n
        for k, Tk in enumerate((T1, T2)):
            Tn = n @ Tk
            Y = np.sum(Tn * n, axis=1)[:, None]
            F = F + want[2 * k] * Y * n + want[2 * k + 1] * 2 * (Tn - Y * n)
        coef, rest = sd.fit_load_modes(X, tris, F)
        for got, w in zip(coef, want):
            self.assertAlmostEqual(got, w, delta=2e-3 * abs(w) + 1e-4)
        self.assertLess(rest, 5e-3)
        # The rigid sphere's traction is the mode (2.5, 1.25) of T1 alone
        coef, rest = sd.fit_load_modes(X, tris, 5 * np.stack([0.5 * n[:, 1], 0.5 * n[:, 0],
                                                              0 * n[:, 0]], axis=1))
        for got, w in zip(coef, (2.5, 1.25, 0, 0, 0)):
            self.assertAlmostEqual(got, w, delta=5e-3)
        # A part beyond the l = 2 modes is left as the remainder (an l = 3
        # normal load, orthogonal to every mode)
        coef, rest = sd.fit_load_modes(X, tris, F + (n[:, 2]**3 - 0.6 * n[:, 2])[:, None] * n)
        self.assertGreater(rest, 0.02)

    def test_closed_forms_match_the_derivation(self):
        lam, K = self.d["symbols"]
        for law, C in (("neoHookean", 0), ("Skalak", 1), ("Skalak", 10)):
            Kv = sd.area_modulus(law, C)
            self.assertAlmostEqual(float(self.d["k"].subs(K, Kv)), sd.deformation_slope(Kv),
                                   places=12)
            for lv in (0.2, 1, 5, 10):
                self.assertAlmostEqual(float(self.d["c"].subs({K: Kv, lam: lv})),
                                       sd.inclination_slope(lv, Kv), places=12)
        # neo-Hookean: c = (209 lam + 276)/240
        self.assertAlmostEqual(sd.inclination_slope(1.0, 3.0), 485.0 / 240.0, places=14)


if __name__ == "__main__":
    unittest.main()
