#!/usr/bin/python3
"""frenetkit track on GPX files, and the conventions of real logs
(track_fixes.h). Every file is written here from a curve known in closed
form, so each case has its truth:

  the helix (a cos u, a sin u, c u) in the east-north-up metres of its first
      point's frame (a = 40 m, c = 3 m, u = 0.1 rad a fix, 5 fixes a
      second: 20 m/s), converted to lat, lon, h by the closed forms of
      test_cmd_track.py (the same WGS84 conversion the CSV tests use):
      kappa = a / (a^2 + c^2), tau = c / (a^2 + c^2), and every sample's
      bar must cover them;
  invariances that need no truth: the same points as GPX 1.1, GPX 1.0, by
      any file name, or as a time,lat,lon,h CSV with the same texts, give the
      same curvature to the last bit (the readers round alike; the rest of
      the command is shared); a file with repeated fixes gives what the file
      without them gives (merged: the same rows remain);
  what the report must say (counts and first lines, written out here from
      the file's own line numbers), and that bad files are refused with one
      line FILE:LINE[:COLUMN]: ..., exit 1, nothing written.

usage: test_cmd_track_gpx.py FRENETKIT
"""
import csv
import json
import math
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run  # noqa: E402
import clitest  # noqa: E402
from test_cmd_track import enu_to_geodetic  # noqa: E402  (WGS84, closed forms)

A, C, DU, RATE = 40.0, 3.0, 0.1, 5.0
KAPPA, TAU = A / (A * A + C * C), C / (A * A + C * C)
LAT0, LON0, H0 = 47.3769, 8.5417, 408.0
T0 = 1777629600  # 2026-05-01T10:00:00Z
NS = {"1.1": "http://www.topografix.com/GPX/1/1", "1.0": "http://www.topografix.com/GPX/1/0"}


def iso(t):
    """t seconds after T0 as ISO 8601 with milliseconds (UTC)."""
    ms = round(t * 1000)
    s, ms = divmod(ms, 1000)
    m, s = divmod(s, 60)
    h, m = divmod(m, 60)
    return f"2026-05-01T{10 + h:02d}:{m:02d}:{s:02d}.{ms:03d}Z"


def helix_fixes(n, start=0):
    """n fixes of the helix from fix `start`: dicts lat, lon, ele, time (texts).
    The helix starts at (a, 0, 0) in the frame of (LAT0, LON0, H0)."""
    out = []
    for i in range(start, start + n):
        u = i * DU
        lat, lon, h = enu_to_geodetic(A * math.cos(u), A * math.sin(u), C * u, LAT0, LON0, H0)
        out.append({"lat": f"{lat:.11f}", "lon": f"{lon:.11f}", "ele": f"{h:.5f}",
                    "time": iso(i / RATE)})
    return out


