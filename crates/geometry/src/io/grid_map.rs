//! Moving AI grid maps (`.map`): the grid benchmarks' format.
//!
//! ```text
//! type octile
//! height 3
//! width 4
//! map
//! ....
//! .@@.
//! ....
//! ```
//!
//! `.`, `G` and `S` are free, `@`, `O`, `T` and `W` blocked; cell (col,
//! row), row counted from the first map line, covers [col, col + 1] x [row,
//! row + 1]. Free space is the union of the free cells; blocked cells that
//! touch only at a corner close the pinch point between the two free cells
//! there (as the navigation meshes built from these maps do): paths do not
//! pass through it.
//!
//! The boundary is traced exactly on the integer grid: every side between
//! a free cell and a blocked cell or the map's edge is an edge with free
//! space on its left; at a corner where two free cells meet diagonally the
//! trace turns left, which keeps them apart; straight runs are merged.

use super::{FormatError, ReadLimits};
use crate::{Domain, Point};
use std::collections::HashMap;

/// Whether a map character is a free cell; `None` for a character that is
/// not a cell.
fn free(c: u8) -> Option<bool> {
    match c {
        b'.' | b'G' | b'S' => Some(true),
        b'@' | b'O' | b'T' | b'W' => Some(false),
        _ => None,
    }
}

/// A grid of cells: which are free, row by row (row index = y).
pub(super) struct Grid {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) cells: Vec<bool>,
}

impl Grid {
    fn free(&self, col: i64, row: i64) -> bool {
        col >= 0
            && row >= 0
            && (col as usize) < self.width
            && (row as usize) < self.height
            && self.cells[row as usize * self.width + col as usize]
    }
}

fn header_number(line: usize, text: Option<&str>, key: &str) -> Result<usize, FormatError> {
    let syntax = |message: String| FormatError::Syntax { line, message };
    let text =
        text.ok_or_else(|| syntax(format!("expected `{key} N`, found the end of the file")))?;
    let mut words = text.split_whitespace();
    match (words.next(), words.next(), words.next()) {
        (Some(k), Some(n), None) if k == key => {
            n.parse::<usize>().ok().filter(|&n| n > 0).ok_or_else(|| {
                syntax(format!(
                    "{key}: expected a positive whole number, found {:?}",
                    super::cut(n)
                ))
            })
        }
        _ => Err(syntax(format!(
            "expected `{key} N`, found {:?}",
            super::cut(text)
        ))),
    }
}

fn read_grid(text: &str) -> Result<Grid, FormatError> {
    let mut lines = text.lines().map(|l| l.trim_end_matches('\r')).enumerate();
    let mut next = || lines.next().map(|(i, l)| (i + 1, l));
    let (line, first) = next().unwrap_or((1, ""));
    if !first.trim_start().starts_with("type") {
        return Err(FormatError::Syntax {
            line,
            message: format!("expected `type octile`, found {:?}", super::cut(first)),
        });
    }
    let (mut height, mut width) = (None, None);
    for _ in 0..2 {
        let (line, l) = next().unwrap_or((line + 1, ""));
        if l.trim_start().starts_with("height") {
            height = Some(header_number(line, Some(l), "height")?);
        } else {
            width = Some(header_number(line, Some(l), "width")?);
        }
    }
    let (Some(height), Some(width)) = (height, width) else {
        return Err(FormatError::Syntax {
            line: 3,
            message: "expected one `height N` and one `width N` line".into(),
        });
    };
    let (line, l) = next().unwrap_or((4, ""));
    if l.trim() != "map" {
        return Err(FormatError::Syntax {
            line,
            message: format!("expected `map`, found {:?}", super::cut(l)),
        });
    }
    let mut cells = Vec::with_capacity(width.saturating_mul(height).min(text.len()));
    for row in 0..height {
        let Some((line, l)) = next() else {
            return Err(FormatError::Syntax {
                line: line + row + 1,
                message: format!("expected {height} map lines, found {row}"),
            });
        };
        if l.len() != width {
            return Err(FormatError::Syntax {
                line,
                message: format!("expected {width} cells, found {}", l.len()),
            });
        }
        for (col, c) in l.bytes().enumerate() {
            cells.push(free(c).ok_or_else(|| FormatError::Syntax {
                line,
                message: format!(
                    "column {}: {:?} is not a map cell (free: . G S; blocked: @ O T W)",
                    col + 1,
                    char::from(c)
                ),
            })?);
        }
    }
    if let Some((line, l)) = next().filter(|(_, l)| !l.trim().is_empty()) {
        return Err(FormatError::Syntax {
            line,
            message: format!("text after the {height} map lines: {:?}", super::cut(l)),
        });
    }
    Ok(Grid {
        width,
        height,
        cells,
    })
}

