#!/usr/bin/python3
"""Self-tests of gps_synth.py: the truth is exact and independent of
frenetkit. Checks the circuit's closure, the clothoid quadrature against
Fresnel integrals, curvature and torsion against high-order finite
differences of the exact positions, the kinematics against finite
differences in time, the geodetic round trip, the speed profile against
quadrature, the writers (well-formed GPX 1.1 / 1.0, CSV), byte-identical
reproduction from a seed, and the comparison helpers on a fake frenetkit
output built from the truth.

usage: /usr/bin/python3 tests/gps/test_gps_synth.py   (exit status: failures)
"""
import contextlib
import datetime
import io
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
from scipy import integrate, special

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gps_synth as gs  # noqa: E402

_failures = []


def fail(msg):
    _failures.append(msg)
    print("FAIL:", msg, file=sys.stderr)


def check(cond, msg):
    if not cond:
        fail(msg)


def fd_weights(offsets, order):
    """Fornberg's weights for the derivatives 0..order at 0 from samples at
    offsets (units of h)."""
    x = np.asarray(offsets, float)
    n = len(x)
    c = np.zeros((n, order + 1))
    c1, c4 = 1.0, x[0]
    c[0, 0] = 1.0
    for i in range(1, n):
        mn = min(i, order)
        c2, c5, c4 = 1.0, c4, x[i]
        for j in range(i):
            c3 = x[i] - x[j]
            c2 *= c3
            if j == i - 1:
                for k in range(mn, 0, -1):
                    c[i, k] = c1 * (k * c[i - 1, k - 1] - c5 * c[i - 1, k]) / c2
                c[i, 0] = -c1 * c5 * c[i - 1, 0] / c2
            for k in range(mn, 0, -1):
                c[j, k] = (c4 * c[j, k] - k * c[j, k - 1]) / c3
            c[j, 0] = c4 * c[j, 0] / c3
        c1 = c2
    return c


# 11-point central stencil: first, second and third derivatives to
# O(h^10), O(h^10), O(h^8). With h an eighth of the local length scale
# (radius, vertical radius) the truncation is negligible, and with h >= 0.5 m
# the rounding of ~1e3 m positions (1e-13 m) stays small even in the third
# derivative (measured worst: kappa ~1e-10 relative, tau ~2e-7 where h is
# small next to a join; printed at the end).
STENCIL = np.arange(-5, 6)
W = fd_weights(STENCIL, 3)


def fd(f, x0, h):
    """f(x) -> (m, 3) array; derivatives 1..3 at x0 by the stencil."""
    vals = f(x0 + h * STENCIL)
    return [W[:, k] @ vals / h ** k for k in (1, 2, 3)]


def positions(road):
    def f(s):
        g = road.geometry(s)
        return np.stack([g["east"], g["north"], g["up"]], axis=1)
    return f


def length_scale(road, s):
    """The shortest length over which the geometry changes at s: the radius
    or the vertical radius, at most 400 m (the joins are kept off the
    stencil separately)."""
    g = road.geometry(np.array([s]))
    k = abs(g["kappa_h"][0])
    return min(1 / k if k else 1e9, 1 / abs(g["dgrade"][0]) if g["dgrade"][0] else 1e9, 400.0)


