//! Well-known text: `POLYGON` or `MULTIPOLYGON`.

use super::FormatError;
use crate::domain::PolygonWithHoles;
use crate::{Domain, Point};
use std::str::FromStr;

fn polygon(p: &wkt::types::Polygon<f64>, place: &str) -> Result<PolygonWithHoles, FormatError> {
    let mut rings = p.rings().iter().map(|r| {
        r.coords()
            .iter()
            .map(|c| Point::new(c.x, c.y))
            .collect::<Vec<_>>()
    });
    let outer = rings.next().ok_or_else(|| FormatError::Content {
        place: place.into(),
        message: "empty polygon".into(),
    })?;
    Ok(PolygonWithHoles::new(outer, rings.collect()))
}

/// Parses a WKT `POLYGON` or `MULTIPOLYGON`.
///
/// ```
/// let d = trackability_geometry::io::wkt_format::parse(
///     "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))").unwrap();
/// assert_eq!(d.polygons()[0].holes.len(), 1);
/// ```
///
/// # Errors
/// A [`FormatError`] for malformed text or another geometry type.
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    let w = wkt::Wkt::<f64>::from_str(text.trim()).map_err(|e| FormatError::Syntax {
        line: 1,
        message: format!("malformed WKT: {e}"),
    })?;
    let polys = match &w {
        wkt::Wkt::Polygon(p) => vec![polygon(p, "polygon")?],
        wkt::Wkt::MultiPolygon(m) => m
            .polygons()
            .iter()
            .enumerate()
            .map(|(i, p)| polygon(p, &format!("polygon {i}")))
            .collect::<Result<_, _>>()?,
        _ => {
            return Err(FormatError::Content {
                place: "geometry".into(),
                message: "expected POLYGON or MULTIPOLYGON".into(),
            })
        }
    };
    Ok(Domain::from_polygons(polys)?)
}

/// Writes a domain as WKT (`POLYGON` for one component, else `MULTIPOLYGON`).
pub fn write(domain: &Domain) -> String {
    let ring = |r: &[Point]| {
        let mut v: Vec<String> = r.iter().map(|p| format!("{:?} {:?}", p.x, p.y)).collect();
        if let Some(first) = v.first().cloned() {
            v.push(first);
        }
        format!("({})", v.join(", "))
    };
    let poly = |p: &PolygonWithHoles| {
        let rings: Vec<String> = std::iter::once(&p.outer)
            .chain(&p.holes)
            .map(|r| ring(r))
            .collect();
        format!("({})", rings.join(", "))
    };
    let ps = domain.polygons();
    if ps.len() == 1 {
        format!("POLYGON {}", poly(&ps[0]))
    } else {
        format!(
            "MULTIPOLYGON ({})",
            ps.iter().map(poly).collect::<Vec<_>>().join(", ")
        )
    }
}
