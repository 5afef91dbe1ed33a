// Placement rules of a curve type, read from the core's KindInfo (never hard-coded per type).
import type { CurveId, KindInfo } from "../api";

/** What an entry of the placed list is: a control point, or the tip of a Hermite vector. */
export type EntryKind = "P" | "V";

/** How many list entries one control point takes (Hermite: P and its V tip). */
export function entriesPerPoint(kind: KindInfo): number {
  return kind.entriesPerPoint;
}

/** The most entries of the placed list the core takes for this kind. */
export function maxEntries(kind: KindInfo): number {
  return kind.maxPoints * entriesPerPoint(kind);
}

/** True for the n-point variants, whose point count the user sets. */
export function isVariable(kind: KindInfo): boolean {
  return kind.fixedPoints === null;
}

/** How many control points P the curve needs, given the chosen count for n-point kinds. */
export function requiredPoints(kind: KindInfo, target: number): number {
  return kind.fixedPoints ?? Math.max(kind.minPoints, target);
}

/** How many entries of the placed list the curve needs. */
export function requiredEntries(kind: KindInfo, target: number): number {
  return requiredPoints(kind, target) * entriesPerPoint(kind);
}

/** The kind of the entry at list index `i`: each point's entry comes first, then its vector's. */
export function entryKind(kind: KindInfo, i: number): EntryKind {
  return kind.hasVectors && i % entriesPerPoint(kind) !== 0 ? "V" : "P";
}

/** The label of the entry at list index `i`, in the core's letters: P0, V0, P1, … */
export function entryLabel(kind: KindInfo, i: number): string {
  const letter = entryKind(kind, i) === "V" ? kind.parts.vector : kind.parts.point;
  return `${letter ?? kind.parts.point}${Math.floor(i / entriesPerPoint(kind))}`;
}

/** The number of arcs a curve of `points` control points has (none when too few). */
export function arcCount(kind: KindInfo, points: number): number {
  if (points < kind.minPoints) return 0;
  return kind.arcs === "one" ? 1 : Math.max(0, points - kind.arcs.pointsLess);
}

/** The count to propose for an n-point kind when switching to it with `entries` placed. */
export function targetFor(kind: KindInfo, entries: number, fallback: number): number {
  const fromEntries = Math.ceil(entries / entriesPerPoint(kind));
  return Math.max(kind.minPoints, entries > 0 ? fromEntries : fallback);
}

/** Finds a kind by id; throws when the core did not list it (a programming error). */
export function kindById(kinds: readonly KindInfo[], id: CurveId): KindInfo {
  const k = kinds.find((x) => x.id === id);
  if (!k) throw new Error(`The curve type ${id} is unknown.`);
  return k;
}
