"""Check frenetkit's .vtp outputs with ParaView itself.

usage (headless):
  xvfb-run -a -s '-screen 0 1024x768x24 -noreset' \\
      pvbatch check_outputs.py DIR NAME [NAME ...] [--png-dir PNGDIR] [--allow-extra-arrays]

For each NAME, opens DIR/NAME.vtp (the sampled curve) and DIR/NAME_tube.vtp
(its tube) with ParaView's own XML reader (paraview.simple.XMLPolyDataReader),
fetches the data (servermanager.Fetch) and checks:

  NAME.vtp
    * point arrays with exactly these names and component counts:
      t 1, T 3, N 3, B 3, curvature 1, torsion 1, curvature_error 1,
      torsion_error 1, speed 1, arclength 1, speed_rate 1, tangent_error 1, frame_error 1,
      quaternion 4 (a b c d, scalar
      first), rotation_vector 3, darboux 3, half_span 1, curvature_vector 3, degenerate 1, unverified 1 (unsigned
      char or int);
    * unverified is 0 everywhere: every curve these tests write is smooth, so
      a step must verify at every sample (diff.h), and the bars are finite;
      (--allow-extra-arrays accepts further arrays besides these);
    * every array has one tuple per point; no NaN/inf in points or arrays;
    * N is the active Normals;
    * at every sample with degenerate == 0, with F = [T N B] (columns):
      F orthonormal, det F = 1, R[q] (the chapter's (23.32)) = F,
      exp(rotation_vector) (Rodrigues) = F, |rotation_vector| <= pi;
      consecutive regular samples have quaternion dot >= 0;
    * arclength starts at 0 and never decreases; curvature >= 0; the two
      error estimates >= 0;
    * the cells are one polyline through all the points in order.
  NAME_tube.vtp
    * has points and triangle strips or polygons, active Normals (3
      components), the point arrays t, curvature, torsion, curvature_error,
      torsion_error, speed, arclength (1 component, one tuple per point);
      no NaN/inf.
    * rendered coloured by curvature with a scalar bar to PNGDIR/NAME_tube.png
      (600x400; PNGDIR defaults to DIR); the PNG, read back with vtkPNGReader,
      must not be blank: left of the scalar bar, > 1% of its pixels differ
      from the background and it has at least 8 distinct colours.

Prints one line per failed check and a summary; exits 0 if everything passed,
1 if any check failed, 2 on a usage error.
"""
import argparse
import math
import os
import sys

import numpy as np

# ---- tolerances (each with the reason for its value) -----------------------
# The frame is orthonormalised in double precision: each entry of F^T F - I
# and det F - 1 carries a few ulps (eps = 2.2e-16) of rounding, so 1e-12
# (~4500 eps) only fails on a real defect, never on rounding.
TOL_ORTHO = 1e-12
TOL_DET = 1e-12
# q comes from F by a Shepperd-type formula and is normalised; R[q] is a
# degree-2 polynomial in q, so its entries are off by a few eps: 1e-12 again.
TOL_QUAT = 1e-12
# The rotation vector is log(q); Rodrigues' formula re-evaluates sin, cos of
# its length: a few eps per entry, so 1e-12.
TOL_ROTVEC = 1e-12
# |rotation_vector| <= pi: the principal logarithm has angle in [0, pi]; at
# exactly pi the computed angle may round up by an ulp, hence pi (1 + 1e-15)
# (1e-15 ~ 4.5 eps).
ROTVEC_MAX = math.pi * (1 + 1e-15)
# The PNG is "not blank": counted left of the scalar bar (which is placed in
# the right quarter, so it cannot pass for a tube), more than 1% of the pixels
# differ from the background (a tube of radius 1/50 of the curve's diagonal
# covers 3-8% here; an empty render covers 0) and there are at least 8
# distinct colours (shading of a tube plus a colour ramp give hundreds; a
# flat or blank image gives 1 or 2).
MIN_FOREGROUND = 0.01
BAR_X = 0.75  # the scalar bar's left edge, as a fraction of the width
MIN_COLOURS = 8
# A channel value within 2/255 of the background counts as background
# (antialiasing and colour rounding move values by 1).
BG_SLACK = 2

