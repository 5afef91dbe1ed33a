import { describe, expect, it } from "vitest";
import type { Xy } from "../api";
import { type Message, msg } from "../i18n/message";
import {
  FakeBackend,
  flush,
  KINDS,
  fakeModel as model,
  SIX_POINTS as P,
} from "./fake.test-support";
import { Model } from "./project";

describe("placement", () => {
  it("bezier-3 takes four left clicks and then starts the simulation", async () => {
    const { m, b } = model("bezier-3");
    for (const p of P.slice(0, 3)) expect(m.place("P", p)).toBeNull();
    expect(m.simState, `state ${m.simState}`).toBe("idle");
    expect(m.hint()).toEqual(msg("hint.placeP", { i: 3, k: 4, n: 4 }));
    expect(m.place("P", P[3] as Xy)).toBeNull();
    await flush();
    expect(b.calls.length, `calls ${b.calls.length}`).toBe(1);
    expect(m.simState, `state ${m.simState}`).toBe("running");
    expect(m.plotted).toBe(0);
    expect(m.total, `total ${m.total}`).toBe(101);
  });

  it("refuses a fifth point on a complete fixed curve and a vector on a Bézier curve", async () => {
    const { m } = model("bezier-1");
    expect(m.place("V", [1, 1])).toEqual(msg("hint.noVectors", { kind: "bezier-1" }));
    expect(m.points.length).toBe(0);
    m.place("P", [1, 1]);
    m.place("P", [2, 2]);
    expect(m.place("P", [3, 3])).toEqual(msg("hint.allPlaced"));
    expect(m.points.length, `points ${m.points.length}`).toBe(2);
  });

  it("hermite alternates P and V and a refused click leaves no trace", async () => {
    const { m } = model("hermite-1");
    const refused: Message[] = [];
    m.events.on("refused", (r) => refused.push(r));
    expect(m.place("V", [5, 5])).toEqual(msg("hint.placePFirst", { i: 0 }));
    expect(m.points.length).toBe(0);
    expect(m.place("P", [10, 10])).toBeNull();
    expect(m.hint()).toEqual(msg("hint.placeV", { i: 0 }));
    expect(m.place("P", [20, 20])).toEqual(msg("hint.placeV", { i: 0 }));
    expect(m.points, JSON.stringify(m.points)).toEqual([[10, 10]]);
    expect(m.place("V", [30, 30])).toBeNull();
    expect(m.place("V", [40, 40])).toEqual(msg("hint.placePFirst", { i: 1 }));
    expect(m.place("P", [50, 50])).toBeNull();
    expect(m.place("V", [60, 60])).toBeNull();
    expect(m.complete).toBe(true);
    expect(m.label(3)).toBe("V1");
    expect(refused.length, JSON.stringify(refused)).toBe(3);
  });

  it("n-point kinds use the chosen count and enforce the minimum", () => {
    const { m } = model("coons-n");
    expect(m.setTarget(3)).toEqual(msg("msg.minPoints", { family: "coons", n: 4 }));
    expect(m.setTarget(2.5)).toEqual(msg("msg.wholeNumber"));
    expect(m.setTarget(6)).toBeNull();
    expect(m.required).toBe(6);
    expect(m.arcTotal).toBe(3);
    const h = model("hermite-n").m;
    expect(h.setTarget(1)).toEqual(msg("msg.minPoints", { family: "hermite", n: 2 }));
    expect(h.setTarget(3)).toBeNull();
    expect(h.required, `required ${h.required}`).toBe(6);
  });

  it("takes the most points of a kind from the core's reply", async () => {
    // A core that takes at most 3 points of an n-point curve: the model has no limit of its own.
    const kinds = KINDS.map((k) => (k.fixedPoints === null ? { ...k, maxPoints: 3 } : k));
    const h = new Model(new FakeBackend(), kinds, "hermite-n");
    expect(h.setTarget(4)).toEqual(msg("msg.maxPoints", { family: "hermite", n: 3 }));
    expect(h.setTarget(3)).toBeNull();
    const b = new Model(new FakeBackend(), kinds, "bezier-n");
    expect(b.setTarget(3)).toBeNull();
    for (const p of P.slice(0, 3)) expect(b.place("P", p)).toBeNull();
    await flush();
    expect(await b.insertAfter(0)).toEqual(msg("msg.maxProject", { n: 3 }));
    expect(b.points.length, "nothing inserted").toBe(3);
  });
});

