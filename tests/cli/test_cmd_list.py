#!/usr/bin/python3
"""`frenetkit list`: the catalog names every curve with its parameters'
defaults, its range (2 pi and 4 pi printed to 17 digits) and whether it
is periodic.

usage: test_cmd_list.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail  # noqa: E402
import clitest  # noqa: E402


def main():
    out = expect(["list"], 0)
    for needle in ("helix", "twisted_cubic", "viviani", "line",
                   "-p a=1", "-p c=0.5", "range 0:6.2831853071795862",
                   "range -2:2", "range 0:12.566370614359172", "period"):
        if needle not in out:
            fail(f"list lacks {needle!r}")
    return clitest.report("list")


if __name__ == "__main__":
    sys.exit(main())
