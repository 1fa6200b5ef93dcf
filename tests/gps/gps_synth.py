#!/usr/bin/python3
"""gps_synth -- synthetic GPS logs whose geometry is known exactly (issue 10).

A road is a horizontal plan (straights, circular arcs, clothoids; curvature
continuous at every join) in the east-north plane of a local tangent frame,
plus a vertical profile (constant grades joined by parabolic vertical
curves). A vehicle drives it with a smooth speed profile (quintic
"smootherstep" ramps, dwell phases at stops). Fixes are taken at given
times, perturbed like a real receiver's (white noise, a Gauss-Markov bias,
quantisation, dropouts, repeated fixes, missing heights), converted to
WGS84 latitude, longitude and ellipsoidal height, and written as GPX or as
frenetkit's geodetic CSV, with a truth table (one row per written fix) and
a JSON sidecar. Nothing here uses frenetkit: the truth is closed form or
quadrature converged to rounding, and test_gps_synth.py checks it.

Conventions (all SI):
  s        station: horizontal arclength along the plan (m), cumulative over
           laps; the road's own station is s mod L on a closed circuit.
  ENU      east, north, up (m) in the tangent frame at the origin
           (lat0, lon0, h0); a "flat" road is flat in that frame (so its
           ellipsoidal height rises by d^2 / 2R, ~8 cm at 1 km).
  kappa_h  signed horizontal curvature d(theta)/ds, > 0 turning left.
  G        grade dU/ds (a fraction; grade_percent = 100 G).
  v_h      ds/dt, the horizontal speed, which the speed profile prescribes;
           speed = |dP/dt| = v_h sqrt(1 + G^2), the 3D speed a receiver's
           Doppler (and frenetkit's rider_speed) measures.

The space curve X(s) = (E(s), N(s), U(s)) has, with theta the heading,
t_h = (cos, sin, 0), n_h = (-sin, cos, 0), z = (0, 0, 1):
  X'   = t_h + G z
  X''  = kappa n_h + G' z
  X''' = -kappa^2 t_h + kappa' n_h + G'' z
so |X' x X''|^2 = kappa^2 (1 + G^2) + G'^2, det(X', X'', X''') =
G kappa^3 - G' kappa' + kappa G'', and
  kappa_3d = |X' x X''| / |X'|^3,  tau_3d = det / |X' x X''|^2.
The acceleration of P(t) = X(s(t)) is A = X'' v_h^2 + X' a_h; its component
along n_h (the horizontal normal, which gravity does not touch) is the
lateral acceleration v_h^2 kappa_h felt on an unbanked road.

Module API (see the README for the CLI):
  Plan, Profile, Road                 geometry, Road.geometry(s) -> dict
  SpeedProfile.plan(...)              speed phases, .state(t), .time_at(s)
  SCENARIOS, build_scenario(name, laps=None)
  generate(name, seed, **options) -> Log;  Log.write(out_dir, fmt, name)
  enu_to_geodetic, geodetic_to_enu, geodetic_to_ecef, ecef_to_geodetic
  load_truth, load_frenetkit_csv, match_samples, compare, run_frenetkit
"""
import argparse
import csv
import datetime
import json
import math
import os
import secrets
import subprocess
import sys
from xml.sax.saxutils import escape, quoteattr

import numpy as np

VERSION = 1
G0 = 9.80665                 # standard gravity, m/s^2 (frenetkit's default too)
WGS84_A = 6378137.0
WGS84_F = 1 / 298.257223563
WGS84_E2 = WGS84_F * (2 - WGS84_F)
EPOCH = datetime.datetime(2026, 5, 1, 10, 0, 0, tzinfo=datetime.timezone.utc)
DEFAULT_ORIGIN = (47.3769, 8.5417, 408.0)   # Zurich: mid-latitude, positive h

# Curvatures at a join must agree to this (1/m): the plan is C2 by
# construction, and a mismatch is a scenario bug, not rounding (which is
# ~1e-17 here).
JOIN_TOL = 1e-12
# 16-point Gauss-Legendre on panels over which the heading turns by at most
# PANEL_PHASE rad: the integrand exp(i theta) is then a polynomial of degree
# 31 to ~(0.5/2)^32/32! ~ 1e-55, i.e. the quadrature is exact to rounding.
# Element ends are also recomputed with twice the panels (QUAD_CHECK).
GL_NODES, GL_WEIGHTS = np.polynomial.legendre.leggauss(16)
PANEL_PHASE = 0.5
QUAD_CHECK = 1e-12           # m: P vs 2P panels must agree to this
# ECEF -> geodetic: iterate until the latitude update moves the point by
# less than this along the meridian, or by at most 4 ulps of the latitude:
# one ulp is ~7e-10 m at mid-latitudes, so the iteration can end in a
# rounding 2-cycle just above 1e-9 m (it gets there in 3-4 steps, the
# contraction factor being ~e^2 h / N).
GEO_CONVERGED = 1e-9


# --------------------------------------------------------------------------
# geodesy (WGS84), vectorised; angles in degrees at the interface

def geodetic_to_ecef(lat, lon, h):
    la, lo = np.radians(lat), np.radians(lon)
    sl, cl = np.sin(la), np.cos(la)
    n = WGS84_A / np.sqrt(1 - WGS84_E2 * sl * sl)
    h = np.asarray(h, float)
    return np.stack([(n + h) * cl * np.cos(lo), (n + h) * cl * np.sin(lo),
                     (n * (1 - WGS84_E2) + h) * sl], axis=-1)


def ecef_to_geodetic(xyz):
    """(lat, lon, h) of ECEF points (..., 3) by the fixed-point iteration
    tan(lat) = z / (p (1 - e^2 N / (N + h))), converged to GEO_CONVERGED;
    h = p cos(lat) + z sin(lat) - a sqrt(1 - e^2 sin^2 lat) is well
    conditioned at every latitude (unlike p / cos(lat) - N)."""
    xyz = np.asarray(xyz, float)
    x, y, z = (np.ascontiguousarray(xyz[..., j]) for j in range(3))
    lon = np.arctan2(y, x)
    p = np.hypot(x, y)
    lat = np.arctan2(z, p * (1 - WGS84_E2))
    for _ in range(30):
        sl = np.sin(lat)
        w = np.sqrt(1 - WGS84_E2 * sl * sl)
        n = WGS84_A / w
        h = p * np.cos(lat) + z * sl - WGS84_A * w
        new = np.arctan2(z, p * (1 - WGS84_E2 * n / (n + h)))
        d = np.abs(new - lat)
        step = np.max(d * (n + h), initial=0.0)
        lat = new
        if np.all((d * (n + h) < GEO_CONVERGED) | (d <= 4 * np.spacing(np.abs(lat)))):
            break
    else:
        raise RuntimeError(f"ecef_to_geodetic: no convergence (step {step:g} m)")
    sl = np.sin(lat)
    h = p * np.cos(lat) + z * sl - WGS84_A * np.sqrt(1 - WGS84_E2 * sl * sl)
    return np.degrees(lat), np.degrees(lon), h


def enu_basis(lat0, lon0):
    """Rows: the east, north, up unit vectors at (lat0, lon0) in ECEF."""
    la, lo = math.radians(lat0), math.radians(lon0)
    return np.array([[-math.sin(lo), math.cos(lo), 0.0],
                     [-math.sin(la) * math.cos(lo), -math.sin(la) * math.sin(lo), math.cos(la)],
                     [math.cos(la) * math.cos(lo), math.cos(la) * math.sin(lo), math.sin(la)]])


# The rotations below are written out element by element instead of with
# "@": numpy's matmul goes through BLAS only when the operands are aligned,
# and BLAS (FMA, blocking) rounds differently from the plain loop, so the
# last bits -- and so the files -- would depend on where malloc put the
# arrays. Element-wise IEEE operations give the same bits every run.

def _rotate(a, b, c, m):
    """Rows (a, b, c) times the 3x3 matrix m: (a m00 + b m10 + c m20, ...)."""
    return [a * m[0, j] + b * m[1, j] + c * m[2, j] for j in range(3)]


def enu_to_geodetic(e, n, u, origin=DEFAULT_ORIGIN):
    lat0, lon0, h0 = origin
    x0 = geodetic_to_ecef(lat0, lon0, h0)
    e, n, u = np.broadcast_arrays(np.asarray(e, float), np.asarray(n, float), np.asarray(u, float))
    d = _rotate(e, n, u, enu_basis(lat0, lon0))
    return ecef_to_geodetic(np.stack([x0[j] + d[j] for j in range(3)], axis=-1))


def geodetic_to_enu(lat, lon, h, origin=DEFAULT_ORIGIN):
    """The inverse (what GeographicLib's LocalCartesian does): (e, n, u)."""
    lat0, lon0, h0 = origin
    d = geodetic_to_ecef(lat, lon, h) - geodetic_to_ecef(lat0, lon0, h0)
    e, n, u = _rotate(d[..., 0], d[..., 1], d[..., 2], enu_basis(lat0, lon0).T)
    return e, n, u


# --------------------------------------------------------------------------
# horizontal plan

