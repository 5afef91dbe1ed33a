import { describe, expect, it } from "vitest";
import type { KindInfo } from "../api";
import { KINDS } from "./fake.test-support";
import { arcCount, entryLabel, kindById, requiredEntries, targetFor } from "./kinds";

describe("kinds", () => {
  it("counts entries and arcs per family", () => {
    const h = kindById(KINDS, "hermite-n");
    const c = kindById(KINDS, "coons-n");
    const b = kindById(KINDS, "bezier-n");
    expect(requiredEntries(h, 6)).toBe(12);
    expect(requiredEntries(kindById(KINDS, "hermite-2"), 99)).toBe(6);
    expect(arcCount(h, 6)).toBe(5);
    expect(arcCount(c, 20)).toBe(17);
    expect(arcCount(b, 10)).toBe(1);
    expect(requiredEntries(c, 1), "minimum enforced").toBe(4);
  });

  it("labels Hermite entries in P, V pairs", () => {
    const h = kindById(KINDS, "hermite-1");
    expect([0, 1, 2, 3].map((i) => entryLabel(h, i))).toEqual(["P0", "V0", "P1", "V1"]);
    expect(entryLabel(kindById(KINDS, "bezier-n"), 3)).toBe("P3");
  });

  it("proposes a count from the placed entries", () => {
    expect(targetFor(kindById(KINDS, "hermite-n"), 5, 9)).toBe(3);
    expect(targetFor(kindById(KINDS, "coons-n"), 2, 9)).toBe(4);
    expect(targetFor(kindById(KINDS, "bezier-n"), 0, 7)).toBe(7);
  });

  it("takes a kind's arcs and letters from the core's description alone", () => {
    // A kind the interface has never seen: interpolating, an arc fewer than points by three.
    const fresh: KindInfo = {
      ...kindById(KINDS, "coons-n"),
      interpolates: true,
      arcs: { pointsLess: 3 },
      parts: { point: "Q", vector: null, joint: null },
    };
    expect(arcCount(fresh, 7)).toBe(4);
    expect(arcCount(fresh, 3), "too few points").toBe(0);
    expect(entryLabel(fresh, 2)).toBe("Q2");
    expect(arcCount({ ...fresh, arcs: "one" }, 9)).toBe(1);
  });
});
