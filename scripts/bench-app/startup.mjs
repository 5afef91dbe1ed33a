// Start-up of a release program (the app, or the bare window it is compared with): an empty HOME,
// then screenshots until its settled screen is there.
import { spawn, spawnSync } from "node:child_process";
import { mkdtempSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, relative } from "node:path";
import { sleep } from "./config.mjs";
import { stopTree, tcpSockets, treeRss } from "./processes.mjs";
import { blank, blockDifference, rowDifference, screenshot } from "./screen.mjs";

/** @typedef {import("./screen.mjs").Shot} Shot */
/** @typedef {import("./processes.mjs").TreeMemory} TreeMemory */
/**
 * One start of the app: when the main screen was there, the screen it matched, its memory and
 * sockets then, the files it wrote under its HOME, and how long a screenshot took.
 * @typedef {{ readyMs: number, reference: Shot, rss: TreeMemory, sockets: string[],
 *   files: string[], pollMs: number }} StartRun
 */

/**
 * This process's environment with `home` as HOME and the XDG folders under it.
 * @param {string} home
 * @returns {NodeJS.ProcessEnv}
 */
function freshEnv(home) {
  /** @type {NodeJS.ProcessEnv} */
  const env = { ...process.env, HOME: home };
  for (const k of ["XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"]) {
    delete env[k];
  }
  env.XDG_RUNTIME_DIR = join(home, ".runtime");
  return env;
}

/**
 * Every file under `dir`, relative to `base`.
 * @param {string} dir
 * @returns {string[]}
 */
function listFiles(dir, base = dir) {
  /** @type {string[]} */
  const out = [];
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) out.push(...listFiles(p, base));
    else out.push(relative(base, p));
  }
  return out;
}

/**
 * Starts `program` with an empty HOME and polls the screen until it matches `reference` (its
 * settled screen; when none is given yet, until the screen stops changing).
 * @param {string} program
 * @param {Shot | undefined} reference
 * @returns {Promise<StartRun>}
 */
export async function startOnce(program, reference) {
  const home = mkdtempSync(join(tmpdir(), "curvelab-bench-home-"));
  spawnSync("mkdir", ["-m", "700", join(home, ".runtime")]);
  const shotsBefore = screenshot();
  const t0 = performance.now();
  const child = spawn(program, [], {
    env: freshEnv(home),
    detached: true,
    stdio: ["ignore", "ignore", "pipe"],
  });
  let stderr = "";
  child.stderr.on("data", (d) => {
    stderr += d;
  });
  /** @type {number | undefined} */
  let readyMs;
  /** @type {Shot | undefined} */
  let last;
  let stableSince = Number.NaN; // when the screen last changed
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
  const pid = child.pid ?? -1; // -1 (no process) when it could not be started
  const rss = treeRss(pid);
  const sockets = tcpSockets(pid);
  stopTree(child);
  for (let i = 0; i < 50 && child.exitCode === null && child.signalCode === null; i++) {
    await sleep(100);
  }
  const files = listFiles(home);
  rmSync(home, { recursive: true, force: true });
  if (readyMs === undefined || reference === undefined) {
    throw new Error(`${program}: its screen did not settle within 30 s; its stderr:\n${stderr}`);
  }
  return { readyMs, reference, rss, sockets, files, pollMs: pollMsTotal / polls };
}
