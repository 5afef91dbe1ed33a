import { describe, expect, it } from "vitest";
import { Ink, parseHex } from "./ink";

describe("Ink", () => {
  it("covers a dot's pixels fully inside, partly at the rim, not outside", () => {
    const ink = new Ink(20, 20, "#cf222e");
    ink.dot(10, 10, 3);
    expect(ink.at(9, 9), "centre pixel").toBe(1);
    expect(ink.at(10, 11), "inside").toBe(1);
    const rim = ink.at(12, 11); // centre (12.5, 11.5) is 2.92 from (10, 10): coverage 0.58
    expect(rim, `rim coverage ${rim}`).toBeGreaterThan(0);
    expect(rim, `rim coverage ${rim}`).toBeLessThan(1);
    expect(ink.at(14, 10), "outside").toBe(0);
    expect(ink.at(-1, 10), "off the picture").toBe(0);
  });

  it("draws a horizontal line of the given width", () => {
    const ink = new Ink(30, 10, "#000000");
    ink.line(2, 5, 28, 5, 2);
    for (let x = 3; x < 27; x++) {
      expect(ink.at(x, 4), `x ${x}, row above the axis`).toBeCloseTo(1, 6);
      expect(ink.at(x, 5), `x ${x}, row below the axis`).toBeCloseTo(1, 6);
      expect(ink.at(x, 3), `x ${x}, two rows off`).toBe(0);
    }
  });

  it("keeps the larger coverage where pieces overlap", () => {
    const ink = new Ink(20, 20, "#000000");
    ink.dot(10, 10, 4);
    ink.line(0, 0.1, 20, 0.1, 0.2); // a faint line elsewhere does not lower the dot
    ink.dot(10.3, 10.2, 0.5);
    expect(ink.at(10, 10)).toBe(1);
  });

  it("clips pieces that leave the picture and ignores those wholly outside", () => {
    const ink = new Ink(10, 10, "#000000");
    ink.line(-50, 5, 50, 5, 1);
    ink.dot(100, 100, 5);
    ink.dot(Number.NaN, 3, 2);
    expect(ink.at(0, 4) + ink.at(0, 5), "the line crosses the left edge").toBeGreaterThan(0.9);
    expect(ink.at(9, 9)).toBe(0);
  });

  it("parses colours", () => {
    expect(parseHex("#cf222e")).toEqual([0xcf, 0x22, 0x2e]);
    expect(parseHex("red")).toEqual([0, 0, 0]);
  });
});
