//! Polyanya navigation meshes (`.mesh`, versions 2 and 3).
//!
//! The domain is the union of the traversable faces: its boundary is every
//! face edge with no traversable neighbour across it. Those edges are
//! chained into loops with free space on their left (faces are
//! counterclockwise), splitting loops at pinch points so that each loop
//! bounds one sector.
//!
//! * Version 2: `mesh 2 V P`, then V vertices `x y n p1..pn` and P polygons
//!   `n v1..vn p1..pn` (0-based; neighbour -1 for none). Every polygon is
//!   traversable.
//! * Version 3: `mesh 3 V F`, then V vertices `x y` and F faces
//!   `trav n v1..vn k1..kn` (1-based; k > 0 a traversable neighbour, k < 0
//!   a non-traversable one, 0 none).

use super::tokens::Tokens;
use super::{FormatError, ReadLimits};
use crate::{Domain, Point};
use std::collections::HashMap;

const MAX_COUNT: usize = 50_000_000;

/// Parses a `.mesh` file (version 2 or 3).
///
/// # Errors
/// A [`FormatError`] naming the line or the face.
pub fn parse(text: &str) -> Result<Domain, FormatError> {
    parse_with(text, &ReadLimits::default())
}

/// As [`parse`], within `limits`.
///
/// # Errors
/// As [`parse`], and [`FormatError::TooLarge`] past the vertex cap.
pub fn parse_with(text: &str, limits: &ReadLimits) -> Result<Domain, FormatError> {
    let mut t = Tokens::new(text);
    t.expect("mesh")?;
    let line = t.peek_line();
    let version = t.integer("the version")?;
    let ((points, faces), base) = match version {
        2 => (parse_v2(&mut t, limits)?, 0),
        3 => (parse_v3(&mut t, limits)?, 1),
        v => {
            return Err(FormatError::Syntax {
                line,
                message: format!("unsupported mesh version {v} (expected 2 or 3)"),
            })
        }
    };
    if !t.is_empty() {
        let line = t.peek_line();
        return Err(FormatError::Syntax {
            line,
            message: "unexpected content after the last face".into(),
        });
    }
    domain_from_faces(&points, &faces, base)
}

/// A traversable face: its number in the file, its vertices
/// (counterclockwise) and, per edge (from vertex i - 1 to vertex i),
/// whether a traversable face lies across.
struct Face {
    id: usize,
    vertices: Vec<usize>,
    open: Vec<bool>,
}

type Faces = (Vec<Point>, Vec<Face>);

fn parse_v2(t: &mut Tokens<'_>, limits: &ReadLimits) -> Result<Faces, FormatError> {
    let nv = t.count("the vertex count", MAX_COUNT)?;
    limits.check(nv)?;
    let np = t.count("the polygon count", MAX_COUNT)?;
    let mut points = Vec::with_capacity(nv);
    for i in 0..nv {
        let x = t.number(format_args!("x of vertex {i}"))?;
        let y = t.number(format_args!("y of vertex {i}"))?;
        let n = t.count(format_args!("the neighbour count of vertex {i}"), MAX_COUNT)?;
        for _ in 0..n {
            t.integer(format_args!("a neighbouring polygon of vertex {i}"))?;
        }
        points.push(Point::new(x, y));
    }
    let mut faces = Vec::with_capacity(np);
    for i in 0..np {
        let line = t.peek_line();
        let n = t.count(format_args!("the vertex count of polygon {i}"), MAX_COUNT)?;
        let mut vertices = Vec::with_capacity(n);
        for _ in 0..n {
            let line = t.peek_line();
            let v = t.integer(format_args!("a vertex of polygon {i}"))?;
            if v < 0 || v as usize >= nv {
                return Err(FormatError::Syntax {
                    line,
                    message: format!("polygon {i}: vertex index {v} out of range"),
                });
            }
            vertices.push(v as usize);
        }
        let mut open = Vec::with_capacity(n);
        for _ in 0..n {
            let line = t.peek_line();
            let p = t.integer(format_args!("a neighbour of polygon {i}"))?;
            if p < -1 || p >= np as i64 {
                return Err(FormatError::Syntax {
                    line,
                    message: format!("polygon {i}: neighbour {p} out of range"),
                });
            }
            open.push(p >= 0);
        }
        if n < 3 {
            return Err(FormatError::Syntax {
                line,
                message: format!("polygon {i} has {n} vertices (needs 3)"),
            });
        }
        faces.push(Face {
            id: i,
            vertices,
            open,
        });
    }
    Ok((points, faces))
}

