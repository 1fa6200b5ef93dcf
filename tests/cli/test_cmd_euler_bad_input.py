#!/usr/bin/python3
"""`frenetkit euler` refuses bad input with one line 'frenetkit euler:
...' on stderr naming it: exit 2 for usage errors (sequence, counts,
numbers), exit 1 for a well-formed matrix that is not a rotation (with
its distance from SO(3)) or a zero quaternion; a rotation typed to 10
digits is accepted with its small residual.

usage: test_cmd_euler_bad_input.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import euler_matrix, expect, expect_json, fail, flat, near_list  # noqa: E402
import clitest  # noqa: E402


def main():
    bad = [
        (["euler", "--seq", "zzx", "--deg", "1,2,3"], 2, "--seq 'zzx' is not one of"),
        (["euler", "--seq", "abc", "--deg", "1,2,3"], 2, "--seq 'abc' is not one of"),
        (["euler", "--seq", "zyxz", "--deg", "1,2,3"], 2, "--seq 'zyxz' is not one of"),
        (["euler", "--deg", "1,2,3"], 2, "no --seq given"),
        (["euler", "--seq", "zyx"], 2, "no input"),
        (["euler", "--seq"], 2, "option --seq needs a value"),
        (["euler", "--seq", "zyx", "--deg", "1,2,3", "--rad", "1,2,3"], 2,
         "only one of --deg, --rad, --matrix, --quat"),
        (["euler", "--seq", "zyx", "--deg", "1,2"], 2, "--deg '1,2' has 2 numbers, want 3"),
        (["euler", "--seq", "zyx", "--deg", "1,2,3,4"], 2, "--deg '1,2,3,4' has 4 numbers, want 3"),
        (["euler", "--seq", "zyx", "--deg", "1,x,3"], 2, "number 2, 'x' is not a number"),
        (["euler", "--seq", "zyx", "--deg", "1,nan,3"], 2, "'nan' is not a finite number"),
        (["euler", "--seq", "zyx", "--deg", "1,,3"], 2, "'' is not a number"),
        (["euler", "--seq", "zyx", "--quat", "1,2,3"], 2, "has 3 numbers, want 4"),
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0"], 2, "has 8 numbers, want 9"),
        (["euler", "--seq", "zyx", "--bogus"], 2, "unknown option '--bogus'"),
        # well-formed but not a rotation: exit 1, saying how far it is
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0,-1"], 1,
         "--matrix is not a rotation: its distance from SO(3)"),
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0,-1"], 1, "is 2, above"),
        (["euler", "--seq", "zyx", "--matrix", "2,0,0,0,2,0,0,0,2"], 1, "is 7, above the tolerance 1e-09"),
        (["euler", "--seq", "zyx", "--matrix", "1,1e-6,0,0,1,0,0,0,1"], 1, "is 1e-06, above"),
        (["euler", "--seq", "zyx", "--quat", "0,0,0,0"], 1,
         "--quat '0,0,0,0' has norm 0: it represents no rotation"),
    ]
    for args, status, msg in bad:
        expect(args, status, stderr_has=msg, strict=True)
    # a rotation typed with 10 significant digits is accepted
    R = euler_matrix("zyx", [0.3, -0.7, 1.1])
    typed = ",".join(f"{x:.10g}" for x in flat(R))
    r = expect_json(["euler", "--seq", "zyx", "--matrix", typed])
    if r:
        near_list("10-digit matrix", r["angles_rad"], [0.3, -0.7, 1.1], 1e-9)
        if not 0 < r["so3_residual"] <= 1e-9:
            fail(f"so3_residual {r['so3_residual']}")
    return clitest.report("euler_bad_input")


if __name__ == "__main__":
    sys.exit(main())
