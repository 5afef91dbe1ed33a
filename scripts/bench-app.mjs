// Measures the built app and writes the numbers into docs/performance.md, section "App".
// Run through `npm run bench:app` (scripts/bench-app.sh builds the app and starts Xvfb first).
//
//   sizes     target/release/curvelab-app and the .deb
//   start-up  release build, fresh HOME each run: time from process start until the screen shows
//             the settled main screen, found by polling screenshots of the X display; the same
//             for a bare Tauri window with a static page (tools/bare-window), the runs of the two
//             alternating, and the app's median as a ratio to the bare window's
//   memory    RSS of the app and all its child processes (WebKit's web and network processes)
//   files     what the app wrote under its HOME, and whether it opened any TCP socket
//   WebDriver the release build through tauri-driver (which turns on the web view's automation):
//             performance.mark("first-frame"), from navigation start and from the session request
//             that starts the process, and what each phase of the start took (the page's
//             navigation and resource timings and the UI's marks)
//   soak      the same session: many open_path + sample_curve cycles, RSS before/after
//
// Environment: BENCH_RUNS (start-up runs, default 7), BENCH_SOAK_CYCLES (default 10000),
// BENCH_SOAK_SECONDS (time cap for the soak, default 300), BENCH_NO_SOAK=1, BENCH_NO_WRITE=1.
// `node scripts/bench-app.mjs --help` prints this.
//
// The parts live in scripts/bench-app/: config.mjs (settings, limits), processes.mjs (process
// tree, memory, sockets), screen.mjs (screenshots), startup.mjs, webdriver.mjs (first-frame mark,
// soak) and report.mjs (the section of docs/performance.md).
import { existsSync, readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { BARE, DEB_DIR, DOC, log, mb, RELEASE, RUNS, repo, sleep } from "./bench-app/config.mjs";
import { appSection, writeSection } from "./bench-app/report.mjs";
import { startOnce } from "./bench-app/startup.mjs";
import { measureWithDriver } from "./bench-app/webdriver.mjs";

if (process.argv.includes("--help") || process.argv.includes("-h")) {
  // The comment this file opens with is its usage.
  const own = readFileSync(fileURLToPath(import.meta.url), "utf8").split("\n");
  const end = own.findIndex((line) => !line.startsWith("//"));
  console.log(
    own
      .slice(0, end)
      .map((line) => line.replace(/^\/\/ ?/, ""))
      .join("\n"),
  );
  process.exit(0);
}

if (!process.env.DISPLAY) {
  console.error("bench: no DISPLAY; run it through `npm run bench:app`, which starts Xvfb");
  process.exit(1);
}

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

if (!existsSync(BARE)) {
  console.error(`bench: ${BARE} is missing; run npm run bench:app (it builds it)`);
  process.exit(1);
}
log(
  `start-up: ${RUNS} runs each of the release build and the bare window, alternating (plus one each to learn their settled screens)`,
);
/** @type {Record<"app" | "bare", import("./bench-app/screen.mjs").Shot | undefined>} */
const reference = { app: undefined, bare: undefined };
/** @type {number[]} */
const starts = [];
/** @type {number[]} */
const bareStarts = [];
/** @type {number[]} */
const rssRuns = [];
/** @type {number[]} */
const pssRuns = [];
/** @type {import("./bench-app/startup.mjs").StartRun | undefined} */
let lastRun;
/** @type {Set<string>} */
const allFiles = new Set();
/** @type {string[]} */
const allSockets = [];
/**
 * One start of `which`, run again when the X server was restarted under us.
 * @param {"app" | "bare"} which
 */
async function start(which) {
  for (let attempt = 1; ; attempt++) {
    try {
      const r = await startOnce(which === "app" ? RELEASE : BARE, reference[which]);
      reference[which] = r.reference;
      return r;
    } catch (e) {
      if (attempt >= 3) throw e;
      log(`  a run of ${which} failed (${String(e).split("\n")[0]}); running it again`);
      await sleep(2000);
    }
  }
}
for (let i = 0; i <= RUNS; i++) {
  // Each pair in the other order from the last, so that a drift of the machine's speed weighs
  // on both alike.
  const order = /** @type {("app" | "bare")[]} */ (i % 2 ? ["bare", "app"] : ["app", "bare"]);
  for (const which of order) {
    const r = await start(which);
    if (which === "bare") {
      if (i > 0) bareStarts.push(r.readyMs);
      log(
        `  run ${i}${i === 0 ? " (reference)" : ""}: bare window settled after ${r.readyMs.toFixed(0)} ms`,
      );
      continue;
    }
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
}

if (!lastRun) {
  console.error(`bench: BENCH_RUNS=${RUNS}: at least one counted start-up is needed`);
  process.exit(1);
}

const wd = await measureWithDriver();
const { body, failures } = appSection({
  exeSize,
  deb,
  debSize,
  starts,
  bareStarts,
  rssRuns,
  pssRuns,
  lastRun,
  allFiles,
  allSockets,
  wd,
});
console.log(`\n${body}`);
if (process.env.BENCH_NO_WRITE !== "1") {
  writeSection(body);
  log(`wrote the App section of ${relative(repo, DOC)}`);
}
if (failures.length) {
  console.error(`bench: over a limit: ${failures.join("; ")}`);
  process.exit(1);
}
