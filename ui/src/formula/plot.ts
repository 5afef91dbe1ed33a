// The small basis-function plot: one curve per function over t ∈ [0, 1], a marker at t.
import { ROLE, ROLE_DEEP } from "../roles.gen";
import type { BasisTable } from "./basis";

/** The colour of basis function `i`: the role colour of the entry it weights, in shades. */
export function basisColor(family: string, i: number, count: number): string {
  if (family === "hermite")
    return i < 2
      ? ([ROLE.point, ROLE_DEEP.point][i] ?? ROLE.point)
      : ([ROLE.vector, ROLE_DEEP.vector][i - 2] ?? ROLE.vector);
  // Control points are blue on the canvas: shades from light to dark in index order.
  const k = count <= 1 ? 0 : i / (count - 1);
  const light = Math.round(62 - 34 * k);
  return `hsl(${215 - 10 * k} 85% ${light}%)`;
}

/** The plot's colours from the page (text and grid follow the light or dark theme). */
export interface PlotTheme {
  text: string;
  grid: string;
  marker: string;
}

/** The drawn functions of the last call, kept so that moving the marker redraws only it. */
export interface PlotCache {
  key: string;
  table: BasisTable | null;
  image: HTMLCanvasElement | null;
}

/** An empty cache for `drawBasis`. */
export function plotCache(): PlotCache {
  return { key: "", table: null, image: null };
}

/**
 * `canvas`'s 2D context, its bitmap fitted to its CSS size at the device's pixel ratio and
 * cleared, drawing in CSS pixels; null without a 2D context. `h` is the height when it has none.
 */
export function fitCanvas(
  canvas: HTMLCanvasElement,
  h: number,
): { ctx: CanvasRenderingContext2D; w: number; h: number } | null {
  const ctx = canvas.getContext("2d");
  if (!ctx) return null;
  const dpr = canvas.ownerDocument.defaultView?.devicePixelRatio || 1;
  const cw = canvas.clientWidth || 300;
  const ch = canvas.clientHeight || h;
  if (canvas.width !== Math.round(cw * dpr)) canvas.width = Math.round(cw * dpr);
  if (canvas.height !== Math.round(ch * dpr)) canvas.height = Math.round(ch * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, cw, ch);
  return { ctx, w: cw, h: ch };
}

/**
 * Draws `table` (rows = t grid, columns = functions) into `canvas` at `t`, labelling each
 * function at its maximum with `names[i]`.
 */
export function drawBasis(
  canvas: HTMLCanvasElement,
  table: BasisTable,
  family: string,
  names: string[],
  t: number | null,
  theme: PlotTheme,
  cache: PlotCache = plotCache(),
): void {
  const fitted = fitCanvas(canvas, 140);
  if (!fitted) return;
  const { ctx, w, h } = fitted;
  const key = `${family}|${names.join(",")}|${canvas.width}x${canvas.height}|${theme.text}|${theme.grid}`;
  const reuse = cache.table === table && cache.key === key && cache.image !== null;
  const left = 26;
  const right = 8;
  const top = 16;
  const bottom = 18;
  const pw = w - left - right;
  const ph = h - top - bottom;
  const sx = (x: number) => left + x * pw;
  const sy = (y: number) => top + (1 - y) * ph;
  let lo = 0;
  let hi = 1;
  for (const row of table)
    for (const v of row) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  const count = table[0]?.length ?? 0;
  const last = Math.max(table.length - 1, 1);
  const vy = (v: number) => sy((v - lo) / (hi - lo));

  if (reuse && cache.image) {
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(cache.image, 0, 0);
    ctx.restore();
  } else {
    ctx.font = "12px system-ui, sans-serif";
    ctx.strokeStyle = theme.grid;
    ctx.fillStyle = theme.text;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const v of [0, 1]) {
      ctx.moveTo(sx(0), vy(v));
      ctx.lineTo(sx(1), vy(v));
    }
    ctx.moveTo(sx(0), sy(0));
    ctx.lineTo(sx(0), sy(1));
    ctx.stroke();
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    ctx.fillText("0", left - 4, vy(0));
    ctx.fillText("1", left - 4, vy(1));
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillText("0", sx(0), h - bottom + 3);
    ctx.fillText("t", sx(0.5), h - bottom + 3);
    ctx.fillText("1", sx(1), h - bottom + 3);

    for (let i = 0; i < count; i++) {
      ctx.strokeStyle = basisColor(family, i, count);
      ctx.lineWidth = 2;
      ctx.beginPath();
      let best = 0;
      let bestK = 0;
      table.forEach((row, k) => {
        const v = row[i] ?? 0;
        const x = sx(k / last);
        if (k === 0) ctx.moveTo(x, vy(v));
        else ctx.lineTo(x, vy(v));
        if (Math.abs(v) > Math.abs(best)) {
          best = v;
          bestK = k;
        }
      });
      ctx.stroke();
      if (count <= 8) {
        ctx.fillStyle = basisColor(family, i, count);
        ctx.textAlign = "center";
        ctx.textBaseline = best >= 0 ? "bottom" : "top";
        const lx = Math.min(Math.max(sx(bestK / last), left + 12), w - right - 12);
        ctx.fillText(names[i] ?? "", lx, vy(best) + (best >= 0 ? -2 : 2));
      }
    }
    const image = cache.image ?? canvas.ownerDocument.createElement("canvas");
    image.width = canvas.width;
    image.height = canvas.height;
    image.getContext("2d")?.drawImage(canvas, 0, 0);
    Object.assign(cache, { key, table, image });
  }
  if (t !== null) {
    ctx.strokeStyle = theme.marker;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo(sx(t), sy(0));
    ctx.lineTo(sx(t), sy(1));
    ctx.stroke();
    ctx.setLineDash([]);
    const pos = t * last;
    const k = Math.min(Math.floor(pos), last - 1);
    const f = pos - k;
    for (let i = 0; i < count; i++) {
      const a = table[k]?.[i] ?? 0;
      const b = table[k + 1]?.[i] ?? a;
      ctx.fillStyle = basisColor(family, i, count);
      ctx.beginPath();
      ctx.arc(sx(t), vy(a + (b - a) * f), 3.5, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
}
