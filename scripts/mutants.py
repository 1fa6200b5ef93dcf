#!/usr/bin/python3
"""mutants.py -- small deliberate bugs in the core numerics, the claims and
the CLI, applied one at a time to a scratch copy of the tree (never to the
tree itself); for each, the copy is rebuilt and the tests that `make test`
runs (ctest) are run, and the mutant is CAUGHT when at least one fails.

usage: scripts/mutants.py [--list] [--only NAME[,NAME...]] [--jobs N]
                          [--rev REV | --worktree] [--scratch DIR]
                          [--fallback REGEX | --full] [--no-baseline]

  --list        print the mutants (name, file, what it breaks, its tests)
  --only NAMES  run these mutants only (comma-separated)
  --jobs N      build and ctest parallelism (default 2: the cores are shared)
  --rev REV     copy commit REV (`git archive`; default HEAD)
  --worktree    copy the working tree instead (tracked and untracked files
                that git does not ignore: uncommitted changes included)
  --scratch DIR where the copy and its build go (default
                /tmp/frenetkit-mutants-USER/<rev>); kept between runs, so a
                second run rebuilds only what changed
  --fallback RE the wider ctest regex run when a mutant's own tests all pass,
                before it is declared MISSED (default FALLBACK below)
  --full        the fallback is the whole suite (every test `make test` runs
                in the plain build: ~6 min per missed mutant)
  --no-baseline skip the check that the unmutated copy passes

Each mutant names the ctest regex of the tests expected to catch it (to
keep the time bounded: the full suite takes ~6 min on 2 cores, and each
mutant rebuilds). Only the targets those tests need are rebuilt. The
unmutated copy must pass the same tests first (a test failing there would
make every mutant look caught). For each mutant the script prints:

  CAUGHT   at least one test failed (their names follow; `(fallback)` if
           only the wider fallback caught it)
  MISSED   every test passed, the fallback's too: a hole in the suite
  STALE    the text to mutate does not occur exactly once in the file: the
           code changed, update the list
  NOBUILD  the mutated copy does not compile (with -Werror): fix the mutant

Exit status: the number of MISSED, STALE and NOBUILD mutants (0: every
mutant caught). docs/mutants.md records the last full run. Not a ctest
test: a run of the whole list takes ~30 min.
"""
import filecmp
import getpass
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ctest regexes
UNIT_CORE = "^unit[.]test_(diff|diff_noise|step|frames|frames_threads|frames_samples|frenet_bars|checks)$"
PROPERTY = "^unit[.]test_frames_property$"
VERIFY = "^cli[.]verify_"
CLI_CURVES = "^cli[.](analyze_|regression|threads)"
# what runs when a mutant's own tests all pass: every unit test, the claims,
# the CLI's analyses (every test that computes frames of a curve)
FALLBACK = "^(unit[.]|cli[.](verify_|analyze_|regression|threads|surface|rotation_curve|ride|track|geodesic|aircraft))"


def either(*res):
    return "|".join(f"({r})" for r in res)


# the core's fast unit tests; test_frames_property (random curves, ~75 s)
# is in the fallback
CORE = UNIT_CORE

