//! Golden-image tests of PNG export: fixed scenes compared with committed
//! reference PNGs in `tests/golden/`. `CURVELAB_BLESS=1 cargo test --test render`
//! rewrites the references after an intended change (look at them first).

#![cfg(feature = "render")]

use curvelab_core::{
    render_pixmap, render_png, CurveKind, Error, Point, RenderOptions, Sample, Scale, Scene, Theme,
};
use proptest::prelude::*;
use tiny_skia::Pixmap;

/// A pixel counts as different when one of its channels is off by more than this.
const CHANNEL_TOLERANCE: u8 = 6;
/// At most this fraction of the pixels may differ (anti-aliased edges).
const MAX_DIFFERING: f64 = 0.0005;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

/// Samples `f` on one arc at t = k/n, so that the last t is exactly 1.
fn sample_arc(arc: usize, steps: usize, f: impl Fn(f64) -> Point) -> Vec<Sample> {
    (0..=steps)
        .map(|k| {
            let t = k as f64 / steps as f64;
            Sample {
                arc,
                t,
                point: f(t),
            }
        })
        .collect()
}

fn bezier3_scene() -> Scene {
    let ps = [
        p(120.0, 110.0),
        p(250.0, 590.0),
        p(720.0, 620.0),
        p(880.0, 150.0),
    ];
    let samples = sample_arc(0, 50, |t| {
        let u = 1.0 - t;
        let w = [u * u * u, 3.0 * t * u * u, 3.0 * t * t * u, t * t * t];
        let x = (0..4).map(|i| w[i] * ps[i].x).sum();
        let y = (0..4).map(|i| w[i] * ps[i].y).sum();
        p(x, y)
    });
    Scene {
        kind: CurveKind::Bezier3.into(),
        placed: ps.to_vec(),
        samples,
        r_points: Vec::new(),
        measures: curvelab_core::Measures::default(),
    }
}

fn hermite2_scene() -> Scene {
    // P0, tip of V0, P1, tip of V1, P2, tip of V2.
    let placed = vec![
        p(130.0, 200.0),
        p(230.0, 480.0),
        p(480.0, 330.0),
        p(660.0, 300.0),
        p(850.0, 520.0),
        p(900.0, 300.0),
    ];
    let pts = [placed[0], placed[2], placed[4]];
    let vs = [
        placed[1] - placed[0],
        placed[3] - placed[2],
        placed[5] - placed[4],
    ];
    let mut samples = Vec::new();
    for j in 0..2 {
        samples.extend(sample_arc(j, 40, |t| {
            let (t2, t3) = (t * t, t * t * t);
            let f = [
                2.0 * t3 - 3.0 * t2 + 1.0,
                -2.0 * t3 + 3.0 * t2,
                t3 - 2.0 * t2 + t,
                t3 - t2,
            ];
            let (a, b, va, vb) = (pts[j], pts[j + 1], vs[j], vs[j + 1]);
            p(
                f[0] * a.x + f[1] * b.x + f[2] * va.x + f[3] * vb.x,
                f[0] * a.y + f[1] * b.y + f[2] * va.y + f[3] * vb.y,
            )
        }));
    }
    Scene {
        kind: CurveKind::Hermite2.into(),
        placed,
        samples,
        r_points: Vec::new(),
        measures: curvelab_core::Measures::default(),
    }
}

/// A Coons cubic (uniform cubic B-spline) through `ps`, with its R(j) points.
fn coons_scene(ps: Vec<Point>, steps: usize) -> Scene {
    let mut samples = Vec::new();
    for j in 0..ps.len().saturating_sub(3) {
        let q = &ps[j..j + 4];
        samples.extend(sample_arc(j, steps, |t| {
            let (t2, t3, u) = (t * t, t * t * t, 1.0 - t);
            let w = [
                u * u * u,
                3.0 * t3 - 6.0 * t2 + 4.0,
                -3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0,
                t3,
            ];
            let x = (0..4).map(|i| w[i] * q[i].x).sum::<f64>() / 6.0;
            let y = (0..4).map(|i| w[i] * q[i].y).sum::<f64>() / 6.0;
            p(x, y)
        }));
    }
    let r_points = ps
        .windows(3)
        .map(|w| {
            p(
                (w[0].x + 4.0 * w[1].x + w[2].x) / 6.0,
                (w[0].y + 4.0 * w[1].y + w[2].y) / 6.0,
            )
        })
        .collect();
    Scene {
        kind: CurveKind::CoonsN.into(),
        placed: ps,
        samples,
        r_points,
        measures: curvelab_core::Measures::default(),
    }
}

fn coons7_scene() -> Scene {
    let ps = vec![
        p(90.0, 160.0),
        p(200.0, 560.0),
        p(390.0, 620.0),
        p(470.0, 180.0),
        p(640.0, 120.0),
        p(760.0, 540.0),
        p(910.0, 420.0),
    ];
    coons_scene(ps, 20)
}

