#!/usr/bin/python3
"""A timed track with a sample where the tangent does not exist.

alpha(t) = ((t - 5)^3, (t - 5)^4, 0), t = 0, 0.1, ..., 10 (a t,x,y,z
table): alpha'(5) = 0, so sample 50 has no tangent, and the rider's forces
(rider.h: every sample needs a unit tangent) cannot be computed. The
refusal must be one line on stderr that names that sample and says why
(it said "the Frenet frame is undefined at every sample"), exit 1, and
nothing written.

usage: test_cmd_track_no_tangent.py FRENETKIT
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    with tempfile.TemporaryDirectory() as d:
        table = os.path.join(d, "cusp.csv")
        with open(table, "w") as f:
            f.write("t,x,y,z\n")
            for i in range(101):
                u = i / 10 - 5
                f.write(f"{i / 10:.1f},{u**3:.9f},{u**4:.9f},0\n")
        out_dir = os.path.join(d, "out")
        rc, out, err = run("track", table, "-o", out_dir)
        lines = err.strip().splitlines()
        if rc != 1:
            fail(f"exit {rc}, want 1")
        if len(lines) != 1 or "sample 50 (t = 5)" not in err or "no tangent" not in err:
            fail(f"want one line naming sample 50 (t = 5) and 'no tangent', got {err!r}")
        if "undefined at every sample" in err:
            fail("the message still claims the frame is undefined at every sample")
        if os.path.exists(out_dir) and os.listdir(out_dir):
            fail(f"files written: {os.listdir(out_dir)}")
        if out.strip():
            fail(f"stdout not empty: {out!r}")
    return clitest.report("track_no_tangent")


if __name__ == "__main__":
    sys.exit(main())
