//! GeoJSON domains.
//!
//! Accepted: a Polygon or MultiPolygon geometry, a Feature, or a
//! FeatureCollection. In features, the property `role` says what a polygon
//! is, matched without regard to case: `domain` (also assumed when a
//! polygon feature has no role) or `obstacle`; the roles `point`, `path`
//! and `certificate` of a fixture are ignored, and so are geometries that
//! are not polygons, so every fixture file is itself a valid domain file.
//! Any other role on a polygon is an error naming the feature (a building
//! layer whose role is misspelt must not become free space). Obstacles are
//! unioned and subtracted from the domain polygon(s).
//!
//! With [`GeoJsonOptions::obstacles_only`] (a footprint layer, as GIS tools
//! export it, without roles) every polygon is an obstacle and the domain is
//! the bounding box of them all grown by a margin.
//!
//! Obstacles that are disjoint and inside a domain polygon become its holes
//! exactly as given; only when they overlap (or cross the domain's boundary)
//! is the polygon boolean algebra of `geo` used, which may round the
//! coordinates of the new intersection points.
//!
//! Numbers are read by serde_json with `float_roundtrip`: a decimal in the
//! file becomes the nearest double, as in the WKT and `.poly` readers.

use super::{FormatError, ReadLimits};
use crate::domain::{point_in_ring, PolygonWithHoles};
use crate::{Domain, Point};
use geojson::{Feature, GeoJson, Geometry, Value};

type Rings = Vec<Vec<Vec<f64>>>;

/// How a GeoJSON file is read.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GeoJsonOptions {
    /// `Some(margin)`: every polygon is an obstacle, inside the bounding box
    /// of all of them grown by `margin` on every side (`None` for the
    /// margin: 1 % of the box's diagonal). `None`: the roles decide.
    pub obstacles_only: Option<Option<f64>>,
}

/// What a GeoJSON file held, for the loader's one-line summary, and its
/// coordinate reference system.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// The document's `crs` member as written (the 2008 GeoJSON spec's;
    /// RFC 7946 dropped it, but GIS tools still write it), kept so that
    /// GeoJSON output can carry it through.
    pub crs: Option<serde_json::Value>,
    /// Polygons read as the domain.
    pub domain_polygons: usize,
    /// Polygons read as obstacles.
    pub obstacles: usize,
    /// Features ignored (fixture points, paths, certificates, geometries
    /// that are not polygons, features without geometry).
    pub ignored: usize,
    /// The obstacle polygons as read, with their features, before the
    /// union merged any (for messages naming the obstacle at a point).
    pub obstacle_sources: Vec<super::origins::ObstacleSource>,
}

impl std::fmt::Display for Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let plural =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        write!(
            f,
            "{}, {}, {} ignored",
            plural(self.domain_polygons, "domain polygon", "domain polygons"),
            plural(self.obstacles, "obstacle", "obstacles"),
            self.ignored
        )
    }
}

/// The roles a feature may have (compared without regard to case).
/// `triangulation` and `visibility-graph` are what `render` writes beside
/// the domain: read back, they are ignored like a fixture's paths.
pub const ROLES: [&str; 7] = [
    "domain",
    "obstacle",
    "point",
    "path",
    "certificate",
    "triangulation",
    "visibility-graph",
];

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
            let p = Point::new(pos[0], pos[1]);
            // Checked here, before any boolean operation sees the
            // coordinate (i_overlay panics on very large ones).
            crate::predicates::validate_point(p).map_err(|e| FormatError::Content {
                place: format!("{place}, vertex {k}"),
                message: format!("({:?}, {:?}): {e}", pos[0], pos[1]),
            })?;
            Ok(p)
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

/// A feature's id: the `id` member, else an `id` property (a string or a
/// number, as written).
fn feature_id(f: &Feature) -> Option<String> {
    use geojson::feature::Id;
    match &f.id {
        Some(Id::String(s)) => Some(s.clone()),
        Some(Id::Number(n)) => Some(n.to_string()),
        None => match f.properties.as_ref().and_then(|p| p.get("id")) {
            Some(serde_json::Value::String(s)) => Some(s.clone()),
            Some(serde_json::Value::Number(n)) => Some(n.to_string()),
            _ => None,
        },
    }
}

