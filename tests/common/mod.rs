//! Shared helpers of the end-to-end tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The public benchmark data folder: `TRACKABILITY_DATA`, else
/// `../shared/data` beside the checkout if it exists. `None` (and a visible
/// message) when absent, so that a clone elsewhere still passes.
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
        println!("{msg}");
        eprintln!("{msg}");
        None
    }
}
