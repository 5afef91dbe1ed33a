import { describe, it } from "vitest";
import { useApp } from "../e2e/app";

describe("ipc", () => {
  const b = useApp();
  it("round trip", async () => {
    for (const [curve, moved] of [
      ["bezier-n", undefined],
      ["coons-n", undefined],
      ["coons-n", 100],
      ["bezier-n", 100],
    ] as const) {
      const r = await b().executeAsync(
        (curve: string, moved: number | null, done: (s: string) => void) => {
          const inv = (globalThis as any).__TAURI_INTERNALS__.invoke;
          const points = Array.from({ length: 200 }, (_, i) => [50 + 4.5 * i, i % 2 ? 500 : 150]);
          const arcs = Array.from({ length: curve === "coons-n" ? 197 : 1 }, () => ({
            step: 0.01,
          }));
          const out: number[] = [];
          const go = async () => {
            for (let i = 0; i < 30; i++) {
              const t = performance.now();
              const request: any = { curve, points, arcs };
              if (moved !== null) request.moved = moved;
              await inv("sample_curve", { request });
              out.push(Math.round(performance.now() - t));
            }
            out.sort((a, b) => a - b);
            done(`median ${out[15]} p95 ${out[28]}`);
          };
          void go();
        },
        curve,
        moved ?? null,
      );
      console.log("IPC", curve, moved, r);
    }
  });
});
