#!/usr/bin/python3
"""`frenetkit analyze viviani` against Viviani's curve's closed forms:
curvature and torsion at every sample to 1e-9, the curve and its frame
closed over [0, 4 pi], and the homotopy class the same as that of the
closed-form frame's quaternion lift, computed here.

usage: test_cmd_analyze_viviani.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import analyze, check_ranges, fail, near  # noqa: E402
import clitest  # noqa: E402


def viviani_frame(t):
    d1 = [-math.sin(t), math.cos(t), math.cos(t / 2)]
    d2 = [-math.cos(t), -math.sin(t), -math.sin(t / 2) / 2]
    return frame_from(d1, d2)


def frame_from(d1, d2):
    def unit(v):
        n = math.sqrt(sum(x * x for x in v))
        return [x / n for x in v]
    T = unit(d1)
    B = unit([d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
              d1[0] * d2[1] - d1[1] * d2[0]])
    N = [B[1] * T[2] - B[2] * T[1], B[2] * T[0] - B[0] * T[2], B[0] * T[1] - B[1] * T[0]]
    return T, N, B


def quat_of(T, N, B):
    """Unit quaternion (a, b, c, d) of the rotation with columns T, N, B
    (largest-pivot form of (23.32) inverted)."""
    m = [[T[i], N[i], B[i]] for i in range(3)]
    tr = m[0][0] + m[1][1] + m[2][2]
    t = [1 + tr, 1 + 2 * m[0][0] - tr, 1 + 2 * m[1][1] - tr, 1 + 2 * m[2][2] - tr]
    k = max(range(4), key=lambda i: t[i])
    p = 0.5 * math.sqrt(t[k])
    f = 0.25 / p
    if k == 0:
        q = [p, (m[2][1] - m[1][2]) * f, (m[0][2] - m[2][0]) * f, (m[1][0] - m[0][1]) * f]
    elif k == 1:
        q = [(m[2][1] - m[1][2]) * f, p, (m[0][1] + m[1][0]) * f, (m[0][2] + m[2][0]) * f]
    elif k == 2:
        q = [(m[0][2] - m[2][0]) * f, (m[0][1] + m[1][0]) * f, p, (m[1][2] + m[2][1]) * f]
    else:
        q = [(m[1][0] - m[0][1]) * f, (m[0][2] + m[2][0]) * f, (m[1][2] + m[2][1]) * f, p]
    return q


def closed_form_lift_closed(frame, t0, t1, n=4001):
    """Whether the sign-continuous lift of the closed-form frames returns to
    +q (steps of 4 pi / 4000 turn the frame far less than pi/2)."""
    q0 = q = quat_of(*frame(t0))
    for i in range(1, n):
        p = quat_of(*frame(t0 + (t1 - t0) * i / (n - 1)))
        if sum(a * b for a, b in zip(p, q)) < 0:
            p = [-x for x in p]
        q = p
    return sum(a * b for a, b in zip(q0, q)) > 0


def main():
    r, _ = analyze("viviani")
    # a = 1: alpha' = (-sin t, cos t, cos(t/2)), alpha'' = (-cos t, -sin t,
    # -sin(t/2)/2), alpha''' = (sin t, -cos t, -cos(t/2)/4).
    check_ranges(r, lambda t: ([-math.sin(t), math.cos(t), math.cos(t / 2)],
                               [-math.cos(t), -math.sin(t), -math.sin(t / 2) / 2],
                               [math.sin(t), -math.cos(t), -math.cos(t / 2) / 4]), 1e-9)
    # Closed curve and closed frame over [0, 4 pi].
    near("frame_gap", r["closure"]["frame_gap"], 0.0, 1e-10)
    for g in r["closure"]["point_gap"]:
        near("point_gap", g, 0.0, 1e-12)
    # Its class, from the closed-form frame: T = alpha'/|alpha'|, B along
    # alpha' x alpha'', N = B x T, lifted to quaternions sign-continuously.
    if r["lift_closed"] is not closed_form_lift_closed(viviani_frame, 0, 4 * math.pi):
        fail(f"viviani lift_closed {r['lift_closed']} disagrees with the closed form")
    return clitest.report("analyze_viviani")


if __name__ == "__main__":
    sys.exit(main())