# Mutant(name, file, exact text, replacement, ctest regex, what it breaks).
# The text must occur exactly once in the file.
MUTANTS = [
    # ---- the core numerics: differences, bars, the check, the step -----
    ("check_half_step_off", "src/core/diff.c",
     "    if (!(fabs(gap.x) <= tol.x && fabs(gap.y) <= tol.y && fabs(gap.z) <= tol.z))",
     "    if (0 && !(fabs(gap.x) <= tol.x && fabs(gap.y) <= tol.y && fabs(gap.z) <= tol.z))",
     CORE, "the half-step check never fails: |D(h) - D(h/2)| is not compared with the bars"),
    ("check_noise_ratio_off", "src/core/diff.c",
     "#define NOISE_RATIO 2.0", "#define NOISE_RATIO 1e300",
     CORE, "the noise-ratio test removed: a probe that sees the curve passes as noise"),
    ("check_half_trunc_off", "src/core/diff.c",
     "    if (!(fk_vec3_norm(jet->half_trunc[m]) <=",
     "    if (0 && !(fk_vec3_norm(jet->half_trunc[m]) <=",
     CORE, "the HALF_TRUNC test removed: a truncation bar that does not fall with h passes"),
    ("check_all_off", "src/core/diff.c",
     "      jet->verified = 0;\n  }\n}\n",
     "      jet->verified = 0;\n  }\n  jet->verified = 1;\n}\n",
     CORE, "fk_diff_bound never clears `verified` (all three tests of the check off)"),
    ("trunc_factor_2_dropped", "src/core/diff.c",
     "    out->trunc[m + 1] = (fk_vec3){2 * scale * fabs(p[0] - q[0]), 2 * scale * fabs(p[1] - q[1]),\n"
     "                                  2 * scale * fabs(p[2] - q[2])};",
     "    out->trunc[m + 1] = (fk_vec3){1 * scale * fabs(p[0] - q[0]), 1 * scale * fabs(p[1] - q[1]),\n"
     "                                  1 * scale * fabs(p[2] - q[2])};",
     CORE, "truncation estimate |D_p - D_q| instead of 2 |D_p - D_q| (central stencil, all components)"),
    ("noise_k_2", "src/core/diff.c",
     "#define NOISE_K 6.0", "#define NOISE_K 2.0",
     CORE, "rounding bar 2 sigma instead of 6 sigma of the measured noise"),
    ("node_error_no_d3", "src/core/diff.c",
     "        a[m][k][c] -= s0[2 * m + k] * D1 + s1[2 * m + k] * h * D2 + s2[2 * m + k] * h * h * 0.5 * D3;\n"
     "    nu[c] -= s0[6] * D1 + s1[6] * h * D2 + s2[6] * h * h * 0.5 * D3;",
     "        a[m][k][c] -= s0[2 * m + k] * D1 + s1[2 * m + k] * h * D2 + s2[2 * m + k] * h * h * 0.0 * D3;\n"
     "    nu[c] -= s0[6] * D1 + s1[6] * h * D2 + s2[6] * h * h * 0.0 * D3;",
     CORE, "the node-rounding correction without its second-order (D3) term"),
    ("node_error_off", "src/core/diff.c",
     "  if (fine_error) remove_node_error(d, fine_error, h, a, nu);",
     "  if (0 && fine_error) remove_node_error(d, fine_error, h, a, nu);",
     CORE, "the rounding of the nodes t + j h not removed from the central differences"),
    ("arith_zero", "src/core/diff.c",
     "#define ARITH (8.0 * DBL_EPSILON)", "#define ARITH (0.0 * DBL_EPSILON)",
     CORE, "no bar for the arithmetic's own rounding (exact values: bars 0)"),
    ("one_sided_shift_ignored", "src/core/diff.c",
     "    ideal = ((smin > 0 ? smin : (smax < 0 ? smax : 0)) - R) * h;",
     "    ideal = (0 * (smin > 0 ? smin : (smax < 0 ? smax : 0)) - R) * h;",
     either(CORE, CLI_CURVES), "a one-sided stencil not shifted into [lo, hi]: left central, off the range"),
    ("off_grid_off", "src/core/step.c",
     "  return j.verified && agree(cand, &j);", "  return agree(cand, cand);",
     CORE, "a candidate step is not confirmed at h 2^(-1/4), off its grid (aliasing passes)"),
    ("off_grid_unverified_ok", "src/core/step.c",
     "  return j.verified && agree(cand, &j);", "  return agree(cand, &j);",
     CORE, "off the grid, a jet that fails the check confirms a candidate if it agrees"),
    ("no_frame_stops_early", "src/core/step.c",
     "#define FAR_BELOW_NO_FRAME 0x1p-40", "#define FAR_BELOW_NO_FRAME 0x1p-12",
     CORE, "a best step without a frame stops the search 2^12 below it, before the curve's scale"),
    ("search_no_skip", "src/core/step.c",
     "k - k_last <= 2 &&", "k - k_last <= 1 &&",
     CORE, "a verified pair must be adjacent steps (no skipping a step that fails)"),
    ("recover_skipped", "src/core/frames.c",
     "      if (!jet->verified && recover(c, jet) != FK_OK) return FK_ENONFINITE;",
     "      if (0 && !jet->verified && recover(c, jet) != FK_OK) return FK_ENONFINITE;",
     CORE, "a sweep jet that fails the check is kept (unverified, infinite bars), not re-searched"),
    ("per_sample_start_interp", "src/core/frames.c",
     "      const double start = PER_SAMPLE_START * fk_pilots_step_max(c->pilots, t);",
     "      const double start = fk_pilots_step(c->pilots, t);",
     either(CORE, CLI_CURVES), "per-sample searches start at the interpolated pilot step, not 4 x the larger"),
    ("pilots_no_refine", "src/core/pilots.c",
     "  for (int added = 1; added;) {", "  for (int added = 0; added;) {",
     either(CORE, CLI_CURVES), "the pilots are never refined where neighbouring steps differ by > 2"),
    ("torsion_bar_no_e1", "src/core/frenet.c",
     "  const double ddet = fk_vec3_dot(e1, vabs(fk_vec3_cross(d2, d3))) +\n                      ",
     "  const double ddet = 0 * fk_vec3_dot(e1, vabs(fk_vec3_cross(d2, d3))) +\n                      ",
     either(CORE, VERIFY), "the torsion's bar without the alpha' error term of d[a' a'' a''']"),
    ("torsion_bar_no_e2", "src/core/frenet.c",
     "                      fk_vec3_dot(e2, vabs(fk_vec3_cross(d3, d1))) + fk_vec3_dot(e3, vabs(c));",
     "                      0 * fk_vec3_dot(e2, vabs(fk_vec3_cross(d3, d1))) + fk_vec3_dot(e3, vabs(c));",
     either(CORE, VERIFY), "the torsion's bar without the alpha'' error term of d[a' a'' a''']"),
    ("curvature_bar_no_speed", "src/core/frenet.c",
     "  f.curvature_error = dcn / v / v / v + 3.0 * f.curvature * f.speed_error / v;",
     "  f.curvature_error = dcn / v / v / v + 0.0 * f.curvature * f.speed_error / v;",
     either(CORE, VERIFY), "the curvature's bar without the 3 kappa d|alpha'| / |alpha'| term"),
    ("chunks_not_joined", "src/core/frames.c",
     "  join_lifts(out, chunks, T);", "  (void)join_lifts;",
     "^unit[.]test_frames_threads$", "the chunks' lifts not joined (threads)"),
    # ---- the noise gains, the weights, the other modules (the unit audit) --
    ("noise_gain_no_diff_term", "src/core/diff.c",
     "    tmp.noise_gain[m - 1] = sqrt(s2) + 2.0 * sqrt(d2);",
     "    tmp.noise_gain[m - 1] = sqrt(s2) + 0.0 * sqrt(d2);",
     "^unit[.]test_diff_noise$", "noise gain without 2 ||w_p - w_q||"),
    ("noise_gain_diff_once", "src/core/diff.c",
     "    tmp.noise_gain[m - 1] = sqrt(s2) + 2.0 * sqrt(d2);",
     "    tmp.noise_gain[m - 1] = sqrt(s2) + 1.0 * sqrt(d2);",
     "^unit[.]test_diff_noise$", "noise gain with ||w_p - w_q|| once"),
    ("trunc_factor_2_x_only", "src/core/diff.c",
     "    out->trunc[m + 1] = (fk_vec3){2 * scale * fabs(p[0] - q[0]),",
     "    out->trunc[m + 1] = (fk_vec3){1 * scale * fabs(p[0] - q[0]),",
     "^unit[.]test_diff_noise$", "truncation estimate |D_p - D_q| (x only)"),
    ("fornberg_recurrence", "src/core/fornberg.c",
     "    c1 = c2;", "    c1 = i < 9 ? c2 : c2 * (1 + 1e-9);",
     "^unit[.]test_fornberg$", "recurrence off by 1e-9 from the 11th node on"),
    ("fornberg_weights_ulps", "src/core/fornberg.c",
     "      double avg = 0.5 * (w[half_width + j] + sgn * w[half_width - j]);",
     "      double avg = 0.5 * (w[half_width + j] + sgn * w[half_width - j])"
     " * (half_width >= 5 ? 1 + 32 * 2.220446049250313e-16 : 1);",
     "^unit[.]test_fornberg$", "r >= 5 weights 32 ulps large"),
    ("half_circle_short", "curves/rotation/rot_half_circle.c",
     "      FK_PI);", "      FK_PI - 24 * 2.220446049250313e-16);",
     "^unit[.]test_rotation_curve$", "half circle radius 24 eps short of pi"),
    ("exp_taylor_12", "src/chapter/mat3_exp.c",
     "#define FK_EXP_TAYLOR_DEGREE 16", "#define FK_EXP_TAYLOR_DEGREE 12",
     "^unit[.]test_mat3_exp$", "Taylor degree 12"),
    ("surface_twice_step", "src/core/surface.c",
     "  if (rc < 0) return -1;\n  if (rc > 0) jet.err[1] =",
     "  if (rc < 0) return -1;\n  if (rc == 0) fk_diff_at(d, f, ctx, t, 2 * jet.h, &jet);\n  if (rc > 0) jet.err[1] =",
     "^unit[.]test_surface$", "tangents at twice the step"),
    ("surface_xv_turned", "src/core/surface.c",
     "      fk_vec3 xv = fk_quat_rotate(q, db[j]);",
     "      fk_vec3 xv = fk_quat_rotate(fk_quat_add(q, fk_quat_make(0, 0, 0, 1e-11)), db[j]);",
     "^unit[.]test_surface$", "x_v turned by 2e-11"),
    ("rmf_bisector", "src/core/rmf.c",
     "      fk_vec3_unit(v1, &u1);", "      fk_vec3_unit(fk_vec3_add(t, tn), &u1);",
     "^unit[.]test_rmf$", "first reflection in the tangents' bisector, not the chord"),
    ("rmf_chord_tangent", "src/core/rmf.c",
     "    if (!fk_vec3_unit(T[i + 1], &tn)) tn = t;",
     "    if (!fk_vec3_unit(T[i + 1], &tn) && !fk_vec3_unit(fk_vec3_sub(point[i + 1], point[i]), &tn)) tn = t;",
     "^unit[.]test_rmf$", "a missing tangent taken from the chord"),
    ("rmf_holonomy_scaled", "src/core/rmf.c",
     "  return ang <= -FK_PI ? FK_PI : ang;", "  return (ang <= -FK_PI ? FK_PI : ang) * (1 + 1e-12);",
     "^unit[.]test_rmf$", "holonomy scaled by 1 + 1e-12"),
    # ---- the claims (`frenetkit verify`) and valgrind ---------------------
    ("bars_x1e6", "src/core/diff.c",
     "fabs(gap.z) <= tol.z))\n      jet->verified = 0;\n  }\n}\n",
     "fabs(gap.z) <= tol.z))\n      jet->verified = 0;\n  }\n"
     "  for (int m = 0; m <= 3; m++) jet->err[m] = fk_vec3_scale(jet->err[m], 1e6);\n}\n",
     VERIFY, "every error bar of every checked jet 10^6 times too large (values unchanged)"),
    ("wrong_values_hidden_by_bars", "src/core/diff.c",
     "fabs(gap.z) <= tol.z))\n      jet->verified = 0;\n  }\n}\n",
     "fabs(gap.z) <= tol.z))\n      jet->verified = 0;\n  }\n"
     "  for (int m = 0; m <= 3; m++) jet->err[m] = fk_vec3_scale(jet->err[m], 1e6);\n"
     "  jet->d[1].x += 1e-7 * fk_vec3_norm(jet->d[1]);\n}\n",
     VERIFY, "alpha' off by 1e-7 of its size, the bars 10^6 times larger to cover it"),
    ("seed_ignored", "src/chapter/claims/common.c",
     "  g->state = ctx->seed ^ h;", "  g->state = h;",
     VERIFY, "vrng_init ignores the seed"),
    ("frame_det_minus_1", "src/core/frenet.c",
     "  f.N = fk_vec3_cross(f.B, f.T);", "  f.N = fk_vec3_cross(f.T, f.B);",
     VERIFY, "N = T x B: every frame has det -1"),
    ("torsion_sign", "src/core/frenet.c",
     "  f.torsion = det / cn / cn;", "  f.torsion = -det / cn / cn;",
     VERIFY, "the torsion's sign flipped"),
    ("curvature_off_bars_cover", "src/core/frenet.c",
     "  if (!(f.curvature > f.curvature_error)) { /* kappa = 0 within its error */",
     "  f.curvature *= 1.0 + 1e-6;\n  f.curvature_error *= 1e6;\n"
     "  if (!(f.curvature > f.curvature_error)) { /* kappa = 0 within its error */",
     VERIFY, "curvature 1e-6 too large, its bar 10^6 times larger to cover it"),
    ("lift_verdict_inverted", "src/core/checks.c",
     "  return fk_quat_dot(q_first, q_last) > 0.0;", "  return fk_quat_dot(q_first, q_last) < 0.0;",
     VERIFY, "every closed/not-closed verdict of a lift inverted"),
    ("limit_loop_class_inverted", "src/core/checks.c",
     "? fk_lift_closed(q_inf, q) : -1;", "? !fk_lift_closed(q_inf, q) : -1;",
     VERIFY, "the twisted cubic's closed loop (Ex 10) reports the wrong class"),
    ("limit_distance_1e-6", "src/core/checks.c",
     "      r.dN = fk_vec3_dist(fr.N, N_inf);", "      r.dN = 1.000001 * fk_vec3_dist(fr.N, N_inf);",
     VERIFY, "|N - N_inf| of (23.45) 1e-6 too large"),
    ("leak_on_refusal", "src/cli/analysis.c",
     "  else if (st == FK_EDEGENERATE)\n",
     "  else if (st == FK_EDEGENERATE && (fk_mutant_leak = malloc(64), fk_mutant_leak = NULL, 1))\n",
     "^cli[.]valgrind_line$", "a definite leak on the refused `analyze line`"),
]
# extra exact replacements a mutant needs to compile (declarations)
PRELUDE = {"leak_on_refusal": ("#include \"analysis.h\"\n",
                               "#include \"analysis.h\"\n#include <stdlib.h>\n"
                               "static void *volatile fk_mutant_leak;\n")}


