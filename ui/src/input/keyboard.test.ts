import { describe, expect, it } from "vitest";
import { parseNumber } from "./keyboard";

describe("parseNumber", () => {
  it("accepts either decimal mark and refuses junk", () => {
    expect(parseNumber("12,5")).toBe(12.5);
    expect(parseNumber(" 12.5 ")).toBe(12.5);
    expect(parseNumber("-3")).toBe(-3);
    expect(parseNumber("1e2")).toBe(100);
    expect(parseNumber("")).toBeNull();
    expect(parseNumber("12,5,1")).toBeNull();
    expect(parseNumber("abc")).toBeNull();
  });
});