class Element:
    """One plan element: curvature k0 + (k1 - k0) sigma / L on [0, L]
    (straight: 0, arc: constant, clothoid: linear). group/role name the
    feature it belongs to (turn3 / entry, arc, exit); v is the cruise
    horizontal speed the speed planner uses on it."""

    def __init__(self, kind, L, k0, k1, v, group, role):
        if not L > 0:
            raise ValueError(f"{kind} of length {L}: lengths must be > 0")
        self.kind, self.L, self.k0, self.k1 = kind, float(L), float(k0), float(k1)
        self.v, self.group, self.role = v, group, role
        self.s0 = self.x0 = self.y0 = self.th0 = 0.0
        self.panels = max(1, math.ceil(max(abs(k0), abs(k1)) * L / PANEL_PHASE))

    def local(self, sigma, panels=None):
        """x, y, theta, kappa, dkappa/ds at local arclengths sigma."""
        sigma = np.asarray(sigma, float)
        c = (self.k1 - self.k0) / self.L
        th = self.th0 + self.k0 * sigma + 0.5 * c * sigma * sigma
        k = self.k0 + c * sigma
        if self.kind == "straight":
            x = self.x0 + sigma * math.cos(self.th0)
            y = self.y0 + sigma * math.sin(self.th0)
        elif self.kind == "arc":
            # chord 2 sin(k sigma / 2) / k along the mean heading: no
            # cancellation for small k sigma (unlike sin(th) - sin(th0)).
            half = 0.5 * self.k0 * sigma
            chord = np.where(half == 0, sigma, 2 * np.sin(half) / self.k0)
            x = self.x0 + chord * np.cos(self.th0 + half)
            y = self.y0 + chord * np.sin(self.th0 + half)
        else:
            x, y = self._clothoid(sigma, c, panels or self.panels)
        return x, y, th, k, np.full_like(sigma, c)

    def _clothoid(self, sigma, c, panels):
        # Composite Gauss-Legendre on [0, sigma] with a fixed panel count per
        # element: the nodes move continuously with sigma, so the result is
        # smooth in sigma to rounding (what finite-difference checks need).
        sig = np.atleast_1d(sigma)[:, None]
        frac = (np.arange(panels)[:, None] + 0.5 * (GL_NODES[None, :] + 1)).ravel() / panels
        u = sig * frac[None, :]
        th = self.th0 + self.k0 * u + 0.5 * c * u * u
        w = np.tile(GL_WEIGHTS, panels)[None, :] * sig / (2 * panels)
        x = self.x0 + np.sum(w * np.cos(th), axis=1)
        y = self.y0 + np.sum(w * np.sin(th), axis=1)
        return x.reshape(np.shape(sigma)), y.reshape(np.shape(sigma))

    def describe(self):
        return {"kind": self.kind, "group": self.group, "role": self.role,
                "station_start": self.s0, "length": self.L, "kappa_start": self.k0,
                "kappa_end": self.k1, "speed": self.v, "start": [self.x0, self.y0],
                "heading_start_deg": math.degrees(self.th0)}


class Plan:
    """A horizontal alignment built element by element from (x0, y0) with
    heading heading_deg (from east, counter-clockwise). Every join must be
    curvature-continuous (JOIN_TOL): that is what makes the road C2."""

    def __init__(self, x0=0.0, y0=0.0, heading_deg=0.0):
        self.elements = []
        self._x, self._y, self._th, self._k, self._s = x0, y0, math.radians(heading_deg), 0.0, 0.0
        self._groups = 0

    @property
    def length(self):
        return self._s

    def end_state(self):
        return self._x, self._y, self._th, self._k

    def _add(self, kind, L, k0, k1, v, group, role):
        if abs(k0 - self._k) > JOIN_TOL:
            raise ValueError(f"{kind} at s = {self._s:.3f}: curvature {k0:g} after {self._k:g} "
                             "(joins must be curvature-continuous: add a clothoid)")
        if v is None or not v > 0:
            raise ValueError(f"{kind} at s = {self._s:.3f}: needs a cruise speed v > 0")
        el = Element(kind, L, k0, k1, v, group, role)
        el.s0, el.x0, el.y0, el.th0 = self._s, self._x, self._y, self._th
        x, y, th, _, _ = el.local(np.array([el.L]))
        if kind == "clothoid":
            x2, y2, _, _, _ = el.local(np.array([el.L]), panels=2 * el.panels)
            err = math.hypot(x2[0] - x[0], y2[0] - y[0])
            if err > QUAD_CHECK:
                raise RuntimeError(f"clothoid quadrature not converged ({err:g} m)")
        self._x, self._y, self._th, self._k = float(x[0]), float(y[0]), float(th[0]), k1
        self._s += el.L
        self.elements.append(el)
        return self

    def _group(self, group, prefix):
        if group is None:
            self._groups += 1
            group = f"{prefix}{self._groups}"
        return group

    # elements -------------------------------------------------------------
    def straight(self, L, v=None, group=None, role="straight"):
        return self._add("straight", L, 0.0, 0.0, v, group or "straight", role)

    def arc(self, R, angle_deg, side="left", v=None, group=None, role="arc"):
        k = _signed(R, side)
        return self._add("arc", R * math.radians(angle_deg), k, k, v, group or "arc", role)

    def clothoid(self, L, k0, k1, v=None, group=None, role="clothoid"):
        return self._add("clothoid", L, k0, k1, v, group or "clothoid", role)

    # compositions ---------------------------------------------------------
    def turn(self, R, angle_deg, side, Lc, v, group=None):
        """Straight-to-straight turn: clothoid 0 -> 1/R (length Lc), arc,
        clothoid back to 0; angle_deg is the total deflection (the two
        clothoids turn by Lc / 2R each, the arc by the rest)."""
        group = self._group(group, "turn")
        arc = math.radians(angle_deg) - Lc / R
        if not arc > 0:
            raise ValueError(f"turn R={R}: clothoids of {Lc} m leave no arc of {angle_deg} deg")
        k = _signed(R, side)
        self.clothoid(Lc, 0.0, k, v, group, "entry")
        self._add("arc", R * arc, k, k, v, group, "arc")
        return self.clothoid(Lc, k, 0.0, v, group, "exit")

    def sbend(self, R1, a1_deg, side1, R2, a2_deg, Lc, Lrev, v, group=None):
        """Reverse curve: clothoid 0 -> k1, arc R1 (a1_deg of its own), a
        reversing clothoid k1 -> k2 of length Lrev (the inflection inside
        it), arc R2 (a2_deg), clothoid k2 -> 0."""
        group = self._group(group, "sbend")
        k1 = _signed(R1, side1)
        k2 = -math.copysign(1 / R2, k1)
        self.clothoid(Lc, 0.0, k1, v, group, "entry")
        self._add("arc", R1 * math.radians(a1_deg), k1, k1, v, group, "arc1")
        self.clothoid(Lrev, k1, k2, v, group, "reverse")
        self._add("arc", R2 * math.radians(a2_deg), k2, k2, v, group, "arc2")
        return self.clothoid(Lc, k2, 0.0, v, group, "exit")

    def roundabout(self, R=15.0, angle_deg=270.0, R_dev=25.0, dev_deg=20.0, Lc=15.0,
                   Lrev=20.0, v=6.5, group=None):
        """Right-hand traffic: deflect right on entry (clothoid to -1/R_dev,
        arc dev_deg), reverse into the circle (clothoid -1/R_dev -> 1/R),
        circulate counter-clockwise angle_deg on the circle's own arc,
        reverse out and deflect right again, clothoid back to 0."""
        group = self._group(group, "roundabout")
        kd, kc = -1 / R_dev, 1 / R
        self.clothoid(Lc, 0.0, kd, v, group, "entry")
        self._add("arc", R_dev * math.radians(dev_deg), kd, kd, v, group, "entry_arc")
        self.clothoid(Lrev, kd, kc, v, group, "entry_reverse")
        self._add("arc", R * math.radians(angle_deg), kc, kc, v, group, "circle")
        self.clothoid(Lrev, kc, kd, v, group, "exit_reverse")
        self._add("arc", R_dev * math.radians(dev_deg), kd, kd, v, group, "exit_arc")
        return self.clothoid(Lc, kd, 0.0, v, group, "exit")

    # evaluation -----------------------------------------------------------
    def eval(self, s):
        """x, y, theta, kappa, dkappa at stations s (clipped to [0, L])."""
        s = np.clip(np.asarray(s, float), 0.0, self._s)
        starts = np.array([e.s0 for e in self.elements])
        idx = np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(self.elements) - 1)
        out = [np.empty_like(s) for _ in range(5)]
        for i in np.unique(idx):
            m = idx == i
            el = self.elements[i]
            for o, val in zip(out, el.local(s[m] - el.s0)):
                o[m] = val
        return (*out, idx)

    def breaks(self):
        return [e.s0 for e in self.elements] + [self._s]


def _signed(R, side):
    if side not in ("left", "right"):
        raise ValueError(f"side {side!r}: left or right")
    return (1.0 if side == "left" else -1.0) / R


# --------------------------------------------------------------------------
# vertical profile

