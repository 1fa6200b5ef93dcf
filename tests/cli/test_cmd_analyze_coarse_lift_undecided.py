#!/usr/bin/python3
"""analyze decides the homotopy class only where the samples can follow
the frame: the helix over one turn with n = 2, 3, 4 samples is undecided
(lift_closed null, and the summary says why), with n = 8 and 100 it is
decided, ending at -q; the largest turn between samples is 2 pi / (n - 1).

Guards against the bug 'helix two samples homotopy' (formerly
test_cmd_regression_helix_two_samples_homotopy.py; the core's side is in
tests/core/test_checks.c): `analyze helix -n 2` reported
"lift closes: null-homotopic". Over one turn the circular helix's frame is
F(t) = R_z(t) F(0), so its quaternion lift ends at -q(0) (section 23.7):
with two samples the frames are equal (a step of 0) while the frame turned
a whole turn between them, and the samples cannot decide the class.

Closed form: the frame turns at |omega| = 1/w per unit length, w =
sqrt(a^2 + c^2) the speed, so by 2 pi / (n - 1) between samples over [0,
2 pi]. The class is decided only below pi/2 per step (checks.h,
FK_LIFT_TURN_MAX): n = 2, 3, 4 undecided (lift_closed null, the text says
why), n = 8, 100 decided, ends at -q (lift_closed false).

usage: test_cmd_analyze_coarse_lift_undecided.py FRENETKIT   exit status: the number of failures
"""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run, near  # noqa: E402
import clitest  # noqa: E402

# The turn's estimate is exact for the helix's constant rate, up to the
# rate's bars (~1e-11 per metre) over <= 7 m and the arclength's 1e-11.
TURN_TOL = 1e-9


def main():
    for n, decided in ((2, False), (3, False), (4, False), (8, True), (100, True)):
        with tempfile.TemporaryDirectory() as d:
            rc, out, err = run("analyze", "helix", "-n", str(n), "-o", d)
            if rc != 0 or err:
                fail(f"helix -n {n}: exit {rc}, stderr {err!r}")
                continue
            with open(os.path.join(d, "helix.json")) as f:
                r = json.load(f)
        turn = 2 * math.pi / (n - 1)
        near(f"helix -n {n} max_turn_between_samples", r["max_turn_between_samples"], turn,
             TURN_TOL)
        if decided:
            if r["lift_closed"] is not False or "lift       ends at -q" not in out:
                fail(f"helix -n {n}: lift_closed {r['lift_closed']}, want false (ends at -q)")
        else:
            want = ("lift       undecided: too few samples to follow the frame: "
                    f"it turns up to {turn:.3g} rad between samples")
            if r["lift_closed"] is not None or want not in out:
                fail(f"helix -n {n}: lift_closed {r['lift_closed']}, want null and "
                     f"{want!r} in {out!r}")
    return clitest.report("analyze_coarse_lift_undecided")


if __name__ == "__main__":
    sys.exit(main())