fn parse_v3(t: &mut Tokens<'_>, limits: &ReadLimits) -> Result<Faces, FormatError> {
    let nv = t.count("the vertex count", MAX_COUNT)?;
    limits.check(nv)?;
    let nf = t.count("the face count", MAX_COUNT)?;
    let mut points = Vec::with_capacity(nv);
    for i in 0..nv {
        let x = t.number(format_args!("x of vertex {}", i + 1))?;
        let y = t.number(format_args!("y of vertex {}", i + 1))?;
        points.push(Point::new(x, y));
    }
    let mut raw = Vec::with_capacity(nf);
    for i in 1..=nf {
        let line = t.peek_line();
        let trav = t.integer(format_args!("the traversable flag of face {i}"))?;
        if trav != 0 && trav != 1 {
            return Err(FormatError::Syntax {
                line,
                message: format!(
                    "face {i}: traversable flag {trav} (expected 0, not traversable, or 1)"
                ),
            });
        }
        let n = t.count(format_args!("the edge count of face {i}"), MAX_COUNT)?;
        let mut vertices = Vec::with_capacity(n);
        for _ in 0..n {
            let line = t.peek_line();
            let v = t.integer(format_args!("a vertex of face {i}"))?;
            if v < 1 || v as usize > nv {
                return Err(FormatError::Syntax {
                    line,
                    message: format!("face {i}: vertex id {v} out of range 1..={nv}"),
                });
            }
            vertices.push(v as usize - 1);
        }
        let mut nbrs = Vec::with_capacity(n);
        for _ in 0..n {
            let line = t.peek_line();
            let k = t.integer(format_args!("a neighbour of face {i}"))?;
            if k.unsigned_abs() as usize > nf {
                return Err(FormatError::Syntax {
                    line,
                    message: format!("face {i}: neighbour {k} out of range"),
                });
            }
            nbrs.push(k);
        }
        if n < 3 {
            return Err(FormatError::Syntax {
                line,
                message: format!("face {i} has {n} vertices (needs 3)"),
            });
        }
        raw.push((trav == 1, vertices, nbrs));
    }
    let trav: Vec<bool> = raw.iter().map(|r| r.0).collect();
    let faces = raw
        .into_iter()
        .enumerate()
        .filter(|(_, r)| r.0)
        .map(|(i, (_, vertices, nbrs))| {
            let open = nbrs
                .iter()
                .map(|&k| k > 0 && trav[k as usize - 1])
                .collect();
            Face {
                id: i + 1,
                vertices,
                open,
            }
        })
        .collect();
    Ok((points, faces))
}

/// Chains the boundary edges of the traversable faces into loops. `base`
/// is the format's first index (0 in version 2, 1 in version 3), so that
/// messages number vertices and faces as the file does.
fn domain_from_faces(points: &[Point], faces: &[Face], base: usize) -> Result<Domain, FormatError> {
    // Directed boundary edges, free space on the left. An edge and its
    // reverse both present is a wall between two traversable faces: a
    // zero-width obstacle that a domain of polygons with holes cannot hold,
    // so it is an error naming the edge (never dropped, which would let
    // paths cross it).
    // Per directed edge: how often it occurs, and the first face it bounds.
    let mut edges: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
    for f in faces {
        let n = f.vertices.len();
        // Faces should be counterclockwise; accept clockwise ones (as in the
        // version 3 format notes' own example) by their exact orientation.
        let ccw = (0..n)
            .map(|k| {
                let [a, b, c] = [k, (k + 1) % n, (k + 2) % n].map(|i| points[f.vertices[i]]);
                crate::predicates::orient(a, b, c)
            })
            .find(|o| *o != crate::predicates::Orientation::Collinear)
            .is_none_or(|o| o == crate::predicates::Orientation::Left);
        for j in 0..n {
            if !f.open[j] {
                let (a, b) = (f.vertices[(j + n - 1) % n], f.vertices[j]);
                let (a, b) = if ccw { (a, b) } else { (b, a) };
                if a == b {
                    continue;
                }
                if let Some(&(_, other)) = edges.get(&(b, a)) {
                    return Err(FormatError::Content {
                        place: format!(
                            "edge from vertex {} to vertex {} (faces {} and {})",
                            a + base,
                            b + base,
                            other,
                            f.id
                        ),
                        message: "a wall between two traversable faces (the edge is marked as not \
                                  crossable on both sides): zero-width walls are not supported"
                            .into(),
                    });
                }
                edges.entry((a, b)).or_insert((0, f.id)).0 += 1;
            }
        }
    }
    if edges.is_empty() {
        return Err(FormatError::Content {
            place: "mesh".into(),
            message: "no traversable face has a boundary".into(),
        });
    }
    let mut out: HashMap<usize, Vec<usize>> = HashMap::new();
    let mut keys: Vec<(usize, usize)> = Vec::new();
    for (&(a, b), &(c, _)) in &edges {
        for _ in 0..c {
            out.entry(a).or_default().push(b);
            keys.push((a, b));
        }
    }
    keys.sort_unstable();
    for v in out.values_mut() {
        v.sort_unstable();
    }
    let mut loops = Vec::new();
    for &(a0, b0) in &keys {
        // Start a loop at an unused edge.
        let Some(list) = out.get_mut(&a0) else {
            continue;
        };
        let Some(pos) = list.iter().position(|&w| w == b0) else {
            continue;
        };
        list.swap_remove(pos);
        let mut ring = vec![a0];
        let (mut prev, mut cur) = (a0, b0);
        while cur != a0 {
            ring.push(cur);
            let list = out.get_mut(&cur).filter(|l| !l.is_empty()).ok_or_else(|| {
                FormatError::Content {
                    place: format!("vertex {}", cur + base),
                    message: "the boundary of the traversable faces does not close here".into(),
                }
            })?;
            // At a pinch point take the out-edge first clockwise from the
            // way back (exactly: no angle is computed).
            let (c, back) = (points[cur], points[prev]);
            let k = (0..list.len())
                .min_by(|&i, &j| {
                    crate::predicates::clockwise_from(c, back, points[list[i]], points[list[j]])
                })
                .unwrap_or(0);
            let next = list.swap_remove(k);
            prev = cur;
            cur = next;
        }
        loops.push(ring.into_iter().map(|v| points[v]).collect::<Vec<_>>());
    }
    Ok(Domain::from_boundary_loops(loops)?)
}
