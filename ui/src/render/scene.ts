// Composes the layers onto the visible canvas: grid, plotted curve, points, overlay.
import { CurvePainter } from "./curve";
import { drawGrid } from "./grid";
import { Layer } from "./layer";
import { drawOverlay, type OverlayState } from "./overlay";
import { drawPoints, type PointsState } from "./points";
import { readTheme, type Theme } from "./theme";
import { View } from "./view";

/** Where the scene reads what to draw. */
export interface SceneSource {
  points(): PointsState;
  samples(): { samples: Float64Array; plotted: number };
  overlay(): OverlayState;
}

/** The canvas picture; redraws only the layers that changed. */
export class Scene {
  readonly view = new View();
  private readonly ctx: CanvasRenderingContext2D;
  private readonly grid: Layer;
  private readonly curve: Layer;
  private readonly pts: Layer;
  private readonly painter = new CurvePainter();
  private theme: Theme;
  private gridDirty = true;
  private pointsDirty = true;
  private overlayDirty = true;
  private curveDirty = true;
  private painted = false;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly source: SceneSource,
  ) {
    const ctx = canvas.getContext("2d");
    if (!ctx) throw new Error("This system cannot draw on a canvas.");
    this.ctx = ctx;
    const doc = canvas.ownerDocument;
    this.grid = new Layer(doc);
    this.curve = new Layer(doc);
    this.pts = new Layer(doc);
    this.theme = readTheme(doc);
  }

  /** Fits the canvas to `cssW` × `cssH` CSS pixels at `dpr` device pixels per CSS pixel. */
  resize(cssW: number, cssH: number, dpr: number): void {
    const pxW = Math.max(1, Math.round(cssW * dpr));
    const pxH = Math.max(1, Math.round(cssH * dpr));
    this.view.resize(cssW, cssH, dpr);
    this.canvas.width = pxW;
    this.canvas.height = pxH;
    for (const l of [this.grid, this.curve, this.pts]) l.resize(pxW, pxH, dpr);
    this.painter.invalidate();
    this.gridDirty = this.pointsDirty = this.overlayDirty = this.curveDirty = true;
    // For tests: page x = canvas left + ox + x·scale, page y = canvas top + oy + (700 − y)·scale.
    const d = this.canvas.dataset;
    d.ox = String(this.view.ox);
    d.oy = String(this.view.oy);
    d.scale = String(this.view.scale);
  }

  /** Reads the theme again (the system switched light/dark). */
  themeChanged(): void {
    this.theme = readTheme(this.canvas.ownerDocument);
    this.painter.invalidate();
    this.curve.clear();
    this.gridDirty = this.pointsDirty = this.overlayDirty = this.curveDirty = true;
  }

  /** The points changed. */
  invalidatePoints(): void {
    this.pointsDirty = true;
  }

  /** Samples or the plotted count changed. */
  invalidateCurve(): void {
    this.curveDirty = true;
  }

  /** The current sample or the construction changed. */
  invalidateOverlay(): void {
    this.overlayDirty = true;
  }

  /** True when the next frame has something to draw. */
  get needsFrame(): boolean {
    return this.gridDirty || this.pointsDirty || this.overlayDirty || this.curveDirty;
  }

  /** Draws what changed and composes the picture; returns false when nothing changed. */
  frame(): boolean {
    if (!this.needsFrame) return false;
    const v = this.view;
    if (this.gridDirty) {
      this.grid.clear();
      drawGrid(this.grid.ctx, v, this.theme);
      this.gridDirty = false;
    }
    let curveDrawn = false;
    if (this.curveDirty) {
      const s = this.source.samples();
      this.painter.sync(this.curve.ctx, v, s.samples, s.plotted);
      const total = Math.floor(s.samples.length / 4);
      curveDrawn = total > 0 && s.plotted === total;
      this.curveDirty = false;
    }
    if (this.pointsDirty) {
      this.pts.clear();
      drawPoints(this.pts.ctx, v, this.source.points(), this.theme);
      this.pointsDirty = false;
    }
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.grid.canvas, 0, 0);
    ctx.drawImage(this.curve.canvas, 0, 0);
    ctx.drawImage(this.pts.canvas, 0, 0);
    ctx.setTransform(v.dpr, 0, 0, v.dpr, 0, 0);
    drawOverlay(ctx, v, this.source.overlay(), this.theme);
    this.overlayDirty = false;
    if (!this.painted) {
      this.painted = true;
      performance.mark("first-frame");
    }
    if (curveDrawn) performance.mark("curve-drawn");
    return true;
  }
}
