//! Exact overlay of polygons: the union of overlapping pieces, and the free
//! space of domain polygons minus obstacles that overlap each other or
//! cross the boundary.
//!
//! The rings are noded with the exact predicates (every crossing, touching
//! and collinear overlap found by an x-sweep), the pieces are inserted into
//! one constrained triangulation, and each triangle's coverage comes from
//! winding numbers flooded from the outer face. No vertex moves onto a grid:
//! every input vertex is kept bit for bit, and the only new vertices are the
//! crossing points of two edges. A crossing point is rounded to f64; when
//! the rounded point does not lie in closed free space it is moved, by at
//! most [`CROSSING_ROUNDING_ULPS`] units in the last place of its larger
//! coordinate,
//! to one that does, so that every point of a true obstacle stays blocked.
//!
//! Obstacles reaching far outside the domain (up to the coordinate limit)
//! are clipped first to the domain's bounding box grown by its diagonal,
//! with the clip points rounded outward (the obstacle grows): a crossing
//! point computed on an edge 1e50 long would otherwise carry an error of
//! 1e34.

use crate::domain::{point_in_ring, polygons_from_loops, PolygonWithHoles};
use crate::predicates::{
    collinear_between, crossing_point, orient_sign, segment_intersection, SegmentIntersection,
};
use crate::rings::DomainError;
use crate::triangulation::{key, sp, walk_constraint, Cdt};
use crate::{Domain, Point};
use box_grid::BoxGrid;
use spade::Triangulation as _;
use std::collections::HashMap;

/// How far a crossing vertex may move to lie in closed free space, in
/// units in the last place of its larger coordinate (per axis): 2^16, a
/// move of at most 1.5e-11 of that coordinate. The crossing is computed to
/// about one unit; the free corner at a crossing is a wedge, which at
/// distance r from its apex is r times its angle wide, so a point is found
/// for every crossing at an angle above about 2^-15 radians (0.002
/// degrees); a shallower crossing is an [`OverlayError::Rounding`].
pub const CROSSING_ROUNDING_ULPS: u32 = 1 << 16;

/// Why an overlay failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OverlayError {
    /// A polygon given is not valid on its own.
    #[error("polygon {index}: {error}")]
    Invalid {
        /// Index of the polygon among those of its kind (domain polygons,
        /// obstacles or pieces), in input order.
        index: usize,
        /// Whether it is an obstacle.
        obstacle: bool,
        /// What is wrong with it.
        error: DomainError,
    },
    /// Two domain polygons overlap in area (only pieces of a union may).
    #[error("domain polygons {a} and {b} overlap in area near ({x:?}, {y:?})")]
    DomainsOverlap {
        /// The first domain polygon.
        a: usize,
        /// The second.
        b: usize,
        /// A point of the overlap (approximate).
        x: f64,
        /// A point of the overlap (approximate).
        y: f64,
    },
    /// Nothing is left.
    #[error("the obstacles cover the whole domain")]
    Empty,
    /// A crossing point that no f64 point near it can stand for.
    #[error(
        "the crossing of two edges near ({x:?}, {y:?}) is too shallow to round into free space \
         within {CROSSING_ROUNDING_ULPS} ulps"
    )]
    Rounding {
        /// The rounded crossing point.
        x: f64,
        /// The rounded crossing point.
        y: f64,
    },
    /// The rounded crossing points make edges cross again, or the result is
    /// not a valid domain.
    #[error("the overlay is not a valid domain: {0}")]
    Result(DomainError),
    /// A vertex of an obstacle came out in free space (a check that guards
    /// the overlay itself).
    #[error("obstacle {index} lost its vertex ({x:?}, {y:?}) to free space")]
    Lost {
        /// The obstacle.
        index: usize,
        /// The vertex.
        x: f64,
        /// The vertex.
        y: f64,
    },
}

/// The union of pieces that may overlap, as one domain (components that
/// touch at a point stay separate polygons).
///
/// # Errors
/// An [`OverlayError`]: an invalid piece, a crossing too shallow to round,
/// or a result that is not a valid domain.
pub fn union(pieces: &[PolygonWithHoles]) -> Result<Domain, OverlayError> {
    overlay(pieces, &[], true)
}

