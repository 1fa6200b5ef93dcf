#!/usr/bin/python3
"""frenetkit track: tables of points (xyz, geodetic, NoLimits 2) into frames
and g-forces. Each case writes a table whose curve is known in closed form,
runs the command with --csv and compares every sample with that truth:

  circular helix (a cos u, a sin u, c u): kappa = a / (a^2 + c^2),
      tau = c / (a^2 + c^2), whatever the parameter (time or chord length);
  the honesty of the bars: |kappa_i - kappa| <= curvature_error_i at every
      sample, and the same for torsion;
  geodetic input: the same helix built in east-north-up metres, converted to
      latitude, longitude and height here (ECEF by the closed form, geodetic
      by Bowring's iteration to convergence), and back by the command through
      GeographicLib; its heading (psi of (23.40)) is u + 90 degrees, its pitch
      theta = -atan(c / a), its roll 0 (wings level);
  a NoLimits 2 track: a level circle of radius R banked by beta (the up
      vectors of the file) taken at constant speed v (frictionless energy at
      constant height): the specific force is (v^2/R inward + g up) / g, so in
      the banked frame g_vertical = cos beta + q sin beta and
      g_lateral = q cos beta - sin beta, q = v^2 / (g R);
and that bad tables are refused with FILE:LINE, exit 1 and nothing written.

usage: test_cmd_track.py FRENETKIT
"""
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import FK, fail, run  # noqa: E402
import clitest  # noqa: E402


G = 9.80665


