//! Speed of what shows why a curve looks as it does (issue 19): samples spaced along the
//! length against samples at equal steps in t, the length at every sample, the whole length,
//! the moving frame at one t (the curvature readout), and the parts of the canvas's marks
//! (extremes and inflections, the comb, the joins), on 200-point curves of each family.
//!
//! `cargo bench -p curvelab-core --bench measures` runs the criterion groups and then prints
//! the table of docs/performance.md ("Seeing why"); `-- --summary` prints only the table.
//! A criterion filter (`-- even`) runs only the groups' cases whose name holds it.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion};
use curvelab_core::{
    sample, sample_by_length, ArcSampling, Curve, CurveKind, Point, Spacing, Step,
};

/// The drag benchmark's curve (tests/bench/drag.bench.ts `zigzag`): `n` points on a wide zigzag
/// across the default view.
fn zigzag(n: usize) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let x = 50.0 + 900.0 * i as f64 / (n - 1) as f64;
            let y = if i % 2 == 0 {
                150.0 + (i % 7) as f64 * 10.0
            } else {
                550.0 - (i % 5) as f64 * 10.0
            };
            Point::new(x, y)
        })
        .collect()
}

/// The curves measured: a short name for criterion, a longer one for the table, the curve.
fn curves() -> Vec<(&'static str, &'static str, Curve)> {
    let pts = zigzag(200);
    // Hermite-n: the 200 points, each with the vector (P(i+1) − P(i−1))/2 (one-sided at the ends).
    let hermite: Vec<Point> = (0..pts.len())
        .flat_map(|i| {
            let (a, b) = (pts[i.saturating_sub(1)], pts[(i + 1).min(pts.len() - 1)]);
            let k = if i == 0 || i + 1 == pts.len() {
                1.0
            } else {
                0.5
            };
            [pts[i], pts[i] + (b - a) * k]
        })
        .collect();
    let new = |kind, placed: &[Point]| Curve::new(kind, placed).expect("a valid curve");
    vec![
        (
            "hermite_n_200",
            "Hermite-n, 200 points and vectors (199 arcs)",
            new(CurveKind::HermiteN, &hermite),
        ),
        (
            "coons_n_200",
            "Coons-n, 200 points (197 arcs)",
            new(CurveKind::CoonsN, &pts),
        ),
        (
            "catmull_rom_200",
            "Catmull-Rom, 200 points, default α and τ (199 arcs)",
            new(CurveKind::CatmullRomN, &pts),
        ),
        (
            "natural_200",
            "natural spline, 200 points (199 arcs)",
            new(CurveKind::NaturalN, &pts),
        ),
        (
            "bezier_20",
            "Bézier-n, degree 20 (21 points, 1 arc)",
            new(CurveKind::BezierN, &zigzag(21)),
        ),
        (
            "bezier_199",
            "Bézier-n, degree 199 (200 points, 1 arc)",
            new(CurveKind::BezierN, &pts),
        ),
    ]
}

/// Δt 0.01 on every arc, the app's default: the samples the list shows.
fn by_t() -> [ArcSampling; 1] {
    [ArcSampling::Step(Step::DEFAULT)]
}

/// As many samples per arc as Δt 0.01, spaced evenly along each arc (the side panel's Equal Δs).
fn even() -> [ArcSampling; 1] {
    [ArcSampling::Even(Step::DEFAULT)]
}

/// The spacing Δs (`curvelab sample --by-length`) that gives about as many samples as Δt 0.01.
fn spacing(curve: &Curve) -> Spacing {
    let count = sample(curve, &by_t()).expect("sampled").len();
    let pieces = count - curve.arc_count();
    Spacing::new(curve.length() / pieces as f64).expect("a positive spacing")
}

/// The comb's teeth per arc as the canvas asks for them (protocol/src/ops/marks.rs).
fn teeth(curve: &Curve) -> usize {
    (480 / curve.arc_count().max(1)).clamp(8, 48) + 1
}

/// An arc and t in the middle of the curve, for the frame.
fn middle(curve: &Curve) -> (usize, f64) {
    (curve.arc_count() / 2, 0.37)
}

fn bench_sampling(c: &mut Criterion) {
    let mut group = c.benchmark_group("sampling_200_points");
    for (name, _, curve) in curves() {
        let ds = spacing(&curve);
        group.bench_function(BenchmarkId::new("equal_dt", name), |b| {
            b.iter(|| sample(black_box(&curve), &by_t()).expect("sampled"))
        });
        group.bench_function(BenchmarkId::new("even", name), |b| {
            b.iter(|| sample(black_box(&curve), &even()).expect("sampled"))
        });
        group.bench_function(BenchmarkId::new("by_length", name), |b| {
            b.iter(|| sample_by_length(black_box(&curve), ds).expect("sampled"))
        });
    }
    group.finish();
}

