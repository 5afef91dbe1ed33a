//! The interface's role colours, `ui/src/roles.gen.css` and `ui/src/roles.gen.ts`, are written
//! from the core's [`UI_ROLES`]: this test compares them with a fresh generation, and with
//! `CURVELAB_WRITE_JSON=1` in the environment writes them instead.

use std::fmt::Write as _;
use std::path::Path;

use curvelab_core::UI_ROLES;

/// The first two lines of each file, after the comment mark.
const HEADER: [&str; 2] = [
    "Written from UI_ROLES of core/src/render/palette.rs by core/tests/ui_roles.rs; do not edit:",
    "CURVELAB_WRITE_JSON=1 cargo test -p curvelab-core --test ui_roles",
];

/// The style sheet: `--role-*` (canvas and formulas) and, per theme, `--text-*` (panel text).
fn css() -> String {
    let [first, second] = HEADER;
    let mut out = format!("/* {first}\n   {second} */\n:root {{\n");
    for r in UI_ROLES {
        writeln!(out, "  --role-{}: {};", r.name, r.canvas.to_hex()).unwrap();
    }
    for r in UI_ROLES {
        if let Some([light, _]) = r.text {
            writeln!(out, "  --text-{}: {};", r.name, light.to_hex()).unwrap();
        }
    }
    out.push_str("}\n\n@media (prefers-color-scheme: dark) {\n  :root {\n");
    for r in UI_ROLES {
        if let Some([_, dark]) = r.text {
            writeln!(out, "    --text-{}: {};", r.name, dark.to_hex()).unwrap();
        }
    }
    out.push_str("  }\n}\n");
    out
}

/// The module: `ROLE` (canvas, formulas) and `ROLE_DEEP` (the basis plot's second shade).
fn ts() -> String {
    let [first, second] = HEADER;
    let mut out = format!("// {first}\n// {second}\n\n");
    out.push_str(
        "/** The colour of each role on the canvas and in the formulas, in both themes. */\n\
         export const ROLE = {\n",
    );
    for r in UI_ROLES {
        writeln!(out, "  {}: \"{}\",", r.name, r.canvas.to_hex()).unwrap();
    }
    out.push_str(
        "} as const;\n\n/** A deeper shade of a role, for the basis plot's second function of \
         that role. */\nexport const ROLE_DEEP = {\n",
    );
    for r in UI_ROLES {
        if let Some(deep) = r.deep {
            writeln!(out, "  {}: \"{}\",", r.name, deep.to_hex()).unwrap();
        }
    }
    out.push_str("} as const;\n");
    out
}

fn check(path: &str, expected: &str) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    if std::env::var_os("CURVELAB_WRITE_JSON").is_some() {
        std::fs::write(&file, expected).expect("write the generated file");
        return;
    }
    let found = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        found == expected,
        "{path} is out of date: run `CURVELAB_WRITE_JSON=1 cargo test -p curvelab-core --test \
         ui_roles`; expected:\n{expected}"
    );
}

#[test]
fn the_interfaces_role_colours_are_the_cores() {
    check("ui/src/roles.gen.css", &css());
    check("ui/src/roles.gen.ts", &ts());
}
