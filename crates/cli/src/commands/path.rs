//! `trackability path`: one shortest path.

use super::{engine, load, EngineName};
use crate::format::{num, parse_point, point_json};
use crate::output::outln;
use crate::Outcome;
use anyhow::Result;
use std::path::PathBuf;

/// Arguments of `trackability path`.
#[derive(clap::Args, Debug)]
pub(crate) struct PathArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map).
    #[arg(long)]
    domain: PathBuf,
    #[command(flatten)]
    read: super::ReadArgs,
    /// Start point `X,Y`.
    #[arg(long, allow_hyphen_values = true)]
    from: String,
    /// Goal point `X,Y`.
    #[arg(long, allow_hyphen_values = true)]
    to: String,
    /// Shortest-path engine.
    #[arg(long, value_enum, default_value_t = EngineName::Mesh)]
    engine: EngineName,
    /// Print only JSON on stdout.
    #[arg(long)]
    json: bool,
}

/// A query error, with the domain's extent when an endpoint lies outside
/// it (so that a user sees at once which coordinates the file uses).
fn explain_outside(
    err: trackability_geometry::QueryError,
    domain: &trackability_geometry::Domain,
) -> anyhow::Error {
    use trackability_geometry::{PointLocation, QueryError};
    match err {
        QueryError::NotInFreeSpace {
            location: PointLocation::Outside,
            ..
        } => {
            let (lo, hi) = domain.bounding_box();
            anyhow::anyhow!(
                "{err}, which spans x {} to {} and y {} to {}",
                num(lo.x),
                num(hi.x),
                num(lo.y),
                num(hi.y)
            )
        }
        other => other.into(),
    }
}

pub(crate) fn run(a: PathArgs) -> Result<Outcome> {
    let from = parse_point(&a.from, "--from")?;
    let to = parse_point(&a.to, "--to")?;
    let domain = load(&a.domain, &a.read)?;
    let e = engine(domain, a.engine);
    let found = e
        .shortest_path(from, to)
        .map_err(|err| explain_outside(err, e.domain()))?;
    match found {
        Some(p) => {
            if a.json {
                let doc = serde_json::json!({
                    "schema": 1,
                    "status": "ok",
                    "length": p.length,
                    "points": p.points.iter().map(|&q| point_json(q)).collect::<Vec<_>>(),
                });
                outln!("{doc}")?;
            } else {
                outln!("length {}", num(p.length))?;
                for q in &p.points {
                    outln!("{} {}", num(q.x), num(q.y))?;
                }
            }
            Ok(Outcome::Ok)
        }
        None => {
            if a.json {
                outln!(
                    "{}",
                    serde_json::json!({"schema": 1, "status": "unreachable"})
                )?;
            } else {
                outln!("unreachable")?;
            }
            Ok(Outcome::Negative)
        }
    }
}
