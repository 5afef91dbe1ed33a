// The switch for pop-up hints and the language select; both remembered between runs.
import {
  applyStatic,
  CATALOGS,
  initialLanguage,
  LANGS,
  type Lang,
  language,
  setLanguage,
  t,
} from "../i18n";

const HINTS_KEY = "curvelab.hints";

/** True unless the user turned hints off. */
export function hintsEnabled(storage: Storage | undefined): boolean {
  try {
    return storage?.getItem(HINTS_KEY) !== "off";
  } catch {
    return true;
  }
}

/** Wires the hints checkbox (#hints-toggle): off hides #hint (body.hints-off). */
export function mountHintsToggle(doc: Document, storage: Storage | undefined): void {
  const box = doc.getElementById("hints-toggle") as HTMLInputElement | null;
  const apply = (on: boolean) => {
    doc.body.classList.toggle("hints-off", !on);
    if (box) box.checked = on;
  };
  apply(hintsEnabled(storage));
  box?.addEventListener("change", () => {
    try {
      storage?.setItem(HINTS_KEY, box.checked ? "on" : "off");
    } catch {
      // no storage: the setting lasts for this session
    }
    apply(box.checked);
  });
}

/** Fills the language select (#language), picks the remembered or system language. */
export function mountLanguage(
  doc: Document,
  storage: Storage | undefined,
  systemTag: string,
): void {
  const select = doc.getElementById("language") as HTMLSelectElement | null;
  setLanguage(initialLanguage(storage, systemTag));
  if (select) {
    select.replaceChildren(
      ...LANGS.map((l) => {
        const o = doc.createElement("option");
        o.value = l;
        o.textContent = l.toUpperCase();
        o.title = CATALOGS[l]["lang.name"];
        o.setAttribute("aria-label", CATALOGS[l]["lang.name"]);
        return o;
      }),
    );
    select.value = language();
    select.addEventListener("change", () => setLanguage(select.value as Lang, storage));
  }
  applyStatic(doc);
  if (select) select.title = t("ui.language");
}
