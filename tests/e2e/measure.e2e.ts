// Seeing why, in the real app: how the curve bends at t (κ, the osculating circle, T and N), and
// the same number of samples spaced evenly along the length instead of in t, kept in the file.
import { existsSync, mkdirSync, mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { type Browser, SCREENSHOT_DIR, screenshot, useApp } from "./app";
import {
  answerDialog,
  chooseCurve,
  clickPlane,
  clickTool,
  listCounts,
  setInput,
  textOf,
  waitForSim,
  xdo,
} from "./ui";

async function shot(b: Browser, name: string): Promise<void> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await screenshot(b, join(SCREENSHOT_DIR, `measure-${name}.png`));
}

/** Sets a check box of the side panel by clicking it, as a person does. */
async function check(b: Browser, id: string, on: boolean): Promise<void> {
  const box = b.$(`#${id}`);
  if ((await box.isSelected()) !== on) await box.click();
}

async function canvasImage(b: Browser): Promise<string> {
  xdo("mousemove", "5", "5");
  await b.pause(200);
  return b.execute(() => (document.getElementById("canvas") as HTMLCanvasElement).toDataURL());
}

/** The C rows of a saved project (`C,index,x,y,arc,t`) as arc, t, x, y. */
function samplesOf(text: string): number[][] {
  return text
    .split("\n")
    .filter((l) => l.startsWith("C,"))
    .map((l) => {
      const [, , x, y, arc, t] = l.split(",").map(Number);
      return [arc ?? Number.NaN, t ?? Number.NaN, x ?? Number.NaN, y ?? Number.NaN];
    });
}

/** The largest and smallest gap between neighbouring samples of one arc, as a ratio. */
function unevenness(rows: number[][]): number {
  const gaps: number[] = [];
  for (let i = 1; i < rows.length; i++) {
    const [a, b] = [rows[i - 1] ?? [], rows[i] ?? []];
    if (a[0] !== b[0] || (b[1] ?? 0) === 1) continue; // the last piece of an arc is shorter
    gaps.push(Math.hypot((b[2] ?? 0) - (a[2] ?? 0), (b[3] ?? 0) - (a[3] ?? 0)));
  }
  return Math.max(...gaps) / Math.min(...gaps);
}

