//! Runs seeded mesh-engine queries on a domain file (for profilers).
//!
//! `cargo run --release -p trackability-geometry --example profile_mesh -- FILE [QUERIES]`
use std::sync::Arc;
use trackability_geometry::{io, MeshEngine};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).ok_or("usage: profile_mesh FILE [QUERIES]")?;
    let n: usize = args.get(2).map_or(Ok(200), |s| s.parse())?;
    let domain = Arc::new(io::load_domain(path)?);
    let mesh = MeshEngine::new(domain.clone());
    let pts = domain.random_free_points(2 * n, 0x2545_f491);
    let t = std::time::Instant::now();
    let (mut total, mut expanded) = (0.0, 0usize);
    for q in pts.chunks(2) {
        let (p, e) = mesh.shortest_path_with_stats(q[0], q[1])?;
        total += p.map_or(0.0, |p| p.length);
        expanded += e;
    }
    println!(
        "{n} queries: {:.1} us/query, {:.0} expansions/query (checksum {total})",
        t.elapsed().as_secs_f64() / n as f64 * 1e6,
        expanded as f64 / n as f64
    );
    Ok(())
}
