// Performance marks that tests and benchmarks read, kept from piling up in a long session.

const counts = new Map<string, number>();

/** How many marks of one name are kept before the oldest are dropped. */
const KEEP = 5000;

/** Records `performance.mark(name)`, at `startTime` when given; drops that name's marks every KEEP. */
export function mark(name: string, startTime?: number): void {
  const n = (counts.get(name) ?? 0) + 1;
  if (n > KEEP) {
    performance.clearMarks(name);
    counts.set(name, 1);
  } else {
    counts.set(name, n);
  }
  performance.mark(name, startTime === undefined ? undefined : { startTime });
}
