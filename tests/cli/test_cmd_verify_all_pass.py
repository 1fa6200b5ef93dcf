#!/usr/bin/python3
"""`frenetkit verify`: every claim of chapter 23 passes (exit 0), the
default seed and the trial count are printed, nothing on stderr.

usage: test_cmd_verify_all_pass.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    rc, out, err = run("verify")
    if rc != 0:
        failed = [l for l in out.splitlines() if l.rstrip().endswith("FAIL")]
        fail(f"verify: exit {rc}; failing rows: {failed} {err.strip()}")
    if "seed 23" not in out:
        fail("verify: the default seed is not printed")
    if "trials" not in out:
        fail("verify: the trial count is not printed")
    if err:
        fail(f"verify: stderr not empty: {err!r}")
    return clitest.report("verify_all_pass")


if __name__ == "__main__":
    sys.exit(main())