describe("reset", () => {
  it("reset clears everything during a run and can be undone", async () => {
    const { m } = model("bezier-2");
    for (const p of P.slice(0, 3)) m.place("P", p);
    await flush();
    m.advance(10);
    m.reset();
    expect(m.points.length).toBe(0);
    expect(m.simState).toBe("idle");
    expect(m.total).toBe(0);
    await m.undo();
    expect(m.points.length).toBe(3);
    expect(m.simState, "undo re-plots at once").toBe("done");
    expect(m.plotted).toBe(m.total);
  });
});

describe("type switching", () => {
  it("keeps the points, re-plots, and says how many more are needed", async () => {
    const { m, b } = model("bezier-3");
    const msgs: Message[] = [];
    m.events.on("message", (x) => msgs.push(x.message));
    for (const p of P.slice(0, 4)) m.place("P", p);
    await flush();
    m.setCurve("hermite-1");
    await flush();
    expect(m.points.length).toBe(4);
    expect(m.simState).toBe("running");
    expect(b.calls.at(-1)?.curve).toBe("hermite-1");
    m.setCurve("hermite-3");
    expect(m.simState).toBe("idle");
    expect(msgs.at(-1), JSON.stringify(msgs)).toEqual(
      msg("msg.needsPointsVectors", { kind: "hermite-3", n: 4 }),
    );
    expect(m.hint()).toEqual(msg("hint.placeP", { i: 2, k: 3, n: 4 }));
    m.setCurve("bezier-n");
    expect(m.target, "n follows the placed points").toBe(4);
    expect(m.complete).toBe(true);
  });

  it("a fixed kind with extra points uses the first ones only", async () => {
    const { m, b } = model("bezier-n");
    const msgs: Message[] = [];
    m.events.on("message", (x) => msgs.push(x.message));
    m.setTarget(6);
    for (const p of P) m.place("P", p);
    await flush();
    m.setCurve("bezier-2");
    await flush();
    expect(b.calls.at(-1)?.points, JSON.stringify(b.calls.at(-1))).toEqual(P.slice(0, 3));
    expect(msgs.at(-1)).toEqual(msg("msg.usesFirst", { kind: "bezier-2", n: 3, extra: 3 }));
    expect(m.points.length).toBe(6);
  });

  it("type change is undoable", async () => {
    const { m } = model("bezier-1");
    m.setCurve("coons-4");
    await m.undo();
    expect(m.curve).toBe("bezier-1");
    await m.redo();
    expect(m.curve).toBe("coons-4");
  });
});

describe("editing and undo", () => {
  it("deleting a Hermite point removes its vector and shrinks n", async () => {
    const { m } = model("hermite-n");
    m.setTarget(3);
    for (const p of P) m.place(m.next ?? "P", p);
    await flush();
    await m.deleteEntry(3); // V1
    expect(m.points, JSON.stringify(m.points)).toEqual([P[0], P[1], P[4], P[5]]);
    expect(m.target).toBe(2);
    expect(m.complete).toBe(true);
    await m.undo();
    expect(m.points.length).toBe(6);
    expect(m.target).toBe(3);
  });

  it("insert puts a point halfway and keeps the curve complete", async () => {
    const { m } = model("bezier-n");
    m.setTarget(2);
    m.place("P", [0, 0]);
    m.place("P", [100, 50]);
    await flush();
    expect(await m.insertAfter(0)).toBeNull();
    expect(m.points).toEqual([
      [0, 0],
      [50, 25],
      [100, 50],
    ]);
    expect(m.target).toBe(3);
    expect(m.selected).toBe(1);
    const fixed = model("bezier-2").m;
    expect(await fixed.insertAfter(0)).toEqual(msg("msg.insertFixed", { kind: "bezier-2" }));
  });

  it("an opened project replaces the current one, replays its ts and is undoable", async () => {
    const { m, b } = model("bezier-1");
    m.place("P", [1, 1]);
    m.load({
      file: null,
      name: "x.csv",
      curve: "hermite-n",
      points: P.slice(0, 4),
      replay: [[0, 0.5, 1]],
    });
    await flush();
    expect(m.curve).toBe("hermite-n");
    expect(m.target).toBe(2);
    expect(b.calls.at(-1)?.arcs).toEqual([{ ts: [0, 0.5, 1] }]);
    expect(m.simState).toBe("running");
    await m.undo();
    expect(m.curve).toBe("bezier-1");
    expect(m.points).toEqual([[1, 1]]);
  });

  it("an untyped file with another point count switches to the family's n-kind", async () => {
    const { m } = model("bezier-3");
    m.load({ file: null, name: "y.csv", curve: null, points: P, replay: [] });
    await flush();
    expect(m.curve).toBe("bezier-n");
    expect(m.target).toBe(6);
  });
});

