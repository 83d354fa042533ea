//! Points outside free space: which obstacle holds one, and the nearest
//! free point (for `--snap` and for messages that say where to go).
//!
//! These are distances, not topological decisions: the nearest point of
//! the boundary is found in floating point (through the boundary's BVH); the exact predicates then
//! decide whether it is free, and a point that rounding left just inside
//! an obstacle is nudged outward, at most [`SNAP_NUDGE_ULPS`] ulps.

use crate::rings::point_in_ring;
use crate::{Domain, Point, PointLocation};

/// The farthest a nearest boundary point may be nudged into free space,
/// in ulps of its largest coordinate (rounding of a projection is a few
/// ulps; 2^20 leaves room for long edges without ever moving a point
/// visibly).
pub const SNAP_NUDGE_ULPS: f64 = 1_048_576.0;

/// An obstacle of a domain: hole `hole` of polygon `polygon`, as
/// [`Domain::polygons`] lists them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Obstacle {
    /// The polygon (component).
    pub polygon: usize,
    /// The hole of that polygon.
    pub hole: usize,
}

/// The nearest free point to a point.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Snap {
    /// The free point (the point itself if it is free).
    pub point: Point,
    /// How far it is from the point asked about.
    pub distance: f64,
    /// Where the point asked about lies.
    pub location: PointLocation,
    /// The obstacle that holds it, if it is inside one.
    pub obstacle: Option<Obstacle>,
}

/// Why no free point could be found.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum SnapError {
    /// The nearest boundary point stayed outside free space after the
    /// largest nudge.
    #[error(
        "no free point found near ({x:?}, {y:?}): the nearest boundary point stays outside free space \
         within {SNAP_NUDGE_ULPS} ulps"
    )]
    NoFreePoint {
        /// The point asked about.
        x: f64,
        /// The point asked about.
        y: f64,
    },
    /// A coordinate the exact predicates cannot handle.
    #[error(transparent)]
    Coordinate(#[from] crate::predicates::CoordinateError),
}

/// The point of segment `ab` nearest to `p` (floating point: a distance,
/// not a topological decision).
pub fn nearest_on_segment(a: Point, b: Point, p: Point) -> Point {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return a;
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    a + ab * t
}

impl Domain {
    /// The obstacle strictly containing `p` (exact point-in-ring), if any.
    pub fn obstacle_at(&self, p: Point) -> Option<Obstacle> {
        self.polygons().iter().enumerate().find_map(|(pi, poly)| {
            poly.holes
                .iter()
                .position(|h| point_in_ring(h, p) == Some(true))
                .map(|hole| Obstacle { polygon: pi, hole })
        })
    }

