//! Well-known text: `POLYGON` or `MULTIPOLYGON`, optionally as EWKT
//! (`SRID=4326;POLYGON ...`), with `Z`, `M` or `ZM` coordinates (the extra
//! ordinates are read and dropped).
//!
//! The reader is strict: anything after the geometry but white space is an
//! error naming its line and column (a second geometry, a stray bracket, a
//! hole after a misplaced closing bracket), and so is a coordinate with the
//! wrong number of ordinates. Numbers are read with Rust's correctly
//! rounded `f64` parser, so a decimal in the file becomes the nearest
//! double, as in the `.poly` reader.

use super::{FormatError, ReadLimits};
use crate::domain::PolygonWithHoles;
use crate::{Domain, Point};

/// A cursor over WKT text that knows its line and column.
struct Cursor<'a> {
    text: &'a str,
    pos: usize,
}

impl<'a> Cursor<'a> {
    fn new(text: &'a str) -> Self {
        Self { text, pos: 0 }
    }

    /// 1-based line and column of byte offset `at`.
    fn place(&self, at: usize) -> (usize, usize) {
        let before = &self.text[..at];
        let line = before.matches('\n').count() + 1;
        let column = before
            .rfind('\n')
            .map_or(before.chars().count(), |i| before[i + 1..].chars().count())
            + 1;
        (line, column)
    }

    fn error(&self, at: usize, message: impl Into<String>) -> FormatError {
        let (line, column) = self.place(at);
        FormatError::Syntax {
            line,
            message: format!("column {column}: {}", message.into()),
        }
    }

    fn skip_space(&mut self) {
        let rest = &self.text[self.pos..];
        self.pos += rest.len() - rest.trim_start().len();
    }

    /// The next token (a word, a number or one punctuation character)
    /// without consuming it, and where it starts.
    fn peek(&mut self) -> (usize, &'a str) {
        self.skip_space();
        let rest = &self.text[self.pos..];
        let len = match rest.chars().next() {
            None => 0,
            Some(c) if "(),;=".contains(c) => 1,
            Some(_) => rest
                .find(|c: char| c.is_whitespace() || "(),;=".contains(c))
                .unwrap_or(rest.len()),
        };
        (self.pos, &rest[..len])
    }

    fn next(&mut self) -> (usize, &'a str) {
        let (at, tok) = self.peek();
        self.pos = at + tok.len();
        (at, tok)
    }

    fn expect(&mut self, what: &str) -> Result<(), FormatError> {
        let (at, tok) = self.next();
        if tok != what {
            return Err(self.error(at, format!("expected {what:?}, found {}", shown(tok))));
        }
        Ok(())
    }

    /// Consumes `what` if it is next.
    fn eat(&mut self, what: &str) -> bool {
        if self.peek().1 == what {
            self.next();
            true
        } else {
            false
        }
    }

    fn number(&mut self) -> Result<f64, FormatError> {
        let (at, tok) = self.next();
        match tok.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.error(
                at,
                format!("expected a finite number, found {}", shown(tok)),
            )),
        }
    }
}

/// A token as shown in a message: quoted, cut to about 40 characters.
fn shown(tok: &str) -> String {
    if tok.is_empty() {
        "the end of the text".into()
    } else {
        format!("{:?}", super::cut(tok))
    }
}

/// Reads `( x y [z [m]], ... )`.
fn ring(
    c: &mut Cursor<'_>,
    dims: usize,
    limits: &ReadLimits,
    count: &mut usize,
) -> Result<Vec<Point>, FormatError> {
    c.expect("(")?;
    let mut pts = Vec::new();
    loop {
        let x = c.number()?;
        let y = c.number()?;
        for _ in 2..dims {
            c.number()?;
        }
        *count += 1;
        limits.check(*count)?;
        pts.push(Point::new(x, y));
        let (at, tok) = c.next();
        match tok {
            "," => continue,
            ")" => break,
            _ => {
                return Err(c.error(
                    at,
                    format!(
                        "expected \",\" or \")\" after a coordinate of {dims} ordinates, found {}",
                        shown(tok)
                    ),
                ))
            }
        }
    }
    Ok(pts)
}

