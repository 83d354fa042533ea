//! The examples run as their doc comments say, and print what they claim:
//! `geojson_query` writes a GeoJSON document that reads back as a domain
//! with the path in it; `own_tracker` plays its tracker and greedy.

use std::process::Command;

/// Runs `cargo run --example NAME -- ARGS` from the repository's root.
fn example(name: &str, args: &[&str]) -> String {
    let out = Command::new(env!("CARGO"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["run", "--quiet", "--example", name, "--"])
        .args(args)
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

#[test]
fn the_geojson_example_writes_a_document_that_reads_back() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let out = dir.path().join("path.geojson");
    example(
        "geojson_query",
        &[
            "examples/data/buildings.geojson",
            "1,5",
            "13,6",
            out.to_str().expect("UTF-8 path"),
        ],
    );
    let text = std::fs::read_to_string(&out).expect("written");
    let domain = trackability::geometry::io::geojson_format::parse(&text).expect("a domain");
    assert_eq!(domain.polygons()[0].holes.len(), 3);
    let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let path = &v["features"][1];
    assert_eq!(path["geometry"]["type"], "LineString");
    let length = path["properties"]["length"].as_f64().expect("a length");
    // Around the hall and the library: longer than the 12.04 straight line.
    assert!(length > 12.1 && length < 15.0, "{length}");
}

#[test]
fn the_tracker_example_plays_its_tracker_and_greedy() {
    let out = example("own_tracker", &[]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "tracker,rate,steps_checked");
    assert!(lines[1].starts_with("lagging-greedy,"), "{out}");
    assert!(lines[2].starts_with("greedy,"), "{out}");
    for line in &lines[1..3] {
        let rate: f64 = line
            .split(',')
            .nth(1)
            .and_then(|r| r.parse().ok())
            .expect("a rate");
        assert!(rate.is_finite() && rate < 0.134, "{line}");
    }
}
