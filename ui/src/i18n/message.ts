// What the model and the panels tell the user: a catalog key with its arguments, worded only
// here, when it is shown, in the language of that moment. No sentence is made anywhere else.

import { en, type MessageKey } from "./en";
import { type CodedError, formatError } from "./errors";
import { t } from "./index";

/** The arguments of a message. `kind` is a curve type's id, `family` a family's id. */
export type MessageArgs = Record<string, string | number>;

/**
 * Something to tell the user: a catalog key with its arguments, or an error a backend call
 * rejected with (worded by its code's entry in the error catalogs).
 */
export type Message = { key: MessageKey; args?: MessageArgs } | { error: unknown };

/** A message of catalog key `key` with `args`. */
export function msg(key: MessageKey, args?: MessageArgs): Message {
  return args === undefined ? { key } : { key, args };
}

/** The catalog key of a message, or null for an error. */
export function keyOf(m: Message): MessageKey | null {
  return "key" in m ? m.key : null;
}

/** Arguments that are ids the catalog words: the argument's name and its keys' prefix. */
const WORDED: [string, string][] = [
  ["kind", "kind."],
  ["family", "family."],
];

/**
 * The text of `m` in the current language; with `touch`, a hint about mouse buttons is worded
 * for a finger (a tap, a held finger) where the catalog has such a wording.
 */
export function wordMessage(m: Message, touch = false): string {
  if (!("key" in m)) return errorText(m.error);
  const vars: MessageArgs = { ...(m.args ?? {}) };
  for (const [name, prefix] of WORDED) {
    const id = vars[name];
    if (id === undefined) continue;
    const key = `${prefix}${id}`;
    if (key in en) vars[name] = t(key as MessageKey);
  }
  const touchKey = `${m.key}.touch`;
  return t(touch && touchKey in en ? (touchKey as MessageKey) : m.key, vars);
}

/** The sentence to show for anything a backend call rejected with, in the current language. */
export function errorText(e: unknown): string {
  if (
    typeof e === "object" &&
    e !== null &&
    typeof (e as { message?: unknown }).message === "string"
  ) {
    return formatError(e as CodedError);
  }
  return String(e);
}
