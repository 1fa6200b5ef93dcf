#!/usr/bin/python3
"""The command line's usage: --help on stdout with exit 0 for the program
and each command, the usage on stderr with exit 2 when no command is
given, and one line naming an unknown command or option, exit 2.

usage: test_cmd_usage.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    expect(["--help"], 0, stdout_has="usage: frenetkit COMMAND")
    rc, out, err = run()
    if rc != 2 or "usage" not in err or out:
        fail("no arguments: want usage on stderr and exit 2")
    expect(["frobnicate"], 2, stderr_has="unknown command 'frobnicate'")
    for cmd in ("list", "analyze", "rotation-curve", "surface", "euler", "quat", "verify",
                "track", "geodesic", "rhumb", "aircraft"):
        expect([cmd, "--help"], 0, stdout_has="usage: frenetkit " + cmd)
    expect(["list", "--bogus"], 2, stderr_has="unknown option '--bogus'")
    return clitest.report("usage")


if __name__ == "__main__":
    sys.exit(main())
