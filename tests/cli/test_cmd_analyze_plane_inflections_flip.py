#!/usr/bin/python3
"""A plane curve's Frenet frame jumps by pi at inflections that fall
between samples, and analyze says so: `analyze helix -p a=0 --range
-1:5.28..` is the plane curve (0, sin t, t/2), whose (sin t)'' = -sin t
changes sign at t = 0 and pi, inside the range. The report gives no
homotopy class (lift_closed null) with a largest step of at least pi/2,
and finds exactly the two inflections, both as flips, at t = 0 and pi
(to 1e-3).

Guards against the bug found in review where analyze gave a homotopy
class to the frame of a plane curve whose inflections fall between
samples (formerly a case of test_cli.py's `regressions` group).

usage: test_cmd_analyze_plane_inflections_flip.py FRENETKIT
exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import analyze, fail, near  # noqa: E402
import clitest  # noqa: E402


def main():
    r, out = analyze("helix", "-p", "a=0", "--range", "-1:5.283185307179586")
    if r["lift_closed"] is not None or r["max_step_angle"] < math.pi / 2:
        fail(f"jumping frame: lift_closed {r['lift_closed']}, max step {r['max_step_angle']}")
    # ... and the two inflections (t = 0 and pi, where (sin t)'' = -sin t
    # changes sign) are found as flips, between samples.
    infl = r["inflections"]
    if infl["count"] != 2 or any(w["kind"] != "flip" for w in infl["list"]):
        fail(f"plane curve inflections: {infl}")
    else:
        near("inflection t", infl["list"][0]["t"], 0.0, 1e-3)
        near("inflection t", infl["list"][1]["t"], math.pi, 1e-3)
    return clitest.report("analyze_plane_inflections_flip")


if __name__ == "__main__":
    sys.exit(main())