/// Domain polygons (which must not overlap each other) minus obstacles
/// (which may overlap each other and cross the boundary).
///
/// # Errors
/// An [`OverlayError`]: an invalid polygon, overlapping domain polygons, no
/// free space left, a crossing too shallow to round, or a result that is
/// not a valid domain.
pub fn free_space(
    domain: &[PolygonWithHoles],
    obstacles: &[PolygonWithHoles],
) -> Result<Domain, OverlayError> {
    overlay(domain, obstacles, false)
}

/// A polygon of the overlay, its rings oriented with its interior on the
/// left.
struct Region {
    rings: Vec<Vec<Point>>,
    add: bool,
    lo: Point,
    hi: Point,
}

impl Region {
    fn new(p: &PolygonWithHoles, index: usize, add: bool) -> Result<Self, OverlayError> {
        let d = Domain::new(p.outer.clone(), p.holes.clone()).map_err(|error| {
            OverlayError::Invalid {
                index,
                obstacle: !add,
                error,
            }
        })?;
        let q = &d.polygons()[0];
        let rings: Vec<Vec<Point>> = std::iter::once(q.outer.clone())
            .chain(q.holes.iter().cloned())
            .collect();
        let (lo, hi) = bounds(&rings[0]);
        Ok(Self { rings, add, lo, hi })
    }

    /// Whether `p` is in the region's interior (`Some(true)`), outside its
    /// closure (`Some(false)`) or on its boundary (`None`).
    fn locate(&self, p: Point) -> Option<bool> {
        if p.x < self.lo.x || p.x > self.hi.x || p.y < self.lo.y || p.y > self.hi.y {
            return Some(false);
        }
        match point_in_ring(&self.rings[0], p) {
            Some(true) => {}
            other => return other,
        }
        for hole in &self.rings[1..] {
            match point_in_ring(hole, p) {
                Some(false) => {}
                None => return None,
                Some(true) => return Some(false),
            }
        }
        Some(true)
    }
}

fn bounds(ring: &[Point]) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for q in ring {
        lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
        hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
    }
    (lo, hi)
}

/// Whether `p` lies in closed free space: in the closure of an added
/// region and in the interior of no subtracted one.
fn in_closed_free(regions: &[Region], grid: &BoxGrid, p: Point) -> bool {
    let mut covered = false;
    for r in grid.near(p).map(|i| &regions[i]) {
        match (r.add, r.locate(p)) {
            (true, Some(false)) | (false, Some(false)) | (false, None) => {}
            (true, _) => covered = true,
            (false, Some(true)) => return false,
        }
    }
    covered
}

fn overlay(
    adds: &[PolygonWithHoles],
    subtracts: &[PolygonWithHoles],
    adds_may_overlap: bool,
) -> Result<Domain, OverlayError> {
    let mut regions = Vec::with_capacity(adds.len() + subtracts.len());
    for (i, p) in adds.iter().enumerate() {
        regions.push(Region::new(p, i, true)?);
    }
    let (lo, hi) = regions
        .iter()
        .fold((regions[0].lo, regions[0].hi), |(lo, hi), r| {
            (
                Point::new(lo.x.min(r.lo.x), lo.y.min(r.lo.y)),
                Point::new(hi.x.max(r.hi.x), hi.y.max(r.hi.y)),
            )
        });
    let grow = (hi - lo).norm();
    let clip_box = (
        Point::new(lo.x - grow, lo.y - grow),
        Point::new(hi.x + grow, hi.y + grow),
    );
    for (i, p) in subtracts.iter().enumerate() {
        let mut r = Region::new(p, i, false)?;
        if r.lo.x < clip_box.0.x
            || r.lo.y < clip_box.0.y
            || r.hi.x > clip_box.1.x
            || r.hi.y > clip_box.1.y
        {
            if r.hi.x < lo.x || r.hi.y < lo.y || r.lo.x > hi.x || r.lo.y > hi.y {
                continue; // entirely beside the domain
            }
            r.rings = r
                .rings
                .iter()
                .map(|ring| clip_outward(ring, clip_box))
                .filter(|ring| ring.len() >= 3)
                .collect();
            if r.rings.is_empty() {
                continue;
            }
            (r.lo, r.hi) = bounds(&r.rings[0]);
        }
        regions.push(r);
    }
    let noded = node(&regions);
    let grid = BoxGrid::new(regions.iter().map(|r| (r.lo, r.hi)).collect());
    let loops = free_loops(&noded, adds_may_overlap, &regions, &grid, adds)?;
    if loops.is_empty() {
        return Err(OverlayError::Empty);
    }
    let polygons = polygons_from_loops(loops).map_err(OverlayError::Result)?;
    let domain = Domain::from_polygons(polygons).map_err(OverlayError::Result)?;
    // Every obstacle vertex stays out of the interior of free space.
    for (index, p) in subtracts.iter().enumerate() {
        for &q in p.outer.iter() {
            if domain.locate(q) == crate::PointLocation::Free {
                return Err(OverlayError::Lost {
                    index,
                    x: q.x,
                    y: q.y,
                });
            }
        }
    }
    Ok(domain)
}

