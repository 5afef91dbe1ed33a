import { describe, expect, it } from "vitest";
import type { Evaluation } from "../api";
import { setLanguage } from "../i18n";
import { numberStyle } from "./panel";
import {
  basisNames,
  bernsteinTex,
  familyOf,
  generalLinesTex,
  generalTex,
  headTex,
  type NumberStyle,
  substitutedTex,
  sumOfTerms,
  terms,
} from "./tex";

const dot: NumberStyle = { num: (x) => String(Math.round(x * 1e4) / 1e4), comma: false };

describe("general formulas", () => {
  it("writes the Hermite cubic with the correct F1..F4 pairing", () => {
    expect(generalTex("hermite-1")).toBe(
      "H(t)=(2t^3-3t^2+1)\\,P_0+(-2t^3+3t^2)\\,P_1+(t^3-2t^2+t)\\,V_0+(t^3-t^2)\\,V_1",
    );
    for (const id of ["hermite-2", "hermite-3", "hermite-n"] as const) {
      expect(generalTex(id)).toBe(
        "H_j(t)=(2t^3-3t^2+1)\\,P_j+(-2t^3+3t^2)\\,P_{j+1}+(t^3-2t^2+t)\\,V_j+(t^3-t^2)\\,V_{j+1}",
      );
    }
  });

  it("writes Bézier with B1 = 3t(1-t)^2 and the sum for degree n", () => {
    expect(generalTex("bezier-1")).toBe("B(t)=(1-t)\\,P_0+t\\,P_1");
    expect(generalTex("bezier-2")).toBe("B(t)=(1-t)^2\\,P_0+2t(1-t)\\,P_1+t^2\\,P_2");
    expect(generalTex("bezier-3")).toBe(
      "B(t)=(1-t)^3\\,P_0+3t(1-t)^2\\,P_1+3t^2(1-t)\\,P_2+t^3\\,P_3",
    );
    expect(generalTex("bezier-n")).toBe(
      "B(t)=\\sum_{i=0}^{n}\\binom{n}{i}(1-t)^{n-i}\\,t^{i}\\,P_i",
    );
  });

  it("writes Coons with c1 = 3t^3-6t^2+4 and the 1/6", () => {
    expect(generalTex("coons-4")).toBe(
      "C(t)=\\tfrac{1}{6}\\big[(1-t)^3\\,P_0+(3t^3-6t^2+4)\\,P_1+(-3t^3+3t^2+3t+1)\\,P_2+t^3\\,P_3\\big]",
    );
    expect(generalTex("coons-n")).toContain("P_{j+3}");
  });

  it("writes Bernstein polynomials with their binomial coefficients", () => {
    expect(bernsteinTex(4, 0)).toBe("(1-t)^{4}");
    expect(bernsteinTex(4, 1)).toBe("4t(1-t)^{3}");
    expect(bernsteinTex(4, 2)).toBe("6t^{2}(1-t)^{2}");
    expect(bernsteinTex(4, 4)).toBe("t^{4}");
    expect(bernsteinTex(10, 5)).toBe("252t^{5}(1-t)^{5}");
    expect(basisNames("bezier-n", 2)).toEqual(["b_{2,0}(t)", "b_{2,1}(t)", "b_{2,2}(t)"]);
  });
});

/** A Hermite arc at t = 0.5 computed by hand: F = [1/2, 1/2, 1/8, −1/8]. */
const hermiteHalf: Evaluation = {
  point: [50, 25],
  derivative: [0, 0],
  weights: [0.375, 0.125, 0.625, -0.125],
  weighted: [2, 3, 4, 5],
  basis: [0.5, 0.5, 0.125, -0.125],
  construction: { type: "hermite", p0: [0, 0], p1: [100, 0], v0: [100, 100], v1: [100, -100] },
  rPoints: [],
  length: 0,
  totalLength: 0,
  frame: null,
};