CURVE_ARRAYS = [("t", 1), ("T", 3), ("N", 3), ("B", 3), ("curvature", 1), ("torsion", 1),
                ("curvature_error", 1), ("torsion_error", 1), ("speed", 1), ("arclength", 1),
                ("speed_rate", 1), ("tangent_error", 1), ("frame_error", 1),
                ("quaternion", 4), ("rotation_vector", 3), ("darboux", 3), ("half_span", 1),
                ("curvature_vector", 3), ("rmf_normal", 3),
                ("rmf_binormal", 3), ("twist", 1), ("inflection", 1), ("degenerate", 1),
                ("unverified", 1)]
TUBE_SCALARS = ["t", "curvature", "torsion", "curvature_error", "torsion_error", "speed",
                "arclength"]
BACKGROUND = (1.0, 1.0, 1.0)  # white; the scalar bar text is set to black


class Checker:
    def __init__(self):
        self.failures = 0

    def check(self, cond, where, what):
        if not cond:
            self.failures += 1
            print(f"FAIL {where}: {what}", flush=True)
        return bool(cond)


def load(path):
    """Read a .vtp with ParaView's XML reader and fetch it to this process."""
    from paraview import servermanager
    from paraview.simple import XMLPolyDataReader
    reader = XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    return reader, data


def point_arrays(pd):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    out = {}
    pdat = pd.GetPointData()
    for i in range(pdat.GetNumberOfArrays()):
        a = pdat.GetArray(i)
        if a is None:  # a non-numeric array; reported by the name check
            continue
        out[a.GetName()] = (a, vtk_to_numpy(a).reshape(a.GetNumberOfTuples(), -1))
    return out


def all_finite(ck, where, pd, arrays):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if pd.GetPoints() is not None:
        pts = vtk_to_numpy(pd.GetPoints().GetData())
        ck.check(np.all(np.isfinite(pts)), where, "points contain NaN or inf")
    for name, (_, v) in arrays.items():
        if np.issubdtype(v.dtype, np.floating):
            bad = np.flatnonzero(~np.all(np.isfinite(v), axis=1))
            ck.check(bad.size == 0, where,
                     f"array {name} has NaN/inf at {bad.size} points (first: point {bad[:1]})")


def rot_from_quat(q):
    """(23.32): the rotation matrix of q = (a, b, c, d), scalar first."""
    a, b, c, d = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    R = np.empty((q.shape[0], 3, 3))
    R[:, 0, 0] = a * a + b * b - c * c - d * d
    R[:, 0, 1] = 2 * b * c - 2 * a * d
    R[:, 0, 2] = 2 * a * c + 2 * b * d
    R[:, 1, 0] = 2 * b * c + 2 * a * d
    R[:, 1, 1] = a * a - b * b + c * c - d * d
    R[:, 1, 2] = 2 * c * d - 2 * a * b
    R[:, 2, 0] = 2 * b * d - 2 * a * c
    R[:, 2, 1] = 2 * a * b + 2 * c * d
    R[:, 2, 2] = a * a - b * b - c * c + d * d
    return R


