//! Compares the two engines, and the distance oracle, on seeded random
//! queries over a domain file (`distance`, as the game asks it).
//!
//! `cargo run --release -p trackability-geometry --example compare_engines -- FILE [QUERIES]`
use std::sync::Arc;
use std::time::Instant;
use trackability_geometry::{
    io, DistanceOracle, MeshEngine, ShortestPathEngine, VisibilityEngine, DEFAULT_MEMORY_BUDGET,
};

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
    let t2 = Instant::now();
    let oracle = DistanceOracle::build(domain.clone(), DEFAULT_MEMORY_BUDGET)?;
    println!(
        "distance oracle: {} nodes, {:.1} MiB of tables in {:?}",
        oracle.graph().num_nodes(),
        oracle.table_bytes() as f64 / (1 << 20) as f64,
        t2.elapsed()
    );
    let pts = domain.random_free_points(2 * n, 0x2545_f491);
    let (mut worst, mut tm, mut tv, mut to) = (0.0f64, 0.0, 0.0, 0.0);
    for q in pts.chunks(2) {
        let a = Instant::now();
        let m = mesh.shortest_path(q[0], q[1])?;
        tm += a.elapsed().as_secs_f64();
        let b = Instant::now();
        let v = vis.shortest_path(q[0], q[1])?;
        tv += b.elapsed().as_secs_f64();
        let c = Instant::now();
        let o = oracle.distance(q[0], q[1])?;
        to += c.elapsed().as_secs_f64();
        if o.is_some() != v.is_some()
            || o.zip(v.as_ref())
                .is_some_and(|(o, v)| (o - v.length).abs() > 1e-9 * v.length.max(1.0))
        {
            println!(
                "ORACLE DISAGREES {:?} -> {:?}: oracle {o:?} vis {:?}",
                q[0],
                q[1],
                v.as_ref().map(|p| p.length)
            );
        }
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
    let us = |t: f64| t / n as f64 * 1e6;
    println!(
        "{n} queries: worst relative difference {worst:e}; mesh {:.1} us/query, visibility {:.1} us/query, oracle distance {:.1} us/query",
        us(tm),
        us(tv),
        us(to)
    );
    Ok(())
}