describe("the formula with numbers", () => {
  it("fills in the basis values and the tangent vectors of the arc", () => {
    const tex = substitutedTex("hermite-n", 1, 0.5, hermiteHalf, dot);
    expect(tex).toBe(
      "\\begin{aligned}H_{1}(0.5)" +
        "&=0.5\\cdot\\underbrace{\\left(0,\\ 0\\right)}_{\\color{#1f6feb}{P_{1}}}\\\\" +
        "&+0.5\\cdot\\underbrace{\\left(100,\\ 0\\right)}_{\\color{#1f6feb}{P_{2}}}\\\\" +
        "&+0.125\\cdot\\underbrace{\\left(100,\\ 100\\right)}_{\\color{#d9480f}{V_{1}}}\\\\" +
        "&+(-0.125)\\cdot\\underbrace{\\left(100,\\ -100\\right)}_{\\color{#d9480f}{V_{2}}}\\\\" +
        "&=\\left(50,\\ 25\\right)\\\\" +
        // The list and the canvas call the tip V_1; here V_1 is tip − P_1, and the panel says so.
        "{\\color{#d9480f}{V_{1}}}&=\\left(100,\\ 100\\right)-{\\color{#1f6feb}{P_{1}}}\\\\" +
        "&=\\left(100,\\ 100\\right)\\\\" +
        "{\\color{#d9480f}{V_{2}}}&=\\left(200,\\ -100\\right)-{\\color{#1f6feb}{P_{2}}}\\\\" +
        "&=\\left(100,\\ -100\\right)\\end{aligned}",
    );
  });

  it("writes V_j as the placed tip minus P_j, with the numbers", () => {
    // P0 = (120, 80) with its tip placed at (180, 160): V0 = (60, 80).
    const ev: Evaluation = {
      ...hermiteHalf,
      construction: { type: "hermite", p0: [120, 80], p1: [400, 300], v0: [60, 80], v1: [20, 80] },
    };
    const tex = substitutedTex("hermite-1", 0, 0.5, ev, dot);
    expect(tex).toContain(
      "{\\color{#d9480f}{V_{0}}}&=\\left(180,\\ 160\\right)-{\\color{#1f6feb}{P_{0}}}\\\\&=\\left(60,\\ 80\\right)",
    );
    expect(tex).toContain(
      "{\\color{#d9480f}{V_{1}}}&=\\left(420,\\ 380\\right)-{\\color{#1f6feb}{P_{1}}}\\\\&=\\left(20,\\ 80\\right)",
    );
    const bezier = substitutedTex(
      "bezier-3",
      0,
      0.5,
      { ...hermiteHalf, construction: { type: "bezier", levels: [[[0, 0]]] } },
      dot,
    );
    expect(bezier, "no vectors, no such line").not.toContain("V_");
  });

  it("adds up to the core's point", () => {
    const sum = sumOfTerms(terms("hermite-n", 1, hermiteHalf));
    expect(sum).toEqual(hermiteHalf.point);
  });

  it("writes decimal commas braced and separates coordinates with a semicolon", () => {
    setLanguage("sk");
    const st = numberStyle();
    setLanguage("en");
    expect(st.comma).toBe(true);
    const tex = substitutedTex("hermite-1", 0, 0.25, hermiteHalf, st);
    expect(tex).toContain("H(0{,}25)");
    expect(tex).toContain("\\left(100;\\ -100\\right)");
    expect(tex).toContain("&+0{,}125\\cdot");
  });

  it("shortens long Bézier sums to the first and last three terms", () => {
    const n = 11;
    const ctrl = Array.from({ length: n + 1 }, (_, i) => [i * 10, 0] as [number, number]);
    const basis = Array.from({ length: n + 1 }, () => 1 / (n + 1));
    const ev: Evaluation = {
      point: [55, 0],
      derivative: [0, 0],
      weights: basis,
      weighted: ctrl.map((_, i) => i),
      basis,
      construction: { type: "bezier", levels: [ctrl] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
    const tex = substitutedTex("bezier-n", 0, 0.5, ev, dot);
    expect(tex.match(/0\.0833\\cdot/g)?.length).toBe(6);
    expect(tex).toContain("&+\\cdots");
    expect(tex).toContain("_{\\color{#1f6feb}{P_{11}}}");
    expect(tex).not.toContain("P_{5}}");
    expect(sumOfTerms(terms("bezier-n", 0, ev))[0]).toBeCloseTo(55, 10);
  });
});

describe("families", () => {
  it("reads the family from the id as the core names its kinds", async () => {
    const { KINDS } = await import("../model/fake.test-support");
    for (const k of KINDS) expect(familyOf(k.id), k.id).toBe(k.family);
  });

  it("writes a Catmull-Rom arc in Hermite form with tangents made of the neighbours", () => {
    const tex = generalLinesTex("catmull-rom-n");
    expect(tex).toContain("C_j(t)");
    expect(tex).toContain("T_{j+1}");
    expect(tex).toContain("(1-\\tau)\\,h_j\\,m_j");
    expect(tex).toContain("^{\\alpha}");
    const ev: Evaluation = {
      point: [1, 2],
      derivative: [0, 0],
      weights: [],
      weighted: [],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: { type: "hermite", p0: [0, 0], p1: [2, 4], v0: [1, 1], v1: [3, 3] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
    const ts = terms("catmull-rom-n", 2, ev);
    expect(ts.map((x) => x.name)).toEqual(["P_{2}", "P_{3}", "T_{2}", "T_{3}"]);
    // A tangent made of the neighbours has no tip the student placed.
    expect(ts.every((x) => x.tip === undefined)).toBe(true);
    expect(basisNames("catmull-rom-n", 3)).toHaveLength(4);
  });

  it("writes a Kochanek–Bartels arc with the outgoing and the incoming tangent", () => {
    const tex = generalLinesTex("kochanek-bartels-n");
    expect(tex).toContain("C_j(t)");
    expect(tex).toContain("(t^3-2t^2+t)\\,d^{+}_{j}");
    expect(tex).toContain("(t^3-t^2)\\,d^{-}_{j+1}");
    expect(tex).toContain("s\\big[(1+B)(1+C)\\,\\Delta_{i-1}");
    expect(tex).toContain("s=\\tfrac{1-T}{2}");
    expect(tex).toContain("\\qquad+(1-B)(1+C)\\,\\Delta_i\\big]");
    expect(tex, "no escape lost to the string").not.toMatch(/[\t]|[^\\]qquad|[^\\]tfrac/);
    const ev: Evaluation = {
      point: [1, 2],
      derivative: [0, 0],
      weights: [],
      weighted: [],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: { type: "hermite", p0: [0, 0], p1: [2, 4], v0: [1, 1], v1: [3, 3] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
    const ts = terms("kochanek-bartels-n", 2, ev);
    expect(ts.map((x) => x.name)).toEqual(["P_{2}", "P_{3}", "d^{+}_{2}", "d^{-}_{3}"]);
    expect(ts.every((x) => x.tip === undefined)).toBe(true);
    expect(basisNames("kochanek-bartels-n", 3)).toHaveLength(4);
  });

  it("writes a natural spline's arc in Hermite form with the tangents D of its system", () => {
    const tex = generalLinesTex("natural-n");
    expect(tex).toContain("S_j(t)");
    expect(tex).toContain("D_{j+1}");
    expect(tex).toContain("2D_0+D_1=3(P_1-P_0)");
    expect(headTex("natural-n", 4)).toBe("S_{4}");
    const ev: Evaluation = {
      point: [1, 2],
      derivative: [0, 0],
      weights: [0.1, 0.9],
      weighted: [0, 1],
      basis: [0.5, 0.5, 0.125, -0.125],
      construction: { type: "hermite", p0: [0, 0], p1: [2, 4], v0: [1, 1], v1: [3, 3] },
      rPoints: [],
      length: 0,
      totalLength: 0,
      frame: null,
    };
    const ts = terms("natural-n", 0, ev);
    expect(ts.map((x) => x.name)).toEqual(["P_{0}", "P_{1}", "D_{0}", "D_{1}"]);
    expect(
      ts.every((x) => x.tip === undefined),
      "D is solved for, not placed",
    ).toBe(true);
    expect(basisNames("natural-n", 6)).toEqual(["F_1(t)", "F_2(t)", "F_3(t)", "F_4(t)"]);
  });
});
