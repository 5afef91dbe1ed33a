import { describe, expect, it } from "vitest";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { Loop } from "./loop";

/** A hand-driven requestAnimationFrame. */
function clock() {
  const queue: ((t: number) => void)[] = [];
  let now = 0;
  return {
    raf: (cb: (t: number) => void) => queue.push(cb),
    tick(ms: number) {
      now += ms;
      const cbs = queue.splice(0);
      for (const cb of cbs) cb(now);
    },
    get pending() {
      return queue.length;
    },
  };
}

describe("animation loop", () => {
  it("plots the first sample at once, then follows the speed, and sleeps when done", async () => {
    const m = new Model(new FakeBackend(), KINDS, "bezier-1");
    const c = clock();
    let frames = 0;
    const loop = new Loop(m, { frame: () => frames++, needsFrame: false }, c.raf);
    loop.speed = 10;
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    c.tick(16);
    expect(m.plotted, "first sample at once").toBe(1);
    for (let i = 0; i < 10; i++) c.tick(100);
    expect(m.plotted, `10 points/s for 1 s: ${m.plotted}`).toBe(11);
    loop.speed = Number.POSITIVE_INFINITY;
    c.tick(16);
    expect(m.simState).toBe("done");
    expect(m.plotted).toBe(101);
    c.tick(16);
    expect(c.pending, "no frames while nothing changes").toBe(0);
    expect(frames).toBeGreaterThan(10);
  });

  it("a paused simulation does not advance", async () => {
    const m = new Model(new FakeBackend(), KINDS, "bezier-1");
    const c = clock();
    const loop = new Loop(m, { frame: () => undefined, needsFrame: false }, c.raf);
    loop.speed = 1000;
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    c.tick(16);
    m.togglePlay();
    const at = m.plotted;
    c.tick(500);
    expect(m.plotted).toBe(at);
  });
});
