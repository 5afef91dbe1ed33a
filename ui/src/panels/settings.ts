// The curve's settings besides its points (Catmull-Rom's α and τ): a slider for each setting the
// core's kind table lists for the current kind, with buttons for its named values. Nothing here
// knows a family: a kind with other settings gets its sliders from the same table.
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

/** The catalog's name of a value with a name of its own ("centripetal"), if it has one. */
function valueName(key: Setting, value: number): string | null {
  const k = `setting.${key}.${value}`;
  return isMessageKey(k) ? t(k) : null;
}

/** Mounts the panel into `#curve-settings`. */
export function mountSettings(doc: Document, model: Model): SettingsPanel {
  const root = req(doc, "curve-settings");
  let shownKind = "";
  const rows = new Map<Setting, { input: HTMLInputElement; out: HTMLElement }>();

  const readout = (key: Setting, v: number) => {
    const name = valueName(key, v);
    return name ? `${fmtNumber(v, 2)} (${name})` : fmtNumber(v, 2);
  };

  const row = (info: SettingInfo): HTMLElement => {
    const id = `setting-${info.key}`;
    const wrap = doc.createElement("div");
    wrap.className = "setting-row";
    const label = doc.createElement("label");
    label.htmlFor = id;
    label.textContent = t(`setting.${info.key}` as MessageKey);
    label.title = t(`setting.${info.key}.title` as MessageKey);
    const input = doc.createElement("input");
    input.type = "range";
    input.id = id;
    input.min = String(info.min);
    input.max = String(info.max);
    input.step = String(STEP);
    input.title = label.title;
    const out = doc.createElement("output");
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
      const name = valueName(info.key, v);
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
    }
    for (const [key, { input, out }] of rows) {
      const v = model.setting(key);
      // Not while the student holds the slider: its own position is the truth then.
      if (doc.activeElement !== input || Number(input.value) !== v) input.value = String(v);
      const text = readout(key, v);
      setText(out, text);
      setAttr(input, "aria-valuetext", `${t(`setting.${key}` as MessageKey)} ${text}`);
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
