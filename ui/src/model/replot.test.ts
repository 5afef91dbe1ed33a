import { describe, expect, it } from "vitest";
import type { Xy } from "../api";
import { msg, wordMessage } from "../i18n/message";
import { FakeBackend, flush, KINDS, fakeModel as model } from "./fake.test-support";
import { Model } from "./project";

/** A Bézier line from (0, 0) to (100, 0), plotted to its end. */
async function plottedLine() {
  const { m, b } = model("bezier-1");
  m.place("P", [0, 0]);
  m.place("P", [100, 0]);
  await flush();
  m.advance(m.total);
  return { m, b };
}

describe("re-plotting", () => {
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

describe("a drag", () => {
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

  it("knows the arcs a dragged point shapes, and the hint says so until it is let go", async () => {
    const b = new FakeBackend();
    const m = new Model(b, KINDS, "coons-n");
    expect(m.setTarget(8)).toBeNull();
    // This fake's arc j runs from entry j to entry j + 1: P2 shapes arcs 1 and 2 of 0…4.
    for (let i = 0; i < 8; i++) m.place("P", [i * 100, (i % 2) * 200]);
    await flush();
    m.advance(m.total);
    expect(m.simState).toBe("done");
    b.now = true;
    m.select(2);
    m.beginMove(2);
    m.moveLive(2, [210, 20]);
    m.flushLive();
    expect(m.shaped).toEqual({ first: 1, last: 2 });
    expect(m.hint()).toEqual(msg("hint.shapesSome", { entry: "P2", first: 1, last: 2, end: 4 }));
    await m.endMove();
    expect(m.dragging).toBe(false);
    expect(m.hint(), "let go: the usual hint").toBeNull();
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

  it("says which samples the splice replaced, for the painter to redraw only those", async () => {
    const backend = new FakeBackend();
    const m = new Model(backend, KINDS, "coons-n");
    m.setTarget(6);
    for (const [x, y] of [0, 1, 2, 3, 4, 5].map((i) => [100 * i, (i % 2) * 200] as Xy))
      m.place("P", [x, y]);
    await flush();
    m.advance(m.total);
    expect(m.replaced, "a whole new curve: nothing kept").toBeNull();
    const before = m.samples;
    m.beginMove(2);
    m.moveLive(2, [210, 20]);
    await m.endMove();
    const r = m.replaced;
    // This fake's entry 2 shapes arcs 1 and 2, of 101 samples each.
    expect(r?.base, "told from the buffer before").toBe(before);
    expect([r?.from, r?.to]).toEqual([101, 303]);
    for (let i = 0; i < m.samples.length; i++) {
      const inside = i >= (r?.from ?? 0) * 4 && i < (r?.to ?? 0) * 4;
      if (!inside) expect(m.samples[i], `sample value ${i} kept`).toBe(before[i]);
    }
  });
});

describe("a Δt change while the simulation runs", () => {
  it("says that the plotted samples are kept", async () => {
    const { m } = model("bezier-1");
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    m.advance(11);
    const before = m.samples;
    await m.setStep(0.1);
    expect(m.replaced).toEqual({ base: before, from: 11, to: 101 });
    expect(Array.from(m.samples.subarray(0, 44))).toEqual(Array.from(before.subarray(0, 44)));
  });
});
