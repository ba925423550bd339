"""Steady Taylor deformation of an initially spherical capsule in unbounded
simple shear against small-deformation theory (Barthes-Biesel & Rallison
1981, in this project's convention Ca = eta gammaDot a/G_s): D = k Ca +
O(Ca^3) with k = 25/12 (neo-Hookean) and k = (5/4)(2 + 3C)/(1 + 2C)
(Skalak, area modulus C G_s), whatever the viscosity ratio lambda of the
inside (the first-order steady shape does not depend on it: Barthes-Biesel
& Rallison 1981; Regazzi & Leonetti 2026); lambda sets only how fast the
shape gets there, and the inclination at the same order: theta = pi/4 -
c Ca + O(Ca^2) with c = (209 lambda + 276)/240 for neo-Hookean (the lag of
the l = 2 modes behind the turning flow; ggemtools.smalldeformation, which
derives it and checks the derivation against Chaffey & Brenner's drop).

Usage: smallDeformation.py CASE ...   (cases smallDeformation_<law>_Ca<Ca>)

Writes smallDeformation.png (D/Ca against Ca with the theory) and
smallDeformation.csv: per case the law, C, Ca, N, xi, the local
operator, the steady D (its last row; the relaxation time at these Ca is
about 0.1), D/Ca, the theory's k and the relative error, and the change of
D over the last tenth of the run (how steady it is); per law with two Ca,
a row 'Ca 0' with the limit Ca -> 0 of D/Ca from the two (D/Ca = k + b Ca^2:
D is odd in Ca, reversing the shear mirrors the shape), which is what the
first-order theory predicts.  The inclination's slope (pi/4 - theta)/Ca per
case and its limit (the same extrapolation, c + b Ca^2: the linear theory's
next term of theta is O(Ca^3); a nonlinear Ca^2 term would show as a change
of the slope between the two Ca) against c.

With the stresslet columns (capsuleTimeSeries quantities (stresslet)), also
S_xy/(pi eta a^3 gammaDot) and its limit Ca -> 0 (S_xy is even in Ca
like D/Ca): the rigid sphere's 10/3 (Batchelor 1970; S = (20/3) pi eta a^3
E), which any law reaches as the membrane stiffens; and the intrinsic
viscosity (eta_r - 1)/phi of the suspensionStress function object, whose
rigid-sphere limit is Einstein's 5/2.  And the first normal stress
difference of a dilute suspension, N1/(phi eta gammaDot) of the
suspensionStress function object ((S_xx - S_yy)/(4/3 pi a^3 eta gammaDot)
for one capsule), over Ca and its limit (N1/Ca is even in Ca): the
theory's n1 = 5(6K + 1)/(2K), 95/6 for neo-Hookean, whatever lambda
(ggemtools.smalldeformation; its derivation reproduces Schowalter, Chaffey
& Brenner's drop).  Its N2/(phi eta gammaDot Ca) is reported beside it,
without a theory (it takes the second-order shape).

And the whole start-up against the linear theory of the same modes
(smalldeformation.linear_response: linear in the deformation, the
vorticity's rotation of the modes kept whole, which is what makes D/Ca fall
with lambda Ca at lambda 10): the largest |D(t) - D_lin(t)| over the run,
relative to the steady D_lin, and the largest |theta - theta_lin| where
D_lin has passed half its steady value; and the steady stresslet of the
same linear response (smalldeformation.linear_stresslet): S_xy and N1 at
each Ca, which the rotation makes fall with lambda Ca.  The membrane's own
nonlinearity (O(Ca^2), the same at every lambda) is what is left.

And the membrane's load at the end (the VTK's forceDensity, which sets the
tensions): fitted onto the l = 2 modes a Y n + b grad_s Y of T1 = xy + yx
(along the strain) and T2 = xx - yy (the lag) with an isotropic part
(smalldeformation.fit_load_modes), against the same linear response's load
at that Ca and lambda (smalldeformation.linear_load), each error relative
to the rigid sphere's (5/2 for a, 5/4 for b), and the remainder beyond these
modes; the limit Ca -> 0 of the T1 parts (even in Ca) against minus the
traction of a freely rotating rigid sphere, 5 eta E.n: normal -5/2 and
tangential -5/4 (smalldeformation.rigid_sphere_traction).  This tests the
load point by point, its normal and tangential parts apart, where the
stresslet above is one moment of it.  And the tensions the load comes from
(the VTK's tension1, tension2): the membrane of a sphere is statically
determinate, so as Ca -> 0 its tension is fixed by that load whatever the
law, tau = 5 eta gammaDot a [P.E.P + (n.E.n) P] (P = I - n n;
smalldeformation.rigid_sphere_tension), whose
largest principal tension is +5/2 eta gammaDot a and whose smallest is
-5/2 (a compression, along the compressional axis of the strain);
the largest and smallest over the membrane at each Ca, and their limit
through the two Ca (T0 + k Ca: in units of eta gammaDot a they have an O(Ca)
part, the isotropic tension of the second-order area change).
"""
import collections
import csv
import math
import os
import sys

