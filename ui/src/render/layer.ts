// An offscreen canvas the size of the visible one, drawn in CSS pixels at device resolution.

/** One offscreen layer of the scene. */
export class Layer {
  readonly canvas: HTMLCanvasElement;
  readonly ctx: CanvasRenderingContext2D;

  constructor(doc: Document) {
    this.canvas = doc.createElement("canvas");
    const ctx = this.canvas.getContext("2d");
    if (!ctx) throw new Error("This system cannot draw on a canvas.");
    this.ctx = ctx;
  }

  /** Sizes the backing store and sets the CSS-pixel transform; clears it. */
  resize(pxW: number, pxH: number, dpr: number): void {
    this.canvas.width = pxW;
    this.canvas.height = pxH;
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  }

  /** Clears the whole layer. */
  clear(): void {
    this.ctx.save();
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.ctx.restore();
  }
}
