#!/usr/bin/python3
"""frenetkit track --vehicle coaster|ground|aircraft|auto, and the "ground"
report (issue 10). Each case writes a track whose motion is known in closed
form, in east-north-up metres of the origin O = (47.3769, 8.5417, 408),
converted to latitude, longitude and height by tests/gps/gps_synth.py's
WGS84 closed form and iteration (no frenetkit, no GeographicLib) and read
back by the command with --origin O, so that its x, y, z are the truth's:

  turn: a level circle of radius R = 80 m at v = 15 m/s, 5 Hz. A ground
      vehicle (the default on a geodetic track) feels the unbanked turn:
      g_lateral = v^2 / (R g) = 0.28680 g, g_vertical = 1; the tightest
      radius is R, the grade 0, no stop. As a coaster (no up vectors in a
      geodetic file: banked) and as an aircraft (coordinated flight,
      section 23.6) the bank takes the lateral force away: g_lateral = 0,
      g_vertical = sqrt(1 + q^2), q = v^2 / (g R); no "ground" section.
  hill: a helix climbing at a constant grade G = 6 % (horizontal radius
      Rh = 150 m, so the 3D radius of curvature is Rh (1 + G^2)), driven at
      10 m/s (3D) with a stop: quintic smootherstep ramps of 4 s down to
      rest and up again around a dwell of D = 12 s from t = 14 s. Ground
      report: speed max 10 m/s, the mean over the moving samples, grade
      +6 %, radius Rh (1 + G^2), lateral g (v cos a)^2 / (Rh g), the largest
      longitudinal g a(t) / g + sin a (a ramp's peak plus gravity's share
      on the grade, a = atan G), and exactly one stop whose bounds hold the
      dwell.
  ring: a NoLimits 2 file, a level circle of radius 20 m banked 30 deg by
      its up vectors, at 15 m/s from energy: the coaster (auto) rides the
      file's bank, the aircraft ignores it (lateral 0), the ground vehicle
      feels the unbanked turn (lateral q, vertical 1).
  wall: an xyz track that turns from level to straight up: --vehicle ground
      is refused (exit 1) in one line naming the sample where the tangent
      is vertical, since a road has no up there; the coaster rides it.
  bad values: --vehicle boat (and a missing value) is one line on stderr,
      exit 2, nothing written, as is a vehicle without rider physics (no
      --speed, no time stamps); the help documents the option and its
      default. analyze takes the option too (auto: the coaster).

Every ground value is checked twice: against the truth within the report's
own bar (the bar is honest) and within a tolerance derived here (the value
is right), STYLE.md "A check graded by the thing it checks cannot fail".

Tolerances. The files carry 12 decimals of a degree (<= 5.6e-8 m of
rounding) and 6 of a metre in h (5e-7 m). The fits (order 2: degree 4 on
2k + 1 samples, h = 0.2 s) have derivative weights with sum |w| <= 6 / h^m
(1.5 / h and 5.3 / h^2 for the minimal 5-sample window, less for wider
ones), so rounding moves a velocity by <= 6 * 5e-7 / 0.2 = 1.5e-5 m/s and
an acceleration by <= 6 * 5e-7 / 0.04 = 7.5e-5 m/s^2 = 7.6e-6 g. The fit's
truncation on the centred second derivative is ~ 2 k^6 h^4 / 720 |x^(6)|:
for the circle |x^(6)| = v^6 / R^5 = 3.5e-3 m/s^6, 7e-5 g for k up to 6;
so TOL_G = 1e-4 g and, as dR / R = dg / g_lateral, TOL_R_TURN = 0.03 m. On
the hill the ramps' s(t) has s^(6) = 720 v / Tr^5 = 7.0 m/s^6, which gives
0.013 g for k up to 4 (TOL_G_LONG = 0.015 g) at a ramp's peak; the cruise
(the speed, grade, radius and lateral extremes are there) is a helix at
constant speed with |x^(6)| ~ 1e-5 m/s^6, leaving rounding: TOL_V =
1e-4 m/s, TOL_GRADE = 1e-3 % (dG = dv_z / v), TOL_R_HILL = 0.05 m. A stop
here is "the speed zero within its bar", which includes the ends of the
ramps where v = 10 v tau^3 (tau the time to rest / Tr) is below the bar:
for a bar up to 0.01 m/s (the reported ones are ~1e-4 m/s) tau <= 0.046,
so the run may outlast the dwell by 2 Tr tau = 0.37 s: TOL_STOP = 0.4 s.

usage: test_cmd_track_vehicle.py FRENETKIT
"""
import json
import math
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "gps"))
from clitest import fail, near, run  # noqa: E402
import clitest  # noqa: E402
import gps_synth  # noqa: E402