class Profile:
    """Height U(s): pieces of constant grade and parabolic vertical curves
    (grade linear in s: constant vertical curvature G'). Beyond its last
    piece the last grade goes on. Grades are fractions (0.05 = 5 %)."""

    def __init__(self, u0=0.0, grade=0.0):
        self.pieces = []       # (s0, L, u0, g0, c): U = u0 + g0 x + c x^2 / 2
        self._s, self._u, self._g = 0.0, float(u0), float(grade)
        self.u0, self.g0 = float(u0), float(grade)

    @property
    def length(self):
        return self._s

    def const(self, L):
        return self._piece(L, 0.0)

    def vcurve(self, L, grade):
        return self._piece(L, (grade - self._g) / L)

    def _piece(self, L, c):
        if not L > 0:
            raise ValueError(f"profile piece of length {L}")
        self.pieces.append((self._s, float(L), self._u, self._g, c))
        self._u += self._g * L + 0.5 * c * L * L
        self._g += c * L
        self._s += L
        return self

    def until(self, s_end):
        """A constant-grade piece up to station s_end (if any left)."""
        if s_end > self._s + 1e-9:
            self.const(s_end - self._s)
        return self

    def eval(self, s):
        """U, G, G', G'' at stations s."""
        s = np.asarray(s, float)
        if not self.pieces:
            return self.u0 + self.g0 * s, np.full_like(s, self.g0), np.zeros_like(s), np.zeros_like(s)
        starts = np.array([p[0] for p in self.pieces])
        idx = np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(self.pieces) - 1)
        s0, L, u0, g0, c = (np.array([p[k] for p in self.pieces])[idx] for k in range(5))
        x = s - s0
        beyond = x > L         # past the last piece: its end grade, no curvature
        xe = np.minimum(x, L)
        u = u0 + g0 * xe + 0.5 * c * xe * xe
        g = g0 + c * xe
        u = np.where(beyond, u + g * (x - L), u)
        cc = np.where(beyond, 0.0, c)
        return u, g, cc, np.zeros_like(s)

    def breaks(self):
        return [p[0] for p in self.pieces] + ([self._s] if self.pieces else [])

    def describe(self):
        return [{"station_start": p[0], "length": p[1], "height_start": p[2],
                 "grade_start_percent": 100 * p[3], "grade_end_percent": 100 * (p[3] + p[4] * p[1]),
                 "vertical_curvature": p[4],
                 "kind": "vertical_curve" if p[4] else "grade"} for p in self.pieces]


# --------------------------------------------------------------------------
# road = plan + profile

class Road:
    def __init__(self, plan, profile=None, closed=False):
        self.plan, self.profile, self.closed = plan, profile or Profile(), closed
        if closed:
            c = self.closure()
            # The circuits here close by symmetry (exactly, up to rounding of
            # ~1e-13 m): 1e-9 m is far above rounding, far below anything
            # a receiver could see.
            if c["gap_m"] > 1e-9 or c["heading_gap_rad"] > 1e-12 or c["kappa_gap"] > JOIN_TOL \
               or c["height_gap_m"] > 1e-9 or c["grade_gap"] > 1e-12:
                raise ValueError(f"circuit does not close: {c}")

    @property
    def length(self):
        return self.plan.length

    def closure(self):
        """How far the plan's and the profile's ends are from their starts
        (gap in position, heading mod 2 pi, curvature, height, grade)."""
        L = self.length
        x, y, th, k, _, _ = self.plan.eval(np.array([0.0, L]))
        u, g, dg, _ = self.profile.eval(np.array([0.0, L]))
        turn = th[1] - th[0]
        return {"gap_m": float(math.hypot(x[1] - x[0], y[1] - y[0])),
                "total_turning_deg": math.degrees(turn),
                "heading_gap_rad": float(abs(math.remainder(turn, 2 * math.pi))),
                "kappa_gap": float(abs(k[1] - k[0])),
                "height_gap_m": float(abs(u[1] - u[0])), "grade_gap": float(abs(g[1] - g[0])),
                "vertical_curvature_gap": float(abs(dg[1] - dg[0]))}

    def station(self, s):
        s = np.asarray(s, float)
        if not self.closed:
            return s, np.zeros(s.shape, int)
        lap = np.floor(s / self.length)
        return s - lap * self.length, lap.astype(int)

    def geometry(self, s):
        """Exact truth at cumulative stations s: dict of arrays (see the
        module docstring for the formulas)."""
        st, lap = self.station(s)
        e, n, th, k, dk, el = self.plan.eval(st)
        u, G, dG, ddG = self.profile.eval(st)
        cross2 = k * k * (1 + G * G) + dG * dG
        norm1 = np.sqrt(1 + G * G)
        k3 = np.sqrt(cross2) / norm1 ** 3
        with np.errstate(invalid="ignore", divide="ignore"):
            tau = np.where(cross2 > 0, (G * k ** 3 - dG * dk + k * ddG) / cross2, np.nan)
        c, sn = np.cos(th), np.sin(th)
        return {"station": st, "lap": lap, "element": el, "east": e, "north": n, "up": u,
                "theta": th, "kappa_h": k, "dkappa_h": dk, "grade": G, "dgrade": dG,
                "ddgrade": ddG, "kappa_3d": k3, "tau_3d": tau,
                "tangent": np.stack([c / norm1, sn / norm1, G / norm1], axis=-1),
                "n_h": np.stack([-sn, c, np.zeros_like(c)], axis=-1)}

    def breaks(self):
        """Stations where some derivative of X jumps (element joins: kappa';
        vertical curve ends: G'): finite differences must not straddle them."""
        return sorted(set(self.plan.breaks()) | set(self.profile.breaks()))

    def turns(self):
        """One record per arc: radius, side, where it is; the turn's extent
        includes the clothoids next to the arc."""
        els = self.plan.elements
        out = []
        for i, el in enumerate(els):
            if el.kind != "arc":
                continue
            R = 1 / abs(el.k0)
            a = i - 1 if i > 0 and els[i - 1].kind == "clothoid" else i
            b = i + 1 if i + 1 < len(els) and els[i + 1].kind == "clothoid" else i
            th_c = el.th0 + 0.5 * el.k0 * el.L
            xm, ym, _, _, _ = el.local(np.array([0.5 * el.L]))
            # centre: R to the inside of the arc's middle point
            cx, cy = xm[0] - math.sin(th_c) / el.k0, ym[0] + math.cos(th_c) / el.k0
            out.append({"group": el.group, "role": el.role, "element": i, "radius": R,
                        "side": "left" if el.k0 > 0 else "right",
                        "arc_angle_deg": math.degrees(abs(el.k0) * el.L),
                        "turn_angle_deg": math.degrees(sum(
                            0.5 * (e.k0 + e.k1) * e.L for e in els[a:b + 1])),
                        "station_start": el.s0, "station_end": el.s0 + el.L,
                        "middle_half": [el.s0 + 0.25 * el.L, el.s0 + 0.75 * el.L],
                        "turn_start": els[a].s0, "turn_end": els[b].s0 + els[b].L,
                        "speed_h": el.v, "design_lateral_g": el.v ** 2 / R / G0,
                        "center": [float(cx), float(cy)]})
        return out


# --------------------------------------------------------------------------
# speed profile

# Quintic smootherstep S(x) = 10x^3 - 15x^4 + 6x^5: S'(0) = S'(1) = 0 and
# S''(0) = S''(1) = 0, so the acceleration is C1 and the jerk continuous;
# peak |S'| = 15/8, peak |S''| = 10/sqrt(3). A ramp from v1 to v2 over T
# has peak acceleration 15/8 |dv| / T, and covers (v1 + v2) T / 2.
S_PEAK = 15 / 8
S2_PEAK = 10 / math.sqrt(3)
CRUISE, RAMP, DWELL = 0, 1, 2


