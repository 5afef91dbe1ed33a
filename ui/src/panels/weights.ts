// The construction readout: the point at t as a weighted sum of the control points (from eval_curve).
import type { Evaluation, Xy } from "../api";
import { decimalComma, t } from "../i18n";
import { fmtXy } from "./list";

/** At most this many terms are written out; the rest are counted. */
export const MAX_TERMS = 12;

/**
 * Fills `el` with "At t = …, arc j = …: w·P0 + w·P1 + … = (x, y)", and for Hermite what each V of
 * the sum is; hides it when there is nothing.
 */
export function showWeights(
  el: HTMLElement,
  ev: Evaluation | null,
  at: { t: string; arc: number } | null,
  label: (i: number) => string,
  hasVectors = false,
): void {
  if (!ev || !at) {
    el.replaceChildren();
    el.hidden = true;
    return;
  }
  const doc = el.ownerDocument;
  const span = (cls: string, text: string) => {
    const s = doc.createElement("span");
    s.className = cls;
    s.textContent = text;
    return s;
  };
  const parts: HTMLElement[] = [span("weights-title", t("weights.at", { t: at.t, arc: at.arc }))];
  const terms = termsOf(ev, label, hasVectors);
  const n = Math.min(terms.length, MAX_TERMS);
  for (let i = 0; i < n; i++) {
    const [w, name] = terms[i] as [number, string];
    const sign = i === 0 ? (w < 0 ? "−" : "") : w < 0 ? "− " : "+ ";
    parts.push(span(name.startsWith("V") ? "w-v" : "w-p", `${sign}${fixed3(Math.abs(w))}·${name}`));
  }
  if (terms.length > n) parts.push(span("w-more", t("weights.more", { n: terms.length })));
  parts.push(span("w-point", `= ${xyText(ev.point)}`));
  if (hasVectors) for (const note of vectorNotes(ev, label)) parts.push(span("w-vdef", note));
  el.replaceChildren(...parts);
  el.hidden = false;
}

/**
 * The sum's terms as the formula writes them. For Hermite that is F1·P_j + F2·P_j+1 + F3·V_j +
 * F4·V_j+1 with V the vectors (tip − P), as in the formula panel; the core's `weights` would
 * weigh the tips instead, a true but different sum that reads as a contradiction beside it.
 */
function termsOf(
  ev: Evaluation,
  label: (i: number) => string,
  hasVectors: boolean,
): [number, string][] {
  const w = ev.weighted;
  // Placed vectors only: a Catmull-Rom arc, drawn in Hermite form too, weighs its four points.
  if (hasVectors && ev.construction.type === "hermite" && ev.basis.length === 4 && w.length === 4) {
    const order = [w[0], w[2], w[1], w[3]] as number[];
    return ev.basis.map((b, i) => [b, label(order[i] as number)]);
  }
  return ev.weights.map((b, i) => [b, label(w[i] ?? i)]);
}

/**
 * For Hermite, what the V of the sum is: "V0 = (180, 160) − P0 = (60, 80)". The list and the
 * canvas name the tip the student placed V0; the sum weighs the vector, tip − P0.
 */
function vectorNotes(ev: Evaluation, label: (i: number) => string): string[] {
  const c = ev.construction;
  const w = ev.weighted;
  if (c.type !== "hermite" || w.length !== 4) return [];
  const [p0, tip0, p1, tip1] = w as [number, number, number, number];
  const note = (p: number, tip: number, at: Xy, v: Xy) =>
    `${label(tip)} = ${xyText([at[0] + v[0], at[1] + v[1]])} − ${label(p)} = ${xyText(v)}`;
  return [note(p0, tip0, c.p0, c.v0), note(p1, tip1, c.p1, c.v1)];
}

/** "(412.3, 380)"; with a decimal comma the coordinates are split by a semicolon: (412,3; 380). */
function xyText(p: Xy): string {
  const sep = decimalComma() ? "; " : ", ";
  return `(${fmtXy(round2(p[0]))}${sep}${fmtXy(round2(p[1]))})`;
}

function round2(v: number): number {
  return Math.round(v * 100) / 100;
}

/** A weight with three decimals, in the language's style. */
function fixed3(w: number): string {
  const text = w.toFixed(3);
  return decimalComma() ? text.replace(".", ",") : text;
}