import numpy as np

from ggemtools import capsules, readers, smalldeformation


def intrinsic_viscosity(case):
    """(eta_r - 1)/phi at the last row of the suspensionStress function object."""
    path = os.path.join(case, "postProcessing", "suspension", "0", "suspensionStress.dat")
    if not os.path.exists(path):
        return float("nan")
    s = readers.read_time_series(path)
    return float((s["etaRelative"][-1] - 1) / s["phi"][-1])


def load_modes(case):
    """(a_T1, b_T1, a_T2, b_T2), the remainder of the last membrane's load
    (forceDensity of the last VTK file), and its largest and smallest
    principal tension (tension1, tension2); nans without one."""
    path = os.path.join(case, "VTK", "capsule0.vtp.series")
    if not os.path.exists(path):
        return np.full(4, np.nan), float("nan"), float("nan"), float("nan")
    X, d = readers.read_vtp(readers.read_vtp_series(path)[-1][1])
    coef, rest = smalldeformation.fit_load_modes(
        X, d["connectivity"].astype(int).reshape(-1, 3), d["forceDensity"], d.get("normal"))
    return coef[:4], rest, float(d["tension1"].max()), float(d["tension2"].min())


def limit_name(law, C, lam):
    return "%s_C%g%s_limit" % (law, C, "" if lam == 1 else "_lambda%g" % lam)


def theory(law, C):
    return smalldeformation.deformation_slope(smalldeformation.area_modulus(law, C))


def inclination_theory(law, C, lam):
    return smalldeformation.inclination_slope(lam, smalldeformation.area_modulus(law, C))


def normal_stress_theory(law, C):
    return smalldeformation.normal_stress_slope(smalldeformation.area_modulus(law, C))


def normal_stresses(case, Ca):
    """(N1, N2)/(phi eta gammaDot Ca) at the last row of the suspensionStress
    function object (its N1, N2 are over eta gammaDot), nan without it."""
    path = os.path.join(case, "postProcessing", "suspension", "0", "suspensionStress.dat")
    if not os.path.exists(path):
        return float("nan"), float("nan")
    s = readers.read_time_series(path)
    phi = s["phi"][-1]
    return float(s["N1"][-1] / phi / Ca), float(s["N2"][-1] / phi / Ca)


