"""Cost of a time step against the number of capsules at a fixed volume
fraction.

Usage: suspension.py [-lambda X] [L ...]   (periodic lengths of the box;
default 8 12 16 24 32 46: about 12 to 400 capsules at phi = 0.1; -lambda:
every capsule's viscosityRatio, default 1)

Each run is the suspensionShear scene (walls at y = -+4, 2 cells per a,
alpha 1, N 12, xi 3, Ca 0.1, softRepulsion) in a box of L x 8 x L, seeded at
phi = 0.1, for 6 fixed time steps on one core; the mean of steps 3-6 of each
part of the step (the solver's 'ms per part' lines), the largest resident
memory, and their growth with the number of capsules n (log-log fit over
n >= 25: the exponent).  Writes benchmarks/run/suspension/suspension.csv and
suspension.png (suspension_lambda<X>.csv and .png with -lambda X: the
viscosity contrast's part, "contrast", in the table) and prints the table.
"""
import os
import re
import sys

import numpy as np

from ggemtools import bench, capsules

PARTS = ("membrane", "local", "spreading", "wall", "interpolation", "global solve", "checks",
         "move", "contrast")


def main(lengths, viscosityRatio=1.0):
    out = os.path.join(bench.project(), "benchmarks", "run", "suspension")
    os.makedirs(out, exist_ok=True)
    suffix = "" if viscosityRatio == 1 else "_lambda%g" % viscosityRatio
    rows = []
    for L in lengths:
        case = os.path.join(out, "L%d%s" % (L, suffix))
        settings = ("L %d; endTime 0.12; writeInterval 1; adjustTimeStep no; "
                    "deltaTPerCa 0.2; viscosityRatio %g;" % (L, viscosityRatio))
        rec = bench.run_variant("suspensionShear", case, settings)
        if rec["rc"] != 0:
            print("L %d: the run failed (rc %s), see %s" % (L, rec["rc"], case))
            continue
        log = open(os.path.join(case, "log.seedCapsules")).read()
        n = int(re.search(r"Wrote (\d+) capsules", log).group(1))
        prof = bench.profile(case, skip=2)
        mem = max(m for _, m in rec["memory_kB"]) if rec["memory_kB"] else float("nan")
        cells = int(re.search(r"nCells: (\d+)", open(os.path.join(case, "log.blockMesh")).read()).group(1)) \
            if os.path.exists(os.path.join(case, "log.blockMesh")) and \
            re.search(r"nCells: (\d+)", open(os.path.join(case, "log.blockMesh")).read()) else 0
        row = {"L": L, "capsules": n, "points": n * 12 * 24, "cells": cells,
               "steps": prof["steps"]}
        for p in PARTS:
            row[p.replace(" ", "")] = prof.get(p, float("nan"))
        # the solver's wall clock of the step (the wall correction is
        # inside the global solve, so the parts do not add up to it)
        row["totalMs"] = prof["step"]
        row["msPerCapsule"] = row["totalMs"] / n
        row["memoryMB"] = mem / 1024.0
        rows.append(row)

    big = [r for r in rows if r["capsules"] >= 25]
    fits = {}
    if len(big) >= 2:
        x = np.log([r["capsules"] for r in big])
        for key in ["totalMs", "local", "spreading", "membrane", "globalsolve", "memoryMB"] \
            + (["contrast", "wall"] if viscosityRatio != 1 else []):
            y = np.log([max(r[key], 1e-9) for r in big])
            fits[key] = float(np.polyfit(x, y, 1)[0])
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        perCapsuleMB = (b["memoryMB"] - a["memoryMB"]) / (b["capsules"] - a["capsules"])
    else:
        perCapsuleMB = float("nan")
    for r in rows:
        r["exponentTotal"] = fits.get("totalMs", float("nan"))
    capsules.write_rows(os.path.join(out, "suspension%s.csv" % suffix), rows)
    print()
    print("fitted exponents (n >= 25): " + ", ".join("%s %.2f" % kv for kv in fits.items()))
    print("memory per added capsule: %.2f MB" % perCapsuleMB)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    n = [r["capsules"] for r in rows]
    for key, label in (("totalMs", "step"), ("local", "local"), ("spreading", "spreading"),
                       ("globalsolve", "global solve"), ("membrane", "membrane"),
                       ("contrast", "contrast")):
        if key == "contrast" and viscosityRatio == 1:
            continue
        ax.loglog(n, [r[key] for r in rows], "o-", label=label)
    ax.set_xlabel("capsules (phi = 0.1%s)" % ("" if viscosityRatio == 1
                                               else ", lambda %g" % viscosityRatio))
    ax.set_ylabel("ms per step (one core)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "suspension%s.png" % suffix), dpi=110)


if __name__ == "__main__":
    opts, args = bench.leading_options(sys.argv[1:], {"-lambda": (float, 1.0)})
    main([int(a) for a in args] or [8, 12, 16, 24, 32, 46], opts["-lambda"])
