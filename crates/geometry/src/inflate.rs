//! A robot of radius R as a point: every obstacle grown and every outer
//! boundary shrunk by R ([`Domain::inflate`]), so that a path of the
//! inflated domain keeps clearance at least R from the original boundary.
//!
//! The grown obstacles are the Minkowski sum of the boundary with a disk,
//! replaced by polygons that **contain** it: each edge swept by the disk
//! is covered on its free side by a rectangle of width R, and each vertex
//! by a regular [`INFLATE_SIDES`]-gon circumscribing the disk, its inradius
//! [`CORNER_GROWTH`] times R (inscribed chords, as a buffer's arcs have,
//! would cut inside the disk and leave clearance below R). Every constructed vertex is computed for a radius grown by
//! [`INFLATE_MARGIN_ULPS`] units in the last place of the domain's largest
//! coordinate, which covers the rounding of the construction, so the
//! polygons contain the exact sweep; the exact overlay then subtracts them,
//! and it moves a rounded crossing only into free space (the obstacles
//! grow). Inflation is conservative: the circumscribed polygons are a
//! little larger than the disk, so a passage a disk could just pass may
//! close; a shortest path pays at most `(g sec(pi / N) - 1) R phi` more
//! per turn of angle `phi` than one around the true disks, with g =
//! [`CORNER_GROWTH`] (1.5 % of `R phi` for N = 32): the path around a
//! corner polygon is no longer than around the circle of radius
//! `g R sec(pi / N)` that contains it, and the length of a path wrapped
//! around a circle grows with its radius at the rate of its turning angle.
//!
//! Pinch points of the result (two grown obstacles that just touch) are
//! closed: a disk cannot pass where the grown obstacles meet.

use crate::overlay::{self, OverlayError};
use crate::triangulation::PinchPoints;
use crate::{Domain, Point, PolygonWithHoles};

/// Sides of the regular polygon that replaces a vertex's disk.
pub const INFLATE_SIDES: usize = 32;

/// How far the constructed polygons are grown beyond the radius, in units
/// in the last place of the largest coordinate the construction meets (the
/// domain's coordinates plus the radius): the rounding of a corner point, of
/// an edge's normal and of the polygon's circumradius is a few units; 64
/// leaves room, and the clearance tests accept this margin.
pub const INFLATE_MARGIN_ULPS: f64 = 64.0;

/// How much larger the corners' inradius is than the bands' half-width:
/// 1 %. It keeps the overlay's crossings steep: a band's side meets a
/// corner's sides at about acos(1 / 1.01), 8 degrees, or more (equal radii
/// would make them nearly tangent), and it lets each band stop
/// [`BAND_SHORTENING`] short of its edge's ends, inside the corners, so
/// that the bands of two nearly collinear edges never cross (they would
/// at the edges' small angle, too shallow to round).
pub const CORNER_GROWTH: f64 = 1.01;

/// How far short of its edge's ends a band stops, as a share of its
/// half-width: 0.1 (the corner of inradius [`CORNER_GROWTH`] times the
/// half-width covers what is left: sqrt(0.1^2 + 1) < 1.01).
pub const BAND_SHORTENING: f64 = 0.1;

/// How far a band's base lies inside the obstacle, as a share of its
/// width: 0.05 (its corners stay inside the corner polygons:
/// sqrt(0.1^2 + 0.05^2) < 1).
pub const BAND_SINK: f64 = 0.05;

/// Why a domain could not be inflated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum InflateError {
    /// The radius is not a finite number >= 0.
    #[error("the radius must be a finite number >= 0, got {0}")]
    BadRadius(f64),
    /// Nothing is left: the radius fills the whole domain.
    #[error("a robot of radius {0} fits nowhere in the domain")]
    NoRoom(f64),
    /// The polygons of the result do not form a valid domain.
    #[error("growing the obstacles by {radius}: {source}")]
    Invalid {
        /// The radius.
        radius: f64,
        /// Why.
        source: crate::DomainError,
    },
    /// The overlay of the grown obstacles failed.
    #[error("growing the obstacles by {radius}: {source}")]
    Overlay {
        /// The radius.
        radius: f64,
        /// Why.
        source: OverlayError,
    },
}

/// The margin of [`INFLATE_MARGIN_ULPS`] for a domain and a radius: the
/// ulps of the largest coordinate the construction meets.
pub fn inflate_margin(domain: &Domain, radius: f64) -> f64 {
    let (lo, hi) = domain.bounding_box();
    let largest = [lo.x, lo.y, hi.x, hi.y]
        .into_iter()
        .fold(0.0f64, |m, c| m.max(c.abs()))
        + radius;
    INFLATE_MARGIN_ULPS * largest.max(f64::MIN_POSITIVE) * f64::EPSILON
}

