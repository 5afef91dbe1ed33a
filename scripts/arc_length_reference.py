#!/usr/bin/env python3
"""Reference arc lengths and curvatures, independent of the core.

Writes core/tests/data/arc_length_reference.json, which core/tests/length.rs reads (so the Rust
test needs no Python). Every example of examples/ is turned into Bézier arcs here, by the
textbook conversions (not the core's): a Bézier curve is its own control points; a Hermite arc
from P0 to P1 with the vectors V0 = tip0 - P0 and V1 = tip1 - P1 is the cubic Bézier
P0, P0 + V0/3, P1 - V1/3, P1; a Coons arc of P0 ... P3 is the cubic Bézier
(P0 + 4P1 + P2)/6, (2P1 + P2)/3, (P1 + 2P2)/3, (P1 + 4P2 + P3)/6.

Lengths: |B'(t)| integrated by mpmath's tanh-sinh quadrature at 50 significant digits (each
arc split where its speed has a kink, a zero of B'), cross-checked against the `bezier`
package's QUADPACK length (`specialize(0, t).length`) to its 1e-7. Curvatures: the `bezier`
package's signed `get_curvature` (B' x B'' / |B'|^3) at the same points, or null where the
curve stops (B' = 0).

For each example: the total length, and at a few (arc, t) the length from the start and the
signed curvature.

Run: pip install bezier mpmath; python3 scripts/arc_length_reference.py
"""

import json
from pathlib import Path

import bezier
import mpmath as mp
import numpy as np
from bezier.hazmat.curve_helpers import evaluate_hodograph, get_curvature

mp.mp.dps = 50

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = [
    "fig2-hermite-1.csv",
    "fig3-hermite-10.csv",
    "fig4-bezier-1.csv",
    "fig5-bezier-10.csv",
    "fig6-coons-4.csv",
    "fig7-coons-20.csv",
    "shape-heart.csv",
    "shape-loop.csv",
    "shape-s.csv",
    "shape-wave.csv",
]
TS = [0.0, 0.3, 0.5, 0.85, 1.0]


def read(name):
    kind, ps, vs = None, [], []
    for line in (ROOT / "examples" / name).read_text().splitlines():
        if line.startswith("# curve:"):
            kind = line.split(":", 1)[1].strip()
        cells = line.split(",")
        if cells[0] in ("P", "V"):
            (ps if cells[0] == "P" else vs).append((float(cells[2]), float(cells[3])))
    return kind, np.array(ps), np.array(vs)


def arcs(kind, ps, vs):
    if kind.startswith("bezier"):
        return [ps]
    if kind.startswith("hermite"):
        v = vs - ps
        return [
            np.array([ps[j], ps[j] + v[j] / 3, ps[j + 1] - v[j + 1] / 3, ps[j + 1]])
            for j in range(len(ps) - 1)
        ]
    if kind.startswith("coons"):
        out = []
        for j in range(len(ps) - 3):
            p0, p1, p2, p3 = ps[j : j + 4]
            out.append(
                np.array([(p0 + 4 * p1 + p2) / 6, (2 * p1 + p2) / 3, (p1 + 2 * p2) / 3, (p1 + 4 * p2 + p3) / 6])
            )
        return out
    raise ValueError(kind)


def curve(points):
    return bezier.Curve(np.asfortranarray(points.T), degree=len(points) - 1)


def length(points, t):
    """The length of the Bezier arc `points` from 0 to t, at 50 digits."""
    if t == 0:
        return mp.mpf(0)
    n = len(points) - 1
    d = [[mp.mpf(float(c)) * n for c in q - p] for p, q in zip(points[:-1], points[1:])]

    def velocity(u):
        w = [mp.binomial(n - 1, i) * (1 - u) ** (n - 1 - i) * u**i for i in range(n)]
        return sum(wi * di[0] for wi, di in zip(w, d)), sum(wi * di[1] for wi, di in zip(w, d))

    def speed(u):
        x, y = velocity(u)
        return mp.sqrt(x * x + y * y)

    # Split where the speed may have a kink (a stop): the grid's slowest points.
    grid = [mp.mpf(t) * k / 64 for k in range(65)]
    cuts = [grid[k] for k in range(1, 64) if speed(grid[k]) < 1e-9 * (1 + speed(grid[k - 1]))]
    return mp.quad(speed, [mp.mpf(0), *cuts, mp.mpf(t)])


def curvature(points, t):
    nodes = np.asfortranarray(points.T)
    tangent = evaluate_hodograph(t, nodes)
    if np.hypot(*tangent[:, 0]) == 0:
        return None
    return float(get_curvature(nodes, tangent, t))


def main():
    cases = []
    for name in EXAMPLES:
        kind, ps, vs = read(name)
        pieces = arcs(kind, ps, vs)
        lengths = [length(a, 1.0) for a in pieces]
        for a, s in zip(pieces, lengths):
            assert abs(curve(a).length - s) <= 1e-7 * s, f"{name}: QUADPACK {curve(a).length}, {s}"
        partial = []
        for arc in sorted({0, len(lengths) // 2, len(lengths) - 1}):
            for t in TS:
                s = sum(lengths[:arc]) + length(pieces[arc], t)
                partial.append([arc, t, float(s), curvature(pieces[arc], t)])
        cases.append({"example": name, "total": float(sum(lengths)), "to": partial})
    out = ROOT / "core/tests/data/arc_length_reference.json"
    lines = ",\n".join("  " + json.dumps(c) for c in cases)
    out.write_text('{"cases": [\n' + lines + "\n]}\n")
    print(f"{out}: {len(cases)} examples")


if __name__ == "__main__":
    main()
