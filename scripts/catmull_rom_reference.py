#!/usr/bin/env python3
"""Reference values of Catmull-Rom and cardinal arcs, from implementations independent of the core.

Writes core/tests/data/catmull_rom_reference.json, which core/tests/catmull_rom.rs reads (so the
Rust test needs no Python). The curve runs through every point P0 ... Pn; at the ends the missing
neighbour is the phantom point mirrored through the end, P(-1) = 2 P0 - P1 and
P(n+1) = 2 Pn - P(n-1). Two references, both on the list extended by the two phantom points:

- SciPy's CubicHermiteSpline through P0 ... Pn at the knots t_i (t_(i+1) = t_i + |P_(i+1) -
  P_i|^alpha; uniform: 0, 1, 2, ...) with the cardinal tangents (1 - tau) times the derivative of
  the Catmull-Rom curve at each knot, (P_i - P_(i-1))/d_(i-1) - (P_(i+1) - P_(i-1))/(d_(i-1) + d_i)
  + (P_(i+1) - P_i)/d_i (for alpha = 0: (P_(i+1) - P_(i-1))/2).
- For tau = 0, the Barry-Goldman pyramid of linear interpolations over the knots of
  P(j-1) ... P(j+2), evaluated in mpmath at 50 significant digits (the phantom points computed
  in mpmath too), its derivative by mpmath's numerical differentiation at that precision.

Each sample gives the arc j (from Pj to P(j+1)), its own parameter u in [0, 1], the point and the
derivative with respect to u (d/du = (t_(j+1) - t_j) d/dt).

Run: pip install scipy mpmath; python3 scripts/catmull_rom_reference.py
"""

import json
from pathlib import Path

import mpmath
import numpy as np
from scipy.interpolate import CubicHermiteSpline

mpmath.mp.dps = 50

# The u at which every arc is sampled: ends, dyadic and non-dyadic values.
US = [0.0, 0.0625, 0.1, 0.25, 1 / 3, 0.5, 0.5000001, 0.7, 0.9, 0.96875, 1.0]

# Control points: the example of examples/catmull-rom-*.csv, an uneven zigzag, a curve far from
# the origin with large and small gaps, and the shortest curve, two points (one arc).
POINTS = {
    "example": [(80, 200), (180, 150), (400, 520), (425, 505), (700, 160), (730, 175), (920, 560)],
    "zigzag": [(0, 0), (1.5, 2.25), (2, -1), (7.125, 0.5), (7.5, 3), (3, 4), (-2, 1.75)],
    "far": [
        (1e6 + 0.5, -2e6),
        (1e6 + 300, -2e6 + 10),
        (1e6 + 310, -2e6 + 250.25),
        (1e6 - 40, -2e6 + 260),
        (1e6 - 45.5, -2e6 + 255),
    ],
    "two": [(10, 20), (250, -70.5)],
}

CASES = [
    # (points, alpha, tension, reference)
    ("example", 0.0, 0.0, "scipy"),
    ("example", 0.0, 0.5, "scipy"),
    ("zigzag", 0.0, -0.75, "scipy"),
    ("zigzag", 0.0, 1.0, "scipy"),
    ("far", 0.0, 0.25, "scipy"),
    ("example", 0.5, 0.0, "pyramid"),
    ("example", 1.0, 0.0, "pyramid"),
    ("zigzag", 0.5, 0.0, "pyramid"),
    ("zigzag", 1.0, 0.0, "pyramid"),
    ("zigzag", 0.3, 0.0, "pyramid"),
    ("far", 0.5, 0.0, "pyramid"),
    ("example", 0.5, 0.4, "scipy"),
    ("zigzag", 1.0, -0.5, "scipy"),
    ("far", 0.5, 0.9, "scipy"),
    ("two", 0.0, 0.0, "scipy"),
    ("two", 0.5, 0.0, "pyramid"),
    ("two", 1.0, 0.3, "scipy"),
]


def with_phantoms(points):
    """P(-1), P0 ... Pn, P(n+1): the list with the phantom points mirrored through its ends."""
    (x0, y0), (x1, y1) = points[0], points[1]
    (xn, yn), (xm, ym) = points[-1], points[-2]
    return [(2 * x0 - x1, 2 * y0 - y1)] + list(points) + [(2 * xn - xm, 2 * yn - ym)]


