//! The peer side of the benchmark table: polyanya 0.18 on a `.poly` map
//! (triangulated, merged and baked as polyanya documents) or a `.mesh`
//! file (loaded directly), answering the queries of a CSV `sx,sy,tx,ty`.
//! Prints one JSON object: build time (the median of ROUNDS builds from the
//! file's text, the file read before), mean query time (ROUNDS rounds of
//! the queries), peak memory and the lengths (null where polyanya finds no
//! path).
//!
//! `cargo run --release -- MAP QUERIES.csv [ROUNDS]`

use glam::Vec2;
use polyanya::{Mesh, PolyanyaFile, Triangulation};
use std::time::Instant;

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

fn read_poly(text: &str) -> Vec<Vec<Vec2>> {
    let mut t = text.split_whitespace();
    assert_eq!(t.next(), Some("poly"));
    assert_eq!(t.next(), Some("1"));
    let rings: usize = t.next().and_then(|s| s.parse().ok()).expect("ring count");
    (0..rings)
        .map(|_| {
            let n: usize = t.next().and_then(|s| s.parse().ok()).expect("vertex count");
            (0..n)
                .map(|_| {
                    let x: f32 = t.next().and_then(|s| s.parse().ok()).expect("x");
                    let y: f32 = t.next().and_then(|s| s.parse().ok()).expect("y");
                    Vec2::new(x, y)
                })
                .collect()
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (map, queries) = (&args[1], &args[2]);
    let rounds: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let qtext = std::fs::read_to_string(queries).expect("queries readable");
    let qs: Vec<(Vec2, Vec2)> = qtext
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<f32> = l
                .split(',')
                .map(|s| s.trim().parse().expect("number"))
                .collect();
            (Vec2::new(f[0], f[1]), Vec2::new(f[2], f[3]))
        })
        .collect();
    // Build = parsing the text (the file read before), triangulating,
    // merging and baking, ROUNDS times, each dropped before the next; the
    // median round counts (as on our side).
    let text = (!map.ends_with(".mesh"))
        .then(|| std::fs::read_to_string(map).expect("poly file readable"));
    let mut times = Vec::new();
    let mut built: Option<Mesh> = None;
    for _ in 0..rounds.max(1) {
        drop(built.take());
        let t0 = Instant::now();
        built = Some(match &text {
            None => {
                let mut m = Mesh::try_from(PolyanyaFile::from_file(map))
                    .expect("polyanya accepts the mesh");
                m.bake();
                m
            }
            Some(text) => {
                let rings = read_poly(text);
                let mut tri = Triangulation::from_outer_edges(&rings[0]);
                tri.add_obstacles(rings[1..].iter().cloned());
                let mut m = tri.as_navmesh();
                m.merge_polygons();
                m.bake();
                m
            }
        });
        times.push(t0.elapsed().as_secs_f64());
    }
    let mesh = built.expect("one build at least");
    times.sort_by(f64::total_cmp);
    let build = times[times.len() / 2];
    let mut lengths: Vec<Option<f32>> = Vec::new();
    let t1 = Instant::now();
    for _ in 0..rounds {
        lengths = qs
            .iter()
            .map(|(a, b)| mesh.path(*a, *b).map(|p| p.length))
            .collect();
    }
    let per_query = t1.elapsed().as_secs_f64() / (rounds * qs.len().max(1)) as f64;
    let doc = serde_json::json!({
        "side": "polyanya 0.18",
        "build_s": build,
        "query_s": per_query,
        "peak_kib": peak_kib(),
        "lengths": lengths,
    });
    println!("{doc}");
}
