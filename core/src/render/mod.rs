//! PNG export of a CurveLab picture, drawn from data with tiny-skia.
//!
//! The picture is the app's canvas: the logical plane 0..1000 × 0..700
//! (x right, y up) on an image of `1000·scale × 700·scale` pixels, with an
//! optional grid, the control points, Hermite vectors, the control polygon,
//! the curve through its samples, Coons R(j) points, labels and a caption.
//! When some point lies outside the default view, the view grows to show
//! everything (see [`Scene`] for the rule).

mod draw;
mod ink;
mod palette;
mod stamp;
mod text;
mod view;

pub use palette::{Palette, Rgb, Theme, UiRole, UI_ROLES};

use std::fmt;
use std::str::FromStr;

use crate::checked::checked_number;
use crate::{Code, CurveFamily, CurveKind, Error, ParseValueError, Point, Result, Sample};

/// The smallest accepted [`Scale`].
pub const MIN_SCALE: f32 = 0.25;
/// The largest accepted [`Scale`].
pub const MAX_SCALE: f32 = 8.0;

/// A validated image scale: pixels per logical unit, a finite number in
/// [`MIN_SCALE`] ..= [`MAX_SCALE`]. 1 gives 1000 × 700 pixels, 4 gives 4000 × 2800.
///
/// In JSON it is a plain number; deserializing validates it like [`Scale::new`].
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "f32", into = "f32")]
pub struct Scale(f32);

impl Scale {
    /// One pixel per unit: a picture of 1000 × 700 pixels.
    pub const ONE: Self = Self(1.0);
    /// The smallest scale, [`MIN_SCALE`].
    pub const MIN: Self = Self(MIN_SCALE);

    /// The scale `s` pixels per unit.
    ///
    /// # Errors
    /// [`Error::BadScale`] unless `s` is a finite number in 0.25 ..= 8.
    pub fn new(s: f32) -> Result<Self> {
        if s.is_finite() && (MIN_SCALE..=MAX_SCALE).contains(&s) {
            Ok(Self(s))
        } else {
            Err(Error::BadScale(s))
        }
    }

    /// The scale as a number.
    pub fn get(self) -> f32 {
        self.0
    }
}

checked_number!(Scale(f32), default Scale::ONE);

impl fmt::Display for Scale {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// A number as a person types it (surrounding spaces allowed).
impl FromStr for Scale {
    type Err = ParseValueError;
    fn from_str(text: &str) -> Result<Self, ParseValueError> {
        let s: f32 = text
            .trim()
            .parse()
            .map_err(|_| ParseValueError(format!("\"{text}\" is not a number")))?;
        Self::new(s).map_err(|e| ParseValueError(e.to_string()))
    }
}
/// Coordinates farther than this from the origin are refused: no picture of
/// them could show anything, and their arithmetic would lose all precision.
pub const MAX_RENDER_COORDINATE: f64 = 1e9;

/// What a picture shows: the data of one curve, as the app holds it.
///
/// The view is the default 0..1000 × 0..700 when every point (placed,
/// sample and R point) lies in it. Otherwise it is the box around the
/// default view and all points, grown by 5 % on each side and widened to the
/// 10 : 7 shape of the image, so nothing is cut off; line widths, dots and
/// text keep their size.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// What the picture is of: a curve of a type, or a sketch.
    pub kind: SceneKind,
    /// The placed points in placement order. Hermite reads them as
    /// P0, tip of V0, P1, tip of V1, …; Bézier and Coons as P0, P1, ….
    pub placed: Vec<Point>,
    /// The computed curve samples, arcs in order; the line is drawn through
    /// them in this order and broken where the arc index changes.
    pub samples: Vec<Sample>,
    /// Coons R(j) points (the arcs' start points), empty for other curves.
    pub r_points: Vec<Point>,
    /// What the app's canvas can show over the curve: the curvature comb, the moving frame.
    pub measures: Measures,
}

/// The curvature comb and the moving frame at one point, drawn over the curve when present.
/// They do not widen the view: a comb tooth or a circle that runs past the picture is cut off.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Measures {
    /// The curvature comb of the whole curve ([`Curve::comb`](crate::Curve::comb)).
    pub comb: Option<crate::Comb>,
    /// The point and its frame ([`Curve::frame`](crate::Curve::frame)): the tangent T, the
    /// normal N and the dashed osculating circle with its centre.
    pub frame: Option<(Point, crate::Frame)>,
}

