// The same curve, other control points, in the real app: a Hermite arc put in place as its cubic
// Bézier (the numbers of the formula, the same samples, one undo back), a uniform Catmull-Rom as
// Hermite-n, and a centripetal one refused with the reason.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { beforeEach, describe, expect, it } from "vitest";
import { type Browser, SCREENSHOT_DIR, screenshot, useApp } from "./app";
import { chooseCurve, clickPlane, setInput, setPointCount, textOf, waitForSim } from "./ui";

async function shot(b: Browser, name: string): Promise<void> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await screenshot(b, join(SCREENSHOT_DIR, `convert-${name}.png`));
}

/** Sets a check box of the side panel by clicking it, as a person does. */
async function check(b: Browser, id: string, on: boolean): Promise<void> {
  const box = b.$(`#${id}`);
  if ((await box.isSelected()) !== on) await box.click();
}

/** The rows the list has drawn from its top (the entries, then the first samples), as text. */
async function listTop(b: Browser): Promise<{ entries: string[]; samples: Map<string, string> }> {
  await b.execute(() => {
    const list = document.getElementById("list") as HTMLElement;
    list.scrollTop = 0;
    list.dispatchEvent(new Event("scroll"));
  });
  await b.pause(300);
  const [entries, samples] = await b.execute(() => {
    // Kind, index or arc, t, x and y (a sixth cell, the length s, is left out).
    const text = (row: Element) => [...row.children].slice(0, 5).map((c) => c.textContent ?? "");
    const list = document.getElementById("list") as HTMLElement;
    return [
      [...list.querySelectorAll(".row-p, .row-v")].map((row) => text(row).join(" ")),
      [...list.querySelectorAll(".row-c")].map(text),
    ] as [string[], string[][]];
  });
  // A sample by its arc and t, with its x and y to two decimals.
  return {
    entries,
    samples: new Map(samples.map(([, arc, t, x, y]) => [`${arc} ${t}`, `${x} ${y}`])),
  };
}

/** The placed entries as the list shows them: kind, index, x and y. */
async function entries(b: Browser): Promise<string[]> {
  return (await listTop(b)).entries;
}

/** Whether the samples the list now shows are those of `before` wherever both have one. */
async function sameSamples(b: Browser, before: Map<string, string>): Promise<void> {
  const after = (await listTop(b)).samples;
  const common = [...after.keys()].filter((k) => before.has(k));
  expect(common.length, "samples shown before and after").toBeGreaterThanOrEqual(4);
  for (const k of common) expect(after.get(k), `the sample at arc, t = ${k}`).toBe(before.get(k));
}

/** The buttons of the conversions the current curve offers, by target type. */
async function targets(b: Browser): Promise<string[]> {
  return b.execute(() =>
    [...document.querySelectorAll<HTMLButtonElement>("#conversions button")].map(
      (x) => x.dataset.to ?? "",
    ),
  );
}

async function convert(b: Browser, to: string): Promise<void> {
  await b.$(`#conversions button[data-to="${to}"]`).click();
}

async function waitForMessage(b: Browser, start: string): Promise<string> {
  await b.waitUntil(async () => (await textOf(b, "#message")).startsWith(start), {
    timeout: 10_000,
    timeoutMsg: `no message starting "${start}"`,
  });
  return textOf(b, "#message");
}

