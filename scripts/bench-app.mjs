// Measures the built app and writes the numbers into docs/performance.md, section "App".
// Run through `npm run bench:app` (scripts/bench-app.sh builds the app and starts Xvfb first).
//
//   sizes     target/release/curvelab-app and the .deb
//   start-up  release build, fresh HOME each run: time from process start until the screen shows
//             the settled main screen, found by polling screenshots of the X display
//   memory    RSS of the app and all its child processes (WebKit's web and network processes)
//   files     what the app wrote under its HOME, and whether it opened any TCP socket
//   WebDriver the release build through tauri-driver (which turns on the web view's automation):
//             performance.mark("first-frame"), from navigation start and from the session request
//             that starts the process
//   soak      the same session: many open_path + sample_curve cycles, RSS before/after
//
// Environment: BENCH_RUNS (start-up runs, default 7), BENCH_SOAK_CYCLES (default 10000),
// BENCH_SOAK_SECONDS (time cap for the soak, default 300), BENCH_NO_SOAK=1, BENCH_NO_WRITE=1.
import { spawn, spawnSync } from "node:child_process";
import {
  existsSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  readlinkSync,
  rmSync,
  statSync,
  writeFileSync,
} from "node:fs";
import { createServer } from "node:net";
import { cpus, homedir, loadavg, tmpdir } from "node:os";
import { join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const repo = resolve(fileURLToPath(new URL("..", import.meta.url)));
const RELEASE = join(repo, "target", "release", "curvelab-app");
const DEB_DIR = join(repo, "target", "release", "bundle", "deb");
const DOC = join(repo, "docs", "performance.md");
const FIXTURE = join(repo, "tests", "fixtures", "figure8-hermite-n.csv");

const RUNS = Number(process.env.BENCH_RUNS ?? 7);
const SOAK_CYCLES = Number(process.env.BENCH_SOAK_CYCLES ?? 10_000);
const SOAK_SECONDS = Number(process.env.BENCH_SOAK_SECONDS ?? 300);
const [SCREEN_W, SCREEN_H] = (process.env.BENCH_SCREEN ?? "1280x800").split("x").map(Number);

const LIMIT_EXE = 10 * 1024 * 1024;
const LIMIT_DEB = 6 * 1024 * 1024;
const LIMIT_RSS = 500 * 1024 * 1024;
const LIMIT_START_MS = 1000;
/** The machine's 1-minute load average when the benchmark started. */
const LOAD_AT_START = loadavg()[0];

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const mb = (bytes) => `${(bytes / 1024 / 1024).toFixed(1)} MB`;
const log = (...a) => console.log("bench:", ...a);

if (!process.env.DISPLAY) {
  console.error("bench: no DISPLAY; run it through `npm run bench:app`, which starts Xvfb");
  process.exit(1);
}

// ---------- processes and memory ----------

/** pid -> { ppid, name } for every process we can read. */
function processTable() {
  const table = new Map();
  for (const entry of readdirSync("/proc")) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = readFileSync(`/proc/${entry}/stat`, "utf8");
      const close = stat.lastIndexOf(")");
      const name = stat.slice(stat.indexOf("(") + 1, close);
      const ppid = Number(stat.slice(close + 2).split(" ")[1]);
      table.set(Number(entry), { ppid, name });
    } catch {
      // the process ended while we looked
    }
  }
  return table;
}

/** The process and all its descendants. */
function tree(root) {
  const table = processTable();
  const out = [root];
  for (let i = 0; i < out.length; i++) {
    for (const [pid, p] of table) if (p.ppid === out[i]) out.push(pid);
  }
  return out.filter((pid) => table.has(pid)).map((pid) => ({ pid, name: table.get(pid).name }));
}

function rssBytes(pid) {
  try {
    const m = /VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, "utf8"));
    return m ? Number(m[1]) * 1024 : 0;
  } catch {
    return 0;
  }
}