/// A feature's role, lower-cased: `Ok(None)` without one, an error for a
/// `role` that is not a string.
fn role(f: &Feature, place: &str) -> Result<Option<String>, FormatError> {
    match f.properties.as_ref().and_then(|p| p.get("role")) {
        None | Some(serde_json::Value::Null) => Ok(None),
        Some(serde_json::Value::String(r)) => Ok(Some(r.to_lowercase())),
        Some(other) => Err(FormatError::Content {
            place: place.into(),
            message: format!(
                "the role must be a string, found {}",
                super::cut(&other.to_string())
            ),
        }),
    }
}

/// Parses a GeoJSON domain.
///
/// ```
/// let text = r#"{"type":"FeatureCollection","features":[
///   {"type":"Feature","properties":{"role":"domain"},"geometry":{"type":"Polygon",
///    "coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
///   {"type":"Feature","properties":{"role":"obstacle"},"geometry":{"type":"Polygon",
///    "coordinates":[[[2,2],[5,2],[5,5],[2,5],[2,2]]]}},
///   {"type":"Feature","properties":{"role":"Obstacle"},"geometry":{"type":"Polygon",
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
    parse_with(text, &ReadLimits::default())
}

/// As [`parse`], within `limits`.
///
/// # Errors
/// As [`parse`], and [`FormatError::TooLarge`] past the vertex cap.
pub fn parse_with(text: &str, limits: &ReadLimits) -> Result<Domain, FormatError> {
    read(text, limits, &GeoJsonOptions::default()).map(|(d, _)| d)
}

/// Reads a GeoJSON domain with options, and what the file held.
///
/// # Errors
/// As [`parse_with`]; with `obstacles_only`, a margin that is not a finite
/// positive number.
pub fn read(
    text: &str,
    limits: &ReadLimits,
    options: &GeoJsonOptions,
) -> Result<(Domain, Summary), FormatError> {
    let text = super::strip_bom(text);
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| FormatError::Syntax {
        line: e.line(),
        message: format!("column {}: malformed JSON: {}", e.column(), json_reason(&e)),
    })?;
    let crs = value.get("crs").cloned();
    let gj = GeoJson::from_json_value(value).map_err(|e| FormatError::Content {
        place: "document".into(),
        message: format!("not GeoJSON: {}", super::cut(&e.to_string())),
    })?;
    let mut summary = Summary {
        crs,
        ..Summary::default()
    };
    let mut domain: Vec<(String, PolygonWithHoles)> = Vec::new();
    let mut obstacles: Vec<(String, PolygonWithHoles)> = Vec::new();
    let mut ids: Vec<(String, String)> = Vec::new();
    let all_obstacles = options.obstacles_only.is_some();
    let mut take = |f: &Feature, place: String| -> Result<(), FormatError> {
        let role = role(f, &place)?;
        if let Some(id) = feature_id(f) {
            ids.push((place.clone(), id));
        }
        let Some(ps) = f
            .geometry
            .as_ref()
            .map(|g| polygons(g, &place))
            .transpose()?
            .flatten()
        else {
            summary.ignored += 1;
            return Ok(());
        };
        let target = match role.as_deref() {
            _ if all_obstacles => &mut obstacles,
            None | Some("domain") => &mut domain,
            Some("obstacle") => &mut obstacles,
            Some("point" | "path" | "certificate" | "triangulation" | "visibility-graph") => {
                summary.ignored += 1;
                return Ok(());
            }
            Some(other) => {
                return Err(FormatError::Content {
                    place,
                    message: format!(
                        "unknown role {:?} on a polygon (expected one of {}, in any case)",
                        super::cut(other),
                        ROLES.join(", ")
                    ),
                })
            }
        };
        target.extend(ps.into_iter().map(|p| (place.clone(), p)));
        Ok(())
    };
    match &gj {
        GeoJson::Geometry(g) => {
            let ps = polygons(g, "geometry")?.ok_or_else(|| FormatError::Content {
                place: "geometry".into(),
                message: "expected a Polygon or MultiPolygon".into(),
            })?;
            let target = if all_obstacles {
                &mut obstacles
            } else {
                &mut domain
            };
            target.extend(ps.into_iter().map(|p| ("geometry".to_string(), p)));
        }
        GeoJson::Feature(f) => take(f, "feature".into())?,
        GeoJson::FeatureCollection(fc) => {
            for (i, f) in fc.features.iter().enumerate() {
                take(f, format!("feature {i}"))?;
            }
        }
    }
    let vertices: usize = domain
        .iter()
        .chain(&obstacles)
        .map(|(_, p)| p.outer.len() + p.holes.iter().map(Vec::len).sum::<usize>())
        .sum();
    limits.check(vertices)?;
    if let Some(margin) = options.obstacles_only {
        if obstacles.is_empty() {
            return Err(FormatError::Content {
                place: "document".into(),
                message: "no polygon to use as an obstacle".into(),
            });
        }
        domain = vec![(
            "the bounding box of the obstacles".into(),
            grown_box(&obstacles, margin)?,
        )];
    }
    summary.domain_polygons = domain.len();
    summary.obstacles = obstacles.len();
    summary.obstacle_sources = obstacles
        .iter()
        .map(|(place, polygon)| super::origins::ObstacleSource {
            place: place.clone(),
            id: ids
                .iter()
                .find(|(p, _)| p == place)
                .map(|(_, id)| id.clone()),
            polygon: polygon.clone(),
        })
        .collect();
    if domain.is_empty() {
        return Err(FormatError::Content {
            place: "document".into(),
            message: "no domain polygon (a Polygon or MultiPolygon, role \"domain\")".into(),
        });
    }
    Ok((build(domain, obstacles)?, summary))
}

