import { describe, expect, it } from "vitest";
import { pointsPerSecond, SPEED_MAX, speedText } from "./speed";

describe("speed scale", () => {
  it("runs from 1 point per second to instant", () => {
    expect(pointsPerSecond(0)).toBe(1);
    expect(pointsPerSecond(SPEED_MAX - 1)).toBe(10000);
    expect(pointsPerSecond(SPEED_MAX)).toBe(Number.POSITIVE_INFINITY);
    expect(speedText(0)).toBe("1 point/s");
    expect(speedText(SPEED_MAX)).toBe("instant");
  });
});
