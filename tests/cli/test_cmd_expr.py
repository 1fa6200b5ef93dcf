#!/usr/bin/python3
"""Curves from formulas (muparser) and curve files: the helix typed as
formulas and helix.fkc with its parameters changed by -p, each against
the helix's closed-form curvature and torsion; the errors name the
formula and column, a value that is not finite with its t, and what is
missing.

usage: test_cmd_expr.py FRENETKIT   exit status: the number of failures
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import expect, fail, near  # noqa: E402
import clitest  # noqa: E402


def main():
    # The helix as formulas: kappa = 1/(1 + c^2) = 0.8, tau = c/(1 + c^2) = 0.4.
    d = tempfile.mkdtemp()
    expect(["analyze", "expr", "--x", "cos(t)", "--y", "sin(t)", "--z", "c*t", "-p", "c=0.5",
            "--range", "0:6.283185307179586", "-o", d, "--name", "h"], 0)
    with open(os.path.join(d, "h.json")) as f:
        r = json.load(f)
    near("expr helix curvature", r["curvature"]["max"], 0.8, 0.8e-9)
    near("expr helix torsion", r["torsion"]["min"], 0.4, 0.4e-9)
    if r["params"] != {"c": 0.5}:
        fail(f"expr params {r['params']}")
    # A curve file with a parameter changed by -p: helix.fkc's a, c.
    here = os.path.dirname(os.path.abspath(__file__))
    fkc = os.path.join(here, "..", "..", "curves", "examples", "helix.fkc")
    expect(["analyze", fkc, "-p", "a=2", "-p", "b=2", "-p", "c=1", "-o", d, "--name", "f"], 0)
    with open(os.path.join(d, "f.json")) as f:
        r = json.load(f)
    near("fkc helix curvature", r["curvature"]["max"], 0.4, 0.4e-9)  # a/(a^2+c^2)
    # Errors: the formula and column, a NaN with its t, what is missing.
    expect(["analyze", "expr", "--x", "cos(t)", "--y", "sin(t)*", "--z", "t", "--range", "0:1"],
           2, stderr_has="y:8:")
    expect(["analyze", "expr", "--x", "sqrt(t-1)", "--y", "t", "--z", "t*t", "--range", "0:2",
            "-o", d], 1, stderr_has="is not finite at t = 0")
    expect(["analyze", "expr", "--x", "t", "--y", "t*t", "--z", "t*t*t"], 2,
           stderr_has="expr needs --range")
    expect(["analyze", "expr", "--x", "t", "--range", "0:1"], 2, stderr_has="expr needs --y")
    expect(["analyze", "expr", "-p", "t=1", "--x", "t", "--y", "t", "--z", "t", "--range", "0:1"],
           2, stderr_has="-p 't=1'")
    expect(["analyze", os.path.join(d, "missing.fkc")], 2, stderr_has="missing.fkc")
    return clitest.report("expr")


if __name__ == "__main__":
    sys.exit(main())
