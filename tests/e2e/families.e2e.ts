// The families after the paper's ten, in the real app: a Catmull-Rom curve placed with the mouse,
// its α and τ set on the sliders the core's kind table asks for, and kept in the file; which arcs
// a dragged point moves; a natural spline, whose every arc moves.
import { existsSync, mkdirSync, mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { beforeEach, describe, expect, it } from "vitest";
import { type Browser, SCREENSHOT_DIR, screenshot, useApp } from "./app";
import {
  answerDialog,
  chooseCurve,
  clickPlane,
  clickTool,
  keys,
  listCounts,
  planeToScreen,
  setInput,
  setPointCount,
  textOf,
  waitForSim,
  xdo,
} from "./ui";

/** The canvas as a PNG data URL, with the pointer away from it and nothing selected. */
async function canvasImage(b: Browser): Promise<string> {
  xdo("mousemove", "5", "5");
  keys("Escape");
  await b.pause(200);
  return b.execute(() => (document.getElementById("canvas") as HTMLCanvasElement).toDataURL());
}

async function shot(b: Browser, name: string): Promise<void> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await screenshot(b, join(SCREENSHOT_DIR, `catmull-rom-${name}.png`));
}

/** The slider's value and its readout. */
async function setting(b: Browser, key: string): Promise<{ value: string; text: string }> {
  return {
    value: await b.$(`#setting-${key}`).getValue(),
    text: await textOf(b, `#setting-${key}-readout`),
  };
}

