import { describe, expect, it } from "vitest";
import type { Evaluation } from "../api";
import { drawOverlay } from "./overlay";
import type { Theme } from "./theme";
import { View } from "./view";

const THEME: Theme = {
  bg: "#fff",
  plane: "#fff",
  gridMinor: "#eee",
  gridMajor: "#ddd",
  axis: "#555",
  text: "#111",
  halo: "#fff",
};

/** A 2D context that records its path calls and drawn texts. */
function recorder() {
  const calls: { name: string; args: unknown[] }[] = [];
  const ctx = new Proxy(
    {},
    {
      get: (_t, name: string) =>
        name === "canvas" ? {} : (...args: unknown[]) => calls.push({ name, args }),
      set: () => true,
    },
  ) as CanvasRenderingContext2D;
  return { ctx, calls };
}

/** The segments drawn (moveTo then lineTo), in CSS pixels. */
function segments(calls: { name: string; args: unknown[] }[]): number[][] {
  const out: number[][] = [];
  calls.forEach((c, i) => {
    const next = calls[i + 1];
    if (c.name === "moveTo" && next?.name === "lineTo")
      out.push([...(c.args as number[]), ...(next.args as number[])]);
  });
  return out;
}

describe("the construction overlay", () => {
  it("draws the tangent at t = 0 of a Hermite arc as V_j, true to scale", () => {
    const v = new View();
    v.resize(1060, 760, 1);
    // P0 = (120, 80), its tip placed at (180, 160): V0 = (60, 80) = H′(0).
    const ev: Evaluation = {
      point: [120, 80],
      derivative: [60, 80],
      weights: [1, 0, 0, 0],
      weighted: [0, 1, 2, 3],
      basis: [1, 0, 0, 0],
      construction: { type: "hermite", p0: [120, 80], p1: [400, 300], v0: [60, 80], v1: [20, 80] },
      rPoints: [],
      length: 0,
      totalLength: 0,
    };
    const { ctx, calls } = recorder();
    drawOverlay(ctx, v, { current: null, construction: ev }, THEME);
    const tip = [v.sx(180), v.sy(160)];
    const from = [v.sx(120), v.sy(80)];
    const lines = segments(calls);
    // Two arrows for V0 and V1 of the construction, then the tangent: the same arrow as V0.
    expect(lines.filter((l) => l.join() === [...from, ...tip].join()).length, `${lines}`).toBe(2);
    const label = calls.find((c) => c.name === "fillText");
    expect(label?.args[0]).toBe("H′(t)");
  });
});
