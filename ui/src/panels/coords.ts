// The coordinate editor: the exact x and y of one entry, typed in a small form over the canvas.
import { msg } from "../i18n/message";
import { parseNumber } from "../input/keyboard";
import type { Model } from "../model/project";
import { clampToPlane } from "../render/view";
import { req } from "./chooser";

/** The coordinate editor's one action: show entry `i`'s coordinates for typing. */
export interface CoordEditor {
  open(i: number): void;
}

/**
 * Wires the form #coord-editor: Enter moves the entry there (one undo step, clamped to the
 * plane), Escape or Cancel closes it; `closed` is called when it closes (the canvas takes the
 * focus back).
 */
export function mountCoordEditor(doc: Document, model: Model, closed: () => void): CoordEditor {
  const form = req(doc, "coord-editor") as HTMLFormElement;
  const fieldX = req(doc, "edit-x") as HTMLInputElement;
  const fieldY = req(doc, "edit-y") as HTMLInputElement;
  let editing: number | null = null;
  const close = () => {
    form.hidden = true;
    editing = null;
    closed();
  };
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const x = parseNumber(fieldX.value);
    const y = parseNumber(fieldY.value);
    if (x === null || y === null) {
      model.say(msg("msg.twoNumbers"), "error");
      return;
    }
    if (editing !== null) void model.moveTo(editing, clampToPlane([x, y]));
    close();
  });
  req(doc, "edit-cancel").addEventListener("click", close);
  form.addEventListener("keydown", (e) => {
    if (e.key === "Escape") close();
  });
  return {
    open(i: number): void {
      const p = model.points[i];
      if (!p) return;
      editing = i;
      req(doc, "coord-editor-title").textContent = model.label(i);
      fieldX.value = String(p[0]);
      fieldY.value = String(p[1]);
      form.hidden = false;
      fieldX.select();
      fieldX.focus();
    },
  };
}