describe("the families after the ten", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
  });

  it("runs through every placed point, with α and τ on sliders of their own", async () => {
    expect(await b().$("#curve-settings").isDisplayed()).toBe(false);
    await chooseCurve(b(), "catmull-rom-n");
    expect(await b().$("#curve-settings").isDisplayed()).toBe(true);
    expect(await setting(b(), "alpha")).toEqual({ value: "0.5", text: "0.5 (centripetal)" });
    expect(await setting(b(), "tension")).toEqual({ value: "0", text: "0 (Catmull-Rom)" });
    expect(await b().$("#setting-alpha-0_5").getAttribute("aria-pressed")).toBe("true");
    await setPointCount(b(), 5);
    await setInput(b(), "speed", "100");
    // Unevenly spaced: with equal gaps every α gives the same curve.
    const points: [number, number][] = [
      [100, 200],
      [250, 500],
      [300, 450],
      [700, 500],
      [900, 150],
    ];
    for (const [x, y] of points) await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    // Four arcs (points − 1) of 101 samples each.
    expect(await listCounts(b())).toEqual({ rows: 5 + 4 * 101, samples: 4 * 101 });
    // The formula is the family's own: arc j in Hermite form with the tangents T_j.
    expect(await b().$("#formula-general").getText()).toMatch(/T/);
    expect(await textOf(b(), "#formula-degree")).toMatch(/4 arcs/);

    // Uniform α: the same points, another curve; undo brings centripetal back.
    const centripetal = await canvasImage(b());
    await shot(b(), "centripetal");
    await b().$("#setting-alpha-0").click();
    await waitForSim(b(), "done");
    expect(await setting(b(), "alpha")).toEqual({ value: "0", text: "0 (uniform)" });
    expect(await canvasImage(b())).not.toBe(centripetal);
    await shot(b(), "uniform");
    await b().$("#undo").click();
    await b().waitUntil(async () => (await setting(b(), "alpha")).value === "0.5", {
      timeout: 10_000,
      timeoutMsg: "undo did not bring α back to 0.5",
    });
    await waitForSim(b(), "done");
    expect(await canvasImage(b())).toBe(centripetal);
  });

  it("lights the arcs a dragged point shapes: four of seven arcs here, all of a Bézier curve", async () => {
    await chooseCurve(b(), "catmull-rom-n");
    await setPointCount(b(), 8);
    await setInput(b(), "speed", "100");
    const points = [100, 220, 340, 460, 580, 700, 820, 940].map((x, i): [number, number] => [
      x,
      i % 2 === 0 ? 200 : 500,
    ]);
    for (const [x, y] of points) await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    const lit = () => b().$("#canvas").getAttribute("data-lit");
    /** Holds the mouse down on plane point `at` and moves it up; the lit arcs while it is held. */
    const litWhileDragging = async (at: [number, number], name: string) => {
      const [x, y] = await planeToScreen(b(), ...at);
      xdo("mousemove", String(x), String(y));
      await b().pause(100);
      xdo("mousedown", "1");
      for (let i = 1; i <= 6; i++) {
        xdo("mousemove", String(x), String(y - 6 * i));
        await b().pause(30);
      }
      await b().pause(300);
      const during = { lit: await lit(), hint: await textOf(b(), "#hint") };
      await shot(b(), name);
      xdo("mouseup", "1");
      await b().pause(200);
      return during;
    };
    // P3 shapes the arcs from P1 to P5: arcs 1 to 4 of the seven.
    expect(await litWhileDragging(points[3] as [number, number], "drag-lit")).toEqual({
      lit: "1-4",
      hint: "Moving P3 changes only the lit arcs: j = 1…4 (of 0…6)",
    });
    expect(await lit(), "nothing is lit once the point is let go").toBe("");
    // The same points as a Bézier curve of degree 7: one arc, which every point shapes.
    await b().$("#undo").click();
    await waitForSim(b(), "done");
    await chooseCurve(b(), "bezier-n");
    await waitForSim(b(), "done");
    expect(await litWhileDragging(points[3] as [number, number], "drag-lit-bezier")).toEqual({
      lit: "0-0",
      hint: "Moving P3 changes the whole curve",
    });
  });

  it("opens the uniform example with its α, and saves a new τ with the project", async () => {
    await setInput(b(), "speed", "100");
    await clickTool(b(), "#examples");
    await b().$("#example-catmull-rom-uniform").click();
    await b().waitUntil(
      async () => (await textOf(b(), "#message")).includes("catmull-rom-uniform.csv"),
      { timeout: 10_000, timeoutMsg: "the example was not opened" },
    );
    await waitForSim(b(), "done");
    expect(await setting(b(), "alpha")).toEqual({ value: "0", text: "0 (uniform)" });
    await setInput(b(), "setting-tension", "0.5");
    await waitForSim(b(), "done");
    expect((await setting(b(), "tension")).text).toBe("0.5");
    await shot(b(), "example-tension");

    const file = join(mkdtempSync(join(tmpdir(), "curvelab-catmull-")), "mine.csv");
    await b().$("#export").click();
    await answerDialog(b(), file, "save");
    await b().waitUntil(() => existsSync(file), { timeout: 10_000, timeoutMsg: "not saved" });
    const text = readFileSync(file, "utf8");
    expect(text).toMatch(/^# curve: catmull-rom-n$/m);
    expect(text).toMatch(/^# alpha: 0$/m);
    expect(text).toMatch(/^# tension: 0\.5$/m);
  });
  it("opens its example, writes its formula with D_j, and a drag moves every arc", async () => {
    await setInput(b(), "speed", "100");
    await clickTool(b(), "#examples");
    await b().$("#example-natural-wave").click();
    await b().waitUntil(async () => (await textOf(b(), "#message")).includes("natural-wave.csv"), {
      timeout: 10_000,
      timeoutMsg: "the example was not opened",
    });
    await waitForSim(b(), "done");
    expect(await b().$(`#curve-chooser input[value="natural-n"]`).isSelected()).toBe(true);
    // Seven points, six arcs of 101 samples each.
    expect(await listCounts(b())).toEqual({ rows: 7 + 6 * 101, samples: 6 * 101 });
    expect(await textOf(b(), "#formula-degree")).toMatch(/6 arcs.*every D/);
    expect(await b().$("#formula-general").getText()).toMatch(/D/);
    // At the end of the last arc, the length so far is the whole length.
    const length = await textOf(b(), "#formula-length");
    const [, so, all] = /: ([\d.]+) of ([\d.]+)$/.exec(length) ?? [];
    expect(Number(so), length).toBeGreaterThan(1000);
    expect(so, length).toBe(all);
    await shot(b(), "natural");
    // P3, in the middle: a Catmull-Rom point would move four arcs, this one moves all six.
    const [x, y] = await planeToScreen(b(), 470, 520);
    xdo("mousemove", String(x), String(y));
    await b().pause(100);
    xdo("mousedown", "1");
    for (let i = 1; i <= 6; i++) {
      xdo("mousemove", String(x), String(y + 8 * i));
      await b().pause(30);
    }
    await b().pause(300);
    expect(await b().$("#canvas").getAttribute("data-lit")).toBe("0-5");
    expect(await textOf(b(), "#hint")).toBe("Moving P3 changes the whole curve");
    await shot(b(), "natural-drag");
    xdo("mouseup", "1");
    await waitForSim(b(), "done");
  });
});