/// Reads `( ring, ring, ... )`.
fn polygon(
    c: &mut Cursor<'_>,
    dims: usize,
    limits: &ReadLimits,
    count: &mut usize,
) -> Result<PolygonWithHoles, FormatError> {
    c.expect("(")?;
    let outer = ring(c, dims, limits, count)?;
    let mut holes = Vec::new();
    while c.eat(",") {
        holes.push(ring(c, dims, limits, count)?);
    }
    c.expect(")")?;
    Ok(PolygonWithHoles::new(outer, holes))
}

/// Reads the optional dimension tag (`Z`, `M`, `ZM`) after the type name
/// and returns the number of ordinates per coordinate.
fn dimensions(c: &mut Cursor<'_>) -> usize {
    match dims_of(&c.peek().1.to_ascii_uppercase()) {
        Some(dims) => {
            c.next();
            dims
        }
        None => 2,
    }
}

/// Reads the polygons of a WKT or EWKT text.
pub(crate) fn read(text: &str, limits: &ReadLimits) -> Result<Vec<PolygonWithHoles>, FormatError> {
    let mut c = Cursor::new(text);
    let (at, word) = c.peek();
    if word.eq_ignore_ascii_case("SRID") {
        c.next();
        c.expect("=")?;
        let (at, srid) = c.next();
        if srid.parse::<i64>().is_err() {
            return Err(c.error(
                at,
                format!("expected an SRID number, found {}", shown(srid)),
            ));
        }
        c.expect(";")?;
    } else if word.is_empty() {
        return Err(c.error(at, "empty text: expected POLYGON or MULTIPOLYGON"));
    }
    let (at, kind) = c.next();
    let kind = kind.to_ascii_uppercase();
    // The type, and a dimension tag glued to it (`POLYGONZ`) if any.
    let typed = kind
        .strip_prefix("MULTIPOLYGON")
        .map(|tag| ("MULTIPOLYGON", tag))
        .or_else(|| kind.strip_prefix("POLYGON").map(|tag| ("POLYGON", tag)));
    let dims = typed.and_then(|(_, tag)| {
        if tag.is_empty() {
            Some(dimensions(&mut c))
        } else {
            dims_of(tag)
        }
    });
    let (Some((name, _)), Some(dims)) = (typed, dims) else {
        return Err(c.error(
            at,
            format!("expected POLYGON or MULTIPOLYGON, found {}", shown(&kind)),
        ));
    };
    let (empty_at, word) = c.peek();
    if word.eq_ignore_ascii_case("EMPTY") {
        return Err(c.error(empty_at, format!("{name} EMPTY has no area")));
    }
    let mut count = 0;
    let polys = if name == "POLYGON" {
        vec![polygon(&mut c, dims, limits, &mut count)?]
    } else {
        c.expect("(")?;
        let mut v = vec![polygon(&mut c, dims, limits, &mut count)?];
        while c.eat(",") {
            v.push(polygon(&mut c, dims, limits, &mut count)?);
        }
        c.expect(")")?;
        v
    };
    let (at, rest) = c.peek();
    if !rest.is_empty() {
        return Err(c.error(
            at,
            format!("unexpected text after the geometry: {}", shown(rest)),
        ));
    }
    Ok(polys)
}

/// The ordinates of a tag glued to the type name (`POLYGONZ`), if any.
fn dims_of(tag: &str) -> Option<usize> {
    match tag {
        "Z" | "M" => Some(3),
        "ZM" => Some(4),
        _ => None,
    }
}

/// Parses a WKT `POLYGON` or `MULTIPOLYGON` (or its EWKT form).
///
/// ```
/// let d = trackability_geometry::io::wkt_format::parse(
///     "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))").unwrap();
/// assert_eq!(d.polygons()[0].holes.len(), 1);
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line and column of malformed text or
/// trailing content, or the ring and vertex of invalid geometry.
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    parse_with(text, &ReadLimits::default())
}

