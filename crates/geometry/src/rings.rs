//! Rings as given and as validated: their ids and roles, the errors that
//! name them, cleaning (repeated vertices dropped, -0.0 normalized, exact
//! orientation) and the exact point-in-ring tests. Below both the domain
//! and its triangulation, which detect and report these errors.

use crate::predicates::{self, lex_cmp, orient, CoordinateError, Orientation};
use crate::Point;
use std::fmt;

/// Which ring of a polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RingRole {
    /// The exterior ring.
    Outer,
    /// The interior ring (hole) with this index.
    Hole(usize),
}

/// A ring of a domain: its polygon and its role there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RingId {
    /// Index of the polygon (component) in the input.
    pub polygon: usize,
    /// Exterior ring or which hole.
    pub role: RingRole,
}

impl fmt::Display for RingId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.role {
            RingRole::Outer => write!(f, "exterior ring of polygon {}", self.polygon),
            RingRole::Hole(h) => write!(f, "interior ring {} of polygon {}", h, self.polygon),
        }
    }
}

/// Why a domain is invalid. Vertex indices refer to the ring as given.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DomainError {
    /// The domain has no polygon.
    #[error("the domain has no polygon")]
    Empty,
    /// A coordinate the exact predicates cannot handle.
    #[error("{ring}, vertex {vertex}: {reason}")]
    BadCoordinate {
        /// The ring.
        ring: RingId,
        /// The vertex index in the ring.
        vertex: usize,
        /// What is wrong with it.
        reason: CoordinateError,
    },
    /// Fewer than three distinct vertices.
    #[error("{ring} has {distinct} distinct vertices; a ring needs at least 3")]
    TooFewVertices {
        /// The ring.
        ring: RingId,
        /// How many distinct vertices it has.
        distinct: usize,
    },
    /// All vertices on one line.
    #[error("{ring} has zero area: all its vertices are collinear")]
    ZeroArea {
        /// The ring.
        ring: RingId,
    },
    /// Two edges of one ring cross or overlap.
    #[error(
        "{ring} has a self-intersection: edge {edge_a} and edge {edge_b} {how} near ({x:?}, {y:?})"
    )]
    SelfIntersection {
        /// The ring.
        ring: RingId,
        /// Index of the first edge (from vertex i to i + 1).
        edge_a: usize,
        /// Index of the second edge.
        edge_b: usize,
        /// Whether they cross or overlap.
        how: Meeting,
        /// A point of the crossing or overlap (approximate).
        x: f64,
        /// A point of the crossing or overlap (approximate).
        y: f64,
    },
    /// Edges of two different rings cross.
    #[error("{a} and {b} cross: edge {edge_a} of the first and edge {edge_b} of the second, near ({x:?}, {y:?})")]
    RingsCross {
        /// First ring.
        a: RingId,
        /// Second ring.
        b: RingId,
        /// Edge of the first ring.
        edge_a: usize,
        /// Edge of the second ring.
        edge_b: usize,
        /// The crossing point (approximate).
        x: f64,
        /// The crossing point (approximate).
        y: f64,
    },
    /// A hole that is not inside the outer ring of its polygon.
    #[error("{ring} is not inside the exterior ring of polygon {}", ring.polygon)]
    HoleOutside {
        /// The hole.
        ring: RingId,
    },
    /// Holes whose interiors overlap (one inside another, or identical).
    #[error("interior rings overlap in area near ({x:?}, {y:?}): {rings}")]
    HolesOverlap {
        /// The rings containing the overlap, as text.
        rings: String,
        /// A point of the overlap (approximate).
        x: f64,
        /// A point of the overlap (approximate).
        y: f64,
    },
    /// Components of a multi-polygon that overlap in area.
    #[error("polygons overlap in area near ({x:?}, {y:?}): {rings}")]
    PolygonsOverlap {
        /// The rings containing the overlap, as text.
        rings: String,
        /// A point of the overlap (approximate).
        x: f64,
        /// A point of the overlap (approximate).
        y: f64,
    },
    /// A clockwise boundary loop (a hole) inside no counterclockwise loop.
    #[error("boundary loop {index} is clockwise (bounds a hole) but lies inside no counterclockwise loop")]
    LoopOutside {
        /// The loop's index in the input.
        index: usize,
    },
    /// Spade refused a vertex (should not happen after the coordinate
    /// checks).
    #[error("the triangulation refused a vertex")]
    Insertion(#[source] spade::InsertionError),
    /// The triangulation library refused the input (should not happen after
    /// the checks above).
    #[error("triangulation failed: {0}")]
    Triangulation(String),
}

/// How two edges of one ring meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Meeting {
    /// At a point interior to both.
    Cross,
    /// Along a segment.
    Overlap,
}

impl fmt::Display for Meeting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Cross => "cross",
            Self::Overlap => "overlap",
        })
    }
}

/// A cleaned ring: coordinates and the input index of each kept vertex.
pub(crate) struct CleanRing {
    pub id: RingId,
    pub points: Vec<Point>,
    pub input_index: Vec<usize>,
    pub reversed: bool,
}

impl CleanRing {
    /// The input edge number (edge j runs from input vertex j to the next)
    /// of stored edge `k` (from stored vertex k to k + 1).
    pub fn input_edge(&self, k: usize) -> usize {
        let n = self.points.len();
        if self.reversed {
            self.input_index[(k + 1) % n]
        } else {
            self.input_index[k]
        }
    }
}

