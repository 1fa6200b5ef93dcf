#!/usr/bin/python3
"""Closed circuits (issue 10): `frenetkit track --closed` and the detection
of a file whose last fix repeats the first within the noise.

The circuit, in closed form: alpha(t) = (A cos u, B sin u, H sin 2u), u =
2 pi t / P, A = 300 m, B = 180 m, H = 10 m, P = 120 s (one lap): an
ellipse over two hills, speed 9.5 to 15.7 m/s, curvature 2.0e-3 to
9.1e-3 1/m, torsion of either sign. Its truth is computed here from the
derivatives written out by hand:
  kappa = |a' x a''| / |a'|^3, tau = (a' x a'') . a''' / |a' x a''|^2;
  the RMF holonomy -(integral of tau ds) mod 2 pi (rmf.h), by the
  trapezoid rule on 2^16 points of the period (periodic and smooth: exact
  to rounding);
  the Frenet lift ends at -q after one lap: the frame turns once about
  the ellipse's normal, and the hills (a deformation that keeps kappa > 0)
  cannot change the homotopy class (Exercise 12's odd class).
Fixes at 5 Hz with Gaussian noise of 0.3 m per coordinate (fixed, printed
seed), printed to 1 mm.

  loop.csv      t = 0, 0.2, ..., 119.8: one lap, the last fix a step
                before the start. Open: the worst curvature errors sit at
                the ends. --closed: 601 samples, the first repeated at t =
                120 (the last time plus the median step), a closed
                polyline with closed frames; every sample, the ends
                included, within its bar; the ends better than open's by
                OPEN_VS_CLOSED; closure, lift and RMF holonomy reported and
                right. Not taken as closed by itself: its last fix is a
                step (2 m) from the first, beyond half a median step.
  loop_rep.csv  the same and a fix at t = 120 (its own noise): taken as
                closed with no option, and said so; --open fits it open.
  half.csv      half a lap: not closed by itself; --closed honoured, and
                the summary says how far apart the ends are (600 m).
  chord.csv     the lap without times (the arc length): --closed, the
                period is the loop's length.

usage: test_cmd_track_closed.py FRENETKIT
"""
import json
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, read_vtp, run  # noqa: E402
import clitest  # noqa: E402

SEED = 20260702
A, B, H, P = 300.0, 180.0, 10.0, 120.0
RATE, SIGMA = 5.0, 0.3
N = int(P * RATE)
# The ends: the first and last 5% of the lap (30 samples, 6 s, each), where
# an open fit's one-sided windows do the most harm (it leaves 21 of them
# without a frame here).
END = N // 20
# The open fit's worst curvature error at the ends over the closed fit's:
# measured 78 at this seed (its one-sided windows leave 21 end samples
# without a frame, where its curvature is off by up to 8 times itself;
# where it has frames its bars reach 1.0 of the curvature, the closed fit's
# 0.69); 2 fails a closed fit that is no better at its ends.
OPEN_VS_CLOSED = 2.0
# The closed fit's ends are a stretch of the loop like any other: their
# worst error against the worst over each other stretch of 2 END samples
# (measured 1.28: a worst of 60 noisy values varies from stretch to
# stretch); 2 leaves room.
ENDS_VS_OTHERS = 2.0


def jet(t):
    """alpha, alpha', alpha'', alpha''' at times t (arrays), per row."""
    w = 2 * math.pi / P
    u = w * np.asarray(t, dtype=float)
    c, s, c2, s2 = np.cos(u), np.sin(u), np.cos(2 * u), np.sin(2 * u)
    d0 = np.stack([A * c, B * s, H * s2], axis=-1)
    d1 = w * np.stack([-A * s, B * c, 2 * H * c2], axis=-1)
    d2 = w * w * np.stack([-A * c, -B * s, -4 * H * s2], axis=-1)
    d3 = w ** 3 * np.stack([A * s, -B * c, -8 * H * c2], axis=-1)
    return d0, d1, d2, d3


def truth(t):
    _, d1, d2, d3 = jet(t)
    x = np.cross(d1, d2)
    v = np.linalg.norm(d1, axis=-1)
    xx = (x * x).sum(-1)
    return np.sqrt(xx) / v ** 3, (x * d3).sum(-1) / xx


def holonomy_truth():
    t = np.linspace(0, P, 1 << 16, endpoint=False)
    _, d1, _, _ = jet(t)
    _, tau = truth(t)
    total = (tau * np.linalg.norm(d1, axis=-1)).sum() * (P / len(t))
    return math.remainder(-total, 2 * math.pi)


def total_curvature():
    t = np.linspace(0, P, 1 << 16, endpoint=False)
    kap, _ = truth(t)
    return (kap * np.linalg.norm(jet(t)[1], axis=-1)).sum() * (P / len(t))


def loop_length():
    t = np.linspace(0, P, 1 << 16, endpoint=False)
    return np.linalg.norm(jet(t)[1], axis=-1).sum() * (P / len(t))