/// Clips a ring (interior on its left) to an axis-aligned box, rounding
/// every new point so that it lies on or right of the edge it cuts: the
/// clipped region contains the true region's part in the box.
fn clip_outward(ring: &[Point], (lo, hi): (Point, Point)) -> Vec<Point> {
    // Each side: inside test, and the cut of edge (u, v) with the side's line.
    type Side = (
        fn(Point, (Point, Point)) -> bool,
        bool,
        fn((Point, Point)) -> f64,
    );
    let sides: [Side; 4] = [
        (|p, b| p.x >= b.0.x, true, |b| b.0.x),
        (|p, b| p.x <= b.1.x, true, |b| b.1.x),
        (|p, b| p.y >= b.0.y, false, |b| b.0.y),
        (|p, b| p.y <= b.1.y, false, |b| b.1.y),
    ];
    let mut pts = ring.to_vec();
    for (inside, vertical, line) in sides {
        let c = line((lo, hi));
        let n = pts.len();
        let mut out = Vec::with_capacity(n + 4);
        for i in 0..n {
            let (u, v) = (pts[i], pts[(i + 1) % n]);
            let (iu, iv) = (inside(u, (lo, hi)), inside(v, (lo, hi)));
            if iu {
                out.push(u);
            }
            if iu != iv {
                out.push(cut_outward(u, v, c, vertical));
            }
        }
        out.dedup();
        while out.len() > 1 && out.first() == out.last() {
            out.pop();
        }
        pts = out;
        if pts.len() < 3 {
            return pts;
        }
    }
    pts
}

/// The point of edge (u, v) on the line x = c (`vertical`) or y = c,
/// rounded to lie on or right of the directed edge.
fn cut_outward(u: Point, v: Point, c: f64, vertical: bool) -> Point {
    let at = |w: f64| {
        if vertical {
            Point::new(c, w)
        } else {
            Point::new(w, c)
        }
    };
    let (du, dv, eu, ev) = if vertical {
        (u.x, v.x, u.y, v.y)
    } else {
        (u.y, v.y, u.x, v.x)
    };
    let w = (eu + (c - du) * (ev - eu) / (dv - du)).clamp(eu.min(ev), eu.max(ev));
    // Moving the free coordinate up turns orient(u, v, p) by the sign of
    // (v.x - u.x) for a vertical line and of -(v.y - u.y) for a horizontal.
    let up_raises = if vertical { v.x > u.x } else { v.y < u.y };
    let mut w = w;
    for _ in 0..64 {
        if orient_sign(u, v, at(w)) <= 0 {
            break;
        }
        w = if up_raises {
            ulp_step(w, -1)
        } else {
            ulp_step(w, 1)
        };
    }
    at(w)
}

/// `x` moved by `k` units in the last place (towards +inf for k > 0),
/// through the bits (finite `x`; -0.0 comes back as 0.0).
fn ulp_step(x: f64, k: i32) -> f64 {
    let mut y = x;
    for _ in 0..k.unsigned_abs() {
        let up = k > 0;
        y = if y == 0.0 {
            if up {
                f64::from_bits(1)
            } else {
                -f64::from_bits(1)
            }
        } else if (y > 0.0) == up {
            f64::from_bits(y.to_bits() + 1)
        } else {
            f64::from_bits(y.to_bits() - 1)
        };
    }
    y + 0.0
}

/// The rings cut at every crossing, touching and overlap: vertices (input
/// vertices first, bit for bit) and directed pieces with the kind of region
/// on their left.
struct Noded {
    points: Vec<Point>,
    inputs: usize,
    pieces: Vec<(u32, u32, bool)>,
}

