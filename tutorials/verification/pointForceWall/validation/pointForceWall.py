"""A regularised point force near a plane wall against Blake's solution.

Usage:
    pointForceWall.py setup            (in a case) 0/U with Blake's velocity
                                       on the outer faces, no slip on y = 0
    pointForceWall.py errors CASE ...  errors of the total velocity Utotal of
                                       each case: errors.csv, samples, plot

The error is taken at the cell centres farther than two cells from the
force (the regularisation, width 1/xi = h_mesh/2, changes the flow only
within a few widths of the force), relative to the free-space Stokeslet's
speed |f|/(8 pi eta r) there (Blake's velocity vanishes on the wall, so a
pointwise relative error divides by zero next to it): the maximum over all
such cells, and over those also more than two cells from the wall; and the
L2 error relative to the L2 norm of Blake's velocity.
"""

import os
import re
import sys

import numpy as np

from ggemtools import blake, foam, study

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  Written by pointForceWall.py: Blake's velocity on the outer faces
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    location    "0";
    object      U;
}
"""


def parameters(case="."):
    text = open(os.path.join(case, "system", "parameters")).read()
    prm = foam.read_dict_values(os.path.join(case, "system", "parameters"),
                                ["h", "nu", "cellsPerUnit", "alpha", "xiCells"])
    over = os.path.join(case, "system", "parameters.override")
    if os.path.exists(over):
        for k, v in re.findall(r"(\w+)\s+([-0-9.eE+]+)\s*;", open(over).read()):
            prm[k] = float(v)
    m = re.search(r"^\s*force\s*\(([^)]*)\)", text, flags=re.M)
    prm["force"] = np.array([float(v) for v in m.group(1).split()])
    return prm


def setup():
    prm = parameters()
    x0 = np.array([0, prm["h"], 0])
    Cb = foam.read_patch_field("0/C", "outer")
    ub = blake.velocity(Cb, x0, prm["force"], prm["nu"])

    # The box is closed: remove the (second-order) net flux of the sampled
    # face values, which would make the discrete problem unsolvable.  Faces
    # are the cube's: outward normals from the face centres, equal areas.
    box = foam.read_dict_values("system/parameters", ["B", "Y"])
    lo = np.array([-box["B"], 0, -box["B"]])
    hi = np.array([box["B"], box["Y"], box["B"]])
    normals = np.zeros_like(Cb)
    for k in range(3):
        normals[np.isclose(Cb[:, k], hi[k], atol=1e-9), k] = 1
        normals[np.isclose(Cb[:, k], lo[k], atol=1e-9), k] = -1
    assert np.all(np.abs(normals).sum(axis=1) == 1), "a face off the box"
    q = np.sum(np.sum(ub * normals, axis=1)) / len(ub)
    ub -= q * normals
    with open("0/U", "w") as f:
        f.write(HEADER)
        f.write("dimensions      [0 1 -1 0 0 0 0];\n\n")
        f.write("internalField   uniform (0 0 0);\n\nboundaryField\n{\n")
        f.write("    wall\n    {\n        type ggemVelocity;\n"
                "        uWall uniform (0 0 0);\n    }\n")
        f.write("    outer\n    {\n        type ggemVelocity;\n"
                "        uWall nonuniform List<vector> %d\n(\n" % len(ub))
        f.writelines("(%.17g %.17g %.17g)\n" % tuple(v) for v in ub)
        f.write(");\n    }\n}\n")


def errors(cases):
    rows = []
    for case in cases:
        prm = parameters(case)
        hm = 1 / prm["cellsPerUnit"]
        x0 = np.array([0, prm["h"], 0])
        time = study.latest_time(case)
        C = foam.read_internal_field(os.path.join(case, "0", "C"))
        U = foam.read_internal_field(os.path.join(case, time, "Utotal"))
        ub = blake.velocity(C, x0, prm["force"], prm["nu"])
        r = np.linalg.norm(C - x0, axis=1)
        far = r > 2 * hm
        e = np.linalg.norm(U - ub, axis=1)
        scale = np.linalg.norm(prm["force"]) / (8 * np.pi * prm["nu"] * r)
        rel = e / scale
        offWall = far & (C[:, 1] > 2 * hm)
        mb = np.linalg.norm(ub, axis=1)
        rows.append((case, prm["cellsPerUnit"], hm, prm["alpha"],
                     prm["alpha"] * hm, prm["xiCells"] / hm,
                     rel[far].max(), rel[offWall].max(),
                     np.sqrt(np.sum(e[far]**2) / np.sum(mb[far]**2))))

        # The samples, for an independent recomputation of the reference
        with open("samples_%s.csv" % case, "w") as f:
            f.write("# regularised point force near a plane no-slip wall "
                    "(ggemCapsuleFoam, case %s)\n" % case)
            f.write("# force (%g %g %g) at (%g %g %g); wall: the plane y = 0; "
                    "viscosity %g; regularisation width 1/xi = %g\n"
                    % (tuple(prm["force"]) + tuple(x0) + (prm["nu"], hm / prm["xiCells"])))
            f.write("# total velocity at the cell centres farther than two "
                    "cells (%g) from the force\n" % (2 * hm))
            f.write("x,y,z,ux,uy,uz\n")
            for c, u in zip(C[far], U[far]):
                f.write("%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n" % (tuple(c) + tuple(u)))

    cols = ["case", "cellsPerUnit", "h", "alpha", "alphaH", "xi",
            "maxRelError", "maxRelErrorOffWall", "L2RelError"]
    with open("errors.csv", "w") as f:
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(r[0] + "," + ",".join("%.6g" % v for v in r[1:]) + "\n")
    print(open("errors.csv").read())

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 4))
    a0 = rows[0][3]
    mesh = [r for r in rows if r[3] == a0]
    ax.loglog([r[2] for r in mesh], [r[6] for r in mesh], "o-", label="max, alpha %g" % a0)
    ax.loglog([r[2] for r in mesh], [r[7] for r in mesh], "^-", label="max off the wall")
    ax.loglog([r[2] for r in mesh], [r[8] for r in mesh], "s-", label="L2, alpha %g" % a0)
    for r in rows:
        if r[3] != a0:
            ax.loglog([r[2]], [r[6]], "x", ms=9, label="max, alpha %g" % r[3])
    ax.set_xlabel("mesh spacing")
    ax.set_ylabel("|u - u_Blake| / |u_Stokeslet|  (r > 2 cells)")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("pointForceWall.png", dpi=120)


if __name__ == "__main__":
    if sys.argv[1] == "setup":
        setup()
    else:
        errors(sys.argv[2:])
