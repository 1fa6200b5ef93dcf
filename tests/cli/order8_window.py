#!/usr/bin/python3
"""order8_window.py -- the derivation of VACC_D12 and VACC_D3
(src/chapter/claims/claims.h), the accuracy `frenetkit verify` demands of the
library's derivatives, made reproducible.

Order-8 central differences (exact rational weights, nodes -4..4 for
alpha', alpha'', -5..5 for alpha''') in double arithmetic, on the three
catalog curves with their closed-form derivatives, at steps h = lam L with
L = |alpha'| / max(|alpha''|, sqrt(|alpha'| |alpha'''|)) (diff.h's length
scale) and lam in [0.028, 0.112]: a factor 2 either side of 0.056, the
step where the third derivative's truncation and rounding balance. This is
independent of the library: it measures what ANY balanced order-8 step can
deliver, which is what the library documents (diff.h). The worst relative
error |D - alpha^(m)| / |alpha^(m)| over the window and 60 points per
curve must stay below the constants (which add a factor 3).

usage: order8_window.py [--print]   exit status: 0 if both bounds hold
"""
from fractions import Fraction
import math
import sys

D12, D3 = 3e-10, 1e-9          # VACC_D12, VACC_D3 in src/chapter/claims/claims.h
LAMBDAS = (0.028, 0.04, 0.056, 0.08, 0.112)


def weights(m, R):
    """Central weights for derivative m on nodes -R..R (exact: Gauss-Jordan
    on the Vandermonde system in rationals)."""
    n = 2 * R + 1
    A = [[Fraction(j) ** k for j in range(-R, R + 1)] + [Fraction(math.factorial(m) if k == m else 0)]
         for k in range(n)]
    for c in range(n):
        p = next(r for r in range(c, n) if A[r][c] != 0)
        A[c], A[p] = A[p], A[c]
        A[c] = [x / A[c][c] for x in A[c]]
        for r in range(n):
            if r != c and A[r][c] != 0:
                A[r] = [x - A[r][c] * y for x, y in zip(A[r], A[c])]
    return [float(A[k][n]) for k in range(n)]


W = {1: weights(1, 4), 2: weights(2, 4), 3: weights(3, 5)}


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def helix(t):
    return (math.cos(t), math.sin(t), 0.5 * t), [
        (-math.sin(t), math.cos(t), 0.5), (-math.cos(t), -math.sin(t), 0.0),
        (math.sin(t), -math.cos(t), 0.0)]


def cubic(t):
    return (t, t * t, t * t * t), [(1.0, 2 * t, 3 * t * t), (0.0, 2.0, 6 * t), (0.0, 0.0, 6.0)]


def viviani(t):
    return (1 + math.cos(t), math.sin(t), 2 * math.sin(t / 2)), [
        (-math.sin(t), math.cos(t), math.cos(t / 2)),
        (-math.cos(t), -math.sin(t), -math.sin(t / 2) / 2),
        (math.sin(t), -math.cos(t), -math.cos(t / 2) / 4)]


CURVES = (("helix", helix, 0.0, 2 * math.pi), ("twisted cubic", cubic, -2.0, 2.0),
          ("viviani", viviani, 0.0, 4 * math.pi))


def worst(curve, t0, t1, lam):
    out = [0.0, 0.0, 0.0]
    for i in range(60):
        t = t0 + (t1 - t0) * (i + 0.5) / 60
        d = curve(t)[1]
        L = norm(d[0]) / max(norm(d[1]), math.sqrt(norm(d[0]) * norm(d[2])))
        h = lam * L
        for m in (1, 2, 3):
            R = (len(W[m]) - 1) // 2
            D = [sum(w * curve(t + (j - R) * h)[0][c] for j, w in enumerate(W[m])) / h ** m
                 for c in range(3)]
            err = norm([a - b for a, b in zip(D, d[m - 1])]) / norm(d[m - 1])
            out[m - 1] = max(out[m - 1], err)
    return out


def main():
    w12 = w3 = 0.0
    for name, curve, t0, t1 in CURVES:
        for lam in LAMBDAS:
            e = worst(curve, t0, t1, lam)
            w12, w3 = max(w12, e[0], e[1]), max(w3, e[2])
            if "--print" in sys.argv:
                print(f"{name:14s} h = {lam:.3f} L: m=1 {e[0]:.1e}  m=2 {e[1]:.1e}  m=3 {e[2]:.1e}")
    print(f"worst over the window: alpha', alpha'' {w12:.2e} (bound {D12:g}); "
          f"alpha''' {w3:.2e} (bound {D3:g})")
    return 0 if (w12 <= D12 and w3 <= D3) else 1


if __name__ == "__main__":
    sys.exit(main())
