//! GeoJSON domains.
//!
//! Accepted: a Polygon or MultiPolygon geometry, a Feature, or a
//! FeatureCollection. In features, the property `role` says what a polygon
//! is: `domain` (also assumed when a polygon feature has no role) or
//! `obstacle`. Obstacles are unioned and subtracted from the domain
//! polygon(s). Features of other roles or geometry types (the named points
//! and paths of a fixture, say) are ignored, so every fixture file is itself
//! a valid domain file.
//!
//! Obstacles that are disjoint and inside a domain polygon become its holes
//! exactly as given; only when they overlap (or cross the domain's boundary)
//! is the polygon boolean algebra of `geo` used, which may round the
//! coordinates of the new intersection points.

use super::FormatError;
use crate::domain::{point_in_ring, PolygonWithHoles};
use crate::{Domain, Point};
use geojson::{Feature, GeoJson, Geometry, Value};

type Rings = Vec<Vec<Vec<f64>>>;

fn ring_points(ring: &[Vec<f64>], place: &str) -> Result<Vec<Point>, FormatError> {
    ring.iter()
        .enumerate()
        .map(|(k, pos)| {
            if pos.len() < 2 {
                return Err(FormatError::Content {
                    place: format!("{place}, vertex {k}"),
                    message: "a position needs two coordinates".into(),
                });
            }
            Ok(Point::new(pos[0], pos[1]))
        })
        .collect()
}

fn polygon(rings: &Rings, place: &str) -> Result<PolygonWithHoles, FormatError> {
    let mut it = rings.iter().enumerate();
    let (_, outer) = it.next().ok_or_else(|| FormatError::Content {
        place: place.into(),
        message: "polygon without rings".into(),
    })?;
    let outer = ring_points(outer, &format!("{place}, exterior ring"))?;
    let holes = it
        .map(|(i, r)| ring_points(r, &format!("{place}, interior ring {}", i - 1)))
        .collect::<Result<_, _>>()?;
    Ok(PolygonWithHoles::new(outer, holes))
}

fn polygons(g: &Geometry, place: &str) -> Result<Option<Vec<PolygonWithHoles>>, FormatError> {
    Ok(match &g.value {
        Value::Polygon(p) => Some(vec![polygon(p, place)?]),
        Value::MultiPolygon(m) => Some(
            m.iter()
                .enumerate()
                .map(|(i, p)| polygon(p, &format!("{place}, polygon {i}")))
                .collect::<Result<_, _>>()?,
        ),
        _ => None,
    })
}

fn role(f: &Feature) -> Option<&str> {
    f.properties.as_ref()?.get("role")?.as_str()
}

/// Parses a GeoJSON domain.
///
/// ```
/// let text = r#"{"type":"FeatureCollection","features":[
///   {"type":"Feature","properties":{"role":"domain"},"geometry":{"type":"Polygon",
///    "coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
///   {"type":"Feature","properties":{"role":"obstacle"},"geometry":{"type":"Polygon",
///    "coordinates":[[[2,2],[5,2],[5,5],[2,5],[2,2]]]}},
///   {"type":"Feature","properties":{"role":"obstacle"},"geometry":{"type":"Polygon",
///    "coordinates":[[[4,4],[7,4],[7,7],[4,7],[4,4]]]}}]}"#;
/// let d = trackability_geometry::io::geojson_format::parse(text).unwrap();
/// // The two overlapping obstacles became one hole.
/// assert_eq!(d.polygons()[0].holes.len(), 1);
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line and column of a JSON syntax error, or
/// the feature, polygon, ring and vertex of invalid geometry.
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| FormatError::Syntax {
        line: e.line(),
        message: format!("malformed JSON: {e}"),
    })?;
    let gj = GeoJson::from_json_value(value).map_err(|e| FormatError::Content {
        place: "document".into(),
        message: format!("not GeoJSON: {e}"),
    })?;
    let mut domain: Vec<(String, PolygonWithHoles)> = Vec::new();
    let mut obstacles: Vec<(String, PolygonWithHoles)> = Vec::new();
    let mut take = |f: &Feature, place: String| -> Result<(), FormatError> {
        let Some(g) = &f.geometry else { return Ok(()) };
        let target = match role(f) {
            None | Some("domain") => &mut domain,
            Some("obstacle") => &mut obstacles,
            Some(_) => return Ok(()),
        };
        if let Some(ps) = polygons(g, &place)? {
            target.extend(ps.into_iter().map(|p| (place.clone(), p)));
        }
        Ok(())
    };
    match &gj {
        GeoJson::Geometry(g) => {
            let ps = polygons(g, "geometry")?.ok_or_else(|| FormatError::Content {
                place: "geometry".into(),
                message: "expected a Polygon or MultiPolygon".into(),
            })?;
            domain.extend(ps.into_iter().map(|p| ("geometry".to_string(), p)));
        }
        GeoJson::Feature(f) => take(f, "feature".into())?,
        GeoJson::FeatureCollection(fc) => {
            for (i, f) in fc.features.iter().enumerate() {
                take(f, format!("feature {i}"))?;
            }
        }
    }
    if domain.is_empty() {
        return Err(FormatError::Content {
            place: "document".into(),
            message: "no domain polygon (a Polygon or MultiPolygon, role \"domain\")".into(),
        });
    }
    build(domain, obstacles)
}