def rodrigues(v):
    """exp of the rotation vector v (n x 3): I + A K + Bc K^2, with
    A = sin(th)/th and Bc = (1 - cos th)/th^2 = 2 sin^2(th/2)/th^2 (the
    half-angle form has no cancellation). Below th = 1e-4 the Taylor series
    to th^4 is used; its truncation error th^6/5040 < 1e-27 is negligible."""
    th = np.linalg.norm(v, axis=1)
    small = th < 1e-4
    ts = np.where(small, 1.0, th)
    A = np.where(small, 1 - th ** 2 / 6 + th ** 4 / 120, np.sin(ts) / ts)
    Bc = np.where(small, 0.5 - th ** 2 / 24 + th ** 4 / 720, 2 * np.sin(ts / 2) ** 2 / ts ** 2)
    K = np.zeros((v.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2] = -v[:, 2], v[:, 1]
    K[:, 1, 0], K[:, 1, 2] = v[:, 2], -v[:, 0]
    K[:, 2, 0], K[:, 2, 1] = -v[:, 1], v[:, 0]
    return np.eye(3)[None] + A[:, None, None] * K + Bc[:, None, None] * (K @ K)


def worst(where_mask_values):
    """(max value, index of it) of a 1-d array, for messages."""
    i = int(np.argmax(where_mask_values))
    return float(where_mask_values[i]), i


def check_curve(ck, path, allow_extra):
    from vtkmodules.vtkCommonCore import VTK_INT, VTK_UNSIGNED_CHAR
    from vtkmodules.util.numpy_support import vtk_to_numpy
    where = os.path.basename(path)
    if not ck.check(os.path.isfile(path), where, f"{path} does not exist"):
        return
    _, pd = load(path)
    n = pd.GetNumberOfPoints()
    if not ck.check(n > 0, where, "no points"):
        return
    arrays = point_arrays(pd)
    pdat = pd.GetPointData()
    names = [pdat.GetArrayName(i) for i in range(pdat.GetNumberOfArrays())]
    want = dict(CURVE_ARRAYS)
    missing = [k for k in want if k not in arrays]
    extra = [k for k in names if k not in want]
    ck.check(not missing, where, f"missing point arrays {missing}")
    if not allow_extra:
        ck.check(not extra, where, f"unexpected point arrays {extra} (expected exactly "
                 f"{list(want)})")
    for name, ncomp in CURVE_ARRAYS:
        if name in arrays:
            a, _ = arrays[name]
            ck.check(a.GetNumberOfComponents() == ncomp, where,
                     f"{name} has {a.GetNumberOfComponents()} components, want {ncomp}")
            ck.check(a.GetNumberOfTuples() == n, where,
                     f"{name} has {a.GetNumberOfTuples()} tuples, want {n} (one per point)")
    for flag in ("degenerate", "unverified"):
        if flag in arrays:
            ck.check(arrays[flag][0].GetDataType() in (VTK_UNSIGNED_CHAR, VTK_INT), where,
                     f"{flag} is {arrays[flag][0].GetDataTypeAsString()}, want "
                     "unsigned char or int")
    all_finite(ck, where, pd, arrays)
    nrm = pdat.GetNormals()
    ck.check(nrm is not None and nrm.GetName() == "N", where,
             f"active Normals is {nrm.GetName() if nrm is not None else None}, want N")

    # One polyline through all the points, in order, and no other cells.
    lines = pd.GetLines()
    off = vtk_to_numpy(lines.GetOffsetsArray()) if lines is not None else np.zeros(0)
    con = vtk_to_numpy(lines.GetConnectivityArray()) if lines is not None else np.zeros(0)
    ck.check(pd.GetNumberOfLines() == 1 and pd.GetNumberOfCells() == 1, where,
             f"want exactly one cell, a polyline (have {pd.GetNumberOfLines()} lines, "
             f"{pd.GetNumberOfCells()} cells)")
    ck.check(con.size == n and np.array_equal(con, np.arange(n)), where,
             "the polyline does not visit all points in order 0..n-1")
    ck.check(off.size == 2 and off[0] == 0 and off[-1] == n, where,
             f"polyline offsets {off[:4]} are not [0, {n}]")

    if missing or any(arrays[k][0].GetNumberOfComponents() != c or
                      arrays[k][0].GetNumberOfTuples() != n for k, c in CURVE_ARRAYS):
        return  # the geometric checks need every array in shape
    v = {k: arrays[k][1].astype(np.float64) for k, _ in CURVE_ARRAYS}
    # Arclength is the integral of the speed from the first sample: exactly 0
    # there by construction, then non-decreasing (ds = speed dt >= 0).
    s = v["arclength"][:, 0]
    ck.check(s[0] == 0, where, f"arclength[0] = {s[0]!r}, want 0")
    ds = np.diff(s)
    if ds.size:
        m, i = worst(-ds)
        ck.check(m <= 0, where, f"arclength decreases by {m:.3g} at point {i + 1}")
    for name in ("curvature", "curvature_error", "torsion_error"):
        bad = np.flatnonzero(v[name][:, 0] < 0)
        ck.check(bad.size == 0, where,
                 f"{name} < 0 at {bad.size} points (first: point {bad[:1]}, "
                 f"value {v[name][bad[:1], 0]})")

    unv = np.flatnonzero(v["unverified"][:, 0] != 0)
    ck.check(unv.size == 0, where, f"{unv.size} samples unverified (first: point {unv[:1]})")
    reg = np.flatnonzero(v["degenerate"][:, 0] == 0)
    print(f"  {where}: {n} points, {reg.size} regular", flush=True)
    if reg.size == 0:
        return
    F = np.stack([v["T"][reg], v["N"][reg], v["B"][reg]], axis=2)  # columns T N B
    I = np.eye(3)[None]
    e = np.abs(np.transpose(F, (0, 2, 1)) @ F - I).max(axis=(1, 2))
    m, i = worst(e)
    ck.check(m <= TOL_ORTHO, where,
             f"|F^T F - I| = {m:.3g} > {TOL_ORTHO:g} at point {reg[i]}")
    e = np.abs(np.linalg.det(F) - 1)
    m, i = worst(e)
    ck.check(m <= TOL_DET, where, f"|det F - 1| = {m:.3g} > {TOL_DET:g} at point {reg[i]}")
    q = v["quaternion"][reg]
    e = np.abs(rot_from_quat(q) - F).max(axis=(1, 2))
    m, i = worst(e)
    ck.check(m <= TOL_QUAT, where,
             f"|R[q] - F| = {m:.3g} > {TOL_QUAT:g} at point {reg[i]} (q = {q[i]})")
    dots = np.sum(q[1:] * q[:-1], axis=1)
    if dots.size:
        bad = np.flatnonzero(dots < 0)
        ck.check(bad.size == 0, where,
                 f"quaternion sign flips (dot < 0 with the previous regular sample) at "
                 f"{bad.size} points, first at point {reg[bad[:1] + 1]}")
    rv = v["rotation_vector"][reg]
    e = np.abs(rodrigues(rv) - F).max(axis=(1, 2))
    m, i = worst(e)
    ck.check(m <= TOL_ROTVEC, where,
             f"|exp(rotation_vector) - F| = {m:.3g} > {TOL_ROTVEC:g} at point {reg[i]}")
    m, i = worst(np.linalg.norm(rv, axis=1))
    ck.check(m <= ROTVEC_MAX, where, f"|rotation_vector| = {m!r} > pi at point {reg[i]}")
    # The rotation-minimising frame: (T, r, s) orthonormal and right-handed
    # at every sample (it is re-orthogonalised each step: a few eps).
    T, r, sb = v["T"], v["rmf_normal"], v["rmf_binormal"]
    e = np.maximum.reduce([np.abs(np.linalg.norm(r, axis=1) - 1), np.abs(np.sum(r * T, axis=1)),
                           np.linalg.norm(np.cross(T, r) - sb, axis=1)])
    m, i = worst(e)
    ck.check(m <= TOL_ORTHO, where, f"the RMF is not orthonormal to T: {m:.3g} at point {i}")
    # The Darboux vector tau T + kappa B, from the file's own arrays: a few
    # eps of |tau| + |kappa|.
    k, tau = v["curvature"][reg], v["torsion"][reg]
    w = tau * v["T"][reg] + k * v["B"][reg]
    e = np.linalg.norm(v["darboux"][reg] - w, axis=1) / np.maximum(1, np.abs(k) + np.abs(tau))[:, 0]
    m, i = worst(e)
    ck.check(m <= TOL_ORTHO, where, f"darboux differs from tau T + kappa B by {m:.3g} at point {reg[i]}")


def check_tube(ck, path, png_path):
    where = os.path.basename(path)
    if not ck.check(os.path.isfile(path), where, f"{path} does not exist"):
        return
    reader, pd = load(path)
    n = pd.GetNumberOfPoints()
    ck.check(n > 0, where, "no points")
    ck.check(pd.GetNumberOfStrips() + pd.GetNumberOfPolys() > 0, where,
             "no triangle strips or polygons")
    arrays = point_arrays(pd)
    nrm = pd.GetPointData().GetNormals()
    ck.check(nrm is not None and nrm.GetNumberOfComponents() == 3 and
             nrm.GetNumberOfTuples() == n, where, "no active Normals with 3 components per point")
    for name in TUBE_SCALARS:
        if ck.check(name in arrays, where, f"missing point array {name}"):
            a, _ = arrays[name]
            ck.check(a.GetNumberOfComponents() == 1 and a.GetNumberOfTuples() == n, where,
                     f"{name}: {a.GetNumberOfComponents()} components x "
                     f"{a.GetNumberOfTuples()} tuples, want 1 x {n}")
    all_finite(ck, where, pd, arrays)
    print(f"  {where}: {n} points, {pd.GetNumberOfStrips()} strips, "
          f"{pd.GetNumberOfPolys()} polys", flush=True)
    if "curvature" in arrays and n > 0:
        render(ck, where, reader, png_path)


def render(ck, where, reader, png_path, colour="curvature"):
    import paraview.simple as ps
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    view = ps.CreateView("RenderView")
    view.ViewSize = [600, 400]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):  # ParaView >= 5.10
        view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    disp = ps.Show(reader, view)
    ps.ColorBy(disp, ("POINTS", colour))
    disp.RescaleTransferFunctionToDataRange(True, False)
    disp.SetScalarBarVisibility(view, True)
    lut = ps.GetColorTransferFunction(colour)
    bar = ps.GetScalarBar(lut, view)
    bar.Title = colour
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Position = [BAR_X + 0.02, 0.1]
    view.ResetCamera()
    view.GetActiveCamera().Elevation(-60)  # oblique: shows the tube's length
    view.ResetCamera()
    ps.Render(view)
    if os.path.exists(png_path):
        os.remove(png_path)  # never judge a stale image
    ps.SaveScreenshot(png_path, view, ImageResolution=[600, 400])
    ps.Delete(view)
    if not ck.check(os.path.isfile(png_path), where, f"no screenshot written to {png_path}"):
        return
    r = vtkPNGReader()
    r.SetFileName(png_path)
    r.Update()
    img = r.GetOutput()
    dims = img.GetDimensions()
    ck.check(dims[0] == 600 and dims[1] == 400, where, f"PNG is {dims[0]}x{dims[1]}, want 600x400")
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    px = px.reshape(dims[1], dims[0], 3)[:, : int(BAR_X * dims[0])].reshape(-1, 3)
    bg = np.round(np.array(BACKGROUND) * 255).astype(int)
    fg = np.any(np.abs(px - bg[None]) > BG_SLACK, axis=1).mean()
    colours = np.unique(px, axis=0).shape[0]
    print(f"  {os.path.basename(png_path)}: {fg:.1%} foreground, {colours} colours", flush=True)
    ck.check(fg > MIN_FOREGROUND, where,
             f"PNG {png_path} looks blank: {fg:.2%} of pixels differ from the background "
             f"(want > {MIN_FOREGROUND:.0%})")
    ck.check(colours >= MIN_COLOURS, where,
             f"PNG {png_path} has {colours} distinct colours (want >= {MIN_COLOURS})")


