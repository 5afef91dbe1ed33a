//! Speed of the commands behind the formula panel's speed and curvature plot (`profile_curve`),
//! the canvas's marks (`mark_curve`) and the list's `s` column (`sample_lengths`) on 200-point
//! curves, each alone and with its reply written as JSON, which is what crossing to the page
//! costs on top (IPC in the app, the WebAssembly boundary in the web build). The app asks for
//! each once per sampling, so during a drag once per re-plotted frame at most.
//!
//! `cargo bench -p curvelab-protocol --bench measures` runs the criterion groups and then prints
//! the table of docs/performance.md ("Seeing why"); `-- --summary` prints only the table.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion};
use curvelab_protocol::dto::CurveDto;
use curvelab_protocol::ops::{mark_curve, profile_curve, sample_lengths, ProfileRequest};

/// The drag benchmark's curve (tests/bench/drag.bench.ts `zigzag`): `n` points on a wide zigzag
/// across the default view, as JSON coordinates.
fn zigzag(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let x = 50.0 + 900.0 * i as f64 / (n - 1) as f64;
            let y = if i % 2 == 0 {
                150.0 + (i % 7) as f64 * 10.0
            } else {
                550.0 - (i % 5) as f64 * 10.0
            };
            [x, y]
        })
        .collect()
}

/// The curves measured, as the page sends them: a short name, a longer one, kind and points.
fn curves() -> Vec<(&'static str, &'static str, &'static str, Vec<[f64; 2]>)> {
    let pts = zigzag(200);
    // Hermite-n: the 200 points, each with the vector (P(i+1) − P(i−1))/2 (one-sided at the ends).
    let hermite: Vec<[f64; 2]> = (0..pts.len())
        .flat_map(|i| {
            let (a, b) = (pts[i.saturating_sub(1)], pts[(i + 1).min(pts.len() - 1)]);
            let k = if i == 0 || i + 1 == pts.len() {
                1.0
            } else {
                0.5
            };
            let p = pts[i];
            [p, [p[0] + (b[0] - a[0]) * k, p[1] + (b[1] - a[1]) * k]]
        })
        .collect();
    vec![
        (
            "hermite_n_200",
            "Hermite-n, 200 points and vectors (199 arcs)",
            "hermite-n",
            hermite,
        ),
        (
            "coons_n_200",
            "Coons-n, 200 points (197 arcs)",
            "coons-n",
            pts.clone(),
        ),
        (
            "catmull_rom_200",
            "Catmull-Rom, 200 points, default α and τ (199 arcs)",
            "catmull-rom-n",
            pts.clone(),
        ),
        (
            "natural_200",
            "natural spline, 200 points (199 arcs)",
            "natural-n",
            pts.clone(),
        ),
        (
            "bezier_20",
            "Bézier-n, degree 20 (21 points, 1 arc)",
            "bezier-n",
            zigzag(21),
        ),
        (
            "bezier_199",
            "Bézier-n, degree 199 (200 points, 1 arc)",
            "bezier-n",
            pts,
        ),
    ]
}

/// The request the page sends for a curve: `{"curve": …, "points": […]}`.
fn json(kind: &str, points: &[[f64; 2]]) -> String {
    serde_json::json!({ "curve": kind, "points": points }).to_string()
}

fn profile_request(text: &str) -> ProfileRequest {
    serde_json::from_str(text).expect("a profile request")
}

/// The list's lengths of the samples at Δt 0.01, the app's default.
fn curve_dto(text: &str) -> CurveDto {
    serde_json::from_str(text).expect("a curve")
}

fn bench_ops(c: &mut Criterion) {
    let mut group = c.benchmark_group("ops_200_points");
    for (name, _, kind, points) in curves() {
        let text = json(kind, &points);
        group.bench_function(BenchmarkId::new("profile_curve", name), |b| {
            b.iter(|| profile_curve(profile_request(black_box(&text))).expect("a profile"))
        });
        group.bench_function(BenchmarkId::new("mark_curve", name), |b| {
            b.iter(|| mark_curve(profile_request(black_box(&text))).expect("marks"))
        });
        group.bench_function(BenchmarkId::new("mark_curve_json", name), |b| {
            b.iter(|| {
                let marks = mark_curve(profile_request(black_box(&text))).expect("marks");
                serde_json::to_string(&marks).expect("JSON")
            })
        });
        group.bench_function(BenchmarkId::new("sample_lengths", name), |b| {
            b.iter(|| sample_lengths(&curve_dto(black_box(&text))).expect("lengths"))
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
    println!("| curve | command | reply | fastest ms | median ms |");
    println!("|---|---|---:|---:|---:|");
    let row = |curve: &str, what: &str, bytes: usize, (best, median): (f64, f64)| {
        let kb = bytes as f64 / 1024.0;
        println!("| {curve} | {what} | {kb:.0} KB | {best:.3} | {median:.3} |");
    };
    for (_, long, kind, points) in curves() {
        let text = json(kind, &points);
        let reply =
            serde_json::to_string(&profile_curve(profile_request(&text)).expect("a profile"))
                .expect("JSON")
                .len();
        let m = ms_per_call(|| {
            black_box(profile_curve(profile_request(black_box(&text))).expect("a profile"));
        });
        row(long, "`profile_curve`", reply, m);
        let m = ms_per_call(|| {
            let p = profile_curve(profile_request(black_box(&text))).expect("a profile");
            black_box(serde_json::to_string(&p).expect("JSON"));
        });
        row(long, "`profile_curve` + JSON", reply, m);
        let reply = serde_json::to_string(&mark_curve(profile_request(&text)).expect("marks"))
            .expect("JSON")
            .len();
        let m = ms_per_call(|| {
            black_box(mark_curve(profile_request(black_box(&text))).expect("marks"));
        });
        row(long, "`mark_curve`", reply, m);
        let m = ms_per_call(|| {
            let marks = mark_curve(profile_request(black_box(&text))).expect("marks");
            black_box(serde_json::to_string(&marks).expect("JSON"));
        });
        row(long, "`mark_curve` + JSON", reply, m);
        let reply = serde_json::to_string(&sample_lengths(&curve_dto(&text)).expect("lengths"))
            .expect("JSON")
            .len();
        let m = ms_per_call(|| {
            let s = sample_lengths(&curve_dto(black_box(&text))).expect("lengths");
            black_box(serde_json::to_string(&s).expect("JSON"));
        });
        row(long, "`sample_lengths` (Δt 0.01) + JSON", reply, m);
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
        bench_ops(&mut c);
        c.final_summary();
    }
    summary();
}
