"""Blake's (1971) solution: a Stokeslet near a plane no-slip wall.

J. R. Blake, "A note on the image system for a stokeslet in a no-slip
boundary", Proc. Camb. Phil. Soc. 70 (1971) 303-310.  For a force f at
height h above the wall x_n = 0 (n the wall-normal axis), with r = x - x0,
R = x - x0* (x0* the mirror image of x0) and D = diag(1, 1, -1) in the
(tangential, tangential, normal) frame:

  8 pi eta u_i = [ (d_ij/r + r_i r_j/r^3) - (d_ij/R + R_i R_j/R^3)
                   + 2h D_jk d/dR_k ( h R_i/R^3 - (d_in/R + R_i R_n/R^3) ) ] f_j

Written from the formula, independent of the solver's kernels.
"""

import numpy as np


def velocity(x, x0, f, eta, normal_axis=1):
    """Blake's velocity at points x (n, 3) of the force f at x0 (wall x_n = 0)."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    x0 = np.asarray(x0, dtype=float)
    f = np.asarray(f, dtype=float)
    n = normal_axis
    h = x0[n]
    img = x0.copy()
    img[n] = -h
    r = x - x0
    R = x - img
    rm = np.linalg.norm(r, axis=1)[:, None]
    Rm = np.linalg.norm(R, axis=1)[:, None]

    # Stokeslet minus its image
    u = f / rm + r * (r @ f)[:, None] / rm**3
    u -= f / Rm + R * (R @ f)[:, None] / Rm**3

    # 2h D_jk f_j dphi_i/dR_k,  phi_i = h R_i/R^3 - (d_in/R + R_i R_n/R^3)
    Df = f.copy()
    Df[n] = -Df[n]
    Rn = R[:, n:n + 1]
    RDf = (R @ Df)[:, None]                     # R_k (D f)_k
    dn = np.zeros(3)
    dn[n] = 1
    # dphi_i/dR_k (D f)_k, term by term
    t1 = h * (Df / Rm**3 - 3 * R * RDf / Rm**5)
    t2 = -(-dn[None, :] * RDf / Rm**3)                          # -d(d_in/R)
    t3 = -((Df * Rn + R * Df[n]) / Rm**3 - 3 * R * Rn * RDf / Rm**5)  # -d(R_i R_n/R^3)
    u += 2 * h * (t1 + t2 + t3)
    return u / (8 * np.pi * eta)


def self_check():
    """No slip on the wall and zero divergence: checks of the formula."""
    rng = np.random.default_rng(1)
    x0, f = np.array([0.2, 1.3, -0.4]), np.array([0.7, -0.5, 0.3])
    wall = rng.uniform(-3, 3, (50, 3))
    wall[:, 1] = 0
    slip = np.abs(velocity(wall, x0, f, 1.0)).max()
    pts = rng.uniform(-2, 2, (20, 3))
    pts[:, 1] = rng.uniform(0.2, 3, 20)
    eps, div = 1e-5, 0.0
    for k in range(3):
        d = np.zeros(3)
        d[k] = eps
        div = div + (velocity(pts + d, x0, f, 1.0)[:, k]
                     - velocity(pts - d, x0, f, 1.0)[:, k]) / (2 * eps)
    return slip, np.abs(div).max()


if __name__ == "__main__":
    s, d = self_check()
    print("Blake: max |u| on the wall %.2e, max |div u| %.2e" % (s, d))
