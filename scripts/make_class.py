#!/usr/bin/env python3
"""Writes a class of 200 submissions for timing `curvelab check` (docs/performance.md).

    python3 scripts/make_class.py DIR

DIR/key.csv is a cubic Bézier with its samples at Δt = 0.01; DIR/sub-NNN.csv are 60 right
answers (some reversed, some with Δt 0.05), 50 nearly right (moved by up to 6 units), 50 wrong
(moved 350 units up, or Coons curves of the moved points) and 40 broken files.
"""
import math
import os
import sys

KEY = [(100, 100), (300, 420), (650, 380), (900, 150)]


def bezier(points, t):
    pts = [tuple(map(float, p)) for p in points]
    while len(pts) > 1:
        pts = [((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1]) for a, b in zip(pts, pts[1:])]
    return pts[0]


def project(curve, points, dt):
    rows = ["# curvelab 1", f"# curve: {curve}", "kind,index,x,y,arc,t"]
    rows += [f"P,{i},{x:g},{y:g},," for i, (x, y) in enumerate(points)]
    if curve == "bezier-3":
        n = round(1 / dt)
        for k in range(n + 1):
            t = k / n
            x, y = bezier(points, t)
            rows.append(f"C,{k},{x!r},{y!r},0,{t!r}")
    return "\n".join(rows) + "\n"


BROKEN = [
    "",
    "# curve: bezier-3\nkind,index,x,y,arc,t\nP,0,NaN,1,,\n",
    "# curve: bezier-3\nP,0,1,2\nP,1,3,4\n",
    "# curve: spline\nP,0,1,2\n",
    "x,y\n5,5\n",
]


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {"key.csv": project("bezier-3", KEY, 0.01)}
    n = 0
    for i in range(60):
        pts = KEY[::-1] if i % 2 else KEY
        files[f"sub-{n:03}.csv"] = project("bezier-3", pts, 0.05 if i % 3 == 0 else 0.01)
        n += 1
    for i in range(50):
        a = i * 0.7
        pts = [(x + 6 * math.cos(a), y + 6 * math.sin(a)) for x, y in KEY]
        files[f"sub-{n:03}.csv"] = project("bezier-3", pts, 0.01)
        n += 1
    for i in range(50):
        pts = [(x + i % 7, y + 350 + i) for x, y in KEY]
        files[f"sub-{n:03}.csv"] = project("bezier-3" if i % 2 == 0 else "coons-4", pts, 0.01)
        n += 1
    for i in range(40):
        files[f"sub-{n:03}.csv"] = BROKEN[i % len(BROKEN)]
        n += 1
    for name, text in files.items():
        with open(os.path.join(out, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)


if __name__ == "__main__":
    main()
