import { describe, expect, it } from "vitest";
import type { CurveId, Evaluation, Xy } from "../api";
import { setLanguage } from "../i18n";
import { BasisSampler, GRID } from "./basis";
import { stripStyles } from "./math";
import { FormulaPanel, type FormulaSource } from "./panel";

function page(): Document {
  const doc = document.implementation.createHTMLDocument("t");
  doc.body.innerHTML = `
    <div id="formula-general"></div><p id="formula-degree"></p><p id="formula-live-label"></p>
    <div id="formula-live"></div><p id="basis-caption"></p><canvas id="basis-plot"></canvas>
    <p id="formula-about"></p>`;
  return doc;
}

/** A fake core: a Bézier of degree 2 whose answer at every t is fixed, known numbers. */
function fakeCore(calls: { n: number }) {
  return async (_c: CurveId, points: Xy[], _arc: number, t: number): Promise<Evaluation> => {
    calls.n++;
    const basis = [(1 - t) ** 2, 2 * t * (1 - t), t * t];
    return {
      point: [123.25, 45.5],
      derivative: [0, 0],
      weights: basis,
      weighted: [0, 1, 2],
      basis,
      construction: { type: "bezier", levels: [points] },
      rPoints: [],
    };
  };
}

const settle = () => new Promise((r) => setTimeout(r, 0));

describe("FormulaPanel", () => {
  it("shows the core's point at the current t, with its basis values", async () => {
    setLanguage("en");
    const doc = page();
    const src: FormulaSource = {
      curve: "bezier-2",
      complete: true,
      curvePoints: [
        [0, 0],
        [100, 200],
        [300, 0],
      ],
      arcTotal: 1,
      current: () => ({ arc: 0, t: 0.25 }),
    };
    const panel = new FormulaPanel(doc, src, fakeCore({ n: 0 }));
    panel.update();
    await settle();
    await settle();
    const live = doc.getElementById("formula-live") as HTMLElement;
    expect(live.dataset.x).toBe("123.25");
    expect(live.dataset.y).toBe("45.5");
    const text = live.textContent ?? "";
    expect(text).toContain("0.5625"); // (1 − 0.25)²
    expect(text).toContain("0.375"); // 2 · 0.25 · 0.75
    expect(text).toContain("0.0625"); // 0.25²
    expect(text).toContain("123.25");
    expect(doc.getElementById("formula-live-label")?.textContent).toBe(
      "At t = 0.25, arc 1 (j = 0):",
    );
    expect(doc.querySelector("[style]")).toBeNull();
    expect(doc.getElementById("formula-general")?.querySelector("math")).not.toBeNull();
  });

  it("writes the numbers in Slovak with decimal commas", async () => {
    setLanguage("sk");
    const doc = page();
    const src: FormulaSource = {
      curve: "bezier-2",
      complete: true,
      curvePoints: [
        [0, 0],
        [100, 200],
        [300, 0],
      ],
      arcTotal: 1,
      current: () => ({ arc: 0, t: 0.25 }),
    };
    new FormulaPanel(doc, src, fakeCore({ n: 0 })).update();
    await settle();
    await settle();
    setLanguage("en");
    expect(doc.getElementById("formula-live")?.textContent).toContain("123,25");
    expect(doc.getElementById("formula-live-label")?.textContent).toBe(
      "Pre t = 0,25, oblúk 1 (j = 0):",
    );
  });

  it("says what to do while there is no curve", () => {
    setLanguage("en");
    const doc = page();
    const src: FormulaSource = {
      curve: "coons-4",
      complete: false,
      curvePoints: [],
      arcTotal: 1,
      current: () => null,
    };
    new FormulaPanel(doc, src, fakeCore({ n: 0 })).update();
    expect(doc.getElementById("formula-live-label")?.textContent).toContain("Place all the points");
    expect(doc.getElementById("formula-about")?.textContent).toContain(
      "halfway between Pj+1 and the triangle's centroid",
    );
  });
});

describe("BasisSampler", () => {
  it("asks the core once per t of the grid and caches per Bézier degree", async () => {
    const calls = { n: 0 };
    const s = new BasisSampler(fakeCore(calls));
    const pts: Xy[] = [
      [0, 0],
      [1, 1],
      [2, 0],
    ];
    const table = await s.table("bezier-2", pts);
    expect(table.length).toBe(GRID + 1);
    expect(table[GRID]).toEqual([0, 0, 1]);
    expect(calls.n).toBe(GRID + 1);
    await s.table("bezier-n", pts);
    expect(calls.n).toBe(GRID + 1);
  });
});

describe("stripStyles", () => {
  it("drops style attributes and keeps known colours as classes", () => {
    expect(
      stripStyles('<math style="display:block math;"><mi style="color:#1F6FEB;">P</mi></math>'),
    ).toBe('<math><mi class="math-point">P</mi></math>');
  });
});
