#!/usr/bin/python3
"""`frenetkit quat` refuses bad input with one line 'frenetkit quat: ...'
on stderr: exit 2 for usage errors (operation, argument counts,
numbers), exit 1 for a zero quaternion where it has no inverse, matrix
or rotation; the norm of 0 is 0.

usage: test_cmd_quat_bad_input.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, expect_json, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    bad = [
        (["quat"], 2, "no operation given"),
        (["quat", "--json"], 2, "no operation given"),
        (["quat", "frobnicate", "1,0,0,0"], 2, "unknown operation 'frobnicate'"),
        (["quat", "mul", "1,0,0,0"], 2, "mul takes at least 2 arguments, got 1"),
        (["quat", "conj"], 2, "conj takes 1 argument, got 0"),
        (["quat", "rotate", "1,0,0,0"], 2, "rotate takes 2 arguments, got 1"),
        (["quat", "conj", "1,0,0"], 2, "conj '1,0,0' has 3 numbers, want 4"),
        (["quat", "conj", "1,0,0,abc"], 2, "number 4, 'abc' is not a number"),
        (["quat", "rotate", "1,0,0,0", "1,0"], 2, "rotate: vector '1,0' has 2 numbers, want 3"),
        (["quat", "--bogus", "conj", "1,0,0,0"], 2, "unknown option '--bogus'"),
        (["quat", "inverse", "0,0,0,0"], 1, "inverse: quaternion '0,0,0,0' has norm 0"),
        (["quat", "matrix", "0,0,0,0"], 1, "has norm 0"),
        (["quat", "rotate", "0,0,0,0", "1,2,3"], 1, "has norm 0"),
        (["quat", "axis-angle", "0,0,0,0"], 1, "represents no rotation"),
        (["quat", "unit", "0,-0,0,0"], 1, "has norm 0"),
        (["quat", "from-axis-angle", "0,0,0", "90"], 1, "axis '0,0,0' is zero"),
        (["quat", "from-axis-angle", "0,0,1", "ninety"], 2, "'ninety' is not a number"),
    ]
    for args, status, msg in bad:
        expect(args, status, stderr_has=msg, strict=True)
    # norm and conj of 0 are fine
    r = expect_json(["quat", "norm", "0,0,0,0"])
    if r and r["norm"] != 0:
        fail("norm of 0")
    return clitest.report("quat_bad_input")


if __name__ == "__main__":
    sys.exit(main())
