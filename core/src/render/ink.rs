//! A coverage layer for round-capped lines and dots in one colour, blended once.
//!
//! Lines are drawn by distance: a pixel whose centre lies `d` pixels from
//! the segment, for a line of half-width `r`, gets coverage
//! `clamp(r + ½ − d, 0, 1)`, the usual approximation of a box-filtered edge.
//! Overlapping pieces keep the larger coverage, so joints, round caps and
//! dots on the line merge without dark seams. This is much faster than
//! tiny-skia's stroker for a curve of 20 000 samples at 4×, whose outline
//! would have hundreds of thousands of anti-aliased edge runs.

use tiny_skia::Pixmap;

use super::palette::Rgb;
use super::stamp::Coverage;

/// Longer segments are cut into pieces this long (pixels), so each piece's
/// bounding box stays close to the line.
const PIECE: f32 = 16.0;

/// Coverage (0–255) for the whole picture, with the box that was touched.
pub(crate) struct Ink {
    width: usize,
    height: usize,
    data: Vec<u8>,
    /// Touched pixels: x0, y0, x1, y1 (exclusive ends); empty when x0 >= x1.
    dirty: (usize, usize, usize, usize),
}

impl Ink {
    /// An empty layer the size of `pixmap`.
    pub(crate) fn for_pixmap(pixmap: &Pixmap) -> Self {
        let (width, height) = (pixmap.width() as usize, pixmap.height() as usize);
        Self {
            width,
            height,
            data: vec![0; width * height],
            dirty: (width, height, 0, 0),
        }
    }

    /// Pixel range `[lo, hi)` covering `lo_f ..= hi_f`, clipped to `0..n`.
    fn span(lo: f32, hi: f32, n: usize) -> (usize, usize) {
        let lo = lo.floor().max(0.0) as usize;
        let hi = (hi.ceil().max(0.0) as usize).min(n);
        (lo.min(hi), hi)
    }

    fn touch(&mut self, x0: usize, y0: usize, x1: usize, y1: usize) {
        let d = &mut self.dirty;
        *d = (d.0.min(x0), d.1.min(y0), d.2.max(x1), d.3.max(y1));
    }

    /// A straight line from `a` to `b` with round caps, `width` pixels wide.
    pub(crate) fn segment(&mut self, a: (f32, f32), b: (f32, f32), width: f32) {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        if !len.is_finite() || !width.is_finite() || width <= 0.0 {
            return;
        }
        // The view keeps every point inside the picture, so `len` is at most
        // its diagonal and the piece count stays small.
        let pieces = (len / PIECE).ceil().clamp(1.0, 1e6) as usize;
        let at = |k: usize| {
            let f = k as f32 / pieces as f32;
            (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f)
        };
        for k in 0..pieces {
            self.capsule(at(k), at(k + 1), width / 2.0);
        }
    }

    /// A dot of radius `r` at `c`.
    pub(crate) fn dot(&mut self, c: (f32, f32), r: f32) {
        if r.is_finite() && r > 0.0 {
            self.capsule(c, c, r);
        }
    }

