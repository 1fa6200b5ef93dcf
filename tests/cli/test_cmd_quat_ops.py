#!/usr/bin/python3
"""`frenetkit quat`'s operations against Hamilton products and rotations
written out here: i j = k, j i = -k, i j k = -1, section 23.2's
product, conjugate, inverse, unit, from-axis-angle, random products
(fixed, printed seed), norm, rotate (unit and non-unit), matrix and
axis-angle; and the text output.

usage: test_cmd_quat_ops.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, expect_json, fail, flat, fmt, near, near_list, qmul  # noqa: E402
import clitest  # noqa: E402

SEED = 2317  # random cases: fixed, printed seed


def main():
    cases = [
        (["mul", "0,1,0,0", "0,0,1,0"], [0, 0, 0, 1]),      # i j = k
        (["mul", "0,0,1,0", "0,1,0,0"], [0, 0, 0, -1]),     # j i = -k
        (["mul", "0,1,0,0", "0,0,1,0", "0,0,0,1"], [-1, 0, 0, 0]),  # i j k = -1
        (["mul", "1,1,1,1", "3,0,-4,0"], [7, 7, -1, -1]),   # Section 23.2
        (["conj", "2,3,-4,5"], [2, -3, 4, -5]),
        (["inverse", "1,2,2,4"], [1 / 25, -2 / 25, -2 / 25, -4 / 25]),
        (["unit", "1,2,2,4"], [0.2, 0.4, 0.4, 0.8]),
        (["from-axis-angle", "0,0,2", "180"], [math.cos(math.pi / 2), 0, 0, 1]),
    ]
    for args, want in cases:
        r = expect_json(["quat", *args])
        if r:
            near_list(" ".join(args), r["quaternion"], want, 1e-16)
            if r["op"] != args[0]:
                fail(f"op {r['op']}")
    rng = random.Random(SEED)
    print(f"random seed {SEED}")
    for _ in range(5):
        p = [rng.uniform(-2, 2) for _ in range(4)]
        q = [rng.uniform(-2, 2) for _ in range(4)]
        r = expect_json(["quat", "mul", fmt(p), fmt(q)])
        if r:
            near_list("random product", r["quaternion"], qmul(p, q), 1e-14)
    r = expect_json(["quat", "norm", "1,2,2,4"])
    if r and r["norm"] != 5:
        fail(f"norm {r['norm']}")
    h = math.sqrt(0.5)
    r = expect_json(["quat", "rotate", f"{h!r},0,0,{h!r}", "1,0,0"])   # 90 degrees about z
    if r:
        near_list("rotate", r["vector"], [0, 1, 0], 1e-15)
    r = expect_json(["quat", "rotate", "2,0,0,2", "1,0,0"])          # non-unit q: same rotation
    if r:
        near_list("rotate non-unit", r["vector"], [0, 1, 0], 1e-15)
    r = expect_json(["quat", "matrix", "0,1,0,0"])                    # i: rotation by pi about x
    if r:
        near_list("matrix of i", flat(r["matrix"]), [1, 0, 0, 0, -1, 0, 0, 0, -1], 0)
    r = expect_json(["quat", "axis-angle", "1,1,1,1"])                # 120 degrees about (1,1,1)
    if r:
        near_list("axis of 1+i+j+k", r["axis"], [1 / math.sqrt(3)] * 3, 1e-15)
        near("angle of 1+i+j+k", r["angle_deg"], 120, 1e-12)
    r = expect_json(["quat", "axis-angle", "3,0,0,0"])
    if r and (r["axis"] is not None or r["angle_deg"] != 0):
        fail(f"identity axis-angle: {r}")
    expect(["quat", "mul", "0,1,0,0", "0,0,1,0"], 0, stdout_has="quaternion 0, 0, 0, 1", strict=True)
    expect(["quat", "mul", "0,0,1,0", "0,1,0,0"], 0, stdout_has="(= 0 + 0 i + 0 j - 1 k)", strict=True)
    expect(["quat", "norm", "1,2,2,4"], 0, stdout_has="norm 5", strict=True)
    expect(["quat", "axis-angle", "1,1,1,1"], 0, stdout_has="angle 120 deg", strict=True)
    expect(["quat", "matrix", "0,1,0,0"], 0, stdout_has="matrix", strict=True)
    return clitest.report("quat_ops")


if __name__ == "__main__":
    sys.exit(main())