    /// The free point nearest to `p`: `p` itself if it is free, else the
    /// nearest point of the domain's boundary (nudged outward when rounding
    /// left it outside free space, at most [`SNAP_NUDGE_ULPS`] ulps). The
    /// nearest boundary point comes from the boundary's BVH
    /// ([`Domain::nearest_boundary_point`]).
    ///
    /// # Errors
    /// A coordinate the predicates cannot handle; [`SnapError::NoFreePoint`]
    /// when the nudge does not reach free space.
    pub fn nearest_free_point(&self, p: Point) -> Result<Snap, SnapError> {
        let location = self.try_locate(p)?;
        if matches!(location, PointLocation::Free | PointLocation::Boundary) {
            return Ok(Snap {
                point: p,
                distance: 0.0,
                location,
                obstacle: None,
            });
        }
        let none = SnapError::NoFreePoint { x: p.x, y: p.y };
        let q = self.nearest_boundary_point(p).point;
        if q == p {
            return Err(none);
        }
        let outward = (q - p) / (q - p).norm();
        let ulp = q.x.abs().max(q.y.abs()).max(f64::MIN_POSITIVE) * f64::EPSILON;
        let mut step = 0.0;
        while step <= SNAP_NUDGE_ULPS * ulp {
            let c = q + outward * step;
            if self.contains(c) {
                return Ok(Snap {
                    point: c,
                    distance: (c - p).norm(),
                    location,
                    obstacle: self.obstacle_at(p),
                });
            }
            step = if step == 0.0 { ulp } else { 2.0 * step };
        }
        Err(none)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::square as sq;

    #[test]
    fn a_point_in_an_obstacle_snaps_to_its_nearest_side_and_names_it() {
        let d = Domain::new(
            sq(0.0, 0.0, 10.0),
            vec![sq(2.0, 2.0, 2.0), sq(4.0, 4.0, 3.0)],
        )
        .unwrap();
        let s = d.nearest_free_point(Point::new(5.0, 6.5)).unwrap();
        assert_eq!(s.location, PointLocation::Blocked);
        assert_eq!(
            s.obstacle,
            Some(Obstacle {
                polygon: 0,
                hole: 1
            })
        );
        assert!(d.contains(s.point));
        assert!((s.distance - 0.5).abs() < 1e-12, "{s:?}");
        // Outside: the outer ring.
        let s = d.nearest_free_point(Point::new(-3.0, 5.0)).unwrap();
        assert_eq!((s.location, s.obstacle), (PointLocation::Outside, None));
        assert!((s.distance - 3.0).abs() < 1e-12);
        // Free: itself.
        let s = d.nearest_free_point(Point::new(1.0, 1.0)).unwrap();
        assert_eq!((s.point, s.distance), (Point::new(1.0, 1.0), 0.0));
    }

    /// The nudge stays within its bound: on a slanted obstacle, every
    /// snapped point is free and no farther than the nearest boundary point
    /// plus SNAP_NUDGE_ULPS ulps.
    #[test]
    fn a_snapped_point_is_free_and_within_the_nudge_of_the_boundary() {
        let hole = vec![
            Point::new(1.0, 1.0),
            Point::new(1.1, 7.3),
            Point::new(7.7, 7.9),
            Point::new(7.3, 0.7),
        ];
        let d = Domain::new(sq(-10.0, -10.0, 30.0), vec![hole.clone()]).unwrap();
        for i in 0..200 {
            let p = Point::new(1.5 + 0.029 * f64::from(i), 2.0 + 0.013 * f64::from(i));
            assert_eq!(d.locate(p), PointLocation::Blocked);
            let s = d.nearest_free_point(p).unwrap();
            assert!(d.contains(s.point), "{p:?} -> {s:?}");
            let nearest = (0..4)
                .map(|k| (nearest_on_segment(hole[k], hole[(k + 1) % 4], p) - p).norm())
                .fold(f64::INFINITY, f64::min);
            let ulp = 8.0 * f64::EPSILON;
            assert!(s.distance >= nearest - ulp, "{s:?} vs {nearest}");
            assert!(
                s.distance <= nearest + SNAP_NUDGE_ULPS * ulp,
                "{s:?} vs {nearest}"
            );
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(128))]

        /// Any point snaps to a free point no farther than any boundary
        /// vertex (the nearest boundary point is at most that far), up to
        /// the nudge.
        #[test]
        fn snapping_reaches_free_space_no_farther_than_the_boundary(
            x in -5.0f64..25.0, y in -5.0f64..25.0,
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..4.0), 0..5)
        ) {
            let d = crate::test_shapes::room_with_squares(&holes);
            let p = Point::new(x, y);
            let s = d.nearest_free_point(p).unwrap();
            proptest::prop_assert!(d.contains(s.point));
            let vertex = d
                .polygons()
                .iter()
                .flat_map(|poly| poly.outer.iter().chain(poly.holes.iter().flatten()))
                .map(|v| (*v - p).norm())
                .fold(f64::INFINITY, f64::min);
            proptest::prop_assert!(s.distance <= vertex + SNAP_NUDGE_ULPS * 32.0 * f64::EPSILON);
            proptest::prop_assert_eq!(s.obstacle.is_some(), d.locate(p) == PointLocation::Blocked);
        }
    }
}