describe("the same curve, other control points", () => {
  const b = useApp();
  beforeEach(async () => {
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await setInput(b(), "speed", "100");
    // On the 10-unit grid: points with exact coordinates.
    await check(b(), "snap-grid", true);
  });

  it("puts a Hermite arc in place as its cubic Bézier, and undo brings it back", async () => {
    await chooseCurve(b(), "hermite-1");
    // P0 (200, 200) with V0 = (300, 300), P1 (800, 200) with V1 = (0, 300).
    // Each point with a left click, the tip of its vector with a right click.
    for (const [x, y, button] of [
      [200, 200, 1],
      [500, 500, 3],
      [800, 200, 1],
      [800, 500, 3],
    ] as const)
      await clickPlane(b(), x, y, button);
    await waitForSim(b(), "done");
    expect(await entries(b())).toEqual([
      "P 0  200 200",
      "V 0  500 500",
      "P 1  800 200",
      "V 1  800 500",
    ]);
    expect(await targets(b())).toEqual(["bezier-3", "coons-4"]);
    const title = await b().$('#conversions button[data-to="bezier-3"]').getAttribute("title");
    expect(title).toMatch(/^The same curve, other control points/);
    const before = (await listTop(b())).samples;
    expect(before.size).toBeGreaterThan(5);
    await shot(b(), "hermite");
    await convert(b(), "bezier-3");
    expect(await waitForMessage(b(), "Now a")).toBe(
      'Now a "Bézier, third degree" curve: the same curve, other control points',
    );
    await waitForSim(b(), "done");
    expect(await b().$(`#curve-chooser input[value="bezier-3"]`).isSelected()).toBe(true);
    // B1 = P0 + V0/3, B2 = P1 − V1/3.
    expect(await entries(b())).toEqual([
      "P 0  200 200",
      "P 1  300 300",
      "P 2  800 100",
      "P 3  800 200",
    ]);
    await sameSamples(b(), before);
    expect(await targets(b())).toEqual(["hermite-1", "coons-4"]);
    await shot(b(), "bezier");
    // The buttons in Slovak and Hungarian, beside the degree note.
    for (const [lang, label] of [
      ["sk", "Ako Hermite-1"],
      ["hu", "Hermite-1-ként"],
    ] as const) {
      await b().$("#language").selectByAttribute("value", lang);
      await b().waitUntil(
        async () => (await textOf(b(), '#conversions button[data-to="hermite-1"]')) === label,
        { timeout: 10_000, timeoutMsg: `no "${label}"` },
      );
      await shot(b(), `bezier-${lang}`);
    }
    await b().$("#language").selectByAttribute("value", "en");
    await b().$("#undo").click();
    await b().waitUntil(async () => b().$(`#curve-chooser input[value="hermite-1"]`).isSelected(), {
      timeout: 10_000,
      timeoutMsg: "undo did not bring the Hermite arc back",
    });
    expect(await entries(b())).toEqual([
      "P 0  200 200",
      "V 0  500 500",
      "P 1  800 200",
      "V 1  800 500",
    ]);
  });

  it("puts a uniform Catmull-Rom curve in place as Hermite-n, and refuses a centripetal one", async () => {
    await chooseCurve(b(), "catmull-rom-n");
    await b().$("#setting-alpha-0").click();
    await setPointCount(b(), 4);
    const points = [
      [150, 200],
      [300, 500],
      [700, 450],
      [850, 150],
    ] as const;
    for (const [x, y] of points) await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    expect(await targets(b())).toEqual(["hermite-n"]);
    const before = (await listTop(b())).samples;
    await shot(b(), "catmull-rom");
    await convert(b(), "hermite-n");
    await waitForMessage(b(), "Now a");
    await waitForSim(b(), "done");
    expect(await b().$(`#curve-chooser input[value="hermite-n"]`).isSelected()).toBe(true);
    // Each point with the Catmull-Rom tangent: (P_(j+1) − P_(j−1))/2 inside, the chord at the ends.
    expect(await entries(b())).toEqual([
      "P 0  150 200",
      "V 0  300 500",
      "P 1  300 500",
      "V 1  575 625",
      "P 2  700 450",
      "V 2  975 275",
      "P 3  850 150",
      "V 3  1000 -150",
    ]);
    await sameSamples(b(), before);
    await shot(b(), "hermite-n");

    // Centripetal: the two arcs meeting at a point have tangents of different lengths there.
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await chooseCurve(b(), "catmull-rom-n");
    await b().$("#setting-alpha-0_5").click();
    await setPointCount(b(), 4);
    for (const [x, y] of points) await clickPlane(b(), x, y, 1);
    await waitForSim(b(), "done");
    await convert(b(), "hermite-n");
    expect(await waitForMessage(b(), "The Hermite form")).toBe(
      "The Hermite form is exact only for uniform Catmull-Rom (α = 0): with α = 0.5 the two arcs meeting at P1 have different tangent vectors there",
    );
    expect(await b().$(`#curve-chooser input[value="catmull-rom-n"]`).isSelected()).toBe(true);
    expect(await entries(b())).toHaveLength(4);
    await shot(b(), "refused");
    await check(b(), "snap-grid", false);
  });
});
