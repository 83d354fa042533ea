//! Instruction counts against the `polyanya` crate, which do not move with
//! the machine's load: both sides run under `valgrind --tool=callgrind` on
//! the same seeded queries of each map, once with `PEER_SMALL` (default 200)
//! and once with `PEER_BIG` (default 2000) queries, whose difference is the
//! queries' own cost, and once with none: the set-up (start-up, parsing,
//! building).
//! Prints a markdown table of ours/theirs ratios per query, for the set-up
//! and for the whole process at the big count.
//!
//! Run through `bash benches/peer-instructions.sh` (it builds both sides
//! first); `PEER_ONLY=900` keeps the maps whose name contains it (default:
//! brc202d, 900, aurora and 6000, the four); `PEER_ENGINE=oracle`
//! counts the distance oracle instead of the mesh engine, read from an
//! index file built beforehand (so its set-up column is the index's load),
//! within `PEER_BUDGET` bytes (default 1 GiB; below the tables' size the
//! oracle holds hub labels).

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../benches/peers/queries.rs"]
mod queries;
use queries::{map_and_points, queries_csv, RunDir};

const DEFAULT_MAPS: &[&str] = &[
    "poly/brc202d.poly",
    "poly/900.poly",
    "poly/aurora.poly",
    "poly/6000.poly",
];

/// The instructions callgrind counted for one run of `bin` (one round of
/// the queries), or None (said on stderr) if the run failed.
fn instructions(bin: &Path, map: &str, queries: &Path, extra: &[String]) -> Option<u64> {
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .arg(bin)
        .args([map, queries.to_str()?, "1"])
        .args(extra)
        .output()
        .ok()?;
    let err = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        eprintln!(
            "{} failed on {map}: {}",
            bin.display(),
            err.lines().last().unwrap_or("")
        );
        return None;
    }
    // "==123== Collected : 123456789"
    err.lines()
        .find_map(|l| l.split("Collected :").nth(1))
        .and_then(|n| n.trim().parse().ok())
}

fn count(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let Some(data) = common::data_dir("peer_instructions") else {
        return;
    };
    let ours = PathBuf::from("target/release/examples/bench_side");
    let peer = PathBuf::from("benches/peers/polyanya/target/release/polyanya-peer");
    let (small, big) = (count("PEER_SMALL", 200), count("PEER_BIG", 2000));
    assert!(
        small < big,
        "PEER_SMALL ({small}) must be below PEER_BIG ({big})"
    );
    let only = std::env::var("PEER_ONLY").ok();
    let maps: Vec<&str> = match only.as_deref() {
        Some(o) => queries::MAPS
            .iter()
            .copied()
            .filter(|m| m.contains(o))
            .collect(),
        None => DEFAULT_MAPS.to_vec(),
    };
    println!(
        "| map | vertices | per query ours/theirs | ours per query | theirs per query | set-up ours/theirs | whole process ({big} queries) ours/theirs |"
    );
    println!("|---|---|---|---|---|---|---|");
    let dir = RunDir::new();
    for map in maps {
        let Some((domain, pts)) = map_and_points(&data, map, big) else {
            continue;
        };
        let path = data.join(map);
        let (q0, qs, qb) = (
            dir.join("none.csv"),
            dir.join("small.csv"),
            dir.join("big.csv"),
        );
        std::fs::write(&q0, queries_csv(&[])).expect("temp file writable");
        std::fs::write(&qs, queries_csv(&pts[..2 * small])).expect("temp file writable");
        std::fs::write(&qb, queries_csv(&pts)).expect("temp file writable");
        let p = path.to_str().unwrap_or("");
        let Some(ours_extra) = queries::engine_options(&ours, p, &dir) else {
            println!(
                "| {map} | {} | the index failed | | | | |",
                domain.num_vertices()
            );
            continue;
        };
        let side = |bin: &Path, extra: &[String]| {
            Some((
                instructions(bin, p, &q0, extra)?,
                instructions(bin, p, &qs, extra)?,
                instructions(bin, p, &qb, extra)?,
            ))
        };
        let (Some((o0, os, ob)), Some((t0, ts, tb))) = (side(&ours, &ours_extra), side(&peer, &[]))
        else {
            println!(
                "| {map} | {} | a side failed | | | | |",
                domain.num_vertices()
            );
            continue;
        };
        let per_query = |s: u64, b: u64| (b.saturating_sub(s)) as f64 / (big - small) as f64;
        let (oq, tq) = (per_query(os, ob), per_query(ts, tb));
        println!(
            "| {map} | {} | {:.2} | {:.2} M | {:.2} M | {:.2} | {:.2} |",
            domain.num_vertices(),
            oq / tq,
            oq / 1e6,
            tq / 1e6,
            o0 as f64 / t0 as f64,
            ob as f64 / tb as f64,
        );
    }
}
