// The web build (dist-web) in headless Chromium, served over HTTP as any static host would:
// placing, simulating and dragging with the mouse and with a finger, import and export through
// the file pickers, downloads, the File System Access API and drag-and-drop, exercises made,
// answered, saved and opened again, the review's refusal in three languages, and offline use.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import type { Browser, BrowserContext, CDPSession, Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, describe, expect, it } from "vitest";
import { launch } from "./browser";
import { type Served, serve } from "./serve.mjs";

const REPO = join(import.meta.dirname, "..", "..");
const DIST = join(REPO, "dist-web");

let browser: Browser;
let server: Served;
let context: BrowserContext | null = null;
let errors: string[] = [];

beforeAll(async () => {
  browser = await launch();
  server = await serve(DIST);
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

afterEach(async () => {
  await context?.close();
  context = null;
  expect(errors, "errors on the page").toEqual([]);
  errors = [];
});

/** Hides the File System Access API, as in Firefox and Safari: pickers and downloads instead. */
const WITHOUT_FS_ACCESS = () => {
  for (const name of ["showOpenFilePicker", "showSaveFilePicker"]) {
    Object.defineProperty(window, name, { value: undefined, configurable: true });
  }
};

/** Opens the page in a fresh browser context and waits until the core has listed the curves. */
async function open(
  options: { touch?: boolean; init?: () => void; serviceWorkers?: boolean } = {},
): Promise<Page> {
  context = await browser.newContext({
    viewport: { width: 1280, height: 800 },
    hasTouch: options.touch ?? false,
    acceptDownloads: true,
    serviceWorkers: options.serviceWorkers ? "allow" : "block",
  });
  if (options.init) await context.addInitScript(options.init);
  const page = await context.newPage();
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  await page.goto(server.url);
  await page.waitForSelector('#curve-chooser input[value="coons-n"]');
  return page;
}

/** The CSS position in the page of plane point (x, y) on the canvas `id`. */
function at(page: Page, x: number, y: number, id = "canvas"): Promise<[number, number]> {
  return page.evaluate(
    ([px, py, canvasId]) => {
      const canvas = document.getElementById(canvasId) as HTMLCanvasElement;
      const r = canvas.getBoundingClientRect();
      const [ox, oy, k] = [canvas.dataset.ox, canvas.dataset.oy, canvas.dataset.scale].map(Number);
      return [r.left + (ox ?? 0) + px * (k ?? 1), r.top + (oy ?? 0) + (700 - py) * (k ?? 1)] as [
        number,
        number,
      ];
    },
    [x, y, id] as [number, number, string],
  );
}

async function click(page: Page, x: number, y: number, button: "left" | "right" = "left") {
  const [sx, sy] = await at(page, x, y);
  await page.mouse.click(sx, sy, { button });
}

async function setInput(page: Page, id: string, value: string): Promise<void> {
  await page.evaluate(
    ([elId, v]) => {
      const el = document.getElementById(elId) as HTMLInputElement;
      el.value = v;
      el.dispatchEvent(new Event("input", { bubbles: true }));
      el.dispatchEvent(new Event("change", { bubbles: true }));
    },
    [id, value] as [string, string],
  );
}

async function simDone(page: Page): Promise<void> {
  await page.waitForFunction(() => document.body.dataset.simState === "done", null, {
    timeout: 20_000,
  });
}

function listCounts(page: Page): Promise<{ rows: number; samples: number }> {
  return page.evaluate(() => {
    const list = document.getElementById("list") as HTMLElement;
    return { rows: Number(list.dataset.rows), samples: Number(list.dataset.samples) };
  });
}

async function message(page: Page, includes: string): Promise<string> {
  await page.waitForFunction(
    (text) => document.getElementById("message")?.textContent?.includes(text) ?? false,
    includes,
    { timeout: 10_000 },
  );
  return (await page.textContent("#message")) ?? "";
}

/** The Hermite-1 curve of these tests: P0, V0, P1, V1 (placed with left, right, left, right). */
const HERMITE: [number, number][] = [
  [200, 200],
  [260, 300],
  [600, 400],
  [700, 300],
];

/** Chooses Hermite-1 at full speed and Δt 0.01. */
async function prepare(page: Page): Promise<void> {
  await page.click('#curve-chooser input[value="hermite-1"]');
  await setInput(page, "dt", "0.01");
  await setInput(page, "speed", "100");
}

/** Clicks a toolbar button, opening the toolbar's "More" menu first when the button sits there. */
async function clickTool(page: Page, selector: string): Promise<void> {
  const inMore = await page.evaluate((sel) => {
    const menu = document.querySelector(sel)?.closest("#more-menu");
    return menu instanceof HTMLElement && menu.hidden;
  }, selector);
  if (inMore) await page.click("#more");
  await page.click(selector);
}

async function download(page: Page, button: string): Promise<{ name: string; bytes: Buffer }> {
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click(button)]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), bytes: readFileSync(path) };
}

