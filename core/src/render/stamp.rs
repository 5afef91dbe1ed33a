//! Pre-rasterised shapes (dots, markers, glyphs) blended onto the picture by hand.
//!
//! tiny-skia blends every anti-aliased run of a path through its pipeline,
//! which costs far more than the pixels themselves for thousands of small
//! shapes (a 200-point Coons curve at Δt = 0.01 has 20 000 sample dots). So
//! each shape is filled once into a small coverage mask, in a few sub-pixel
//! offsets (a quarter pixel apart), and copied onto the picture with a plain
//! "colour over" blend.

use tiny_skia::{FillRule, Mask, Path, PathBuilder, Pixmap, Transform};

use super::palette::Rgb;

/// Sub-pixel offsets per axis: positions are rounded to a quarter pixel.
pub(crate) const SUBPIXELS: usize = 4;

/// A coverage mask and where its origin (the shape's anchor) lies in it.
#[derive(Clone)]
pub(crate) struct Coverage {
    mask: Mask,
    origin: (i32, i32),
}

impl Coverage {
    /// Fills the paths that `shape(x, y)` makes around the anchor `(x, y)`
    /// into a mask big enough for `bounds` = (left, top, right, bottom)
    /// relative to the anchor, with the anchor shifted by `offset` (a
    /// sub-pixel amount). `None` when the mask would be empty or huge.
    pub(crate) fn new(
        bounds: (f32, f32, f32, f32),
        offset: (f32, f32),
        shape: impl Fn(f32, f32) -> Vec<Path>,
    ) -> Option<Self> {
        let (l, t, r, b) = bounds;
        let origin = ((-l).ceil() as i32 + 1, (-t).ceil() as i32 + 1);
        let w = (origin.0 as f32 + r).ceil() as u32 + 2;
        let h = (origin.1 as f32 + b).ceil() as u32 + 2;
        if w > 4096 || h > 4096 {
            return None;
        }
        let mut mask = Mask::new(w, h)?;
        let paths = shape(origin.0 as f32 + offset.0, origin.1 as f32 + offset.1);
        for path in &paths {
            mask.fill_path(path, FillRule::Winding, true, Transform::identity());
        }
        (!paths.is_empty()).then_some(Self { mask, origin })
    }

    /// Blends `color` through this mask with its origin at pixel `(x, y)`,
    /// clipped to the picture.
    pub(crate) fn blend(&self, pixmap: &mut Pixmap, (x, y): (i64, i64), color: Rgb) {
        let (mw, mh) = (i64::from(self.mask.width()), i64::from(self.mask.height()));
        let (pw, ph) = (i64::from(pixmap.width()), i64::from(pixmap.height()));
        let left = x.saturating_sub(i64::from(self.origin.0));
        let top = y.saturating_sub(i64::from(self.origin.1));
        let (x0, x1) = (left.max(0), left.saturating_add(mw).min(pw));
        let (y0, y1) = (top.max(0), top.saturating_add(mh).min(ph));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let src = [color.0, color.1, color.2, 255].map(u32::from);
        let coverage = self.mask.data();
        let data = pixmap.data_mut();
        let (cols, mw) = ((x1 - x0) as usize, mw as usize);
        for py in y0..y1 {
            let m = (py - top) as usize * mw + (x0 - left) as usize;
            let p = (py * pw + x0) as usize * 4;
            let (Some(mrow), Some(prow)) =
                (coverage.get(m..m + cols), data.get_mut(p..p + cols * 4))
            else {
                continue;
            };
            for (&a, pixel) in mrow.iter().zip(prow.chunks_exact_mut(4)) {
                if a != 0 {
                    over(pixel, src, u32::from(a));
                }
            }
        }
    }

    /// Raises `layer` (a `width × height` coverage buffer) to this mask's
    /// coverage with its origin at pixel `(x, y)`; returns the touched box.
    pub(crate) fn max_into(
        &self,
        layer: &mut [u8],
        width: usize,
        height: usize,
        (x, y): (i64, i64),
    ) -> Option<(usize, usize, usize, usize)> {
        let (mw, mh) = (i64::from(self.mask.width()), i64::from(self.mask.height()));
        let left = x.saturating_sub(i64::from(self.origin.0));
        let top = y.saturating_sub(i64::from(self.origin.1));
        let (x0, x1) = (left.max(0), left.saturating_add(mw).min(width as i64));
        let (y0, y1) = (top.max(0), top.saturating_add(mh).min(height as i64));
        if x0 >= x1 || y0 >= y1 || layer.len() < width * height {
            return None;
        }
        let coverage = self.mask.data();
        let cols = (x1 - x0) as usize;
        for py in y0..y1 {
            let m = ((py - top) * mw + (x0 - left)) as usize;
            let l = py as usize * width + x0 as usize;
            let (Some(mrow), Some(lrow)) = (coverage.get(m..m + cols), layer.get_mut(l..l + cols))
            else {
                continue;
            };
            for (cell, &c) in lrow.iter_mut().zip(mrow) {
                *cell = (*cell).max(c);
            }
        }
        Some((x0 as usize, y0 as usize, x1 as usize, y1 as usize))
    }
}

