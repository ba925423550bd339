"""A spheroidal capsule in shear, started off the symmetric in-plane
orientation: which motion is stable (Allrun -oblate, Allrun -prolate).

Usage: spheroid.py CASE ...   (cases oblate_Ca<Ca>_lambda<lambda> or
prolate_Ca<Ca>, one shape per call)

The published regimes:
  - oblate, axis ratio 1/2 (Dupont, Delahaye, Barthes-Biesel & Salsac 2016,
    J. Fluid Mech. 791:738, strain-hardening membrane, as its abstract
    states them): at lambda = 1 it tumbles or swings in the shear plane at
    low and medium Ca (Ca <~ 1); a larger lambda moves the
    tumbling-to-swinging transition to higher Ca, and for lambda >~ 3 the
    swinging regime disappears;
  - prolate, axis ratio 2 (Dupont, Salsac & Barthes-Biesel 2013, J. Fluid
    Mech., 'Off-plane motion of a prolate capsule in shear flow', abstract
    at HAL hal-02019733): whatever its initial inclination, at low Ca
    it rolls (its long axis along the vorticity, the membrane
    tank-treading); as Ca grows it wobbles, then its long axis oscillates
    about the shear plane, and finally it swings in the shear plane.

From the capsule's time series (quantity extents: lz, its extent along the
vorticity), per case:
  - oblate (axis in the gradient direction, tilted out of the plane):
    out of the shear plane when lz has fallen below 0.8 of its start by
    the end (a disc whose axis stays in the shear plane keeps its long
    diameter along z; rolling about the vorticity axis brings its short one
    there): 'rolling' if lz and the in-plane inclination are then steady
    (lz within 1%, the inclination within 2 degrees over the last quarter),
    else 'leaving' (still turning out of the plane, or wobbling);
    'leaving' also when lz is still falling, by more than 5% of its start
    over the second half (a linear fit), wherever it has reached;
    otherwise 'tumbling' when the in-plane inclination turned by more than
    90 degrees over the second half, else 'swinging' (mean and amplitude of
    the inclination over the last quarter);
  - prolate (long axis between the flow and the vorticity): 'rolling' when
    lz ends within 5% of the long diameter 2 prolateLong and steady (within
    1% over the last quarter), 'in the shear plane' when it ends below 1.2
    times the short diameter, else 'off the plane' (wobbling or oscillating
    about the shear plane).
Writes <shape>.csv and <shape>.png (the inclination and lz against t*).
"""
import csv
import math
import sys

import numpy as np

from ggemtools import capsules
from redCell import unwrap_axis


def classify(t, theta, lz, shape, short, long):
    """(mode, lz at the end over its start, late mean and amplitude of theta)."""
    late = t >= 0.75 * t[-1]
    half = t >= 0.5 * t[-1]
    th = theta[late]
    mean, amplitude = float(np.mean(th)), float(0.5 * (th.max() - th.min()))
    lzSteady = lz[late].max() - lz[late].min() < 0.01 * lz[-1]
    # lz's change over the second half (a linear fit), over lz at t = 0: an
    # axis still moving out of the shear plane, whatever lz has reached
    drift = np.polyfit(t[half], lz[half], 1)[0] * (t[-1] - t[half][0]) / lz[0]
    if shape == "prolate":
        if lz[-1] > 0.95 * 2 * long and lzSteady:
            mode = "rolling"
        elif lz[-1] < 1.2 * 2 * short:
            mode = "in the shear plane"
        else:
            mode = "off the plane"
    elif lz[-1] < 0.8 * lz[0]:
        steady = lzSteady and amplitude < math.radians(2)
        mode = "rolling" if steady else "leaving"
    elif drift < -0.05:
        mode = "leaving"
    elif theta[half].max() - theta[half].min() > math.pi / 2:
        mode = "tumbling"
    else:
        mode = "swinging"
    return mode, float(lz[-1] / lz[0]), mean, amplitude


def main(cases):
    rows = []
    series = []
    for case in cases:
        p = capsules.case_settings(case, ("Ca", "viscosityRatio", "C", "oblateTilt", "shape",
                                          "prolateShort", "prolateLong"))
        shape = str(p["shape"])
        s = capsules.read_series(case, "cell0")
        t = s["Time"]
        theta = unwrap_axis(s["inclination"])
        lz = s["lz"]
        mode, lzRatio, mean, amplitude = classify(t, theta, lz, shape, float(p["prolateShort"]),
                                                  float(p["prolateLong"]))
        inPlane = mode in ("tumbling", "swinging", "in the shear plane")
        rows.append({
            "case": case, "shape": shape, "Ca": float(p["Ca"]),
            "lambda": float(p.get("viscosityRatio", 1)), "C": float(p["C"]),
            "tiltDeg": math.degrees(math.atan(float(p["oblateTilt"])))
            if shape == "oblate" else 45.0,
            "mode": mode, "inShearPlane": int(inPlane), "lzEndOverStart": lzRatio,
            "lzEndOverLongDiameter": float(lz[-1] / (2 * float(p["prolateLong"])))
            if shape == "prolate" else float("nan"),
            "meanInclinationDeg": math.degrees(mean) if mode == "swinging" else float("nan"),
            "swingAmplitudeDeg": math.degrees(amplitude) if mode == "swinging" else float("nan"),
            "turnedDeg": math.degrees(theta.max() - theta.min()),
            "maxAreaChange": float(np.max(np.abs(s["areaRatio"] - 1))),
            "volumeDrift": float(s["volumeRatio"][-1] - 1),
            "tEnd": float(t[-1]),
        })
        # the plot's reference line, over lz at t = 0: the oblate's threshold
        # of leaving the plane, the prolate's long diameter
        reference = 0.8 if shape == "oblate" else 2 * float(p["prolateLong"]) / lz[0]
        series.append(("Ca %g, lambda %g" % (rows[-1]["Ca"], rows[-1]["lambda"]), t, theta,
                       lz / lz[0], reference))

    shape = rows[0]["shape"]
    with open(shape + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("%-26s %6s %6s %-18s %9s %9s %9s %9s %9s" % (
        "case", "Ca", "lambda", "mode", "lz/lz0", "theta", "swing", "dA/A", "t*"))
    for r in rows:
        print("%-26s %6g %6g %-18s %9.3f %8.1fd %8.1fd %9.4f %9.1f" % (
            r["case"], r["Ca"], r["lambda"], r["mode"], r["lzEndOverStart"],
            r["meanInclinationDeg"], r["swingAmplitudeDeg"], r["maxAreaChange"], r["tEnd"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for lab, t, theta, lz, _ in series:
        a1.plot(t, np.degrees(theta), label=lab)
        a2.plot(t, lz, label=lab)
    a1.set_xlabel("t* = gammaDot t")
    a1.set_ylabel("inclination in the shear plane (deg, unwrapped)")
    a2.set_xlabel("t* = gammaDot t")
    a2.set_ylabel("extent along the vorticity / at t = 0")
    a2.axhline(series[0][4], color="k", lw=0.6, ls=":")
    a2.legend(fontsize=7)
    a1.set_title("%s capsule (axis ratio %s, Skalak), started off the shear plane"
                 % (shape, "1/2" if shape == "oblate" else "2"), fontsize=9)
    fig.tight_layout()
    fig.savefig(shape + ".png", dpi=90)


if __name__ == "__main__":
    main(sys.argv[1:])
