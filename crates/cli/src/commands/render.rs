//! `trackability render`: the domain (and optionally its triangulation, its
//! visibility graph and the shortest paths of queries) as SVG, or as
//! GeoJSON for a GIS.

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
    /// Output file: .svg (a picture) or .geojson / .json (the domain, the
    /// triangulation as a MultiPolygon, the visibility graph as a
    /// MultiLineString, the paths as LineStrings, and a GeoJSON input's
    /// crs).
    #[arg(long)]
    out: PathBuf,
}

/// What `render` writes, by the output's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum RenderFormat {
    Svg,
    GeoJson,
}

fn render_format(out: &std::path::Path) -> Result<RenderFormat> {
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => Ok(RenderFormat::Svg),
        Some("geojson" | "json") => Ok(RenderFormat::GeoJson),
        _ => anyhow::bail!(
            "--out {}: the extension chooses the output, .svg or .geojson (or .json)",
            out.display()
        ),
    }
}

pub(crate) fn run(a: RenderArgs) -> Result<Outcome> {
    let format = render_format(&a.out)?;
    let input = super::load_input(&a.domain, &a.read)?;
    let domain = input.domain;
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
    let text = match format {
        RenderFormat::Svg => {
            let title = format!("{}", a.domain.display());
            domain_svg(&domain, a.triangulation, graph.as_ref(), &paths, &title)
        }
        RenderFormat::GeoJson => {
            let features = crate::geojson_out::structure_features(
                &domain,
                a.triangulation,
                graph.as_ref(),
                &paths,
            );
            format!(
                "{}\n",
                crate::geojson_out::collection(features, input.crs.as_ref())
            )
        }
    };
    write_file(&a.out, text)?;
    eprintln!("wrote {}", a.out.display());
    Ok(Outcome::Ok)
}
