#!/usr/bin/python3
"""`frenetkit euler --seq zyx --deg 180,-20,-30` (the aircraft of section
23.6) against closed forms computed here, independently of the C code:
the matrix written out and as the product R_z R_y R_x, the nose, the
quaternion as a Hamilton product of axis quaternions, axis and angle;
--rad gives the same, --fixed composes the other way, the identity has
no axis.

usage: test_cmd_euler_aircraft.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import euler_matrix, expect_json, fail, flat, fmt, mmul, near, near_list, qaxis, qmul, rot  # noqa: E402
import clitest  # noqa: E402


def main():
    deg = [180, -20, -30]
    ang = [math.radians(x) for x in deg]
    # F3 = R_z(psi) R_y(theta) R_x(phi) (moving axes), closed form with
    # c, s = cos, sin 20 and C, S = cos, sin 30 (see test_euler.c)
    c, s, C, S = math.cos(ang[1]), -math.sin(ang[1]), math.cos(ang[2]), 0.5
    W = [[-c, -s * S, s * C], [0, -C, -S], [s, -c * S, c * C]]
    r = expect_json(["euler", "--seq", "zyx", "--deg", "180,-20,-30"])
    if r is None:
        return clitest.report("euler_aircraft")
    if len(r["matrix"]) != 3:
        fail("matrix must have 3 rows")
    near_list("aircraft matrix", flat(r["matrix"]), flat(W), 2e-15)
    near_list("aircraft matrix (product)", flat(r["matrix"]),
              flat(euler_matrix("zyx", ang)), 2e-15)
    # the nose (first column) west and up 20 degrees; the roll keeps it
    near_list("nose", [row[0] for row in r["matrix"]],
              [-math.cos(math.radians(20)), 0, math.sin(math.radians(20))], 2e-15)
    q = qmul(qmul(qaxis(2, ang[0]), qaxis(1, ang[1])), qaxis(0, ang[2]))
    if q[0] < 0:
        q = [-x for x in q]
    near_list("aircraft quaternion", r["quaternion"], q, 2e-15)
    v = math.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    near("aircraft angle_deg", r["angle_deg"], math.degrees(2 * math.atan2(v, q[0])), 1e-12)
    near_list("aircraft axis", r["axis"], [x / v for x in q[1:]], 2e-15)
    near_list("angles_deg", r["angles_deg"], deg, 0)
    if r["sequence"] != "zyx" or r["axes"] != "moving":
        fail(f"sequence/axes {r['sequence']}/{r['axes']}")
    # --rad gives the same
    r2 = expect_json(["euler", "--seq", "zyx", "--rad", fmt(ang)])
    if r2:
        near_list("--rad matrix", flat(r2["matrix"]), flat(r["matrix"]), 1e-15)
    # fixed axes: the chapter's displayed composition R_x(phi) R_y(theta) R_z(psi)
    r3 = expect_json(["euler", "--seq", "zyx", "--fixed", "--deg", "180,-20,-30"])
    if r3:
        P = mmul(mmul(rot(0, ang[2]), rot(1, ang[1])), rot(2, ang[0]))
        near_list("fixed matrix", flat(r3["matrix"]), flat(P), 2e-15)
        if r3["axes"] != "fixed":
            fail("fixed: axes")
    # the identity: no axis
    r4 = expect_json(["euler", "--seq", "xyz", "--deg", "0,0,0"])
    if r4 and (r4["axis"] is not None or r4["angle_deg"] != 0):
        fail(f"identity: axis {r4['axis']}, angle {r4['angle_deg']}")
    return clitest.report("euler_aircraft")


if __name__ == "__main__":
    sys.exit(main())