G0 = 9.80665
ORIGIN = (47.3769, 8.5417, 408.0)
ORIGIN_ARG = ["--origin", "47.3769,8.5417,408"]
RATE = 5.0
TOL_G = 1e-4
TOL_R_TURN = 0.03
TOL_G_LONG = 0.015
TOL_V = 1e-4
TOL_GRADE = 1e-3
TOL_R_HILL = 0.05
TOL_STOP = 0.4


def write_geodetic(path, t, east, north, up):
    lat, lon, h = gps_synth.enu_to_geodetic(east, north, up, ORIGIN)
    with open(path, "w") as f:
        f.write("time,lat,lon,h\n")
        for k in range(len(t)):
            f.write(f"{t[k]:.3f},{lat[k]:.12f},{lon[k]:.12f},{h[k]:.6f}\n")


def track(path, out_dir, *args, name="trip"):
    """(stdout, report) of a successful run, or (None, None) after a failure."""
    rc, out, err = run("track", path, "-o", out_dir, "--name", name, *args)
    if rc != 0:
        fail(f"track {os.path.basename(path)} {' '.join(args)}: exit {rc}: {err.strip()!r}")
        return None, None
    with open(os.path.join(out_dir, name + ".json")) as f:
        return out, json.load(f)


def within(what, x, want, tol):
    """x = {value, error}: want within the reported bar and within tol."""
    if x["value"] is None or x["error"] is None:
        fail(f"{what}: value {x['value']}, error {x['error']}: want {want}")
        return
    if not abs(x["value"] - want) <= x["error"]:
        fail(f"{what} = {x['value']!r} +- {x['error']:.3g}: its bar misses the truth {want!r} "
             f"(off by {x['value'] - want:.3g})")
    near(what, x["value"], want, tol)


def vehicle_is(what, rep, used, option, up):
    r = rep["rider"]
    got = (r.get("vehicle"), r.get("vehicle_option"), r.get("up"))
    if got != (used, option, up):
        fail(f"{what}: rider vehicle, vehicle_option, up = {got}, want {(used, option, up)}")
    if ("ground" in rep) != (used == "ground"):
        fail(f"{what}: a ground section {'missing' if used == 'ground' else 'not expected'}")


# ---- turn ------------------------------------------------------------------

def case_turn(d):
    R, v = 80.0, 15.0
    w = v / R
    t = [k / RATE for k in range(int(1.25 * 2 * math.pi / w * RATE) + 1)]
    path = os.path.join(d, "turn.csv")
    write_geodetic(path, t, [R * math.sin(w * x) for x in t],
                   [R - R * math.cos(w * x) for x in t], [0.0] * len(t))
    q = v * v / (G0 * R)

    out, rep = track(path, os.path.join(d, "turn"), *ORIGIN_ARG)
    if rep is None:
        return
    vehicle_is("turn (auto)", rep, "ground", "auto", "road")
    if "vehicle         ground" not in out or "auto: a geodetic track" not in out:
        fail(f"turn: the summary does not say the vehicle is ground by default:\n{out}")
    g = rep["ground"]
    within("turn ground lateral_g", g["lateral_g"], q, TOL_G)  # a left turn: > 0
    within("turn rider g_vertical_max", rep["rider"]["g_vertical_max"], 1.0, TOL_G)
    rad = g["tightest_radius"]
    within("turn tightest radius", {"value": rad["radius"], "error": rad["error"]}, R, TOL_R_TURN)
    if not rad["range"][0] <= R <= rad["range"][1]:
        fail(f"turn: R = {R} outside the radius's range {rad['range']}")
    if rad["lat"] is None or abs(rad["lat"] - ORIGIN[0]) > 0.01:
        fail(f"turn: the tightest radius's latitude {rad['lat']}")
    within("turn speed max", g["speed"]["max"], v, TOL_V)
    within("turn speed mean", g["speed"]["mean"], v, TOL_V)
    within("turn grade max", g["grade_percent"]["max"], 0.0, TOL_GRADE)
    within("turn grade min", g["grade_percent"]["min"], 0.0, TOL_GRADE)
    if g["stops"] or "stops           none" not in out:
        fail(f"turn: stops {g['stops']} on a circle at constant speed")
    for line in ("tightest turn   R = 80.0 m", "lateral g       +0.287 g (turning left)"):
        if line not in out:
            fail(f"turn: summary without {line!r}:\n{out}")

    # banked: the coaster (no up vectors in a geodetic file) and the aircraft
    for vehicle in ("coaster", "aircraft"):
        out, rep = track(path, os.path.join(d, "turn_" + vehicle), *ORIGIN_ARG,
                         "--vehicle", vehicle)
        if rep is None:
            continue
        vehicle_is(f"turn {vehicle}", rep, vehicle, vehicle, "banked")
        r = rep["rider"]
        for side in ("max", "min"):
            # the bank puts up along f_perp: lateral 0 to rounding
            near(f"turn {vehicle} g_lateral_{side}", r[f"g_lateral_{side}"]["value"], 0.0, 1e-9)
            within(f"turn {vehicle} g_vertical_{side}", r[f"g_vertical_{side}"],
                   math.sqrt(1 + q * q), TOL_G)


