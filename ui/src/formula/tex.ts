// The formulas of the curve types as TeX: the general form and the form with numbers at t.
import type { CurveFamily, CurveId, Evaluation, Xy } from "../api";
import { ROLE } from "../roles.gen";

/** How numbers are written into a formula (the locale's decimal mark). */
export interface NumberStyle {
  /** One number as text, e.g. "0,125". */
  num(x: number): string;
  /** True when the decimal mark is a comma (coordinates are then separated by ";"). */
  comma: boolean;
}

/**
 * The family of a curve id: the core names every kind `<family>-<count>` (`hermite-2`,
 * `catmull-rom-n`), which tex.test.ts checks against the core's kind table.
 */
export function familyOf(curve: CurveId): CurveFamily {
  return curve.replace(/-(\d+|n)$/, "") as CurveFamily;
}

const HERMITE_F = ["2t^3-3t^2+1", "-2t^3+3t^2", "t^3-2t^2+t", "t^3-t^2"] as const;
const COONS_F = ["(1-t)^3", "3t^3-6t^2+4", "-3t^3+3t^2+3t+1", "t^3"] as const;

/** The letter of the tangents of a Hermite-form arc: placed (V), from the neighbours (T), solved for (D). */
type TangentName = "V" | "T" | "D";

/**
 * Kochanek–Bartels' outgoing and incoming tangents, two at a point where C ≠ 0: d⁺ leaves it (the
 * derivative from the right), d⁻ arrives (from the left). Signs, not words: the same in every
 * language.
 */
const KB_TANGENTS = ["d^{+}", "d^{-}"] as const;

/** The names of the tangents at the two ends of an arc from P_a to P_b, as TeX. */
function tangentNames(curve: CurveId, a: number, b: number): [string, string] {
  if (familyOf(curve) === "kochanek-bartels")
    return [`${KB_TANGENTS[0]}_{${a}}`, `${KB_TANGENTS[1]}_{${b}}`];
  const v = tangentName(curve);
  return [`${v}_{${a}}`, `${v}_{${b}}`];
}

/** The letter of the tangents of `curve`'s arcs in Hermite form. */
function tangentName(curve: CurveId): TangentName {
  const f = familyOf(curve);
  return f === "hermite" ? "V" : f === "natural" ? "D" : "T";
}

/** The names of the basis functions in formula order, as TeX. */
export function basisNames(curve: CurveId, degree: number): string[] {
  const f = familyOf(curve);
  if (f === "hermite" || f === "natural") return ["F_1(t)", "F_2(t)", "F_3(t)", "F_4(t)"];
  if (f === "coons") return ["c_0(t)", "c_1(t)", "c_2(t)", "c_3(t)"];
  // The weights of P_{j-1} … P_{j+2} in arc j (the cardinal functions; Kochanek–Bartels' own).
  if (f === "catmull-rom" || f === "kochanek-bartels")
    return ["w_{-1}(t)", "w_0(t)", "w_1(t)", "w_2(t)"];
  return Array.from({ length: degree + 1 }, (_, i) => `b_{${degree},${i}}(t)`);
}

/** A Bernstein polynomial b_{n,i}(t) written out: C(n,i) (1−t)^{n−i} t^i. */
export function bernsteinTex(n: number, i: number): string {
  const c = binomial(n, i);
  const pow = (base: string, e: number) => (e === 0 ? "" : e === 1 ? base : `${base}^{${e}}`);
  const body = `${pow("t", i)}${pow("(1-t)", n - i)}`;
  const coef = c === 1 ? "" : String(c);
  return body === "" ? "1" : `${coef}${body}`;
}

function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return Math.round(r);
}

/**
 * The general formula of `curve` as its head and its terms (each a basis function times an
 * entry), and the lines that say what the terms' names stand for.
 */
