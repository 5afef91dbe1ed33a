//! Properties of the project file: export → import → export gives the same
//! bytes, and reading never panics, whatever the input.

use curvelab_core::{
    read_csv, write_csv, write_csv_with_lengths, CsvPreset, CurveKind, Entry, Point, Project,
    Sample,
};
use proptest::prelude::*;

/// Coordinates as the canvas makes them (whole units, two decimals) and any finite f64.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0i32..1000).prop_map(f64::from),
        (-100_000i32..100_000).prop_map(|v| f64::from(v) / 100.0),
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coordinate(), coordinate()).prop_map(|(x, y)| Point::new(x, y))
}

/// A project as the reader makes it: P rows numbered in order, each V after its P.
fn project() -> impl Strategy<Value = Project> {
    let curve = prop::option::of(prop::sample::select(CurveKind::ALL.to_vec()));
    let points = prop::collection::vec((point(), point()), 0..12);
    let metadata = prop::collection::vec(
        ("[A-Za-z][A-Za-z0-9 _#-]{0,8}", "[^\\x00-\\x1f]{0,16}"),
        0..4,
    );
    (
        curve,
        points,
        any::<bool>(),
        any::<bool>(),
        metadata,
        any::<bool>(),
    )
        .prop_map(
            |(curve, points, vectors, drop_last, metadata, length_column)| {
                let mut entries = Vec::new();
                for (i, (p, v)) in points.iter().enumerate() {
                    entries.push(Entry::p(i, *p));
                    if vectors {
                        entries.push(Entry::v(i, *v));
                    }
                }
                if vectors && drop_last && !entries.is_empty() {
                    entries.pop();
                }
                Project {
                    curve,
                    entries,
                    recorded_ts: Vec::new(),
                    metadata,
                    length_column,
                }
            },
        )
}

/// Samples arc by arc, each arc from t = 0 to t = 1 with t going up.
fn samples() -> impl Strategy<Value = Vec<Sample>> {
    prop::collection::vec(
        (
            prop::collection::vec(0.0f64..1.0, 0..8),
            prop::collection::vec(point(), 10),
        ),
        0..4,
    )
    .prop_map(|arcs| {
        let mut samples = Vec::new();
        for (arc, (mut inner, points)) in arcs.into_iter().enumerate() {
            inner.retain(|&t| t > 0.0);
            inner.sort_by(f64::total_cmp);
            inner.dedup();
            let ts = std::iter::once(0.0)
                .chain(inner)
                .chain(std::iter::once(1.0));
            for (t, point) in ts.zip(points.iter().cycle()) {
                samples.push(Sample {
                    arc,
                    t,
                    point: *point,
                });
            }
        }
        samples
    })
}

fn ts_per_arc(samples: &[Sample]) -> Vec<Vec<f64>> {
    let mut arcs: Vec<Vec<f64>> = Vec::new();
    for s in samples {
        if arcs.len() <= s.arc {
            arcs.push(Vec::new());
        }
        arcs[s.arc].push(s.t);
    }
    arcs
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn export_import_export_is_byte_identical(project in project(), samples in samples()) {
        // Any numbers in the s column: the reader checks them and drops them.
        let lengths: Vec<f64> = samples.iter().map(|s| s.point.x).collect();
        for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
            let text = write_csv_with_lengths(&project, &samples, &lengths, preset);
            let back = read_csv(text.as_bytes());
            prop_assert!(back.is_ok(), "{preset:?}: {:?}\n{text}", back.err());
            let back = back.unwrap();
            prop_assert_eq!(&back.entries, &project.entries, "{:?} entries\n{}", preset, text);
            prop_assert_eq!(back.curve, project.curve, "{:?} curve", preset);
            prop_assert_eq!(back.length_column, project.length_column, "{:?} s column", preset);
            prop_assert_eq!(&back.recorded_ts, &ts_per_arc(&samples), "{:?} t values", preset);
            let again = write_csv_with_lengths(&back, &samples, &lengths, preset);
            prop_assert_eq!(&again, &text, "{:?}: export → import → export", preset);
        }
    }

    #[test]
    fn reading_bytes_never_panics(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        if let Ok(project) = read_csv(&bytes) {
            let text = write_csv(&project, &[], CsvPreset::Canonical);
            let back = read_csv(text.as_bytes());
            prop_assert!(back.is_ok(), "{:?}\n{}", back.err(), text);
            prop_assert_eq!(back.unwrap().entries, project.entries, "{}", text);
        }
    }

    #[test]
    fn reading_csv_like_text_never_panics(parts in prop::collection::vec(
        prop_oneof![
            Just("P".to_owned()), Just("v".to_owned()), Just("C".to_owned()),
            Just(",".to_owned()), Just(";".to_owned()), Just("\t".to_owned()),
            Just("\"".to_owned()), Just("\n".to_owned()), Just("\r\n".to_owned()), Just("\r".to_owned()),
            Just("# curve: hermite-n\n".to_owned()), Just("# curvelab 1\n".to_owned()),
            Just("sep=;\n".to_owned()), Just("kind,index,x,y,arc,t\n".to_owned()),
            Just("kind;index;x;y;arc;t;s\n".to_owned()),
            Just("x;y\n".to_owned()), Just("# k: v".to_owned()), Just("\u{FEFF}".to_owned()),
            "[0-9]{1,4}", "[0-9]{1,3}[.,][0-9]{1,3}", Just("1e400".to_owned()), Just("NaN".to_owned()),
            Just("0".to_owned()), Just("1".to_owned()), Just("0.5".to_owned()), Just(" ".to_owned()),
        ],
        0..60,
    )) {
        let text: String = parts.concat();
        match read_csv(text.as_bytes()) {
            Ok(project) => {
                for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
                    let written = write_csv(&project, &[], preset);
                    let back = read_csv(written.as_bytes());
                    prop_assert!(back.is_ok(), "{:?}\n{}", back.err(), written);
                    let back = back.unwrap();
                    prop_assert_eq!(&back.entries, &project.entries, "{}", written);
                    prop_assert_eq!(&back.metadata, &project.metadata, "{}", written);
                }
            }
            Err(e) => {
                let message = e.to_string();
                prop_assert!(!message.is_empty(), "empty message for {:?}", text);
                prop_assert!(e.line().is_some(), "{message}: no line for {text:?}");
            }
        }
    }
}
