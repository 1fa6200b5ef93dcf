#!/usr/bin/python3
"""`frenetkit analyze helix` against the circular helix's closed forms:
curvature a/(a^2+c^2) and torsion c/(a^2+c^2) to 1e-9 relative with
bars below 1e-9, the defaults, the closure over one turn (section 23.7:
the frame closes, the point moves by 2 pi c, the lift ends at -q), the
RMF's holonomy -(total torsion), no inflections; over two turns the lift
closes; -p, -n and --order reach the computation.

usage: test_cmd_analyze_helix.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import analyze, fail, near  # noqa: E402
import clitest  # noqa: E402


def main():
    # Circular helix a = b = 1, c = 0.5: kappa = a/(a^2+c^2) = 0.8,
    # tau = c/(a^2+c^2) = 0.4; the issue asks for relative 1e-9.
    r, out = analyze("helix")
    near("curvature.min", r["curvature"]["min"], 0.8, 0.8e-9)
    near("curvature.max", r["curvature"]["max"], 0.8, 0.8e-9)
    near("torsion.min", r["torsion"]["min"], 0.4, 0.4e-9)
    near("torsion.max", r["torsion"]["max"], 0.4, 0.4e-9)
    for key in ("curvature", "torsion"):
        if not 0 < r[key]["max_error"] < 1e-9:
            fail(f"{key}.max_error {r[key]['max_error']} not in (0, 1e-9)")
    if r["samples"] != 1000 or r["order"] != 8 or r["range"] != [0, 2 * math.pi]:
        fail(f"defaults: samples {r['samples']}, order {r['order']}, range {r['range']}")
    if r["params"] != {"a": 1, "b": 1, "c": 0.5}:
        fail(f"params {r['params']}")
    # Section 23.7: F(0) = F(2 pi), alpha translated by (0, 0, 2 pi c).
    near("frame_gap", r["closure"]["frame_gap"], 0.0, 1e-10)
    for got, want in zip(r["closure"]["point_gap"], [0, 0, math.pi]):
        near("point_gap", got, want, 1e-12)
    # F(t) = R_z(t) F(0): the lift turns by t/2 and ends at -q(0).
    if r["lift_closed"] is not False:
        fail(f"helix over one turn: lift_closed {r['lift_closed']}, want false")
    if r["so3_residual_max"] > 1e-12 or r["degenerate_samples"] != 0:
        fail(f"so3 {r['so3_residual_max']}, degenerate {r['degenerate_samples']}")
    # The RMF's holonomy over one turn is -(total torsion) = -tau * length
    # = -0.4 * 2 pi sqrt(1.25), taken into (-pi, pi]; no inflections.
    want = -0.4 * 2 * math.pi * math.sqrt(1.25)
    want = math.remainder(want, 2 * math.pi)
    near("rmf.holonomy", r["rmf"]["holonomy"], want, 1e-9)
    if r["inflections"]["count"] != 0:
        fail(f"helix inflections {r['inflections']}")
    # Two turns: the lift closes (the double of a loop is null-homotopic).
    r, _ = analyze("helix", "--range", "0:12.566370614359172")
    if r["lift_closed"] is not True:
        fail(f"helix over two turns: lift_closed {r['lift_closed']}, want true")
    # Parameters and options reach the computation: a = b = 2, c = 1 gives
    # kappa = 2/5, tau = 1/5.
    r, _ = analyze("helix", "-p", "a=2", "-p", "b=2", "-p", "c=1", "-n", "300", "--order", "6")
    near("curvature (a=2,c=1)", r["curvature"]["max"], 0.4, 0.4e-9)
    near("torsion (a=2,c=1)", r["torsion"]["min"], 0.2, 0.2e-9)
    if r["samples"] != 300 or r["order"] != 6:
        fail("-n / --order not applied")
    return clitest.report("analyze_helix")


if __name__ == "__main__":
    sys.exit(main())
