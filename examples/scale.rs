//! How the build and the mesh engine scale: seeded octagon fields
//! (`seeded::octagon_field`) of 100,000 and 1,000,000 vertices (or the
//! sizes given) are built from their polygons, timed (best of `--rounds`,
//! default 3, the polygons prepared beforehand), and answer `--queries`
//! (default 100) seeded mesh queries; the process's peak memory is read
//! after each size. Prints a markdown table and, for the last size against
//! the first, the build time over its n log n expectation and over a
//! linear one.
//!
//! `cargo run --release --example scale -- [--rounds R] [--queries Q] [N ...]`

use std::sync::Arc;
use std::time::Instant;
use trackability::geometry::{seeded, Domain, MeshEngine, ShortestPathEngine};

fn peak_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| {
                l.split_whitespace()
                    .nth(1)
                    .and_then(|v| v.parse::<f64>().ok())
            })
        })
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut rounds = 3usize;
    let mut queries = 100usize;
    let mut sizes = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rounds" => rounds = args.next().ok_or("--rounds needs a value")?.parse()?,
            "--queries" => queries = args.next().ok_or("--queries needs a value")?.parse()?,
            n => sizes.push(n.replace('_', "").parse::<usize>()?),
        }
    }
    if sizes.is_empty() {
        sizes = vec![100_000, 1_000_000];
    }
    println!(
        "| vertices | build (best of {rounds}) | per query ({queries} mesh queries) | peak MiB |"
    );
    println!("|---|---|---|---|");
    let mut builds = Vec::new();
    for &n in &sizes {
        let polygons = seeded::octagon_field(n, 5)?.polygons().to_vec();
        let mut best = f64::INFINITY;
        let mut domain = None;
        for r in 0..rounds.max(1) {
            eprintln!("building {n} vertices, round {} of {rounds}", r + 1);
            // The last round's domain goes first: the peak is one domain's.
            drop(domain.take());
            let t0 = Instant::now();
            let d = Domain::from_polygons(polygons.clone())?;
            best = best.min(t0.elapsed().as_secs_f64());
            domain = Some(d);
        }
        let domain = Arc::new(domain.ok_or("no round ran")?);
        let vertices = domain.num_vertices();
        let engine = MeshEngine::new(domain.clone());
        let pts = domain.random_free_points(2 * queries, 11);
        let t0 = Instant::now();
        let mut found = 0;
        for q in pts.chunks(2) {
            if engine.distance(q[0], q[1])?.is_some() {
                found += 1;
            }
        }
        let per_query = t0.elapsed().as_secs_f64() / queries.max(1) as f64;
        if found != queries {
            return Err(format!("{} of {queries} queries found no path", queries - found).into());
        }
        println!(
            "| {vertices} | {:.3} s | {:.1} us | {:.0} |",
            best,
            per_query * 1e6,
            peak_mib()
        );
        builds.push((vertices as f64, best));
    }
    if let (Some(&(n0, t0)), Some(&(n1, t1))) = (builds.first(), builds.last()) {
        if n1 > n0 {
            let nlogn = (n1 * n1.ln()) / (n0 * n0.ln());
            println!(
                "\nbuild {n1} / {n0} vertices: {:.2}x the time, {:.2}x of n log n's growth, {:.2}x of linear growth",
                t1 / t0,
                (t1 / t0) / nlogn,
                (t1 / t0) / (n1 / n0)
            );
        }
    }
    Ok(())
}
