"""ParaView loads the FrenetKit plugin and its Frenet Frames filter gives the
helix's curvature and torsion within their bars (issue 12, first step).

The helix (a cos t, a sin t, c t), a = 1, c = 0.5, sampled at 400 values of
t on [0, 4 pi] as a PolyLineSource, has kappa = a / (a^2 + c^2) = 0.8 and
tau = c / (a^2 + c^2) = 0.4 at every point (the chord length is not the arc
length, but the frames do not depend on the parameter). Every point must
have the truth inside its bar, and at order 8 on exact samples (the points
are the doubles PolyLineSource keeps) the interior values within 1e-8
relative: the fits' truncation at h = 0.03 is ~h^8 ~ 1e-12 and their
rounding ~1e-11 (sample_diff.h). A second polyline of two points (too few
for the order) is left out with a warning, NaN and degenerate, while the
helix is still processed. The Frenet Curve source's helix (the catalog's,
the same kappa and tau) likewise, to 1e-10.

usage: pvbatch check_plugin.py PLUGIN.so
       mpiexec -np 2 pvbatch check_plugin.py PLUGIN.so   (the same, in parallel)
       PV_PLUGIN_PATH=DIR pvbatch check_plugin.py --autoload
         (the installed plugin, found by ParaView itself in DIR)
"""
import math
import sys

from paraview import servermanager as sm
from paraview.simple import AppendGeometry, LoadPlugin, PolyLineSource
from paraview.vtk.numpy_interface import dataset_adapter as dsa

A, C, N = 1.0, 0.5, 400
KAPPA, TAU = A / (A * A + C * C), C / (A * A + C * C)
TOL = 1e-8

failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL:", msg)


if sys.argv[1] == "--autoload":
    from paraview.simple import _add_functions  # the autoloaded plugin's proxies
    _add_functions(globals())
else:
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
ts = [4 * math.pi * i / (N - 1) for i in range(N)]
pts = [v for t in ts for v in (A * math.cos(t), A * math.sin(t), C * t)]
helix = PolyLineSource(Points=pts)
short = PolyLineSource(Points=[10, 0, 0, 11, 0, 0])
both = AppendGeometry(Input=[helix, short])
ff = FrenetFrames(Input=both, Order=8)  # noqa: F821 (the plugin's)
ff.UpdatePipeline()
d = dsa.WrapDataObject(sm.Fetch(ff))
pd = d.PointData
for name in ("T", "N", "B", "curvature", "torsion", "curvature_error", "torsion_error",
             "tangent_error", "frame_error", "speed", "arclength", "quaternion",
             "rotation_vector", "darboux", "degenerate"):
    if name not in pd.keys():
        fail(f"no point array {name}")
if failures == 0:
    k, tau, ke, te, deg = (pd[x] for x in ("curvature", "torsion", "curvature_error",
                                            "torsion_error", "degenerate"))
    worst = 0.0
    for i in range(N):
        if deg[i] or not (abs(k[i] - KAPPA) <= ke[i]) or not (abs(tau[i] - TAU) <= te[i]):
            fail(f"point {i}: kappa {k[i]} +- {ke[i]}, tau {tau[i]} +- {te[i]}, degenerate "
                 f"{deg[i]}; truth {KAPPA}, {TAU}")
            break
        if 10 <= i < N - 10:
            worst = max(worst, abs(k[i] / KAPPA - 1), abs(tau[i] / TAU - 1))
    if not worst <= TOL:
        fail(f"interior relative error {worst:.3g} > {TOL:g}")
    # the quaternion is the frame's (R[q] = [T N B], (23.32)) and continuous
    q, T, Nn, B = pd["quaternion"], pd["T"], pd["N"], pd["B"]
    for i in range(N):
        a, b, c, dd = (float(x) for x in q[i])
        R = [[a*a + b*b - c*c - dd*dd, 2 * (b*c - a*dd), 2 * (b*dd + a*c)],
             [2 * (b*c + a*dd), a*a - b*b + c*c - dd*dd, 2 * (c*dd - a*b)],
             [2 * (b*dd - a*c), 2 * (c*dd + a*b), a*a - b*b - c*c + dd*dd]]
        cols = (T[i], Nn[i], B[i])
        err = max(abs(R[r][col] - float(cols[col][r])) for r in range(3) for col in range(3))
        if not err <= 1e-12:  # a few eps: R[q] of a unit q from the frame itself
            fail(f"point {i}: R[quaternion] differs from [T N B] by {err:.3g}")
            break
        if i and sum(float(x) * float(y) for x, y in zip(q[i], q[i - 1])) < 0:
            fail(f"point {i}: the quaternion's sign flips")
            break
    if not (deg[N] == 1 and deg[N + 1] == 1 and math.isnan(k[N])):
        fail(f"the two-point polyline: degenerate {deg[N]}, {deg[N + 1]}, kappa {k[N]}")
    print(f"check_plugin: helix worst interior relative error {worst:.3g}")
# The Frenet Curve source: the catalog helix (a = b = 1, c = 0.5: the same
# kappa and tau) by the verified step search, every sample inside its bar,
# and to 1e-10 relative (order 8 reaches ~1e-12 here, frames.h).
src = FrenetCurve(Curve="helix", Samples=500)  # noqa: F821 (the plugin's)
src.UpdatePipeline()
h = dsa.WrapDataObject(sm.Fetch(src)).PointData
if "curvature" not in h.keys():
    fail("Frenet Curve: no curvature array")
else:
    worst = 0.0
    for i in range(len(h["curvature"])):
        k, e, t, te = (float(h[x][i]) for x in ("curvature", "curvature_error", "torsion",
                                                 "torsion_error"))
        if not (abs(k - KAPPA) <= e and abs(t - TAU) <= te):
            fail(f"Frenet Curve point {i}: kappa {k} +- {e}, tau {t} +- {te}")
            break
        worst = max(worst, abs(k / KAPPA - 1), abs(t / TAU - 1))
    if not worst <= 1e-10:
        fail(f"Frenet Curve: relative error {worst:.3g} > 1e-10")
    print(f"check_plugin: Frenet Curve helix worst relative error {worst:.3g}")
print(f"check_plugin: {failures} failure(s)")
# Under mpiexec an exit before the end of the script leaves the other ranks
# waiting (mpiexec then fails anyway): exit only to report failures.
if failures:
    sys.exit(failures)
