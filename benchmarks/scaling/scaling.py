"""Cost scaling of a time step: against mesh cells and against membrane points.

Usage: scaling.py [cells|points ...]

Short fixed-step runs of the shearFlow tutorial (NH, Ca = 0.3, walls at
H = 4a, 50 steps of 0.012): the mean ms per step of each part (steps after
the first two) against
  cells  - cells per a 3, 4, 5, 6 at alpha = 1.5 (13,824 to 110,592 cells),
           N = 16;
  points - N = 12, 16, 24, 32 (M = 2N, xi = N/4: the same xi ds) at 4
           cells per a (32,768 cells), alpha = 2.
Fits the exponent p of cost ~ size^p for each part, the whole step, and the
step without the global solve.  Writes benchmarks/run/scaling/{scaling.csv,
exponents.csv, scaling.png}.
"""

import collections
import os
import sys

import numpy as np

from ggemtools import bench, capsules

BASE = ("Ca 0.3; endTime 0.6; writeInterval 10; adjustTimeStep no; deltaTPerCa 0.04; ")

STUDIES = collections.OrderedDict([
    ("cells", [("cellsPerA%d" % c, "cellsPerA %d; alpha 1.5;" % c, (8 * c)**3)
               for c in (3, 4, 5, 6)]),
    ("points", [("N%d" % n, "N %d; M %d; xi %g;" % (n, 2 * n, n / 4.0), 2 * n * n)
                for n in (12, 16, 24, 32)]),
])


def fit(x, y):
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0])


def main(studies):
    out = os.path.join(bench.project(), "benchmarks", "run", "scaling")
    os.makedirs(out, exist_ok=True)
    rows, exps = [], []
    for study in studies:
        srows = []
        for name, settings, size in STUDIES[study]:
            print("%s: %s" % (study, settings), flush=True)
            rec = bench.run_variant("shearFlow", os.path.join(out, study, name),
                                    BASE + settings)
            if rec["rc"] != 0:
                print("  failed (rc %s), see %s" % (rec["rc"], rec["case"]))
                continue
            p = bench.profile(rec["case"])
            row = collections.OrderedDict(study=study, variant=name, size=size)
            row.update((k, p[k]) for k in bench.PARTS)
            row["total"] = p["total"]
            row["withoutGlobal"] = p["total"] - p["global solve"]
            row["simpleIterations"] = p["simpleIterations"]
            srows.append(row)
        rows += srows
        e = collections.OrderedDict(study=study,
                                    sizes="%s..%s" % (srows[0]["size"], srows[-1]["size"]) if srows else "")
        for k in bench.PARTS + ("total", "withoutGlobal"):
            e[k] = fit([r["size"] for r in srows], [r[k] for r in srows])
        exps.append(e)

    print("\nms per step (one core), size = cells or membrane points:")
    capsules.write_rows(os.path.join(out, "scaling.csv"), rows)
    print("\nfitted exponents p of cost ~ size^p:")
    capsules.write_rows(os.path.join(out, "exponents.csv"), exps)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(studies), figsize=(6 * len(studies), 4.5), squeeze=False)
    for ax, study in zip(axes[0], studies):
        srows = [r for r in rows if r["study"] == study]
        x = [r["size"] for r in srows]
        for k in ("total", "global solve", "withoutGlobal", "local", "spreading", "membrane"):
            ax.loglog(x, [r[k] for r in srows], "o-", label=k)
        ax.set_xlabel({"cells": "mesh cells", "points": "membrane points 2N^2"}[study])
        ax.set_ylabel("ms per step")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
        ax.set_title("cost against %s" % study, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=130)


if __name__ == "__main__":
    names = sys.argv[1:] or list(STUDIES)
    bad = [n for n in names if n not in STUDIES]
    if bad:
        sys.exit("unknown study %s; choices: %s" % (bad, " ".join(STUDIES)))
    main(names)
