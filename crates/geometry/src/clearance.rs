//! Distances to a domain's boundary: the nearest boundary point of a point
//! and the clearance of a segment, answered by a bounding-volume hierarchy
//! over the boundary's edges (parry's polyline BVH).
//!
//! These are distances, not topological decisions: they serve snapping,
//! messages that say where to go and the clearance checks of a robot
//! radius. Whether a point is free is decided by the exact predicates
//! ([`crate::Domain::locate`]).

use parry2d_f64::query::{self, PointQuery};
use parry2d_f64::shape::{CompositeShapeRef, Polyline, Segment};

use crate::rings::{RingId, RingRole};
use crate::{nearest_on_segment, Domain, Point};

/// The boundary edges of a domain in a BVH, each edge knowing its ring.
#[derive(Clone, Debug)]
pub(crate) struct BoundaryIndex {
    polyline: Polyline,
    /// The ring of each edge, in the polyline's segment order.
    rings: Vec<RingId>,
}

/// The nearest point of a domain's boundary to some point.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BoundaryPoint {
    /// The point of the boundary (rounded in floating point).
    pub point: Point,
    /// Its distance from the point asked about.
    pub distance: f64,
    /// The ring it lies on.
    pub ring: RingId,
}

impl BoundaryIndex {
    pub(crate) fn new(domain: &Domain) -> Self {
        let mut vertices = Vec::with_capacity(domain.num_vertices());
        let mut indices = Vec::new();
        let mut rings = Vec::new();
        for (pi, poly) in domain.polygons().iter().enumerate() {
            let roles = std::iter::once((&poly.outer, RingRole::Outer)).chain(
                poly.holes
                    .iter()
                    .enumerate()
                    .map(|(h, ring)| (ring, RingRole::Hole(h))),
            );
            for (ring, role) in roles {
                let first = vertices.len();
                vertices.extend(ring.iter().copied());
                for k in 0..ring.len() {
                    let next = first + (k + 1) % ring.len();
                    indices.push([index(first + k), index(next)]);
                    rings.push(RingId { polygon: pi, role });
                }
            }
        }
        Self {
            polyline: Polyline::new(vertices, Some(indices)),
            rings,
        }
    }

    /// The boundary point nearest to `p`.
    pub(crate) fn nearest(&self, p: Point) -> BoundaryPoint {
        let (segment, projection) =
            CompositeShapeRef(&self.polyline).project_local_point(&p, false);
        BoundaryPoint {
            point: projection.point,
            distance: (projection.point - p).norm(),
            ring: self.rings[segment as usize],
        }
    }

    /// The distance from segment `ab` to the nearest boundary edge.
    pub(crate) fn segment_clearance(&self, a: Point, b: Point) -> f64 {
        let identity = parry2d_f64::math::Isometry::identity();
        // Segment against a polyline is a supported pair; the dispatcher
        // cannot fail on it.
        query::distance(&identity, &Segment::new(a, b), &identity, &self.polyline)
            .unwrap_or_else(|_| self.brute_segment_clearance(a, b))
    }

