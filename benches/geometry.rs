//! Criterion benches of the geometry crate: domain build and mesh-engine
//! queries on the public maps (TRACKABILITY_DATA; skipped visibly when
//! absent), a seeded random-domain series from 1k to 100k vertices, the
//! visibility engine where it is feasible (up to about 5k vertices) and
//! where visibility is dense (squares on a circle, both frames), one
//! source to many targets against independent queries, and large generated
//! grid maps (`.map`: reading, building, querying).
//!
//! The comparison with the polyanya crate runs both sides in the same run:
//! `bash benches/peer-table.sh`.
#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode};
use std::hint::black_box;
use std::sync::Arc;
use trackability::geometry::{io, Domain, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

#[path = "../tests/common/mod.rs"]
mod common;

fn points(d: &Domain, n: usize, seed: u64) -> Vec<Point> {
    d.random_free_points(n, seed)
}

/// A seeded random domain of about `n` vertices (octagons on a grid).
fn random_domain(n: usize, seed: u64) -> Domain {
    trackability::geometry::seeded::octagon_field(n, seed).expect("disjoint octagons")
}

fn public_maps(c: &mut Criterion) {
    let Some(dir) = common::data_dir("public-map benches") else {
        return;
    };
    let maps = [
        "arena",
        "brc202d",
        "AR0602SR",
        "CatwalkAlley",
        "aurora",
        "Berlin_0_1024",
        "300",
        "900",
        "3000",
        "6000",
    ];
    let mut build = c.benchmark_group("build_poly");
    build.sampling_mode(SamplingMode::Flat).sample_size(10);
    for m in maps {
        let text =
            std::fs::read_to_string(dir.join(format!("poly/{m}.poly"))).expect("map readable");
        build.bench_with_input(BenchmarkId::from_parameter(m), &text, |b, t| {
            b.iter(|| black_box(io::parse_domain(t, io::Format::Poly).expect("valid")))
        });
    }
    build.finish();
    let mut query = c.benchmark_group("mesh_query_poly");
    query.sample_size(10);
    for m in maps {
        let d = Arc::new(io::load_domain(dir.join(format!("poly/{m}.poly"))).expect("valid"));
        let e = MeshEngine::new(d.clone());
        let pts = points(&d, 100, 11);
        // Checked once, outside the timed loop.
        assert!(e.distance(pts[0], pts[1]).expect("free points").is_some());
        query.bench_with_input(BenchmarkId::from_parameter(m), &pts, |b, pts| {
            b.iter(|| {
                for q in pts.chunks(2) {
                    black_box(e.distance(q[0], q[1]).ok());
                }
            })
        });
    }
    query.finish();
    let scen = dir.join("mesh/v3-scene_mp_2p_01.mesh");
    if let (Ok(d), Ok(text)) = (
        io::load_domain(&scen),
        std::fs::read_to_string(dir.join("mesh/v3-scene_mp_2p_01.mesh.scen")),
    ) {
        let e = MeshEngine::new(Arc::new(d));
        let qs = io::scenario::parse_scen(&text).expect("scen");
        c.bench_function("mesh_query_scene_mp_2p_01_first_200", |b| {
            b.iter(|| {
                for q in &qs[..200] {
                    black_box(e.distance(q.from, q.to).ok());
                }
            })
        });
    }
}

fn visibility(c: &mut Criterion) {
    let Some(dir) = common::data_dir("public-map benches") else {
        return;
    };
    let mut g = c.benchmark_group("visibility_engine");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for m in ["arena", "Denver_2_256", "brc202d", "AR0602SR", "300"] {
        let d = Arc::new(io::load_domain(dir.join(format!("poly/{m}.poly"))).expect("valid"));
        g.bench_with_input(BenchmarkId::new("build", m), &d, |b, d| {
            b.iter(|| black_box(VisibilityEngine::new(d.clone())))
        });
        let e = VisibilityEngine::new(d.clone());
        let pts = points(&d, 100, 13);
        g.bench_with_input(BenchmarkId::new("query", m), &pts, |b, pts| {
            b.iter(|| {
                for q in pts.chunks(2) {
                    black_box(e.distance(q[0], q[1]).ok());
                }
            })
        });
    }
    g.finish();
}

fn random_series(c: &mut Criterion) {
    let mut g = c.benchmark_group("random_domain_build");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for n in [1_000, 3_000, 10_000, 30_000, 100_000] {
        let d = random_domain(n, 5);
        let polys = d.polygons().to_vec();
        g.bench_with_input(BenchmarkId::from_parameter(n), &polys, |b, p| {
            b.iter(|| black_box(Domain::from_polygons(p.clone()).expect("valid")))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("visibility_graph_build_random");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for n in [500, 1_000, 2_000, 5_000] {
        let d = Arc::new(random_domain(n, 6));
        g.bench_with_input(BenchmarkId::from_parameter(n), &d, |b, d| {
            b.iter(|| black_box(VisibilityEngine::new(d.clone())))
        });
    }
    g.finish();
}

/// The visibility graph where visibility is dense: squares on a circle in
/// both frames (`examples/visibility_scale.rs` measures the growth).
fn dense_visibility(c: &mut Criterion) {
    use trackability::geometry::seeded::{squares_on_circle, Frame};
    let mut g = c.benchmark_group("visibility_graph_build_dense");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for (frame, name) in [(Frame::Round, "round"), (Frame::Square, "square")] {
        for n in [1_000, 2_000] {
            let d = Arc::new(squares_on_circle(n, frame).expect("valid"));
            g.bench_with_input(BenchmarkId::new(name, n), &d, |b, d| {
                b.iter(|| black_box(VisibilityEngine::new(d.clone())))
            });
        }
    }
    g.finish();
}

fn one_to_many(c: &mut Criterion) {
    let d = Arc::new(random_domain(10_000, 7));
    let e = MeshEngine::new(d.clone());
    let pts = points(&d, 2001, 17);
    let src = pts[0];
    let mut g = c.benchmark_group("one_source_many_targets");
    g.sample_size(10);
    for n in [200usize, 1000, 2000] {
        let targets = &pts[1..=n];
        let many = e.distances_from(src, targets).expect("free");
        let single = e.distance(src, targets[0]).expect("free");
        assert!((many[0].unwrap_or(0.0) - single.unwrap_or(0.0)).abs() < 1e-9);
        g.bench_with_input(BenchmarkId::new("distances_from", n), &targets, |b, t| {
            b.iter(|| black_box(e.distances_from(src, t).ok()))
        });
    }
    // Independent queries (the cost is linear in the number of targets).
    let targets = &pts[1..=200];
    g.bench_function("independent_queries/200", |b| {
        b.iter(|| {
            for t in targets {
                black_box(e.distance(src, *t).ok());
            }
        })
    });
    g.finish();
}

/// A seeded city-like grid map of `side` x `side` cells: about `side^2 / 400`
/// blocked rectangles of 2 to 12 cells a side, as Moving AI `.map` text.
fn generated_map(side: usize, seed: u64) -> String {
    let mut rng = trackability::geometry::seeded::Xorshift::from_state(seed | 1);
    let mut cells = vec![b'.'; side * side];
    for _ in 0..side * side / 400 {
        let pick = |rng: &mut trackability::geometry::seeded::Xorshift, n: usize| {
            (rng.next_f64() * n as f64) as usize % n
        };
        let (x, y) = (pick(&mut rng, side), pick(&mut rng, side));
        let (w, h) = (2 + pick(&mut rng, 11), 2 + pick(&mut rng, 11));
        for r in y..(y + h).min(side) {
            for c in x..(x + w).min(side) {
                cells[r * side + c] = b'@';
            }
        }
    }
    let mut text = format!("type octile\nheight {side}\nwidth {side}\nmap\n");
    for row in cells.chunks(side) {
        text.push_str(std::str::from_utf8(row).expect("ASCII"));
        text.push('\n');
    }
    text
}

/// Large generated grid maps: reading a `.map` (tracing the blocked cells
/// into polygons, then the triangulation), and 100 mesh queries on it. No
/// peer reads these formats; the tracing's share is the difference from
/// building the same polygons (`random_domain_build` measures that part).
fn grid_maps(c: &mut Criterion) {
    let mut g = c.benchmark_group("grid_map");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for side in [256usize, 512, 1024] {
        let text = generated_map(side, 11);
        let d = Arc::new(io::grid_map::parse(&text).expect("a map with free cells"));
        eprintln!(
            "grid_map {side}x{side}: {} vertices, {} components",
            d.num_vertices(),
            d.polygons().len()
        );
        g.bench_with_input(BenchmarkId::new("read", side), &text, |b, t| {
            b.iter(|| black_box(io::grid_map::parse(t).expect("valid")))
        });
        let polys = d.polygons().to_vec();
        g.bench_with_input(BenchmarkId::new("build_polygons", side), &polys, |b, p| {
            b.iter(|| black_box(Domain::from_polygons(p.clone()).expect("valid")))
        });
        let e = MeshEngine::new(d.clone());
        let pts = points(&d, 200, 13);
        g.bench_function(BenchmarkId::new("mesh_100_queries", side), |b| {
            b.iter(|| {
                for w in pts.chunks(2) {
                    black_box(e.distance(w[0], w[1]).ok());
                }
            })
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    public_maps,
    visibility,
    dense_visibility,
    random_series,
    one_to_many,
    grid_maps
);
criterion_main!(benches);
