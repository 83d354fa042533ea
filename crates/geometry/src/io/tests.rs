use super::*;
use crate::{MeshEngine, Point, PointLocation, ShortestPathEngine};
use std::sync::Arc;

#[test]
fn geojson_written_reads_back_identically() {
    let d = wkt_format::parse("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))")
        .unwrap();
    let extra = vec![serde_json::json!({
        "type": "Feature", "properties": {"role": "start"},
        "geometry": {"type": "Point", "coordinates": [1.0, 1.0]}})];
    let text = geojson_format::write(&d, extra);
    let back = geojson_format::parse(&text).unwrap();
    assert_eq!(back.polygons(), d.polygons());
    assert_eq!(
        geojson_format::write(&back, vec![]),
        geojson_format::write(&d, vec![])
    );
    // WKT and poly round trips too.
    assert_eq!(
        wkt_format::parse(&wkt_format::write(&d))
            .unwrap()
            .polygons(),
        d.polygons()
    );
    assert_eq!(
        poly::parse(&poly::write(&d)).unwrap().polygons(),
        d.polygons()
    );
}

#[test]
fn geojson_obstacle_crossing_the_boundary_is_subtracted() {
    let text = r#"{"type":"FeatureCollection","features":[
      {"type":"Feature","properties":{"role":"domain"},"geometry":{"type":"Polygon",
       "coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
      {"type":"Feature","properties":{"role":"obstacle"},"geometry":{"type":"Polygon",
       "coordinates":[[[8,2],[12,2],[12,4],[8,4],[8,2]]]}},
      {"type":"Feature","properties":{"role":"path"},"geometry":{"type":"LineString",
       "coordinates":[[1,1],[2,2]]}}]}"#;
    let d = geojson_format::parse(text).unwrap();
    assert_eq!(d.locate(Point::new(9.0, 3.0)), PointLocation::Outside);
    assert_eq!(d.locate(Point::new(9.0, 5.0)), PointLocation::Free);
}

/// The example of Polyanya's version 3 format notes: a square split into
/// four triangles around its centre, one of them not traversable.
#[test]
fn mesh_v3_example_and_v2_example() {
    let v3 = "mesh\n3\n5 4\n0 0\n0 10\n10 10\n10 0\n5 5\n0 3 4 1 5 -4 0 -2\n1 3 1 2 5 -1 0 3\n1 3 2 3 5 2 0 4\n1 3 3 4 5 3 0 -1\n";
    let d = Arc::new(mesh::parse(v3).unwrap());
    // The blocked triangle lies outside the union of traversable faces.
    assert_eq!(d.locate(Point::new(5.0, 1.0)), PointLocation::Outside);
    let e = MeshEngine::new(d.clone());
    let l = e
        .distance(Point::new(1.0, 2.0), Point::new(9.0, 2.0))
        .unwrap()
        .unwrap();
    // Around the centre (5, 5), the apex of the blocked triangle.
    assert!((l - 2.0 * (16.0f64 + 9.0).sqrt()).abs() < 1e-12, "{l}");
    let v2 = "mesh\n2\n4 2\n0.0 0.0 2 0 -1\n1.5 0.0 3 0 1 -1\n1.5 1.5 2 1 -1\n0.0 1.5 3 -1 1 0\n3 0 1 3 -1 -1 1\n3 1 2 3 0 -1 -1\n";
    let d = mesh::parse(v2).unwrap();
    assert_eq!(d.polygons().len(), 1);
    assert_eq!(d.locate(Point::new(0.75, 0.75)), PointLocation::Free);
}

#[test]
fn syntax_errors_name_the_line() {
    let e = poly::parse("poly\n2\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 2: unsupported poly version 2 (expected 1)"
    );
    let e = mesh::parse("mesh\n3\n2 0\n0 0\n").unwrap_err();
    assert!(
        e.to_string()
            .contains("unexpected end of file: expected x of vertex 2"),
        "{e}"
    );
    let e = scenario::parse_queries_csv("a,b\n").unwrap_err();
    assert!(
        e.to_string()
            .contains("line 1: unknown column \"a\" in the header"),
        "{e}"
    );
}

fn collection(features: &[(&str, &str)]) -> String {
    let fs: Vec<String> = features
        .iter()
        .map(|(props, coords)| {
            format!(
                r#"{{"type":"Feature","properties":{props},"geometry":{{"type":"Polygon","coordinates":{coords}}}}}"#
            )
        })
        .collect();
    format!(
        r#"{{"type":"FeatureCollection","features":[{}]}}"#,
        fs.join(",")
    )
}

