// An error of the core or the shell in the current language: its code's catalog text with the
// arguments filled in, numbers in the language's style, and the file, line and column placed as
// the language puts them. An unknown code falls back to the English message the error carries.
import type { AppError } from "../protocol.gen";
import { en, type MessageKey } from "./en";
import { type Lang, language, t } from "./index";

/**
 * What the UI needs of an error a command rejected with: the protocol's `AppError` (generated
 * from the Rust type), of which an error the UI made itself has no `code` and `args`.
 */
export type CodedError = Pick<AppError, "message" | "line" | "column"> &
  Partial<Pick<AppError, "code" | "args">>;

/** Arguments that name a thing the catalog words: curve types, picture points, file actions. */
const WORDED: Record<string, string> = {
  kind: "kind.",
  to: "kind.",
  what: "error.what.",
  action: "error.action.",
};

/**
 * A number as the core writes it (shortest form), with the language's decimal mark; Slovak and
 * Hungarian group the digits of large whole numbers (2 000 000), English keeps the core's form.
 */
export function errorNumber(x: number, lang: Lang = language()): string {
  if (lang === "en") return String(x);
  if (Number.isInteger(x) && Math.abs(x) >= 10000) return new Intl.NumberFormat(lang).format(x);
  return String(x).replace(".", ",");
}

/**
 * The text of `e` in the current language: a sentence of its own, capitalised, unless `inside`
 * (after a label such as "Cannot be read: "), where it goes on as the catalog words it.
 */
export function formatError(e: CodedError, inside = false): string {
  const key = `error.${e.code ?? ""}`;
  if (!e.code || !(key in en)) return e.message;
  const vars: Record<string, string> = {};
  const args = Object.entries(e.args ?? {});
  for (const [name, value] of args) {
    vars[name] = typeof value === "number" ? errorNumber(value) : (value ?? "");
  }
  // Worded arguments may use the others, e.g. "point P{index}".
  for (const [name, value] of args) {
    const worded = `${WORDED[name] ?? "\0"}${value}`;
    if (typeof value === "string" && worded in en) vars[name] = t(worded as MessageKey, vars);
  }
  let text = t(key as MessageKey, vars);
  if (e.line !== undefined) {
    const at = { line: errorNumber(e.line), message: text };
    text =
      e.column !== undefined
        ? t("error.at.lineColumn", { ...at, column: errorNumber(e.column) })
        : t("error.at.line", at);
  }
  const source = e.args?.source;
  if (typeof source === "string") return t("error.in", { source, message: text });
  return inside ? text : text.charAt(0).toUpperCase() + text.slice(1);
}
