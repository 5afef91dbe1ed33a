//! Labels and the caption: glyph outlines of the bundled `DejaVu Sans` subset, filled by tiny-skia.
//!
//! tiny-skia draws no text, so each glyph's outline is read with `ttf-parser`
//! and filled by tiny-skia into a coverage mask (once per size and quarter-pixel
//! offset), then blended onto the picture. A halo (the background colour,
//! stroked around the letters) keeps labels legible where they cross a line.

use std::collections::HashMap;

use tiny_skia::{LineJoin, Path, PathBuilder, Pixmap, Stroke, Transform};

use super::palette::Rgb;
use super::stamp::{split, Coverage, SUBPIXELS};

/// `DejaVu Sans` reduced to Latin-1 and a few symbols (see `assets/DejaVuSans-LICENSE.txt`).
const FONT_DATA: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");

/// Height of capitals and digits, as a fraction of the font size (`DejaVu Sans`: 1493/2048).
pub(crate) const CAP_HEIGHT: f32 = 0.729;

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

/// A glyph at one size and sub-pixel offset: its halo and its letter coverage.
type GlyphCoverage = Option<(Coverage, Coverage)>;

/// The bundled font with caches of glyph outlines (font units, y up) and of
/// rasterised glyphs.
pub(crate) struct Font {
    face: ttf_parser::Face<'static>,
    units_per_em: f32,
    glyphs: HashMap<char, Option<(Option<Path>, f32)>>,
    /// Keyed by character, size and halo width (as bits), sub-pixel x and y.
    raster: HashMap<(char, u32, u32, usize, usize), GlyphCoverage>,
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
            raster: HashMap::new(),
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

    /// The left end of the baseline of a label.
    fn origin(&mut self, label: &Label) -> (f32, f32) {
        let cap = CAP_HEIGHT * label.size;
        match label.anchor {
            Anchor::TopCenter(x, y) => (x - self.width(&label.text, label.size) / 2.0, y + cap),
            Anchor::Center(x, y) => (x - self.width(&label.text, label.size) / 2.0, y + cap / 2.0),
            Anchor::BaselineLeft(x, y) => (x, y),
        }
    }

    /// The glyphs of a label: character and pen position (pixels) of each.
    fn place(&mut self, label: &Label) -> Vec<(char, (f32, f32))> {
        let scale = label.size / self.units_per_em;
        let (mut pen, baseline) = self.origin(label);
        let mut out = Vec::with_capacity(label.text.len());
        for c in label.text.chars() {
            let Some((_, advance)) = self.glyph(c) else {
                continue;
            };
            let advance = *advance;
            out.push((c, (pen, baseline)));
            pen += advance * scale;
        }
        out
    }

    /// The halo and letter coverage of `c` at `size` with its pen at the
    /// sub-pixel offset (`i`, `j`) quarters; `None` for blank glyphs.
    fn raster(
        &mut self,
        c: char,
        size: f32,
        halo: f32,
        (i, j): (usize, usize),
    ) -> Option<&(Coverage, Coverage)> {
        let key = (c, size.to_bits(), halo.to_bits(), i, j);
        if !self.raster.contains_key(&key) {
            let scale = size / self.units_per_em;
            let outline = self.glyph(c).and_then(|g| g.0.clone());
            let entry = outline.and_then(|outline| {
                let b = outline.bounds();
                let pad = halo / 2.0 + 1.0;
                let bounds = (
                    b.left() * scale - pad,
                    -b.bottom() * scale - pad,
                    b.right() * scale + pad,
                    -b.top() * scale + pad,
                );
                let step = 1.0 / SUBPIXELS as f32;
                let offset = (i as f32 * step, j as f32 * step);
                let at = |x, y| Transform::from_row(scale, 0.0, 0.0, -scale, x, y);
                let letter = |x, y| outline.clone().transform(at(x, y)).into_iter().collect();
                let stroke = Stroke {
                    width: halo,
                    line_join: LineJoin::Round,
                    ..Stroke::default()
                };
                let ring = |x, y| {
                    let fill = outline.clone().transform(at(x, y));
                    let rim = fill.as_ref().and_then(|p| p.stroke(&stroke, 1.0));
                    fill.into_iter().chain(rim).collect()
                };
                Some((
                    Coverage::new(bounds, offset, ring)?,
                    Coverage::new(bounds, offset, letter)?,
                ))
            });
            self.raster.insert(key, entry);
        }
        self.raster.get(&key)?.as_ref()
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
    let placed: Vec<_> = labels
        .iter()
        .map(|l| (font.place(l), l.size, l.color))
        .collect();
    for pass in [true, false] {
        for (glyphs, size, color) in &placed {
            for &(c, (x, y)) in glyphs {
                // Baselines snap to whole pixels; pens keep quarter pixels.
                let ((ix, i), iy) = (split(x), y.round() as i64);
                if let Some((ring, letter)) = font.raster(c, *size, halo_width, (i, 0)) {
                    let (coverage, color) = if pass { (ring, halo) } else { (letter, *color) };
                    coverage.blend(pixmap, (ix, iy), color);
                }
            }
        }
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
    fn blank_glyphs_have_no_coverage_and_letters_do() {
        let mut font = Font::bundled().expect("the committed font parses");
        assert!(
            font.raster(' ', 20.0, 4.0, (0, 0)).is_none(),
            "space draws nothing"
        );
        assert!(
            font.raster('P', 20.0, 4.0, (1, 2)).is_some(),
            "P has coverage"
        );
    }

    #[test]
    fn a_label_puts_its_letters_left_to_right() {
        let mut font = Font::bundled().expect("the committed font parses");
        let label = Label {
            text: "R12".into(),
            anchor: Anchor::TopCenter(100.0, 50.0),
            size: 20.0,
            color: Rgb(0, 0, 0),
        };
        let glyphs = font.place(&label);
        let xs: Vec<f32> = glyphs.iter().map(|g| g.1 .0).collect();
        assert!(xs.windows(2).all(|w| w[0] < w[1]), "pen positions {xs:?}");
        let mid = (xs[0] + font.width("R12", 20.0) / 2.0 - 100.0).abs();
        assert!(mid < 1e-3, "centred on the anchor, off by {mid}");
        assert!(
            (glyphs[0].1 .1 - (50.0 + 0.729 * 20.0)).abs() < 1e-3,
            "baseline {:?}",
            glyphs[0]
        );
    }
}
