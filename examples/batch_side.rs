//! The Rust side of the Python binding's benchmark: `distances_batch` on a
//! domain file and the queries of a CSV `sx,sy,tx,ty`, the mesh engine
//! built and warmed up first, then timed over several rounds. Prints one
//! JSON object: the median and the smallest round in seconds, the number
//! of queries and how many have a path. `python/benchmarks/bench.py` runs
//! it beside `Domain.distances` on the same queries.
//!
//! `cargo run --release --example batch_side -- MAP QUERIES.csv [ROUNDS]`

#[path = "../benches/peers/queries.rs"]
mod queries;

use std::sync::Arc;
use std::time::Instant;
use trackability::geometry::io::{self, scenario};
use trackability::geometry::{distances_batch, MeshEngine, Point};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let (map, queries) = (args.get(1).ok_or("MAP")?, args.get(2).ok_or("QUERIES")?);
    let rounds: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(5);
    let qs = scenario::parse_queries_csv(&std::fs::read_to_string(queries)?)?;
    let pairs: Vec<(Point, Point)> = qs.iter().map(|q| (q.from, q.to)).collect();
    let domain = Arc::new(io::load_domain(map)?);
    let engine = MeshEngine::new(domain);
    // The warm-up round answers every query once (as the Python side's
    // does): lazily built parts are built before the clock runs.
    let found = distances_batch(&engine, &pairs)
        .iter()
        .filter(|r| matches!(r, Ok(Some(_))))
        .count();
    let times: Vec<f64> = (0..rounds.max(1))
        .map(|_| {
            let t0 = Instant::now();
            std::hint::black_box(distances_batch(&engine, &pairs));
            t0.elapsed().as_secs_f64()
        })
        .collect();
    let fastest = times.iter().copied().fold(f64::INFINITY, f64::min);
    println!(
        "{{\"median_s\": {:?}, \"min_s\": {:?}, \"queries\": {}, \"found\": {found}}}",
        queries::median(times),
        fastest,
        pairs.len()
    );
    Ok(())
}
