"""Plane Poiseuille flow: FV error against the analytic profile.

u(y) = F/(2 nu) y (H - y) for a slit 0 < y < H driven by the body force F.
Reads the converged U of each case nN/, writes errors.csv (N, h, L2 and max
relative error) with the observed order between successive meshes, and a
plot of the error against h.

Usage: planePoiseuilleErrors.py N1 N2 ...
"""

import os
import sys

import numpy as np

from ggemtools import foam, study


def main(resolutions):
    params = foam.read_dict_values("system/parameters", ["H", "nu", "F"])
    H, nu, F = params["H"], params["nu"], params["F"]
    umax = F * H**2 / (8 * nu)

    rows = []
    for n in resolutions:
        case = "n%d" % n
        time = study.latest_time(case)
        U = foam.read_internal_field(os.path.join(case, time, "U"))
        C = study.cell_centres(case)
        exact = F / (2 * nu) * C[:, 1] * (H - C[:, 1])
        err = U[:, 0] - exact
        rows.append((n, H / n,
                     np.sqrt(np.mean(err**2)) / umax,
                     np.max(np.abs(err)) / umax,
                     np.max(np.abs(U[:, 1])) / umax))

    study.write_convergence("errors.csv", rows,
                            ["nCells", "h", "L2", "Linf", "maxUy"])
    study.plot_convergence("planePoiseuille.png", rows,
                           "plane Poiseuille: error of u against u(y) = F y (H-y)/(2 nu)")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]])