impl Domain {
    /// The free space of a disk of radius `radius`: the domain with every
    /// obstacle grown and every outer ring shrunk by `radius`, so that
    /// every path of the result keeps clearance at least `radius` from
    /// this domain's boundary (up to [`inflate_margin`]). A radius of 0 is
    /// the domain itself (with pinch points closed). The construction:
    /// bands of width `radius` on every edge's free side and regular
    /// [`INFLATE_SIDES`]-gons of inradius [`CORNER_GROWTH`] times `radius`
    /// at the vertices, subtracted by the exact overlay; a shortest path
    /// pays at most `(CORNER_GROWTH sec(pi / INFLATE_SIDES) - 1) radius
    /// phi` per turn of angle `phi` (the README's `--radius`).
    ///
    /// ```
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// use trackability_geometry::{Domain, Point, PointLocation};
    /// let sq = |x: f64, y: f64, s: f64| vec![Point::new(x, y), Point::new(x + s, y),
    ///     Point::new(x + s, y + s), Point::new(x, y + s)];
    /// let d = Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 4.0, 2.0)])?;
    /// let robot = d.inflate(0.5)?;
    /// assert_eq!(robot.locate(Point::new(3.7, 5.0)), PointLocation::Blocked);
    /// assert_eq!(robot.locate(Point::new(0.3, 5.0)), PointLocation::Outside);
    /// assert_eq!(robot.locate(Point::new(3.4, 5.0)), PointLocation::Free);
    /// # Ok(()) }
    /// ```
    ///
    /// # Errors
    /// [`InflateError::BadRadius`], [`InflateError::NoRoom`] when nothing
    /// is left, [`InflateError::Overlay`] when the overlay fails.
    pub fn inflate(&self, radius: f64) -> Result<Domain, InflateError> {
        if !(radius.is_finite() && radius >= 0.0) {
            return Err(InflateError::BadRadius(radius));
        }
        let closed = |d: Result<Domain, crate::DomainError>| {
            d.map_err(|source| InflateError::Invalid { radius, source })
        };
        if radius == 0.0 {
            return closed(Domain::from_polygons_with(
                self.polygons().to_vec(),
                PinchPoints::Closed,
            ));
        }
        let outers: Vec<PolygonWithHoles> = self
            .polygons()
            .iter()
            .map(|p| PolygonWithHoles::new(p.outer.clone(), Vec::new()))
            .collect();
        let mut obstacles: Vec<PolygonWithHoles> = self
            .polygons()
            .iter()
            .flat_map(|p| p.holes.iter())
            .map(|h| PolygonWithHoles::new(h.clone(), Vec::new()))
            .collect();
        let grown = radius + inflate_margin(self, radius);
        for poly in self.polygons() {
            for ring in std::iter::once(&poly.outer).chain(&poly.holes) {
                for k in 0..ring.len() {
                    let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
                    obstacles.push(corner(a, CORNER_GROWTH * grown));
                    obstacles.extend(band(a, b, grown));
                }
            }
        }
        let domain = overlay::free_space(&outers, &obstacles).map_err(|source| match source {
            OverlayError::Empty => InflateError::NoRoom(radius),
            source => InflateError::Overlay { radius, source },
        })?;
        closed(domain.with_pinch_points(PinchPoints::Closed))
    }
}

/// The regular polygon of [`INFLATE_SIDES`] sides with inradius `r`
/// centred at `c` (circumscribing the disk of radius `r`).
fn corner(c: Point, r: f64) -> PolygonWithHoles {
    let n = INFLATE_SIDES as f64;
    let circumradius = r / (std::f64::consts::PI / n).cos();
    let ring = (0..INFLATE_SIDES)
        .map(|k| {
            let theta = 2.0 * std::f64::consts::PI * (k as f64) / n;
            Point::new(
                c.x + circumradius * theta.cos(),
                c.y + circumradius * theta.sin(),
            )
        })
        .collect();
    PolygonWithHoles::new(ring, Vec::new())
}