# ---- hill with a stop ------------------------------------------------------

class Hill:
    """The hill's motion: arclength s(t), speed v(t), acceleration a(t)."""
    G, V, TC, TR, D, RH = 0.06, 10.0, 10.0, 4.0, 12.0, 150.0

    @staticmethod
    def S(x):   # smootherstep
        return x ** 3 * (10 - 15 * x + 6 * x * x)

    @staticmethod
    def Si(x):  # its integral from 0
        return x ** 4 * (2.5 - 3 * x + x * x)

    @staticmethod
    def dS(x):
        return 30 * x * x * (1 - x) ** 2

    def phase(self, t):
        """(kind, tau, s at the phase's start)."""
        v, tc, tr, dd = self.V, self.TC, self.TR, self.D
        s0 = v * tc
        s1 = s0 + v * tr / 2
        s2 = s1 + v * tr / 2
        if t <= tc:
            return "cruise", t, 0.0
        if t <= tc + tr:
            return "down", (t - tc) / tr, s0
        if t <= tc + tr + dd:
            return "dwell", 0.0, s1
        if t <= tc + 2 * tr + dd:
            return "up", (t - tc - tr - dd) / tr, s1
        return "cruise", t - tc - 2 * tr - dd, s2

    def s(self, t):
        kind, x, s0 = self.phase(t)
        v, tr = self.V, self.TR
        return {"cruise": lambda: s0 + v * x, "down": lambda: s0 + v * tr * (x - self.Si(x)),
                "dwell": lambda: s0, "up": lambda: s0 + v * tr * self.Si(x)}[kind]()

    def v(self, t):
        kind, x, _ = self.phase(t)
        return {"cruise": self.V, "down": self.V * (1 - self.S(x)), "dwell": 0.0,
                "up": self.V * self.S(x)}[kind]

    def a(self, t):
        kind, x, _ = self.phase(t)
        return {"cruise": 0.0, "down": -self.V * self.dS(x) / self.TR, "dwell": 0.0,
                "up": self.V * self.dS(x) / self.TR}[kind]

    def duration(self):
        return 2 * self.TC + 2 * self.TR + self.D


