// The shell: the app starts, shows its main screen, talks to Rust, and refuses what it was not granted.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { invokeInPage, useApp } from "./app";
import { windowTitle } from "./ui";

describe("the CurveLab window", () => {
  const b = useApp();

  it("is titled after its project, Untitled at first, and shows its main screen", async () => {
    expect(await b().getTitle()).toBe("Untitled — CurveLab");
    expect(windowTitle(), "the native window's title").toBe("Untitled — CurveLab");
    expect(await b().$("#app").isDisplayed()).toBe(true);
  });

  it("round-trips a command to Rust and back", async () => {
    const outcome = await invokeInPage(b(), "curve_kinds");
    expect(outcome.ok, JSON.stringify(outcome)).toBe(true);
    const kinds = (outcome as { value: { id: string; minPoints: number }[] }).value;
    // The core's kind table as the protocol's test checks it in: the app answers with the same.
    const table = JSON.parse(
      readFileSync(new URL("../../ui/src/model/curve-kinds.json", import.meta.url), "utf8"),
    ) as { id: string }[];
    expect(kinds.map((k) => k.id)).toEqual(table.map((k) => k.id));
    expect(
      kinds.slice(0, 10).map((k) => k.id),
      "the paper's ten first, in its order",
    ).toEqual([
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
    const outcome = await invokeInPage(b(), "plugin:dialog|open", { options: {} });
    expect(outcome.ok, JSON.stringify(outcome)).toBe(false);
    expect(String((outcome as { error: unknown }).error)).toMatch(/not allowed/i);
  });

  it("stays on its own page, whatever the page asks to show", async () => {
    const home = await b().execute(() => window.location.href);
    for (const target of ["https://example.org/", "file:///etc/passwd", "http://localhost:1420/"]) {
      await b().execute((url: string) => {
        (window as unknown as { stayed: boolean }).stayed = true;
        window.location.href = url;
      }, target);
      // A page that left would take this script's window object with it.
      await b().pause(1500);
      const here = await b().execute(() => ({
        href: window.location.href,
        stayed: (window as unknown as { stayed?: boolean }).stayed === true,
      }));
      expect(here, target).toEqual({ href: home, stayed: true });
    }
    const opened = await b().execute(() => window.open("https://example.org/") === null);
    expect(opened, "no new window").toBe(true);
    const outcome = await invokeInPage(b(), "curve_kinds");
    expect(outcome.ok, "the page still talks to the shell").toBe(true);
  });
});
