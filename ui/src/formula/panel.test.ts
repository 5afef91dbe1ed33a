import { describe, expect, it } from "vitest";
import type { CurveId, Evaluation, Xy } from "../api";
import { setLanguage } from "../i18n";
import { BasisSampler, GRID } from "./basis";
import { showJoins } from "./joins";
import { stripStyles } from "./math";
import { curvatureText, FormulaPanel, type FormulaSource } from "./panel";
import { curvatureScale } from "./profile";

function page(): Document {
  const doc = document.implementation.createHTMLDocument("t");
  doc.body.innerHTML = `
    <div id="formula-general"></div><p id="formula-degree"></p><p id="formula-live-label"></p>
    <div id="formula-live"></div><p id="formula-length"></p><p id="formula-curvature"></p><p id="basis-caption"></p><canvas id="basis-plot"></canvas>
    <p id="formula-about"></p><p id="profile-caption"></p><canvas id="profile-plot" hidden></canvas>`;
  return doc;
}

/** A fake core: a Bézier of degree 2 whose answer at every t is fixed, known numbers. */
function fakeCore(calls: { n: number; points?: number[] }) {
  return async (_c: CurveId, points: Xy[], _arc: number, t: number): Promise<Evaluation> => {
    calls.n++;
    calls.points?.push(points.length);
    const basis = [(1 - t) ** 2, 2 * t * (1 - t), t * t];
    return {
      point: [123.25, 45.5],
      derivative: [0, 0],
      weights: basis,
      weighted: [0, 1, 2],
      basis,
      construction: { type: "bezier", levels: [points] },
      rPoints: [],
      // The core's lengths (here made up): from the start to the point, and in all.
      length: 1234.56 * t,
      totalLength: 1234.56,
      frame: null,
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
      required: 3,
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
    expect(doc.getElementById("formula-live-label")?.textContent).toBe("At t = 0.25:");
    expect(doc.getElementById("formula-length")?.textContent).toBe(
      "Length of the curve from its start to here: 308.6 of 1234.6",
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
      required: 3,
      arcTotal: 1,
      current: () => ({ arc: 0, t: 0.25 }),
    };
    new FormulaPanel(doc, src, fakeCore({ n: 0 })).update();
    await settle();
    await settle();
    setLanguage("en");
    expect(doc.getElementById("formula-live")?.textContent).toContain("123,25");
    expect(doc.getElementById("formula-live-label")?.textContent).toBe("Pre t = 0,25:");
    expect(doc.getElementById("formula-length")?.textContent).toMatch(/: 308,6 z 1\s?234,6$/);
  });

  it("says what to do while there is no curve", () => {
    setLanguage("en");
    const doc = page();
    const src: FormulaSource = {
      curve: "coons-4",
      complete: false,
      curvePoints: [],
      required: 4,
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

describe("FormulaPanel, what it teaches", () => {
  it("gives Bézier-n the chosen degree while its points are still being placed", async () => {
    setLanguage("en");
    const doc = page();
    const calls = { n: 0, points: [] as number[] };
    // n = 6 points chosen in the chooser ("6 points, degree 5"), three placed so far.
    const src: FormulaSource = {
      curve: "bezier-n",
      complete: false,
      curvePoints: [
        [0, 0],
        [100, 200],
        [300, 0],
      ],
      required: 6,
      arcTotal: 1,
      current: () => null,
    };
    new FormulaPanel(doc, src, fakeCore(calls)).update();
    await settle();
    expect(doc.getElementById("formula-degree")?.textContent).toBe(
      "Degree n = 5: 6 control points.",
    );
    expect(calls.points.length, "the basis plot asks the core").toBeGreaterThan(0);
    expect(new Set(calls.points), "the plot's basis is of degree 5").toEqual(new Set([6]));
  });

  it("names the arc by j, counted from 0, in all three languages", async () => {
    const hermite = async (): Promise<Evaluation> => ({
      point: [10, 20],
      derivative: [0, 0],
      weights: [0.5, 0.5, 0.125, -0.125],
      weighted: [2, 3, 4, 5],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: { type: "hermite", p0: [120, 80], p1: [400, 300], v0: [60, 80], v1: [0, 0] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    });
    const expected = {
      en: "At t = 0.5, arc j = 1:",
      sk: "Pre t = 0,5, oblúk j = 1:",
      hu: "t = 0,5 esetén, a j = 1 indexű íven:",
    } as const;
    for (const lang of ["en", "sk", "hu"] as const) {
      setLanguage(lang);
      const doc = page();
      const src: FormulaSource = {
        curve: "hermite-n",
        complete: true,
        curvePoints: Array.from({ length: 6 }, (_, i) => [i * 100, 0] as Xy),
        required: 6,
        arcTotal: 2,
        current: () => ({ arc: 1, t: 0.5 }),
      };
      new FormulaPanel(doc, src, hermite).update();
      await settle();
      await settle();
      expect(doc.getElementById("formula-live-label")?.textContent, lang).toBe(expected[lang]);
      // V_1 of the formula is the vector, tip − P_1, and the panel says which tip.
      expect(doc.getElementById("formula-live")?.textContent, lang).toContain("V1=(180");
    }
    setLanguage("en");
  });

  it("explains the Coons arc j from R(j) to R(j+1), in general through no control point", () => {
    const words = { en: "in general", sk: "vo všeobecnosti", hu: "általában" } as const;
    for (const lang of ["en", "sk", "hu"] as const) {
      setLanguage(lang);
      const doc = page();
      const src: FormulaSource = {
        curve: "coons-n",
        complete: false,
        curvePoints: [],
        required: 6,
        arcTotal: 3,
        current: () => null,
      };
      new FormulaPanel(doc, src, fakeCore({ n: 0 })).update();
      const about = doc.getElementById("formula-about")?.textContent ?? "";
      expect(about, lang).toContain("R(j) = (Pj + 4Pj+1 + Pj+2)/6");
      expect(about, lang).toContain("R(j+1) = (Pj+1 + 4Pj+2 + Pj+3)/6");
      expect(about, lang).not.toMatch(/R\([01]\)/);
      expect(about, lang).toContain(words[lang]);
    }
    setLanguage("en");
  });
});

describe("FormulaPanel, when the core refuses", () => {
  it("asks once for a state the core refuses, not again and again", async () => {
    setLanguage("en");
    const doc = page();
    let calls = 0;
    const refusing = (_c: CurveId, _p: Xy[], _arc: number, t: number) => {
      if (t !== 0.25) return fakeCore({ n: 0 })(_c, _p, _arc, t); // the basis plot's grid
      calls++;
      return new Promise<Evaluation>((_ok, fail) => setTimeout(() => fail(new Error("no")), 0));
    };
    const src: FormulaSource = {
      curve: "bezier-2",
      complete: true,
      curvePoints: [
        [0, 0],
        [100, 200],
        [300, 0],
      ],
      required: 3,
      arcTotal: 1,
      current: () => ({ arc: 0, t: 0.25 }),
    };
    new FormulaPanel(doc, src, refusing).update();
    for (let i = 0; i < 10; i++) await settle();
    expect(calls).toBe(1);
    expect(doc.getElementById("formula-live")?.textContent).toBe("");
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

  it("says how the curve bends at t: κ, which way, and the osculating circle", () => {
    const at = (frame: Evaluation["frame"]): Evaluation => ({
      point: [100, 100],
      derivative: [50, 0],
      weights: [],
      weighted: [],
      basis: [],
      construction: { type: "bezier", levels: [] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame,
    });
    const left = at({
      tangent: [1, 0],
      normal: [0, 1],
      curvature: 0.0123456,
      radius: 81.0005,
      centre: [100, 181.0005],
    });
    setLanguage("en");
    expect(curvatureText(left)).toBe(
      "Curvature κ = 0.01235, turning left: the osculating circle has radius 81 and centre (100, 181)",
    );
    const right = at({
      tangent: [1, 0],
      normal: [0, 1],
      curvature: -0.5,
      radius: 2,
      centre: [100, 98],
    });
    expect(curvatureText(right)).toContain("κ = −0.5, turning right");
    expect(
      curvatureText(
        at({ tangent: [1, 0], normal: [0, 1], curvature: 0, radius: null, centre: null }),
      ),
    ).toMatch(/straight/);
    expect(curvatureText(at(null))).toMatch(/stops/);
    // Decimal commas, and a semicolon between the centre's coordinates.
    setLanguage("sk");
    expect(curvatureText(left)).toBe(
      "Krivosť κ = 0,01235, zatáča doľava: oskulačná kružnica má polomer 81 a stred (100; 181)",
    );
    setLanguage("hu");
    expect(curvatureText(right)).toContain("κ = −0,5, jobbra fordul");
    setLanguage("en");
  });

  it("shows the core's speed and curvature plot once it answers, asked once per curve", async () => {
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
      required: 3,
      arcTotal: 1,
      current: () => ({ arc: 0, t: 0.25 }),
    };
    const asked: number[] = [];
    const profile = async (_c: CurveId, points: Xy[]) => {
      asked.push(points.length);
      return {
        arcs: [{ ts: [0, 0.5, 1], speed: [100, 50, 100], curvature: [0.01, null, -0.01] }],
        maxSpeed: 100,
        joins: [],
      };
    };
    const panel = new FormulaPanel(doc, src, fakeCore({ n: 0 }), profile);
    const plot = doc.getElementById("profile-plot") as HTMLCanvasElement;
    expect(plot.hidden, "nothing before the core answers").toBe(true);
    panel.update();
    await settle();
    await settle();
    panel.update();
    expect(plot.hidden).toBe(false);
    expect(doc.getElementById("profile-caption")?.textContent).toBe(
      "Speed |C′(t)| and curvature κ along the curve, arc after arc",
    );
    expect(asked, "one request for one curve").toEqual([3]);
  });

  it("scales the curvature plot past a spike at a near-cusp", () => {
    const curvature = Array.from({ length: 100 }, (_, i) => (i === 50 ? 1000 : 0.01 * (i % 3)));
    const scale = curvatureScale({
      arcs: [{ ts: curvature.map((_, i) => i / 99), speed: curvature.map(() => 1), curvature }],
      maxSpeed: 1,
      joins: [],
    });
    expect(scale).toBeCloseTo(0.022, 10);
  });

  it("says how each join meets, with the numbers in its tooltip", () => {
    setLanguage("en");
    const el = document.createElement("p");
    const join = (
      continuity: "C2" | "C1" | "G1" | "C0",
      d1: [number, number][],
      stops = false,
    ) => ({
      arc: 0,
      point: [0, 0] as [number, number],
      continuity,
      gap: 0,
      d1: d1 as [[number, number], [number, number]],
      d2: [
        [0, 10],
        [0, -10],
      ] as [[number, number], [number, number]],
      angle: continuity === "C0" ? 90 : 0,
      stops,
    });
    showJoins(el, [
      {
        ...join("C1", [
          [30, 40],
          [30, 40],
        ]),
        arc: 0,
      },
      {
        ...join("G1", [
          [30, 40],
          [60, 80],
        ]),
        arc: 1,
      },
      {
        ...join("C0", [
          [30, 0],
          [0, 30],
        ]),
        arc: 2,
      },
      {
        ...join(
          "C2",
          [
            [0, 0],
            [0, 0],
          ],
          true,
        ),
        arc: 3,
      },
    ]);
    expect(el.textContent).toBe("Where the arcs meet: 0|1 C¹, 1|2 G¹, 2|3 C⁰, 3|4 C²*");
    const titles = Array.from(el.querySelectorAll("span")).map((s) => s.title);
    expect(titles[0]).toBe(
      "C¹ but not C²: the first derivatives are equal, (30, 40); the second ones differ, (0, 10) and (0, −10)",
    );
    expect(titles[1]).toBe("G¹ but not C¹: the same direction, lengths 50 and 100");
    expect(titles[2]).toBe("C⁰ only: the arcs meet at an angle of 90°");
    expect(titles[3]).toMatch(/stops here/);
    // Many alike: summed up.
    showJoins(
      el,
      Array.from({ length: 99 }, (_, i) => ({
        ...join("C2", [
          [1, 0],
          [1, 0],
        ]),
        arc: i,
      })),
    );
    expect(el.textContent).toBe("Where the arcs meet: all 99 joins C²");
    setLanguage("sk");
    showJoins(el, [
      join("G1", [
        [30, 40],
        [60, 80],
      ]),
    ]);
    expect(el.querySelector("span")?.title).toBe("G¹, ale nie C¹: rovnaký smer, dĺžky 50 a 100");
    setLanguage("en");
  });
});
