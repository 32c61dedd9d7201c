#!/usr/bin/env python3
"""30-digit reference arc lengths of cubic Beziers, computed with mpmath.

Writes arclen.json beside this script: random 2-D and 3-D cubics in a 1000-unit box,
plus hard cases (a cusp, coincident control points, a curve that doubles back on a line,
tiny and huge scales), with the length over [0, 1] and over a sub-range. The integrand
|Q'(t)| is split at its zeros (cusps), at the minima of |Q'|^2 (near-cusps) and at 32
equal steps, so tanh-sinh quadrature stays at full precision.

    pip install mpmath && python3 make_arclen.py
"""
import json
import os
import random

import mpmath as mp

mp.mp.dps = 40
random.seed(20261214)


def length(points, t0, t1):
    dim = len(points[0])
    P = [[mp.mpf(c) for c in p] for p in points]
    # Q'(t) = 3[(1-t)^2 (P1-P0) + 2t(1-t)(P2-P1) + t^2 (P3-P2)]
    d = [[3 * (P[i + 1][k] - P[i][k]) for k in range(dim)] for i in range(3)]

    def dq(t):
        return [(1 - t) ** 2 * d[0][k] + 2 * t * (1 - t) * d[1][k] + t ** 2 * d[2][k] for k in range(dim)]

    def speed(t):
        return mp.sqrt(sum(c * c for c in dq(t)))

    # Zeros of the speed: common roots of every component of Q', a quadratic each.
    cuts = set()
    for k in range(dim):
        a = d[0][k] - 2 * d[1][k] + d[2][k]
        b = 2 * (d[1][k] - d[0][k])
        c = d[0][k]
        coeffs = [a, b, c] if a != 0 else [b, c]
        if all(x == 0 for x in coeffs):
            continue
        try:
            roots = mp.polyroots(coeffs) if len(coeffs) > 1 else []
        except Exception:
            roots = []
        for r in roots:
            if abs(mp.im(r)) < mp.mpf(10) ** -30:
                r = mp.re(r)
                if t0 < r < t1 and max(abs(x) for x in dq(r)) < mp.mpf(10) ** -25 * (1 + max(abs(x) for row in d for x in row)):
                    cuts.add(r)
    # Near-cusps: the speed has a sharp minimum where |Q'|^2 (a quartic) is smallest;
    # cut at the real roots of its derivative, and at 32 equal steps.
    cubic = [mp.mpf(0)] * 4
    for k in range(dim):
        a = d[0][k] - 2 * d[1][k] + d[2][k]
        b = 2 * (d[1][k] - d[0][k])
        c = d[0][k]
        for i, v in enumerate([4 * a * a, 6 * a * b, 2 * b * b + 4 * a * c, 2 * b * c]):
            cubic[i] += v
    while cubic and cubic[0] == 0:
        cubic = cubic[1:]
    if len(cubic) > 1:
        for r in mp.polyroots(cubic, maxsteps=200, extraprec=100):
            if abs(mp.im(r)) < mp.mpf(10) ** -20 and t0 < mp.re(r) < t1:
                cuts.add(mp.re(r))
    for i in range(1, 32):
        u = mp.mpf(t0) + (mp.mpf(t1) - mp.mpf(t0)) * i / 32
        cuts.add(u)
    knots = [mp.mpf(t0)] + sorted(cuts) + [mp.mpf(t1)]
    return sum(mp.quad(speed, [knots[i], knots[i + 1]]) for i in range(len(knots) - 1))


def rand_curve(dim, scale=1000.0):
    return [[random.uniform(0, scale) for _ in range(dim)] for _ in range(4)]


cases = []
for dim in (2, 3):
    for _ in range(40):
        cases.append({"name": f"random{dim}d", "points": rand_curve(dim)})
hard = {
    "cusp": [[0, 0], [1, 1], [0, 1], [1, 0]],
    "p0_equals_p1": [[0, 0], [0, 0], [300, 400], [600, 0]],
    "p2_equals_p3": [[0, 0], [200, 500], [600, 100], [600, 100]],
    "all_equal": [[5, 5], [5, 5], [5, 5], [5, 5]],
    "doubling_back": [[0, 0], [1000, 0], [-500, 0], [200, 0]],
    "tiny": [[0, 0], [1e-6, 2e-6], [3e-6, 2e-6], [4e-6, 0]],
    "huge": [[0, 0], [1e6, 2e6], [3e6, 2e6], [4e6, 0]],
    "loop": [[0, 0], [1000, 1000], [0, 1000], [1000, 0]],
    "cusp3d": [[0, 0, 0], [1, 1, 1], [0, 1, 1], [1, 0, 0]],
}
for name, pts in hard.items():
    cases.append({"name": name, "points": pts})

for c in cases:
    c["points"] = [[float(x) for x in p] for p in c["points"]]
    c["length"] = mp.nstr(length(c["points"], 0, 1), 30)
    c["t0"], c["t1"] = 0.2, 0.7
    c["sub_length"] = mp.nstr(length(c["points"], mp.mpf("0.2"), mp.mpf("0.7")), 30)

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "arclen.json")
with open(path, "w") as f:
    json.dump({"generator": f"mpmath {mp.__version__}, 40-digit working precision", "cases": cases}, f, indent=1)
print(f"{len(cases)} curves -> {path}")
