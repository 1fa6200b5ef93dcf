#!/usr/bin/python3
"""CLI tests of `frenetkit euler` and `frenetkit quat`: each case pins the
exit status, stdout/stderr, and checks values against closed forms
computed here in Python (rotation matrices and Hamilton products written
out independently of the C code).

usage: test_euler_quat.py FRENETKIT GROUP   (GROUP: a case_* function)
"""
import json
import math
import random
import subprocess
import sys

FK = sys.argv[1]
failures = 0
SEED = 2317  # random cases: fixed, printed seed


def fail(msg):
    global failures
    failures += 1
    print("FAIL:", msg, file=sys.stderr)


def run(*args):
    p = subprocess.run([FK, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def expect(args, status, stderr_has=None, stdout_has=None):
    rc, out, err = run(*args)
    what = "frenetkit " + " ".join(args)
    if rc != status:
        fail(f"{what}: exit {rc}, want {status} (stderr: {err.strip()})")
    if stderr_has is not None:
        if stderr_has not in err:
            fail(f"{what}: stderr {err!r} lacks {stderr_has!r}")
        if err.count("\n") != 1 or not err.startswith("frenetkit " + args[0] + ": "):
            fail(f"{what}: stderr should be one line 'frenetkit {args[0]}: ...', got {err!r}")
        if out:
            fail(f"{what}: an error printed to stdout: {out!r}")
    elif status == 0 and err:
        fail(f"{what}: success with stderr {err!r}")
    if stdout_has is not None and stdout_has not in out:
        fail(f"{what}: stdout lacks {stdout_has!r}")
    return out


def expect_json(args):
    out = expect([*args, "--json"], 0)
    try:
        return json.loads(out)
    except ValueError as e:
        fail(f"frenetkit {' '.join(args)} --json: not JSON ({e}): {out!r}")
        return None


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fail(f"{what} = {got!r}, want {want!r} within {tol:g}")


def near_list(what, got, want, tol):
    if got is None or len(got) != len(want):
        fail(f"{what} = {got!r}, want {want!r}")
        return
    for k, (g, w) in enumerate(zip(got, want)):
        near(f"{what}[{k}]", g, w, tol)


# ---- independent closed forms --------------------------------------------

def rot(axis, t):
    """The counterclockwise rotation by t about e_axis (0, 1, 2 = x, y, z)."""
    c, s = math.cos(t), math.sin(t)
    if axis == 0:
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == 1:
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def mmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def euler_matrix(seq, ang, fixed=False):
    """moving: R = R_f(a) R_m(b) R_c(g); fixed: R_c(g) R_m(b) R_f(a)."""
    ax = ["xyz".index(ch) for ch in seq]
    M = [rot(ax[k], ang[k]) for k in range(3)]
    if fixed:
        M.reverse()
    return mmul(mmul(M[0], M[1]), M[2])


def flat(M):
    return [x for row in M for x in row]


def qmul(p, q):
    a1, b1, c1, d1 = p
    a2, b2, c2, d2 = q
    return [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
            a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
            a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
            a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2]


def qaxis(axis, t):
    q = [math.cos(t / 2), 0.0, 0.0, 0.0]
    q[1 + axis] = math.sin(t / 2)
    return q


def fmt(xs):
    return ",".join(repr(float(x)) for x in xs)


SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
        "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]


# ---- euler ---------------------------------------------------------------

def case_euler_usage():
    expect(["euler", "--help"], 0, stdout_has="usage: frenetkit euler --seq SEQ")
    expect(["quat", "--help"], 0, stdout_has="usage: frenetkit quat")
    out = expect(["euler", "--seq", "zyx", "--deg", "180,-20,-30"], 0)
    for needle in ("zyx about moving axes: R = Rz(180) Ry(-20) Rx(-30)", "matrix",
                   "quaternion", "axis", "angle"):
        if needle not in out:
            fail(f"euler text output lacks {needle!r}: {out!r}")
    out = expect(["euler", "--seq", "zyx", "--fixed", "--deg", "180,-20,-30"], 0)
    if "zyx about fixed axes: R = Rx(-30) Ry(-20) Rz(180)" not in out:
        fail(f"fixed text output: {out!r}")
    out = expect(["euler", "--seq", "ZYX", "--matrix", "1,0,0,0,1,0,0,0,1"], 0)
    if "gimbal lock no" not in out or "angles      0, 0, 0 deg" not in out:
        fail(f"identity decomposed: {out!r}")


def case_euler_aircraft():
    deg = [180, -20, -30]
    ang = [math.radians(x) for x in deg]
    # F3 = R_z(psi) R_y(theta) R_x(phi) (moving axes), closed form with
    # c, s = cos, sin 20 and C, S = cos, sin 30 (see test_euler.c)
    c, s, C, S = math.cos(ang[1]), -math.sin(ang[1]), math.cos(ang[2]), 0.5
    W = [[-c, -s * S, s * C], [0, -C, -S], [s, -c * S, c * C]]
    r = expect_json(["euler", "--seq", "zyx", "--deg", "180,-20,-30"])
    if r is None:
        return
    if len(r["matrix"]) != 3:
        fail("matrix must have 3 rows")
    near_list("aircraft matrix", flat(r["matrix"]), flat(W), 2e-15)
    near_list("aircraft matrix (product)", flat(r["matrix"]),
              flat(euler_matrix("zyx", ang)), 2e-15)
    # the nose (first column) west and up 20 degrees; the roll keeps it
    near_list("nose", [row[0] for row in r["matrix"]],
              [-math.cos(math.radians(20)), 0, math.sin(math.radians(20))], 2e-15)
    q = qmul(qmul(qaxis(2, ang[0]), qaxis(1, ang[1])), qaxis(0, ang[2]))
    if q[0] < 0:
        q = [-x for x in q]
    near_list("aircraft quaternion", r["quaternion"], q, 2e-15)
    v = math.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    near("aircraft angle_deg", r["angle_deg"], math.degrees(2 * math.atan2(v, q[0])), 1e-12)
    near_list("aircraft axis", r["axis"], [x / v for x in q[1:]], 2e-15)
    near_list("angles_deg", r["angles_deg"], deg, 0)
    if r["sequence"] != "zyx" or r["axes"] != "moving":
        fail(f"sequence/axes {r['sequence']}/{r['axes']}")
    # --rad gives the same
    r2 = expect_json(["euler", "--seq", "zyx", "--rad", fmt(ang)])
    if r2:
        near_list("--rad matrix", flat(r2["matrix"]), flat(r["matrix"]), 1e-15)
    # fixed axes: the chapter's displayed composition R_x(phi) R_y(theta) R_z(psi)
    r3 = expect_json(["euler", "--seq", "zyx", "--fixed", "--deg", "180,-20,-30"])
    if r3:
        P = mmul(mmul(rot(0, ang[2]), rot(1, ang[1])), rot(2, ang[0]))
        near_list("fixed matrix", flat(r3["matrix"]), flat(P), 2e-15)
        if r3["axes"] != "fixed":
            fail("fixed: axes")
    # the identity: no axis
    r4 = expect_json(["euler", "--seq", "xyz", "--deg", "0,0,0"])
    if r4 and (r4["axis"] is not None or r4["angle_deg"] != 0):
        fail(f"identity: axis {r4['axis']}, angle {r4['angle_deg']}")


def case_euler_decompose():
    deg = [180, -20, -30]
    ang = [math.radians(x) for x in deg]
    F3 = euler_matrix("zyx", ang)
    r = expect_json(["euler", "--seq", "zyx", "--matrix", fmt(flat(F3))])
    if r:
        near_list("aircraft angles from matrix", r["angles_deg"], deg, 1e-12)
        if r["gimbal_lock"] is not False:
            fail("aircraft: gimbal_lock should be false")
        near("reconstruction_error", r["reconstruction_error"], 0, 1e-15)
    q = qmul(qmul(qaxis(2, ang[0]), qaxis(1, ang[1])), qaxis(0, ang[2]))
    r = expect_json(["euler", "--seq", "zyx", "--quat", fmt([3 * x for x in q])])
    if r:
        near_list("aircraft angles from quaternion", r["angles_deg"], deg, 1e-12)
    rng = random.Random(SEED)
    print(f"random seed {SEED}")
    for seq in SEQS:
        proper = seq[0] == seq[2]
        for fixed in (False, True):
            for _ in range(2):
                a = [rng.uniform(-math.pi, math.pi),
                     rng.uniform(0.05, math.pi - 0.05) if proper
                     else rng.uniform(-1.5, 1.5),
                     rng.uniform(-math.pi, math.pi)]
                R = euler_matrix(seq, a, fixed)
                args = ["euler", "--seq", seq, "--matrix", fmt(flat(R))]
                if fixed:
                    args.insert(3, "--fixed")
                r = expect_json(args)
                if not r:
                    continue
                what = f"{seq} {'fixed' if fixed else 'moving'} {a}"
                near_list(what, r["angles_rad"], a, 1e-12)
                near_list(what + " rebuilt", flat(euler_matrix(seq, r["angles_rad"], fixed)),
                          flat(R), 1e-14)
                if r["gimbal_lock"]:
                    fail(what + ": lock reported")


def case_euler_gimbal_lock():
    # R_z(10) R_y(90) R_x(20): R_y(90) e1 = -e3, so R_y(90) R_x(20) =
    # R_z(-20) R_y(90) and R = R_z(-10) R_y(90): canonical (-10, 90, 0).
    R = euler_matrix("zyx", [math.radians(10), math.pi / 2, math.radians(20)])
    for args in (["--matrix", fmt(flat(R))], ["--deg-roundtrip"]):
        if args[0] == "--deg-roundtrip":
            fwd = expect_json(["euler", "--seq", "zyx", "--deg", "10,90,20"])
            if not fwd:
                continue
            args = ["--quat", fmt(fwd["quaternion"])]
        r = expect_json(["euler", "--seq", "zyx", *args])
        if not r:
            continue
        if r["gimbal_lock"] is not True:
            fail(f"zyx (10, 90, 20) {args[0]}: lock not reported")
        near_list(f"zyx lock {args[0]}", r["angles_deg"], [-10, 90, 0], 1e-12)
        if r["angles_deg"][2] != 0:
            fail("at lock the third angle must be exactly 0")
        near("lock reconstruction", r["reconstruction_error"], 0, 2e-15)
    # proper: R_z(30) R_x(0) R_z(40) = R_z(70)
    r = expect_json(["euler", "--seq", "zxz", "--matrix",
                     fmt(flat(euler_matrix("zxz", [math.radians(30), 0, math.radians(40)])))])
    if r:
        if r["gimbal_lock"] is not True:
            fail("zxz beta = 0: lock not reported")
        near_list("zxz lock", r["angles_deg"], [70, 0, 0], 1e-12)
    out = expect(["euler", "--seq", "zyx", "--matrix", fmt(flat(R))], 0)
    if "gimbal lock yes" not in out:
        fail(f"text output at lock: {out!r}")


def case_euler_bad_input():
    bad = [
        (["euler", "--seq", "zzx", "--deg", "1,2,3"], 2, "--seq 'zzx' is not one of"),
        (["euler", "--seq", "abc", "--deg", "1,2,3"], 2, "--seq 'abc' is not one of"),
        (["euler", "--seq", "zyxz", "--deg", "1,2,3"], 2, "--seq 'zyxz' is not one of"),
        (["euler", "--deg", "1,2,3"], 2, "no --seq given"),
        (["euler", "--seq", "zyx"], 2, "no input"),
        (["euler", "--seq"], 2, "option --seq needs a value"),
        (["euler", "--seq", "zyx", "--deg", "1,2,3", "--rad", "1,2,3"], 2,
         "only one of --deg, --rad, --matrix, --quat"),
        (["euler", "--seq", "zyx", "--deg", "1,2"], 2, "--deg '1,2' has 2 numbers, want 3"),
        (["euler", "--seq", "zyx", "--deg", "1,2,3,4"], 2, "--deg '1,2,3,4' has 4 numbers, want 3"),
        (["euler", "--seq", "zyx", "--deg", "1,x,3"], 2, "number 2, 'x' is not a number"),
        (["euler", "--seq", "zyx", "--deg", "1,nan,3"], 2, "'nan' is not a finite number"),
        (["euler", "--seq", "zyx", "--deg", "1,,3"], 2, "'' is not a number"),
        (["euler", "--seq", "zyx", "--quat", "1,2,3"], 2, "has 3 numbers, want 4"),
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0"], 2, "has 8 numbers, want 9"),
        (["euler", "--seq", "zyx", "--bogus"], 2, "unknown option '--bogus'"),
        # well-formed but not a rotation: exit 1, saying how far it is
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0,-1"], 1,
         "--matrix is not a rotation: its distance from SO(3)"),
        (["euler", "--seq", "zyx", "--matrix", "1,0,0,0,1,0,0,0,-1"], 1, "is 2, above"),
        (["euler", "--seq", "zyx", "--matrix", "2,0,0,0,2,0,0,0,2"], 1, "is 7, above the tolerance 1e-09"),
        (["euler", "--seq", "zyx", "--matrix", "1,1e-6,0,0,1,0,0,0,1"], 1, "is 1e-06, above"),
        (["euler", "--seq", "zyx", "--quat", "0,0,0,0"], 1,
         "--quat '0,0,0,0' has norm 0: it represents no rotation"),
    ]
    for args, status, msg in bad:
        expect(args, status, stderr_has=msg)
    # a rotation typed with 10 significant digits is accepted
    R = euler_matrix("zyx", [0.3, -0.7, 1.1])
    typed = ",".join(f"{x:.10g}" for x in flat(R))
    r = expect_json(["euler", "--seq", "zyx", "--matrix", typed])
    if r:
        near_list("10-digit matrix", r["angles_rad"], [0.3, -0.7, 1.1], 1e-9)
        if not 0 < r["so3_residual"] <= 1e-9:
            fail(f"so3_residual {r['so3_residual']}")


# ---- quat ----------------------------------------------------------------

def quat_json(*args):
    r = expect_json(["quat", *args])
    return r


def case_quat_ops():
    cases = [
        (["mul", "0,1,0,0", "0,0,1,0"], [0, 0, 0, 1]),      # i j = k
        (["mul", "0,0,1,0", "0,1,0,0"], [0, 0, 0, -1]),     # j i = -k
        (["mul", "0,1,0,0", "0,0,1,0", "0,0,0,1"], [-1, 0, 0, 0]),  # i j k = -1
        (["mul", "1,1,1,1", "3,0,-4,0"], [7, 7, -1, -1]),   # Section 23.2
        (["conj", "2,3,-4,5"], [2, -3, 4, -5]),
        (["inverse", "1,2,2,4"], [1 / 25, -2 / 25, -2 / 25, -4 / 25]),
        (["unit", "1,2,2,4"], [0.2, 0.4, 0.4, 0.8]),
        (["from-axis-angle", "0,0,2", "180"], [math.cos(math.pi / 2), 0, 0, 1]),
    ]
    for args, want in cases:
        r = quat_json(*args)
        if r:
            near_list(" ".join(args), r["quaternion"], want, 1e-16)
            if r["op"] != args[0]:
                fail(f"op {r['op']}")
    rng = random.Random(SEED)
    print(f"random seed {SEED}")
    for _ in range(5):
        p = [rng.uniform(-2, 2) for _ in range(4)]
        q = [rng.uniform(-2, 2) for _ in range(4)]
        r = quat_json("mul", fmt(p), fmt(q))
        if r:
            near_list("random product", r["quaternion"], qmul(p, q), 1e-14)
    r = quat_json("norm", "1,2,2,4")
    if r and r["norm"] != 5:
        fail(f"norm {r['norm']}")
    h = math.sqrt(0.5)
    r = quat_json("rotate", f"{h!r},0,0,{h!r}", "1,0,0")   # 90 degrees about z
    if r:
        near_list("rotate", r["vector"], [0, 1, 0], 1e-15)
    r = quat_json("rotate", "2,0,0,2", "1,0,0")          # non-unit q: same rotation
    if r:
        near_list("rotate non-unit", r["vector"], [0, 1, 0], 1e-15)
    r = quat_json("matrix", "0,1,0,0")                    # i: rotation by pi about x
    if r:
        near_list("matrix of i", flat(r["matrix"]), [1, 0, 0, 0, -1, 0, 0, 0, -1], 0)
    r = quat_json("axis-angle", "1,1,1,1")                # 120 degrees about (1,1,1)
    if r:
        near_list("axis of 1+i+j+k", r["axis"], [1 / math.sqrt(3)] * 3, 1e-15)
        near("angle of 1+i+j+k", r["angle_deg"], 120, 1e-12)
    r = quat_json("axis-angle", "3,0,0,0")
    if r and (r["axis"] is not None or r["angle_deg"] != 0):
        fail(f"identity axis-angle: {r}")
    expect(["quat", "mul", "0,1,0,0", "0,0,1,0"], 0, stdout_has="quaternion 0, 0, 0, 1")
    expect(["quat", "mul", "0,0,1,0", "0,1,0,0"], 0, stdout_has="(= 0 + 0 i + 0 j - 1 k)")
    expect(["quat", "norm", "1,2,2,4"], 0, stdout_has="norm 5")
    expect(["quat", "axis-angle", "1,1,1,1"], 0, stdout_has="angle 120 deg")
    expect(["quat", "matrix", "0,1,0,0"], 0, stdout_has="matrix")


def case_quat_bad_input():
    bad = [
        (["quat"], 2, "no operation given"),
        (["quat", "--json"], 2, "no operation given"),
        (["quat", "frobnicate", "1,0,0,0"], 2, "unknown operation 'frobnicate'"),
        (["quat", "mul", "1,0,0,0"], 2, "mul takes at least 2 arguments, got 1"),
        (["quat", "conj"], 2, "conj takes 1 argument, got 0"),
        (["quat", "rotate", "1,0,0,0"], 2, "rotate takes 2 arguments, got 1"),
        (["quat", "conj", "1,0,0"], 2, "conj '1,0,0' has 3 numbers, want 4"),
        (["quat", "conj", "1,0,0,abc"], 2, "number 4, 'abc' is not a number"),
        (["quat", "rotate", "1,0,0,0", "1,0"], 2, "rotate: vector '1,0' has 2 numbers, want 3"),
        (["quat", "--bogus", "conj", "1,0,0,0"], 2, "unknown option '--bogus'"),
        (["quat", "inverse", "0,0,0,0"], 1, "inverse: quaternion '0,0,0,0' has norm 0"),
        (["quat", "matrix", "0,0,0,0"], 1, "has norm 0"),
        (["quat", "rotate", "0,0,0,0", "1,2,3"], 1, "has norm 0"),
        (["quat", "axis-angle", "0,0,0,0"], 1, "represents no rotation"),
        (["quat", "unit", "0,-0,0,0"], 1, "has norm 0"),
        (["quat", "from-axis-angle", "0,0,0", "90"], 1, "axis '0,0,0' is zero"),
        (["quat", "from-axis-angle", "0,0,1", "ninety"], 2, "'ninety' is not a number"),
    ]
    for args, status, msg in bad:
        expect(args, status, stderr_has=msg)
    # norm and conj of 0 are fine
    r = quat_json("norm", "0,0,0,0")
    if r and r["norm"] != 0:
        fail("norm of 0")


if __name__ == "__main__":
    globals()["case_" + sys.argv[2]]()
    print(f"{sys.argv[2]}: {failures} failure(s)")
    sys.exit(1 if failures else 0)