describe("the project's file", () => {
  const TASK1 = { handle: "h-task1", name: "task1.csv", shown: "/home/s/task1.csv" };
  const opened = (file: typeof TASK1 | null, name = "task1.csv") => ({
    file,
    name,
    curve: "bezier-2" as const,
    points: P.slice(0, 3),
    replay: [],
  });

  it("is the file a project was opened from, and the one it was saved to", async () => {
    const { m } = model("bezier-1");
    const heard: unknown[] = [];
    m.events.on("file", (f) => heard.push(f));
    expect(m.file, "a new project has none").toBeNull();
    expect(m.suggestedName).toBe("curve.csv");
    m.load(opened(TASK1));
    await flush();
    expect(m.file).toEqual(TASK1);
    const saved = { handle: "h-new", name: "new.csv", shown: "/home/s/new.csv" };
    m.markSaved(saved);
    expect(m.file).toEqual(saved);
    expect(m.suggestedName).toBe("new.csv");
    expect(heard).toEqual([TASK1, saved]);
  });

  it("is forgotten by whatever replaces the project: an example, a submission, Reset, exercise mode", async () => {
    const { m } = model("bezier-1");
    m.load(opened(TASK1));
    m.load(opened(null, "shape-heart.csv"));
    await flush();
    expect(m.file, "an example has no file").toBeNull();
    expect(m.suggestedName, "Save As offers the example's name").toBe("shape-heart.csv");

    m.load(opened(TASK1));
    m.reset();
    await flush();
    expect(m.file, "after Reset").toBeNull();
    for (const [x, y] of P.slice(0, 3)) m.place("P", [x, y]);
    await flush();
    expect(m.file, "a new curve drawn after Reset").toBeNull();
    expect(m.suggestedName).toBe("curve.csv");
    await m.undo();
    expect(m.file, "undo brings back points, not a file to write to").toBeNull();

    m.load(opened(TASK1));
    m.forgetFile();
    expect(m.file, "exercise mode").toBeNull();
    expect(m.suggestedName, "Save As still offers its name").toBe("task1.csv");
  });

  it("stays through edits of the same project", async () => {
    const { m } = model("bezier-1");
    m.load(opened(TASK1));
    await flush();
    await m.moveTo(0, [5, 5]);
    m.setCurve("bezier-n");
    await flush();
    expect(m.file).toEqual(TASK1);
    expect(m.dirty).toBe(true);
  });
});

