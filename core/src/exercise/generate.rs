//! The seeded generator of the four tasks: the same task and seed give the same
//! exercise on every machine.
//!
//! Everything is drawn as whole numbers from [`SplitMix64`] and checked in
//! integer arithmetic only (no floating-point function whose last bit may
//! differ between platforms decides anything). Every coordinate is a whole
//! canvas unit.
//!
//! What makes a task look reasonable, checked on the curve's control polygon
//! (its Bézier form for Hermite and Coons), which holds the curve (the convex
//! hull property):
//!
//! - inside the margin of the 1000 × 700 canvas, `60 ≤ x ≤ 940`, `60 ≤ y ≤ 640`
//!   (Hermite vector tips within `40 … 960 × 40 … 660`, to be placed by a click);
//! - x grows strictly along the control polygon, so x grows along the curve:
//!   no loops, no cusps, no curve folding back over itself;
//! - it bends: some control point lies at least 60 units off the chord;
//! - nothing is degenerate: Hermite vectors of at least 150 units, points
//!   far enough apart to be told from each other.
//!
//! Half the seeds mirror the task left to right, so curves run both ways.

use super::random::SplitMix64;
use super::{Exercise, Task};
use crate::{Entry, Point, Project, Tolerance, DEFAULT_TOLERANCE};

/// The tolerance of a sketch task (task 2): 25 canvas units, since a curve drawn
/// freehand with the mouse wavers more than a point placed with a click.
pub const SKETCH_TOLERANCE: Tolerance = Tolerance::SKETCH;

/// The inner margin of the canvas for control points and curves.
const MIN_X: i64 = 60;
const MAX_X: i64 = 940;
const MIN_Y: i64 = 60;
const MAX_Y: i64 = 640;

/// How many candidates are drawn before the fallback task is used (never
/// reached for seeds tested; it keeps the generator total).
const ATTEMPTS: usize = 10_000;

/// The exercise of `task` for `seed`. See the module documentation.
pub fn generate(task: Task, seed: u64) -> Exercise {
    let mut rng = stream(task, seed);
    let points = draw(task, &mut rng).unwrap_or_else(|| fallback(task));
    let points = if rng.coin() {
        points.into_iter().map(|(x, y)| (1000 - x, y)).collect()
    } else {
        points
    };
    let kind = task.kind();
    let per = kind.entries_per_point();
    let entries = points
        .iter()
        .enumerate()
        .map(|(i, &(x, y))| {
            let p = Point::new(x as f64, y as f64);
            if per == 2 && i % 2 == 1 {
                Entry::v(i / 2, p)
            } else {
                Entry::p(i / per, p)
            }
        })
        .collect();
    let key = Project {
        curve: Some(kind),
        entries,
        ..Project::default()
    };
    let (hidden, sketch, tolerance) = match task.answer() {
        Some(hidden) => (hidden, false, DEFAULT_TOLERANCE),
        None => (Vec::new(), true, SKETCH_TOLERANCE),
    };
    Exercise {
        task: Some(task),
        seed: Some(seed),
        key,
        hidden,
        sketch,
        tolerance,
    }
}

/// The random stream of `task` and `seed`: the task is mixed in, so that task 1
/// and task 3 of one seed differ.
fn stream(task: Task, seed: u64) -> SplitMix64 {
    SplitMix64::new(seed ^ u64::from(task.number()).wrapping_mul(0xA076_1D64_78BD_642F))
}

/// The task's points, or `None` when no candidate was good enough.
fn draw(task: Task, rng: &mut SplitMix64) -> Option<Vec<(i64, i64)>> {
    match task {
        Task::HermiteVectors | Task::HermiteSketch => hermite(rng),
        Task::BezierPoints => monotone(rng, 5, 110, 185),
        Task::CoonsPoints => monotone(rng, 4, 150, 260),
    }
}

