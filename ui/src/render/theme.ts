// One colour per role, the same in canvas, list and exported image; theme colours from the CSS.

/** Role colours (fixed, both themes): the core's table (`roles.gen.ts`). */
export { ROLE } from "../roles.gen";

/** Theme-dependent canvas colours, read from CSS custom properties. */
export interface Theme {
  bg: string;
  plane: string;
  gridMinor: string;
  gridMajor: string;
  axis: string;
  text: string;
  halo: string;
}

/** Reads the theme from the document's CSS variables (with light defaults). */
export function readTheme(doc: Document): Theme {
  const cs = doc.defaultView?.getComputedStyle(doc.documentElement);
  const v = (name: string, dflt: string): string => cs?.getPropertyValue(name).trim() || dflt;
  return {
    bg: v("--canvas-bg", "#f6f8fa"),
    plane: v("--canvas-plane", "#ffffff"),
    gridMinor: v("--canvas-grid-minor", "#eef1f4"),
    gridMajor: v("--canvas-grid-major", "#d8dee4"),
    axis: v("--canvas-axis", "#57606a"),
    text: v("--canvas-text", "#1f2328"),
    halo: v("--canvas-halo", "#ffffff"),
  };
}

/** The canvas font at a CSS pixel size. */
export function font(px: number, weight = 500): string {
  // Only the generic family: fontconfig answers any unknown name with its default face (often a
  // serif one), so a list of named families would pick a serif font on Linux.
  return `${weight} ${px}px sans-serif`;
}
