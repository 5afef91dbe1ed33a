// Control points, Hermite vectors, the dashed control polygon, Coons R points and the indices.
import type { KindInfo, Xy } from "../api";
import { font, ROLE, type Theme } from "./theme";
import type { View } from "./view";

/** What the points layer draws. */
export interface PointsState {
  kind: KindInfo;
  points: readonly Xy[];
  /** How many entries the curve uses; the rest are drawn dimmed. */
  used: number;
  selected: number | null;
  hovered: number | null;
  indices: boolean;
  label: (i: number) => string;
  /** The points where the arcs join when the kind names them (Coons R(j)), from the core. */
  rPoints: readonly Xy[];
  /** The entry being dragged, if any. */
  moving?: number | null;
}

/**
 * Which part of the layer to draw: everything, or while an entry is dragged, what stays put
 * ("still", drawn once) or what moves with it ("moving", drawn on every pointer move).
 */
export type PointsPart = "all" | "still" | "moving";

/** Point radius in CSS pixels. */
export const POINT_R = 6;

/** Draws the points layer, or one part of it. `ctx` is in CSS pixels. */
export function drawPoints(
  ctx: CanvasRenderingContext2D,
  v: View,
  s: PointsState,
  th: Theme,
  part: PointsPart = "all",
): void {
  const k = v.k;
  const R = POINT_R * k;
  const per = s.kind.entriesPerPoint;
  const pts = s.points;
  const m = s.moving ?? null;
  const wanted = (moves: boolean) => part === "all" || (part === "moving") === moves;
  // A Hermite point and its vector tip move together (the arrow joins them).
  const entryIn = (i: number) => wanted(m !== null && (per === 2 ? i >> 1 === m >> 1 : i === m));
  // R(j) = (P(j) + 4 P(j+1) + P(j+2)) / 6 moves with P(j), P(j+1) and P(j+2).
  const rIn = (j: number) => wanted(m !== null && j >= m - 2 && j <= m);
  ctx.lineJoin = "round";
  ctx.lineCap = "round";

  if (!s.kind.hasVectors && pts.length > 1) {
    ctx.save();
    ctx.setLineDash([6 * k, 5 * k]);
    ctx.strokeStyle = ROLE.polygon;
    ctx.lineWidth = 1.5 * k;
    // One subpath per side: the dashes start afresh on each, whichever part draws it.
    ctx.beginPath();
    for (let i = 1; i < pts.length; i++) {
      if (!wanted(m !== null && (i === m || i - 1 === m))) continue;
      const a = pts[i - 1] as Xy;
      const b = pts[i] as Xy;
      ctx.moveTo(v.sx(a[0]), v.sy(a[1]));
      ctx.lineTo(v.sx(b[0]), v.sy(b[1]));
    }
    ctx.stroke();
    ctx.restore();
  }

  if (per === 2) {
    for (let i = 1; i < pts.length; i += 2) {
      if (!entryIn(i)) continue;
      const p = pts[i - 1] as Xy;
      const tip = pts[i] as Xy;
      ctx.globalAlpha = i < s.used ? 1 : 0.35;
      arrow(ctx, v.sx(p[0]), v.sy(p[1]), v.sx(tip[0]), v.sy(tip[1]), ROLE.vector, 2.5 * k);
    }
    ctx.globalAlpha = 1;
  }

  const many = pts.length > 2000;
  for (let i = 0; i < pts.length; i++) {
    if (!entryIn(i)) continue;
    const p = pts[i] as Xy;
    const isV = per === 2 && i % 2 === 1;
    const x = v.sx(p[0]);
    const y = v.sy(p[1]);
    ctx.globalAlpha = i < s.used ? 1 : 0.35;
    if (isV) {
      ctx.beginPath();
      ctx.arc(x, y, R - 2 * k, 0, Math.PI * 2);
      ctx.fillStyle = th.plane;
      ctx.fill();
      ctx.lineWidth = 2 * k;
      ctx.strokeStyle = ROLE.vector;
      ctx.stroke();
    } else {
      ctx.beginPath();
      ctx.arc(x, y, many ? 2 * k : R, 0, Math.PI * 2);
      ctx.fillStyle = ROLE.point;
      ctx.fill();
      if (!many) {
        ctx.lineWidth = 1.5;
        ctx.strokeStyle = th.halo;
        ctx.stroke();
      }
    }
    if (i === s.selected || i === s.hovered) {
      ctx.beginPath();
      ctx.arc(x, y, R + 5 * k, 0, Math.PI * 2);
      ctx.lineWidth = (i === s.selected ? 2.5 : 1.5) * k;
      ctx.strokeStyle = isV ? ROLE.vector : ROLE.point;
      ctx.stroke();
    }
  }
  ctx.globalAlpha = 1;

  for (const [j, r] of s.rPoints.entries()) {
    if (!rIn(j)) continue;
    const x = v.sx(r[0]);
    const y = v.sy(r[1]);
    ctx.beginPath();
    const d = 7 * k;
    ctx.moveTo(x, y - d);
    ctx.lineTo(x + d, y);
    ctx.lineTo(x, y + d);
    ctx.lineTo(x - d, y);
    ctx.closePath();
    ctx.fillStyle = th.plane;
    ctx.fill();
    ctx.lineWidth = 2 * k;
    ctx.strokeStyle = ROLE.construction;
    ctx.stroke();
    if (s.indices && s.rPoints.length <= 400) {
      labelAt(ctx, `${s.kind.parts.joint}${j}`, x, y - 10 * k, ROLE.construction, th, "bottom", k);
    }
  }

  if (s.indices && pts.length <= 1000) {
    for (let i = 0; i < pts.length; i++) {
      if (!entryIn(i)) continue;
      const p = pts[i] as Xy;
      const isV = per === 2 && i % 2 === 1;
      ctx.globalAlpha = i < s.used ? 1 : 0.5;
      labelAt(
        ctx,
        s.label(i),
        v.sx(p[0]),
        v.sy(p[1]) + 10 * k,
        isV ? ROLE.vector : ROLE.point,
        th,
        "top",
        k,
      );
    }
    ctx.globalAlpha = 1;
  }
}

