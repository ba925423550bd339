"""Neo-Hookean capsule in simple shear: D(t*), steady D and inclination
against the published curves (docs/refdata), in this project's convention
Ca = eta gammaDot a / G_s (the sources that write the law with E = 3 G_s
have Ca_theirs = Ca/3; the data files give both).

Usage: shearFlow.py CASE ...   (cases walls_Ca<Ca>[_H<H>], unbounded_Ca<Ca>)

Writes
    steadyD.csv             per case: steady D and inclination, the
                            references' steady D, the deviations, the
                            volume drift and the largest area ratio
    shearFlow_D.png         D(t*) with the references
    shearFlow_steadyD.png   steady D and inclination against Ca, with the
                            references and small-deformation theory
    shearFlow_walls.png     steady D against a/H at Ca = 0.3
Steady values: the mean over the last quarter of a run (at least 1 time
unit); a reference's: its mean over its last 2 time units, for references
that reach t* >= 5.  curveDev[source]: the rms relative difference of
D(t*) from the reference's curve over their common times t* >= 0.5.
"""

import collections
import csv
import os
import re
import sys

import numpy as np

from ggemtools import capsules, project_dir


def settings(case):
    text = open(os.path.join(case, "system", "parameters.override")).read()
    base = open(os.path.join(case, "system", "parameters")).read()
    def value(key, text):
        m = re.search(r"\b%s\s+([^;\s]+)\s*;" % key, text)
        return m.group(1) if m else None
    out = {}
    for key in ("Ca", "H", "unbounded", "cellsPerA", "N", "alpha", "xi"):
        out[key] = value(key, text) or value(key, base)
    return {"Ca": float(out["Ca"]), "H": float(out["H"]),
            "unbounded": out["unbounded"] == "true",
            "cellsPerA": out["cellsPerA"], "N": out["N"],
            "alpha": out["alpha"], "xi": out["xi"]}


def read_series(case):
    return capsules.read_series(case)