fn normalize_zero(c: f64) -> f64 {
    if c == 0.0 {
        0.0
    } else {
        c
    }
}

/// Validates coordinates, drops repeated vertices, checks the vertex count
/// and area, and orients the ring (CCW for outer rings, CW for holes).
pub(crate) fn clean_ring(id: RingId, pts: &[Point], ccw: bool) -> Result<CleanRing, DomainError> {
    let mut ring = clean_ring_keep_orientation(id, pts)?;
    if ring_is_ccw(&ring.points) != ccw {
        ring.points.reverse();
        ring.input_index.reverse();
        ring.reversed = true;
    }
    Ok(ring)
}

pub(crate) fn clean_ring_keep_orientation(
    id: RingId,
    pts: &[Point],
) -> Result<CleanRing, DomainError> {
    let mut points: Vec<Point> = Vec::with_capacity(pts.len());
    let mut input_index = Vec::with_capacity(pts.len());
    for (i, p) in pts.iter().enumerate() {
        for c in [p.x, p.y] {
            predicates::validate_coordinate(c).map_err(|reason| DomainError::BadCoordinate {
                ring: id,
                vertex: i,
                reason,
            })?;
        }
        let q = Point::new(normalize_zero(p.x), normalize_zero(p.y));
        if points.last() != Some(&q) {
            points.push(q);
            input_index.push(i);
        }
    }
    while points.len() > 1 && points.first() == points.last() {
        points.pop();
        input_index.pop();
    }
    let mut distinct: Vec<Point> = points.clone();
    distinct.sort_by(|a, b| lex_cmp(*a, *b));
    distinct.dedup();
    if distinct.len() < 3 {
        return Err(DomainError::TooFewVertices {
            ring: id,
            distinct: distinct.len(),
        });
    }
    let (a, b) = (distinct[0], distinct[distinct.len() - 1]);
    if distinct
        .iter()
        .all(|&c| orient(a, b, c) == Orientation::Collinear)
    {
        return Err(DomainError::ZeroArea { ring: id });
    }
    Ok(CleanRing {
        id,
        points,
        input_index,
        reversed: false,
    })
}

/// Shoelace signed area (approximate; used for ordering only).
pub(crate) fn signed_area(pts: &[Point]) -> f64 {
    let n = pts.len();
    let mut s = 0.0;
    for i in 0..n {
        let (p, q) = (pts[i], pts[(i + 1) % n]);
        s += (p.x - q.x) * (p.y + q.y);
    }
    s / 2.0
}

/// Exact orientation of a ring without proper self-crossings: the turn at
/// its lexicographically smallest vertex, which is a convex corner unless
/// the ring has a spike there; then the sign of the shoelace area decides.
pub(crate) fn ring_is_ccw(pts: &[Point]) -> bool {
    let n = pts.len();
    let (mut k, mut best) = (0, pts[0]);
    for (i, &p) in pts.iter().enumerate() {
        if lex_cmp(p, best).is_lt() {
            k = i;
            best = p;
        }
    }
    let prev = pts[(k + n - 1) % n];
    let next = pts[(k + 1) % n];
    match orient(prev, best, next) {
        Orientation::Left => true,
        Orientation::Right => false,
        Orientation::Collinear => signed_area(pts) > 0.0,
    }
}

/// Exact point-in-ring test by the crossing rule: `Some(true)` strictly
/// inside, `Some(false)` strictly outside, `None` on the ring.
pub(crate) fn point_in_ring(ring: &[Point], p: Point) -> Option<bool> {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let o = orient(a, b, p);
        if o == Orientation::Collinear && predicates::collinear_between(a, b, p) {
            return None;
        }
        // Half-open rule on y: edge counts if it straddles the horizontal line.
        let (up, down) = (a.y <= p.y && b.y > p.y, b.y <= p.y && a.y > p.y);
        if up && o == Orientation::Left || down && o == Orientation::Right {
            inside = !inside;
        }
    }
    Some(inside)
}

/// Whether `inner` lies inside `outer`, judged at the first vertex of
/// `inner` that is not on `outer` (rings are assumed not to cross).
pub(crate) fn ring_contains_ring(outer: &[Point], inner: &[Point]) -> bool {
    inner
        .iter()
        .find_map(|&p| point_in_ring(outer, p))
        .unwrap_or(true)
}

pub(crate) fn check_holes_inside_own_outer(rings: &[CleanRing]) -> Result<(), DomainError> {
    let mut outer: Option<&CleanRing> = None;
    for ring in rings {
        match ring.id.role {
            RingRole::Outer => outer = Some(ring),
            RingRole::Hole(_) => {
                if let Some(o) = outer {
                    if !ring_contains_ring(&o.points, &ring.points) {
                        return Err(DomainError::HoleOutside { ring: ring.id });
                    }
                }
            }
        }
    }
    Ok(())
}

/// Which input rings contain `p` strictly, for error messages.
pub(crate) fn rings_containing(rings: &[CleanRing], p: Point) -> Vec<RingId> {
    rings
        .iter()
        .filter(|r| point_in_ring(&r.points, p) == Some(true))
        .map(|r| r.id)
        .collect()
}
