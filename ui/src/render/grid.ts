// The background: the plane, a light grid every 50 units, axes with labels every 100.
import { font, type Theme } from "./theme";
import { PLANE_H, PLANE_W, type View } from "./view";

/** Draws the background layer. `ctx` is in CSS pixels. */
export function drawGrid(ctx: CanvasRenderingContext2D, v: View, th: Theme): void {
  ctx.fillStyle = th.bg;
  ctx.fillRect(0, 0, v.cssW, v.cssH);
  ctx.fillStyle = th.plane;
  ctx.fillRect(v.sx(0), v.sy(PLANE_H), PLANE_W * v.scale, PLANE_H * v.scale);

  const line = (x0: number, y0: number, x1: number, y1: number) => {
    ctx.moveTo(Math.round(x0) + 0.5, Math.round(y0) + 0.5);
    ctx.lineTo(Math.round(x1) + 0.5, Math.round(y1) + 0.5);
  };
  ctx.lineWidth = 1;
  for (const [step, color] of [
    [50, th.gridMinor],
    [100, th.gridMajor],
  ] as const) {
    ctx.beginPath();
    ctx.strokeStyle = color;
    for (let x = step; x < PLANE_W; x += step) line(v.sx(x), v.sy(0), v.sx(x), v.sy(PLANE_H));
    for (let y = step; y < PLANE_H; y += step) line(v.sx(0), v.sy(y), v.sx(PLANE_W), v.sy(y));
    ctx.stroke();
  }

  ctx.beginPath();
  ctx.strokeStyle = th.axis;
  ctx.lineWidth = 1.5;
  ctx.rect(v.sx(0), v.sy(PLANE_H), PLANE_W * v.scale, PLANE_H * v.scale);
  ctx.stroke();

  const size = Math.max(12, Math.min(14, 12 * v.scale + 3)) * v.k;
  ctx.font = font(size, 400);
  ctx.fillStyle = th.axis;
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  const every = v.scale < 0.45 ? 200 : 100;
  for (let x = 0; x <= PLANE_W; x += every) ctx.fillText(String(x), v.sx(x), v.sy(0) + 5);
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (let y = 0; y <= PLANE_H; y += every) ctx.fillText(String(y), v.sx(0) - 5, v.sy(y));
}