/// Premultiplied "source over" of an opaque colour `src` with coverage `a`
/// (0–255) onto one RGBA pixel.
#[inline(always)]
pub(crate) fn over(pixel: &mut [u8], src: [u32; 4], a: u32) {
    if a >= 255 {
        for (d, s) in pixel.iter_mut().zip(src) {
            *d = s as u8;
        }
        return;
    }
    for (d, s) in pixel.iter_mut().zip(src) {
        let v = s * a + u32::from(*d) * (255 - a) + 128;
        *d = ((v + (v >> 8)) >> 8) as u8;
    }
}

/// One shape rasterised at every quarter-pixel offset.
pub(crate) struct Stamp {
    variants: Vec<Coverage>,
}

impl Stamp {
    /// A stamp of the shape that `shape(pb, cx, cy)` adds around `(cx, cy)`,
    /// lying within `radius` of it. `None` when the shape is empty.
    pub(crate) fn new(radius: f32, shape: impl Fn(&mut PathBuilder, f32, f32)) -> Option<Self> {
        let bounds = (-radius, -radius, radius, radius);
        let step = 1.0 / SUBPIXELS as f32;
        let mut variants = Vec::with_capacity(SUBPIXELS * SUBPIXELS);
        for j in 0..SUBPIXELS {
            for i in 0..SUBPIXELS {
                let offset = (i as f32 * step, j as f32 * step);
                let one = |x, y| {
                    let mut pb = PathBuilder::new();
                    shape(&mut pb, x, y);
                    pb.finish().into_iter().collect()
                };
                variants.push(Coverage::new(bounds, offset, one)?);
            }
        }
        Some(Self { variants })
    }

    /// The variant for centre `(x, y)` (pixels) and the whole pixel its origin goes to.
    pub(crate) fn at(&self, (x, y): (f32, f32)) -> Option<(&Coverage, (i64, i64))> {
        let (ix, i) = split(x);
        let (iy, j) = split(y);
        self.variants.get(j * SUBPIXELS + i).map(|v| (v, (ix, iy)))
    }

    /// Blends the shape in `color` centred at pixel position `(x, y)`.
    pub(crate) fn draw(&self, pixmap: &mut Pixmap, at: (f32, f32), color: Rgb) {
        if let Some((v, pixel)) = self.at(at) {
            v.blend(pixmap, pixel, color);
        }
    }
}

/// Splits a pixel coordinate into its whole pixel and the nearest quarter.
pub(crate) fn split(v: f32) -> (i64, usize) {
    let q = (f64::from(v) * SUBPIXELS as f64).round() as i64;
    (
        q.div_euclid(SUBPIXELS as i64),
        q.rem_euclid(SUBPIXELS as i64) as usize,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn disc(r: f32) -> Stamp {
        Stamp::new(r, |pb, x, y| pb.push_circle(x, y, r)).expect("a disc")
    }

    #[test]
    fn split_rounds_to_the_nearest_quarter() {
        assert_eq!(split(3.0), (3, 0), "whole");
        assert_eq!(split(3.3), (3, 1), "3.3 -> 3 + 1/4");
        assert_eq!(split(3.9), (4, 0), "3.9 -> 4");
        assert_eq!(split(-0.3), (-1, 3), "-0.3 -> -1 + 3/4");
    }

    #[test]
    fn a_stamped_disc_matches_a_filled_disc() {
        let (w, h) = (40, 30);
        let mut stamped = Pixmap::new(w, h).expect("pixmap");
        stamped.fill(tiny_skia::Color::WHITE);
        let mut filled = stamped.clone();
        let color = Rgb(0x1f, 0x6f, 0xeb);
        disc(6.0).draw(&mut stamped, (20.25, 14.5), color);
        let mut paint = tiny_skia::Paint::default();
        paint.set_color(color.to_skia());
        let path = PathBuilder::from_circle(20.25, 14.5, 6.0).expect("circle");
        filled.fill_path(
            &path,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        let worst = stamped
            .data()
            .iter()
            .zip(filled.data())
            .map(|(a, b)| a.abs_diff(*b))
            .max();
        assert!(worst <= Some(3), "largest channel difference {worst:?}");
    }

    #[test]
    fn stamps_at_the_edges_are_clipped() {
        let mut p = Pixmap::new(10, 10).expect("pixmap");
        let d = disc(4.0);
        for at in [(-2.0, -2.0), (9.5, 9.5), (-100.0, 5.0), (5.0, 1e6)] {
            d.draw(&mut p, at, Rgb(0, 0, 0));
        }
        assert!(p.data()[3] > 0, "the corner disc covered pixel (0, 0)");
    }
}
