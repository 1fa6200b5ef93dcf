#!/usr/bin/python3
"""test_track_gps.py -- issue 10's accuracy figures, asserted on a family
of roads that measure.py and the fixed scenarios were not tuned on.

The family: random flat-to-hilly roads (gps_synth's Plan/Profile/Scenario),
each drawn from its seed: straights at 25 m/s (450-650 m) between four clothoid-arc-
clothoid turns of radius 30 to 300 m (log-uniform, one of them 30-40 m),
deflection 40-150 deg, taken at 0.15-0.35 g lateral, on a road with a
vertical curve of +-4 %. Logs are written in --format (default csv) with
gps_synth's receiver errors: white noise sigma_h plus the drifting
Gauss-Markov bias (sigma = sigma_h, tau = 120 s, vertical 1.7 x).

Assertions (each counts one failure when it does not hold):

 (a) bars. Over every noise level 0.5, 1, 2, 3 m at 1 and 5 Hz, among the
     moving samples that claim a resolved curvature (curvature >
     curvature_error, not degenerate): at least COVERAGE_MIN of them have
     the true curvature inside value +- bar, and none is off by more than
     WORST_MAX bars; and at least MIN_CLAIMS claim (so the pass is not
     vacuous). The thresholds are what the README claims for sampled
     tracks ("Measured tracks"): the bar is 2 |D_g - D_(g+2)| + 6 sigma
     (||w_g|| + 2 ||w_g - w_(g+2)||), a six-deviation bound on the noise plus
     a bound on the bias, and tests/core/test_frames_samples.c asserts every
     sample inside its bar. For such a bar a sample outside it should not
     happen at all (P(|z| > 6) = 2e-9); 0.99 and 2 bars leave room for the
     bias bound being an estimate under a drifting receiver bias, no more.
     (A 2-sigma bar would warrant 0.9 and 3 bars; --coverage-min and
     --worst-max change them.)
 (b) radii. At 1 m noise, 5 Hz and 1 Hz, over the arcs of radius >= 30 m
     with a sample in their middle half, each arc's radius estimate
     1 / median(curvature) there against 1 / median(true kappa_3d) (a run
     frenetkit refuses counts as R = inf): the median over the arcs of
     |R_est / R_true - 1| is within 20 %, issue 10's "radii to about 20 %".
     The arcs outside 20 % are listed, not failed: the turns of 30-40 m
     at 1 Hz hold 4 to 10 fixes, and at 1 m noise their curvature is not
     resolved there (the bars say so: those samples do not claim, and (a)
     holds for the ones that do).
 (c) lateral g. The same arcs, the same runs, with `--vehicle ground`: per
     arc the median |g_lateral| against the median true |v_h^2 kappa_h /
     g0|, and the median over the arcs of the difference within 0.05 g.
     Skipped (not failed) while `frenetkit track --help` has no
     --vehicle.

usage: /usr/bin/python3 tests/gps/test_track_gps.py FRENETKIT [--seeds A,B,C]
           [--format csv|gpx] [--coverage-min X] [--worst-max X] [--keep DIR] [-v]
exit status: the number of failed assertions (0 = pass). 48 runs, ~10-15 s on 2 cores.
"""
import argparse
import math
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import gps_synth as gs  # noqa: E402
import measure  # noqa: E402

SEEDS = [20260611, 20260612, 20260613, 20260614, 20260615, 20260616]   # not measure.py's 101-103
NOISES = [0.5, 1.0, 2.0, 3.0]
RATES = [1.0, 5.0]
COVERAGE_MIN = 0.99
WORST_MAX = 2.0
MIN_CLAIMS = 100
R_MIN = 30.0
R_TOL = measure.R_TOL          # 0.20
G_TOL = measure.G_TOL          # 0.05 g


