#!/usr/bin/env python3
"""Reference degree elevations from the `bezier` package (independent of the core).

Writes core/tests/data/elevation_reference.json, which core/tests/elevation.rs reads (so the Rust
test needs no Python): for each Bézier example of examples/, its control points raised by one
degree, then by one more, with `bezier.Curve.elevate`.

Run: pip install bezier; python3 scripts/elevation_reference.py
"""

import json
from pathlib import Path

import bezier
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ["fig4-bezier-1.csv", "fig5-bezier-10.csv", "shape-s.csv"]


def control_points(name):
    kind, ps = None, []
    for line in (ROOT / "examples" / name).read_text().splitlines():
        if line.startswith("# curve:"):
            kind = line.split(":", 1)[1].strip()
        cells = line.split(",")
        if cells[0] == "P":
            ps.append((float(cells[2]), float(cells[3])))
    return kind, ps


def main():
    cases = []
    for name in EXAMPLES:
        kind, ps = control_points(name)
        if not kind.startswith("bezier"):
            continue
        curve = bezier.Curve(np.asfortranarray(np.array(ps).T), degree=len(ps) - 1)
        once = curve.elevate()
        twice = once.elevate()
        cases.append(
            {
                "example": name,
                "once": once.nodes.T.tolist(),
                "twice": twice.nodes.T.tolist(),
            }
        )
    out = ROOT / "core/tests/data/elevation_reference.json"
    out.write_text(json.dumps({"cases": cases}, indent=1) + "\n")
    print(f"{out}: {len(cases)} examples")


if __name__ == "__main__":
    main()
