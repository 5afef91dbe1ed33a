//! Which part of the logical plane a picture shows, and the map from it to pixels.

use crate::Point;

/// The default view of the logical plane: 0..1000 × 0..700, as in the app.
pub(crate) const DEFAULT_WIDTH: f64 = 1000.0;
/// Height of the default view.
pub(crate) const DEFAULT_HEIGHT: f64 = 700.0;

/// Space around the content of a fitted view, as a fraction of its size on each side.
const FIT_MARGIN: f64 = 0.05;

/// A rectangle of the logical plane (y up) mapped onto a pixel image (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct View {
    /// Logical x at the left edge.
    pub(crate) left: f64,
    /// Logical y at the bottom edge.
    pub(crate) bottom: f64,
    /// Logical width; the height is `width · 0.7`.
    pub(crate) width: f64,
    /// Pixels per logical unit.
    pub(crate) zoom: f64,
}

impl View {
    /// The view of a picture `width_px` pixels wide that shows every point.
    ///
    /// The rule: when every point lies in the default view 0..1000 × 0..700,
    /// that view is shown exactly, so pictures of the same plane line up.
    /// Otherwise the view is the box around the default view and all the
    /// points, grown by 5 % on each side and then widened or heightened
    /// (about its centre) to the 10 : 7 shape of the image. The default view
    /// therefore always stays in the picture, and nothing is ever cut off.
    pub(crate) fn fit<'a>(points: impl IntoIterator<Item = &'a Point>, width_px: f64) -> Self {
        let (mut x0, mut y0, mut x1, mut y1) = (0.0, 0.0, DEFAULT_WIDTH, DEFAULT_HEIGHT);
        for p in points {
            x0 = p.x.min(x0);
            y0 = p.y.min(y0);
            x1 = p.x.max(x1);
            y1 = p.y.max(y1);
        }
        let outside = x0 < 0.0 || y0 < 0.0 || x1 > DEFAULT_WIDTH || y1 > DEFAULT_HEIGHT;
        if !outside {
            return Self {
                left: 0.0,
                bottom: 0.0,
                width: DEFAULT_WIDTH,
                zoom: width_px / DEFAULT_WIDTH,
            };
        }
        let (mx, my) = ((x1 - x0) * FIT_MARGIN, (y1 - y0) * FIT_MARGIN);
        let (x0, y0, x1, y1) = (x0 - mx, y0 - my, x1 + mx, y1 + my);
        let aspect = DEFAULT_HEIGHT / DEFAULT_WIDTH;
        let width = (x1 - x0).max((y1 - y0) / aspect);
        let (cx, cy) = (x0 + (x1 - x0) / 2.0, y0 + (y1 - y0) / 2.0);
        Self {
            left: cx - width / 2.0,
            bottom: cy - width * aspect / 2.0,
            width,
            zoom: width_px / width,
        }
    }

    /// Logical height.
    pub(crate) fn height(&self) -> f64 {
        self.width * DEFAULT_HEIGHT / DEFAULT_WIDTH
    }

    /// Pixel position of a logical point (y flipped).
    pub(crate) fn pixel(&self, p: Point) -> (f32, f32) {
        let x = (p.x - self.left) * self.zoom;
        let y = (self.bottom + self.height() - p.y) * self.zoom;
        (x as f32, y as f32)
    }

    /// The spacing of grid lines: 50 units, or a coarser 50 · (2, 5, 10, 20, …)
    /// when the view is so wide that 50 would give more than 40 lines across.
    pub(crate) fn grid_step(&self) -> f64 {
        let mut step = 50.0;
        let factors = [2.0, 2.5, 2.0];
        let mut i = 0;
        while self.width / step > 40.0 && step.is_finite() {
            step *= factors[i % 3];
            i += 1;
        }
        step
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_inside_keep_the_default_view() {
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(1000.0, 700.0),
            Point::new(3.0, 5.0),
        ];
        let v = View::fit(&pts, 2000.0);
        assert_eq!(
            (v.left, v.bottom, v.width, v.zoom),
            (0.0, 0.0, 1000.0, 2.0),
            "view {v:?}"
        );
        assert_eq!(
            v.pixel(Point::new(0.0, 0.0)),
            (0.0, 1400.0),
            "origin at bottom left"
        );
        assert_eq!(v.grid_step(), 50.0, "default grid");
    }

    #[test]
    fn a_point_outside_widens_the_view_and_keeps_the_shape() {
        let pts = [Point::new(-500.0, 100.0), Point::new(900.0, 1200.0)];
        let v = View::fit(&pts, 1000.0);
        for p in pts.iter().chain(&[Point::new(1000.0, 0.0)]) {
            let (x, y) = v.pixel(*p);
            assert!(
                (0.0..=1000.0).contains(&x) && (0.0..=700.0).contains(&y),
                "{p:?} maps to ({x}, {y}) outside the image, view {v:?}"
            );
        }
        let (x, _) = v.pixel(Point::new(-500.0, 100.0));
        assert!(x > 10.0, "a margin is left, x = {x}");
        assert!(
            (v.height() / v.width - 0.7).abs() < 1e-12,
            "10:7, view {v:?}"
        );
    }

    #[test]
    fn grid_gets_coarser_for_huge_views() {
        let pts = [Point::new(-1e6, -1e6), Point::new(1e6, 1e6)];
        let v = View::fit(&pts, 1000.0);
        let lines = v.width / v.grid_step();
        assert!(
            (10.0..=40.0).contains(&lines),
            "{lines} lines, step {}",
            v.grid_step()
        );
    }
}
