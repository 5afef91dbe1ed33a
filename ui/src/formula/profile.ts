// The speed and curvature plot: |C′(t)| and κ(t) along the whole curve, arc after arc, with a
// marker at the current point. The values are the core's (`profile_curve`); this only draws them.
import type { Profile } from "../api";
import { ROLE } from "../roles.gen";
import { CONTINUITY_MARK } from "./joins";
import { fitCanvas, type PlotTheme } from "./plot";

/** Where the marker stands: arc j at t. */
export interface ProfileAt {
  arc: number;
  t: number;
}

/**
 * The κ the plot's half reaches: the largest |κ| but for the sharpest few percent of the
 * values, so that the spike at a near-cusp does not flatten the rest (what passes it is drawn at
 * the edge).
 */
export function curvatureScale(profile: Profile): number {
  const all: number[] = [];
  for (const a of profile.arcs) for (const k of a.curvature) if (k !== null) all.push(Math.abs(k));
  if (all.length === 0) return 1;
  all.sort((x, y) => x - y);
  const robust = all[Math.min(all.length - 1, Math.floor(all.length * 0.97))] ?? 0;
  return robust > 0 ? robust * 1.1 : 1;
}

/** Draws `profile` into `canvas`: the speed above, the signed curvature below its zero line. */
export function drawProfile(
  canvas: HTMLCanvasElement,
  profile: Profile,
  at: ProfileAt | null,
  labels: { speed: string; curvature: string },
  theme: PlotTheme,
): void {
  const fitted = fitCanvas(canvas, 150);
  if (!fitted) return;
  const { ctx, w, h } = fitted;
  const arcs = Math.max(profile.arcs.length, 1);
  const [left, right, gap] = [26, 8, 10];
  const half = (h - gap - 6) / 2;
  const pw = w - left - right;
  // x: arc j occupies the j-th of `arcs` equal parts; t runs across it.
  const sx = (arc: number, t: number) => left + ((arc + t) / arcs) * pw;
  const speedY = (v: number) => 4 + half * (1 - v / (profile.maxSpeed || 1));
  const kScale = curvatureScale(profile);
  const zero = 4 + half + gap + half / 2;
  const kY = (k: number) => zero - (Math.max(-1, Math.min(1, k / kScale)) * half) / 2;

  ctx.font = "12px system-ui, sans-serif";
  ctx.strokeStyle = theme.grid;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(left, speedY(0));
  ctx.lineTo(left + pw, speedY(0));
  ctx.moveTo(left, zero);
  ctx.lineTo(left + pw, zero);
  // The joins between arcs, when they are few enough to tell apart.
  if (arcs > 1 && arcs <= 40)
    for (let j = 1; j < arcs; j++) {
      ctx.moveTo(sx(j, 0), 4);
      ctx.lineTo(sx(j, 0), h - 2);
    }
  ctx.stroke();
  ctx.fillStyle = theme.text;
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  ctx.fillText("0", left - 4, speedY(0));
  ctx.fillText("0", left - 4, zero);
  ctx.textAlign = "left";
  ctx.textBaseline = "top";
  ctx.fillText(labels.speed, left + 4, 4);
  ctx.fillText(labels.curvature, left + 4, 4 + half + gap);
  // Each join's continuity above its line, while there is room to read them.
  if (profile.joins.length > 0 && profile.joins.length <= 12) {
    ctx.textAlign = "center";
    ctx.textBaseline = "bottom";
    for (const j of profile.joins)
      ctx.fillText(CONTINUITY_MARK[j.continuity], sx(j.arc + 1, 0), 4 + half + gap - 1);
  }

  const line = (value: (a: number, k: number) => number | null, color: string) => {
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    profile.arcs.forEach((a, j) => {
      let pen = false;
      a.ts.forEach((t, k) => {
        const v = value(j, k);
        if (v === null) {
          pen = false;
          return;
        }
        if (pen) ctx.lineTo(sx(j, t), v);
        else ctx.moveTo(sx(j, t), v);
        pen = true;
      });
    });
    ctx.stroke();
  };
  line((j, k) => speedY(profile.arcs[j]?.speed[k] ?? 0), ROLE.curve);
  line((j, k) => {
    const c = profile.arcs[j]?.curvature[k];
    return c === null || c === undefined ? null : kY(c);
  }, ROLE.construction);

  if (at) {
    const x = sx(at.arc, at.t);
    ctx.strokeStyle = theme.marker;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo(x, 4);
    ctx.lineTo(x, h - 2);
    ctx.stroke();
    ctx.setLineDash([]);
  }
}
