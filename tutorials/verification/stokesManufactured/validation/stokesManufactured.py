"""Manufactured steady Stokes solution on the periodic square [0, 2 pi]^2.

    u = (sin x cos y, -cos x sin y, 0),  p = P0 sin x sin y,
    F = -nu lap u + grad p = 2 nu u + grad p.

Usage:
    stokesManufactured.py force          (in a case) write 0/F from 0/C
    stokesManufactured.py errors N1 ...  errors of the cases nN1, ... against
                                         the exact solution: errors.csv, plot
"""

import os
import sys

import numpy as np

from ggemtools import foam, study


def exact(C, nu, P0):
    x, y = C[:, 0], C[:, 1]
    u = np.column_stack([np.sin(x) * np.cos(y), -np.cos(x) * np.sin(y),
                         np.zeros_like(x)])
    p = P0 * np.sin(x) * np.sin(y)
    gradp = np.column_stack([P0 * np.cos(x) * np.sin(y),
                             P0 * np.sin(x) * np.cos(y), np.zeros_like(x)])
    return u, p, 2 * nu * u + gradp


def write_force():
    prm = foam.read_dict_values("system/parameters", ["nu", "P0"])
    C = foam.read_internal_field("0/C")
    F = exact(C, prm["nu"], prm["P0"])[2]
    foam.write_vol_field(".", "0", "F", F, "[0 1 -2 0 0 0 0]")


def errors(resolutions):
    prm = foam.read_dict_values("system/parameters", ["nu", "P0"])
    rows = []
    for n in resolutions:
        case = "n%d" % n
        time = study.latest_time(case)
        C = foam.read_internal_field(os.path.join(case, "0", "C"))
        U = foam.read_internal_field(os.path.join(case, time, "U"))
        p = foam.read_internal_field(os.path.join(case, time, "p"))
        ue, pe, _ = exact(C, prm["nu"], prm["P0"])
        du = np.linalg.norm(U - ue, axis=1)
        dp = (p - p.mean()) - (pe - pe.mean())
        rows.append((n, 2 * np.pi / n,
                     np.sqrt(np.mean(du**2) / np.mean(np.sum(ue**2, axis=1))),
                     du.max() / np.linalg.norm(ue, axis=1).max(),
                     np.sqrt(np.mean(dp**2) / np.mean(pe**2))))
    study.write_convergence("errors.csv", rows, ["nCells", "h", "L2", "Linf", "L2p"],
                            error_columns=("L2", "Linf", "L2p"))
    study.plot_convergence("stokesManufactured.png", rows,
                           "manufactured Stokes flow: error of U (and p) against the exact solution",
                           columns=("L2", "Linf", "L2p"))


if __name__ == "__main__":
    if sys.argv[1] == "force":
        write_force()
    else:
        errors([int(a) for a in sys.argv[2:]])
