#!/usr/bin/python3
"""`analyze twisted_cubic --range 1e60:1e61` is refused (exit 1) because
the tube's coordinates "exceed single precision", not because the curve
looks straight: its curvature ~1e-244 is representable, and the frames
are computed; only the tube cannot hold such coordinates.

Guards against the bug found in review where |alpha'|^3 overflowed and
the twisted cubic at t ~ 1e60 was refused as straight (formerly a case
of test_cli.py's `regressions` group; the core's side is
tests/core/test_frenet.c's far jet).

usage: test_cmd_analyze_tube_exceeds_single_precision.py FRENETKIT
exit status: the number of failures
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect  # noqa: E402
import clitest  # noqa: E402


def main():
    d = tempfile.mkdtemp()
    expect(["analyze", "twisted_cubic", "--range", "1e60:1e61", "-n", "10", "-o", d], 1,
           stderr_has="exceed single precision")
    return clitest.report("analyze_tube_exceeds_single_precision")


if __name__ == "__main__":
    sys.exit(main())
