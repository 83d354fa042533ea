//! Number and coordinate formatting and parsing shared by the commands.

use anyhow::{Context, Result};
use std::path::Path;
use trackability_game::Vector;
use trackability_geometry::Point;

/// An `f64` in the shortest form that parses back to the same value.
pub(crate) fn num(x: f64) -> String {
    format!("{x:?}")
}

/// Parses `X,Y` for the option `what` (the library's reader, the message
/// prefixed with the option).
pub(crate) fn parse_point(s: &str, what: &str) -> Result<Point> {
    trackability_geometry::io::points::parse_point(s).map_err(|e| match e {
        trackability_geometry::io::FormatError::Content { message, .. } => {
            anyhow::anyhow!("{what}: {message}")
        }
        other => anyhow::anyhow!("{what}: {other}"),
    })
}

/// A waypoint script read by the library's parser
/// (`io::points::parse_waypoints`), as vectors.
pub(crate) fn read_script<const D: usize>(path: &Path) -> Result<Vec<Vector<D>>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let points = trackability_geometry::io::points::parse_waypoints::<D>(&text)
        .with_context(|| format!("{}", path.display()))?;
    Ok(points.into_iter().map(Vector::<D>::from).collect())
}

/// A JSON array `[x, y]`.
pub(crate) fn point_json(p: Point) -> serde_json::Value {
    serde_json::json!([p.x, p.y])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_in_shortest_form() {
        assert_eq!(num(0.1), "0.1");
        assert_eq!(num(1.0), "1.0");
        assert_eq!(num(1e-7), "1e-7");
        let x = 2f64.sqrt();
        assert_eq!(num(x).parse::<f64>().unwrap(), x);
    }

    #[test]
    fn points_parse_with_negatives_and_reject_garbage() {
        assert_eq!(
            parse_point("-1,2.5", "--from").unwrap(),
            Point::new(-1.0, 2.5)
        );
        assert!(parse_point("1", "--from")
            .unwrap_err()
            .to_string()
            .contains("expected X,Y"));
        assert!(parse_point("a,1", "--to")
            .unwrap_err()
            .to_string()
            .contains("--to"));
        assert!(parse_point("nan,1", "--to").is_err());
        // Guards the spade panic near f64::MAX: the domain's coordinate
        // limits apply to points given on the command line too.
        let e = parse_point("3,1e308", "--to").unwrap_err().to_string();
        assert!(e.contains("--to") && e.contains("2^201"), "{e}");
    }
}