export function generalTerms(curve: CurveId): {
  head: string;
  terms: string[];
  sixth: boolean;
  where?: string[];
} {
  const j = (k: number) => (k === 0 ? "j" : `j+${k}`);
  switch (curve) {
    case "hermite-1":
      return { head: "H(t)", terms: hermiteTerms("0", "1", "V"), sixth: false };
    case "hermite-2":
    case "hermite-3":
    case "hermite-n":
      return { head: "H_j(t)", terms: hermiteTerms("j", "{j+1}", "V"), sixth: false };
    case "bezier-1":
      return { head: "B(t)", terms: ["(1-t)\\,P_0", "t\\,P_1"], sixth: false };
    case "bezier-2":
      return { head: "B(t)", terms: ["(1-t)^2\\,P_0", "2t(1-t)\\,P_1", "t^2\\,P_2"], sixth: false };
    case "bezier-3":
      return {
        head: "B(t)",
        terms: ["(1-t)^3\\,P_0", "3t(1-t)^2\\,P_1", "3t^2(1-t)\\,P_2", "t^3\\,P_3"],
        sixth: false,
      };
    case "bezier-n":
      return {
        head: "B(t)",
        terms: ["\\sum_{i=0}^{n}\\binom{n}{i}(1-t)^{n-i}\\,t^{i}\\,P_i"],
        sixth: false,
      };
    case "coons-4":
    case "coons-n": {
      const one = curve === "coons-4";
      const p = (k: number) => (one ? `P_${k}` : k === 0 ? "P_j" : `P_{${j(k)}}`);
      return {
        head: one ? "C(t)" : "C_j(t)",
        terms: [
          `${COONS_F[0]}\\,${p(0)}`,
          `(${COONS_F[1]})\\,${p(1)}`,
          `(${COONS_F[2]})\\,${p(2)}`,
          `${COONS_F[3]}\\,${p(3)}`,
        ],
        sixth: true,
      };
    }
    case "catmull-rom-n":
      // Arc j in Hermite form; its tangents come from the neighbours (docs/catmull-rom.md).
      return {
        head: "C_j(t)",
        terms: hermiteTerms("j", "{j+1}", "T"),
        sixth: false,
        where: [
          "T_j=(1-\\tau)\\,h_j\\,m_j",
          "T_{j+1}=(1-\\tau)\\,h_j\\,m_{j+1}",
          "h_j=\\lvert P_{j+1}-P_j\\rvert^{\\alpha}",
          "m_j=\\tfrac{P_j-P_{j-1}}{h_{j-1}}+\\tfrac{P_{j+1}-P_j}{h_j}",
          "\\qquad-\\tfrac{P_{j+1}-P_{j-1}}{h_{j-1}+h_j}",
        ],
      };
    case "kochanek-bartels-n": {
      // Arc j in Hermite form with the outgoing tangent of P_j and the incoming one of P_{j+1}
      // (docs/kochanek-bartels.md).
      const [out, inc] = KB_TANGENTS;
      const names = ["P_j", "P_{j+1}", `${out}_{j}`, `${inc}_{j+1}`];
      // s = (1 − T)/2 and Δ_i = P_{i+1} − P_i, the chord after P_i, on lines of their own: the
      // brackets stay narrow enough for the panel.
      const sum = (b: string, c: string, b2: string, c2: string) => [
        `s\\big[(1${b}B)(1${c}C)\\,\\Delta_{i-1}`,
        `\\qquad+(1${b2}B)(1${c2}C)\\,\\Delta_i\\big]`,
      ];
      const [outA, outB] = sum("+", "+", "-", "-");
      const [inA, inB] = sum("+", "-", "-", "+");
      return {
        head: "C_j(t)",
        terms: names.map((name, i) => `(${HERMITE_F[i]})\\,${name}`),
        sixth: false,
        where: [
          `${out}_i=${outA}`,
          `${outB}`,
          `${inc}_i=${inA}`,
          `${inB}`,
          "s=\\tfrac{1-T}{2}",
          "\\Delta_i=P_{i+1}-P_i",
        ],
      };
    }
    case "natural-n":
      // Arc j in Hermite form; the tangents D are the solution of one system (core/src/natural.rs).
      return {
        head: "S_j(t)",
        terms: hermiteTerms("j", "{j+1}", "D"),
        sixth: false,
        where: [
          "2D_0+D_1=3(P_1-P_0)",
          "D_{i-1}+4D_i+D_{i+1}",
          "\\qquad=3(P_{i+1}-P_{i-1})",
          "D_{n-1}+2D_n=3(P_n-P_{n-1})",
        ],
      };
  }
}

