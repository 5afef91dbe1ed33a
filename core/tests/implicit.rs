//! An independent check of Bézier evaluation: the implicitized curves of the
//! `bezier` Python package (`tests/fixtures/reference/bezier-curves.json`,
//! Apache-2.0, see the README beside it). Every sampled point must satisfy
//! the curve's implicit equation `Σ c·x^i·y^j = 0`.

use curvelab_core::{sample, ArcSampling, Curve, CurveKind, Point, Step};
use serde_json::Value;

const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../tests/fixtures/reference/bezier-curves.json"
);

/// An integer, a rational `"p/q"` or a hex float `"-0x1.8p-2"`.
fn number(v: &Value) -> f64 {
    if let Some(x) = v.as_f64() {
        return x;
    }
    let s = v.as_str().expect("a number or a string");
    if let Some((p, q)) = s.split_once('/') {
        return p.trim().parse::<f64>().expect("numerator")
            / q.trim().parse::<f64>().expect("denominator");
    }
    hex_float(s)
}

/// Parses `[-]0x<hex>[.<hex>]p<exp>` exactly (the mantissas here have ≤ 53 bits).
fn hex_float(s: &str) -> f64 {
    let (neg, rest) = match s.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, s),
    };
    let rest = rest.strip_prefix("0x").expect("hex float starts with 0x");
    let (mant, exp) = rest.split_once('p').expect("hex float has an exponent");
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits = format!("{int}{frac}");
    let m = u64::from_str_radix(&digits, 16).expect("hex digits");
    let e: i32 = exp.parse::<i32>().expect("exponent") - 4 * frac.len() as i32;
    let x = m as f64 * 2f64.powi(e);
    if neg {
        -x
    } else {
        x
    }
}

#[test]
fn hex_floats_and_rationals_parse() {
    assert_eq!(hex_float("0x1.8p-1"), 0.75, "0x1.8p-1");
    assert_eq!(hex_float("-0x1p+3"), -8.0, "-0x1p+3");
    assert_eq!(number(&Value::from("3/8")), 0.375, "3/8");
    assert_eq!(
        hex_float("-0x1.1f2347525aff1p-2"),
        -0.28040801468046,
        "a value from the file"
    );
}

#[test]
fn sampled_points_satisfy_the_implicit_equations() {
    let text = std::fs::read_to_string(FIXTURE).expect("fixture is committed");
    let curves: serde_json::Map<String, Value> =
        serde_json::from_str(&text).expect("fixture is JSON");
    let mut checked = 0;
    let mut worst = 0.0f64;
    for (name, curve) in &curves {
        let Some(terms) = curve.get("implicitized").and_then(Value::as_array) else {
            continue;
        };
        let rows = curve["control_points"].as_array().expect("two rows");
        let xs = rows[0].as_array().expect("x row");
        let ys = rows[1].as_array().expect("y row");
        let pts: Vec<Point> = xs
            .iter()
            .zip(ys)
            .map(|(x, y)| Point::new(number(x), number(y)))
            .collect();
        let terms: Vec<(f64, i32, i32)> = terms
            .iter()
            .map(|t| {
                let t = t.as_array().expect("a term");
                (
                    number(&t[0]),
                    t[1].as_i64().expect("power of x") as i32,
                    t[2].as_i64().expect("power of y") as i32,
                )
            })
            .collect();
        let c = Curve::new(CurveKind::BezierN, &pts).expect("valid curve");
        let scale = pts
            .iter()
            .fold(0.0f64, |m, p| m.max(p.x.abs()).max(p.y.abs()));
        let sampling = [ArcSampling::Step(Step::new(0.01).expect("valid step"))];
        for s in sample(&c, &sampling).expect("sampled") {
            let Point { x, y } = s.point;
            let pw = |b: f64, e: i32| if e <= 0 { 1.0 } else { b.abs().powi(e) };
            let f: f64 = terms
                .iter()
                .map(|&(c, i, j)| c * x.powi(i) * y.powi(j))
                .sum();
            // What an error of 1e-15·scale in the point, and rounding in f itself, can make.
            let grad: f64 = terms
                .iter()
                .map(|&(c, i, j)| {
                    let dx = if i > 0 {
                        f64::from(i) * pw(x, i - 1) * pw(y, j)
                    } else {
                        0.0
                    };
                    let dy = if j > 0 {
                        f64::from(j) * pw(x, i) * pw(y, j - 1)
                    } else {
                        0.0
                    };
                    c.abs() * (dx + dy)
                })
                .sum();
            let mag: f64 = terms
                .iter()
                .map(|&(c, i, j)| c.abs() * pw(x, i) * pw(y, j))
                .sum();
            let tol = grad * 1e-15 * scale + 1e-15 * mag;
            assert!(
                f.abs() <= tol,
                "curve #{name} at t = {}: f({x}, {y}) = {f:e}, allowed {tol:e}",
                s.t
            );
            worst = worst.max(f.abs() / tol.max(f64::MIN_POSITIVE));
            checked += 1;
        }
    }
    println!("{checked} points checked; worst |f| / allowed = {worst:.3}");
    assert!(checked > 6000, "only {checked} points were checked");
}
