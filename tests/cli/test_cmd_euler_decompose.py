#!/usr/bin/python3
"""`frenetkit euler --matrix` and `--quat` decompose rotations into the
angles they were built from: the aircraft (no gimbal lock, exact
reconstruction), a non-unit quaternion, and for each of the 12 sequences
about moving and fixed axes random angles (fixed, printed seed) away
from lock, each rebuilt to the matrix.

usage: test_cmd_euler_decompose.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import euler_matrix, expect_json, fail, flat, fmt, near, near_list, qaxis, qmul  # noqa: E402
import clitest  # noqa: E402

SEED = 2317  # random cases: fixed, printed seed
SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
        "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]


def main():
    deg = [180, -20, -30]
    ang = [math.radians(x) for x in deg]
    F3 = euler_matrix("zyx", ang)
    r = expect_json(["euler", "--seq", "zyx", "--matrix", fmt(flat(F3))])
    if r:
        near_list("aircraft angles from matrix", r["angles_deg"], deg, 1e-12)
        if r["gimbal_lock"] is not False:
            fail("aircraft: gimbal_lock should be false")
        near("reconstruction_error", r["reconstruction_error"], 0, 1e-15)
    q = qmul(qmul(qaxis(2, ang[0]), qaxis(1, ang[1])), qaxis(0, ang[2]))
    r = expect_json(["euler", "--seq", "zyx", "--quat", fmt([3 * x for x in q])])
    if r:
        near_list("aircraft angles from quaternion", r["angles_deg"], deg, 1e-12)
    rng = random.Random(SEED)
    print(f"random seed {SEED}")
    for seq in SEQS:
        proper = seq[0] == seq[2]
        for fixed in (False, True):
            for _ in range(2):
                a = [rng.uniform(-math.pi, math.pi),
                     rng.uniform(0.05, math.pi - 0.05) if proper
                     else rng.uniform(-1.5, 1.5),
                     rng.uniform(-math.pi, math.pi)]
                R = euler_matrix(seq, a, fixed)
                args = ["euler", "--seq", seq, "--matrix", fmt(flat(R))]
                if fixed:
                    args.insert(3, "--fixed")
                r = expect_json(args)
                if not r:
                    continue
                what = f"{seq} {'fixed' if fixed else 'moving'} {a}"
                near_list(what, r["angles_rad"], a, 1e-12)
                near_list(what + " rebuilt", flat(euler_matrix(seq, r["angles_rad"], fixed)),
                          flat(R), 1e-14)
                if r["gimbal_lock"]:
                    fail(what + ": lock reported")
    return clitest.report("euler_decompose")


if __name__ == "__main__":
    sys.exit(main())