const ROOM: &str = "[[[0,0],[10,0],[10,10],[0,10],[0,0]]]";
const BLOCK: &str = "[[[4,2],[6,2],[6,8],[4,8],[4,2]]]";

/// Guards the building layer that became free space: `role: "Obstacle"`
/// (capitalised) was ignored and the path ran straight through it.
#[test]
fn geojson_roles_match_without_regard_to_case() {
    for role in ["obstacle", "Obstacle", "OBSTACLE"] {
        let text = collection(&[
            (r#"{"role":"Domain"}"#, ROOM),
            (&format!(r#"{{"role":"{role}"}}"#), BLOCK),
        ]);
        let d = geojson_format::parse(&text).unwrap();
        assert_eq!(
            d.locate(Point::new(5.0, 5.0)),
            PointLocation::Blocked,
            "{role}"
        );
    }
}

/// Guards the silent drop of polygons with a role nobody knows.
#[test]
fn geojson_unknown_role_on_a_polygon_is_an_error_naming_the_feature() {
    let text = collection(&[
        (r#"{"role":"domain"}"#, ROOM),
        (r#"{"role":"building"}"#, BLOCK),
    ]);
    let e = geojson_format::parse(&text).unwrap_err().to_string();
    assert!(e.contains("feature 1") && e.contains("\"building\""), "{e}");
    let text = collection(&[(r#"{"role":"domain"}"#, ROOM), (r#"{"role":7}"#, BLOCK)]);
    let e = geojson_format::parse(&text).unwrap_err().to_string();
    assert!(
        e.contains("feature 1") && e.contains("must be a string"),
        "{e}"
    );
}

#[test]
fn geojson_summary_counts_what_was_read() {
    let mut text = collection(&[
        (r#"{"role":"domain"}"#, ROOM),
        (r#"{"role":"obstacle"}"#, BLOCK),
    ]);
    let end = text.rfind("]}").unwrap();
    text.insert_str(
        end,
        r#",{"type":"Feature","properties":{"role":"point"},"geometry":{"type":"Point","coordinates":[1,1]}}"#,
    );
    let (_, s) = geojson_format::read(&text, &ReadLimits::default(), &Default::default()).unwrap();
    assert_eq!(s.to_string(), "1 domain polygon, 1 obstacle, 1 ignored");
}

/// A footprint layer without roles (as QGIS exports one) read with
/// `--obstacles-only`: every polygon is an obstacle in its grown box.
#[test]
fn geojson_obstacles_only_puts_every_polygon_in_a_grown_box() {
    let text = collection(&[("{}", BLOCK), ("{}", "[[[7,2],[8,2],[8,3],[7,3],[7,2]]]")]);
    let opts = geojson_format::GeoJsonOptions {
        obstacles_only: Some(Some(1.0)),
    };
    let (d, s) = geojson_format::read(&text, &ReadLimits::default(), &opts).unwrap();
    assert_eq!((s.domain_polygons, s.obstacles), (1, 2));
    assert_eq!(
        d.bounding_box(),
        (Point::new(3.0, 1.0), Point::new(9.0, 9.0))
    );
    assert_eq!(d.locate(Point::new(5.0, 5.0)), PointLocation::Blocked);
    assert_eq!(d.locate(Point::new(6.5, 5.0)), PointLocation::Free);
    let opts = geojson_format::GeoJsonOptions {
        obstacles_only: Some(Some(-1.0)),
    };
    assert!(geojson_format::read(&text, &ReadLimits::default(), &opts).is_err());
}

/// Guards the inexact float parser: a vertex 1 ulp off the decimal in the
/// file (serde_json without `float_roundtrip`).
#[test]
fn geojson_numbers_are_correctly_rounded() {
    let x = "0.30000000000000004441";
    let text = collection(&[("{}", &format!("[[[0,0],[{x},0],[0,1],[0,0]]]"))]);
    let d = geojson_format::parse(&text).unwrap();
    let xs: Vec<f64> = d.polygons()[0].outer.iter().map(|p| p.x).collect();
    assert!(xs.contains(&x.parse::<f64>().unwrap()), "{xs:?}");
}

#[test]
fn a_byte_order_mark_is_skipped_in_every_format() {
    let bom = '\u{feff}';
    for (text, format) in [
        (
            format!("{bom}{}", collection(&[("{}", ROOM)])),
            Format::GeoJson,
        ),
        (format!("{bom}POLYGON ((0 0, 1 0, 0 1, 0 0))"), Format::Wkt),
        (format!("{bom}poly 1 1\n3 0 0 1 0 0 1\n"), Format::Poly),
    ] {
        parse_domain(&text, format).unwrap();
    }
}

/// Guards the i_float panic ("CoordinatesOutOfRange"): a coordinate above
/// about 1e200 on the union path; the coordinate-range error comes first.
#[test]
fn geojson_huge_coordinates_are_a_coordinate_error_before_any_union() {
    let text = collection(&[
        ("{}", ROOM),
        (
            r#"{"role":"obstacle"}"#,
            "[[[8,2],[1e250,2],[1e250,4],[8,4],[8,2]]]",
        ),
    ]);
    let e = geojson_format::parse(&text).unwrap_err().to_string();
    assert!(
        e.contains("feature 1, exterior ring, vertex 1") && e.contains("2^201"),
        "{e}"
    );
}

/// Guards the dropped wall: a negative neighbour between two traversable
/// faces ("cannot cross this edge") cancelled out and paths crossed it.
#[test]
fn mesh_walls_between_traversable_faces_are_an_error_naming_the_edge() {
    // Two triangles of a square, both traversable, the diagonal a wall.
    let v3 = "mesh\n3\n4 2\n0 0\n10 0\n10 10\n0 10\n1 3 1 2 3 0 0 -2\n1 3 1 3 4 -1 0 0\n";
    let e = mesh::parse(v3).unwrap_err().to_string();
    assert!(
        e.contains("vertex 3 to vertex 1") || e.contains("vertex 1 to vertex 3"),
        "{e}"
    );
    assert!(e.contains("faces 1 and 2") && e.contains("wall"), "{e}");
    let v2 = "mesh\n2\n4 2\n0 0 0\n10 0 0\n10 10 0\n0 10 0\n3 0 1 2 -1 -1 -1\n3 0 2 3 -1 -1 -1\n";
    let e = mesh::parse(v2).unwrap_err().to_string();
    assert!(e.contains("faces 0 and 1"), "{e}");
}

#[test]
fn mesh_unknown_traversable_flags_are_refused() {
    let v3 = "mesh\n3\n3 1\n0 0\n10 0\n0 10\n2 3 1 2 3 0 0 0\n";
    let e = mesh::parse(v3).unwrap_err().to_string();
    assert!(
        e.contains("line 7") && e.contains("traversable flag 2"),
        "{e}"
    );
}

#[test]
fn readers_stop_at_the_vertex_cap() {
    let limits = ReadLimits { max_vertices: 5 };
    let poly = "poly 1 2\n4 0 0 10 0 10 10 0 10\n4 2 2 2 4 4 4 4 2\n";
    assert!(matches!(
        parse_domain_with(poly, Format::Poly, &limits),
        Err(FormatError::TooLarge { cap: 5, .. })
    ));
    assert!(parse_domain_with(poly, Format::Poly, &ReadLimits { max_vertices: 8 }).is_ok());
    let text = collection(&[("{}", ROOM), (r#"{"role":"obstacle"}"#, BLOCK)]);
    assert!(matches!(
        parse_domain_with(&text, Format::GeoJson, &limits),
        Err(FormatError::TooLarge { .. })
    ));
}

/// Guards the cancelling union: geo's fill rule follows the first ring's
/// winding, so overlapping obstacle squares of opposite orientation became
/// free space, and an annulus-shaped obstacle's hole filled.
#[test]
fn geojson_union_orients_rings_before_boolean_operations() {
    let ccw = "[[[2,2],[6,2],[6,6],[2,6],[2,2]]]";
    let cw = "[[[4,4],[4,8],[8,8],[8,4],[4,4]]]";
    let text = collection(&[
        ("{}", ROOM),
        (r#"{"role":"obstacle"}"#, ccw),
        (r#"{"role":"obstacle"}"#, cw),
    ]);
    let d = geojson_format::parse(&text).unwrap();
    for p in [
        Point::new(3.0, 3.0),
        Point::new(5.0, 5.0),
        Point::new(7.0, 7.0),
    ] {
        assert_eq!(d.locate(p), PointLocation::Blocked, "{p:?}");
    }
    assert_eq!(d.locate(Point::new(3.0, 7.0)), PointLocation::Free);
    // An annulus (clockwise exterior, counterclockwise hole) overlapping a
    // second obstacle: its hole stays free.
    let annulus = "[[[1,1],[1,9],[9,9],[9,1],[1,1]],[[3,3],[7,3],[7,7],[3,7],[3,3]]]";
    let bar = "[[[0.5,4],[2,4],[2,5],[0.5,5],[0.5,4]]]";
    let text = collection(&[
        ("{}", ROOM),
        (r#"{"role":"obstacle"}"#, annulus),
        (r#"{"role":"obstacle"}"#, bar),
    ]);
    let d = geojson_format::parse(&text).unwrap();
    assert_eq!(d.locate(Point::new(5.0, 5.0)), PointLocation::Free);
    assert_eq!(d.locate(Point::new(2.0, 2.0)), PointLocation::Blocked);
    assert_eq!(d.locate(Point::new(0.75, 4.5)), PointLocation::Blocked);
}

/// Guards the erased obstacles: an obstacle vertex far outside the domain
/// made the boolean operations' grid so coarse that two obstacles vanished
/// and the path ran straight through them.
#[test]
fn geojson_far_obstacle_vertices_keep_every_obstacle() {
    let text = collection(&[
        ("{}", "[[[0,0],[100,0],[100,100],[0,100],[0,0]]]"),
        (
            r#"{"role":"obstacle"}"#,
            "[[[30,40],[1e50,40],[1e50,60],[30,60],[30,40]]]",
        ),
        (
            r#"{"role":"obstacle"}"#,
            "[[[20,20],[40,20],[40,45],[20,45],[20,20]]]",
        ),
    ]);
    let d = geojson_format::parse(&text).unwrap();
    for q in [
        Point::new(90.0, 50.0),
        Point::new(25.0, 30.0),
        Point::new(35.0, 42.0),
    ] {
        assert!(!d.contains(q), "{q:?}");
    }
    let mesh = crate::MeshEngine::new(std::sync::Arc::new(d));
    use crate::ShortestPathEngine;
    let path = mesh
        .shortest_path(Point::new(10.0, 30.0), Point::new(90.0, 70.0))
        .unwrap()
        .unwrap();
    // Around the block's top-left corner and the wall's end (30, 60).
    let expected = (10f64.hypot(15.0)) + (10f64.hypot(15.0)) + 60f64.hypot(10.0);
    assert!(
        (path.length - expected).abs() < 1e-9,
        "{} vs {expected}",
        path.length
    );
}

/// Guards the snapped grid: the union moved every vertex onto a grid of
/// 2^-31 of the box, so a 1e-12 gap between two rectangles closed; the
/// overlay keeps the vertices it does not cut bit for bit.
#[test]
fn geojson_union_keeps_a_narrow_gap_and_every_vertex() {
    let text = collection(&[
        ("{}", ROOM),
        (
            r#"{"role":"obstacle"}"#,
            "[[[2,2],[5,2],[5,8],[2,8],[2,2]]]",
        ),
        (
            r#"{"role":"obstacle"}"#,
            "[[[5.000000000001,2],[8,2],[8,8],[5.000000000001,8],[5.000000000001,2]]]",
        ),
        (
            r#"{"role":"obstacle"}"#,
            "[[[-1,-1],[1,-1],[1,1],[-1,1],[-1,-1]]]",
        ),
    ]);
    let d = geojson_format::parse(&text).unwrap();
    let holes = &d.polygons()[0].holes;
    assert_eq!(holes.len(), 2);
    assert!(holes
        .iter()
        .flatten()
        .any(|q| q.x == 5.000000000001 && q.y == 8.0));
    assert_eq!(
        d.locate(Point::new(5.0000000000005, 5.0)),
        PointLocation::Free
    );
}

/// Two overlapping `role: domain` polygons are an error naming both, with
/// or without obstacles.
#[test]
fn geojson_overlapping_domain_polygons_are_an_error() {
    let other = "[[[5,5],[15,5],[15,15],[5,15],[5,5]]]";
    for extra in [None, Some(BLOCK)] {
        let mut features = vec![("{}", ROOM), ("{}", other)];
        if let Some(b) = extra {
            features.push((r#"{"role":"obstacle"}"#, b));
        }
        let e = geojson_format::parse(&collection(&features))
            .unwrap_err()
            .to_string();
        assert!(e.contains("overlap"), "{e}");
        assert!(e.contains("feature 0") && e.contains("feature 1"), "{e}");
    }
}