fn build(
    domain: Vec<(String, PolygonWithHoles)>,
    obstacles: Vec<(String, PolygonWithHoles)>,
) -> Result<Domain, FormatError> {
    // First, exactly as given: each obstacle a hole of the polygon containing it.
    let mut polys: Vec<PolygonWithHoles> = domain.iter().map(|(_, p)| p.clone()).collect();
    let mut all_placed = true;
    for (_, o) in &obstacles {
        let home = o.outer.iter().find_map(|&q| {
            polys
                .iter()
                .position(|p| point_in_ring(&p.outer, q) == Some(true))
        });
        match home {
            Some(i) => {
                polys[i].holes.push(o.outer.clone());
                all_placed &= o.holes.is_empty();
            }
            None => all_placed = false,
        }
    }
    let direct = Domain::from_polygons(polys);
    match direct {
        Ok(d) if all_placed => return Ok(d),
        Err(e) if obstacles.is_empty() => {
            let place = if domain.len() == 1 {
                domain[0].0.clone()
            } else {
                "domain polygons".into()
            };
            return Err(FormatError::Content {
                place,
                message: format!("invalid domain: {e}"),
            });
        }
        _ => {}
    }
    // Overlapping obstacles: union them and subtract from the domain.
    let to_geo = |p: &PolygonWithHoles| {
        let ring =
            |r: &[Point]| geo::LineString::from(r.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>());
        geo::Polygon::new(ring(&p.outer), p.holes.iter().map(|h| ring(h)).collect())
    };
    use geo::BooleanOps;
    let dom = geo::MultiPolygon::new(domain.iter().map(|(_, p)| to_geo(p)).collect());
    let obs: Vec<geo::Polygon> = obstacles.iter().map(|(_, p)| to_geo(p)).collect();
    let obs_union = geo::unary_union(&obs);
    let free = dom.difference(&obs_union);
    let polys: Vec<PolygonWithHoles> = free
        .0
        .iter()
        .map(|p| {
            let ring =
                |r: &geo::LineString| r.0.iter().map(|c| Point::new(c.x, c.y)).collect::<Vec<_>>();
            PolygonWithHoles::new(ring(p.exterior()), p.interiors().iter().map(ring).collect())
        })
        .collect();
    if polys.is_empty() {
        return Err(FormatError::Content {
            place: "document".into(),
            message: "the obstacles cover the whole domain".into(),
        });
    }
    Domain::from_polygons(polys).map_err(|e| FormatError::Content {
        place: "domain minus the union of obstacles".into(),
        message: format!("invalid domain: {e}"),
    })
}

fn ring_json(r: &[Point]) -> serde_json::Value {
    let mut v: Vec<serde_json::Value> = r.iter().map(|p| serde_json::json!([p.x, p.y])).collect();
    if let Some(first) = v.first().cloned() {
        v.push(first);
    }
    serde_json::Value::Array(v)
}

/// The GeoJSON geometry of a domain: a Polygon for one component, else a
/// MultiPolygon (closed rings, outer counterclockwise, holes clockwise).
pub fn domain_geometry(domain: &Domain) -> serde_json::Value {
    let poly = |p: &PolygonWithHoles| {
        serde_json::Value::Array(
            std::iter::once(&p.outer)
                .chain(&p.holes)
                .map(|r| ring_json(r))
                .collect(),
        )
    };
    let ps = domain.polygons();
    if ps.len() == 1 {
        serde_json::json!({"type": "Polygon", "coordinates": poly(&ps[0])})
    } else {
        serde_json::json!({"type": "MultiPolygon", "coordinates": ps.iter().map(poly).collect::<Vec<_>>()})
    }
}

/// A domain as a GeoJSON FeatureCollection with one feature of role
/// `domain`; `extra` features (points, paths) are appended.
pub fn write(domain: &Domain, extra: Vec<serde_json::Value>) -> String {
    let mut features = vec![serde_json::json!({
        "type": "Feature",
        "properties": {"role": "domain"},
        "geometry": domain_geometry(domain),
    })];
    features.extend(extra);
    let doc = serde_json::json!({"type": "FeatureCollection", "features": features});
    let mut s = serde_json::to_string_pretty(&doc).unwrap_or_default();
    s.push('\n');
    s
}
