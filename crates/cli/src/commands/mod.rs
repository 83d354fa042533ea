//! One module per subcommand.

pub(crate) mod demo;
pub(crate) mod distances;
mod endpoints;
pub(crate) mod fixtures;
pub(crate) mod index;
pub(crate) mod obstacle_game;
pub(crate) mod path;
pub(crate) mod play;
pub(crate) mod render;
pub(crate) mod reproduce;
pub(crate) mod sweep;

use anyhow::{Context, Result};
use std::path::Path;
use std::sync::Arc;
use trackability_geometry::{
    io, DistanceOracle, Domain, MeshEngine, ShortestPathEngine, VisibilityEngine,
    DEFAULT_MEMORY_BUDGET,
};

/// The shortest-path engines selectable with `--engine`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum EngineName {
    /// Polyanya-style interval search over the triangulation (fast).
    #[default]
    Mesh,
    /// Visibility graph plus A* (the reference).
    Visibility,
    /// The distance oracle: tables of the shortest lengths between turning
    /// vertices, read from `--index` (see `trackability index`), or built
    /// at start without one.
    Oracle,
}

/// The engine options of `path` and `distances`.
#[derive(clap::Args, Clone, Debug)]
pub(crate) struct EngineArgs {
    /// Shortest-path engine.
    #[arg(long, value_enum, default_value_t = EngineName::Mesh)]
    engine: EngineName,
    /// The distance oracle's index file (`trackability index`), for
    /// `--engine oracle`.
    #[arg(long)]
    index: Option<std::path::PathBuf>,
    /// The memory the oracle may take, in bytes (default 1 GiB): its
    /// all-pairs tables where they fit, else hub labels.
    #[arg(long, default_value_t = DEFAULT_MEMORY_BUDGET)]
    memory_budget: u64,
}

/// The trackers' parameters, shared by play and sweep (a parameter the
/// tracker does not take is refused).
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub(crate) struct TrackerArgs {
    /// averaging: how many observations are averaged.
    #[arg(long)]
    window: Option<usize>,
    /// predictive: the smoothing weight of the velocity estimate, in (0, 1].
    #[arg(long)]
    beta: Option<f64>,
    /// delayed-greedy (obstacle games): how long it stands still before it
    /// chases (default on tree and trap fixtures: the first phase's
    /// duration: (1 + 1/lambda) d0 on a gadget tree, 2 d0 on a trap chain;
    /// elsewhere required).
    #[arg(long)]
    wait: Option<f64>,
}

impl TrackerArgs {
    /// The parameters these arguments set.
    pub(crate) fn params(&self) -> trackability_game::strategy::TrackerParams {
        trackability_game::strategy::TrackerParams {
            window: self.window,
            beta: self.beta,
            wait: self.wait,
        }
    }
}

/// How domain files are read: the options every command that reads one
/// shares.
#[derive(clap::Args, Clone, Debug)]
pub(crate) struct ReadArgs {
    /// GeoJSON: every polygon is an obstacle (a footprint layer without
    /// roles), inside the bounding box of them all grown by --margin.
    #[arg(long)]
    obstacles_only: bool,
    /// With --obstacles-only: how far the box reaches beyond the obstacles
    /// (default 1 % of the box's diagonal).
    #[arg(long, requires = "obstacles_only", allow_hyphen_values = true)]
    margin: Option<f64>,
    /// Most vertices a domain may have; a larger file is refused while it
    /// is read.
    #[arg(long, default_value_t = io::DEFAULT_MAX_VERTICES)]
    max_vertices: usize,
    /// Whether paths may pass through a pinch point (a vertex where two
    /// obstacles touch): default the format's own, passable for GeoJSON,
    /// WKT and .poly, closed for .mesh and .map.
    #[arg(long, value_enum)]
    pinch_points: Option<PinchPointsArg>,
    /// Robot radius: every obstacle grown and every outer boundary shrunk
    /// by R (circumscribed corners, so every path keeps clearance >= R;
    /// conservative: a passage a disk could just pass may close). Pinch
    /// points of the grown obstacles are closed.
    #[arg(long, allow_hyphen_values = true)]
    radius: Option<f64>,
    /// A ROS map's (.yaml) unknown cells: blocked (the default) or free.
    #[arg(long, value_enum, default_value_t = UnknownArg::Blocked)]
    unknown: UnknownArg,
}

/// `--unknown`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum UnknownArg {
    /// Unknown cells are obstacles.
    Blocked,
    /// Unknown cells are free space.
    Free,
}

