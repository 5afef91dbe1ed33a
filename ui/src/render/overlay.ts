// The top layer: the current sample, the construction behind it and the moving frame with the
// osculating circle there (all from eval_curve).
import type { CurveMarks, Evaluation, Frame, Xy } from "../api";
import { drawMarks, type MarksShown } from "./features";
import { arrow, labelAt } from "./points";
import { ROLE, type Theme } from "./theme";
import { PLANE_H, PLANE_W, type View } from "./view";

/** What the overlay draws. */
export interface OverlayState {
  current: { x: number; y: number } | null;
  /** The evaluation at the current sample, when "construction" is on. */
  construction: Evaluation | null;
  /** The evaluation at the current sample, when "curvature" is on: its tangent, normal and circle. */
  frame?: Evaluation | null;
  /** The marks of the whole curve that are switched on, when any is. */
  marks?: { data: CurveMarks; shown: MarksShown } | null;
}

/** How long the unit tangent and normal are drawn, in CSS pixels. */
const FRAME_ARROW_PX = 56;
/** A circle larger than this (CSS pixels) is drawn as the tangent line it looks like. */
const MAX_CIRCLE_PX = 1e5;

/** Draws the overlay. `ctx` is in CSS pixels and already cleared. */
export function drawOverlay(
  ctx: CanvasRenderingContext2D,
  v: View,
  s: OverlayState,
  th: Theme,
): void {
  if (s.marks) drawMarks(ctx, v, s.marks.data, s.marks.shown, th);
  const ev = s.construction;
  if (ev) drawConstruction(ctx, v, ev, th);
  if (s.frame?.frame) drawFrame(ctx, v, s.frame.point, s.frame.frame, th);
  if (s.current) {
    const x = v.sx(s.current.x);
    const y = v.sy(s.current.y);
    ctx.beginPath();
    ctx.arc(x, y, 9 * v.k, 0, Math.PI * 2);
    ctx.fillStyle = th.plane;
    ctx.globalAlpha = 0.85;
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.lineWidth = 3 * v.k;
    ctx.strokeStyle = ROLE.curve;
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(x, y, 4.5 * v.k, 0, Math.PI * 2);
    ctx.fillStyle = ROLE.curve;
    ctx.fill();
  }
}