def run(cmd, cwd=None, **kw):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, **kw)


def tree_files(rev):
    """(path -> bytes-producing source) of the tree to copy, in a temp dir."""
    tmp = tempfile.mkdtemp(prefix="fk-mutants-src-")
    if rev:
        arch = subprocess.run(["git", "-C", ROOT, "archive", rev], capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", tmp], input=arch.stdout, check=True)
    else:
        names = run(["git", "-C", ROOT, "ls-files", "-z", "-c", "-o", "--exclude-standard"])
        for name in names.stdout.split("\0"):
            s = os.path.join(ROOT, name)
            if name and os.path.isfile(s):
                os.makedirs(os.path.dirname(os.path.join(tmp, name)), exist_ok=True)
                shutil.copy2(s, os.path.join(tmp, name))
    return tmp


def sync(src, dest):
    """Make dest a copy of src, rewriting only the files that differ (so the
    build in the scratch directory stays incremental)."""
    want = set()
    for dirpath, _, files in os.walk(src):
        for f in files:
            rel = os.path.relpath(os.path.join(dirpath, f), src)
            want.add(rel)
            d = os.path.join(dest, rel)
            if not os.path.exists(d) or not filecmp.cmp(os.path.join(src, rel), d, shallow=False):
                os.makedirs(os.path.dirname(d), exist_ok=True)
                shutil.copyfile(os.path.join(src, rel), d)
    for dirpath, _, files in os.walk(dest):
        for f in files:
            rel = os.path.relpath(os.path.join(dirpath, f), dest)
            if rel not in want:
                os.remove(os.path.join(dest, rel))


class Scratch:
    def __init__(self, path, jobs):
        self.src = os.path.join(path, "src")
        self.build = os.path.join(path, "build")
        self.jobs = jobs
        self._targets = None
        self._tests = None

    def configure(self):
        p = run(["cmake", "-S", self.src, "-B", self.build, "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
                 "-DFK_WERROR=ON"])
        return p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]

    def all_targets(self):
        if self._targets is None:
            p = run(["cmake", "--build", self.build, "--target", "help"])
            self._targets = {ln[4:].split()[0] for ln in p.stdout.splitlines()
                             if ln.startswith("... ")}
        return self._targets

    def tests(self, regex):
        """[(name, command)] of the ctest tests matching regex (Python's re,
        as ctest -R matches: CMake's regexes allow few parentheses)."""
        if self._tests is None:
            p = run(["ctest", "--show-only=json-v1"], cwd=self.build)
            info = json.loads(p.stdout)
            self._tests = [(t["name"], t.get("command") or []) for t in info["tests"]]
        return [t for t in self._tests if re.search(regex, t[0])]

    def exact(self, regex):
        """A ctest -R regex for exactly the tests that regex matches."""
        names = [re.escape(n).replace("\\.", "[.]") for n, _ in self.tests(regex)]
        return "^(" + "|".join(names) + ")$"

    def targets_for(self, regex):
        """The build targets the tests of regex run, or None: everything."""
        out = {"frenetkit"}
        known = self.all_targets()
        for _, cmd in self.tests(regex):
            if not cmd:  # ctest names no command before the program is built
                return None
            for arg in cmd:  # the build's files the test runs
                if not arg.startswith(self.build + os.sep):
                    continue
                exe = os.path.basename(arg)
                if exe == "frenetkit":
                    out.add("frenetkit_cli")
                elif exe in known:
                    out.add(exe)
                elif os.path.isfile(arg) and os.access(arg, os.X_OK):
                    return None  # a program of another target: build all
        return sorted(out)

    def make(self, targets):
        cmd = ["cmake", "--build", self.build, f"-j{self.jobs}"]
        if targets:
            cmd += ["--target"] + targets
        p = run(cmd)
        return p.returncode == 0, p.stdout[-2500:] + p.stderr[-2500:]

    def ctest(self, regex):
        """(number run, [failed test names])."""
        p = run(["ctest", "-R", self.exact(regex), f"-j{self.jobs}"], cwd=self.build)
        failed, ran = [], 0
        for line in p.stdout.splitlines():
            m = re.search(r"Test +#\d+: (\S+) \.+\**\s*(.*?)\s+[0-9.]+ sec", line)
            if m:
                ran += 1
                if not m.group(2).startswith("Passed"):
                    failed.append(m.group(1))
        return ran, failed