class SpeedProfile:
    """The horizontal speed v_h(t) as consecutive phases (cruise, ramp,
    dwell); s(t) is their exact integral (polynomials)."""

    def __init__(self, phases, a_max):
        self.phases = phases   # dicts: t0, T, s0, v1, v2, kind
        self.a_max = a_max
        self._t0 = np.array([p["t0"] for p in phases])
        self._T = np.array([p["T"] for p in phases])
        self._s0 = np.array([p["s0"] for p in phases])
        self._v1 = np.array([p["v1"] for p in phases])
        self._v2 = np.array([p["v2"] for p in phases])
        self._kind = np.array([p["kind"] for p in phases])

    @property
    def duration(self):
        return float(self._t0[-1] + self._T[-1])

    @property
    def distance(self):
        return float(self.state(np.array([self.duration]))[0][0])

    @classmethod
    def plan(cls, zones, stops, a_max, rest_start=0.0, rest_end=0.0):
        """zones: contiguous (s_begin, s_end, v) covering the trip, v > 0;
        stops: (s, dwell) inside the trip. The trip starts and ends at rest.
        Slowing down ends where the slower zone (or stop) begins, speeding
        up starts where the slower zone (or stop) ends; a zone too short for
        its ramps is an error (the scenario must give more room)."""
        merged = []
        for a, b, v in zones:            # equal neighbours are one zone
            if merged and merged[-1][2] == v and abs(merged[-1][1] - a) < 1e-9:
                merged[-1] = (merged[-1][0], b, v)
            else:
                merged.append((a, b, v))
        stop_at = {}
        cuts = set()
        for s, dwell in stops:
            hit = [b for _, b, _ in merged[:-1] if abs(b - s) < 1e-9]
            s = hit[0] if hit else s
            stop_at[s] = dwell
            if not hit:
                cuts.add(s)
        segs = []                         # (a, b, v, stop_after)
        for a, b, v in merged:
            inner = sorted(c for c in cuts if a < c < b)
            edges = [a] + inner + [b]
            for x, y in zip(edges, edges[1:]):
                segs.append([x, y, v])
        end = segs[-1][1]

        def ramp_T(dv):
            return S_PEAK * abs(dv) / a_max

        phases = []
        t, s = 0.0, segs[0][0]

        def push(kind, T, v1, v2):
            nonlocal t, s
            if T <= 0:
                return
            phases.append({"t0": t, "T": T, "s0": s, "v1": v1, "v2": v2, "kind": kind})
            t += T
            s += 0.5 * (v1 + v2) * T if kind != DWELL else 0.0

        push(DWELL, rest_start, 0.0, 0.0)
        for i, (a, b, v) in enumerate(segs):
            v_in = 0.0 if i == 0 or segs[i - 1][1] in stop_at else segs[i - 1][2]
            last = i == len(segs) - 1
            v_out = 0.0 if last or b in stop_at else segs[i + 1][2]
            up = ramp_T(v - v_in) if v_in < v else 0.0      # speeding up: in this zone
            down = ramp_T(v - v_out) if v_out < v else 0.0  # slowing down: in this zone
            d_up, d_down = 0.5 * (v_in + v) * up, 0.5 * (v + v_out) * down
            cruise = (b - a) - d_up - d_down
            if cruise < -1e-9:
                raise ValueError(f"zone [{a:.1f}, {b:.1f}] m at {v} m/s: its ramps need "
                                 f"{d_up + d_down:.1f} m (a_max {a_max} m/s^2)")
            push(RAMP, up, v_in, v)
            push(CRUISE, max(cruise, 0.0) / v, v, v)
            push(RAMP, down, v, v_out)
            if b in stop_at and not last:
                push(DWELL, stop_at[b], 0.0, 0.0)
            s = b                          # the ramps' ends are exact to rounding
        push(DWELL, rest_end, 0.0, 0.0)
        if abs(s - end) > 1e-6:
            raise RuntimeError(f"speed plan ends at {s}, road at {end}")
        return cls(phases, a_max)

    def state(self, t):
        """s, v_h, a_h, jerk and a 'stopped' flag (v_h == 0) at times t."""
        t = np.asarray(t, float)
        i = np.clip(np.searchsorted(self._t0, t, side="right") - 1, 0, len(self.phases) - 1)
        T, v1, v2, kind = self._T[i], self._v1[i], self._v2[i], self._kind[i]
        tau = np.clip(t - self._t0[i], 0.0, T)
        x = np.where(T > 0, tau / np.where(T > 0, T, 1), 0.0)
        dv = v2 - v1
        Tn = np.where(T > 0, T, 1.0)
        ramp = kind == RAMP
        S = x ** 3 * (10 - 15 * x + 6 * x * x)
        S1 = 30 * x * x * (1 - x) ** 2
        S2 = 60 * x * (1 - x) * (1 - 2 * x)
        P = x ** 4 * (2.5 - 3 * x + x * x)          # integral of S from 0 to x
        s = self._s0[i] + np.where(ramp, v1 * tau + dv * Tn * P, v1 * tau)
        v = np.where(ramp, v1 + dv * S, v1)
        a = np.where(ramp, dv * S1 / Tn, 0.0)
        j = np.where(ramp, dv * S2 / Tn ** 2, 0.0)
        return s, v, a, j, v == 0

    def time_at(self, s):
        """The first time the vehicle reaches station s (bisection to 1e-9 s
        inside the phase that contains it)."""
        s = np.atleast_1d(np.asarray(s, float))
        ends = self._s0 + 0.5 * (self._v1 + self._v2) * self._T * (self._kind != DWELL)
        out = np.empty_like(s)
        for k, sk in enumerate(s):
            cand = np.nonzero((self._kind != DWELL) & (self._s0 <= sk + 1e-12) & (ends >= sk - 1e-12))[0]
            if len(cand) == 0:
                out[k] = np.nan
                continue
            i = cand[0]
            lo, hi = self._t0[i], self._t0[i] + self._T[i]
            for _ in range(80):   # 2^-80 of a phase: far below 1e-9 s
                mid = 0.5 * (lo + hi)
                if self.state(np.array([mid]))[0][0] < sk:
                    lo = mid
                else:
                    hi = mid
            out[k] = 0.5 * (lo + hi)
        return out

    def describe(self):
        names = {CRUISE: "cruise", RAMP: "ramp", DWELL: "dwell"}
        return [{"t_start": p["t0"], "duration": p["T"], "station_start": p["s0"],
                 "speed_start": p["v1"], "speed_end": p["v2"], "kind": names[p["kind"]]}
                for p in self.phases]

    def peaks(self):
        ramps = [p for p in self.phases if p["kind"] == RAMP]
        return {"max_abs_accel_h": max([S_PEAK * abs(p["v2"] - p["v1"]) / p["T"] for p in ramps], default=0.0),
                "max_abs_jerk_h": max([S2_PEAK * abs(p["v2"] - p["v1"]) / p["T"] ** 2 for p in ramps], default=0.0)}


# --------------------------------------------------------------------------
# truth at times

def truth_at(road, speed, t):
    """Exact truth at times t: dict of arrays (columns of the truth file
    plus vectors)."""
    t = np.asarray(t, float)
    s, vh, ah, _, stopped = speed.state(t)
    g = road.geometry(s)
    G, dG, k = g["grade"], g["dgrade"], g["kappa_h"]
    n1 = np.sqrt(1 + G * G)
    v = vh * n1
    # a_t = d|P'|/dt = a_h sqrt(1+G^2) + v_h^2 G G' / sqrt(1+G^2)
    at = ah * n1 + vh * vh * G * dG / n1
    th = g["theta"]
    th_h = np.stack([np.cos(th), np.sin(th), np.zeros_like(th)], axis=-1)
    zz = np.zeros_like(th_h)
    zz[:, 2] = 1.0
    acc = (k * vh * vh)[:, None] * g["n_h"] + (dG * vh * vh)[:, None] * zz \
        + ah[:, None] * (th_h + G[:, None] * zz)
    lat_acc = k * vh * vh
    # specific force (what an accelerometer in the car reads), in the car's
    # frame forward T, left n_h, up T x n_h (unbanked road)
    f = acc + G0 * zz
    up_v = np.cross(g["tangent"], g["n_h"])
    g.update({"t": t, "s": s, "speed": v, "speed_h": vh, "a_h": ah, "a_tangential": at,
              "acceleration": acc, "lateral_acc": lat_acc, "lateral_g": lat_acc / G0,
              "longitudinal_g": at / G0,
              "g_longitudinal_specific": np.sum(f * g["tangent"], axis=1) / G0,
              "g_vertical_specific": np.sum(f * up_v, axis=1) / G0,
              "stopped": stopped})
    return g


# --------------------------------------------------------------------------
# scenarios

class Scenario:
    def __init__(self, name, description, road, stops, a_max, laps=1, rest_start=0.0,
                 rest_end=0.0, defaults=None):
        self.name, self.description, self.road = name, description, road
        self.stops, self.a_max, self.laps = list(stops), a_max, laps
        self.defaults = defaults or {}
        L = road.length
        zones = []
        for lap in range(laps):
            for el in road.plan.elements:
                zones.append((lap * L + el.s0, lap * L + el.s0 + el.L, el.v))
        self.speed = SpeedProfile.plan(zones, self.stops, a_max, rest_start, rest_end)
        self.rest_start, self.rest_end = rest_start, rest_end

    def stop_records(self):
        """Every interval at rest: the start and end rests and the stops."""
        out = []
        for p in self.speed.phases:
            if p["kind"] != DWELL:
                continue
            kind = "start" if p["t0"] == 0 else "end" if abs(p["t0"] + p["T"] - self.speed.duration) < 1e-9 \
                else "stop"
            g = self.road.geometry(np.array([p["s0"]]))
            out.append({"kind": kind, "t_start": p["t0"], "t_end": p["t0"] + p["T"],
                        "duration": p["T"], "s": p["s0"], "station": float(g["station"][0]),
                        "east": float(g["east"][0]), "north": float(g["north"][0]),
                        "up": float(g["up"][0])})
        return out


def _zone_speeds(R, lat_g):
    return math.sqrt(lat_g * G0 * R)


def _turns(laps):
    V = 25.0
    p = Plan()
    p.straight(400, v=V)
    # radius, deflection, side, clothoid length, speed (lateral g in brackets)
    spec = [(300, 45, "left", 50, 21.5),   # 0.157 g
            (120, 60, "right", 35, 17.0),  # 0.246 g
            (60, 90, "left", 25, 13.0),    # 0.287 g
            (30, 135, "right", 15, 10.0)]  # 0.340 g
    for k, (R, ang, side, Lc, v) in enumerate(spec):
        p.turn(R, ang, side, Lc, v=v, group=f"turn{k + 1}")
        p.straight(450, v=V)
    return Scenario("turns", "straights and clothoid turns of radius 300, 120, 60, 30 m at "
                    "0.16-0.34 g lateral, flat, from rest to rest",
                    Road(p), [], a_max=2.5)


