// The list (B): points, vectors and every plotted sample, virtualised (only visible rows exist);
// on a switch, each sample's length s from the curve's start, as the core measures it.
import type { ProjectDto } from "../api";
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
  /** The length s at each sample, from the core; null until it answers for the current samples. */
  private lengths: number[] | null = null;
  /** The number of the last request for lengths: an answer to an older one is dropped. */
  private asked = 0;
  /** The switch of the s column, in the list's title row. */
  private readonly toggle: HTMLInputElement | null;

  /**
   * `measure` asks the core for the length from the curve's start to each sample of a project
   * (`api.sampleLengths`), for the s column.
   */
  constructor(
    doc: Document,
    private readonly model: Model,
    private readonly measure: (project: ProjectDto) => Promise<number[]> = () =>
      Promise.resolve([]),
  ) {
    this.box = req(doc, "list");
    this.toggle = doc.getElementById("show-lengths") as HTMLInputElement | null;
    this.toggle?.addEventListener("change", () => {
      model.lengthColumn = this.toggle?.checked === true;
      this.showLengths();
    });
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
    // An opened file with the s column shows it; new samples need their lengths measured again.
    model.events.on("project", () => this.showLengths());
    model.events.on("samples", () => this.remeasure());
    model.events.on("drag", (on) => {
      if (!on) this.remeasure();
    });
    onLanguage(changed);
    this.showLengths();
  }

  /** Shows or hides the s column as the model says, and measures the samples when shown. */
  private showLengths(): void {
    const on = this.model.lengthColumn;
    if (this.toggle && this.toggle.checked !== on) this.toggle.checked = on;
    const pane = this.box.closest<HTMLElement>(".listpane") ?? this.box;
    if (pane.dataset.lengths !== String(on)) {
      pane.dataset.lengths = String(on);
      this.remeasure();
    }
  }

  /**
   * Forgets the lengths and, while the column is shown, asks the core for those of the current
   * samples; not during a drag, whose samples change every frame (asked once it ends).
   */
  private remeasure(): void {
    const ask = ++this.asked;
    if (this.lengths !== null) {
      this.lengths = null;
      this.version++;
      this.dirty = true;
    }
    const m = this.model;
    if (!m.lengthColumn || !m.complete || m.dragging) return;
    this.measure(m.dto()).then(
      (lengths) => {
        if (ask !== this.asked) return;
        this.lengths = lengths;
        this.version++;
        this.dirty = true;
      },
      // A curve the core refuses has no samples to measure either; its message comes from there.
      () => undefined,
    );
  }

  /** The length s at sample `k`, when the core's answer is for the samples shown. */
  private lengthAt(k: number): string {
    const s = this.lengths;
    if (s === null || s.length !== this.model.total) return "";
    const v = s[k];
    return v === undefined ? "" : fmtXy2(v);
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
      cells = [kind, label.slice(1), "", fmtXy(p[0]), fmtXy(p[1]), ""];
    } else {
      const k = r - m.points.length;
      const s = sampleAt(m.samples, k);
      className += " row-c";
      if (el.dataset.entry !== undefined) delete el.dataset.entry;
      cells = ["C", String(s.arc), fmtT(s.t), fmtXy2(s.x), fmtXy2(s.y), this.lengthAt(k)];
    }
    if (el.className !== className) el.className = className;
    for (const [i, c] of cells.entries()) setText(el.children[i] as HTMLElement, c);
  }
}

/** A list row with its six cells (kind, index or arc, t, x, y, and s, shown on its switch). */
function emptyRow(doc: Document): HTMLElement {
  const el = doc.createElement("li");
  el.className = "list-row";
  for (let i = 0; i < 6; i++) el.append(doc.createElement("span"));
  return el;
}