/// The boundary loops of the free cells (free space on their left), each
/// with its straight runs merged.
fn boundary_loops(grid: &Grid) -> Vec<Vec<(i64, i64)>> {
    // Outgoing edges by start vertex: at most two (a diagonal corner).
    let mut out: HashMap<(i64, i64), Vec<(i64, i64)>> = HashMap::new();
    let mut edges = 0usize;
    for row in 0..grid.height as i64 {
        for col in 0..grid.width as i64 {
            if !grid.free(col, row) {
                continue;
            }
            let (x, y) = (col, row);
            let sides = [
                (grid.free(col, row - 1), (x, y), (x + 1, y)),
                (grid.free(col + 1, row), (x + 1, y), (x + 1, y + 1)),
                (grid.free(col, row + 1), (x + 1, y + 1), (x, y + 1)),
                (grid.free(col - 1, row), (x, y + 1), (x, y)),
            ];
            for (neighbour_free, a, b) in sides {
                if !neighbour_free {
                    out.entry(a).or_default().push(b);
                    edges += 1;
                }
            }
        }
    }
    // Walk the edges into loops in a fixed order (the smallest start first),
    // turning left where two edges leave a vertex.
    let mut starts: Vec<(i64, i64)> = out.keys().copied().collect();
    starts.sort_unstable_by_key(|&(x, y)| (y, x));
    let mut loops = Vec::new();
    let mut used = 0usize;
    for start in starts {
        while let Some(first) = out.get_mut(&start).and_then(|v| v.pop()) {
            let mut ring = vec![start];
            let (mut prev, mut at) = (start, first);
            used += 1;
            while at != start || ring.len() == 1 {
                ring.push(at);
                let d = (at.0 - prev.0, at.1 - prev.1);
                let Some(next) = out.get_mut(&at).and_then(|v| {
                    // A left turn of d = (dx, dy) heads (-dy, dx).
                    let k = if v.len() > 1 {
                        v.iter()
                            .position(|&n| (n.0 - at.0, n.1 - at.1) == (-d.1, d.0))
                            .unwrap_or(0)
                    } else {
                        0
                    };
                    (!v.is_empty()).then(|| v.swap_remove(k))
                }) else {
                    break;
                };
                used += 1;
                prev = at;
                at = next;
            }
            loops.push(merge_straight_runs(ring));
        }
    }
    debug_assert_eq!(used, edges);
    loops
}

/// Drops the vertices of a closed loop where it goes straight on.
fn merge_straight_runs(ring: Vec<(i64, i64)>) -> Vec<(i64, i64)> {
    let n = ring.len();
    (0..n)
        .filter(|&i| {
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            (b.0 - a.0, b.1 - a.1) != (c.0 - b.0, c.1 - b.1)
        })
        .map(|i| ring[i])
        .collect()
}

/// Splits a loop that passes a vertex twice (two free cells meeting
/// diagonally, joined elsewhere) into simple loops at that vertex.
fn split_at_repeats(ring: Vec<(i64, i64)>, out: &mut Vec<Vec<(i64, i64)>>) {
    let mut seen: HashMap<(i64, i64), usize> = HashMap::new();
    let mut stack: Vec<(i64, i64)> = Vec::new();
    for v in ring {
        if let Some(&k) = seen.get(&v) {
            let piece: Vec<(i64, i64)> = stack.drain(k..).collect();
            for p in &piece {
                seen.remove(p);
            }
            out.push(piece);
        }
        seen.insert(v, stack.len());
        stack.push(v);
    }
    if stack.len() >= 3 {
        out.push(stack);
    }
}

/// Parses a `.map` file into a domain, within `limits`.
///
/// # Errors
/// A [`FormatError`] naming the line (and column, for a character that is
/// not a cell); [`FormatError::TooLarge`] past the vertex cap; a map
/// without free cells is [`FormatError::Content`].
pub fn parse_with(text: &str, limits: &ReadLimits) -> Result<Domain, FormatError> {
    read(text, limits).map(|(domain, _)| domain)
}

