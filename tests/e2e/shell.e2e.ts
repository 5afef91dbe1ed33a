// The shell: the app starts, shows its main screen, talks to Rust, and refuses what it was not granted.
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { type Browser, invokeInPage, openApp, screenshotOnFailure } from "./app";

describe("the CurveLab window", () => {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await openApp();
  });
  afterAll(async () => {
    await browser?.deleteSession();
  });
  screenshotOnFailure(() => browser);

  it("is titled CurveLab and shows its main screen", async () => {
    const b = browser as Browser;
    expect(await b.getTitle()).toBe("CurveLab");
    expect(await b.$("#app").isDisplayed()).toBe(true);
  });

  it("round-trips a command to Rust and back", async () => {
    const outcome = await invokeInPage(browser as Browser, "curve_kinds");
    expect(outcome.ok, JSON.stringify(outcome)).toBe(true);
    const kinds = (outcome as { value: { id: string; minPoints: number }[] }).value;
    expect(kinds.map((k) => k.id)).toEqual([
      "hermite-1",
      "hermite-2",
      "hermite-3",
      "hermite-n",
      "bezier-1",
      "bezier-2",
      "bezier-3",
      "bezier-n",
      "coons-4",
      "coons-n",
    ]);
    expect(kinds.find((k) => k.id === "coons-n")?.minPoints).toBe(4);
  });

  it("refuses a command the window was not granted", async () => {
    // The dialog plugin's own commands are not in the capability: dialogs are opened from Rust only.
    const outcome = await invokeInPage(browser as Browser, "plugin:dialog|open", { options: {} });
    expect(outcome.ok, JSON.stringify(outcome)).toBe(false);
    expect(String((outcome as { error: unknown }).error)).toMatch(/not allowed/i);
  });
});
