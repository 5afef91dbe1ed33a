// What the canvas marks on the whole curve, from the core's mark_curve: the curvature comb, the
// extremes, inflections and cusps with the tight box, and the continuity of each join.
import type { CurveMarks, Join, Xy } from "../api";
import { labelAt } from "./points";
import { ROLE, type Theme } from "./theme";
import type { View } from "./view";

/** Which of the marks are switched on. */
export interface MarksShown {
  comb: boolean;
  features: boolean;
  joins: boolean;
}

/** More joins than this get a tick each but no label: the labels would cover the curve. */
const MAX_JOIN_LABELS = 40;

/** The name of a join's continuity, as the formula panel writes it. */
export function continuityName(j: Join): string {
  const name = { None: "–", C0: "C⁰", G1: "G¹", C1: "C¹", C2: "C²" }[j.continuity];
  return j.stops ? `${name}*` : name;
}

/** Draws the marks that are `shown`. `ctx` is in CSS pixels. */
export function drawMarks(
  ctx: CanvasRenderingContext2D,
  v: View,
  marks: CurveMarks,
  shown: MarksShown,
  th: Theme,
): void {
  const P = (p: Xy): [number, number] => [v.sx(p[0]), v.sy(p[1])];
  ctx.save();
  if (shown.comb) drawComb(ctx, v, marks, P);
  if (shown.features) drawFeatures(ctx, v, marks, P);
  if (shown.joins) drawJoins(ctx, v, marks.joins, P, th);
  ctx.restore();
}

function drawComb(
  ctx: CanvasRenderingContext2D,
  v: View,
  marks: CurveMarks,
  P: (p: Xy) => [number, number],
): void {
  ctx.strokeStyle = ROLE.construction;
  // The teeth, thin and light: the line through their tips is what the eye follows.
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1 * v.k;
  ctx.beginPath();
  for (const arc of marks.comb)
    for (const tooth of arc) {
      if (!tooth) continue;
      const [bx, by] = P(tooth.base);
      const [tx, ty] = P(tooth.tip);
      ctx.moveTo(bx, by);
      ctx.lineTo(tx, ty);
    }
  ctx.stroke();
  ctx.globalAlpha = 0.9;
  ctx.lineWidth = 1.75 * v.k;
  ctx.beginPath();
  for (const arc of marks.comb) {
    let open = false;
    for (const tooth of arc) {
      if (!tooth) {
        open = false; // the curve stops here: no normal, a break in the line
        continue;
      }
      const [tx, ty] = P(tooth.tip);
      if (open) ctx.lineTo(tx, ty);
      else ctx.moveTo(tx, ty);
      open = true;
    }
  }
  ctx.stroke();
  ctx.globalAlpha = 1;
}

function drawFeatures(
  ctx: CanvasRenderingContext2D,
  v: View,
  marks: CurveMarks,
  P: (p: Xy) => [number, number],
): void {
  // The tight box: dashed, in the control polygon's grey.
  const [lo, hi] = marks.bounds;
  const [x0, y0] = P([lo[0], hi[1]]);
  const [x1, y1] = P([hi[0], lo[1]]);
  ctx.strokeStyle = ROLE.polygon;
  ctx.lineWidth = 1.25 * v.k;
  ctx.setLineDash([5 * v.k, 4 * v.k]);
  ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
  ctx.setLineDash([]);
  const r = 6 * v.k;
  ctx.lineWidth = 2 * v.k;
  ctx.strokeStyle = ROLE.construction;
  // An extreme: a square with the tangent through it (vertical for x, horizontal for y).
  for (const e of marks.extremes) {
    const [x, y] = P(e.at.point);
    ctx.strokeRect(x - r * 0.75, y - r * 0.75, r * 1.5, r * 1.5);
    ctx.beginPath();
    if (e.axis === "x") {
      ctx.moveTo(x, y - 2.2 * r);
      ctx.lineTo(x, y + 2.2 * r);
    } else {
      ctx.moveTo(x - 2.2 * r, y);
      ctx.lineTo(x + 2.2 * r, y);
    }
    ctx.stroke();
  }
  // An inflection: a diamond.
  for (const m of marks.inflections) {
    const [x, y] = P(m.point);
    ctx.beginPath();
    ctx.moveTo(x, y - r);
    ctx.lineTo(x + r, y);
    ctx.lineTo(x, y + r);
    ctx.lineTo(x - r, y);
    ctx.closePath();
    ctx.stroke();
  }
  // A cusp: a triangle.
  for (const m of marks.cusps) {
    const [x, y] = P(m.point);
    ctx.beginPath();
    ctx.moveTo(x, y - r * 1.1);
    ctx.lineTo(x + r, y + r * 0.7);
    ctx.lineTo(x - r, y + r * 0.7);
    ctx.closePath();
    ctx.stroke();
  }
}

function drawJoins(
  ctx: CanvasRenderingContext2D,
  v: View,
  joins: Join[],
  P: (p: Xy) => [number, number],
  th: Theme,
): void {
  const labelled = joins.length <= MAX_JOIN_LABELS;
  for (const j of joins) {
    const [x, y] = P(j.point);
    // A tick across the curve at the join, on its normal (the first derivative turned a quarter).
    const d = j.d1[1][0] !== 0 || j.d1[1][1] !== 0 ? j.d1[1] : j.d1[0];
    const len = Math.hypot(d[0], d[1]);
    const [nx, ny] = len > 0 ? [-d[1] / len, d[0] / len] : [0, 1];
    const tick = 7 * v.k;
    ctx.strokeStyle = ROLE.curve;
    ctx.lineWidth = 2 * v.k;
    ctx.beginPath();
    ctx.moveTo(x - nx * tick, y + ny * tick);
    ctx.lineTo(x + nx * tick, y - ny * tick);
    ctx.stroke();
    if (!labelled) continue;
    const gap = 20 * v.k;
    labelAt(
      ctx,
      continuityName(j),
      x + nx * gap,
      y - ny * gap,
      j.continuity === "C2" || j.continuity === "C1" ? ROLE.curve : th.text,
      th,
      "middle",
      v.k * 0.85,
    );
  }
}