def _roundabout(laps):
    p = Plan(heading_deg=90.0)
    p.straight(300, v=14.0)
    p.roundabout(R=15.0, angle_deg=270.0, R_dev=25.0, dev_deg=20.0, Lc=15.0, Lrev=20.0, v=6.5)
    p.straight(300, v=14.0)
    return Scenario("roundabout", "approach at 14 m/s, a 15 m roundabout circulated 270 deg at "
                    "6.5 m/s (0.29 g), entry and exit deflections R = 25 m, flat",
                    Road(p), [], a_max=2.5, rest_start=3.0, rest_end=3.0)


def _stops(laps):
    V, vc = 13.9, 5.5      # 50 km/h; corners R = 15-18 m at 0.17-0.21 g
    p = Plan()
    p.straight(350, v=V)
    p.turn(15, 90, "right", 8, v=vc, group="corner1")
    p.straight(350, v=V)
    p.turn(15, 90, "left", 8, v=vc, group="corner2")
    p.straight(350, v=V)
    p.turn(18, 90, "right", 8, v=vc, group="corner3")
    p.straight(250, v=V)
    s1 = 180.0                                          # mid-block light
    s2 = p.elements[4].s0 + p.elements[4].L             # stop line, then turn from rest
    s3 = p.elements[8].s0 + 170.0                       # mid-block light
    return Scenario("stops", "urban: 50 km/h blocks, 90 deg corners R = 15-18 m, three stops "
                    "(15 s mid-block, 40 s at a stop line before a corner, 25 s), 5 s at rest "
                    "at both ends",
                    Road(p), [(s1, 15.0), (s2, 40.0), (s3, 25.0)], a_max=2.5,
                    rest_start=5.0, rest_end=5.0)


def _hills(laps):
    p = Plan()
    p.straight(300, v=20.0)
    p.turn(250, 40, "right", 50, v=20.0)                 # 0.163 g
    p.straight(200, v=20.0)
    p.turn(80, 100, "left", 35, v=12.0)                  # 0.184 g
    p.straight(300, v=20.0)
    p.sbend(150, 30, "left", 150, 30, 30, 40, v=17.0)   # 0.196 g
    p.straight(300, v=20.0)
    prof = (Profile(0.0, 0.0).const(150).vcurve(150, 0.04).const(250).vcurve(200, 0.08)
            .const(250).vcurve(300, -0.06).const(200).vcurve(150, -0.02))
    prof.until(p.length)
    return Scenario("hills", "a country road with curves (R = 250, 80, S-bend 150/150 m) on "
                    "grades of +4, +8, -6, -2 % joined by parabolic vertical curves "
                    "(150-300 m): non-zero torsion where curves overlap",
                    Road(p, prof), [], a_max=2.5)


def _circuit_road():
    # Two identical halves, each turning by exactly 180 deg: the second is
    # the first turned by pi about the origin of displacements, so the loop
    # closes by symmetry (D + R_pi D = 0) and joins straight to straight.
    p = Plan()
    for _ in range(2):
        p.straight(270, v=20.0)
        p.turn(45, 120, "left", 20, v=10.5)               # 0.250 g
        p.straight(250, v=20.0)
        p.turn(90, 60, "left", 30, v=14.7)                # 0.245 g
        p.straight(250, v=20.0)
    L = p.length
    # A closed hill: rise g Lv/2 + g Lc, then fall the same; flat at the join.
    g, Lv, Lc = 0.03, 100.0, 150.0
    prof = Profile(0.0, 0.0).const(200).vcurve(Lv, g).const(Lc).vcurve(2 * Lv, -g).const(Lc) \
        .vcurve(Lv, 0.0)
    prof.until(L)
    return Road(p, prof, closed=True)


def _circuit(laps):
    laps = laps or 2
    return Scenario("circuit", f"a closed circuit (two 180 deg halves: R = 45 m hairpin and "
                    f"R = 90 m bend, 2016 m) with a closed 3 % hill, {laps} lap(s) from rest "
                    "to rest at the start line", _circuit_road(), [], a_max=2.5, laps=laps)


def _hike(laps):
    p = Plan(heading_deg=90.0)
    p.straight(60, v=1.3)
    for k in range(4):     # switchbacks up a slope: 180 deg hairpins R = 7 m
        p.turn(7, 180, "left" if k % 2 == 0 else "right", 4, v=1.0, group=f"switchback{k + 1}")
        p.straight(55, v=1.3)
    p.turn(25, 50, "right", 8, v=1.2, group="bend1")
    p.straight(120, v=1.3)
    p.turn(20, 70, "left", 8, v=1.2, group="bend2")
    p.straight(150, v=1.3)
    prof = Profile(0.0, 0.0).const(20).vcurve(20, 0.12).const(300).vcurve(30, 0.0).const(60) \
        .vcurve(30, -0.08)
    prof.until(p.length)
    s_break = 420.0        # on the flat top (370-430 m), in the straight after bend1
    return Scenario("hike", "a walk at 1.3 m/s (1.0 in 7 m switchbacks), 12 % up, -8 % down, "
                    "a 90 s break; fixes every 2.5-9 s (3-12 m), heights to 1 m",
                    Road(p, prof), [(s_break, 90.0)], a_max=0.5,
                    defaults={"interval": (2.5, 9.0), "jitter": 0.0, "sigma_h": 2.5,
                              "latlon_decimals": 6, "ele_decimals": 0})


def _mixed(laps):
    p = Plan(heading_deg=30.0)
    p.straight(300, v=13.9)
    p.turn(20, 90, "right", 10, v=6.5, group="corner1")      # 0.215 g
    p.straight(300, v=13.9)
    p.roundabout(R=18.0, angle_deg=270.0, R_dev=30.0, dev_deg=15.0, Lc=15.0, Lrev=20.0, v=7.0)
    p.straight(500, v=22.0)
    p.turn(120, 60, "left", 35, v=17.0, group="turn1")
    p.straight(400, v=22.0)
    p.sbend(60, 40, "right", 60, 40, 20, 30, v=12.0, group="sbend1")   # 0.245 g
    p.straight(350, v=22.0)
    p.turn(60, 90, "right", 25, v=13.0, group="turn2")
    p.straight(400, v=22.0)
    s_town = p.elements[12].s0          # town ends where the 500 m straight begins
    prof = Profile(0.0, 0.0).const(s_town + 200).vcurve(200, 0.05).const(300).vcurve(250, -0.03) \
        .const(300).vcurve(150, 0.0)
    prof.until(p.length)
    return Scenario("mixed", "town (a light, a corner, an 18 m roundabout), then a country road "
                    "with a 120 m turn, an S-bend, a 60 m turn over a 5 % hill; repeated fixes, "
                    "dropouts, two track segments, a few missing heights",
                    Road(p, prof), [(150.0, 20.0)], a_max=2.5, rest_start=10.0, rest_end=10.0,
                    defaults={"repeat_prob": 0.02, "dropouts": 2, "segments": 2,
                              "missing_ele": 0.01, "jitter": 0.05})


SCENARIOS = {"turns": _turns, "roundabout": _roundabout, "stops": _stops, "hills": _hills,
             "circuit": _circuit, "hike": _hike, "mixed": _mixed}


def build_scenario(name, laps=None):
    if name not in SCENARIOS:
        raise ValueError(f"scenario {name!r}: one of {', '.join(SCENARIOS)}")
    return SCENARIOS[name](laps)


# --------------------------------------------------------------------------
# sampling and receiver errors

OPTIONS = {  # the defaults every scenario starts from (Scenario.defaults override)
    "rate": 1.0,             # Hz (ignored when interval is given)
    "interval": None,        # (min, max) s: irregular intervals drawn uniformly
    "jitter": 0.02,          # s: time stamps moved by U(-jitter, jitter)
    "dropouts": 0,           # gaps with no fix
    "dropout_len": (3.0, 12.0),
    "repeat_prob": 0.0,      # probability a fix is written twice
    "sigma_h": 2.0,          # m, white noise per horizontal axis
    "sigma_v": None,         # m, white noise up (default 1.7 sigma_h)
    "bias": None,            # m, Gauss-Markov bias per horizontal axis (default sigma_h)
    "bias_v": None,          # m, up (default 1.7 bias)
    "bias_tau": 120.0,       # s, its correlation time
    "latlon_decimals": 8,    # 1e-8 deg = 1.1 mm
    "ele_decimals": 2,
    "missing_ele": 0.0,      # probability a fix has no height
    "time": "real",          # real | none | placeholder
    "segments": 1,           # GPX track segments (split at the largest gaps)
    "window": None,          # (t0, t1) s: log only that part of the trip (e.g. not
                             # the rest at the start: a log that starts moving)
    "origin": DEFAULT_ORIGIN,
    "laps": None,            # circuit: laps (default 2)
}
V_OVER_H = 1.7               # vertical / horizontal error: 1.5-2 in receivers


def resolve_options(scenario, opts):
    o = dict(OPTIONS)
    o.update(scenario.defaults)
    o.update({k: v for k, v in opts.items() if v is not None})
    if o["sigma_v"] is None:
        o["sigma_v"] = V_OVER_H * o["sigma_h"]
    if o["bias"] is None:
        o["bias"] = o["sigma_h"]
    if o["bias_v"] is None:
        o["bias_v"] = V_OVER_H * o["bias"]
    if o["time"] not in ("real", "none", "placeholder"):
        raise ValueError(f"time {o['time']!r}: real, none or placeholder")
    o["origin"] = tuple(float(x) for x in o["origin"])
    if o["interval"] is not None:
        o["interval"] = tuple(float(x) for x in o["interval"])
    o["dropout_len"] = tuple(float(x) for x in o["dropout_len"])
    if o["window"] is not None:
        o["window"] = tuple(float(x) for x in o["window"])
    return o