    /// Every pixel within `r` of the segment `a b`, anti-aliased.
    fn capsule(&mut self, a: (f32, f32), b: (f32, f32), r: f32) {
        let reach = r + 1.0;
        let (x0, x1) = Self::span(a.0.min(b.0) - reach, a.0.max(b.0) + reach, self.width);
        let (y0, y1) = Self::span(a.1.min(b.1) - reach, a.1.max(b.1) + reach, self.height);
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let outer = (r + 0.5) * (r + 0.5);
        for py in y0..y1 {
            let cy = py as f32 + 0.5;
            let row = &mut self.data[py * self.width..(py + 1) * self.width];
            for (px, cell) in row.iter_mut().enumerate().take(x1).skip(x0) {
                let cx = px as f32 + 0.5;
                let t = if l2 > 0.0 {
                    (((cx - a.0) * dx + (cy - a.1) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (ex, ey) = (cx - a.0 - t * dx, cy - a.1 - t * dy);
                let d2 = ex * ex + ey * ey;
                if d2 >= outer {
                    continue;
                }
                let cover = (r + 0.5 - d2.sqrt()).clamp(0.0, 1.0);
                let v = (cover * 255.0 + 0.5) as u8;
                *cell = (*cell).max(v);
            }
        }
        self.touch(x0, y0, x1, y1);
    }

    /// A dashed polyline: `dash` = (on, off) lengths in pixels, the pattern
    /// running on across corners as a pen would draw it.
    pub(crate) fn dashed(&mut self, points: &[(f32, f32)], width: f32, dash: (f32, f32)) {
        let period = dash.0 + dash.1;
        if !(period.is_finite() && dash.0 > 0.0 && dash.1 >= 0.0) {
            return;
        }
        let mut phase = 0.0f32;
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            if !(len.is_finite() && len > 0.0) {
                continue;
            }
            let along = |s: f32| (a.0 + (b.0 - a.0) * s / len, a.1 + (b.1 - a.1) * s / len);
            let mut s = -phase;
            while s < len {
                let (on0, on1) = (s.max(0.0), (s + dash.0).min(len));
                if on1 > on0 {
                    self.segment(along(on0), along(on1), width);
                }
                s += period;
            }
            phase = (phase + len) % period;
        }
    }

    /// Adds a pre-rasterised shape centred at `at`.
    pub(crate) fn stamp(&mut self, coverage: &Coverage, at: (i64, i64)) {
        if let Some((x0, y0, x1, y1)) =
            coverage.max_into(&mut self.data, self.width, self.height, at)
        {
            self.touch(x0, y0, x1, y1);
        }
    }

    /// Blends `color` through the layer onto `pixmap` and clears the layer.
    pub(crate) fn flush(&mut self, pixmap: &mut Pixmap, color: Rgb) {
        let (x0, y0, x1, y1) = self.dirty;
        self.dirty = (self.width, self.height, 0, 0);
        if x0 >= x1 || y0 >= y1 || pixmap.width() as usize != self.width {
            return;
        }
        let src = [color.0, color.1, color.2, 255].map(u32::from);
        let data = pixmap.data_mut();
        for y in y0..y1 {
            let (from, to) = (y * self.width + x0, y * self.width + x1);
            let (Some(cover), Some(pixels)) =
                (self.data.get_mut(from..to), data.get_mut(from * 4..to * 4))
            else {
                continue;
            };
            // Most of a line layer is empty: skip it eight pixels at a time.
            for (cover8, pixels8) in cover.chunks_mut(8).zip(pixels.chunks_mut(32)) {
                if cover8.iter().all(|&a| a == 0) {
                    continue;
                }
                for (a, pixel) in cover8.iter_mut().zip(pixels8.chunks_exact_mut(4)) {
                    if *a != 0 {
                        super::stamp::over(pixel, src, u32::from(std::mem::take(a)));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ink(w: u32, h: u32) -> (Pixmap, Ink) {
        let mut p = Pixmap::new(w, h).expect("pixmap");
        p.fill(tiny_skia::Color::WHITE);
        let ink = Ink::for_pixmap(&p);
        (p, ink)
    }

    #[test]
    fn a_horizontal_line_covers_its_width() {
        let (mut p, mut ink) = ink(20, 10);
        ink.segment((2.0, 5.0), (18.0, 5.0), 2.0);
        let column: Vec<u8> = (0..10).map(|y| ink.data[y * 20 + 10]).collect();
        assert_eq!(
            column,
            [0, 0, 0, 0, 255, 255, 0, 0, 0, 0],
            "coverage down x = 10"
        );
        ink.flush(&mut p, Rgb(0, 0, 0));
        let px = |x: usize, y: usize| p.data()[(y * 20 + x) * 4];
        assert_eq!(
            (px(10, 4), px(10, 3), px(0, 5)),
            (0, 255, 255),
            "black line on white"
        );
        assert!(ink.data.iter().all(|&c| c == 0), "flush clears the layer");
    }

    #[test]
    fn a_dot_has_round_anti_aliased_edges() {
        let (_, mut ink) = ink(20, 20);
        ink.dot((10.5, 10.5), 4.0);
        let at = |x: usize, y: usize| ink.data[y * 20 + x];
        assert_eq!(at(10, 10), 255, "centre");
        assert_eq!(at(15, 10), 0, "5 px out: outside");
        assert_eq!(at(14, 10), 128, "4 px out: the rim, half covered");
        let corner = at(13, 13); // 4.24 px out
        assert!(
            (40..100).contains(&corner),
            "partly covered corner {corner}"
        );
    }

    #[test]
    fn dashes_leave_gaps_and_continue_round_corners() {
        let (_, mut ink) = ink(60, 20);
        ink.dashed(&[(0.0, 10.5), (30.0, 10.5), (58.0, 10.5)], 1.0, (4.0, 4.0));
        let row: Vec<bool> = (0..60).map(|x| ink.data[10 * 60 + x] > 128).collect();
        let runs = row.windows(2).filter(|w| w[0] && !w[1]).count();
        assert!((6..=8).contains(&runs), "{runs} dashes in {row:?}");
    }

    #[test]
    fn lines_far_outside_are_clipped_without_panicking() {
        let (mut p, mut ink) = ink(10, 10);
        ink.segment((-1e6, -1e6), (1e6, 1e6), 3.0);
        ink.segment((f32::NAN, 0.0), (5.0, 5.0), 3.0);
        ink.dot((-50.0, 5.0), 2.0);
        ink.flush(&mut p, Rgb(0, 0, 0));
        assert_eq!(
            p.data()[(5 * 10 + 5) * 4],
            0,
            "the diagonal crosses the middle"
        );
    }
}
