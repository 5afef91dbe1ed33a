// What the model needs from the core: api.ts satisfies it, tests pass a fake.
import type {
  ArcSampling,
  Converted,
  CurveId,
  CurveSettings,
  Elevated,
  Evaluation,
  Xy,
} from "../api";

/** The core's curve services, as the model uses them. */
export interface Backend {
  /** Flat [arc, t, x, y] quadruples of every sample, arcs in order. */
  /** Every sample; with `moved`, only those of the arcs that entry shapes. */
  sampleCurve(
    curve: CurveId,
    points: Xy[],
    arcs: ArcSampling[],
    moved?: number,
    settings?: CurveSettings,
  ): Promise<Float64Array>;
  /**
   * `sampleCurve` answered at once, in the page, or null when it cannot be (then `sampleCurve`
   * answers): what a drag re-plots with once per frame.
   */
  sampleCurveNow(
    curve: CurveId,
    points: Xy[],
    arcs: ArcSampling[],
    moved?: number,
    settings?: CurveSettings,
  ): Float64Array | null;
  /** from, from+step, … ending at exactly 1. */
  stepTs(from: number, step: number): Promise<number[]>;
  /** One arc evaluated at t with its construction. */
  evalCurve(
    curve: CurveId,
    points: Xy[],
    arc: number,
    t: number,
    settings?: CurveSettings,
  ): Promise<Evaluation>;
  /** The same Bézier curve one degree higher. */
  elevateCurve(curve: CurveId, points: Xy[]): Promise<Elevated>;
  /** The piece `keep` of the Bézier curve cut at `t`, as a Bézier curve of its own. */
  splitCurve(curve: CurveId, points: Xy[], t: number, keep: "first" | "second"): Promise<Elevated>;
  /** The same curve in type `to`, where that is exact (the same curve, other control points). */
  convertCurve(
    curve: CurveId,
    points: Xy[],
    to: CurveId,
    settings?: CurveSettings,
  ): Promise<Converted>;
}