function drawConstruction(ctx: CanvasRenderingContext2D, v: View, ev: Evaluation, th: Theme): void {
  const c = ev.construction;
  const P = (p: Xy): [number, number] => [v.sx(p[0]), v.sy(p[1])];
  ctx.save();
  ctx.strokeStyle = ROLE.construction;
  ctx.fillStyle = ROLE.construction;
  switch (c.type) {
    case "bezier": {
      c.levels.forEach((level, k) => {
        if (k === 0) return; // the control points themselves are drawn already
        ctx.globalAlpha = 0.55 + (0.45 * k) / Math.max(1, c.levels.length - 1);
        ctx.lineWidth = 1.5 * v.k;
        ctx.beginPath();
        level.forEach((p, i) => {
          const [x, y] = P(p);
          if (i === 0) ctx.moveTo(x, y);
          else ctx.lineTo(x, y);
        });
        ctx.stroke();
        for (const p of level) {
          const [x, y] = P(p);
          ctx.beginPath();
          ctx.arc(x, y, 3.5 * v.k, 0, Math.PI * 2);
          ctx.fill();
        }
      });
      break;
    }
    case "hermite": {
      const [x0, y0] = P(c.p0);
      const [x1, y1] = P(c.p1);
      // Dashed and thin, so the user's vector arrows underneath stay visible.
      ctx.setLineDash([6 * v.k, 4 * v.k]);
      arrow(
        ctx,
        x0,
        y0,
        v.sx(c.p0[0] + c.v0[0]),
        v.sy(c.p0[1] + c.v0[1]),
        ROLE.construction,
        1.75 * v.k,
      );
      arrow(
        ctx,
        x1,
        y1,
        v.sx(c.p1[0] + c.v1[0]),
        v.sy(c.p1[1] + c.v1[1]),
        ROLE.construction,
        1.75 * v.k,
      );
      break;
    }
    case "coons": {
      ctx.setLineDash([4, 4]);
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      c.controls.forEach((p, i) => {
        const [x, y] = P(p);
        if (i === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      });
      ctx.stroke();
      ctx.setLineDash([]);
      for (const p of c.controls) {
        const [x, y] = P(p);
        ctx.beginPath();
        ctx.arc(x, y, 10 * v.k, 0, Math.PI * 2);
        ctx.lineWidth = 2 * v.k;
        ctx.stroke();
      }
      // R(j) and R(j+1) as dots; their names (R0, R1, …) come with the point labels.
      for (const r of [c.r0, c.r1]) {
        const [x, y] = P(r);
        ctx.beginPath();
        ctx.arc(x, y, 5 * v.k, 0, Math.PI * 2);
        ctx.fill();
      }
      break;
    }
  }
  ctx.restore();
  // The tangent at the current point: the derivative itself, true to scale and named, so that at
  // t = 0 of a Hermite arc it is V_j, the arrow the student placed, and at t = 1 it is V_{j+1}.
  const [px, py] = P(ev.point);
  const [tx, ty] = P(tangentTip(ev));
  ctx.save();
  ctx.globalAlpha = 0.8;
  arrow(ctx, px, py, tx, ty, ROLE.construction, 1.5 * v.k);
  ctx.restore();
  const dx = tx - px;
  const dy = ty - py;
  const len = Math.hypot(dx, dy);
  if (len >= 1) {
    const gap = 12 * v.k;
    const name = `${TANGENT_NAME[c.type]}′(t)`;
    labelAt(
      ctx,
      name,
      tx + (dx / len) * gap,
      ty + (dy / len) * gap,
      ROLE.construction,
      th,
      "middle",
      v.k,
    );
  }
}

/**
 * The moving frame at `at`: the osculating circle (dashed) with its centre and radius, and the
 * unit tangent T and normal N as arrows of a fixed length, named.
 */
function drawFrame(ctx: CanvasRenderingContext2D, v: View, at: Xy, f: Frame, th: Theme): void {
  const px = v.sx(at[0]);
  const py = v.sy(at[1]);
  ctx.save();
  ctx.strokeStyle = ROLE.construction;
  ctx.fillStyle = ROLE.construction;
  if (f.centre && f.radius !== null && f.radius * v.scale <= MAX_CIRCLE_PX) {
    // Within the plane: a wide circle would otherwise run over the axes' numbers and the margin.
    ctx.beginPath();
    ctx.rect(v.sx(0), v.sy(PLANE_H), PLANE_W * v.scale, PLANE_H * v.scale);
    ctx.clip();
    const cx = v.sx(f.centre[0]);
    const cy = v.sy(f.centre[1]);
    ctx.globalAlpha = 0.75;
    ctx.lineWidth = 1.5 * v.k;
    ctx.setLineDash([7 * v.k, 5 * v.k]);
    ctx.beginPath();
    ctx.arc(cx, cy, f.radius * v.scale, 0, Math.PI * 2);
    ctx.stroke();
    // The radius, from the point to the centre, and the centre itself.
    ctx.setLineDash([2 * v.k, 4 * v.k]);
    ctx.beginPath();
    ctx.moveTo(px, py);
    ctx.lineTo(cx, cy);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    ctx.beginPath();
    ctx.arc(cx, cy, 4 * v.k, 0, Math.PI * 2);
    ctx.fill();
  }
  ctx.restore();
  // The plane's y is up and the canvas's down: a unit vector (x, y) is drawn as (x, −y).
  const len = FRAME_ARROW_PX * v.k;
  const gap = 12 * v.k;
  for (const [name, u] of [
    ["T", f.tangent],
    ["N", f.normal],
  ] as const) {
    const tx = px + u[0] * len;
    const ty = py - u[1] * len;
    arrow(ctx, px, py, tx, ty, ROLE.construction, 2 * v.k);
    labelAt(ctx, name, tx + u[0] * gap, ty - u[1] * gap, ROLE.construction, th, "middle", v.k);
  }
}

/** The curve function's letter of each construction, as the formula names it. */
const TANGENT_NAME = { hermite: "H", bezier: "B", coons: "C" } as const;

/** Where the tangent arrow at the current point ends: the point plus the derivative, unscaled. */
export function tangentTip(ev: Evaluation): Xy {
  return [ev.point[0] + ev.derivative[0], ev.point[1] + ev.derivative[1]];
}
