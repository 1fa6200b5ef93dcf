#!/usr/bin/python3
"""`frenetkit euler` at gimbal lock: zyx at theta = 90 degrees (from the
matrix and from the quaternion of --deg 10,90,20) reports the lock and
the canonical angles (-10, 90, 0) with the third exactly 0; zxz at beta
= 0 gives (70, 0, 0); the text output says so.

usage: test_cmd_euler_gimbal_lock.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import euler_matrix, expect, expect_json, fail, flat, fmt, near, near_list  # noqa: E402
import clitest  # noqa: E402


def main():
    # R_z(10) R_y(90) R_x(20): R_y(90) e1 = -e3, so R_y(90) R_x(20) =
    # R_z(-20) R_y(90) and R = R_z(-10) R_y(90): canonical (-10, 90, 0).
    R = euler_matrix("zyx", [math.radians(10), math.pi / 2, math.radians(20)])
    for args in (["--matrix", fmt(flat(R))], ["--deg-roundtrip"]):
        if args[0] == "--deg-roundtrip":
            fwd = expect_json(["euler", "--seq", "zyx", "--deg", "10,90,20"])
            if not fwd:
                continue
            args = ["--quat", fmt(fwd["quaternion"])]
        r = expect_json(["euler", "--seq", "zyx", *args])
        if not r:
            continue
        if r["gimbal_lock"] is not True:
            fail(f"zyx (10, 90, 20) {args[0]}: lock not reported")
        near_list(f"zyx lock {args[0]}", r["angles_deg"], [-10, 90, 0], 1e-12)
        if r["angles_deg"][2] != 0:
            fail("at lock the third angle must be exactly 0")
        near("lock reconstruction", r["reconstruction_error"], 0, 2e-15)
    # proper: R_z(30) R_x(0) R_z(40) = R_z(70)
    r = expect_json(["euler", "--seq", "zxz", "--matrix",
                     fmt(flat(euler_matrix("zxz", [math.radians(30), 0, math.radians(40)])))])
    if r:
        if r["gimbal_lock"] is not True:
            fail("zxz beta = 0: lock not reported")
        near_list("zxz lock", r["angles_deg"], [70, 0, 0], 1e-12)
    out = expect(["euler", "--seq", "zyx", "--matrix", fmt(flat(R))], 0, strict=True)
    if "gimbal lock yes" not in out:
        fail(f"text output at lock: {out!r}")
    return clitest.report("euler_gimbal_lock")


if __name__ == "__main__":
    sys.exit(main())