def test_closure():
    road = gs._circuit_road()
    c = road.closure()
    # 1e-9 m: the brief's bar; the symmetric construction gives ~1e-13
    check(c["gap_m"] < 1e-9, f"circuit: gap {c['gap_m']:.3g} m")
    check(abs(c["total_turning_deg"] - 360) < 1e-10, f"circuit: turning {c['total_turning_deg']}")
    check(c["kappa_gap"] < 1e-15 and c["height_gap_m"] < 1e-9 and c["grade_gap"] < 1e-12
          and c["vertical_curvature_gap"] < 1e-15, f"circuit: {c}")
    # C2 across the join by the truth itself: position, tangent, curvature
    # on both sides (s -> L- and s = 0, lap 1) agree
    L = road.length
    g = road.geometry(np.array([L - 1e-9, L, 0.0]))
    for key in ("east", "north", "up"):
        check(abs(g[key][0] - g[key][2]) < 1e-8, f"circuit join {key}: {g[key]}")
    check(np.max(np.abs(g["tangent"][0] - g["tangent"][2])) < 1e-10, "circuit join: tangent")
    check(abs(g["kappa_3d"][0] - g["kappa_3d"][2]) < 1e-12, "circuit join: curvature")
    check(g["lap"][1] == 1 and g["station"][1] == 0.0, "circuit: s = L is lap 1 station 0")
    # independent closure: integrate the heading theta(s) = integral of
    # kappa with scipy's adaptive quadrature element by element
    gap = np.zeros(2)
    for el in road.plan.elements:
        for k, fn in enumerate((math.cos, math.sin)):
            c0 = (el.k1 - el.k0) / el.L
            gap[k] += integrate.quad(lambda x: fn(el.th0 + el.k0 * x + 0.5 * c0 * x * x),
                                     0, el.L, epsabs=1e-13, epsrel=1e-13, limit=200)[0]
    check(np.hypot(*gap) < 1e-9, f"circuit: closure by scipy.quad {np.hypot(*gap):.3g} m")


def test_clothoid_quadrature():
    # From curvature 0 at heading 0, the clothoid is sqrt(pi/c) (C, S)(sigma
    # sqrt(c/pi)) in Fresnel integrals (well conditioned from 0).
    p = gs.Plan()
    p.clothoid(120.0, 0.0, 1 / 40.0, v=1.0)
    c = (1 / 40.0) / 120.0
    sig = np.linspace(0, 120, 25)
    S, C = special.fresnel(sig * math.sqrt(c / math.pi))
    x, y, th, k, dk, _ = p.eval(sig)
    err = np.hypot(x - math.sqrt(math.pi / c) * C, y - math.sqrt(math.pi / c) * S)
    check(err.max() < 1e-9, f"clothoid vs Fresnel: {err.max():.3g} m")
    check(np.allclose(th, 0.5 * c * sig ** 2, rtol=0, atol=1e-15), "clothoid heading")
    # a reversing clothoid (through an inflection), against scipy.quad
    q = gs.Plan(heading_deg=20).clothoid(60.0, 0.0, -1 / 30.0, v=1).clothoid(40.0, -1 / 30.0, 1 / 15.0, v=1)
    el = q.elements[1]
    c1 = (el.k1 - el.k0) / el.L
    for s in (3.0, 21.7, 40.0):
        xe = el.x0 + integrate.quad(lambda u: math.cos(el.th0 + el.k0 * u + 0.5 * c1 * u * u), 0, s,
                                    epsabs=1e-12, epsrel=1e-12)[0]
        ye = el.y0 + integrate.quad(lambda u: math.sin(el.th0 + el.k0 * u + 0.5 * c1 * u * u), 0, s,
                                    epsabs=1e-12, epsrel=1e-12)[0]
        x, y, *_ = q.eval(np.array([el.s0 + s]))
        check(math.hypot(x[0] - xe, y[0] - ye) < 1e-9, f"reversing clothoid at {s}: "
              f"{math.hypot(x[0] - xe, y[0] - ye):.3g} m")
    # joins must be curvature-continuous
    try:
        gs.Plan().straight(10, v=1).arc(20, 30, "left", v=1)
        fail("a straight-to-arc kink was accepted")
    except ValueError:
        pass


