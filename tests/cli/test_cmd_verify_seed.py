#!/usr/bin/python3
"""`frenetkit verify --seed`: the seed and trials are printed and carried
in the JSON; the same seed repeats every randomised claim's inputs and
results exactly, another seed draws other inputs (the digest of its
draws) and changes the continuous claims' values; a deterministic claim
draws nothing; --only draws the full run's inputs.

usage: test_cmd_verify_seed.py FRENETKIT   exit status: the number of failures
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run, verify_json  # noqa: E402
import clitest  # noqa: E402

# Randomised claims whose value is a continuous function of the random inputs
# (a max of finite-difference or root-finding residuals, never a count or a
# max error quantised to a few ulps): a new seed must change the value itself.
CONTINUOUS = ("Sec 23.6 gimbal lock", "Lemma 23.18")


def by_id(rows):
    return {r["id"]: r for r in rows}


def main():
    rc, out, err = run("verify", "--seed", "12345", "--trials", "20")
    if rc != 0 or "seed 12345" not in out or "20 trials" not in out:
        fail(f"--seed 12345 --trials 20: exit {rc}, header {out.splitlines()[:1]}")
    _, a = verify_json(["--seed", "1", "--trials", "20"])
    _, b = verify_json(["--seed", "2", "--trials", "20"])
    _, c = verify_json(["--seed", "1", "--trials", "20"])
    a, b, c = by_id(a), by_id(b), by_id(c)
    randomised = [i for i, r in a.items() if r["seed"] is not None]
    if not a or len(a) != len(b) or len(a) != len(c) or len(randomised) < 40:
        fail(f"--json: {len(a)}/{len(b)}/{len(c)} rows, {len(randomised)} randomised")
        return clitest.report("verify_seed")
    for i in randomised:
        ra, rb, rc_ = a[i], b[i], c[i]
        if ra["seed"] != 1 or rb["seed"] != 2 or ra["trials"] != 20:
            fail(f"{i}: --json does not carry seed and trials ({ra['seed']}, {ra['trials']})")
        # every trial draws at least one number from the claim's stream
        if not ra["draws"] >= 20:
            fail(f"{i}: {ra['draws']} draws for 20 trials")
        # the same seed repeats the inputs and everything measured on them
        for k in ("value", "note", "digest", "draws", "bar", "bar_ratio"):
            if ra[k] != rc_[k]:
                fail(f"{i}: seed 1 twice gave different {k}: {ra[k]!r} vs {rc_[k]!r}")
        # another seed draws other inputs (a 64-bit digest of them: equal
        # digests by chance have probability 2^-64)
        if ra["digest"] == rb["digest"]:
            fail(f"{i}: seeds 1 and 2 drew the same inputs (digest {ra['digest']})")
    for i in CONTINUOUS:
        if i not in a or a[i]["value"] == b[i]["value"]:
            fail(f"{i}: seeds 1 and 2 gave the same value {a.get(i, {}).get('value')!r}")
    # a deterministic claim draws nothing and reports no seed
    _, det = verify_json(["--only", "Thm 23.9"])
    if det and (det[0]["seed"] is not None or det[0]["draws"] is not None):
        fail("a deterministic claim reports a seed or draws")
    # --only draws the same inputs as the full run
    _, one = verify_json(["--seed", "1", "--trials", "20", "--only", "Lemma 23.18"])
    if not one or one[0]["digest"] != a["Lemma 23.18"]["digest"]:
        fail("--only 'Lemma 23.18' does not draw the full run's inputs")
    return clitest.report("verify_seed")


if __name__ == "__main__":
    sys.exit(main())
