// Guidance in the real app: the 13-step walkthrough, every built-in example, switching language.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { type Browser, openApp, SCREENSHOT_DIR, screenshot, screenshotOnFailure } from "./app";
import { clickTool } from "./ui";

async function shot(b: Browser, name: string): Promise<void> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await screenshot(b, join(SCREENSHOT_DIR, `guidance-${name}.png`));
}

const bodyData = (b: Browser, key: string) =>
  b.execute((k: string) => document.body.dataset[k] ?? null, key);

describe("guidance", () => {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await openApp();
    const b = browser;
    // Start as a first-time user: no remembered tour, hints on, English.
    await b.execute(() => {
      for (const k of Object.keys(localStorage))
        if (k.startsWith("curvelab.")) localStorage.removeItem(k);
      localStorage.setItem("curvelab.language", "en");
      location.reload();
    });
    await b.$("#formula-general math").waitForExist({ timeout: 30_000 });
  });
  afterAll(async () => {
    await browser?.deleteSession();
  });
  screenshotOnFailure(() => browser);

  it("offers the walkthrough on first start", async () => {
    const b = browser as Browser;
    const offer = b.$("#help-offer");
    await offer.waitForDisplayed({ timeout: 10_000 });
    expect(await b.$("#help-offer-text").getText()).toContain("13-step tour");
    await shot(b, "offer");
  });

  it("walks through all 13 steps with the keyboard and the buttons, and remembers it finished", async () => {
    const b = browser as Browser;
    await b.$("#help").click();
    const popover = b.$(".driver-popover");
    await popover.waitForDisplayed({ timeout: 10_000 });
    expect(await b.$("#help-offer").isDisplayed()).toBe(false);
    const titles: string[] = [];
    for (let step = 1; step <= 13; step++) {
      await b.waitUntil(async () => (await bodyData(b, "tourStep")) === String(step), {
        timeout: 5_000,
        timeoutMsg: `the tour did not reach step ${step}`,
      });
      titles.push(await b.$(".driver-popover-title").getText());
      if (step === 3) await shot(b, "tour-step3");
      if (step < 6) await b.keys("ArrowRight");
      else await b.$(".driver-popover-next-btn").click();
    }
    expect(titles.map((t) => t.split(".")[0])).toEqual(
      Array.from({ length: 13 }, (_, i) => String(i + 1)),
    );
    expect(titles[8]).toContain("Speed and bending");
    expect(titles[12]).toContain("Reset");
    await b.waitUntil(async () => (await bodyData(b, "tour")) === "finished", { timeout: 5_000 });
    expect(await b.$(".driver-popover").isExisting()).toBe(false);
    expect(await b.execute(() => localStorage.getItem("curvelab.tour.finished"))).toBe("1");
  });

  it("can be left with Escape and resumed at the same step", async () => {
    const b = browser as Browser;
    await b.$("#help").click();
    await b.$(".driver-popover").waitForDisplayed({ timeout: 10_000 });
    // Help starts at the beginning after a finished tour (driver.js reports the step a moment
    // after the popover is drawn).
    await b.waitUntil(async () => (await bodyData(b, "tourStep")) === "1", {
      timeout: 5_000,
      timeoutMsg: `the tour did not start at step 1 (at ${await bodyData(b, "tourStep")})`,
    });
    for (let step = 2; step <= 4; step++) {
      await b.keys("ArrowRight");
      await b.waitUntil(async () => (await bodyData(b, "tourStep")) === String(step), {
        timeout: 5_000,
        timeoutMsg: `the tour did not reach step ${step}`,
      });
    }
    await b.keys("Escape");
    await b.waitUntil(async () => (await bodyData(b, "tour")) === "left", { timeout: 5_000 });
    await b.$("#help").click();
    await b.waitUntil(async () => (await bodyData(b, "tourStep")) === "4", {
      timeout: 5_000,
      timeoutMsg: "the tour did not resume at step 4",
    });
    await b.keys("Escape");
    await b.waitUntil(async () => (await bodyData(b, "tour")) === "left", { timeout: 5_000 });
  });

  it("loads every built-in example and completes its simulation", async () => {
    const b = browser as Browser;
    // Fast, not instant, so that the simulation really runs to its end.
    await b.execute(() => {
      const s = document.getElementById("speed") as HTMLInputElement;
      s.value = "96";
      s.dispatchEvent(new Event("input", { bubbles: true }));
    });
    await clickTool(b, "#examples");
    const ids: string[] = await b.execute(() =>
      Array.from(document.querySelectorAll("#examples-menu button[data-example]"), (e) => e.id),
    );
    await b.keys("Escape");
    expect(ids.length).toBeGreaterThanOrEqual(15);
    for (const id of ids) {
      await clickTool(b, "#examples");
      await b.$(`#${id}`).click();
      await b.waitUntil(
        async () =>
          (await b.$("#message").getText()).includes(`${id.slice("example-".length)}.csv`),
        {
          timeout: 10_000,
          timeoutMsg: `${id}: no message; it says "${await b.$("#message").getText()}"`,
        },
      );
      const message = await b.$("#message").getText();
      if (id.startsWith("example-task")) {
        // A task opens as the task, as the paper's figures 9–12 show it on the left.
        expect(message, id).toMatch(/^Opened the exercise /);
        expect(await bodyData(b, "exercise"), id).toBe("on");
        const task = id.slice("example-task".length, "example-task".length + 1);
        expect(await b.$("#ex-prompt").getText(), id).toMatch(new RegExp(`^Task ${task}:`));
        expect(await b.$("#ex-task").getValue(), id).toBe(task);
        await b.$("#ex-solution").click();
        expect(await b.$("#ex-solution").getAttribute("aria-pressed"), id).toBe("true");
        await shot(b, id);
        // The last task stays open: the next example (a shape) must leave it to be seen.
        if (task !== "4") {
          await b.$("#ex-leave").click();
          expect(await bodyData(b, "exercise"), id).toBeNull();
        }
        continue;
      }
      expect(message, id).toMatch(/read from .*; simulation started/);
      expect(await bodyData(b, "exercise"), id).toBeNull();
      await b.waitUntil(async () => (await bodyData(b, "simState")) === "done", {
        timeout: 30_000,
        timeoutMsg: `${id}: the simulation did not complete`,
      });
      const live = await b.$("#formula-live").getAttribute("data-x");
      expect(Number.isFinite(Number(live)), `${id} formula point ${live}`).toBe(true);
      if (id.includes("fig8") || id.includes("heart") || id.includes("fig5")) await shot(b, id);
    }
  });

  it("switches the visible labels to Slovak and Hungarian", async () => {
    const b = browser as Browser;
    const select = b.$("#language");
    await select.selectByAttribute("value", "sk");
    await b.waitUntil(async () => (await b.$("#save-image").getText()) === "Uložiť obrázok", {
      timeout: 5_000,
    });
    expect(await b.$("#help").getAttribute("title")).toBe("Pomocník (J)");
    expect(await b.$("#formula-title").getText()).toBe("Vzorec (F)");
    expect(await b.$("label[for='curve-hermite-1'], #curve-hermite-1").isExisting()).toBe(true);
    const kindLabel = await b.execute(
      () => document.getElementById("curve-bezier-3")?.parentElement?.textContent?.trim() ?? "",
    );
    expect(kindLabel).toBe("Bézierova, stupeň 3");
    expect(await b.execute(() => document.documentElement.lang)).toBe("sk");
    await shot(b, "slovak");
    await select.selectByAttribute("value", "hu");
    await b.waitUntil(async () => (await b.$("#save-image").getText()) === "Kép mentése", {
      timeout: 5_000,
    });
    expect(await b.$("#list-title").getText()).toBe("Lista (B)");
    await select.selectByAttribute("value", "en");
    await b.waitUntil(async () => (await b.$("#save-image").getText()) === "Save image", {
      timeout: 5_000,
    });
  });
});
