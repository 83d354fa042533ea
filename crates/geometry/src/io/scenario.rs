//! Scenario files: Moving AI `.scen` (a `version 1` header, then lines
//! `bucket map width height sx sy tx ty optimal`) as used by Polyanya's
//! mesh benchmarks, and query CSV files with the header `sx,sy,tx,ty`.

use super::FormatError;
use crate::Point;

/// One query of a scenario.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// Start point.
    pub from: Point,
    /// Goal point.
    pub to: Point,
    /// The length the scenario gives as optimal, if any.
    pub expected: Option<f64>,
}

fn num(s: &str, line: usize, what: &str) -> Result<f64, FormatError> {
    let v: f64 = s.trim().parse().map_err(|_| FormatError::Syntax {
        line,
        message: format!("{what}: expected a number, found {:?}", super::cut(s)),
    })?;
    if !v.is_finite() {
        return Err(FormatError::Syntax {
            line,
            message: format!("{what}: {:?} is not finite", super::cut(s)),
        });
    }
    Ok(v)
}

/// Parses a Moving AI / Polyanya `.scen` file. Fields are separated by
/// tabs (a map name may hold spaces); a line has 8 fields, or 9 with the
/// optimal length, and no more.
///
/// ```
/// let q = trackability_geometry::io::scenario::parse_scen(
///     "version 1\n0\tm.mesh\t1\t1\t0.5\t0.5\t2.5\t0.5\t2\n").unwrap();
/// assert_eq!(q[0].expected, Some(2.0));
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line.
pub fn parse_scen(text: &str) -> Result<Vec<Query>, FormatError> {
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let line = i + 1;
        let l = l.trim_end_matches(['\r', '\n']);
        if l.trim().is_empty() || (line == 1 && l.trim_start().starts_with("version")) {
            continue;
        }
        let f: Vec<&str> = l.split('\t').collect();
        if f.len() != 8 && f.len() != 9 {
            return Err(FormatError::Syntax {
                line,
                message: format!(
                    "expected 8 or 9 tab-separated fields (bucket, map, width, height, sx, sy, tx, ty[, optimal]), found {}",
                    f.len()
                ),
            });
        }
        let from = Point::new(num(f[4], line, "sx")?, num(f[5], line, "sy")?);
        let to = Point::new(num(f[6], line, "tx")?, num(f[7], line, "ty")?);
        let expected = f
            .get(8)
            .map(|s| num(s, line, "optimal length"))
            .transpose()?;
        out.push(Query { from, to, expected });
    }
    Ok(out)
}

/// Parses a query CSV file with the header `sx,sy,tx,ty`.
///
/// # Errors
/// A [`FormatError`] naming the line and column.
pub fn parse_queries_csv(text: &str) -> Result<Vec<Query>, FormatError> {
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, h)| h.trim().replace(' ', ""));
    if header.as_deref() != Some("sx,sy,tx,ty") {
        return Err(FormatError::Syntax {
            line: 1,
            message: "expected the header sx,sy,tx,ty".into(),
        });
    }
    let mut out = Vec::new();
    for (i, l) in lines {
        let line = i + 1;
        if l.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = l.split(',').collect();
        if f.len() != 4 {
            return Err(FormatError::Syntax {
                line,
                message: format!("expected 4 comma-separated fields, found {}", f.len()),
            });
        }
        let from = Point::new(num(f[0], line, "sx")?, num(f[1], line, "sy")?);
        let to = Point::new(num(f[2], line, "tx")?, num(f[3], line, "ty")?);
        out.push(Query {
            from,
            to,
            expected: None,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Guards the column shift: fields were split on any white space, so a
    /// map name with a space moved every column and (3,3)->(20,20) was read
    /// as (50,3)->(3,20), reported `outside` with exit 0.
    #[test]
    fn scen_fields_are_split_on_tabs_only() {
        let q = parse_scen("version 1\n0\tmy map.mesh\t50\t50\t3\t3\t20\t20\t24.04\n").unwrap();
        assert_eq!(q[0].from, Point::new(3.0, 3.0));
        assert_eq!(q[0].to, Point::new(20.0, 20.0));
        assert_eq!(q[0].expected, Some(24.04));
        let e = parse_scen("version 1\n0 m 50 50 3 3 20 20 1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("found 1"), "{e}");
        let e = parse_scen("0\tm\t5\t5\t1\t1\t2\t2\t1\textra\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("found 10"), "{e}");
        assert!(parse_scen("0\tm\t5\t5\t1\t1\t2\t2\n").is_ok());
    }
}
