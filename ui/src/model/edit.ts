// Small pure helpers of the project model: inserted entries, sentences, comparisons.
import type { Xy } from "../api";

/**
 * The entries to insert between control point `p` and the next: the midpoint (whole units), and
 * for Hermite (`per` = 2) a vector tip that gives it the mean of the two neighbours' tangents.
 */
export function midwayEntries(points: readonly Xy[], per: number, p: number): Xy[] {
  const a = points[p * per] as Xy;
  const b = (points[(p + 1) * per] ?? a) as Xy;
  const mid: Xy = [Math.round((a[0] + b[0]) / 2), Math.round((a[1] + b[1]) / 2)];
  if (per !== 2) return [mid];
  const va = points[p * per + 1] ?? a;
  const vb = points[(p + 1) * per + 1] ?? b;
  const dx = (va[0] - a[0] + vb[0] - b[0]) / 2;
  const dy = (va[1] - a[1] + vb[1] - b[1]) / 2;
  return [mid, [Math.round(mid[0] + dx), Math.round(mid[1] + dy)]];
}

export function sameXyList(a: readonly Xy[], b: readonly Xy[]): boolean {
  return a.length === b.length && a.every((p, i) => p[0] === b[i]?.[0] && p[1] === b[i]?.[1]);
}

export { errorText } from "../i18n/message";
