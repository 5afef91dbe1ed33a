// The release build driven through tauri-driver (which turns on the web view's automation): the
// "first-frame" mark and a soak of open_path + sample_curve cycles.
import { spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { createServer } from "node:net";
import { homedir } from "node:os";
import { join, relative } from "node:path";
import {
  FIXTURE,
  log,
  mb,
  median,
  RELEASE,
  repo,
  SOAK_CYCLES,
  SOAK_SECONDS,
  sleep,
} from "./config.mjs";
import { findByExe, stopTree, treeRss } from "./processes.mjs";

/** @typedef {import("webdriverio").Browser} Browser */
/**
 * What the soak found: the cycles run, the RSS after the warm-up and at the end, each batch's
 * RSS; or why it was not measured.
 * @typedef {{ mode: string, note: string, cycles: number, seconds: number, perCycle: number,
 *   warm: number, end: number, growth: number, points: { cycles: number, rss: number }[] }
 *   | { error: string }} SoakResult
 */
/**
 * The WebDriver measurements, or why there are none.
 * @typedef {{ sessionMs: number, rss: number, soak: SoakResult,
 *   mark: { sinceNavigation: number, sinceRequest: number } | null,
 *   phases: Phases | null } | { error: string }} DriverResult
 */
/**
 * When each part of the start ended, in ms after the page's navigation start (null when the page
 * did not record it): the document received, the UI's script running ("start"), the first reply
 * of the core ("kinds"), the UI built ("mounted"), the canvas's first frame, the fonts ready, the
 * last script, style and font file received, the guidance (formula panel, tour, examples) loaded
 * after the first frame, and the WebAssembly core loaded for drags.
 * @typedef {{ document: number | null, start: number | null, kinds: number | null,
 *   mounted: number | null, firstFrame: number | null, guidance: number | null,
 *   fonts: number | null,
 *   scripts: number | null, styles: number | null, fontFiles: number | null,
 *   liveCore: number | null }} Phases
 */
/** A batch of soak cycles: the samples they returned, or the error that stopped them. */
/** @typedef {{ ok: true, samples: number } | { ok: false, error: string }} BatchResult */

/** A TCP port on 127.0.0.1 that was free a moment ago. */
function freePort() {
  return /** @type {Promise<number>} */ (
    new Promise((res, rej) => {
      const srv = createServer();
      srv.once("error", rej);
      srv.listen(0, "127.0.0.1", () => {
        const address = srv.address();
        const port = typeof address === "object" && address ? address.port : 0;
        srv.close(() => res(port));
      });
    })
  );
}

/**
 * Whether something listens on `port` of 127.0.0.1.
 * @param {number} port
 * @returns {Promise<boolean>}
 */
async function portOpen(port) {
  const { connect } = await import("node:net");
  return new Promise((res) => {
    const s = connect(port, "127.0.0.1");
    s.once("connect", () => {
      s.end();
      res(true);
    });
    s.once("error", () => res(false));
  });
}

/**
 * Starts tauri-driver, opens a session on the release build, waits for the page and runs `fn`
 * with the session, how long it took, and when it was asked for (epoch ms).
 * @template T
 * @param {(browser: Browser, sessionMs: number, requested: number) => Promise<T>} fn
 * @returns {Promise<T>}
 */
async function withDriver(fn) {
  const { remote } = await import("webdriverio");
  const port = await freePort();
  const nativePort = await freePort();
  const cargoBin = join(homedir(), ".cargo", "bin", "tauri-driver");
  const driver = spawn(
    existsSync(cargoBin) ? cargoBin : "tauri-driver",
    ["--port", String(port), "--native-port", String(nativePort)],
    { stdio: ["ignore", "ignore", "inherit"], detached: true },
  );
  try {
    for (let i = 0; i < 100 && !(await portOpen(port)); i++) await sleep(100);
    const t0 = performance.now();
    const requested = Date.now();
    const browser = await remote({
      hostname: "127.0.0.1",
      port,
      logLevel: "error",
      capabilities: /** @type {WebdriverIO.Capabilities} */ ({
        "wdio:enforceWebDriverClassic": true,
        "tauri:options": { application: RELEASE },
      }),
    });
    try {
      await browser.$("#app").waitForExist({ timeout: 30_000 });
      const sessionMs = performance.now() - t0;
      return await fn(browser, sessionMs, requested);
    } finally {
      await browser.deleteSession().catch(() => undefined);
    }
  } finally {
    stopTree(driver);
  }
}

/**
 * The "first-frame" mark: [ms after navigation start, epoch ms], or null without it.
 * @param {Browser} browser
 * @returns {Promise<[number, number] | null>}
 */
async function firstFrameMark(browser) {
  const mark = await browser.execute(() => {
    const e = performance.getEntriesByName("first-frame")[0];
    return e ? [e.startTime, performance.timeOrigin + e.startTime] : null;
  });
  return /** @type {[number, number] | null} */ (mark);
}

/**
 * The parts of the start, from the page's navigation and resource timings and the UI's marks.
 * @param {Browser} browser
 * @returns {Promise<Phases | null>}
 */
async function startPhases(browser) {
  const phases = await browser.execute(() => {
    const at = (/** @type {string} */ name) =>
      performance.getEntriesByName(name)[0]?.startTime ?? null;
    const nav = /** @type {PerformanceNavigationTiming | undefined} */ (
      performance.getEntriesByType("navigation")[0]
    );
    const resources = /** @type {PerformanceResourceTiming[]} */ (
      performance.getEntriesByType("resource")
    );
    const lastOf = (/** @type {RegExp} */ re) => {
      const ends = resources.filter((r) => re.test(r.name)).map((r) => r.responseEnd);
      return ends.length ? Math.max(...ends) : null;
    };
    return {
      document: nav ? nav.responseEnd : null,
      start: at("start"),
      kinds: at("kinds"),
      mounted: at("mounted"),
      firstFrame: at("first-frame"),
      guidance: at("guidance"),
      fonts: at("fonts"),
      scripts: lastOf(/\.m?js(\?|$)/),
      styles: lastOf(/\.css(\?|$)/),
      fontFiles: lastOf(/\.(woff2?|ttf|otf)(\?|$)/),
      liveCore: at("live-core"),
    };
  });
  return /** @type {Phases | null} */ (phases);
}

/**
 * Runs `count` cycles inside the page: open_path + sample_curve ("project"), or, in a build
 * without those commands, curve_kinds + app_version ("shell", IPC and web view only).
 * @param {Browser} browser
 * @param {string} mode
 * @param {string} path
 * @param {number} count
 * @returns {Promise<BatchResult>}
 */
function soakBatch(browser, mode, path, count) {
  const batch = browser
    .executeAsync(
      /**
       * @param {string} m
       * @param {string} p
       * @param {number} n
       * @param {(result: unknown) => void} done
       */
      (m, p, n, done) => {
        /** @type {(cmd: string, args: unknown) => Promise<any>} */
        const invoke = /** @type {any} */ (window).__TAURI_INTERNALS__.invoke;
        (async () => {
          let samples = 0;
          for (let i = 0; i < n; i++) {
            if (m === "shell") {
              const kinds = await invoke("curve_kinds", {});
              await invoke("app_version", {});
              samples += kinds.length;
              continue;
            }
            const opened = await invoke("open_path", { request: { path: p } });
            const arcs = opened.replay.length
              ? opened.replay.map((/** @type {number[]} */ ts) => ({ ts }))
              : [];
            const bytes = await invoke("sample_curve", {
              request: { curve: opened.curve, points: opened.points, arcs },
            });
            samples += bytes.byteLength / 32;
          }
          return samples;
        })().then(
          (samples) => done({ ok: true, samples }),
          (error) => done({ ok: false, error: error?.message ?? JSON.stringify(error) }),
        );
      },
      mode,
      path,
      count,
    )
    .catch((error) => ({
      ok: false,
      error: error instanceof Error ? error.message : String(error),
    }));
  // (WebKitWebDriver reports some rejections as a script error instead of passing them on.)
  return /** @type {Promise<BatchResult>} */ (batch);
}

/**
 * open_path + sample_curve cycles in batches until SOAK_CYCLES or SOAK_SECONDS, with the app's
 * RSS after each batch.
 * @param {Browser} browser
 * @returns {Promise<SoakResult>}
 */
async function soak(browser) {
  const pid = findByExe(RELEASE);
  if (!pid) return { error: "could not find the app's process" };
  let mode = "project";
  let note = "";
  const probe = await soakBatch(browser, mode, FIXTURE, 1);
  if (!probe.ok) {
    mode = "shell";
    note = `open_path + sample_curve failed (${probe.error}), so the cycles call curve_kinds + app_version instead`;
    log(`soak: ${note}`);
  }
  const batch = 250;
  /** @type {{ cycles: number, rss: number }[]} */
  const points = [];
  const t0 = performance.now();
  let cycles = 0;
  let perCycle = 0;
  while (cycles < SOAK_CYCLES && (performance.now() - t0) / 1000 < SOAK_SECONDS) {
    const r = await soakBatch(browser, mode, FIXTURE, batch);
    if (!r.ok) return { error: `${r.error}` };
    perCycle = r.samples / batch;
    cycles += batch;
    points.push({ cycles, rss: treeRss(pid).total });
    if (cycles % 2000 === 0) log(`soak: ${cycles} cycles, RSS ${mb(rssOf(points.at(-1)))}`);
  }
  const seconds = (performance.now() - t0) / 1000;
  // Compare after the warm-up (the first 1000 cycles) with the end.
  const warm = rssOf(points[Math.min(3, points.length - 1)]);
  const end = median(points.slice(-3).map((p) => p.rss));
  return { mode, note, cycles, seconds, perCycle, warm, end, growth: end - warm, points };
}

/** A soak point's RSS; NaN when there is no point (a soak that ran no batch). */
const rssOf = (/** @type {{ rss: number } | undefined} */ p) => p?.rss ?? Number.NaN;

/**
 * The release build through tauri-driver: the first-frame mark, the memory after start and the
 * soak (unless BENCH_NO_SOAK=1), or `{ error }` when the session could not be had.
 * @returns {Promise<DriverResult>}
 */
export async function measureWithDriver() {
  /** @type {DriverResult} */
  let wd;
  if (!existsSync(RELEASE)) {
    wd = { error: `${relative(repo, RELEASE)} is not built (npm run build)` };
  } else {
    try {
      wd = await withDriver(async (browser, sessionMs, requested) => {
        // Past the WebAssembly core's load, 1.5 s after the first frame (ui/src/app.ts).
        await sleep(2500);
        const frame = await firstFrameMark(browser);
        const phases = await startPhases(browser);
        const mark = frame && { sinceNavigation: frame[0], sinceRequest: frame[1] - requested };
        const pid = findByExe(RELEASE);
        const rss = pid ? treeRss(pid).total : NaN;
        /** @type {SoakResult} */
        let soakResult;
        if (process.env.BENCH_NO_SOAK === "1") soakResult = { error: "skipped (BENCH_NO_SOAK=1)" };
        else {
          log(`soak: up to ${SOAK_CYCLES} cycles or ${SOAK_SECONDS} s, whichever comes first`);
          soakResult = await soak(browser);
        }
        return { sessionMs, mark, phases, rss, soak: soakResult };
      });
    } catch (e) {
      wd = { error: e instanceof Error ? e.message : String(e) };
    }
  }
  return wd;
}