def write(path, times, rng, timed=True):
    pts = jet(np.array(times))[0] + rng.normal(0, SIGMA, (len(times), 3))
    with open(path, "w") as f:
        f.write("t,x,y,z\n" if timed else "x,y,z\n")
        for t, p in zip(times, pts):
            f.write((f"{t:.1f}," if timed else "") + f"{p[0]:.3f},{p[1]:.3f},{p[2]:.3f}\n")
    return np.round(pts, 3)


def analyse(d, src, name, *opts):
    out = os.path.join(d, name)
    rc, so, se = run("track", src, "-o", out, "--name", name, *opts)
    if rc != 0:
        fail(f"{name}: exit {rc}, {se.strip()}")
        return None
    with open(os.path.join(out, name + ".json")) as f:
        rep = json.load(f)
    pts, arr = read_vtp(os.path.join(out, name + ".vtp"))
    return so, rep, pts, arr


def end_stats(arr, times):
    """Over the first and last END samples: the worst relative error of the
    curvature given (where a frame exists or not: an open fit's values at
    the ends are what it makes of them), the samples without a frame, and
    the largest relative bar where one exists; the largest worst error
    over the other stretches of 2 END samples; and over all samples, those
    with a frame whose curvature is outside its bar."""
    kap, _ = truth(times)
    rel = np.abs(arr["curvature"] - kap) / kap
    reg = arr["degenerate"] == 0
    n = len(times)
    ends = np.zeros(n, dtype=bool)
    ends[:END] = ends[-END:] = True
    others = [rel[a:a + 2 * END].max() for a in range(END, n - 3 * END + 1, 2 * END)]
    return {"error": rel[ends].max(), "others": max(others),
            "bar": (arr["curvature_error"] / kap)[ends & reg].max(initial=0.0),
            "no_frame": int((ends & ~reg).sum()),
            "outside": int((reg & (rel * kap > arr["curvature_error"])).sum())}


