// A fake core for the model's tests: the same KindInfo as the real one, straight-line "curves".
import type {
  ArcSampling,
  Converted,
  CurveId,
  CurveSettings,
  Elevated,
  Evaluation,
  KindInfo,
  Xy,
} from "../api";
import type { Backend } from "./backend";
import kindsJson from "./curve-kinds.json?raw";
import { arcCount, entriesPerPoint, kindById } from "./kinds";
import { Model } from "./project";

/**
 * The ten kinds as the core describes them: its `curve_kinds` reply, checked in by a test of the
 * protocol crate (`curve-kinds.json`), so that this fake cannot drift from the real core.
 */
export const KINDS: KindInfo[] = JSON.parse(kindsJson);

/**
 * The t values of one arc, as the core makes them; evenly along the length is evenly in t here,
 * where every arc is a straight line run at one speed.
 */
export function tsOf(a: ArcSampling): number[] {
  if ("ts" in a) return a.ts;
  const step = "even" in a ? a.even : a.step;
  const out: number[] = [];
  for (let k = 0; k * step < 1 - 1e-12; k++) out.push(k * step);
  out.push(1);
  return out;
}

/** A backend that records its calls; arc j runs straight from entry j to entry j+1. */
export class FakeBackend implements Backend {
  calls: {
    curve: CurveId;
    points: Xy[];
    arcs: ArcSampling[];
    moved?: number;
    settings?: CurveSettings;
  }[] = [];
  stepCalls: [number, number][] = [];
  fail: string | null = null;

  /** Whether `sampleCurveNow` answers, as the page's core does once loaded. */
  now = false;
  /** How many of `calls` `sampleCurveNow` answered. */
  nowCalls = 0;

  async sampleCurve(
    curve: CurveId,
    points: Xy[],
    arcs: ArcSampling[],
    moved?: number,
    settings?: CurveSettings,
  ): Promise<Float64Array> {
    this.calls.push(curveCall(curve, points, arcs, moved, settings));
    if (this.fail) throw { kind: "invalid-input", message: this.fail };
    return this.samplesOf(curve, points, arcs, moved);
  }

  sampleCurveNow(
    curve: CurveId,
    points: Xy[],
    arcs: ArcSampling[],
    moved?: number,
    settings?: CurveSettings,
  ): Float64Array | null {
    if (!this.now || this.fail) return null;
    this.nowCalls++;
    this.calls.push(curveCall(curve, points, arcs, moved, settings));
    return this.samplesOf(curve, points, arcs, moved);
  }

  private samplesOf(
    curve: CurveId,
    points: Xy[],
    arcs: ArcSampling[],
    moved?: number,
  ): Float64Array {
    const kind = kindById(KINDS, curve);
    const per = entriesPerPoint(kind);
    const n = arcCount(kind, points.length / per);
    const out: number[] = [];
    for (let j = 0; j < n; j++) {
      // This fake's arc j runs from entry j to entry j + 1.
      if (moved !== undefined && (j < moved - 1 || j > moved)) continue;
      const a = arcs[Math.min(j, arcs.length - 1)] ?? { step: 0.01 };
      const p = points[j] ?? [0, 0];
      const q = points[j + 1] ?? p;
      for (const t of tsOf(a)) out.push(j, t, p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t);
    }
    return new Float64Array(out);
  }

  async stepTs(from: number, step: number): Promise<number[]> {
    this.stepCalls.push([from, step]);
    const out: number[] = [];
    for (let k = 0; from + k * step < 1 - 1e-12; k++) out.push(from + k * step);
    out.push(1);
    return out;
  }

  /** Degree elevation by the textbook rule, as the core does it. */
  async elevateCurve(_curve: CurveId, points: Xy[]): Promise<Elevated> {
    const n = points.length - 1;
    const out: Xy[] = points.map((p, i) => {
      const a = points[i - 1] ?? p;
      const w = i / (n + 1);
      return [w * a[0] + (1 - w) * p[0], w * a[1] + (1 - w) * p[1]];
    });
    out.push(points[n] ?? [0, 0]);
    return { curve: n + 2 <= 4 ? (`bezier-${n + 1}` as CurveId) : "bezier-n", points: out };
  }

  /** de Casteljau's cut, as the core does it: the outer edges of the construction at t. */
  async splitCurve(
    curve: CurveId,
    points: Xy[],
    t: number,
    keep: "first" | "second",
  ): Promise<Elevated> {
    const levels: Xy[][] = [points];
    for (let k = 1; k < points.length; k++) {
      const prev = levels[k - 1] ?? [];
      levels.push(
        prev.slice(1).map((q, i) => {
          const p = prev[i] ?? q;
          return [(1 - t) * p[0] + t * q[0], (1 - t) * p[1] + t * q[1]];
        }),
      );
    }
    const out =
      keep === "first"
        ? levels.map((l) => l[0] ?? [0, 0])
        : levels.map((l) => l[l.length - 1] ?? [0, 0]).reverse();
    return { curve, points: out as Xy[] };
  }

  /** Hermite-1 to Bézier-3 by the textbook rule; every other conversion refused, as by the core. */
  async convertCurve(curve: CurveId, points: Xy[], to: CurveId): Promise<Converted> {
    const [p0, t0, p1, t1] = points;
    if (curve !== "hermite-1" || to !== "bezier-3" || !p0 || !t0 || !p1 || !t1)
      throw { message: "no exact form", code: "curve.no-exact-form" };
    const third = (p: Xy, q: Xy, s: number): Xy => [
      p[0] + (s * (q[0] - p[0])) / 3,
      p[1] + (s * (q[1] - p[1])) / 3,
    ];
    return { curve: to, points: [p0, third(p0, t0, 1), third(p1, t1, -1), p1] };
  }

  async evalCurve(_curve: CurveId, points: Xy[], _arc: number, t: number): Promise<Evaluation> {
    const p = points[0] ?? [0, 0];
    return {
      point: [p[0] * t, p[1] * t],
      derivative: [0, 0],
      weights: [1 - t, t],
      basis: [1 - t, t],
      weighted: [0, 1],
      construction: { type: "bezier", levels: [points] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
  }
}

/** Lets pending promise callbacks run. */
export async function flush(): Promise<void> {
  for (let i = 0; i < 10; i++) await Promise.resolve();
}

/** A `sample_curve` request as `calls` keeps it: `moved` and `settings` only when given. */
function curveCall(
  curve: CurveId,
  points: Xy[],
  arcs: ArcSampling[],
  moved?: number,
  settings?: CurveSettings,
) {
  return {
    curve,
    points,
    arcs,
    ...(moved === undefined ? {} : { moved }),
    ...(settings === undefined ? {} : { settings }),
  };
}

/** A model of `curve` on a fresh fake core, and that core. */
export function fakeModel(curve: CurveId): { m: Model; b: FakeBackend } {
  const b = new FakeBackend();
  return { m: new Model(b, KINDS, curve), b };
}

/** Six points spread over the plane, for the placement and playback tests. */
export const SIX_POINTS: Xy[] = [
  [100, 100],
  [200, 300],
  [400, 200],
  [600, 500],
  [800, 100],
  [900, 600],
];
