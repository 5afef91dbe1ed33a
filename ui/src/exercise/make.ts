// "Make an exercise from this curve": choose what the student places (or a sketch), then try
// the exercise in exercise mode, where it can be saved as an exercise file.
import * as api from "../api";
import { msg } from "../i18n/message";
import { parseNumber } from "../input/keyboard";
import type { Model } from "../model/project";
import { req } from "../panels/chooser";
import type { ExerciseMode } from "./mode";

/** Wires the "Make an exercise" button and its form. */
export function mountMakeExercise(doc: Document, model: Model, mode: ExerciseMode): void {
  const form = req(doc, "make-form") as HTMLFormElement;
  const list = req(doc, "make-entries");
  const sketch = req(doc, "make-sketch") as HTMLInputElement;
  const tolerance = req(doc, "make-tolerance") as HTMLInputElement;
  const close = () => {
    form.hidden = true;
  };
  req(doc, "make-exercise").addEventListener("click", () => {
    if (!model.complete) {
      model.say(msg("ex.makeNeedCurve"), "error");
      return;
    }
    list.replaceChildren(
      ...model.curvePoints.map((_, i) => {
        const label = doc.createElement("label");
        label.className = "check";
        const box = doc.createElement("input");
        box.type = "checkbox";
        box.value = String(i);
        box.dataset.entry = model.label(i);
        label.append(box, doc.createTextNode(` ${model.label(i)}`));
        return label;
      }),
    );
    sketch.checked = false;
    tolerance.value = "";
    form.hidden = false;
  });
  sketch.addEventListener("change", () => {
    for (const box of list.querySelectorAll<HTMLInputElement>("input"))
      box.disabled = sketch.checked;
  });
  req(doc, "make-cancel").addEventListener("click", close);
  form.addEventListener("keydown", (e) => {
    if (e.key === "Escape") close();
  });
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const hidden = sketch.checked
      ? []
      : [...list.querySelectorAll<HTMLInputElement>("input:checked")].map((b) => Number(b.value));
    const tol = tolerance.value.trim() === "" ? null : parseNumber(tolerance.value);
    if (tolerance.value.trim() !== "" && (tol === null || tol < 0)) {
      model.say(msg("ex.toleranceBad"), "error");
      return;
    }
    const dto = { ...model.dto(), arcs: [] };
    api
      .makeExercise(dto, hidden, sketch.checked, tol)
      .then((ex) => {
        close();
        return mode.enter(ex);
      })
      .catch((err) => model.say({ error: err }, "error"));
  });
}