fn node(regions: &[Region]) -> Noded {
    struct Seg {
        a: Point,
        b: Point,
        add: bool,
        cuts: Vec<Point>,
    }
    let mut segs: Vec<Seg> = Vec::new();
    let mut ids: HashMap<(u64, u64), u32> = HashMap::new();
    let mut points: Vec<Point> = Vec::new();
    let mut id = |p: Point, points: &mut Vec<Point>| {
        *ids.entry(key(p)).or_insert_with(|| {
            points.push(p);
            (points.len() - 1) as u32
        })
    };
    for r in regions {
        for ring in &r.rings {
            let n = ring.len();
            for k in 0..n {
                let (a, b) = (ring[k], ring[(k + 1) % n]);
                id(a, &mut points);
                if a != b {
                    segs.push(Seg {
                        a,
                        b,
                        add: r.add,
                        cuts: Vec::new(),
                    });
                }
            }
        }
    }
    let inputs = points.len();
    // Candidate pairs from a grid of the segments' boxes.
    let grid = BoxGrid::new(
        segs.iter()
            .map(|s| {
                (
                    Point::new(s.a.x.min(s.b.x), s.a.y.min(s.b.y)),
                    Point::new(s.a.x.max(s.b.x), s.a.y.max(s.b.y)),
                )
            })
            .collect(),
    );
    let mut found: Vec<(usize, Point)> = Vec::new();
    for (i, j) in grid.overlapping_pairs() {
        let (a, b) = (segs[i].a, segs[i].b);
        let (c, d) = (segs[j].a, segs[j].b);
        match segment_intersection(a, b, c, d) {
            SegmentIntersection::None => {}
            SegmentIntersection::Proper => {
                let p = crossing_point(a, b, c, d);
                found.push((i, p));
                found.push((j, p));
            }
            SegmentIntersection::Touching | SegmentIntersection::Overlap => {
                for (s, p) in [(j, a), (j, b), (i, c), (i, d)] {
                    let (u, v) = (segs[s].a, segs[s].b);
                    if p != u && p != v && orient_sign(u, v, p) == 0 && collinear_between(u, v, p) {
                        found.push((s, p));
                    }
                }
            }
        }
    }
    for (s, p) in found {
        segs[s].cuts.push(p);
    }
    let mut pieces = Vec::new();
    for s in &mut segs {
        let (a, b) = (s.a, s.b);
        let along = |p: &Point| (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y);
        s.cuts.sort_by(|p, q| along(p).total_cmp(&along(q)));
        s.cuts.dedup();
        let mut prev = id(a, &mut points);
        for &p in s.cuts.iter().chain(std::iter::once(&b)) {
            let next = id(p, &mut points);
            if next != prev {
                pieces.push((prev, next, s.add));
                prev = next;
            }
        }
    }
    Noded {
        points,
        inputs,
        pieces,
    }
}