def family_road(seed):
    """One road of the family, drawn from seed (independent of the noise
    streams, which gps_synth draws from the same seed's SeedSequence)."""
    rng = np.random.default_rng([seed, 10])
    V = 25.0
    p = gs.Plan(heading_deg=float(rng.uniform(-180, 180)))
    p.straight(float(rng.uniform(500, 600)), v=V)     # room for the ramps at 2.5 m/s^2
    # log-uniform radii over 30-300 m, one of them at the edge
    radii = [float(rng.uniform(30, 40))] + [float(30 * 10 ** rng.uniform(0.1, 1)) for _ in range(3)]
    rng.shuffle(radii)
    for k, R in enumerate(radii):
        ang = float(rng.uniform(60, 150) if R < 60 else rng.uniform(40, 120))
        side = "left" if rng.random() < 0.5 else "right"
        v = min(V, math.sqrt(float(rng.uniform(0.15, 0.35)) * gs.G0 * R))
        Lc = 0.3 * R * math.radians(ang)          # the arc keeps 70 % of the deflection
        p.turn(R, ang, side, Lc, v=v, group=f"turn{k + 1}")
        p.straight(float(rng.uniform(450, 550)) + (100 if k == 3 else 0), v=V)
    g1 = float(rng.uniform(0.02, 0.04)) * (1 if rng.random() < 0.5 else -1)
    s1 = float(rng.uniform(0.2, 0.5)) * p.length
    prof = gs.Profile(0.0, 0.0).const(s1).vcurve(200.0, g1).const(0.2 * p.length) \
        .vcurve(200.0, 0.0)
    prof.until(p.length)
    return gs.Scenario("family", f"random road {seed}: turns R = "
                       + ", ".join(f"{R:.0f}" for R in radii) + " m",
                       gs.Road(p, prof), [], a_max=2.5)