def write_gpx(path, segments, version="1.1", kind="trk", name="helix"):
    """segments: lists of fixes (ele or time None: left out). One point a
    line; returns the line of each point, per segment."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<gpx version="{version}" creator="test_cmd_track_gpx" xmlns="{NS[version]}">',
             '<metadata><name>not the track</name></metadata>',
             '<wpt lat="47.3" lon="8.5"><name>a waypoint is not a point of the path</name></wpt>']
    where = []
    if kind == "trk":
        lines.append(f"<trk><name>{name}</name>")
    for seg in segments:
        lines.append("<trkseg>" if kind == "trk" else f"<rte><name>{name}</name>")
        pt = "trkpt" if kind == "trk" else "rtept"
        rows = []
        for f in seg:
            inner = ""
            if f.get("ele") is not None:
                inner += f"<ele>{f['ele']}</ele>"
            if f.get("time") is not None:
                inner += f"<time>{f['time']}</time>"
            lines.append(f'<{pt} lat="{f["lat"]}" lon="{f["lon"]}">{inner}</{pt}>')
            rows.append(len(lines))
        where.append(rows)
        lines.append("</trkseg>" if kind == "trk" else "</rte>")
    if kind == "trk":
        lines.append("</trk>")
    lines.append("</gpx>")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return where


WORK = None  # the folder of this run's files (main)


def track(path, *extra, name="t", expect=0):
    """Run track with --csv into a fresh folder: (stdout, {base: (rows,
    report)} for every report written, folder)."""
    d = tempfile.mkdtemp(dir=WORK)
    rc, out, err = run("track", path, "-o", d, "--name", name, "--csv", *extra)
    if rc != expect:
        fail(f"track {os.path.basename(path)} {' '.join(extra)}: exit {rc}, want {expect}: "
             f"{err.strip()}")
        return out, None, d
    sets = {}
    for fn in sorted(os.listdir(d)):
        if fn.endswith(".json"):
            base = fn[:-5]
            with open(os.path.join(d, base + ".csv")) as f:
                rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
            with open(os.path.join(d, fn)) as f:
                sets[base] = (rows, json.load(f))
    return out, sets, d


def check_bars(what, rows, kappa=KAPPA, tau=TAU, tol_rel=None):
    """Every frame's bar covers the truth; with tol_rel also the error is
    below tol_rel kappa (independent of the bars)."""
    worst = 0.0
    for i, r in enumerate(rows):
        if r["degenerate"]:
            continue
        ek, et = abs(r["curvature"] - kappa), abs(r["torsion"] - tau)
        if ek > r["curvature_error"] or et > r["torsion_error"]:
            fail(f"{what}: sample {i}: kappa {r['curvature']} +- {r['curvature_error']:.3g}, "
                 f"tau {r['torsion']} +- {r['torsion_error']:.3g}; truth {kappa}, {tau}")
            return
        worst = max(worst, ek)
    if sum(1 for r in rows if not r["degenerate"]) < len(rows) // 2:
        fail(f"{what}: fewer than half of the samples have a frame")
    if tol_rel is not None and not worst <= tol_rel * kappa:
        fail(f"{what}: curvature error {worst:.3g} above {tol_rel:g} kappa")


def curvature(sets, base="t"):
    return [r["curvature"] for r in sets[base][0]]


def only(sets, base="t"):
    if sets is None or list(sets) != [base]:
        fail(f"want exactly one output set {base}, got {list(sets or {})}")
        return None
    return sets[base]


def refused(path, needle, *extra):
    """One line on stderr containing needle, exit 1, nothing on stdout,
    nothing written."""
    d = tempfile.mkdtemp(dir=WORK)
    rc, out, err = run("track", path, "-o", os.path.join(d, "out"), *extra)
    if rc != 1 or needle not in err or err.count("\n") != 1 or out:
        fail(f"{os.path.basename(path)} {' '.join(extra)}: exit {rc}, stderr {err!r}, "
             f"want 1 and {needle!r}")
    if os.path.exists(os.path.join(d, "out")) and os.listdir(os.path.join(d, "out")):
        fail(f"{os.path.basename(path)}: left {os.listdir(os.path.join(d, 'out'))}")


N = 400


def case_versions_and_names(d):
    """GPX 1.1 and 1.0, named .gpx, .xml, nothing, or .csv with --format
    gpx: the same curvature; the bars cover the truth; the report says gpx."""
    fixes = helix_fixes(N)
    ref = None
    for version, fn, extra in (("1.1", "h11.gpx", ()), ("1.0", "h10.gpx", ()),
                               ("1.1", "h11.xml", ()), ("1.1", "h11", ()),
                               ("1.1", "h11.csv", ("--format", "gpx"))):
        path = os.path.join(d, fn)
        write_gpx(path, [fixes], version)
        out, sets, _ = track(path, *extra)
        s = only(sets)
        if s is None:
            continue
        rows, rep = s
        tr = rep["track"]
        if tr["format"] != "gpx" or tr["gpx"]["version"] != version or \
                tr["gpx"]["segments"] != 1 or tr["parameter"] != "time" or tr["points"] != N:
            fail(f"{fn}: track section {tr}")
        if f"{N} points (gpx {version}, trk 1 'helix' trkseg 1), parameter time" not in out:
            fail(f"{fn}: summary {out!r}")
        if ref is None:
            ref = curvature(sets)
            check_bars(fn, rows, tol_rel=1e-3)
            # the speed from the time stamps: a sqrt(1 + (c/a)^2) du/dt
            v = math.hypot(A, C) * DU * RATE
            mid = rows[N // 2]
            if abs(mid["rider_speed"] - v) > 1e-4 * v:
                fail(f"{fn}: speed {mid['rider_speed']}, want {v}")
        elif curvature(sets) != ref:
            fail(f"{fn}: curvature differs from h11.gpx")
    return ref


def case_csv_invariance(d, ref):
    """The same texts as a time,lat,lon,h CSV (ISO 8601 times): the same
    doubles, the same curvature to the last bit."""
    fixes = helix_fixes(N)
    path = os.path.join(d, "h.csv")
    with open(path, "w") as f:
        f.write("time,lat,lon,h\n")
        for x in fixes:
            f.write(f"{x['time']},{x['lat']},{x['lon']},{x['ele']}\n")
    out, sets, _ = track(path)
    s = only(sets)
    if s and ref is not None and curvature(sets) != ref:
        fail("CSV and GPX of the same fixes: different curvature")
    if s and s[1]["track"]["format"] != "geodetic":
        fail(f"csv: format {s[1]['track']['format']}")


def case_segments(d):
    """Two trksegs: two curves, NAME and NAME_2, each its own files and
    report, at one origin (the first fix of the file); a rte alone too."""
    first, second = helix_fixes(200), helix_fixes(250, start=230)
    path = os.path.join(d, "two.gpx")
    where = write_gpx(path, [first, second])
    out, sets, folder = track(path)
    if sets is None:
        return
    if sorted(sets) != ["t", "t_2"]:
        fail(f"two segments: output sets {sorted(sets)}")
        return
    for base, n, seg, lines in (("t", 200, 1, where[0]), ("t_2", 250, 2, where[1])):
        rows, rep = sets[base]
        tr = rep["track"]
        if tr["points"] != n or tr["gpx"]["segment"] != seg or tr["gpx"]["segments"] != 2 or \
                tr["gpx"]["trkseg"] != seg or tr["gpx"]["name"] != "helix":
            fail(f"segment {seg}: {tr}")
        check_bars(f"segment {seg}", rows, tol_rel=2e-3)
        if tr["origin"] != sets["t"][1]["track"]["origin"]:
            fail("two segments: different origins")
        if f"{n} points (gpx 1.1, segment {seg} of 2, trk 1 'helix' trkseg {seg})" not in out:
            fail(f"segment {seg}: summary {out!r}")
    for fn in ("t.vtp", "t_tube.vtp", "t_2.vtp", "t_2_tube.vtp", "t_2.csv"):
        if not os.path.exists(os.path.join(folder, fn)):
            fail(f"two segments: {fn} not written")
    # Both in one frame: segment 2's first point is the helix at fix 230,
    # (a cos 23, a sin 23, 23 c) less the origin (a, 0, 0).
    r0 = sets["t_2"][0][0]
    u = 230 * DU
    want = (A * math.cos(u) - A, A * math.sin(u), C * u)
    got = (r0["x"], r0["y"], r0["z"]) if "x" in r0 else None
    if got is not None and max(abs(g - w) for g, w in zip(got, want)) > 1e-3:
        fail(f"segment 2 starts at {got}, want {want}")
    # A route is a segment too.
    path = os.path.join(d, "route.gpx")
    write_gpx(path, [first], kind="rte")
    out, sets, _ = track(path)
    s = only(sets)
    if s and (s[1]["track"]["gpx"]["kind"] != "rte" or "rte 1 'helix'" not in out):
        fail(f"route: {s[1]['track']} {out!r}")


def case_repeated(d, ref):
    """Fixes written twice (the same time and place): merged, counted, the
    first named with the line it repeats; the curvature is that of the file
    without them. A fix at the same time elsewhere: dropped, named."""
    fixes = helix_fixes(N)
    dup = []
    for i, x in enumerate(fixes):
        dup.append(x)
        if i in (50, 51, 300):
            dup.append(dict(x))
    path = os.path.join(d, "rep.gpx")
    where = write_gpx(path, [dup])[0]
    out, sets, _ = track(path)
    s = only(sets)
    if s:
        fx = s[1]["track"]["fixes"]
        # fix 50 is on where[50]; its repeat on where[51]
        want = {"count": 3, "first_line": where[51], "ref_line": where[50]}
        if fx["repeated"] != want or s[1]["track"]["points_read"] != N + 3 or \
                s[1]["track"]["points"] != N:
            fail(f"repeated: {fx}, want {want}")
        if f"3 repeated fixes merged (first line {where[51]}, the same as line {where[50]})" \
                not in out or f"{N} of {N + 3} points" not in out:
            fail(f"repeated: summary {out!r}")
        if ref is not None and curvature(sets) != ref:
            fail("repeated: curvature differs from the file without the repeats")
    # the same time, another place: fix 100's time on a point 3 m east
    other = list(fixes)
    moved = dict(fixes[100])
    moved["lon"] = f"{float(moved['lon']) + 4e-5:.11f}"
    other.insert(101, moved)
    path = os.path.join(d, "same_time.gpx")
    where = write_gpx(path, [other])[0]
    out, sets, _ = track(path)
    s = only(sets)
    if s:
        fx = s[1]["track"]["fixes"]
        if fx["same_time"] != {"count": 1, "first_line": where[101], "ref_line": where[100]}:
            fail(f"same time: {fx}")
        if f"1 fix at the time of another, elsewhere, dropped (first line {where[101]}, " \
                f"the time of line {where[100]})" not in out:
            fail(f"same time: summary {out!r}")
        if ref is not None and curvature(sets) != ref:
            fail("same time: curvature differs from the file without the extra fix")


def case_placeholder_time(d):
    """Every time stamp the same date (a receiver's placeholder): the arc
    length, said so; the bars still cover the truth (the helix's curvature
    does not depend on the parameter). --parameter time refuses it."""
    fixes = helix_fixes(N)
    for x in fixes:
        x["time"] = "2000-01-01T00:00:00Z"
    fixes.insert(11, dict(fixes[10]))  # a repeat: equal times, one place
    path = os.path.join(d, "placeholder.gpx")
    where = write_gpx(path, [fixes])[0]
    out, sets, _ = track(path)
    s = only(sets)
    if s:
        tr = s[1]["track"]
        if tr["time_stamps"] != "time stamps all equal" or \
                tr["parameter"] not in ("chord_length", "fitted_chord_length") or \
                tr["fixes"]["time_equal"] != 946684800 or tr["fixes"]["repeated"]["count"] != 1:
            fail(f"placeholder: {tr}")
        if "the arc length: the time stamps are all equal, 946684800 s " \
           "(2000-01-01T00:00:00Z): they carry no information" not in out:
            fail(f"placeholder: summary {out!r}")
        if "g_vertical" in s[0][0]:
            fail("placeholder: no rider without time or --speed")
        check_bars("placeholder", s[0], tol_rel=1e-3)
    refused(path, f"{os.path.basename(path)}: --parameter time: the time stamps are all equal",
            "--parameter", "time")
    # --parameter arclength on good times: set aside, said so
    path = os.path.join(d, "asked.gpx")
    write_gpx(path, [helix_fixes(N)])
    out, sets, _ = track(path, "--parameter", "arclength")
    s = only(sets)
    if s and (s[1]["track"]["parameter"] == "time" or
              "--parameter arclength: the time stamps are set aside" not in out):
        fail(f"--parameter arclength: {s[1]['track']} {out!r}")
    if s:
        check_bars("--parameter arclength", s[0], tol_rel=1e-3)
    # time going backwards (fix 200 given fix 150's time), and missing on some
    for what, edit, needle in (
            ("backwards", lambda f: f[200].update(time=f[150]["time"]),
             lambda w: f"the time goes backwards at 1 fix (first line {w[200]}, "
                       f"before line {w[199]}'s time)"),
            ("missing", lambda f: [f[k].update(time=None) for k in (30, 31, 90)],
             lambda w: f"3 fixes have no time stamp (first line {w[30]})")):
        fixes = helix_fixes(N)
        edit(fixes)
        path = os.path.join(d, what + ".gpx")
        where = write_gpx(path, [fixes])[0]
        needle = needle(where)
        out, sets, _ = track(path)
        s = only(sets)
        if s and ("the arc length: " + needle not in out or s[1]["track"]["parameter"] == "time"):
            fail(f"{what}: {s[1]['track']} {out!r}")
        if s:
            check_bars(what, s[0], tol_rel=1e-3)
        line = where[200] if what == "backwards" else where[30]
        refused(path, f"{os.path.basename(path)}:{line}: --parameter time: ", "--parameter", "time")


def case_heights(d):
    """Missing ele on some points: those dropped, counted, first named; the
    rest still on the helix. No ele anywhere: h = 0, a flat track."""
    fixes = helix_fixes(N)
    for k in (7, 8, 222):
        fixes[k]["ele"] = None
    path = os.path.join(d, "some_ele.gpx")
    where = write_gpx(path, [fixes])[0]
    out, sets, _ = track(path)
    s = only(sets)
    if s:
        fx = s[1]["track"]["fixes"]
        if fx["no_height"] != {"count": 3, "first_line": where[7], "ref_line": None} or fx["flat"]:
            fail(f"some ele: {fx}")
        if f"3 fixes without a height dropped (first line {where[7]})" not in out:
            fail(f"some ele: summary {out!r}")
        check_bars("some ele", s[0], tol_rel=1e-3)
    # A level circle of radius 60 m (u = 0.05 rad a fix) without any ele:
    # flat, h = 0 on the ellipsoid. Its curvature is 1/R to the ellipsoid's
    # sag over the circle ((2 R)^2 / (2 R_earth) = 1.1e-3 m below the first
    # point's tangent plane: 2e-5 relative).
    R = 60.0
    circle = []
    for i in range(600):
        u = 0.05 * i
        lat, lon, _ = enu_to_geodetic(R * math.cos(u), R * math.sin(u), 0.0, LAT0, LON0, 0.0)
        circle.append({"lat": f"{lat:.11f}", "lon": f"{lon:.11f}", "ele": None,
                       "time": iso(i / RATE)})
    path = os.path.join(d, "flat.gpx")
    write_gpx(path, [circle])
    out, sets, _ = track(path)
    s = only(sets)
    if s:
        if not s[1]["track"]["fixes"]["flat"] or "no heights: a flat track (h = 0)" not in out:
            fail(f"flat: {s[1]['track']} {out!r}")
        for r in s[0][10:-10]:
            if r["degenerate"] or abs(r["curvature"] * R - 1) > 1e-3 or abs(r["z"]) > 2e-3:
                fail(f"flat: kappa {r['curvature']}, z {r['z']}; want {1 / R}, 0")
                break


def case_fitted_arclength(d):
    """--parameter arclength on noisy points is the chord length of the
    first fit's positions, not of the points: against the same points with
    their own chord length given as the parameter (a t column), it must
    give frames at more samples, tighter bars, and still cover the truth.
    Helix a = 2, c = 0.5, 3000 points over four turns (spacing 0.017), noise
    0.01 per coordinate (seed 5). Measured when written: 2922 against 1668
    samples with a frame, median bar 0.107 against 0.324, median error
    0.0094 against 0.022."""
    import random
    a, c = 2.0, 0.5
    rng = random.Random(5)
    n, sigma = 3000, 0.01
    pts = []
    for i in range(n):
        u = 8 * math.pi * i / (n - 1)
        pts.append((a * math.cos(u) + rng.gauss(0, sigma), a * math.sin(u) + rng.gauss(0, sigma),
                    c * u + rng.gauss(0, sigma)))
    chord = [0.0]
    for i in range(1, n):
        chord.append(chord[-1] + math.dist(pts[i], pts[i - 1]))
    fitted, raw = os.path.join(d, "noisy.csv"), os.path.join(d, "noisy_chords.csv")
    with open(fitted, "w") as f:
        f.write("x,y,z\n" + "".join("%.12f,%.12f,%.12f\n" % p for p in pts))
    with open(raw, "w") as f:
        f.write("t,x,y,z\n" + "".join("%.15f,%.12f,%.12f,%.12f\n" % (t, *p)
                                        for t, p in zip(chord, pts)))
    got = {}
    for path in (fitted, raw):
        _, sets, _ = track(path)
        s = only(sets)
        if s is None:
            return
        kappa, tau = a / (a * a + c * c), c / (a * a + c * c)
        check_bars(os.path.basename(path), s[0], kappa, tau)
        regular = [r for r in s[0] if not r["degenerate"]]
        bars = sorted(r["curvature_error"] for r in regular)
        got[path] = (len(regular), bars[len(bars) // 2] if bars else math.inf,
                     s[1]["track"]["parameter"])
    if got[fitted][2] != "fitted_chord_length":
        fail(f"noisy: parameter {got[fitted][2]}")
    # Margins well inside the measured gap (1.75x the frames, 1/3 of the
    # bar), so that a better differentiation of both leaves the test valid.
    if not (got[fitted][0] >= got[raw][0] and got[fitted][1] < 0.8 * got[raw][1]):
        fail(f"noisy: fitted chords {got[fitted][:2]} (frames, median bar) not clearly better "
             f"than the points' chords {got[raw][:2]}")


def case_bad(d):
    """One line FILE:LINE[:COLUMN]: what is wrong, exit 1, nothing written."""
    head = f'<?xml version="1.0"?>\n<gpx version="1.1" xmlns="{NS["1.1"]}">\n'
    cases = [
        ("nopoints.gpx", head + '<wpt lat="1" lon="2"/>\n<trk><trkseg></trkseg></trk>\n</gpx>\n',
         "nopoints.gpx: no track or route points (1 waypoint is not a track)"),
        ("broken.gpx", head + '<trk><trkseg>\n<trkpt lat="1" lon="2"></trk>\n</gpx>\n',
         "broken.gpx:4:26: mismatched tag"),
        ("lat.gpx", head + '<trk><trkseg>\n<trkpt lat="91" lon="2"/>\n</trkseg></trk></gpx>\n',
         "lat.gpx:4:1: trkpt lat '91' is outside [-90, 90]"),
        ("kml.xml", '<?xml version="1.0"?>\n<kml xmlns="http://www.opengis.net/kml/2.2"/>\n',
         "kml.xml: not a GPX file"),
    ]
    for fn, text, needle in cases:
        path = os.path.join(d, fn)
        with open(path, "w") as f:
            f.write(text)
        refused(path, needle)
    # A second segment too short for the window: the whole file refused,
    # the first segment not written either.
    path = os.path.join(d, "short.gpx")
    where = write_gpx(path, [helix_fixes(100), helix_fixes(5, start=120)])
    refused(path, f"short.gpx:{where[1][0]}: segment 2 of 2: 5 points, at least")
    # Repeats leave too few points: said so.
    path = os.path.join(d, "few.gpx")
    fixes = helix_fixes(21)
    write_gpx(path, [fixes + [dict(fixes[-1])] * 3])
    refused(path, "few.gpx: 21 points left after merging and dropping, at least 22 needed")
    # A CSV table is not taken for GPX, and --format gpx on it is an XML error.
    path = os.path.join(d, "table.gpx")
    with open(path, "w") as f:
        f.write("x,y,z\n1,2,3\n")
    refused(path, "table.gpx:1: the header", "--format", "geodetic")
    refused(path, "table.gpx:1:1: syntax error", "--format", "gpx")


def main():
    global WORK
    d = WORK = tempfile.mkdtemp()
    try:
        ref = case_versions_and_names(d)
        case_csv_invariance(d, ref)
        case_segments(d)
        case_repeated(d, ref)
        case_placeholder_time(d)
        case_heights(d)
        case_fitted_arclength(d)
        case_bad(d)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return clitest.report("test_cmd_track_gpx")


if __name__ == "__main__":
    sys.exit(main())
