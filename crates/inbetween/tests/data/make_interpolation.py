#!/usr/bin/env python3
"""Reference values for inbetween's keyframe interpolation, computed by SciPy.

Writes interpolation.json beside this script: for random keyframe sets (1-D and 2-D
values, uneven times, some with flat runs), the values and first two derivatives of
SciPy's CubicSpline (natural, clamped, not-a-knot, periodic), PchipInterpolator and
Akima1DInterpolator (akima, makima) at parameters inside, at and outside the keys.

    pip install scipy numpy && python3 make_interpolation.py
"""
import json
import os

import numpy as np
import scipy
from scipy.interpolate import Akima1DInterpolator, CubicSpline, PchipInterpolator

rng = np.random.default_rng(20261214)
cases = []


def sample_points(x):
    span = x[-1] - x[0]
    inside = rng.uniform(x[0], x[-1], 12)
    outside = np.concatenate([rng.uniform(x[0] - 0.5 * span, x[0], 3), rng.uniform(x[-1], x[-1] + 0.5 * span, 3)])
    return np.sort(np.concatenate([inside, x, outside]))


def record(method, params, x, y, interp, extra=None):
    t = sample_points(x)
    vals = np.stack([interp(t, nu) for nu in range(3)], axis=1)  # (m, 3, [dim])
    case = {"method": method, "params": params, "x": x.tolist(), "y": y.tolist(), "t": t.tolist(), "values": vals.tolist()}
    if extra:
        case.update(extra)
    cases.append(case)


for n in [2, 3, 4, 5, 8, 20]:
    for dim in [1, 2]:
        for flat in [False, True]:
            x = np.cumsum(rng.uniform(0.2, 2.0, n)) - 1.0
            shape = (n,) if dim == 1 else (n, dim)
            y = rng.uniform(-3, 3, shape)
            if flat and n >= 5:
                y[1:4] = y[1]  # a flat run: PCHIP must stay flat there, splines overshoot
            for bc in ["natural", "not-a-knot"]:
                record("cubic", bc, x, y, CubicSpline(x, y, bc_type=bc))
            a = rng.uniform(-2, 2, y.shape[1:])
            b = rng.uniform(-2, 2, y.shape[1:])
            record("cubic", "clamped", x, y, CubicSpline(x, y, bc_type=((1, a), (1, b))),
                   {"start_slope": np.atleast_1d(a).tolist(), "end_slope": np.atleast_1d(b).tolist()})
            if n >= 3:
                yp = y.copy()
                yp[-1] = yp[0]
                record("cubic", "periodic", x, yp, CubicSpline(x, yp, bc_type="periodic"))
            record("pchip", "", x, y, PchipInterpolator(x, y, extrapolate=True))
            for m in ["akima", "makima"]:
                record("akima", m, x, y, Akima1DInterpolator(x, y, method=m, extrapolate=True))

out = {"generator": f"scipy {scipy.__version__}, numpy {np.__version__}", "cases": cases}
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "interpolation.json")
with open(path, "w") as f:
    json.dump(out, f)
print(f"{len(cases)} cases -> {path}")
