#!/usr/bin/python3
"""`frenetkit surface`: --list names the chapter's three figures in
order, a figure and a (rotation, curve) pair are written with the grid
they were asked for, and the errors (an unknown surface or curve, a grid
too small, --rotation without --curve) are refused with exit 2.

usage: test_cmd_surface.py FRENETKIT   exit status: the number of failures
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    out = expect(["surface", "--list"], 0)
    names = out.split()
    if names != ["figure_23_1", "figure_23_9", "figure_23_3"]:
        fail(f"surface --list: {names}")
    with tempfile.TemporaryDirectory() as d:
        expect(["surface", "figure_23_1", "-n", "20,10", "-o", d], 0, stdout_has="20 x 10")
        expect(["surface", "--rotation", "ellipse", "--curve", "viviani", "-n", "30,30", "-o", d], 0)
        for f in ("figure_23_1_surface.vtp", "ellipse_viviani_surface.vtp"):
            if not os.path.isfile(os.path.join(d, f)):
                fail(f"surface: {f} missing")
    expect(["surface", "figure_99"], 2, stderr_has="unknown surface 'figure_99'")
    expect(["surface", "figure_23_1", "-n", "1,5"], 2, stderr_has="-n '1' is outside [2, 4000]")
    expect(["surface", "--rotation", "ellipse"], 2, stderr_has="give both --rotation and --curve")
    expect(["surface", "--rotation", "ellipse", "--curve", "spiral"], 2, stderr_has="unknown curve 'spiral'")
    return clitest.report("surface")


if __name__ == "__main__":
    sys.exit(main())
