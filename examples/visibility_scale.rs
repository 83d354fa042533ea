//! How the visibility engine scales where visibility is dense and where it
//! is sparse: seeded domains of each family at each size are built, then
//! the visibility engine is built (its graph) and answers one `path` across
//! the domain, timed together as the command line's `path --engine
//! visibility` pays them (best of `--rounds`, default 3). Prints a markdown
//! table with the graph's size, and per family the growth exponent of the
//! time between consecutive sizes and over the whole range.
//!
//! Families: `round` (squares on a circle inside a round frame), `square`
//! (the same squares inside a square frame, whose four corners every
//! triangulation joins to the ring by fans of thin triangles) and `random`
//! (`seeded::octagon_field`).
//!
//! `cargo run --release --example visibility_scale -- [--rounds R]
//! [FAMILY:N ...]` (default: each family at N = 1,000 to 8,000 graph
//! nodes; `round` has 1.25 vertices per node, the others about one).

use std::sync::Arc;
use std::time::Instant;
use trackability::geometry::{seeded, Domain, Point, ShortestPathEngine, VisibilityEngine};

fn domain(family: &str, n: usize) -> Result<Domain, Box<dyn std::error::Error>> {
    Ok(match family {
        "round" => seeded::squares_on_circle(n, seeded::Frame::Round)?,
        "square" => seeded::squares_on_circle(n, seeded::Frame::Square)?,
        "random" => seeded::octagon_field(n, 5)?,
        other => return Err(format!("unknown family {other:?}: round, square or random").into()),
    })
}

/// Two free points far apart: near opposite corners of the bounding box,
/// pulled in until free.
fn far_pair(d: &Domain) -> Result<(Point, Point), Box<dyn std::error::Error>> {
    let pts = d.random_free_points(64, 3);
    let mut best = None;
    for &a in &pts {
        for &b in &pts {
            let gap = (b - a).norm();
            if best.is_none_or(|(g, _, _)| gap > g) {
                best = Some((gap, a, b));
            }
        }
    }
    let (_, a, b) = best.ok_or("no free points")?;
    Ok((a, b))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut rounds = 3usize;
    let mut runs: Vec<(String, usize)> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--rounds" {
            rounds = args.next().ok_or("--rounds needs a value")?.parse()?;
            continue;
        }
        let (family, n) = a
            .split_once(':')
            .ok_or_else(|| format!("{a:?}: expected FAMILY:N"))?;
        runs.push((family.to_string(), n.replace('_', "").parse()?));
    }
    if runs.is_empty() {
        for family in ["round", "square", "random"] {
            for n in [1000, 2000, 4000, 8000] {
                runs.push((family.to_string(), n));
            }
        }
    }
    println!(
        "| family | vertices | graph nodes | graph edges | build + one path (best of {rounds}) |"
    );
    println!("|---|---|---|---|---|");
    let mut timed: Vec<(String, usize, f64)> = Vec::new();
    for (family, n) in &runs {
        let d = Arc::new(domain(family, *n)?);
        let (a, b) = far_pair(&d)?;
        let mut best = f64::INFINITY;
        let mut size = (0, 0);
        for r in 0..rounds.max(1) {
            eprintln!("{family} {n}: round {} of {rounds}", r + 1);
            let t0 = Instant::now();
            let engine = VisibilityEngine::new(d.clone());
            let path = engine.shortest_path(a, b)?;
            best = best.min(t0.elapsed().as_secs_f64());
            if path.is_none() {
                return Err(format!("{family} {n}: no path between {a:?} and {b:?}").into());
            }
            size = (engine.graph().num_nodes(), engine.graph().num_edges());
        }
        println!(
            "| {family} | {} | {} | {} | {best:.3} s |",
            d.num_vertices(),
            size.0,
            size.1
        );
        timed.push((family.clone(), d.num_vertices(), best));
    }
    let exponent = |(n0, t0): (usize, f64), (n1, t1): (usize, f64)| {
        (t1 / t0).ln() / (n1 as f64 / n0 as f64).ln()
    };
    println!();
    let mut families: Vec<&str> = timed.iter().map(|(f, _, _)| f.as_str()).collect();
    families.dedup();
    for family in families {
        let series: Vec<(usize, f64)> = timed
            .iter()
            .filter(|(f, _, _)| f == family)
            .map(|&(_, n, t)| (n, t))
            .collect();
        if series.len() < 2 {
            continue;
        }
        let steps: Vec<String> = series
            .windows(2)
            .map(|w| format!("{:.2}", exponent(w[0], w[1])))
            .collect();
        println!(
            "{family}: time grows as n^{:.2} from {} to {} vertices (between sizes: {})",
            exponent(series[0], series[series.len() - 1]),
            series[0].0,
            series[series.len() - 1].0,
            steps.join(", ")
        );
    }
    Ok(())
}
