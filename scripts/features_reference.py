#!/usr/bin/env python3
"""Reference extremes, inflections and tight boxes from exact polynomial roots (independent of the core).

Writes core/tests/data/features_reference.json, which core/tests/features.rs reads (so the Rust test
needs no Python). For each Bézier and Coons example of examples/, each arc is written in the power
basis with exact rational coefficients (Bézier from the Bernstein form, Coons from the uniform cubic
B-spline matrix), and SymPy finds the real roots in (0, 1) of x′(t), y′(t) and x′y″ − y′x″ exactly
(isolated, then refined to 30 digits). The tight box is the box around the arc ends and the
extremes.

Run: pip install sympy; python3 scripts/features_reference.py
"""

import json
from pathlib import Path

import sympy

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = [
    "fig4-bezier-1.csv",
    "fig5-bezier-10.csv",
    "shape-s.csv",
    "task3-fig11-bezier-points.csv",
    "fig6-coons-4.csv",
    "fig7-coons-20.csv",
    "task4-fig12-coons-points.csv",
]
t = sympy.symbols("t")


def control_points(name):
    kind, ps = None, []
    for line in (ROOT / "examples" / name).read_text().splitlines():
        if line.startswith("# curve:"):
            kind = line.split(":", 1)[1].strip()
        cells = line.split(",")
        if cells[0] == "P":
            ps.append((sympy.Rational(cells[2]), sympy.Rational(cells[3])))
    return kind, ps


def bezier_arcs(ps):
    n = len(ps) - 1
    x = sum(sympy.binomial(n, i) * (1 - t) ** (n - i) * t**i * p[0] for i, p in enumerate(ps))
    y = sum(sympy.binomial(n, i) * (1 - t) ** (n - i) * t**i * p[1] for i, p in enumerate(ps))
    return [(sympy.expand(x), sympy.expand(y))]


def coons_arcs(ps):
    # Q_j(t) = [(1−t)³, 3t³ − 6t² + 4, −3t³ + 3t² + 3t + 1, t³]/6 · (P_j, …, P_(j+3)).
    b = [(1 - t) ** 3, 3 * t**3 - 6 * t**2 + 4, -3 * t**3 + 3 * t**2 + 3 * t + 1, t**3]
    arcs = []
    for j in range(len(ps) - 3):
        x = sum(bi * ps[j + i][0] for i, bi in enumerate(b)) / 6
        y = sum(bi * ps[j + i][1] for i, bi in enumerate(b)) / 6
        arcs.append((sympy.expand(x), sympy.expand(y)))
    return arcs


def roots_inside(expr):
    """The roots in (0, 1) where `expr` changes sign: those of odd multiplicity (a root of even
    multiplicity, such as the (2t − 1)⁸ of a zigzag's y′, is a touch, not an extreme)."""
    poly = sympy.Poly(expr, t)
    if poly.is_zero:
        return []
    counts = {}
    for r in poly.real_roots():
        counts[r] = counts.get(r, 0) + 1
    out = []
    for r, k in counts.items():
        v = sympy.N(r, 30)
        if k % 2 == 1 and 0 < v < 1:
            out.append(v)
    return sorted(out)


def main():
    cases = []
    for name in EXAMPLES:
        kind, ps = control_points(name)
        arcs = bezier_arcs(ps) if kind.startswith("bezier") else coons_arcs(ps)
        extremes, inflections = [], []
        lo = [sympy.oo, sympy.oo]
        hi = [-sympy.oo, -sympy.oo]

        def grow(x, y):
            lo[0], lo[1] = min(lo[0], x), min(lo[1], y)
            hi[0], hi[1] = max(hi[0], x), max(hi[1], y)

        for j, (x, y) in enumerate(arcs):
            dx, dy = sympy.diff(x, t), sympy.diff(y, t)
            for end in (0, 1):
                grow(x.subs(t, end), y.subs(t, end))
            for axis, d in (("x", dx), ("y", dy)):
                for r in roots_inside(d):
                    extremes.append({"arc": j, "t": float(r), "axis": axis})
                    grow(sympy.N(x.subs(t, r), 30), sympy.N(y.subs(t, r), 30))
            cross = sympy.expand(dx * sympy.diff(dy, t) - dy * sympy.diff(dx, t))
            for r in roots_inside(cross):
                inflections.append({"arc": j, "t": float(r)})
        extremes.sort(key=lambda e: (e["arc"], e["t"]))
        cases.append(
            {
                "example": name,
                "extremes": extremes,
                "inflections": inflections,
                "bounds": [[float(lo[0]), float(lo[1])], [float(hi[0]), float(hi[1])]],
            }
        )
        print(name, len(extremes), "extremes", len(inflections), "inflections")
    out = ROOT / "core" / "tests" / "data" / "features_reference.json"
    out.write_text(json.dumps({"source": "sympy exact real roots", "cases": cases}, indent=1) + "\n")


if __name__ == "__main__":
    main()
