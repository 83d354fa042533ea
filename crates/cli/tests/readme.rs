//! Every `trackability` command of the README runs as written, from the
//! repository's root, on files in the repository (outputs redirected to a
//! temporary folder). `reproduce` and `fixtures` have tests of their own.

// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The argument lists of the README's commands: `cargo run ... -- ARGS`
/// lines of its shell blocks and inline `` `trackability ARGS` `` spans.
fn readme_commands() -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let mut out = Vec::new();
    let mut in_sh = false;
    for line in text.lines() {
        if line.starts_with("```") {
            in_sh = line == "```sh";
            continue;
        }
        if in_sh {
            if let Some(rest) = line.split_once("-p trackability-cli -- ").map(|(_, r)| r) {
                out.push(rest.split_whitespace().map(String::from).collect());
            }
        } else {
            for span in line.split('`').skip(1).step_by(2) {
                if let Some(rest) = span.strip_prefix("trackability ") {
                    out.push(rest.split_whitespace().map(String::from).collect());
                }
            }
        }
    }
    out
}

#[test]
fn every_readme_command_runs_as_written() {
    let commands = readme_commands();
    assert!(
        commands.len() >= 10,
        "found only {} commands",
        commands.len()
    );
    let tmp = tempfile::tempdir().unwrap();
    // Where each `--out` went, for a later command reading that file
    // (`--index` after `index --out`).
    let mut written = std::collections::HashMap::new();
    let mut ran = 0;
    for (i, args) in commands.iter().enumerate() {
        if matches!(args[0].as_str(), "reproduce" | "fixtures") {
            continue;
        }
        // Outputs go to the temporary folder, not into the checkout.
        let mut args = args.clone();
        for k in 1..args.len() {
            if args[k - 1] == "--out" {
                // Below a folder that does not exist yet, as `out/` does
                // not in a fresh checkout.
                let to = tmp
                    .path()
                    .join(i.to_string())
                    .join(&args[k])
                    .display()
                    .to_string();
                written.insert(args[k].clone(), to.clone());
                args[k] = to;
            } else if args[k - 1] == "--index" {
                if let Some(to) = written.get(&args[k]) {
                    args[k] = to.clone();
                }
            }
        }
        let o = Command::new(env!("CARGO_BIN_EXE_trackability"))
            .args(&args)
            .current_dir(root())
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "README command `trackability {}` failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&o.stderr)
        );
        ran += 1;
    }
    assert!(ran >= 8, "ran only {ran} commands");
}