/// A fixed good task of each kind, should no candidate be good enough.
fn fallback(task: Task) -> Vec<(i64, i64)> {
    match task {
        Task::HermiteVectors | Task::HermiteSketch => {
            vec![(150, 200), (330, 560), (750, 300), (900, 150)]
        }
        Task::BezierPoints => vec![(100, 150), (280, 560), (480, 200), (680, 600), (880, 300)],
        Task::CoonsPoints => vec![(100, 150), (350, 560), (620, 150), (880, 500)],
    }
}

/// A Hermite arc as `[P0, tip0, P1, tip1]`.
fn hermite(rng: &mut SplitMix64) -> Option<Vec<(i64, i64)>> {
    for _ in 0..ATTEMPTS {
        let p0 = (rng.range(60, 260), rng.range(100, 600));
        let t0 = (rng.range(p0.0 + 120, p0.0 + 360), rng.range(40, 660));
        let p1 = (rng.range(600, 800), rng.range(100, 600));
        let t1 = (
            rng.range(p1.0 + 120, (p1.0 + 360).min(960)),
            rng.range(40, 660),
        );
        let (v0, v1) = (sub(t0, p0), sub(t1, p1));
        // The Bézier form, times 3: [3P0, 3P0 + V0, 3P1 − V1, 3P1].
        let b = [
            scale(p0, 3),
            add(scale(p0, 3), v0),
            sub(scale(p1, 3), v1),
            scale(p1, 3),
        ];
        let ok = len2(v0) >= 150 * 150
            && len2(v1) >= 150 * 150
            && len2(sub(p1, p0)) >= 350 * 350
            && b.iter().all(|&q| inside(q, 3))
            && increasing(&b, 3 * 30)
            && bends(&b, 3 * 60);
        if ok {
            return Some(vec![p0, t0, p1, t1]);
        }
    }
    None
}

/// `count` control points with x growing by `gap_lo … gap_hi`, for Bézier and Coons.
fn monotone(
    rng: &mut SplitMix64,
    count: usize,
    gap_lo: i64,
    gap_hi: i64,
) -> Option<Vec<(i64, i64)>> {
    let start_hi = MAX_X - (count as i64 - 1) * gap_hi;
    for _ in 0..ATTEMPTS {
        let mut x = rng.range(MIN_X, start_hi);
        let mut points = Vec::with_capacity(count);
        for i in 0..count {
            if i > 0 {
                x += rng.range(gap_lo, gap_hi);
            }
            points.push((x, rng.range(MIN_Y + 20, MAX_Y - 20)));
        }
        let neighbours_apart = points
            .windows(2)
            .all(|w| len2(sub(w[1], w[0])) >= gap_lo * gap_lo);
        if neighbours_apart
            && bends(&points, 80)
            && len2(sub(points[count - 1], points[0])) >= 350 * 350
        {
            return Some(points);
        }
    }
    None
}

/// Whether `q` (scaled by `s`) is inside the margin.
fn inside(q: (i64, i64), s: i64) -> bool {
    (s * MIN_X..=s * MAX_X).contains(&q.0) && (s * MIN_Y..=s * MAX_Y).contains(&q.1)
}

/// Whether x grows by at least `gap` from each point to the next.
fn increasing(points: &[(i64, i64)], gap: i64) -> bool {
    points.windows(2).all(|w| w[1].0 - w[0].0 >= gap)
}

/// Whether some point lies at least `off` from the chord through the first and
/// last: `|cross(chord, q − first)| ≥ off · |chord|`, compared squared.
fn bends(points: &[(i64, i64)], off: i64) -> bool {
    let (first, last) = (points[0], points[points.len() - 1]);
    let chord = sub(last, first);
    points.iter().any(|&q| {
        let d = sub(q, first);
        let cross = i128::from(chord.0 * d.1 - chord.1 * d.0);
        cross * cross >= i128::from(off * off) * i128::from(len2(chord))
    })
}

fn add(a: (i64, i64), b: (i64, i64)) -> (i64, i64) {
    (a.0 + b.0, a.1 + b.1)
}

fn sub(a: (i64, i64), b: (i64, i64)) -> (i64, i64) {
    (a.0 - b.0, a.1 - b.1)
}

fn scale(a: (i64, i64), s: i64) -> (i64, i64) {
    (a.0 * s, a.1 * s)
}

