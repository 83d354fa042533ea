//! Helpers shared by the command-line tests: run the binary, read its
//! output, write input files.
#![allow(dead_code, clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `trackability` binary built for the tests.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_trackability"))
}

/// Runs the binary with `args` and collects its output.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// Runs `play --tracker T --target A --sensor S` followed by `extra`.
pub fn play(tracker: &str, target: &str, sensor: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        "play",
        "--tracker",
        tracker,
        "--target",
        target,
        "--sensor",
        sensor,
    ];
    args.extend_from_slice(extra);
    run(&args)
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A 10 x 10 square with a 2 x 2 hole in the middle.
pub const SQUARE_WITH_HOLE: &str =
    "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 4 6, 6 6, 6 4, 4 4))";
