// Per-arc sampling records: fitting them to an arc count, and a Δt change in the middle of an arc.
import type { ArcSampling } from "../api";

/** One sample of the flat [arc, t, x, y] buffer. */
export interface SampleRow {
  arc: number;
  t: number;
  x: number;
  y: number;
}

/** The number of samples in a flat buffer. */
export function sampleCount(samples: Float64Array): number {
  return Math.floor(samples.length / 4);
}

/** Reads sample `i` of a flat buffer. */
export function sampleAt(samples: Float64Array, i: number): SampleRow {
  const o = i * 4;
  return {
    arc: samples[o] ?? 0,
    t: samples[o + 1] ?? 0,
    x: samples[o + 2] ?? 0,
    y: samples[o + 3] ?? 0,
  };
}

/**
 * How a sample buffer differs from the one it replaced, `base`: the samples [from, to) of `base`
 * were replaced, the ones before `from` are kept as they were, and so are the ones after `to`
 * when both buffers are of the same length. The painter redraws only that part.
 */
/** Arcs `first` to `last` of a curve, both counted. */
export interface ArcSpan {
  first: number;
  last: number;
}

/** The arcs a flat [arc, t, x, y] buffer holds samples of (ordered by arc); null when empty. */
export function arcSpan(samples: Float64Array): ArcSpan | null {
  const n = sampleCount(samples);
  if (n === 0) return null;
  return { first: samples[0] as number, last: samples[(n - 1) * 4] as number };
}

export interface Replaced {
  base: Float64Array;
  from: number;
  to: number;
}

/**
 * `samples` with the samples of the arcs that `part` holds replaced by `part` (the core's answer
 * for the arcs one moved point shapes). Both are flat [arc, t, x, y] buffers ordered by arc.
 */
export function spliceArcs(samples: Float64Array, part: Float64Array): Float64Array {
  return splice(samples, part).samples;
}

/** `spliceArcs`, with the range of `samples` it replaced. */
export function splice(
  samples: Float64Array,
  part: Float64Array,
): { samples: Float64Array; replaced: Replaced } {
  const n = sampleCount(part);
  if (n === 0) return { samples, replaced: { base: samples, from: 0, to: 0 } };
  const first = part[0] as number;
  const last = part[(n - 1) * 4] as number;
  const total = sampleCount(samples);
  let from = 0;
  while (from < total && (samples[from * 4] as number) < first) from++;
  let to = from;
  while (to < total && (samples[to * 4] as number) <= last) to++;
  const out = new Float64Array(samples.length - (to - from) * 4 + n * 4);
  out.set(samples.subarray(0, from * 4), 0);
  out.set(part.subarray(0, n * 4), from * 4);
  out.set(samples.subarray(to * 4), (from + n) * 4);
  return { samples: out, replaced: { base: samples, from, to } };
}

/** Makes `arcs` exactly `n` long: cut, or padded with `fill` (the slider's Δt, in t or in length). */
export function fitArcs(arcs: readonly ArcSampling[], n: number, fill: ArcSampling): ArcSampling[] {
  const out = arcs.slice(0, n).map(copyArc);
  while (out.length < n) out.push(copyArc(fill));
  return out;
}

/** How an arc is sampled at the slider's Δt: equal steps in t, or as many evenly along its length. */
export function uniformArc(step: number, byLength: boolean): ArcSampling {
  return byLength ? { even: step } : { step };
}

/** A deep copy of one arc's sampling. */
export function copyArc(a: ArcSampling): ArcSampling {
  if ("ts" in a) return { ts: [...a.ts] };
  return "even" in a ? { even: a.even } : { step: a.step };
}

/** The t values of `arc` among the first `plotted` samples. */
export function plottedTs(samples: Float64Array, plotted: number, arc: number): number[] {
  const ts: number[] = [];
  for (let i = 0; i < plotted; i++) {
    if (samples[i * 4] === arc) ts.push(samples[i * 4 + 1] ?? 0);
  }
  return ts;
}

/**
 * The sampling after Δt becomes `fill`'s with `plotted` samples already drawn: what is drawn stays,
 * the rest of the current arc continues with `tail` (step_ts(lastT, step)), later arcs use `fill`.
 * `tail` is null when the last drawn sample ends its arc (or nothing is drawn yet), and when the
 * current arc is to finish as it was sampled (samples spaced along the length keep their spacing).
 */
export function arcsAfterStepChange(
  arcs: readonly ArcSampling[],
  samples: Float64Array,
  plotted: number,
  fill: ArcSampling,
  tail: number[] | null,
): ArcSampling[] {
  const out = arcs.map(copyArc);
  if (plotted <= 0) return out.map(() => copyArc(fill));
  const last = sampleAt(samples, plotted - 1);
  for (let a = last.arc + 1; a < out.length; a++) out[a] = copyArc(fill);
  if (tail !== null && last.t < 1) {
    out[last.arc] = { ts: [...plottedTs(samples, plotted, last.arc), ...tail.slice(1)] };
  }
  return out;
}

/** The t from which the current arc must continue after a Δt change, or null when none. */
export function continueFrom(samples: Float64Array, plotted: number): number | null {
  if (plotted <= 0) return null;
  const last = sampleAt(samples, plotted - 1);
  return last.t < 1 ? last.t : null;
}
