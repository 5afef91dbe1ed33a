//! Labels and the caption: glyph outlines of the bundled `DejaVu Sans` subset, filled by tiny-skia.
//!
//! tiny-skia draws no text, so each glyph's outline is read with `ttf-parser`
//! and filled as an ordinary anti-aliased path. A halo (the background colour,
//! stroked around the letters) keeps labels legible where they cross a line.

use std::collections::HashMap;

use tiny_skia::{FillRule, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform};

use super::palette::Rgb;

/// `DejaVu Sans` reduced to Latin-1 and a few symbols (see `assets/DejaVuSans-LICENSE.txt`).
const FONT_DATA: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");

/// Height of capitals and digits, as a fraction of the font size (`DejaVu Sans`: 1493/2048).
const CAP_HEIGHT: f32 = 0.729;

/// Where a label sits relative to its anchor point (pixels).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Anchor {
    /// Centred horizontally, top of the capitals at the anchor.
    TopCenter(f32, f32),
    /// Centred on the anchor both ways.
    Center(f32, f32),
    /// Left end of the baseline at the anchor.
    BaselineLeft(f32, f32),
}

/// One piece of text to draw.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Label {
    /// The text.
    pub(crate) text: String,
    /// Where it goes.
    pub(crate) anchor: Anchor,
    /// Font size in pixels.
    pub(crate) size: f32,
    /// Colour of the letters.
    pub(crate) color: Rgb,
}

/// The bundled font with a cache of glyph outlines in font units (y up).
pub(crate) struct Font {
    face: ttf_parser::Face<'static>,
    units_per_em: f32,
    glyphs: HashMap<char, Option<(Option<Path>, f32)>>,
}

impl Font {
    /// Parses the bundled font; `None` only if the committed file is broken
    /// (a unit test guards against that), in which case pictures get no text.
    pub(crate) fn bundled() -> Option<Self> {
        let face = ttf_parser::Face::parse(FONT_DATA, 0).ok()?;
        let units_per_em = f32::from(face.units_per_em());
        (units_per_em > 0.0).then(|| Self {
            face,
            units_per_em,
            glyphs: HashMap::new(),
        })
    }

    /// The outline and advance (font units) of `c`, or of `?` when the
    /// subset lacks `c`; `None` if neither exists.
    fn glyph(&mut self, c: char) -> Option<&(Option<Path>, f32)> {
        if !self.glyphs.contains_key(&c) {
            let id = self
                .face
                .glyph_index(c)
                .or_else(|| self.face.glyph_index('?'));
            let entry = id.map(|id| {
                let mut outline = Outline(PathBuilder::new());
                self.face.outline_glyph(id, &mut outline);
                let advance = self.face.glyph_hor_advance(id).map_or(0.0, f32::from);
                (outline.0.finish(), advance)
            });
            self.glyphs.insert(c, entry);
        }
        self.glyphs.get(&c)?.as_ref()
    }

    /// Width of `text` at `size` pixels.
    pub(crate) fn width(&mut self, text: &str, size: f32) -> f32 {
        let scale = size / self.units_per_em;
        text.chars()
            .filter_map(|c| self.glyph(c).map(|g| g.1))
            .sum::<f32>()
            * scale
    }

    /// The outline of a label in pixel coordinates, `None` for blank text.
    pub(crate) fn layout(&mut self, label: &Label) -> Option<Path> {
        let scale = label.size / self.units_per_em;
        let cap = CAP_HEIGHT * label.size;
        let (mut pen, baseline) = match label.anchor {
            Anchor::TopCenter(x, y) => (x - self.width(&label.text, label.size) / 2.0, y + cap),
            Anchor::Center(x, y) => (x - self.width(&label.text, label.size) / 2.0, y + cap / 2.0),
            Anchor::BaselineLeft(x, y) => (x, y),
        };
        let mut builder = PathBuilder::new();
        for c in label.text.chars() {
            let Some((path, advance)) = self.glyph(c) else {
                continue;
            };
            let ts = Transform::from_row(scale, 0.0, 0.0, -scale, pen, baseline);
            if let Some(placed) = path.clone().and_then(|p| p.transform(ts)) {
                builder.push_path(&placed);
            }
            pen += advance * scale;
        }
        builder.finish()
    }
}

/// Draws labels: first every halo, then every set of letters, so no halo
/// covers the letters of a neighbouring label.
pub(crate) fn draw_labels(
    pixmap: &mut Pixmap,
    font: &mut Font,
    labels: &[Label],
    halo: Rgb,
    halo_width: f32,
) {
    let shaped: Vec<(Path, Rgb)> = labels
        .iter()
        .filter_map(|l| font.layout(l).map(|p| (p, l.color)))
        .collect();
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    paint.set_color(halo.to_skia());
    let stroke = Stroke {
        width: halo_width,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    for (path, _) in &shaped {
        pixmap.stroke_path(path, &paint, &stroke, Transform::identity(), None);
    }
    for (path, color) in &shaped {
        paint.set_color(color.to_skia());
        pixmap.fill_path(path, &paint, FillRule::Winding, Transform::identity(), None);
    }
}

/// Collects a glyph outline into a tiny-skia path.
struct Outline(PathBuilder);

impl ttf_parser::OutlineBuilder for Outline {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to(x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to(x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.0.quad_to(x1, y1, x, y);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.0.cubic_to(x1, y1, x2, y2, x, y);
    }
    fn close(&mut self) {
        self.0.close();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_font_has_the_labels_glyphs() {
        let mut font = Font::bundled().expect("the committed font parses");
        for c in "P0123456789VR, éΔ·–…".chars() {
            assert!(
                font.face.glyph_index(c).is_some(),
                "glyph for {c:?} missing"
            );
        }
        let w = font.width("P10", 20.0);
        assert!((20.0..40.0).contains(&w), "width of P10 at 20 px is {w}");
    }

    #[test]
    fn unknown_characters_fall_back_to_a_question_mark() {
        let mut font = Font::bundled().expect("the committed font parses");
        let (a, b) = (font.width("中", 20.0), font.width("?", 20.0));
        assert_eq!(a, b, "fallback width {a} vs ? width {b}");
    }

    #[test]
    fn blank_text_has_no_outline() {
        let mut font = Font::bundled().expect("the committed font parses");
        let label = Label {
            text: "  ".into(),
            anchor: Anchor::Center(10.0, 10.0),
            size: 12.0,
            color: Rgb(0, 0, 0),
        };
        assert!(font.layout(&label).is_none(), "spaces draw nothing");
    }
}
