// The speed slider's scale: 1 point per second up to 10 000, then "instant".

/** The slider's largest value, which means "instant". */
export const SPEED_MAX = 100;

/** Points per second for a slider value; Infinity at the top. */
export function pointsPerSecond(v: number): number {
  if (v >= SPEED_MAX) return Number.POSITIVE_INFINITY;
  const x = Math.max(0, v) / (SPEED_MAX - 1);
  return Math.round(10 ** (4 * x) * 100) / 100;
}

/** The readout for a slider value. */
export function speedText(v: number): string {
  const pps = pointsPerSecond(v);
  if (!Number.isFinite(pps)) return "instant";
  const shown = pps < 10 ? pps.toFixed(1).replace(/\.0$/, "") : String(Math.round(pps));
  return `${shown} point${shown === "1" ? "" : "s"}/s`;
}
