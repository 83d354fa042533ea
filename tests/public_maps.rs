//! The public maps of `TRACKABILITY_DATA` (see ../shared/data/README.md):
//! the Iron Harvest answer key reproduced by both engines, and seeded
//! queries on every `.poly` map with the engines agreeing. Skips visibly
//! when the data is absent.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

mod common;

use approx::assert_relative_eq;
use std::sync::Arc;
use trackability::geometry::io::{self, scenario};
use trackability::geometry::{Domain, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

fn random_free_points(d: &Domain, n: usize, seed: u64) -> Vec<Point> {
    d.random_free_points(n, seed)
}

#[test]
fn iron_harvest_answer_key_is_reproduced_by_both_engines() {
    let Some(dir) = common::data_dir("iron_harvest_answer_key") else {
        return;
    };
    let mesh_path = dir.join("mesh/v3-scene_mp_2p_01.mesh");
    let domain = Arc::new(io::load_domain(&mesh_path).expect("the v3 mesh loads"));
    let scen = std::fs::read_to_string(dir.join("mesh/v3-scene_mp_2p_01.mesh.scen"))
        .expect("scen readable");
    let queries = scenario::parse_scen(&scen).expect("scen parses");
    assert_eq!(queries.len(), 2000);
    let mesh = MeshEngine::new(domain.clone());
    let vis = VisibilityEngine::new(domain.clone());
    let mut failures = Vec::new();
    for (i, q) in queries.iter().enumerate() {
        let expected = q.expected.expect("answer key has lengths");
        for (name, engine) in [
            ("mesh", &mesh as &dyn ShortestPathEngine),
            ("visibility", &vis),
        ] {
            match engine.shortest_path(q.from, q.to) {
                // The key is printed with 13 decimals.
                Ok(Some(p)) if ((p.length - expected) / expected.max(1.0)).abs() <= 1e-9 => {}
                other => failures.push(format!(
                    "query {i} ({name}): expected {expected}, got {:?}",
                    other.map(|o| o.map(|p| p.length))
                )),
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn polyanya_v2_arena_mesh_loads_and_agrees_with_the_poly_map() {
    let Some(dir) = common::data_dir("v2_arena_mesh") else {
        return;
    };
    let domain = Arc::new(io::load_domain(dir.join("mesh/v2-arena.mesh")).expect("v2 mesh loads"));
    let mesh = MeshEngine::new(domain.clone());
    let vis = VisibilityEngine::new(domain.clone());
    let pts = random_free_points(&domain, 200, 7);
    for q in pts.chunks(2) {
        let a = mesh.shortest_path(q[0], q[1]).unwrap().map(|p| p.length);
        let b = vis.shortest_path(q[0], q[1]).unwrap().map(|p| p.length);
        match (a, b) {
            (Some(a), Some(b)) => assert_relative_eq!(a, b, max_relative = 1e-9),
            (a, b) => assert_eq!(a, b, "reachability differs for {q:?}"),
        }
    }
}

/// Maps small enough for the visibility engine (about 5k vertices).
const SMALL: &[&str] = &["arena", "Denver_2_256", "brc202d", "AR0602SR", "300"];
/// The large maps: the mesh engine only.
const LARGE: &[&str] = &[
    "CatwalkAlley",
    "aurora",
    "Berlin_0_1024",
    "900",
    "3000",
    "6000",
];

#[test]
fn small_poly_maps_engines_agree_on_seeded_queries() {
    let Some(dir) = common::data_dir("small_poly_maps") else {
        return;
    };
    let mut report = Vec::new();
    for name in SMALL {
        let domain =
            Arc::new(io::load_domain(dir.join(format!("poly/{name}.poly"))).expect("map loads"));
        let mesh = MeshEngine::new(domain.clone());
        let vis = VisibilityEngine::new(domain.clone());
        let pts = random_free_points(&domain, 60, 0x5eed ^ name.len() as u64);
        for q in pts.chunks(2) {
            let a = mesh.shortest_path(q[0], q[1]).unwrap();
            let b = vis.shortest_path(q[0], q[1]).unwrap();
            match (&a, &b) {
                (Some(a), Some(b)) => {
                    if ((a.length - b.length) / b.length).abs() > 1e-9 {
                        report.push(format!(
                            "{name}: {q:?}: mesh {} visibility {}",
                            a.length, b.length
                        ));
                    }
                    for w in a.points.windows(2) {
                        assert!(
                            domain.sight(w[0], w[1]).is_visible(),
                            "{name}: mesh path leaves free space"
                        );
                    }
                }
                (None, None) => {}
                _ => report.push(format!("{name}: {q:?}: reachability differs")),
            }
        }
    }
    assert!(report.is_empty(), "{}", report.join("\n"));
}

#[test]
fn large_poly_maps_load_and_answer_seeded_queries() {
    let Some(dir) = common::data_dir("large_poly_maps") else {
        return;
    };
    for name in LARGE {
        let domain =
            Arc::new(io::load_domain(dir.join(format!("poly/{name}.poly"))).expect("map loads"));
        let mesh = MeshEngine::new(domain.clone());
        let pts = random_free_points(&domain, 10, 99);
        let mut found = 0;
        for q in pts.chunks(2) {
            // Islands (CatwalkAlley) make some pairs unreachable.
            let Some(p) = mesh.shortest_path(q[0], q[1]).unwrap() else {
                continue;
            };
            found += 1;
            assert!(p.length >= (q[1] - q[0]).norm() * (1.0 - 1e-12));
            for w in p.points.windows(2) {
                assert!(
                    domain.sight(w[0], w[1]).is_visible(),
                    "{name}: path leaves free space"
                );
            }
        }
        assert!(found > 0, "{name}: no sampled pair is connected");
        // One source to many targets agrees with single queries.
        let src = pts[0];
        let many = mesh.distances_from(src, &pts).unwrap();
        for (p, d) in pts.iter().zip(&many) {
            let single = mesh.distance(src, *p).unwrap();
            assert_eq!(d.is_some(), single.is_some());
            if let (Some(a), Some(b)) = (d, single) {
                assert_relative_eq!(*a, b, max_relative = 1e-9, epsilon = 1e-12);
            }
        }
    }
}

/// The three benchmark queries on brc202d where our mesh engine and the
/// polyanya crate disagree (`bash benches/peer-table.sh`, 100 queries) all
/// pass through a pinch point, which our polygonal domains let paths
/// cross and polyanya does not. With pinch points closed our lengths are
/// polyanya's (recorded from its run) to its f32 precision.
#[test]
fn brc202d_disagreements_with_polyanya_are_pinch_points() {
    use trackability::geometry::{PinchPoints, PolygonWithHoles};
    let Some(dir) = common::data_dir("brc202d_pinch_points") else {
        return;
    };
    let open = Arc::new(io::load_domain(dir.join("poly/brc202d.poly")).expect("loads"));
    let polys: Vec<PolygonWithHoles> = open.polygons().to_vec();
    let closed = Arc::new(Domain::from_polygons_with(polys, PinchPoints::Closed).expect("valid"));
    let (mo, mc) = (
        MeshEngine::new(open.clone()),
        MeshEngine::new(closed.clone()),
    );
    let vc = VisibilityEngine::new(closed.clone());
    let t = open.triangulation();
    let pinches: Vec<Point> = (0..t.num_vertices())
        .filter(|&v| t.is_pinch(v))
        .map(|v| t.vertex(v))
        .collect();
    let cases = [
        ((366.875, 243.125), (460.625, 350.875), 225.58920288085935),
        ((256.125, 338.125), (478.375, 431.125), 551.106201171875),
        ((426.875, 12.875), (474.625, 436.375), 484.5509338378906),
    ];
    for ((sx, sy), (tx, ty), polyanya) in cases {
        let (a, b) = (Point::new(sx, sy), Point::new(tx, ty));
        let p = mo.shortest_path(a, b).unwrap().unwrap();
        use trackability::geometry::predicates::{collinear_between, orient, Orientation};
        let crosses = p.points.windows(2).any(|w| {
            pinches.iter().any(|&q| {
                orient(w[0], w[1], q) == Orientation::Collinear && collinear_between(w[0], w[1], q)
            })
        });
        assert!(crosses, "the open path crosses a pinch point");
        let c = mc.shortest_path(a, b).unwrap().unwrap().length;
        assert!(c > p.length);
        assert_relative_eq!(c, f64::from(polyanya as f32), max_relative = 2e-6);
        assert_relative_eq!(
            vc.shortest_path(a, b).unwrap().unwrap().length,
            c,
            max_relative = 1e-9
        );
    }
}
