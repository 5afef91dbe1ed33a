// The canvas and the simulation, used with a real mouse: placing, refusing, dragging, undoing, resetting.
import { beforeEach, describe, expect, it } from "vitest";
import { type Browser, useApp } from "./app";
import {
  chooseCurve,
  clickPlane,
  dragPlane,
  keys,
  listCounts,
  planeToScreen,
  setInput,
  setPointCount,
  simState,
  textOf,
  waitForSim,
  xdo,
} from "./ui";

/** Points along a gentle wave, inside the plane, far enough apart to click. */
function wave(n: number): [number, number][] {
  return Array.from({ length: n }, (_, i) => [
    100 + (800 * i) / Math.max(1, n - 1),
    i % 2 === 0 ? 200 : 500,
  ]);
}

/** The ten types: how many control points to place, and how many arcs they make. */
const CASES: { id: string; points: number; arcs: number; n?: number }[] = [
  { id: "hermite-1", points: 2, arcs: 1 },
  { id: "hermite-2", points: 3, arcs: 2 },
  { id: "hermite-3", points: 4, arcs: 3 },
  { id: "hermite-n", points: 5, arcs: 4, n: 5 },
  { id: "bezier-1", points: 2, arcs: 1 },
  { id: "bezier-2", points: 3, arcs: 1 },
  { id: "bezier-3", points: 4, arcs: 1 },
  { id: "bezier-n", points: 7, arcs: 1, n: 7 },
  { id: "coons-4", points: 4, arcs: 1 },
  { id: "coons-n", points: 6, arcs: 3, n: 6 },
];

/** The canvas as a PNG data URL, with the pointer away from it and nothing selected. */
async function canvasImage(b: Browser): Promise<string> {
  xdo("mousemove", "5", "5");
  keys("Escape");
  await b.pause(200);
  return b.execute(() => (document.getElementById("canvas") as HTMLCanvasElement).toDataURL());
}

async function place(b: Browser, id: string, points: [number, number][]): Promise<void> {
  for (const [x, y] of points) {
    await clickPlane(b, x, y, 1);
    if (id.startsWith("hermite")) await clickPlane(b, x + 40, y + 60, 3);
  }
}

describe("placing points and watching the curve", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
  });

  for (const c of CASES) {
    it(`plots ${c.id} with ${c.points} points into ${c.arcs * 101} samples`, async () => {
      await chooseCurve(b(), c.id);
      if (c.n) await setPointCount(b(), c.n);
      await setInput(b(), "dt", "0.01");
      await setInput(b(), "speed", "100");
      await place(b(), c.id, wave(c.points));
      await waitForSim(b(), "done");
      const entries = c.id.startsWith("hermite") ? 2 * c.points : c.points;
      expect(await listCounts(b())).toEqual({
        rows: entries + c.arcs * 101,
        samples: c.arcs * 101,
      });
    });
  }

  it("refuses a second point before its vector, and leaves no trace", async () => {
    await chooseCurve(b(), "hermite-1");
    await clickPlane(b(), 200, 200, 1);
    await clickPlane(b(), 400, 300, 1);
    expect(await listCounts(b())).toEqual({ rows: 1, samples: 0 });
    expect(await textOf(b(), "#hint")).toMatch(/vector of P0/i);
    await clickPlane(b(), 260, 280, 3);
    await clickPlane(b(), 300, 300, 3);
    expect(await listCounts(b())).toEqual({ rows: 2, samples: 0 });
  });

  it("re-plots a dragged point, and undo brings the curve back", async () => {
    // The drag re-plots in the page, with the core compiled to WebAssembly (api.sampleCurveNow),
    // which loads a moment after start-up.
    await b().$("body[data-live-core]").waitForExist({ timeout: 10_000 });
    expect(await b().execute(() => document.body.dataset.liveCore)).toBe("page");
    await chooseCurve(b(), "bezier-3");
    await setInput(b(), "speed", "100");
    await place(b(), "bezier-3", [
      [150, 150],
      [300, 550],
      [600, 550],
      [850, 150],
    ]);
    await waitForSim(b(), "done");
    const before = await canvasImage(b());
    await dragPlane(b(), [300, 550], [300, 250]);
    await waitForSim(b(), "done");
    const dragged = await canvasImage(b());
    expect(dragged).not.toBe(before);
    keys("ctrl+z");
    await waitForSim(b(), "done");
    await b().pause(300);
    expect(await canvasImage(b())).toBe(before);
    // Redo samples through the app's command: the same picture as the drag's in-page samples.
    keys("ctrl+y");
    await waitForSim(b(), "done");
    await b().pause(300);
    expect(await canvasImage(b())).toBe(dragged);
  });

  it("redraws only what a drag changed, and leaves the picture a whole redraw makes", async () => {
    await chooseCurve(b(), "coons-n");
    await setPointCount(b(), 8);
    await setInput(b(), "speed", "100");
    const pts = wave(8);
    await place(b(), "coons-n", pts);
    await waitForSim(b(), "done");
    const image = () =>
      b().execute(() => (document.getElementById("canvas") as HTMLCanvasElement).toDataURL());
    const [x, y] = await planeToScreen(b(), ...(pts[3] as [number, number]));
    xdo("mousemove", String(x), String(y));
    await b().pause(200);
    const before = await image();
    xdo("mousedown", "1");
    for (let i = 1; i <= 12; i++) {
      xdo("mousemove", String(x + 3 * i), String(y - 8 * i));
      await b().pause(25);
    }
    await b().pause(300);
    const boxed = await image();
    // One pixel away and back, with whole frames: the last frame shows the same state whole.
    await b().execute(() => {
      (globalThis as { curvelabWholeFrames?: boolean }).curvelabWholeFrames = true;
    });
    xdo("mousemove", String(x + 37), String(y - 96));
    await b().pause(150);
    xdo("mousemove", String(x + 36), String(y - 96));
    await b().pause(300);
    const whole = await image();
    xdo("mouseup", "1");
    await b().execute(() => {
      delete (globalThis as { curvelabWholeFrames?: boolean }).curvelabWholeFrames;
    });
    await waitForSim(b(), "done");
    expect(boxed !== before, "the drag moved the curve").toBe(true);
    expect(boxed === whole, "no pixel differs between the boxed and the whole redraw").toBe(true);
  });

  it("clears everything when reset during a simulation", async () => {
    await chooseCurve(b(), "coons-4");
    await setInput(b(), "speed", "20");
    await place(b(), "coons-4", wave(4));
    await waitForSim(b(), "running");
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    expect(await listCounts(b())).toEqual({ rows: 0, samples: 0 });
    await b().pause(500);
    expect(await simState(b())).toBe("idle");
  });
});
