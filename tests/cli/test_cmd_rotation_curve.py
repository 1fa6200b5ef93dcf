#!/usr/bin/python3
"""`frenetkit rotation-curve`: section 23.5's curves in SO(3) and their
homotopy classes (a single turn about an axis is closed and not
null-homotopic; gamma[1] over [0, 2 pi] is its double, null-homotopic,
over [0, pi] the single turn; the homotopy gamma[1 - a] keeps the class),
the files written, --list, and the errors (a curve leaving the ball
B3(pi), an unknown curve or option, an axis that is not finite).

usage: test_cmd_rotation_curve.py FRENETKIT   exit status: the number of failures
"""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail, near  # noqa: E402
import clitest  # noqa: E402


def rotation(name, *extra):
    d = tempfile.mkdtemp()
    out = expect(["rotation-curve", name, "-o", d, *extra], 0)
    base = name
    for a, b in zip(extra, extra[1:]):
        if a == "--name":
            base = b
    for suffix in ("columns", "ball", "sphere", "lift", "frame"):
        if not os.path.isfile(os.path.join(d, f"{base}_{suffix}.vtp")):
            fail(f"rotation-curve {name}: {base}_{suffix}.vtp missing")
    with open(os.path.join(d, base + "_rotation.json")) as f:
        return json.load(f), out


def main():
    # Section 23.5: example (i) is a single turn about a fixed axis, closed
    # (expA[-pi u] = expA[pi u]) and not null-homotopic: its lift ends at -q.
    r, _ = rotation("axis")
    if r["closed"] is not True or r["lift_closed"] is not False:
        fail(f"axis: closed {r['closed']}, lift_closed {r['lift_closed']}")
    near("axis max_norm", r["max_norm"], math.pi, 1e-12)
    # gamma[1] over [0, 2 pi] is the double of the single turn: null-homotopic;
    # over [0, pi] it is the single turn.
    r, _ = rotation("homotopy")
    if r["lift_closed"] is not True:
        fail(f"gamma[1] on [0, 2 pi]: lift_closed {r['lift_closed']}, want true")
    r, _ = rotation("homotopy", "--range", "0:3.141592653589793", "--name", "half")
    if r["closed"] is not True or r["lift_closed"] is not False:
        fail(f"gamma[1] on [0, pi]: closed {r['closed']}, lift_closed {r['lift_closed']}")
    # The homotopy gamma[1 - a] keeps the class while it deforms to the identity.
    for n in (4, 12, 16):
        r, _ = rotation("homotopy", "-p", f"a={1 - n / 17}")
        if r["lift_closed"] is not True:
            fail(f"gamma[1 - {n}/17]: the class changed")
    # The JSON names its files in JSON strings: a folder named q"x (issue 11:
    # it was written unescaped, and the file did not parse) comes back as is.
    d = os.path.join(tempfile.mkdtemp(), 'q"x')
    os.mkdir(d)
    expect(["rotation-curve", "ellipse", "-o", d], 0)
    try:
        with open(os.path.join(d, "ellipse_rotation.json")) as f:
            files = json.load(f)["files"]
        if not files or not all(os.path.dirname(x) == d for x in files):
            fail(f"rotation-curve -o 'q\"x': files {files}")
    except ValueError as e:
        fail(f"rotation-curve -o 'q\"x': the JSON does not parse: {e}")
    expect(["rotation-curve", "--list"], 0, stdout_has="ellipse")
    expect(["rotation-curve", "ellipse", "-p", "a=2"], 2, stderr_has="leaves the ball B3(pi)")
    expect(["rotation-curve", "spiral"], 2, stderr_has="unknown curve 'spiral'")
    expect(["rotation-curve", "axis", "--order", "4"], 2, stderr_has="unknown option '--order'")
    expect(["rotation-curve", "axis", "-p", "ux=0", "-p", "uz=0"], 2, stderr_has="axis is not finite")
    return clitest.report("rotation_curve")


if __name__ == "__main__":
    sys.exit(main())
