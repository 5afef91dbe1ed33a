// The curve chooser (A) grouped by Interpolation/Approximation, and the point count (H, I).
import type { KindInfo } from "../api";
import { setDisabled, setText } from "../dom";
import { CATALOGS, type MessageKey, onLanguage, t, tn } from "../i18n";
import { msg } from "../i18n/message";
import { isVariable } from "../model/kinds";
import type { Model } from "../model/project";

/** Builds the radio groups and keeps them, the count field and its note in step with the model. */
export function mountChooser(doc: Document, model: Model): void {
  const fieldset = req(doc, "curve-chooser");
  // Built in the current language (the remembered one may not be English); a change of
  // language relabels them with the rest of the page (applyStatic).
  const groups: [string, MessageKey, (k: KindInfo) => boolean][] = [
    ["interpolation", "ui.interpolation", (k) => k.interpolates],
    ["approximation", "ui.approximation", (k) => !k.interpolates],
  ];
  for (const [name, title, pick] of groups) {
    const g = doc.createElement("div");
    g.className = "chooser-group";
    g.setAttribute("role", "radiogroup");
    const h = doc.createElement("div");
    h.className = "chooser-title";
    h.id = `chooser-${name}`;
    h.textContent = t(title);
    g.setAttribute("aria-labelledby", h.id);
    g.append(h);
    for (const k of model.kinds.filter(pick)) {
      const label = doc.createElement("label");
      label.className = `radio family-${k.family}`;
      const input = doc.createElement("input");
      input.type = "radio";
      input.name = "curve";
      input.value = k.id;
      input.id = `curve-${k.id}`;
      input.addEventListener("change", () => {
        if (input.checked) model.setCurve(k.id);
      });
      const key = `kind.${k.id}` as MessageKey;
      label.append(input, doc.createTextNode(` ${key in CATALOGS.en ? t(key) : k.label}`));
      g.append(label);
    }
    fieldset.append(g);
  }
  req(doc, "degree-note").textContent = t("ui.degreeNote");

  const count = req(doc, "point-count") as HTMLInputElement;
  const set = req(doc, "set-count") as HTMLButtonElement;
  const note = req(doc, "count-note");
  const apply = () => {
    const raw = count.value.trim();
    const n = Number(raw);
    const err = raw === "" ? msg("msg.typeCount") : model.setTarget(n);
    if (err) model.say(err, "error");
    sync();
  };
  set.addEventListener("click", apply);
  count.addEventListener("keydown", (e) => {
    if (e.key === "Enter") {
      e.preventDefault();
      apply();
    }
  });

  const sync = () => {
    const k = model.kind;
    for (const el of fieldset.querySelectorAll<HTMLInputElement>("input[name=curve]")) {
      const checked = el.value === k.id;
      if (el.checked !== checked) el.checked = checked;
    }
    const variable = isVariable(k);
    setDisabled(count, !variable);
    setDisabled(set, !variable);
    if (count.min !== String(k.minPoints)) count.min = String(k.minPoints);
    const value = String(variable ? model.target : (k.fixedPoints ?? ""));
    if (doc.activeElement !== count && count.value !== value) count.value = value;
    const pts = variable ? model.target : (k.fixedPoints ?? 0);
    setText(note, describe(k, pts));
  };
  model.events.on("project", sync);
  onLanguage(sync);
  sync();
}

/**
 * One line about what the count means for this type, in the current language: the points (with
 * their vectors), then the arcs, or the degree of a curve that is one arc through all its points.
 */
export function describe(k: KindInfo, points: number): string {
  const placed = tn(k.hasVectors ? "count.pointsVectors" : "count.points", points);
  const arcs =
    k.arcs === "one"
      ? t("count.degree", { n: points - 1 })
      : tn("count.arcs", points - k.arcs.pointsLess);
  return `${placed}, ${arcs}`;
}

/** The element with `id`; a missing one is a programming error. */
export function req(doc: Document, id: string): HTMLElement {
  const el = doc.getElementById(id);
  if (!el) throw new Error(`The page has no #${id}.`);
  return el;
}