def track(path, *extra, base=None):
    """Run track with --csv into a fresh folder; the rows and the report."""
    d = tempfile.mkdtemp()
    base = base or os.path.splitext(os.path.basename(path))[0]
    rc, out, err = run("track", path, "-o", d, "--csv", *extra)
    if rc != 0:
        fail(f"track {path} {' '.join(extra)}: exit {rc}: {err.strip()}")
        return None, None
    with open(os.path.join(d, base + ".csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(d, base + ".json")) as f:
        report = json.load(f)
    return rows, report


def write(path, header, rows, fmt="{:.12f}", sep=","):
    with open(path, "w") as f:
        f.write(header + "\n")
        for r in rows:
            f.write(sep.join(fmt.format(v) if isinstance(v, float) else str(v) for v in r) + "\n")


A, C = 2.0, 0.5
KAPPA, TAU = A / (A * A + C * C), C / (A * A + C * C)


def helix(u):
    return (A * math.cos(u), A * math.sin(u), C * u)


def check_bars(what, rows, kappa, tau, skip=0):
    """Honest bars at every regular sample (skip: samples left out at each end)."""
    worst_k = worst_t = 0.0
    for i, r in enumerate(rows[skip:len(rows) - skip]):
        if r["degenerate"]:
            continue
        ek, et = abs(r["curvature"] - kappa), abs(r["torsion"] - tau)
        if ek > r["curvature_error"]:
            fail(f"{what}: sample {i + skip}: |kappa - {kappa}| = {ek:.3g} > bar {r['curvature_error']:.3g}")
            return
        if et > r["torsion_error"]:
            fail(f"{what}: sample {i + skip}: |tau - {tau}| = {et:.3g} > bar {r['torsion_error']:.3g}")
            return
        worst_k, worst_t = max(worst_k, ek), max(worst_t, et)
    return worst_k, worst_t


def case_xyz(d):
    # Clean: 9 decimals (rounding 5e-10 m) on 2000 samples of two turns,
    # parameter the chord length. The 9-decimal rounding limits kappa to
    # about 5e-10 / h^2 ~ 1e-6 with the minimal window (h = 0.0126 m); the
    # bars must cover the error and the error must be far below that scale.
    u = [4 * math.pi * i / 1999 for i in range(2000)]
    path = os.path.join(d, "helix.csv")
    write(path, "x,y,z", [helix(x) for x in u], "{:.9f}")
    for smooth in ("none", "auto"):
        rows, rep = track(path, "--smooth", smooth)
        if rows is None:
            continue
        w = check_bars(f"xyz --smooth {smooth}", rows, KAPPA, TAU)
        if w and not w[0] < 1e-4 * KAPPA:
            fail(f"xyz --smooth {smooth}: curvature error {w[0]:.3g} not below 1e-4 kappa")
        # Without time stamps the arc length: the chords of the points, or
        # where the fit smoothed, the chords of the first fit's positions.
        want = "fitted_chord_length" if rep["track"]["smoothed"] else "chord_length"
        if rep["track"]["parameter"] != want or rep["track"]["format"] != "xyz" or \
                rep["track"]["time_stamps"] != "no time stamps":
            fail(f"xyz --smooth {smooth}: report says {rep['track']}")
        if "g_vertical" in rows[0]:
            fail("xyz without time or --speed: no rider arrays expected")
    # Non-uniform time stamps (spacing varying by up to +-40%, seed 7) and
    # Gaussian noise of 1e-4 m: the bars still cover, the measured noise is
    # within a factor 2 of 1e-4, and the rider's speed |d p / dt| is the
    # helix's a sqrt(1 + (c/a)^2) du/dt with du/dt = 1 (u = t).
    rng = random.Random(7)
    t = [0.0]
    for _ in range(2999):
        t.append(t[-1] + 0.004 * (1 + 0.4 * (2 * rng.random() - 1)))
    sigma = 1e-4
    pts = [[x + rng.gauss(0, sigma) for x in helix(ti)] for ti in t]
    path = os.path.join(d, "noisy.csv")
    write(path, "t,x,y,z", [(ti, *p) for ti, p in zip(t, pts)], "{:.12f}")
    rows, rep = track(path)
    if rows is not None:
        check_bars("noisy, timed", rows, KAPPA, TAU)
        for k, level in enumerate(rep["track"]["noise"]):
            if not 0.5 * sigma <= level <= 2 * sigma:
                fail(f"noisy: measured noise[{k}] = {level:.3g}, want {sigma} within a factor 2")
        if not rep["track"]["smoothed"]:
            fail("noisy: auto should smooth")
        v = math.hypot(A, C)
        mid = rows[len(rows) // 2]
        if abs(mid["rider_speed"] - v) > 1e-3 * v:
            fail(f"noisy: rider speed {mid['rider_speed']} != {v}")


# WGS84
WA, WF = 6378137.0, 1 / 298.257223563
E2 = WF * (2 - WF)


def geodetic_to_ecef(lat, lon, h):
    la, lo = math.radians(lat), math.radians(lon)
    n = WA / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo),
            (n * (1 - E2) + h) * math.sin(la))


def ecef_to_geodetic(x, y, z):
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1 - E2))
    for _ in range(10):  # converges to rounding in 3-4 steps this near the surface
        n = WA / math.sqrt(1 - E2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(z, p * (1 - E2 * n / (n + h)))
    n = WA / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return math.degrees(lat), math.degrees(lon), p / math.cos(lat) - n


def enu_to_geodetic(e, n, u, lat0, lon0, h0):
    la, lo = math.radians(lat0), math.radians(lon0)
    x0 = geodetic_to_ecef(lat0, lon0, h0)
    east = (-math.sin(lo), math.cos(lo), 0)
    north = (-math.sin(la) * math.cos(lo), -math.sin(la) * math.sin(lo), math.cos(la))
    up = (math.cos(la) * math.cos(lo), math.cos(la) * math.sin(lo), math.sin(la))
    xyz = [x0[k] + e * east[k] + n * north[k] + u * up[k] for k in range(3)]
    return ecef_to_geodetic(*xyz)


def case_geodetic(d):
    # The helix (metres) in the east-north-up frame of (47.37, 8.54, 408),
    # written as lat, lon (13 decimals: 1e-13 deg = 1.1e-8 m) and h (9
    # decimals). The origin is the first point (2, 0, 0) east of it, so the
    # command's ENU coordinates are the helix shifted by (-2, 0, 0): the
    # same curvature and torsion. Heading: T = (-sin u, cos u, c/a)/w, psi =
    # u + 90 deg; pitch theta = -atan(c / a) = -14.036 deg; the local frame
    # at a point 2 m away is turned by 2 m / R = 3e-7 rad = 2e-5 deg from
    # the origin's, far below the 1e-3 deg allowed.
    lat0, lon0, h0 = 47.37, 8.54, 408.0
    u = [4 * math.pi * i / 1999 for i in range(2000)]
    rows = []
    for x in u:
        lat, lon, h = enu_to_geodetic(*helix(x), lat0, lon0, h0)
        rows.append((f"{lat:.13f}", f"{lon:.13f}", f"{h:.9f}"))
    path = os.path.join(d, "geo.csv")
    write(path, "lat,lon,h", rows, "{}")
    out, rep = track(path, "--smooth", "none")
    if out is None:
        return
    check_bars("geodetic", out, KAPPA, TAU)
    theta = -math.degrees(math.atan2(C, A))
    for i in (100, 700, 1500):
        psi = math.degrees(u[i]) + 90
        dpsi = (out[i]["heading"] - psi + 180) % 360 - 180
        if abs(dpsi) > 1e-3 or abs(out[i]["pitch"] - theta) > 1e-3 or abs(out[i]["roll"]) > 1e-3:
            fail(f"geodetic sample {i}: heading, pitch, roll = {out[i]['heading']}, "
                 f"{out[i]['pitch']}, {out[i]['roll']}; want {psi % 360 - 360 * (psi % 360 > 180)}, {theta}, 0")


def case_nl2(d):
    # A level circle of radius R = 20 m at height 10 m (NoLimits 2 is y-up:
    # (x, y, z)_nl2 = (x, z, -y) of frenetkit's), banked inwards by beta =
    # 30 deg: up = cos beta z + sin beta (towards the centre). Run with
    # --speed 15 (constant: the height does not change, no friction). The
    # centre is to the left of a counter-clockwise run.
    R, beta, v = 20.0, math.radians(30), 15.0
    rows = []
    for i in range(1500):
        u = 2 * math.pi * i / 1500
        p = (R * math.cos(u), R * math.sin(u), 10.0)
        front = (-math.sin(u), math.cos(u), 0.0)
        inward = (-math.cos(u), -math.sin(u), 0.0)
        up = tuple(math.cos(beta) * z + math.sin(beta) * w for z, w in zip((0, 0, 1), inward))
        left = tuple(up[(k + 1) % 3] * front[(k + 2) % 3] - up[(k + 2) % 3] * front[(k + 1) % 3]
                     for k in range(3))
        nl2 = lambda w: (w[0], w[2], -w[1])
        rows.append((i + 1, *nl2(p), *nl2(front), *nl2(left), *nl2(up)))
    path = os.path.join(d, "ring.nl2.csv")
    head = "\t".join('"%s"' % h for h in ("No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY",
                                          "FrontZ", "LeftX", "LeftY", "LeftZ", "UpX", "UpY", "UpZ"))
    write(path, head, rows, "{:.6f}", "\t")
    out, rep = track(path, "--speed", str(v), "--name", "ring", base="ring")
    if out is None:
        return
    # Samples far from the ends (the fits there are one-sided); six printed
    # decimals (5e-7 m) and the bars (asserted honest above for the curve)
    # make the g's good to ~1e-5; 1e-3 is the test's margin.
    q = v * v / (G * R)
    want_v = math.cos(beta) + q * math.sin(beta)
    want_l = q * math.cos(beta) - math.sin(beta)
    for r in out[200:-200]:
        if abs(r["g_vertical"] - want_v) > 1e-3 or abs(r["g_lateral"] - want_l) > 1e-3 or \
           abs(r["g_longitudinal"]) > 1e-3:
            fail(f"nl2: g = ({r['g_vertical']}, {r['g_lateral']}, {r['g_longitudinal']}), "
                 f"want ({want_v}, {want_l}, 0)")
            break
    check_bars("nl2", out, 1 / R, 0.0, skip=50)
    if rep["rider"]["mode"] != "energy":
        fail(f"nl2: rider mode {rep['rider']['mode']}")


BAD = [
    # (file text, extra arguments, stderr must contain)
    ("x,y,z\n0,0,0\n1,2\n", [], "BAD.csv:3:"),
    ("x,y,z\n0,0,0\n1,abc,2\n", [], "BAD.csv:3:"),
    ("lat,lon,h\n91,0,0\n", ["--format", "geodetic"], "BAD.csv:2:"),
    ("x,y,z\n0,0,0\n1,1,1\n", [], "BAD.csv"),  # too few points
    ("a,b,c\n0,0,0\n", [], "BAD.csv:1:"),  # header
    ("t,x,y,z\n" + "".join(f"{i if i != 5 else 3},{i},{i * i},{i ** 3}\n" for i in range(40)),
     ["--parameter", "time"], "BAD.csv:7: --parameter time: the time goes backwards"),  # time goes back
    ("x,y,z\n" + "".join(f"{i / 10},{(i / 10) ** 2},{(i / 10) ** 3}\n" for i in range(40)), [], ""),
]


def case_bad(d):
    for k, (text, extra, needle) in enumerate(BAD):
        src = os.path.join(d, "BAD.csv")
        with open(src, "w") as f:
            f.write(text)
        out = os.path.join(d, f"out{k}")
        rc, so, se = run("track", src, "-o", out, *extra)
        if k == len(BAD) - 1:  # not bad at all: a control that the others fail for their reason
            if rc != 0:
                fail(f"control table refused: {se.strip()}")
            continue
        if rc != 1 or needle not in se or se.count("\n") != 1 or so:
            fail(f"bad table {k}: exit {rc}, stderr {se!r}, want 1 and {needle!r}")
        if os.path.exists(out) and os.listdir(out):
            fail(f"bad table {k}: left {os.listdir(out)}")
    # a repeated point (line 42 repeats line 41): merged and reported, no
    # longer refused (track_fixes.h); the same table without it gives the
    # same curvature to the last digit
    src = os.path.join(d, "REP.csv")
    rows = "".join(f"{i / 10},{(i / 10) ** 2},{(i / 10) ** 3}\n" for i in range(40))
    with open(src, "w") as f:
        f.write("x,y,z\n" + rows + rows.splitlines()[-1] + "\n")
    rc, so, se = run("track", src, "-o", os.path.join(d, "rep"), "--csv")
    if rc != 0 or "1 repeated fix merged (first line 42, the same as line 41)" not in so:
        fail(f"repeated point: exit {rc}, {so!r} {se!r}")
    else:
        with open(os.path.join(d, "rep", "REP.json")) as f:
            tr = json.load(f)["track"]
        if tr["points"] != 40 or tr["points_read"] != 41 or \
                tr["fixes"]["repeated"] != {"count": 1, "first_line": 42, "ref_line": 41}:
            fail(f"repeated point: report {tr}")
        clean = os.path.join(d, "CLEAN.csv")
        with open(clean, "w") as f:
            f.write("x,y,z\n" + rows)
        a, _ = track(clean)
        with open(os.path.join(d, "rep", "REP.csv")) as f:
            b = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        if a is None or len(a) != len(b) or any(x["curvature"] != y["curvature"] for x, y in zip(a, b)):
            fail("repeated point: the merged table differs from the table without the repeat")
    # input that is not a table, or too large to hold, is refused on its
    # first bytes (issue 10): binary data by its NUL bytes (/dev/zero and
    # /dev/urandom would otherwise be read until memory runs out), a table
    # by its size: a sparse file of 10^12 bytes whose first 4096 are rows
    # of 6 bytes holds about 1.7e11 rows, which no machine's memory holds
    # at the ~1.4 kB per fix track needs (track_input.c)
    huge = os.path.join(d, "HUGE.csv")
    with open(huge, "w") as f:
        f.write("x,y,z\n" + "0,0,0\n" * 682)
        f.truncate(10 ** 12)
    for src, needle in (("/dev/zero", "a NUL byte at byte 1"), ("/dev/urandom", "a NUL byte"),
                        (huge, "more than the")):
        out = os.path.join(d, "out_big")
        rc, so, se = run("track", src, "-o", out)
        if rc != 1 or needle not in se or src not in se or se.count("\n") != 1 or so:
            fail(f"track {src}: exit {rc}, stderr {se!r}, want 1 and {needle!r}")
        if os.path.exists(out):
            fail(f"track {src}: left {out}")
    os.remove(huge)
    for args, needle in ((["--smooth", "wide"], "--smooth 'wide'"),
                         (["--format", "kml"], "--format 'kml'"),
                         (["--parameter", "speed"], "--parameter 'speed'"),
                         (["--origin", "95,0,0"], "latitude 95"),
                         (["--friction", "0.1"], "--friction needs --speed"),
                         (["--lift"], "--lift needs"),
                         ([], None)):
        rc, so, se = run("track", os.path.join(d, "missing.csv"), *args, "-o", os.path.join(d, "x"))
        if needle is None:
            if rc != 1 or "missing.csv" not in se:
                fail(f"missing file: exit {rc}, {se!r}")
        elif rc != 2 or needle not in se:
            fail(f"track {' '.join(args)}: exit {rc}, {se!r}, want 2 and {needle!r}")


def main():
    with tempfile.TemporaryDirectory() as d:
        for case in (case_xyz, case_geodetic, case_nl2, case_bad):
            case(d)
    rc, out, _ = run("track", "--help")
    if rc != 0 or "usage: frenetkit track" not in out:
        fail("track --help")
    return clitest.report("test_cmd_track")


if __name__ == "__main__":
    sys.exit(main())