/// The reason of a JSON error without serde_json's own "at line L column C"
/// (the message names the line and column once).
fn json_reason(e: &serde_json::Error) -> String {
    let text = e.to_string();
    let reason = text
        .rsplit_once(" at line ")
        .map_or(text.as_str(), |(r, _)| r);
    super::cut(reason)
}

/// The bounding box of the obstacles grown by `margin` (default 1 % of its
/// diagonal) on every side, as a domain polygon.
fn grown_box(
    obstacles: &[(String, PolygonWithHoles)],
    margin: Option<f64>,
) -> Result<PolygonWithHoles, FormatError> {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for q in obstacles.iter().flat_map(|(_, p)| p.outer.iter()) {
        lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
        hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
    }
    let m = margin.unwrap_or(0.01 * (hi - lo).norm());
    if !(m.is_finite() && m > 0.0) {
        return Err(FormatError::Content {
            place: "--margin".into(),
            message: format!("the margin must be a finite positive number, got {m}"),
        });
    }
    let (x0, y0, x1, y1) = (lo.x - m, lo.y - m, hi.x + m, hi.y + m);
    Ok(PolygonWithHoles::new(
        vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ],
        Vec::new(),
    ))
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
        Err(e) if obstacles.is_empty() && domain.len() == 1 => {
            return Err(FormatError::Content {
                place: domain[0].0.clone(),
                message: format!("invalid domain: {e}"),
            });
        }
        _ => {}
    }
    // Overlapping obstacles, or obstacles crossing the boundary: the exact
    // overlay (every vertex it does not cut kept bit for bit).
    let polys =
        |v: &[(String, PolygonWithHoles)]| v.iter().map(|(_, p)| p.clone()).collect::<Vec<_>>();
    crate::overlay::free_space(&polys(&domain), &polys(&obstacles)).map_err(|e| {
        use crate::overlay::OverlayError;
        let name = |v: &[(String, PolygonWithHoles)], i: usize| {
            v.get(i)
                .map_or_else(|| format!("polygon {i}"), |(n, _)| n.clone())
        };
        match e {
            OverlayError::Invalid {
                index,
                obstacle,
                error,
            } => FormatError::Content {
                place: name(if obstacle { &obstacles } else { &domain }, index),
                message: format!("invalid polygon: {error}"),
            },
            OverlayError::DomainsOverlap { a, b, x, y } => FormatError::Content {
                place: format!("{} and {}", name(&domain, a), name(&domain, b)),
                message: format!("domain polygons overlap in area near ({}, {})", x, y),
            },
            OverlayError::Empty => FormatError::Content {
                place: "document".into(),
                message: "the obstacles cover the whole domain".into(),
            },
            OverlayError::Lost { index, x, y } => FormatError::Content {
                place: name(&obstacles, index),
                message: format!("the overlay lost its vertex ({x}, {y}) to free space"),
            },
            other => FormatError::Content {
                place: "domain minus the union of obstacles".into(),
                message: other.to_string(),
            },
        }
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