/// As [`parse_with`], with where the obstacles came from: the map's cells,
/// row index = y.
///
/// # Errors
/// As [`parse_with`].
pub fn read(text: &str, limits: &ReadLimits) -> Result<(Domain, super::Origins), FormatError> {
    let grid = read_grid(text)?;
    if !grid.cells.iter().any(|&c| c) {
        return Err(FormatError::Content {
            place: "the map".into(),
            message: "no free cell (free: . G S)".into(),
        });
    }
    let origins = super::Origins::Cells {
        origin: Point::origin(),
        resolution: 1.0,
        rows: grid.height,
        rows_from_top: false,
    };
    let domain = domain_of_cells(&grid, limits, |x, y| Point::new(x as f64, y as f64))?;
    Ok((domain, origins))
}

/// The free space of a grid's free cells, traced exactly on the integer
/// grid (corner contacts closed), each grid point `(x, y)` placed at
/// `place(x, y)` (which must preserve orientation: a translation and a
/// positive scale).
///
/// # Errors
/// [`FormatError::TooLarge`] past the vertex cap; an invalid domain.
pub(super) fn domain_of_cells(
    grid: &Grid,
    limits: &ReadLimits,
    place: impl Fn(i64, i64) -> Point,
) -> Result<Domain, FormatError> {
    let mut loops = Vec::new();
    for ring in boundary_loops(grid) {
        split_at_repeats(ring, &mut loops);
    }
    limits.check(loops.iter().map(Vec::len).sum())?;
    let loops = loops
        .into_iter()
        .map(|r| r.into_iter().map(|(x, y)| place(x, y)).collect())
        .collect();
    Ok(Domain::from_boundary_loops(loops)?)
}

