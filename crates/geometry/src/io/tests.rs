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
    assert!(e.to_string().contains("expected the header sx,sy,tx,ty"));
}
