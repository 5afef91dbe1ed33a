// File actions (Open, Export CSV, Save image, Import, Export) and the drop events from the shell;
// the toolbar that keeps one row (overflow.ts).

import type { CsvPreset } from "../api";
import * as api from "../api";
import { msg } from "../i18n/message";
import type { Model } from "../model/project";
import { req } from "./chooser";
import { mountOverflow } from "./overflow";

/** The file actions, for the buttons and the shortcuts. */
export interface FileActions {
  open(): void;
  /** Writes the project to its file; with `saveAs`, or when it has none, asks where first. */
  exportCsv(saveAs: boolean): void;
  saveImage(): void;
}

/** True when this system writes 1.5 with a decimal comma. */
export function prefersDecimalComma(): boolean {
  return new Intl.NumberFormat().format(1.5).includes(",");
}

/**
 * Wires the toolbar and list buttons; listens to "curvelab://opened" and "…/open-failed".
 * An exercise file goes to `openExercise` instead of replacing the project.
 */
export function mountToolbar(
  doc: Document,
  model: Model,
  openExercise?: (p: api.OpenedProject) => void,
): FileActions {
  const preset = req(doc, "csv-preset") as HTMLSelectElement;
  preset.value = prefersDecimalComma() ? "spreadsheet" : "canonical";
  let busy = false;

  const guard = async (what: () => Promise<void>) => {
    if (busy) return;
    busy = true;
    try {
      await what();
    } catch (e) {
      model.say({ error: e }, "error");
    } finally {
      busy = false;
    }
  };

  const opened = (p: api.OpenedProject) => {
    if (p.exercise && openExercise) {
      // An exercise file opens in exercise mode; the student's own curve stays as it was.
      openExercise(p);
      return;
    }
    model.load(p);
    model.markSaved();
    model.say(msg("msg.opened", { name: p.name }));
  };

  const actions: FileActions = {
    open: () =>
      void guard(async () => {
        const p = await api.openProject();
        if (p) opened(p);
      }),
    exportCsv: (saveAs) =>
      void guard(async () => {
        if (!model.complete) {
          model.say(msg("msg.noCurveExport"), "error");
          return;
        }
        const file = saveAs ? null : (model.file?.handle ?? null);
        const csv = preset.value as CsvPreset;
        // What the list shows is what the file gets: its s column too, when the list has it.
        const saved = await api.exportProject(
          model.dto(),
          csv,
          file,
          model.suggestedName,
          model.lengthColumn,
        );
        if (saved) {
          model.markSaved(saved);
          model.say(msg("msg.exported", { path: saved.shown }));
        }
      }),
    saveImage: () =>
      void guard(async () => {
        if (!model.complete) {
          model.say(msg("msg.noCurveImage"), "error");
          return;
        }
        const checked = (id: string) =>
          (doc.getElementById(id) as HTMLInputElement | null)?.checked;
        const indices = checked("indices") ?? true;
        const name = model.suggestedName.replace(/\.(csv|txt)$/i, "") || "curve";
        // What the canvas shows of the curve's bending goes into the picture too.
        const at = model.current();
        const frame = checked("curvature") && at ? { arc: at.arc, t: at.t } : null;
        const path = await api.saveImage(model.dto(), 2, true, indices, `${name}.png`, {
          comb: checked("show-comb") ?? false,
          frame,
        });
        if (path) model.say(msg("msg.imageSaved", { path }));
      }),
  };

  req(doc, "open").addEventListener("click", actions.open);
  req(doc, "import").addEventListener("click", actions.open);
  req(doc, "export").addEventListener("click", () => actions.exportCsv(false));
  req(doc, "export-list").addEventListener("click", () => actions.exportCsv(false));
  req(doc, "save-image").addEventListener("click", actions.saveImage);

  const bar = doc.querySelector<HTMLElement>("header.toolbar");
  const more = doc.getElementById("more");
  const menu = doc.getElementById("more-menu");
  const win = doc.defaultView;
  if (bar && more instanceof HTMLButtonElement && menu && win && "ResizeObserver" in win)
    mountOverflow(doc, win, { bar, more, menu });

  api.onOpened(opened).catch(() => undefined);
  api.onOpenFailed((f) => model.say({ error: f.error }, "error")).catch(() => undefined);
  return actions;
}
