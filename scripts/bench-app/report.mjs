// The "App" section of docs/performance.md: the table of what was measured against its limits.
import { spawnSync } from "node:child_process";
import { existsSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { cpus } from "node:os";
import {
  DOC,
  LIMIT_DEB,
  LIMIT_EXE,
  LIMIT_RSS,
  LIMIT_START_MS,
  LIMIT_START_RATIO,
  LOAD_AT_START,
  mb,
  median,
  RUNS,
  SCREEN_H,
  SCREEN_W,
  SOAK_CYCLES,
  SOAK_SECONDS,
} from "./config.mjs";
import { HAVE_XWD } from "./screen.mjs";

/**
 * What scripts/bench-app.mjs measured: the program's and the .deb's size (`deb` undefined and
 * `debSize` NaN when there is none), each counted start-up, the last of them, what every run
 * wrote and opened, and the WebDriver part.
 * @typedef {{ exeSize: number, deb: { f: string } | undefined, debSize: number,
 *   starts: number[], bareStarts: number[], rssRuns: number[], pssRuns: number[],
 *   lastRun: import("./startup.mjs").StartRun, allFiles: Set<string>, allSockets: string[],
 *   wd: import("./webdriver.mjs").DriverResult }} Measurements
 */

/**
 * The section's text and the limits that were exceeded.
 * @param {Measurements} measured
 * @returns {{ body: string, failures: string[] }}
 */
export function appSection({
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
}) {
  /** @type {string[]} */
  const failures = [];
  /** "ok", or a marked "over the limit" that also counts as a failure. */
  const check = (/** @type {boolean} */ ok, /** @type {string} */ what) => {
    if (!ok) failures.push(what);
    return ok ? "ok" : "**over the limit**";
  };
  const startMedian = median(starts);
  const bareMedian = median(bareStarts);
  const ratio = startMedian / bareMedian;
  const rssMedian = median(rssRuns);
  const date = new Date().toISOString().slice(0, 10);
  const gpu =
    existsSync("/dev/dri") && readdirSync("/dev/dri").some((f) => f.startsWith("renderD"));
  const cpu =
    (readFileSync("/proc/cpuinfo", "utf8").match(/model name\s*:\s*(.*)/) ?? [])[1] ?? "?";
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
    `| start-up of a bare Tauri window with a static page (\`tools/bare-window\`: the same Tauri, release profile, window size and renderer), median of ${bareStarts.length}, its runs alternating with the app's | ${bareMedian.toFixed(0)} ms (runs: ${bareStarts.map((s) => s.toFixed(0)).join(", ")}) | |`,
    `| the app's start-up over the bare window's, the same run | ${ratio.toFixed(2)} | ≤ ${LIMIT_START_RATIO}: ${check(ratio <= LIMIT_START_RATIO, "start-up ratio to the bare window")} |`,
    `| memory after start: RSS of the app and its WebKit processes, median of ${RUNS} | ${mb(rssMedian)} (max ${mb(Math.max(...rssRuns))}; PSS, which counts shared library pages once: ${mb(median(pssRuns))}) | ≤ 500 MB: ${check(Math.max(...rssRuns) <= LIMIT_RSS, "RSS after start")} |`,
  );
  if ("error" in wd) {
    lines.push(
      `| WebDriver measurements (release build) | not measured: ${wd.error.split("\n")[0]} | |`,
    );
  } else {
    lines.push(
      `| \`performance.mark("first-frame")\`, release build through WebDriver (one run) | ${wd.mark === null ? "not measured: the UI sets no such mark" : `${wd.mark.sinceRequest.toFixed(0)} ms after the session was asked for, which starts the process (${wd.mark.sinceNavigation.toFixed(0)} ms after navigation start)`} | ≤ 1000 ms: ${wd.mark === null ? "not measured" : check(wd.mark.sinceRequest <= LIMIT_START_MS, "first-frame mark")} |`,
      `| memory after start, release build through WebDriver | ${mb(wd.rss)} | |`,
    );
    const s = wd.soak;
    if ("error" in s) {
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
  if (!("error" in wd) && wd.phases && wd.mark) lines.push("", ...phaseTable(wd.phases, wd.mark));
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
  return { body: `${lines.join("\n")}\n`, failures };
}

/**
 * What each part of the start took, from the WebDriver run's timings.
 * @param {import("./webdriver.mjs").Phases} p
 * @param {{ sinceNavigation: number, sinceRequest: number }} mark
 * @returns {string[]}
 */
function phaseTable(p, mark) {
  const ms = (/** @type {number | null} */ v) => (v === null ? "–" : `${v.toFixed(0)} ms`);
  const span = (/** @type {number | null} */ a, /** @type {number | null} */ b) =>
    a === null || b === null ? null : b - a;
  const received =
    p.scripts === null && p.styles === null ? null : Math.max(p.scripts ?? 0, p.styles ?? 0);
  const noEntry = "no resource timing entry";
  const built =
    p.mounted === null || p.firstFrame === null ? null : Math.max(p.mounted, p.firstFrame);
  return [
    "What the start is made of (the release build through WebDriver, one run; times from the page's",
    "navigation start unless said; the first row also holds tauri-driver's and WebKitWebDriver's own",
    "start, so it is an upper bound):",
    "",
    "| part | ends at | takes |",
    "| --- | --- | --- |",
    `| process and WebKit start, up to the page's navigation | 0 ms | ${ms(mark.sinceRequest - mark.sinceNavigation)} |`,
    `| the page's document (\`index.html\`) received | ${ms(p.document)} | ${ms(p.document)} |`,
    `| its scripts and styles received | ${received === null ? noEntry : ms(received)} | ${ms(span(p.document, received))} |`,
    `| the script parsed and run up to the UI's start | ${ms(p.start)} | ${ms(span(p.document, p.start))} |`,
    `| the core's first reply (\`curve_kinds\`, over IPC) | ${ms(p.kinds)} | ${ms(span(p.start, p.kinds))} |`,
    `| the UI built (panels, lists, first layout) with the canvas's first frame in it (at ${ms(p.firstFrame)}) | ${ms(built)} | ${ms(span(p.kinds, built))} |`,
    `| the formula panel, the tour's offer and the examples, loaded after the first frame | ${ms(p.guidance)} | ${ms(span(built, p.guidance))} |`,
    `| fonts ready (\`document.fonts.ready\`, beside the above; last font file: ${p.fontFiles === null ? noEntry : ms(p.fontFiles)}) | ${ms(p.fonts)} | |`,
    `| the WebAssembly core for drags, loaded after start-up (1.5 s after the first frame) | ${ms(p.liveCore)} | ${ms(span(p.firstFrame, p.liveCore))} after the first frame |`,
  ];
}

/**
 * Writes `body` as the "App" section of docs/performance.md, keeping every other section.
 * @param {string} body
 */
export function writeSection(body) {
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

function webkitVersion() {
  // biome-ignore lint/suspicious/noTemplateCurlyInString: dpkg-query's field syntax, not a template
  const r = spawnSync("dpkg-query", ["-W", "-f=${Version}", "libwebkit2gtk-4.1-0"]);
  return r.status === 0 ? r.stdout.toString().split("-")[0] : "?";
}
