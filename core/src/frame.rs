//! The moving frame of a curve at one point: which way it runs, which way it bends, and how much.
//!
//! With `C′` and `C″` the first and second derivatives with respect to t, in the canvas plane
//! (y up):
//!
//! - the unit tangent `T = C′ / |C′|`, and the unit normal `N`, `T` turned a quarter to the left
//!   (`N = (−T_y, T_x)`);
//! - the signed curvature `κ = (x′y″ − y′x″) / |C′|³`: positive where the curve turns left
//!   (counter-clockwise), negative where it turns right, zero where it is straight for an
//!   instant (an inflection) or along a line;
//! - the osculating circle, the circle that hugs the curve best there: radius `1/|κ|`, centre
//!   `C + N/κ`.
//!
//! Where the curve stops (`C′ = 0`: a cusp, or a Bézier whose end points are repeated) it has
//! no direction, and there is no frame. Curvature does not depend on the parametrisation, so a
//! Coons arc and the Bézier arc of the same curve give the same κ at the same point.

use crate::{Point, Vec2};

/// The frame at one point of a curve (see the module `frame`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Frame {
    /// The unit tangent, the direction of increasing t.
    pub tangent: Vec2,
    /// The unit normal, the tangent turned a quarter to the left.
    pub normal: Vec2,
    /// The signed curvature, in 1 / canvas units: positive turning left.
    pub curvature: f64,
    /// The osculating circle, `None` where the curve is straight (κ = 0).
    pub circle: Option<Osculating>,
}

/// The osculating circle at a point of the curve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Osculating {
    /// Its centre, on the normal at `1/κ` from the point.
    pub centre: Point,
    /// Its radius, the radius of curvature `1/|κ|`.
    pub radius: f64,
}

/// The frame at `point` from the derivatives there; `size` is how large the curve is (the extent
/// of its points), below which a speed counts as a stop and above which a radius counts as
/// straight. `None` where the curve stops.
pub(crate) fn frame(point: Point, d1: Vec2, d2: Vec2, size: f64) -> Option<Frame> {
    let speed = d1.length();
    let size = if size.is_finite() && size > 0.0 {
        size
    } else {
        1.0
    };
    if speed.is_nan() || speed <= 1e-12 * size || !d2.x.is_finite() || !d2.y.is_finite() {
        return None;
    }
    let tangent = Vec2::new(d1.x / speed, d1.y / speed);
    let normal = Vec2::new(-tangent.y, tangent.x);
    // (x′y″ − y′x″)/|C′|³ = (T × C″)/|C′|²: the unit tangent keeps the cross product in range.
    let curvature = (tangent.x * d2.y - tangent.y * d2.x) / (speed * speed);
    // A radius a trillion times the curve's size is a straight line, drawn as none.
    let circle = (curvature.abs() * size > 1e-12).then(|| Osculating {
        centre: point + normal * (1.0 / curvature),
        radius: 1.0 / curvature.abs(),
    });
    Some(Frame {
        tangent,
        normal,
        curvature,
        circle,
    })
}

#[cfg(test)]
mod tests {
    use crate::{Curve, CurveKind, Point};

    fn curve(kind: CurveKind, coords: &[(f64, f64)]) -> Curve {
        let placed: Vec<Point> = coords.iter().map(|&(x, y)| Point::new(x, y)).collect();
        Curve::new(kind, &placed).expect("a curve")
    }

    #[test]
    fn a_parabola_bends_as_its_closed_form_says() {
        // B(t) = (2t − 1, (2t − 1)²): the parabola y = x², κ = 2 / (1 + 4x²)^(3/2), turning left.
        let c = curve(CurveKind::Bezier2, &[(-1.0, 1.0), (0.0, -1.0), (1.0, 1.0)]);
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let f = c
                .frame(0, t)
                .expect("a t in range")
                .expect("a moving point");
            let x = 2.0 * t - 1.0;
            let want = 2.0 / (1.0 + 4.0 * x * x).powf(1.5);
            assert!(
                (f.curvature - want).abs() <= 1e-14 * want,
                "t = {t}: {} vs {want}",
                f.curvature
            );
            let o = f.circle.expect("a bending curve");
            assert!((o.radius - 1.0 / want).abs() <= 1e-13 / want, "t = {t}");
            // The centre is on the normal, on the inner side: above the parabola.
            let p = c.point(0, t).expect("a point");
            assert!(
                o.centre.y > p.y,
                "t = {t}: centre {:?} below {p:?}",
                o.centre
            );
        }
        // At the vertex the circle of curvature has radius ½ and its centre at (0, ½).
        let o = c
            .frame(0, 0.5)
            .expect("in range")
            .expect("moving")
            .circle
            .expect("bending");
        assert!(
            (o.centre - Point::new(0.0, 0.5)).length() < 1e-15,
            "{:?}",
            o.centre
        );
    }

    #[test]
    fn turning_right_is_negative_and_a_line_is_straight() {
        // The same parabola upside down, walked left to right: it turns right.
        let c = curve(CurveKind::Bezier2, &[(-1.0, -1.0), (0.0, 1.0), (1.0, -1.0)]);
        let f = c.frame(0, 0.5).expect("in range").expect("moving");
        assert!((f.curvature + 2.0).abs() < 1e-14, "{}", f.curvature);
        let line = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)],
        );
        let f = line.frame(0, 0.3).expect("in range").expect("moving");
        assert_eq!(f.curvature, 0.0);
        assert_eq!(f.circle, None, "a line has no osculating circle");
        let r = std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (f.tangent.x - r).abs() < 1e-15 && (f.normal.x + r).abs() < 1e-15,
            "{f:?}"
        );
    }

    #[test]
    fn a_stop_has_no_frame() {
        // The first two control points coincide: B′(0) = 0.
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (0.0, 0.0), (5.0, 9.0), (9.0, 0.0)],
        );
        assert_eq!(c.frame(0, 0.0).expect("in range"), None);
        assert!(c.frame(0, 0.5).expect("in range").is_some());
    }

    #[test]
    fn curvature_is_the_same_in_every_parametrisation_of_a_curve() {
        // A Coons arc and its cubic Bézier are one curve at one t: the same κ.
        let pts = [(0.0, 0.0), (100.0, 300.0), (400.0, 320.0), (500.0, 0.0)];
        let coons = curve(CurveKind::Coons4, &pts);
        let b = coons.arc_bezier(0).expect("one arc");
        let coords: Vec<(f64, f64)> = b.iter().map(|p| (p.x, p.y)).collect();
        let bezier = curve(CurveKind::Bezier3, &coords);
        for k in 0..=10 {
            let t = f64::from(k) / 10.0;
            let a = coons
                .frame(0, t)
                .expect("in range")
                .expect("moving")
                .curvature;
            let b = bezier
                .frame(0, t)
                .expect("in range")
                .expect("moving")
                .curvature;
            assert!((a - b).abs() <= 1e-12 * a.abs(), "t = {t}: {a} vs {b}");
        }
    }
}