def fix_times(duration, o, rng_t, rng_d):
    """Fix times in integer milliseconds (what the files can carry; the
    truth is computed at exactly these), strictly increasing, and the
    dropout gaps removed."""
    if o["interval"]:
        a, b = o["interval"]
        n = int(duration / a) + 2
        t = np.concatenate([[0.0], np.cumsum(rng_t.uniform(a, b, n))])
    else:
        period = 1.0 / o["rate"]
        if not o["jitter"] < 0.45 * period:
            raise ValueError(f"jitter {o['jitter']} s must stay below 0.45 of the period {period} s")
        k = np.arange(int(math.floor(duration * o["rate"])) + 1)
        t = k * period + rng_t.uniform(-o["jitter"], o["jitter"], len(k))
    ms = np.unique(np.round(t[(t >= 0) & (t <= duration)] * 1000).astype(np.int64))
    ms = ms[(ms >= 0) & (ms <= round(duration * 1000))]
    if o["window"]:
        ms = ms[(ms >= o["window"][0] * 1000) & (ms <= o["window"][1] * 1000)]
    gaps = []
    for _ in range(int(o["dropouts"])):
        start = rng_d.uniform(0.1, 0.9) * duration
        length = rng_d.uniform(*o["dropout_len"])
        gaps.append((start, start + length))
        ms = ms[~((ms > start * 1000) & (ms < (start + length) * 1000))]
    return ms, sorted(gaps)


def receiver_errors(t, o, rng_w, rng_b):
    """ENU errors (n, 3): white noise plus a first-order Gauss-Markov bias,
    discretised exactly for irregular steps: b_k = phi b_(k-1) +
    sqrt(1 - phi^2) sigma w, phi = exp(-dt / tau) (stationary, std sigma)."""
    n = len(t)
    sig = np.array([o["sigma_h"], o["sigma_h"], o["sigma_v"]])
    white = rng_w.standard_normal((n, 3)) * sig
    bsig = np.array([o["bias"], o["bias"], o["bias_v"]])
    w = rng_b.standard_normal((n, 3))
    bias = np.empty((n, 3))
    bias[0] = w[0] * bsig
    for k in range(1, n):
        phi = math.exp(-(t[k] - t[k - 1]) / o["bias_tau"])
        bias[k] = phi * bias[k - 1] + math.sqrt(1 - phi * phi) * bsig * w[k]
    return white + bias, white, bias


# --------------------------------------------------------------------------
# generation

TRUTH_COLUMNS = ["index", "t", "s", "east", "north", "up", "speed", "kappa_h", "radius",
                 "kappa_3d", "tau_3d", "lateral_g", "longitudinal_g", "grade_percent",
                 "stopped", "repeated",
                 # beyond the brief's list
                 "speed_h", "a_tangential", "lateral_acc", "g_longitudinal_specific",
                 "g_vertical_specific", "heading_deg", "tangent_e", "tangent_n", "tangent_u",
                 "station", "lap", "element", "lat", "lon", "h", "meas_east", "meas_north",
                 "meas_up", "ele_missing", "segment"]


class Log:
    """A generated log: rows (one per written fix, repeated ones included),
    their truth (dict of arrays over the rows), and the metadata."""

    def __init__(self, scenario, seed, options, rows, truth, meta):
        self.scenario, self.seed, self.options = scenario, seed, options
        self.rows, self.truth, self.meta = rows, truth, meta

    def write(self, out_dir, fmt="gpx", name=None):
        """Writes NAME.gpx (or .csv), NAME_truth.csv, NAME_truth.json;
        returns their paths."""
        name = name or self.scenario.name
        os.makedirs(out_dir, exist_ok=True)
        ext = "gpx" if fmt in ("gpx", "gpx10") else "csv"
        paths = {"log": os.path.join(out_dir, f"{name}.{ext}"),
                 "truth": os.path.join(out_dir, f"{name}_truth.csv"),
                 "meta": os.path.join(out_dir, f"{name}_truth.json")}
        if fmt in ("gpx", "gpx10"):
            text = gpx_text(self.rows, self.options["time"], name, "1.1" if fmt == "gpx" else "1.0")
        elif fmt in ("csv", "csv-iso"):
            text = csv_text(self.rows, self.options["time"], iso=fmt == "csv-iso")
        else:
            raise ValueError(f"format {fmt!r}: gpx, gpx10, csv or csv-iso")
        _write(paths["log"], text)
        _write(paths["truth"], truth_text(self.truth))
        meta = dict(self.meta)
        meta["files"] = {"log": os.path.basename(paths["log"]), "format": fmt,
                         "truth": os.path.basename(paths["truth"])}
        meta["reproduce"] = (f"tests/gps/gps_synth.py {self.scenario.name} --seed {self.seed} "
                             + " ".join(self.meta["cli_options"]) + f" --format {fmt}"
                             + (f" --name {name}" if name != self.scenario.name else ""))
        _write(paths["meta"], json.dumps(_jsonable(meta), indent=1, sort_keys=True) + "\n")
        return paths


def _write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


def generate(name, seed, **opts):
    """Generates scenario NAME with SEED; opts override OPTIONS / the
    scenario's defaults (keys as in OPTIONS)."""
    scen = build_scenario(name, opts.get("laps"))
    o = resolve_options(scen, opts)
    # one stream per random ingredient: switching one on or off (repeats,
    # missing heights) leaves the others' draws unchanged
    rng_t, rng_d, rng_w, rng_b, rng_r, rng_e = (np.random.default_rng(s) for s in
                                                np.random.SeedSequence(seed).spawn(6))
    ms, gaps = fix_times(scen.speed.duration, o, rng_t, rng_d)
    t = ms / 1000.0
    tr = truth_at(scen.road, scen.speed, t)
    err, white, bias = receiver_errors(t, o, rng_w, rng_b)
    meas = np.stack([tr["east"], tr["north"], tr["up"]], axis=1) + err
    lat, lon, h = enu_to_geodetic(meas[:, 0], meas[:, 1], meas[:, 2], o["origin"])
    dl, de = int(o["latlon_decimals"]), int(o["ele_decimals"])
    lat_s = [f"{x:.{dl}f}" for x in lat]
    lon_s = [f"{x:.{dl}f}" for x in lon]
    ele_s = [f"{x:.{de}f}" for x in h]
    missing = rng_e.random(len(t)) < o["missing_ele"]
    missing[0] = False          # keep the first fix whole (a natural origin)
    for k in np.nonzero(missing)[0]:
        ele_s[k] = None
    # the written values read back, in ENU: the realised error of each fix
    mq = geodetic_to_enu(np.array([float(x) for x in lat_s]), np.array([float(x) for x in lon_s]),
                         np.array([float(x) if x is not None else 0.0 for x in ele_s]), o["origin"])
    mq = np.stack(mq, axis=1)
    mq[missing, 2] = np.nan
    # segments: split at the largest gaps between fixes
    nseg = max(1, int(o["segments"]))
    seg = np.zeros(len(t), int)
    if nseg > 1 and len(t) > nseg:
        cut = np.sort(np.argsort(-np.diff(t), kind="stable")[:nseg - 1] + 1)
        for c in cut:
            seg[c:] += 1
    # repeated fixes: the copy directly after its original
    rep = rng_r.random(len(t)) < o["repeat_prob"]
    rep[0] = False
    order = []
    for k in range(len(t)):
        order.append((k, 0))
        if rep[k]:
            order.append((k, 1))
    src = np.array([k for k, _ in order])
    repeated = np.array([r for _, r in order])
    n = len(src)
    truth = {"index": np.arange(n), "t": t[src], "repeated": repeated, "segment": seg[src],
             "meas_east": mq[src, 0], "meas_north": mq[src, 1], "meas_up": mq[src, 2],
             "ele_missing": missing[src].astype(int)}
    for key in ("s", "east", "north", "up", "speed", "kappa_h", "kappa_3d", "tau_3d",
                "lateral_g", "longitudinal_g", "speed_h", "a_tangential", "lateral_acc",
                "g_longitudinal_specific", "g_vertical_specific", "station", "lap", "element"):
        truth[key] = tr[key][src]
    truth["stopped"] = tr["stopped"][src].astype(int)
    with np.errstate(divide="ignore"):
        truth["radius"] = 1.0 / np.abs(truth["kappa_h"])
    truth["grade_percent"] = 100 * tr["grade"][src]
    truth["heading_deg"] = _wrap180(np.degrees(tr["theta"][src]))
    for k, c in enumerate("enu"):
        truth[f"tangent_{c}"] = tr["tangent"][src, k]
    tlat, tlon, th_ = enu_to_geodetic(tr["east"], tr["north"], tr["up"], o["origin"])
    truth["lat"], truth["lon"], truth["h"] = tlat[src], tlon[src], th_[src]
    rows = {"ms": ms[src], "lat": [lat_s[k] for k in src], "lon": [lon_s[k] for k in src],
            "ele": [ele_s[k] for k in src], "segment": seg[src]}
    meta = _meta(scen, seed, o, truth, gaps, err, white, bias, missing, rep)
    return Log(scen, seed, o, rows, truth, meta)


def _wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


