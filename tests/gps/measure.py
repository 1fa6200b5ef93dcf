#!/usr/bin/python3
"""measure.py -- issue 10's accuracy claims, measured on synthetic GPS logs.

The claims: "a measured track of metres of noise with turns of tens of
metres must give the turns' radii to about 20% and their lateral g to about
0.05 g", and "every sample's truth inside its bar where the bar claims to
resolve it", at 1 Hz and 5 Hz, white noise 0.5 to 3 m plus drifting bias.

Runs scenarios x noise levels x rates x fixed seeds (gps_synth.py) through a
frenetkit executable and prints a markdown table, one row per (noise,
rate), pooled over the scenarios and seeds:

  claim     fraction of the moving samples that claim a resolved curvature:
            curvature > curvature_error, not degenerate, finite bar
  coverage  fraction of those with |kappa - kappa_3d true| <= curvature_error
  worst     the largest |kappa - kappa_true| / curvature_error over them
  R>=30     per arc of design radius >= 30 m and pass: R_est = 1 / median
            kappa over the samples in the arc's middle half (by time), R_true
            = 1 / median of the true kappa_3d at the same samples; the
            median and worst |R_est / R_true - 1| and how many are within 20%
  R<30      the same for the tighter arcs (roundabouts, corners, hairpins)
  g_lat     per arc (all radii) and pass: median |g_lateral| over the middle
            half against the median true |v_h^2 kappa_h / g0|; the median
            and worst |error| and how many are within 0.05 g. Only when the
            executable has `track --vehicle` (then run with --vehicle
            ground); without it g_lateral is for a banked vehicle (~0).

Samples are paired with truth rows by time (gps_synth.match_samples);
frenetkit gets the truth's origin (--origin from the truth JSON), so its
x, y, z are the truth's east, north, up (without it, frenetkit's origin is
the first, noisy, fix). Samples where the truth is at rest have no frame
and are left out of coverage (counted in "rest claims").

usage: /usr/bin/python3 tests/gps/measure.py --exe build/frenetkit
          [--format csv|csv-iso|gpx|gpx10] [--scenarios a,b] [--noise 0.5,1,2,3]
          [--rates 1,5] [--seeds 101,102,103] [--vehicle auto|ground|none]
          [--opt KEY=VALUE ...] [--first-fix-origin] [--detail] [--json FILE] [--keep DIR] [-j N]
          [-- EXTRA frenetkit track arguments]
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import gps_synth as gs  # noqa: E402

SCENARIOS = ["turns", "roundabout", "stops", "hills", "circuit", "hike", "mixed"]
NOISES = [0.5, 1.0, 2.0, 3.0]
RATES = [1.0, 5.0]
SEEDS = [101, 102, 103]
R_SPLIT = 30.0          # "turns of tens of metres": the headline radius column
R_TOL = 0.20            # "radii to about 20%"
G_TOL = 0.05            # "lateral g to about 0.05 g"


def has_vehicle_option(exe):
    """Whether `frenetkit track --help` offers --vehicle (ground-vehicle g)."""
    p = subprocess.run([exe, "track", "--help"], capture_output=True, text=True)
    return "--vehicle" in p.stdout + p.stderr


def irregular(scenario):
    """Scenarios whose fixes come at irregular intervals (hike): the rate
    does not apply, so they run once per noise level."""
    return gs.build_scenario(scenario).defaults.get("interval") is not None


def cases(scenarios, noises, rates, seeds):
    out = []
    for sc in scenarios:
        for nz in noises:
            for rt in ([None] if irregular(sc) else rates):
                for sd in seeds:
                    out.append((sc, sd, nz, rt))
    return out


def rate_label(rate):
    return "irr" if rate is None else f"{rate:g} Hz"


REFUSED = "has no Frenet frame"   # frenetkit's exit-1 message: no sample has a frame


def refused_output(truth):
    """What a refused run (no frame at any sample: nothing written) claims:
    nothing. One sample per logged fix, curvature 0 with an infinite bar,
    every sample degenerate."""
    t = truth["t"][truth["repeated"] == 0]
    n = len(t)
    return {"t": t, "curvature": np.zeros(n), "curvature_error": np.full(n, np.inf),
            "degenerate": np.ones(n)}


def evaluate(fk, truth, meta, vehicle, origin_shift=(0.0, 0.0)):
    """Per-sample and per-turn statistics of one run (see the module doc).
    A turn whose middle half has samples but no curvature (every sample
    degenerate, or the run refused) gets R_est = inf; with vehicle and no
    g_lateral (a refused run) its g error is inf. origin_shift: the truth's
    east, north of frenetkit's origin (the first fix, when run without
    --origin), for the position check."""
    idx = gs.match_samples(fk, truth, meta)
    ok = idx >= 0
    ti = np.where(ok, idx, 0)
    t = truth["t"][ti]
    at_rest = truth["stopped"][ti] != 0
    moving = ok & ~at_rest & (truth["speed"][ti] > 0)
    k, bar = fk["curvature"], fk["curvature_error"]
    deg = fk["degenerate"] != 0
    kt = truth["kappa_3d"][ti]
    claims_all = ok & np.isfinite(k) & np.isfinite(bar) & (k > bar) & ~deg
    claim = claims_all & moving
    err = np.abs(k - kt)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(bar > 0, err / bar, np.where(err > 0, np.inf, 0.0))
    res = {"samples": int(len(idx)), "matched": int(ok.sum()), "moving": int(moving.sum()),
           "claiming": int(claim.sum()), "covered": int(np.sum(claim & (err <= bar))),
           "rest_claims": int(np.sum(claims_all & ok & at_rest)),
           "ratios": ratio[claim].tolist(), "worst": None}
    if claim.any():
        w = int(np.argmax(np.where(claim, ratio, -1.0)))
        res["worst"] = {"t": float(t[w]), "kappa": float(k[w]), "kappa_true": float(kt[w]),
                        "bar": float(bar[w]), "ratio": float(ratio[w])}
    # the fitted point against the true ENU position (checks the alignment)
    if all(c in fk for c in ("x", "y")):
        dpos = np.hypot(fk["x"] + origin_shift[0] - truth["east"][ti],
                        fk["y"] + origin_shift[1] - truth["north"][ti])[moving]
        res["pos_error_median"] = float(np.median(dpos)) if dpos.size else None
    turns = []
    for tu in meta["turns"]:
        for ps in tu["passes"]:
            a, b = ps["t_middle_half"]
            m = moving & (t >= a) & (t <= b)
            rec = {"group": tu["group"], "role": tu["role"], "lap": ps["lap"],
                   "radius_design": tu["radius"], "samples": int(m.sum()), "t": [a, b]}
            if m.any():
                k_med = float(np.median(k[m]))
                r_true = 1.0 / float(np.median(kt[m]))
                r_est = 1.0 / k_med if k_med > 0 else math.inf
                rec.update(radius_true=r_true, radius_est=r_est,
                           radius_rel_error=r_est / r_true - 1.0)
                if vehicle and "g_lateral" not in fk:
                    rec["g_error"] = math.inf
                elif vehicle:
                    g_true = truth["lateral_g"][ti][m]
                    g_est = fk["g_lateral"][m]
                    rec.update(g_true=float(np.median(np.abs(g_true))),
                               g_est=float(np.median(np.abs(g_est))),
                               g_sign_agrees=bool(np.sign(np.median(g_est))
                                                  == np.sign(np.median(g_true))))
                    rec["g_error"] = rec["g_est"] - rec["g_true"]
            turns.append(rec)
    res["turns"] = turns
    return res


def parse_opts(items):
    """--opt KEY=VALUE (gps_synth.OPTIONS keys) -> dict; numbers as floats,
    A,B as a tuple."""
    out = {}
    for it in items or []:
        key, _, val = it.partition("=")
        if key not in gs.OPTIONS:
            raise SystemExit(f"measure.py: --opt {key}: one of {', '.join(gs.OPTIONS)}")
        try:
            out[key] = tuple(float(x) for x in val.split(",")) if "," in val else float(val)
        except ValueError:
            out[key] = val
    return out


def run_case(case, exe, fmt, vehicle, work, extra=(), keep=False, opts=None, origin=True):
    """Generates one log, runs frenetkit on it, evaluates; a dict. origin:
    give frenetkit the truth's origin; else frenetkit takes the first fix."""
    sc, sd, nz, rt = case
    opts = dict(opts or {}, sigma_h=nz)
    if rt is not None:
        opts["rate"] = rt
    name = f"{sc}_s{sd}_n{nz:g}_" + ("irr" if rt is None else f"r{rt:g}")
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    log = gs.generate(sc, sd, **opts)
    paths = log.write(d, fmt, name)
    args = list(extra) + (["--vehicle", "ground"] if vehicle else [])
    rc, out, err, cols = gs.run_frenetkit(exe, paths["log"], d, "fk", *args, origin=origin)
    rec = {"scenario": sc, "seed": sd, "noise": nz, "rate": rt, "name": name,
           "reproduce": log.meta["cli_options"], "rc": rc}
    truth, meta = gs.load_truth(paths["log"])
    if rc == 1 and REFUSED in err:
        rec["refused"] = True
        rec.update(evaluate(refused_output(truth), truth, meta, vehicle))
    elif rc != 0 or cols is None:
        rec["error"] = (err or out).strip().splitlines()[-1:] or ["no output"]
    else:
        shift = (0.0, 0.0) if origin else (truth["meas_east"][0], truth["meas_north"][0])
        rec.update(evaluate(cols, truth, meta, vehicle, shift))
    if not keep:
        shutil.rmtree(d, ignore_errors=True)
    return rec


