#!/usr/bin/python3
"""frenetkit aircraft (section 23.6): exit status, stdout, stderr and files
for each case; the flight's attitude against (23.40), recomputed here from
the curve file's frame arrays with this file's own zyx decomposition; the
coordinated turn against its closed forms; the end point against Paris by
this file's own WGS84 formulas.

usage: test_cmd_aircraft.py FRENETKIT   (exit status: the number of failures)

Tolerances. The flight is sampled exactly (positions within 5 km of the
runway carry rounding of ~5e3 m * 2^-52 = 1e-12 m) and differentiated by
order-8 interpolating differences over 13 samples at the spacing dt =
t_end / (n - 1) = 0.226 s (n = 20000, 80 m/s). The direction of T then errs
by ~1e-12 m * ||w1|| / (dt v) ~ 1e-13 rad (||w1|| ~ 1.5), the acceleration by
1e-12 m * ||w2|| / dt^2 ~ 6e-11 m/s^2 (||w2|| ~ 3), which turns the
zero-lateral-force direction f_perp (|f_perp| ~ g) by ~6e-12 rad; the
truncation is ~(dt / L)^8 with L = 1 / |angular rate| >= 13 s on the
constant segments: 1e-14. So the angles are right to ~1e-11 rad = 6e-10
degrees, and ANGLE_TOL = 1e-8 degrees leaves a factor 15 for the constants.
"""
import json
import math
import os
import subprocess
import sys
import tempfile


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import FK, fail, run, near, read_vtp  # noqa: E402
import clitest  # noqa: E402


ANGLE_TOL = 1e-8   # degrees, derived above
G = 9.80665        # standard gravity, exact
A = 6378137.0      # WGS84
F = 1 / 298.257223563
E2 = F * (2 - F)
# The runway's centre, the midpoint of the published ends of 09R/27L
# (51.464953 N 0.434078 W and 51.464939 N 0.486772 W), at height 0; Paris.
LAT0, LON0 = (51.464953 + 51.464939) / 2, (-0.434078 - 0.486772) / 2
PARIS = (48.8566, 2.3522)

FILES = ["{}.vtp", "{}_tube.vtp", "{}.json", "{}.csv", "{}_columns.vtp", "{}_ball.vtp",
         "{}_sphere.vtp", "{}_lift.vtp", "{}_frame.vtp", "{}_scene.py"]


def ecef(lat, lon, h):
    la, lo = math.radians(lat), math.radians(lon)
    N = A / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return [(N + h) * math.cos(la) * math.cos(lo), (N + h) * math.cos(la) * math.sin(lo),
            (N * (1 - E2) + h) * math.sin(la)]


def enu_axes(lat, lon):
    la, lo = math.radians(lat), math.radians(lon)
    return ([-math.sin(lo), math.cos(lo), 0],
            [-math.sin(la) * math.cos(lo), -math.sin(la) * math.sin(lo), math.cos(la)],
            [math.cos(la) * math.cos(lo), math.cos(la) * math.sin(lo), math.sin(la)])


def f0_to_geodetic(p):
    """A point in the runway's east-north-up frame -> (lat, lon, h): to ECEF
    by the textbook rotation, then the fixed-point iteration for the
    latitude (converges by a factor ~e^2 per step: 20 steps reach rounding)."""
    x0 = ecef(LAT0, LON0, 0)
    e, n, u = enu_axes(LAT0, LON0)
    X = [x0[k] + p[0] * e[k] + p[1] * n[k] + p[2] * u[k] for k in range(3)]
    lon = math.atan2(X[1], X[0])
    r = math.hypot(X[0], X[1])
    lat = math.atan2(X[2], r * (1 - E2))
    for _ in range(20):
        N = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
        h = r / math.cos(lat) - N
        lat = math.atan2(X[2], r * (1 - E2 * N / (N + h)))
    N = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return math.degrees(lat), math.degrees(lon), r / math.cos(lat) - N


