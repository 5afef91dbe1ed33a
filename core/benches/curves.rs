//! Speed of curve evaluation: Bézier by degree (against the textbook sum and
//! de Casteljau as baselines) and cubic Hermite / Coons arcs, in ns per point.
//!
//! `cargo bench -p curvelab-core` runs the criterion groups, then prints a
//! summary table in ns/point measured the same way on every case.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, Throughput};
use curvelab_core::{sample, step_ts, ArcSampling, Curve, CurveKind, Point, Step};

/// Degrees of the Bézier cases.
const DEGREES: [usize; 5] = [3, 10, 100, 1000, 2000];

/// The 1001 values of t, 0 to 1 by 0.001.
fn ts() -> Vec<f64> {
    step_ts(Step::new(0.001).expect("valid step"))
}

/// A wavy control polygon with n + 1 points in the default view.
fn polygon(n: usize) -> Vec<Point> {
    (0..=n)
        .map(|i| {
            let a = i as f64 * 0.7;
            Point::new(500.0 + 400.0 * a.cos(), 350.0 + 300.0 * (1.3 * a).sin())
        })
        .collect()
}

/// Baseline: the textbook sum `Σ C(n,i)(1−t)^(n−i) t^i P_i` (overflows past degree ~1030).
fn textbook(points: &[Point], t: f64) -> Point {
    let n = points.len() - 1;
    let (mut x, mut y) = (0.0, 0.0);
    let mut binom = 1.0;
    for (i, p) in points.iter().enumerate() {
        let w = binom * (1.0 - t).powi((n - i) as i32) * t.powi(i as i32);
        x += w * p.x;
        y += w * p.y;
        binom = binom * (n - i) as f64 / (i + 1) as f64;
    }
    Point::new(x, y)
}

/// Baseline: plain de Casteljau, O(n²) per point.
fn de_casteljau(points: &[Point], t: f64, scratch: &mut Vec<Point>) -> Point {
    scratch.clear();
    scratch.extend_from_slice(points);
    for k in (1..points.len()).rev() {
        for i in 0..k {
            let (a, b) = (scratch[i], scratch[i + 1]);
            scratch[i] = a + (b - a) * t;
        }
    }
    scratch[0]
}

fn bezier_curve(n: usize) -> Curve {
    Curve::new(CurveKind::BezierN, &polygon(n)).expect("valid curve")
}