/// Renders and compares with `tests/golden/<name>.png`, or rewrites it when
/// `CURVELAB_BLESS=1`.
fn check_golden(name: &str, scene: &Scene, options: &RenderOptions) {
    let png = render_png(scene, options).expect("the scene renders");
    let path = format!("{}/tests/golden/{name}.png", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("CURVELAB_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, compact_png(&png)).expect("golden written");
        return;
    }
    let want = Pixmap::load_png(&path)
        .unwrap_or_else(|e| panic!("cannot read {path} ({e}); run with CURVELAB_BLESS=1"));
    let got = Pixmap::decode_png(&png).expect("own PNG decodes");
    assert_eq!(
        (got.width(), got.height()),
        (want.width(), want.height()),
        "{name}: size"
    );
    let differing = got
        .data()
        .chunks_exact(4)
        .zip(want.data().chunks_exact(4))
        .filter(|(a, b)| {
            a.iter()
                .zip(*b)
                .any(|(x, y)| x.abs_diff(*y) > CHANNEL_TOLERANCE)
        })
        .count();
    let fraction = differing as f64 / f64::from(got.width() * got.height());
    if fraction > MAX_DIFFERING {
        let actual = format!("{}/{name}.actual.png", env!("CARGO_TARGET_TMPDIR"));
        std::fs::write(&actual, &png).expect("actual written");
        panic!("{name}: {differing} pixels ({fraction:.5}) differ from {path}; this render is in {actual}");
    }
}

/// The same pixels, compressed as well as the encoder can (goldens are
/// compared by pixel, so only their size in the repository changes).
fn compact_png(png: &[u8]) -> Vec<u8> {
    let pixmap = Pixmap::decode_png(png).expect("own PNG decodes");
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_compression(png::Compression::Best);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    encoder
        .write_header()
        .and_then(|mut w| w.write_image_data(&rgb))
        .expect("golden encodes");
    out
}

#[test]
fn golden_bezier3_with_indices() {
    check_golden(
        "bezier3_indices",
        &bezier3_scene(),
        &RenderOptions::default(),
    );
}

#[test]
fn golden_hermite2_with_vectors() {
    check_golden(
        "hermite2_vectors",
        &hermite2_scene(),
        &RenderOptions::default(),
    );
}

#[test]
fn golden_coons_n_with_r_points_and_construction() {
    let options = RenderOptions {
        construction: true,
        ..RenderOptions::default()
    };
    check_golden("coons_n_r_points", &coons7_scene(), &options);
}

#[test]
fn golden_bezier3_with_its_comb_and_frame() {
    // The same cubic as the core builds it, with the comb of the whole curve and the frame and
    // osculating circle at t = 0.3, as the canvas shows them with both boxes checked.
    let mut scene = bezier3_scene();
    let curve = curvelab_core::Curve::new(CurveKind::Bezier3, &scene.placed).expect("a curve");
    scene.measures.comb = Some(curve.comb(49));
    let frame = curve.frame(0, 0.3).expect("in range").expect("moving");
    scene.measures.frame = Some((curve.point(0, 0.3).expect("a point"), frame));
    check_golden("bezier3_comb_frame", &scene, &RenderOptions::default());
    // Neither widens the view: without them the curve is drawn where it was.
    let plain = render_pixmap(&bezier3_scene(), &RenderOptions::default()).expect("drawn");
    let marked = render_pixmap(&scene, &RenderOptions::default()).expect("drawn");
    assert_eq!(
        (plain.width(), plain.height()),
        (marked.width(), marked.height())
    );
    assert_ne!(plain.data(), marked.data());
}

#[test]
fn golden_bezier3_at_2x() {
    let options = RenderOptions {
        scale: Scale::new(2.0).expect("a valid scale"),
        ..RenderOptions::default()
    };
    check_golden("bezier3_2x", &bezier3_scene(), &options);
}

#[test]
fn golden_hermite2_dark_without_grid() {
    let options = RenderOptions {
        grid: false,
        theme: Theme::Dark,
        ..RenderOptions::default()
    };
    check_golden("hermite2_dark", &hermite2_scene(), &options);
}

#[test]
fn golden_points_outside_the_default_view_are_fitted() {
    let ps = vec![
        p(-400.0, 100.0),
        p(300.0, 1300.0),
        p(900.0, -200.0),
        p(1500.0, 900.0),
        p(1200.0, 300.0),
    ];
    check_golden(
        "coons_outside_view",
        &coons_scene(ps, 20),
        &RenderOptions::default(),
    );
}

/// Mean absolute channel difference between a 2× picture shrunk by 2×2
/// averaging and the 1× picture: small when everything scales together.
#[test]
fn two_x_is_the_one_x_picture_with_finer_pixels() {
    let scene = hermite2_scene();
    let one = render_pixmap(&scene, &RenderOptions::default()).expect("1x");
    let two = render_pixmap(
        &scene,
        &RenderOptions {
            scale: Scale::new(2.0).expect("a valid scale"),
            ..RenderOptions::default()
        },
    )
    .expect("2x");
    let (w, h) = (one.width() as usize, one.height() as usize);
    let (a, b) = (one.data(), two.data());
    let mut total = 0u64;
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let at = |dx: usize, dy: usize| {
                    u32::from(b[((2 * y + dy) * 2 * w + 2 * x + dx) * 4 + c])
                };
                let shrunk = (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4;
                total += u64::from(shrunk.abs_diff(u32::from(a[(y * w + x) * 4 + c])));
            }
        }
    }
    let mean = total as f64 / (w * h * 3) as f64;
    assert!(mean < 1.5, "mean channel difference {mean}");
}

