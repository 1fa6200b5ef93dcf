"""ParaView checks of a ride: the rider's arrays of a frenetkit curve file
(analyze --speed, track), opened by ParaView's own reader, checked against
identities that do not come from frenetkit, and rendered as a tube that
ParaView's Tube filter sweeps along the polyline with the rider's up as its
normals, coloured by g_vertical.

usage (under pvbatch):
  pvbatch check_ride.py DIR NAME [--energy V0 --lift] [--png-dir PNGDIR]

Checks:
  * rider_speed, rider_time, g_vertical, g_lateral, g_longitudinal and their
    _error arrays (1 component), rider_up, rider_left (3), weightless (1),
    one tuple per point, finite;
  * the rider's frame: |up| = |left| = 1, up . left = 0 (orthonormalised
    in double precision: 1e-12, as for the Frenet frame), and its front
    left x up is T within T's bar (+ 1e-5: a NoLimits 2 file's Front
    vectors are the rider's tangent, rider.h);
  * with --energy V0 (frictionless, no drag): the speed from energy
    conservation recomputed here from the points' heights,
    v^2 = V0^2 - 2 g (z - z_r), z_r the release height (the first point, or
    with --lift the highest one, before which v = V0); relative 1e-9 (the
    heights are the file's own doubles; the rest is rounding);
  * time increases; the render is not blank and shows a colour scale.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_outputs import Checker, all_finite, load, point_arrays, render  # noqa: E402

G = 9.80665
RIDE_ARRAYS = [("rider_speed", 1), ("rider_time", 1), ("g_vertical", 1), ("g_lateral", 1),
               ("g_longitudinal", 1), ("g_vertical_error", 1), ("g_lateral_error", 1),
               ("g_longitudinal_error", 1), ("rider_up", 3), ("rider_left", 3),
               ("weightless", 1)]
TOL_FRAME = 1e-12
TOL_ENERGY = 1e-9


def check_ride(ck, path, energy, lift, png_path):
    import paraview.simple as ps
    from vtkmodules.util.numpy_support import vtk_to_numpy
    where = os.path.basename(path)
    if not ck.check(os.path.isfile(path), where, f"{path} does not exist"):
        return
    reader, pd = load(path)
    n = pd.GetNumberOfPoints()
    arrays = point_arrays(pd)
    for name, ncomp in RIDE_ARRAYS + [("T", 3), ("tangent_error", 1)]:
        if ck.check(name in arrays, where, f"missing point array {name}"):
            a, _ = arrays[name]
            ck.check(a.GetNumberOfComponents() == ncomp and a.GetNumberOfTuples() == n, where,
                     f"{name}: {a.GetNumberOfComponents()} x {a.GetNumberOfTuples()}, "
                     f"want {ncomp} x {n}")
    all_finite(ck, where, pd, arrays)
    if ck.failures:
        return
    v = {k: arrays[k][1].astype(np.float64)
         for k, _ in RIDE_ARRAYS + [("T", 3), ("tangent_error", 1)]}
    up, left, T = v["rider_up"], v["rider_left"], v["T"]
    # The rider's frame [front, left, up] is orthonormal, and its front =
    # left x up is the track's tangent: the fitted T, or a file's Front
    # vectors (rider.h, "Given tangents"), which agree with T within its
    # bar (plus FK_NL2_FRONT_ERROR 1e-5)
    front = np.cross(left, up)
    e = np.maximum.reduce([np.abs(np.linalg.norm(up, axis=1) - 1),
                           np.abs(np.linalg.norm(left, axis=1) - 1),
                           np.abs(np.sum(up * left, axis=1))])
    i = int(np.argmax(e))
    ck.check(e[i] <= TOL_FRAME, where, f"the rider's frame is not orthonormal: {e[i]:.3g} at {i}")
    d = np.linalg.norm(front - T, axis=1) - v["tangent_error"].reshape(-1) - 1e-5
    i = int(np.argmax(d))
    ck.check(d[i] <= TOL_FRAME, where, f"the rider's front (left x up) is off T by "
             f"{d[i]:.3g} beyond T's bar at {i}")
    t = v["rider_time"][:, 0]
    ck.check(np.all(np.diff(t) >= 0), where, "rider_time decreases")
    if energy is not None:
        z = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)[:, 2]
        r = int(np.argmax(z)) if lift else 0
        want = np.sqrt(np.maximum(energy ** 2 - 2 * G * (z - z[r]), 0))
        want[:r] = energy
        got = v["rider_speed"][:, 0]
        reached = want > 0
        err = np.abs(got - want)[reached] / np.maximum(want[reached], 1)
        i = int(np.argmax(err))
        ck.check(err[i] <= TOL_ENERGY, where,
                 f"rider_speed differs from energy conservation by {err[i]:.3g} (relative)")
        print(f"  {where}: speed from energy within {err.max():.2g}, g_vertical "
              f"{v['g_vertical'].min():.3f} .. {v['g_vertical'].max():.3f}", flush=True)
    # The Tube filter sweeps its circle with the active normals; the Frenet
    # N is 0 on straight track, the rider's up never is.
    normals = ps.Calculator(Input=reader, ResultArrayName="rider_up_normals",
                            Function="rider_up", ResultNormals=1)
    tube = ps.Tube(Input=normals)
    tube.Radius = 0.01 * max(pd.GetLength(), 1e-12)
    tube.NumberofSides = 12
    render(ck, where, tube, png_path, colour="g_vertical")


def main(argv):
    ap = argparse.ArgumentParser(description="Check a frenetkit ride with ParaView.")
    ap.add_argument("dir")
    ap.add_argument("name")
    ap.add_argument("--energy", type=float, default=None, help="V0 of a frictionless run")
    ap.add_argument("--lift", action="store_true", help="released at the highest point")
    ap.add_argument("--png-dir", default=None)
    args = ap.parse_args(argv)
    png_dir = args.png_dir or args.dir
    os.makedirs(png_dir, exist_ok=True)
    ck = Checker()
    try:
        check_ride(ck, os.path.join(args.dir, args.name + ".vtp"), args.energy, args.lift,
                   os.path.join(png_dir, args.name + "_g.png"))
    except Exception as e:  # a crash in a check is a failure, not a pass
        import traceback
        traceback.print_exc()
        ck.check(False, args.name, f"exception while checking: {e!r}")
    if ck.failures:
        print(f"{ck.failures} check(s) FAILED", flush=True)
        return 1
    print(f"all ride checks passed for {args.name}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
