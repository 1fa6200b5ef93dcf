#!/bin/sh
# run_mutants.sh -- apply each deliberate bug below, one at a time, to a
# copy of the committed tree (git archive HEAD: the working tree is never
# touched), rebuild, and run the unit test that must catch it.
#
#   tests/unit/run_mutants.sh [jobs]        (from anywhere in the repository)
#
# Prints CAUGHT (the test failed), MISSED (it passed: a hole in the suite)
# or STALE (the line to mutate is no longer in the file exactly once: update
# the list). Exits with the number of MISSED and STALE mutants. Not a ctest
# test: each mutant rebuilds the library (~1 min on 2 cores).
#
# Each mutant: the file, the exact line as it is, the line with the bug, the
# test (tests/unit/<test>.c) that catches it. The list records which test
# was written or tightened for which hole.
set -u
jobs=${1:-2}
root=$(git rev-parse --show-toplevel) || exit 1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fk-mutants.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
mkdir -p "$tmp/src" && git -C "$root" archive HEAD | tar -x -C "$tmp/src" || exit 1
cmake -S "$tmp/src" -B "$tmp/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFK_WITH_VTK=OFF \
  >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }

bad=0
# mutate FILE OLD NEW TEST WHAT
mutate() {
  file=$tmp/src/$1
  cp "$file" "$tmp/orig"
  if ! python3 - "$file" "$2" "$3" <<'EOF'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
if text.count(old) != 1:
    sys.exit(1)
open(path, "w").write(text.replace(old, new))
EOF
  then
    echo "STALE   $4: $5 ($1)"
    bad=$((bad + 1))
    return
  fi
  if ! cmake --build "$tmp/build" -j"$jobs" --target "$4" >"$tmp/build.log" 2>&1; then
    echo "CAUGHT  $4 (does not build): $5"
  elif "$tmp/build/tests/$4" >"$tmp/run.log" 2>&1; then
    echo "MISSED  $4: $5 ($1)"
    bad=$((bad + 1))
  else
    echo "CAUGHT  $4: $5"
  fi
  cp "$tmp/orig" "$file"
}

mutate src/core/frames.c \
  '  join_lifts(out, chunks, T);' \
  '  (void)join_lifts;' \
  test_frames_threads 'the chunks'"'"' lifts not joined'
mutate src/core/diff.c \
  '    tmp.noise_gain[m - 1] = sqrt(s2) + 2.0 * sqrt(d2);' \
  '    tmp.noise_gain[m - 1] = sqrt(s2) + 0.0 * sqrt(d2);' \
  test_diff_noise 'noise gain without 2 ||w_p - w_q||'
mutate src/core/diff.c \
  '    tmp.noise_gain[m - 1] = sqrt(s2) + 2.0 * sqrt(d2);' \
  '    tmp.noise_gain[m - 1] = sqrt(s2) + 1.0 * sqrt(d2);' \
  test_diff_noise 'noise gain with ||w_p - w_q|| once'
mutate src/core/diff.c \
  '    out->trunc[m + 1] = (fk_vec3){2 * scale * fabs(p[0] - q[0]),' \
  '    out->trunc[m + 1] = (fk_vec3){1 * scale * fabs(p[0] - q[0]),' \
  test_diff_noise 'truncation estimate |D_p - D_q| (x only)'
mutate src/core/fornberg.c \
  '    c1 = c2;' \
  '    c1 = i < 9 ? c2 : c2 * (1 + 1e-9);' \
  test_fornberg 'recurrence off by 1e-9 from the 11th node on'
mutate src/core/fornberg.c \
  '      double avg = 0.5 * (w[half_width + j] + sgn * w[half_width - j]);' \
  '      double avg = 0.5 * (w[half_width + j] + sgn * w[half_width - j]) * (half_width >= 5 ? 1 + 32 * 2.220446049250313e-16 : 1);' \
  test_fornberg 'r >= 5 weights 32 ulps large'
mutate curves/rot_half_circle.c \
  '      FK_PI);' \
  '      FK_PI - 24 * 2.220446049250313e-16);' \
  test_rotation_curve 'half circle radius 24 eps short of pi'
mutate src/core/mat3_exp.c \
  '#define FK_EXP_TAYLOR_DEGREE 16' \
  '#define FK_EXP_TAYLOR_DEGREE 12' \
  test_mat3_exp 'Taylor degree 12'
mutate src/core/surface.c \
  '  double h = fk_diff_auto_step(d, f, ctx, t);' \
  '  double h = 2 * fk_diff_auto_step(d, f, ctx, t);' \
  test_surface 'tangents at twice the step'
mutate src/core/surface.c \
  '      fk_vec3 xv = fk_quat_rotate(q, db[j]);' \
  '      fk_vec3 xv = fk_quat_rotate(fk_quat_add(q, fk_quat_make(0, 0, 0, 1e-11)), db[j]);' \
  test_surface 'x_v turned by 2e-11'
mutate src/core/rmf.c \
  '      fk_vec3_unit(v1, &u1);' \
  '      fk_vec3_unit(fk_vec3_add(t, tn), &u1);' \
  test_rmf 'first reflection in the tangents'"'"' bisector, not the chord'
mutate src/core/rmf.c \
  '    if (!fk_vec3_unit(T[i + 1], &tn)) tn = t;' \
  '    if (!fk_vec3_unit(T[i + 1], &tn) && !fk_vec3_unit(fk_vec3_sub(point[i + 1], point[i]), &tn)) tn = t;' \
  test_rmf 'a missing tangent taken from the chord'
mutate src/core/rmf.c \
  '  return ang <= -FK_PI ? FK_PI : ang;' \
  '  return (ang <= -FK_PI ? FK_PI : ang) * (1 + 1e-12);' \
  test_rmf 'holonomy scaled by 1 + 1e-12'
exit "$bad"
