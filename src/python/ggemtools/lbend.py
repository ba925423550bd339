"""The capsule through the L-bend: area change against time, the shapes at
the paper's positions A-F, and the largest stresses in SI units.

Usage: python3 -m ggemtools.lbend CASE ...     (one case per run)

Writes lBend.csv (per case: the largest area change and where it happens,
the area change upstream and far downstream, the largest force density in
Pa and tension in N/m, the assumptions of the SI conversion),
lBend_area.png (A/A0 - 1 against t Ubar/a) and lBend_shapes.png (the
membrane at A-F in the plane of the bend, coloured by |force density|).

Positions (centroid): A upstream x = -8a, B entering the bend x = -1a,
C the corner (closest to (1.5a, 1.5a)), D leaving it y = 4.5a, E y = 8a,
F y = 14a (or the last write).
"""

import csv
import os
import re
import sys

import numpy as np

from ggemtools import foam, readers


def params(case):
    """The case's settings as OpenFOAM reads them (foamDictionary: the
    overrides and the red-cell preset of system/parameters applied)."""
    keys = ["a", "W", "Lu", "Ld", "S", "Ubar", "nu", "Ca", "CB",
            "radiusSI", "viscositySI", "EsSI", "x0"]
    v = {k: foam.parameter(case, k) for k in keys}
    v["C"] = foam.parameter(case, "C", float("nan"))
    v["viscosityRatio"] = foam.parameter(case, "viscosityRatio", 1.0)
    v["law"] = foam.word_parameter(case, "law", "neoHookean")
    v["shape"] = foam.word_parameter(case, "shape", "sphere")
    return v


def label(p):
    """Legend of a run: its law, Ca, and C for Skalak (and lambda, the shape)."""
    if p["law"] == "Skalak":
        out = "Skalak C = %g, Ca = %g" % (p["C"], p["Ca"])
    else:
        out = "neo-Hookean, Ca = %g" % p["Ca"]
    if p.get("viscosityRatio", 1) != 1:
        out += ", lambda = %g" % p["viscosityRatio"]
    if p.get("shape", "sphere") != "sphere":
        out += ", " + p["shape"]
    return out


def series(case):
    return readers.read_series(case)


def read_vtp(path):
    """Points and |force density| of a membrane .vtp."""
    pts, data = readers.read_vtp(path)
    return pts, np.linalg.norm(data["forceDensity"], axis=1)


def positions(s):
    x, y = s["cx"], s["cy"]
    t = s["Time"]
    out = {}
    def first(cond):
        i = np.argmax(cond)
        return t[i] if cond.any() else None
    out["A"] = first(x >= -8)
    out["B"] = first(x >= -1)
    out["C"] = t[np.argmin((x - 1.5)**2 + (y - 1.5)**2)]
    out["D"] = first(y >= 4.5)
    out["E"] = first(y >= 8)
    out["F"] = first(y >= 14) or t[-1]
    return out


def vtk_files(case):
    return readers.read_vtp_series(os.path.join(case, "VTK", "capsule0.vtp.series"))


def main(cases):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    fig, ax = plt.subplots(figsize=(7, 4))
    shapesFig, sax = plt.subplots(figsize=(6, 6))
    p0 = params(cases[0])
    W, Lu, Ld = p0["W"], p0["Lu"], p0["Ld"]
    # channel outline
    sax.plot([-Lu, W, W], [0, 0, W + Ld], "k-", lw=1)
    sax.plot([-Lu, 0, 0], [W, W, W + Ld], "k-", lw=1)

    for k, case in enumerate(cases):
        p = params(case)
        s = series(case)
        t, dA = s["Time"], s["areaRatio"] - 1
        ax.plot(t, 100 * dA, label=label(p))

        imax = int(np.argmax(dA))
        pos = positions(s)
        band = (s["cx"] >= -10) & (s["cx"] <= -6)
        upstream = dA[band] if band.any() else dA[:1]
        downstream = dA[s["cy"] >= 10] if (s["cy"] >= 10).any() else dA[-1:]
        row = {
            "case": case, "law": p["law"], "C": p["C"] if p["law"] == "Skalak" else float("nan"),
            "Ca": p["Ca"], "CB": p["CB"],
            "maxAreaChange": dA[imax], "tAtMax": t[imax],
            "xAtMax": s["cx"][imax], "yAtMax": s["cy"][imax],
            "areaChangeUpstream": float(np.mean(upstream)),
            "areaChangeDownstreamEnd": float(downstream[-1]),
            "minAreaChangeDownstream": float(downstream.min()),
            "tEnd": t[-1], "yEnd": s["cy"][-1],
            "volumeDrift": s["volumeRatio"][-1]/s["volumeRatio"][0] - 1,
            "maxForceDensity": float(s["maxForce"].max()),
            "maxTension": float(s["maxTension"].max()),
        }
        if "rmsForce" in s:
            row["maxRmsForce"] = float(s["rmsForce"].max())
        for key in ("A", "B", "C", "D", "E", "F"):
            row["t" + key] = pos[key] if pos[key] is not None else float("nan")
        if "maxForcePa" in s:
            row["maxForcePa"] = float(s["maxForcePa"].max())
            row["maxTensionNperM"] = float(s["maxTensionSI"].max())
            if "rmsForcePa" in s:
                row["maxRmsForcePa"] = float(s["rmsForcePa"].max())
            # SI of the run: Es_SI = EsSI*0.15/Ca (fixed flow rate)
            EsSI = p["EsSI"] * 0.15 / p["Ca"]
            Ubar = p["Ca"] * EsSI / p["viscositySI"]
            area = p["W"] * p["S"] * p["radiusSI"]**2
            row["radiusSI_m"] = p["radiusSI"]
            row["viscositySI_Pas"] = p["viscositySI"]
            row["EsSI_Npm"] = EsSI
            row["UbarSI_mps"] = Ubar
            row["flowRateSI_uLph"] = Ubar * area * 1e9 * 3600
        rows.append(row)

        if k == 0:
            files = vtk_files(case)
            times = np.array([f[0] for f in files])
            for key in ("A", "B", "C", "D", "E", "F"):
                if pos[key] is None:
                    continue
                j = int(np.argmin(np.abs(times - pos[key])))
                pts, F = read_vtp(files[j][1])
                order = np.argsort(pts[:, 2])
                sc = sax.scatter(pts[order, 0], pts[order, 1], c=F[order], s=1.5,
                                 cmap="viridis", vmin=0, vmax=row["maxForceDensity"])
                c = pts.mean(axis=0)
                # label beside the shape: above it upstream, left of it after
                xy = (c[0] - 0.3, c[1] + 1.3) if c[0] < 0 else (c[0] - 2.3, c[1])
                sax.annotate(key, xy, fontsize=10, fontweight="bold")
            shapesFig.colorbar(sc, ax=sax, label="|force density| (Es/a)")

    ax.set_xlabel("t Ubar / a")
    ax.set_ylabel("area change A/A0 - 1 (%)")
    ax.legend()
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig("lBend_area.png", dpi=130)

    sax.set_aspect("equal")
    sax.set_xlim(-10, W + 2)
    sax.set_ylim(-2, 18)
    sax.set_title("L-bend, %s: the capsule at A-F" % label(params(cases[0])), fontsize=9)
    shapesFig.tight_layout()
    shapesFig.savefig("lBend_shapes.png", dpi=130)

    keys = list(rows[0].keys())
    with open("lBend.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    print(open("lBend.csv").read())


if __name__ == "__main__":
    main(sys.argv[1:])