/** The P and V rows of a CSV export as [kind, x, y]. */
function placed(csv: string): [string, number, number][] {
  return csv
    .split("\n")
    .filter((l) => /^[PV],/.test(l))
    .map((l) => {
      const [kind, , x, y] = l.split(",");
      return [kind ?? "", Number(x), Number(y)];
    });
}

describe("the web build with a mouse", () => {
  it("plots a Hermite curve placed with left and right clicks, and drags a point", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) await click(page, x, y, i % 2 ? "right" : "left");
    await simDone(page);
    expect(await listCounts(page)).toEqual({ rows: 4 + 101, samples: 101 });

    const [x0, y0] = await at(page, 200, 200);
    const [x1, y1] = await at(page, 300, 120);
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++)
      await page.mouse.move(x0 + ((x1 - x0) * i) / 8, y0 + ((y1 - y0) * i) / 8);
    await page.mouse.up();
    const { name, bytes } = await download(page, "#export");
    expect(name).toBe("curve.csv");
    const [p0] = placed(bytes.toString());
    expect(p0?.[0]).toBe("P");
    expect(Math.abs((p0?.[1] ?? 0) - 300), `P0 after the drag: ${p0}`).toBeLessThanOrEqual(2);
    expect(Math.abs((p0?.[2] ?? 0) - 120), `P0 after the drag: ${p0}`).toBeLessThanOrEqual(2);
  });

  it("exports as a download, imports it through the file picker, and exports the same file", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) await click(page, x, y, i % 2 ? "right" : "left");
    await simDone(page);
    const first = await download(page, "#export");
    const text = first.bytes.toString();
    expect(text.startsWith("# curvelab 1\n# curve: hermite-1\n"), text.slice(0, 60)).toBe(true);
    expect(text.split("\n").filter((l) => l.startsWith("C,")).length).toBe(101);

    await page.click("#reset");
    await page.waitForFunction(() => document.body.dataset.simState === "idle");
    const [chooser] = await Promise.all([page.waitForEvent("filechooser"), page.click("#import")]);
    await chooser.setFiles({ name: "task1.csv", mimeType: "text/csv", buffer: first.bytes });
    expect(await message(page, "task1.csv")).toContain("Opened task1.csv");
    // The message is shown as the file is taken; its samples are plotted a moment later.
    await page.waitForFunction(() => document.getElementById("list")?.dataset.rows === "105");
    expect((await listCounts(page)).rows).toBe(4 + 101);

    const second = await download(page, "#export");
    expect(second.name, "the export goes to the file that was opened").toBe("task1.csv");
    expect(second.bytes.toString()).toBe(text);
  });

  it("says where a bad file is wrong, and keeps the work", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) await click(page, x, y, i % 2 ? "right" : "left");
    const [chooser] = await Promise.all([page.waitForEvent("filechooser"), page.click("#open")]);
    await chooser.setFiles({
      name: "bad.csv",
      mimeType: "text/csv",
      buffer: Buffer.from("x,y\n1,2\n3,zz\n"),
    });
    const text = await message(page, "bad.csv");
    expect(text, text).toMatch(/bad\.csv.*line 3/i);
    expect((await listCounts(page)).rows).toBeGreaterThanOrEqual(4);
  });

  it("saves the picture, drawn by the core, as a PNG download", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) await click(page, x, y, i % 2 ? "right" : "left");
    const png = await download(page, "#save-image");
    expect(png.name).toBe("curve.png");
    expect([...png.bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect(png.bytes.length).toBeGreaterThan(10_000);
  });

  it("marks the curve, cuts it at t and saves the comb in the picture, all by the WebAssembly core", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await page.click('#curve-chooser input[value="bezier-3"]');
    await setInput(page, "speed", "100");
    await page.check("#snap-grid"); // exact coordinates, whatever the pixels
    // The symmetric S of the core's tests, scaled: one inflection at t = ½, two extremes in y.
    for (const [x, y] of [
      [200, 350],
      [400, 550],
      [600, 150],
      [800, 350],
    ] as const)
      await click(page, x, y);
    await simDone(page);
    await page.check("#show-features");
    await page.waitForFunction(
      () => document.getElementById("canvas")?.dataset.marks === "2,1,0,0",
    );
    await page.check("#show-comb");
    const png = await download(page, "#save-image");
    expect([...png.bytes.subarray(1, 4)]).toEqual([0x50, 0x4e, 0x47]);
    await page.uncheck("#show-comb");
    await page.uncheck("#show-features");
    await page.waitForFunction(() => document.getElementById("canvas")?.dataset.marks === "");
    // Cut at the inflection and keep the first piece: from P0 to the middle of the S.
    await setInput(page, "t-scrub", "0.5");
    await page.click("#split-first");
    expect(await message(page, "The piece")).toContain("from 0 to 0.5");
    await simDone(page);
    const csv = (await download(page, "#export")).bytes.toString();
    expect(placed(csv).map(([, x, y]) => `${x} ${y}`)).toEqual([
      "200 350",
      "300 450",
      "400 400",
      "500 350",
    ]);
  });

  it("opens a CSV file dropped on the page, and refuses two at once", async () => {
    const page = await open();
    const csv = readFileSync(join(REPO, "examples", "fig6-coons-4.csv"), "utf8");
    const drop = (files: string[]) =>
      page.evaluate(
        ([text, names]) => {
          const dt = new DataTransfer();
          for (const name of names) dt.items.add(new File([text], name, { type: "text/csv" }));
          const canvas = document.getElementById("canvas") as HTMLCanvasElement;
          canvas.dispatchEvent(
            new DragEvent("dragover", { dataTransfer: dt, bubbles: true, cancelable: true }),
          );
          canvas.dispatchEvent(
            new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }),
          );
        },
        [csv, files] as [string, string[]],
      );
    await drop(["fig6-coons-4.csv"]);
    expect(await message(page, "fig6-coons-4.csv")).toContain("Opened fig6-coons-4.csv");
    expect(await page.isChecked('#curve-chooser input[value="coons-4"]')).toBe(true);
    await drop(["a.csv", "b.csv"]);
    expect(await message(page, "2 files were dropped")).toContain("drop one CSV file at a time");
  });

  it("reads and writes back through the File System Access API where the browser has it", async () => {
    const csv = readFileSync(join(REPO, "examples", "fig4-bezier-1.csv"), "utf8");
    const page = await open({
      init: () => {
        const w = window as unknown as Record<string, unknown>;
        const writes: string[] = [];
        w.__writes = writes;
        const handle = (name: string, text: string) => ({
          name,
          getFile: async () => new File([text], name, { type: "text/csv" }),
          createWritable: async () => {
            const parts: Blob[] = [];
            return {
              write: async (b: Blob) => void parts.push(b),
              close: async () => void writes.push(`${name}\n${await new Blob(parts).text()}`),
            };
          },
        });
        w.showOpenFilePicker = async () => [handle("task3.csv", (w.__csv as string) ?? "")];
        w.showSaveFilePicker = async (o: { suggestedName: string }) =>
          handle(`new-${o.suggestedName}`, "");
      },
    });
    await page.evaluate((text) => {
      (window as unknown as Record<string, unknown>).__csv = text;
    }, csv);
    expect(await page.title()).toBe("Untitled — CurveLab");
    await page.click("#open");
    expect(await message(page, "task3.csv")).toContain("Opened task3.csv");
    expect(await page.title()).toBe("task3.csv — CurveLab");
    await page.click("#export");
    await message(page, "Exported to task3.csv");
    await page.keyboard.press("Control+Shift+S");
    await message(page, "Exported to new-task3.csv");
    expect(await page.title(), "the file saved to is the project's").toBe(
      "new-task3.csv — CurveLab",
    );
    // Another project in its place: an example is no longer new-task3.csv's, and Export asks.
    await page.click("#examples");
    await page.click("#example-shape-heart");
    await message(page, "shape-heart.csv");
    expect(await page.title()).toBe("• Untitled — CurveLab");
    await page.click("#export");
    await message(page, "Exported to new-shape-heart.csv");
    await page.click("#reset");
    await page.keyboard.press("Control+S");
    await message(page, "Place all the points first");
    const writes = await page.evaluate(
      () => (window as unknown as { __writes: string[] }).__writes,
    );
    expect(writes.map((w) => w.split("\n")[0])).toEqual([
      "task3.csv",
      "new-task3.csv",
      "new-shape-heart.csv",
    ]);
    expect(placed(writes[0]?.slice(writes[0].indexOf("\n") + 1) ?? "")).toEqual(placed(csv));
  });
});