/// The boundary loops of free space (free on their left), with every new
/// vertex in closed free space.
fn free_loops(
    noded: &Noded,
    adds_may_overlap: bool,
    regions: &[Region],
    grid: &BoxGrid,
    adds: &[PolygonWithHoles],
) -> Result<Vec<Vec<Point>>, OverlayError> {
    let points = &noded.points;
    let mut edges: Vec<[usize; 2]> = noded
        .pieces
        .iter()
        .map(|&(a, b, _)| [a.min(b) as usize, a.max(b) as usize])
        .collect();
    edges.sort_unstable();
    edges.dedup();
    let mut conflict: Option<[usize; 2]> = None;
    let cdt = Cdt::try_bulk_load_cdt(points.iter().map(|&p| sp(p)).collect(), edges, |e| {
        conflict.get_or_insert(e);
    })
    .map_err(|e| OverlayError::Result(DomainError::Insertion(e)))?;
    let internal = |what: &str| OverlayError::Result(DomainError::Triangulation(what.into()));
    if let Some([a, _]) = conflict {
        let p = points[a];
        return Err(OverlayError::Rounding { x: p.x, y: p.y });
    }
    if cdt.num_vertices() != points.len() {
        return Err(internal("vertex deduplication mismatch"));
    }
    // Coverage deltas per directed edge: added and subtracted regions.
    let n_dir = cdt.num_directed_edges();
    let mut delta = vec![[0i32; 2]; n_dir];
    for &(a, b, add) in &noded.pieces {
        let k = usize::from(!add);
        for e in
            walk_constraint(&cdt, points, a, b).ok_or_else(|| internal("constraint walk failed"))?
        {
            delta[e.index()][k] += 1;
            delta[e.index() ^ 1][k] -= 1;
        }
    }
    let n_faces = cdt.num_all_faces();
    let mut cover = vec![[i32::MIN; 2]; n_faces];
    cover[0] = [0, 0];
    // The directed edges with each face on their left.
    let mut around: Vec<Vec<spade::handles::FixedDirectedEdgeHandle>> = vec![Vec::new(); n_faces];
    for e in cdt.directed_edges() {
        around[e.face().fix().index()].push(e.fix());
    }
    let mut stack = vec![0usize];
    while let Some(f) = stack.pop() {
        for &e in &around[f] {
            // `e` has face f on its left; its reverse has the neighbour on its left.
            let r = cdt.directed_edge(e).rev();
            let g = r.face().fix().index();
            if cover[g][0] != i32::MIN {
                continue;
            }
            let d = delta[r.fix().index()];
            cover[g] = [cover[f][0] + d[0], cover[f][1] + d[1]];
            stack.push(g);
        }
    }
    let mut free = vec![false; n_faces];
    for face in cdt.inner_faces() {
        let f = face.fix().index();
        let [added, subtracted] = cover[f];
        if added < 0 || subtracted < 0 || added == i32::MIN {
            return Err(internal("negative coverage"));
        }
        if added >= 2 && !adds_may_overlap {
            let [p, q, r] = face.vertices().map(|v| points[v.fix().index()]);
            let c = Point::new((p.x + q.x + r.x) / 3.0, (p.y + q.y + r.y) / 3.0);
            let over: Vec<usize> = (0..adds.len())
                .filter(|&i| regions[i].locate(c) == Some(true))
                .collect();
            let (a, b) = (
                over.first().copied().unwrap_or(0),
                over.get(1).copied().unwrap_or(1),
            );
            return Err(OverlayError::DomainsOverlap {
                a,
                b,
                x: c.x,
                y: c.y,
            });
        }
        free[f] = added >= 1 && subtracted == 0;
    }
    // Walk the edges with free space on the left and not on the right.
    let boundary = |e: spade::handles::DirectedEdgeHandle<_, _, _, _>| {
        free[e.face().fix().index()] && !free[e.rev().face().fix().index()]
    };
    let mut seen = vec![false; n_dir];
    let mut loops: Vec<Vec<Point>> = Vec::new();
    let mut walks: Vec<Vec<u32>> = Vec::new();
    for start in cdt.directed_edges() {
        if seen[start.fix().index()] || !boundary(start) {
            continue;
        }
        let mut walk: Vec<u32> = Vec::new();
        let mut e = start;
        loop {
            seen[e.fix().index()] = true;
            walk.push(e.from().fix().index() as u32);
            let mut n = e.next();
            let mut guard = 0usize;
            while !boundary(n) {
                n = n.rev().next();
                guard += 1;
                if guard > n_dir {
                    return Err(internal("boundary walk failed"));
                }
            }
            if n.fix() == start.fix() {
                break;
            }
            if seen[n.fix().index()] {
                return Err(internal("boundary walk revisits an edge"));
            }
            e = n;
        }
        walks.extend(split_at_repeats(&walk));
    }
    // A vertex on several loops (where a hole touches the boundary) stays,
    // even where one loop runs straight through it.
    let mut uses = vec![0u32; points.len()];
    for v in walks.iter().flatten() {
        uses[*v as usize] += 1;
    }
    for l in walks {
        let mut l = drop_straight(l, points, &uses);
        let n = l.len();
        if n < 3 {
            continue;
        }
        // Each loop starts at its lexicographically smallest vertex.
        if let Some(first) = (0..n).min_by(|&i, &j| {
            crate::predicates::lex_cmp(points[l[i] as usize], points[l[j] as usize])
        }) {
            l.rotate_left(first);
        }
        let at = |i: usize| points[l[i % n] as usize];
        let mut ring = Vec::with_capacity(n);
        for (i, &v) in l.iter().enumerate() {
            let p = points[v as usize];
            ring.push(if (v as usize) < noded.inputs {
                p
            } else {
                round_into_free(regions, grid, at(i + n - 1), p, at(i + 1))?
            });
        }
        loops.push(ring);
    }
    Ok(loops)
}

