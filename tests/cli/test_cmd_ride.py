#!/usr/bin/python3
"""Rider physics on the command line (analyze --speed ...): the report's
"rider" section and the curve file's arrays against closed forms.

  level circle of radius R at speed v (frictionless: v stays v0), banked
      for zero lateral force: g_vertical = sqrt(1 + q^2), q = v^2 / (g R),
      g_lateral = 0, g_longitudinal = 0;
  a straight ramp climbing at angle a (with a slight sideways bend so that
      a Frenet frame exists): the train stops where v0^2 = 2 g z, at the
      arclength s* = v0^2 / (2 g sin a), after t* = v0 / (g sin a);
  a level circle with rolling friction mu and R so large that the normal
      force is g to 1e-6: v^2 = v0^2 - 2 mu g s;
  the sample coaster with a chain lift: the bottom of the drop is reached at
      sqrt(v0^2 + 2 g drop);
that the report's verdicts follow the bars (rider.h, "Verdicts with bars":
the circle, 1.46 g everywhere with bars ~1e-9, is within the comfort limits
and never weightless, decided; each extreme carries its bound; the JSON is
strict, with null for what is unknown), and that the options are refused
when they do not fit together.

usage: test_cmd_ride.py FRENETKIT
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import FK, fail, run, near  # noqa: E402
import clitest  # noqa: E402


G = 9.80665
EXTREME_KEYS = {"value", "error", "sample", "t", "arclength", "bound", "could_exceed",
                "farthest"}


def not_json(name):
    raise ValueError(f"{name} is not JSON")


def check_extremes(what, r):
    """Each extreme's shape, and its enclosure [value - error, bound] (max)
    or [bound, value + error] (min) the right way round."""
    for comp in ("g_vertical", "g_lateral", "g_longitudinal"):
        for side, sgn in (("max", 1), ("min", -1)):
            e = r[f"{comp}_{side}"]
            if set(e) != EXTREME_KEYS:
                fail(f"{what} {comp}_{side}: keys {sorted(e)}")
                continue
            if e["value"] is None:
                continue
            # bound is x + e of some sample, at least value + error: to the
            # rounding of that sum, an ulp of |value| + error
            ulp = 4e-16 * (abs(e["value"]) + e["error"])
            if e["bound"] is not None and sgn * (e["bound"] - e["value"]) < e["error"] - ulp:
                fail(f"{what} {comp}_{side}: bound {e['bound']} inside value +- error")
            if (e["could_exceed"] == 0) != (e["farthest"] is None):
                fail(f"{what} {comp}_{side}: could_exceed {e['could_exceed']}, "
                     f"farthest {e['farthest']}")


def analyze(name, *args):
    d = tempfile.mkdtemp()
    rc, out, err = run("analyze", *args, "-o", d, "--name", name, "--csv")
    if rc != 0:
        fail(f"analyze {' '.join(args)}: exit {rc}: {err.strip()}")
        return None, None
    with open(os.path.join(d, name + ".json")) as f:
        rep = json.load(f, parse_constant=not_json)
    with open(os.path.join(d, name + ".csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return rep, rows


def case_circle():
    R, v = 20.0, 15.0
    rep, rows = analyze("circle", "expr", "--x", "R*cos(t)", "--y", "R*sin(t)", "--z", "0",
                        "-p", f"R={R}", "--range", "0:6.283185307179586", "--speed", str(v))
    if rep is None:
        return
    q = v * v / (G * R)
    # The curvature is exact to ~1e-12 (order 8): g to 1e-9 is generous.
    for r in rows:
        near("circle g_vertical", r["g_vertical"], math.sqrt(1 + q * q), 1e-9)
        near("circle g_lateral", r["g_lateral"], 0, 1e-9)
        near("circle g_longitudinal", r["g_longitudinal"], 0, 1e-9)
        near("circle rider_speed", r["rider_speed"], v, 1e-12 * v)
        if clitest.failures():
            return
    r = rep["rider"]
    check_extremes("circle", r)
    c = r["comfort"]
    if c["within"] is not True or c["verdict"] != "within":
        fail(f"circle: 1.46 g is within the comfort limits: {c['within']}, {c['verdict']}")
    for key in ("over_vertical_max", "under_vertical_min", "beyond_lateral"):
        if c[key]["certain"]["samples"] + c[key]["possible"]["samples"] != 0:
            fail(f"circle: comfort {key} {c[key]}")
    w = r["weightless"]
    if w["certain"]["samples"] + w["possible"]["samples"] != 0 or any(
            row["weightless"] or row["weightless_possible"] for row in rows):
        fail(f"circle: weightless {w}")
    # 1.46 g everywhere, decided: a plateau, so bars of ~1e-9 may leave
    # other samples within them of it, but never beyond 1e-6 of the truth
    m = r["g_vertical_max"]
    near("circle g_vertical_max", m["value"], math.sqrt(1 + q * q), 1e-9)
    near("circle g_vertical_max bound", m["bound"], math.sqrt(1 + q * q), 1e-6)


def case_stall():
    a, v0 = math.radians(10), 5.0
    # (t, 1e-3 t^2, tan(a) t): the bend changes the length by < 1e-5 m here.
    rep, rows = analyze("ramp", "expr", "--x", "t", "--y", "1e-3*t^2", "--z", "k*t",
                        "-p", f"k={math.tan(a)}", "--range", "0:20", "-n", "4000",
                        "--speed", str(v0))
    if rep is None:
        return
    r = rep["rider"]
    if not r["stalled"]:
        fail("ramp: the train should stall")
        return
    s_star = v0 * v0 / (2 * G * math.sin(a))
    # Linear interpolation of v^2 between samples 5 mm apart: exact for a
    # straight ramp (v^2 is linear in s); the bend adds < 1e-4 m.
    near("ramp stall arclength", r["stall"]["arclength"], s_star, 1e-3)
    near("ramp stall time", r["stall"]["time"], v0 / (G * math.sin(a)), 1e-3)


def case_friction():
    R, v0, mu = 1e4, 10.0, 0.02
    rep, rows = analyze("ring", "expr", "--x", "R*cos(t)", "--y", "R*sin(t)", "--z", "0",
                        "-p", f"R={R}", "--range", "0:0.01", "-n", "500",
                        "--speed", str(v0), "--friction", str(mu))
    if rep is None:
        return
    # Normal force g sqrt(1 + q^2), q = v^2/(gR) = 1e-3: mu g (1 + 5e-7);
    # trapezoid on a constant integrand: exact. 1e-6 relative covers both.
    for r in rows:
        s = r["arclength"]
        want = math.sqrt(v0 * v0 - 2 * mu * G * s)
        near("friction rider_speed", r["rider_speed"], want, 1e-6 * v0)
        near("friction g_longitudinal", r["g_longitudinal"], -mu, 1e-6)
        if clitest.failures():
            return


def case_coaster():
    v0 = 3.0
    rep, rows = analyze("coaster", "coaster", "--speed", str(v0), "--lift", "-n", "4000")
    if rep is None:
        return
    z = [r["z"] for r in rows]
    top = max(range(len(z)), key=lambda i: z[i])
    bottom = min(range(top, len(z)), key=lambda i: z[i] if i < top + 600 else 1e9)
    want = math.sqrt(v0 * v0 + 2 * G * (z[top] - z[bottom]))
    near("coaster speed at the foot of the drop", rows[bottom]["rider_speed"], want, 1e-9 * want)
    for r in rows[:top]:
        near("coaster speed on the lift", r["rider_speed"], v0, 0)
        if clitest.failures():
            return
    if rep["rider"]["mode"] != "energy" or rep["rider"]["lift_end"] != top + 1:
        fail(f"coaster: rider section {rep['rider']['mode']}, lift_end {rep['rider']['lift_end']}")
    check_extremes("coaster", rep["rider"])


BAD = [
    (["--friction", "0.1"], "--friction needs --speed V0"),
    (["--drag", "0.1"], "--drag needs --speed V0"),
    (["--lift"], "--lift needs --speed V0"),
    (["--speed", "0", "--lift"], "--lift needs a positive --speed"),
    (["--speed", "-1"], "--speed '-1' must not be negative"),
    (["--speed", "abc"], "'abc' is not a number"),
    (["--heartline", "1"], "--heartline needs --speed V0"),
    (["--speed", "1", "--gravity", "0"], "--gravity must be positive"),
]


def case_bad():
    for args, needle in BAD:
        with tempfile.TemporaryDirectory() as d:
            rc, out, err = run("analyze", "coaster", "-o", d, *args)
            if rc != 2 or needle not in err or out or os.listdir(d):
                fail(f"analyze coaster {' '.join(args)}: exit {rc}, {err!r}, want 2 and {needle!r}")


def main():
    for case in (case_circle, case_stall, case_friction, case_coaster, case_bad):
        case()
    return clitest.report("test_cmd_ride")


if __name__ == "__main__":
    sys.exit(main())