def run_all(case_list, exe, fmt, vehicle, work, extra=(), jobs=1, keep=False, opts=None,
            origin=True):
    if jobs <= 1:
        return [run_case(c, exe, fmt, vehicle, work, extra, keep, opts, origin) for c in case_list]
    with ProcessPoolExecutor(jobs) as ex:
        futs = [ex.submit(run_case, c, exe, fmt, vehicle, work, extra, keep, opts, origin)
                for c in case_list]
        return [f.result() for f in futs]


def pool(recs, vehicle, r_split=R_SPLIT):
    """Pooled statistics of a list of run records."""
    ok = [r for r in recs if "error" not in r]
    s = {"runs": len(recs), "failed": len(recs) - len(ok),
         "refused": sum(1 for r in ok if r.get("refused")),
         "moving": sum(r["moving"] for r in ok), "claiming": sum(r["claiming"] for r in ok),
         "covered": sum(r["covered"] for r in ok),
         "rest_claims": sum(r["rest_claims"] for r in ok)}
    s["claim_fraction"] = s["claiming"] / s["moving"] if s["moving"] else None
    s["coverage"] = s["covered"] / s["claiming"] if s["claiming"] else None
    ratios = np.array([x for r in ok for x in r["ratios"]])
    s["ratio_p99"] = float(np.percentile(ratios, 99)) if ratios.size else None
    s["worst"] = None
    for r in ok:
        if r["worst"] and (s["worst"] is None or r["worst"]["ratio"] > s["worst"]["ratio"]):
            s["worst"] = dict(r["worst"], name=r["name"])
    turns = [dict(tu, name=r["name"]) for r in ok for tu in r["turns"]]
    for key, sel in (("big", lambda tu: tu["radius_design"] >= r_split),
                     ("small", lambda tu: tu["radius_design"] < r_split)):
        e = [abs(tu["radius_rel_error"]) for tu in turns if sel(tu) and "radius_rel_error" in tu]
        s[f"radius_{key}"] = {"n": len(e), "within": int(sum(x <= R_TOL for x in e)),
                              "median": float(np.median(e)) if e else None,
                              "worst": max(e) if e else None,
                              "no_samples": sum(1 for tu in turns
                                                if sel(tu) and "radius_rel_error" not in tu)}
    if vehicle:
        e = [abs(tu["g_error"]) for tu in turns if "g_error" in tu]
        s["g"] = {"n": len(e), "within": int(sum(x <= G_TOL for x in e)),
                  "median": float(np.median(e)) if e else None, "worst": max(e) if e else None,
                  "sign_disagrees": sum(1 for tu in turns if tu.get("g_sign_agrees") is False)}
    return s


