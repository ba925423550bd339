"""The red-cell-like capsule in shear: its motion against the shear rate.

Usage: redCell.py CASE ...   (cases redCell_Ca<Ca>)

Per case, from the capsule's time series (capsuleTimeSeries quantities
marker, stresslet):
  - the inclination theta(t) of the shape's long axis in the shear plane,
    unwrapped: 'tumbling' when it has turned by more than 90 degrees,
    otherwise 'swinging' (its mean and amplitude over the second half);
  - the tank-treading frequency: the mean angular velocity of the rim
    marker about the centroid in the shear plane over the second half,
    minus the shape's own (a tumbling cell's membrane turns with it),
    over 2 pi, per gammaDot and in Hz;
  - the largest tension (N/m) and area change of the run.
Writes redCell.csv and redCell.png (theta and the marker's angle against
t*).  The shear rate in 1/s is Ca Es/(eta a) with the SI values of
system/parameters.
"""
import csv
import math
import sys

import numpy as np

from ggemtools import capsules


def unwrap_axis(theta):
    """Unwrap an axis angle defined modulo pi."""
    return np.unwrap(2 * np.asarray(theta)) / 2


def main(cases):
    rows = []
    series = []
    for case in cases:
        p = capsules.case_settings(case, ("Ca", "radiusSI", "viscositySI", "EsSI",
                                          "viscosityRatio", "C", "CB"))
        s = capsules.read_series(case, "cell0")
        Ca = float(p["Ca"])
        gammaDotSI = Ca * float(p["EsSI"]) / (float(p["viscositySI"]) * float(p["radiusSI"]))
        t = s["Time"]
        theta = unwrap_axis(s["inclination"])
        phi = np.unwrap(np.arctan2(s["my"], s["mx"]))
        half = t >= 0.5 * t[-1]
        turned = theta.max() - theta.min()
        mode = "tumbling" if turned > math.pi / 2 else "swinging"
        th = theta[half]
        # shape and membrane rates over the second half (per gammaDot)
        shapeRate = np.polyfit(t[half], th, 1)[0]
        markerRate = np.polyfit(t[half], phi[half], 1)[0]
        ttRate = markerRate - (shapeRate if mode == "tumbling" else 0.0)
        rows.append({
            "case": case, "Ca": Ca, "gammaDotPerS": gammaDotSI,
            "lambda": float(p.get("viscosityRatio", 1)), "mode": mode,
            "turnedDeg": math.degrees(turned),
            "meanInclinationDeg": math.degrees(np.mean(th)) if mode == "swinging" else float("nan"),
            "swingAmplitudeDeg": math.degrees(0.5 * (th.max() - th.min())) if mode == "swinging"
            else float("nan"),
            "shapeRotationPerGammaDot": shapeRate,
            "tankTreadingFrequencyPerGammaDot": abs(ttRate) / (2 * math.pi),
            "tankTreadingFrequencyHz": abs(ttRate) / (2 * math.pi) * gammaDotSI,
            "maxTensionNperM": float(np.max(s["maxTensionSI"])) if "maxTensionSI" in s
            else float("nan"),
            "maxAreaChange": float(np.max(np.abs(s["areaRatio"] - 1))),
            "volumeDrift": float(s["volumeRatio"][-1] - 1),
            "tEnd": float(t[-1]),
        })
        series.append((case, "Ca %g, lambda %g" % (Ca, rows[-1]["lambda"]), t, theta, phi))

    with open("redCell.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("%-24s %6s %6s %9s %-9s %9s %9s %9s %11s %9s %10s %9s" % (
        "case", "Ca", "lambda", "1/s", "mode", "turned", "theta", "swing", "f_tt/gdot", "f_tt Hz",
        "T_max N/m", "dA/A"))
    for r in rows:
        print("%-24s %6g %6g %9.1f %-9s %8.1fd %8.1fd %8.1fd %11.4f %9.2f %10.3g %9.4f" % (
            r["case"], r["Ca"], r["lambda"], r["gammaDotPerS"], r["mode"], r["turnedDeg"],
            r["meanInclinationDeg"], r["swingAmplitudeDeg"],
            r["tankTreadingFrequencyPerGammaDot"], r["tankTreadingFrequencyHz"],
            r["maxTensionNperM"], r["maxAreaChange"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for case, lab, t, theta, phi in series:
        a1.plot(t, np.degrees(theta), label=lab)
        a2.plot(t, np.degrees(phi - phi[0]), label=lab)
    a1.set_xlabel("t* = gammaDot t")
    a1.set_ylabel("inclination (deg, unwrapped)")
    a2.set_xlabel("t* = gammaDot t")
    a2.set_ylabel("rim marker angle (deg)")
    a1.legend(fontsize=8)
    a1.set_title("red-cell-like capsule, Skalak C = 10", fontsize=9)
    fig.tight_layout()
    fig.savefig("redCell.png", dpi=90)


if __name__ == "__main__":
    main(sys.argv[1:])
