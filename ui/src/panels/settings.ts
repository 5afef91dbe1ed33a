// The curve's settings besides its points (Catmull-Rom's α and τ, Kochanek–Bartels' T, B, C): a
// slider for each setting the core's kind table lists for the current kind, with buttons for its
// named values. Nothing here knows a family: a kind with other settings gets its sliders from the
// same table, and a kind may name a shared setting its own way in the catalog
// (`setting.<kind>.<key>`, as Kochanek–Bartels calls the tension τ "T").
import type { Setting, SettingInfo } from "../api";
import { setAttr, setText } from "../dom";
import { fmtNumber, isMessageKey, type MessageKey, onLanguage, t } from "../i18n";
import type { Model } from "../model/project";
import { req } from "./chooser";

/** The slider's grid: a hundredth, fine enough to see a cusp open as α moves. */
const STEP = 0.01;

/** The settings panel; `update` follows the current kind and the project's values. */
export interface SettingsPanel {
  update(): void;
}

/** The catalog's prefix of setting `key` of kind `kind`: its own when the kind names it. */
function prefix(kind: string, key: Setting): string {
  const own = `setting.${kind}.${key}`;
  return isMessageKey(own) ? own : `setting.${key}`;
}

/**
 * The catalog's name of a value with a name of its own ("centripetal"), if it has one; a kind
 * that names the setting its own way names its values too (or none).
 */
function valueName(kind: string, key: Setting, value: number): string | null {
  const k = `${prefix(kind, key)}.${value}`;
  return isMessageKey(k) ? t(k) : null;
}

/**
 * Three settings or more take one line each (label, slider, number), so that Kochanek–Bartels'
 * T, B and C fit where Catmull-Rom's α and τ do.
 */
const COMPACT = 3;

/** Mounts the panel into `#curve-settings`. */
export function mountSettings(doc: Document, model: Model): SettingsPanel {
  const root = req(doc, "curve-settings");
  let shownKind = "";
  const rows = new Map<Setting, { input: HTMLInputElement; out: HTMLElement }>();

  const readout = (key: Setting, v: number) => {
    const name = valueName(shownKind, key, v);
    return name ? `${fmtNumber(v, 2)} (${name})` : fmtNumber(v, 2);
  };

  const row = (info: SettingInfo): HTMLElement => {
    const id = `setting-${info.key}`;
    const wrap = doc.createElement("div");
    wrap.className = "setting-row";
    const label = doc.createElement("label");
    label.htmlFor = id;
    const text = prefix(shownKind, info.key);
    label.textContent = t(text as MessageKey);
    label.title = t(`${text}.title` as MessageKey);
    const input = doc.createElement("input");
    input.type = "range";
    input.className = "setting-slider";
    input.id = id;
    input.min = String(info.min);
    input.max = String(info.max);
    input.step = String(STEP);
    input.title = label.title;
    const out = doc.createElement("output");
    out.className = "setting-value";
    out.id = `${id}-readout`;
    out.htmlFor.add(id);
    // Moving the slider re-plots at once; letting it go makes the whole move one undo step.
    input.addEventListener(
      "input",
      () => void model.setSetting(info.key, Number(input.value), false),
    );
    input.addEventListener(
      "change",
      () => void model.setSetting(info.key, Number(input.value), true),
    );
    const named = doc.createElement("div");
    named.className = "setting-named";
    // Buttons for a choice among named values (α: uniform, centripetal, chordal); a single named
    // value (τ = 0, Catmull-Rom) is said by the readout alone.
    for (const v of info.named.length > 1 ? info.named : []) {
      const name = valueName(shownKind, info.key, v);
      if (!name) continue;
      const b = doc.createElement("button");
      b.type = "button";
      b.id = `${id}-${String(v).replace(".", "_")}`;
      b.textContent = name;
      b.dataset.value = String(v);
      b.addEventListener("click", () => void model.setSetting(info.key, v, true));
      named.append(b);
    }
    wrap.append(label, out, input, named);
    rows.set(info.key, { input, out });
    return wrap;
  };

  const update = () => {
    const kind = model.kind;
    if (kind.id !== shownKind) {
      shownKind = kind.id;
      rows.clear();
      root.replaceChildren(...kind.settings.map(row));
      root.hidden = kind.settings.length === 0;
      root.classList.toggle("compact", kind.settings.length >= COMPACT);
    }
    for (const [key, { input, out }] of rows) {
      const v = model.setting(key);
      // Not while the student holds the slider: its own position is the truth then.
      if (doc.activeElement !== input || Number(input.value) !== v) input.value = String(v);
      const text = readout(key, v);
      setText(out, text);
      setAttr(input, "aria-valuetext", `${t(prefix(shownKind, key) as MessageKey)} ${text}`);
      for (const b of Array.from(
        root.querySelectorAll<HTMLButtonElement>(`#setting-${key} ~ .setting-named button`),
      ))
        setAttr(b, "aria-pressed", String(Number(b.dataset.value) === v));
    }
  };
  onLanguage(() => {
    shownKind = "";
    update();
  });
  update();
  return { update };
}