#[test]
fn degenerate_scenes_draw_without_panicking() {
    let same = p(500.0, 350.0);
    let sample = |arc| Sample {
        arc,
        t: 0.0,
        point: same,
    };
    let scenes = [
        Scene {
            kind: CurveKind::HermiteN.into(),
            placed: vec![same; 5],
            samples: vec![sample(0), sample(1), sample(1)],
            r_points: Vec::new(),
            measures: curvelab_core::Measures::default(),
        },
        Scene {
            kind: CurveKind::BezierN.into(),
            placed: vec![same],
            samples: vec![sample(0)],
            r_points: vec![same],
            measures: curvelab_core::Measures::default(),
        },
        Scene {
            kind: CurveKind::Coons4.into(),
            placed: Vec::new(),
            samples: Vec::new(),
            r_points: Vec::new(),
            measures: curvelab_core::Measures::default(),
        },
        Scene {
            kind: CurveKind::CoonsN.into(),
            placed: vec![p(-1e9, -1e9), p(1e9, 1e9), p(0.0, 0.0), p(1e9, -1e9)],
            samples: vec![sample(0)],
            r_points: vec![p(1e9, 1e9)],
            measures: curvelab_core::Measures::default(),
        },
    ];
    for (i, scene) in scenes.iter().enumerate() {
        let options = RenderOptions {
            construction: true,
            ..RenderOptions::default()
        };
        let png = render_png(scene, &options);
        assert!(png.is_ok(), "scene {i}: {png:?}");
    }
}

#[test]
fn a_point_beyond_the_limit_is_refused_by_name() {
    let mut scene = bezier3_scene();
    scene.placed[2] = p(0.0, 1e10);
    let err = render_png(&scene, &RenderOptions::default()).expect_err("too far");
    assert!(matches!(err, Error::Undrawable { index: 2, .. }), "{err:?}");
    assert_eq!(
        err.to_string(),
        "point P2 cannot be drawn: it lies more than 1 000 000 000 units from the origin",
        "message"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Any finite input draws; a NaN anywhere is refused; nothing panics.
    #[test]
    fn any_scene_draws_or_is_refused(
        kind in prop::sample::select(CurveKind::ALL.to_vec()),
        placed in prop::collection::vec((-3000.0..3000.0f64, -3000.0..3000.0f64), 0..12),
        samples in prop::collection::vec((0usize..4, -3000.0..3000.0f64, -3000.0..3000.0f64), 0..40),
        nan_at in prop::option::of(0usize..12),
        scale in 0.25f32..1.0,
        flags in any::<(bool, bool, bool, bool)>(),
    ) {
        let mut placed: Vec<Point> = placed.into_iter().map(|(x, y)| p(x, y)).collect();
        let poisoned = match nan_at {
            Some(i) if i < placed.len() => {
                placed[i].y = f64::NAN;
                true
            }
            _ => false,
        };
        let scene = Scene {
            kind: kind.into(),
            r_points: placed.iter().take(3).copied().collect(),
            placed,
            samples: samples
                .into_iter()
                .map(|(arc, x, y)| Sample { arc, t: 0.5, point: p(x, y) })
                .collect(),
            measures: curvelab_core::Measures::default(),
        };
        let options = RenderOptions {
            scale: Scale::new(scale).expect("a valid scale"),
            grid: flags.0,
            indices: flags.1,
            caption: flags.2,
            construction: flags.3,
            theme: Theme::Light,
            weight: 1.0,
        };
        let got = render_png(&scene, &options);
        if poisoned {
            prop_assert!(matches!(got, Err(Error::Undrawable { .. })), "{:?}", got.map(|b| b.len()));
        } else {
            prop_assert!(got.is_ok(), "{:?}", got.err());
        }
    }
}
