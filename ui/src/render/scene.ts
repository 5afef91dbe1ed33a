// Composes the layers onto the visible canvas: grid, plotted curve, points, overlay.

import { mark, timed } from "../marks";
import type { ArcSpan, Replaced } from "../model/sampling";
import { type Box, CurvePainter, drawShaped } from "./curve";
import { drawGrid } from "./grid";
import { Layer } from "./layer";
import { drawOverlay, type OverlayState } from "./overlay";
import { drawPoints, movingBox, type PointsState } from "./points";
import { readTheme, type Theme } from "./theme";
import { View } from "./view";

/** Where the scene reads what to draw. */
export interface SceneSource {
  points(): PointsState;
  /**
   * The samples, the number of the drag move they were sampled for (see `Model.moves`), and
   * which of them replaced the samples of the buffer before (see `Model.replaced`).
   */
  samples(): {
    samples: Float64Array;
    plotted: number;
    ofMove: number;
    replaced: Replaced | null;
    /** While an entry is dragged: the arcs it shapes, which the canvas lights (see `Model.shaped`). */
    shaped: ArcSpan | null;
  };
  overlay(): OverlayState;
}

/** The canvas picture; redraws only the layers that changed. */
export class Scene {
  readonly view = new View();
  private readonly ctx: CanvasRenderingContext2D;
  private readonly grid: Layer;
  private readonly curve: Layer;
  private readonly pts: Layer;
  /** While an entry is dragged: what moves with it, over `pts` holding what stays put. */
  private readonly live: Layer;
  /** The entry whose "still" part `pts` holds, or null when `pts` holds everything. */
  private stillFor: number | null = null;
  private readonly painter = new CurvePainter();
  /** Where the dragged entry's part was drawn last frame (device pixels), while one is dragged. */
  private movedBox: Box | null = null;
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
    this.live = new Layer(doc);
    this.theme = readTheme(doc);
  }

  /**
   * Fits the canvas to `cssW` × `cssH` CSS pixels at `dpr` device pixels per CSS pixel, the plane
   * below a band of `top` pixels kept free for the canvas's messages.
   */
  resize(cssW: number, cssH: number, dpr: number, top = 0): void {
    const pxW = Math.max(1, Math.round(cssW * dpr));
    const pxH = Math.max(1, Math.round(cssH * dpr));
    this.view.resize(cssW, cssH, dpr, undefined, top);
    this.canvas.width = pxW;
    this.canvas.height = pxH;
    for (const l of [this.grid, this.curve, this.pts, this.live]) l.resize(pxW, pxH, dpr);
    this.stillFor = null;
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
    this.stillFor = null;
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

  /**
   * Redraws the points. While an entry is dragged, what stays put is drawn once and only what
   * moves is drawn again on each pointer move: 200 points with their labels take far longer to
   * draw than one frame lasts on a canvas without a GPU.
   */
  private drawPointLayers(): Box | "all" {
    const v = this.view;
    const state = this.source.points();
    const m = state.moving ?? null;
    if (m === null) {
      this.pts.clear();
      drawPoints(this.pts.ctx, v, state, this.theme);
      if (this.stillFor !== null) this.live.clear();
      this.stillFor = null;
      this.canvas.dataset.lit = "";
      this.movedBox = null;
      return "all";
    }
    if (this.stillFor !== m) {
      this.pts.clear();
      drawPoints(this.pts.ctx, v, state, this.theme, "still");
      this.stillFor = m;
    }
    const css = movingBox(v, state);
    let box: Box | null = css && [css[0] * v.dpr, css[1] * v.dpr, css[2] * v.dpr, css[3] * v.dpr];
    this.live.clear();
    // Under the dragged entry, the arcs it shapes, lit: where a move of this point changes the curve.
    const { samples, shaped } = this.source.samples();
    if (box && shaped && samples.length > 0) {
      const lit = drawShaped(this.live.ctx, v, this.painter.geometry(v, samples), shaped);
      box = lit && (union(box, lit) as Box);
    }
    // For tests and the curious: which arcs are lit, "first-last".
    this.canvas.dataset.lit = shaped ? `${shaped.first}-${shaped.last}` : "";
    const changed = (this.movedBox && box && union(this.movedBox, box)) || "all";
    this.movedBox = box;
    drawPoints(this.live.ctx, v, state, this.theme, "moving");
    return changed;
  }

  /** Draws what changed and composes the picture; returns false when nothing changed. */
  frame(): boolean {
    if (!this.needsFrame) return false;
    const v = this.view;
    // What changed since the last frame: while a point is dragged, usually a small box.
    let changed: Box | "all" | null = this.gridDirty || !this.painted ? "all" : null;
    if (this.gridDirty) {
      this.grid.clear();
      timed("scene.grid", () => drawGrid(this.grid.ctx, v, this.theme));
      this.gridDirty = false;
    }
    let curveDrawn = false;
    let ofMove = 0;
    const curveSynced = this.curveDirty;
    if (this.curveDirty) {
      const s = this.source.samples();
      timed("scene.curve", () =>
        this.painter.sync(this.curve.ctx, v, s.samples, s.plotted, s.replaced),
      );
      changed = union(changed, this.painter.changed);
      const total = Math.floor(s.samples.length / 4);
      curveDrawn = total > 0 && s.plotted === total;
      ofMove = s.ofMove;
      this.curveDirty = false;
    }
    // The lit arcs follow the curve: a drag's re-plot may come a frame after the point moved.
    if (this.stillFor !== null && curveSynced) this.pointsDirty = true;
    if (this.pointsDirty) {
      const p = timed("scene.points", () => this.drawPointLayers());
      changed = union(changed, p);
      this.pointsDirty = false;
    }
    const overlay = this.source.overlay();
    // The overlay is drawn over the composed picture: only a whole picture can take it.
    if (overlay.current || overlay.construction || overlay.marks || this.stillFor === null)
      changed = "all";
    // For the end-to-end tests: a whole picture on every frame, to compare with the boxed one.
    if ((globalThis as { curvelabWholeFrames?: boolean }).curvelabWholeFrames) changed = "all";
    const ctx = this.ctx;
    timed("scene.compose", () => {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      const layers = [this.grid, this.curve, this.pts];
      if (this.stillFor !== null) layers.push(this.live);
      // Cleared first: the picture is its layers alone, whatever was composed there before (the
      // plane's last row of pixels is only partly covered, and would darken with each compose).
      if (changed === "all") {
        ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
        for (const l of layers) ctx.drawImage(l.canvas, 0, 0);
        return;
      }
      if (changed === null) return;
      // Only the changed box: the rest of the canvas already shows the same picture.
      const { width, height } = this.canvas;
      const x0 = Math.max(0, Math.floor(changed[0]));
      const y0 = Math.max(0, Math.floor(changed[1]));
      const x1 = Math.min(width, Math.ceil(changed[2]));
      const y1 = Math.min(height, Math.ceil(changed[3]));
      if (x1 <= x0 || y1 <= y0) return;
      const w = x1 - x0;
      const h = y1 - y0;
      ctx.clearRect(x0, y0, w, h);
      for (const l of layers) ctx.drawImage(l.canvas, x0, y0, w, h, x0, y0, w, h);
    });
    ctx.setTransform(v.dpr, 0, 0, v.dpr, 0, 0);
    timed("scene.overlay", () => drawOverlay(ctx, v, overlay, this.theme));
    this.overlayDirty = false;
    if (!this.painted) {
      this.painted = true;
      mark("first-frame");
    }
    // For the drag benchmark: which pointer move the curve now on the canvas answers.
    if (curveDrawn) mark("curve-drawn", undefined, ofMove);
    return true;
  }
}

/** The smallest box holding both; "all" holds everything, null nothing. */
function union(a: Box | "all" | null, b: Box | "all" | null): Box | "all" | null {
  if (a === "all" || b === "all") return "all";
  if (a === null) return b;
  if (b === null) return a;
  return [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[2], b[2]), Math.max(a[3], b[3])];
}
