import { describe, expect, it } from "vitest";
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
    };
    const label = (i: number) => `${i % 2 === 0 ? "P" : "V"}${Math.floor(i / 2)}`;
    showWeights(el, ev, { t: "0.4", arc: 1 }, label);
    expect(el.textContent).toBe(
      "At t = 0.4, arc 2:0.648·P1+ 0.352·P2+ 0.144·V1− 0.096·V2= (412.30, 380)",
    );
    expect(el.hidden).toBe(false);
    showWeights(el, null, null, label);
    expect(el.hidden).toBe(true);
  });
});
