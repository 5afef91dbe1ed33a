// The plotted samples on their own layer, drawn incrementally: only what is new each frame.
import type { ArcSpan, Replaced } from "../model/sampling";
import { Ink } from "./ink";
import { ROLE } from "./theme";
import type { View } from "./view";

/** Sample dot radius in CSS pixels. */
export const DOT_R = 2.4;
/** Width of the line joining the samples, in CSS pixels. */
const LINE_W = 1.25;

/** A rectangle in device pixels: x0, y0, x1, y1. */
export type Box = [number, number, number, number];

/** Keeps track of what of a sample buffer is already on the layer. */
export class CurvePainter {
  /** What the last `sync` changed on the layer: nothing, a box, or maybe anything. */
  changed: Box | "all" | null = null;
  private drawn = 0;
  private buffer: Float64Array | null = null;
  private ink: Ink | null = null;
  private geo: Geometry | null = null;

  /** Forgets what is drawn (after a resize or theme change the layer is blank). */
  invalidate(): void {
    this.drawn = 0;
    this.buffer = null;
    this.geo = null;
  }

  /**
   * Brings the layer to `plotted` samples of `samples`: draws only the new ones, or everything
   * again when the buffer was replaced with different content or the count went back.
   * `replaced` says which samples of the buffer drawn before differ (the model's splice, or a
   * Δt change that keeps what is plotted); without it a new buffer is drawn afresh.
   * Returns true when it redrew from scratch.
   */
  sync(
    ctx: CanvasRenderingContext2D,
    v: View,
    samples: Float64Array,
    plotted: number,
    replaced: Replaced | null = null,
  ): boolean {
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
      // What changed is known only when it is told from the buffer on the layer.
      const known = old !== null && replaced !== null && replaced.base === old ? replaced : null;
      if (
        !full &&
        old &&
        known &&
        old.length === samples.length &&
        this.drawn === whole &&
        plotted === whole
      ) {
        // The same number of samples, all shown: redraw only around the ones that moved.
        const { from, to } = known;
        const { box, geo } = redrawChanged(this.ink as Ink, v, old, samples, this.geo, from, to);
        this.changed = box;
        this.geo = geo;
        (this.ink as Ink).flush(ctx);
        return false;
      }
      // The samples drawn so far stay when they all come before the replaced ones.
      full = full || !(known && this.drawn <= known.from);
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

  /** Where the samples of `samples` lie on `v`, kept while the buffer on the layer and the view stay. */
  geometry(v: View, samples: Float64Array): Geometry {
    const g = this.geo;
    if (g && g.samples === samples && g.view === viewKey(v)) return g;
    const fresh = geometryOf(v, samples);
    if (samples === this.buffer) this.geo = fresh;
    return fresh;
  }
}

/** How wide the light over the arcs a dragged point shapes is, in CSS pixels. */
const SHAPED_W = 11;

/**
 * Lights the arcs `span` of the samples `g` holds: a wide, faint band of the curve's colour along
 * them, so that a drag shows which arcs one point shapes (all of a Bézier curve, four of a Coons
 * or Catmull-Rom curve). `ctx` is in CSS pixels; returns the band's box in device pixels.
 */
export function drawShaped(
  ctx: CanvasRenderingContext2D,
  v: View,
  g: Geometry,
  span: ArcSpan,
): Box | null {
  const s = g.samples;
  const w = SHAPED_W * v.k * v.dpr;
  let box: Box | null = null;
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 0.3;
  ctx.strokeStyle = ROLE.curve;
  ctx.lineWidth = w;
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  ctx.beginPath();
  for (let j = 0; j + 1 < g.starts.length; j++) {
    const from = g.starts[j] as number;
    const arc = s[from * 4] as number;
    if (arc < span.first || arc > span.last) continue;
    const to = g.starts[j + 1] as number;
    for (let i = from; i < to; i++) {
      const x = g.xy[2 * i] as number;
      const y = g.xy[2 * i + 1] as number;
      if (i === from) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    const b: Box = [
      (g.boxes[4 * j] as number) - w,
      (g.boxes[4 * j + 1] as number) - w,
      (g.boxes[4 * j + 2] as number) + w,
      (g.boxes[4 * j + 3] as number) + w,
    ];
    box = box
      ? [
          Math.min(box[0], b[0]),
          Math.min(box[1], b[1]),
          Math.max(box[2], b[2]),
          Math.max(box[3], b[3]),
        ]
      : b;
  }
  ctx.stroke();
  ctx.restore();
  return box;
}

/**
 * Where the samples of one buffer lie on the layer (device pixels), and the bounding box of each
 * arc, kept from frame to frame while a point is dragged: a redraw then visits only the arcs that
 * reach into the changed box, not all 20 000 samples of a 200-point Coons curve.
 */
export interface Geometry {
  /** The buffer and the view (offset, scale, pixel ratio) these positions are for. */
  samples: Float64Array;
  view: string;
  /** x and y of each sample. */
  xy: Float64Array;
  /** The first sample of each arc, and one past the last sample at the end. */
  starts: number[];
  /** x0, y0, x1, y1 of each arc's samples. */
  boxes: Float64Array;
}

function viewKey(v: View): string {
  return `${v.ox} ${v.oy} ${v.scale} ${v.dpr}`;
}

/** The geometry of `s` on `v`, worked out afresh. */
export function geometryOf(v: View, s: Float64Array): Geometry {
  const n = Math.floor(s.length / 4);
  const xy = new Float64Array(2 * n);
  placeSamples(xy, v, s, 0, n);
  const starts: number[] = [];
  for (let i = 0; i < n; i++) if (i === 0 || s[i * 4] !== s[(i - 1) * 4]) starts.push(i);
  starts.push(n);
  const g: Geometry = {
    samples: s,
    view: viewKey(v),
    xy,
    starts,
    boxes: new Float64Array(4 * (starts.length - 1)),
  };
  boxArcs(g, 0, starts.length - 1);
  return g;
}

/** Device positions of samples [from, to) of `s` into `xy`. */
function placeSamples(xy: Float64Array, v: View, s: Float64Array, from: number, to: number) {
  const d = v.dpr;
  for (let i = from; i < to; i++) {
    xy[2 * i] = v.sx(s[i * 4 + 2] ?? 0) * d;
    xy[2 * i + 1] = v.sy(s[i * 4 + 3] ?? 0) * d;
  }
}

/** Bounding boxes of arcs [from, to) from their samples' positions. */
function boxArcs(g: Geometry, from: number, to: number): void {
  for (let a = from; a < to; a++) {
    let x0 = Number.POSITIVE_INFINITY;
    let y0 = Number.POSITIVE_INFINITY;
    let x1 = Number.NEGATIVE_INFINITY;
    let y1 = Number.NEGATIVE_INFINITY;
    const end = g.starts[a + 1] as number;
    for (let i = g.starts[a] as number; i < end; i++) {
      const x = g.xy[2 * i] as number;
      const y = g.xy[2 * i + 1] as number;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
    g.boxes.set([x0, y0, x1, y1], 4 * a);
  }
}

/** The arc that sample `i` belongs to (`starts` is sorted). */
function arcOf(g: Geometry, i: number): number {
  let lo = 0;
  let hi = g.starts.length - 2;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if ((g.starts[mid] as number) <= i) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * Redraws the part of the picture that changed from `old` to `now` (same length), where only
 * the samples [from, to) were replaced: the box around them, before and after, with every piece
 * that reaches into it. `geo` is the geometry of `old` when known; it is brought to `now` (or
 * made afresh) and returned with the box, which is null when nothing was replaced.
 */
export function redrawChanged(
  ink: Ink,
  v: View,
  old: Float64Array,
  now: Float64Array,
  geo: Geometry | null,
  from0: number,
  to0: number,
): { box: Box | null; geo: Geometry } {
  const n = Math.floor(now.length / 4);
  const first = Math.max(0, from0);
  const last = Math.min(n, to0) - 1;
  // The arcs' boundaries stay where they were unless a replaced sample changed its arc.
  let arcsMoved = false;
  for (let i = first; i <= last; i++) if (old[i * 4] !== now[i * 4]) arcsMoved = true;
  const known = geo !== null && geo.samples === old && geo.view === viewKey(v) && !arcsMoved;
  if (last < first) {
    if (known) geo.samples = now;
    return { box: null, geo: known ? geo : geometryOf(v, now) };
  }
  const from = Math.max(0, first - 1);
  const to = Math.min(n - 1, last + 1);
  const d = v.dpr;
  const pad = (DOT_R + LINE_W) * v.k * d + 2;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  const extend = (x: number, y: number) => {
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  };
  // Where the changed samples were: from the kept geometry, or worked out from `old`.
  for (let i = from; i <= to; i++) {
    if (known) extend(geo.xy[2 * i] as number, geo.xy[2 * i + 1] as number);
    else extend(v.sx(old[i * 4 + 2] ?? 0) * d, v.sy(old[i * 4 + 3] ?? 0) * d);
  }
  let g: Geometry;
  if (known) {
    g = geo;
    g.samples = now;
    placeSamples(g.xy, v, now, from, to + 1);
    boxArcs(g, arcOf(g, from), arcOf(g, to) + 1);
  } else {
    g = geometryOf(v, now);
  }
  for (let i = from; i <= to; i++) extend(g.xy[2 * i] as number, g.xy[2 * i + 1] as number);
  x0 -= pad;
  y0 -= pad;
  x1 += pad;
  y1 += pad;
  ink.clipAndClear(x0, y0, x1, y1);
  drawArcsIn(ink, v, g, [x0 - pad, y0 - pad, x1 + pad, y1 + pad]);
  ink.unclip();
  return { box: [x0, y0, x1, y1], geo: g };
}

/** Draws the pieces of the arcs whose box reaches into `box`: as `drawRange`, fewer visited. */
function drawArcsIn(ink: Ink, v: View, g: Geometry, box: Box): void {
  const [bx0, by0, bx1, by1] = box;
  const { xy, starts, boxes, samples } = g;
  const lineW = lineWidth(v);
  const r = dotRadius(v, samples);
  for (let a = 0; a < starts.length - 1; a++) {
    const o = 4 * a;
    if (
      (boxes[o + 2] as number) < bx0 ||
      (boxes[o] as number) > bx1 ||
      (boxes[o + 3] as number) < by0 ||
      (boxes[o + 1] as number) > by1
    )
      continue;
    const begin = starts[a] as number;
    const end = starts[a + 1] as number;
    for (let i = begin; i < end; i++) {
      const x = xy[2 * i] as number;
      const y = xy[2 * i + 1] as number;
      if (i > begin) {
        const px = xy[2 * i - 2] as number;
        const py = xy[2 * i - 1] as number;
        if (
          Math.max(px, x) >= bx0 &&
          Math.min(px, x) <= bx1 &&
          Math.max(py, y) >= by0 &&
          Math.min(py, y) <= by1
        )
          ink.line(px, py, x, y, lineW);
      }
      if (x >= bx0 && x <= bx1 && y >= by0 && y <= by1) ink.dot(x, y, r);
    }
  }
}

/** Width of the line joining the samples, in device pixels. */
function lineWidth(v: View): number {
  return LINE_W * v.k * v.dpr;
}

/** Dot radius in device pixels: smaller when the curve has very many samples. */
function dotRadius(v: View, s: Float64Array): number {
  return (s.length / 4 > 20_000 ? 1.6 : DOT_R) * v.k * v.dpr;
}

/** Draws samples [from, to): the thin joining line (within arcs) and a dot for each. */
export function drawRange(ink: Ink, v: View, s: Float64Array, from: number, to: number): void {
  const d = v.dpr;
  const px = (i: number) => v.sx(s[i * 4 + 2] ?? 0) * d;
  const py = (i: number) => v.sy(s[i * 4 + 3] ?? 0) * d;
  const lineW = lineWidth(v);
  for (let i = Math.max(1, from); i < to; i++) {
    if (s[i * 4] !== s[(i - 1) * 4]) continue;
    ink.line(px(i - 1), py(i - 1), px(i), py(i), lineW);
  }
  const r = dotRadius(v, s);
  for (let i = from; i < to; i++) ink.dot(px(i), py(i), r);
}
