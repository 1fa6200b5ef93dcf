"""clitest.py -- what the CLI test scripts (test_cmd_*.py) share: the
program under test (argv[1]), failures counted and printed on stderr,
running the program and pinning its exit status and output, comparing
numbers, reading a .vtp with VTK, and the closed forms more than one
script checks against (curvature and torsion from derivatives; rotations
and Hamilton products written out independently of the C code).

A script's exit status is its number of failures: sys.exit(clitest.report(NAME)).
"""
import json
import math
import os
import subprocess
import sys
import tempfile

FK = sys.argv[1]
_failures = 0


def fail(msg):
    global _failures
    _failures += 1
    print("FAIL:", msg, file=sys.stderr)


def failures():
    return _failures


def report(name):
    """Print the count and return it (the exit status)."""
    print(f"{name}: {_failures} failure(s)")
    return _failures


def run(*args, env=None):
    """(exit status, stdout, stderr) of FRENETKIT ARGS..."""
    p = subprocess.run([FK, *args], capture_output=True, text=True, env=env)
    return p.returncode, p.stdout, p.stderr


def expect(args, status, stderr_has=None, stdout_has=None, strict=False):
    """Run FRENETKIT ARGS and pin its exit status. With stderr_has, an
    error: stderr is one line holding stderr_has, and stdout is empty. With
    stdout_has, stdout holds it. strict: the error line begins 'frenetkit
    ARGS[0]: ', and a success without stderr_has prints nothing on stderr.
    Returns stdout."""
    rc, out, err = run(*args)
    what = "frenetkit " + " ".join(args)
    if rc != status:
        fail(f"{what}: exit {rc}, want {status} (stderr: {err.strip()})")
    if stderr_has is not None:
        if stderr_has not in err:
            fail(f"{what}: stderr {err!r} lacks {stderr_has!r}")
        if strict:
            if err.count("\n") != 1 or not err.startswith("frenetkit " + args[0] + ": "):
                fail(f"{what}: stderr should be one line 'frenetkit {args[0]}: ...', got {err!r}")
        elif err.count("\n") != 1:
            fail(f"{what}: stderr should be one line, got {err!r}")
        if out:
            fail(f"{what}: an error printed to stdout: {out!r}")
    elif strict and status == 0 and err:
        fail(f"{what}: success with stderr {err!r}")
    if stdout_has is not None and stdout_has not in out:
        fail(f"{what}: stdout lacks {stdout_has!r}")
    return out


def expect_json(args):
    """FRENETKIT ARGS --json, strict (exit 0, nothing on stderr), parsed;
    None (after a failure) when it is not JSON."""
    out = expect([*args, "--json"], 0, strict=True)
    try:
        return json.loads(out)
    except ValueError as e:
        fail(f"frenetkit {' '.join(args)} --json: not JSON ({e}): {out!r}")
        return None


def verify_json(args):
    """(exit status, rows) of `frenetkit verify --json ARGS`; rows [] after
    a failure when the output is not a JSON list."""
    rc, out, err = run("verify", "--json", *args)
    try:
        rows = json.loads(out)
    except ValueError as e:
        fail(f"--json {' '.join(args)}: not JSON ({e}): {out[:200]!r}")
        return rc, []
    if not isinstance(rows, list):
        fail("--json: top level is not a list")
        return rc, []
    return rc, rows


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fail(f"{what} = {got!r}, want {want!r} within {tol:g}")


def near_list(what, got, want, tol):
    if got is None or len(got) != len(want):
        fail(f"{what} = {got!r}, want {want!r}")
        return
    for k, (g, w) in enumerate(zip(got, want)):
        near(f"{what}[{k}]", g, w, tol)


def read_vtp(path):
    """The points and the point arrays (name: numpy array) of a .vtp."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    arrays = {pd.GetPointData().GetArrayName(i): vtk_to_numpy(pd.GetPointData().GetArray(i))
              for i in range(pd.GetPointData().GetNumberOfArrays())}
    return vtk_to_numpy(pd.GetPoints().GetData()), arrays


def analyze(curve, *extra):
    """`analyze CURVE -o DIR EXTRA...` must succeed and write the set (the
    curve, its tube and the report, each named in the summary) without
    temporaries; returns (the report, parsed; the summary)."""
    d = tempfile.mkdtemp()
    out = expect(["analyze", curve, "-o", d, *extra], 0)
    for f in (curve + ".vtp", curve + "_tube.vtp", curve + ".json"):
        if not os.path.isfile(os.path.join(d, f)):
            fail(f"analyze {curve}: {f} missing")
        if f not in out:
            fail(f"analyze {curve}: the summary does not name {f}")
    leftovers = [f for f in os.listdir(d) if f.startswith(".")]
    if leftovers:
        fail(f"analyze {curve}: temporaries left: {leftovers}")
    with open(os.path.join(d, curve + ".json")) as f:
        return json.load(f), out


# ---- closed forms --------------------------------------------------------

def kappa_tau(d1, d2, d3):
    """kappa = |d1 x d2| / |d1|^3, tau = (d1 x d2) . d3 / |d1 x d2|^2."""
    c = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
         d1[0] * d2[1] - d1[1] * d2[0]]
    cc = sum(x * x for x in c)
    v = math.sqrt(sum(x * x for x in d1))
    return math.sqrt(cc) / v**3, sum(x * y for x, y in zip(c, d3)) / cc


def check_ranges(r, derivs, rel):
    """Curvature and torsion min/max of report r against the closed form
    at the same samples t_i = t0 + i (t1 - t0) / (n - 1)."""
    t0, t1 = r["range"]
    n = r["samples"]
    ks, ts = [], []
    for i in range(n):
        k, tau = kappa_tau(*derivs(t0 + (t1 - t0) * i / (n - 1)))
        ks.append(k)
        ts.append(tau)
    for key, vals in (("curvature", ks), ("torsion", ts)):
        scale = max(abs(v) for v in vals)
        near(key + ".min", r[key]["min"], min(vals), rel * scale)
        near(key + ".max", r[key]["max"], max(vals), rel * scale)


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
    """The Hamilton product p q of quaternions (a, b, c, d)."""
    a1, b1, c1, d1 = p
    a2, b2, c2, d2 = q
    return [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
            a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
            a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
            a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2]


def qaxis(axis, t):
    """The unit quaternion of the rotation by t about e_axis."""
    q = [math.cos(t / 2), 0.0, 0.0, 0.0]
    q[1 + axis] = math.sin(t / 2)
    return q


def fmt(xs):
    """Numbers as the command line takes them: comma-separated, exact (repr)."""
    return ",".join(repr(float(x)) for x in xs)
