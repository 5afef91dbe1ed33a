// The construction readout: the point at t as a weighted sum of the control points (from eval_curve).
import type { Evaluation } from "../api";
import { decimalComma, t } from "../i18n";
import { fmtXy } from "./list";

/** At most this many terms are written out; the rest are counted. */
export const MAX_TERMS = 12;

/** Fills `el` with "At t = …, arc …: w·P0 + w·P1 + … = (x, y)"; hides it when there is nothing. */
export function showWeights(
  el: HTMLElement,
  ev: Evaluation | null,
  at: { t: string; arc: number } | null,
  label: (i: number) => string,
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
  const parts: HTMLElement[] = [
    span("weights-title", t("weights.at", { t: at.t, arc: at.arc + 1 })),
  ];
  const terms = termsOf(ev, label);
  const n = Math.min(terms.length, MAX_TERMS);
  for (let i = 0; i < n; i++) {
    const [w, name] = terms[i] as [number, string];
    const sign = i === 0 ? (w < 0 ? "−" : "") : w < 0 ? "− " : "+ ";
    parts.push(span(name.startsWith("V") ? "w-v" : "w-p", `${sign}${fixed3(Math.abs(w))}·${name}`));
  }
  if (terms.length > n) parts.push(span("w-more", t("weights.more", { n: terms.length })));
  // With a decimal comma the coordinates are separated by a semicolon: (412,30; 380).
  const sep = decimalComma() ? "; " : ", ";
  const [x, y] = [fmtXy(round2(ev.point[0])), fmtXy(round2(ev.point[1]))];
  parts.push(span("w-point", `= (${x}${sep}${y})`));
  el.replaceChildren(...parts);
  el.hidden = false;
}

/**
 * The sum's terms as the formula writes them. For Hermite that is F1·P_j + F2·P_j+1 + F3·V_j +
 * F4·V_j+1 with V the vectors (tip − P), as in the formula panel; the core's `weights` would
 * weigh the tips instead, a true but different sum that reads as a contradiction beside it.
 */
function termsOf(ev: Evaluation, label: (i: number) => string): [number, string][] {
  const w = ev.weighted;
  if (ev.construction.type === "hermite" && ev.basis.length === 4 && w.length === 4) {
    const order = [w[0], w[2], w[1], w[3]] as number[];
    return ev.basis.map((b, i) => [b, label(order[i] as number)]);
  }
  return ev.weights.map((b, i) => [b, label(w[i] ?? i)]);
}

function round2(v: number): number {
  return Math.round(v * 100) / 100;
}

/** A weight with three decimals, in the language's style. */
function fixed3(w: number): string {
  const text = w.toFixed(3);
  return decimalComma() ? text.replace(".", ",") : text;
}
