// The formula panel's line about the joins: at each, the continuity the core measured (C⁰, G¹,
// C¹, C²), with the numbers behind it in the title (the tooltip).
import type { Join } from "../api";
import { decimalComma, fmtNumber, type MessageKey, t as tr } from "../i18n";

/** How each verdict is written. */
export const CONTINUITY_MARK = { None: "∅", C0: "C⁰", G1: "G¹", C1: "C¹", C2: "C²" } as const;

/** At most this many joins are listed one by one; a longer curve whose joins agree is summed up. */
const LISTED = 24;

function vec(v: [number, number]): string {
  const sep = decimalComma() ? "; " : ", ";
  return `(${fmtNumber(v[0], 1)}${sep}${fmtNumber(v[1], 1)})`;
}

/** Why join `j` is what it is, with its numbers. */
export function joinReason(j: Join): string {
  const len = (v: [number, number]) => fmtNumber(Math.hypot(v[0], v[1]), 1);
  const reason = tr(`join.${j.continuity}` as MessageKey, {
    d: vec(j.d1[0]),
    a: j.continuity === "C1" ? vec(j.d2[0]) : len(j.d1[0]),
    b: j.continuity === "C1" ? vec(j.d2[1]) : len(j.d1[1]),
    angle: fmtNumber(j.angle, 1),
    gap: fmtNumber(j.gap, 2),
  });
  return j.stops ? `${reason}. ${tr("join.stops")}` : reason;
}

/** Fills `el` with the joins: "Where the arcs meet: 0|1 C², 1|2 C¹ …", each with its reason. */
export function showJoins(el: HTMLElement, joins: readonly Join[]): void {
  el.replaceChildren();
  el.dataset.joins = joins.map((j) => j.continuity).join(" ");
  if (joins.length === 0) return;
  const doc = el.ownerDocument;
  el.append(doc.createTextNode(`${tr("formula.joins")} `));
  const first = joins[0] as Join;
  const alike = joins.every((j) => j.continuity === first.continuity && !j.stops);
  if (joins.length > LISTED && alike) {
    const span = doc.createElement("span");
    span.textContent = tr("formula.joins.all", {
      n: joins.length,
      c: CONTINUITY_MARK[first.continuity],
    });
    span.title = joinReason(first);
    el.append(span);
    return;
  }
  joins.slice(0, LISTED).forEach((j, i) => {
    if (i > 0) el.append(doc.createTextNode(", "));
    const span = doc.createElement("span");
    span.className = "join";
    span.textContent = `${j.arc}|${j.arc + 1} ${CONTINUITY_MARK[j.continuity]}${j.stops ? "*" : ""}`;
    span.title = joinReason(j);
    el.append(span);
  });
  if (joins.length > LISTED) el.append(doc.createTextNode(", …"));
}
