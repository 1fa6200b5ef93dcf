#!/usr/bin/python3
"""The RMF's closure where the end tangents do not exist.

alpha(t) = (1 - t^2)^2 (1, t, t^2) on [-1, 1]: every component has the
double root (1 - t^2)^2, so alpha'(-1) = alpha'(1) = 0 and the curve has
no tangent at either end (both end samples are degenerate). Whether the
tangent comes back to itself, and so the RMF's holonomy, is then
undefined: the report must not print a holonomy (it printed "nan rad",
the zero end tangents being within 1e-7 of each other), and the JSON's
holonomy must be null.

usage: test_cmd_rmf_undefined_ends.py FRENETKIT
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, run  # noqa: E402
import clitest  # noqa: E402


def main():
    with tempfile.TemporaryDirectory() as d:
        rc, out, err = run("analyze", "expr", "--x", "(1-t^2)^2", "--y", "t*(1-t^2)^2",
                           "--z", "t^2*(1-t^2)^2", "--range", "-1:1", "-o", d)
        if rc != 0:
            fail(f"exit {rc}: {err.strip()}")
            return clitest.report("rmf_undefined_ends")
        with open(os.path.join(d, "expr.json")) as f:
            rep = json.load(f)
    if "nan" in out.lower():
        fail("the report prints a NaN: " + next(ln for ln in out.splitlines() if "nan" in ln.lower()))
    if "holonomy" in out:
        fail("the report prints a holonomy for a curve whose end tangents do not exist")
    if "degenerate samples 2" not in out:
        fail("expected the two end samples degenerate")
    h = rep.get("rmf", {}).get("holonomy", "missing")
    if h is not None:
        fail(f"JSON rmf.holonomy is {h!r}, want null")
    return clitest.report("rmf_undefined_ends")


if __name__ == "__main__":
    sys.exit(main())
