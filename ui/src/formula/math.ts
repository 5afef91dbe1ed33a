// TeX to MathML with Temml, with every style attribute removed (the CSP allows no inline styles).
import "temml/dist/Temml-Local.css";
import temml from "temml";
import { ROLE } from "../roles.gen";

/** MathML markup for `tex`, without style attributes; an error message in <merror> when it fails. */
export function mathml(tex: string, display = true): string {
  const markup = temml.renderToString(tex, {
    displayMode: false,
    throwOnError: false,
    annotate: false,
  });
  const clean = stripStyles(markup);
  return display ? clean.replace("<math", '<math display="block"') : clean;
}

/** The colours formulas may use (\\color{…}), and the CSS class each becomes. */
export const COLOR_CLASSES: Record<string, string> = {
  [ROLE.point]: "math-point",
  [ROLE.vector]: "math-vector",
  [ROLE.curve]: "math-curve",
};

/**
 * Removes style="…" attributes (Temml writes them for display mode, tables and colours); a
 * colour from COLOR_CLASSES becomes its class instead.
 */
export function stripStyles(markup: string): string {
  return markup.replace(/\sstyle="([^"]*)"/g, (_m, css: string) => {
    const color = /color:\s*(#[0-9a-fA-F]{6})/.exec(css)?.[1]?.toLowerCase();
    const cls = color ? COLOR_CLASSES[color] : undefined;
    return cls ? ` class="${cls}"` : "";
  });
}

/** Writes `tex` as math into `el`, replacing what was there. */
export function setMath(el: Element, tex: string, display = true): void {
  el.innerHTML = mathml(tex, display);
}

/** Writes plain text into `el` with P_j, P_{j+1}, b_{n,i} turned into real subscripts. */
export function setSubscriptedText(el: Element, text: string): void {
  const doc = el.ownerDocument;
  el.replaceChildren();
  const re = /([A-Za-z])_(\{[^}]*\}|[A-Za-z0-9])/g;
  let last = 0;
  for (let m = re.exec(text); m !== null; m = re.exec(text)) {
    el.append(doc.createTextNode(text.slice(last, m.index + 1)));
    const sub = doc.createElement("sub");
    sub.textContent = (m[2] ?? "").replace(/^\{|\}$/g, "");
    el.append(sub);
    last = m.index + m[0].length;
  }
  el.append(doc.createTextNode(text.slice(last)));
}
