#!/usr/bin/python3
"""`frenetkit verify --only ID` runs one claim (JSON and table), refuses an
unknown id or a missing value with a usage error, and reproduces the
full run's value for the same seed.

usage: test_cmd_verify_only.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail, run, verify_json  # noqa: E402
import clitest  # noqa: E402


def main():
    rc, rows = verify_json(["--only", "Thm 23.9 (n=100)"])
    if rc != 0 or len(rows) != 1 or rows[0]["id"] != "Thm 23.9 (n=100)":
        fail(f"--only 'Thm 23.9 (n=100)': exit {rc}, rows {[r.get('id') for r in rows]}")
    rc, out, err = run("verify", "--only", "Cor 23.6")
    body = [l for l in out.splitlines() if l.startswith("Cor 23.6")]
    if rc != 0 or len(body) != 1 or "1 claims: 1 pass" not in out:
        fail(f"--only 'Cor 23.6' table: exit {rc}, out {out!r}")
    expect(["verify", "--only", "Thm 99.9"], 2, stderr_has="'Thm 99.9'", strict=True)
    expect(["verify", "--only"], 2, stderr_has="--only", strict=True)
    # --only reproduces the full run's value for the same seed
    _, full = verify_json(["--seed", "7", "--trials", "50"])
    _, one = verify_json(["--seed", "7", "--trials", "50", "--only", "Lemma 23.2"])
    fv = [r["value"] for r in full if r["id"] == "Lemma 23.2"]
    if not one or fv != [one[0]["value"]]:
        fail("--only Lemma 23.2 does not reproduce the full run's value")
    return clitest.report("verify_only")


if __name__ == "__main__":
    sys.exit(main())
