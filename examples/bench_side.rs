//! Our side of the benchmark table: the mesh engine (or `--engine
//! visibility`) on a domain file, answering the queries of a CSV
//! `sx,sy,tx,ty`. Prints one JSON object like the peer's: build time (the
//! median of ROUNDS builds from the file's text, the file read before),
//! mean query time (ROUNDS rounds of the queries), peak memory and the
//! lengths.
//!
//! `cargo run --release --example bench_side -- MAP QUERIES.csv [ROUNDS] [--engine visibility|oracle] [--index F.idx]`
//!
//! With `--engine oracle --index F.idx` the distance oracle is read from
//! F.idx (the build time is then the load's); `--write-index F.idx` builds
//! the oracle, writes F.idx and answers no query; `--memory-budget B`
//! (bytes, default 1 GiB) bounds the oracle built or read (below its
//! tables' size it builds hub labels).

#[path = "../benches/peers/queries.rs"]
mod queries;

use std::sync::Arc;
use std::time::Instant;
use trackability::geometry::io::{self, scenario};
use trackability::geometry::{
    DistanceOracle, MeshEngine, ShortestPathEngine, VisibilityEngine, DEFAULT_MEMORY_BUDGET,
};

fn peak_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse().ok()))
        })
        .unwrap_or(0)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let (map, queries) = (args.get(1).ok_or("MAP")?, args.get(2).ok_or("QUERIES")?);
    let rounds: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
    };
    let engine_name = flag("--engine").map_or("mesh", String::as_str);
    let budget: u64 = match flag("--memory-budget") {
        Some(b) => b.parse()?,
        None => DEFAULT_MEMORY_BUDGET,
    };
    let qs = scenario::parse_queries_csv(&std::fs::read_to_string(queries)?)?;
    let path = std::path::Path::new(map);
    let format = io::Format::from_path(path).ok_or("unknown format")?;
    let text = std::fs::read_to_string(path)?;
    if let Some(out) = flag("--write-index") {
        let domain = Arc::new(io::parse_domain(&text, format)?);
        let oracle = DistanceOracle::build(domain, budget)?;
        oracle.write_index(std::io::BufWriter::new(std::fs::File::create(out)?))?;
        return Ok(());
    }
    // Build = parsing the text, validation, triangulation, classification
    // and the engine's own structures (the oracle's: reading its index),
    // ROUNDS times, each dropped before the next; the median round counts.
    let mut times = Vec::new();
    let mut built: Option<Box<dyn ShortestPathEngine>> = None;
    for _ in 0..rounds.max(1) {
        drop(built.take());
        let t0 = Instant::now();
        let domain = Arc::new(io::parse_domain(&text, format)?);
        built = Some(match (engine_name, flag("--index")) {
            ("visibility", _) => Box::new(VisibilityEngine::new(domain)),
            ("oracle", Some(index)) => Box::new(DistanceOracle::read_index(
                domain,
                std::io::BufReader::new(std::fs::File::open(index)?),
                budget,
            )?),
            ("oracle", None) => Box::new(DistanceOracle::build(domain, budget)?),
            ("mesh", _) => Box::new(MeshEngine::new(domain)),
            (other, _) => {
                return Err(format!("--engine {other}: mesh, visibility or oracle").into())
            }
        });
        times.push(t0.elapsed().as_secs_f64());
    }
    let engine = built.ok_or("no build")?;
    let build = queries::median(times);
    let mut lengths: Vec<Option<f64>> = Vec::new();
    let t1 = Instant::now();
    for _ in 0..rounds {
        lengths = qs
            .iter()
            .map(|q| engine.distance(q.from, q.to).ok().flatten())
            .collect();
    }
    let per_query = t1.elapsed().as_secs_f64() / (rounds * qs.len().max(1)) as f64;
    let doc = serde_json::json!({
        "side": format!("trackability {engine_name}"),
        "build_s": build,
        "query_s": per_query,
        "peak_kib": peak_kib(),
        "lengths": lengths,
    });
    println!("{doc}");
    Ok(())
}
