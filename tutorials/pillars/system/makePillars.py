"""Write constant/triSurface/pillars.stl: the pillars of system/parameters
as closed triangulated cylinders along z (through the plates, so that
snappyHexMesh cuts them there), every pillar of each row that reaches the
channel (those cut by the side walls too).

Usage (from the case): python3 system/makePillars.py
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("GGEM_PROJECT_DIR", "."), "src", "python"))
from ggemtools import foam  # noqa: E402

SEGMENTS = 96


def main():
    p = {k: foam.parameter(".", k) for k in
         ("Rp", "pitch", "rowPitch", "rowShift", "nRows", "W", "Hz")}
    R, z0, z1 = p["Rp"], -p["Hz"] - 1, p["Hz"] + 1
    centres = []
    for k in range(int(p["nRows"])):
        x = k * p["rowPitch"]
        for j in range(-10, 11):
            y = k * p["rowShift"] + j * p["pitch"]
            if abs(y) < 0.5 * p["W"] + R:
                centres.append((x, y))
    os.makedirs("constant/triSurface", exist_ok=True)
    with open("constant/triSurface/pillars.stl", "w") as f:
        f.write("solid pillars\n")

        def facet(a, b, c):
            ux, uy, uz = (b[i] - a[i] for i in range(3))
            vx, vy, vz = (c[i] - a[i] for i in range(3))
            n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
            m = math.sqrt(sum(q * q for q in n)) or 1
            f.write("facet normal %g %g %g\n outer loop\n" % tuple(q / m for q in n))
            for v in (a, b, c):
                f.write("  vertex %.9g %.9g %.9g\n" % v)
            f.write(" endloop\nendfacet\n")

        for (x, y) in centres:
            ring = [(x + R * math.cos(2 * math.pi * i / SEGMENTS),
                     y + R * math.sin(2 * math.pi * i / SEGMENTS)) for i in range(SEGMENTS)]
            for i in range(SEGMENTS):
                (xa, ya), (xb, yb) = ring[i], ring[(i + 1) % SEGMENTS]
                # side (outward normals), caps
                facet((xa, ya, z0), (xb, yb, z0), (xb, yb, z1))
                facet((xa, ya, z0), (xb, yb, z1), (xa, ya, z1))
                facet((x, y, z0), (xb, yb, z0), (xa, ya, z0))
                facet((x, y, z1), (xa, ya, z1), (xb, yb, z1))
        f.write("endsolid pillars\n")
    print("pillars.stl: %d pillars in %d rows" % (len(centres), int(p["nRows"])))
    for c in centres:
        print("  pillar at (%g, %g)" % c)


if __name__ == "__main__":
    main()
