//! The colours of a CurveLab picture: one per role, the same in the app's canvas and in the PNG.

/// An sRGB colour, 8 bits per channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// The colour as `#rrggbb`, the way CSS writes it.
    pub fn to_hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }

    pub(crate) fn to_skia(self) -> tiny_skia::Color {
        tiny_skia::Color::from_rgba8(self.0, self.1, self.2, 255)
    }
}

/// Light (white paper, the default) or dark background.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Theme {
    /// Dark lines on white: for print, handouts and most projectors.
    #[default]
    Light,
    /// Light lines on a near-black background.
    Dark,
}

/// The colour of each role in a picture.
///
/// Light theme: control points `#1f6feb`, Hermite vectors `#d9480f`, control
/// polygon `#8c959f`, curve and samples `#cf222e`, Coons R(j) points and
/// construction `#8250df`, on white with a `#eaeef2` grid and `#afb8c1` axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Palette {
    /// The background.
    pub background: Rgb,
    /// Grid lines every 50 units.
    pub grid: Rgb,
    /// The lines x = 0 and y = 0.
    pub axes: Rgb,
    /// Control points P and their labels.
    pub points: Rgb,
    /// Hermite vectors V (arrows) and their labels.
    pub vectors: Rgb,
    /// The dashed control polygon of Bézier and Coons curves.
    pub polygon: Rgb,
    /// The curve line.
    pub curve: Rgb,
    /// The dots at the computed samples.
    pub samples: Rgb,
    /// Coons R(j) points, their labels, and construction lines.
    pub construction: Rgb,
    /// The caption.
    pub caption: Rgb,
}

impl Theme {
    /// The colours of this theme.
    pub const fn palette(self) -> Palette {
        match self {
            Self::Light => Palette {
                background: Rgb(0xff, 0xff, 0xff),
                grid: Rgb(0xea, 0xee, 0xf2),
                axes: Rgb(0xaf, 0xb8, 0xc1),
                points: Rgb(0x1f, 0x6f, 0xeb),
                vectors: Rgb(0xd9, 0x48, 0x0f),
                polygon: Rgb(0x8c, 0x95, 0x9f),
                curve: Rgb(0xcf, 0x22, 0x2e),
                samples: Rgb(0xcf, 0x22, 0x2e),
                construction: Rgb(0x82, 0x50, 0xdf),
                caption: Rgb(0x42, 0x4a, 0x53),
            },
            Self::Dark => Palette {
                background: Rgb(0x0d, 0x11, 0x17),
                grid: Rgb(0x21, 0x26, 0x2d),
                axes: Rgb(0x48, 0x4f, 0x58),
                points: Rgb(0x58, 0xa6, 0xff),
                vectors: Rgb(0xf0, 0x88, 0x3e),
                polygon: Rgb(0x6e, 0x76, 0x81),
                curve: Rgb(0xff, 0x7b, 0x72),
                samples: Rgb(0xff, 0x7b, 0x72),
                construction: Rgb(0xbc, 0x8c, 0xff),
                caption: Rgb(0xc9, 0xd1, 0xd9),
            },
        }
    }
}

/// One role of the app's interface and its colours there. The canvas and the formulas draw a
/// role in its colour of the light picture in both themes (so that the screen and a saved image
/// agree); the text of the panels uses a shade of it that reads on the panel's background.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct UiRole {
    /// The role's name in the interface (`point` becomes `--role-point`, `ROLE.point`).
    pub name: &'static str,
    /// The colour on the canvas and in the formulas, in both themes.
    pub canvas: Rgb,
    /// The colour of the role's text in the panels, light and dark theme: the same hue, dark
    /// (or light) enough to read, 4.5:1 on the panels; `None` for a role that has no text.
    pub text: Option<[Rgb; 2]>,
    /// A deeper shade, for the basis plot's second function of the same role.
    pub deep: Option<Rgb>,
}

/// The roles of the interface, in the order the generated files list them: the one table the
/// interface's style sheet, canvas, formulas and plot read (`ui/src/roles.gen.css` and
/// `ui/src/roles.gen.ts` are written from it; a test of this crate compares them).
pub const UI_ROLES: [UiRole; 5] = {
    let light = Theme::Light.palette();
    let dark = Theme::Dark.palette();
    [
        UiRole {
            name: "point",
            canvas: light.points,
            text: Some([Rgb(0x1a, 0x5f, 0xd0), dark.points]),
            deep: Some(Rgb(0x0a, 0x3d, 0x91)),
        },
        UiRole {
            name: "vector",
            canvas: light.vectors,
            text: Some([Rgb(0xbc, 0x39, 0x08), dark.vectors]),
            deep: Some(Rgb(0x8a, 0x2c, 0x05)),
        },
        UiRole {
            name: "curve",
            canvas: light.curve,
            text: Some([light.curve, dark.curve]),
            deep: None,
        },
        UiRole {
            name: "construction",
            canvas: light.construction,
            text: Some([Rgb(0x73, 0x40, 0xd0), dark.construction]),
            deep: None,
        },
        UiRole {
            name: "polygon",
            canvas: light.polygon,
            text: None,
            deep: None,
        },
    ]
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_theme_uses_the_ui_colours() {
        let p = Theme::Light.palette();
        let got = [
            p.points.to_hex(),
            p.vectors.to_hex(),
            p.polygon.to_hex(),
            p.curve.to_hex(),
            p.construction.to_hex(),
        ];
        assert_eq!(
            got,
            ["#1f6feb", "#d9480f", "#8c959f", "#cf222e", "#8250df"],
            "light palette {got:?}"
        );
        assert_eq!(Theme::default(), Theme::Light, "light is the default");
    }
}
