import { describe, expect, it } from "vitest";
import { setLanguage } from "../i18n";
import { showWeights } from "./weights";

describe("weights readout", () => {
  it("writes the point as a weighted sum and hides without an evaluation", () => {
    const el = document.createElement("div");
    const ev = {
      point: [412.304, 380] as [number, number],
      derivative: [0, 0] as [number, number],
      weights: [0.648, 0.352, 0.144, -0.096],
      weighted: [2, 4, 3, 5],
      basis: [0.648, 0.352, 0.144, -0.096],
      construction: { type: "bezier" as const, levels: [] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
    const label = (i: number) => `${i % 2 === 0 ? "P" : "V"}${Math.floor(i / 2)}`;
    showWeights(el, ev, { t: "0.4", arc: 1 }, label);
    expect(el.textContent).toBe(
      "At t = 0.4, arc j = 1:0.648·P1+ 0.352·P2+ 0.144·V1− 0.096·V2= (412.30, 380)",
    );
    expect(el.hidden).toBe(false);
    setLanguage("sk");
    showWeights(el, ev, { t: "0,4", arc: 1 }, label);
    expect(el.textContent, "Slovak: decimal comma, coordinates split by a semicolon").toBe(
      "Pre t = 0,4, oblúk j = 1:0,648·P1+ 0,352·P2+ 0,144·V1− 0,096·V2= (412,30; 380)",
    );
    setLanguage("hu");
    showWeights(el, ev, { t: "0,4", arc: 1 }, label);
    expect(el.textContent).toBe(
      "t = 0,4 esetén, a j = 1 indexű íven:0,648·P1+ 0,352·P2+ 0,144·V1− 0,096·V2= (412,30; 380)",
    );
    setLanguage("en");
    showWeights(el, null, null, label);
    expect(el.hidden).toBe(true);
  });

  it("writes a Hermite point with the vectors, in the formula's order", () => {
    const el = document.createElement("div");
    // At t = 0.5: F = [0.5, 0.5, 0.125, -0.125] on P0, P1, V0, V1; the core's tip weights differ.
    const ev = {
      point: [10, 20] as [number, number],
      derivative: [0, 0] as [number, number],
      weights: [0.375, 0.125, 0.625, -0.125],
      weighted: [0, 1, 2, 3],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: {
        type: "hermite" as const,
        p0: [120, 80],
        p1: [400, 300],
        v0: [60, 80],
        v1: [20.5, 80],
      },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    } as Parameters<typeof showWeights>[1];
    const label = (i: number) => `${i % 2 === 0 ? "P" : "V"}${Math.floor(i / 2)}`;
    showWeights(el, ev, { t: "0.5", arc: 0 }, label, true);
    // The list and the canvas call the placed tip V0; the sum weighs tip − P0, and says so.
    const parts = [...el.children].map((c) => c.textContent);
    expect(parts).toEqual([
      "At t = 0.5, arc j = 0:",
      "0.500·P0",
      "+ 0.500·P1",
      "+ 0.125·V0",
      "− 0.125·V1",
      "= (10, 20)",
      "V0 = (180, 160) − P0 = (60, 80)",
      "V1 = (420.50, 380) − P1 = (20.50, 80)",
    ]);
    setLanguage("sk");
    showWeights(el, ev, { t: "0,5", arc: 0 }, label, true);
    setLanguage("en");
    expect(el.lastElementChild?.textContent).toBe("V1 = (420,50; 380) − P1 = (20,50; 80)");
  });

  it("writes a Catmull-Rom point as the sum of its four placed points, not of vectors", () => {
    const el = document.createElement("div");
    // Drawn in Hermite form too (its construction is a Hermite arc), but nothing is a vector: the
    // weights of P0 … P3 are the sum, and there are no notes on V.
    const ev = {
      point: [10, 20] as [number, number],
      derivative: [0, 0] as [number, number],
      weights: [-0.0625, 0.5625, 0.5625, -0.0625],
      weighted: [0, 1, 2, 3],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: {
        type: "hermite" as const,
        p0: [100, 100],
        p1: [200, 100],
        v0: [50, 0],
        v1: [50, 0],
      },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    } as Parameters<typeof showWeights>[1];
    showWeights(el, ev, { t: "0.5", arc: 1 }, (i) => `P${i}`);
    expect([...el.children].map((c) => c.textContent)).toEqual([
      "At t = 0.5, arc j = 1:",
      "−0.063·P0",
      "+ 0.563·P1",
      "+ 0.563·P2",
      "− 0.063·P3",
      "= (10, 20)",
    ]);
  });
});
