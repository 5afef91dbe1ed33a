//! Fuzzes the exercise file reader: no input may panic, and whatever it reads
//! must write and read back to the same exercise in both presets.

#![no_main]

use curvelab_core::{read_exercise, write_exercise, CsvPreset};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(exercise) = read_exercise(data) else {
        return;
    };
    for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
        let text = write_exercise(&exercise, preset);
        let back = match read_exercise(text.as_bytes()) {
            Ok(back) => back,
            Err(e) => panic!("{preset:?} exercise does not read back: {e}\n{text}"),
        };
        assert_eq!(
            back, exercise,
            "{preset:?} exercise reads back differently\n{text}"
        );
        assert_eq!(
            write_exercise(&back, preset),
            text,
            "{preset:?}: write → read → write differs"
        );
    }
});
