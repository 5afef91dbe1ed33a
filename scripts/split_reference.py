#!/usr/bin/env python3
"""Reference de Casteljau splits from the `bezier` package (independent of the core).

Writes core/tests/data/split_reference.json, which core/tests/split.rs reads (so the Rust test
needs no Python): for each Bézier example of examples/ and a few t, the control points of the
piece from the start to t and of the piece from t to the end, with `bezier.Curve.specialize`.

Run: pip install bezier; python3 scripts/split_reference.py
"""

import json
from pathlib import Path

import bezier
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ["fig4-bezier-1.csv", "fig5-bezier-10.csv", "shape-s.csv", "measure-speed-uneven.csv"]
TS = [0.25, 0.5, 0.7]


def control_points(name):
    ps = []
    for line in (ROOT / "examples" / name).read_text().splitlines():
        cells = line.split(",")
        if cells[0] == "P":
            ps.append((float(cells[2]), float(cells[3])))
    return ps


def main():
    cases = []
    for name in EXAMPLES:
        ps = control_points(name)
        curve = bezier.Curve(np.asfortranarray(np.array(ps).T), degree=len(ps) - 1)
        for t in TS:
            first = curve.specialize(0.0, t).nodes.T.tolist()
            second = curve.specialize(t, 1.0).nodes.T.tolist()
            cases.append({"example": name, "t": t, "first": first, "second": second})
    out = ROOT / "core" / "tests" / "data" / "split_reference.json"
    out.write_text(json.dumps({"source": "bezier.Curve.specialize", "cases": cases}, indent=1) + "\n")
    print(len(cases), "cases")


if __name__ == "__main__":
    main()
