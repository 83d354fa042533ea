//! GeoJSON output (`--format geojson`): paths as LineString features with
//! their `length`, `status` and the query's `id` in properties, in one
//! FeatureCollection that carries the input's `crs` member through.

use serde_json::{json, Value};
use trackability_game::trajectory::Trajectory;
use trackability_geometry::Point;

/// A FeatureCollection of `features`, with `crs` if the input had one.
pub(crate) fn collection(features: Vec<Value>, crs: Option<&Value>) -> Value {
    let mut doc = json!({"type": "FeatureCollection", "features": features});
    if let Some(crs) = crs {
        doc["crs"] = crs.clone();
    }
    doc
}

/// A path's feature: a LineString through `points` (no geometry when
/// there is no path), `status`, `length` (null unless `ok`) and `id` if
/// the query had one, plus `extra` properties.
pub(crate) fn path_feature(
    points: Option<&[Point]>,
    length: Option<f64>,
    status: &str,
    id: Option<&str>,
    extra: &[(&str, Value)],
) -> Value {
    let geometry = points.map_or(Value::Null, |ps| {
        // A LineString needs two positions: a path from a point to itself
        // repeats it.
        let mut coordinates: Vec<Value> = ps.iter().map(|p| json!([p.x, p.y])).collect();
        if coordinates.len() == 1 {
            coordinates.push(coordinates[0].clone());
        }
        json!({"type": "LineString", "coordinates": coordinates})
    });
    let mut properties = json!({"status": status, "length": length});
    if let Some(id) = id {
        properties["id"] = json!(id);
    }
    for (k, v) in extra {
        properties[*k] = v.clone();
    }
    json!({"type": "Feature", "geometry": geometry, "properties": properties})
}

/// A played game's features: the tracker's and the target's paths as
/// LineStrings (`player` in properties) and the reports as a MultiPoint,
/// with z in three dimensions.
pub(crate) fn game_features(trajectory: &Trajectory) -> Vec<Value> {
    let position = |v: &[f64; 3]| {
        if trajectory.dim == 3 {
            json!([v[0], v[1], v[2]])
        } else {
            json!([v[0], v[1]])
        }
    };
    let line = |pick: fn(&trackability_game::trajectory::Step) -> &[f64; 3]| {
        let mut c: Vec<Value> = trajectory.steps.iter().map(|s| position(pick(s))).collect();
        if c.len() == 1 {
            c.push(c[0].clone());
        }
        json!({"type": "LineString", "coordinates": c})
    };
    let feature = |geometry: Value, player: &str| json!({"type": "Feature", "geometry": geometry, "properties": {"player": player}});
    vec![
        feature(line(|s| &s.p), "tracker"),
        feature(line(|s| &s.q), "target"),
        feature(
            json!({
                "type": "MultiPoint",
                "coordinates": trajectory.steps.iter().map(|s| position(&s.o)).collect::<Vec<_>>(),
            }),
            "reports",
        ),
    ]
}

/// A domain's structures as features: the domain (role `domain`), its
/// free triangles as one MultiPolygon (role `triangulation`, with their
/// count), the visibility graph's edges as one MultiLineString (role
/// `visibility-graph`, with their count), and paths (role `path`, with
/// their length). The domain feature keeps the document a valid domain
/// file.
pub(crate) fn structure_features(
    domain: &trackability_geometry::Domain,
    triangulation: bool,
    graph: Option<&trackability_geometry::VisibilityGraph>,
    paths: &[Vec<Point>],
) -> Vec<Value> {
    use trackability_geometry::FaceClass;
    let xy = |p: Point| json!([p.x, p.y]);
    let mut features = vec![json!({
        "type": "Feature",
        "properties": {"role": "domain"},
        "geometry": trackability_geometry::io::geojson_format::domain_geometry(domain),
    })];
    if triangulation {
        let triangles: Vec<Value> = domain
            .triangulation()
            .triangles()
            .filter(|(_, class)| *class == FaceClass::Free)
            .map(|(t, _)| json!([[xy(t[0]), xy(t[1]), xy(t[2]), xy(t[0])]]))
            .collect();
        features.push(json!({
            "type": "Feature",
            "properties": {"role": "triangulation", "triangles": triangles.len()},
            "geometry": {"type": "MultiPolygon", "coordinates": triangles},
        }));
    }
    if let Some(g) = graph {
        let edges: Vec<Value> = g
            .segments(domain)
            .map(|(a, b)| json!([xy(a), xy(b)]))
            .collect();
        features.push(json!({
            "type": "Feature",
            "properties": {"role": "visibility-graph", "edges": edges.len()},
            "geometry": {"type": "MultiLineString", "coordinates": edges},
        }));
    }
    for p in paths {
        let length = trackability_geometry::polyline_length(p);
        let mut f = path_feature(Some(p), Some(length), "ok", None, &[]);
        f["properties"]["role"] = json!("path");
        features.push(f);
    }
    features
}
