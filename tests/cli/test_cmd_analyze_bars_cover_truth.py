#!/usr/bin/python3
"""analyze's curvature and torsion bars cover the truth: each reproducer,
as a user typed it, against its closed form at every sample of the curve
file, within that sample's own bar, and with the bar small enough to say
something (below USEFUL relative), every sample verified.

Guards against the bug 'bars that lie' (formerly
test_cmd_regression_bars_that_lie.py): reported bars that the true
error exceeded, and curves refused that have a frame. The reproducers:

  regression_helix_shifted_to_1e4: `analyze helix --range 10000:10006.28..`
    said curvature 2.397e-05 (bar 2.7e-06), torsion 0.0048. The helix
    (cos t, sin t, t/2) has kappa = 1/(1 + 1/4) = 0.8, tau = 0.4 at every t.
  regression_mixed_scale_10000t: `analyze expr --x '10000*t' --y 'cos(t)'
    --z 'sin(t)' --range 0:2` said 1.49e-10 (bar 4.1e-14). With a' = (1e4,
    -sin, cos), a'' = (0, -cos, -sin), a''' = (0, sin, -cos): a' x a'' =
    (1, 1e4 sin, -1e4 cos), |a' x a''|^2 = 1 + 1e8 = |a'|^2, so kappa =
    1/(1 + 1e8) and tau = (a' x a'') . a''' / |a' x a''|^2 = 1e4/(1 + 1e8).
  regression_helix_0_600_60000: `analyze helix --range 0:600 -n 60000` had
    25,768 samples outside their bars.
  regression_helix_0_1000_order_2: `analyze helix --range 0:1000 --order 2`
    was refused ("no Frenet frame"): its pilots' searches took steps of 118,
    18.8 periods, where the helix looks straight (docs/mutants.md).
  regression_sqrt_one_minus_t_domain, regression_log_t_domain,
  regression_asin_domain: curves smooth on their range but undefined just
    past it were refused ("not finite at t = 0.675"). Truth from (t, f, g)'s
    derivatives: a' = (1, f', g'), a'' = (0, f'', g''), a''' = (0, f''',
    g'''), so a' x a'' = (f' g'' - g' f'', -g'', f''), and kappa = |c| /
    |a'|^3, tau = (f'' g''' - g'' f''') / |c|^2.

Every sample must also be verified (unverified = 0: these curves are
smooth), and the bar useful: below USEFUL relative.

usage: test_cmd_analyze_bars_cover_truth.py FRENETKIT   exit status: the number of failures
"""
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from clitest import fail, read_vtp, run  # noqa: E402
import clitest  # noqa: E402

# Order 8 (the default) reaches 1e-11 relative on these curves at the step
# it finds; a bar that says 1e-6 still means the answer has six digits,
# and a bar that lies is caught by the comparison, not by this bound.
USEFUL = 1e-6
# The truth evaluated in double: a few ulps of kappa's and tau's formulas.
TRUTH_TOL = 64 * 2.0**-52


def plane_truth(t, d1, d2, d3):
    """kappa, tau of (t, f(t), g(t)) from f', f'', f''' and g', g'', g'''."""
    f1, g1 = d1
    f2, g2 = d2
    f3, g3 = d3
    c = np.stack([f1 * g2 - g1 * f2, -g2, f2], axis=-1)
    cc = np.sum(c * c, axis=-1)
    v = np.sqrt(1 + f1 * f1 + g1 * g1)
    return np.sqrt(cc) / v**3, (f2 * g3 - g2 * f3) / cc


# Order 2 balances truncation ~ h^2 against rounding ~ eps / h^3 (for the
# third derivative) at h ~ eps^(1/5): its bar is ~ eps^(2/5) ~ 5e-7
# relative, and the torsion's bar adds a few such terms.
USEFUL_ORDER_2 = 1e-5


