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

use crate::clearance::BoundaryIndex;
use crate::predicates::{self, CoordinateError};
pub(crate) use crate::rings::{
    check_holes_inside_own_outer, clean_ring, clean_ring_keep_orientation, point_in_ring,
    ring_contains_ring, ring_is_ccw, signed_area,
};
use crate::rings::{DomainError, RingId, RingRole};
use crate::triangulation::Triangulation;
use crate::Point;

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
    /// The boundary's edges in a BVH, for distance questions (built on
    /// first use).
    boundary: std::sync::OnceLock<BoundaryIndex>,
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
            boundary: std::sync::OnceLock::new(),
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
            boundary: std::sync::OnceLock::new(),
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

    /// The same polygons with pinch points passable or closed (the domain
    /// itself if it already is; else triangulated anew).
    ///
    /// # Errors
    /// A [`DomainError`] (none for a domain that was valid, the polygons
    /// being the same).
    pub fn with_pinch_points(self, pinch_points: PinchPoints) -> Result<Self, DomainError> {
        if self.triangulation.pinch_points() == pinch_points {
            return Ok(self);
        }
        Self::from_polygons_with(self.polygons, pinch_points)
    }

    /// The boundary's BVH, built on first use.
    pub(crate) fn boundary_index(&self) -> &BoundaryIndex {
        self.boundary.get_or_init(|| BoundaryIndex::new(self))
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

use crate::triangulation::{PinchPoints, PointLocation};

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

#[cfg(test)]
mod tests;