def main(argv):
    ap = argparse.ArgumentParser(description="Check frenetkit .vtp outputs with ParaView.")
    ap.add_argument("dir", help="folder holding NAME.vtp and NAME_tube.vtp")
    ap.add_argument("names", nargs="+", metavar="NAME", help="output base names")
    ap.add_argument("--png-dir", default=None, help="where to write NAME_tube.png (default DIR)")
    ap.add_argument("--allow-extra-arrays", action="store_true",
                    help="accept point arrays beyond the required ones on NAME.vtp")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    png_dir = args.png_dir or args.dir
    if not os.path.isdir(args.dir):
        print(f"FAIL: {args.dir} is not a directory", flush=True)
        return 1
    os.makedirs(png_dir, exist_ok=True)
    ck = Checker()
    for name in args.names:
        print(f"checking {name}", flush=True)
        try:
            check_curve(ck, os.path.join(args.dir, name + ".vtp"), args.allow_extra_arrays)
            check_tube(ck, os.path.join(args.dir, name + "_tube.vtp"),
                       os.path.join(png_dir, name + "_tube.png"))
        except Exception as e:  # a crash in a check is a failure, not a pass
            import traceback
            traceback.print_exc()
            ck.check(False, name, f"exception while checking: {e!r}")
    if ck.failures:
        print(f"{ck.failures} check(s) FAILED", flush=True)
        return 1
    print(f"all checks passed for {len(args.names)} output(s)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
