#!/usr/bin/python3
"""frenetkit track on NoLimits 2 files: the file's Front vectors give the
pitch and the longitudinal g (issue 10), and the crest's vertical g comes
out right with the default settings.

The tracks lie in a vertical plane and are made of straights and circular
arcs, so every sample's truth is a closed form: at arclength s the pitch
theta(s) (piecewise linear in s), the curvature k = 1/R on an arc (signed:
> 0 turning up) and 0 on a straight. Positions, Front = (cos theta, 0,
sin theta), Left = (0, 1, 0) and Up = (-sin theta, 0, cos theta) are
written as NoLimits 2 writes them: tab-separated, quoted header, y up
((x, y, z)_nl2 = (x, z, -y), track_table.h), six decimals, 0.25 m apart.

  lift: level 20 m, an arc of R = 20 m up to 35 deg, a 30 m incline, an
      arc of R = 25 m over the top down to -35 deg, ... With --speed 3
      --lift the chain holds the train at 3 m/s up to the highest point,
      where dv/dt = 0 and g_longitudinal = f . T = sin(theta) exactly
      (rider.h: the normal acceleration has no part along T). With the
      Front vectors the bar is FK_NL2_FRONT_ERROR = 1e-5 (track_table.h)
      and the value is sin(theta) to the printed digits: each component of
      Front is rounded by <= 5e-7, so sin(theta) by 5e-7 and by as much
      again after normalising (TOL_LIFT = 2e-6). The same track without
      Front vectors (x,y,z) has only the fitted tangent, whose bars near
      the arcs' ends are 1e-3 to 1e-1: the Front vectors must bring the
      largest bar down 100 times at least.
  crest: from 35 deg up, an arc of R = 25 m over the top down to -35 deg,
      entered at the speed that makes v = 16.3 m/s at the top
      (frictionless energy: v^2 = v0^2 - 2 g z, exact to rounding). At the
      top g_vertical = 1 - v^2 / (g R) = -0.0837 g (the issue's -0.08 g);
      it must come out within its bar and within TOL_CREST = 1e-3 g with
      the default settings (order auto). The fit over the 30-sample arc
      top is clean: rounding of 5e-7 m over windows of >= 1 m moves a
      second derivative by < 1e-5 g, far inside TOL_CREST.
  bars: on both tracks every g_vertical more than 1 m from a join of an
      arc and a straight has the truth inside its bar. At the joins the
      curvature jumps (the track is C1, not C2): the curvature there is
      not defined and the polynomial fits that straddle the jump have bars
      that are known to be short (README, "Where the check cannot tell");
      NoLimits 2's own splines are C2, so real exports have no such jump.

usage: test_cmd_track_nl2_front.py FRENETKIT
"""
import csv
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, near, run  # noqa: E402
import clitest  # noqa: E402

G0 = 9.80665
DS = 0.25
TOL_LIFT = 2e-6
TOL_CREST = 1e-3
JOIN_SKIP = 1.0
HEADER = ["No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY", "FrontZ",
          "LeftX", "LeftY", "LeftZ", "UpX", "UpY", "UpZ"]


def sample(pieces, theta0):
    """[(x, z, theta, k, s)] every DS metres along pieces (("line", L) or
    ("arc", R, degrees); R < 0 turns down), and the arclengths of the
    joins."""
    lengths = [p[1] if p[0] == "line" else abs(p[1]) * math.radians(p[2]) for p in pieces]
    joins = [sum(lengths[:j + 1]) for j in range(len(pieces) - 1)]
    rows = []
    for i in range(int(sum(lengths) / DS + 1e-9) + 1):
        s, x, z, th = i * DS, 0.0, 0.0, theta0
        for p, L in zip(pieces, lengths):
            u = min(s, L)
            if p[0] == "line":
                k, th1 = 0.0, th
                x1, z1 = x + u * math.cos(th), z + u * math.sin(th)
            else:
                k = 1 / p[1]
                th1 = th + u * k
                x1 = x + p[1] * (math.sin(th1) - math.sin(th))
                z1 = z - p[1] * (math.cos(th1) - math.cos(th))
            if s <= L:
                break
            s, x, z, th = s - L, x1, z1, th1
        rows.append((x1, z1, th1, k, i * DS))
    return rows, joins


def write_nl2(path, rows):
    nl2 = lambda v: (v[0], v[2], -v[1])  # noqa: E731
    with open(path, "w") as f:
        f.write("\t".join(f'"{h}"' for h in HEADER) + "\n")
        for i, (x, z, th, _, _) in enumerate(rows):
            cols = (*nl2((x, 0, z)), *nl2((math.cos(th), 0, math.sin(th))), *nl2((0, 1, 0)),
                    *nl2((-math.sin(th), 0, math.cos(th))))
            f.write("\t".join([str(i + 1)] + [f"{c:.6f}" for c in cols]) + "\n")


def write_xyz(path, rows):
    with open(path, "w") as f:
        f.write("x,y,z\n")
        for x, z, *_ in rows:
            f.write(f"{x:.6f},0,{z:.6f}\n")