fn bench_lengths(c: &mut Criterion) {
    let mut group = c.benchmark_group("lengths_200_points");
    for (name, _, curve) in curves() {
        let samples = sample(&curve, &by_t()).expect("sampled");
        group.bench_function(BenchmarkId::new("lengths_at", name), |b| {
            b.iter(|| black_box(&curve).lengths_at(&samples).expect("lengths"))
        });
        group.bench_function(BenchmarkId::new("length", name), |b| {
            b.iter(|| black_box(&curve).length())
        });
        let (arc, t) = middle(&curve);
        group.bench_function(BenchmarkId::new("frame", name), |b| {
            b.iter(|| black_box(&curve).frame(arc, black_box(t)).expect("a frame"))
        });
    }
    group.finish();
}

fn bench_marks(c: &mut Criterion) {
    let mut group = c.benchmark_group("marks_200_points");
    for (name, _, curve) in curves() {
        let teeth = teeth(&curve);
        group.bench_function(BenchmarkId::new("features", name), |b| {
            b.iter(|| black_box(&curve).features())
        });
        group.bench_function(BenchmarkId::new("comb", name), |b| {
            b.iter(|| black_box(&curve).comb(teeth))
        });
        group.bench_function(BenchmarkId::new("joins", name), |b| {
            b.iter(|| black_box(&curve).joins())
        });
    }
    group.finish();
}

/// Fastest and median time of one call of `f`, in ms, over at least 0.1 s and 11 calls. The
/// fastest is what a call costs with a core to itself; the median shows how busy the machine was.
fn ms_per_call(mut f: impl FnMut()) -> (f64, f64) {
    let start = Instant::now();
    let mut calls = 0u32;
    while start.elapsed() < Duration::from_millis(100) || calls < 3 {
        f();
        calls += 1;
    }
    let reps = (calls * 3).clamp(11, 500);
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[0], times[times.len() / 2])
}

fn summary() {
    println!();
    println!("| curve | what | samples or values | fastest ms | median ms |");
    println!("|---|---|---:|---:|---:|");
    let row = |curve: &str, what: &str, count: usize, (best, median): (f64, f64)| {
        println!("| {curve} | {what} | {count} | {best:.3} | {median:.3} |");
    };
    for (_, long, curve) in curves() {
        let n = sample(&curve, &by_t()).expect("sampled").len();
        let m = ms_per_call(|| {
            black_box(sample(black_box(&curve), &by_t()).expect("sampled"));
        });
        row(long, "`sample`, Δt 0.01 (equal Δt)", n, m);
        let n = sample(&curve, &even()).expect("sampled").len();
        let m = ms_per_call(|| {
            black_box(sample(black_box(&curve), &even()).expect("sampled"));
        });
        row(long, "`sample`, Equal Δs at Δt 0.01", n, m);
        let ds = spacing(&curve);
        let n = sample_by_length(&curve, ds).expect("sampled").len();
        let m = ms_per_call(|| {
            black_box(sample_by_length(black_box(&curve), ds).expect("sampled"));
        });
        row(
            long,
            &format!("`sample_by_length`, Δs {:.2}", ds.get()),
            n,
            m,
        );
        let samples = sample(&curve, &by_t()).expect("sampled");
        let m = ms_per_call(|| {
            black_box(black_box(&curve).lengths_at(&samples).expect("lengths"));
        });
        row(
            long,
            "`lengths_at` of the Δt 0.01 samples",
            samples.len(),
            m,
        );
        let m = ms_per_call(|| {
            black_box(black_box(&curve).length());
        });
        row(long, "`length`", curve.arc_count(), m);
        // One frame costs well under a microsecond: timed as a thousand, spread over the arcs.
        let at: Vec<(usize, f64)> = (0..1000)
            .map(|k| (k * curve.arc_count() / 1000, (k % 97) as f64 / 96.0))
            .collect();
        let m = ms_per_call(|| {
            for &(arc, t) in &at {
                black_box(black_box(&curve).frame(arc, t).expect("a frame"));
            }
        });
        row(long, "`frame` at 1000 t", at.len(), m);
        let m = ms_per_call(|| {
            black_box(black_box(&curve).features());
        });
        row(long, "`features`", curve.arc_count(), m);
        let teeth = teeth(&curve);
        let m = ms_per_call(|| {
            black_box(black_box(&curve).comb(teeth));
        });
        row(long, "`comb`", teeth * curve.arc_count(), m);
        let m = ms_per_call(|| {
            black_box(black_box(&curve).joins());
        });
        row(long, "`joins`", curve.arc_count() - 1, m);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if !args.iter().any(|a| a == "--summary") {
        let mut c = Criterion::default()
            .sample_size(20)
            .warm_up_time(Duration::from_millis(300))
            .measurement_time(Duration::from_secs(1))
            .configure_from_args();
        bench_sampling(&mut c);
        bench_lengths(&mut c);
        bench_marks(&mut c);
        c.final_summary();
    }
    summary();
}