/// A loop without the vertices where it runs straight on (a corner of one
/// piece lying on another's edge): the same region, exactly. A vertex that
/// `uses` counts on more than one loop is kept (a hole touching the
/// boundary there).
fn drop_straight(ring: Vec<u32>, points: &[Point], uses: &[u32]) -> Vec<u32> {
    let straight = |a: u32, b: u32, c: u32| {
        if uses[b as usize] > 1 {
            return false;
        }
        let [a, b, c] = [a, b, c].map(|v| points[v as usize]);
        orient_sign(a, b, c) == 0 && collinear_between(a, c, b) && b != a && b != c
    };
    let mut out: Vec<u32> = Vec::with_capacity(ring.len());
    for v in ring {
        while out.len() >= 2 && straight(out[out.len() - 2], out[out.len() - 1], v) {
            out.pop();
        }
        out.push(v);
    }
    while out.len() >= 3 {
        let n = out.len();
        if straight(out[n - 2], out[n - 1], out[0]) {
            out.pop();
        } else if straight(out[n - 1], out[0], out[1]) {
            out.remove(0);
        } else {
            break;
        }
    }
    out
}

/// A closed walk cut into simple loops at its repeated vertices.
fn split_at_repeats(walk: &[u32]) -> Vec<Vec<u32>> {
    let mut loops = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    let mut at: HashMap<u32, usize> = HashMap::new();
    for &v in walk {
        if let Some(&i) = at.get(&v) {
            let l: Vec<u32> = stack.drain(i + 1..).collect();
            for w in &l {
                at.remove(w);
            }
            let mut lp = vec![v];
            lp.extend(l);
            loops.push(lp);
        } else {
            at.insert(v, stack.len());
            stack.push(v);
        }
    }
    loops.push(stack);
    loops.retain(|l| l.len() >= 3);
    loops
}

/// A crossing point `p` itself when it lies in closed free space, else the
/// nearest f64 point found in free space within [`CROSSING_ROUNDING_ULPS`]
/// units u (the ulp of its larger coordinate): first on the grid of
/// spacing u around it, then along the bisector of the free corner
/// `prev`-`p`-`next` (free space on its left) at distances u, 2u, 4u, ...,
/// each rounded to f64 with its eight neighbours.
fn round_into_free(
    regions: &[Region],
    grid: &BoxGrid,
    prev: Point,
    p: Point,
    next: Point,
) -> Result<Point, OverlayError> {
    if in_closed_free(regions, grid, p) {
        return Ok(p);
    }
    let m = p.x.abs().max(p.y.abs());
    let u = ulp_step(m, 1) - m;
    let mut best: Option<(i32, Point)> = None;
    for i in -2..=2 {
        for j in -2..=2 {
            let q = Point::new(p.x + f64::from(i) * u + 0.0, p.y + f64::from(j) * u + 0.0);
            let d = i * i + j * j;
            if best.is_none_or(|(b, _)| d < b) && in_closed_free(regions, grid, q) {
                best = Some((d, q));
            }
        }
    }
    if let Some((_, q)) = best {
        return Ok(q);
    }
    let (a, b) = (prev - p, next - p);
    let bisector = a / a.norm() + b / b.norm();
    if bisector.norm() > 0.0 && bisector.x.is_finite() && bisector.y.is_finite() {
        let dir = bisector / bisector.norm();
        let mut r = u;
        while r <= f64::from(CROSSING_ROUNDING_ULPS) * u {
            let c = p + dir * r;
            for i in -1..=1 {
                for j in -1..=1 {
                    let q = Point::new(ulp_step(c.x, i), ulp_step(c.y, j));
                    if (q - p).abs().max() <= f64::from(CROSSING_ROUNDING_ULPS) * u
                        && in_closed_free(regions, grid, q)
                    {
                        return Ok(q);
                    }
                }
            }
            r *= 2.0;
        }
    }
    Err(OverlayError::Rounding { x: p.x, y: p.y })
}

mod box_grid;
#[cfg(test)]
mod tests;