def _meta(scen, seed, o, truth, gaps, err, white, bias, missing, rep):
    road, speed = scen.road, scen.speed
    t, st = truth["t"], truth["stopped"]
    stops = scen.stop_records()
    for sr in stops:
        inside = np.nonzero((t >= sr["t_start"]) & (t <= sr["t_end"]))[0]
        sr["fixes"] = [int(inside[0]), int(inside[-1])] if len(inside) else None
        la, lo, hh = enu_to_geodetic(sr["east"], sr["north"], sr["up"], o["origin"])
        sr["lat"], sr["lon"], sr["h"] = float(la), float(lo), float(hh)
    turns = road.turns()
    for tu in turns:
        passes = []
        for lap in range(scen.laps):
            off = lap * road.length
            ts = speed.time_at(np.array([tu["station_start"], tu["middle_half"][0],
                                         tu["middle_half"][1], tu["station_end"]]) + off)
            passes.append({"lap": lap, "t_arc": [float(ts[0]), float(ts[3])],
                           "t_middle_half": [float(ts[1]), float(ts[2])],
                           "fixes_middle_half": int(np.sum((t >= ts[1]) & (t <= ts[2])
                                                           & (truth["repeated"] == 0)))})
        tu["passes"] = passes
    cli = []
    for key, flag in (("rate", "--rate"), ("sigma_h", "--noise"), ("sigma_v", "--sigma-v"),
                      ("bias", "--bias"), ("bias_v", "--bias-v"), ("bias_tau", "--bias-tau"),
                      ("jitter", "--jitter"), ("dropouts", "--dropouts"),
                      ("repeat_prob", "--repeat"), ("missing_ele", "--missing-ele"),
                      ("latlon_decimals", "--latlon-decimals"), ("ele_decimals", "--ele-decimals"),
                      ("time", "--time"), ("segments", "--segments")):
        cli += [flag, str(o[key])]
    if o["interval"]:
        cli += ["--interval", f"{o['interval'][0]},{o['interval'][1]}"]
    if o["window"]:
        cli += ["--window", f"{o['window'][0]!r},{o['window'][1]!r}"]
    cli += ["--origin", ",".join(repr(x) for x in o["origin"])]
    if scen.name == "circuit":
        cli += ["--laps", str(scen.laps)]
    return {
        "generator": f"gps_synth {VERSION}", "scenario": scen.name,
        "description": scen.description, "seed": seed, "options": o, "cli_options": cli,
        "origin": {"lat": o["origin"][0], "lon": o["origin"][1], "h": o["origin"][2],
                   "frenetkit": "--origin " + ",".join(repr(x) for x in o["origin"])},
        "epoch": EPOCH.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "log": {"rows": int(len(t)), "unique_fixes": int(len(t) - truth["repeated"].sum()),
                "repeated": int(rep.sum()), "missing_elevations": int(missing.sum()),
                "dropouts": [{"t_start": a, "t_end": b} for a, b in gaps],
                "segments": int(truth["segment"].max() + 1) if len(t) else 0,
                "time": o["time"], "t_first": float(t[0]), "t_last": float(t[-1]),
                "stopped_rows": int(st.sum())},
        "road": {"length": road.length, "closed": road.closed, "laps": scen.laps,
                 "trip_distance": speed.distance, "closure": road.closure(),
                 "elements": [e.describe() for e in road.plan.elements],
                 "profile": road.profile.describe()},
        "speed": {"a_max": scen.a_max, "duration": speed.duration, **speed.peaks(),
                  "phases": speed.describe()},
        "stops": stops, "turns": turns,
        "errors": {"model": "white + first-order Gauss-Markov bias per ENU axis",
                   "sigma_h": o["sigma_h"], "sigma_v": o["sigma_v"], "bias_h": o["bias"],
                   "bias_v": o["bias_v"], "bias_tau": o["bias_tau"],
                   "realised_rms_enu": [float(x) for x in np.sqrt(np.mean(err ** 2, axis=0))],
                   "realised_white_rms_enu": [float(x) for x in np.sqrt(np.mean(white ** 2, axis=0))],
                   "realised_bias_rms_enu": [float(x) for x in np.sqrt(np.mean(bias ** 2, axis=0))]},
    }


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.bool_):
        return bool(x)
    return x


# --------------------------------------------------------------------------
# writers

def iso_time(ms):
    d = EPOCH + datetime.timedelta(milliseconds=int(ms))
    return d.strftime("%Y-%m-%dT%H:%M:%S") + f".{int(ms) % 1000:03d}Z"


def gpx_text(rows, time_mode, name, version="1.1"):
    ns = {"1.1": "http://www.topografix.com/GPX/1/1", "1.0": "http://www.topografix.com/GPX/1/0"}[version]
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<gpx version="{version}" creator="gps_synth" xmlns="{ns}">',
           f"<trk><name>{escape(name)}</name>"]
    seg = None
    for k in range(len(rows["ms"])):
        if rows["segment"][k] != seg:
            if seg is not None:
                out.append("</trkseg>")
            out.append("<trkseg>")
            seg = rows["segment"][k]
        parts = [f"<trkpt lat={quoteattr(rows['lat'][k])} lon={quoteattr(rows['lon'][k])}>"]
        if rows["ele"][k] is not None:
            parts.append(f"<ele>{rows['ele'][k]}</ele>")
        if time_mode == "real":
            parts.append(f"<time>{iso_time(rows['ms'][k])}</time>")
        elif time_mode == "placeholder":
            parts.append(f"<time>{iso_time(0)}</time>")
        out.append("".join(parts) + "</trkpt>")
    if seg is not None:
        out.append("</trkseg>")
    out.append("</trk>")
    out.append("</gpx>")
    return "\n".join(out) + "\n"


def csv_text(rows, time_mode, iso=False):
    """frenetkit's geodetic table: time,lat,lon,h (seconds from the first
    epoch, or ISO 8601 with iso) or lat,lon,h; a missing height is an empty
    field."""
    timed = time_mode != "none"
    out = ["time,lat,lon,h" if timed else "lat,lon,h"]
    for k in range(len(rows["ms"])):
        ms = rows["ms"][k] if time_mode == "real" else 0
        f = [rows["lat"][k], rows["lon"][k], rows["ele"][k] if rows["ele"][k] is not None else ""]
        if timed:
            f.insert(0, iso_time(ms) if iso else f"{ms // 1000}.{ms % 1000:03d}")
        out.append(",".join(f))
    return "\n".join(out) + "\n"


def truth_text(truth):
    cols = [truth[c].tolist() for c in TRUTH_COLUMNS]
    out = [",".join(TRUTH_COLUMNS)]
    for row in zip(*cols):
        out.append(",".join(repr(v) for v in row))   # repr: shortest exact
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------
# reading results back and comparing with frenetkit

def load_truth(path):
    """(truth columns as numpy arrays, metadata) from NAME_truth.csv (or
    its .json, or the log's path: the NAME_truth.* next to it)."""
    base = path
    for suffix in ("_truth.csv", "_truth.json", ".gpx", ".csv"):
        if base.endswith(suffix):
            base = base[:-len(suffix)]
            break
    with open(base + "_truth.csv") as f:
        rd = csv.DictReader(f)
        cols = {k: [] for k in rd.fieldnames}
        for r in rd:
            for k, v in r.items():
                cols[k].append(float(v))
    with open(base + "_truth.json") as f:
        meta = json.load(f)
    return {k: np.array(v) for k, v in cols.items()}, meta


def load_frenetkit_csv(path):
    """frenetkit's --csv output: {column: numpy array}."""
    with open(path) as f:
        rd = csv.DictReader(f)
        cols = {k: [] for k in rd.fieldnames}
        for r in rd:
            for k, v in r.items():
                cols[k].append(float(v) if v not in ("", None) else math.nan)
    return {k: np.array(v) for k, v in cols.items()}


def match_samples(fk, truth, meta, tol=5e-4):
    """Index into the truth rows for each frenetkit sample (-1: none).
    With real time stamps, by time (within tol s: the files carry
    milliseconds), so merged or dropped repeats do not matter; otherwise
    by order, all rows or the rows without the repeated copies."""
    n = len(next(iter(fk.values())))
    if meta["log"]["time"] == "real" and "t" in fk:
        tt = truth["t"]
        keep = np.nonzero(truth["repeated"] == 0)[0]
        ft = fk["t"]
        for offset in (0.0, tt[keep[0]] - ft[0]):   # frenetkit may start the clock at 0
            j = np.clip(np.searchsorted(tt[keep], ft + offset), 1, len(keep) - 1)
            near = np.where(np.abs(tt[keep][j - 1] - ft - offset) <= np.abs(tt[keep][j] - ft - offset),
                            j - 1, j)
            idx = keep[near]
            ok = np.abs(tt[idx] - ft - offset) <= tol
            if ok.mean() > 0.9:
                return np.where(ok, idx, -1)
    if n == len(truth["t"]):
        return np.arange(n)
    keep = np.nonzero(truth["repeated"] == 0)[0]
    if n == len(keep):
        return keep
    raise ValueError(f"cannot match {n} samples to {len(truth['t'])} truth rows "
                     f"({len(keep)} without repeats)")


