// The WebAssembly core gives the native core's samples bit for bit: every example and fixture
// (and a high-degree Bézier) sampled by wasm/pkg under Node and by the native `curvelab sample`.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { beforeAll, describe, expect, it } from "vitest";

const REPO = join(import.meta.dirname, "..", "..");
const CLI = join(
  process.env.CARGO_TARGET_DIR ?? join(REPO, "target"),
  "debug",
  process.platform === "win32" ? "curvelab.exe" : "curvelab",
);

interface Core {
  initSync(o: { module: BufferSource }): unknown;
  open_bytes(name: string, bytes: Uint8Array): string;
  sample_curve(request: string): Float64Array;
}
let core: Core;

beforeAll(async () => {
  core = (await import(join(REPO, "wasm", "pkg", "curvelab_wasm.js"))) as Core;
  core.initSync({ module: readFileSync(join(REPO, "wasm", "pkg", "curvelab_wasm_bg.wasm")) });
});

/** The CSV files to compare: the examples and the good fixtures. */
function files(): string[] {
  const inDir = (dir: string) =>
    readdirSync(join(REPO, dir))
      .filter((f) => f.endsWith(".csv"))
      .map((f) => join(dir, f));
  return [...inDir("examples"), ...inDir("tests/fixtures")];
}

/** A Bézier of degree 120 (the naive sum would lose digits here; both must agree anyway). */
function highDegree(): string {
  const dir = mkdtempSync(join(tmpdir(), "curvelab-wasm-"));
  const path = join(dir, "bezier-120.csv");
  const rows = Array.from(
    { length: 121 },
    (_, i) => `${(i * 1000) / 120},${350 + 300 * Math.sin(i / 3)}`,
  );
  writeFileSync(path, `# curvelab 1\n# curve: bezier-n\n${rows.join("\n")}\n`);
  return path;
}

/** The samples as the bits of their f64s, for a comparison that tells -0 from 0. */
function bits(values: ArrayLike<number>): bigint[] {
  const f = Float64Array.from(values);
  return [...new BigUint64Array(f.buffer)];
}

describe("the WebAssembly core against the native one", () => {
  const cases = [...files(), highDegree()];
  it.each(cases)("samples %s bit for bit", (file) => {
    const bytes = readFileSync(file.startsWith("/") ? file : join(REPO, file));
    const opened = JSON.parse(core.open_bytes(file, bytes)) as {
      curve: string | null;
      points: [number, number][];
      replay: number[][];
      settings?: Record<string, number>;
    };
    const curve = opened.curve ?? "bezier-n";
    const arcs = opened.replay.length ? opened.replay.map((ts) => ({ ts })) : [{ step: 0.01 }];
    // The file's settings (a Catmull-Rom file's α and τ), as the page sends them.
    const settings = opened.settings ? { settings: opened.settings } : {};
    const wasm = core.sample_curve(
      JSON.stringify({ curve, points: opened.points, arcs, ...settings }),
    );

    const native = execFileSync(CLI, ["sample", file, "--curve", curve], {
      cwd: REPO,
      encoding: "utf8",
    })
      .trim()
      .split("\n")
      .filter((l) => /^[-\d]/.test(l))
      .flatMap((l) => l.split(",").map(Number));
    expect(wasm.length, `${file}: sample values`).toBe(native.length);
    expect(wasm.length).toBeGreaterThan(0);
    expect(bits(wasm)).toEqual(bits(native));
  });
});
