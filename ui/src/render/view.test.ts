import { describe, expect, it } from "vitest";
import { clampToPlane, snap, View } from "./view";

describe("view", () => {
  it("maps the plane corners to a letterboxed rectangle and back", () => {
    const v = new View();
    v.resize(1060, 1000, 2, 30);
    expect(v.scale).toBe(1);
    expect([v.sx(0), v.sy(0)]).toEqual([30, 850]);
    expect([v.sx(1000), v.sy(700)]).toEqual([1030, 150]);
    expect(v.toPlane(530, 500)).toEqual([500, 350]);
  });

  it("clamps and snaps", () => {
    expect(clampToPlane([-5, 800])).toEqual([0, 700]);
    expect(snap([12.4, 17.6], 1)).toEqual([12, 18]);
    expect(snap([12.4, 17.6], 10)).toEqual([10, 20]);
  });
});
