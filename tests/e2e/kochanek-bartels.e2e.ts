// Kochanek–Bartels in the real app: the type picked in the chooser, its tension, bias and
// continuity on three sliders of their own, points placed with the mouse, the joins the core
// measures turning from C¹ to C⁰ as C moves off 0, and the three values kept in the file; its
// example opened with its values.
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
  await screenshot(b, join(SCREENSHOT_DIR, `kochanek-bartels-${name}.png`));
}

/** The slider's label, value and readout. */
async function setting(
  b: Browser,
  key: string,
): Promise<{ label: string; value: string; text: string }> {
  return {
    label: await textOf(b, `label[for="setting-${key}"]`),
    value: await b.$(`#setting-${key}`).getValue(),
    text: await textOf(b, `#setting-${key}-readout`),
  };
}

/** The verdicts of the joins in the formula panel, e.g. "C1 C1 C1". */
async function joins(b: Browser): Promise<string> {
  return (await b.$("#formula-joins").getAttribute("data-joins")) ?? "";
}

async function joinsBecome(b: Browser, want: string): Promise<void> {
  await b.waitUntil(async () => (await joins(b)) === want, {
    timeout: 10_000,
    timeoutMsg: `the joins did not become ${want}`,
  });
}

describe("Kochanek–Bartels", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
  });

  it("has T, B and C on sliders, and C off 0 turns every join from C¹ to C⁰", async () => {
    await chooseCurve(b(), "kochanek-bartels-n");
    expect(await b().$("#curve-settings").isDisplayed()).toBe(true);
    expect(await setting(b(), "tension")).toEqual({ label: "T", value: "0", text: "0" });
    expect(await setting(b(), "bias")).toEqual({ label: "B", value: "0", text: "0" });
    expect(await setting(b(), "continuity")).toEqual({ label: "C", value: "0", text: "0" });
    expect(await b().$("#setting-alpha").isExisting(), "no α: the tangents are uniform").toBe(
      false,
    );
    await setPointCount(b(), 5);
    await setInput(b(), "speed", "100");
    const points: [number, number][] = [
      [100, 200],
      [280, 520],
      [480, 220],
      [700, 520],
      [900, 250],
    ];
    for (const [x, y] of points) await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    // Four arcs (points − 1) of 101 samples each.
    expect(await listCounts(b())).toEqual({ rows: 5 + 4 * 101, samples: 4 * 101 });
    expect(await textOf(b(), "#formula-degree")).toMatch(/4 arcs/);
    expect(await textOf(b(), "#formula-degree")).toMatch(/d⁻ and d⁺/);
    // C = 0: one tangent at each point, C¹ joins.
    await joinsBecome(b(), "C1 C1 C1");
    const smooth = await canvasImage(b());
    await shot(b(), "smooth");

    // C = −0.6: two tangents at each point, a corner at every join.
    await setInput(b(), "setting-continuity", "-0.6");
    await waitForSim(b(), "done");
    expect((await setting(b(), "continuity")).text).toBe("−0.6");
    await joinsBecome(b(), "C0 C0 C0");
    const corners = await canvasImage(b());
    expect(corners).not.toBe(smooth);
    await shot(b(), "continuity");

    // Tension and bias reshape the curve too; the joins stay corners.
    await setInput(b(), "setting-tension", "0.4");
    await waitForSim(b(), "done");
    await setInput(b(), "setting-bias", "0.5");
    await waitForSim(b(), "done");
    expect(await joins(b())).toBe("C0 C0 C0");
    expect(await canvasImage(b())).not.toBe(corners);
    await shot(b(), "tension-bias");

    // Each let-go slider is one undo step: three undos bring the smooth curve back.
    for (let i = 0; i < 3; i++) {
      await b().$("#undo").click();
      await waitForSim(b(), "done");
    }
    await b().waitUntil(async () => (await setting(b(), "continuity")).value === "0", {
      timeout: 10_000,
      timeoutMsg: "undo did not bring C back to 0",
    });
    await joinsBecome(b(), "C1 C1 C1");
    expect(await canvasImage(b())).toBe(smooth);

    // Saved with the project: the three values as metadata lines.
    await setInput(b(), "setting-bias", "-0.25");
    await waitForSim(b(), "done");
    const file = join(mkdtempSync(join(tmpdir(), "curvelab-kb-")), "mine.csv");
    await b().$("#export").click();
    await answerDialog(b(), file, "save");
    await b().waitUntil(() => existsSync(file), { timeout: 10_000, timeoutMsg: "not saved" });
    const text = readFileSync(file, "utf8");
    expect(text).toMatch(/^# curve: kochanek-bartels-n$/m);
    expect(text).toMatch(/^# tension: 0$/m);
    expect(text).toMatch(/^# bias: -0\.25$/m);
    expect(text).toMatch(/^# continuity: 0$/m);
  });

  it("opens its example with its T, B and C", async () => {
    await setInput(b(), "speed", "100");
    await clickTool(b(), "#examples");
    await b().$("#example-kochanek-bartels").click();
    await b().waitUntil(
      async () => (await textOf(b(), "#message")).includes("kochanek-bartels.csv"),
      { timeout: 10_000, timeoutMsg: "the example was not opened" },
    );
    await waitForSim(b(), "done");
    expect(await b().$(`#curve-chooser input[value="kochanek-bartels-n"]`).isSelected()).toBe(true);
    expect((await setting(b(), "tension")).text).toBe("0.25");
    expect((await setting(b(), "bias")).text).toBe("0.5");
    expect((await setting(b(), "continuity")).text).toBe("−0.5");
    // Six points, five arcs, a corner at each of the four inner points.
    expect(await listCounts(b())).toEqual({ rows: 6 + 5 * 101, samples: 5 * 101 });
    await joinsBecome(b(), "C0 C0 C0 C0");
    await shot(b(), "example");
    // The formula panel: the general form with d⁺ and d⁻, the numbers at t, the joins.
    await b().execute(() => document.getElementById("formula-joins")?.scrollIntoView());
    await b().pause(200);
    await shot(b(), "example-formula");
  });
});
