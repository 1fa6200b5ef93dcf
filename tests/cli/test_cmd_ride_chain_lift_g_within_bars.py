#!/usr/bin/python3
"""The ride report's g on the coaster's chain lift stays within its bars
of the closed form: every sample's g_longitudinal, the reported maximum
(0.500 g), no certain weightlessness or comfort excess.

Guards against the bug 'coaster chain lift sample 133' (formerly
test_cmd_regression_coaster_chain_lift_sample_133.py; the core's side is
tests/core/test_rider_bars.c): `analyze coaster --speed 3 --lift`
reported "g longitudinal ... +0.546 g" on the chain lift, whose truth is
0.500 g, with a `weightless` flag there and no warning. The cause
is a bad derivative at a join in the core: sample 133 (s = 54.5 m) has its
tangent pitched 33.1 degrees instead of 30, and a bar of 3.6 g on
g_vertical (1.78 on T), while the rider gave its g_longitudinal a bar of
4e-15 (it took T_z to cancel, which it does not where the chain holds the
train). Whatever the core gives, the report must not claim more than the
bars allow.

The truth, from the curve's formula (curves/space/coaster.c; defaults H = 40,
R = 12, C = 4, D = 4): before the loop x = t and y = 0 exactly, z = 1 +
sum_k ds_k w_k softplus((t - t_k)/w_k), so T_z = z' / sqrt(1 + z'^2),
z' = sum_k ds_k sigmoid((t - t_k)/w_k). On the lift the chain holds v, a
= 0, the specific force is (0, 0, 1) and g_longitudinal = T_z: on the
straight incline sin 30 = 0.5 (to the tails of the softplus corners at
its ends, < 5e-4 for 42 <= t <= 54: 0.500 to 3 decimals; sample 133 is at
t = 50.2). After the lift, frictionless: g_longitudinal = 0 exactly (gravity
along T is what accelerates the train). So the true largest g_longitudinal
is the largest T_z on the lift, 0.500 g to 3 decimals. g_vertical >=
cos 30 > 0 on the lift: never weightless.

Checks (each against that truth, with the report's own bars):
  * every sample's g_longitudinal is within its bar of the truth (+ the
    closed form's rounding, 1e-12);
  * the reported maximum: its value within its bar of the truth at its
    sample, the true maximum within [value - error, bound], and the summary
    prints +0.500 g, never +0.546;
  * no sample is weightless for certain (array and report), and nothing is
    beyond the comfort limits for certain (the default ride is within them:
    tests/core/test_rider.c's closed form);
  * where a sample's bar lets it exceed the reported maximum visibly (by
    half the printed digit, 5e-4), the summary says so under the component,
    and where none does it does not;
  * the JSON is strict JSON (no NaN or Infinity).
Passes today (the bad sample is left out of the extreme, its verdicts only
possible) and after the core's fix (then nothing is undecided).

usage: test_cmd_ride_chain_lift_g_within_bars.py FRENETKIT   exit status: the number of failures
"""
import csv
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run, near  # noqa: E402
import clitest  # noqa: E402

TAN30 = 0.57735026918962576
TAN60 = 1.7320508075688772
# The closed form's rounding: a few terms of size <= 60 m in double.
ROUND = 1e-12
# Half the last digit of the summary's %.3f.
RES_G = 5e-4


def strict_json(path):
    def no_constant(name):
        raise ValueError(f"{path}: {name} is not JSON")
    with open(path) as f:
        return json.load(f, parse_constant=no_constant)


def t_z(t, H=40.0):
    """T_z of the coaster before its loop (x = t, y = 0 there)."""
    W = 6.0
    lift = 20.0
    crest = lift + H / TAN30 + W * math.log(3) + (TAN30 + TAN60) * W * math.log(4 / 3) / TAN30
    foot = crest + (crest - lift) * TAN30 / TAN60
    dz = 0.0
    for tk, ds, w in ((lift, TAN30, 3.0), (crest, -(TAN30 + TAN60), W), (foot, TAN60, 7.0)):
        dz += ds / (1 + math.exp(-(t - tk) / w))
    return dz / math.sqrt(1 + dz * dz)