def check_and_run(sc, regex):
    targets = None if regex == "." else sc.targets_for(regex)
    ok, log = sc.make(targets)
    if not ok:
        return None, log
    return sc.ctest(regex), ""


def main(argv):
    def opt(name, default=None):
        return argv[argv.index(name) + 1] if name in argv else default
    if "--list" in argv:
        for name, path, _, _, regex, what in MUTANTS:
            print(f"{name:28s} {path:26s} {what}\n{'':28s} tests: {regex}")
        return 0
    jobs = int(opt("--jobs", "2"))
    rev = None if "--worktree" in argv else opt("--rev", "HEAD")
    only = opt("--only")
    chosen = MUTANTS
    if only:
        names = only.split(",")
        unknown = set(names) - {m[0] for m in MUTANTS}
        if unknown:
            print("unknown mutant(s): " + ", ".join(sorted(unknown)) + " (--list)")
            return 99
        chosen = [m for m in MUTANTS if m[0] in names]
    fallback = "." if "--full" in argv else opt("--fallback", FALLBACK)
    label = re.sub(r"[^A-Za-z0-9._-]", "_", rev or "worktree")
    base = os.path.join(tempfile.gettempdir(), "frenetkit-mutants-" + getpass.getuser())
    path = opt("--scratch", os.path.join(base, label))
    sc = Scratch(path, jobs)

    fresh = tree_files(rev)
    try:
        sync(fresh, sc.src)
    finally:
        shutil.rmtree(fresh)
    ok, log = sc.configure()
    if not ok:
        print("the unmutated copy does not configure:\n" + log)
        return 99
    print(f"tree: {rev or 'working tree'} ({path}), {len(chosen)} mutant(s), fallback {fallback!r}")
    if "--no-baseline" not in argv:
        regexes = sorted({m[4] for m in chosen})
        t0 = time.time()
        res, log = check_and_run(sc, either(*regexes))
        if res is None or res[1] or not res[0]:
            print("baseline broken: " + (log or f"{res[0]} tests ran, failing {res[1]}"))
            return 99
        print(f"baseline: {res[0]} tests pass ({time.time() - t0:.0f} s)")
    bad = 0
    for name, rel, old, new, regex, what in chosen:
        t0 = time.time()
        f = os.path.join(sc.src, rel)
        text = open(f).read()
        n = text.count(old)
        if n != 1:
            print(f"STALE    {name}: the text to mutate occurs {n} times in {rel}", flush=True)
            bad += 1
            continue
        mutated = text.replace(old, new)
        if name in PRELUDE:
            mutated = mutated.replace(*PRELUDE[name], 1)
        with open(f, "w") as fh:
            fh.write(mutated)
        stage = ""
        try:
            res, log = check_and_run(sc, regex)
            if res is not None and not res[1] and fallback:
                stage = " (fallback)"
                res, log = check_and_run(sc, fallback)
        finally:
            with open(f, "w") as fh:
                fh.write(text)
        dt = time.time() - t0
        if res is None:
            print(f"NOBUILD  {name}: {what} ({rel})\n{log}", flush=True)
            bad += 1
            continue
        ran, failed = res
        verdict = "CAUGHT" if failed else "MISSED"
        bad += not failed
        print(f"{verdict:8s} {name}: {what} ({rel}, {dt:.0f} s)\n"
              f"{'':9s}failed{stage} {len(failed)}/{ran}: {', '.join(failed) or '-'}", flush=True)
    sc.make(None if "--full" in argv else sc.targets_for(fallback))  # leave the copy unmutated
    return min(bad, 125)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
