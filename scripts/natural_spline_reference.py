#!/usr/bin/env python3
"""Reference values of natural cubic splines, from SciPy (independent of the core).

Writes core/tests/data/natural_spline_reference.json, which core/tests/natural.rs reads (so the
Rust test needs no Python). The spline through P0 ... Pn takes the knots 0, 1, ..., n (uniform:
arc j is the piece from t = j to t = j + 1, in its own parameter u = t - j) and natural ends
(second derivative zero at t = 0 and t = n): SciPy's CubicSpline with bc_type="natural", which
solves its own system for the second derivatives, not the tangents the core solves for.

Each sample gives the arc j (from Pj to P(j+1)), u in [0, 1], the point, the derivative and the
signed curvature (x'y'' - y'x'') / |C'|^3 from SciPy's first and second derivatives.

Run: pip install scipy; python3 scripts/natural_spline_reference.py
"""

import json
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

US = [0.0, 0.0625, 0.1, 0.25, 1 / 3, 0.5, 0.5000001, 0.7, 0.9, 0.96875, 1.0]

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
    "three": [(100, 100), (500, 600), (900, 100)],
    "repeated": [(100, 100), (300, 400), (300, 400), (700, 100)],
    "long": [(40 + 31 * i, 350 + 250 * np.sin(i * 0.7) * (1 if i % 3 else -0.5)) for i in range(30)],
}


def case(name, points):
    p = np.array(points, dtype=float)
    t = np.arange(len(p), dtype=float)
    spline = CubicSpline(t, p, bc_type="natural", axis=0)
    derivative = spline.derivative()
    second = spline.derivative(2)
    samples = []
    for j in range(len(p) - 1):
        for u in US:
            s = j + 1.0 if u == 1.0 else j + u
            q = spline(s)
            dq = derivative(s)
            ddq = second(s)
            kappa = (dq[0] * ddq[1] - dq[1] * ddq[0]) / np.hypot(dq[0], dq[1]) ** 3
            samples.append(
                [j, u, float(q[0]), float(q[1]), float(dq[0]), float(dq[1]), float(kappa)]
            )
    return {"name": name, "points": p.tolist(), "samples": samples}


def main():
    cases = [case(name, points) for name, points in POINTS.items()]
    out = Path(__file__).resolve().parent.parent / "core/tests/data/natural_spline_reference.json"
    lines = ['{"cases": [']
    for i, c in enumerate(cases):
        head = json.dumps({k: c[k] for k in ("name", "points")})[:-1]
        rows = ",\n".join("   " + json.dumps(s) for s in c["samples"])
        tail = "," if i + 1 < len(cases) else ""
        lines.append(f'  {head}, "samples": [\n{rows}\n  ]}}{tail}')
    lines.append("]}")
    out.write_text("\n".join(lines) + "\n")
    print(f"{out}: {len(cases)} cases")


if __name__ == "__main__":
    main()