    /// The same distance edge by edge (the dispatcher supports a segment
    /// against a polyline, so this is never taken; it is an answer, not a
    /// default).
    fn brute_segment_clearance(&self, a: Point, b: Point) -> f64 {
        self.polyline
            .segments()
            .map(|e| segment_distance(a, b, e.a, e.b))
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether a point is within `r` of the boundary (projection only).
    pub(crate) fn within(&self, p: Point, r: f64) -> bool {
        self.polyline.distance_to_local_point(&p, false) <= r
    }
}

/// The distance between segments `ab` and `cd`: zero if they meet (exact
/// orientation tests), else the least of the four endpoint distances.
fn segment_distance(a: Point, b: Point, c: Point, d: Point) -> f64 {
    let side = |p: Point, q: Point, r: Point| robust_sign(p, q, r);
    let (s1, s2) = (side(a, b, c), side(a, b, d));
    let (s3, s4) = (side(c, d, a), side(c, d, b));
    if s1 * s2 < 0 && s3 * s4 < 0 {
        return 0.0;
    }
    [
        (nearest_on_segment(c, d, a) - a).norm(),
        (nearest_on_segment(c, d, b) - b).norm(),
        (nearest_on_segment(a, b, c) - c).norm(),
        (nearest_on_segment(a, b, d) - d).norm(),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}

/// The sign of the orientation of `pqr` (robust).
fn robust_sign(p: Point, q: Point, r: Point) -> i8 {
    let o = robust::orient2d(
        robust::Coord { x: p.x, y: p.y },
        robust::Coord { x: q.x, y: q.y },
        robust::Coord { x: r.x, y: r.y },
    );
    if o > 0.0 {
        1
    } else if o < 0.0 {
        -1
    } else {
        0
    }
}

/// A vertex index as the polyline stores it (u32). A domain holds far
/// fewer than 2^32 vertices (each costs about 1 KB with its
/// triangulation, and the readers cap them at `--max-vertices`), so the
/// conversion does not saturate in practice.
fn index(i: usize) -> u32 {
    u32::try_from(i).unwrap_or(u32::MAX)
}

impl Domain {
    /// The point of the boundary nearest to `p`, and its ring (through a
    /// BVH over the boundary's edges, built on first use).
    pub fn nearest_boundary_point(&self, p: Point) -> BoundaryPoint {
        self.boundary_index().nearest(p)
    }

    /// The clearance of segment `ab`: its distance to the nearest boundary
    /// edge (zero if it touches or crosses one). A distance in floating
    /// point, not a topological decision.
    pub fn segment_clearance(&self, a: Point, b: Point) -> f64 {
        self.boundary_index().segment_clearance(a, b)
    }

    /// The clearance of a polyline: the least clearance of its segments
    /// (of its point, for a single point).
    pub fn path_clearance(&self, points: &[Point]) -> f64 {
        match points {
            [] => f64::INFINITY,
            [p] => self.nearest_boundary_point(*p).distance,
            _ => points
                .windows(2)
                .map(|w| self.segment_clearance(w[0], w[1]))
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// Whether `p` lies within distance `r` of the boundary.
    pub fn near_boundary(&self, p: Point, r: f64) -> bool {
        self.boundary_index().within(p, r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::square as sq;

    fn brute_nearest(d: &Domain, p: Point) -> f64 {
        d.polygons()
            .iter()
            .flat_map(|poly| std::iter::once(&poly.outer).chain(&poly.holes))
            .flat_map(|ring| (0..ring.len()).map(move |k| (ring[k], ring[(k + 1) % ring.len()])))
            .map(|(a, b)| (nearest_on_segment(a, b, p) - p).norm())
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn the_nearest_boundary_point_names_its_ring() {
        let d = Domain::new(
            sq(0.0, 0.0, 10.0),
            vec![sq(2.0, 2.0, 2.0), sq(6.0, 6.0, 2.0)],
        )
        .unwrap();
        let b = d.nearest_boundary_point(Point::new(7.0, 5.5));
        assert_eq!(
            b.ring,
            RingId {
                polygon: 0,
                role: RingRole::Hole(1)
            }
        );
        assert!((b.distance - 0.5).abs() < 1e-15);
        let b = d.nearest_boundary_point(Point::new(-1.0, 5.0));
        assert_eq!(b.ring.role, RingRole::Outer);
        assert!((b.distance - 1.0).abs() < 1e-15);
    }

    #[test]
    fn segment_clearance_is_zero_across_an_obstacle_and_the_gap_beside_it() {
        let d = Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 4.0, 2.0)]).unwrap();
        let across = d.segment_clearance(Point::new(1.0, 5.0), Point::new(9.0, 5.0));
        assert_eq!(across, 0.0);
        let beside = d.segment_clearance(Point::new(1.0, 7.0), Point::new(9.0, 7.0));
        assert!((beside - 1.0).abs() < 1e-12, "{beside}");
        assert!(
            (d.path_clearance(&[Point::new(5.0, 8.5), Point::new(5.0, 8.0)]) - 1.5).abs() < 1e-12
        );
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(128))]

        /// The BVH's nearest boundary point is as near as the edge-by-edge
        /// minimum.
        #[test]
        fn the_bvh_finds_the_nearest_edge(
            x in -5.0f64..25.0, y in -5.0f64..25.0,
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..4.0), 0..8)
        ) {
            let d = crate::test_shapes::room_with_squares(&holes);
            let p = Point::new(x, y);
            let b = d.nearest_boundary_point(p);
            let truth = brute_nearest(&d, p);
            proptest::prop_assert!((b.distance - truth).abs() <= 1e-12 * (1.0 + truth));
            proptest::prop_assert!(d.near_boundary(p, truth + 1e-12));
            // The segment clearance through the BVH equals the edge-by-edge one.
            let q = Point::new(y, x);
            let index = d.boundary_index();
            let (bvh, brute) = (index.segment_clearance(p, q), index.brute_segment_clearance(p, q));
            proptest::prop_assert!((bvh - brute).abs() <= 1e-12 * (1.0 + brute), "{} vs {}", bvh, brute);
        }
    }
}
