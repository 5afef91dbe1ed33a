//! PNG export speed: a 4000 × 2800 picture of a 200-point Coons curve.
//!
//! `cargo bench -p curvelab-core --bench render`; the target is under 300 ms
//! for the PNG (see docs/performance.md).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use curvelab_core::{
    render_pixmap, render_png, CurveKind, Measures, Point, RenderOptions, Sample, Scale, Scene,
};

/// 200 control points zig-zagging across the default view, the Coons arcs
/// sampled at Δt = 0.01 (197 arcs × 101 samples) and the 198 R(j) points.
fn coons_200() -> Scene {
    let placed: Vec<Point> = (0..200)
        .map(|i| {
            let f = f64::from(i);
            Point::new(50.0 + 900.0 * f / 199.0, 350.0 + 250.0 * (0.7 * f).sin())
        })
        .collect();
    let mut samples = Vec::new();
    for (arc, q) in placed.windows(4).enumerate() {
        for k in 0..=100 {
            let t = f64::from(k) / 100.0;
            let (t2, t3, u) = (t * t, t * t * t, 1.0 - t);
            let w = [
                u * u * u,
                3.0 * t3 - 6.0 * t2 + 4.0,
                -3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0,
                t3,
            ];
            let x = (0..4).map(|i| w[i] * q[i].x).sum::<f64>() / 6.0;
            let y = (0..4).map(|i| w[i] * q[i].y).sum::<f64>() / 6.0;
            samples.push(Sample {
                arc,
                t,
                point: Point::new(x, y),
            });
        }
    }
    let r_points = placed
        .windows(3)
        .map(|w| {
            Point::new(
                (w[0].x + 4.0 * w[1].x + w[2].x) / 6.0,
                (w[0].y + 4.0 * w[1].y + w[2].y) / 6.0,
            )
        })
        .collect();
    Scene {
        kind: CurveKind::CoonsN.into(),
        placed,
        samples,
        r_points,
        measures: Measures::default(),
    }
}

fn render(c: &mut Criterion) {
    let scene = coons_200();
    let options = RenderOptions {
        scale: Scale::new(4.0).expect("a valid scale"),
        ..RenderOptions::default()
    };
    let mut group = c.benchmark_group("render");
    group.sample_size(10);
    group.bench_function("coons_200_4x_pixmap", |b| {
        b.iter(|| render_pixmap(black_box(&scene), black_box(&options)).map(|p| p.width()));
    });
    group.bench_function("coons_200_4x_png", |b| {
        b.iter(|| render_png(black_box(&scene), black_box(&options)).map(|p| p.len()));
    });
    group.finish();
}

criterion_group!(benches, render);
criterion_main!(benches);
