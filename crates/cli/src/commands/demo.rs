//! `trackability demo`: the two engines on a small embedded room with a
//! pinch point, their paths and lengths side by side (a first look;
//! `reproduce` is the main job).

use crate::format::num;
use crate::output::outln;
use crate::Outcome;
use anyhow::{bail, Result};
use std::sync::Arc;
use trackability_geometry::{io, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

/// The embedded domain: a room with three obstacles, one pair touching at a
/// pinch point.
pub(crate) const DEMO_WKT: &str = "POLYGON ((0 0, 20 0, 20 12, 0 12, 0 0), \
    (3 2, 3 10, 5 10, 5 2, 3 2), (8 4, 8 12, 10 12, 10 4, 8 4), (12 1, 12 6, 15 6, 15 1, 12 1), \
    (15 6, 15 11, 17 11, 17 6, 15 6))";

/// Arguments of `trackability demo`.
#[derive(clap::Args, Debug)]
pub(crate) struct DemoArgs {
    /// Print only JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(a: DemoArgs) -> Result<Outcome> {
    let domain = Arc::new(io::wkt_format::parse(DEMO_WKT)?);
    let (from, to) = (Point::new(1.0, 1.0), Point::new(19.0, 11.0));
    let mesh = MeshEngine::new(domain.clone()).shortest_path(from, to)?;
    let vis = VisibilityEngine::new(domain).shortest_path(from, to)?;
    let (Some(m), Some(v)) = (mesh, vis) else {
        bail!("the demo domain is connected: an engine failed")
    };
    let agree = ((m.length - v.length) / v.length).abs() <= 1e-9;
    if a.json {
        let doc = serde_json::json!({
            "schema": 1,
            "status": if agree { "ok" } else { "disagree" },
            "length": m.length,
            "visibility_length": v.length,
            "points": m.points.iter().map(|p| serde_json::json!([p.x, p.y])).collect::<Vec<_>>(),
        });
        outln!("{doc}")?;
    } else {
        outln!("domain: {DEMO_WKT}")?;
        outln!("shortest path from (1, 1) to (19, 11):")?;
        outln!("  mesh engine       length {}", num(m.length))?;
        outln!("  visibility engine length {}", num(v.length))?;
        outln!(
            "  waypoints: {}",
            m.points
                .iter()
                .map(|p| format!("({}, {})", num(p.x), num(p.y)))
                .collect::<Vec<_>>()
                .join(" ")
        )?;
        outln!(
            "engines {}",
            if agree { "agree to 1e-9" } else { "DISAGREE" }
        )?;
    }
    Ok(if agree {
        Outcome::Ok
    } else {
        Outcome::Negative
    })
}
