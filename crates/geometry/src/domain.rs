//! Validated polygonal domains: outer rings with holes.
//!
//! Free space is **closed**: points on the boundary are free, and two holes
//! (or a hole and the outer ring) may touch at isolated points. A path may
//! pass through such a pinch point. Repeated consecutive vertices are
//! dropped and collinear vertices are kept. Orientation is normalized (outer
//! rings counterclockwise, holes clockwise), so free space always lies to the
//! left of every boundary edge.
//!
//! Validation is exact: crossings are found while the constrained Delaunay
//! triangulation is built (spade reports constraint edges that cross), and
//! nesting errors (a hole outside its outer ring, holes that overlap in area,
//! overlapping components) are found from the winding number of every
//! triangle, computed by a flood fill across the constraint edges.

use crate::predicates::{self, lex_cmp, orient, CoordinateError, Orientation};
use crate::triangulation::Triangulation;
use crate::Point;
use std::fmt;

/// Which ring of a polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RingRole {
    /// The exterior ring.
    Outer,
    /// The interior ring (hole) with this index.
    Hole(usize),
}

/// A ring of a domain: its polygon and its role there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
        /// "cross" or "overlap".
        how: &'static str,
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
    /// The triangulation library refused the input (should not happen after
    /// the checks above).
    #[error("triangulation failed: {0}")]
    Triangulation(String),
}

/// One polygon: an exterior ring and its holes, as coordinate lists without
/// a repeated closing vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonWithHoles {
    /// The exterior ring.
    pub outer: Vec<Point>,
    /// The interior rings (holes).
    pub holes: Vec<Vec<Point>>,
}

impl PolygonWithHoles {
    /// A polygon from its rings.
    pub fn new(outer: Vec<Point>, holes: Vec<Vec<Point>>) -> Self {
        Self { outer, holes }
    }
}

/// A validated polygonal domain with its triangulation.
///
/// Built only through the validating constructors [`Domain::new`],
/// [`Domain::from_polygons`] and [`Domain::from_boundary_loops`].
#[derive(Debug)]
pub struct Domain {
    polygons: Vec<PolygonWithHoles>,
    triangulation: Triangulation,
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

impl Domain {
    /// A domain of one polygon: an outer ring and holes.
    ///
    /// ```
    /// # fn main() -> Result<(), trackability_geometry::DomainError> {
    /// use trackability_geometry::{Domain, Point, PointLocation};
    /// let d = Domain::new(
    ///     vec![Point::new(0.0, 0.0), Point::new(4.0, 0.0), Point::new(4.0, 4.0), Point::new(0.0, 4.0)],
    ///     vec![vec![Point::new(1.0, 1.0), Point::new(2.0, 1.0), Point::new(2.0, 2.0), Point::new(1.0, 2.0)]],
    /// )?;
    /// assert_eq!(d.locate(Point::new(3.0, 3.0)), PointLocation::Free);
    /// assert_eq!(d.locate(Point::new(1.5, 1.5)), PointLocation::Blocked);
    /// assert_eq!(d.locate(Point::new(2.0, 1.5)), PointLocation::Boundary);
    /// assert_eq!(d.locate(Point::new(9.0, 9.0)), PointLocation::Outside);
    /// # Ok(()) }
    /// ```
    ///
    /// # Errors
    /// A [`DomainError`] naming the ring and vertex or edge at fault.
    pub fn new(outer: Vec<Point>, holes: Vec<Vec<Point>>) -> Result<Self, DomainError> {
        Self::from_polygons(vec![PolygonWithHoles::new(outer, holes)])
    }

    /// A domain of several polygons (components). They may touch at points
    /// but not overlap in area.
    ///
    /// # Errors
    /// A [`DomainError`] naming the ring and vertex or edge at fault.
    pub fn from_polygons(polygons: Vec<PolygonWithHoles>) -> Result<Self, DomainError> {
        Self::from_polygons_with(polygons, PinchPoints::Passable)
    }

    /// As [`Domain::from_polygons`], saying whether paths may cross pinch
    /// points.
    ///
    /// # Errors
    /// A [`DomainError`] naming the ring and vertex or edge at fault.
    pub fn from_polygons_with(
        polygons: Vec<PolygonWithHoles>,
        pinch_points: PinchPoints,
    ) -> Result<Self, DomainError> {
        if polygons.is_empty() {
            return Err(DomainError::Empty);
        }
        let mut rings = Vec::new();
        for (pi, poly) in polygons.iter().enumerate() {
            let id = RingId {
                polygon: pi,
                role: RingRole::Outer,
            };
            rings.push(clean_ring(id, &poly.outer, true)?);
            for (hi, hole) in poly.holes.iter().enumerate() {
                let id = RingId {
                    polygon: pi,
                    role: RingRole::Hole(hi),
                };
                rings.push(clean_ring(id, hole, false)?);
            }
        }
        let triangulation = Triangulation::build(&rings, pinch_points)?;
        if polygons.len() > 1 {
            check_holes_inside_own_outer(&rings)?;
        }
        let mut out: Vec<PolygonWithHoles> = Vec::with_capacity(polygons.len());
        for ring in rings {
            match ring.id.role {
                RingRole::Outer => out.push(PolygonWithHoles::new(ring.points, Vec::new())),
                RingRole::Hole(_) => {
                    if let Some(last) = out.last_mut() {
                        last.holes.push(ring.points);
                    }
                }
            }
        }
        Ok(Self {
            polygons: out,
            triangulation,
        })
    }

