"""ParaView check of the rotation-curve and surface files (pvbatch).

usage: pvbatch check_rotation.py DIR [--curve BASE]... [--surface BASE]...

Each BASE of a rotation curve has BASE_columns.vtp, _ball.vtp, _sphere.vtp,
_lift.vtp and _frame.vtp; each surface BASE_surface.vtp. Every file is
opened with ParaView's own XML reader and its arrays checked against the
identities they must satisfy. Exits 1 with one FAIL line per broken check.
"""
import argparse
import math
import os
import sys

import numpy as np
import paraview.simple as ps
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

# Entries of R[q] and unit vectors carry a few eps of rounding: 1e-12.
TOL = 1e-12
failures = []


def check(ok, where, what):
    if not ok:
        failures.append(f"FAIL {where}: {what}")
        print(failures[-1], flush=True)
    return ok


def read(path):
    r = ps.XMLPolyDataReader(FileName=[path])
    r.UpdatePipeline()
    return servermanager.Fetch(r)


def arr(pd, name, where):
    a = pd.GetPointData().GetArray(name)
    check(a is not None, where, f"no point array {name!r}")
    return vtk_to_numpy(a) if a is not None else None


def rq(q):
    a, b, c, d = q
    return np.array([[a*a+b*b-c*c-d*d, 2*b*c-2*a*d, 2*a*c+2*b*d],
                     [2*b*c+2*a*d, a*a-b*b+c*c-d*d, 2*c*d-2*a*b],
                     [2*b*d-2*a*c, 2*a*b+2*c*d, a*a-b*b-c*c+d*d]])


def check_curve(d, base):
    w = base + "_columns.vtp"
    pd = read(os.path.join(d, w))
    pts = vtk_to_numpy(pd.GetPoints().GetData())
    col = arr(pd, "column", w)
    check(np.all(np.abs(np.linalg.norm(pts, axis=1) - 1) <= TOL), w, "a column is off the unit sphere")
    if col is not None:
        check(set(np.unique(col)) == {1, 2, 3}, w, "column values are not 1, 2, 3")
    check(pd.GetNumberOfLines() >= 3, w, "fewer than three polylines")
    w = base + "_ball.vtp"
    pd = read(os.path.join(d, w))
    x = vtk_to_numpy(pd.GetPoints().GetData())
    check(np.all(np.linalg.norm(x, axis=1) <= math.pi * (1 + 1e-15)), w, "a rotation vector leaves B3(pi)")
    check(pd.GetNumberOfLines() >= 1 and arr(pd, "t", w) is not None, w, "no pieces or no t")
    w = base + "_sphere.vtp"
    pd = read(os.path.join(d, w))
    s = vtk_to_numpy(pd.GetPoints().GetData())
    check(np.all(np.abs(np.linalg.norm(s, axis=1) - math.pi) <= 1e-12), w, "not the sphere of radius pi")
    check(pd.GetNumberOfPolys() > 0, w, "no polygons")
    w = base + "_lift.vtp"
    pd = read(os.path.join(d, w))
    q = arr(pd, "quaternion", w)
    y = vtk_to_numpy(pd.GetPoints().GetData())
    check(np.all(np.isfinite(y)), w, "a projected point is not finite")
    if q is not None:
        check(np.all(np.abs(np.linalg.norm(q, axis=1) - 1) <= TOL), w, "a quaternion is not unit")
        check(np.all(np.sum(q[1:] * q[:-1], axis=1) >= 0), w, "the lift is not sign-continuous")
    w = base + "_frame.vtp"
    pd = read(os.path.join(d, w))
    q = arr(pd, "quaternion", w)
    e = [arr(pd, n, w) for n in ("e1", "e2", "e3")]
    if q is not None and all(v is not None for v in e):
        worst = max(np.abs(rq(q[i]) - np.column_stack([e[0][i], e[1][i], e[2][i]])).max()
                    for i in range(len(q)))
        check(worst <= TOL, w, f"R[q] differs from [e1 e2 e3] by {worst:.3g}")


def check_surface(d, base):
    w = base + "_surface.vtp"
    pd = read(os.path.join(d, w))
    n = arr(pd, "Normals", w)
    sing = arr(pd, "singular", w)
    check(pd.GetNumberOfPolys() > 0, w, "no quads")
    for name in ("u", "v"):
        arr(pd, name, w)
    if n is not None and sing is not None:
        ok = sing == 0
        check(np.all(np.abs(np.linalg.norm(n[ok], axis=1) - 1) <= 1e-12), w, "a normal is not unit")
        check(np.all(n[~ok] == 0), w, "a singular point has a normal")


ap = argparse.ArgumentParser()
ap.add_argument("dir")
ap.add_argument("--curve", action="append", default=[])
ap.add_argument("--surface", action="append", default=[])
args = ap.parse_args()
for b in args.curve:
    check_curve(args.dir, b)
for b in args.surface:
    check_surface(args.dir, b)
print(f"{len(args.curve)} rotation curve(s), {len(args.surface)} surface(s): "
      f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