def case_hill(d):
    h = Hill()
    c = 1 / math.sqrt(1 + h.G * h.G)   # cos of the climb angle
    t = [k / RATE for k in range(int(h.duration() * RATE) + 1)]
    sh = [h.s(x) * c for x in t]       # horizontal arclength
    path = os.path.join(d, "hill.csv")
    write_geodetic(path, t, [h.RH * math.sin(u / h.RH) for u in sh],
                   [h.RH - h.RH * math.cos(u / h.RH) for u in sh], [u * h.G for u in sh])
    out, rep = track(path, os.path.join(d, "hill"), *ORIGIN_ARG)
    if rep is None:
        return
    vehicle_is("hill (auto)", rep, "ground", "auto", "road")
    g = rep["ground"]
    within("hill speed max", g["speed"]["max"], h.V, TOL_V)
    within("hill grade max", g["grade_percent"]["max"], 100 * h.G, TOL_GRADE)
    within("hill grade min", g["grade_percent"]["min"], 100 * h.G, TOL_GRADE)
    rad = g["tightest_radius"]
    within("hill tightest radius", {"value": rad["radius"], "error": rad["error"]},
           h.RH * (1 + h.G * h.G), TOL_R_HILL)
    lat = g["lateral_g"]
    if lat["t"] is not None:
        within("hill lateral_g", lat, (h.v(lat["t"]) * c) ** 2 / (h.RH * G0), TOL_G)
    lon = g["longitudinal_g"]
    if lon["t"] is not None:
        # the largest is the start's ramp peak, 1.875 V / Tr / g + sin a
        within("hill longitudinal_g", lon, h.a(lon["t"]) / G0 + h.G * c, TOL_G_LONG)
        near("hill longitudinal_g at the ramp's peak", lon["t"], h.TC + 1.5 * h.TR + h.D,
             1 / RATE)

    stops = g["stops"]
    t_rest0, t_rest1 = h.TC + h.TR, h.TC + h.TR + h.D
    if len(stops) != 1:
        fail(f"hill: {len(stops)} stops, want 1: {stops}")
    else:
        s = stops[0]
        inside = [k for k, x in enumerate(t) if t_rest0 <= x <= t_rest1]
        if not (s["first_sample"] <= inside[0] and inside[-1] <= s["last_sample"]):
            fail(f"hill: the stop's samples {s['first_sample']}..{s['last_sample']} do not "
                 f"cover the dwell's {inside[0]}..{inside[-1]}")
        if s["at_start"] or s["at_end"]:
            fail(f"hill: the stop is marked at an end of the log: {s}")
        st, du = s["start"], s["duration"]
        if not st["value"] - st["error"] - TOL_STOP <= t_rest0 <= st["value"] + st["error"]:
            fail(f"hill: the stop starts at {st}, the dwell at {t_rest0}")
        if not du["value"] - du["error"] - TOL_STOP <= h.D <= du["value"] + du["error"]:
            fail(f"hill: the stop lasts {du}, the dwell {h.D}")
        if s["lat"] is None or s["lon"] is None:
            fail(f"hill: the stop has no position: {s}")
        # the mean over the moving samples: those outside the stop
        moving = [k for k in range(len(t)) if not s["first_sample"] <= k <= s["last_sample"]]
        if g["speed"]["moving_samples"] != len(moving):
            fail(f"hill: {g['speed']['moving_samples']} moving samples, want {len(moving)}")
        within("hill speed mean", g["speed"]["mean"],
               sum(h.v(t[k]) for k in moving) / len(moving), TOL_V)
    if "  stops           1 (the speed zero within its bar):" not in out:
        fail(f"hill: the summary does not list the stop:\n{out}")
    if "  grade           steepest climb +6.00 %" not in out:
        fail(f"hill: the summary's grade line:\n{out}")


# ---- a NoLimits 2 ring: the file's bank, ignored, or the road's -------------

def case_ring(d):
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

        def nl2(w):  # NoLimits 2 is y-up: (x, y, z)_nl2 = (x, z, -y)
            return (w[0], w[2], -w[1])
        rows.append((i + 1, *nl2(p), *nl2(front), *nl2(left), *nl2(up)))
    path = os.path.join(d, "ring.nl2.csv")
    with open(path, "w") as f:
        f.write("\t".join('"%s"' % h for h in (
            "No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY", "FrontZ", "LeftX", "LeftY",
            "LeftZ", "UpX", "UpY", "UpZ")) + "\n")
        for r in rows:
            f.write("\t".join([str(r[0])] + ["%.6f" % x for x in r[1:]]) + "\n")
    q = v * v / (G0 * R)
    # six printed decimals (5e-7 m on 20 m) keep the g's to ~1e-5; 1e-3 as
    # test_cmd_track.py's case_nl2, whose file this is
    cases = [("auto", "coaster", "file", math.cos(beta) + q * math.sin(beta),
              q * math.cos(beta) - math.sin(beta)),
             ("aircraft", "aircraft", "banked", math.sqrt(1 + q * q), 0.0),
             ("ground", "ground", "road", 1.0, q)]
    for option, used, up, want_v, want_l in cases:
        args = ["--speed", str(v)] + ([] if option == "auto" else ["--vehicle", option])
        out, rep = track(path, os.path.join(d, "ring_" + option), *args, name="ring")
        if rep is None:
            continue
        vehicle_is(f"ring {option}", rep, used, option, up)
        r = rep["rider"]
        for side in ("max", "min"):
            near(f"ring {option} g_vertical_{side}", r[f"g_vertical_{side}"]["value"], want_v, 1e-3)
            near(f"ring {option} g_lateral_{side}", r[f"g_lateral_{side}"]["value"], want_l, 1e-3)
        if used == "ground":
            # not geodetic: no positions; energy mode, frictionless: v = v0
            gr = rep["ground"]
            within("ring ground speed max", gr["speed"]["max"], v, 1e-9)
            if gr["tightest_radius"]["lat"] is not None:
                fail("ring: a latitude on a track that is not geodetic")
            near("ring ground tightest radius", gr["tightest_radius"]["radius"], R, 1e-3)


