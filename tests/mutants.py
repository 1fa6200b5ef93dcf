#!/usr/bin/python3
"""mutants.py -- the list of deliberate bugs the verify and valgrind tests
must catch, and the script that applies them one at a time to a scratch
copy of the tree (never to the tree itself), rebuilds, runs the tests that
should catch each one, and reverts it.

usage: tests/mutants.py [--rev REV] [--only NAME] [--scratch DIR]

  (default)   a copy of this working tree (uncommitted changes included)
  --rev REV   a copy of commit REV instead (`git archive`), e.g. the commit
              before a fix, to show that the old tests let the mutant pass
  --only NAME run one mutant
  --scratch   where the copy and its build go (default
              /tmp/frenetkit-mutants-$USER/<tree>)

For each mutant: the ctest tests that failed, and the `frenetkit verify`
claims that failed (--trials 200). The unmutated copy must pass the same
tests first. Exit status (working tree only): the number of mutants that no
test caught. Slow (a rebuild and a verify run per mutant): not in ctest.
"""
import getpass
import json
import os
import shutil
import subprocess
import sys

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VERIFY_TESTS = "^cli[.]verify_"

# (name, file, exact text, replacement, ctest regex, what it breaks)
MUTANTS = [
    ("bars_x1e6", "src/core/diff.c",
     "                              fk_vec3_scale(sigma, NOISE_K * d->noise_gain[m - 1] / hm));\n  }\n",
     "                              fk_vec3_scale(sigma, NOISE_K * d->noise_gain[m - 1] / hm));\n  }\n"
     "  for (int m = 0; m <= 3; m++) jet->err[m] = fk_vec3_scale(jet->err[m], 1e6);\n",
     VERIFY_TESTS, "every error bar of every jet 10^6 times too large (values unchanged)"),
    ("wrong_values_hidden_by_bars", "src/core/diff.c",
     "                              fk_vec3_scale(sigma, NOISE_K * d->noise_gain[m - 1] / hm));\n  }\n",
     "                              fk_vec3_scale(sigma, NOISE_K * d->noise_gain[m - 1] / hm));\n  }\n"
     "  for (int m = 0; m <= 3; m++) jet->err[m] = fk_vec3_scale(jet->err[m], 1e6);\n"
     "  jet->d[1].x += 1e-7 * fk_vec3_norm(jet->d[1]);\n",
     VERIFY_TESTS, "alpha' off by 1e-7 of its size, the bars 10^6 times larger to cover it"),
    ("seed_ignored", "src/cli/verify/common.c",
     "  g->state = ctx->seed ^ h;", "  g->state = h;",
     VERIFY_TESTS, "fk_vrng_init ignores the seed"),
    ("frame_det_minus_1", "src/core/frenet.c",
     "  f.N = fk_vec3_cross(f.B, f.T);", "  f.N = fk_vec3_cross(f.T, f.B);",
     VERIFY_TESTS, "N = T x B: every frame has det -1"),
    ("torsion_sign", "src/core/frenet.c",
     "  f.torsion = det / cn / cn;", "  f.torsion = -det / cn / cn;",
     VERIFY_TESTS, "the torsion's sign flipped"),
    ("curvature_off_bars_cover", "src/core/frenet.c",
     "  if (!(f.curvature > f.curvature_error)) { /* kappa = 0 within its error */",
     "  f.curvature *= 1.0 + 1e-6;\n  f.curvature_error *= 1e6;\n"
     "  if (!(f.curvature > f.curvature_error)) { /* kappa = 0 within its error */",
     VERIFY_TESTS, "curvature 1e-6 too large, its bar 10^6 times larger to cover it"),
    ("lift_verdict_inverted", "src/core/checks.c",
     "  return fk_quat_dot(q_first, q_last) > 0.0;", "  return fk_quat_dot(q_first, q_last) < 0.0;",
     VERIFY_TESTS, "every closed/not-closed verdict of a lift inverted"),
    ("limit_loop_class_inverted", "src/core/checks.c",
     "  *closed = fk_lift_closed(q_inf, q);", "  *closed = !fk_lift_closed(q_inf, q);",
     VERIFY_TESTS, "the twisted cubic's closed loop (Ex 10) reports the wrong class"),
    ("limit_distance_1e-6", "src/core/checks.c",
     "      r.dN = fk_vec3_dist(fr.N, N_inf);", "      r.dN = 1.000001 * fk_vec3_dist(fr.N, N_inf);",
     VERIFY_TESTS, "|N - N_inf| of (23.45) 1e-6 too large"),
    ("leak_on_refusal", "src/cli/analysis.c",
     "  else if (st == FK_EDEGENERATE)\n",
     "  else if (st == FK_EDEGENERATE && (fk_mutant_leak = malloc(64), fk_mutant_leak = NULL, 1))\n",
     "^cli[.]valgrind_line$", "a definite leak on the refused `analyze line`"),
]
# the leak mutant needs its pointer and malloc declared
PRELUDE = {"leak_on_refusal": ("#include \"analysis.h\"\n",
                               "#include \"analysis.h\"\n#include <stdlib.h>\n"
                               "static void *volatile fk_mutant_leak;\n")}


