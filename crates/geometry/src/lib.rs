//! Exact geodesic geometry in polygonal domains.
//!
//! A [`Domain`] is a closed polygonal region (outer rings with holes, possibly
//! several components), validated when it is built. It is triangulated by a
//! constrained Delaunay triangulation ([`Triangulation`]), on which rest an
//! exact segment-visibility test ([`Domain::sight`]) and a visibility graph
//! ([`VisibilityGraph`]) and two independent exact shortest-path engines
//! behind [`ShortestPathEngine`]:
//! [`VisibilityEngine`] (visibility graph plus A*, the reference) and
//! [`MeshEngine`] (a Polyanya-style interval search over the triangulation,
//! the fast one).
//!
//! ```
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use std::sync::Arc;
//! use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine};
//! let square = |x0: f64, y0: f64, s: f64| vec![
//!     Point::new(x0, y0), Point::new(x0 + s, y0),
//!     Point::new(x0 + s, y0 + s), Point::new(x0, y0 + s)];
//! let domain = Arc::new(Domain::new(square(0.0, 0.0, 10.0), vec![square(4.0, 4.0, 2.0)])?);
//! let engine = MeshEngine::new(domain);
//! let path = engine
//!     .shortest_path(Point::new(1.0, 5.0), Point::new(9.0, 5.0))?
//!     .expect("the two points are connected");
//! // Around the hole: over the corner (4, 6) and (6, 6).
//! let expected = 2.0 * (3.0f64 * 3.0 + 1.0).sqrt() + 2.0;
//! assert!((path.length - expected).abs() < 1e-12);
//! # Ok(()) }
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

// One path per public type: the modules that define types are private and
// their types are re-exported here; the public modules hold functions (the
// readers and writers, the overlay, the predicates, the seeded generator).
mod clearance;
mod convex_pieces;
mod domain;
mod inflate;
mod interop;
pub mod io;
mod locate_hint;
pub mod overlay;
pub mod predicates;
mod rings;
pub mod seeded;
mod shortest_path;
mod side_record;
mod snap;
#[cfg(test)]
mod test_shapes;
mod triangulation;
mod vertex_tree;
mod visibility;

/// The point type of the crate: nalgebra's `Point2<f64>`.
pub type Point = nalgebra::Point2<f64>;

/// geo-types, whose `Polygon`, `MultiPolygon` and `LineString` convert to and
/// from [`Domain`] and [`Path`] (`From` and `TryFrom`).
pub use geo_types;

pub use clearance::BoundaryPoint;
pub use domain::{Domain, PolygonWithHoles};
pub use inflate::{
    inflate_margin, InflateError, BAND_SHORTENING, CORNER_GROWTH, INFLATE_MARGIN_ULPS,
    INFLATE_SIDES,
};
pub use rings::{DomainError, Meeting, RingId, RingRole};
pub use shortest_path::{
    distances_batch, distances_batch_with, domain_fingerprint, index_checksum, polyline_length,
    DistanceOracle, Endpoint, IndexError, MeshEngine, OracleError, OracleLayout, Path, QueryError,
    QueryPair, ShortestPathEngine, TableFault, VisibilityEngine, DEFAULT_MEMORY_BUDGET,
    HEURISTIC_MARGIN, INDEX_VERSION, ONE_TO_MANY_MIN_TARGETS, ROOT_PRUNE_TOLERANCE,
};
pub use snap::{nearest_on_segment, Obstacle, Snap, SnapError, SNAP_NUDGE_ULPS};
pub use triangulation::{FaceClass, PinchPoints, PointLocation, Triangulation};
pub use visibility::{Sight, VisibilityGraph};

/// Test oracles (the `testing` feature): the brute-force visibility graph
/// and the triangle-by-triangle visibility expansion.
#[cfg(feature = "testing")]
pub mod testing {
    pub use crate::visibility::{
        naive_visibility_edges, visible_turning_vertices_pruned, visible_vertices_two_ways,
    };
}