/// What a [`Scene`] is a picture of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SceneKind {
    /// A curve of this type; its family decides how [`Scene::placed`] is read.
    Curve(CurveKind),
    /// A sketch: points without a curve type (a freehand answer, a plain list
    /// of `x,y`), drawn as the line through them in order. It has no placed
    /// points, vectors or R points of its own; its points are the samples.
    Sketch,
}

impl SceneKind {
    /// The curve type, `None` for a sketch.
    pub fn curve(self) -> Option<CurveKind> {
        match self {
            Self::Curve(kind) => Some(kind),
            Self::Sketch => None,
        }
    }

    /// The family of the curve type, `None` for a sketch.
    pub fn family(self) -> Option<CurveFamily> {
        self.curve().map(CurveKind::family)
    }
}

impl From<CurveKind> for SceneKind {
    fn from(kind: CurveKind) -> Self {
        Self::Curve(kind)
    }
}

impl Scene {
    /// The picture of a sketch: the line through `points` in order, as one arc
    /// whose samples are the points at t = 0, 1/(n−1), …, 1.
    pub fn sketch(points: &[Point]) -> Self {
        let last = points.len().saturating_sub(1).max(1) as f64;
        let samples = points
            .iter()
            .enumerate()
            .map(|(i, &point)| Sample {
                arc: 0,
                t: i as f64 / last,
                point,
            })
            .collect();
        Self {
            kind: SceneKind::Sketch,
            placed: Vec::new(),
            samples,
            r_points: Vec::new(),
            measures: Measures::default(),
        }
    }
}

/// How to draw a [`Scene`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Pixels per logical unit: 1 gives 1000 × 700 pixels, 4 gives
    /// 4000 × 2800. Line widths, dots and text grow with it.
    pub scale: Scale,
    /// A light grid every 50 units and the axes x = 0, y = 0.
    pub grid: bool,
    /// Labels P0, P1, …, V0, V1, … and R0, R1, … beside the points.
    pub indices: bool,
    /// A caption with the curve type and the counts, bottom left.
    pub caption: bool,
    /// Construction lines (Coons: the median from P(j+1) to the midpoint of
    /// P(j) P(j+2), on which R(j) lies one third of the way); other curve
    /// types have none.
    pub construction: bool,
    /// Light (default) or dark colours.
    pub theme: Theme,
    /// How thick lines, dots and text are relative to `scale`: 1 is the
    /// app's canvas; a small thumbnail reads better at 2 or 3. Clamped to
    /// 0.5 ..= 4; a value that is not a finite number counts as 1.
    pub weight: f32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            scale: Scale::ONE,
            grid: true,
            indices: true,
            caption: true,
            construction: false,
            theme: Theme::Light,
            weight: 1.0,
        }
    }
}

/// Draws `scene` and encodes it as PNG bytes (8-bit RGB).
///
/// # Errors
/// [`Error::Undrawable`] when a point, sample or R point has a coordinate that
/// is not finite or lies beyond [`MAX_RENDER_COORDINATE`]; [`Error::ImageEncoding`]
/// if the PNG encoder fails.
pub fn render_png(scene: &Scene, options: &RenderOptions) -> Result<Vec<u8>> {
    let pixmap = render_pixmap(scene, options)?;
    encode_rgb(&pixmap).map_err(|e| Error::ImageEncoding(e.to_string()))
}

/// Encodes an opaque pixmap as an 8-bit RGB PNG: a quarter less data than
/// RGBA, and no un-premultiplying since every pixel is opaque. The "Up"
/// filter with fast deflate was the quickest and smallest of the fast
/// settings on a 4000 × 2800 picture (the timings and sizes of each:
/// `docs/performance.md`, "PNG export").
fn encode_rgb(pixmap: &tiny_skia::Pixmap) -> Result<Vec<u8>, png::EncodingError> {
    let mut rgb = Vec::with_capacity(pixmap.data().len() / 4 * 3);
    for p in pixmap.data().chunks_exact(4) {
        rgb.extend_from_slice(&p[..3]);
    }
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder.set_filter(png::FilterType::Up);
    encoder.write_header()?.write_image_data(&rgb)?;
    Ok(out)
}