def main():
    print(f"seed {SEED}")
    rng = np.random.default_rng(SEED)
    times = [i / RATE for i in range(N)]
    with tempfile.TemporaryDirectory() as d:
        loop = os.path.join(d, "loop.csv")
        p = write(loop, times, rng)
        rep_file = os.path.join(d, "loop_rep.csv")
        write(rep_file, times + [P], np.random.default_rng(SEED))  # the same fixes, and t = P
        half = os.path.join(d, "half.csv")
        ph = write(half, times[: N // 2 + 1], rng)
        chord = os.path.join(d, "chord.csv")
        write(chord, times, rng, timed=False)

        # loop.csv open and --closed
        r_open = analyse(d, loop, "open")
        r_closed = analyse(d, loop, "closed", "--closed")
        if not r_open or not r_closed:
            return
        so, rep, pts, arr = r_closed
        tr = rep["track"]
        if not (tr["closed"] is True and tr["closed_by"] == "option"
                and tr["last_repeats_first"] is False):
            fail(f"--closed: track section {tr}")
        if r_open[1]["track"]["closed"] is not False or r_open[1]["track"]["closed_by"] is not None:
            fail("loop.csv, its last fix a step from the first, was taken as closed")
        clitest.near("--closed: period", tr["period"], P, 1e-9)
        clitest.near("--closed: ends apart", tr["ends_apart"], float(np.linalg.norm(p[-1] - p[0])),
                     1e-9)
        if tr["points"] != N or len(pts) != N + 1:
            fail(f"--closed: {tr['points']} points, {len(pts)} samples; want {N} and {N + 1}")
        if not (pts[-1] == pts[0]).all() or not (arr["T"][-1] == arr["T"][0]).all():
            fail("--closed: the last sample is not the first again")
        t_closed = np.array(times + [P])
        if not np.allclose(arr["t"], t_closed, rtol=0, atol=1e-9):
            fail("--closed: the samples are not at the fixes' times and t = P")
        sc, so_ = end_stats(arr, t_closed), end_stats(r_open[3], np.array(times))
        print(f"loop.csv, the first and last {END} samples: worst curvature error open "
              f"{so_['error']:.3g}, --closed {sc['error']:.3g}; largest bar open {so_['bar']:.3g}, "
              f"--closed {sc['bar']:.3g}; without a frame open {so_['no_frame']}, --closed "
              f"{sc['no_frame']}; outside their bars open {so_['outside']}, --closed "
              f"{sc['outside']}")
        if sc["outside"] or sc["no_frame"] or arr["degenerate"].sum():
            fail(f"--closed: samples without a frame or outside their bar: {sc}")
        if not so_["no_frame"] > 0:
            fail(f"open: a frame at every end sample; the comparison below is then moot: {so_}")
        if not so_["error"] >= OPEN_VS_CLOSED * sc["error"]:
            fail(f"--closed is not better at the ends: {sc} against open {so_}")
        print(f"  --closed: worst at the ends {sc['error']:.3g}, worst of the other stretches of "
              f"{2 * END} samples {sc['others']:.3g}")
        if not sc["error"] <= ENDS_VS_OTHERS * sc["others"]:
            fail(f"--closed: the ends are worse than the rest of the loop: {sc}")
        # the report: closure, lift, RMF holonomy
        if "closure    frame gap 0" not in so or "RMF        holonomy" not in so:
            fail("--closed: the summary does not give the closure and the RMF holonomy")
        if "closed          --closed: the ends are" not in so:
            fail("--closed: the summary does not say how the loop was closed")
        if rep["closure"]["frame_gap"] != 0 or rep["closure"]["rotation_closed"] is not True:
            fail(f"--closed: closure {rep['closure']}")
        if rep["lift_closed"] is not False:
            fail(f"--closed: lift_closed {rep['lift_closed']}, want false (the odd class)")
        hol, want = rep["rmf"]["holonomy"], holonomy_truth()
        # The holonomy of a closed curve is 2 pi minus the area its tangent
        # indicatrix encloses on the unit sphere (Gauss-Bonnet), mod 2 pi:
        # tangents each off by at most te move that area by at most the
        # indicatrix's length, the total curvature int kappa ds, times te
        # (first order); the RMF's own discretisation error is fourth order
        # in the spacing (rmf.h), far below.
        tol = total_curvature() * float(arr["tangent_error"].max())
        print(f"RMF holonomy {hol!r}, truth -(int tau ds) mod 2 pi = {want:.6f}, bound from "
              f"the tangent bars {tol:.3g}")
        if hol is None or not abs(math.remainder(hol - want, 2 * math.pi)) <= tol:
            fail(f"--closed: RMF holonomy {hol}, want {want:.6f} within {tol:.3g}")

        # loop_rep.csv: taken as closed by itself
        r = analyse(d, rep_file, "auto")
        if r:
            so, rep, pts, arr = r
            tr = rep["track"]
            if not (tr["closed"] is True and tr["closed_by"] == "auto"
                    and tr["last_repeats_first"] is True):
                fail(f"loop_rep.csv: track section {tr}")
            if "taken as closed" not in so:
                fail("loop_rep.csv: the summary does not say it was taken as closed")
            clitest.near("loop_rep.csv: period", tr["period"], P, 1e-9)
            if tr["points"] != N + 1 or len(pts) != N + 1 or not (pts[-1] == pts[0]).all():
                fail(f"loop_rep.csv: {tr['points']} points, {len(pts)} samples, the last "
                     f"{pts[-1]} (want {N + 1} and the first {pts[0]})")
            # its last fix replaced by the first, the data are loop.csv's
            # with the first appended at t = P: the same fit, bit for bit
            if not (arr["curvature"] == r_closed[3]["curvature"]).all():
                fail("loop_rep.csv: not the fit of loop.csv --closed")
            sa = end_stats(arr, t_closed)
            print(f"loop_rep.csv (auto): at the ends worst curvature error {sa['error']:.3g} "
                  f"(other stretches {sa['others']:.3g}), largest bar {sa['bar']:.3g}, without a "
                  f"frame {sa['no_frame']}")
            if sa["outside"] or arr["degenerate"].sum():
                fail(f"loop_rep.csv: samples without a frame or outside their bars: {sa}")
        r = analyse(d, rep_file, "forced_open", "--open")
        if r:
            so, rep = r[0], r[1]
            tr = rep["track"]
            if tr["closed"] is not False or tr["last_repeats_first"] is not True:
                fail(f"--open: track section {rep['track']}")
            if "no (--open)" not in so or "closure" in so:
                fail("--open: the summary does not say the loop was left open")

        # half.csv: far apart
        r = analyse(d, half, "half")
        if r and (r[1]["track"]["closed"] is not False or r[1]["track"]["last_repeats_first"]):
            fail(f"half.csv taken as closed: {r[1]['track']}")
        r = analyse(d, half, "half_closed", "--closed")
        if r:
            so, rep = r[0], r[1]
            gap = float(np.linalg.norm(ph[-1] - ph[0]))
            clitest.near("half.csv --closed: ends apart", rep["track"]["ends_apart"], gap, 1e-9)
            if rep["track"]["closed"] is not True or f"the ends are {gap:.3g} m apart" not in so:
                fail(f"half.csv --closed: the summary does not say the ends are {gap:.3g} m "
                     f"apart:\n{so}")
            if "jump" not in so:
                fail("half.csv --closed: the summary does not call the closing step a jump")

        # chord.csv: the arc length's period is the loop's length
        r = analyse(d, chord, "chord", "--closed")
        if r:
            tr, L = r[1]["track"], loop_length()
            print(f"chord.csv --closed: parameter {tr['parameter']}, period {tr['period']:.6g} m, "
                  f"loop {L:.6g} m")
            # the chords of the fitted curve fall short of its arcs by
            # (h kappa)^2 / 24 (~1e-5 here) and the fitted curve is within
            # the noise (0.3 m over 2000 m): 1e-3
            if tr["closed"] is not True or not abs(tr["period"] - L) <= 1e-3 * L:
                fail(f"chord.csv --closed: period {tr['period']}, loop length {L}")

        # usage: both
        rc, so, se = run("track", loop, "-o", os.path.join(d, "x"), "--closed", "--open")
        if rc != 2 or "--closed and --open" not in se:
            fail(f"--closed --open: exit {rc}, {se.strip()!r}")


if __name__ == "__main__":
    main()
    sys.exit(clitest.report("test_cmd_track_closed"))
