//! Every built-in example of the app (`examples/*.csv`) renders with `curvelab render`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples")
}

/// Width and height from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

#[test]
fn every_example_renders_to_its_own_picture() {
    let mut names: Vec<String> = std::fs::read_dir(examples())
        .expect("the examples folder")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(".csv"))
        .collect();
    names.sort();
    assert!(
        names.len() >= 15,
        "figures 2–8, four tasks, four shapes: {names:?}"
    );

    let dir = std::env::temp_dir().join(format!("curvelab-examples-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let dir_s = dir.to_string_lossy().into_owned();
    let mut args = vec!["render".to_owned()];
    args.extend(names.iter().cloned());
    args.extend(["--out-dir".to_owned(), dir_s, "--indices".to_owned()]);
    let run = Command::new(env!("CARGO_BIN_EXE_curvelab"))
        .args(&args)
        .current_dir(examples())
        .output()
        .expect("the curvelab binary runs");
    assert!(
        run.status.success(),
        "status {:?}, stderr {}",
        run.status.code(),
        String::from_utf8_lossy(&run.stderr)
    );
    for name in &names {
        let png_name = name.replace(".csv", ".png");
        let png = std::fs::read(dir.join(&png_name)).expect("each example has its picture");
        assert_eq!(png_size(&png), (1000, 700), "{png_name} at 1x");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
