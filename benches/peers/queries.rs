//! What the peer comparisons share: the maps, the seeded queries, how a
//! side is run and how its times are summed up (`examples/peer_table.rs`,
//! `examples/peer_instructions.rs`, `examples/bench_side.rs`,
//! `examples/batch_side.rs`).
#![allow(dead_code)]

use std::path::Path;
use std::process::Command;
use trackability::geometry::{io, Domain, Point};

/// The median of `v` (the upper one of an even count; NaN if empty): how a
/// side's repeated builds and a table's alternations are summed up.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// The seed of every comparison's queries.
pub const QUERY_SEED: u64 = 0x5eed_0001;

/// Map `map` under `data` with `2 * queries` seeded free points (pairs of
/// consecutive points are the queries), or None, said on stderr as
/// SKIPPED, when the map cannot be read.
pub fn map_and_points(data: &Path, map: &str, queries: usize) -> Option<(Domain, Vec<Point>)> {
    let Ok(domain) = io::load_domain(data.join(map)) else {
        eprintln!(
            "SKIPPED {map}: not found or not loadable under {}",
            data.display()
        );
        return None;
    };
    let pts = free_points(&domain, 2 * queries, QUERY_SEED);
    Some((domain, pts))
}

/// The public maps of the table, under TRACKABILITY_DATA.
pub const MAPS: &[&str] = &[
    "poly/arena.poly",
    "poly/brc202d.poly",
    "poly/AR0602SR.poly",
    "poly/CatwalkAlley.poly",
    "poly/aurora.poly",
    "poly/Berlin_0_1024.poly",
    "poly/Denver_2_256.poly",
    "poly/300.poly",
    "poly/900.poly",
    "poly/3000.poly",
    "poly/6000.poly",
    "mesh/v3-scene_mp_2p_01.mesh",
];

/// `n` seeded free points of `d` on a quarter grid offset by 1/8, exactly
/// representable in f32 too (polyanya reads f32).
pub fn free_points(d: &Domain, n: usize, s: u64) -> Vec<Point> {
    let (lo, hi) = d.bounding_box();
    let mut rng = trackability::geometry::seeded::Xorshift::from_state(s);
    let mut out = Vec::new();
    while out.len() < n {
        let x = rng.next_f64();
        let y = rng.next_f64();
        // Integer-and-a-half grid points, exactly representable in f32 too.
        let p = Point::new(
            ((lo.x + x * (hi.x - lo.x)) * 4.0).floor() / 4.0 + 0.125,
            ((lo.y + y * (hi.y - lo.y)) * 4.0).floor() / 4.0 + 0.125,
        );
        if d.contains(p) {
            out.push(p);
        }
    }
    out
}

/// Runs one side and parses the JSON object it prints (None, said on
/// stderr, if it fails).
pub fn run(bin: &Path, args: &[&str]) -> Option<serde_json::Value> {
    let out = Command::new(bin).args(args).output().ok()?;
    if !out.status.success() {
        eprintln!(
            "{} failed: {}",
            bin.display(),
            String::from_utf8_lossy(&out.stderr)
                .lines()
                .last()
                .unwrap_or("")
        );
        return None;
    }
    serde_json::from_slice(&out.stdout).ok()
}

/// Our side's engine options: none for the mesh engine; under
/// `PEER_ENGINE=oracle` the distance oracle, its index written first into
/// `dir` by `ours` (natively: the build is not what is compared) under
/// `PEER_BUDGET` bytes (default 1 GiB). `None`, said on stderr, if the
/// index cannot be written.
pub fn engine_options(ours: &Path, map: &str, dir: &RunDir) -> Option<Vec<String>> {
    if !std::env::var("PEER_ENGINE").is_ok_and(|e| e == "oracle") {
        return Some(Vec::new());
    }
    let (index, none) = (dir.join("oracle.idx"), dir.join("index-queries.csv"));
    std::fs::write(&none, queries_csv(&[])).expect("temp file writable");
    let budget = std::env::var("PEER_BUDGET").unwrap_or_else(|_| (1u64 << 30).to_string());
    let built = Command::new(ours)
        .args([
            map,
            none.to_str().unwrap_or(""),
            "1",
            "--memory-budget",
            &budget,
        ])
        .arg("--write-index")
        .arg(&index)
        .status()
        .is_ok_and(|s| s.success());
    if !built {
        eprintln!("{}: the oracle's index for {map} failed", ours.display());
        return None;
    }
    Some(vec![
        "--engine".into(),
        "oracle".into(),
        "--index".into(),
        index.display().to_string(),
        "--memory-budget".into(),
        budget,
    ])
}

/// The query CSV `sx,sy,tx,ty` of consecutive pairs of points.
pub fn queries_csv(points: &[Point]) -> String {
    let mut csv = String::from("sx,sy,tx,ty\n");
    for q in points.chunks(2) {
        csv.push_str(&format!("{},{},{},{}\n", q[0].x, q[0].y, q[1].x, q[1].y));
    }
    csv
}

/// A directory of this run's query files under the temporary directory,
/// named after the process (so that two comparisons running at once do not
/// overwrite each other's queries), removed when dropped.
pub struct RunDir(std::path::PathBuf);

impl RunDir {
    /// Creates `trackability-peer-<pid>` under the temporary directory.
    pub fn new() -> Self {
        let dir = std::env::temp_dir().join(format!("trackability-peer-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temporary directory writable");
        Self(dir)
    }

    /// The path of file `name` in the directory.
    pub fn join(&self, name: &str) -> std::path::PathBuf {
        self.0.join(name)
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        if let Err(e) = std::fs::remove_dir_all(&self.0) {
            eprintln!("could not remove {}: {e}", self.0.display());
        }
    }
}
