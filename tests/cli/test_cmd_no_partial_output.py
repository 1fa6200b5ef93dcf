#!/usr/bin/python3
"""A failure while writing the output set leaves none of it behind: with
a folder where helix_tube.vtp should go, `analyze helix` exits 1 naming
that file, and the folder holds only what was there before.

usage: test_cmd_no_partial_output.py FRENETKIT   exit status: the number of failures
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    with tempfile.TemporaryDirectory() as d:
        os.mkdir(os.path.join(d, "helix_tube.vtp"))  # cannot be replaced by a file
        expect(["analyze", "helix", "-o", d], 1, stderr_has="helix_tube.vtp")
        left = sorted(os.listdir(d))
        if left != ["helix_tube.vtp"]:
            fail(f"partial output left behind: {left}")
    return clitest.report("no_partial_output")


if __name__ == "__main__":
    sys.exit(main())