/// As [`parse`], within `limits`.
///
/// # Errors
/// As [`parse`], and [`FormatError::TooLarge`] past the vertex cap.
pub fn parse_with(text: &str, limits: &ReadLimits) -> Result<Domain, FormatError> {
    Ok(Domain::from_polygons(read(text, limits)?)?)
}

/// Writes a domain as WKT (`POLYGON` for one component, else `MULTIPOLYGON`).
pub fn write(domain: &Domain) -> String {
    let ring = |r: &[Point]| {
        let mut v: Vec<String> = r.iter().map(|p| format!("{:?} {:?}", p.x, p.y)).collect();
        if let Some(first) = v.first().cloned() {
            v.push(first);
        }
        format!("({})", v.join(", "))
    };
    let poly = |p: &PolygonWithHoles| {
        let rings: Vec<String> = std::iter::once(&p.outer)
            .chain(&p.holes)
            .map(|r| ring(r))
            .collect();
        format!("({})", rings.join(", "))
    };
    let ps = domain.polygons();
    if ps.len() == 1 {
        format!("POLYGON {}", poly(&ps[0]))
    } else {
        format!(
            "MULTIPOLYGON ({})",
            ps.iter().map(poly).collect::<Vec<_>>().join(", ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    /// Guards the silent drop: `POLYGON((...)) garbage` was accepted, and a
    /// hole after a misplaced closing bracket was dropped without a word.
    #[test]
    fn trailing_text_is_an_error_with_its_position() {
        let e = err("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0)) garbage");
        assert!(
            e.contains("line 1: column 37") && e.contains("\"garbage\""),
            "{e}"
        );
        let e = err("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))), (1 1, 1 2, 2 2, 2 1, 1 1))");
        assert!(e.contains("unexpected text after the geometry"), "{e}");
        let e = err("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))\nPOLYGON ((5 5, 6 5, 6 6, 5 5))");
        assert!(e.contains("line 2: column 1"), "{e}");
    }

    #[test]
    fn ewkt_and_dimension_tags_are_read() {
        let d = parse("SRID=4326;POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))").unwrap();
        assert_eq!(d.num_vertices(), 4);
        let d = parse("polygon z ((0 0 1, 4 0 1, 4 4 1, 0 4 1, 0 0 1))").unwrap();
        assert_eq!(d.num_vertices(), 4);
        let d = parse("MULTIPOLYGON ZM (((0 0 1 2, 4 0 1 2, 4 4 1 2, 0 0 1 2)))").unwrap();
        assert_eq!(d.num_vertices(), 3);
        let e = err("POLYGON ((0 0 1, 4 0, 4 4))");
        assert!(e.contains("column 15") && e.contains("2 ordinates"), "{e}");
        assert!(err("SRID=x;POLYGON ((0 0, 1 0, 0 1))").contains("SRID"));
        assert!(err("POINT (1 2)").contains("expected POLYGON or MULTIPOLYGON"));
        assert!(err("").contains("empty text"));
        assert!(err("POLYGON EMPTY").contains("no area"));
    }

    #[test]
    fn long_tokens_are_cut_in_messages() {
        let long = "x".repeat(100_000);
        let e = err(&format!("POLYGON ((0 0, 4 0, 4 4, 0 0)) {long}"));
        assert!(e.len() < 200, "{} characters", e.len());
    }

    #[test]
    fn numbers_are_correctly_rounded() {
        // 0.1 + 1 ulp, spelled out: the nearest double is the one meant.
        let d = parse("POLYGON ((0 0, 0.10000000000000002 0, 0 1, 0 0))").unwrap();
        let xs: Vec<f64> = d.polygons()[0].outer.iter().map(|p| p.x).collect();
        assert!(xs.contains(&f64::from_bits(0.1f64.to_bits() + 1)));
    }

    #[test]
    fn the_vertex_cap_stops_reading() {
        let limits = ReadLimits { max_vertices: 3 };
        let e = parse_with("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))", &limits).unwrap_err();
        assert!(matches!(e, FormatError::TooLarge { cap: 3, .. }), "{e}");
        assert!(e.to_string().contains("--max-vertices"), "{e}");
    }
}
