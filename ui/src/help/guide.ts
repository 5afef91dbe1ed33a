// Mounts the guidance: formula panel, walkthrough and its offer, examples menu, hints, language.

import * as api from "../api";
import { FormulaPanel } from "../formula/panel";
import { applyStatic, language, onLanguage, t } from "../i18n";
import { formatError } from "../i18n/errors";
import { msg } from "../i18n/message";
import { timed } from "../marks";
import type { Model } from "../model/project";
import { countEntries, EXAMPLES, type Example, exampleTitle } from "./examples";
import { readMemory, TOUR, Tour } from "./tour";

/** Exercise mode, where an example that is an exercise file opens (the paper's four tasks). */
export interface ExerciseHost {
  enter(ex: api.ExerciseDto): Promise<void>;
  leave(): void;
}

/** What the guidance gives the rest of the app. */
export interface Guidance {
  tour: Tour;
  formula: FormulaPanel;
  /** Loads a bundled example by id (the file name without .csv). */
  loadExample(id: string): Promise<void>;
}

/** Mounts every guidance part into `doc`; call once, after the model and panels exist. */
export function mountGuidance(
  doc: Document,
  win: Window,
  model: Model,
  storage: Storage | undefined,
  exercises?: ExerciseHost,
): Guidance {
  const formula = new FormulaPanel(doc, model, api.evalPoint, api.profileCurve);
  const refresh = () => timed("formula.update", () => formula.update());
  for (const ev of ["project", "samples", "plotted", "sim", "drag"] as const)
    model.events.on(ev, refresh);
  formula.update();

  const tour = new Tour(doc, storage);
  const help = doc.getElementById("help");
  help?.addEventListener("click", () => {
    hideOffer(doc);
    tour.start();
  });
  win.addEventListener("keydown", (e) => {
    if (e.key === "F1") {
      e.preventDefault();
      hideOffer(doc);
      tour.start();
    }
  });
  showOffer(doc, tour, storage);

  const loadExample = async (id: string) => {
    const ex = EXAMPLES.find((e) => e.id === id);
    if (!ex) return;
    try {
      const opened = await api.importText(ex.file, ex.text);
      // A task opens as the task (its file holds the solution, shown on request), a curve on
      // the editor's canvas, never hidden behind an exercise that was showing.
      if (opened.exercise && exercises) {
        await exercises.enter(opened.exercise);
        model.say(msg("ex.opened", { name: ex.file }));
        return;
      }
      exercises?.leave();
      model.load(opened);
      const { points, vectors } = countEntries(opened, model.kinds);
      model.say(
        vectors > 0
          ? msg("msg.exampleVectors", { count: points, vectors, name: ex.file })
          : msg("msg.example", { count: points, name: ex.file }),
      );
    } catch (e) {
      model.say(
        msg("msg.exampleFailed", { name: ex.file, error: formatError(api.toApiError(e)) }),
        "error",
      );
    }
  };
  mountExamples(doc, loadExample);

  onLanguage(() => {
    applyStatic(doc);
    formula.relabel();
    fillExamples(doc);
    relabelOffer(doc, storage);
    model.events.emit("project", undefined); // the hint and buttons re-read their words
  });
  return { tour, formula, loadExample };
}

// ---- the offer on first start ------------------------------------------------------------------

function showOffer(doc: Document, tour: Tour, storage: Storage | undefined): void {
  const box = doc.getElementById("help-offer");
  if (!box) return;
  const mem = readMemory(storage);
  if (mem.finished || (mem.offered && mem.step === null)) return;
  relabelOffer(doc, storage);
  box.hidden = false;
  try {
    storage?.setItem("curvelab.tour.offered", "1");
  } catch {
    // no storage: it is offered again next time
  }
  doc.getElementById("help-offer-start")?.addEventListener("click", () => {
    hideOffer(doc);
    tour.start();
  });
  doc.getElementById("help-offer-later")?.addEventListener("click", () => hideOffer(doc));
}

function relabelOffer(doc: Document, storage: Storage | undefined): void {
  const mem = readMemory(storage);
  const resume = mem.step !== null && mem.step > 0;
  const text = doc.getElementById("help-offer-text");
  if (text)
    text.textContent = resume
      ? t("help.offerResume", { step: (mem.step ?? 0) + 1, n: TOUR.length })
      : t("help.offer", { n: TOUR.length });
  const start = doc.getElementById("help-offer-start");
  if (start) start.textContent = resume ? t("help.resume") : t("help.start");
  const later = doc.getElementById("help-offer-later");
  if (later) later.textContent = t("help.later");
}

function hideOffer(doc: Document): void {
  const box = doc.getElementById("help-offer");
  if (box) box.hidden = true;
}

// ---- the examples menu -------------------------------------------------------------------------

function mountExamples(doc: Document, load: (id: string) => Promise<void>): void {
  const button = doc.getElementById("examples");
  const menu = doc.getElementById("examples-menu");
  if (!button || !menu) return;
  fillExamples(doc);
  const close = (focusButton: boolean) => {
    menu.hidden = true;
    button.setAttribute("aria-expanded", "false");
    if (focusButton) button.focus();
  };
  button.addEventListener("click", () => {
    const open = menu.hidden;
    menu.hidden = !open;
    button.setAttribute("aria-expanded", String(open));
    if (open) menu.querySelector<HTMLButtonElement>("button")?.focus();
  });
  menu.addEventListener("click", (e) => {
    const item = (e.target as HTMLElement).closest<HTMLButtonElement>("button[data-example]");
    if (!item) return;
    close(false);
    void load(item.dataset.example ?? "");
  });
  menu.addEventListener("keydown", (e) => {
    const items = [...menu.querySelectorAll<HTMLButtonElement>("button[data-example]")];
    const i = items.indexOf(doc.activeElement as HTMLButtonElement);
    if (e.key === "Escape") close(true);
    else if (e.key === "ArrowDown") items[(i + 1) % items.length]?.focus();
    else if (e.key === "ArrowUp") items[(i - 1 + items.length) % items.length]?.focus();
    else return;
    e.preventDefault();
  });
  doc.addEventListener("click", (e) => {
    const target = e.target as Node;
    if (!menu.hidden && !menu.contains(target) && !button.contains(target)) close(false);
  });
}

function fillExamples(doc: Document): void {
  const menu = doc.getElementById("examples-menu");
  if (!menu) return;
  const lang = language();
  const paper = ["fig", "task", "shape"];
  const groups: [string, Example[]][] = [
    ...paper.map((p): [string, Example[]] => [p, EXAMPLES.filter((e) => e.id.startsWith(p))]),
    // The curve families after the paper's ten, each example named after its kind.
    ["family", EXAMPLES.filter((e) => !paper.some((p) => e.id.startsWith(p)))],
  ];
  const items: HTMLElement[] = [];
  for (const [, list] of groups) {
    if (items.length > 0 && list.length > 0) {
      const sep = doc.createElement("div");
      sep.className = "menu-sep";
      sep.setAttribute("role", "separator");
      items.push(sep);
    }
    for (const ex of list) {
      const b = doc.createElement("button");
      b.type = "button";
      b.id = `example-${ex.id}`;
      b.dataset.example = ex.id;
      b.setAttribute("role", "menuitem");
      b.textContent = exampleTitle(ex, lang);
      items.push(b);
    }
  }
  menu.replaceChildren(...items);
}

/** The number of walkthrough steps (for tests and the offer text). */
export const TOUR_LENGTH = TOUR.length;
