import { describe, expect, it } from "vitest";
import type { Evaluation, Frame } from "../api";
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
      frame: null,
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

  it("draws the osculating circle at its centre and radius, with T and N of one length", () => {
    const v = new View();
    v.resize(1060, 760, 1);
    const ev: Evaluation = {
      point: [300, 200],
      derivative: [90, 0],
      weights: [],
      weighted: [],
      basis: [],
      construction: { type: "bezier", levels: [] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: { tangent: [1, 0], normal: [0, 1], curvature: 0.02, radius: 50, centre: [300, 250] },
    };
    const { ctx, calls } = recorder();
    drawOverlay(ctx, v, { current: null, construction: null, frame: ev }, THEME);
    const circle = calls.find((c) => c.name === "arc" && (c.args[2] as number) > 20);
    expect(circle?.args.slice(0, 3)).toEqual([v.sx(300), v.sy(250), 50 * v.scale]);
    const names = calls.filter((c) => c.name === "fillText").map((c) => c.args[0]);
    expect(names).toEqual(["T", "N"]);
    // T along the plane's x, N up the plane (up the canvas too), both 56 CSS pixels long.
    const [px, py, len] = [v.sx(300), v.sy(200), 56 * v.k];
    const lines = segments(calls).map((l) => l.join());
    expect(lines).toContain([px, py, px + len, py].join());
    expect(lines).toContain([px, py, px, py - len].join());
  });

  it("draws no circle where the curve is straight, and nothing where it stops", () => {
    const v = new View();
    v.resize(1060, 760, 1);
    const base = {
      point: [300, 200] as [number, number],
      derivative: [90, 0] as [number, number],
      weights: [],
      weighted: [],
      basis: [],
      construction: { type: "bezier" as const, levels: [] },
      rPoints: [],
      length: 0,
      totalLength: 0,
    };
    const straight = recorder();
    const line: Frame = {
      tangent: [1, 0],
      normal: [0, 1],
      curvature: 0,
      radius: null,
      centre: null,
    };
    drawOverlay(
      straight.ctx,
      v,
      { current: null, construction: null, frame: { ...base, frame: line } },
      THEME,
    );
    expect(straight.calls.some((c) => c.name === "arc" && (c.args[2] as number) > 20)).toBe(false);
    expect(straight.calls.filter((c) => c.name === "fillText")).toHaveLength(2);
    const stop = recorder();
    drawOverlay(
      stop.ctx,
      v,
      { current: null, construction: null, frame: { ...base, frame: null } },
      THEME,
    );
    expect(stop.calls).toHaveLength(0);
  });
});
