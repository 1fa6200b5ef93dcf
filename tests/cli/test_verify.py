#!/usr/bin/python3
"""Tests of `frenetkit verify`: every claim of chapter 23 passes (exit
status), --json parses and every object has its keys, the verdict is the
comparison the row states (value against tolerance, and the library's bar,
where there is one, honest and informative), --only runs one claim and
refuses an unknown id with a usage error, the seed is printed, a new seed
changes every randomised claim's inputs (the digest of its draws) and the
same seed repeats them exactly, and the option errors follow the CLI's
conventions (one line on stderr naming the bad input, exit 2).

usage: test_verify.py FRENETKIT GROUP   (GROUP: see the functions named case_*)
"""
import json
import subprocess
import sys

FK = sys.argv[1]
failures = 0
KEYS = ("id", "claim", "value", "tolerance", "relation", "pass",
        "justification", "note", "bar", "bar_limit", "bar_ratio", "bar_pass",
        "seed", "trials", "draws", "digest")
# Randomised claims whose value is a continuous function of the random inputs
# (a max of finite-difference or root-finding residuals, never a count or a
# max error quantised to a few ulps): a new seed must change the value itself.
CONTINUOUS = ("Sec 23.6 gimbal lock", "Lemma 23.18")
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


def fail(msg):
    global failures
    failures += 1
    print("FAIL:", msg, file=sys.stderr)


def run(*args):
    p = subprocess.run([FK, "verify", *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def usage_error(args, needle):
    rc, out, err = run(*args)
    what = "frenetkit verify " + " ".join(args)
    if rc != 2:
        fail(f"{what}: exit {rc}, want 2")
    if needle not in err or err.count("\n") != 1 or not err.startswith("frenetkit verify: "):
        fail(f"{what}: stderr {err!r} should be one line 'frenetkit verify: ...' naming {needle!r}")
    if out:
        fail(f"{what}: printed to stdout: {out[:200]!r}")


def load_json(args):
    rc, out, err = run("--json", *args)
    try:
        rows = json.loads(out)
    except ValueError as e:
        fail(f"--json {' '.join(args)}: not JSON ({e}): {out[:200]!r}")
        return rc, []
    if not isinstance(rows, list):
        fail("--json: top level is not a list")
        return rc, []
    return rc, rows


def case_all_pass():
    rc, out, err = run()
    if rc != 0:
        failed = [l for l in out.splitlines() if l.rstrip().endswith("FAIL")]
        fail(f"verify: exit {rc}; failing rows: {failed} {err.strip()}")
    if "seed 23" not in out:
        fail("verify: the default seed is not printed")
    if "trials" not in out:
        fail("verify: the trial count is not printed")
    if err:
        fail(f"verify: stderr not empty: {err!r}")


def case_json():
    rc, rows = load_json([])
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


def case_only():
    rc, rows = load_json(["--only", "Thm 23.9 (n=100)"])
    if rc != 0 or len(rows) != 1 or rows[0]["id"] != "Thm 23.9 (n=100)":
        fail(f"--only 'Thm 23.9 (n=100)': exit {rc}, rows {[r.get('id') for r in rows]}")
    rc, out, err = run("--only", "Cor 23.6")
    body = [l for l in out.splitlines() if l.startswith("Cor 23.6")]
    if rc != 0 or len(body) != 1 or "1 claims: 1 pass" not in out:
        fail(f"--only 'Cor 23.6' table: exit {rc}, out {out!r}")
    usage_error(["--only", "Thm 99.9"], "'Thm 99.9'")
    usage_error(["--only"], "--only")
    # --only reproduces the full run's value for the same seed
    _, full = load_json(["--seed", "7", "--trials", "50"])
    _, one = load_json(["--seed", "7", "--trials", "50", "--only", "Lemma 23.2"])
    fv = [r["value"] for r in full if r["id"] == "Lemma 23.2"]
    if not one or fv != [one[0]["value"]]:
        fail("--only Lemma 23.2 does not reproduce the full run's value")


def by_id(rows):
    return {r["id"]: r for r in rows}


def case_seed():
    rc, out, err = run("--seed", "12345", "--trials", "20")
    if rc != 0 or "seed 12345" not in out or "20 trials" not in out:
        fail(f"--seed 12345 --trials 20: exit {rc}, header {out.splitlines()[:1]}")
    _, a = load_json(["--seed", "1", "--trials", "20"])
    _, b = load_json(["--seed", "2", "--trials", "20"])
    _, c = load_json(["--seed", "1", "--trials", "20"])
    a, b, c = by_id(a), by_id(b), by_id(c)
    randomised = [i for i, r in a.items() if r["seed"] is not None]
    if not a or len(a) != len(b) or len(a) != len(c) or len(randomised) < 40:
        fail(f"--json: {len(a)}/{len(b)}/{len(c)} rows, {len(randomised)} randomised")
        return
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
    _, det = load_json(["--only", "Thm 23.9"])
    if det and (det[0]["seed"] is not None or det[0]["draws"] is not None):
        fail("a deterministic claim reports a seed or draws")
    # --only draws the same inputs as the full run
    _, one = load_json(["--seed", "1", "--trials", "20", "--only", "Lemma 23.18"])
    if not one or one[0]["digest"] != a["Lemma 23.18"]["digest"]:
        fail("--only 'Lemma 23.18' does not draw the full run's inputs")


def case_usage():
    rc, out, err = run("--help")
    if rc != 0 or not out.startswith("usage: frenetkit verify") or err:
        fail("verify --help: want usage on stdout, exit 0")
    usage_error(["--bogus"], "unknown option '--bogus'")
    usage_error(["--trials", "0"], "--trials '0'")
    usage_error(["--trials", "abc"], "'abc' is not a whole number")
    usage_error(["--seed", "-1"], "--seed '-1'")
    rc, out, err = run("--list")
    if rc != 0 or "Thm 23.4(i)" not in out or "(23.45)" not in out:
        fail("verify --list: want the ids, exit 0")


if __name__ == "__main__":
    group = sys.argv[2]
    globals()["case_" + group]()
    sys.exit(1 if failures else 0)
