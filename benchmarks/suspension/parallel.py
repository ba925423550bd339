"""The suspension box on two ranks: the speed-up of the capsule work
divided by rank (each capsule's own work on one rank, the membrane
velocities summed over the ranks) against every rank doing every capsule.

Usage: parallel.py [-lambda X] [-repeat K] [L]   (periodic length of the
box; default 32: 189 capsules at phi = 0.1; -lambda: every capsule's
viscosityRatio, default 1; -repeat K: the speed-up measured K times, below)

The box of suspension.py (walls at y = -+4, 2 cells per a, alpha 1, N 12,
xi 3, Ca 0.1, softRepulsion), 6 fixed time steps: serial, 2 ranks with
distributeCapsules yes (the default) and 2 ranks with distributeCapsules no
(every rank works on every capsule, as before).  Prints the mean ms of
steps 3-6 of each part (rank 0's clock, and, in a row of its own, each
part on its slowest rank), the step, the speed-up against
serial, and the largest difference of the capsules' centroids from the
serial run at the end (round-off: the sums run in another order).
Writes benchmarks/run/suspension/parallel.csv (parallel_lambda<X>.csv with
-lambda X, the viscosity contrast's part "contrast" in it).

The machine's speed drifts by 10-30% over minutes, as far as one serial and
one 2-rank run are apart.  With -repeat K the serial and the distributed
runs alternate, S1 P1 S2 P2 ... PK S(K+1), each 2-rank run between two
serial ones: its speed-up is the mean of the two serial steps over its
step, which a drift linear over the three runs leaves unchanged.  Prints
each and their median; writes parallel_repeat.csv (_lambda<X>).
"""
import glob
import os
import sys

import numpy as np

from ggemtools import bench, capsules
from ggemtools.readers import read_series

PARTS = ("membrane", "local", "spreading", "wall", "interpolation", "global solve", "checks", "move",
         "contrast")


def centroids(case):
    """{capsule: (cx, cy, cz) at the last row} from the time series."""
    out = {}
    for f in sorted(glob.glob(os.path.join(case, "postProcessing", "capsules", "0", "*.dat"))):
        name = os.path.basename(f)[:-4]
        s = read_series(case, name)
        out[name] = np.array([s["cx"][-1], s["cy"][-1], s["cz"][-1]])
    return out


def study(L, viscosityRatio):
    """The output folder, the files' suffix and the box's settings."""
    out = os.path.join(bench.project(), "benchmarks", "run", "suspension")
    os.makedirs(out, exist_ok=True)
    suffix = "" if viscosityRatio == 1 else "_lambda%g" % viscosityRatio
    settings = ("L %d; endTime 0.12; writeInterval 1; adjustTimeStep no; deltaTPerCa 0.2; "
                "viscosityRatio %g;" % (L, viscosityRatio))
    return out, suffix, settings


def main(L, viscosityRatio=1.0):
    out, suffix, settings = study(L, viscosityRatio)
    runs = [("serial", 1, ""),
            ("2 ranks, distributed", 2, ""),
            ("2 ranks, every rank every capsule", 2, "distributeCapsules no;")]
    rows = []
    ref = None
    for name, np_ranks, extra in runs:
        case = os.path.join(out, "parallel_L%d%s_%s"
                            % (L, suffix, name.split(",")[-1].strip().replace(" ", "_")))
        rec = bench.run_variant("suspensionShear", case, settings + " " + extra, np_ranks=np_ranks)
        if rec["rc"] != 0:
            sys.exit("%s: the run failed (rc %s), see %s" % (name, rec["rc"], case))
        prof = bench.profile(case, skip=2)
        c = centroids(case)
        if ref is None:
            ref = c
        diff = max(float(np.abs(c[k] - ref[k]).max()) for k in ref)
        row = {"run": name, "ranks": np_ranks, "capsules": len(c)}
        for p in PARTS:
            row[p.replace(" ", "")] = prof.get(p, float("nan"))
        # rank 0's wall clock of the step (the wall correction is inside
        # the global solve, so the parts do not add up to it)
        row["stepMs"] = prof["step"]
        row["solverSeconds"] = rec["seconds"]
        row["maxCentroidDifference"] = diff
        rows.append(row)
        if np_ranks > 1:
            # Each part on its slowest rank: the imbalance the master's
            # clock shows as waits in the next exchange
            slow = bench.profile(case, skip=2, slowest=True)
            srow = dict(row, run=name + ", slowest rank per part")
            for p in PARTS:
                srow[p.replace(" ", "")] = slow.get(p, float("nan"))
            srow["stepMs"] = slow["step"]
            rows.append(srow)
    for r in rows:
        r["speedUp"] = rows[0]["stepMs"] / r["stepMs"]
    print("Suspension box L = %d%s on 2 ranks (ms per step, mean of steps 3-6, rank 0):"
          % (L, "" if viscosityRatio == 1 else ", lambda %g" % viscosityRatio))
    capsules.write_rows(os.path.join(out, "parallel%s.csv" % suffix), rows)


def repeated(L, viscosityRatio, K):
    """The speed-up of the distributed run K times, each 2-rank run between
    two serial runs (see the module's description)."""
    out, suffix, settings = study(L, viscosityRatio)

    def step(kind, i, np_ranks):
        case = os.path.join(out, "parallel_L%d%s_%s_r%d" % (L, suffix, kind, i))
        rec = bench.run_variant("suspensionShear", case, settings, np_ranks=np_ranks)
        if rec["rc"] != 0:
            sys.exit("%s %d: the run failed (rc %s), see %s" % (kind, i, rec["rc"], case))
        return bench.profile(case, skip=2)["step"]

    serial = [step("serial", 1, 1)]
    rows = []
    for i in range(1, K + 1):
        p = step("distributed", i, 2)
        serial.append(step("serial", i + 1, 1))
        s = 0.5 * (serial[-2] + serial[-1])
        rows.append({"pair": i, "serialBeforeMs": serial[-2], "parallelMs": p,
                     "serialAfterMs": serial[-1], "speedUp": s / p})
    print("Suspension box L = %d%s: 2 ranks (distributed) between two serial runs, %d times"
          % (L, "" if viscosityRatio == 1 else ", lambda %g" % viscosityRatio, K))
    capsules.write_rows(os.path.join(out, "parallel_repeat%s.csv" % suffix), rows)
    print("median speed-up %.2f (each: %s)"
          % (float(np.median([r["speedUp"] for r in rows])),
             ", ".join("%.2f" % r["speedUp"] for r in rows)))


if __name__ == "__main__":
    opts, args = bench.leading_options(sys.argv[1:], {"-lambda": (float, 1.0),
                                                       "-repeat": (int, 0)})
    ratio, repeat = opts["-lambda"], opts["-repeat"]
    L = int(args[0]) if args else 32
    if repeat:
        repeated(L, ratio, repeat)
    else:
        main(L, ratio)
