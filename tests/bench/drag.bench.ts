// How long a dragged point takes to show its new curve, in the real app: from the pointer event
// to the next redraw of the curve (performance marks "drag-move" and "curve-drawn", read through
// WebDriver). Measured both ways the app can re-plot a drag: in the page with the core compiled
// to WebAssembly (what it does), and through the app's command over IPC (what it does until that
// core has loaded). Writes its table into docs/performance.md.
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { loadavg, tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { type Browser, useApp } from "../e2e/app";
import { answerDialog, planeToScreen, setInput, waitForSim, xdo } from "../e2e/ui";

const repo = resolve(fileURLToPath(new URL("../..", import.meta.url)));
/** The machine's load when the benchmark started (1-minute average). */
const loadAtStart = loadavg()[0] as number;
const results: string[] = [];
const parts: string[] = [];
const simRows: string[] = [];
const simParts: string[] = [];

/** Median and 95th percentile of each timed part of the frames (ui/src/marks.ts `timed`). */
async function timedParts(b: Browser): Promise<Map<string, number[]>> {
  const raw = await b.execute(() => {
    const t = (globalThis as { curvelabTimings?: [string, number][] }).curvelabTimings ?? [];
    return JSON.stringify(t);
  });
  const by = new Map<string, number[]>();
  for (const [name, ms] of JSON.parse(raw) as [string, number][]) {
    const list = by.get(name) ?? [];
    list.push(ms);
    by.set(name, list);
  }
  for (const list of by.values()) list.sort((p, q) => p - q);
  return by;
}

/** A CSV with `n` control points on a wide zigzag. */
function zigzag(curve: string, n: number): string {
  const rows = Array.from({ length: n }, (_, i) => {
    const x = 50 + (900 * i) / (n - 1);
    const y = i % 2 === 0 ? 150 + (i % 7) * 10 : 550 - (i % 5) * 10;
    return `P,${i},${x.toFixed(2)},${y},,`;
  });
  return `# curvelab 1\n# curve: ${curve}\nkind,index,x,y,arc,t\n${rows.join("\n")}\n`;
}

function percentile(sorted: number[], p: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))] as number;
}

/**
 * For each pointer move: the time until the canvas first shows a curve sampled for that move or
 * a later one. The marks carry the move's number (`Model.moves`); a curve drawn from an earlier
 * request does not count. Moves that no drawn curve answers (skipped over) are left out.
 */
/**
 * While the benchmark's timings are on: the interval between animation frames ("page.frame")
 * and how long a zero timeout waits ("page.busy"): how busy the page's thread is, our script
 * and WebKit's style, layout and paint together. Runs until `stopWatching`.
 */
