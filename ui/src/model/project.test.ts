import { describe, expect, it } from "vitest";
import type { Xy } from "../api";
import { type Message, msg, wordMessage } from "../i18n/message";
import { FakeBackend, flush, KINDS } from "./fake.test-support";
import { Model } from "./project";
import { sampleAt } from "./sampling";

function model(curve: Parameters<typeof makeModel>[0]) {
  return makeModel(curve);
}
function makeModel(curve: (typeof KINDS)[number]["id"]) {
  const b = new FakeBackend();
  const m = new Model(b, KINDS, curve);
  return { m, b };
}

const P: Xy[] = [
  [100, 100],
  [200, 300],
  [400, 200],
  [600, 500],
  [800, 100],
  [900, 600],
];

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

describe("simulation", () => {
  it("advances to done and play replays from the start", async () => {
    const { m } = model("bezier-1");
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    m.advance(50);
    expect(m.plotted).toBe(50);
    m.advance(1000);
    expect(m.plotted).toBe(101);
    expect(m.simState).toBe("done");
    m.togglePlay();
    expect(m.simState).toBe("running");
    expect(m.plotted).toBe(0);
    m.togglePlay();
    expect(m.simState).toBe("paused");
    m.advance(5);
    expect(m.plotted, "paused does not advance").toBe(0);
    m.stepForward();
    m.stepForward();
    m.stepBack();
    expect(m.plotted).toBe(1);
  });

  it("scrub stays inside the current arc", async () => {
    const { m } = model("hermite-n");
    m.setTarget(3);
    for (const p of P) m.place(m.next ?? "P", p);
    await flush();
    m.advance(150); // into the second arc
    expect(m.current()?.arc).toBe(1);
    m.scrub(0.25);
    const c = m.current();
    expect(c?.arc, JSON.stringify(c)).toBe(1);
    expect(c?.t, JSON.stringify(c)).toBeCloseTo(0.25, 9);
    expect(m.simState).toBe("paused");
  });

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

  it("a backend error is said and leaves no simulation", async () => {
    const { m, b } = model("bezier-1");
    const msgs: string[] = [];
    m.events.on("message", (x) => msgs.push(wordMessage(x.message)));
    b.fail = "Points must be finite.";
    m.place("P", [0, 0]);
    m.place("P", [1, 1]);
    await flush();
    expect(msgs).toEqual(["Points must be finite."]);
    expect(m.simState).toBe("idle");
  });
});