def track(path, out, *args):
    """(report, rows of the curve CSV), or (None, None) after a failure."""
    rc, _, err = run("track", path, "-o", out, "--name", "t", "--csv", *args)
    if rc != 0:
        fail(f"track {os.path.basename(path)} {' '.join(args)}: exit {rc}: {err.strip()!r}")
        return None, None
    with open(os.path.join(out, "t.json")) as f, open(os.path.join(out, "t.csv")) as g:
        return json.load(f), list(csv.DictReader(g))


def bars_hold(what, rows, joins, got, v2):
    """g_vertical = cos(theta) + v^2 k / g inside its bar, away from joins."""
    missed = []
    for (x, z, th, k, s), r, w in zip(rows, got, v2):
        if min(abs(s - j) for j in joins) <= JOIN_SKIP:
            continue
        truth = math.cos(th) + w * k / G0
        if not abs(float(r["g_vertical"]) - truth) <= float(r["g_vertical_error"]):
            missed.append(s)
    if missed:
        fail(f"{what}: g_vertical outside its bar at {len(missed)} samples, first s = {missed[0]}")


def case_lift(d):
    pieces = [("line", 20), ("arc", 20, 35), ("line", 30), ("arc", -25, 70), ("line", 20),
              ("arc", 20, 35), ("line", 20)]
    rows, joins = sample(pieces, 0.0)
    write_nl2(os.path.join(d, "lift.csv"), rows)
    write_xyz(os.path.join(d, "lift_xyz.csv"), rows)
    rep, got = track(os.path.join(d, "lift.csv"), os.path.join(d, "lift"), "--speed", "3",
                     "--lift")
    rep_fit, got_fit = track(os.path.join(d, "lift_xyz.csv"), os.path.join(d, "lift_xyz"),
                             "--speed", "3", "--lift")
    if rep is None or rep_fit is None:
        return
    if rep["rider"].get("tangent") != "file" or rep_fit["rider"].get("tangent") != "fitted":
        fail(f"rider tangent {rep['rider'].get('tangent')}, {rep_fit['rider'].get('tangent')}: "
             "want file (NoLimits 2), fitted (x,y,z)")
    held = rep["rider"]["lift_end"]
    if held != rep_fit["rider"]["lift_end"] or not 100 < held < len(rows):
        fail(f"lift_end {held}, {rep_fit['rider']['lift_end']}")
        return
    worst_file = worst_fit = 0.0
    for i in range(held):
        truth = math.sin(rows[i][2])
        for what, r in (("front", got[i]), ("fitted", got_fit[i])):
            v, e = float(r["g_longitudinal"]), float(r["g_longitudinal_error"])
            if not abs(v - truth) <= e:
                fail(f"lift ({what}) s = {rows[i][4]}: g_longitudinal {v} +- {e:.3g}, "
                     f"truth sin(theta) = {truth}")
        near(f"lift s = {rows[i][4]}: g_longitudinal", float(got[i]["g_longitudinal"]), truth,
             TOL_LIFT)
        worst_file = max(worst_file, float(got[i]["g_longitudinal_error"]))
        worst_fit = max(worst_fit, float(got_fit[i]["g_longitudinal_error"]))
    if not worst_file <= 2e-5 or not worst_fit >= 100 * worst_file:
        fail(f"lift: largest g_longitudinal bar {worst_file:.3g} with Front vectors, "
             f"{worst_fit:.3g} fitted: want <= 2e-5 and at least 100 times less")
    v2 = [float(r["rider_speed"]) ** 2 for r in got]
    bars_hold("lift", rows, joins, got, v2)


def case_crest(d):
    R, v_top = 25.0, 16.3
    rows, joins = sample([("line", 20), ("arc", -R, 70), ("line", 20)], math.radians(35))
    top = max(range(len(rows)), key=lambda i: rows[i][1])
    z_top = rows[top][1]
    v0 = math.sqrt(v_top ** 2 + 2 * G0 * z_top)
    write_nl2(os.path.join(d, "crest.csv"), rows)
    rep, got = track(os.path.join(d, "crest.csv"), os.path.join(d, "crest"), "--speed",
                     repr(v0))
    if rep is None:
        return
    v2 = [v0 * v0 - 2 * G0 * z for _, z, *_ in rows]
    truth = math.cos(rows[top][2]) - v2[top] / (G0 * R)
    v, e = float(got[top]["g_vertical"]), float(got[top]["g_vertical_error"])
    if not abs(v - truth) <= e:
        fail(f"crest top: g_vertical {v} +- {e:.3g}, truth {truth}")
    near("crest top: g_vertical", v, truth, TOL_CREST)
    bars_hold("crest", rows, joins, got, v2)


def main():
    with tempfile.TemporaryDirectory() as d:
        case_lift(d)
        case_crest(d)
    return clitest.report("track NoLimits 2 Front vectors")


if __name__ == "__main__":
    sys.exit(main())
