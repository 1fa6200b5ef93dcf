#!/usr/bin/python3
"""`frenetkit verify --json`: a list with unique ids, every object with
its keys, the verdict the comparison the row states (the value against
the tolerance, and the library's bar, where there is one, honest and
informative), every claim passing, the bars reported for the claims
graded against the library's frames, and every required claim present.

usage: test_cmd_verify_json.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, verify_json  # noqa: E402
import clitest  # noqa: E402

KEYS = ("id", "claim", "value", "tolerance", "relation", "pass",
        "justification", "note", "bar", "bar_limit", "bar_ratio", "bar_pass",
        "seed", "trials", "draws", "digest")
# Claims the brief requires (the ones not needing euler.h or rotation_curve.h).
REQUIRED = ("Lemma 23.2", "(23.9)", "Lemma 23.3", "Thm 23.4(i)", "Thm 23.4(ii)",
            "Lemma 23.5", "Cor 23.6", "Lemma 23.8(i)", "Lemma 23.8(ii)",
            "Lemma 23.8(iii)", "Thm 23.9", "Thm 23.9 (n=100)", "Lemma 23.10",
            "Thm 23.11", "(23.31)", "Prop 23.12", "Cor 23.13", "Cor 23.14",
            "Prop 23.15", "(23.45)", "Ex 10", "(23.46)", "Ex 9", "Ex 1(a)",
            "Ex 1(b)", "Ex 2", "Ex 3", "Ex 4", "Ex 5", "Ex 6", "Ex 7 (group)",
            "Ex 7 (bijection)", "Ex 11 (helix)", "Ex 11 (twisted cubic)",
            "Ex 11 (Viviani)", "Ex 12 (q, -q)", "Ex 12 (injective)",
            "Lemma 23.19", "Lemma 23.19 (2:1)")
# ... and the ones that came with euler.h and rotation_curve.h.
REQUIRED += ("Def 23.16(i)", "Def 23.16(ii)", "(23.38)", "(23.39)",
             "Fig 23.6 (ends)", "Fig 23.6 (continuity)", "Fig 23.6 (class)",
             "Fig 23.6 (one turn)", "(23.40)", "Thm 23.17(i)", "Thm 23.17(ii)",
             "Lemma 23.18", "Sec 23.6 gimbal lock", "Ex 8 (if)", "Ex 8 (only if)")


def main():
    rc, rows = verify_json([])
    if rc != 0:
        fail(f"--json: exit {rc}")
    ids = [r.get("id") for r in rows]
    if len(set(ids)) != len(ids):
        fail("--json: duplicate ids")
    for r in rows:
        missing = [k for k in KEYS if k not in r]
        if missing:
            fail(f"--json: {r.get('id')} lacks {missing}")
            continue
        if not isinstance(r["pass"], bool) or r["relation"] not in ("<=", ">="):
            fail(f"--json: {r['id']}: bad pass/relation")
        if not r["justification"]:
            fail(f"--json: {r['id']}: empty justification")
        v, t = r["value"], r["tolerance"]
        if not isinstance(v, (int, float)) or not isinstance(t, (int, float)):
            fail(f"--json: {r['id']}: value/tolerance not numbers")
            continue
        # the runner's verdict is the comparison it states: the value against
        # the tolerance, and the bar (if any) honest and informative
        bar_keys = ("bar", "bar_limit", "bar_ratio", "bar_pass")
        if len({r[k] is None for k in bar_keys}) != 1:
            fail(f"--json: {r['id']}: {bar_keys} must all be set or all null")
            continue
        want = v <= t if r["relation"] == "<=" else v >= t
        if r["bar_pass"] is not None:
            bar_ok = r["bar_ratio"] <= 1 and r["bar"] <= r["bar_limit"]
            if r["bar_pass"] != bar_ok:
                fail(f"--json: {r['id']}: bar_pass {r['bar_pass']} but ratio "
                     f"{r['bar_ratio']} <= 1 and {r['bar']} <= {r['bar_limit']} is {bar_ok}")
            want = want and bar_ok
            if r["relation"] != "<=":
                fail(f"--json: {r['id']}: a bar on a '>=' claim")
        if r["pass"] != want:
            fail(f"--json: {r['id']}: pass {r['pass']} but {v} {r['relation']} {t} "
                 f"(bar {r['bar_pass']}) is {want}")
        if not r["pass"]:
            fail(f"--json: {r['id']} fails: {v} {r['relation']} {t}, bar {r['bar_pass']}")
        if len({r[k] is None for k in ("seed", "trials", "draws", "digest")}) != 1:
            fail(f"--json: {r['id']}: seed, trials, draws, digest must all be set or all null")
    # The claims graded against the library's frames report its bars.
    for need in ("Sec 23.7 helix", "(23.45)", "(23.46)", "Ex 9 (N, B)", "Ex 11 (helix)",
                 "Ex 11 (twisted cubic)", "Ex 11 (Viviani)"):
        row = [r for r in rows if r.get("id") == need]
        if row and row[0].get("bar") is None:
            fail(f"--json: {need}: the library's bar is not reported")
    for need in REQUIRED:
        if need not in ids:
            fail(f"--json: claim {need!r} missing")
    return clitest.report("verify_json")


if __name__ == "__main__":
    sys.exit(main())