describe("Δt recording", () => {
  it("a change at an arc boundary gives each arc its own step (Figure 8)", async () => {
    const { m, b } = model("hermite-n");
    m.setTarget(3);
    for (const p of P) m.place(m.next ?? "P", p);
    await flush();
    m.advance(101); // arc 0 complete at Δt 0.01
    expect(m.current()?.t).toBe(1);
    await m.setStep(0.02);
    expect(m.arcs, JSON.stringify(m.arcs)).toEqual([{ step: 0.01 }, { step: 0.02 }]);
    expect(b.stepCalls.length, "no step_ts at a boundary").toBe(0);
    expect(m.total, `total ${m.total}`).toBe(101 + 51);
    expect(m.plotted, "plotted kept").toBe(101);
  });

  it("a change mid-arc keeps the plotted t's and continues with step_ts", async () => {
    const { m, b } = model("bezier-1");
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    m.advance(11); // t = 0 … 0.1
    const before = m.current();
    await m.setStep(0.1);
    expect(b.stepCalls, JSON.stringify(b.stepCalls)).toEqual([[0.1, 0.1]]);
    const arc = m.arcs[0];
    expect(arc && "ts" in arc, JSON.stringify(arc)).toBe(true);
    const ts = arc && "ts" in arc ? arc.ts : [];
    expect(ts.length, JSON.stringify(ts)).toBe(11 + 9);
    expect(ts[10]).toBeCloseTo(0.1, 12);
    expect(ts[11]).toBeCloseTo(0.2, 12);
    expect(ts[ts.length - 1]).toBe(1);
    expect(m.plotted).toBe(11);
    expect(sampleAt(m.samples, 10), "plotted sample unchanged").toEqual({
      arc: 0,
      t: before?.t,
      x: before?.x,
      y: before?.y,
    });
    m.advance(100);
    expect(m.simState).toBe("done");
    expect(m.dto().arcs, "export carries the recorded sampling").toEqual(m.arcs);
  });

  it("a change when done re-samples every arc at once", async () => {
    const { m } = model("bezier-1");
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    m.advance(1000);
    await m.setStep(0.05);
    expect(m.arcs).toEqual([{ step: 0.05 }]);
    expect(m.total).toBe(21);
    expect(m.plotted).toBe(21);
    expect(m.simState).toBe("done");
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

/** A Bézier line from (0, 0) to (100, 0), plotted to its end. */
async function plottedLine() {
  const { m, b } = model("bezier-1");
  m.place("P", [0, 0]);
  m.place("P", [100, 0]);
  await flush();
  m.advance(m.total);
  return { m, b };
}

describe("editing and undo", () => {
  it("a drag is one undo step and re-plots with the latest position", async () => {
    const { m, b } = model("bezier-1");
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    const n = b.calls.length;
    m.beginMove(1);
    for (let x = 101; x <= 110; x++) m.moveLive(1, [x, 0]);
    await m.endMove();
    expect(b.calls.length - n, `calls ${b.calls.length - n}`).toBeLessThanOrEqual(3);
    expect(b.calls.at(-1)?.points[1]).toEqual([110, 0]);
    expect(m.simState).toBe("done");
    expect(m.moves, "every move counted").toBe(10);
    expect(m.samplesOfMove, "the samples shown answer the last move").toBe(10);
    await m.undo();
    expect(m.points[1]).toEqual([100, 0]);
    await m.undo();
    expect(m.points.length, "then the placement is undone").toBe(1);
    await m.redo();
    await m.redo();
    expect(m.points[1]).toEqual([110, 0]);
  });

  it("re-plots a drag once per frame with the page's core, for the latest move", async () => {
    const { m, b } = await plottedLine();
    expect(m.simState).toBe("done");
    b.now = true;
    const n = b.calls.length;
    m.beginMove(1);
    m.moveLive(1, [101, 0]);
    m.moveLive(1, [102, 0]);
    expect(m.liveIsDue, "waits for the frame").toBe(true);
    expect(b.calls.length, "nothing asked yet").toBe(n);
    m.flushLive();
    expect(m.liveIsDue).toBe(false);
    expect(b.nowCalls, "one re-plot for two moves").toBe(1);
    expect(m.samplesOfMove, "it answers the last move").toBe(m.moves);
    expect(m.samples.at(-2), "the curve ends at the moved point").toBe(102);
    m.flushLive();
    expect(b.nowCalls, "nothing moved since").toBe(1);
    m.moveLive(1, [103, 0]);
    await m.endMove();
    expect(b.nowCalls, "the drop re-plots the last move").toBe(2);
    expect(b.calls.length - n, "and nothing went through the app").toBe(2);
    expect(m.samples.at(-2)).toBe(103);
    expect(m.simState).toBe("done");
  });

  it("asks the app at once while the page's core cannot answer", async () => {
    const { m, b } = await plottedLine();
    const n = b.calls.length;
    m.beginMove(1);
    m.moveLive(1, [101, 0]);
    m.flushLive();
    expect(b.nowCalls).toBe(0);
    expect(b.calls.length - n, "the first frame falls back to the app").toBe(1);
    await flush();
    m.moveLive(1, [102, 0]);
    expect(m.liveIsDue, "later moves do not wait for a frame").toBe(false);
    await m.endMove();
    expect(b.calls.at(-1)?.points[1]).toEqual([102, 0]);
    expect(m.samples.at(-2)).toBe(102);
  });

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

describe("dragging re-samples only the arcs the moved entry shapes", () => {
  it("asks for the moved entry and keeps the other arcs' samples", async () => {
    const backend = new FakeBackend();
    const m = new Model(backend, KINDS, "coons-n");
    expect(m.setTarget(6)).toBeNull();
    const pts: Xy[] = [
      [100, 100],
      [200, 300],
      [300, 100],
      [400, 300],
      [500, 100],
      [600, 300],
    ];
    for (const p of pts) m.place("P", p);
    await flush();
    m.advance(m.total);
    expect(m.simState).toBe("done");
    const before = m.samples.slice();
    m.beginMove(4);
    m.moveLive(4, [510, 120]);
    await m.endMove();
    const last = backend.calls.at(-1);
    expect(last?.moved, `calls: ${JSON.stringify(backend.calls.map((c) => c.moved))}`).toBe(4);
    expect(m.samples.length, "same number of samples").toBe(before.length);
    // This fake's arc j runs from entry j to entry j + 1: arcs 0…2 are untouched by entry 4.
    const arc2End = 3 * 101 * 4;
    expect(Array.from(m.samples.subarray(0, arc2End))).toEqual(
      Array.from(before.subarray(0, arc2End)),
    );
    expect(m.points[4]).toEqual([510, 120]);
  });
});
