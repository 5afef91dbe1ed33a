// The construction readout: the point at t as a weighted sum of the control points (from eval_curve).
import type { Evaluation } from "../api";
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
  const parts: HTMLElement[] = [span("weights-title", `At t = ${at.t}, arc ${at.arc + 1}:`)];
  const n = Math.min(ev.weights.length, MAX_TERMS);
  for (let i = 0; i < n; i++) {
    const name = label(ev.weighted[i] ?? i);
    const w = ev.weights[i] ?? 0;
    const sign = i === 0 ? (w < 0 ? "−" : "") : w < 0 ? "− " : "+ ";
    parts.push(
      span(name.startsWith("V") ? "w-v" : "w-p", `${sign}${Math.abs(w).toFixed(3)}·${name}`),
    );
  }
  if (ev.weights.length > n) parts.push(span("w-more", `+ … (${ev.weights.length} terms)`));
  parts.push(span("w-point", `= (${fmtXy(round2(ev.point[0]))}, ${fmtXy(round2(ev.point[1]))})`));
  el.replaceChildren(...parts);
  el.hidden = false;
}

function round2(v: number): number {
  return Math.round(v * 100) / 100;
}
