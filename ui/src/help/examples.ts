// The built-in examples: CSV texts bundled at build time, read by the core like an opened file.
import type { KindInfo, OpenedProject } from "../api";
import type { Lang } from "../i18n";

/** One bundled example. */
export interface Example {
  /** The file name, e.g. "fig2-hermite-1.csv". */
  file: string;
  /** The id used in element ids: the file name without ".csv". */
  id: string;
  /** The CSV text. */
  text: string;
}

const files = import.meta.glob("../../../examples/*.csv", {
  query: "?raw",
  import: "default",
  eager: true,
}) as Record<string, string>;

/** Every bundled example, ordered by file name (figures, tasks, shapes). */
export const EXAMPLES: readonly Example[] = Object.entries(files)
  .map(([path, text]) => {
    const file = path.slice(path.lastIndexOf("/") + 1);
    return { file, id: file.replace(/\.csv$/, ""), text };
  })
  .sort((a, b) => order(a.id) - order(b.id) || a.id.localeCompare(b.id));

function order(id: string): number {
  return id.startsWith("fig") ? 0 : id.startsWith("task") ? 1 : 2;
}

/**
 * The title of an example in `lang`, from its "# title-sk:" style metadata line (the plain
 * "# title:" is English); the file name when it has none. Only comment lines are read here.
 */
export function exampleTitle(ex: Example, lang: Lang): string {
  const wanted = lang === "en" ? "title" : `title-${lang}`;
  let fallback: string | null = null;
  for (const line of ex.text.split("\n")) {
    const m = /^#\s*([\w-]+)\s*:\s*(.*?)\s*$/.exec(line);
    if (!m) {
      if (!line.startsWith("#")) break;
      continue;
    }
    if (m[1] === wanted) return m[2] ?? ex.id;
    if (m[1] === "title") fallback = m[2] ?? null;
  }
  return fallback ?? ex.id;
}

/** How many control points and vectors an opened project has, by the rules of its kind. */
export function countEntries(
  p: OpenedProject,
  kinds: readonly KindInfo[],
): { points: number; vectors: number } {
  const kind = kinds.find((k) => k.id === p.curve);
  if (!kind?.hasVectors) return { points: p.points.length, vectors: 0 };
  const points = Math.ceil(p.points.length / kind.entriesPerPoint);
  return { points, vectors: p.points.length - points };
}