/// Draws `scene` into a new pixmap of `1000·scale × 700·scale` pixels
/// (premultiplied RGBA, fully opaque).
///
/// # Errors
/// As [`render_png`], except for encoding.
pub fn render_pixmap(scene: &Scene, options: &RenderOptions) -> Result<tiny_skia::Pixmap> {
    check_scene(scene)?;
    let scale = options.scale.get();
    let width = (1000.0 * scale).round() as u32;
    let height = (700.0 * scale).round() as u32;
    let mut pixmap = tiny_skia::Pixmap::new(width, height).ok_or(Error::BadScale(scale))?;
    draw::draw(&mut pixmap, scene, options);
    Ok(pixmap)
}

fn check_scene(scene: &Scene) -> Result<()> {
    let hermite = scene.kind.family() == Some(CurveFamily::Hermite);
    let placed = scene.placed.iter().enumerate().map(|(i, p)| {
        let what = match (hermite, i % 2) {
            (true, 0) => ("point P", i / 2),
            (true, _) => ("vector tip V", i / 2),
            (false, _) => ("point P", i),
        };
        (what, *p)
    });
    let samples = scene
        .samples
        .iter()
        .enumerate()
        .map(|(i, s)| (("curve sample ", i), s.point));
    let r_points = scene
        .r_points
        .iter()
        .enumerate()
        .map(|(i, p)| (("point R", i), *p));
    for ((what, index), p) in placed.chain(samples).chain(r_points) {
        let (reason, code) = if !p.is_finite() {
            (
                "a coordinate is not a finite number",
                Code::UndrawableNonFinite,
            )
        } else if p.x.abs() > MAX_RENDER_COORDINATE || p.y.abs() > MAX_RENDER_COORDINATE {
            (
                "it lies more than 1 000 000 000 units from the origin",
                Code::UndrawableTooFar,
            )
        } else {
            continue;
        };
        return Err(Error::Undrawable {
            what,
            index,
            reason,
            code,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(placed: Vec<Point>) -> Scene {
        Scene {
            kind: CurveKind::HermiteN.into(),
            placed,
            samples: Vec::new(),
            r_points: Vec::new(),
            measures: Measures::default(),
        }
    }

    #[test]
    fn scale_outside_the_range_is_refused() {
        for scale in [0.0, 0.2, 8.5, f32::NAN, f32::INFINITY, -1.0] {
            let got = Scale::new(scale);
            assert!(
                matches!(got, Err(Error::BadScale(_))),
                "scale {scale} gave {got:?}"
            );
        }
    }

    #[test]
    fn scales_are_parsed_as_numbers_in_the_range() {
        assert_eq!("2".parse::<Scale>().map(Scale::get), Ok(2.0), "a scale");
        let err = |text: &str| text.parse::<Scale>().unwrap_err().to_string();
        assert_eq!(err("two"), "\"two\" is not a number", "not a number");
        assert_eq!(
            err("100"),
            "the image scale 100 is outside the allowed range 0.25 … 8",
            "too large"
        );
        for bad in ["0.1", "NaN", "inf"] {
            assert!(bad.parse::<Scale>().is_err(), "{bad}");
        }
        let s: Scale = serde_json::from_str("0.5").expect("a number");
        assert_eq!(
            serde_json::to_string(&s).expect("json"),
            "0.5",
            "written as a number"
        );
        assert!(
            serde_json::from_str::<Scale>("9").is_err(),
            "too large in JSON"
        );
    }

    #[test]
    fn image_size_follows_the_scale() {
        let s = scene(Vec::new());
        for (scale, w, h) in [(0.25, 250, 175), (1.0, 1000, 700), (8.0, 8000, 5600)] {
            let options = RenderOptions {
                scale: Scale::new(scale).expect("a valid scale"),
                ..RenderOptions::default()
            };
            let p = render_pixmap(&s, &options).expect("an empty scene draws");
            assert_eq!((p.width(), p.height()), (w, h), "scale {scale}");
        }
    }

    #[test]
    fn weight_thickens_the_lines_at_the_same_size() {
        // A horizontal line of samples across a small picture without the grid.
        let mut s = scene(Vec::new());
        s.kind = CurveKind::BezierN.into();
        s.samples = (0..=10)
            .map(|k| Sample {
                arc: 0,
                t: f64::from(k) / 10.0,
                point: Point::new(100.0 + 80.0 * f64::from(k), 350.0),
            })
            .collect();
        let inked = |weight: f32| {
            let options = RenderOptions {
                scale: Scale::MIN,
                grid: false,
                caption: false,
                weight,
                ..RenderOptions::default()
            };
            let p = render_pixmap(&s, &options).expect("draws");
            assert_eq!((p.width(), p.height()), (250, 175), "weight {weight}");
            // How much darker than white the picture is, over all its pixels.
            p.pixels()
                .iter()
                .map(|px| u32::from(255 - px.green()))
                .sum::<u32>()
        };
        let (thin, thick) = (inked(1.0), inked(3.0));
        assert!(
            thick > 2 * thin && thin > 0,
            "ink at weight 1: {thin}, at weight 3: {thick}"
        );
        assert_eq!(inked(f32::NAN), thin, "NaN counts as 1");
        assert_eq!(inked(100.0), inked(4.0), "clamped to 4");
    }

    #[test]
    fn a_sketch_is_the_line_through_its_points() {
        let points = [
            Point::new(10.0, 10.0),
            Point::new(200.0, 300.0),
            Point::new(400.0, 100.0),
        ];
        let s = Scene::sketch(&points);
        assert_eq!(
            (s.kind, s.kind.curve()),
            (SceneKind::Sketch, None),
            "no curve type"
        );
        let ts: Vec<f64> = s.samples.iter().map(|x| x.t).collect();
        assert_eq!(ts, [0.0, 0.5, 1.0], "the points in order, one arc");
        assert!(s.samples.iter().all(|x| x.arc == 0), "one arc");
        let got: Vec<Point> = s.samples.iter().map(|x| x.point).collect();
        assert_eq!(got, points, "the points are the samples");
        assert!(s.placed.is_empty() && s.r_points.is_empty(), "{s:?}");
        assert_eq!(draw::caption(&s, 0, 0), "Sketch · 3 points", "its caption");
        let png = render_png(&s, &RenderOptions::default()).expect("a sketch draws");
        assert_eq!(&png[1..4], b"PNG", "a PNG signature");
        assert_eq!(
            Scene::sketch(&points[..1]).samples[0].t,
            0.0,
            "one point at t = 0"
        );
    }

    #[test]
    fn non_finite_vector_tip_is_named_in_the_error() {
        let s = scene(vec![
            Point::new(1.0, 2.0),
            Point::new(3.0, 4.0),
            Point::new(5.0, 6.0),
            Point::new(f64::NAN, 0.0),
        ]);
        let err = render_png(&s, &RenderOptions::default()).expect_err("NaN is refused");
        assert_eq!(
            err.to_string(),
            "vector tip V1 cannot be drawn: a coordinate is not a finite number",
            "{err:?}"
        );
    }

    #[test]
    fn far_away_sample_and_r_point_are_refused() {
        let mut s = scene(Vec::new());
        s.kind = CurveKind::CoonsN.into();
        s.r_points = vec![Point::new(0.0, 0.0), Point::new(0.0, -2e9)];
        let err = render_png(&s, &RenderOptions::default()).expect_err("far R point");
        assert!(err.to_string().starts_with("point R1 cannot"), "{err}");
        s.r_points.clear();
        s.samples = vec![Sample {
            arc: 0,
            t: 0.0,
            point: Point::new(f64::INFINITY, 1.0),
        }];
        let err = render_png(&s, &RenderOptions::default()).expect_err("infinite sample");
        assert!(
            err.to_string().starts_with("curve sample 0 cannot"),
            "{err}"
        );
    }

    #[test]
    fn png_bytes_start_with_the_signature() {
        let s = scene(vec![Point::new(100.0, 100.0)]);
        let png = render_png(&s, &RenderOptions::default()).expect("draws");
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    }
}
