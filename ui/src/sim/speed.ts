// The speed slider's scale: 1 point per second up to 10 000, then "instant".
import { fmtNumber, t, tn } from "../i18n";

/** The slider's largest value, which means "instant". */
export const SPEED_MAX = 100;

/** Points per second for a slider value; Infinity at the top. */
export function pointsPerSecond(v: number): number {
  if (v >= SPEED_MAX) return Number.POSITIVE_INFINITY;
  const x = Math.max(0, v) / (SPEED_MAX - 1);
  return Math.round(10 ** (4 * x) * 100) / 100;
}

/** The readout for a slider value, in the current language. */
export function speedText(v: number): string {
  const pps = pointsPerSecond(v);
  if (!Number.isFinite(pps)) return t("speed.instant");
  const n = pps < 10 ? Math.round(pps * 10) / 10 : Math.round(pps);
  return tn("speed.pps", n, fmtNumber(n, 1));
}
