// The web build's cost of the speed and curvature plot (`profile_curve`), the canvas's marks
// (`mark_curve`) and the list's s column (`sample_lengths`) on 200-point curves: the core compiled
// to WebAssembly (wasm/pkg, as the web build ships it), called with the JSON text the page sends
// and parsing the reply, as ui/src/web/backend.ts does. There these run on the page's one thread,
// so each call is part of a frame. Beside them, the re-plot of a drag in the page
// (`sample_curve` with the moved entry, as `sampleCurveNow` in ui/src/api.ts asks for it) at equal
// Δt and at Equal Δs. Node's V8 is Chromium's engine. The same curves as
// `cargo bench -p curvelab-protocol --bench measures` (docs/performance.md, "Seeing why").
//   node scripts/build-wasm.mjs && node scripts/bench-measures-wasm.mjs
import { readFileSync } from "node:fs";
import { performance } from "node:perf_hooks";
import {
  initSync,
  mark_curve,
  profile_curve,
  sample_curve,
  sample_lengths,
} from "../wasm/pkg/curvelab_wasm.js";

initSync({ module: readFileSync(new URL("../wasm/pkg/curvelab_wasm_bg.wasm", import.meta.url)) });

/**
 * The drag benchmark's curve (tests/bench/drag.bench.ts `zigzag`): `n` points on a wide zigzag.
 * @param {number} n
 * @returns {[number, number][]}
 */
function zigzag(n) {
  return Array.from({ length: n }, (_, i) => [
    50 + (900 * i) / (n - 1),
    i % 2 === 0 ? 150 + (i % 7) * 10 : 550 - (i % 5) * 10,
  ]);
}

const pts = zigzag(200);
/** Hermite-n: each point with the vector (P(i+1) − P(i−1))/2, one-sided at the ends. */
const hermite = pts.flatMap((p, i) => {
  const a = /** @type {[number, number]} */ (pts[Math.max(0, i - 1)]);
  const b = /** @type {[number, number]} */ (pts[Math.min(pts.length - 1, i + 1)]);
  const k = i === 0 || i === pts.length - 1 ? 1 : 0.5;
  return [p, [p[0] + (b[0] - a[0]) * k, p[1] + (b[1] - a[1]) * k]];
});

/** @type {[string, string, number[][]][]} */
const curves = [
  ["Hermite-n, 200 points and vectors (199 arcs)", "hermite-n", hermite],
  ["Coons-n, 200 points (197 arcs)", "coons-n", pts],
  ["Catmull-Rom, 200 points, default α and τ (199 arcs)", "catmull-rom-n", pts],
  ["natural spline, 200 points (199 arcs)", "natural-n", pts],
  ["Bézier-n, degree 20 (21 points, 1 arc)", "bezier-n", zigzag(21)],
  ["Bézier-n, degree 199 (200 points, 1 arc)", "bezier-n", pts],
];

/**
 * Fastest and median ms of one call of `f`, over at least 0.1 s and 11 calls.
 * @param {() => unknown} f
 * @returns {[number, number]}
 */
function msPerCall(f) {
  const start = performance.now();
  let calls = 0;
  while (performance.now() - start < 100 || calls < 3) {
    f();
    calls += 1;
  }
  const times = Array.from({ length: Math.min(500, Math.max(11, calls * 3)) }, () => {
    const t0 = performance.now();
    f();
    return performance.now() - t0;
  }).sort((p, q) => p - q);
  return [/** @type {number} */ (times[0]), /** @type {number} */ (times[times.length >> 1])];
}

console.log("| curve | command (WebAssembly, JSON in and out) | fastest ms | median ms |");
console.log("|---|---|---:|---:|");
for (const [name, curve, points] of curves) {
  const text = JSON.stringify({ curve, points });
  /** @type {[string, (request: string) => string][]} */
  const ops = [
    ["`profile_curve`", profile_curve],
    ["`mark_curve`", mark_curve],
    ["`sample_lengths` (Δt 0.01)", sample_lengths],
  ];
  for (const [what, op] of ops) {
    const [best, median] = msPerCall(() => JSON.parse(op(text)));
    console.log(`| ${name} | ${what} | ${best.toFixed(3)} | ${median.toFixed(3)} |`);
  }
  const moved = points.length >> 1;
  for (const [what, arcs] of [
    [`\`sample_curve\`, a drag (entry ${moved} moved), Δt 0.01`, [{ step: 0.01 }]],
    [`\`sample_curve\`, a drag (entry ${moved} moved), Equal Δs`, [{ even: 0.01 }]],
  ]) {
    const request = JSON.stringify({ curve, points, arcs, moved });
    const [best, median] = msPerCall(() => sample_curve(request));
    console.log(`| ${name} | ${what} | ${best.toFixed(3)} | ${median.toFixed(3)} |`);
  }
}
