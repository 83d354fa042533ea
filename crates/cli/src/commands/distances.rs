//! `trackability distances`: many queries from a file.

use super::endpoints::snap_quietly;
use super::engine;
use crate::format::num;
use crate::geojson_out;
use crate::output::{stdout_bytes, write_file};
use crate::Outcome;
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::time::Instant;
use trackability_geometry::io::scenario::{self, Query};
use trackability_geometry::{distances_batch, Path, Point, QueryError, ShortestPathEngine};

/// Arguments of `trackability distances`.
#[derive(clap::Args, Debug)]
pub(crate) struct DistancesArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map, .yaml).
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
    #[command(flatten)]
    engine: super::EngineArgs,
    /// Output file (default: stdout).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Output: csv (`sx,sy,tx,ty,length,status`, `id` first if the queries
    /// have ids) or geojson (a FeatureCollection of the paths as
    /// LineStrings, `length`, `status` and `id` in properties, none for a
    /// query without a path, and a GeoJSON input's `crs`).
    #[arg(long, value_enum, default_value_t = DistancesFormat::Csv)]
    format: DistancesFormat,
    /// Move endpoints inside an obstacle or outside the domain to the
    /// nearest free point; the distances moved are the CSV's last columns
    /// `snapped_start,snapped_goal` (GeoJSON: the property `snapped`;
    /// empty where no free point is near, and the query is answered as
    /// given).
    #[arg(long)]
    snap: bool,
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

/// One query answered: its path or length, its status and, with `--snap`,
/// how far each endpoint moved.
struct Answer {
    path: Option<Path>,
    length: Option<f64>,
    status: &'static str,
    snapped: Option<(f64, f64)>,
}

/// A query's endpoints, moved to the nearest free points with `--snap`
/// (with the distances moved), else as given.
fn endpoints(
    e: &dyn ShortestPathEngine,
    q: &Query,
    snap: bool,
) -> (Point, Point, Option<(f64, f64)>) {
    if !snap {
        return (q.from, q.to, None);
    }
    match (
        snap_quietly(e.domain(), q.from),
        snap_quietly(e.domain(), q.to),
    ) {
        (Ok((from, df)), Ok((to, dt))) => (from, to, Some((df, dt))),
        // No free point near an endpoint (a coordinate beyond the
        // predicates' range): the query as given, which says why.
        _ => (q.from, q.to, None),
    }
}

/// How many queries are answered between two updates of the progress bar
/// (each batch in parallel).
const BATCH: usize = 4096;

/// Answers the queries: their lengths in parallel batches
/// ([`distances_batch`]), or their paths for GeoJSON (whose features draw
/// them).
fn answers(
    e: &(dyn ShortestPathEngine + Sync),
    queries: &[Query],
    snap: bool,
    paths: bool,
    bar: &ProgressBar,
) -> Vec<Answer> {
    let status = |r: Result<Option<f64>, QueryError>| match r {
        Ok(Some(l)) => (Some(l), "ok"),
        Ok(None) => (None, "unreachable"),
        Err(err) => (None, err.status()),
    };
    let mut out = Vec::with_capacity(queries.len());
    for chunk in queries.chunks(BATCH) {
        let ends: Vec<_> = chunk.iter().map(|q| endpoints(e, q, snap)).collect();
        if paths {
            for &(from, to, snapped) in &ends {
                let found = e.shortest_path(from, to);
                let (length, st) = match &found {
                    Ok(Some(p)) => (Some(p.length), "ok"),
                    Ok(None) => (None, "unreachable"),
                    Err(err) => (None, err.status()),
                };
                out.push(Answer {
                    path: found.ok().flatten(),
                    length,
                    status: st,
                    snapped,
                });
            }
        } else {
            let pairs: Vec<(Point, Point)> = ends.iter().map(|&(f, t, _)| (f, t)).collect();
            for (r, &(_, _, snapped)) in distances_batch(e, &pairs).into_iter().zip(&ends) {
                let (length, st) = status(r);
                out.push(Answer {
                    path: None,
                    length,
                    status: st,
                    snapped,
                });
            }
        }
        bar.inc(chunk.len() as u64);
    }
    out
}

pub(crate) fn run(a: DistancesArgs) -> Result<Outcome> {
    let queries = read_queries(&a)?;
    let input = super::load_input(&a.domain, &a.read)?;
    let t0 = Instant::now();
    let e = engine(input.domain, &a.engine)?;
    let build = t0.elapsed();
    let bar = ProgressBar::new(queries.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} queries ({per_sec}, eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let geojson = a.format == DistancesFormat::Geojson;
    let t1 = Instant::now();
    let answers = answers(e.as_ref(), &queries, a.snap, geojson, &bar);
    bar.finish_and_clear();
    let secs = t1.elapsed().as_secs_f64();
    eprintln!(
        "{} queries in {:.3} s ({:.0} queries/s; engine built in {:.3} s)",
        queries.len(),
        secs,
        queries.len() as f64 / secs.max(1e-9),
        build.as_secs_f64()
    );
    let rows = if geojson {
        let features = queries
            .iter()
            .zip(&answers)
            .map(|(q, r)| {
                let extra: Vec<(&str, serde_json::Value)> = r
                    .snapped
                    .iter()
                    .map(|(df, dt)| ("snapped", serde_json::json!({"start": df, "goal": dt})))
                    .collect();
                geojson_out::path_feature(
                    r.path.as_ref().map(|p| p.points.as_slice()),
                    r.length,
                    r.status,
                    q.id.as_deref(),
                    &extra,
                )
            })
            .collect();
        format!(
            "{}\n",
            geojson_out::collection(features, input.crs.as_ref())
        )
    } else {
        csv_rows(&queries, &answers, a.snap)
    };
    match &a.out {
        Some(p) => write_file(p, rows)?,
        None => stdout_bytes(rows.as_bytes())?,
    }
    Ok(Outcome::Ok)
}

/// The CSV: `id` first if the queries have ids, `snapped_start` and
/// `snapped_goal` last with `--snap` (empty where no free point was found).
fn csv_rows(queries: &[Query], answers: &[Answer], snap: bool) -> String {
    let ids = queries.iter().any(|q| q.id.is_some());
    let mut rows = String::new();
    if ids {
        rows.push_str("id,");
    }
    rows.push_str("sx,sy,tx,ty,length,status");
    if snap {
        rows.push_str(",snapped_start,snapped_goal");
    }
    rows.push('\n');
    for (q, r) in queries.iter().zip(answers) {
        if ids {
            rows.push_str(q.id.as_deref().unwrap_or(""));
            rows.push(',');
        }
        rows.push_str(&format!(
            "{},{},{},{},{},{}",
            num(q.from.x),
            num(q.from.y),
            num(q.to.x),
            num(q.to.y),
            r.length.map(num).unwrap_or_default(),
            r.status
        ));
        if snap {
            match r.snapped {
                Some((df, dt)) => rows.push_str(&format!(",{},{}", num(df), num(dt))),
                None => rows.push_str(",,"),
            }
        }
        rows.push('\n');
    }
    rows
}
