// The message catalog: the current language, t(key), locale numbers, and the static labels.
import { type Catalog, en, type MessageKey } from "./en";
import { format, pluralCategory } from "./format";
import { hu } from "./hu";
import { sk } from "./sk";

export type { MessageKey } from "./en";
export { format, type PluralForm, pluralCategory } from "./format";

/** The languages the app speaks. */
export type Lang = "en" | "sk" | "hu";

/** Every catalog, by language. */
export const CATALOGS: Record<Lang, Catalog> = { en, sk, hu };

/** The languages in the order the language select lists them. */
export const LANGS: readonly Lang[] = ["en", "sk", "hu"];

const STORE_KEY = "curvelab.language";
let current: Lang = "en";
const listeners = new Set<(l: Lang) => void>();

/** The language for a BCP 47 tag such as "sk-SK" or "hu"; English for anything else. */
export function langFor(tag: string | undefined): Lang {
  const base = (tag ?? "").toLowerCase().split(/[-_]/)[0] ?? "";
  return (LANGS as readonly string[]).includes(base) ? (base as Lang) : "en";
}

/** The current language. */
export function language(): Lang {
  return current;
}

/** Switches the language and tells every listener; remembered in `storage` when given. */
export function setLanguage(lang: Lang, storage?: Storage): void {
  current = lang;
  try {
    storage?.setItem(STORE_KEY, lang);
  } catch {
    // storage may be unavailable (private mode): the choice then lasts for this session
  }
  for (const cb of listeners) cb(lang);
}

/** The remembered language, else the system's. */
export function initialLanguage(storage: Storage | undefined, systemTag: string | undefined): Lang {
  let saved: string | null = null;
  try {
    saved = storage?.getItem(STORE_KEY) ?? null;
  } catch {
    saved = null;
  }
  return saved && (LANGS as readonly string[]).includes(saved)
    ? (saved as Lang)
    : langFor(systemTag);
}

/** Calls `cb` after every language change; returns the function that stops it. */
export function onLanguage(cb: (l: Lang) => void): () => void {
  listeners.add(cb);
  return () => listeners.delete(cb);
}

/** The text of `key` in the current language with its placeholders filled (see `format`). */
export function t(key: MessageKey, vars: Record<string, string | number> = {}): string {
  return format(CATALOGS[current][key] ?? en[key], vars, current);
}

/** True when the catalogs have a text under `key` (a key made from data, such as a value's name). */
export function isMessageKey(key: string): key is MessageKey {
  return key in en;
}

/** The plural-form keys: `{base}.one`, `{base}.few` (Slovak 2–4), `{base}.many` (Slovak decimals), `{base}.other`. */
export type PluralBase = MessageKey extends infer K
  ? K extends `${infer B}.one`
    ? B
    : never
  : never;

/** The text of the plural form of `base` that suits `n` in the current language; `{n}` is `shown`. */
export function tn(base: PluralBase, n: number, shown: string = fmtNumber(n)): string {
  const form = pluralCategory(/\d/.test(shown) ? shown : String(n), current);
  return t(`${base}.${form}` as MessageKey, { n: shown });
}

/** A number in the style of `lang` (default: the current language; decimal comma in sk and hu). */
export function fmtNumber(x: number, maxDigits = 4, lang: Lang = current): string {
  const v = Object.is(x, -0) || Math.abs(x) < 0.5 * 10 ** -maxDigits ? 0 : x;
  return new Intl.NumberFormat(lang, { maximumFractionDigits: maxDigits, useGrouping: false })
    .format(v)
    .replace("-", "−");
}

/** True when `lang` (default: the current language) writes decimals with a comma. */
export function decimalComma(lang: Lang = current): boolean {
  return fmtNumber(1.5, 1, lang).includes(",");
}

/** The static labels of the main screen: element id, catalog key, and where the text goes. */
const STATIC: [string, MessageKey, "text" | "title" | "label"][] = [
  ["open", "ui.open", "text"],
  ["open", "ui.open.title", "title"],
  ["export", "ui.export", "text"],
  ["export", "ui.export.title", "title"],
  ["save-image", "ui.saveImage", "text"],
  ["save-image", "ui.saveImage.title", "title"],
  ["reset", "ui.reset", "text"],
  ["reset", "ui.reset.title", "title"],
  ["undo", "ui.undo", "text"],
  ["redo", "ui.redo", "text"],
  ["list-title", "ui.list", "text"],
  ["insert-point", "ui.insert", "text"],
  ["delete-point", "ui.delete", "text"],
  ["import", "ui.import", "text"],
  ["export-list", "ui.exportList", "text"],
  ["set-count", "ui.set", "text"],
  ["elevate", "ui.elevate", "text"],
  ["elevate", "ui.elevate.title", "title"],
  ["split-first", "ui.splitFirst", "text"],
  ["split-first", "ui.splitFirst.title", "title"],
  ["split-second", "ui.splitSecond", "text"],
  ["split-second", "ui.splitSecond.title", "title"],
  ["help-label", "ui.help", "text"],
  ["help", "ui.help", "title"],
  ["examples-label", "ui.examples", "text"],
  ["formula-title", "ui.formula", "text"],
  ["indices", "ui.indices", "label"],
  ["construction", "ui.construction", "label"],
  ["curvature", "ui.curvature", "label"],
  ["curvature", "ui.curvature.title", "title"],
  ["by-length", "ui.byLength", "label"],
  ["by-length", "ui.byLength.title", "title"],
  ["canvas-marks-legend", "ui.marks", "text"],
  ["show-comb", "ui.marks.comb", "label"],
  ["show-comb", "ui.marks.comb.title", "title"],
  ["show-features", "ui.marks.features", "label"],
  ["show-features", "ui.marks.features.title", "title"],
  ["show-joins", "ui.marks.joins", "label"],
  ["show-joins", "ui.marks.joins.title", "title"],
  ["snap-grid", "ui.snap", "label"],
  ["hints-toggle", "ui.hints", "label"],
  ["point-count", "ui.points", "label"],
  ["speed", "ui.speed", "label"],
  ["dt", "ui.dt", "label"],
  ["language", "ui.language", "label"],
  ["exercise-enter", "ex.enter", "text"],
  ["exercise-enter", "ex.enter.title", "title"],
  ["make-exercise", "ex.make", "text"],
  ["make-exercise", "ex.make.title", "title"],
  ["ex-task-label", "ex.task", "text"],
  ["ex-seed-label", "ex.seed", "text"],
  ["ex-new", "ex.new", "text"],
  ["ex-open", "ex.openFile", "text"],
  ["ex-check", "ex.check", "text"],
  ["ex-clear", "ex.clear", "text"],
  ["ex-save", "ex.save", "text"],
  ["ex-leave", "ex.leave", "text"],
  ["ex-legend", "ex.legend", "text"],
  ["make-title", "ex.makeTitle", "text"],
  ["make-hide", "ex.makeHide", "text"],
  ["make-sketch", "ex.makeSketch", "label"],
  ["make-tolerance-label", "ex.makeTolerance", "text"],
  ["make-ok", "ex.makeOk", "text"],
  ["make-cancel", "ex.makeCancel", "text"],
];

