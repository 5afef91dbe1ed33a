// Builds the core compiled to WebAssembly into wasm/pkg/, which both UIs bundle: the web build
// answers every command with it, and the app re-plots a dragged curve with it in the page
// (ui/src/api.ts, `sampleCurveNow`). Run by `npm run build:ui`, `npm run dev` and
// `npm run build:web` and `npm run typecheck`, on every OS (hence Node, not a shell script).
//
// Installs what it needs when missing: the wasm32-unknown-unknown target and wasm-bindgen-cli
// of exactly the wasm-bindgen crate's version in Cargo.lock. Quick when wasm/pkg is newer than
// every Rust source it comes from.
//
//   node scripts/build-wasm.mjs          build wasm/pkg when a source changed
//   node scripts/build-wasm.mjs --tools  only install the tools (scripts/setup.sh)
import { execFileSync } from "node:child_process";
import { existsSync, readdirSync, readFileSync, renameSync, rmSync, statSync } from "node:fs";
import { homedir } from "node:os";
import { delimiter, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));
process.chdir(root);
process.env.PATH = `${join(homedir(), ".cargo", "bin")}${delimiter}${process.env.PATH ?? ""}`;

const say = (/** @type {string} */ s) => console.log(`build:wasm: ${s}`);
/** Runs `cmd` with its output on the terminal; throws when it fails. */
const run = (/** @type {string} */ cmd, /** @type {string[]} */ args) =>
  execFileSync(cmd, args, { stdio: "inherit", shell: false });
/** What `cmd` prints, or null when it cannot run or fails. */
const output = (/** @type {string} */ cmd, /** @type {string[]} */ args) => {
  try {
    return execFileSync(cmd, args, { encoding: "utf8", stdio: ["ignore", "pipe", "ignore"] });
  } catch {
    return null;
  }
};

const out = "wasm/pkg/curvelab_wasm_bg.wasm";
const sources = ["core", "protocol", "wasm/src", "wasm/Cargo.toml", "Cargo.toml", "Cargo.lock"];

/**
 * The newest modification time under `path` (a file or a folder).
 * @param {string} path
 * @returns {number}
 */
function newest(path) {
  const st = statSync(path);
  if (!st.isDirectory()) return st.mtimeMs;
  let t = 0;
  for (const e of readdirSync(path)) t = Math.max(t, newest(join(path, e)));
  return t;
}

function tools() {
  const lock = readFileSync("Cargo.lock", "utf8");
  const version = /\nname = "wasm-bindgen"\nversion = "([^"]+)"/.exec(lock)?.[1];
  if (!version) throw new Error("wasm-bindgen is missing from Cargo.lock");
  const targets = output("rustup", ["target", "list", "--installed"]);
  if (targets === null) {
    const all = output("rustc", ["--print", "target-list"]) ?? "";
    if (!all.split("\n").includes("wasm32-unknown-unknown")) {
      throw new Error(
        "this Rust cannot build for wasm32-unknown-unknown: install Rust with rustup (https://rustup.rs)",
      );
    }
  } else if (!targets.split("\n").includes("wasm32-unknown-unknown")) {
    say("adding the Rust target wasm32-unknown-unknown");
    run("rustup", ["target", "add", "wasm32-unknown-unknown"]);
  }
  const have = output("wasm-bindgen", ["--version"])?.trim().split(/\s+/)[1];
  if (have !== version) {
    say(`installing wasm-bindgen-cli ${version} (a few minutes, once)`);
    // Without its default features: they are a TLS stack (C code compiled from source) that
    // only the test runner's downloads use; the bindings it writes are the same.
    run("cargo", [
      "install",
      "wasm-bindgen-cli",
      "--version",
      version,
      "--no-default-features",
      "--quiet",
    ]);
  }
}

function build() {
  const fresh =
    existsSync(out) &&
    existsSync("wasm/pkg/curvelab_wasm.js") &&
    existsSync("wasm/pkg/curvelab_wasm.d.ts") &&
    Math.max(...sources.map(newest)) < statSync(out).mtimeMs;
  if (fresh) return;
  tools();
  say("compiling the core to WebAssembly");
  run("cargo", [
    "build",
    "--locked",
    "--quiet",
    "-p",
    "curvelab-wasm",
    "--target",
    "wasm32-unknown-unknown",
    "--profile",
    "wasm",
  ]);
  const target = process.env.CARGO_TARGET_DIR || "target";
  rmSync("wasm/pkg.new", { recursive: true, force: true });
  run("wasm-bindgen", [
    "--target",
    "web",
    // Its declarations are the page's types of the module (ui/tsconfig.json maps
    // "curvelab-wasm" to them): nobody writes them by hand.
    "--remove-name-section",
    "--remove-producers-section",
    "--out-dir",
    "wasm/pkg.new",
    join(target, "wasm32-unknown-unknown", "wasm", "curvelab_wasm.wasm"),
  ]);
  const wasmOpt = "node_modules/binaryen/bin/wasm-opt";
  if (existsSync(wasmOpt)) {
    say("optimizing the WebAssembly for size (wasm-opt -Oz)");
    const file = "wasm/pkg.new/curvelab_wasm_bg.wasm";
    run(process.execPath, [
      wasmOpt,
      "-Oz",
      "--strip-debug",
      "--strip-target-features",
      ...[
        "bulk-memory",
        "nontrapping-float-to-int",
        "sign-ext",
        "mutable-globals",
        "reference-types",
        "multivalue",
      ].map((f) => `--enable-${f}`),
      file,
      "-o",
      file,
    ]);
  }
  rmSync("wasm/pkg", { recursive: true, force: true });
  renameSync("wasm/pkg.new", "wasm/pkg");
}

try {
  if (process.argv.includes("--tools")) tools();
  else build();
} catch (e) {
  console.error(`build:wasm: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
