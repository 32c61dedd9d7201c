#!/usr/bin/env python3
"""30-digit reference arc lengths of rational quadratic Beziers (conics), with mpmath.

Writes conic_arclen.json beside this script: conics (p0, p1, p2) with end weights 1 and
middle weights from 1e-5 (nearly the chord p0-p2) to 1e12 (nearly the control polygon),
with the length over [0, 1] and over [0.2, 0.9]. A heavy weight w runs most of each leg
within about 1/w of an end, so the integrand is split at 10^-k and 1 - 10^-k for k up to
40 (tanh-sinh quadrature then stays at full precision).

    pip install mpmath && python3 make_conic_arclen.py
"""
import json
import os
import random

import mpmath as mp

mp.mp.dps = 40
random.seed(20261222)


def length(points, w1, t0, t1):
    P = [[mp.mpf(c) for c in p] for p in points]
    w = [mp.mpf(1), mp.mpf(w1), mp.mpf(1)]
    dim = len(P[0])

    def speed(t):
        B = [(1 - t) ** 2, 2 * t * (1 - t), t ** 2]
        dB = [-2 * (1 - t), 2 - 4 * t, 2 * t]
        W = sum(B[i] * w[i] for i in range(3))
        dW = sum(dB[i] * w[i] for i in range(3))
        s = 0
        for k in range(dim):
            A = sum(B[i] * w[i] * P[i][k] for i in range(3))
            dA = sum(dB[i] * w[i] * P[i][k] for i in range(3))
            s += ((dA * W - A * dW) / W ** 2) ** 2
        return mp.sqrt(s)

    t0, t1 = mp.mpf(t0), mp.mpf(t1)
    cuts = [mp.mpf(10) ** (-e) for e in range(1, 41)] + [1 - mp.mpf(10) ** (-e) for e in range(1, 41)]
    inner = [c for c in cuts if t0 < c < t1]
    cuts = sorted(set([t0, t1] + inner))
    return mp.quad(speed, cuts)


cases = []
shapes = [
    ("corner", [[0.0, 0.0], [100.0, 0.0], [100.0, 100.0]]),
    ("flat-triangle", [[-300.0, 20.0], [10.0, 400.0], [250.0, -35.0]]),
    ("space", [[0.0, 0.0, 0.0], [80.0, 10.0, -40.0], [30.0, 90.0, 60.0]]),
]
for name, pts in shapes:
    for w in ["1e-5", "0.25", "1", "3", "1e4", "1e6", "1e8", "1e12"]:
        cases.append({"name": f"{name} w={w}", "points": pts, "weight": float(w)})
for i in range(4):
    pts = [[random.uniform(0, 1000), random.uniform(0, 1000)] for _ in range(3)]
    w = 10 ** random.uniform(-3, 9)
    cases.append({"name": f"random {i}", "points": pts, "weight": w})

for c in cases:
    c["length"] = mp.nstr(length(c["points"], c["weight"], 0, 1), 30)
    c["t0"], c["t1"] = 0.2, 0.9
    c["sub_length"] = mp.nstr(length(c["points"], c["weight"], "0.2", "0.9"), 30)

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "conic_arclen.json")
with open(path, "w") as f:
    json.dump({"generator": f"mpmath {mp.__version__}, 40-digit working precision", "cases": cases}, f, indent=1)
print(f"{len(cases)} conics -> {path}")
