"""Neo-Hookean capsule in simple shear: D(t*) and steady D against the
published curves (docs/refdata), in this project's Ca convention.

Usage: shearFlow.py CASE ...    (each case a run of one Ca)

Writes steadyD.csv (our steady D, each reference's, the deviations, the
volume drift) and shearFlow_D.png (D against t* with the references).
Steady D: the mean over the last quarter of the run (at least 2 time
units), a reference's: its mean over its last 2 time units, for references
that reach t* >= 5.
"""

import csv
import collections
import os
import sys

import numpy as np

from ggemtools import foam


def read_series(case):
    path = os.path.join(case, "postProcessing", "capsules", "0", "capsule0.dat")
    with open(path) as f:
        header = [l for l in f if l.startswith("# Time")][0].split()[1:]
    data = np.loadtxt(path, comments="#")
    return {name: data[:, i] for i, name in enumerate(header)}


def references(refdir):
    """{Ca_Gs: {source: (t, D)}} from the digitised curves."""
    out = collections.defaultdict(dict)
    rows = list(csv.DictReader(open(os.path.join(refdir, "nh_shear_D_vs_time_digitized.csv"))))
    cur = collections.defaultdict(list)
    for r in rows:
        cur[(r["source"], float(r["Ca_Gs"]))].append((float(r["t_gammadot"]), float(r["D"])))
    rows = list(csv.DictReader(open(os.path.join(refdir, "nh_shear_D_vs_time_Huet2023_basilisk.csv"))))
    for r in rows:
        if r["run"] == "high_res":
            cur[("Huet&Wachs2023 (D from r_max, r_min)", float(r["Ca_Gs"]))].append(
                (float(r["t_gammadot"]), float(r["D_3d_rmax_rmin"])))
    for (src, ca), pts in cur.items():
        pts.sort()
        out[ca][src] = (np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
    return out


def steady(t, D, span):
    sel = t >= t[-1] - span
    return float(np.mean(D[sel]))


def main(cases):
    refdir = os.path.join(os.environ["GGEM_PROJECT_DIR"], "docs", "refdata")
    refs = references(refdir)

    rows = []
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    markers = ["o", "s", "^", "v", "D", "x"]

    for k, case in enumerate(cases):
        ca = foam.read_dict_values(os.path.join(case, "system", "parameters.override"), ["Ca"])["Ca"]
        s = read_series(case)
        t, D = s["Time"], s["D"]
        span = max(2.0, 0.25 * t[-1])
        Dss = steady(t, D, span)
        c = colours[k % len(colours)]
        ax.plot(t, D, "-", color=c, lw=2, label="ggemCapsuleFoam Ca = %g" % ca)
        ax.axhline(25.0 / 12 * ca, color=c, ls=":", lw=0.8)

        row = {"Ca": ca, "D": Dss, "tEnd": t[-1],
               "volumeDrift": s["volumeRatio"][-1] - 1,
               "maxAreaRatio": s["areaRatio"].max()}
        devs = []
        for j, (src, (tr, Dr)) in enumerate(sorted(refs.get(ca, {}).items())):
            ax.plot(tr, Dr, markers[j % len(markers)], color=c, ms=3, mfc="none",
                    label="%s Ca = %g" % (src, ca) if k == 0 or True else None)
            if tr[-1] >= 5:
                Dr_ss = steady(tr, Dr, 2.0)
                row["D_" + src] = Dr_ss
                row["dev_" + src] = (Dss - Dr_ss) / Dr_ss
                devs.append(abs(Dss - Dr_ss) / Dr_ss)
        row["maxDeviation"] = max(devs) if devs else float("nan")
        row["meanRefDeviation"] = (Dss - np.mean([row[k2] for k2 in row if k2.startswith("D_")])) \
            / np.mean([row[k2] for k2 in row if k2.startswith("D_")]) if devs else float("nan")
        rows.append(row)

    ax.set_xlabel("t* = gammaDot t")
    ax.set_ylabel("Taylor parameter D")
    ax.set_title("NH capsule in shear (Ca = eta gammaDot a / G_s); dotted: D = 25 Ca/12", fontsize=9)
    ax.legend(fontsize=5, ncol=2)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig("shearFlow_D.png", dpi=130)

    keys = ["Ca", "D", "tEnd", "volumeDrift", "maxAreaRatio", "meanRefDeviation", "maxDeviation"]
    extra = sorted({k for r in rows for k in r} - set(keys))
    with open("steadyD.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys + extra)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    print(open("steadyD.csv").read())


if __name__ == "__main__":
    main(sys.argv[1:])
