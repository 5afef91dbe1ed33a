// Performance marks that tests and benchmarks read, kept from piling up in a long session.

const counts = new Map<string, number>();

/** How many marks of one name are kept before the oldest are dropped. */
const KEEP = 5000;

/**
 * Records `performance.mark(name)`, at `startTime` when given and carrying `detail` when given;
 * drops that name's marks every KEEP.
 */
export function mark(name: string, startTime?: number, detail?: unknown): void {
  const n = (counts.get(name) ?? 0) + 1;
  if (n > KEEP) {
    performance.clearMarks(name);
    counts.set(name, 1);
  } else {
    counts.set(name, n);
  }
  performance.mark(
    name,
    startTime === undefined && detail === undefined ? undefined : { startTime, detail },
  );
}

/** Where `timed` writes when a benchmark has asked for it (an array on `globalThis`). */
function timings(): [string, number][] | undefined {
  const t = (globalThis as { curvelabTimings?: unknown }).curvelabTimings;
  return Array.isArray(t) ? (t as [string, number][]) : undefined;
}

/** Appends `[name, ms]` to the benchmark's timings, when it asked for them. */
export function record(name: string, ms: number): void {
  const out = timings();
  if (out && out.length < 100_000) out.push([name, ms]);
}

/**
 * Runs `fn`; when a benchmark has set `globalThis.curvelabTimings = []`, appends `[name, ms]`
 * to it, so that the time of one frame can be split into its parts.
 */
export function timed<T>(name: string, fn: () => T): T {
  const out = timings();
  if (!out) return fn();
  const t0 = performance.now();
  try {
    return fn();
  } finally {
    if (out.length < 100_000) out.push([name, performance.now() - t0]);
  }
}
