"""Relative viscosity and normal-stress differences of the capsule suspension
in shear (suspensionShear tutorial), from the particle stress of the
capsules' stresslets (suspensionStress function object).

Usage: suspensionShear.py CASE

Writes suspensionShear.csv (the time series' mean over the second half of
the run: phi, eta_r, N1, N2, and the smallest gaps between capsules and to
the walls over the run) and suspensionShear.png (eta_r, N1 and N2 against
time), and prints them beside the rigid-sphere limits: Einstein
1 + 5/2 phi and Batchelor & Green (1972) 1 + 5/2 phi + 5.2 phi^2, which
deformable capsules fall below (they align with the flow and thin it).
"""
import csv
import glob
import os
import sys

import numpy as np

from ggemtools import readers


def main(case):
    s = readers.read_time_series(os.path.join(case, "postProcessing", "suspension", "0",
                                              "suspensionStress.dat"))
    t = s["Time"]
    late = t >= 0.5 * t[-1]
    phi = float(np.mean(s["phi"][late]))
    row = {
        "tEnd": float(t[-1]),
        "phi": phi,
        "etaRelative": float(np.mean(s["etaRelative"][late])),
        "N1": float(np.mean(s["N1"][late])),
        "N2": float(np.mean(s["N2"][late])),
        "einstein": 1 + 2.5 * phi,
        "batchelorGreen": 1 + 2.5 * phi + 5.2 * phi**2,
    }
    gapC, gapW, n = np.inf, np.inf, 0
    for f in glob.glob(os.path.join(case, "postProcessing", "capsules", "0", "*.dat")):
        c = readers.read_time_series(f)
        n += 1
        if "gapCapsule" in c:
            g = c["gapCapsule"][c["gapCapsule"] >= 0]
            w = c["gapWall"][c["gapWall"] >= 0]
            gapC = min(gapC, g.min()) if g.size else gapC
            gapW = min(gapW, w.min()) if w.size else gapW
    row.update(capsules=n, minGapCapsules=float(gapC), minGapWall=float(gapW))
    with open("suspensionShear.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        w.writeheader()
        w.writerow(row)
    print("capsules %d, phi %.4f, t* = %g (mean over t* >= %g)" % (
        n, phi, row["tEnd"], 0.5 * row["tEnd"]))
    print("eta_r %.4f (Einstein %.4f, Batchelor & Green %.4f for rigid spheres)" % (
        row["etaRelative"], row["einstein"], row["batchelorGreen"]))
    print("N1/(eta gammaDot) %.4f, N2/(eta gammaDot) %.4f" % (row["N1"], row["N2"]))
    print("smallest gap between capsules' points %.4f, to a wall %.4f" % (
        row["minGapCapsules"], row["minGapWall"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ax.plot(t, s["etaRelative"], label="eta_r")
    ax.plot(t, 1 + s["N1"], label="1 + N1")
    ax.plot(t, 1 + s["N2"], label="1 + N2")
    ax.axhline(row["einstein"], ls="--", lw=0.8, color="k", label="Einstein (rigid)")
    ax.set_xlabel("gammaDot t")
    ax.set_title("%d capsules, phi = %.3f" % (n, phi))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("suspensionShear.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
