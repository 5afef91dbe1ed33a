// Development only (ui/dev-mock.html, never in the production build): runs the UI in a browser
// with the IPC mocked. The curve math here is a plain stand-in for viewing, not the core's.
import { emit } from "@tauri-apps/api/event";
import { mockIPC } from "@tauri-apps/api/mocks";
import type { ArcSampling, CurveId, Evaluation, KindInfo, OpenedProject, Xy } from "../api";

const KINDS: KindInfo[] = [
  ["hermite-1", "Hermite, first degree", "hermite", 2, 2],
  ["hermite-2", "Hermite, second degree", "hermite", 3, 3],
  ["hermite-3", "Hermite, third degree", "hermite", 4, 4],
  ["hermite-n", "Hermite, n-th degree", "hermite", null, 2],
  ["bezier-1", "Bézier, first degree", "bezier", 2, 2],
  ["bezier-2", "Bézier, second degree", "bezier", 3, 3],
  ["bezier-3", "Bézier, third degree", "bezier", 4, 4],
  ["bezier-n", "Bézier, n-th degree", "bezier", null, 2],
  ["coons-4", "Coons cubic, 4 points", "coons", 4, 4],
  ["coons-n", "Coons cubic, n points", "coons", null, 4],
].map(([id, label, family, fixedPoints, minPoints]) => ({
  id: id as CurveId,
  label: label as string,
  family: family as KindInfo["family"],
  hasVectors: family === "hermite",
  fixedPoints: fixedPoints as number | null,
  minPoints: minPoints as number,
}));

function kind(id: CurveId): KindInfo {
  return KINDS.find((k) => k.id === id) as KindInfo;
}

function stepTs(from: number, step: number): number[] {
  const out: number[] = [];
  for (let k = 0; from + k * step < 1 - 1e-9; k++) out.push(from + k * step);
  out.push(1);
  return out;
}

const lerp = (a: Xy, b: Xy, t: number): Xy => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];

function arcsOf(k: KindInfo, points: Xy[]): number {
  if (k.family === "hermite") return points.length / 2 - 1;
  if (k.family === "bezier") return 1;
  return points.length - 3;
}

function evaluate(curve: CurveId, points: Xy[], arc: number, t: number): Evaluation {
  const k = kind(curve);
  if (k.family === "bezier") {
    const levels: Xy[][] = [points];
    let cur = points;
    while (cur.length > 1) {
      const next: Xy[] = [];
      for (let i = 0; i + 1 < cur.length; i++) next.push(lerp(cur[i] as Xy, cur[i + 1] as Xy, t));
      levels.push(next);
      cur = next;
    }
    const n = points.length - 1;
    const pre = levels[levels.length - 2] ?? [points[0] as Xy, points[0] as Xy];
    const d: Xy =
      pre.length === 2
        ? [n * ((pre[1] as Xy)[0] - (pre[0] as Xy)[0]), n * ((pre[1] as Xy)[1] - (pre[0] as Xy)[1])]
        : [0, 0];
    const weights = points.map((_, i) => binom(n, i) * (1 - t) ** (n - i) * t ** i);
    return {
      point: cur[0] as Xy,
      derivative: d,
      weights,
      basis: weights,
      weighted: points.map((_, i) => i),
      construction: { type: "bezier", levels },
      rPoints: [],
    };
  }
  if (k.family === "hermite") {
    const p0 = points[2 * arc] as Xy;
    const t0 = points[2 * arc + 1] as Xy;
    const p1 = points[2 * arc + 2] as Xy;
    const t1 = points[2 * arc + 3] as Xy;
    const v0: Xy = [t0[0] - p0[0], t0[1] - p0[1]];
    const v1: Xy = [t1[0] - p1[0], t1[1] - p1[1]];
    const w = [
      2 * t ** 3 - 3 * t * t + 1,
      -2 * t ** 3 + 3 * t * t,
      t ** 3 - 2 * t * t + t,
      t ** 3 - t * t,
    ];
    const dw = [6 * t * t - 6 * t, -6 * t * t + 6 * t, 3 * t * t - 4 * t + 1, 3 * t * t - 2 * t];
    const comb = (c: number[]): Xy => [
      (c[0] ?? 0) * p0[0] + (c[1] ?? 0) * p1[0] + (c[2] ?? 0) * v0[0] + (c[3] ?? 0) * v1[0],
      (c[0] ?? 0) * p0[1] + (c[1] ?? 0) * p1[1] + (c[2] ?? 0) * v0[1] + (c[3] ?? 0) * v1[1],
    ];
    return {
      point: comb(w),
      derivative: comb(dw),
      weights: w,
      basis: w,
      weighted: [2 * arc, 2 * arc + 2, 2 * arc + 1, 2 * arc + 3],
      construction: { type: "hermite", p0, p1, v0, v1 },
      rPoints: [],
    };
  }
  const c = points.slice(arc, arc + 4);
  const w = [
    (1 - t) ** 3,
    3 * t ** 3 - 6 * t * t + 4,
    -3 * t ** 3 + 3 * t * t + 3 * t + 1,
    t ** 3,
  ].map((x) => x / 6);
  const dw = [-3 * (1 - t) ** 2, 9 * t * t - 12 * t, -9 * t * t + 6 * t + 3, 3 * t * t].map(
    (x) => x / 6,
  );
  const comb = (ws: number[]): Xy => [
    ws.reduce((s, x, i) => s + x * (c[i] as Xy)[0], 0),
    ws.reduce((s, x, i) => s + x * (c[i] as Xy)[1], 0),
  ];
  const r = (j: number): Xy => {
    const a = points[j] as Xy;
    const b = points[j + 1] as Xy;
    const d = points[j + 2] as Xy;
    return [(a[0] + 4 * b[0] + d[0]) / 6, (a[1] + 4 * b[1] + d[1]) / 6];
  };
  return {
    point: comb(w),
    derivative: comb(dw),
    weights: w,
    basis: w,
    weighted: [arc, arc + 1, arc + 2, arc + 3],
    construction: { type: "coons", controls: c, r0: r(arc), r1: r(arc + 1) },
    rPoints: Array.from({ length: points.length - 2 }, (_, j) => r(j)),
  };
}