def _f(x, fmt="{:.3f}"):
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return fmt.format(x)


def _rad(d):
    if not d["n"]:
        return "-"
    return f"{_f(d['median'], '{:.1%}')} / {_f(d['worst'], '{:.0%}')} ({d['within']}/{d['n']})"


def table(groups, vehicle, first_cols=("noise", "rate")):
    """groups: [(labels tuple, pooled stats)] -> markdown lines."""
    head = list(first_cols) + ["runs", "moving", "claim", "coverage", "worst err/bar",
                               "p99 err/bar", f"R>={R_SPLIT:g} m: med / worst (<=20%)",
                               f"R<{R_SPLIT:g} m: med / worst (<=20%)"]
    if vehicle:
        head.append("g_lat: med / worst (<=0.05 g)")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for labels, s in groups:
        notes = [f"{s['refused']} refused"] if s["refused"] else []
        notes += [f"{s['failed']} failed"] if s["failed"] else []
        row = list(labels) + [f"{s['runs']}" + (f" ({', '.join(notes)})" if notes else ""),
                              str(s["moving"]), _f(s["claim_fraction"]), _f(s["coverage"]),
                              _f(s["worst"]["ratio"] if s["worst"] else None, "{:.2f}"),
                              _f(s["ratio_p99"], "{:.2f}"), _rad(s["radius_big"]),
                              _rad(s["radius_small"])]
        if vehicle:
            g = s["g"]
            row.append(f"{_f(g['median'])} / {_f(g['worst'])} ({g['within']}/{g['n']})"
                       if g["n"] else "-")
        lines.append("| " + " | ".join(row) + " |")
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(prog="measure.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", required=True, help="the frenetkit executable")
    ap.add_argument("--format", default="csv", choices=["csv", "csv-iso", "gpx", "gpx10"])
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--noise", default=",".join(f"{x:g}" for x in NOISES), help="sigma_h, m")
    ap.add_argument("--rates", default=",".join(f"{x:g}" for x in RATES), help="Hz")
    ap.add_argument("--seeds", default=",".join(str(x) for x in SEEDS))
    ap.add_argument("--vehicle", default="auto", choices=["auto", "ground", "none"],
                    help="auto: --vehicle ground if `track --help` offers it")
    ap.add_argument("--detail", action="store_true", help="also a table per scenario, "
                    "and the worst sample and each turn per run")
    ap.add_argument("--json", help="write every run's record and the pooled rows here")
    ap.add_argument("--keep", help="keep the logs and frenetkit's output in this folder")
    ap.add_argument("--opt", action="append", metavar="KEY=VALUE",
                    help="a gps_synth option for every log, e.g. repeat_prob=0 or bias=0 "
                         "(repeatable; keys as in gps_synth.OPTIONS)")
    ap.add_argument("--first-fix-origin", action="store_true",
                    help="do not pass the truth's --origin: frenetkit's ENU origin is then "
                         "the first (noisy) fix; curvature and g do not depend on it")
    ap.add_argument("-j", "--jobs", type=int, default=1)
    ap.add_argument("extra", nargs="*", help="after --: more frenetkit track arguments")
    a = ap.parse_args(argv)
    exe = os.path.abspath(a.exe)
    scen = [s for s in a.scenarios.split(",") if s]
    noises = [float(x) for x in a.noise.split(",")]
    rates = [float(x) for x in a.rates.split(",")]
    seeds = [int(x) for x in a.seeds.split(",")]
    vehicle = has_vehicle_option(exe) if a.vehicle == "auto" else a.vehicle == "ground"
    work = a.keep or tempfile.mkdtemp(prefix="fk_measure_")
    opts = parse_opts(a.opt)
    recs = run_all(cases(scen, noises, rates, seeds), exe, a.format, vehicle, work,
                   a.extra, a.jobs, keep=bool(a.keep), opts=opts,
                   origin=not a.first_fix_origin)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)

    print(f"# frenetkit track on gps_synth logs ({a.format})\n")
    print(f"exe {exe}; scenarios {', '.join(scen)}; seeds {', '.join(map(str, seeds))}; "
          f"vehicle: {'--vehicle ground' if vehicle else 'no --vehicle option: g columns skipped'}"
          + (f"; extra: {' '.join(a.extra)}" if a.extra else "")
          + (f"; options: {', '.join(a.opt)}" if a.opt else "")
          + ("; origin: the first fix" if a.first_fix_origin else "") + "\n")
    groups = []
    for nz in noises:
        for rt in rates + ([None] if any(irregular(s) for s in scen) else []):
            sel = [r for r in recs if r["noise"] == nz and r["rate"] == rt]
            if sel:
                groups.append(((f"{nz:g} m", rate_label(rt)), pool(sel, vehicle)))
    for line in table(groups, vehicle):
        print(line)
    worst = max((g for g in groups if g[1]["worst"]), key=lambda g: g[1]["worst"]["ratio"],
                default=None)
    if worst:
        w = worst[1]["worst"]
        print(f"\nworst sample: {w['name']} t = {w['t']:.3f} s: kappa {w['kappa']:.5g} +- "
              f"{w['bar']:.3g}, true {w['kappa_true']:.5g} ({w['ratio']:.2f} bars)")
    rest = sum(g[1]["rest_claims"] for g in groups)
    if rest:
        print(f"samples at rest (no true frame) claiming a resolved curvature: {rest}")
    refused = {}
    for r in recs:
        if r.get("refused"):
            key = (r["scenario"], r["noise"], r["rate"])
            refused[key] = refused.get(key, 0) + 1
    if refused:
        print("\nrefused (\"no Frenet frame\": curvature zero within its bar at every sample; "
              "counted as no claims, every turn R_est = inf): "
              + ", ".join(f"{sc} {nz:g} m {rate_label(rt)} x{n}"
                          for (sc, nz, rt), n in sorted(refused.items(), key=lambda kv: (
                              kv[0][0], kv[0][1], kv[0][2] or 0))))
    failed = [r for r in recs if "error" in r]
    fgroups = {}
    for r in failed:
        msg = " ".join(r["error"]).replace(work + os.sep, "")
        fgroups.setdefault((r["scenario"], r["noise"], r["rate"]), []).append((r["rc"], msg))
    for (sc, nz, rt), lst in fgroups.items():
        print(f"FAILED: {sc} {nz:g} m {rate_label(rt)} x{len(lst)}, e.g. exit {lst[0][0]}: "
              f"{lst[0][1]}")
    if a.detail:
        print("\n## per scenario\n")
        sg = []
        for sc in scen:
            for nz in noises:
                for rt in ([None] if irregular(sc) else rates):
                    sel = [r for r in recs if r["scenario"] == sc and r["noise"] == nz
                           and r["rate"] == rt]
                    sg.append(((sc, f"{nz:g} m", rate_label(rt)), pool(sel, vehicle)))
        for line in table(sg, vehicle, ("scenario", "noise", "rate")):
            print(line)
        print("\n## per run: worst sample, turns (R_est/R_true - 1, g est/true)\n")
        for r in recs:
            if "error" in r:
                continue
            w = r["worst"]
            ws = f"worst {w['ratio']:.2f} bars at t = {w['t']:.1f}" if w else "no claims"
            ts = []
            for tu in r["turns"]:
                if "radius_rel_error" not in tu:
                    ts.append(f"{tu['group']}:R{tu['radius_design']:g}:-")
                    continue
                g = f",g {tu['g_est']:.2f}/{tu['g_true']:.2f}" if "g_error" in tu else ""
                ts.append(f"{tu['group']}:R{tu['radius_design']:g}:{tu['radius_rel_error']:+.0%}{g}")
            print(f"- {r['name']}: claim {r['claiming']}/{r['moving']}, covered {r['covered']}, "
                  f"{ws}, pos err {_f(r.get('pos_error_median'), '{:.2f}')} m; " + " ".join(ts))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"runs": [{k: v for k, v in r.items() if k != "ratios"} for r in recs],
                       "pooled": [{"labels": list(g[0]), **g[1]} for g in groups]},
                      f, indent=1, default=lambda x: None)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
