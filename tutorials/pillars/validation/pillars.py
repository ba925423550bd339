"""Capsules through the pillar array: paths and lateral displacement.

Usage: pillars.py CASE ...   (cases pillars_Ca<Ca>)

Per case, from the capsule's time series: its centroid's path, the lateral
position y_c where the path crosses the lines midway between the rows (x
= k rowPitch - rowPitch/2, k = 0 .. nRows), the displacement per row (the
change of y_c from before the first row to after the last, over the rows),
the smallest gap to the pillars and walls (wallGap), the largest area
change, and whether it reached the last line or left through the outlet.
Writes pillars.csv and pillars.png (the paths over the pillars).
"""
import csv
import math
import os
import sys

import numpy as np

from ggemtools import capsules, foam


def crossings(x, y, lines):
    """y where the path x(t), y(t) first crosses each x line (nan: not reached)."""
    out = []
    for xl in lines:
        i = np.nonzero((x[:-1] < xl) & (x[1:] >= xl))[0]
        if len(i) == 0:
            out.append(float("nan"))
            continue
        k = i[0]
        f = (xl - x[k]) / (x[k + 1] - x[k])
        out.append(float(y[k] + f * (y[k + 1] - y[k])))
    return out


def main(cases):
    keys = ("Rp", "pitch", "rowPitch", "rowShift", "nRows", "W", "Ca", "x0", "y0")
    rows, paths = [], []
    for case in cases:
        p = {k: foam.parameter(case, k) for k in keys}
        s = capsules.read_series(case)
        x, y = s["cx"], s["cy"]
        nRows = int(p["nRows"])
        lines = [k * p["rowPitch"] - 0.5 * p["rowPitch"] for k in range(nRows + 1)]
        yl = crossings(x, y, lines)
        gap = s["wallGap"][s["wallGap"] >= 0]
        row = {"case": case, "Ca": p["Ca"], "x0": p["x0"], "y0": p["y0"],
               "reachedEnd": bool(np.isfinite(yl[-1])),
               "displacementPerRow": (yl[-1] - yl[0]) / nRows if np.isfinite(yl[-1])
               else float("nan"),
               "minWallGap": float(gap.min()) if len(gap) else float("nan"),
               "maxAreaChange": float(np.max(np.abs(s["areaRatio"] - 1))),
               "volumeDrift": float(s["volumeRatio"][-1] - 1),
               "tEnd": float(s["Time"][-1])}
        for k, v in enumerate(yl):
            row["y_line%d" % k] = v
        rows.append(row)
        paths.append((p["Ca"], x, y))

    with open("pillars.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    nl = len([k for k in rows[0] if k.startswith("y_line")])
    print("%-16s %6s " % ("case", "Ca") + " ".join("%8s" % ("y%d" % k) for k in range(nl))
          + " %10s %9s %8s" % ("dy/row", "min gap", "dA/A"))
    for r in rows:
        print("%-16s %6g " % (r["case"], r["Ca"])
              + " ".join("%8.3f" % r["y_line%d" % k] for k in range(nl))
              + " %10.4f %9.3f %8.4f" % (r["displacementPerRow"], r["minWallGap"],
                                         r["maxAreaChange"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    p = {k: foam.parameter(cases[0], k) for k in keys}
    fig, ax = plt.subplots(figsize=(8, 4))
    for k in range(int(p["nRows"])):
        for j in range(-10, 11):
            yc = k * p["rowShift"] + j * p["pitch"]
            if abs(yc) < 0.5 * p["W"] + p["Rp"]:
                ax.add_patch(plt.Circle((k * p["rowPitch"], yc), p["Rp"], color="0.8"))
    for Ca, x, y in paths:
        ax.plot(x, y, label="Ca %g" % Ca)
    ax.axhline(0.5 * p["W"], color="k", lw=1)
    ax.axhline(-0.5 * p["W"], color="k", lw=1)
    ax.set_aspect("equal")
    ax.set_xlabel("x / a")
    ax.set_ylabel("y / a")
    ax.set_title("capsule centroids through the pillar array (rows shifted %.2g a)"
                 % p["rowShift"], fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("pillars.png", dpi=90)


if __name__ == "__main__":
    main(sys.argv[1:])
