import { describe, expect, it } from "vitest";
import { CurvePainter, drawRange, geometryOf, redrawChanged } from "./curve";
import { Ink } from "./ink";
import { View } from "./view";

/**
 * Samples [arc, t, x, y] of `arcs` arcs of `per` samples on a zigzag; `moved` shifts whole arcs
 * by [dx, dy] and bows them by `bow`.
 */
function zigzag(arcs: number, per: number, moved: Record<number, [number, number, number]> = {}) {
  const s = new Float64Array(arcs * per * 4);
  for (let a = 0; a < arcs; a++)
    for (let j = 0; j < per; j++) {
      const t = j / (per - 1);
      const [dx, dy, bow] = moved[a] ?? [0, 0, 0];
      const y = a % 2 ? 600 - t * 400 : 200 + t * 400;
      s.set(
        [a, t, 100 + a * 80 + t * 80 + dx, y + dy + bow * Math.sin(Math.PI * t)],
        (a * per + j) * 4,
      );
    }
  return s;
}

function pixelsDiffer(a: Ink, b: Ink): string[] {
  const out: string[] = [];
  for (let y = 0; y < a.height; y++)
    for (let x = 0; x < a.width; x++)
      if (Math.abs(a.at(x, y) - b.at(x, y)) > 1e-6)
        out.push(`${x},${y}: ${a.at(x, y)} vs ${b.at(x, y)}`);
  return out;
}

describe("redrawing a dragged curve", () => {
  const v = new View();
  v.resize(500, 350, 1.5);
  const fresh = (s: Float64Array) => {
    const ink = new Ink(750, 525, "#000000");
    drawRange(ink, v, s, 0, s.length / 4);
    return ink;
  };

  it("leaves the layer as a fresh drawing would, with or without the kept geometry", () => {
    const steps = [
      zigzag(8, 60),
      zigzag(8, 60, { 3: [0, 0, 90] }),
      zigzag(8, 60, { 3: [0, 0, -40] }),
      // Arc 3 ends up over arc 7, far from where it was; then only arc 7 moves, under it.
      zigzag(8, 60, { 3: [300, 0, 0] }),
      zigzag(8, 60, { 3: [300, 0, 0], 7: [0, 30, 0] }),
    ];
    /** The samples each step replaced, as the model's splice reports them: one arc's. */
    const replaced = [null, 3, 3, 3, 7].map((a) => [(a ?? 0) * 60, ((a ?? 0) + 1) * 60]);
    for (const keep of [true, false]) {
      const ink = fresh(steps[0] as Float64Array);
      let geo = keep ? geometryOf(v, steps[0] as Float64Array) : null;
      for (let k = 1; k < steps.length; k++) {
        const r = redrawChanged(
          ink,
          v,
          steps[k - 1] as Float64Array,
          steps[k] as Float64Array,
          geo,
          ...(replaced[k] as [number, number]),
        );
        expect(r.box, `step ${k} changed something`).not.toBeNull();
        geo = keep ? r.geo : null;
        const differ = pixelsDiffer(ink, fresh(steps[k] as Float64Array));
        expect(
          differ.slice(0, 5),
          `keep ${keep}, step ${k}: ${differ.length} pixels differ`,
        ).toEqual([]);
      }
    }
  });

  it("keeps the geometry in step with the samples", () => {
    const a = zigzag(8, 60);
    const b = zigzag(8, 60, { 5: [0, 0, 70] });
    const { geo } = redrawChanged(fresh(a), v, a, b, geometryOf(v, a), 300, 360);
    const now = geometryOf(v, b);
    expect(geo.samples).toBe(b);
    expect([...geo.xy]).toEqual([...now.xy]);
    expect([...geo.boxes]).toEqual([...now.boxes]);
    expect(geo.starts).toEqual(now.starts);
  });

  it("reports no box when nothing was replaced", () => {
    const a = zigzag(4, 30);
    expect(redrawChanged(fresh(a), v, a, a.slice(), geometryOf(v, a), 30, 30).box).toBeNull();
  });
});

describe("the curve painter", () => {
  const v = new View();
  v.resize(500, 350, 1.5);
  /** A context that takes the painter's pixels and keeps none. */
  const ctx = {
    canvas: { width: 750, height: 525 },
    createImageData: (w: number, h: number) => ({ data: new Uint8ClampedArray(w * h * 4) }),
    putImageData: () => undefined,
  } as unknown as CanvasRenderingContext2D;

  it("redraws only the box of the samples the model says it replaced", () => {
    const p = new CurvePainter();
    const a = zigzag(8, 60);
    const b = zigzag(8, 60, { 3: [0, 0, 90] });
    p.sync(ctx, v, a, 480);
    expect(p.sync(ctx, v, b, 480, { base: a, from: 180, to: 240 })).toBe(false);
    expect(p.changed, "a box, not the whole layer").toBeInstanceOf(Array);
    const c = zigzag(8, 60, { 3: [0, 0, -40] });
    p.sync(ctx, v, c, 480);
    expect(p.changed, "told nothing: the whole layer").toBe("all");
    const d = zigzag(8, 60, { 3: [0, 0, 10] });
    p.sync(ctx, v, d, 480, { base: a, from: 180, to: 240 });
    expect(p.changed, "told of another buffer than the drawn one: the whole layer").toBe("all");
  });

  it("keeps the drawn samples when the replaced ones all come after them", () => {
    const p = new CurvePainter();
    const a = zigzag(4, 30);
    p.sync(ctx, v, a, 40);
    const b = zigzag(4, 30, { 2: [0, 0, 50] });
    expect(p.sync(ctx, v, b, 41, { base: a, from: 40, to: 120 }), "not from scratch").toBe(false);
    const c = zigzag(4, 30, { 0: [0, 0, 50] });
    expect(p.sync(ctx, v, c, 42, { base: b, from: 10, to: 120 }), "from scratch").toBe(true);
  });
});
