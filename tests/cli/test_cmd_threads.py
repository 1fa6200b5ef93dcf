#!/usr/bin/python3
"""The result does not depend on the number of threads (frames.h): `analyze
helix -n 100000` with FRENETKIT_THREADS=1 and 2 writes byte-identical
curve, ball and lift files.

usage: test_cmd_threads.py FRENETKIT   exit status: the number of failures
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    outs = []
    for threads in ("1", "2"):
        d = tempfile.mkdtemp()
        env = dict(os.environ, FRENETKIT_THREADS=threads)
        rc, _, err = run("analyze", "helix", "-n", "100000", "-o", d, env=env)
        if rc != 0:
            fail(f"threads {threads}: exit {rc}: {err}")
        outs.append(d)
    for f in ("helix.vtp", "helix_ball.vtp", "helix_lift.vtp"):
        with open(os.path.join(outs[0], f), "rb") as a, open(os.path.join(outs[1], f), "rb") as b:
            if a.read() != b.read():
                fail(f"{f} differs between 1 and 2 threads")
    return clitest.report("threads")


if __name__ == "__main__":
    sys.exit(main())
