#!/usr/bin/python3
"""`rotation-curve homotopy -n 4` leaves the homotopy class undecided:
consecutive samples turn by about 2.1 rad, beyond what a sign-continuous
lift can follow, so the report's lift_closed is null and the summary says
"undetermined".

Guards against the bug found in review where rotation-curve printed a
homotopy class at 4 samples (formerly a case of test_cli.py's
`regressions` group).

usage: test_cmd_rotation_curve_coarse_lift_undecided.py FRENETKIT
exit status: the number of failures
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    d = tempfile.mkdtemp()
    out = expect(["rotation-curve", "homotopy", "-n", "4", "-o", d], 0)
    with open(os.path.join(d, "homotopy_rotation.json")) as f:
        r = json.load(f)
    if r["lift_closed"] is not None or "undetermined" not in out:
        fail(f"homotopy -n 4: lift_closed {r['lift_closed']}, want null")
    return clitest.report("rotation_curve_coarse_lift_undecided")


if __name__ == "__main__":
    sys.exit(main())