fn len2(a: (i64, i64)) -> i64 {
    a.0 * a.0 + a.1 * a.1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Curve, CurveKind};

    #[test]
    fn the_same_seed_gives_the_same_task() {
        for task in Task::ALL {
            assert_eq!(generate(task, 17), generate(task, 17), "{task:?}");
            assert_ne!(generate(task, 17).key, generate(task, 18).key, "{task:?}");
        }
    }

    #[test]
    fn a_known_seed_gives_a_known_task() {
        // Pinned, so that a change to the generator (which would give a class
        // different tasks for the same seed) is noticed.
        let ex = generate(Task::BezierPoints, 17);
        let got: Vec<(f64, f64)> = ex.key.placed().iter().map(|p| (p.x, p.y)).collect();
        assert_eq!(got, PINNED_BEZIER_17.to_vec(), "{got:?}");
    }

    const PINNED_BEZIER_17: [(f64, f64); 5] = [
        (841.0, 294.0),
        (684.0, 210.0),
        (554.0, 370.0),
        (383.0, 577.0),
        (214.0, 231.0),
    ];

    #[test]
    fn tasks_have_the_paper_shape() {
        for seed in 0..50 {
            let t1 = generate(Task::HermiteVectors, seed);
            assert_eq!(
                (t1.key.curve, t1.hidden.clone(), t1.sketch),
                (Some(CurveKind::Hermite1), vec![1, 3], false),
                "{t1:?}"
            );
            let t2 = generate(Task::HermiteSketch, seed);
            assert!(
                t2.sketch && t2.hidden.is_empty() && t2.tolerance == SKETCH_TOLERANCE,
                "{t2:?}"
            );
            let t3 = generate(Task::BezierPoints, seed);
            assert_eq!(
                (t3.key.curve, t3.hidden.clone()),
                (Some(CurveKind::BezierN), vec![0, 1, 2, 3, 4]),
                "{t3:?}"
            );
            let t4 = generate(Task::CoonsPoints, seed);
            assert_eq!(
                (t4.key.curve, t4.hidden.clone()),
                (Some(CurveKind::Coons4), vec![0, 1, 2, 3]),
                "{t4:?}"
            );
        }
    }

    #[test]
    fn the_fallbacks_look_reasonable_too() {
        for task in Task::ALL {
            let points = fallback(task);
            let ok = match task {
                Task::HermiteVectors | Task::HermiteSketch => points.iter().all(|&q| inside(q, 1)),
                Task::BezierPoints | Task::CoonsPoints => {
                    points.iter().all(|&q| inside(q, 1))
                        && increasing(&points, 100)
                        && bends(&points, 80)
                }
            };
            assert!(ok, "{task:?}: {points:?}");
        }
    }

    #[test]
    fn tasks_look_reasonable_for_many_seeds() {
        for task in Task::ALL {
            for seed in 0..500 {
                let ex = generate(task, seed);
                let placed = ex.key.placed();
                for p in &placed {
                    assert!(
                        p.x == p.x.round() && p.y == p.y.round(),
                        "{task:?} {seed}: {p:?} not whole"
                    );
                    assert!(
                        (40.0..=960.0).contains(&p.x) && (40.0..=660.0).contains(&p.y),
                        "{task:?} {seed}: {p:?} outside"
                    );
                }
                let curve = Curve::new(task.kind(), &placed).unwrap();
                let mut last_x = None;
                for k in 0..=100 {
                    let p = curve.point(0, f64::from(k) / 100.0).unwrap();
                    assert!(
                        (59.0..=941.0).contains(&p.x) && (59.0..=641.0).contains(&p.y),
                        "{task:?} {seed}: curve at {p:?}"
                    );
                    if let Some(x) = last_x {
                        let dx: f64 = p.x - x;
                        assert!(dx.abs() > 1e-9, "{task:?} {seed}: x stalls at {p:?}");
                    }
                    last_x = Some(p.x);
                }
                assert!(
                    draw(task, &mut stream(task, seed)).is_some(),
                    "{task:?} {seed}: fallback used"
                );
            }
        }
    }
}
