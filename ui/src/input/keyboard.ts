// Keyboard: shortcuts for the whole window, and point editing while the canvas has focus.
import type { Xy } from "../api";
import type { Model } from "../model/project";
import { clampToPlane } from "../render/view";

/** Actions the shortcuts trigger outside the model. */
export interface KeyActions {
  open(): void;
  exportCsv(saveAs: boolean): void;
  saveImage(): void;
  editCoordinates(i: number): void;
}

/** True when the key event belongs to a text field (let it type). */
function inField(e: KeyboardEvent): boolean {
  const t = e.target as HTMLElement | null;
  if (!t) return false;
  const tag = t.tagName;
  return tag === "INPUT" || tag === "TEXTAREA" || tag === "SELECT" || t.isContentEditable;
}

/** Window-wide shortcuts: open, export, save image, undo/redo, play. */
export function mountShortcuts(win: Window, model: Model, act: KeyActions): void {
  win.addEventListener("keydown", (e) => {
    // In exercise mode the project is hidden: its shortcuts must not change it unseen.
    if (win.document.body.dataset.exercise === "on") return;
    const mod = e.ctrlKey || e.metaKey;
    const key = e.key.toLowerCase();
    if (mod && !e.altKey) {
      if (key === "o") act.open();
      else if (key === "s") act.exportCsv(e.shiftKey);
      else if (key === "e") act.saveImage();
      else if (key === "z" && !inField(e)) void (e.shiftKey ? model.redo() : model.undo());
      else if (key === "y" && !inField(e)) void model.redo();
      else return;
      e.preventDefault();
      return;
    }
    if (key === " " && !inField(e) && (e.target as HTMLElement | null)?.tagName !== "BUTTON") {
      if (model.simState !== "idle") {
        e.preventDefault();
        model.togglePlay();
      }
    }
  });
}

/** Point editing on the focused canvas: Tab selects, arrows nudge, Delete removes, Enter types. */
export function mountCanvasKeys(canvas: HTMLElement, model: Model, act: KeyActions): void {
  canvas.addEventListener("keydown", (e) => {
    const n = model.points.length;
    const sel = model.selected;
    if (e.key === "Tab" && n > 0) {
      const next = sel === null ? (e.shiftKey ? n - 1 : 0) : sel + (e.shiftKey ? -1 : 1);
      if (next < 0 || next >= n) {
        model.select(null); // leave the canvas with the next Tab
        return;
      }
      e.preventDefault();
      model.select(next);
      return;
    }
    if (sel === null) return;
    const step = e.shiftKey ? 10 : 1;
    const d: Record<string, Xy> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const delta = d[e.key];
    if (delta) {
      e.preventDefault();
      const p = model.points[sel] as Xy;
      void model.moveTo(sel, clampToPlane([p[0] + delta[0], p[1] + delta[1]]));
    } else if (e.key === "Delete" || e.key === "Backspace") {
      e.preventDefault();
      void model.deleteEntry(sel);
    } else if (e.key === "Enter") {
      e.preventDefault();
      act.editCoordinates(sel);
    } else if (e.key === "Escape") {
      model.select(null);
    }
  });
}

/** Reads a number typed with either decimal mark ("12,5" or "12.5"); null when it is not one. */
export function parseNumber(text: string): number | null {
  const t = text.trim().replace(/\s+/g, "").replace(",", ".");
  if (t === "" || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}