def main():
    d = tempfile.mkdtemp()
    rc, out, err = run("analyze", "coaster", "--speed", "3", "--lift", "--csv", "-o", d)
    if rc != 0 or err:
        fail(f"analyze coaster --speed 3 --lift: exit {rc}, stderr {err!r}")
        return clitest.report("ride_chain_lift_g_within_bars")
    rep = strict_json(os.path.join(d, "coaster.json"))
    with open(os.path.join(d, "coaster.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    r = rep["rider"]
    lift_end = r["lift_end"]
    truth = [t_z(row["t"]) if i < lift_end else 0.0 for i, row in enumerate(rows)]
    gt = [row["g_longitudinal"] for row in rows]
    et = [row["g_longitudinal_error"] for row in rows]
    # the straight incline's 0.5 g, from the formula itself
    mid = [truth[i] for i in range(lift_end) if 42 <= rows[i]["t"] <= 54]
    if not mid or max(abs(x - 0.5) for x in mid) > RES_G:
        fail("the lift's closed form is not the 30 degree incline it should be")
    bad = [i for i in range(len(rows)) if not abs(gt[i] - truth[i]) <= et[i] + ROUND]
    if bad:
        i = bad[0]
        fail(f"{len(bad)} samples' g_longitudinal outside their bars of the truth, the first "
             f"{i} (s = {rows[i]['arclength']:.1f} m): {gt[i]!r} +- {et[i]!r}, truth {truth[i]!r}")
    m = r["g_longitudinal_max"]
    true_max = max(truth)
    if m["value"] is None:
        fail("g_longitudinal_max has no value")
    else:
        near("reported max vs the truth at its sample", m["value"], truth[m["sample"]],
             m["error"] + ROUND)
        bound = math.inf if m["bound"] is None else m["bound"]
        if not m["value"] - m["error"] - ROUND <= true_max <= bound + ROUND:
            fail(f"the true max {true_max} outside [{m['value'] - m['error']}, {bound}]")
    line = next((ln for ln in out.splitlines() if ln.startswith("  g longitudinal")), "")
    if not line.rstrip().split(" .. ")[-1].startswith("+0.500"):
        fail(f"the summary's g longitudinal max is not +0.500 g: {line!r}")
    if "+0.546" in line:
        fail(f"the summary claims the bad sample's +0.546 g: {line!r}")
    # the report says so exactly where a bar could move the printed max
    edge = m["value"] + m["error"]
    visible = [i for i in range(len(rows))
               if i != m["sample"] and not (et[i] + gt[i] - edge < RES_G)]
    said = "                  max undecided:" in out.split("  g longitudinal", 1)[-1].split(
        "\n  weightless")[0].split("\n  comfort")[0]
    if bool(visible) != said:
        fail(f"{len(visible)} samples could move the max visibly, the summary "
             f"{'says' if said else 'does not say'} so")
    # never weightless for certain, nothing beyond the comfort limits for certain
    certain_wl = [i for i, row in enumerate(rows) if row["weightless"] != 0]
    if certain_wl or r["weightless"]["certain"]["samples"] != 0:
        fail(f"weightless for certain at {certain_wl[:5]} (report "
             f"{r['weightless']['certain']['samples']})")
    c = r["comfort"]
    for key in ("over_vertical_max", "under_vertical_min", "beyond_lateral"):
        if c[key]["certain"]["samples"] != 0:
            fail(f"comfort {key}: {c[key]['certain']['samples']} samples for certain")
    if c["within"] is False or c["verdict"] == "beyond":
        fail(f"comfort verdict {c['verdict']}: the default ride is within the limits")
    print(f"  max g_longitudinal {m['value']:.6f} +- {m['error']:.2g} at sample {m['sample']} "
          f"(truth {true_max:.6f}), bound {m['bound']}, {len(visible)} samples could move it")
    return clitest.report("ride_chain_lift_g_within_bars")


if __name__ == "__main__":
    sys.exit(main())