def zyx(T, left, up):
    """(23.40) by hand: [T left up] = R_z(psi) R_y(theta) R_x(phi) has third
    row (-sin theta, cos theta sin phi, cos theta cos phi) and first column
    cos theta (cos psi, sin psi)."""
    return (math.degrees(math.atan2(T[1], T[0])), math.degrees(-math.asin(T[2])),
            math.degrees(math.atan2(left[2], up[2])))


def case_bad_input():
    bad = [
        (["--speed", "10"], "frenetkit aircraft: --speed '10' is outside [30, 150] m/s"),
        (["--speed", "abc"], "frenetkit aircraft: --speed 'abc' is not a number"),
        (["-n", "5"], "frenetkit aircraft: -n '5' is outside [100, 10000000]"),
        (["-n", "-3"], "frenetkit aircraft: -n '-3' is not a whole number"),
        (["--bogus"], "frenetkit aircraft: unknown option '--bogus' (try 'frenetkit aircraft --help')"),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        for args, message in bad:
            rc, so, se = run("aircraft", *args, "-o", out)
            if rc != 2 or so or not se.startswith(message) or se.count("\n") != 1:
                fail(f"aircraft {args}: exit {rc}, stdout {so!r}, stderr {se!r}; want {message!r}")
            if os.path.exists(out):
                fail(f"aircraft {args}: left {out} behind")
    rc, so, se = run("aircraft", "--help")
    if rc != 0 or not so.startswith("usage: frenetkit aircraft") or se:
        fail(f"aircraft --help: exit {rc}, stderr {se!r}")


def case_flight():
    v = 80.0
    with tempfile.TemporaryDirectory() as tmp:
        rc, so, se = run("aircraft", "--csv", "-o", tmp)
        if rc != 0 or se:
            fail(f"aircraft: exit {rc}, stderr {se!r}")
            return
        if sorted(os.listdir(tmp)) != sorted(f.format("aircraft") for f in FILES):
            fail(f"aircraft: files {sorted(os.listdir(tmp))}")
        for line in ("aircraft on [0, ", "(23.40)", "wrote " + os.path.join(tmp, "aircraft.json")):
            if line not in so:
                fail(f"aircraft: stdout lacks {line!r}")
        rep = json.load(open(os.path.join(tmp, "aircraft.json")))
        ac = rep["aircraft"]
        pts, arr = read_vtp(os.path.join(tmp, "aircraft.vtp"))
        n = len(pts)
        if n != 20000:
            fail(f"aircraft: {n} samples, want the default 20000")
        seg = {s["name"]: s for s in ac["segments"]}
        # The turn radius for zero lateral force at phi = -30, theta = -20.
        near("turn radius", ac["turn_radius"], v * v * math.cos(math.radians(20)) /
             (G * math.tan(math.radians(30))), 1e-9)
        # At 2000 ft the roll-in starts (z in F0, metres; exact by construction
        # of the climb's length, to rounding).
        near("roll-in height", seg["roll-in"]["start"][2], 609.6, 1e-9)
        dt = arr["t"][1] - arr["t"][0]
        margin = (ac["half_window"] + 1) * dt

        def interior(name):
            s = seg[name]
            return [i for i in range(n) if s["t0"] + margin <= arr["t"][i] <= s["t1"] - margin]

        expected = {"runway": (180, 0, 0), "climb": (180, -20, 0), "turn": (None, -20, -30),
                    "pull-up": (180, None, 0), "level-off": (ac["course"], None, 0)}
        for name, want in expected.items():
            idx = interior(name)
            if len(idx) < 20:
                fail(f"{name}: only {len(idx)} interior samples")
            worst = [0.0, 0.0, 0.0]
            for i in idx:
                got = zyx(arr["T"][i], arr["rider_left"][i], arr["rider_up"][i])
                for j in range(3):
                    if want[j] is not None:
                        worst[j] = max(worst[j], abs(math.remainder(got[j] - want[j], 360)))
            for j in range(3):
                if want[j] is None:
                    continue
                if not worst[j] <= ANGLE_TOL:
                    fail(f"{name}: angle {j} deviates by {worst[j]:g} deg from (23.40)")
                # the program's own measurement agrees with this one
                near(f"{name} JSON max_deviation[{j}]", seg[name]["max_deviation"][j], worst[j],
                     1e-12 + 1e-6 * worst[j])
            # Relative to the local frame the angles differ from F0's by at
            # most the frame rotation delta times the zyx rate factors
            # 1/cos(theta), 1, 1 + |tan(theta)| (first order; the second-order
            # term delta^2 ~ (1.2e-3 rad)^2 is covered by 1%).
            th = math.radians(want[1] if want[1] is not None else 20)
            factor = (1 / math.cos(th), 1, 1 + abs(math.tan(th)))
            delta = seg[name]["frame_rotation_max"]
            for j in range(3):
                if want[j] is not None:
                    lim = seg[name]["max_deviation"][j] + 1.01 * factor[j] * delta
                    if not seg[name]["max_deviation_local"][j] <= lim:
                        fail(f"{name}: local deviation {seg[name]['max_deviation_local'][j]} > {lim}")
        # The coordinated turn: curvature cos^2(gamma) / r = g tan30 cos20 / v^2
        # (a helix of horizontal radius r at climb angle gamma), within the
        # frames' own bar; the felt force is along up (lateral 0 within its
        # bar) and of size cos(gamma) / cos(phi) = cos20 / cos30 g.
        kappa = G * math.tan(math.radians(30)) * math.cos(math.radians(20)) / v ** 2
        for i in interior("turn"):
            near(f"turn curvature[{i}]", arr["curvature"][i], kappa, arr["curvature_error"][i])
            near(f"turn g_lateral[{i}]", arr["g_lateral"][i], 0, arr["g_lateral_error"][i])
            near(f"turn g_vertical[{i}]", arr["g_vertical"][i],
                 math.cos(math.radians(20)) / math.cos(math.radians(30)),
                 arr["g_vertical_error"][i])
        # Runway and climb: straight at constant speed, so the force felt is
        # gravity's alone: vertical cos(theta) (1 on the runway), lateral 0,
        # within the bars (the curvature there is zero within its bar, and
        # its estimate, ~1e-13, carries into the normal force) and to 1e-11.
        for name, th in (("runway", 0), ("climb", 20)):
            for i in interior(name):
                near(f"{name} g_vertical[{i}]", arr["g_vertical"][i], math.cos(math.radians(th)),
                     min(arr["g_vertical_error"][i], 1e-11))
                near(f"{name} g_lateral[{i}]", arr["g_lateral"][i], 0,
                     min(arr["g_lateral_error"][i], 1e-11))
        # The end: above Paris, at the cruise height. The last point goes
        # through GeographicLib's direct problem to Paris (15 nm) and two
        # conversions (1e-9 m at 3.5e5 m); this file's own inverse converges
        # to rounding: 1e-6 m leaves room for all of it. On the cruise the
        # height is constant (a geodesic at height h) to the same rounding.
        lat, lon, h = f0_to_geodetic(pts[-1])
        dn = math.radians(lat - PARIS[0]) * A
        de = math.radians(lon - PARIS[1]) * A * math.cos(math.radians(lat))
        near("distance to Paris", math.hypot(dn, de), 0, 1e-6)
        near("end height", h, ac["cruise"]["height"], 1e-6)
        cruise = interior("cruise")
        for i in cruise[:: max(1, len(cruise) // 200)]:
            near(f"cruise height[{i}]", f0_to_geodetic(pts[i])[2], ac["cruise"]["height"], 1e-6)
        # Level at constant height: pitch 0 in the local frame (T's error
        # ~1e-12 rad as above, and the local axes' rounding: 1e-8 degrees).
        near("cruise max |local pitch|", max(abs(arr["pitch"][i]) for i in cruise), 0, ANGLE_TOL)


for case in (case_bad_input, case_flight):
    case()
sys.exit(clitest.report("test_cmd_aircraft"))
