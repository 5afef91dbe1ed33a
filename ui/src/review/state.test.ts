import { describe, expect, it } from "vitest";
import type { Chosen, Submission } from "../api";
import { canOpen, ReviewState, stepIndex } from "./state";

/** The last part of a path, with either separator. */
const baseName = (path: string) => path.split(/[/\\]/).at(-1) ?? path;

/** Files as the shell gives them, here with their paths as handles. */
const chosen = (paths: string[]): Chosen[] =>
  paths.map((path) => ({ handle: path, name: baseName(path), shown: path }));

function read(path: string, extra: Partial<Submission> = {}): Submission {
  return {
    file: path,
    name: baseName(path),
    curve: "bezier-2",
    points: 3,
    vectors: 0,
    ...extra,
  };
}

const scored = (path: string, max: number, mean = max / 2, tolerance = 10) =>
  read(path, { comparison: { max, mean, tolerance, pass: max <= tolerance } });
const broken = (path: string) =>
  read(path, {
    curve: null,
    points: 0,
    error: {
      kind: "csv",
      message: `${baseName(path)}: line 4, column 3: "x" is not a number`,
      code: "csv.not-a-number",
      args: { value: "x", source: baseName(path) },
    },
  });

const names = (s: ReviewState) => s.items.map((e) => e.name);

describe("the order of the gallery", () => {
  it("sorts file names as a person reads them, numbers by value", () => {
    const s = new ReviewState();
    s.setFiles(
      chosen(["/c/student10.csv", "/c/Student2.csv", "/c/student1.csv", "C:\\c\\anna.csv"]),
    );
    expect(names(s)).toEqual(["anna.csv", "student1.csv", "Student2.csv", "student10.csv"]);
  });

  it("drops duplicate files", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/a.csv"]));
    expect(s.size).toBe(2);
  });

  it("puts the closest first, then the unscored, the unread, and the broken last", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv", "/d.csv", "/e.csv", "/f.csv"]));
    s.update([
      scored("/a.csv", 30),
      broken("/b.csv"),
      scored("/c.csv", 2),
      read("/d.csv"),
      scored("/f.csv", 2, 0.5),
    ]);
    s.sort = "best";
    expect(names(s)).toEqual(["f.csv", "c.csv", "a.csv", "d.csv", "e.csv", "b.csv"]);
  });

  it("puts the broken and the farthest first when sorting worst first", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv", "/d.csv"]));
    s.update([scored("/a.csv", 30), broken("/b.csv"), scored("/c.csv", 2), read("/d.csv")]);
    s.sort = "worst";
    expect(names(s)).toEqual(["b.csv", "a.csv", "c.csv", "d.csv"]);
  });

  it("keeps the focus on its submission when the order changes", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv"]));
    s.focus = 2;
    expect(s.current?.name).toBe("c.csv");
    s.sort = "best";
    s.update([scored("/a.csv", 9), scored("/b.csv", 5), scored("/c.csv", 1)]);
    expect(names(s)).toEqual(["c.csv", "b.csv", "a.csv"]);
    expect(s.focus).toBe(0);
    expect(s.current?.name).toBe("c.csv");
  });

  it("counts what was read, the problems, the passes and the failures", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv", "/d.csv", "/e.csv"]));
    s.update([scored("/a.csv", 30), broken("/b.csv"), scored("/c.csv", 2), read("/d.csv")]);
    expect(s.counts()).toEqual({ total: 5, read: 4, errors: 1, pass: 1, fail: 1 });
    expect(s.unread()).toEqual(["/e.csv"]);
  });
});

describe("stepping with the keyboard", () => {
  it("moves by one across and by a row up and down in a grid", () => {
    // 10 items, 4 across: rows 0-3, 4-7, 8-9.
    expect(stepIndex(0, "ArrowRight", 10, 4)).toBe(1);
    expect(stepIndex(1, "ArrowLeft", 10, 4)).toBe(0);
    expect(stepIndex(0, "ArrowLeft", 10, 4)).toBe(0);
    expect(stepIndex(1, "ArrowDown", 10, 4)).toBe(5);
    expect(stepIndex(5, "ArrowUp", 10, 4)).toBe(1);
    expect(stepIndex(1, "ArrowUp", 10, 4)).toBe(0);
    expect(stepIndex(9, "ArrowRight", 10, 4)).toBe(9);
    expect(stepIndex(3, "Home", 10, 4)).toBe(0);
    expect(stepIndex(3, "End", 10, 4)).toBe(9);
    expect(stepIndex(3, "Enter", 10, 4)).toBeNull();
    expect(stepIndex(0, "ArrowRight", 0, 4)).toBeNull();
  });

  it("lands on the last item from above a shorter last row, and stays in the last row", () => {
    expect(stepIndex(6, "ArrowDown", 10, 4)).toBe(9);
    expect(stepIndex(8, "ArrowDown", 10, 4)).toBe(8);
    expect(stepIndex(1, "PageDown", 10, 4, 3)).toBe(9);
    expect(stepIndex(9, "PageUp", 10, 4, 1)).toBe(5);
  });

  it("steps the focused submission through the sorted list", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv"]));
    expect(s.current?.name).toBe("a.csv");
    expect(s.step("ArrowRight", 3)).toBe(true);
    expect(s.current?.name).toBe("b.csv");
    expect(s.step("ArrowDown", 1)).toBe(true);
    expect(s.current?.name).toBe("c.csv");
    expect(s.step("x", 3)).toBe(false);
    expect(s.current?.name).toBe("c.csv");
  });

  it("finds the next and previous submission that can be opened, skipping unreadable ones", () => {
    const s = new ReviewState();
    s.setFiles(chosen(["/a.csv", "/b.csv", "/c.csv", "/d.csv"]));
    s.update([
      read("/a.csv"),
      broken("/b.csv"),
      read("/c.csv", {
        error: {
          kind: "invalid-input",
          message:
            'c.csv: A "Bézier, third degree" curve needs at least 4 points, but 2 were given',
          code: "curve.too-few-points",
          args: { kind: "bezier-3", needed: 4, got: 2, source: "c.csv" },
        },
      }),
      read("/d.csv"),
    ]);
    s.focus = 0;
    expect(s.neighbour(-1)).toBeNull();
    expect(s.neighbour(1)?.name).toBe("c.csv");
    s.focus = 3;
    expect(s.neighbour(1)).toBeNull();
    expect(s.neighbour(-1)?.name).toBe("c.csv");
    expect(s.items.map(canOpen)).toEqual([true, false, true, true]);
  });
});