def check(name, args, stem, truth, useful=USEFUL):
    with tempfile.TemporaryDirectory() as d:
        rc, out, err = run(*args, "-o", d)
        if rc != 0:
            fail(f"{name}: exit {rc}: {err.strip()}")
            return
        _, a = read_vtp(os.path.join(d, stem + ".vtp"))
    t = a["t"]
    k_true, tau_true = truth(t)
    unverified = int(np.count_nonzero(a["unverified"]))
    if unverified:
        fail(f"{name}: {unverified} samples unverified")
    for what, got, bar, want in (("curvature", a["curvature"], a["curvature_error"], k_true),
                                 ("torsion", a["torsion"], a["torsion_error"], tau_true)):
        err_ = np.abs(got - want)
        slack = TRUTH_TOL * np.abs(want)
        out_ = np.flatnonzero(~(err_ <= bar + slack))
        if out_.size:
            i = out_[0]
            fail(f"{name}: {what} outside its bar at {out_.size} of {t.size} samples, the first "
                 f"at t = {t[i]:.17g}: {got[i]!r} vs {want[i]!r}, bar {bar[i]:.3g}")
        rel = np.max(bar / np.abs(want))
        if not rel <= useful:
            fail(f"{name}: {what} bar up to {rel:.3g} relative (want <= {useful:g})")
    print(f"{name}: {t.size} samples, all inside their bars; largest relative bar "
          f"curvature {np.max(a['curvature_error'] / k_true):.2g}, "
          f"torsion {np.max(a['torsion_error'] / np.abs(tau_true)):.2g}")


def main():
    helix = lambda t: (np.full_like(t, 0.8), np.full_like(t, 0.4))  # noqa: E731
    check("regression_helix_shifted_to_1e4",
          ["analyze", "helix", "--range", "10000:10006.283185307179586"], "helix", helix)
    check("regression_helix_0_600_60000",
          ["analyze", "helix", "--range", "0:600", "-n", "60000"], "helix", helix)
    check("regression_helix_0_1000_order_2",
          ["analyze", "helix", "--range", "0:1000", "--order", "2"], "helix", helix,
          USEFUL_ORDER_2)
    check("regression_mixed_scale_10000t",
          ["analyze", "expr", "--x", "10000*t", "--y", "cos(t)", "--z", "sin(t)",
           "--range", "0:2"], "expr",
          lambda t: (np.full_like(t, 1 / (1 + 1e8)), np.full_like(t, 1e4 / (1 + 1e8))))
    # (t, t^2, sqrt(1 - t)): f = t^2; g = (1 - t)^(1/2), g' = -(1/2) u^(-1/2),
    # g'' = -(1/4) u^(-3/2), g''' = -(3/8) u^(-5/2), u = 1 - t
    check("regression_sqrt_one_minus_t_domain",
          ["analyze", "expr", "--x", "t", "--y", "t^2", "--z", "sqrt(1-t)", "--range", "0:0.9"],
          "expr", lambda t: plane_truth(
              t, (2 * t, -0.5 * (1 - t)**-0.5), (2 + 0 * t, -0.25 * (1 - t)**-1.5),
              (0 * t, -0.375 * (1 - t)**-2.5)))
    # (t, ln t, t^2): f' = 1/t, f'' = -1/t^2, f''' = 2/t^3; g = t^2
    check("regression_log_t_domain",
          ["analyze", "expr", "--x", "t", "--y", "ln(t)", "--z", "t^2", "--range", "0.01:1"],
          "expr", lambda t: plane_truth(t, (1 / t, 2 * t), (-1 / t**2, 2 + 0 * t),
                                        (2 / t**3, 0 * t)))
    # (t, asin t, t^2): f' = w^(-1/2), f'' = t w^(-3/2), f''' = (1 + 2 t^2)
    # w^(-5/2), w = 1 - t^2
    check("regression_asin_domain",
          ["analyze", "expr", "--x", "t", "--y", "asin(t)", "--z", "t^2", "--range", "-0.9:0.9"],
          "expr", lambda t: plane_truth(
              t, ((1 - t * t)**-0.5, 2 * t), (t * (1 - t * t)**-1.5, 2 + 0 * t),
              ((1 + 2 * t * t) * (1 - t * t)**-2.5, 0 * t)))
    return clitest.report("analyze_bars_cover_truth")


if __name__ == "__main__":
    sys.exit(main())
