//! The benchmark table against the `polyanya` crate: for every public map
//! (TRACKABILITY_DATA), the same seeded queries are answered by our mesh
//! engine and by polyanya 0.18, each in its own process, alternately
//! (PEER_ALTERNATIONS times, default 7); a ratio is the median of the
//! alternations' ratios, pair by pair, a time the median of its side.
//! Prints a markdown table. `PEER_ENGINE=oracle` (`PEER_BUDGET=BYTES`)
//! compares the distance oracle instead, read from an index written
//! first (its build column is then the index's load).
//!
//! Run through `bash benches/peer-table.sh` (it builds both sides first).

use std::path::PathBuf;

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../benches/peers/queries.rs"]
mod queries;
use queries::{map_and_points, median, queries_csv, run, RunDir, MAPS};

fn main() {
    let Some(data) = common::data_dir("peer_table") else {
        return;
    };
    let ours = PathBuf::from("target/release/examples/bench_side");
    let peer = PathBuf::from("benches/peers/polyanya/target/release/polyanya-peer");
    let only = std::env::var("PEER_ONLY").ok();
    let queries: usize = std::env::var("PEER_QUERIES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let alternations: usize = std::env::var("PEER_ALTERNATIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    println!("| map | vertices | build ours/theirs | query ours/theirs | ours per query | theirs per query | peak MiB ours / theirs | max rel. length diff | disagreements |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let dir = RunDir::new();
    for map in MAPS
        .iter()
        .filter(|m| only.as_deref().is_none_or(|o| m.contains(o)))
    {
        let Some((domain, pts)) = map_and_points(&data, map, queries) else {
            continue;
        };
        let path = data.join(map);
        let qfile = dir.join("queries.csv");
        std::fs::write(&qfile, queries_csv(&pts)).expect("temp file writable");
        let (p, q) = (path.to_str().unwrap_or(""), qfile.to_str().unwrap_or(""));
        let Some(engine) = queries::engine_options(&ours, p, &dir) else {
            println!(
                "| {map} | {} | - | - | - | - | - | - | the index failed |",
                domain.num_vertices()
            );
            continue;
        };
        let ours_args: Vec<&str> = [p, q, "3"]
            .into_iter()
            .chain(engine.iter().map(String::as_str))
            .collect();
        // Pair by pair: each alternation's ratios, so that a drift of
        // the machine's speed falls on both sides of a pair.
        let mut pairs: Vec<(serde_json::Value, serde_json::Value)> = Vec::new();
        for _ in 0..alternations {
            if let (Some(o), Some(t)) = (run(&ours, &ours_args), run(&peer, &[p, q, "3"])) {
                pairs.push((o, t));
            }
        }
        let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
        let of = |k: &'static str| {
            (
                median(pairs.iter().map(|(o, t)| f(o, k) / f(t, k)).collect()),
                median(pairs.iter().map(|(o, _)| f(o, k)).collect()),
                median(pairs.iter().map(|(_, t)| f(t, k)).collect()),
            )
        };
        let Some((o, t)) = pairs.first() else {
            println!(
                "| {map} | {} | - | - | - | - | - | - | a side failed |",
                domain.num_vertices()
            );
            continue;
        };
        let (lo, lt) = (
            o["lengths"].as_array().cloned().unwrap_or_default(),
            t["lengths"].as_array().cloned().unwrap_or_default(),
        );
        let mut max_rel = 0.0f64;
        let mut disagree = 0;
        for (i, (a, b)) in lo.iter().zip(&lt).enumerate() {
            match (a.as_f64(), b.as_f64()) {
                (Some(a), Some(b)) => {
                    let r = (a - b).abs() / a.max(1e-9);
                    if r > 1e-4 {
                        disagree += 1;
                    } else {
                        max_rel = max_rel.max(r);
                    }
                }
                (None, None) => {}
                _ => disagree += 1,
            }
            if std::env::var_os("PEER_VERBOSE").is_some()
                && (a
                    .as_f64()
                    .zip(b.as_f64())
                    .is_none_or(|(a, b)| (a - b).abs() / a.max(1e-9) > 1e-4))
            {
                let q = &pts[2 * i..2 * i + 2];
                eprintln!(
                    "disagreement on {map}: query {i} ({}, {}) -> ({}, {}): ours {a} theirs {b}",
                    q[0].x, q[0].y, q[1].x, q[1].y
                );
            }
        }
        let build_ratio = if map.ends_with(".mesh") {
            "(loaded)".to_string()
        } else {
            format!("{:.2}", of("build_s").0)
        };
        let (query_ratio, ours_q, theirs_q) = of("query_s");
        println!(
            "| {map} | {} | {build_ratio} | {query_ratio:.2} | {:.1} us | {:.1} us | {:.1} / {:.1} | {max_rel:.1e} | {disagree} |",
            domain.num_vertices(),
            ours_q * 1e6,
            theirs_q * 1e6,
            f(o, "peak_kib") / 1024.0,
            f(t, "peak_kib") / 1024.0,
        );
    }
}