/** Proportional set size: shared pages split between the processes that share them. */
function pssBytes(pid) {
  try {
    const m = /Pss:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/smaps_rollup`, "utf8"));
    return m ? Number(m[1]) * 1024 : 0;
  } catch {
    return 0;
  }
}

/** Sum of VmRSS over the process tree, plus the parts; `pss` is the sum of their PSS. */
function treeRss(root) {
  const parts = tree(root).map((p) => ({ ...p, rss: rssBytes(p.pid), pss: pssBytes(p.pid) }));
  return {
    total: parts.reduce((s, p) => s + p.rss, 0),
    pss: parts.reduce((s, p) => s + p.pss, 0),
    parts,
  };
}

/** Finds the running process whose executable is `exe` (the app started by WebKitWebDriver). */
function findByExe(exe) {
  for (const entry of readdirSync("/proc")) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      if (readlinkSync(`/proc/${entry}/exe`) === exe) return Number(entry);
    } catch {
      // not ours to read, or gone
    }
  }
  return undefined;
}

/** TCP sockets (v4 and v6) held open by any process of the tree. */
function tcpSockets(root) {
  const inodes = new Set();
  for (const { pid } of tree(root)) {
    try {
      for (const fd of readdirSync(`/proc/${pid}/fd`)) {
        const m = /^socket:\[(\d+)\]$/.exec(readlinkSync(`/proc/${pid}/fd/${fd}`));
        if (m) inodes.add(m[1]);
      }
    } catch {
      // gone
    }
  }
  const found = [];
  for (const file of ["/proc/net/tcp", "/proc/net/tcp6"]) {
    const lines = readFileSync(file, "utf8").trim().split("\n").slice(1);
    for (const line of lines) {
      const cols = line.trim().split(/\s+/);
      if (inodes.has(cols[9])) found.push(`${cols[1]} -> ${cols[2]}`);
    }
  }
  return found;
}

function stopTree(child) {
  try {
    process.kill(-child.pid, "SIGTERM");
  } catch {
    // already gone
  }
}

// ---------- screenshots ----------

const HAVE_XWD = spawnSync("sh", ["-c", "command -v xwd"]).status === 0;

/**
 * The whole X screen: { pixels, rowBytes }. `xwd` (x11-apps) is several times quicker than
 * ImageMagick's `import`, so it is used when present.
 */
function screenshot() {
  // A busy X server now and then refuses one connection: try again before giving up.
  for (let attempt = 1; ; attempt++) {
    try {
      return screenshotOnce();
    } catch (e) {
      if (attempt >= 5) throw e;
      Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 200);
    }
  }
}

function screenshotOnce() {
  if (HAVE_XWD) {
    const r = spawnSync("xwd", ["-root", "-silent"], { maxBuffer: 64 * 1024 * 1024 });
    if (r.status !== 0) throw new Error(`xwd failed: ${r.stderr.toString().trim()}`);
    const b = r.stdout;
    // XWD header: big-endian 32-bit fields; header_size at 0, bytes_per_line at 48, ncolors at 76.
    const headerSize = b.readUInt32BE(0);
    const rowBytes = b.readUInt32BE(48);
    const colours = b.readUInt32BE(76);
    const start = headerSize + colours * 12;
    return { pixels: b.subarray(start, start + rowBytes * SCREEN_H), rowBytes };
  }
  const r = spawnSync("import", ["-window", "root", "-depth", "8", "rgb:-"], {
    maxBuffer: SCREEN_W * SCREEN_H * 3 + 1024,
  });
  if (r.status !== 0) throw new Error(`import failed: ${r.stderr.toString().trim()}`);
  return { pixels: r.stdout, rowBytes: SCREEN_W * 3 };
}

/** Fraction of pixel rows that differ between two screenshots. */
function rowDifference(a, b) {
  if (!a || !b || a.pixels.length !== b.pixels.length) return 1;
  const row = a.rowBytes;
  let differ = 0;
  for (let y = 0; y < SCREEN_H; y++) {
    const from = y * row;
    if (a.pixels.compare(b.pixels, from, from + row, from, from + row) !== 0) differ++;
  }
  return differ / SCREEN_H;
}

/**
 * Fraction of 16 × 16 blocks whose mean brightness differs by more than 4 %: the same screen
 * drawn twice can differ in the anti-aliasing of a few glyphs (WebKit paints in tiles, in the
 * order its content arrives), which must not count as "not there yet".
 */
function blockDifference(a, b) {
  if (!a || !b || a.pixels.length !== b.pixels.length) return 1;
  const B = 16;
  const bpp = Math.max(3, Math.floor(a.rowBytes / SCREEN_W));
  const bw = Math.ceil(SCREEN_W / B);
  const bh = Math.ceil(SCREEN_H / B);
  const sums = new Float64Array(bw * bh);
  for (let y = 0; y < SCREEN_H; y++) {
    const row = y * a.rowBytes;
    const by = Math.floor(y / B) * bw;
    for (let x = 0; x < SCREEN_W; x++) {
      const o = row + x * bpp;
      const d =
        a.pixels[o] - b.pixels[o] + a.pixels[o + 1] - b.pixels[o + 1] + a.pixels[o + 2] - b.pixels[o + 2];
      sums[by + Math.floor(x / B)] += d;
    }
  }
  let differ = 0;
  for (const v of sums) if (Math.abs(v) / (B * B * 3) > 0.04 * 255) differ++;
  return differ / sums.length;
}

/** True when a screenshot is one flat colour (nothing drawn yet). */
function blank(shot) {
  const p = shot.pixels;
  for (let i = 4; i < p.length; i += 4 * 97) {
    if (p[i] !== p[0] || p[i + 1] !== p[1] || p[i + 2] !== p[2]) return false;
  }
  return true;
}

// ---------- start-up (release build) ----------

function freshEnv(home) {
  const env = { ...process.env, HOME: home };
  for (const k of ["XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"]) {
    delete env[k];
  }
  env.XDG_RUNTIME_DIR = join(home, ".runtime");
  return env;
}

function listFiles(dir, base = dir) {
  const out = [];
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) out.push(...listFiles(p, base));
    else out.push(relative(base, p));
  }
  return out;
}

/**
 * Starts the release app with an empty HOME and polls the screen until it matches `reference`
 * (the settled main screen; when none is given yet, until the screen stops changing).
 */
async function startOnce(reference) {
  const home = mkdtempSync(join(tmpdir(), "curvelab-bench-home-"));
  spawnSync("mkdir", ["-m", "700", join(home, ".runtime")]);
  const shotsBefore = screenshot();
  const t0 = performance.now();
  const child = spawn(RELEASE, [], {
    env: freshEnv(home),
    detached: true,
    stdio: ["ignore", "ignore", "pipe"],
  });
  let stderr = "";
  child.stderr.on("data", (d) => {
    stderr += d;
  });
  let readyMs;
  let last;
  let stableSince;
  let polls = 0;
  let pollMsTotal = 0;
  while (performance.now() - t0 < 30_000) {
    const before = performance.now();
    const shot = screenshot();
    pollMsTotal += performance.now() - before;
    polls++;
    const at = before - t0; // the screen was at least this far along when the shot began
    if (reference) {
      if (blockDifference(shot, reference) <= 0.002) {
        readyMs = at;
        reference = shot;
        break;
      }
    } else if (!blank(shot) && rowDifference(shot, shotsBefore) > 0.05) {
      if (last && rowDifference(shot, last) === 0) {
        if (performance.now() - stableSince > 3000) {
          readyMs = stableSince - t0;
          reference = shot;
          break;
        }
      } else {
        stableSince = performance.now();
      }
    }
    last = shot;
    if (child.exitCode !== null) break;
  }
  await sleep(1500); // let WebKit's processes finish starting before measuring memory
  const rss = treeRss(child.pid);
  const sockets = tcpSockets(child.pid);
  stopTree(child);
  for (let i = 0; i < 50 && child.exitCode === null && child.signalCode === null; i++) {
    await sleep(100);
  }
  const files = listFiles(home);
  rmSync(home, { recursive: true, force: true });
  if (readyMs === undefined) {
    throw new Error(`the main screen did not appear within 30 s; app stderr:\n${stderr}`);
  }
  return { readyMs, reference, rss, sockets, files, pollMs: pollMsTotal / polls };
}

// ---------- WebDriver (the release build) ----------

function freePort() {
  return new Promise((res, rej) => {
    const srv = createServer();
    srv.once("error", rej);
    srv.listen(0, "127.0.0.1", () => {
      const { port } = srv.address();
      srv.close(() => res(port));
    });
  });
}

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
      capabilities: {
        "wdio:enforceWebDriverClassic": true,
        "tauri:options": { application: RELEASE },
      },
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

/** The "first-frame" mark: [ms after navigation start, epoch ms], or null without it. */
async function firstFrameMark(browser) {
  return browser.execute(() => {
    const e = performance.getEntriesByName("first-frame")[0];
    return e ? [e.startTime, performance.timeOrigin + e.startTime] : null;
  });
}

/**
 * Runs `count` cycles inside the page: open_path + sample_curve ("project"), or, in a build
 * without those commands, curve_kinds + app_version ("shell", IPC and web view only).
 */
function soakBatch(browser, mode, path, count) {
  return browser
    .executeAsync(
      (m, p, n, done) => {
        const invoke = window.__TAURI_INTERNALS__.invoke;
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
            const arcs = opened.replay.length ? opened.replay.map((ts) => ({ ts })) : [];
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
}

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
    if (cycles % 2000 === 0) log(`soak: ${cycles} cycles, RSS ${mb(points.at(-1).rss)}`);
  }
  const seconds = (performance.now() - t0) / 1000;
  // Compare after the warm-up (the first 1000 cycles) with the end.
  const warm = points[Math.min(3, points.length - 1)].rss;
  const end = median(points.slice(-3).map((p) => p.rss));
  return { mode, note, cycles, seconds, perCycle, warm, end, growth: end - warm, points };
}

// ---------- docs ----------

function writeSection(body) {
  const heading = "## App";
  let doc = existsSync(DOC) ? readFileSync(DOC, "utf8") : "# Performance\n";
  const start = doc.indexOf(`\n${heading}\n`);
  if (start < 0) {
    doc = `${doc.trimEnd()}\n\n${heading}\n\n${body}`;
  } else {
    // Keep every other section (curve core, PNG export, ...) as it is, and the markers of a
    // section another benchmark writes ("<!-- drag:begin -->").
    const after = start + heading.length + 2;
    const ends = [doc.indexOf("\n## ", after), doc.indexOf("\n<!-- ", after)].filter((i) => i >= 0);
    const next = ends.length ? Math.min(...ends) : -1;
    const rest = next < 0 ? "" : `\n${doc.slice(next + 1)}`;
    doc = `${doc.slice(0, start)}\n${heading}\n\n${body}${rest}`;
  }
  writeFileSync(DOC, `${doc.trimEnd()}\n`);
}

// ---------- main ----------

const failures = [];
const check = (ok, what) => {
  if (!ok) failures.push(what);
  return ok ? "ok" : "**over the limit**";
};

if (!existsSync(RELEASE)) {
  console.error(`bench: ${RELEASE} is missing; run npm run bench:app (it builds it)`);
  process.exit(1);
}
const exeSize = statSync(RELEASE).size;
const debs = existsSync(DEB_DIR) ? readdirSync(DEB_DIR).filter((f) => f.endsWith(".deb")) : [];
const deb = debs
  .map((f) => ({ f, st: statSync(join(DEB_DIR, f)) }))
  .sort((a, b) => b.st.mtimeMs - a.st.mtimeMs)[0];
const debSize = deb ? deb.st.size : NaN;
log(`release binary ${exeSize} bytes, .deb ${deb ? `${deb.f} ${debSize} bytes` : "missing"}`);

log(`start-up: ${RUNS} runs of the release build (plus one to learn the settled main screen)`);
let reference;
const starts = [];
const rssRuns = [];
const pssRuns = [];
let lastRun;
const allFiles = new Set();
const allSockets = [];
for (let i = 0; i <= RUNS; i++) {
  let r;
  for (let attempt = 1; !r; attempt++) {
    try {
      r = await startOnce(reference);
    } catch (e) {
      // The X server may have been restarted under us: wait for it and run again.
      if (attempt >= 3) throw e;
      log(`  run ${i} failed (${String(e).split("\n")[0]}); running it again`);
      await sleep(2000);
    }
  }
  reference = r.reference;
  for (const f of r.files) allFiles.add(f);
  allSockets.push(...r.sockets);
  if (i > 0) {
    starts.push(r.readyMs);
    rssRuns.push(r.rss.total);
    pssRuns.push(r.rss.pss);
    lastRun = r;
  }
  log(
    `  run ${i}${i === 0 ? " (reference)" : ""}: main screen after ${r.readyMs.toFixed(0)} ms, ` +
      `RSS ${mb(r.rss.total)} (PSS ${mb(r.rss.pss)}) in ${r.rss.parts.length} processes, screenshot ${r.pollMs.toFixed(0)} ms`,
  );
}
const startMedian = median(starts);
const rssMedian = median(rssRuns);

let wd = {};
if (!existsSync(RELEASE)) {
  wd = { error: `${relative(repo, RELEASE)} is not built (npm run build)` };
} else {
  try {
    wd = await withDriver(async (browser, sessionMs, requested) => {
      await sleep(1000);
      const frame = await firstFrameMark(browser);
      const mark = frame && { sinceNavigation: frame[0], sinceRequest: frame[1] - requested };
      const pid = findByExe(RELEASE);
      const rss = pid ? treeRss(pid).total : NaN;
      let soakResult;
      if (process.env.BENCH_NO_SOAK === "1") soakResult = { error: "skipped (BENCH_NO_SOAK=1)" };
      else {
        log(`soak: up to ${SOAK_CYCLES} cycles or ${SOAK_SECONDS} s, whichever comes first`);
        soakResult = await soak(browser);
      }
      return { sessionMs, mark, rss, soak: soakResult };
    });
  } catch (e) {
    wd = { error: e instanceof Error ? e.message : String(e) };
  }
}

const date = new Date().toISOString().slice(0, 10);
const gpu = existsSync("/dev/dri") && readdirSync("/dev/dri").some((f) => f.startsWith("renderD"));
const cpu = (readFileSync("/proc/cpuinfo", "utf8").match(/model name\s*:\s*(.*)/) ?? [])[1] ?? "?";
const lines = [];
let soakNote = "";
lines.push(
  `Measured by \`npm run bench:app\` (scripts/bench-app.sh, scripts/bench-app.mjs) on ${date}:`,
  `Linux (Debian 12, WebKitGTK ${webkitVersion()}), ${cpu.trim()}, ${cpus().length} cores, load average`,
  `${LOAD_AT_START.toFixed(1)} at the start, Xvfb ${SCREEN_W}x${SCREEN_H}, no window manager, ${gpu ? "a GPU render node" : "no GPU (so WebKit's software renderer: `src-tauri/src/lib.rs`)"}.`,
  "Limits in the last column.",
  "",
  "| what | measured | limit |",
  "| --- | --- | --- |",
  `| release program \`target/release/curvelab-app\` (stripped) | ${mb(exeSize)} (${exeSize} bytes) | ≤ 10 MB: ${check(exeSize <= LIMIT_EXE, "release binary size")} |`,
  `| \`.deb\` (${deb ? deb.f : "missing"}) | ${deb ? `${mb(debSize)} (${debSize} bytes)` : "not built"} | ≤ 6 MB: ${check(debSize <= LIMIT_DEB, ".deb size")} |`,
  `| start-up to the drawn main screen, release build, median of ${RUNS} | ${startMedian.toFixed(0)} ms (runs: ${starts.map((s) => s.toFixed(0)).join(", ")}) | ≤ 1000 ms: ${check(startMedian <= LIMIT_START_MS, "start-up")} |`,
  `| memory after start: RSS of the app and its WebKit processes, median of ${RUNS} | ${mb(rssMedian)} (max ${mb(Math.max(...rssRuns))}; PSS, which counts shared library pages once: ${mb(median(pssRuns))}) | ≤ 500 MB: ${check(Math.max(...rssRuns) <= LIMIT_RSS, "RSS after start")} |`,
);
if (wd.error) {
  lines.push(
    `| WebDriver measurements (release build) | not measured: ${wd.error.split("\n")[0]} | |`,
  );
} else {
  lines.push(
    `| \`performance.mark("first-frame")\`, release build through WebDriver (one run) | ${wd.mark === null ? "not measured: the UI sets no such mark" : `${wd.mark.sinceRequest.toFixed(0)} ms after the session was asked for, which starts the process (${wd.mark.sinceNavigation.toFixed(0)} ms after navigation start)`} | ≤ 1000 ms: ${wd.mark === null ? "not measured" : check(wd.mark.sinceRequest <= LIMIT_START_MS, "first-frame mark")} |`,
    `| memory after start, release build through WebDriver | ${mb(wd.rss)} | |`,
  );
  const s = wd.soak;
  if (s.error) {
    lines.push(
      `| soak: open_path + sample_curve cycles, release build | not measured: ${s.error} | |`,
    );
  } else {
    const grew = s.growth > Math.max(20 * 1024 * 1024, 0.1 * s.warm);
    if (grew) failures.push("RSS grew during the soak");
    const what =
      s.mode === "project"
        ? `open_path + sample_curve cycles (${s.perCycle} samples each)`
        : "curve_kinds + app_version cycles (this build has no open_path/sample_curve)";
    lines.push(
      `| soak: ${s.cycles} ${what} in ${s.seconds.toFixed(0)} s${s.cycles < SOAK_CYCLES ? ` (stopped at the ${SOAK_SECONDS} s cap)` : ""}, release build through WebDriver | RSS ${mb(s.warm)} after 1000 cycles, ${mb(s.end)} at the end (${s.growth >= 0 ? "+" : ""}${mb(s.growth)}) | no growth beyond 20 MB or 10 %: ${grew ? "**grew**" : "ok"} |`,
    );
    if (s.note) soakNote = `Soak: ${s.note}.`;
  }
}
lines.push(
  "",
  "How start-up is measured: each run starts the release program with an empty `HOME`, then takes",
  `screenshots of the X screen (\`${HAVE_XWD ? "xwd -root" : "import -window root"}\`, ${lastRun.pollMs.toFixed(0)} ms each, which bounds the`,
  "resolution) from the moment the process is spawned until the screen matches the settled main",
  "screen learnt in a first, uncounted run (at most 0.2 % of its 16 × 16 blocks may differ in mean brightness by over 4 %, which allows for the anti-aliasing of a few glyphs). The file cache is",
  "warm; WebKit's caches are not (new `HOME`). Memory is the sum of `VmRSS` over the app's process",
  "and all its descendants (`/proc/*/status`) 1.5 s after the main screen appeared.",
  "",
  `Processes after start: ${lastRun.rss.parts.map((p) => `${p.name} ${mb(p.rss)}`).join(", ")}.`,
  "",
  `Files the app wrote under its empty \`HOME\` (all runs; \`.runtime\` is \`XDG_RUNTIME_DIR\`): ${
    allFiles.size
      ? [...allFiles]
          .sort()
          .map((f) => `\`${f}\``)
          .join(", ")
      : "none"
  }.`,
  `TCP sockets open in any of its processes: ${allSockets.length ? allSockets.join(", ") : "none"}.`,
);
if (soakNote) lines.push("", soakNote);
const body = `${lines.join("\n")}\n`;
console.log(`\n${body}`);
if (process.env.BENCH_NO_WRITE !== "1") {
  writeSection(body);
  log(`wrote the App section of ${relative(repo, DOC)}`);
}
if (failures.length) {
  console.error(`bench: over a limit: ${failures.join("; ")}`);
  process.exit(1);
}

function webkitVersion() {
  const r = spawnSync("dpkg-query", ["-W", "-f=${Version}", "libwebkit2gtk-4.1-0"]);
  return r.status === 0 ? r.stdout.toString().split("-")[0] : "?";
}
