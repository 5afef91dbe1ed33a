// Draws an exercise: the given elements, the student's answer and, after checking, both curves.
import type { Xy } from "../api";
import { drawGrid } from "../render/grid";
import { font, ROLE, type Theme } from "../render/theme";
import type { View } from "../render/view";

/** The answer's colour (the solution keeps the curve colour). */
export const ANSWER = "#1a7f37";

/** What one frame of exercise mode shows. */
export interface ExerciseFrame {
  /** Points shown as given, with their labels. */
  given: { p: Xy; label: string }[];
  /** Hermite vectors shown as given: from the point to the tip. */
  givenVectors: { from: Xy; to: Xy; label: string }[];
  /** The solution's curve as a polyline, when it is shown. */
  keyCurve: Xy[] | null;
  /** The points where the arcs join, with their labels (Coons R(0), R(1), …), when shown. */
  joints: { p: Xy; label: string }[];
  /** The answer's placed points with their labels, and Hermite vectors drawn from their point. */
  answer: { p: Xy; label: string; from?: Xy }[];
  /** The sketch being drawn, or drawn. */
  sketch: Xy[];
  /** The answer's curve after checking. */
  answerCurve: Xy[] | null;
  /** The solution's hidden points when "Show solution" is on. */
  solution: { p: Xy; label: string; from?: Xy }[];
}

/** Draws `f` on `ctx` (CSS pixels). */
export function drawExercise(
  ctx: CanvasRenderingContext2D,
  v: View,
  th: Theme,
  f: ExerciseFrame,
): void {
  drawGrid(ctx, v, th);
  const k = v.k;
  const poly = (pts: Xy[], color: string, width: number, dash: number[] = []) => {
    if (pts.length < 2) return;
    ctx.beginPath();
    ctx.setLineDash(dash);
    ctx.strokeStyle = color;
    ctx.lineWidth = width * k;
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    pts.forEach(([x, y], i) => {
      if (i === 0) ctx.moveTo(v.sx(x), v.sy(y));
      else ctx.lineTo(v.sx(x), v.sy(y));
    });
    ctx.stroke();
    ctx.setLineDash([]);
  };
  const label = (p: Xy, text: string, color: string) => {
    ctx.font = font(13 * k, 600);
    ctx.lineWidth = 3;
    ctx.strokeStyle = th.halo;
    ctx.fillStyle = color;
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.strokeText(text, v.sx(p[0]) + 8 * k, v.sy(p[1]) - 6 * k);
    ctx.fillText(text, v.sx(p[0]) + 8 * k, v.sy(p[1]) - 6 * k);
  };
  const dot = (p: Xy, color: string, r: number, hollow = false) => {
    ctx.beginPath();
    ctx.arc(v.sx(p[0]), v.sy(p[1]), r * k, 0, 2 * Math.PI);
    if (hollow) {
      ctx.lineWidth = 2.5 * k;
      ctx.strokeStyle = color;
      ctx.stroke();
    } else {
      ctx.fillStyle = color;
      ctx.fill();
    }
  };
  const arrow = (from: Xy, to: Xy, color: string, dash: number[] = []) => {
    const [x0, y0, x1, y1] = [v.sx(from[0]), v.sy(from[1]), v.sx(to[0]), v.sy(to[1])];
    ctx.beginPath();
    ctx.setLineDash(dash);
    ctx.strokeStyle = color;
    ctx.lineWidth = 2 * k;
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    ctx.setLineDash([]);
    const a = Math.atan2(y1 - y0, x1 - x0);
    const h = 11 * k;
    ctx.beginPath();
    ctx.fillStyle = color;
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - h * Math.cos(a - 0.4), y1 - h * Math.sin(a - 0.4));
    ctx.lineTo(x1 - h * Math.cos(a + 0.4), y1 - h * Math.sin(a + 0.4));
    ctx.closePath();
    ctx.fill();
  };
  const placed = (
    items: { p: Xy; label: string; from?: Xy }[],
    color: string,
    dash: number[] = [],
  ) => {
    for (const it of items) {
      if (it.from) arrow(it.from, it.p, color, dash);
      else dot(it.p, color, 6, dash.length > 0);
      label(it.p, it.label, color);
    }
  };

  if (f.keyCurve) poly(f.keyCurve, ROLE.curve, 3);
  if (f.answerCurve) poly(f.answerCurve, ANSWER, 2.5, [8, 5]);
  poly(f.sketch, ANSWER, 2.5);
  for (const g of f.givenVectors) {
    arrow(g.from, g.to, ROLE.vector);
    label(g.to, g.label, ROLE.vector);
  }
  for (const g of f.given) {
    dot(g.p, ROLE.point, 6);
    label(g.p, g.label, ROLE.point);
  }
  for (const j of f.joints) {
    dot(j.p, ROLE.construction, 7, true);
    label(j.p, j.label, ROLE.construction);
  }
  placed(f.solution, ROLE.curve, [6, 4]);
  placed(f.answer, ANSWER);
}

/** The polyline of a flat `[arc, t, x, y, …]` sample buffer. */
export function polylineOf(samples: Float64Array): Xy[] {
  const out: Xy[] = [];
  for (let i = 0; i + 3 < samples.length; i += 4)
    out.push([samples[i + 2] as number, samples[i + 3] as number]);
  return out;
}
