//! Load GeoJSON, query, write GeoJSON: the shortest path between two points
//! among the buildings of a footprint layer, written as a FeatureCollection
//! (the free space as the `domain` feature, the path as a LineString with
//! its length), which reads back as a domain file.
//!
//! ```text
//! cargo run --example geojson_query -- examples/data/buildings.geojson 1,5 13,6 path.geojson
//! ```
//! (all four arguments optional; without the last the document goes to
//! stdout).

use std::sync::Arc;
use trackability::geometry::io::{self, geojson_format::GeoJsonOptions, ReadOptions};
use trackability::geometry::{MeshEngine, Point, ShortestPathEngine};

fn point(arg: Option<String>, default: Point) -> Result<Point, Box<dyn std::error::Error>> {
    Ok(match arg {
        Some(text) => io::points::parse_point(&text)?,
        None => default,
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let file = args
        .next()
        .unwrap_or_else(|| "examples/data/buildings.geojson".into());
    let from = point(args.next(), Point::new(1.0, 5.0))?;
    let to = point(args.next(), Point::new(13.0, 6.0))?;
    let out = args.next();

    // A layer of building footprints without roles: every polygon is an
    // obstacle inside their bounding box grown by 1.
    let options = ReadOptions {
        geojson: GeoJsonOptions {
            obstacles_only: Some(Some(1.0)),
        },
        ..ReadOptions::default()
    };
    let loaded = io::load_domain_with(&file, &options)?;
    let domain = Arc::new(loaded.domain);
    let engine = MeshEngine::new(domain.clone());
    let path = engine
        .shortest_path(from, to)?
        .ok_or("the two points are not connected")?;
    eprintln!(
        "{file}: length {} over {} waypoints",
        path.length,
        path.points.len()
    );

    // The path as a GeoJSON feature, through geo-types.
    let line = trackability::geometry::geo_types::LineString::from(&path);
    let coordinates: Vec<[f64; 2]> = line.0.iter().map(|c| [c.x, c.y]).collect();
    let feature = serde_json::json!({
        "type": "Feature",
        "properties": {"role": "path", "length": path.length},
        "geometry": {"type": "LineString", "coordinates": coordinates},
    });
    let document = io::geojson_format::write(&domain, vec![feature]);
    match out {
        Some(out) => std::fs::write(&out, document)?,
        None => print!("{document}"),
    }
    Ok(())
}