async function watchPage(b: Browser): Promise<void> {
  await b.execute(() => {
    const out = (globalThis as { curvelabTimings?: [string, number][] }).curvelabTimings;
    if (!out) return;
    (globalThis as { curvelabWatch?: boolean }).curvelabWatch = true;
    let last = performance.now();
    const frame = (t: number) => {
      if (!(globalThis as { curvelabWatch?: boolean }).curvelabWatch) return;
      out.push(["page.frame", t - last]);
      last = t;
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
    const busy = () => {
      const t0 = performance.now();
      setTimeout(() => {
        if (!(globalThis as { curvelabWatch?: boolean }).curvelabWatch) return;
        out.push(["page.busy", performance.now() - t0]);
        busy();
      }, 0);
    };
    busy();
  });
}

async function stopWatching(b: Browser): Promise<void> {
  await b.execute(() => {
    (globalThis as { curvelabWatch?: boolean }).curvelabWatch = false;
  });
}

/**
 * For each pointer move: the time until a drawn curve answers it, and whether the first redraw
 * of the curve after the move already did (the move was shown at the next frame).
 */
async function latencies(b: Browser): Promise<{ ms: number; first: boolean }[]> {
  return b.execute(() => {
    const entries = (name: string) =>
      performance
        .getEntriesByName(name)
        .map((e) => [e.startTime, Number((e as PerformanceMark).detail)] as [number, number]);
    const moves = entries("drag-move");
    const drawn = entries("curve-drawn");
    return moves.flatMap(([t, move]) => {
      const next = drawn.find(([d, of]) => d >= t && of >= move);
      const redraw = drawn.find(([d]) => d >= t);
      return next === undefined ? [] : [{ ms: next[0] - t, first: redraw === next }];
    });
  });
}

describe("dragging a point of a 200-point curve", () => {
  const b = useApp();

  const paths = [
    ["page", "in the page (WebAssembly core)", false],
    ["ipc", "through IPC (the app's command)", true],
  ] as const;
  for (const curve of ["bezier-n", "coons-n"])
    for (const [path, how, viaApp] of paths)
      it(`re-plots ${curve} ${how} while the point moves`, async () => {
        const dir = mkdtempSync(join(tmpdir(), "curvelab-bench-"));
        const file = join(dir, `${curve}-200.csv`);
        writeFileSync(file, zigzag(curve, 200));
        await b().$("body[data-live-core]").waitForExist({ timeout: 10_000 });
        await setInput(b(), "speed", "100");
        await b().$("#open").click();
        await answerDialog(b(), file, "open");
        await waitForSim(b(), "done");
        await b().execute((via: boolean) => {
          performance.clearMarks("drag-move");
          performance.clearMarks("curve-drawn");
          (globalThis as { curvelabTimings?: unknown }).curvelabTimings = [];
          (globalThis as { curvelabLiveViaApp?: boolean }).curvelabLiveViaApp = via;
        }, viaApp);
        const x = 50 + (900 * 100) / 199;
        const [sx, sy] = await planeToScreen(b(), x, 150 + (100 % 7) * 10);
        xdo("mousemove", String(sx), String(sy));
        xdo("mousedown", "1");
        // Let the press be handled (it grabs the point and draws the still layer) before moving.
        await b().pause(300);
        await watchPage(b());
        for (let i = 1; i <= 150; i++) {
          xdo("mousemove", String(sx + (i % 50)), String(sy - Math.floor(i / 3)));
          await b().pause(8);
        }
        xdo("mouseup", "1");
        await stopWatching(b());
        await b().pause(500);
        const shown = await latencies(b());
        const ms = shown.map((s) => s.ms).sort((p, q) => p - q);
        expect(ms.length).toBeGreaterThan(5);
        const first = (100 * shown.filter((s) => s.first).length) / shown.length;
        const row = `| ${curve}, 200 points | ${how} | ${ms.length} | ${percentile(ms, 50).toFixed(1)} | ${percentile(ms, 95).toFixed(1)} | ${(ms.at(-1) as number).toFixed(1)} | ${first.toFixed(0)} % |`;
        console.log(row);
        results.push(row);
        for (const [name, list] of [...(await timedParts(b()))].sort()) {
          parts.push(
            `| ${curve} | ${path} | \`${name}\` | ${list.length} | ${percentile(list, 50).toFixed(1)} | ${percentile(list, 95).toFixed(1)} |`,
          );
        }
        await b().execute(() => {
          delete (globalThis as { curvelabTimings?: unknown }).curvelabTimings;
          delete (globalThis as { curvelabLiveViaApp?: boolean }).curvelabLiveViaApp;
        });
        await b().$("#reset").click();
      });

  it("keeps the frame rate of a simulation with 100 000 plotted samples", async () => {
    // 103 Coons points make 100 arcs; at Δt 0.001 that is 100 100 samples.
    const dir = mkdtempSync(join(tmpdir(), "curvelab-bench-"));
    const file = join(dir, "coons-n-103.csv");
    writeFileSync(file, zigzag("coons-n", 103));
    await setInput(b(), "dt", "0.001");
    await setInput(b(), "speed", "99"); // 10 000 points a second
    await b().$("#open").click();
    await answerDialog(b(), file, "open");
    await waitForSim(b(), "running");
    await b().execute(() => {
      (globalThis as { curvelabTimings?: unknown }).curvelabTimings = [];
    });
    // From 90 000 plotted samples to the end: the interval between animation frames.
    const raw = await b().executeAsync((done: (json: string) => void) => {
      const list = document.getElementById("list") as HTMLElement;
      const plotted = () => Number(list.dataset.samples ?? 0);
      const frames: number[] = [];
      let last = 0;
      const tick = (t: number) => {
        const state = document.body.dataset.simState;
        if (plotted() >= 90_000) {
          if (last > 0) frames.push(t - last);
          last = t;
        }
        if (state === "running") requestAnimationFrame(tick);
        else done(JSON.stringify({ frames, plotted: plotted() }));
      };
      requestAnimationFrame(tick);
    });
    const { frames, plotted } = JSON.parse(raw) as { frames: number[]; plotted: number };
    expect(plotted, "samples plotted at the end").toBeGreaterThanOrEqual(100_000);
    expect(frames.length, "frames seen after 90 000 samples").toBeGreaterThan(2);
    const ms = [...frames].sort((p, q) => p - q);
    const row = `| coons-n, 103 points, Δt 0.001 (${plotted} samples), 10 000 samples/s | ${ms.length} | ${percentile(ms, 50).toFixed(1)} | ${percentile(ms, 95).toFixed(1)} | ${(1000 / percentile(ms, 50)).toFixed(0)} |`;
    console.log(row);
    simRows.push(row);
    for (const [name, list] of [...(await timedParts(b()))].sort()) {
      simParts.push(
        `| \`${name}\` | ${list.length} | ${percentile(list, 50).toFixed(1)} | ${percentile(list, 95).toFixed(1)} |`,
      );
    }
    console.log(simParts.join("\n"));
    await b().execute(() => {
      delete (globalThis as { curvelabTimings?: unknown }).curvelabTimings;
    });
    await setInput(b(), "dt", "0.01");
    await b().$("#reset").click();
  });

  it("records the table in docs/performance.md", () => {
    // A partial run (a filter, a failed measurement) keeps the recorded section as it is.
    if (results.length < 4 || simRows.length < 1) {
      console.log("not all measurements were taken: docs/performance.md is left as it is");
      return;
    }
    const doc = join(repo, "docs", "performance.md");
    const begin = "<!-- drag:begin -->";
    const end = "<!-- drag:end -->";
    const section = [
      begin,
      "## Dragging a point (real app)",
      "",
      "From the pointer event that moves a point to the next redraw of the curve on the canvas",
      "(performance marks `drag-move` → `curve-drawn`, read through WebDriver). A move counts as",
      "shown when the canvas shows a curve sampled for that move or a later one (the marks carry",
      "the move's number). Both ways the app can re-plot a drag: in the page, by the core compiled",
      "to WebAssembly (what the app does once that core has loaded, `sampleCurveNow` in",
      "`ui/src/api.ts`), and through IPC, the app's `sample_curve` command (what it does before,",
      "and what it did until 2026-12-15), round trip included. The release program",
      "(`npm run build`), 150 pointer moves 8 ms apart (125 Hz, xdotool), under Xvfb on this",
      '2-core machine, which has no GPU. "Shown at the next redraw": the share of moves whose',
      "curve the first redraw after the move already showed, so that no frame showed a stale curve.",
      "",
      `Measured with \`npm run bench:ui\` on ${new Date().toISOString().slice(0, 10)}, load average ${loadAtStart.toFixed(1)} at the start.`,
      "",
      "| curve | re-plotted | pointer events | median ms | p95 ms | max ms | shown at the next redraw |",
      "| --- | --- | ---: | ---: | ---: | ---: | ---: |",
      ...results,
      "",
      "Where the time goes (`globalThis.curvelabTimings`, filled by `timed` in `ui/src/marks.ts`",
      "while the benchmark runs): `drag.*` is the pointer handler, `frame.*` the parts of an",
      "animation frame, `ipc.*` a command's round trip as the page sees it, `live.sample_curve` the",
      "WebAssembly core's sampling in the page. While the point moves,",
      "`page.frame` is the interval between animation frames and `page.busy` how long a zero",
      "timeout waits: how busy the page's one thread is, with WebKit's style, layout and paint.",
      "",
      "| curve | re-plotted | part | calls | median ms | p95 ms |",
      "| --- | --- | --- | ---: | ---: | ---: |",
      ...parts,
      "",
      "### The simulation with 100 000 plotted samples",
      "",
      "The interval between animation frames (requestAnimationFrame in the page) from the",
      "90 000th plotted sample to the last, while the simulation runs: each frame draws only the",
      "new samples. Same build and display as above.",
      "",
      "| simulation | frames | median ms | p95 ms | frames/s (median) |",
      "| --- | ---: | ---: | ---: | ---: |",
      ...simRows,
      "",
      "Its parts over the whole simulation:",
      "",
      "| part | calls | median ms | p95 ms |",
      "| --- | ---: | ---: | ---: |",
      ...simParts,
      end,
    ].join("\n");
    const text = readFileSync(doc, "utf8");
    const at = text.indexOf(begin);
    const next =
      at < 0
        ? `${text.trimEnd()}\n\n${section}\n`
        : text.slice(0, at) + section + text.slice(text.indexOf(end) + end.length);
    writeFileSync(doc, next);
  });
});