/**
 * The four terms of a Hermite-form arc from P_a to P_b with the tangents `v`_a and `v`_b (V: the
 * placed vectors of Hermite; T: the tangents Catmull-Rom makes of the neighbours; D: the
 * tangents of a natural spline's system).
 */
function hermiteTerms(a: string, b: string, v: TangentName): string[] {
  const names = [`P_${a}`, `P_${b}`, `${v}_${a}`, `${v}_${b}`];
  return names.map((name, i) => `(${HERMITE_F[i]})\\,${name}`);
}

/** The general formula of `curve` on one line, as TeX. */
export function generalTex(curve: CurveId): string {
  const g = generalTerms(curve);
  const sum = g.terms.join("+");
  return g.sixth ? `${g.head}=\\tfrac{1}{6}\\big[${sum}\\big]` : `${g.head}=${sum}`;
}

/** The general formula one term a line (for a narrow panel), as TeX. */
export function generalLinesTex(curve: CurveId): string {
  const g = generalTerms(curve);
  if (g.terms.length <= 2) return generalTex(curve);
  const lines = g.terms.map((term, i) => {
    const op = i === 0 ? "=" : "+";
    const open = i === 0 && g.sixth ? "\\tfrac{1}{6}\\big[" : "";
    const close = i === g.terms.length - 1 && g.sixth ? "\\big]" : "";
    return `&${op}${open}${term}${close}`;
  });
  const where = (g.where ?? []).map((line) => `&\\scriptstyle ${line}`);
  return `\\begin{aligned}${g.head}${[...lines, ...where].join("\\\\")}\\end{aligned}`;
}

/** True when the general form is written for arc j (the curve types that may have several arcs). */
export function hasArcIndex(curve: CurveId): boolean {
  return curve !== "hermite-1" && curve !== "coons-4" && familyOf(curve) !== "bezier";
}

/** Where the indices of arc j run, as TeX ("" for one-arc curves). */
export function arcRangeTex(curve: CurveId, arcs: number): string {
  if (!hasArcIndex(curve)) return "";
  return `j=0,\\dots,${Math.max(arcs - 1, 0)}`;
}

/** The most terms written out before the middle ones become "⋯". */
export const MAX_TERMS = 8;

/** One term of the substituted formula: a basis value, a name and the coordinates it multiplies. */
export interface Term {
  /** The multiplied entry, e.g. P_{2}. */
  name: string;
  /** Its basis function written out, e.g. 2t^3-3t^2+1. */
  fn: string;
  value: number;
  xy: Xy;
  /** Role of the multiplied entry: a control point or a Hermite tangent vector. */
  role: "P" | "V";
  /** For a Hermite vector: the tip the student placed and the point it starts from (V = tip − P). */
  tip?: { xy: Xy; from: string };
}

/** The terms of the evaluated formula at t, in formula order (basis[i] multiplies terms[i].xy). */
export function terms(curve: CurveId, arc: number, ev: Evaluation): Term[] {
  const c = ev.construction;
  const b = ev.basis;
  if (c.type === "hermite") {
    const j = curve === "hermite-1" ? 0 : arc;
    const vector = (tip: Xy, from: number) => ({ xy: tip, from: `P_{${from}}` });
    // A Hermite V_j is placed (its tip); a Catmull-Rom T_j is made of the neighbours, a natural
    // spline's D_j solved for.
    const placed = tangentName(curve) === "V";
    const [v0, v1] = tangentNames(curve, j, j + 1);
    const entries: [string, Xy, "P" | "V", Term["tip"]][] = [
      [`P_{${j}}`, c.p0, "P", undefined],
      [`P_{${j + 1}}`, c.p1, "P", undefined],
      [v0, c.v0, "V", placed ? vector(add(c.p0, c.v0), j) : undefined],
      [v1, c.v1, "V", placed ? vector(add(c.p1, c.v1), j + 1) : undefined],
    ];
    return entries.map(([name, xy, role, tip], i) => ({
      name,
      fn: HERMITE_F[i] ?? "",
      value: b[i] ?? 0,
      xy,
      role,
      ...(tip ? { tip } : {}),
    }));
  }
  if (c.type === "coons") {
    return c.controls.map((xy, i) => ({
      name: `P_{${arc + i}}`,
      fn: `\\tfrac{1}{6}${i === 1 || i === 2 ? `(${COONS_F[i]})` : (COONS_F[i] ?? "")}`,
      value: b[i] ?? 0,
      xy,
      role: "P" as const,
    }));
  }
  const ctrl = c.levels[0] ?? [];
  const n = ctrl.length - 1;
  return ctrl.map((xy, i) => ({
    name: `P_{${i}}`,
    fn: bernsteinTex(n, i),
    value: b[i] ?? 0,
    xy,
    role: "P" as const,
  }));
}

