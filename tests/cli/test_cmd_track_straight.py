"""A measured track with no Frenet frame anywhere is analysed, not refused
(issue 10, "Noise is not a refusal"): a straight road with GPS-like noise.
Truth: the road is straight (curvature 0), driven at a known constant speed
v along a known heading, so every sample is degenerate (no curvature can be
resolved where there is none), yet the speed and the tangent are measured:
the fitted speed within its bar of v, T within its bar of the heading. The
rotation files are empty polydata (no rotation exists) that VTK reads, and
the tube follows the rotation-minimising frame.
"""
import json
import math
import os
import random
import sys
import tempfile

import clitest
from clitest import fail, read_vtp, run

SEED = 20261222
V, HEADING, SIGMA = 15.0, math.radians(30.0), 0.5   # m/s, from east, m


def main():
    rng = random.Random(SEED)
    print(f"seed {SEED}")
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "straight.csv")
        with open(src, "w") as f:
            f.write("t,x,y,z\n")
            for i in range(300):
                t = 0.2 * i
                s = V * t
                f.write(f"{t:.1f},{s * math.cos(HEADING) + rng.gauss(0, SIGMA):.3f},"
                        f"{s * math.sin(HEADING) + rng.gauss(0, SIGMA):.3f},"
                        f"{rng.gauss(0, SIGMA):.3f}\n")
        out = os.path.join(d, "o")
        rc, so, se = run("track", src, "-o", out)
        if rc != 0:
            fail(f"straight noisy road refused: exit {rc}, {se.strip()}")
            return
        if "frames          none" not in so:
            fail("the summary does not say that no sample has a frame")
        with open(os.path.join(out, "straight.json")) as f:
            rep = json.load(f)
        if rep["degenerate_samples"] != 300:
            fail(f"degenerate samples {rep['degenerate_samples']}, want all 300")
        _, pd = read_vtp(os.path.join(out, "straight.vtp"))
        speed = pd["speed"]
        T, terr = pd["T"], pd["tangent_error"]
        inside = sum(1 for i in range(300) if abs(speed[i] - V) <= V * terr[i] / 2 + 1e-12)
        if inside < 300:
            fail(f"speed within its bar of {V} at {inside} of 300 samples")
        want = (math.cos(HEADING), math.sin(HEADING), 0.0)
        off = [math.dist(T[i], want) / terr[i] for i in range(300) if terr[i] > 0]
        if max(off) > 1:
            fail(f"the tangent misses the heading by {max(off):.2f} of its bar")
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        for name in ("columns", "ball", "lift", "frame"):
            r = vtkXMLPolyDataReader()
            r.SetFileName(os.path.join(out, f"straight_{name}.vtp"))
            r.Update()
            p = r.GetOutput()
            if r.GetErrorCode() or p.GetNumberOfPoints() or p.GetNumberOfCells():
                fail(f"straight_{name}.vtp: {p.GetNumberOfPoints()} points, want an empty "
                     f"polydata")


if __name__ == "__main__":
    main()
    sys.exit(clitest.report("test_cmd_track_straight"))