    /// A domain from boundary loops with free space on their left (as read
    /// from a navigation mesh): counterclockwise loops bound components,
    /// clockwise loops bound holes. Each hole is assigned to the innermost
    /// counterclockwise loop that contains it. Pinch points are closed
    /// ([`PinchPoints::Closed`]): mesh faces connect only through edges.
    ///
    /// # Errors
    /// A [`DomainError`]; polygon indices refer to counterclockwise loops in
    /// input order.
    pub fn from_boundary_loops(loops: Vec<Vec<Point>>) -> Result<Self, DomainError> {
        Self::from_polygons_with(polygons_from_loops(loops)?, PinchPoints::Closed)
    }

    /// A domain from rings read with the even-odd rule, as grid-derived maps
    /// mean them: a point is free when it lies inside an odd number of
    /// rings. A ring inside no other bounds a component, a ring directly
    /// inside it an obstacle, a ring inside an obstacle an island of free
    /// space, and so on by nesting depth. Orientation is irrelevant.
    ///
    /// # Errors
    /// A [`DomainError`]; ring `k` of the input is reported as the ring it
    /// became.
    pub fn from_rings_even_odd(rings: Vec<Vec<Point>>) -> Result<Self, DomainError> {
        if rings.is_empty() {
            return Err(DomainError::Empty);
        }
        // All rings counterclockwise: the winding number then counts the
        // rings containing a face, and the triangulation gives the nesting.
        let cleaned = rings
            .iter()
            .enumerate()
            .map(|(i, r)| {
                clean_ring(
                    RingId {
                        polygon: i,
                        role: RingRole::Outer,
                    },
                    r,
                    true,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let (triangulation, nesting) =
            Triangulation::build_with(&cleaned, PinchPoints::Passable, true)?;
        // Even depth: an outer ring (a polygon); odd: a hole of its parent's polygon.
        let mut poly_of = vec![usize::MAX; cleaned.len()];
        let mut polys: Vec<PolygonWithHoles> = Vec::new();
        for (i, ring) in cleaned.iter().enumerate() {
            if nesting[i].0 % 2 == 0 {
                poly_of[i] = polys.len();
                polys.push(PolygonWithHoles::new(ring.points.clone(), Vec::new()));
            }
        }
        for (i, ring) in cleaned.iter().enumerate() {
            let (depth, parent) = nesting[i];
            if depth % 2 == 1 {
                let mut hole = ring.points.clone();
                hole.reverse();
                match poly_of
                    .get(parent as usize)
                    .copied()
                    .filter(|&p| p != usize::MAX)
                {
                    Some(p) => polys[p].holes.push(hole),
                    None => {
                        return Err(DomainError::Triangulation(format!(
                            "ring {i}: no parent found"
                        )))
                    }
                }
            }
        }
        Ok(Self {
            polygons: polys,
            triangulation,
        })
    }

    /// The polygons, normalized: outer rings counterclockwise, holes
    /// clockwise, no repeated consecutive vertices.
    pub fn polygons(&self) -> &[PolygonWithHoles] {
        &self.polygons
    }

    /// The triangulation of the domain.
    pub fn triangulation(&self) -> &Triangulation {
        &self.triangulation
    }

    /// Where a point lies: free, on the boundary, blocked (inside a hole) or
    /// outside every outer ring. A point with a coordinate the exact
    /// predicates cannot handle is reported `Outside` (not in free space);
    /// [`Domain::try_locate`] says why instead.
    pub fn locate(&self, p: Point) -> PointLocation {
        self.triangulation.classify(p)
    }

    /// As [`Domain::locate`], with an error for a point whose coordinates
    /// lie outside the range of [`predicates::validate_coordinate`].
    ///
    /// # Errors
    /// The [`CoordinateError`] of the first bad coordinate.
    pub fn try_locate(&self, p: Point) -> Result<PointLocation, CoordinateError> {
        predicates::validate_point(p)?;
        Ok(self.triangulation.classify(p))
    }

    /// Whether a point is in (closed) free space.
    pub fn contains(&self, p: Point) -> bool {
        matches!(
            self.locate(p),
            PointLocation::Free | PointLocation::Boundary
        )
    }

    /// Number of ring vertices (after dropping repeated ones).
    pub fn num_vertices(&self) -> usize {
        self.polygons
            .iter()
            .map(|p| p.outer.len() + p.holes.iter().map(Vec::len).sum::<usize>())
            .sum()
    }

    /// `n` points of closed free space, uniform in the bounding box by
    /// rejection, from a seeded xorshift generator (the same points on every
    /// platform and version: for reproducible queries in tests and
    /// benchmarks). Returns fewer points only if a million draws find none.
    ///
    /// ```
    /// # fn main() -> Result<(), trackability_geometry::DomainError> {
    /// use trackability_geometry::{Domain, Point};
    /// let d = Domain::new(vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.0, 1.0)], vec![])?;
    /// let pts = d.random_free_points(5, 42);
    /// assert_eq!(pts.len(), 5);
    /// assert!(pts.iter().all(|&p| d.contains(p)));
    /// assert_eq!(pts, d.random_free_points(5, 42));
    /// # Ok(()) }
    /// ```
    pub fn random_free_points(&self, n: usize, seed: u64) -> Vec<Point> {
        let (lo, hi) = self.bounding_box();
        let mut rng = crate::seeded::Xorshift::new(seed);
        let mut next = move || rng.next_f64();
        let mut out = Vec::with_capacity(n);
        let mut draws = 0usize;
        while out.len() < n && draws < 1_000_000 + 100 * n {
            draws += 1;
            let p = Point::new(lo.x + next() * (hi.x - lo.x), lo.y + next() * (hi.y - lo.y));
            if self.contains(p) {
                out.push(p);
            }
        }
        out
    }

    /// Axis-aligned bounding box `(min, max)` of the domain.
    pub fn bounding_box(&self) -> (Point, Point) {
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in self.polygons.iter().flat_map(|p| p.outer.iter()) {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        (lo, hi)
    }
}

pub use crate::triangulation::{PinchPoints, PointLocation};

fn normalize_zero(c: f64) -> f64 {
    if c == 0.0 {
        0.0
    } else {
        c
    }
}

/// Validates coordinates, drops repeated vertices, checks the vertex count
/// and area, and orients the ring (CCW for outer rings, CW for holes).
fn clean_ring(id: RingId, pts: &[Point], ccw: bool) -> Result<CleanRing, DomainError> {
    let mut ring = clean_ring_keep_orientation(id, pts)?;
    if ring_is_ccw(&ring.points) != ccw {
        ring.points.reverse();
        ring.input_index.reverse();
        ring.reversed = true;
    }
    Ok(ring)
}

fn clean_ring_keep_orientation(id: RingId, pts: &[Point]) -> Result<CleanRing, DomainError> {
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

/// Polygons from boundary loops with free space on their left:
/// counterclockwise loops bound components, clockwise loops bound holes,
/// each hole assigned to the innermost counterclockwise loop containing it.
pub(crate) fn polygons_from_loops(
    loops: Vec<Vec<Point>>,
) -> Result<Vec<PolygonWithHoles>, DomainError> {
    let mut outers: Vec<(Vec<Point>, f64)> = Vec::new();
    let mut holes: Vec<(usize, Vec<Point>)> = Vec::new();
    for (i, l) in loops.into_iter().enumerate() {
        let id = RingId {
            polygon: i,
            role: RingRole::Outer,
        };
        let cleaned = clean_ring_keep_orientation(id, &l)?;
        let area = signed_area(&cleaned.points);
        if ring_is_ccw(&cleaned.points) {
            outers.push((cleaned.points, area));
        } else {
            holes.push((i, cleaned.points));
        }
    }
    let mut polys: Vec<PolygonWithHoles> = outers
        .iter()
        .map(|(o, _)| PolygonWithHoles::new(o.clone(), Vec::new()))
        .collect();
    for (index, hole) in holes {
        let mut best: Option<(usize, f64)> = None;
        for (oi, (outer, area)) in outers.iter().enumerate() {
            if ring_contains_ring(outer, &hole) && best.is_none_or(|(_, a)| *area < a) {
                best = Some((oi, *area));
            }
        }
        match best {
            Some((oi, _)) => polys[oi].holes.push(hole),
            None => return Err(DomainError::LoopOutside { index }),
        }
    }
    Ok(polys)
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
fn ring_contains_ring(outer: &[Point], inner: &[Point]) -> bool {
    inner
        .iter()
        .find_map(|&p| point_in_ring(outer, p))
        .unwrap_or(true)
}

fn check_holes_inside_own_outer(rings: &[CleanRing]) -> Result<(), DomainError> {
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

#[cfg(test)]
mod tests;
