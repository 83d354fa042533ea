//! trackability: exact geodesic geometry in polygonal domains and the
//! tracking game under imprecise localization.
//!
//! This facade re-exports the workspace crates.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub use trackability_gadgets as gadgets;
pub use trackability_game as game;
pub use trackability_geometry as geometry;