/// `--pinch-points`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PinchPointsArg {
    /// A path may cross from one sector to the other at the point.
    Passable,
    /// Sectors connect only through edges.
    Closed,
}

impl ReadArgs {
    /// The reading options these arguments set.
    fn options(&self) -> io::ReadOptions {
        io::ReadOptions {
            limits: io::ReadLimits {
                max_vertices: self.max_vertices,
            },
            geojson: io::geojson_format::GeoJsonOptions {
                obstacles_only: self.obstacles_only.then_some(self.margin),
            },
            pinch_points: self.pinch_points.map(|p| match p {
                PinchPointsArg::Passable => trackability_geometry::PinchPoints::Passable,
                PinchPointsArg::Closed => trackability_geometry::PinchPoints::Closed,
            }),
            unknown: match self.unknown {
                UnknownArg::Blocked => io::ros_map::UnknownCells::Blocked,
                UnknownArg::Free => io::ros_map::UnknownCells::Free,
            },
        }
    }
}

/// A domain file as read: the domain, a GeoJSON file's `crs` member (for
/// GeoJSON output) and where its obstacles came from (for messages).
pub(crate) struct Input {
    /// The domain.
    pub domain: Arc<Domain>,
    /// A GeoJSON input's `crs` member.
    pub crs: Option<serde_json::Value>,
    /// The input's obstacles: features or grid cells.
    pub origins: io::Origins,
    /// The robot radius the domain was grown by (`--radius`).
    pub radius: Option<f64>,
}

/// From this many vertices on, `--radius` says on stderr that it is
/// growing the obstacles (about half a second and more).
const INFLATE_NOTICE_VERTICES: usize = 2_000;

/// Loads a domain file (format by extension), with a GeoJSON file's `crs`
/// member and the obstacles' origins. GeoJSON files print a one-line
/// summary of what they held on stderr.
pub(crate) fn load_input(path: &Path, read: &ReadArgs) -> Result<Input> {
    if read.obstacles_only && io::Format::from_path(path) != Some(io::Format::GeoJson) {
        anyhow::bail!(
            "--obstacles-only reads GeoJSON files; {} is not one",
            path.display()
        );
    }
    let loaded = io::load_domain_with(path, &read.options())?;
    let crs = loaded.summary.as_ref().and_then(|s| s.crs.clone());
    if let Some(summary) = &loaded.summary {
        eprintln!("{}: {summary}", path.display());
    }
    let domain = match read.radius {
        Some(r) => {
            // Inflating costs an overlay of about 40 pieces per vertex
            // (seconds for tens of thousands of vertices): say so first.
            let n = loaded.domain.num_vertices();
            if n >= INFLATE_NOTICE_VERTICES {
                eprintln!(
                    "{}: growing the obstacles of {n} vertices by the radius {}...",
                    path.display(),
                    crate::format::num(r)
                );
            }
            loaded
                .domain
                .inflate(r)
                .with_context(|| format!("--radius {r}: {}", path.display()))?
        }
        None => loaded.domain,
    };
    Ok(Input {
        domain: Arc::new(domain),
        crs,
        origins: loaded.origins,
        radius: read.radius,
    })
}

/// Builds the chosen engine over the domain: the oracle's tables read
/// from `--index`, or built (said on stderr) without one.
///
/// # Errors
/// `--index` without `--engine oracle`; an index that cannot be read or
/// does not fit the domain or the budget; an oracle over the budget.
pub(crate) fn engine(
    domain: Arc<Domain>,
    a: &EngineArgs,
) -> Result<Box<dyn ShortestPathEngine + Sync>> {
    if a.index.is_some() && a.engine != EngineName::Oracle {
        anyhow::bail!("--index is read by --engine oracle only");
    }
    Ok(match a.engine {
        EngineName::Mesh => Box::new(MeshEngine::new(domain)),
        EngineName::Visibility => Box::new(VisibilityEngine::new(domain)),
        EngineName::Oracle => Box::new(match &a.index {
            Some(path) => {
                let file = std::fs::File::open(path)
                    .with_context(|| format!("{}: cannot read", path.display()))?;
                DistanceOracle::read_index(domain, std::io::BufReader::new(file), a.memory_budget)
                    .with_context(|| format!("{}", path.display()))?
            }
            None => {
                eprintln!("building the distance oracle's tables (no --index given)");
                DistanceOracle::build(domain, a.memory_budget)?
            }
        }),
    })
}
