//! Fuzzes the project file reader: no input may panic, and whatever it reads
//! must write and read back to the same project in both presets.

#![no_main]

use curvelab_core::{read_csv, write_csv, CsvPreset, Point, Sample};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(project) = read_csv(data) else {
        return;
    };
    // The recorded t values, written back as C rows.
    let samples: Vec<Sample> = project
        .recorded_ts
        .iter()
        .enumerate()
        .flat_map(|(arc, ts)| {
            ts.iter().map(move |&t| Sample {
                arc,
                t,
                point: Point::new(0.0, 0.0),
            })
        })
        .collect();
    for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
        let text = write_csv(&project, &samples, preset);
        let back = match read_csv(text.as_bytes()) {
            Ok(back) => back,
            Err(e) => panic!("{preset:?} export does not read back: {e}\n{text}"),
        };
        assert_eq!(
            back, project,
            "{preset:?} export reads back differently\n{text}"
        );
        assert_eq!(
            write_csv(&back, &samples, preset),
            text,
            "{preset:?}: export → import → export differs"
        );
    }
});
