//! One module per subcommand.

pub(crate) mod demo;
pub(crate) mod distances;
pub(crate) mod fixtures;
pub(crate) mod obstacle_game;
pub(crate) mod path;
pub(crate) mod play;
pub(crate) mod render;
pub(crate) mod reproduce;
pub(crate) mod sweep;

use anyhow::Result;
use std::path::Path;
use std::sync::Arc;
use trackability_geometry::{io, Domain, MeshEngine, ShortestPathEngine, VisibilityEngine};

/// The shortest-path engines selectable with `--engine`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum EngineName {
    /// Polyanya-style interval search over the triangulation (fast).
    #[default]
    Mesh,
    /// Visibility graph plus A* (the reference).
    Visibility,
}

/// Loads a domain file (format by extension).
pub(crate) fn load(path: &Path) -> Result<Arc<Domain>> {
    Ok(Arc::new(io::load_domain(path)?))
}

/// Builds the chosen engine over the domain.
pub(crate) fn engine(domain: Arc<Domain>, name: EngineName) -> Box<dyn ShortestPathEngine + Sync> {
    match name {
        EngineName::Mesh => Box::new(MeshEngine::new(domain)),
        EngineName::Visibility => Box::new(VisibilityEngine::new(domain)),
    }
}
