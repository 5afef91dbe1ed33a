// The list's s column: each sample's length from the curve's start, measured by the core, shown
// on its switch, exported with the file and shown again when that file is opened.
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import type { Browser } from "./app";
import { SCREENSHOT_DIR, screenshot, useApp } from "./app";
import {
  answerDialog,
  chooseCurve,
  clickPlane,
  clickTool,
  keys,
  listCounts,
  setInput,
  waitForSim,
} from "./ui";

/** The cells of the list's last row (scrolled to its end), and whether the s column is shown. */
async function lastRow(b: Browser): Promise<{ cells: string[]; shown: boolean; on: boolean }> {
  return b.execute(() => {
    const box = document.getElementById("list") as HTMLElement;
    box.scrollTop = box.scrollHeight;
    box.dispatchEvent(new Event("scroll"));
    const rows = box.querySelectorAll(".list-rows li");
    const last = rows[rows.length - 1];
    const pane = document.getElementById("listpane") as HTMLElement;
    const s = last?.children[5] as HTMLElement | undefined;
    return {
      cells: [...(last?.children ?? [])].map((c) => c.textContent ?? ""),
      shown: pane.dataset.lengths === "true" && s !== undefined && s.offsetWidth > 0,
      on: (document.getElementById("show-lengths") as HTMLInputElement).checked,
    };
  });
}

/** Waits until the last row's s cell reads `want`. */
async function waitForLength(b: Browser, want: string): Promise<void> {
  await b.waitUntil(async () => (await lastRow(b)).cells[5] === want, {
    timeout: 10_000,
    timeoutMsg: `the last sample's s did not become ${want}`,
  });
}

describe("the length column of the list", () => {
  const b = useApp();

  it("shows s from the core, exports it, and an imported file shows it again", {
    timeout: 120_000,
  }, async () => {
    const dir = mkdtempSync(join(tmpdir(), "curvelab-lengths-"));
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await chooseCurve(b(), "bezier-1");
    await setInput(b(), "speed", "100");
    // A straight line from (100, 100) to (400, 500): 500 long, s = 500·t.
    await clickPlane(b(), 100, 100);
    await clickPlane(b(), 400, 500);
    await waitForSim(b(), "done");
    expect(await listCounts(b())).toEqual({ rows: 2 + 101, samples: 101 });
    expect((await lastRow(b())).shown, "hidden until switched on").toBe(false);

    await b().$("#show-lengths").click();
    await waitForLength(b(), "500.00");
    const row = await lastRow(b());
    expect(row.cells.slice(0, 5)).toEqual(["C", "0", "1", "400.00", "500.00"]);
    expect(row.shown, "the column is laid out").toBe(true);
    await screenshot(b(), join(SCREENSHOT_DIR, "length-column.png"));

    // What the list shows is what the file gets.
    const file = join(dir, "line.csv");
    keys("ctrl+shift+s");
    await answerDialog(b(), file, "save");
    await b().waitUntil(() => readFileSafe(file).includes("\nC,100,"), {
      timeout: 10_000,
      timeoutMsg: "the file was not exported",
    });
    const text = readFileSync(file, "utf8");
    const lines = text.trimEnd().split("\n");
    expect(lines).toContain("kind,index,x,y,arc,t,s");
    expect(lines).toContain("P,0,100,100,,,");
    const cRows = lines.filter((l) => l.startsWith("C,"));
    expect(cRows).toHaveLength(101);
    for (const l of cRows) {
      const f = l.split(",").map(Number);
      expect(Math.abs((f[6] as number) - 500 * (f[5] as number)), l).toBeLessThan(1e-9);
    }

    // Switched off and reset, then the file opened again: its column shows.
    await b().$("#show-lengths").click();
    expect((await lastRow(b())).on).toBe(false);
    await b().$("#reset").click();
    await waitForSim(b(), "idle");
    await clickTool(b(), "#open");
    await answerDialog(b(), file, "open");
    await waitForSim(b(), "done");
    await waitForLength(b(), "500.00");
    const again = await lastRow(b());
    expect([again.on, again.shown], "an imported file with s shows the column").toEqual([
      true,
      true,
    ]);
    // Exported once more without a change, it is the same file.
    keys("ctrl+s");
    await b().pause(1500);
    expect(readFileSync(file, "utf8")).toBe(text);
  });
});

/** The file's text, or nothing while it is not there. */
function readFileSafe(path: string): string {
  try {
    return readFileSync(path, "utf8");
  } catch {
    return "";
  }
}
