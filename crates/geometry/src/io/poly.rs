//! The `.poly` format (Nav-Mesh-OkNN experiments): the word `poly`, the
//! version `1`, the number of rings R, then R rings, each a vertex count n
//! and n `x y` pairs. Ring 0 is the outer boundary, the others obstacles.
//! Whitespace separated. The file is read with the even-odd rule (a point
//! is free inside an odd number of rings), which is what grid-derived maps
//! such as CatwalkAlley mean by rings nested inside obstacles (islands) or
//! listed outside ring 0; see [`Domain::from_rings_even_odd`].

use super::tokens::Tokens;
use super::{FormatError, ReadLimits};
use crate::{Domain, Point};

/// Most rings or vertices per ring accepted (guards against absurd counts).
const MAX_COUNT: usize = 50_000_000;

/// Parses a `.poly` file.
///
/// ```
/// let d = trackability_geometry::io::poly::parse(
///     "poly 1 2\n4 0 0 10 0 10 10 0 10\n4 2 2 2 4 4 4 4 2\n").unwrap();
/// assert_eq!(d.polygons()[0].holes.len(), 1);
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line, or the ring and vertex for invalid
/// geometry (ring 0 is the exterior ring, ring k is interior ring k - 1).
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    parse_with(text, &ReadLimits::default())
}

/// As [`parse`], within `limits`.
///
/// # Errors
/// As [`parse`], and [`FormatError::TooLarge`] past the vertex cap.
pub fn parse_with(text: &str, limits: &ReadLimits) -> Result<Domain, FormatError> {
    let mut t = Tokens::new(text);
    let mut total = 0usize;
    t.expect("poly")?;
    let line = t.peek_line();
    let version = t.integer("the version")?;
    if version != 1 {
        return Err(FormatError::Syntax {
            line,
            message: format!("unsupported poly version {version} (expected 1)"),
        });
    }
    let r = t.count("the number of rings", MAX_COUNT)?;
    if r == 0 {
        return Err(FormatError::Content {
            place: "header".into(),
            message: "the file has no ring".into(),
        });
    }
    let mut rings = Vec::with_capacity(r);
    for i in 0..r {
        let n = t.count(format_args!("the vertex count of ring {i}"), MAX_COUNT)?;
        total = total.saturating_add(n);
        limits.check(total)?;
        let mut ring = Vec::with_capacity(n);
        for k in 0..n {
            let x = t.number(format_args!("x of vertex {k} of ring {i}"))?;
            let y = t.number(format_args!("y of vertex {k} of ring {i}"))?;
            ring.push(Point::new(x, y));
        }
        rings.push(ring);
    }
    if !t.is_empty() {
        let line = t.peek_line();
        return Err(FormatError::Syntax {
            line,
            message: format!("unexpected content after the {r} rings"),
        });
    }
    // The even-odd rule: ring 0 is usually the boundary and the others
    // obstacles, but grid-derived maps also nest islands inside obstacles
    // and list separate areas outside ring 0.
    Ok(Domain::from_rings_even_odd(rings)?)
}

/// Writes a single-polygon domain as `.poly` text (the first polygon only
/// if there are several: `.poly` has one outer ring).
pub fn write(domain: &Domain) -> String {
    use std::fmt::Write;
    let p = &domain.polygons()[0];
    let mut s = format!("poly\n1\n{}\n", 1 + p.holes.len());
    for ring in std::iter::once(&p.outer).chain(&p.holes) {
        let _ = write!(s, "{}", ring.len());
        for q in ring {
            let _ = write!(s, " {:?} {:?}", q.x, q.y);
        }
        s.push('\n');
    }
    s
}