describe("exercises in the web build", () => {
  type Xy = [number, number];
  interface Exercise {
    task: number;
    points: Xy[];
    hidden: number[];
  }

  /** The exercise the page shows, generated by the same WebAssembly core under Node. */
  async function generated(task: number, seed: number): Promise<Exercise> {
    const core = (await import(join(REPO, "wasm", "pkg", "curvelab_wasm.js"))) as {
      initSync(o: { module: BufferSource }): unknown;
      generate_exercise(request: string): string;
    };
    core.initSync({ module: readFileSync(join(REPO, "wasm", "pkg", "curvelab_wasm_bg.wasm")) });
    return JSON.parse(core.generate_exercise(JSON.stringify({ task, seed }))) as Exercise;
  }

  async function verdict(page: Page): Promise<string | null> {
    await page.waitForSelector("#ex-verdict[data-pass]", { timeout: 10_000 });
    return page.getAttribute("#ex-verdict", "data-pass");
  }

  /** Places the hidden points, each `off` units up or down (towards the middle), and checks. */
  async function answer(page: Page, ex: Exercise, off: number): Promise<void> {
    await page.click("#ex-clear");
    for (const h of ex.hidden) {
      const [x, y] = ex.points[h] ?? [0, 0];
      const [sx, sy] = await at(page, x, y > 350 ? y - off : y + off, "exercise-canvas");
      await page.mouse.click(sx, sy);
      await page.waitForTimeout(50);
    }
    await page.click("#ex-check");
  }

  it("generates a task, checks a right and a wrong answer, saves it and opens it again", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await clickTool(page, "#exercise-enter");
    await page.waitForSelector("body[data-exercise=on]");
    await page.evaluate(() => {
      (document.getElementById("ex-seed") as HTMLInputElement).value = "17";
      const select = document.getElementById("ex-task") as HTMLSelectElement;
      select.value = "3";
      select.dispatchEvent(new Event("change", { bubbles: true }));
    });
    await page.waitForFunction(() =>
      /3/.test(document.getElementById("ex-prompt")?.textContent ?? ""),
    );
    const ex = await generated(3, 17);
    expect(ex.hidden.length, JSON.stringify(ex)).toBeGreaterThan(0);
    await answer(page, ex, 0);
    expect(await verdict(page), (await page.textContent("#ex-verdict")) ?? "").toBe("true");
    await answer(page, ex, 150);
    await page.waitForFunction(
      () => document.getElementById("ex-verdict")?.dataset.pass === "false",
    );

    const saved = await download(page, "#ex-save");
    expect(saved.name).toBe("task3-seed17.csv");
    expect(saved.bytes.toString()).toContain("# exercise");
    await page.click("#ex-leave");
    await page.waitForFunction(() => document.body.dataset.exercise === undefined);

    // Open (the project's button) recognises an exercise file, as the app does.
    const [chooser] = await Promise.all([page.waitForEvent("filechooser"), page.click("#open")]);
    await chooser.setFiles({ name: saved.name, mimeType: "text/csv", buffer: saved.bytes });
    await page.waitForSelector("body[data-exercise=on]");
    await answer(page, ex, 0);
    expect(await verdict(page)).toBe("true");

    // And so does the exercise's own Open.
    const [again] = await Promise.all([page.waitForEvent("filechooser"), page.click("#ex-open")]);
    await again.setFiles({ name: "again.csv", mimeType: "text/csv", buffer: saved.bytes });
    expect(await message(page, "again.csv")).toContain("again.csv");
    expect(await page.getAttribute("body", "data-exercise")).toBe("on");
  });

  it("makes an exercise from the curve on the canvas", async () => {
    const page = await open({ init: WITHOUT_FS_ACCESS });
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) await click(page, x, y, i % 2 ? "right" : "left");
    await simDone(page);
    await clickTool(page, "#make-exercise");
    await page.check('#make-entries input[value="1"]');
    await page.click("#make-ok");
    await page.waitForSelector("body[data-exercise=on]");
    const [x, y] = HERMITE[1] ?? [0, 0];
    const [sx, sy] = await at(page, x, y, "exercise-canvas");
    await page.mouse.click(sx, sy);
    await page.click("#ex-check");
    expect(await verdict(page), (await page.textContent("#ex-verdict")) ?? "").toBe("true");
  });

  it("says in each language that the review of many submissions is the desktop app's", async () => {
    const page = await open();
    const said: string[] = [];
    for (const lang of ["en", "sk", "hu"]) {
      await page.selectOption("#language", lang);
      await clickTool(page, "#review-show");
      await page.waitForFunction((before) => {
        const text = document.getElementById("message")?.textContent ?? "";
        return text !== "" && text !== before;
      }, said.at(-1) ?? "");
      said.push((await page.textContent("#message")) ?? "");
      expect(await page.isVisible("#review"), "no empty gallery opens").toBe(false);
    }
    expect(said[0]).toContain("desktop app");
    expect(said[1]).toContain("aplikácie pre počítač");
    expect(said[2]).toContain("asztali alkalmazás");
  });
});