/// A Hermite curve of 100 arcs and a Coons curve of 100 arcs.
fn cubic_curves() -> [(&'static str, Curve); 2] {
    let pts = polygon(202);
    let hermite = Curve::new(CurveKind::HermiteN, &pts[..202]).expect("valid Hermite");
    let coons = Curve::new(CurveKind::CoonsN, &pts[..103]).expect("valid Coons");
    [("hermite", hermite), ("coons", coons)]
}

fn bench_bezier(c: &mut Criterion) {
    let ts = ts();
    let mut group = c.benchmark_group("bezier_1001_points");
    group.throughput(Throughput::Elements(ts.len() as u64));
    for n in DEGREES {
        let curve = bezier_curve(n);
        let sampling = [ArcSampling::Ts(ts.clone())];
        group.bench_with_input(BenchmarkId::new("curvelab", n), &n, |b, _| {
            b.iter(|| sample(black_box(&curve), &sampling).expect("sampled"))
        });
        let pts = polygon(n);
        group.bench_with_input(BenchmarkId::new("textbook_sum", n), &n, |b, _| {
            b.iter(|| {
                ts.iter()
                    .map(|&t| textbook(black_box(&pts), t))
                    .collect::<Vec<_>>()
            })
        });
    }
    group.finish();
    // de Casteljau is O(n²): fewer points keep the run short.
    let few: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
    let mut group = c.benchmark_group("bezier_de_casteljau_101_points");
    group.throughput(Throughput::Elements(few.len() as u64));
    for n in DEGREES {
        let pts = polygon(n);
        let mut scratch = Vec::new();
        group.bench_with_input(BenchmarkId::new("de_casteljau", n), &n, |b, _| {
            b.iter(|| {
                few.iter()
                    .map(|&t| de_casteljau(black_box(&pts), t, &mut scratch))
                    .collect::<Vec<_>>()
            })
        });
    }
    group.finish();
}

fn bench_cubic(c: &mut Criterion) {
    let mut group = c.benchmark_group("cubic_arcs_100_arcs_dt_0.01");
    for (name, curve) in cubic_curves() {
        let n = sample(&curve, &[]).expect("sampled").len();
        group.throughput(Throughput::Elements(n as u64));
        group.bench_function(name, |b| {
            b.iter(|| sample(black_box(&curve), &[]).expect("sampled"))
        });
    }
    group.finish();
}

/// Fastest and median ns per point of `f`, which computes `points` points per
/// call. The fastest run is what the code costs when it has a core to itself;
/// the median shows how busy the machine was.
fn ns_per_point(points: usize, mut f: impl FnMut()) -> (f64, f64) {
    let start = Instant::now();
    let mut calls = 0u32;
    while start.elapsed() < Duration::from_millis(100) || calls < 3 {
        f();
        calls += 1;
    }
    let reps = calls.clamp(5, 200);
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let per = |x: f64| x * 1e9 / points as f64;
    (per(times[0]), per(times[times.len() / 2]))
}

fn summary() {
    println!();
    println!("| case | ns/point (fastest) | ns/point (median) | fastest call |");
    println!("|---|---:|---:|---:|");
    let row = |name: &str, points: usize, (best, median): (f64, f64)| {
        let call = best * points as f64 * 1e-6;
        println!("| {name} | {best:.1} | {median:.1} | {call:.3} ms |");
    };
    let ts = ts();
    for n in DEGREES {
        let curve = bezier_curve(n);
        let sampling = [ArcSampling::Ts(ts.clone())];
        let m = ns_per_point(ts.len(), || {
            black_box(sample(black_box(&curve), &sampling).expect("sampled"));
        });
        row(&format!("Bézier degree {n}, CurveLab, 1001 t"), ts.len(), m);
        let pts = polygon(n);
        let m = ns_per_point(ts.len(), || {
            for &t in &ts {
                black_box(textbook(black_box(&pts), t));
            }
        });
        row(
            &format!("Bézier degree {n}, textbook sum, 1001 t"),
            ts.len(),
            m,
        );
        let few = &ts[..101];
        let mut scratch = Vec::new();
        let m = ns_per_point(few.len(), || {
            for &t in few {
                black_box(de_casteljau(black_box(&pts), t, &mut scratch));
            }
        });
        row(
            &format!("Bézier degree {n}, de Casteljau, 101 t"),
            few.len(),
            m,
        );
    }
    for (name, curve) in cubic_curves() {
        let n = sample(&curve, &[]).expect("sampled").len();
        let m = ns_per_point(n, || {
            black_box(sample(black_box(&curve), &[]).expect("sampled"));
        });
        row(&format!("{name}, 100 arcs, Δt = 0.01 ({n} points)"), n, m);
    }
}

/// `--repeat N DEGREE`: sample a Bézier of that degree at 1001 t, N times,
/// and nothing else, for `perf stat` (CPU time is robust on a busy machine).
fn repeat(args: &[String]) -> bool {
    let Some(i) = args.iter().position(|a| a == "--repeat") else {
        return false;
    };
    let count: usize = args.get(i + 1).and_then(|a| a.parse().ok()).unwrap_or(100);
    let n: usize = args.get(i + 2).and_then(|a| a.parse().ok()).unwrap_or(2000);
    let curve = bezier_curve(n);
    let sampling = [ArcSampling::Ts(ts())];
    for _ in 0..count {
        black_box(sample(black_box(&curve), &sampling).expect("sampled"));
    }
    true
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if repeat(&args) {
        return;
    }
    let quick = args.iter().any(|a| a == "--summary");
    if !quick {
        let mut c = Criterion::default()
            .sample_size(20)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .configure_from_args();
        bench_bezier(&mut c);
        bench_cubic(&mut c);
        c.final_summary();
    }
    summary();
}
