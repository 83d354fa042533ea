//! Number and coordinate formatting and parsing shared by the commands.

use anyhow::{bail, Context, Result};
use trackability_geometry::io::cut;
use trackability_geometry::Point;

/// An `f64` in the shortest form that parses back to the same value.
pub(crate) fn num(x: f64) -> String {
    format!("{x:?}")
}

/// Parses `X,Y` (negative numbers allowed) for the option `what`.
pub(crate) fn parse_point(s: &str, what: &str) -> Result<Point> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        bail!("{what}: expected X,Y, found {:?}", cut(s));
    }
    let x: f64 = parts[0]
        .trim()
        .parse()
        .with_context(|| format!("{what}: x is not a number in {:?}", cut(s)))?;
    let y: f64 = parts[1]
        .trim()
        .parse()
        .with_context(|| format!("{what}: y is not a number in {:?}", cut(s)))?;
    let p = Point::new(x, y);
    if let Err(e) = trackability_geometry::predicates::validate_point(p) {
        bail!("{what}: ({}, {}): {e}", num(x), num(y));
    }
    Ok(p)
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
