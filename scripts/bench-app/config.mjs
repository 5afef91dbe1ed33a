// The benchmark's settings (from the environment), paths, limits and small helpers.
import { loadavg } from "node:os";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

export const repo = resolve(fileURLToPath(new URL("../..", import.meta.url)));
export const RELEASE = join(repo, "target", "release", "curvelab-app");
/** A bare Tauri window with a static page (tools/bare-window), the start-up's yardstick. */
export const BARE = join(repo, "target", "release", "curvelab-bare-window");
export const DEB_DIR = join(repo, "target", "release", "bundle", "deb");
export const DOC = join(repo, "docs", "performance.md");
export const FIXTURE = join(repo, "tests", "fixtures", "figure8-hermite-n.csv");

export const RUNS = Number(process.env.BENCH_RUNS ?? 7);
export const SOAK_CYCLES = Number(process.env.BENCH_SOAK_CYCLES ?? 10_000);
export const SOAK_SECONDS = Number(process.env.BENCH_SOAK_SECONDS ?? 300);
/** The X screen's size (scripts/bench-app.sh starts Xvfb at 1280x800). */
export const [SCREEN_W = 1280, SCREEN_H = 800] = (process.env.BENCH_SCREEN ?? "1280x800")
  .split("x")
  .map(Number);

export const LIMIT_EXE = 10 * 1024 * 1024;
export const LIMIT_DEB = 6 * 1024 * 1024;
export const LIMIT_RSS = 500 * 1024 * 1024;
export const LIMIT_START_MS = 1000;
/** CurveLab's start-up over the bare window's, measured in the same run. */
export const LIMIT_START_RATIO = 1.15;
/** The machine's 1-minute load average when the benchmark started. */
export const LOAD_AT_START = loadavg()[0] ?? 0;

/** @param {number} ms */
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
/** The median of `xs`; NaN when there are none. */
export const median = (/** @type {readonly number[]} */ xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  const at = (/** @type {number} */ i) => s[i] ?? Number.NaN;
  return s.length % 2 ? at(m) : (at(m - 1) + at(m)) / 2;
};
/** @param {number} bytes */
export const mb = (bytes) => `${(bytes / 1024 / 1024).toFixed(1)} MB`;
/** @param {...unknown} a */
export const log = (...a) => console.log("bench:", ...a);
