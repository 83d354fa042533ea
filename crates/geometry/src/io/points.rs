//! Points as people type them: `X,Y` on the command line, and waypoint
//! scripts (one point of D comma-separated coordinates per line, an
//! optional header line starting with `x`, blank lines skipped).

use super::{cut, FormatError};
use crate::predicates::validate_point;
use crate::Point;

/// Parses `X,Y` (negative numbers and spaces around the numbers allowed),
/// with the coordinate limits of domains.
///
/// ```
/// use trackability_geometry::{io::points::parse_point, Point};
/// assert_eq!(parse_point("-1, 2.5").unwrap(), Point::new(-1.0, 2.5));
/// assert!(parse_point("3,1e308").is_err());
/// ```
///
/// # Errors
/// A [`FormatError::Content`] saying what is wrong (the caller names the
/// option or file it came from).
pub fn parse_point(s: &str) -> Result<Point, FormatError> {
    let bad = |message: String| FormatError::Content {
        place: "point".into(),
        message,
    };
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        return Err(bad(format!("expected X,Y, found {:?}", cut(s))));
    }
    let coord = |t: &str, axis: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| bad(format!("{axis} is not a number in {:?}", cut(s))))
    };
    let p = Point::new(coord(parts[0], "x")?, coord(parts[1], "y")?);
    validate_point(p).map_err(|e| bad(format!("({:?}, {:?}): {e}", p.x, p.y)))?;
    Ok(p)
}

/// Parses a waypoint script of points in R^D.
///
/// ```
/// use trackability_geometry::io::points::parse_waypoints;
/// let w = parse_waypoints::<2>("x,y\n1,2\n\n3,4\n").unwrap();
/// assert_eq!(w, vec![[1.0, 2.0], [3.0, 4.0]]);
/// ```
///
/// # Errors
/// A [`FormatError::Syntax`] naming the line: a wrong number of fields, a
/// field that is not a finite number, or no waypoint at all.
pub fn parse_waypoints<const D: usize>(text: &str) -> Result<Vec<[f64; D]>, FormatError> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || (i == 0 && line.starts_with('x')) {
            continue;
        }
        let syntax = |message: String| FormatError::Syntax {
            line: i + 1,
            message,
        };
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != D {
            return Err(syntax(format!(
                "expected {D} comma-separated coordinates, found {}",
                f.len()
            )));
        }
        let mut v = [0.0; D];
        for (k, s) in f.iter().enumerate() {
            v[k] = s
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| syntax(format!("{:?} is not a finite number", cut(s))))?;
        }
        out.push(v);
    }
    if out.is_empty() {
        return Err(FormatError::Syntax {
            line: text.lines().count().max(1),
            message: "no waypoints".into(),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_parse_with_negatives_and_reject_garbage() {
        assert_eq!(parse_point("-1,2.5").unwrap(), Point::new(-1.0, 2.5));
        assert!(parse_point("1")
            .unwrap_err()
            .to_string()
            .contains("expected X,Y"));
        assert!(parse_point("a,1")
            .unwrap_err()
            .to_string()
            .contains("x is not a number"));
        assert!(parse_point("nan,1").is_err());
        let e = parse_point("3,1e308").unwrap_err().to_string();
        assert!(e.contains("(3.0, 1e308)") && e.contains("2^201"), "{e}");
    }

    #[test]
    fn waypoint_scripts_name_the_line_at_fault() {
        let e = parse_waypoints::<2>("1,2\n3\n").unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("expected 2"), "{e}");
        let e = parse_waypoints::<3>("1,2,inf\n").unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("finite"), "{e}");
        assert!(parse_waypoints::<2>("x,y\n\n")
            .unwrap_err()
            .to_string()
            .contains("no waypoints"));
    }
}