def test_curvature_torsion(rng):
    """kappa_3d, tau_3d of the truth against those of finite differences
    of the exact positions: |X' x X''| / |X'|^3, det / |X' x X''|^2."""
    worst_k = worst_t = 0.0
    n_tau = 0
    for name in gs.SCENARIOS:
        road = gs.build_scenario(name).road
        br = np.array(road.breaks())
        f = positions(road)
        tried = 0
        while tried < 40:
            s = rng.uniform(0, road.length)
            h = length_scale(road, s) / 8
            # the stencil must not straddle a join (kappa' or G' jump there)
            h = min(h, (np.min(np.abs(br - s)) / 5.5))
            if h < 0.5:
                continue
            tried += 1
            d1, d2, d3 = fd(f, s, h)
            # the rounding floor of the differences themselves: positions
            # are exact to a few ulps (closed forms, converged quadrature):
            # 8 ulps of the largest coordinate, times sum |w_k| / h^k
            eps = 8 * np.spacing(np.abs(f(np.array([s]))).max())
            fl2, fl3 = (eps * np.abs(W[:, k]).sum() / h ** k for k in (2, 3))
            cr = np.cross(d1, d2)
            ncr = np.linalg.norm(cr)
            k_fd = ncr / np.linalg.norm(d1) ** 3
            g = road.geometry(np.array([s]))
            k = g["kappa_3d"][0]
            if k > 1e-9:
                worst_k = max(worst_k, abs(k_fd - k) / k)
                # 1e-6 relative: the brief (measured: ~1e-10)
                check(abs(k_fd - k) < 1e-6 * k + fl2,
                      f"{name} s={s:.3f}: kappa_3d {k!r}, finite differences {k_fd!r}")
                tau_fd = np.dot(cr, d3) / np.dot(cr, cr)
                tau = g["tau_3d"][0]
                # tau = det / |X' x X''|^2: an error fl3 in X''' moves it by
                # fl3 / |X' x X''|, one fl2 in X'' by ~2 fl2 |X'''| / |X' x X''|.
                # Where tau is far above that floor the check is 1e-6
                # relative; where the curve is planar (tau = 0: straights on
                # vertical curves, flat arcs) the floor is the whole bar.
                floor = (fl3 + 2 * fl2 * np.linalg.norm(d3)) / ncr
                err = abs(tau_fd - tau)
                check(err < 1e-6 * abs(tau) + floor,
                      f"{name} s={s:.3f}: tau_3d {tau!r}, finite differences {tau_fd!r} (floor {floor:.2g})")
                if abs(tau) > 1e3 * floor:
                    n_tau += 1
                    worst_t = max(worst_t, err / abs(tau))
            else:
                check(np.linalg.norm(cr) < 1e-9, f"{name} s={s:.3f}: straight but FD curvature")
    # enough samples where tau is 1e3 above the floor (a relative check)
    check(n_tau >= 10, f"only {n_tau} samples with torsion checked")
    return worst_k, worst_t, n_tau


