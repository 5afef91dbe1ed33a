// The list (B): points, vectors and every plotted sample, virtualised (only visible rows exist).
import { setAttr, setText } from "../dom";
import { decimalComma, type Lang, language, onLanguage } from "../i18n";
import type { Model } from "../model/project";
import { sampleAt } from "../model/sampling";
import { req } from "./chooser";

/** Row height in CSS pixels; must match .list-row in the CSS. */
export const ROW_H = 28;

/** Formats a coordinate: whole numbers as they are, others with two decimals, in the language's style. */
export function fmtXy(v: number, lang: Lang = language()): string {
  return decimalMark(Number.isInteger(v) ? String(v) : v.toFixed(2), lang);
}

/** Formats t with up to four decimals (0.01 → "0.01", 1 → "1"), in the language's style. */
export function fmtT(t: number, lang: Lang = language()): string {
  return decimalMark(String(Number(t.toFixed(4))), lang);
}

/** A plotted coordinate: always two decimals, in the language's style. */
function fmtXy2(v: number): string {
  return decimalMark(v.toFixed(2), language());
}

/** `text` (a number as JavaScript writes it) with the decimal mark of `lang`. */
function decimalMark(text: string, lang: Lang): string {
  return decimalComma(lang) ? text.replace(".", ",") : text;
}

/** The virtualised list; `frame()` brings it up to date (called from the animation loop). */
export class ListView {
  private readonly box: HTMLElement;
  private readonly spacer: HTMLElement;
  private readonly rows: HTMLElement;
  private dirty = true;
  private lastKey = "";
  private follow = true;
  private version = 0;
  private lastTotal = -1;
  /** The row elements, reused from frame to frame: only what changed in them is written. */
  private readonly pool: HTMLElement[] = [];

  constructor(
    doc: Document,
    private readonly model: Model,
  ) {
    this.box = req(doc, "list");
    this.spacer = this.box.querySelector(".list-spacer") as HTMLElement;
    this.rows = this.box.querySelector(".list-rows") as HTMLElement;
    this.box.addEventListener("scroll", () => {
      this.follow =
        this.box.scrollTop + this.box.clientHeight >= this.box.scrollHeight - ROW_H * 1.5;
      this.dirty = true;
      this.frame();
    });
    this.rows.addEventListener("click", (e) => {
      const row = (e.target as HTMLElement).closest<HTMLElement>("[data-entry]");
      if (row) model.select(Number(row.dataset.entry));
    });
    const changed = () => {
      this.version++;
      this.dirty = true;
    };
    for (const ev of ["project", "samples", "selection"] as const) model.events.on(ev, changed);
    model.events.on("plotted", () => {
      this.dirty = true;
    });
    onLanguage(changed);
  }

  /** The number of rows: entries plus plotted samples. */
  get rowCount(): number {
    return this.model.points.length + this.model.plotted;
  }

  /** True when an update is due. */
  get needsFrame(): boolean {
    return this.dirty;
  }

  /** Re-renders the visible rows when something changed. */
  frame(): void {
    if (!this.dirty) return;
    this.dirty = false;
    const m = this.model;
    const total = this.rowCount;
    if (this.box.dataset.rows !== String(total)) this.box.dataset.rows = String(total);
    if (this.box.dataset.samples !== String(m.plotted))
      this.box.dataset.samples = String(m.plotted);
    if (total !== this.lastTotal) this.spacer.style.height = `${total * ROW_H}px`;
    // While samples arrive, a list scrolled to its end stays at its end.
    if (this.follow && total > this.lastTotal && m.plotted > 0)
      this.box.scrollTop = this.box.scrollHeight;
    this.lastTotal = total;
    const first = Math.max(0, Math.floor(this.box.scrollTop / ROW_H) - 4);
    const visible = Math.ceil((this.box.clientHeight || 600) / ROW_H) + 8;
    const last = Math.min(total, first + visible);
    const key = `${first}:${last}:${this.version}`;
    // Rows before the last plotted one do not change while plotting, so only new ones are added.
    if (key === this.lastKey) return;
    this.lastKey = key;
    const shift = `translateY(${first * ROW_H}px)`;
    if (this.rows.style.transform !== shift) this.rows.style.transform = shift;
    const doc = this.box.ownerDocument;
    const n = last - first;
    while (this.pool.length < n) this.pool.push(emptyRow(doc));
    if (this.rows.childElementCount !== n || this.rows.firstElementChild !== (this.pool[0] ?? null))
      this.rows.replaceChildren(...this.pool.slice(0, n));
    for (let k = 0; k < n; k++) this.fill(this.pool[k] as HTMLElement, first + k);
  }

  /** Writes row `r` into `el`, touching only what differs from what it showed. */
  private fill(el: HTMLElement, r: number): void {
    const m = this.model;
    setAttr(el, "aria-setsize", String(this.rowCount));
    setAttr(el, "aria-posinset", String(r + 1));
    let cells: string[];
    let className = "list-row";
    if (r < m.points.length) {
      const p = m.points[r] ?? [0, 0];
      const label = m.label(r);
      const kind = label.charAt(0);
      className += kind === "V" ? " row-v" : " row-p";
      if (r >= m.required) className += " row-unused";
      if (r === m.selected) className += " row-selected";
      if (el.dataset.entry !== String(r)) el.dataset.entry = String(r);
      cells = [kind, label.slice(1), "", fmtXy(p[0]), fmtXy(p[1])];
    } else {
      const s = sampleAt(m.samples, r - m.points.length);
      className += " row-c";
      if (el.dataset.entry !== undefined) delete el.dataset.entry;
      cells = ["C", String(s.arc), fmtT(s.t), fmtXy2(s.x), fmtXy2(s.y)];
    }
    if (el.className !== className) el.className = className;
    for (const [i, c] of cells.entries()) setText(el.children[i] as HTMLElement, c);
  }
}

/** A list row with its five cells (kind, index or arc, t, x, y). */
function emptyRow(doc: Document): HTMLElement {
  const el = doc.createElement("li");
  el.className = "list-row";
  for (let i = 0; i < 5; i++) el.append(doc.createElement("span"));
  return el;
}
