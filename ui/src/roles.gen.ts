// Written from UI_ROLES of core/src/render/palette.rs by core/tests/ui_roles.rs; do not edit:
// CURVELAB_WRITE_JSON=1 cargo test -p curvelab-core --test ui_roles

/** The colour of each role on the canvas and in the formulas, in both themes. */
export const ROLE = {
  point: "#1f6feb",
  vector: "#d9480f",
  curve: "#cf222e",
  construction: "#8250df",
  polygon: "#8c959f",
} as const;

/** A deeper shade of a role, for the basis plot's second function of that role. */
export const ROLE_DEEP = {
  point: "#0a3d91",
  vector: "#8a2c05",
} as const;