def test_kinematics(rng):
    """speed = |P'|, a_tangential = P'' . T, lateral_acc = P'' . n_h and the
    whole acceleration vector, against finite differences of P(t) =
    X(s(t)); and the specific forces from that vector."""
    worst = 0.0
    for name in ("turns", "hills", "stops", "circuit", "mixed"):
        sc = gs.build_scenario(name)
        road, sp = sc.road, sc.speed
        br = np.array(road.breaks())
        tb = np.array([p["t0"] for p in sp.phases])

        def P(t):
            tr = gs.truth_at(road, sp, t)
            return np.stack([tr["east"], tr["north"], tr["up"]], axis=1)
        done = 0
        while done < 25:
            t = rng.uniform(0, sp.duration)
            h = 0.05
            ts = t + h * STENCIL
            tr = gs.truth_at(road, sp, ts)
            st = tr["s"] % road.length if road.closed else tr["s"]
            # not across a join, a phase boundary, or at rest
            if np.any((br > st.min() - 1e-6) & (br < st.max() + 1e-6)) or \
               np.any((tb > ts[0]) & (tb < ts[-1])) or tr["speed"].min() == 0:
                continue
            done += 1
            d1, d2, _ = fd(P, t, h)
            c = gs.truth_at(road, sp, np.array([t]))
            A = c["acceleration"][0]
            scale = np.linalg.norm(A)
            # 1e-6 relative plus 1e-8 m/s^2: the rounding floor of second
            # differences of ~1e3 m positions at h = 0.05 s (1e-13 / h^2 x ~10)
            tol = 1e-6 * scale + 1e-8
            e_v = abs(np.linalg.norm(d1) - c["speed"][0])
            e_a = np.linalg.norm(d2 - A)
            worst = max(worst, e_a / tol)
            check(e_v < 1e-6 * c["speed"][0], f"{name} t={t:.3f}: speed {c['speed'][0]} vs {np.linalg.norm(d1)}")
            check(e_a < tol, f"{name} t={t:.3f}: acceleration {A} vs {d2}")
            T, nh = c["tangent"][0], c["n_h"][0]
            check(abs(d2 @ T - c["a_tangential"][0]) < tol, f"{name} t={t:.3f}: a_t {c['a_tangential'][0]} vs {d2 @ T}")
            check(abs(d2 @ nh - c["lateral_acc"][0]) < tol, f"{name} t={t:.3f}: lateral {c['lateral_acc'][0]} vs {d2 @ nh}")
            check(abs(c["lateral_g"][0] - c["lateral_acc"][0] / gs.G0) < 1e-15, "lateral_g")
            f = d2 + np.array([0, 0, gs.G0])
            up = np.cross(T, nh)
            check(abs(f @ T / gs.G0 - c["g_longitudinal_specific"][0]) < tol, f"{name}: specific longitudinal")
            check(abs(f @ up / gs.G0 - c["g_vertical_specific"][0]) < tol, f"{name}: specific vertical")
    return worst


def test_geodesy(rng):
    origin = (47.3769, 8.5417, 408.0)
    e = rng.uniform(-20000, 20000, 500)
    n = rng.uniform(-20000, 20000, 500)
    u = rng.uniform(-300, 3000, 500)
    lat, lon, h = gs.enu_to_geodetic(e, n, u, origin)
    e2, n2, u2 = gs.geodetic_to_enu(lat, lon, h, origin)
    err = np.sqrt((e - e2) ** 2 + (n - n2) ** 2 + (u - u2) ** 2)
    # 1e-6 m: the brief; the floor is ECEF rounding, ~1e-9 m
    check(err.max() < 1e-6, f"geodetic round trip: {err.max():.3g} m")
    # the iteration converged: geodetic -> ECEF reproduces the ECEF point
    x0 = gs.geodetic_to_ecef(*origin)
    X = x0 + np.stack(gs._rotate(e, n, u, gs.enu_basis(origin[0], origin[1])), axis=1)
    back = gs.geodetic_to_ecef(lat, lon, h)
    check(np.abs(back - X).max() < 1e-8, f"ecef round trip {np.abs(back - X).max():.3g} m")
    # other latitudes, the southern hemisphere, near a pole
    for o in ((-33.9, 151.2, 50.0), (0.0, -179.9, 0.0), (89.9, 10.0, 2000.0)):
        la, lo, hh = gs.enu_to_geodetic(e[:50] / 10, n[:50] / 10, u[:50] / 10, o)
        e3, n3, u3 = gs.geodetic_to_enu(la, lo, hh, o)
        d = np.sqrt((e[:50] / 10 - e3) ** 2 + (n[:50] / 10 - n3) ** 2 + (u[:50] / 10 - u3) ** 2)
        check(d.max() < 1e-6, f"round trip at {o}: {d.max():.3g} m")
    # known values: the origin maps to itself; 1 km north at 47.37 deg is
    # 1000 / M degrees of latitude, M the meridian radius of curvature
    la, lo, hh = gs.enu_to_geodetic(0.0, 0.0, 0.0, origin)
    check(abs(la - origin[0]) < 1e-12 and abs(lo - origin[1]) < 1e-12 and abs(hh - origin[2]) < 1e-8,
          "origin")
    phi = math.radians(origin[0])
    M = gs.WGS84_A * (1 - gs.WGS84_E2) / (1 - gs.WGS84_E2 * math.sin(phi) ** 2) ** 1.5
    la, lo, hh = gs.enu_to_geodetic(0.0, 1.0, 0.0, origin)   # 1 m: curvature negligible
    check(abs((la - origin[0]) - math.degrees(1 / (M + origin[2]))) < 1e-13, f"1 m north: {la - origin[0]}")


