// The plotted samples on their own layer, drawn incrementally: only what is new each frame.
import { ROLE } from "./theme";
import type { View } from "./view";

/** Sample dot radius in CSS pixels. */
export const DOT_R = 2.4;

/** Keeps track of what of a sample buffer is already on the layer. */
export class CurvePainter {
  private drawn = 0;
  private buffer: Float64Array | null = null;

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
    let full = false;
    if (this.buffer !== samples) {
      full = !(this.buffer && samePrefix(this.buffer, samples, this.drawn));
      this.buffer = samples;
    }
    if (plotted < this.drawn) full = true;
    if (full) {
      ctx.clearRect(0, 0, v.cssW, v.cssH);
      this.drawn = 0;
    }
    if (plotted > this.drawn) {
      drawRange(ctx, v, samples, this.drawn, plotted);
      this.drawn = plotted;
    }
    return full;
  }
}

function samePrefix(a: Float64Array, b: Float64Array, n: number): boolean {
  if (a.length < n * 4 || b.length < n * 4) return false;
  for (let i = 0; i < n * 4; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** Draws samples [from, to): the thin joining line (within arcs) and a dot for each. */
function drawRange(
  ctx: CanvasRenderingContext2D,
  v: View,
  s: Float64Array,
  from: number,
  to: number,
): void {
  ctx.strokeStyle = ROLE.curve;
  ctx.fillStyle = ROLE.curve;
  ctx.lineWidth = 1.25 * v.k;
  ctx.lineJoin = "round";
  ctx.beginPath();
  const start = Math.max(0, from - 1);
  for (let i = start; i < to; i++) {
    const x = v.sx(s[i * 4 + 2] ?? 0);
    const y = v.sy(s[i * 4 + 3] ?? 0);
    if (i === start || s[i * 4] !== s[(i - 1) * 4]) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
  const dense = to - from > 20_000;
  const r = (dense ? 1.6 : DOT_R) * v.k;
  ctx.beginPath();
  for (let i = from; i < to; i++) {
    const x = v.sx(s[i * 4 + 2] ?? 0);
    const y = v.sy(s[i * 4 + 3] ?? 0);
    if (dense) {
      ctx.rect(x - r, y - r, 2 * r, 2 * r);
    } else {
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, Math.PI * 2);
    }
  }
  ctx.fill();
}