/// Parses a `.map` file into a domain (default caps).
///
/// # Errors
/// As [`parse_with`].
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    parse_with(text, &ReadLimits::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MeshEngine, ShortestPathEngine, VisibilityEngine};

    fn map(rows: &[&str]) -> String {
        format!(
            "type octile\nheight {}\nwidth {}\nmap\n{}\n",
            rows.len(),
            rows[0].len(),
            rows.join("\n")
        )
    }

    #[test]
    fn a_map_is_the_union_of_its_free_cells() {
        let d = parse(&map(&["....", ".@@.", "...."])).unwrap();
        assert_eq!(d.polygons().len(), 1);
        assert_eq!(d.polygons()[0].holes.len(), 1);
        assert!(d.contains(Point::new(0.5, 1.5)));
        assert!(!d.contains(Point::new(1.5, 1.5)));
        // Around the wall: from (0.5, 1.5) to (3.5, 1.5) over a corner.
        let e = MeshEngine::new(std::sync::Arc::new(d));
        let l = e
            .distance(Point::new(0.5, 1.5), Point::new(3.5, 1.5))
            .unwrap()
            .unwrap();
        // Via the corners (1, 1) and (3, 1): 2 sqrt(1/2) + 2.
        assert!((l - (2.0 * 0.5f64.sqrt() + 2.0)).abs() < 1e-12, "{l}");
    }

    /// DESIGN: blocked cells touching only at a corner close the pinch
    /// point; the two free cells there are joined only around.
    #[test]
    fn diagonal_blocked_cells_close_the_pinch_point() {
        let text = map(&["...", ".@.", "..@", "..."]);
        let text2 = map(&[".@", "@."]);
        // Two free cells meeting only at a corner: two components.
        let d = parse(&text2).unwrap();
        assert_eq!(d.polygons().len(), 2);
        let e = VisibilityEngine::new(std::sync::Arc::new(d));
        assert_eq!(
            e.distance(Point::new(0.5, 0.5), Point::new(1.5, 1.5))
                .unwrap(),
            None
        );
        // Opened on request, the corner joins them.
        let open = parse(&text2)
            .unwrap()
            .with_pinch_points(crate::PinchPoints::Passable)
            .unwrap();
        let through = VisibilityEngine::new(std::sync::Arc::new(open))
            .distance(Point::new(0.5, 0.5), Point::new(1.5, 1.5))
            .unwrap();
        assert_eq!(through, Some(2f64.sqrt()));
        // Joined around: the path does not cut the corner at (2, 2).
        let d = std::sync::Arc::new(parse(&text).unwrap());
        let (a, b) = (Point::new(1.5, 2.5), Point::new(2.5, 1.5));
        let mesh = MeshEngine::new(d.clone()).distance(a, b).unwrap().unwrap();
        let vis = VisibilityEngine::new(d).distance(a, b).unwrap().unwrap();
        assert!((mesh - vis).abs() < 1e-9);
        assert!(
            mesh > 2f64.sqrt() + 0.5,
            "{mesh}: through the closed pinch point"
        );
    }

    #[test]
    fn bad_maps_are_errors_naming_the_line() {
        for (text, needle) in [
            ("", "line 1: expected `type octile`"),
            (
                "type octile\nheight 2\nwidth 2\nmap\n..\n",
                "line 6: expected 2 map lines, found 1",
            ),
            (
                "type octile\nheight 1\nwidth 2\nmap\n.x\n",
                "line 5: column 2: 'x' is not a map cell",
            ),
            (
                "type octile\nheight 1\nwidth 3\nmap\n..\n",
                "line 5: expected 3 cells, found 2",
            ),
            (
                "type octile\nheight 0\nwidth 3\nmap\n",
                "line 2: height: expected a positive",
            ),
            (
                "type octile\nheight 1\nwidth 1\nmap\n.\n.\n",
                "line 6: text after",
            ),
            (
                "type octile\nheight 1\nwidth 1\nmap\n@\n",
                "the map: no free cell",
            ),
        ] {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }

    /// 4-connected components of the free cells (diagonal corners closed).
    fn components(rows: &[Vec<bool>]) -> Vec<Vec<usize>> {
        let (h, w) = (rows.len(), rows[0].len());
        let mut label = vec![vec![usize::MAX; w]; h];
        let mut next = 0;
        for r in 0..h {
            for c in 0..w {
                if !rows[r][c] || label[r][c] != usize::MAX {
                    continue;
                }
                let mut stack = vec![(r, c)];
                label[r][c] = next;
                while let Some((r, c)) = stack.pop() {
                    let n = [
                        (r.wrapping_sub(1), c),
                        (r + 1, c),
                        (r, c.wrapping_sub(1)),
                        (r, c + 1),
                    ];
                    for (rr, cc) in n {
                        if rr < h && cc < w && rows[rr][cc] && label[rr][cc] == usize::MAX {
                            label[rr][cc] = next;
                            stack.push((rr, cc));
                        }
                    }
                }
                next += 1;
            }
        }
        label
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

        /// A random grid: free space holds exactly the free cells' centres,
        /// two centres are joined iff their cells are 4-connected (corners
        /// closed), and both engines agree on the length.
        #[test]
        fn a_grid_map_is_its_free_cells_joined_through_their_sides(
            rows in proptest::collection::vec(proptest::collection::vec(proptest::bool::weighted(0.7), 6), 5)
        ) {
            proptest::prop_assume!(rows.iter().flatten().any(|&f| f));
            let text = map(&rows
                .iter()
                .map(|r| r.iter().map(|&f| if f { '.' } else { '@' }).collect::<String>())
                .collect::<Vec<_>>()
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>());
            let d = std::sync::Arc::new(parse(&text).unwrap());
            let centre = |r: usize, c: usize| Point::new(c as f64 + 0.5, r as f64 + 0.5);
            for (r, row) in rows.iter().enumerate() {
                for (c, &f) in row.iter().enumerate() {
                    proptest::prop_assert_eq!(d.contains(centre(r, c)), f);
                }
            }
            let label = components(&rows);
            let (mesh, vis) = (MeshEngine::new(d.clone()), VisibilityEngine::new(d));
            let free: Vec<(usize, usize)> = (0..5)
                .flat_map(|r| (0..6).map(move |c| (r, c)))
                .filter(|&(r, c)| rows[r][c])
                .collect();
            for (i, &(r1, c1)) in free.iter().enumerate().step_by(3) {
                for &(r2, c2) in free.iter().skip(i).step_by(4) {
                    let (a, b) = (centre(r1, c1), centre(r2, c2));
                    let m = mesh.distance(a, b).unwrap();
                    let v = vis.distance(a, b).unwrap();
                    proptest::prop_assert_eq!(m.is_some(), label[r1][c1] == label[r2][c2]);
                    proptest::prop_assert_eq!(m.is_some(), v.is_some());
                    if let (Some(m), Some(v)) = (m, v) {
                        proptest::prop_assert!((m - v).abs() <= 1e-9 * (1.0 + m), "{} vs {}", m, v);
                    }
                }
            }
        }
    }
}