def knots(points, alpha, dist):
    """The knots t_0 ... t_n and intervals d_i of `points`, in the number type of `dist`."""
    ts = [dist(points[0], points[0]) * 0]
    ds = []
    for a, b in zip(points, points[1:]):
        d = dist(a, b) ** alpha if alpha else dist(a, b) * 0 + 1
        ds.append(d)
        ts.append(ts[-1] + d)
    return ts, ds


def float_dist(a, b):
    return float(np.hypot(b[0] - a[0], b[1] - a[1]))


def mp_dist(a, b):
    return mpmath.sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2)


def scipy_case(points, alpha, tension):
    # Extended: e[i + 1] is P_i, e[0] and e[-1] the phantom points.
    e = np.array(with_phantoms(points), dtype=float)
    ts, ds = knots([tuple(q) for q in e], alpha, float_dist)
    slopes = []
    for i in range(1, len(e) - 1):
        d0, d1 = ds[i - 1], ds[i]
        m = (e[i] - e[i - 1]) / d0 - (e[i + 1] - e[i - 1]) / (d0 + d1) + (e[i + 1] - e[i]) / d1
        slopes.append((1.0 - tension) * m)
    x = np.array(ts[1:-1])
    spline = CubicHermiteSpline(x, e[1:-1], np.array(slopes), axis=0)
    derivative = spline.derivative()
    samples = []
    for j in range(len(points) - 1):
        start, width = x[j], ds[j + 1]
        for u in US:
            t = x[j + 1] if u == 1.0 else start + u * width
            q = spline(t)
            dq = derivative(t) * width
            samples.append([j, u, float(q[0]), float(q[1]), float(dq[0]), float(dq[1])])
    return samples


def pyramid(ctrl, tk, t):
    """The Barry-Goldman pyramid of the four points `ctrl` over the knots `tk` at `t`."""
    p0, p1, p2, p3 = ctrl
    t0, t1, t2, t3 = tk

    def lerp(a, b, ta, tb):
        return [(tb - t) / (tb - ta) * a[k] + (t - ta) / (tb - ta) * b[k] for k in range(2)]

    a1 = lerp(p0, p1, t0, t1)
    a2 = lerp(p1, p2, t1, t2)
    a3 = lerp(p2, p3, t2, t3)
    b1 = lerp(a1, a2, t0, t2)
    b2 = lerp(a2, a3, t1, t3)
    return lerp(b1, b2, t1, t2)


def pyramid_case(points, alpha):
    mp_points = with_phantoms([(mpmath.mpf(x), mpmath.mpf(y)) for x, y in points])
    samples = []
    for j in range(len(points) - 1):
        ctrl = mp_points[j : j + 4]
        tk, ds = knots(ctrl, alpha, mp_dist)
        width = ds[1]
        for u in US:
            t = tk[1] + mpmath.mpf(u) * width
            q = pyramid(ctrl, tk, t)
            dq = [mpmath.diff(lambda s, k=k: pyramid(ctrl, tk, s)[k], t) * width for k in range(2)]
            samples.append([j, u, float(q[0]), float(q[1]), float(dq[0]), float(dq[1])])
    return samples


def main():
    cases = []
    for name, alpha, tension, reference in CASES:
        points = POINTS[name]
        if reference == "scipy":
            samples = scipy_case(points, alpha, tension)
        else:
            assert tension == 0.0, "the pyramid is the Catmull-Rom curve, tension 0"
            samples = pyramid_case(points, alpha)
        cases.append(
            {
                "name": f"{name}, alpha {alpha}, tension {tension} ({reference})",
                "alpha": alpha,
                "tension": tension,
                "points": [[float(x), float(y)] for x, y in points],
                "samples": samples,
            }
        )
    out = Path(__file__).resolve().parent.parent / "core/tests/data/catmull_rom_reference.json"
    # One case per block and one sample per line, so that a change reads as a short diff.
    blocks = []
    for case in cases:
        head = {k: v for k, v in case.items() if k != "samples"}
        rows = ",\n".join("   " + json.dumps(s) for s in case["samples"])
        blocks.append("  " + json.dumps(head)[:-1] + ', "samples": [\n' + rows + "\n  ]}")
    text = '{"cases": [\n' + ",\n".join(blocks) + "\n]}\n"
    assert json.loads(text) == {"cases": cases}
    out.write_text(text, encoding="utf-8")
    print(f"wrote {out}: {len(cases)} cases")


if __name__ == "__main__":
    main()
