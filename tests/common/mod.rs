//! Shared helpers of the end-to-end tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The public benchmark data folder: `TRACKABILITY_DATA`, else
/// `../shared/data` beside the checkout if it exists. `None` (and a visible
/// message) when absent, so that a clone elsewhere still passes; under
/// `CI=true` a missing folder fails the test.
pub fn data_dir(test: &str) -> Option<PathBuf> {
    let dir = match std::env::var_os("TRACKABILITY_DATA") {
        Some(d) => PathBuf::from(d),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"),
    };
    if dir.join("poly").is_dir() || dir.join("mesh").is_dir() {
        Some(dir)
    } else {
        let msg = format!(
            "SKIPPED {test}: public map data not found at {} (set TRACKABILITY_DATA; see README)",
            dir.display()
        );
        // On CI the data is part of the run (../shared beside the clone):
        // its absence is a failure, not a skip.
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true and the public map data is missing: {msg}"
        );
        println!("{msg}");
        eprintln!("{msg}");
        None
    }
}