def sh(cmd, cwd, quiet=True):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if not quiet:
        print(p.stdout[-3000:], p.stderr[-3000:])
    return p


def copy_tree(rev, dest):
    if os.path.exists(dest):
        shutil.rmtree(dest)
    os.makedirs(dest)
    if rev:
        arch = subprocess.run(["git", "-C", SRC, "archive", rev], capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", dest], input=arch.stdout, check=True)
    else:
        skip = {".git", "build", "build-asan"}
        for name in os.listdir(SRC):
            if name in skip:
                continue
            s, d = os.path.join(SRC, name), os.path.join(dest, name)
            (shutil.copytree if os.path.isdir(s) else shutil.copy2)(s, d)


def build(tree):
    b = os.path.join(tree, "build")
    p = sh(["cmake", "--build", b, "-j2", "--target", "frenetkit_cli"], tree)
    return p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]


def failing_claims(tree):
    exe = os.path.join(tree, "build", "frenetkit")
    p = subprocess.run([exe, "verify", "--json", "--trials", "200"], capture_output=True, text=True)
    try:
        return [r["id"] for r in json.loads(p.stdout) if not r["pass"]]
    except ValueError:
        return [f"(no JSON: exit {p.returncode})"]


def ctest_failures(tree, regex):
    p = sh(["ctest", "-R", regex, "-j2"], os.path.join(tree, "build"))
    names = []
    for line in p.stdout.splitlines():
        if "Test #" in line and "Passed" not in line:
            names.append(line.split(":", 1)[1].split()[0])
    ran = sum(1 for line in p.stdout.splitlines() if "Test #" in line)
    return ran, names


def main(argv):
    rev = argv[argv.index("--rev") + 1] if "--rev" in argv else None
    only = argv[argv.index("--only") + 1] if "--only" in argv else None
    base = os.path.join("/tmp", "frenetkit-mutants-" + getpass.getuser())
    tree = argv[argv.index("--scratch") + 1] if "--scratch" in argv else \
        os.path.join(base, rev or "worktree")
    copy_tree(rev, tree)
    p = sh(["cmake", "-S", tree, "-B", os.path.join(tree, "build"),
            "-DCMAKE_BUILD_TYPE=RelWithDebInfo"], tree)
    ok, log = build(tree) if p.returncode == 0 else (False, p.stderr)
    if not ok:
        print("the unmutated copy does not build:\n" + log)
        return 99
    missed = 0
    print(f"tree: {rev or 'working tree'} ({tree})")
    chosen = [m for m in MUTANTS if not only or m[0] == only]
    for regex in sorted({m[4] for m in chosen}):  # the unmutated copy passes
        ran0, fail0 = ctest_failures(tree, regex)
        if fail0 or not ran0:
            print(f"baseline broken for {regex}: {ran0} tests ran, failing {fail0}")
            return 99
    for name, path, old, new, regex, what in chosen:
        f = os.path.join(tree, path)
        text = open(f).read()
        if old not in text:
            print(f"{name:28s} NOT APPLICABLE: {path} lacks the text to mutate")
            continue
        mutated = text.replace(old, new, 1)
        if name in PRELUDE:
            mutated = mutated.replace(*PRELUDE[name], 1)
        open(f, "w").write(mutated)
        try:
            ok, log = build(tree)
            if not ok:
                print(f"{name:28s} does not build:\n{log}")
                continue
            ran, failed = ctest_failures(tree, regex)
            claims = failing_claims(tree) if regex == VERIFY_TESTS else []
        finally:
            open(f, "w").write(text)
        caught = bool(failed)
        missed += not caught
        print(f"{name:28s} {'CAUGHT' if caught else 'NOT CAUGHT'}: {what}")
        print(f"{'':28s} failing tests ({len(failed)}/{ran}): {', '.join(failed) or '-'}")
        if regex == VERIFY_TESTS:
            print(f"{'':28s} failing claims: {', '.join(claims) or '-'}")
    build(tree)  # leave the copy unmutated
    return 0 if rev else missed


if __name__ == "__main__":
    sys.exit(main(sys.argv))
