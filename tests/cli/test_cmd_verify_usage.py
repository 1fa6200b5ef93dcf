#!/usr/bin/python3
"""`frenetkit verify --help` on stdout, --list the claim ids, and the
option errors (an unknown option, --trials and --seed out of range or
not numbers) as one line 'frenetkit verify: ...' on stderr, exit 2.

usage: test_cmd_verify_usage.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    rc, out, err = run("verify", "--help")
    if rc != 0 or not out.startswith("usage: frenetkit verify") or err:
        fail("verify --help: want usage on stdout, exit 0")
    expect(["verify", "--bogus"], 2, stderr_has="unknown option '--bogus'", strict=True)
    expect(["verify", "--trials", "0"], 2, stderr_has="--trials '0'", strict=True)
    expect(["verify", "--trials", "abc"], 2, stderr_has="'abc' is not a whole number", strict=True)
    expect(["verify", "--seed", "-1"], 2, stderr_has="--seed '-1'", strict=True)
    rc, out, err = run("verify", "--list")
    if rc != 0 or "Thm 23.4(i)" not in out or "(23.45)" not in out:
        fail("verify --list: want the ids, exit 0")
    return clitest.report("verify_usage")


if __name__ == "__main__":
    sys.exit(main())