def register(seeds):
    """Adds family<seed> to gps_synth's scenarios (in this process only)."""
    for sd in seeds:
        gs.SCENARIOS[f"family{sd}"] = lambda laps, sd=sd: family_road(sd)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="test_track_gps.py",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("frenetkit")
    ap.add_argument("--seeds", default=",".join(map(str, SEEDS)))
    ap.add_argument("--format", default="csv", choices=["csv", "csv-iso", "gpx", "gpx10"])
    ap.add_argument("--coverage-min", type=float, default=COVERAGE_MIN)
    ap.add_argument("--worst-max", type=float, default=WORST_MAX)
    ap.add_argument("--keep", help="keep the logs and frenetkit's output in this folder")
    ap.add_argument("-v", "--verbose", action="store_true", help="every run and turn")
    a = ap.parse_args(argv)
    exe = os.path.abspath(a.frenetkit)
    seeds = [int(x) for x in a.seeds.split(",")]
    register(seeds)
    vehicle = measure.has_vehicle_option(exe)
    print(f"test_track_gps: seeds {', '.join(map(str, seeds))}; format {a.format}; "
          f"{'--vehicle ground' if vehicle else 'no track --vehicle: (c) skipped'}")
    for sd in seeds:
        print(f"  family{sd}: {family_road(sd).description}")
    work = a.keep or tempfile.mkdtemp(prefix="fk_track_gps_")
    cases = [(f"family{sd}", sd, nz, rt) for nz in NOISES for rt in RATES for sd in seeds]
    recs = measure.run_all(cases, exe, a.format, vehicle, work, keep=bool(a.keep))
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    failures = 0

    def verdict(ok, what):
        nonlocal failures
        failures += not ok
        print(("PASS " if ok else "FAIL ") + what)

    broken = [r for r in recs if "error" in r]
    for r in broken:
        print(f"  run {r['name']} failed: exit {r['rc']}: {' '.join(r['error'])}")
    verdict(not broken, f"every run completed or was refused ({len(broken)} failed of {len(recs)})")

    print("\n" + "\n".join(measure.table(
        [((f"{nz:g} m", measure.rate_label(rt)),
          measure.pool([r for r in recs if r["noise"] == nz and r["rate"] == rt], vehicle))
         for nz in NOISES for rt in RATES], vehicle)) + "\n")
    if a.verbose:
        for r in recs:
            if "error" in r:
                continue
            ts = " ".join(f"{tu['group']}:R{tu['radius_design']:.0f}:"
                          + (f"{tu['radius_rel_error']:+.0%}" if "radius_rel_error" in tu else "-")
                          + (f",g {tu['g_est']:.3f}/{tu['g_true']:.3f}" if "g_est" in tu else "")
                          for tu in r["turns"])
            print(f"  {r['name']}: claim {r['claiming']}/{r['moving']}, covered {r['covered']}"
                  + (" (refused)" if r.get("refused") else "") + f"; {ts}")

    # (a) bars, over every noise level and rate
    s = measure.pool(recs, vehicle)
    w = s["worst"]
    cov = s["coverage"]
    print(f"(a) {s['claiming']} of {s['moving']} moving samples claim a resolved curvature; "
          f"{s['covered']} covered; worst "
          + (f"{w['ratio']:.2f} bars ({w['name']} t = {w['t']:.3f}: {w['kappa']:.5g} +- "
             f"{w['bar']:.3g}, true {w['kappa_true']:.5g})" if w else "-"))
    verdict(s["claiming"] >= MIN_CLAIMS, f"(a) at least {MIN_CLAIMS} claiming samples "
            f"({s['claiming']})")
    verdict(cov is not None and cov >= a.coverage_min,
            f"(a) coverage {measure._f(cov, '{:.4f}')} >= {a.coverage_min:g}")
    verdict(w is None or w["ratio"] <= a.worst_max,
            f"(a) worst |error| / bar {measure._f(w and w['ratio'], '{:.2f}')} "
            f"<= {a.worst_max:g}")
    lit = cov == 1.0
    print(f"    (the README's literal claim, every claiming sample inside its bar: "
          f"{'holds' if lit else 'does not hold'})")

    # (b), (c): 1 m noise, each rate
    for rt in RATES:
        sel = [r for r in recs if r["noise"] == 1.0 and r["rate"] == rt and "error" not in r]
        turns = [dict(tu, name=r["name"]) for r in sel for tu in r["turns"]
                 if tu["radius_design"] >= R_MIN]
        have = [tu for tu in turns if "radius_rel_error" in tu]
        bad = [tu for tu in have if not abs(tu["radius_rel_error"]) <= R_TOL]
        errs = sorted(abs(tu["radius_rel_error"]) for tu in have)
        print(f"(b) 1 m, {rt:g} Hz: {len(have)} arcs R >= {R_MIN:g} m ({len(turns) - len(have)} "
              f"without a sample in the middle half); |R_est/R_true - 1| median "
              f"{measure._f(float(np.median(errs)) if errs else None, '{:.1%}')}, worst "
              f"{measure._f(errs[-1] if errs else None, '{:.1%}')}")
        for tu in bad:
            print(f"    {tu['name']} {tu['group']} R {tu['radius_design']:.1f} m: "
                  f"R_est {measure._f(tu['radius_est'], '{:.1f}')} against "
                  f"{tu['radius_true']:.1f} ({measure._f(tu['radius_rel_error'], '{:+.0%}')})")
        verdict(have and float(np.median(errs)) <= R_TOL,
                f"(b) median radius error within {R_TOL:.0%} at 1 m, {rt:g} Hz "
                f"({len(have) - len(bad)}/{len(have)} arcs within it)")
        if not vehicle:
            print(f"SKIP (c) lateral g at 1 m, {rt:g} Hz: frenetkit track has no --vehicle")
            continue
        gh = [tu for tu in have if "g_error" in tu]
        gbad = [tu for tu in gh if not abs(tu["g_error"]) <= G_TOL]
        gerr = sorted(abs(tu["g_error"]) for tu in gh)
        print(f"(c) 1 m, {rt:g} Hz: {len(gh)} arcs; |g_est - g_true| median "
              f"{measure._f(float(np.median(gerr)) if gerr else None)} g, worst "
              f"{measure._f(gerr[-1] if gerr else None)} g")
        for tu in gbad:
            print(f"    {tu['name']} {tu['group']} R {tu['radius_design']:.1f} m: "
                  + (f"|g_lateral| {tu['g_est']:.3f} against {tu['g_true']:.3f} g"
                     if "g_est" in tu else "no g_lateral (refused)"))
        verdict(gh and float(np.median(gerr)) <= G_TOL,
                f"(c) median lateral g error within {G_TOL:g} g at 1 m, {rt:g} Hz "
                f"({len(gh) - len(gbad)}/{len(gh)} arcs within it)")
    print(f"test_track_gps: {failures} failure(s); reproduce: tests/gps/test_track_gps.py "
          f"{a.frenetkit} --seeds {a.seeds} --format {a.format} -v")
    return failures


if __name__ == "__main__":
    sys.exit(main())
