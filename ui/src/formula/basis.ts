// The basis functions over a grid of t, asked of the core one t at a time and cached per curve.
import type { CurveId, CurveSettings, Evaluation, Xy } from "../api";

/** How many intervals the plot's t grid has (GRID + 1 values of t). */
export const GRID = 50;

/** Evaluates one arc at t (api.evalCurve, or a fake in tests). */
export type Evaluate = (
  curve: CurveId,
  points: Xy[],
  arc: number,
  t: number,
  settings?: CurveSettings,
) => Promise<Evaluation>;

/** basis[k][i]: function i at t = k / GRID. */
export type BasisTable = number[][];

/**
 * Samples the basis functions of a curve type on the t grid. The functions depend only on the
 * type and the Bézier degree, so the table is cached under that key; the points only have to
 * make a valid curve.
 */
export class BasisSampler {
  private readonly cache = new Map<string, Promise<BasisTable>>();

  constructor(private readonly evaluate: Evaluate) {}

  /**
   * The cache key: one table per Bézier degree, one per tension of Catmull-Rom, one per T, B, C
   * of Kochanek–Bartels, one per other family.
   */
  static key(curve: CurveId, points: number, settings?: CurveSettings): string {
    if (curve.startsWith("bezier")) return `bezier:${points - 1}`;
    if (curve.startsWith("catmull-rom")) return `catmull-rom:${settings?.tension ?? 0}`;
    if (curve.startsWith("kochanek-bartels"))
      return `kochanek-bartels:${settings?.tension ?? 0}:${settings?.bias ?? 0}:${settings?.continuity ?? 0}`;
    return curve.split("-")[0] ?? curve;
  }

  /**
   * The table for `curve` whose Bézier degree is `degree` (ignored for the other families).
   * The functions do not depend on the points, so it evaluates a stand-in curve of the same
   * family: one Hermite or Coons arc, or a Bézier curve of that degree.
   */
  tableFor(curve: CurveId, degree: number, settings?: CurveSettings): Promise<BasisTable> | null {
    if (curve.startsWith("catmull-rom") || curve.startsWith("kochanek-bartels")) {
      // An inner arc (arc 1) of evenly spaced points: there the weights are the cardinal
      // functions of τ for every α (the knot intervals are equal); uneven points and the end
      // arcs have their own, which the live numbers and the weights panel show. Kochanek–Bartels
      // is uniform: its inner arcs' functions are those of T, B and C whatever the points.
      const pts = Array.from({ length: 5 }, (_, i) => [i, 0] as Xy);
      return this.table(curve, pts, 1, settings);
    }
    // A natural spline's arc is a Hermite arc with the tangents D_j: the same four functions.
    if (curve.startsWith("natural"))
      return this.table("natural-n", [
        [0, 0],
        [1, 0],
        [2, 0],
      ]);
    if (curve.startsWith("hermite"))
      return this.table("hermite-n", [
        [0, 0],
        [1, 0],
        [2, 0],
        [3, 0],
      ]);
    if (curve.startsWith("coons"))
      return this.table("coons-n", [
        [0, 0],
        [1, 0],
        [2, 0],
        [3, 0],
      ]);
    if (!Number.isInteger(degree) || degree < 1) return null;
    const pts = Array.from({ length: degree + 1 }, (_, i) => [i, 0] as Xy);
    return this.table(degree <= 3 ? (`bezier-${degree}` as CurveId) : "bezier-n", pts);
  }

  /** The table for `curve` with these placed points, on `arc` (arc 0 unless given). */
  table(curve: CurveId, points: Xy[], arc = 0, settings?: CurveSettings): Promise<BasisTable> {
    const key = BasisSampler.key(curve, points.length, settings);
    let found = this.cache.get(key);
    if (!found) {
      found = this.sample(curve, points, arc, settings).catch((e: unknown) => {
        this.cache.delete(key);
        throw e;
      });
      this.cache.set(key, found);
    }
    return found;
  }

  private async sample(
    curve: CurveId,
    points: Xy[],
    arc: number,
    settings?: CurveSettings,
  ): Promise<BasisTable> {
    const ts = Array.from({ length: GRID + 1 }, (_, k) => (k === GRID ? 1 : k / GRID));
    const evs = await Promise.all(ts.map((t) => this.evaluate(curve, points, arc, t, settings)));
    // A Catmull-Rom or Kochanek–Bartels arc's functions are the weights of its four points (its
    // `basis` is the Hermite form the formula writes it in).
    const local = curve.startsWith("catmull-rom") || curve.startsWith("kochanek-bartels");
    return evs.map((e) => (local ? e.weights : e.basis));
  }
}
