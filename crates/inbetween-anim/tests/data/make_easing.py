"""Reference values for CSS cubic-bezier easing: the progress y at time x, from a
40-digit solve of x(u) = x by bisection (mpmath), rounded to f64.

    python3 crates/inbetween-anim/tests/data/make_easing.py > crates/inbetween-anim/tests/data/easing.json
"""
import json
import mpmath

mpmath.mp.dps = 40

CURVES = {
    "ease": (0.25, 0.1, 0.25, 1.0),
    "ease-in": (0.42, 0.0, 1.0, 1.0),
    "ease-out": (0.0, 0.0, 0.58, 1.0),
    "ease-in-out": (0.42, 0.0, 0.58, 1.0),
    "overshoot": (0.34, 1.56, 0.64, 1.0),
    "anticipate": (0.36, -0.6, 0.5, 1.0),
    "wild": (0.1, -2.0, 0.9, 3.0),
    "near-step": (1.0, 0.0, 0.0, 1.0),
    "steep-start": (0.0, 1.0, 0.0, 1.0),
    "flat-middle": (0.0, 0.9, 1.0, 0.1),
    "linear-ish": (0.3, 0.3, 0.7, 0.7),
}


def bez(p1, p2, u):
    v = 1 - u
    return 3 * u * v * v * p1 + 3 * u * u * v * p2 + u ** 3


def solve(x1, x2, x):
    lo, hi = mpmath.mpf(0), mpmath.mpf(1)
    for _ in range(200):
        mid = (lo + hi) / 2
        if bez(x1, x2, mid) < x:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


xs = [i / 100 for i in range(101)] + [1e-6, 1e-3, 0.999, 1 - 1e-6, 0.4999, 0.5001]
out = []
for name, (x1, y1, x2, y2) in CURVES.items():
    m = [mpmath.mpf(v) for v in (x1, y1, x2, y2)]
    pts = []
    for x in xs:
        u = solve(m[0], m[2], mpmath.mpf(x))
        pts.append([x, float(bez(m[1], m[3], u))])
    out.append({"name": name, "params": [x1, y1, x2, y2], "samples": pts})
print(json.dumps(out, indent=1))
