#!/usr/bin/python3
"""`frenetkit analyze twisted_cubic` against (t, t^2, t^3)'s closed forms:
curvature and torsion at every sample to 1e-8, and the limits table of
(23.45): N -> (0, -1, 0), B -> (1, 0, 0) as |t| -> infinity, each row's
distances within its bars of the closed-form frame's, at rate 1.

usage: test_cmd_analyze_twisted_cubic.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import analyze, check_ranges, fail, near  # noqa: E402
import clitest  # noqa: E402


def cubic_frame(t):
    """Closed form: T = (1,2t,3t^2)/|.|, B = (6t^2,-6t,2)/|.|, N = B x T."""
    def unit(v):
        n = math.sqrt(sum(x * x for x in v))
        return [x / n for x in v]
    T = unit([1, 2 * t, 3 * t * t])
    B = unit([6 * t * t, -6 * t, 2])
    N = [B[1] * T[2] - B[2] * T[1], B[2] * T[0] - B[0] * T[2], B[0] * T[1] - B[1] * T[0]]
    return N, B


def main():
    r, out = analyze("twisted_cubic")
    # Issue: curvature and torsion to 1e-8 (derivatives of (t, t^2, t^3)).
    check_ranges(r, lambda t: ([1, 2 * t, 3 * t * t], [0, 2, 6 * t], [0, 0, 6]), 1e-8)
    lim = r["limits"]
    if lim["N"] != [0, -1, 0] or lim["B"] != [1, 0, 0]:
        fail(f"limits N {lim['N']} B {lim['B']}: want (23.45)")
    ts = [row["t"] for row in lim["table"]]
    want_ts = [-10.0**k for k in range(1, 7)] + [10.0**k for k in range(1, 7)]
    if ts != want_ts:
        fail(f"limit table t = {ts}")
    for row in lim["table"]:
        N, B = cubic_frame(row["t"])
        dN = math.dist(N, [0, -1, 0])
        dB = math.dist(B, [1, 0, 0])
        near(f"dN at t={row['t']:g}", row["dN"], dN, row["dN_error"] + 1e-15)
        near(f"dB at t={row['t']:g}", row["dB"], dB, row["dB_error"] + 1e-15)
        if abs(row["t"]) >= 100:  # |N - N_inf| ~ sqrt(13)/(3|t|): rate 1
            near("rate_N", row["rate_N"], 1.0, 1e-2)
            near("rate_B", row["rate_B"], 1.0, 1e-2)
    if "limits (23.45)" not in out:
        fail("the summary lacks the limits table")
    if not lim["closed_loop_max_step"] < 0.1:
        fail("the closed loop is sampled too coarsely to tell its class")
    return clitest.report("analyze_twisted_cubic")


if __name__ == "__main__":
    sys.exit(main())
