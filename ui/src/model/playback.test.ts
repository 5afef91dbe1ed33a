import { describe, expect, it } from "vitest";
import { flush, fakeModel as model, SIX_POINTS as P } from "./fake.test-support";
import { sampleAt } from "./sampling";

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

  it("spacing along the length re-samples every arc, keeps the plotted count, and Δt after it", async () => {
    const { m, b } = model("hermite-n");
    m.setTarget(3);
    for (const p of P) m.place(m.next ?? "P", p);
    await flush();
    m.advance(30);
    await m.setSpacing(true);
    expect(m.byLength).toBe(true);
    expect(m.arcs).toEqual([{ even: 0.01 }, { even: 0.01 }]);
    expect(m.plotted, "as many dots, in their new places").toBe(30);
    expect(m.simState).toBe("running");
    expect(m.dirty, "the file's samples change").toBe(true);
    // A Δt change now: the current arc finishes with its spacing, the next takes the new Δt.
    await m.setStep(0.02);
    expect(b.stepCalls, "no step_ts along the length").toEqual([]);
    expect(m.arcs).toEqual([{ even: 0.01 }, { even: 0.02 }]);
    // Back to equal steps in t, the whole curve at once when it is done.
    m.advance(1000);
    await m.setSpacing(false);
    expect(m.arcs).toEqual([{ step: 0.02 }, { step: 0.02 }]);
    expect(m.plotted).toBe(m.total);
    expect(m.simState).toBe("done");
  });
});
