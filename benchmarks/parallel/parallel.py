"""Parallel speed-up of the L-bend: 1 and 2 ranks (mpirun -np 2).

Usage: parallel.py [endTime]        (default 2: about 60 steps)

The lBend tutorial (NH with bending, Ca = 0.15, default resolution, 82,560
cells) from t = 0 to endTime on 1 and 2 ranks (decomposition of the
tutorial: simple, 2 x 1 x 1).  Reports the wall time, ms per step and per
part, the speed-up, and the largest difference of the capsule's centre and
area between the two runs.  Run it on an otherwise idle machine.  Writes
benchmarks/run/parallel/parallel.csv.
"""

import collections
import os
import sys

import numpy as np

from ggemtools import bench, capsules


def main(end_time):
    out = os.path.join(bench.project(), "benchmarks", "run", "parallel")
    os.makedirs(out, exist_ok=True)
    rows, series = [], {}
    for n in (1, 2):
        print("lBend on %d rank(s), endTime %g" % (n, end_time), flush=True)
        rec = bench.run_variant("lBend", os.path.join(out, "np%d" % n),
                                "Ca 0.15; endTime %g; writeInterval %g;" % (end_time, end_time),
                                np_ranks=n)
        if rec["rc"] != 0:
            sys.exit("the %d-rank run failed (rc %s), see %s" % (n, rec["rc"], rec["case"]))
        p = bench.profile(rec["case"])
        series[n] = bench.series(rec["case"])
        row = collections.OrderedDict(ranks=n, seconds=rec["seconds"], steps=p["steps"],
                                      msPerStep=p["total"])
        row.update((k, p[k]) for k in bench.PARTS)
        rows.append(row)
    for r in rows:
        r["speedUp"] = rows[0]["seconds"] / r["seconds"]
        r["speedUpPerStep"] = rows[0]["msPerStep"] / r["msPerStep"]
    s1, s2 = series[1], series[2]
    k = min(len(s1["Time"]), len(s2["Time"]))
    dc = max(np.max(np.abs(s1[c][:k] - s2[c][:k])) for c in ("cx", "cy", "cz"))
    da = float(np.max(np.abs(s1["areaRatio"][:k] - s2["areaRatio"][:k])))
    rows[1]["maxCentreDifference"] = float(dc)
    rows[1]["maxAreaRatioDifference"] = da
    print("\nL-bend, 1 and 2 ranks:")
    capsules.write_rows(os.path.join(out, "parallel.csv"), rows)


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 2.0)
