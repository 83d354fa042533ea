//! Compares the two engines on seeded random queries over a domain file.
//!
//! `cargo run --release -p trackability-geometry --example compare_engines -- FILE [QUERIES]`
use std::sync::Arc;
use std::time::Instant;
use trackability_geometry::{io, MeshEngine, ShortestPathEngine, VisibilityEngine};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).ok_or("usage: compare_engines FILE [QUERIES]")?;
    let n: usize = args.get(2).map_or(Ok(200), |s| s.parse())?;
    let t0 = Instant::now();
    let domain = Arc::new(io::load_domain(path)?);
    let tri = domain.triangulation();
    println!(
        "loaded {path}: {} vertices, {} free faces, {} turning vertices in {:?}",
        tri.num_vertices(),
        tri.num_free_faces(),
        tri.num_turning_vertices(),
        t0.elapsed()
    );
    let mesh = MeshEngine::new(domain.clone());
    let t1 = Instant::now();
    let vis = VisibilityEngine::new(domain.clone());
    println!(
        "visibility graph: {} edges in {:?}",
        vis.graph().num_edges(),
        t1.elapsed()
    );
    let pts = domain.random_free_points(2 * n, 0x2545_f491);
    let (mut worst, mut tm, mut tv) = (0.0f64, 0.0, 0.0);
    for q in pts.chunks(2) {
        let a = Instant::now();
        let m = mesh.shortest_path(q[0], q[1])?;
        tm += a.elapsed().as_secs_f64();
        let b = Instant::now();
        let v = vis.shortest_path(q[0], q[1])?;
        tv += b.elapsed().as_secs_f64();
        match (m, v) {
            (Some(m), Some(v)) => {
                let rel = (m.length - v.length).abs() / v.length.max(1e-300);
                if rel > 1e-9 {
                    println!(
                        "DISAGREE {:?} -> {:?}: mesh {} vis {}",
                        q[0], q[1], m.length, v.length
                    );
                }
                worst = worst.max(rel);
            }
            (None, None) => {}
            (m, v) => println!(
                "REACH DISAGREE {:?} -> {:?}: mesh {:?} vis {:?}",
                q[0],
                q[1],
                m.map(|p| p.length),
                v.map(|p| p.length)
            ),
        }
    }
    println!("{n} queries: worst relative difference {worst:e}; mesh {:.1} us/query, visibility {:.1} us/query", tm / n as f64 * 1e6, tv / n as f64 * 1e6);
    Ok(())
}