function add(p: Xy, v: Xy): Xy {
  return [p[0] + v[0], p[1] + v[1]];
}

/** Σ basis · coordinates, as the substituted formula adds it up (the Coons ⅙ is in the basis). */
export function sumOfTerms(ts: readonly Term[]): Xy {
  let x = 0;
  let y = 0;
  for (const term of ts) {
    x += term.value * term.xy[0];
    y += term.xy[1] * term.value;
  }
  return [x, y];
}

/** A point (x, y) as TeX, "(x; y)" when decimals have commas. */
export function xyTex(p: Xy, s: NumberStyle): string {
  const sep = s.comma ? ";\\ " : ",\\ ";
  return `\\left(${numTex(p[0], s)}${sep}${numTex(p[1], s)}\\right)`;
}

/** A number as TeX; a decimal comma is braced so that TeX does not add space after it. */
export function numTex(x: number, s: NumberStyle): string {
  return s.num(x).replace(",", "{,}").replace("−", "-");
}

/** The colour of each role in formulas (the canvas's role colours). */
export const ROLE_TEX_COLOR = { P: ROLE.point, V: ROLE.vector } as const;

/** The name of the curve function on `arc` ("H", "H_{2}", "B", "C_{1}"). */
export function headTex(curve: CurveId, arc: number): string {
  const f = familyOf(curve);
  if (f === "bezier") return "B";
  const letter = f === "hermite" ? "H" : f === "natural" ? "S" : "C";
  return hasArcIndex(curve) ? `${letter}_{${arc}}` : letter;
}

/**
 * The formula with numbers at t, one term a line: name(t) = Σ value·(x, y) = point, in the
 * general form's order, each coordinate pair labelled with its point. Long sums keep
 * their first and last terms with "⋯" between. `point` is the core's answer at t. A Hermite
 * V_j is the vector, not the tip the list and the canvas call V_j: a line under the sum says
 * V_j = tip − P_j with the numbers, so no name stands for two values unexplained.
 */
export function substitutedTex(
  curve: CurveId,
  arc: number,
  t: number,
  ev: Evaluation,
  s: NumberStyle,
): string {
  const ts = terms(curve, arc, ev);
  const shown: (Term | null)[] =
    ts.length > MAX_TERMS ? [...ts.slice(0, 3), null, ...ts.slice(-3)] : ts;
  const color = (role: Term["role"], name: string) => `\\color{${ROLE_TEX_COLOR[role]}}{${name}}`;
  const lines = shown.map((term, i) => {
    const op = i === 0 ? "=" : "+";
    if (term === null) return `&${op}\\cdots`;
    const v = numTex(term.value, s);
    return `&${op}${v.startsWith("-") ? `(${v})` : v}\\cdot\\underbrace{${xyTex(term.xy, s)}}_{${color(term.role, term.name)}}`;
  });
  const head = `${headTex(curve, arc)}(${numTex(t, s)})`;
  // \\color colours the rest of its group: each name gets a group of its own. Two lines each, to
  // fit the panel: V_j = tip − P_j, then = the vector.
  const own = (role: Term["role"], name: string) => `{${color(role, name)}}`;
  const vectors = ts.flatMap(({ name, xy, tip }) =>
    tip
      ? [`${own("V", name)}&=${xyTex(tip.xy, s)}-${own("P", tip.from)}\\\\&=${xyTex(xy, s)}`]
      : [],
  );
  const sum = `${head}${lines.join("\\\\")}\\\\&=${xyTex(ev.point, s)}`;
  return `\\begin{aligned}${[sum, ...vectors].join("\\\\")}\\end{aligned}`;
}
