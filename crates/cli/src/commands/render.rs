//! `trackability render`: the domain (and optionally its triangulation, its
//! visibility graph and the shortest paths of queries) as SVG.

use super::load;
use crate::output::write_file;
use crate::pictures::svg::domain_svg;
use crate::Outcome;
use anyhow::{Context, Result};
use std::path::PathBuf;
use trackability_geometry::io::scenario;
use trackability_geometry::{MeshEngine, ShortestPathEngine, VisibilityGraph};

/// Arguments of `trackability render`.
#[derive(clap::Args, Debug)]
pub(crate) struct RenderArgs {
    /// Domain file (.geojson, .json, .wkt, .poly, .mesh, .map, .yaml).
    #[arg(long)]
    domain: PathBuf,
    #[command(flatten)]
    read: super::ReadArgs,
    /// Queries (CSV sx,sy,tx,ty) whose shortest paths are drawn.
    #[arg(long)]
    queries: Option<PathBuf>,
    /// Draw the triangulation of free space.
    #[arg(long)]
    triangulation: bool,
    /// Draw the visibility graph.
    #[arg(long)]
    visibility_graph: bool,
    /// Output SVG file.
    #[arg(long)]
    out: PathBuf,
}

pub(crate) fn run(a: RenderArgs) -> Result<Outcome> {
    let domain = load(&a.domain, &a.read)?;
    let mut paths = Vec::new();
    if let Some(q) = &a.queries {
        let text =
            std::fs::read_to_string(q).with_context(|| format!("{}: cannot read", q.display()))?;
        let qs = scenario::parse_queries_csv(&text).with_context(|| format!("{}", q.display()))?;
        let e = MeshEngine::new(domain.clone());
        for (i, query) in qs.iter().enumerate() {
            match e.shortest_path(query.from, query.to) {
                Ok(Some(p)) => paths.push(p.points),
                Ok(None) => eprintln!("query {}: unreachable (not drawn)", i + 1),
                Err(err) => eprintln!("query {}: {err} (not drawn)", i + 1),
            }
        }
    }
    let graph = a.visibility_graph.then(|| VisibilityGraph::build(&domain));
    let title = format!("{}", a.domain.display());
    let svg = domain_svg(&domain, a.triangulation, graph.as_ref(), &paths, &title);
    write_file(&a.out, svg)?;
    eprintln!("wrote {}", a.out.display());
    Ok(Outcome::Ok)
}
