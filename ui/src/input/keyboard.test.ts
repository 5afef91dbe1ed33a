import { describe, expect, it } from "vitest";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountShortcuts, parseNumber } from "./keyboard";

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

describe("shortcuts", () => {
  it("leave the hidden project alone in exercise mode", async () => {
    const m = new Model(new FakeBackend(), KINDS, "bezier-1");
    const opened: string[] = [];
    mountShortcuts(window, m, {
      open: () => opened.push("open"),
      exportCsv: () => opened.push("export"),
      saveImage: () => opened.push("image"),
      editCoordinates: () => undefined,
    });
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    const undo = () =>
      window.dispatchEvent(new KeyboardEvent("keydown", { key: "z", ctrlKey: true }));

    document.body.dataset.exercise = "on";
    undo();
    window.dispatchEvent(new KeyboardEvent("keydown", { key: "o", ctrlKey: true }));
    await flush();
    expect(m.points.length, "no undo while the exercise is shown").toBe(2);
    expect(opened, "no open dialog for the hidden project").toEqual([]);

    delete document.body.dataset.exercise;
    undo();
    await flush();
    expect(m.points.length, "undo again after leaving").toBe(1);
  });
});
