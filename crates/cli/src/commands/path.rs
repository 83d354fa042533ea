//! `trackability path`: one shortest path.

use super::endpoints::{explain, snapped};
use super::engine;
use crate::format::{num, parse_point, point_json};
use crate::output::outln;
use crate::Outcome;
use anyhow::Result;
use std::path::PathBuf;

/// Arguments of `trackability path`.
#[derive(clap::Args, Debug)]
pub(crate) struct PathArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map, .yaml).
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
    #[command(flatten)]
    engine: super::EngineArgs,
    /// Print only JSON on stdout (the same as `--format json`).
    #[arg(long, conflicts_with = "format")]
    json: bool,
    /// Output: text (length, then the waypoints), json, or geojson (a
    /// FeatureCollection with the path as a LineString, `length` and
    /// `status` in its properties, and a GeoJSON input's `crs`).
    #[arg(long, value_enum, default_value_t = PathFormat::Text)]
    format: PathFormat,
    /// Move an endpoint inside an obstacle or outside the domain to the
    /// nearest free point (stderr says where and how far; JSON key
    /// `snapped`: the distances moved).
    #[arg(long)]
    snap: bool,
}

/// What `path` prints.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PathFormat {
    /// The length, then one waypoint per line.
    Text,
    /// One JSON object.
    Json,
    /// A GeoJSON FeatureCollection.
    Geojson,
}

pub(crate) fn run(a: PathArgs) -> Result<Outcome> {
    let from = parse_point(&a.from, "--from")?;
    let to = parse_point(&a.to, "--to")?;
    let input = super::load_input(&a.domain, &a.read)?;
    let crs = input.crs;
    let format = if a.json { PathFormat::Json } else { a.format };
    let e = engine(input.domain, &a.engine)?;
    let (from, to, moved) = if a.snap {
        let (from, df) = snapped(e.domain(), from, "start")?;
        let (to, dt) = snapped(e.domain(), to, "goal")?;
        (from, to, Some((df, dt)))
    } else {
        (from, to, None)
    };
    let found = e
        .shortest_path(from, to)
        .map_err(|err| explain(err, e.domain(), &input.origins, input.radius))?;
    let snap_json = moved.map(|(df, dt)| serde_json::json!({"start": df, "goal": dt}));
    if format == PathFormat::Geojson {
        let extra: Vec<(&str, serde_json::Value)> =
            snap_json.iter().map(|s| ("snapped", s.clone())).collect();
        let (feature, outcome) = match &found {
            Some(p) => (
                crate::geojson_out::path_feature(
                    Some(&p.points),
                    Some(p.length),
                    "ok",
                    None,
                    &extra,
                ),
                Outcome::Ok,
            ),
            None => (
                crate::geojson_out::path_feature(None, None, "unreachable", None, &extra),
                Outcome::Negative,
            ),
        };
        outln!(
            "{}",
            crate::geojson_out::collection(vec![feature], crs.as_ref())
        )?;
        return Ok(outcome);
    }
    match found {
        Some(p) => {
            if format == PathFormat::Json {
                let mut doc = serde_json::json!({
                    "schema": 1,
                    "status": "ok",
                    "length": p.length,
                    "points": p.points.iter().map(|&q| point_json(q)).collect::<Vec<_>>(),
                });
                if let Some(s) = &snap_json {
                    doc["snapped"] = s.clone();
                }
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
            if format == PathFormat::Json {
                let mut doc = serde_json::json!({"schema": 1, "status": "unreachable"});
                if let Some(s) = &snap_json {
                    doc["snapped"] = s.clone();
                }
                outln!("{doc}")?;
            } else {
                outln!("unreachable")?;
            }
            Ok(Outcome::Negative)
        }
    }
}