describe("settings besides the points", () => {
  it("a Catmull-Rom curve starts at the core's defaults and sends them with every sampling", async () => {
    const { m, b } = model("catmull-rom-n");
    expect(m.curveSettings).toEqual({ alpha: 0.5, tension: 0 });
    for (const p of P.slice(0, 5)) m.place("P", p);
    await flush();
    expect(b.calls.at(-1)?.settings).toEqual({ alpha: 0.5, tension: 0 });
    expect(m.dto().settings).toEqual({ alpha: 0.5, tension: 0 });
  });

  it("a slider's whole move is one undo step, and re-plots as it moves", async () => {
    const { m, b } = model("catmull-rom-n");
    for (const p of P.slice(0, 5)) m.place("P", p);
    await flush();
    const before = b.calls.length;
    await m.setSetting("alpha", 0.3, false);
    await m.setSetting("alpha", 0.1, false);
    await m.setSetting("alpha", 0, true);
    expect(b.calls.length - before).toBe(3);
    expect(b.calls.at(-1)?.settings).toEqual({ alpha: 0, tension: 0 });
    expect(m.setting("alpha")).toBe(0);
    await m.undo();
    expect(m.setting("alpha")).toBe(0.5);
    await m.redo();
    expect(m.setting("alpha")).toBe(0);
  });

  it("clamps a value to its range and ignores a setting the kind does not have", async () => {
    const { m } = model("catmull-rom-n");
    await m.setSetting("tension", 7, true);
    expect(m.setting("tension")).toBe(1);
    const h = model("hermite-1").m;
    await h.setSetting("alpha", 0, true);
    expect(h.curveSettings).toBeUndefined();
    expect(h.canUndo).toBe(false);
    expect("settings" in h.dto()).toBe(false);
  });

  it("takes the settings of an opened file, and Reset goes back to the defaults", async () => {
    const { m } = model("hermite-1");
    m.load({
      file: null,
      name: "c.csv",
      curve: "catmull-rom-n",
      points: P.slice(0, 4),
      replay: [],
      settings: { alpha: 1, tension: 0.25 },
    });
    expect(m.curveSettings).toEqual({ alpha: 1, tension: 0.25 });
    m.reset();
    expect(m.curveSettings).toEqual({ alpha: 0.5, tension: 0 });
  });

  it("Reset on an empty canvas still puts a moved setting back, and is undoable", async () => {
    const { m } = model("catmull-rom-n");
    expect(m.blank, "nothing to reset at the start").toBe(true);
    await m.setSetting("alpha", 1, true);
    expect(m.blank, "α moved is something to reset").toBe(false);
    m.reset();
    expect(m.setting("alpha")).toBe(0.5);
    expect(m.blank).toBe(true);
    await m.undo();
    expect(m.setting("alpha")).toBe(1);
    await m.setSetting("alpha", 0.5, true);
    expect(m.blank, "moved back to its default").toBe(true);
  });
});

describe("degree elevation", () => {
  it("puts the same Bézier curve one degree higher in place, as one undo step", async () => {
    const { m } = model("bezier-3");
    for (const p of [
      [0, 0],
      [100, 300],
      [400, 300],
      [500, 0],
    ] as Xy[])
      m.place("P", p);
    await flush();
    await m.elevate();
    await flush();
    expect(m.curve).toBe("bezier-n");
    expect(m.points).toEqual([
      [0, 0],
      [75, 225],
      [250, 300],
      [425, 225],
      [500, 0],
    ]);
    expect(m.target).toBe(5);
    expect(m.complete).toBe(true);
    await m.undo();
    expect(m.curve).toBe("bezier-3");
    expect(m.points).toHaveLength(4);
  });

  it("does nothing to a curve of another family", async () => {
    const { m, b } = model("hermite-1");
    for (const p of P.slice(0, 4)) m.place(m.next ?? "P", p);
    await flush();
    const before = m.points.map((p) => [...p]);
    await m.elevate();
    expect(m.points).toEqual(before);
    expect(b.calls.length).toBeGreaterThan(0);
  });
});

describe("exact conversion", () => {
  it("puts a Hermite-1 arc in place as its Bézier-3, as one undo step", async () => {
    const { m } = model("hermite-1");
    for (const p of [
      [0, 0],
      [300, 0],
      [600, 0],
      [600, -300],
    ] as Xy[])
      m.place(m.next ?? "P", p);
    await flush();
    await m.convert("bezier-3");
    await flush();
    expect(m.curve).toBe("bezier-3");
    expect(m.points).toEqual([
      [0, 0],
      [100, 0],
      [600, 100],
      [600, 0],
    ]);
    expect(m.complete).toBe(true);
    await m.undo();
    expect(m.curve).toBe("hermite-1");
    expect(m.points).toHaveLength(4);
  });

  it("leaves the curve as it was when the core refuses", async () => {
    const { m } = model("hermite-1");
    for (const p of P.slice(0, 4)) m.place(m.next ?? "P", p);
    await flush();
    const before = m.points.map((p) => [...p]);
    await m.convert("coons-4");
    expect(m.curve).toBe("hermite-1");
    expect(m.points).toEqual(before);
  });
});
