#!/usr/bin/python3
"""A timed track with a sample where the tangent does not exist.

alpha(t) = ((t - 5)^3, (t - 5)^4, 0), t = 0, 0.1, ..., 10 (a t,x,y,z
table): alpha'(5) = 0, so sample 50 has no tangent (and, the speed being
zero within its bar on a few samples around it, neither do they). The
frames there are degenerate; the rider's forces are still computed, each
tangent-less sample taking the nearest sample's heading (rider.h), and the
report says how many did (it used to refuse the whole track). A track
without any tangent is refused in one line naming the cause.

usage: test_cmd_track_no_tangent.py FRENETKIT
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, read_vtp, run  # noqa: E402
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
        rc, out, err = run("track", table, "-o", out_dir, "--name", "cusp")
        if rc != 0:
            fail(f"exit {rc}, want 0: {err!r}")
        _, arrays = read_vtp(os.path.join(out_dir, "cusp.vtp"))
        T = arrays["T"]
        no_tangent = [i for i in range(101) if not (T[i] ** 2).sum() > 0.25]
        if 50 not in no_tangent:
            fail(f"sample 50 has a tangent: {T[50]}")
        with open(os.path.join(out_dir, "cusp.json")) as f:
            report = json.load(f)
        if report["rider"]["borrowed_tangents"] != len(no_tangent):
            fail(f"report borrowed {report['rider']['borrowed_tangents']}, the curve file has "
                 f"{len(no_tangent)} samples without a tangent")
        if "no tangent" not in out:
            fail("the summary does not mention the samples without a tangent")
        # a track that never moves has no tangent anywhere: refused in one line
        still = os.path.join(d, "still.csv")
        with open(still, "w") as f:
            f.write("t,x,y,z\n")
            for i in range(40):
                f.write(f"{i},{1e-9 * ((i * 7919) % 13)},0,0\n")
        rc, out, err = run("track", still, "-o", os.path.join(d, "still"))
        lines = err.strip().splitlines()
        if rc != 1 or len(lines) != 1:
            fail(f"a track that never moves: exit {rc}, stderr {err!r}")
    return clitest.report("track_no_tangent")


if __name__ == "__main__":
    sys.exit(main())