/**
 * The box (CSS pixels: x0, y0, x1, y1) that holds everything `drawPoints(…, "moving")` draws:
 * the dragged entry with its ring and label, the polygon's sides to its neighbours, a Hermite
 * vector, and the Coons R points that move with it. Null when nothing is dragged.
 */
export function movingBox(v: View, s: PointsState): [number, number, number, number] | null {
  const m = s.moving ?? null;
  if (m === null) return null;
  const per = s.kind.entriesPerPoint;
  const pts = s.points;
  const at: Xy[] = [];
  if (per === 2) {
    const first = (m >> 1) * 2;
    for (const i of [first, first + 1]) if (pts[i]) at.push(pts[i] as Xy);
  } else {
    for (const i of [m - 1, m, m + 1]) if (pts[i]) at.push(pts[i] as Xy);
  }
  for (let j = m - 2; j <= m; j++) if (s.rPoints[j]) at.push(s.rPoints[j] as Xy);
  if (at.length === 0) return null;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const p of at) {
    const x = v.sx(p[0]);
    const y = v.sy(p[1]);
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  // Labels (15 px type under a point, over an R point, up to "V999"), the selection ring.
  const pad = 56 * v.k;
  return [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
}

/** A text label with a halo so it stays legible on lines. */
export function labelAt(
  ctx: CanvasRenderingContext2D,
  text: string,
  x: number,
  y: number,
  color: string,
  th: Theme,
  baseline: CanvasTextBaseline,
  k = 1,
): void {
  ctx.font = font(15 * k, 600);
  ctx.textAlign = "center";
  ctx.textBaseline = baseline;
  ctx.lineWidth = 4;
  ctx.strokeStyle = th.halo;
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}

/** An arrow from (x0, y0) to (x1, y1) in CSS pixels. */
export function arrow(
  ctx: CanvasRenderingContext2D,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  color: string,
  width: number,
): void {
  const dx = x1 - x0;
  const dy = y1 - y0;
  const len = Math.hypot(dx, dy);
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  if (len < 1) return;
  const head = Math.min(width * 5.5, len * 0.6);
  const ux = dx / len;
  const uy = dy / len;
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - ux * head - uy * head * 0.45, y1 - uy * head + ux * head * 0.45);
  ctx.lineTo(x1 - ux * head + uy * head * 0.45, y1 - uy * head - ux * head * 0.45);
  ctx.closePath();
  ctx.fill();
}
