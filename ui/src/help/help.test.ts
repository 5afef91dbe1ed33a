import { describe, expect, it } from "vitest";
import { KINDS } from "../model/fake.test-support";
import { countEntries, EXAMPLES, exampleTitle } from "./examples";
import { bodyKey, KEYS, readMemory, TOUR } from "./tour";

describe("the walkthrough", () => {
  it("has thirteen steps, each on its own element, each with texts in the catalog", async () => {
    expect(TOUR.length).toBe(13);
    expect(new Set(TOUR.map((s) => s.element)).size).toBe(13);
    const { en } = await import("../i18n/en");
    for (const s of TOUR) {
      expect(en).toHaveProperty(`tour.${s.topic}.title`);
      expect(en).toHaveProperty(`tour.${s.topic}.body`);
    }
  });

  it("speaks of taps on a touch screen, in every language", async () => {
    const catalogs = [
      (await import("../i18n/en")).en,
      (await import("../i18n/sk")).sk,
      (await import("../i18n/hu")).hu,
    ] as Record<string, string>[];
    const points = TOUR.find((s) => s.topic === "points");
    expect(points?.touch).toBe(true);
    for (const s of TOUR.filter((x) => x.touch)) {
      for (const c of catalogs) {
        const text = c[bodyKey(s, true)];
        expect(text, `${s.topic} has a touch text`).toBeTruthy();
        expect(text).not.toBe(c[bodyKey(s, false)]);
      }
    }
    const en = catalogs[0] as Record<string, string>;
    expect(en[bodyKey(points as (typeof TOUR)[number], true)]).toMatch(/^Tap /);
    expect(en[bodyKey(points as (typeof TOUR)[number], false)]).toMatch(/^Left click /);
  });

  it("remembers a valid step only", () => {
    const store = new Map<string, string>([
      [KEYS.offered, "1"],
      [KEYS.step, "4"],
    ]);
    const storage = { getItem: (k: string) => store.get(k) ?? null } as unknown as Storage;
    expect(readMemory(storage)).toEqual({ offered: true, finished: false, step: 4 });
    store.set(KEYS.step, "13");
    expect(readMemory(storage).step).toBeNull();
    expect(readMemory(undefined)).toEqual({ offered: false, finished: false, step: null });
  });
});

describe("the examples", () => {
  it("are the paper's figures 2–8, the four tasks and four shapes", () => {
    const ids = EXAMPLES.map((e) => e.id);
    expect(ids.length).toBeGreaterThanOrEqual(15);
    for (const f of [2, 3, 4, 5, 6, 7, 8])
      expect(ids.some((id) => id.startsWith(`fig${f}-`))).toBe(true);
    for (const f of [9, 10, 11, 12]) expect(ids.some((id) => id.includes(`-fig${f}-`))).toBe(true);
    for (const s of ["s", "heart", "wave", "loop"]) expect(ids).toContain(`shape-${s}`);
    expect(ids[0]?.startsWith("fig")).toBe(true);
    expect(ids[ids.length - 1]?.startsWith("shape")).toBe(true);
  });

  it("have a title in every language", () => {
    for (const ex of EXAMPLES) {
      const titles = (["en", "sk", "hu"] as const).map((l) => exampleTitle(ex, l));
      expect(new Set(titles).size, ex.id).toBe(3);
      expect(titles.every((t) => t !== ex.id)).toBe(true);
    }
  });

  it("counts Hermite points and vectors apart", () => {
    const p = { file: null, name: "x", replay: [] };
    const pts: [number, number][] = [
      [0, 0],
      [1, 1],
      [2, 2],
      [3, 3],
    ];
    expect(countEntries({ ...p, curve: "hermite-1", points: pts }, KINDS)).toEqual({
      points: 2,
      vectors: 2,
    });
    expect(countEntries({ ...p, curve: "coons-4", points: pts }, KINDS)).toEqual({
      points: 4,
      vectors: 0,
    });
  });
});