describe("the web build with a finger", () => {
  /** Touches with one finger through the DevTools protocol: what a tablet's screen sends. */
  async function finger(cdp: CDPSession, path: [number, number][], holdMs = 0): Promise<void> {
    const [first, ...rest] = path;
    if (!first) return;
    const point = ([x, y]: [number, number]) => [{ x, y, id: 1, radiusX: 8, radiusY: 8 }];
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: point(first) });
    if (holdMs) await new Promise((r) => setTimeout(r, holdMs));
    for (const p of rest) {
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: point(p) });
    }
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  }

  it("places points with taps, vectors with a long press, and drags a point from near it", async () => {
    const page = await open({ touch: true, init: WITHOUT_FS_ACCESS });
    const cdp = await page.context().newCDPSession(page);
    expect(await page.$eval("#canvas", (c) => getComputedStyle(c).touchAction)).toBe("none");
    await prepare(page);
    for (const [i, [x, y]] of HERMITE.entries()) {
      await finger(cdp, [await at(page, x, y)], i % 2 ? 700 : 0);
      await page.waitForTimeout(50);
      if (i === 0) {
        // After a touch, the hints speak of a held finger, not of a right click.
        expect(await page.textContent("#hint")).toBe(
          "Now place the vector of P0: hold a finger where its tip goes",
        );
      }
    }
    await simDone(page);
    expect(await listCounts(page)).toEqual({ rows: 4 + 101, samples: 101 });

    // 16 px beside P1: out of a mouse's reach, within a finger's.
    const [x0, y0] = await at(page, 600, 400);
    const [x1, y1] = await at(page, 500, 500);
    const path: [number, number][] = [];
    for (let i = 0; i <= 8; i++)
      path.push([x0 + 16 + ((x1 - x0) * i) / 8, y0 + ((y1 - y0) * i) / 8]);
    await finger(cdp, path);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    // The tour's step on placing points speaks of taps too.
    await page.click("#help");
    await page.waitForSelector(".driver-popover");
    await page.waitForFunction(() => document.body.dataset.tourStep === "1");
    // The tour ignores a key pressed while it moves between steps: one step at a time.
    for (const step of ["2", "3"]) {
      await page.keyboard.press("ArrowRight");
      await page.waitForFunction((s) => document.body.dataset.tourStep === s, step);
    }
    expect(await page.textContent(".driver-popover-description")).toMatch(/^Tap to place/);
    await page.keyboard.press("Escape");
    await page.waitForSelector(".driver-popover", { state: "detached" });
    const { bytes } = await download(page, "#export");
    const rows = placed(bytes.toString());
    expect(rows.map((r) => r[0])).toEqual(["P", "V", "P", "V"]);
    const p1 = rows[2] ?? ["", 0, 0];
    expect(Math.abs(p1[1] - 500), `P1 after the drag: ${p1}`).toBeLessThanOrEqual(2);
    expect(Math.abs(p1[2] - 500), `P1 after the drag: ${p1}`).toBeLessThanOrEqual(2);
  });
});

describe("the web build offline", () => {
  it("opens again from its service worker's cache when the server is gone", async () => {
    const own = await serve(DIST);
    context = await browser.newContext({ serviceWorkers: "allow" });
    const page = await context.newPage();
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(own.url);
    await page.waitForSelector('#curve-chooser input[value="coons-n"]');
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
      if (!navigator.serviceWorker.controller) {
        await new Promise((r) => navigator.serviceWorker.addEventListener("controllerchange", r));
      }
    });
    await own.close();
    await page.reload();
    await page.waitForSelector('#curve-chooser input[value="coons-n"]', { timeout: 10_000 });
    // One radio per kind of the core's table.
    const kinds = JSON.parse(
      readFileSync(join(REPO, "ui", "src", "model", "curve-kinds.json"), "utf8"),
    );
    expect(await page.$$eval("#curve-chooser input", (els) => els.length)).toBe(kinds.length);
  });
});
