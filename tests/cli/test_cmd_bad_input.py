#!/usr/bin/python3
"""`frenetkit analyze` refuses bad input: each case's exit status (2 for
a usage error, 1 for a curve or an output folder it cannot handle), one
line on stderr naming what is wrong, nothing on stdout, and no file left
in the output folder, not even a temporary. An output path that is a
file is refused too.

usage: test_cmd_bad_input.py FRENETKIT   exit status: the number of failures
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402

BAD = [
    # (arguments, exit status, what stderr must name)
    (["analyze"], 2, "no curve given"),
    (["analyze", "spiral"], 2, "unknown curve 'spiral'"),
    (["analyze", "helix", "-p", "z=1"], 2, "no parameter 'z'"),
    (["analyze", "helix", "-p", "a"], 2, "-p 'a' is not of the form NAME=VALUE"),
    (["analyze", "helix", "-p", "a=abc"], 2, "'abc' is not a number"),
    (["analyze", "helix", "-p", "a=nan"], 2, "'nan' is not a finite number"),
    (["analyze", "helix", "-p", "a=inf"], 2, "'inf' is not a finite number"),
    (["analyze", "helix", "-p", "a=1e999"], 2, "'1e999' is not a finite number"),
    (["analyze", "helix", "-n", "1"], 2, "-n '1' is outside [2, 10000000]"),
    (["analyze", "helix", "-n", "10000001"], 2, "-n '10000001' is outside"),
    (["analyze", "helix", "-n", "-5"], 2, "-n '-5' is not a whole number"),
    (["analyze", "helix", "-n", "12x"], 2, "-n '12x' is not a whole number"),
    (["analyze", "helix", "-n", "99999999999999999999999"], 2, "is outside"),
    (["analyze", "helix", "-n"], 2, "option -n needs a value"),
    (["analyze", "helix", "--range", "2:1"], 2, "'2:1' is reversed"),
    (["analyze", "helix", "--range", "1:1"], 2, "'1:1' is empty"),
    (["analyze", "helix", "--range", "0:inf"], 2, "'inf' is not a finite number"),
    (["analyze", "helix", "--range", "-1e308:1e308"], 2, "too wide"),
    (["analyze", "helix", "--range", "0-1"], 2, "not of the form T0:T1"),
    (["analyze", "helix", "--order", "3"], 2, "--order '3' is not one of 2, 4, 6, 8"),
    (["analyze", "helix", "--order", "10"], 2, "--order '10' is outside [2, 8]"),
    (["analyze", "helix", "--tube-sides", "2"], 2, "--tube-sides '2' is outside [3, 256]"),
    (["analyze", "helix", "--tube-radius", "-1"], 2, "--tube-radius '-1' must be positive"),
    (["analyze", "helix", "--compression", "zip"], 2, "--compression 'zip'"),
    (["analyze", "helix", "--name", "a/b"], 2, "--name 'a/b'"),
    (["analyze", "helix", "--frobnicate"], 2, "unknown option '--frobnicate'"),
    (["analyze", "helix", "-o", "/proc/frenetkit/out"], 1, "output folder '/proc/frenetkit/out' cannot be created"),
    (["analyze", "helix", "-o", ""], 2, "-o '' names no folder"),
    (["analyze", "line"], 1, "line has no Frenet frame"),
    (["analyze", "line", "-p", "ux=0", "-p", "uy=0", "-p", "uz=1e-3"], 1, "line has no Frenet frame"),
]


def main():
    for args, status, needle in BAD:
        with tempfile.TemporaryDirectory() as d:
            # -o goes right after the curve, so that it cannot be taken as
            # the value of an option that lacks one.
            out = ["-o", os.path.join(d, "out")]
            full = args if "-o" in args else args[:2] + out + args[2:]
            expect(full, status, stderr_has=needle)
            # No output at all: not the folder's files, not a temporary.
            leftovers = []
            for root, _, files in os.walk(d):
                leftovers += files
            if leftovers:
                fail(f"{' '.join(args)}: left files behind: {leftovers}")
    # An output path that is a file, not a folder.
    with tempfile.NamedTemporaryFile() as f:
        expect(["analyze", "helix", "-o", f.name], 1, stderr_has="is not a folder")
    return clitest.report("bad_input")


if __name__ == "__main__":
    sys.exit(main())
