// The plotted samples on their own layer, drawn incrementally: only what is new each frame.
import { Ink } from "./ink";
import { ROLE } from "./theme";
import type { View } from "./view";

/** Sample dot radius in CSS pixels. */
export const DOT_R = 2.4;

/** A rectangle in device pixels: x0, y0, x1, y1. */
export type Box = [number, number, number, number];

/** Keeps track of what of a sample buffer is already on the layer. */
export class CurvePainter {
  /** What the last `sync` changed on the layer: nothing, a box, or maybe anything. */
  changed: Box | "all" | null = null;
  private drawn = 0;
  private buffer: Float64Array | null = null;
  private ink: Ink | null = null;

  /** Forgets what is drawn (after a resize or theme change the layer is blank). */
  invalidate(): void {
    this.drawn = 0;
    this.buffer = null;
  }

  /**
   * Brings the layer to `plotted` samples of `samples`: draws only the new ones, or everything
   * again when the buffer was replaced with different content or the count went back.
   * Returns true when it redrew from scratch.
   */
  sync(ctx: CanvasRenderingContext2D, v: View, samples: Float64Array, plotted: number): boolean {
    const { width, height } = ctx.canvas;
    let full = false;
    this.changed = null;
    if (!this.ink || this.ink.width !== width || this.ink.height !== height) {
      this.ink = new Ink(width, height, ROLE.curve);
      this.drawn = 0;
      full = true;
    }
    if (this.buffer !== samples) {
      const old = this.buffer;
      this.buffer = samples;
      const whole = Math.floor(samples.length / 4);
      if (
        !full &&
        old &&
        old.length === samples.length &&
        this.drawn === whole &&
        plotted === whole
      ) {
        // The same number of samples, all shown: redraw only around the ones that moved.
        this.changed = redrawChanged(this.ink as Ink, v, old, samples);
        (this.ink as Ink).flush(ctx);
        return false;
      }
      full = full || !(old && samePrefix(old, samples, this.drawn));
    }
    if (plotted < this.drawn) full = true;
    const ink = this.ink;
    if (full) {
      ink.clear();
      this.drawn = 0;
    }
    if (full) this.changed = "all";
    if (plotted > this.drawn) {
      drawRange(ink, v, samples, this.drawn, plotted);
      this.drawn = plotted;
      this.changed = "all";
    }
    ink.flush(ctx);
    return full;
  }
}

function samePrefix(a: Float64Array, b: Float64Array, n: number): boolean {
  if (a.length < n * 4 || b.length < n * 4) return false;
  for (let i = 0; i < n * 4; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * Redraws the part of the picture that changed from `old` to `now` (same length): the box
 * around the samples that differ, before and after, with every piece that reaches into it.
 * Returns that box, or null when nothing differs.
 */
function redrawChanged(ink: Ink, v: View, old: Float64Array, now: Float64Array): Box | null {
  const n = Math.floor(now.length / 4);
  let first = -1;
  let last = -1;
  for (let i = 0; i < n; i++) {
    const o = i * 4;
    if (
      old[o] !== now[o] ||
      old[o + 1] !== now[o + 1] ||
      old[o + 2] !== now[o + 2] ||
      old[o + 3] !== now[o + 3]
    ) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) return null;
  const d = v.dpr;
  const pad = (DOT_R * v.k + 1.25 * v.k) * d + 2;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const s of [old, now]) {
    for (let i = Math.max(0, first - 1); i <= Math.min(n - 1, last + 1); i++) {
      const x = v.sx(s[i * 4 + 2] ?? 0) * d;
      const y = v.sy(s[i * 4 + 3] ?? 0) * d;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  }
  x0 -= pad;
  y0 -= pad;
  x1 += pad;
  y1 += pad;
  ink.clipAndClear(x0, y0, x1, y1);
  drawRange(ink, v, now, 0, n, [x0 - pad, y0 - pad, x1 + pad, y1 + pad]);
  ink.unclip();
  return [x0, y0, x1, y1];
}

/** Draws samples [from, to): the thin joining line (within arcs) and a dot for each. */
function drawRange(
  ink: Ink,
  v: View,
  s: Float64Array,
  from: number,
  to: number,
  box?: [number, number, number, number],
): void {
  const d = v.dpr;
  const px = (i: number) => v.sx(s[i * 4 + 2] ?? 0) * d;
  const py = (i: number) => v.sy(s[i * 4 + 3] ?? 0) * d;
  // Only pieces that reach into `box` (the rest lies outside the clip anyway).
  const near = box
    ? (ax: number, ay: number, bx: number, by: number) =>
        Math.max(ax, bx) >= box[0] &&
        Math.min(ax, bx) <= box[2] &&
        Math.max(ay, by) >= box[1] &&
        Math.min(ay, by) <= box[3]
    : () => true;
  const lineW = 1.25 * v.k * d;
  for (let i = Math.max(1, from); i < to; i++) {
    if (s[i * 4] !== s[(i - 1) * 4]) continue;
    const ax = px(i - 1);
    const ay = py(i - 1);
    const bx = px(i);
    const by = py(i);
    if (near(ax, ay, bx, by)) ink.line(ax, ay, bx, by, lineW);
  }
  const r = (s.length / 4 > 20_000 ? 1.6 : DOT_R) * v.k * d;
  for (let i = from; i < to; i++) {
    const x = px(i);
    const y = py(i);
    if (near(x, y, x, y)) ink.dot(x, y, r);
  }
}
