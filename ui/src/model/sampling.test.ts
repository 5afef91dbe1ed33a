import { describe, expect, it } from "vitest";
import { spliceArcs } from "./sampling";

/** A flat buffer of `counts[arc]` samples per arc, with x = 100·arc + k. */
function buffer(counts: number[], shift = 0): Float64Array {
  const out: number[] = [];
  counts.forEach((n, arc) => {
    for (let k = 0; k < n; k++) out.push(arc, k / Math.max(n - 1, 1), 100 * arc + k + shift, 0);
  });
  return new Float64Array(out);
}

describe("spliceArcs", () => {
  it("puts the new samples of the middle arcs in place of the old ones", () => {
    const old = buffer([3, 3, 3, 3]);
    const part = buffer([0, 3, 3], 0.5).subarray(0);
    const got = spliceArcs(old, part);
    expect(Array.from(got.filter((_, i) => i % 4 === 2))).toEqual([
      0, 1, 2, 100.5, 101.5, 102.5, 200.5, 201.5, 202.5, 300, 301, 302,
    ]);
  });

  it("handles the first and the last arc, and arcs whose sample count changed", () => {
    const old = buffer([2, 2, 2]);
    const first = spliceArcs(old, buffer([4], 0.5));
    expect(first.length / 4, "4 + 2 + 2 samples").toBe(8);
    expect(first[2], "arc 0 replaced").toBe(0.5);
    const last = spliceArcs(old, new Float64Array([2, 0, 7, 7]));
    expect(Array.from(last.filter((_, i) => i % 4 === 2))).toEqual([0, 1, 100, 101, 7]);
  });

  it("leaves the buffer as it is for an empty answer", () => {
    const old = buffer([2, 2]);
    expect(spliceArcs(old, new Float64Array(0))).toBe(old);
  });
});