def main(cases):
    rows = []
    startUps = []   # (lambda, Ca, t*, D, D_lin) of the neo-Hookean runs
    byLaw = collections.OrderedDict()
    for case in cases:
        p = capsules.case_settings(case, ("law", "C", "Ca", "N", "xi", "localOperator",
                                          "viscosityRatio"))
        s = capsules.read_series(case)
        t, D = s["Time"], s["D"]
        law = str(p.get("law", "neoHookean"))
        C = float(p.get("C", 0)) if law == "Skalak" else 0.0
        Ca = float(p["Ca"])
        lam = float(p.get("viscosityRatio", 1))
        k = theory(law, C)
        late = D[t >= 0.9 * t[-1]]
        n1, n2 = normal_stresses(case, Ca)
        K = smalldeformation.area_modulus(law, C)
        Dlin, thetaLin = smalldeformation.linear_response(t, Ca, lam, K)
        risen = Dlin > 0.5 * Dlin[-1]
        SxyLin, n1Lin = smalldeformation.linear_stresslet(Ca, lam, K)
        if law == "neoHookean":
            startUps.append((lam, Ca, t, D, Dlin))
        load, loadRest, maxTension, minTension = load_modes(case)
        loadLin = smalldeformation.linear_load(Ca, lam, K)
        scale = np.array([2.5, 1.25, 2.5, 1.25])
        row = {
            "case": case, "law": law, "C": C, "lambda": lam, "Ca": Ca, "N": int(p["N"]),
            "xi": float(p["xi"]), "inclinationDeg": float(s["inclination"][-1] * 180 / math.pi),
            "inclinationSlope": float((math.pi / 4 - s["inclination"][-1]) / Ca),
            "inclinationTheory": inclination_theory(law, C, lam),
            "localOperator": p.get("localOperator", ""), "tEnd": t[-1], "D": D[-1],
            "DoverCa": D[-1] / Ca, "theory": k, "error": D[-1] / Ca / k - 1,
            "lateChange": float(late.max() - late.min()) / D[-1],
            "SxyOverPi": float(s["Sxy"][-1] / math.pi) if "Sxy" in s else float("nan"),
            "rigidSphere": 10.0 / 3.0,
            "intrinsicViscosity": intrinsic_viscosity(case),
            "N1overCa": n1, "N1theory": normal_stress_theory(law, C), "N2overCa": n2,
            "DlinearOverCa": float(Dlin[-1] / Ca),
            "SxyLinearOverPi": SxyLin, "N1linearOverCa": n1Lin,
            "transientError": float(np.max(np.abs(D - Dlin)) / Dlin[-1]),
            "thetaLinearErrorDeg": float(np.degrees(np.max(np.abs(s["inclination"][risen]
                                                                  - thetaLin[risen])))),
            "loadNormalT1": load[0], "loadTangentialT1": load[1],
            "loadNormalT2": load[2], "loadTangentialT2": load[3],
            "loadNormalT1Linear": loadLin[0], "loadTangentialT1Linear": loadLin[1],
            "loadNormalT2Linear": loadLin[2], "loadTangentialT2Linear": loadLin[3],
            "loadError": float(np.max(np.abs(load - loadLin) / scale)),
            "loadRemainder": loadRest,
            "maxTension": maxTension, "minTension": minTension,
        }
        rows.append(row)
        byLaw.setdefault((law, C, lam), []).append(row)
    for (law, C, lam), rs in byLaw.items():
        if len(rs) == 2:
            (a, b) = sorted(rs, key=lambda r: r["Ca"])
            r2 = (b["Ca"] / a["Ca"]) ** 2

            def limit(key):
                # y = y0 + c Ca^2 through the two points, at Ca = 0
                return (r2 * a[key] - b[key]) / (r2 - 1)

            def linear_limit(key):
                # y = y0 + c Ca through the two points, at Ca = 0
                return (b["Ca"] * a[key] - a["Ca"] * b[key]) / (b["Ca"] - a["Ca"])
            lim, Slim, Ilim = limit("DoverCa"), limit("SxyOverPi"), limit("intrinsicViscosity")
            k = a["theory"]
            rows.append(dict(a, case=limit_name(law, C, lam), Ca=0.0, tEnd=float("nan"),
                             D=float("nan"), DoverCa=lim, error=lim / k - 1,
                             lateChange=max(a["lateChange"], b["lateChange"]),
                             SxyOverPi=Slim, intrinsicViscosity=Ilim,
                             N1overCa=limit("N1overCa"), N2overCa=limit("N2overCa"),
                             DlinearOverCa=float("nan"), transientError=float("nan"),
                             SxyLinearOverPi=float("nan"), N1linearOverCa=float("nan"),
                             thetaLinearErrorDeg=float("nan"),
                             loadNormalT1=limit("loadNormalT1"),
                             loadTangentialT1=limit("loadTangentialT1"),
                             loadNormalT2=float("nan"), loadTangentialT2=float("nan"),
                             loadNormalT1Linear=-2.5, loadTangentialT1Linear=-1.25,
                             loadNormalT2Linear=0.0, loadTangentialT2Linear=0.0,
                             loadError=max(abs(limit("loadNormalT1") / -2.5 - 1),
                                           abs(limit("loadTangentialT1") / -1.25 - 1)),
                             loadRemainder=float("nan"),
                             maxTension=linear_limit("maxTension"),
                             minTension=linear_limit("minTension"),
                             inclinationDeg=45.0, inclinationSlope=limit("inclinationSlope")))
    for r in rows:
        r["stressletError"] = r["SxyOverPi"] / r["rigidSphere"] - 1
        r["intrinsicViscosityError"] = r["intrinsicViscosity"] / 2.5 - 1
        r["inclinationError"] = r["inclinationSlope"] / r["inclinationTheory"] - 1
        r["N1error"] = r["N1overCa"] / r["N1theory"] - 1
        r["N1linearError"] = r["N1overCa"] / r["N1linearOverCa"] - 1
        r["SxyLinearError"] = r["SxyOverPi"] / r["SxyLinearOverPi"] - 1
        # Tensions in units of eta gammaDot a (the tutorial's units are 1)
        r["maxTensionError"] = r["maxTension"] / 2.5 - 1
        r["minTensionError"] = r["minTension"] / -2.5 - 1
    with open("smallDeformation.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("%-40s %-10s %4s %6s %6s %4s %5s %9s %8s %9s %10s %9s %8s %9s %9s %8s %9s"
          " %9s %8s %9s %9s" % (
              "case", "law", "C", "lambda", "Ca", "N", "xi", "D/Ca", "theory", "error", "Sxy/pi",
              "vs 10/3", "[eta]", "vs 5/2", "incl. c", "theory", "error",
              "N1/Ca", "theory", "error", "N2/Ca"))
    for r in rows:
        print("%-40s %-10s %4g %6g %6g %4d %5g %9.5f %8.5f %+8.3f%% %10.5f %+8.3f%% %8.5f %+8.3f%%"
              " %9.5f %8.5f %+8.3f%% %9.4f %8.4f %+8.3f%% %9.4f" % (
                  r["case"], r["law"], r["C"], r["lambda"], r["Ca"], r["N"], r["xi"],
                  r["DoverCa"], r["theory"],
                  100 * r["error"], r["SxyOverPi"], 100 * r["stressletError"],
                  r["intrinsicViscosity"], 100 * r["intrinsicViscosityError"],
                  r["inclinationSlope"], r["inclinationTheory"], 100 * r["inclinationError"],
                  r["N1overCa"], r["N1theory"], 100 * r["N1error"], r["N2overCa"]))


    print("\nThe start-up against the linear theory (largest differences over the run):")
    print("%-45s %6s %6s %9s %9s %8s %11s %9s %9s %9s %9s %9s" % (
        "case", "lambda", "Ca", "D/Ca", "linear", "|dD|/D", "|dtheta|deg", "Sxy/pi", "linear",
        "error", "N1/Ca", "linear"))
    for r in rows:
        if r["Ca"] > 0:
            print("%-45s %6g %6g %9.5f %9.5f %7.3f%% %11.4f %9.5f %9.5f %+8.3f%% %9.4f %9.4f"
                  " %+7.3f%%" % (
                      r["case"], r["lambda"], r["Ca"], r["DoverCa"], r["DlinearOverCa"],
                      100 * r["transientError"], r["thetaLinearErrorDeg"], r["SxyOverPi"],
                      r["SxyLinearOverPi"], 100 * r["SxyLinearError"], r["N1overCa"],
                      r["N1linearOverCa"], 100 * r["N1linearError"]))

    print("\nThe membrane's load against the linear response (units eta gammaDot a; Ca 0:"
          " the T1 parts' limit against the rigid sphere's 5 eta E.n):")
    print("%-45s %6s %6s %19s %19s %19s %19s %9s %9s" % (
        "case", "lambda", "Ca", "a_T1 (theory)", "b_T1 (theory)", "a_T2 (theory)",
        "b_T2 (theory)", "error", "remainder"))
    for r in rows:
        print("%-45s %6g %6g" % (r["case"], r["lambda"], r["Ca"])
              + "".join(" %9.5f(%8.5f)" % (r["load%s" % k], r["load%sLinear" % k])
                        for k in ("NormalT1", "TangentialT1", "NormalT2", "TangentialT2"))
              + " %8.3f%% %8.3f%%" % (100 * r["loadError"], 100 * r["loadRemainder"]))

    print("\nThe largest and smallest principal tension over the membrane (eta gammaDot a;"
          " Ca 0: their limit T0 + k Ca, against +-5/2):")
    print("%-45s %6s %6s %10s %9s %10s %9s" % ("case", "lambda", "Ca", "largest", "vs 5/2",
                                               "smallest", "vs -5/2"))
    for r in rows:
        print("%-45s %6g %6g %10.5f %+8.3f%% %10.5f %+8.3f%%" % (
            r["case"], r["lambda"], r["Ca"], r["maxTension"], 100 * r["maxTensionError"],
            r["minTension"], 100 * r["minTensionError"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx, nx, tx) = plt.subplots(1, 4, figsize=(20, 3.8))
    smallest = min((c for _, c, _, _, _ in startUps), default=None)
    for lam, Ca, t, D, Dlin in sorted(startUps, key=lambda u: u[0]):
        if Ca == smallest:
            tx.plot(t, D / Dlin[-1], label="lambda %g" % lam)
            tx.plot(t, Dlin / Dlin[-1], "k--", lw=0.8)
    tx.set_xlabel("t* = gammaDot t")
    tx.set_ylabel("D / steady D of the linear theory")
    tx.set_title("Start-up, neo-Hookean, Ca %g; dashed: the linear modes\n"
                 "with the rotation kept (smalldeformation.linear_response)" % (smallest or 0),
                 fontsize=9)
    if startUps:
        tx.legend(fontsize=8)
    for i, ((law, C, lam), rs) in enumerate(byLaw.items()):
        label = "neo-Hookean" if law == "neoHookean" else "Skalak C = %g" % C
        if lam != 1:
            label += ", lambda %g" % lam
        col = "C%d" % i
        ca = [r["Ca"] for r in rs]
        ax.plot(ca, [r["DoverCa"] for r in rs], "o", color=col, label=label + " (N 16, xi 4)")
        ax.axhline(rs[0]["theory"], color=col, lw=0.8, ls="--")
        bx.plot(ca, [r["inclinationSlope"] for r in rs], "o", color=col, label=label)
        bx.axhline(rs[0]["inclinationTheory"], color=col, lw=0.8, ls="--")
        nx.plot(ca, [r["N1overCa"] for r in rs], "o", color=col, label=label)
        nx.axhline(rs[0]["N1theory"], color=col, lw=0.8, ls="--")
        lim = [r for r in rows if r["case"] == limit_name(law, C, lam)]
        if lim:
            ax.plot([0], [lim[0]["DoverCa"]], "s", mfc="none", color=col)
            bx.plot([0], [lim[0]["inclinationSlope"]], "s", mfc="none", color=col)
            nx.plot([0], [lim[0]["N1overCa"]], "s", mfc="none", color=col)
    ax.set_xlabel("Ca")
    ax.set_ylabel("D / Ca")
    ax.set_xlim(-0.001, None)
    ax.set_title("Steady D/Ca, unbounded shear; dashed: Barthes-Biesel &\n"
                 "Rallison 1981; squares: the limit Ca -> 0 of the runs", fontsize=9)
    ax.legend(fontsize=8)
    bx.set_xlabel("Ca")
    bx.set_ylabel("(pi/4 - theta) / Ca  [rad]")
    bx.set_xlim(-0.001, None)
    bx.set_title("Inclination's lag; dashed: first-order theory with lambda\n"
                 "(ggemtools.smalldeformation); squares: the limit Ca -> 0", fontsize=9)
    nx.set_xlabel("Ca")
    nx.set_ylabel("N1 / (phi eta gammaDot Ca)")
    nx.set_xlim(-0.001, None)
    nx.set_title("First normal stress difference; dashed: first-order\n"
                 "theory 5(6K + 1)/(2K), any lambda; squares: the limit", fontsize=9)
    fig.tight_layout()
    fig.savefig("smallDeformation.png", dpi=90)


if __name__ == "__main__":
    main(sys.argv[1:])
