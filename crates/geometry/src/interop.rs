//! Conversions to and from geo-types, the geometry types of the Rust GIS
//! ecosystem (geo, shapely-like operations, GeoJSON and WKT crates):
//! a [`Domain`] from a `Polygon` or `MultiPolygon` (validated, as every
//! domain is) and back, a [`Path`] to and from a `LineString`.
//!
//! ```
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use geo_types::{polygon, LineString, MultiPolygon};
//! use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine};
//! let room = polygon!(
//!     exterior: [(x: 0.0, y: 0.0), (x: 10.0, y: 0.0), (x: 10.0, y: 10.0), (x: 0.0, y: 10.0)],
//!     interiors: [[(x: 4.0, y: 4.0), (x: 6.0, y: 4.0), (x: 6.0, y: 6.0), (x: 4.0, y: 6.0)]],
//! );
//! let domain = std::sync::Arc::new(Domain::try_from(room)?);
//! let path = MeshEngine::new(domain.clone())
//!     .shortest_path(Point::new(1.0, 5.0), Point::new(9.0, 5.0))?
//!     .expect("connected");
//! let line = LineString::from(&path);
//! assert_eq!(line.0.len(), path.points.len());
//! // And back: the domain as a MultiPolygon, closed rings.
//! let back = MultiPolygon::from(domain.as_ref());
//! assert_eq!(back.0[0].interiors().len(), 1);
//! # Ok(()) }
//! ```

use geo_types::{Coord, LineString, MultiPolygon, Polygon};

use crate::{Domain, DomainError, Path, Point, PolygonWithHoles};

fn point(c: Coord<f64>) -> Point {
    Point::new(c.x, c.y)
}

fn coord(p: Point) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// A ring's points without the closing repeat of the first.
fn open_ring(ring: &LineString<f64>) -> Vec<Point> {
    let mut points: Vec<Point> = ring.0.iter().copied().map(point).collect();
    if points.len() > 1 && points.first() == points.last() {
        points.pop();
    }
    points
}

/// A closed ring (the first point repeated at the end), as geo-types keeps
/// polygon rings.
fn closed_ring(ring: &[Point]) -> LineString<f64> {
    let mut coords: Vec<Coord<f64>> = ring.iter().copied().map(coord).collect();
    if let Some(&first) = coords.first() {
        coords.push(first);
    }
    LineString(coords)
}

impl From<&Polygon<f64>> for PolygonWithHoles {
    fn from(p: &Polygon<f64>) -> Self {
        PolygonWithHoles::new(
            open_ring(p.exterior()),
            p.interiors().iter().map(open_ring).collect(),
        )
    }
}

impl From<&PolygonWithHoles> for Polygon<f64> {
    fn from(p: &PolygonWithHoles) -> Self {
        Polygon::new(
            closed_ring(&p.outer),
            p.holes.iter().map(|h| closed_ring(h)).collect(),
        )
    }
}

impl TryFrom<Polygon<f64>> for Domain {
    type Error = DomainError;

    /// A domain of one polygon, validated ([`Domain::from_polygons`]).
    fn try_from(p: Polygon<f64>) -> Result<Self, DomainError> {
        Domain::from_polygons(vec![PolygonWithHoles::from(&p)])
    }
}

impl TryFrom<MultiPolygon<f64>> for Domain {
    type Error = DomainError;

    /// A domain of the polygons, validated ([`Domain::from_polygons`]).
    fn try_from(m: MultiPolygon<f64>) -> Result<Self, DomainError> {
        Domain::from_polygons(m.0.iter().map(PolygonWithHoles::from).collect())
    }
}

impl From<&Domain> for MultiPolygon<f64> {
    /// The domain's polygons, normalized (outer rings counterclockwise,
    /// holes clockwise), with closed rings.
    fn from(d: &Domain) -> Self {
        MultiPolygon(d.polygons().iter().map(Polygon::from).collect())
    }
}

impl From<&Path> for LineString<f64> {
    fn from(p: &Path) -> Self {
        LineString(p.points.iter().copied().map(coord).collect())
    }
}

impl From<&LineString<f64>> for Path {
    /// A path through the line's points, its length summed.
    fn from(l: &LineString<f64>) -> Self {
        Path::from_points(l.0.iter().copied().map(point).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geo_types::polygon;

    #[test]
    fn a_domain_goes_to_geo_types_and_back_unchanged() {
        let p = polygon!(
            exterior: [(x: 0.0, y: 0.0), (x: 10.0, y: 0.0), (x: 10.0, y: 10.0), (x: 0.0, y: 10.0), (x: 0.0, y: 0.0)],
            interiors: [[(x: 4.0, y: 4.0), (x: 4.0, y: 6.0), (x: 6.0, y: 6.0), (x: 6.0, y: 4.0)]],
        );
        let d = Domain::try_from(p).unwrap();
        let m = MultiPolygon::from(&d);
        assert_eq!(m.0[0].exterior().0.first(), m.0[0].exterior().0.last());
        let again = Domain::try_from(m).unwrap();
        assert_eq!(again.polygons(), d.polygons());
    }

    #[test]
    fn an_invalid_polygon_is_a_domain_error() {
        let bowtie = polygon!(
            exterior: [(x: 0.0, y: 0.0), (x: 2.0, y: 2.0), (x: 2.0, y: 0.0), (x: 0.0, y: 2.0)],
            interiors: [],
        );
        assert!(Domain::try_from(bowtie).is_err());
    }

    #[test]
    fn a_path_and_a_line_string_carry_the_same_points() {
        let path = Path::from_points(vec![Point::new(0.0, 0.0), Point::new(3.0, 4.0)]);
        let line = LineString::from(&path);
        let back = Path::from(&line);
        assert_eq!(back, path);
        assert_eq!(back.length, 5.0);
    }

    #[cfg(feature = "serde")]
    #[test]
    fn results_serialize_with_the_serde_feature() {
        let path = Path::from_points(vec![Point::new(0.0, 0.0), Point::new(3.0, 4.0)]);
        let text = serde_json::to_string(&path).unwrap();
        let back: Path = serde_json::from_str(&text).unwrap();
        assert_eq!(back, path);
    }
}
