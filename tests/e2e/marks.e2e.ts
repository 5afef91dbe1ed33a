// The marks of the whole curve on the canvas, in the real app: the extremes, inflections and the
// tight box of the letter S, its curvature comb, and the continuity at the joins of a natural
// spline; each drawn when its box in the formula panel is checked and gone when it is not.
import { existsSync, mkdirSync, mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { beforeEach, describe, expect, it } from "vitest";
import { type Browser, SCREENSHOT_DIR, screenshot, useApp } from "./app";
import { answerDialog, clickTool, setInput, textOf, waitForSim, xdo } from "./ui";

async function shot(b: Browser, name: string): Promise<void> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await screenshot(b, join(SCREENSHOT_DIR, `marks-${name}.png`));
}

/** Sets a check box by clicking it, as a person does (WebDriver scrolls the panel to it). */
async function check(b: Browser, id: string, on: boolean): Promise<void> {
  const box = b.$(`#${id}`);
  if ((await box.isSelected()) !== on) await box.click();
}

async function canvasImage(b: Browser): Promise<string> {
  xdo("mousemove", "5", "5");
  await b.pause(300);
  return b.execute(() => (document.getElementById("canvas") as HTMLCanvasElement).toDataURL());
}

/** What the canvas marks: "extremes,inflections,cusps,joins" ("" for nothing). */
async function marked(b: Browser): Promise<string> {
  return (await b.$("#canvas").getAttribute("data-marks")) ?? "";
}

async function openExample(b: Browser, id: string): Promise<void> {
  await clickTool(b, "#examples");
  await b.$(`#example-${id}`).click();
  await b.waitUntil(async () => (await textOf(b, "#message")).includes(`${id}.csv`), {
    timeout: 10_000,
    timeoutMsg: `the example ${id} was not opened`,
  });
  await waitForSim(b, "done");
}

describe("the marks of the whole curve", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await setInput(b(), "speed", "100");
  });

  it("marks the extremes, the inflection and the tight box of the S, then its comb", async () => {
    await openExample(b(), "shape-s");
    const plain = await canvasImage(b());
    await check(b(), "show-features", true);
    // The S (a cubic Bézier) turns back twice in x and twice in y and changes its bend once.
    await b().waitUntil(async () => (await marked(b())) === "4,1,0,0", {
      timeout: 10_000,
      timeoutMsg: "the S was not marked with 4 extremes and 1 inflection",
    });
    const features = await canvasImage(b());
    expect(features, "the marks and the box are drawn").not.toBe(plain);
    await shot(b(), "features");
    await check(b(), "show-comb", true);
    await b().pause(300);
    const comb = await canvasImage(b());
    expect(comb, "the comb is drawn over them").not.toBe(features);
    await shot(b(), "comb");
    await check(b(), "show-features", false);
    await check(b(), "show-comb", false);
    await b().waitUntil(async () => (await marked(b())) === "", {
      timeout: 10_000,
      timeoutMsg: "the marks did not go",
    });
    expect(await canvasImage(b()), "the same picture as before").toBe(plain);
  });

  it("writes the continuity at each join of a natural spline", async () => {
    await openExample(b(), "natural-wave");
    const plain = await canvasImage(b());
    await check(b(), "show-joins", true);
    // Seven points, six arcs, five joins, each C².
    await b().waitUntil(async () => (await marked(b())).endsWith(",5"), {
      timeout: 10_000,
      timeoutMsg: "the five joins were not marked",
    });
    expect(await canvasImage(b())).not.toBe(plain);
    await shot(b(), "joins");
    // The box's own words say what the marks mean, in the language of the page.
    const title = await b().$("#show-joins").getAttribute("title");
    expect(title).toMatch(/C⁰.*G¹.*C¹.*C²/);
    // The prepared G¹-but-not-C¹ example: chordal Catmull-Rom through unevenly spaced points.
    await openExample(b(), "measure-join-g1");
    await b().waitUntil(async () => (await marked(b())).endsWith(",3"), {
      timeout: 10_000,
      timeoutMsg: "the three joins of the G¹ example were not marked",
    });
    await b().waitUntil(
      async () => (await b().$("#formula-joins").getAttribute("data-joins")) === "G1 G1 G1",
      { timeout: 10_000, timeoutMsg: "the G¹ example's joins were not all G¹" },
    );
    await shot(b(), "joins-g1");
    await check(b(), "show-joins", false);
    await b().waitUntil(async () => (await marked(b())) === "", {
      timeout: 10_000,
      timeoutMsg: "the join marks did not go",
    });
  });

  it("saves the comb and the osculating circle into the picture when they are shown", async () => {
    await openExample(b(), "shape-s");
    const dir = mkdtempSync(join(tmpdir(), "curvelab-marks-"));
    const save = async (name: string): Promise<Buffer> => {
      const file = join(dir, name);
      await b().$("#save-image").click();
      await answerDialog(b(), file, "save");
      await b().waitUntil(() => existsSync(file), {
        timeout: 10_000,
        timeoutMsg: `${name} not saved`,
      });
      await b().pause(300);
      return readFileSync(file);
    };
    const plain = await save("plain.png");
    await check(b(), "show-comb", true);
    await check(b(), "curvature", true);
    await setInput(b(), "t-scrub", "0.3");
    const marked = await save("marked.png");
    await check(b(), "show-comb", false);
    await check(b(), "curvature", false);
    // Both are whole PNG pictures of the same size (scale 2: 2000 × 1400), and they differ.
    for (const png of [plain, marked]) {
      expect(png.subarray(1, 4).toString("latin1")).toBe("PNG");
      expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([2000, 1400]);
    }
    expect(marked.equals(plain)).toBe(false);
  });
});