function binom(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

function sample(curve: CurveId, points: Xy[], arcs: ArcSampling[]): ArrayBuffer {
  const n = arcsOf(kind(curve), points);
  const out: number[] = [];
  for (let j = 0; j < n; j++) {
    const a = arcs[Math.min(j, arcs.length - 1)] ?? { step: 0.01 };
    const ts = "ts" in a ? a.ts : stepTs(0, a.step);
    for (const t of ts) {
      const p = evaluate(curve, points, j, t).point;
      out.push(j, t, p[0], p[1]);
    }
  }
  return new Float64Array(out).buffer;
}

/** A Figure 8 like project: six Hermite points with vectors, Δt 0.01 … 0.05 per arc. */
const FIGURE8: OpenedProject = {
  path: "/home/student/figure8.csv",
  name: "figure8.csv",
  curve: "hermite-n",
  points: [
    [80, 150],
    [160, 330],
    [250, 450],
    [350, 520],
    [420, 200],
    [520, 160],
    [560, 420],
    [640, 560],
    [700, 300],
    [790, 250],
    [900, 520],
    [960, 620],
  ],
  replay: [0.01, 0.02, 0.03, 0.04, 0.05].map((s) => stepTs(0, s)),
};

/** A rough stand-in for the core's CSV reader (P and V rows, curve line), for the mock only. */
function mockImport(name: string, text: string): OpenedProject {
  const lines = text.split("\n");
  const curve = (/^# curve: (\S+)/m.exec(text)?.[1] ?? null) as CurveId | null;
  const points = lines
    .filter((l) => /^[PV],/.test(l))
    .map((l) => [Number(l.split(",")[2]), Number(l.split(",")[3])] as Xy);
  return { path: name, name, curve, points, replay: [] };
}

mockIPC(
  (cmd, payload) => {
    const req = (payload as { request?: Record<string, unknown> } | undefined)?.request ?? {};
    switch (cmd) {
      case "app_version":
        return "0.1.0-mock";
      case "curve_kinds":
        return KINDS;
      case "sample_curve":
        return sample(req.curve as CurveId, req.points as Xy[], req.arcs as ArcSampling[]);
      case "step_ts":
        return stepTs(req.from as number, req.step as number);
      case "eval_curve":
        return evaluate(
          req.curve as CurveId,
          req.points as Xy[],
          req.arc as number,
          req.t as number,
        );
      case "open_project":
        return FIGURE8;
      case "open_path":
        return FIGURE8;
      case "import_text":
        return mockImport(req.name as string, req.text as string);
      case "export_project":
        return "/home/student/curve.csv";
      case "save_image":
        return "/home/student/curve.png";
      case "set_dirty":
        return null;
      default:
        throw { kind: "internal", message: `The command ${cmd} is not mocked.` };
    }
  },
  { shouldMockEvents: true },
);

/** Lets a browser test play the shell's drop events. */
(window as unknown as Record<string, unknown>).__curvelabMock = {
  emitOpened: (p: OpenedProject = FIGURE8) => emit("curvelab://opened", p),
  emitOpenFailed: (message: string) =>
    emit("curvelab://open-failed", { file: "bad.csv", error: { kind: "csv", message } }),
};

// The markup lives once, in index.html: borrow its body.
const html = await (await fetch("/index.html")).text();
const body = new DOMParser().parseFromString(html, "text/html").body;
document.body.replaceChildren(
  ...Array.from(body.childNodes).filter((n) => n.nodeName !== "SCRIPT"),
);
const { start } = await import("../app");
await start(document);
