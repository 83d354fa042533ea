//! `trackability distances`: many queries from a file.

use super::{engine, EngineName};
use crate::format::num;
use crate::geojson_out;
use crate::output::{stdout_bytes, write_file};
use crate::Outcome;
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::time::Instant;
use trackability_geometry::io::scenario::{self, Query};
use trackability_geometry::{PointLocation, QueryError};

/// Arguments of `trackability distances`.
#[derive(clap::Args, Debug)]
pub(crate) struct DistancesArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map).
    #[arg(long)]
    domain: PathBuf,
    #[command(flatten)]
    read: super::ReadArgs,
    /// Query CSV with the columns `sx,sy,tx,ty` and optionally `id` (kept
    /// as the output's first column).
    #[arg(long, conflicts_with = "scen", required_unless_present = "scen")]
    queries: Option<PathBuf>,
    /// Moving AI / Polyanya scenario file.
    #[arg(long)]
    scen: Option<PathBuf>,
    /// Shortest-path engine.
    #[arg(long, value_enum, default_value_t = EngineName::Mesh)]
    engine: EngineName,
    /// Output file (default: stdout).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Output: csv (`sx,sy,tx,ty,length,status`, `id` first if the queries
    /// have ids) or geojson (a FeatureCollection of the paths as
    /// LineStrings, `length`, `status` and `id` in properties, none for a
    /// query without a path, and a GeoJSON input's `crs`).
    #[arg(long, value_enum, default_value_t = DistancesFormat::Csv)]
    format: DistancesFormat,
}

/// What `distances` writes.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DistancesFormat {
    /// One CSV row per query.
    Csv,
    /// A GeoJSON FeatureCollection, one feature per query (each with its
    /// path: slower than csv, which measures lengths only).
    Geojson,
}

/// A query's status word and its error, if any.
fn status_of(e: &QueryError) -> &'static str {
    match e {
        QueryError::NotInFreeSpace {
            location: PointLocation::Blocked,
            ..
        } => "blocked",
        // Outside every outer ring, or beyond the coordinate range that
        // any domain can reach.
        QueryError::NotInFreeSpace { .. } | QueryError::BadCoordinate { .. } => "outside",
    }
}

fn read_queries(a: &DistancesArgs) -> Result<Vec<Query>> {
    let (path, csv) = match (&a.queries, &a.scen) {
        (Some(q), None) => (q, true),
        (None, Some(s)) => (s, false),
        _ => bail!("give exactly one of --queries and --scen"),
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let parsed = if csv {
        scenario::parse_queries_csv(&text)
    } else {
        scenario::parse_scen(&text)
    };
    parsed.with_context(|| format!("{}", path.display()))
}

pub(crate) fn run(a: DistancesArgs) -> Result<Outcome> {
    let queries = read_queries(&a)?;
    let (domain, crs) = super::load_with_crs(&a.domain, &a.read)?;
    let t0 = Instant::now();
    let e = engine(domain, a.engine);
    let build = t0.elapsed();
    let bar = ProgressBar::new(queries.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} queries ({per_sec}, eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let ids = queries.iter().any(|q| q.id.is_some());
    let mut features = Vec::new();
    let mut rows = String::from(if ids {
        "id,sx,sy,tx,ty,length,status\n"
    } else {
        "sx,sy,tx,ty,length,status\n"
    });
    let t1 = Instant::now();
    for q in &queries {
        if a.format == DistancesFormat::Geojson {
            let feature = match e.shortest_path(q.from, q.to) {
                Ok(Some(p)) => geojson_out::path_feature(
                    Some(&p.points),
                    Some(p.length),
                    "ok",
                    q.id.as_deref(),
                    &[],
                ),
                Ok(None) => {
                    geojson_out::path_feature(None, None, "unreachable", q.id.as_deref(), &[])
                }
                Err(err) => {
                    geojson_out::path_feature(None, None, status_of(&err), q.id.as_deref(), &[])
                }
            };
            features.push(feature);
            bar.inc(1);
            continue;
        }
        let (length, status) = match e.distance(q.from, q.to) {
            Ok(Some(l)) => (num(l), "ok"),
            Ok(None) => (String::new(), "unreachable"),
            Err(err) => (String::new(), status_of(&err)),
        };
        if let Some(id) = &q.id {
            rows.push_str(id);
            rows.push(',');
        }
        rows.push_str(&format!(
            "{},{},{},{},{length},{status}\n",
            num(q.from.x),
            num(q.from.y),
            num(q.to.x),
            num(q.to.y)
        ));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let secs = t1.elapsed().as_secs_f64();
    eprintln!(
        "{} queries in {:.3} s ({:.0} queries/s; engine built in {:.3} s)",
        queries.len(),
        secs,
        queries.len() as f64 / secs.max(1e-9),
        build.as_secs_f64()
    );
    if a.format == DistancesFormat::Geojson {
        rows = format!("{}\n", geojson_out::collection(features, crs.as_ref()));
    }
    match &a.out {
        Some(p) => write_file(p, rows)?,
        None => stdout_bytes(rows.as_bytes())?,
    }
    Ok(Outcome::Ok)
}
