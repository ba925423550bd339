"""Soak: a long coarse run, NH capsule in shear at Ca = 0.3 between walls
(H = 4a, the shearFlow tutorial's default resolution) to t* = 100.

Usage: soak.py [endTime]

Checks the volume stays within 0.5% of the reference, the area stays
bounded (its range over the second half of the run), and the solver's
resident memory stays flat (growth from 10% of the run to its end).
Writes benchmarks/run/soak/{soak.csv, soak_memory.csv, soak.png}; exits
non-zero when a check fails.
"""

import collections
import os
import sys

import numpy as np

from ggemtools import bench, capsules


def main(end_time):
    out = os.path.join(bench.project(), "benchmarks", "run", "soak")
    os.makedirs(out, exist_ok=True)
    rec = bench.run_variant("shearFlow", os.path.join(out, "shearCa0.3"),
                            "Ca 0.3; endTime %g; writeInterval 10;" % end_time)
    s = capsules.read_series(rec["case"])
    t, V, A, D = s["Time"], s["volumeRatio"], s["areaRatio"], s["D"]
    half = t >= 0.5 * t[-1]
    mem = np.array(rec["memory_kB"], dtype=float).reshape(-1, 2)
    sel = mem[:, 0] >= 0.1 * rec["seconds"]
    m0 = mem[sel][0, 1] if sel.any() else float("nan")
    m1 = mem[-1, 1] if len(mem) else float("nan")
    reached, ended = bench.run_end(rec["case"])
    ended = ended and rec["rc"] == 0 and reached >= end_time - 1e-6
    p = bench.profile(rec["case"])
    row = collections.OrderedDict(
        endTime=end_time, tReached=reached, steps=p["steps"], seconds=rec["seconds"],
        maxVolumeDrift=float(np.max(np.abs(V - 1))), finalVolumeDrift=float(V[-1] - 1),
        areaRatioMinSecondHalf=float(A[half].min()), areaRatioMaxSecondHalf=float(A[half].max()),
        DMeanSecondHalf=float(D[half].mean()), DRangeSecondHalf=float(D[half].max() - D[half].min()),
        memoryAt10pc_MB=m0 / 1024, memoryEnd_MB=m1 / 1024,
        memoryGrowth=(m1 - m0) / m0 if m0 > 0 else float("nan"))
    print("Soak: NH shear Ca = 0.3, walls H = 4a, 4 cells per a, to t* = %g" % end_time)
    capsules.write_rows(os.path.join(out, "soak.csv"), [row])
    with open(os.path.join(out, "soak_memory.csv"), "w") as f:
        f.write("seconds,residentMB\n")
        for sec, kb in mem:
            f.write("%.1f,%.2f\n" % (sec, kb / 1024))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7, 8), sharex=False)
    a1.plot(t, V - 1, label="V/V0 - 1")
    a1.plot(t, A - 1, label="A/A0 - 1")
    a1.axhline(0.005, color="r", lw=0.5, ls=":")
    a1.axhline(-0.005, color="r", lw=0.5, ls=":")
    a1.set_xlabel("t*")
    a1.legend(fontsize=7)
    a1.grid(True, lw=0.3)
    a2.plot(t, D)
    a2.set_xlabel("t*")
    a2.set_ylabel("D")
    a2.grid(True, lw=0.3)
    a3.plot(mem[:, 0], mem[:, 1] / 1024)
    a3.set_xlabel("wall time (s)")
    a3.set_ylabel("resident memory (MB)")
    a3.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "soak.png"), dpi=130)
    plt.close(fig)

    ok = True
    for good, what in ((ended, "ran to the end"),
                       (row["maxVolumeDrift"] < 0.005, "volume within 0.5%"),
                       (row["areaRatioMaxSecondHalf"] - row["areaRatioMinSecondHalf"] < 0.01,
                        "area bounded (range below 1% over the second half)"),
                       (abs(row["memoryGrowth"]) < 0.02, "memory flat (growth below 2%)")):
        print("%s  %s" % ("ok  " if good else "FAIL", what))
        ok = ok and good
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(float(sys.argv[1]) if len(sys.argv) > 1 else 100.0))
