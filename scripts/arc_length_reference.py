#!/usr/bin/env python3
"""Reference arc lengths from the `bezier` package (independent of the core).

Writes core/tests/data/arc_length_reference.json, which core/tests/length.rs reads (so the Rust
test needs no Python). Every example of examples/ is turned into Bézier arcs here, by the
textbook conversions (not the core's): a Bézier curve is its own control points; a Hermite arc
from P0 to P1 with the vectors V0 = tip0 - P0 and V1 = tip1 - P1 is the cubic Bézier
P0, P0 + V0/3, P1 - V1/3, P1; a Coons arc of P0 ... P3 is the cubic Bézier
(P0 + 4P1 + P2)/6, (2P1 + P2)/3, (P1 + 2P2)/3, (P1 + 4P2 + P3)/6. `bezier.Curve.length` integrates
|B'(t)| with QUADPACK; a part up to t is `specialize(0, t).length`.

For each example: the total length, and the length from the start to (arc, t) at a few points.

Run: pip install bezier; python3 scripts/arc_length_reference.py
"""

import json
from pathlib import Path

import bezier
import numpy as np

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


def main():
    cases = []
    for name in EXAMPLES:
        kind, ps, vs = read(name)
        lengths = [curve(a).length for a in arcs(kind, ps, vs)]
        partial = []
        for arc in sorted({0, len(lengths) // 2, len(lengths) - 1}):
            for t in TS:
                part = curve(arcs(kind, ps, vs)[arc]).specialize(0.0, t).length if t > 0 else 0.0
                partial.append([arc, t, sum(lengths[:arc]) + part])
        cases.append({"example": name, "total": sum(lengths), "to": partial})
    out = ROOT / "core/tests/data/arc_length_reference.json"
    lines = ",\n".join("  " + json.dumps(c) for c in cases)
    out.write_text('{"cases": [\n' + lines + "\n]}\n")
    print(f"{out}: {len(cases)} examples")


if __name__ == "__main__":
    main()