def test_speed_profiles():
    for name in gs.SCENARIOS:
        sc = gs.build_scenario(name)
        sp = sc.speed
        tb = sorted({p["t0"] for p in sp.phases} | {sp.duration})
        t = np.linspace(0, sp.duration, 4001)
        s, v, a, j, stopped = sp.state(t)
        check(np.all(np.diff(s) >= -1e-12), f"{name}: s(t) decreases")
        check(v.min() >= -1e-12, f"{name}: negative speed")
        # |a_h| <= a_max (<= 3 m/s^2 for cars, the brief's bound)
        check(np.abs(a).max() <= sc.a_max * (1 + 1e-12) and sc.a_max <= 3.0, f"{name}: |a| {np.abs(a).max()}")
        check(abs(s[-1] - sc.laps * sc.road.length) < 1e-6, f"{name}: ends at {s[-1]}, road {sc.laps * sc.road.length}")
        # s(t2) - s(t1) against adaptive quadrature of v_h, phase breaks as
        # breakpoints: 1e-9 m (the polynomials are exact; quad's own error)
        for t1, t2 in ((0.0, sp.duration), (0.37 * sp.duration, 0.81 * sp.duration)):
            pts = [x for x in tb if t1 < x < t2]
            q = integrate.quad(lambda x: sp.state(np.array([x]))[1][0], t1, t2, points=pts or None,
                               limit=10 * len(tb) + 50, epsabs=1e-11, epsrel=1e-13)[0]
            ds = sp.state(np.array([t2]))[0][0] - sp.state(np.array([t1]))[0][0]
            check(abs(q - ds) < 1e-8, f"{name}: s({t2:.1f}) - s({t1:.1f}) = {ds} vs quadrature {q}")
        # a = dv/dt and v continuous across phases
        h = 1e-5
        tt = np.linspace(h, sp.duration - h, 997)
        dv = (sp.state(tt + h)[1] - sp.state(tt - h)[1]) / (2 * h)
        check(np.abs(dv - sp.state(tt)[2]).max() < 1e-5, f"{name}: a != dv/dt")
        for p in sp.phases[1:]:
            v_before = sp.state(np.array([p["t0"] - 1e-9]))[1][0]
            check(abs(v_before - p["v1"]) < 1e-6, f"{name}: speed jumps at t = {p['t0']}")
        # stops: v = 0 and s constant over the whole dwell
        for st in sc.stop_records():
            tt = np.linspace(st["t_start"], st["t_end"], 50)
            s_, v_, _, _, stp = sp.state(tt)
            check(np.all(v_ == 0) and np.all(stp) and np.ptp(s_) == 0, f"{name}: stop {st} moves")
        check(len([x for x in sc.stop_records() if x["kind"] == "stop"]) == {"stops": 3, "hike": 1, "mixed": 1}.get(name, 0),
              f"{name}: stops {sc.stop_records()}")
    sc = gs.build_scenario("stops")
    durations = sorted(x["duration"] for x in sc.stop_records() if x["kind"] == "stop")
    check(durations == [15.0, 25.0, 40.0], f"stops: durations {durations}")
    try:
        gs.SpeedProfile.plan([(0, 50, 20.0), (50, 100, 5.0)], [], 2.5)
        fail("zones too short for their ramps were accepted")
    except ValueError:
        pass