/** Writes the static labels of `doc` in the current language. */
export function applyStatic(doc: Document): void {
  doc.documentElement.lang = current;
  for (const [id, key, where] of STATIC) {
    const el = doc.getElementById(id);
    if (!el) continue;
    const text = t(key);
    if (where === "title") el.title = text;
    else if (where === "text") el.textContent = text;
    else setLabelOf(doc, el, text);
  }
  const legend = doc.querySelector("#curve-chooser > legend");
  if (legend) legend.textContent = t("ui.curve");
  const titles: [string, MessageKey][] = [
    ["chooser-interpolation", "ui.interpolation"],
    ["chooser-approximation", "ui.approximation"],
  ];
  for (const [id, key] of titles) {
    const el = doc.getElementById(id);
    if (el) el.textContent = t(key);
  }
  for (const input of doc.querySelectorAll<HTMLInputElement>('input[name="curve"]')) {
    const key = `kind.${input.value}` as MessageKey;
    const label = input.parentElement;
    if (label && key in en) replaceTrailingText(label, ` ${t(key)}`);
  }
  const list = doc.getElementById("list");
  if (list) {
    list.dataset.empty = t("ui.listEmpty");
    list.setAttribute("aria-label", t("ui.listLabel"));
  }
  const note = doc.getElementById("degree-note");
  if (note) note.textContent = t("ui.degreeNote");
  for (const el of doc.querySelectorAll("#step-back .step-word"))
    el.textContent = ` ${t("ui.step")}`;
  for (const el of doc.querySelectorAll("#step-forward .step-word"))
    el.textContent = `${t("ui.step")} `;
  for (const opt of doc.querySelectorAll<HTMLOptionElement>("#ex-task option")) {
    opt.textContent = t(`ex.task${opt.value}` as MessageKey);
  }
  doc.getElementById("canvas")?.setAttribute("aria-label", t("ui.canvasLabel"));
  doc.getElementById("exercise-canvas")?.setAttribute("aria-label", t("ex.canvas"));
  const preset = doc.getElementById("csv-preset");
  for (const opt of preset?.querySelectorAll("option") ?? []) {
    if (opt.value === "canonical") opt.textContent = t("ui.preset.canonical");
    if (opt.value === "spreadsheet") opt.textContent = t("ui.preset.spreadsheet");
  }
  applyMarked(doc);
}

/** The words the page names by key: data-i18n (text), data-i18n-title, data-i18n-label. */
function applyMarked(doc: Document): void {
  const known = (key: string | undefined): key is MessageKey => key !== undefined && key in en;
  for (const el of doc.querySelectorAll<HTMLElement>(
    "[data-i18n], [data-i18n-title], [data-i18n-label]",
  )) {
    const { i18n, i18nTitle, i18nLabel } = el.dataset;
    if (known(i18n)) el.textContent = t(i18n);
    if (known(i18nTitle)) el.title = t(i18nTitle);
    if (known(i18nLabel)) el.setAttribute("aria-label", t(i18nLabel));
  }
}

/** The Play button's accessible name for a simulation state. */
export function playAria(state: string): string {
  return t(
    state === "running" ? "ui.pauseAria" : state === "done" ? "ui.replayAria" : "ui.playAria",
  );
}

/** The Play button's word for a simulation state. */
export function playLabel(state: string): string {
  return t(state === "running" ? "ui.pause" : state === "done" ? "ui.replay" : "ui.play");
}

function setLabelOf(doc: Document, input: HTMLElement, text: string): void {
  const wrapping = input.closest("label");
  if (wrapping) {
    replaceTrailingText(wrapping, ` ${text}`);
    return;
  }
  const forLabel = doc.querySelector(`label[for="${input.id}"]`);
  if (forLabel) forLabel.textContent = text;
}

/** Replaces the last text node of `el` (a label that also holds its input). */
function replaceTrailingText(el: Element, text: string): void {
  const nodes = [...el.childNodes].filter((n) => n.nodeType === 3 && n.textContent?.trim());
  const last = nodes[nodes.length - 1];
  if (last) last.textContent = text;
  else el.append(el.ownerDocument.createTextNode(text));
}