def compare(fk, truth, meta, skip_ends=0, stop_margin=0.0, min_speed=0.0):
    """Compare frenetkit's per-sample output with the truth:
      coverage: among samples whose bar claims resolution (0 <
        curvature_error < curvature), the fraction with |kappa -
        kappa_3d_true| <= curvature_error; also over every finite bar;
      tightness: median and 90th percentile of bar / |error| there;
      turns: per arc and pass, the median of 1/kappa over the samples in
        the arc's middle half against the true radius (1/median kappa_3d)
        and the design radius, and frenetkit's g_lateral against the truth;
      speed and lateral g errors over the moving samples.
    Samples at rest (and within stop_margin s of a stop), slower than
    min_speed, or among the first/last skip_ends are left out of the
    statistics."""
    idx = match_samples(fk, truth, meta)
    n = len(idx)
    use = idx >= 0
    use[:skip_ends] = False
    if skip_ends:
        use[n - skip_ends:] = False
    ti = np.where(idx >= 0, idx, 0)
    t_true = truth["t"][ti]
    for sr in meta["stops"]:
        use &= ~((t_true >= sr["t_start"] - stop_margin) & (t_true <= sr["t_end"] + stop_margin))
    use &= truth["speed"][ti] > min_speed
    use &= truth["stopped"][ti] == 0
    kt = truth["kappa_3d"][ti]
    k, bar = fk["curvature"], fk["curvature_error"]
    err = np.abs(k - kt)
    finite = use & np.isfinite(bar) & np.isfinite(k)
    claims = finite & (bar < k)
    res = {"samples": int(n), "matched": int(np.sum(idx >= 0)), "used": int(use.sum()),
           "finite_bars": int(finite.sum()), "claiming": int(claims.sum())}

    def cover(m):
        return float(np.mean(err[m] <= bar[m])) if m.any() else None
    res["coverage"] = cover(claims)
    res["coverage_all_finite"] = cover(finite)
    with np.errstate(divide="ignore"):
        ratio = bar[claims] / err[claims]
    res["tightness_median"] = float(np.median(ratio)) if claims.any() else None
    res["tightness_p90"] = float(np.percentile(ratio, 90)) if claims.any() else None
    res["worst"] = None
    if finite.any():
        over = np.where(finite, err / np.where(bar > 0, bar, np.inf), 0.0)
        w = int(np.argmax(over))
        res["worst"] = {"sample": w, "t": float(t_true[w]), "kappa": float(k[w]),
                        "kappa_true": float(kt[w]), "bar": float(bar[w]),
                        "error_over_bar": float(over[w])}
    if "rider_speed" in fk:
        dv = np.abs(fk["rider_speed"] - truth["speed"][ti])[use]
        res["speed_error_median"] = float(np.median(dv)) if dv.size else None
    if "g_lateral" in fk:
        dg = np.abs(fk["g_lateral"] - truth["lateral_g"][ti])[use]
        res["lateral_g_error_median"] = float(np.median(dg)) if dg.size else None
        res["lateral_g_error_p90"] = float(np.percentile(dg, 90)) if dg.size else None
    turns = []
    for tu in meta["turns"]:
        for ps in tu["passes"]:
            a, b = ps["t_middle_half"]
            m = use & (t_true >= a) & (t_true <= b)
            rec = {"group": tu["group"], "role": tu["role"], "lap": ps["lap"],
                   "radius_design": tu["radius"], "samples": int(m.sum())}
            if m.any():
                r_true = 1 / float(np.median(kt[m]))
                with np.errstate(divide="ignore"):
                    r_est = float(np.median(1 / k[m]))
                rec.update({"radius_true": r_true, "radius_est": r_est,
                            "radius_rel_error": (r_est - r_true) / r_true})
                if "g_lateral" in fk:
                    rec["lateral_g_true"] = float(np.median(truth["lateral_g"][ti][m]))
                    rec["lateral_g_est"] = float(np.median(fk["g_lateral"][m]))
            turns.append(rec)
    res["turns"] = turns
    return res


def compare_stops(detected, meta, tol=3.0):
    """detected: [(t_start, t_end), ...]. Each true stop (kinds stop,
    start, end) counts as found if a detected interval overlaps it with
    both ends within tol s; returns (found, missed, spurious) lists."""
    truth = [(s["t_start"], s["t_end"]) for s in meta["stops"]]
    found, missed, used = [], [], set()
    for a, b in truth:
        hit = [k for k, (c, d) in enumerate(detected) if abs(c - a) <= tol and abs(d - b) <= tol]
        if hit:
            found.append((a, b))
            used.add(hit[0])
        else:
            missed.append((a, b))
    return found, missed, [d for k, d in enumerate(detected) if k not in used]


def frenetkit_args(meta):
    """The origin to give frenetkit so its x, y, z are the truth's ENU."""
    o = meta["origin"]
    return ["--origin", f"{o['lat']!r},{o['lon']!r},{o['h']!r}"]


def run_frenetkit(exe, log_path, out_dir, name="fk", *extra, origin=True):
    """Runs `frenetkit track LOG -o OUT --name NAME --csv [--origin ..]
    EXTRA`; returns (exit status, stdout, stderr, columns or None)."""
    args = [exe, "track", log_path, "-o", out_dir, "--name", name, "--csv"]
    if origin:
        _, meta = load_truth(log_path)
        args += frenetkit_args(meta)
    p = subprocess.run(args + list(extra), capture_output=True, text=True)
    out = os.path.join(out_dir, name + ".csv")
    cols = load_frenetkit_csv(out) if p.returncode == 0 and os.path.exists(out) else None
    return p.returncode, p.stdout, p.stderr, cols


# --------------------------------------------------------------------------
# command line

def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="gps_synth.py", description="Synthetic GPS logs with exact truth (issue 10).",
        epilog="Writes OUT/NAME.gpx|.csv, OUT/NAME_truth.csv and OUT/NAME_truth.json. "
               "Options left out take the scenario's defaults (see the README).")
    ap.add_argument("scenario", choices=sorted(SCENARIOS))
    ap.add_argument("--seed", type=int, help="random seed (default: drawn, and printed)")
    ap.add_argument("--rate", type=float, help="fix rate, Hz (default 1)")
    ap.add_argument("--interval", help="MIN,MAX: irregular fix intervals in s instead of a rate")
    ap.add_argument("--noise", type=float, dest="sigma_h", help="white noise per horizontal axis, m")
    ap.add_argument("--sigma-v", type=float, help="vertical white noise, m (default 1.7 x)")
    ap.add_argument("--bias", type=float, help="Gauss-Markov bias per horizontal axis, m (default = noise)")
    ap.add_argument("--bias-v", type=float, help="vertical bias, m (default 1.7 x bias)")
    ap.add_argument("--bias-tau", type=float, help="bias correlation time, s (default 120)")
    ap.add_argument("--jitter", type=float, help="time stamp jitter, +- s (default 0.02)")
    ap.add_argument("--dropouts", type=int, help="number of gaps without fixes (3-12 s)")
    ap.add_argument("--repeat", type=float, dest="repeat_prob", help="probability a fix is written twice")
    ap.add_argument("--missing-ele", type=float, help="probability a fix has no height")
    ap.add_argument("--latlon-decimals", type=int, help="decimals of lat/lon (default 8)")
    ap.add_argument("--ele-decimals", type=int, help="decimals of heights (default 2; 0 = 1 m)")
    ap.add_argument("--time", choices=["real", "none", "placeholder"], help="time stamps (default real)")
    ap.add_argument("--segments", type=int, help="GPX track segments (default 1)")
    ap.add_argument("--origin", help="LAT,LON,H of the ENU origin (default 47.3769,8.5417,408)")
    ap.add_argument("--laps", type=int, help="circuit: laps (default 2)")
    ap.add_argument("--window", help="T0,T1: log only trip times T0..T1 s (e.g. start moving)")
    ap.add_argument("--format", default="gpx", choices=["gpx", "gpx10", "csv", "csv-iso"])
    ap.add_argument("--out", default=".", help="output folder (default .)")
    ap.add_argument("--name", help="file name base (default: the scenario)")
    a = ap.parse_args(argv)
    seed = a.seed if a.seed is not None else secrets.randbelow(2 ** 31)
    opts = {k: getattr(a, k) for k in ("rate", "sigma_h", "sigma_v", "bias", "bias_v", "bias_tau",
                                       "jitter", "dropouts", "repeat_prob", "missing_ele",
                                       "latlon_decimals", "ele_decimals", "time", "segments", "laps")}
    if a.interval:
        opts["interval"] = tuple(float(x) for x in a.interval.split(","))
    if a.window:
        opts["window"] = tuple(float(x) for x in a.window.split(","))
    if a.origin:
        opts["origin"] = tuple(float(x) for x in a.origin.split(","))
    try:
        log = generate(a.scenario, seed, **opts)
        paths = log.write(a.out, a.format, a.name)
    except ValueError as e:
        print(f"gps_synth: {e}", file=sys.stderr)
        return 2
    m = log.meta
    print(f"gps_synth {a.scenario}: seed {seed}")
    print(f"  {m['log']['rows']} fixes ({m['log']['repeated']} repeated, "
          f"{len(m['log']['dropouts'])} dropouts, {m['log']['missing_elevations']} without height), "
          f"{m['speed']['duration']:.1f} s, {m['road']['trip_distance']:.1f} m, "
          f"{len(m['stops'])} rests, {len(m['turns'])} arcs")
    for p in paths.values():
        print(f"  wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
