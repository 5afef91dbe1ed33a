// The exact conversions of the current curve, beside the formula panel's degree note: a small
// button per type the core says the curve goes to exactly (the kind table's `conversions`, by
// the number of points), "As Bézier-3" and so on. A click puts the same curve in that type.
import type { CurveId } from "../api";
import { onLanguage, t } from "../i18n";
import type { MessageKey } from "../i18n/en";
import { entriesPerPoint } from "../model/kinds";
import type { Model } from "../model/project";
import { req } from "./chooser";

/** The conversion buttons; `update` shows those the curve now offers. */
export interface Conversions {
  update(): void;
}

/** The types the complete curve of `model` converts to exactly; none while it is incomplete. */
export function conversionTargets(model: Model): CurveId[] {
  if (!model.complete) return [];
  const k = model.kind;
  const points = model.curvePoints.length / entriesPerPoint(k);
  return k.conversions
    .filter((c) => points >= c.minPoints && points <= c.maxPoints)
    .map((c) => c.to);
}

/** Fills `#conversions` with a button per target of the current curve. */
export function mountConversions(doc: Document, model: Model): Conversions {
  const box = req(doc, "conversions");
  box.addEventListener("click", (e) => {
    const button = (e.target as Element).closest("button[data-to]") as HTMLButtonElement | null;
    if (button?.dataset.to) void model.convert(button.dataset.to as CurveId);
  });
  let shown = "";
  const render = (targets: CurveId[]) => {
    box.replaceChildren(
      ...targets.map((to) => {
        const b = doc.createElement("button");
        b.type = "button";
        b.dataset.to = to;
        b.textContent = t(`ui.convert.${to}` as MessageKey);
        b.title = t("ui.convert.title", { kind: t(`kind.${to}` as MessageKey) });
        return b;
      }),
    );
  };
  const update = () => {
    const targets = conversionTargets(model);
    const key = targets.join(" ");
    if (key === shown) return;
    shown = key;
    render(targets);
  };
  onLanguage(() => render(conversionTargets(model)));
  return { update };
}
