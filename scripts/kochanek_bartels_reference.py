#!/usr/bin/env python3
"""Reference values of Kochanek-Bartels (TCB) arcs, computed independently of the core.

Writes core/tests/data/kochanek_bartels_reference.json, which core/tests/kochanek_bartels.rs
reads (so the Rust test needs no Python). The curve runs through every point P0 ... Pn; at the
ends the missing neighbour is the phantom point mirrored through the end, P(-1) = 2 P0 - P1 and
P(n+1) = 2 Pn - P(n-1), as for Catmull-Rom (docs/kochanek-bartels.md).

The tangents come from the formulas of Kochanek and Bartels (SIGGRAPH 1984, eqs. 9 and 10) with
numpy, on the list extended by the two phantom points:

  out_i = (1-T)(1+B)(1+C)/2 (P_i - P_(i-1)) + (1-T)(1-B)(1-C)/2 (P_(i+1) - P_i)
  in_i  = (1-T)(1+B)(1-C)/2 (P_i - P_(i-1)) + (1-T)(1-B)(1+C)/2 (P_(i+1) - P_i)

and arc j (from Pj to P(j+1), its own u in [0, 1]) is the cubic Hermite interpolant with the
tangent out_j at u = 0 and in_(j+1) at u = 1, evaluated by SciPy's CubicHermiteSpline on the
knots 0, 1 (a separate spline per arc, since the two tangents at a join differ for C != 0).
Each sample gives the arc, u, the point and the derivative with respect to u.

Run: pip install numpy scipy; python3 scripts/kochanek_bartels_reference.py
"""

import json
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicHermiteSpline

# The u at which every arc is sampled: ends, dyadic and non-dyadic values.
US = [0.0, 0.0625, 0.1, 0.25, 1 / 3, 0.5, 0.5000001, 0.7, 0.9, 0.96875, 1.0]

# Control points: the example of examples/kochanek-bartels.csv, an uneven zigzag, a curve far
# from the origin, and the shortest curve, two points (one arc).
POINTS = {
    "example": [(100, 420), (240, 180), (400, 420), (560, 180), (720, 420), (860, 220)],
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
    # (points, T, B, C)
    ("example", 0.0, 0.0, 0.0),
    ("example", 0.5, 0.0, 0.0),
    ("example", 0.0, 0.5, 0.0),
    ("example", 0.0, 0.0, -0.5),
    ("example", -0.25, -0.75, 0.6),
    ("zigzag", 0.3, 0.2, -1.0),
    ("zigzag", 1.0, 0.4, 0.4),
    ("zigzag", -1.0, 1.0, 1.0),
    ("zigzag", 0.0, -1.0, -1.0),
    ("far", 0.25, -0.3, 0.7),
    ("two", 0.0, 0.0, 0.0),
    ("two", 0.2, 0.5, -0.8),
]


def with_phantoms(points):
    """P(-1), P0 ... Pn, P(n+1): the list with the phantom points mirrored through its ends."""
    p = np.array(points, dtype=float)
    return np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]])


def tangents(e, tension, bias, continuity):
    """The outgoing and incoming tangents at P0 ... Pn of the extended list `e`."""
    before = e[1:-1] - e[:-2]  # P_i - P_(i-1)
    after = e[2:] - e[1:-1]  # P_(i+1) - P_i
    s = (1 - tension) / 2
    out = s * (1 + bias) * (1 + continuity) * before + s * (1 - bias) * (1 - continuity) * after
    inc = s * (1 + bias) * (1 - continuity) * before + s * (1 - bias) * (1 + continuity) * after
    return out, inc


def case(points, tension, bias, continuity):
    e = with_phantoms(points)
    out, inc = tangents(e, tension, bias, continuity)
    p = e[1:-1]
    samples = []
    for j in range(len(points) - 1):
        spline = CubicHermiteSpline([0.0, 1.0], p[j : j + 2], np.array([out[j], inc[j + 1]]), axis=0)
        derivative = spline.derivative()
        for u in US:
            q = spline(u)
            dq = derivative(u)
            samples.append([j, u, float(q[0]), float(q[1]), float(dq[0]), float(dq[1])])
    return samples


def main():
    cases = []
    for name, tension, bias, continuity in CASES:
        points = POINTS[name]
        cases.append(
            {
                "name": f"{name}, T {tension}, B {bias}, C {continuity}",
                "tension": tension,
                "bias": bias,
                "continuity": continuity,
                "points": [[float(x), float(y)] for x, y in points],
                "samples": case(points, tension, bias, continuity),
            }
        )
    out = Path(__file__).resolve().parent.parent / "core/tests/data/kochanek_bartels_reference.json"
    # One case per block and one sample per line, so that a change reads as a short diff.
    blocks = []
    for c in cases:
        head = {k: v for k, v in c.items() if k != "samples"}
        rows = ",\n".join("   " + json.dumps(s) for s in c["samples"])
        blocks.append("  " + json.dumps(head)[:-1] + ', "samples": [\n' + rows + "\n  ]}")
    text = '{"cases": [\n' + ",\n".join(blocks) + "\n]}\n"
    assert json.loads(text) == {"cases": cases}
    out.write_text(text, encoding="utf-8")
    print(f"wrote {out}: {len(cases)} cases")


if __name__ == "__main__":
    main()