describe("seeing why a curve looks as it does", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await setInput(b(), "speed", "100");
    // Placed on the 10-unit grid: points with exact coordinates, and a κ known in closed form.
    await check(b(), "snap-grid", true);
  });
  afterEach(async () => {
    await check(b(), "snap-grid", false);
    await check(b(), "curvature", false);
    await check(b(), "by-length", false);
  });

  it("says how much the curve bends at t and draws its osculating circle", async () => {
    await chooseCurve(b(), "bezier-2");
    // The parabola B(t) = (200 + 600t, 500 − 800t + 800t²): at t = ½ its vertex (500, 300), where
    // x′ = 600, y′ = 0, y″ = 1600: κ = 600·1600/600³ = 1/225, the centre 225 above the vertex.
    for (const [x, y] of [
      [200, 500],
      [500, 100],
      [800, 500],
    ] as const)
      await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    const before = await canvasImage(b());
    await check(b(), "curvature", true);
    await setInput(b(), "t-scrub", "0.5");
    await b().waitUntil(async () => (await textOf(b(), "#formula-curvature")).includes("225"), {
      timeout: 10_000,
      timeoutMsg: "the curvature line did not say the radius 225",
    });
    expect(await textOf(b(), "#formula-curvature")).toBe(
      "Curvature κ = 0.004444, turning left: the osculating circle has radius 225 and centre (500, 525)",
    );
    // The speed and curvature plot of the whole curve, beside the basis plot.
    expect(await b().$("#profile-plot").isDisplayed()).toBe(true);
    // Below the fold of the panel, where WebDriver reads no rendered text: the element's own.
    const caption = await b().execute(
      () => document.getElementById("profile-caption")?.textContent ?? "",
    );
    expect(caption).toMatch(/^Speed \|C′\(t\)\| and curvature κ/);
    await b().execute(() => document.getElementById("profile-plot")?.scrollIntoView());
    await shot(b(), "profile");
    const k = Number(await b().$("#formula-curvature").getAttribute("data-curvature"));
    expect(Math.abs(k - 1 / 225)).toBeLessThan(1e-15);
    expect(await canvasImage(b()), "the circle, T and N are drawn").not.toBe(before);
    await shot(b(), "curvature");
    // In Slovak, with decimal commas.
    await b().$("#language").selectByAttribute("value", "sk");
    await b().waitUntil(
      async () => (await textOf(b(), "#formula-curvature")).startsWith("Krivosť"),
      {
        timeout: 10_000,
        timeoutMsg: "the curvature line was not in Slovak",
      },
    );
    expect(await textOf(b(), "#formula-curvature")).toBe(
      "Krivosť κ = 0,004444, zatáča doľava: oskulačná kružnica má polomer 225 a stred (500; 525)",
    );
    await b().$("#language").selectByAttribute("value", "en");
    // Switched off, the circle, T and N go; the current point stays.
    const on = await canvasImage(b());
    await check(b(), "curvature", false);
    await b().pause(300);
    expect(await canvasImage(b())).not.toBe(on);
    expect(
      await textOf(b(), "#formula-curvature"),
      "the numbers stay in the formula panel",
    ).toMatch(/^Curvature/);
  });

  it("spaces as many samples evenly along the length, and the file keeps them", async () => {
    await chooseCurve(b(), "bezier-3");
    // A cubic that runs slowly near its start and fast in the middle: uneven dots at equal Δt.
    for (const [x, y] of [
      [100, 100],
      [120, 130],
      [900, 650],
      [900, 150],
    ] as const)
      await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    // The first export asks where; later ones save the project's own file again.
    const file = join(mkdtempSync(join(tmpdir(), "curvelab-spacing-")), "spacing.csv");
    let last = "";
    const save = async () => {
      await b().$("#export").click();
      if (!last) await answerDialog(b(), file, "save");
      await b().waitUntil(() => existsSync(file) && readFileSync(file, "utf8") !== last, {
        timeout: 10_000,
        timeoutMsg: "not saved",
      });
      last = readFileSync(file, "utf8");
      return samplesOf(last);
    };
    const byT = await save();
    expect(byT.length).toBe(101);
    expect(unevenness(byT), "equal steps in t bunch the dots up").toBeGreaterThan(3);
    await shot(b(), "by-t");
    await check(b(), "by-length", true);
    await waitForSim(b(), "done");
    expect(await listCounts(b()), "as many samples as before").toEqual({
      rows: 4 + 101,
      samples: 101,
    });
    await shot(b(), "by-length");
    const byLength = await save();
    expect(byLength.length).toBe(101);
    // Chords of equal arcs: equal to well within a percent at this density.
    expect(unevenness(byLength), "equal steps in length").toBeLessThan(1.01);
    expect(byLength[0]?.[1]).toBe(0);
    expect(byLength[100]?.[1]).toBe(1);
    // Back to equal steps in t: the first file's samples again.
    await check(b(), "by-length", false);
    await waitForSim(b(), "done");
    expect(await save()).toEqual(byT);
  });

  it("says how the arcs meet: C¹ for uniform Catmull-Rom, G¹ for centripetal, C² for a natural spline", async () => {
    const joins = () => b().$("#formula-joins").getAttribute("data-joins");
    const open = async (id: string) => {
      await clickTool(b(), "#examples");
      await b().$(`#example-${id}`).click();
      await b().waitUntil(async () => (await textOf(b(), "#message")).includes(`${id}.csv`), {
        timeout: 10_000,
        timeoutMsg: `the example ${id} was not opened`,
      });
      await waitForSim(b(), "done");
    };
    await open("catmull-rom-uniform");
    await b().waitUntil(async () => /^(C1 )*C1$/.test((await joins()) ?? ""), {
      timeout: 10_000,
      timeoutMsg: "the uniform Catmull-Rom joins were not all C¹",
    });
    // Centripetal: the tangents keep their direction across a join, not their length.
    await b().$("#setting-alpha-0_5").click();
    await waitForSim(b(), "done");
    await b().waitUntil(async () => /^(G1 )*G1$/.test((await joins()) ?? ""), {
      timeout: 10_000,
      timeoutMsg: "the centripetal joins were not all G¹",
    });
    const reason = await b().execute(
      () => document.querySelector("#formula-joins span")?.getAttribute("title") ?? "",
    );
    expect(reason).toMatch(/^G¹ but not C¹: the same direction, lengths [\d.]+ and [\d.]+$/);
    await open("natural-wave");
    await b().waitUntil(async () => (await joins()) === "C2 C2 C2 C2 C2", {
      timeout: 10_000,
      timeoutMsg: "the natural spline's five joins were not C²",
    });
    expect(
      await b().execute(() => document.getElementById("formula-joins")?.textContent ?? ""),
    ).toBe("Where the arcs meet: 0|1 C², 1|2 C², 2|3 C², 3|4 C², 4|5 C²");
    await b().execute(() => document.getElementById("profile-plot")?.scrollIntoView());
    await shot(b(), "joins");
  });

  it("raises a Bézier curve's degree: the same curve, more control points, closer to it", async () => {
    await chooseCurve(b(), "bezier-3");
    for (const [x, y] of [
      [100, 100],
      [150, 600],
      [700, 650],
      [900, 120],
    ] as const)
      await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    const before = await listCounts(b());
    expect(await b().$("#elevate").isDisplayed()).toBe(true);
    await b().$("#elevate").click();
    await b().waitUntil(async () => (await textOf(b(), "#message")).startsWith("Degree 4"), {
      timeout: 10_000,
      timeoutMsg: "no word of the raised degree",
    });
    await waitForSim(b(), "done");
    expect(await textOf(b(), "#message")).toBe(
      "Degree 4: the same curve, now with 5 control points",
    );
    expect(await b().$(`#curve-chooser input[value="bezier-n"]`).isSelected()).toBe(true);
    expect(await b().$("#point-count").getValue()).toBe("5");
    expect(await listCounts(b()), "one more point, as many samples").toEqual({
      rows: before.rows + 1,
      samples: before.samples,
    });
    for (let i = 0; i < 5; i++) {
      await b().$("#elevate").click();
      await b().waitUntil(
        async () => (await textOf(b(), "#message")).startsWith(`Degree ${5 + i}`),
        { timeout: 10_000, timeoutMsg: `degree ${5 + i} was not reached` },
      );
    }
    await waitForSim(b(), "done");
    expect(await b().$("#point-count").getValue()).toBe("10");
    await shot(b(), "elevated");
    await b().$("#undo").click();
    await b().waitUntil(async () => (await b().$("#point-count").getValue()) === "9", {
      timeout: 10_000,
      timeoutMsg: "undo did not take one degree back",
    });
    // Not a Bézier curve: no degree to raise.
    await chooseCurve(b(), "coons-n");
    expect(await b().$("#elevate").isDisplayed()).toBe(false);
  });

  it("cuts a Bézier curve at t and keeps one piece: the same piece of curve, its own points", async () => {
    await chooseCurve(b(), "bezier-2");
    // The parabola of the first test: cut at t = ½, its vertex (500, 300).
    for (const [x, y] of [
      [200, 500],
      [500, 100],
      [800, 500],
    ] as const)
      await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    const points = () =>
      b().execute(() => {
        const list = document.getElementById("list") as HTMLElement;
        list.scrollTop = 0;
        list.dispatchEvent(new Event("scroll"));
        return [...list.querySelectorAll(".row-p")].map((row) =>
          [...row.children]
            .slice(2, 5)
            .map((c) => c.textContent ?? "")
            .join(" "),
        );
      });
    // At t = 1 one piece would be a point: it says so and changes nothing.
    await b().$("#split-first").click();
    await b().waitUntil(async () => (await textOf(b(), "#message")).startsWith("Choose a t"), {
      timeout: 10_000,
      timeoutMsg: "no word about cutting at an end",
    });
    await setInput(b(), "t-scrub", "0.5");
    await b().$("#split-first").click();
    await b().waitUntil(async () => (await textOf(b(), "#message")).startsWith("The piece"), {
      timeout: 10_000,
      timeoutMsg: "the curve was not cut",
    });
    expect(await textOf(b(), "#message")).toBe(
      "The piece for t from 0 to 0.5: the same piece of curve, with its own control points",
    );
    await waitForSim(b(), "done");
    await b().pause(300);
    // The left edge of the construction at ½: P0, the midpoint of P0 P1, the vertex.
    expect(await points()).toEqual([" 200 500", " 350 300", " 500 300"]);
    await shot(b(), "split");
    await b().$("#undo").click();
    await b().waitUntil(async () => (await points()).join() === " 200 500, 500 100, 800 500", {
      timeout: 10_000,
      timeoutMsg: "undo did not bring the whole curve back",
    });
    await setInput(b(), "t-scrub", "0.5");
    await b().$("#split-second").click();
    await b().waitUntil(async () => (await points()).join() === " 500 300, 650 300, 800 500", {
      timeout: 10_000,
      timeoutMsg: "the second piece was not kept",
    });
  });
});
