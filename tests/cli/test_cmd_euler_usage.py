#!/usr/bin/python3
"""`frenetkit euler` and `frenetkit quat`: --help on stdout, and the text
output of euler names the composition (moving and fixed axes), the
matrix, quaternion, axis and angle; the identity decomposes to (0, 0, 0)
without gimbal lock.

usage: test_cmd_euler_usage.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    expect(["euler", "--help"], 0, stdout_has="usage: frenetkit euler --seq SEQ", strict=True)
    expect(["quat", "--help"], 0, stdout_has="usage: frenetkit quat", strict=True)
    out = expect(["euler", "--seq", "zyx", "--deg", "180,-20,-30"], 0, strict=True)
    for needle in ("zyx about moving axes: R = Rz(180) Ry(-20) Rx(-30)", "matrix",
                   "quaternion", "axis", "angle"):
        if needle not in out:
            fail(f"euler text output lacks {needle!r}: {out!r}")
    out = expect(["euler", "--seq", "zyx", "--fixed", "--deg", "180,-20,-30"], 0, strict=True)
    if "zyx about fixed axes: R = Rx(-30) Ry(-20) Rz(180)" not in out:
        fail(f"fixed text output: {out!r}")
    out = expect(["euler", "--seq", "ZYX", "--matrix", "1,0,0,0,1,0,0,0,1"], 0, strict=True)
    if "gimbal lock no" not in out or "angles      0, 0, 0 deg" not in out:
        fail(f"identity decomposed: {out!r}")
    return clitest.report("euler_usage")


if __name__ == "__main__":
    sys.exit(main())
