// A one-colour coverage layer drawn in script: anti-aliased lines and dots by distance.
//
// The plotted curve can be 100 000 dots joined by a line. A 2D canvas without a GPU (WebKitGTK
// on a plain X server, many lab machines) fills 20 000 arcs in hundreds of milliseconds, far too
// slow to re-plot a dragged 200-point Coons curve on every pointer move. Here every piece only
// touches the few pixels around it: coverage max(0, min(1, r + ½ − d)) for a pixel whose centre
// is d from the piece, the larger value kept where pieces overlap, then one colour blended in
// and put on the canvas at once, only in the rectangle that changed.

/** An RGB colour from "#rrggbb". */
export function parseHex(hex: string): [number, number, number] {
  const m = /^#([0-9a-f]{6})$/i.exec(hex.trim());
  const n = m ? Number.parseInt(m[1] as string, 16) : 0;
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

/** Coverage of one colour over a transparent picture of `width` × `height` device pixels. */
export class Ink {
  readonly width: number;
  readonly height: number;
  private readonly cover: Float32Array;
  private readonly rgb: [number, number, number];
  // The rectangle touched since the last `flush` (device pixels, inclusive-exclusive).
  private x0 = Number.POSITIVE_INFINITY;
  private y0 = Number.POSITIVE_INFINITY;
  private x1 = 0;
  private y1 = 0;
  private cleared = false;
  // Drawing is limited to this rectangle (device pixels, inclusive-exclusive).
  private cx0 = 0;
  private cy0 = 0;
  private cx1: number;
  private cy1: number;

  constructor(width: number, height: number, color: string) {
    this.width = Math.max(1, Math.floor(width));
    this.height = Math.max(1, Math.floor(height));
    this.cover = new Float32Array(this.width * this.height);
    this.rgb = parseHex(color);
    this.cx1 = this.width;
    this.cy1 = this.height;
  }

  /**
   * Empties the rectangle [x0, x1) × [y0, y1) and limits drawing to it until `unclip`, so that
   * what crosses its edges is redrawn inside only and the pixels outside stay as they are.
   */
  clipAndClear(x0: number, y0: number, x1: number, y1: number): void {
    this.cx0 = Math.max(0, Math.floor(x0));
    this.cy0 = Math.max(0, Math.floor(y0));
    this.cx1 = Math.min(this.width, Math.ceil(x1));
    this.cy1 = Math.min(this.height, Math.ceil(y1));
    if (this.cx0 >= this.cx1 || this.cy0 >= this.cy1) return;
    for (let y = this.cy0; y < this.cy1; y++)
      this.cover.fill(0, y * this.width + this.cx0, y * this.width + this.cx1);
    this.touch(this.cx0, this.cy0, this.cx1, this.cy1);
  }

  /** Drawing reaches the whole picture again. */
  unclip(): void {
    this.cx0 = this.cy0 = 0;
    this.cx1 = this.width;
    this.cy1 = this.height;
  }

  /** Empties the picture. */
  clear(): void {
    this.unclip();
    this.cover.fill(0);
    this.cleared = true;
    this.x0 = this.y0 = Number.POSITIVE_INFINITY;
    this.x1 = this.y1 = 0;
  }

  /** The coverage at pixel (x, y), 0…1 (for tests). */
  at(x: number, y: number): number {
    if (x < 0 || y < 0 || x >= this.width || y >= this.height) return 0;
    return this.cover[y * this.width + x] ?? 0;
  }

  /** A segment from (ax, ay) to (bx, by), `w` pixels wide. */
  line(ax: number, ay: number, bx: number, by: number, w: number): void {
    const h = w / 2 + 0.5;
    const ix0 = Math.max(this.cx0, Math.floor(Math.min(ax, bx) - h));
    const iy0 = Math.max(this.cy0, Math.floor(Math.min(ay, by) - h));
    const ix1 = Math.min(this.cx1, Math.ceil(Math.max(ax, bx) + h));
    const iy1 = Math.min(this.cy1, Math.ceil(Math.max(ay, by) + h));
    if (ix0 >= ix1 || iy0 >= iy1) return;
    const dx = bx - ax;
    const dy = by - ay;
    const len2 = dx * dx + dy * dy;
    const inv = len2 > 0 ? 1 / len2 : 0;
    const c = this.cover;
    const W = this.width;
    for (let y = iy0; y < iy1; y++) {
      const py = y + 0.5 - ay;
      for (let x = ix0; x < ix1; x++) {
        const px = x + 0.5 - ax;
        let u = (px * dx + py * dy) * inv;
        u = Math.max(0, Math.min(u, 1));
        const ex = px - u * dx;
        const ey = py - u * dy;
        const a = h - Math.sqrt(ex * ex + ey * ey);
        if (a <= 0) continue;
        const i = y * W + x;
        const v = Math.min(a, 1);
        if (v > (c[i] as number)) c[i] = v;
      }
    }
    this.touch(ix0, iy0, ix1, iy1);
  }

  /** A filled disc of radius `r` pixels at (cx, cy). */
  dot(cx: number, cy: number, r: number): void {
    const h = r + 0.5;
    const ix0 = Math.max(this.cx0, Math.floor(cx - h));
    const iy0 = Math.max(this.cy0, Math.floor(cy - h));
    const ix1 = Math.min(this.cx1, Math.ceil(cx + h));
    const iy1 = Math.min(this.cy1, Math.ceil(cy + h));
    if (ix0 >= ix1 || iy0 >= iy1) return;
    const c = this.cover;
    const W = this.width;
    for (let y = iy0; y < iy1; y++) {
      const ey = y + 0.5 - cy;
      for (let x = ix0; x < ix1; x++) {
        const ex = x + 0.5 - cx;
        const a = h - Math.sqrt(ex * ex + ey * ey);
        if (a <= 0) continue;
        const i = y * W + x;
        const v = Math.min(a, 1);
        if (v > (c[i] as number)) c[i] = v;
      }
    }
    this.touch(ix0, iy0, ix1, iy1);
  }

  /** Puts what changed since the last flush onto `ctx` (whose canvas has this size). */
  flush(ctx: CanvasRenderingContext2D): void {
    let { x0, y0, x1, y1 } = this;
    if (this.cleared) {
      x0 = y0 = 0;
      x1 = this.width;
      y1 = this.height;
    }
    if (x0 >= x1 || y0 >= y1) return;
    const w = x1 - x0;
    const h = y1 - y0;
    const img = ctx.createImageData(w, h);
    const out = img.data;
    const [r, g, b] = this.rgb;
    const c = this.cover;
    const W = this.width;
    let o = 0;
    for (let y = y0; y < y1; y++) {
      let i = y * W + x0;
      for (let x = 0; x < w; x++, i++, o += 4) {
        const a = c[i] as number;
        if (a === 0) continue;
        out[o] = r;
        out[o + 1] = g;
        out[o + 2] = b;
        out[o + 3] = a * 255 + 0.5;
      }
    }
    ctx.putImageData(img, x0, y0);
    this.cleared = false;
    this.x0 = this.y0 = Number.POSITIVE_INFINITY;
    this.x1 = this.y1 = 0;
  }

  private touch(ax: number, ay: number, bx: number, by: number): void {
    if (ax < this.x0) this.x0 = ax;
    if (ay < this.y0) this.y0 = ay;
    if (bx > this.x1) this.x1 = bx;
    if (by > this.y1) this.y1 = by;
  }
}
