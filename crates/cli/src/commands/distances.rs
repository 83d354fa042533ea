//! `trackability distances`: many queries from a file.

use super::{engine, load, EngineName};
use crate::format::num;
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
    /// Output CSV (default: stdout).
    #[arg(long)]
    out: Option<PathBuf>,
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
    let domain = load(&a.domain, &a.read)?;
    let t0 = Instant::now();
    let e = engine(domain, a.engine);
    let build = t0.elapsed();
    let bar = ProgressBar::new(queries.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} queries ({per_sec}, eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let ids = queries.iter().any(|q| q.id.is_some());
    let mut rows = String::from(if ids {
        "id,sx,sy,tx,ty,length,status\n"
    } else {
        "sx,sy,tx,ty,length,status\n"
    });
    let t1 = Instant::now();
    for q in &queries {
        let (length, status) = match e.distance(q.from, q.to) {
            Ok(Some(l)) => (num(l), "ok"),
            Ok(None) => (String::new(), "unreachable"),
            Err(QueryError::NotInFreeSpace {
                location: PointLocation::Blocked,
                ..
            }) => (String::new(), "blocked"),
            // Outside every outer ring, or beyond the coordinate range that
            // any domain can reach.
            Err(QueryError::NotInFreeSpace { .. } | QueryError::BadCoordinate { .. }) => {
                (String::new(), "outside")
            }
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
    match &a.out {
        Some(p) => write_file(p, rows)?,
        None => stdout_bytes(rows.as_bytes())?,
    }
    Ok(Outcome::Ok)
}
