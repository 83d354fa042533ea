//! Scenario files: Moving AI `.scen` (a `version 1` header, then lines
//! `bucket map width height sx sy tx ty optimal`) as used by Polyanya's
//! mesh benchmarks, and query CSV files with the columns `sx,sy,tx,ty` and
//! an optional `id`.

use super::FormatError;
use crate::Point;

/// One query of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// Start point.
    pub from: Point,
    /// Goal point.
    pub to: Point,
    /// The length the scenario gives as optimal, if any.
    pub expected: Option<f64>,
    /// The query CSV's `id` field, if it has an `id` column (kept in every
    /// output).
    pub id: Option<String>,
}

/// The columns of a query CSV.
const QUERY_COLUMNS: [&str; 5] = ["sx", "sy", "tx", "ty", "id"];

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
        out.push(Query {
            from,
            to,
            expected,
            id: None,
        });
    }
    Ok(out)
}

/// Parses a query CSV file: a header naming the columns `sx`, `sy`, `tx`,
/// `ty` and optionally `id`, in any order, each once; then one query per
/// line, fields split on commas (no quoting: an id may not hold a comma).
///
/// ```
/// let q = trackability_geometry::io::scenario::parse_queries_csv(
///     "id,sx,sy,tx,ty\nA7,0,0,1,1\n").unwrap();
/// assert_eq!(q[0].id.as_deref(), Some("A7"));
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line and column.
pub fn parse_queries_csv(text: &str) -> Result<Vec<Query>, FormatError> {
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, h)| h.trim().replace(' ', ""));
    let header = header.unwrap_or_default();
    let missing = || FormatError::Syntax {
        line: 1,
        message: "expected a header with the columns sx,sy,tx,ty (and optionally id)".into(),
    };
    if header.is_empty() {
        return Err(missing());
    }
    // Where each of QUERY_COLUMNS sits in a line.
    let mut at: [Option<usize>; 5] = [None; 5];
    let names: Vec<&str> = header.split(',').collect();
    for (k, name) in names.iter().enumerate() {
        let Some(c) = QUERY_COLUMNS.iter().position(|c| c == name) else {
            return Err(FormatError::Syntax {
                line: 1,
                message: format!(
                    "unknown column {:?} in the header (expected sx, sy, tx, ty and optionally id)",
                    super::cut(name)
                ),
            });
        };
        if at[c].replace(k).is_some() {
            return Err(FormatError::Syntax {
                line: 1,
                message: format!("the header names column {name} twice"),
            });
        }
    }
    let [Some(sx), Some(sy), Some(tx), Some(ty), id] = at else {
        return Err(missing());
    };
    let mut out = Vec::new();
    for (i, l) in lines {
        let line = i + 1;
        if l.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = l.split(',').collect();
        if f.len() != names.len() {
            return Err(FormatError::Syntax {
                line,
                message: format!(
                    "expected {} comma-separated fields, found {}",
                    names.len(),
                    f.len()
                ),
            });
        }
        let from = Point::new(num(f[sx], line, "sx")?, num(f[sy], line, "sy")?);
        let to = Point::new(num(f[tx], line, "tx")?, num(f[ty], line, "ty")?);
        out.push(Query {
            from,
            to,
            expected: None,
            id: id.map(|k| f[k].trim().to_string()),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Guards DESIGN's optional `id` column, which was refused: it is read
    /// in any position and kept; unknown and repeated columns are errors.
    #[test]
    fn a_query_csv_may_carry_an_id_column_anywhere() {
        let q = parse_queries_csv("sx,sy,id,tx,ty\n1,2,first,3,4\n5,6,,7,8\n").unwrap();
        assert_eq!(q[0].id.as_deref(), Some("first"));
        assert_eq!(q[0].from, Point::new(1.0, 2.0));
        assert_eq!(q[0].to, Point::new(3.0, 4.0));
        assert_eq!(q[1].id.as_deref(), Some(""));
        assert_eq!(
            parse_queries_csv("sx,sy,tx,ty\n1,2,3,4\n").unwrap()[0].id,
            None
        );
        for (text, needle) in [
            ("sx,sy,tx,ty,name\n", "unknown column \"name\""),
            ("sx,sy,tx,ty,sx\n", "column sx twice"),
            ("sx,sy,tx\n", "columns sx,sy,tx,ty"),
            ("", "columns sx,sy,tx,ty"),
            ("id,sx,sy,tx,ty\n1,2,3,4\n", "line 2"),
        ] {
            let e = parse_queries_csv(text).unwrap_err().to_string();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }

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