/// The rectangle of width `r` on the free side (the left) of edge `ab`,
/// its base [`BAND_SINK`] times `r` inside the obstacle, stopping
/// [`BAND_SHORTENING`] times `r` short of both ends (none for an edge too
/// short to leave a band: the two corners cover it). A base on the edge
/// itself would, once rounded, cross the edge at a vanishing angle.
fn band(a: Point, b: Point, r: f64) -> Option<PolygonWithHoles> {
    let d = b - a;
    let len = d.norm();
    let cut = BAND_SHORTENING * r;
    if len <= 2.0 * cut {
        return None;
    }
    let along = d * (cut / len);
    let left = nalgebra::Vector2::new(-d.y, d.x) / len;
    let (a, b) = (
        a + along - left * (BAND_SINK * r),
        b - along - left * (BAND_SINK * r),
    );
    let n = left * ((1.0 + BAND_SINK) * r);
    Some(PolygonWithHoles::new(vec![a, b, b + n, a + n], Vec::new()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::square as sq;
    use crate::{MeshEngine, PointLocation, ShortestPathEngine};
    use std::sync::Arc;

    #[test]
    fn a_radius_of_zero_is_the_domain_itself() {
        let d = Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 4.0, 2.0)]).unwrap();
        let same = d.inflate(0.0).unwrap();
        assert_eq!(same.polygons(), d.polygons());
    }

    #[test]
    fn bad_radii_and_no_room_are_errors() {
        let d = Domain::new(sq(0.0, 0.0, 10.0), vec![]).unwrap();
        assert_eq!(d.inflate(-1.0).unwrap_err(), InflateError::BadRadius(-1.0));
        assert!(matches!(
            d.inflate(f64::NAN).unwrap_err(),
            InflateError::BadRadius(_)
        ));
        assert_eq!(d.inflate(5.0).unwrap_err(), InflateError::NoRoom(5.0));
        assert!(d.inflate(4.9).is_ok());
    }

    /// The grown corner contains the disk: the point at distance r from a
    /// convex obstacle corner, diagonally out, is blocked, as is every
    /// point a little nearer than r to a side.
    #[test]
    fn the_grown_obstacle_contains_the_disk_at_corners_and_sides() {
        let d = Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 4.0, 2.0)]).unwrap();
        let r = 1.0;
        let inflated = d.inflate(r).unwrap();
        let s = std::f64::consts::FRAC_1_SQRT_2 * (r - 1e-9);
        for (cx, cy, dx, dy) in [
            (4.0, 4.0, -1.0, -1.0),
            (6.0, 4.0, 1.0, -1.0),
            (6.0, 6.0, 1.0, 1.0),
            (4.0, 6.0, -1.0, 1.0),
        ] {
            let p = Point::new(cx + dx * s, cy + dy * s);
            assert_eq!(inflated.locate(p), PointLocation::Blocked, "{p:?}");
        }
        assert_eq!(
            inflated.locate(Point::new(3.0 + 1e-9, 5.0)),
            PointLocation::Blocked
        );
        assert_eq!(
            inflated.locate(Point::new(3.0 - 1e-6, 5.0)),
            PointLocation::Free
        );
    }

    /// Two obstacles 1.5 apart: a robot of radius 0.7 passes between
    /// them, one of radius 0.8 does not (the passage is closed, not
    /// squeezed through a pinch point).
    #[test]
    fn a_passage_narrower_than_the_robot_closes() {
        let d = Domain::new(
            sq(0.0, 0.0, 20.0),
            vec![
                vec![
                    Point::new(5.0, 0.0),
                    Point::new(6.0, 0.0),
                    Point::new(6.0, 9.25),
                    Point::new(5.0, 9.25),
                ],
                vec![
                    Point::new(5.0, 10.75),
                    Point::new(6.0, 10.75),
                    Point::new(6.0, 20.0),
                    Point::new(5.0, 20.0),
                ],
            ],
        )
        .unwrap();
        let (a, b) = (Point::new(2.0, 10.0), Point::new(9.0, 10.0));
        let thin = Arc::new(d.inflate(0.7).unwrap());
        let e = MeshEngine::new(thin.clone());
        let p = e.shortest_path(a, b).unwrap().expect("0.7 passes");
        assert!(d.path_clearance(&p.points) >= 0.7 - inflate_margin(&d, 0.7));
        let fat = Arc::new(d.inflate(0.8).unwrap());
        let e = MeshEngine::new(fat);
        assert_eq!(e.shortest_path(a, b).unwrap(), None, "0.8 does not pass");
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]

        /// Every segment of every shortest path of the inflated domain keeps
        /// clearance >= R - margin from the original boundary.
        #[test]
        fn every_inflated_path_keeps_its_clearance(
            r in 0.05f64..0.9,
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..3.0, 0.5f64..3.0), 1..7),
            seed in 0u64..1000,
        ) {
            let mut rects = Vec::new();
            let mut used = std::collections::HashSet::new();
            for (i, j, w, h) in holes {
                if used.insert((i, j)) {
                    let (x, y) = (1.0 + 5.0 * f64::from(i), 1.0 + 5.0 * f64::from(j));
                    // A slanted quadrilateral: not axis-aligned edges only.
                    rects.push(vec![
                        Point::new(x, y),
                        Point::new(x + w, y + 0.3),
                        Point::new(x + w - 0.2, y + h),
                        Point::new(x + 0.1, y + h - 0.4),
                    ]);
                }
            }
            let d = Domain::new(sq(0.0, 0.0, 21.0), rects).unwrap();
            let inflated = match d.inflate(r) {
                Ok(i) => Arc::new(i),
                Err(InflateError::NoRoom(_)) => return Ok(()),
                Err(e) => return Err(proptest::test_runner::TestCaseError::fail(e.to_string())),
            };
            let margin = inflate_margin(&d, r);
            let points = inflated.random_free_points(8, seed);
            let e = MeshEngine::new(inflated.clone());
            for w in points.windows(2) {
                proptest::prop_assert!(d.nearest_boundary_point(w[0]).distance >= r - margin);
                if let Some(p) = e.shortest_path(w[0], w[1]).unwrap() {
                    let c = d.path_clearance(&p.points);
                    proptest::prop_assert!(c >= r - margin, "clearance {} < {} - {}", c, r, margin);
                }
            }
        }
    }
}