def test_turn_records():
    sc = gs.build_scenario("turns")
    radii = [t["radius"] for t in sc.road.turns()]
    check(radii == [300, 120, 60, 30], f"turns: radii {radii}")
    for t in sc.road.turns():
        check(0.1 <= t["design_lateral_g"] <= 0.4, f"turn R={t['radius']}: {t['design_lateral_g']} g")
        g = sc.road.geometry(np.linspace(*t["middle_half"], 7))
        check(np.allclose(np.abs(g["kappa_h"]), 1 / t["radius"], rtol=1e-15), "turn: arc curvature")
        # the centre is R from every arc point
        d = np.hypot(g["east"] - t["center"][0], g["north"] - t["center"][1])
        check(np.abs(d - t["radius"]).max() < 1e-9, f"turn R={t['radius']}: centre off by {np.abs(d - t['radius']).max()}")
    rb = [t for t in gs.build_scenario("roundabout").road.turns() if t["role"] == "circle"]
    check(len(rb) == 1 and rb[0]["radius"] == 15 and abs(rb[0]["arc_angle_deg"] - 270) < 1e-9, f"roundabout {rb}")
    grades = [100 * p[3] for p in gs.build_scenario("hills").road.profile.pieces]
    check(max(abs(x) for x in grades) == 8.0 and min(abs(x) for x in grades if x) >= 2.0 - 1e-12,
          f"hills: grades {grades}")


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_files(tmp):
    ns11 = "{http://www.topografix.com/GPX/1/1}"
    ns10 = "{http://www.topografix.com/GPX/1/0}"
    log = gs.generate("mixed", 11)
    p = log.write(os.path.join(tmp, "a"), "gpx")
    tr, meta = gs.load_truth(p["log"])
    root = ET.parse(p["log"]).getroot()
    check(root.tag == ns11 + "gpx" and root.get("version") == "1.1" and root.get("creator") == "gps_synth",
          f"gpx root {root.tag} {root.attrib}")
    pts = root.findall(f"{ns11}trk/{ns11}trkseg/{ns11}trkpt")
    check(len(pts) == len(tr["t"]) == meta["log"]["rows"], f"gpx: {len(pts)} points, truth {len(tr['t'])}")
    check(len(root.findall(f"{ns11}trk/{ns11}trkseg")) == 2, "gpx: two segments")
    check(meta["log"]["repeated"] > 0 and tr["repeated"].sum() == meta["log"]["repeated"], "mixed: repeats")
    # a repeated fix is the same point at the same time
    for k in np.nonzero(tr["repeated"])[0]:
        a, b = pts[k - 1], pts[k]
        check(ET.tostring(a) == ET.tostring(b) and tr["t"][k] == tr["t"][k - 1], f"repeat {k} differs")
    no_ele = [q for q in pts if q.find(ns11 + "ele") is None]
    check(len(no_ele) == int(tr["ele_missing"].sum()) and len(no_ele) > 0, "missing elevations")
    # times: the truth's t, to the millisecond
    for k in (0, len(pts) // 2, len(pts) - 1):
        s = pts[k].find(ns11 + "time").text
        d = datetime.datetime.strptime(s, "%Y-%m-%dT%H:%M:%S.%fZ").replace(tzinfo=datetime.timezone.utc)
        check(abs((d - gs.EPOCH).total_seconds() - tr["t"][k]) < 1e-9, f"time {s} vs {tr['t'][k]}")
    # the written lat/lon/ele are the truth plus the realised error
    k = len(pts) // 3
    e, n, u = gs.geodetic_to_enu(float(pts[k].get("lat")), float(pts[k].get("lon")),
                                 float(pts[k].find(ns11 + "ele").text), gs.DEFAULT_ORIGIN)
    check(abs(e - tr["meas_east"][k]) < 1e-6 and abs(u - tr["meas_up"][k]) < 1e-6, "meas columns")
    # truth rows: stopped ones have speed 0, index is the row number
    st = tr["stopped"] == 1
    check(st.sum() > 10 and np.all(tr["speed"][st] == 0) and np.all(tr["lateral_g"][st] == 0),
          "stopped rows move")
    check(np.array_equal(tr["index"], np.arange(len(tr["t"]))), "truth index")
    check(meta["seed"] == 11 and len(meta["stops"]) == 3 and len(meta["turns"]) >= 5, "mixed meta")
    # GPX 1.0, no time; one segment
    log = gs.generate("turns", 3, time="none", rate=5.0)
    p = log.write(os.path.join(tmp, "b"), "gpx10")
    root = ET.parse(p["log"]).getroot()
    pts = root.findall(f"{ns10}trk/{ns10}trkseg/{ns10}trkpt")
    check(root.get("version") == "1.0" and len(pts) == log.meta["log"]["rows"], "gpx 1.0")
    check(all(q.find(ns10 + "time") is None for q in pts), "gpx 1.0: time none wrote times")
    check(abs(np.median(np.diff(log.truth["t"])) - 0.2) < 0.05, "5 Hz")
    # CSV: frenetkit's geodetic headers
    for fmt, time_mode, header in (("csv", "real", "time,lat,lon,h"), ("csv", "none", "lat,lon,h"),
                                   ("csv-iso", "real", "time,lat,lon,h"),
                                   ("csv", "placeholder", "time,lat,lon,h")):
        log = gs.generate("hike", 2, time=time_mode)
        p = log.write(os.path.join(tmp, f"c_{fmt}_{time_mode}"), fmt)
        lines = open(p["log"]).read().splitlines()
        check(lines[0] == header and len(lines) == log.meta["log"]["rows"] + 1, f"{fmt} {time_mode}: {lines[0]}")
        f1 = lines[1].split(",")
        if time_mode == "placeholder":
            check(len({ln.split(",")[0] for ln in lines[1:]}) == 1, "placeholder: times differ")
        elif fmt == "csv-iso":
            check(f1[0].startswith("2026-05-01T10:00:") and f1[0].endswith("Z"), f"iso {f1[0]}")
        elif time_mode == "real":
            check(float(lines[-1].split(",")[0]) == log.truth["t"][-1], "csv time")
        # hike: heights to 1 m, lat/lon to 1e-6 deg, 3-12 m spacing
        check(f1[-1].lstrip("-").isdigit() and len(f1[-2].split(".")[1]) == 6, f"hike quantisation {f1}")
    d = np.hypot(np.diff(log.truth["east"]), np.diff(log.truth["north"]))
    moving = d > 0.5
    check(np.percentile(d[moving], 5) > 2.0 and d[moving].max() < 13.0, f"hike spacing {d[moving].min()}..{d.max()}")
    # noise statistics: the realised white noise is sigma within 20 %
    # (250 fixes: the RMS estimate's std is ~4.5 %)
    log = gs.generate("stops", 4, sigma_h=1.5)
    w = log.meta["errors"]["realised_white_rms_enu"]
    check(0.8 * 1.5 < w[0] < 1.2 * 1.5 and 0.8 * 1.5 * 1.7 < w[2] < 1.2 * 1.5 * 1.7, f"white rms {w}")
    clean = gs.generate("turns", 4, sigma_h=0.0, latlon_decimals=12, ele_decimals=6)
    err = np.hypot(clean.truth["meas_east"] - clean.truth["east"], clean.truth["meas_north"] - clean.truth["north"])
    check(err.max() < 1e-4, f"noise 0: written points {err.max():.3g} m off")


def test_reproducible(tmp):
    for name, fmt in (("mixed", "gpx"), ("circuit", "csv"), ("hike", "csv-iso")):
        a = gs.generate(name, 1234).write(os.path.join(tmp, "r1"), fmt)
        b = gs.generate(name, 1234).write(os.path.join(tmp, "r2"), fmt)
        for key in a:
            check(read(a[key]) == read(b[key]), f"{name}: {key} not byte-identical")
        c = gs.generate(name, 1235).write(os.path.join(tmp, "r3"), fmt)
        check(read(a["log"]) != read(c["log"]), f"{name}: seeds 1234 and 1235 give the same log")
    # the CLI writes the same bytes as the API
    with contextlib.redirect_stdout(io.StringIO()) as out:
        rc = gs.main(["mixed", "--seed", "1234", "--out", os.path.join(tmp, "r4")])
    check("seed 1234" in out.getvalue(), "CLI: the seed is not printed")
    check(rc == 0 and read(os.path.join(tmp, "r4", "mixed.gpx")) == read(os.path.join(tmp, "r1", "mixed.gpx")),
          "CLI output differs from generate()")


def test_compare():
    """The helpers on a fake frenetkit output made from the truth: the
    answers are known."""
    log = gs.generate("turns", 5, rate=5.0, repeat_prob=0.05)
    tr, meta = log.truth, log.meta
    keep = tr["repeated"] == 0            # as if frenetkit merged the repeats
    n = int(keep.sum())
    rng = np.random.default_rng(0)
    kt = tr["kappa_3d"][keep]
    err = rng.choice([-1, 1], n) * 1e-6
    bar = np.where(np.arange(n) % 4 == 0, 5e-7, 2e-6)   # a quarter of the bars too small
    fk = {"t": tr["t"][keep], "curvature": np.abs(kt + err), "curvature_error": bar,
          "rider_speed": tr["speed"][keep], "g_lateral": tr["lateral_g"][keep] + 0.01}
    idx = gs.match_samples(fk, tr, meta)
    check(np.array_equal(idx, np.nonzero(keep)[0]), "match by time")
    res = gs.compare(fk, tr, meta)
    # claiming: the turns (kappa >= 1/300 >> 2e-6) and, on the straights
    # (kappa 0 -> 1e-6), the samples with the small bar, which are uncovered
    moving = tr["stopped"][keep] == 0
    claims = moving & (bar < fk["curvature"])
    covered = claims & (np.abs(fk["curvature"] - kt) <= bar)
    check(res["claiming"] == claims.sum() and abs(res["coverage"] - covered.sum() / claims.sum()) < 1e-12,
          f"coverage {res['coverage']} vs {covered.sum() / claims.sum()}")
    check(abs(res["tightness_p90"] - 2.0) < 1e-9 and min(abs(res["tightness_median"] - 0.5),
          abs(res["tightness_median"] - 2.0)) < 1e-9, f"tightness {res['tightness_median']}, {res['tightness_p90']}")
    check(abs(res["lateral_g_error_median"] - 0.01) < 1e-9, "lateral error")
    for t in res["turns"]:
        # 1e-6 on kappa >= 1/300: the radius within 3e-4 relative
        check(t["samples"] >= 5 and abs(t["radius_rel_error"]) < 1e-3, f"turn record {t}")
    # without time: by order
    fk2 = dict(fk)
    del fk2["t"]
    check(np.array_equal(gs.match_samples(fk2, tr, meta), np.nonzero(keep)[0]), "match by order")
    meta = gs.generate("stops", 5).meta
    rests = [(s["t_start"], s["t_end"]) for s in meta["stops"]]
    found, missed, spurious = gs.compare_stops([(a + 1, b - 1) for a, b in rests[1:]] + [(500, 510)], meta)
    check(found == rests[1:] and missed == rests[:1] and spurious == [(500, 510)],
          f"compare_stops: {found}, {missed}, {spurious}")


def main():
    rng = np.random.default_rng(20260501)
    with tempfile.TemporaryDirectory() as tmp:
        test_closure()
        test_clothoid_quadrature()
        wk, wt, nt = test_curvature_torsion(rng)
        wa = test_kinematics(rng)
        test_geodesy(rng)
        test_speed_profiles()
        test_turn_records()
        test_files(tmp)
        test_reproducible(tmp)
        test_compare()
    print(f"test_gps_synth: worst relative error vs finite differences: kappa {wk:.2g}, "
          f"tau {wt:.2g} ({nt} samples); acceleration error / tolerance {wa:.2g}")
    print(f"test_gps_synth: {len(_failures)} failure(s)")
    return min(len(_failures), 125)


if __name__ == "__main__":
    sys.exit(main())