def references(refdir):
    """{Ca_Gs: {source: (t, D)}} of the digitised curves."""
    cur = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(refdir, "nh_shear_D_vs_time_digitized.csv"))):
        cur[(r["source"], float(r["Ca_Gs"]))].append((float(r["t_gammadot"]), float(r["D"])))
    for r in csv.DictReader(open(os.path.join(refdir, "nh_shear_D_vs_time_Huet2023_basilisk.csv"))):
        if r["run"] == "high_res":
            cur[("Huet&Wachs2023 (D of r_max, r_min)", float(r["Ca_Gs"]))].append(
                (float(r["t_gammadot"]), float(r["D_3d_rmax_rmin"])))
    out = collections.defaultdict(dict)
    for (src, ca), pts in cur.items():
        pts.sort()
        out[ca][src] = (np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
    return out


def late_mean(t, y, span):
    return float(np.mean(y[t >= t[-1] - span]))


def main(cases):
    refs = references(os.path.join(project_dir(), "docs", "refdata"))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    series = {}
    for case in cases:
        st = settings(case)
        s = read_series(case)
        series[case] = (st, s)
        t = s["Time"]
        span = max(1.0, 0.25 * t[-1])
        row = collections.OrderedDict()
        row["case"] = case
        row["model"] = "unbounded" if st["unbounded"] else "walls"
        row["Ca"] = st["Ca"]
        row["H"] = float("inf") if st["unbounded"] else st["H"]
        row["D"] = late_mean(t, s["D"], span)
        row["inclinationOverPi"] = late_mean(t, s["inclination"], span) / np.pi
        row["tEnd"] = t[-1]
        row["volumeDrift"] = s["volumeRatio"][-1]/s["volumeRatio"][0] - 1
        row["maxAreaRatio"] = s["areaRatio"].max()
        row["meanRemovedFlux"] = float(np.mean(np.abs(s["volumeFlux"])))
        Drefs = {}
        for src, (tr, Dr) in sorted(refs.get(st["Ca"], {}).items()):
            if tr[-1] >= 5:
                Drefs[src] = late_mean(tr, Dr, 2.0)
        if Drefs:
            mean = np.mean(list(Drefs.values()))
            row["refMean"] = mean
            row["devFromRefMean"] = (row["D"] - mean) / mean
            row["maxDevFromRef"] = max(abs(row["D"] - v) / v for v in Drefs.values())
        for src, v in Drefs.items():
            row["D[%s]" % src] = v
            row["dev[%s]" % src] = (row["D"] - v) / v
        # D(t*) against each reference curve over their common times
        for src, (tr, Dr) in sorted(refs.get(st["Ca"], {}).items()):
            sel = (tr >= 0.5) & (tr <= t[-1])
            if sel.sum() >= 3:
                Di = np.interp(tr[sel], t, s["D"])
                row["curveDev[%s]" % src] = float(np.sqrt(np.mean(((Di - Dr[sel]) / Dr[sel])**2)))
        rows.append(row)

    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open("steadyD.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    print(open("steadyD.csv").read())

    # D(t*) with the references
    fig, ax = plt.subplots(figsize=(7.5, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    CaList = sorted({r["Ca"] for r in rows})
    markers = ["o", "s", "^", "v", "D", "x"]
    for k, ca in enumerate(CaList):
        c = colours[k % len(colours)]
        for case, (st, s) in series.items():
            if st["Ca"] != ca or (not st["unbounded"] and "_H" in case):
                continue
            ax.plot(s["Time"], s["D"], "--" if st["unbounded"] else "-", color=c, lw=1.8,
                    label="%s Ca = %g" % ("unbounded" if st["unbounded"] else
                                          "walls H = %g a" % st["H"], ca))
        for j, (src, (tr, Dr)) in enumerate(sorted(refs.get(ca, {}).items())):
            ax.plot(tr, Dr, markers[j % len(markers)], color=c, ms=3, mfc="none",
                    label="%s, Ca = %g" % (src, ca))
    ax.set_xlabel("t* = gammaDot t")
    ax.set_ylabel("Taylor parameter D")
    ax.set_title("NH capsule in shear, Ca = eta gammaDot a/G_s: ggemCapsuleFoam (lines) "
                 "and published (markers)", fontsize=8)
    ax.legend(fontsize=5, ncol=2)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig("shearFlow_D.png", dpi=130)
    plt.close(fig)

    # Steady D and inclination against Ca
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 4))
    cc = np.linspace(0, max(CaList) * 1.1, 50)
    ax1.plot(cc, 25.0 / 12 * cc, "k:", lw=1, label="small deformation, D = 25 Ca/12")
    for model, style in (("walls", "o-"), ("unbounded", "s--")):
        sel = [r for r in rows if r["model"] == model and
               (model == "unbounded" or r["H"] == rows[0]["H"] or "_H" not in r["case"])]
        sel = [r for r in sel if "_H" not in r["case"]]
        if sel:
            ax1.plot([r["Ca"] for r in sel], [r["D"] for r in sel], style, label="ggemCapsuleFoam, " + model)
            ax2.plot([r["Ca"] for r in sel], [r["inclinationOverPi"] for r in sel], style,
                     label="ggemCapsuleFoam, " + model)
    allref = collections.defaultdict(list)
    for ca, d in refs.items():
        for src, (tr, Dr) in d.items():
            if tr[-1] >= 5:
                allref[src].append((ca, late_mean(tr, Dr, 2.0)))
    for j, (src, pts) in enumerate(sorted(allref.items())):
        pts.sort()
        ax1.plot([p[0] for p in pts], [p[1] for p in pts], markers[j % len(markers)], mfc="none", label=src)
    ax1.set_xlabel("Ca")
    ax1.set_ylabel("steady D")
    ax1.set_ylim(0, None)
    ax1.legend(fontsize=6)
    ax1.grid(True, lw=0.3)
    ax2.set_xlabel("Ca")
    ax2.set_ylabel("inclination / pi")
    ax2.legend(fontsize=6)
    ax2.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig("shearFlow_steadyD.png", dpi=130)
    plt.close(fig)

    # Wall distance at Ca = 0.3
    wall = sorted([r for r in rows if r["Ca"] == 0.3], key=lambda r: -r["H"])
    if len(wall) > 1:
        fig, ax = plt.subplots(figsize=(5, 4))
        x = [0 if np.isinf(r["H"]) else 1 / r["H"] for r in wall]
        ax.plot(x, [r["D"] for r in wall], "o-")
        ax.set_xlabel("a / H (0: unbounded)")
        ax.set_ylabel("steady D, Ca = 0.3")
        ax.grid(True, lw=0.3)
        fig.tight_layout()
        fig.savefig("shearFlow_walls.png", dpi=130)
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1:])