# ---- a vertical tangent ----------------------------------------------------

def case_wall(d):
    # a quarter circle from level to vertical, then straight up with x = y
    # = 0 exactly, so that the fits there give T = (0, 0, 1) exactly
    R, n = 20.0, 60
    rows = [(-R + R * math.sin(math.pi / 2 * i / n), 0.0, R - R * math.cos(math.pi / 2 * i / n))
            for i in range(n)]
    rows += [(0.0, 0.0, R + R * math.pi / 2 / n * j) for j in range(n)]
    path = os.path.join(d, "wall.csv")
    with open(path, "w") as f:
        f.write("t,x,y,z\n")
        for k, (x, y, z) in enumerate(rows):
            f.write(f"{k / 10:.1f},{x!r},{y!r},{z!r}\n")
    out_dir = os.path.join(d, "wall")
    rc, out, err = run("track", path, "-o", out_dir, "--vehicle", "ground")
    lines = err.strip().splitlines()
    if rc != 1 or len(lines) != 1 or "vertical at sample" not in err or "--vehicle" not in err:
        fail(f"wall as a ground vehicle: exit {rc}, stderr {err!r}; want exit 1 and one line "
             "naming the vertical sample")
    if os.path.exists(out_dir) and os.listdir(out_dir):
        fail(f"wall: files written after a refusal: {os.listdir(out_dir)}")
    _, rep = track(path, os.path.join(d, "wall_coaster"))
    if rep is not None:
        vehicle_is("wall (auto)", rep, "coaster", "auto", "banked")


# ---- usage -----------------------------------------------------------------

def case_usage(d):
    path = os.path.join(d, "turn.csv")   # from case_turn
    for cmd, args in (("track", [path]), ("analyze", ["helix"])):
        for bad, needle in ((["--vehicle", "boat"], "'boat'"), (["--vehicle"], "--vehicle")):
            out_dir = os.path.join(d, "bad_" + cmd)
            rc, out, err = run(cmd, *args, "--speed", "3", "-o", out_dir, *bad)
            lines = err.strip().splitlines()
            if rc != 2 or len(lines) != 1 or needle not in err or out:
                fail(f"{cmd} {' '.join(bad)}: exit {rc}, stdout {out!r}, stderr {err!r}; "
                     "want exit 2 and one line")
            if os.path.exists(out_dir):
                fail(f"{cmd} {' '.join(bad)}: wrote {out_dir}")
        rc, out, err = run(cmd, "--help")
        if rc != 0 or "--vehicle V" not in out or "ground on a geodetic track" not in out:
            fail(f"{cmd} --help: exit {rc}, no --vehicle with its default")
    # without rider physics (no --speed, no time stamps) a vehicle means
    # nothing: refused like --heartline
    rc, out, err = run("analyze", "helix", "--vehicle", "ground", "-o", os.path.join(d, "nv"))
    if rc != 2 or len(err.strip().splitlines()) != 1 or "--vehicle needs --speed" not in err:
        fail(f"analyze helix --vehicle ground without --speed: exit {rc}, stderr {err!r}")
    # analyze: never geodetic, so auto is the coaster; ground on request
    for option, used in (("auto", "coaster"), ("ground", "ground")):
        out_dir = os.path.join(d, "helix_" + option)
        rc, out, err = run("analyze", "helix", "-n", "300", "--speed", "3", "--vehicle", option,
                           "-o", out_dir)
        if rc != 0:
            fail(f"analyze helix --vehicle {option}: exit {rc}: {err!r}")
            continue
        with open(os.path.join(out_dir, "helix.json")) as f:
            rep = json.load(f)
        vehicle_is(f"analyze helix --vehicle {option}", rep, used, option,
                   "road" if used == "ground" else "banked")


def main():
    with tempfile.TemporaryDirectory() as d:
        for case in (case_turn, case_hill, case_ring, case_wall, case_usage):
            case(d)
    return clitest.report("track_vehicle")


if __name__ == "__main__":
    sys.exit(main())
