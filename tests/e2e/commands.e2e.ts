// The curve and file commands, called from the page exactly as ui/src/api.ts calls them.
import { copyFileSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { type Browser, FIXTURES, invokeInPage, openApp, screenshotOnFailure } from "./app";

type Opened = {
  path: string;
  name: string;
  curve: string | null;
  points: [number, number][];
  replay: number[][];
};

describe("the commands behind the UI", () => {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await openApp();
  });
  afterAll(async () => {
    await browser?.deleteSession();
  });
  screenshotOnFailure(() => browser);

  it("samples a curve into raw f64 bytes", async () => {
    const b = browser as Browser;
    const result = await b.executeAsync(
      (done: (r: { ok: boolean; values?: number[]; error?: unknown }) => void) => {
        const internals = (
          window as unknown as {
            __TAURI_INTERNALS__: { invoke: (c: string, a: unknown) => Promise<unknown> };
          }
        ).__TAURI_INTERNALS__;
        const request = {
          curve: "bezier-1",
          points: [
            [0, 0],
            [100, 50],
          ],
          arcs: [{ step: 0.5 }],
        };
        internals.invoke("sample_curve", { request }).then(
          (buf) => done({ ok: true, values: Array.from(new Float64Array(buf as ArrayBuffer)) }),
          (error) => done({ ok: false, error }),
        );
      },
    );
    expect(result.ok, JSON.stringify(result)).toBe(true);
    expect(result.values).toEqual([0, 0, 0, 0, 0, 0.5, 50, 25, 0, 1, 100, 50]);
  });

  it("refuses too few points with a sentence", async () => {
    const outcome = await invokeInPage(browser as Browser, "sample_curve", {
      request: {
        curve: "coons-n",
        points: [
          [0, 0],
          [1, 1],
          [2, 2],
        ],
        arcs: [],
      },
    });
    expect(outcome.ok).toBe(false);
    const error = (outcome as { error: { kind: string; message: string } }).error;
    expect(error.kind).toBe("invalid-input");
    expect(error.message).toMatch(/at least 4 points/);
  });

  it("opens a file, replays its sampling, and exports it back over the same file", async () => {
    const dir = mkdtempSync(join(tmpdir(), "curvelab-e2e-"));
    const file = join(dir, "figure8.csv");
    copyFileSync(join(FIXTURES, "figure8-hermite-n.csv"), file);
    const opened = await invokeInPage(browser as Browser, "open_path", { request: { path: file } });
    expect(opened.ok, JSON.stringify(opened)).toBe(true);
    const project = (opened as { value: Opened }).value;
    expect(project.curve).toBe("hermite-n");
    expect(project.points).toHaveLength(12);
    expect(project.replay.map((ts) => ts.length)).toEqual([101, 51, 35, 26, 21]);

    const exported = await invokeInPage(browser as Browser, "export_project", {
      request: {
        project: {
          curve: project.curve,
          points: project.points,
          arcs: project.replay.map((ts) => ({ ts })),
        },
        preset: "canonical",
        saveAs: false,
      },
    });
    expect(exported.ok, JSON.stringify(exported)).toBe(true);
    expect((exported as { value: string }).value).toBe(file);
    const written = readFileSync(file, "utf8");
    const expectedPath = join(FIXTURES, "e2e", "figure8-exported.csv");
    if (process.env.CURVELAB_BLESS === "1") writeFileSync(expectedPath, written);
    expect(written).toBe(readFileSync(expectedPath, "utf8"));
    // The same points, and the student's exact t values, as in the file that was opened.
    const rows = (text: string) => text.split("\n").filter((l) => /^[PVC],/.test(l));
    const original = rows(readFileSync(join(FIXTURES, "figure8-hermite-n.csv"), "utf8"));
    const again = rows(written);
    expect(again).toHaveLength(original.length);
    again.forEach((row, i) => {
      const [kind, index, x, y, arc, t] = row.split(",");
      const [k0, i0, x0, y0, a0, t0] = (original[i] as string).split(",");
      expect([kind, index, arc, t]).toEqual([k0, i0, a0, t0]);
      expect(Number(x)).toBeCloseTo(Number(x0), 9);
      expect(Number(y)).toBeCloseTo(Number(y0), 9);
    });
  });

  it("names the line and column of a bad file", async () => {
    const outcome = await invokeInPage(browser as Browser, "open_path", {
      request: { path: join(FIXTURES, "bad", "arc-ends-before-1.csv") },
    });
    expect(outcome.ok).toBe(false);
    const error = (
      outcome as { error: { kind: string; message: string; line: number; column: number } }
    ).error;
    expect(error).toMatchObject({ kind: "csv", line: 7, column: 6 });
    expect(error.message).toMatch(/^arc-ends-before-1\.csv: line 7, column 6: /);
  });
});
