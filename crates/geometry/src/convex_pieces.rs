//! Free space cut into convex pieces: the free triangles of the
//! triangulation merged greedily across the edges between them while the
//! union stays convex (Hertel and Mehlhorn's rule: drop a diagonal when
//! both its ends stay convex), for expansions that cross a large empty
//! region in one step instead of one sliver triangle at a time.
//!
//! Every decision is an exact orientation test on input points: a corner is
//! convex when its angle is at most pi (a straight corner stays), so a
//! piece's corners, seen from a point outside it through one of its edges,
//! come in angular order, and [`PieceWalk`] finds those inside a window of
//! directions by binary search.

use crate::predicates::{orient, Orientation};
use crate::side_record::SideRecord;
use crate::triangulation::{find_root, Triangulation, NONE};
use crate::vertex_tree::{HalfPlane, VertexTree};
use crate::Point;

/// The convex pieces of a triangulation's free space.
#[derive(Clone, Debug)]
pub(crate) struct ConvexPieces {
    /// The piece of each face (NONE for a face that is not free).
    piece_of: Vec<u32>,
    /// Corners of piece `p` at `start[p]..start[p + 1]`, counterclockwise.
    start: Vec<u32>,
    /// Per corner: its vertex.
    vertex: Vec<u32>,
    /// Per corner `i` (the edge from corner `i` to the next): the piece
    /// across it and the index (within that piece) of its corner where the
    /// same edge starts; `(NONE, NONE)` where no free face lies across.
    across: Vec<(u32, u32)>,
    /// Per corner: a face of the piece at the corner (it decides the free
    /// sector of a pinch point).
    face: Vec<u32>,
}

impl ConvexPieces {
    /// Merges the free faces of `t` into convex pieces, in time linear in
    /// the triangulation's size (a vertex's angle in a piece is kept per run
    /// of its fan, so a vertex of high degree costs nothing extra).
    pub(crate) fn build(t: &Triangulation) -> Self {
        let n = t.tri.len();
        let mut root: Vec<u32> = (0..n as u32).collect();
        let mut runs = FanRuns::new(t);
        for f in 0..n as u32 {
            if !t.is_free(f) {
                continue;
            }
            for i in 0..3 {
                let g = t.adj[f as usize][i];
                if g < f || !t.is_free(g) {
                    continue;
                }
                let (a, b) = (find_root(&mut root, f), find_root(&mut root, g));
                if a == b {
                    continue;
                }
                // The edge u -> w with f on its left: f's slot at u and g's at
                // w follow the edge counterclockwise.
                let tri = t.tri[f as usize];
                let (u, w) = (tri[i], tri[(i + 1) % 3]);
                let at_u = runs.slot_of[f as usize][i];
                let at_w = runs.slot_of[g as usize][t.local(g, w)];
                if runs.convex_if_joined(t, u, at_u) && runs.convex_if_joined(t, w, at_w) {
                    root[b as usize] = a;
                    runs.join(u, at_u);
                    runs.join(w, at_w);
                }
            }
        }
        Self::from_roots(t, &mut root)
    }

    /// The pieces' boundaries from the merged faces: every face edge with
    /// another piece (or no free face) across, chained counterclockwise.
    fn from_roots(t: &Triangulation, root: &mut [u32]) -> Self {
        let n = t.tri.len();
        let mut piece_of = vec![NONE; n];
        let mut count = 0u32;
        let mut id_of_root = vec![NONE; n];
        for f in 0..n as u32 {
            if t.is_free(f) {
                let r = find_root(root, f) as usize;
                if id_of_root[r] == NONE {
                    id_of_root[r] = count;
                    count += 1;
                }
                piece_of[f as usize] = id_of_root[r];
            }
        }
        // Boundary edges per piece: (piece, from vertex, face, local edge).
        let mut edges: Vec<(u32, u32, u32, u8)> = Vec::new();
        for f in 0..n as u32 {
            let p = piece_of[f as usize];
            if p == NONE {
                continue;
            }
            for i in 0..3 {
                let g = t.adj[f as usize][i];
                if g == NONE || piece_of[g as usize] != p {
                    edges.push((p, t.tri[f as usize][i], f, i as u8));
                }
            }
        }
        edges.sort_unstable();
        let mut start = vec![0u32; count as usize + 1];
        for e in &edges {
            start[e.0 as usize + 1] += 1;
        }
        for p in 0..count as usize {
            start[p + 1] += start[p];
        }
        // Chain each piece's edges: the next edge starts where this one ends.
        let total = edges.len();
        let mut vertex = Vec::with_capacity(total);
        let mut face = Vec::with_capacity(total);
        let mut corner_of_edge = vec![[NONE; 3]; n];
        for p in 0..count as usize {
            let run = &edges[start[p] as usize..start[p + 1] as usize];
            let (mut v, mut f, mut i) = (run[0].1, run[0].2, run[0].3);
            for _ in 0..run.len() {
                corner_of_edge[f as usize][i as usize] = vertex.len() as u32;
                vertex.push(v);
                face.push(f);
                let next = t.tri[f as usize][(i as usize + 1) % 3];
                let k = run.partition_point(|e| e.1 < next);
                // A convex piece passes each of its vertices once, so its
                // boundary edges chain into one cycle. Checked in release
                // builds too: a broken chain would give wrong visibility,
                // not an error (one comparison per corner, at the build).
                assert!(
                    k < run.len() && run[k].1 == next,
                    "convex piece {p}: no boundary edge leaves vertex {next}"
                );
                (v, f, i) = (next, run[k].2, run[k].3);
            }
        }
        let across = (0..total)
            .map(|c| {
                let (f, v) = (face[c], vertex[c]);
                let i = t.local(f, v);
                let g = t.adj[f as usize][i];
                if !t.is_free(g) {
                    return (NONE, NONE);
                }
                let next = t.tri[f as usize][(i + 1) % 3];
                let j = t.local(g, next);
                let q = piece_of[g as usize];
                (q, corner_of_edge[g as usize][j] - start[q as usize])
            })
            .collect();
        Self {
            piece_of,
            start,
            vertex,
            across,
            face,
        }
    }

    /// Number of pieces.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.start.len() - 1
    }

    /// The piece of free face `f` (NONE for a face that is not free).
    pub(crate) fn piece_of(&self, f: u32) -> u32 {
        self.piece_of[f as usize]
    }

    /// The corners of piece `p`: (vertex, a face of the piece there),
    /// counterclockwise.
    pub(crate) fn corners(&self, p: u32) -> impl Iterator<Item = (u32, u32)> + '_ {
        let r = self.range(p);
        self.vertex[r.clone()]
            .iter()
            .copied()
            .zip(self.face[r].iter().copied())
    }

    /// Number of corners of piece `p`.
    fn size(&self, p: u32) -> usize {
        self.range(p).len()
    }

    fn range(&self, p: u32) -> std::ops::Range<usize> {
        self.start[p as usize] as usize..self.start[p as usize + 1] as usize
    }

    /// Corner `k` (below twice the piece's size, taken round) of piece `p`.
    fn corner(&self, p: u32, k: usize) -> usize {
        let r = self.range(p);
        wrapped(r.start, r.len(), k)
    }

    /// The piece across the edge from corner `k` of piece `p` and the index
    /// of that edge's start there; None where no free face lies across.
    #[cfg(test)]
    fn across(&self, p: u32, k: usize) -> Option<(u32, usize)> {
        let (q, j) = self.across[self.corner(p, k)];
        (q != NONE).then_some((q, j as usize))
    }
}

/// The runs of each vertex's fan that lie in one piece: a union-find over
/// fan slots (slot `k` of vertex v: its face between out-edges `k` and
/// `k + 1`), each run knowing its first and last slot counterclockwise.
/// Since a piece is a convex polygon whose triangles have their corners on
/// its boundary, the faces it has at a vertex are one run, joined across
/// exactly the edges at that vertex it was merged across.
struct FanRuns {
    /// Where each vertex's slots start in the flat arrays.
    offset: Vec<u32>,
    /// Per face and local corner: the face's slot in that corner's fan.
    slot_of: Vec<[u32; 3]>,
    parent: Vec<u32>,
    /// Per run root: its first and last slot (local to the vertex).
    first: Vec<u32>,
    last: Vec<u32>,
}

impl FanRuns {
    fn new(t: &Triangulation) -> Self {
        let nv = t.num_vertices();
        let mut offset = Vec::with_capacity(nv + 1);
        let mut total = 0u32;
        let mut slot_of = vec![[NONE; 3]; t.tri.len()];
        let mut first = Vec::new();
        for v in 0..nv as u32 {
            offset.push(total);
            for (k, e) in t.fan(v).iter().enumerate() {
                if t.is_free(e.face) {
                    slot_of[e.face as usize][t.local(e.face, v)] = k as u32;
                }
                first.push(k as u32);
            }
            total += t.fan(v).len() as u32;
        }
        offset.push(total);
        Self {
            offset,
            slot_of,
            parent: (0..total).collect(),
            last: first.clone(),
            first,
        }
    }

    /// The runs at `v` on either side of the out-edge after slot `k - 1`
    /// (slot `k` counterclockwise of it, `k - 1` clockwise): their roots.
    fn sides(&mut self, v: u32, k: u32) -> (u32, u32) {
        let (o, m) = (
            self.offset[v as usize],
            self.offset[v as usize + 1] - self.offset[v as usize],
        );
        let before = if k == 0 { m - 1 } else { k - 1 };
        (
            find_root(&mut self.parent, o + k),
            find_root(&mut self.parent, o + before),
        )
    }

    /// Whether joining the run of slot `k` at `v` with the run clockwise of
    /// it keeps the angle at `v` at most pi (and short of a full turn).
    fn convex_if_joined(&mut self, t: &Triangulation, v: u32, k: u32) -> bool {
        let (ccw_run, cw_run) = self.sides(v, k);
        let fan = t.fan(v);
        let m = fan.len() as u32;
        let (from, to) = (
            self.first[cw_run as usize],
            (self.last[ccw_run as usize] + 1) % m,
        );
        if ccw_run == cw_run || to == from {
            return false;
        }
        orient(
            t.p(v),
            t.p(fan[from as usize].target),
            t.p(fan[to as usize].target),
        ) != Orientation::Right
    }

    /// Joins the run of slot `k` at `v` with the run clockwise of it.
    fn join(&mut self, v: u32, k: u32) {
        let (ccw_run, cw_run) = self.sides(v, k);
        self.parent[ccw_run as usize] = cw_run;
        self.last[cw_run as usize] = self.last[ccw_run as usize];
    }
}

/// A window of directions from an apex: between the ray apex→`right` and
/// the ray apex→`left`, counterclockwise, closed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window {
    pub right: Point,
    pub left: Point,
}

/// How a walk tests the side of its source: exactly, or exactly and
/// recorded ([`SideRecord`]); a type, so that the plain walk pays nothing.
pub(crate) trait Sides {
    /// The exact side of `s` relative to the line `p → q`.
    fn orient(&self, p: Point, q: Point, s: Point) -> Orientation;
}

/// The exact test, not recorded.
#[derive(Clone, Copy)]
pub(crate) struct Plain;

impl Sides for Plain {
    #[inline]
    fn orient(&self, p: Point, q: Point, s: Point) -> Orientation {
        orient(p, q, s)
    }
}

impl Sides for &SideRecord {
    #[inline]
    fn orient(&self, p: Point, q: Point, s: Point) -> Orientation {
        SideRecord::orient(self, p, q, s)
    }
}

/// The expansion of a window from a source through the pieces, testing
/// the source's sides by `R`.
pub(crate) struct PieceWalk<'a, R: Sides = Plain> {
    t: &'a Triangulation,
    pieces: &'a ConvexPieces,
    s: Point,
    /// Windows to run: the piece entered, the corner where the edge crossed
    /// starts, the window and the pieces it and the windows it was cut from
    /// crossed since one last saw a corner.
    stack: Vec<(u32, usize, Window, u32)>,
    sides: R,
    /// Per corner, the piece across its edge and that edge's start there:
    /// the pieces' own, or [`WindowPruning`]'s, which cuts the edges beyond
    /// which no turning vertex lies.
    across: &'a [(u32, u32)],
    /// Windows that crossed this many pieces without seeing a corner (then
    /// twice as many, ...) are asked what they can still see; `u32::MAX`
    /// when the walk does not prune.
    first_idle: u32,
    /// What answers them, and the least id of a vertex that matters.
    prune: Option<(&'a VertexTree, u32)>,
}

/// What lets an expansion drop the windows that can see no turning vertex:
/// the turning vertices in a tree, and per piece corner whether any lies
/// strictly beyond the edge from it (on the side away from its piece).
#[derive(Clone, Debug)]
pub(crate) struct WindowPruning {
    turning: VertexTree,
    /// The pieces' `across`, with `(NONE, NONE)` where no turning vertex
    /// lies beyond the edge.
    across: Vec<(u32, u32)>,
    /// [`FIRST_PRUNE_IDLE`], lower in tests.
    first_idle: u32,
}

impl WindowPruning {
    /// The pruning for the turning vertices of `t` and its pieces.
    pub(crate) fn new(t: &Triangulation, pieces: &ConvexPieces) -> Self {
        let turning = VertexTree::new(
            (0..t.num_vertices() as u32)
                .filter(|&v| t.turning[v as usize])
                .map(|v| (v, t.p(v))),
        );
        let mut across = pieces.across.clone();
        for p in 0..pieces.start.len() as u32 - 1 {
            let range = pieces.range(p);
            for k in 0..range.len() {
                let c = range.start + k;
                let q = pieces.across[c].0;
                if q == NONE {
                    continue;
                }
                // Beyond u -> w (the piece on its left) is left of w -> u.
                let (u, w) = (pieces.vertex[c], pieces.vertex[pieces.corner(p, k + 1)]);
                let beyond = HalfPlane {
                    from: t.p(w),
                    to: t.p(u),
                    closed: false,
                };
                // Usually one of the first corners of the piece across is
                // turning and lies beyond: answered without the tree.
                if pieces
                    .corners(q)
                    .take(8)
                    .any(|(v, _)| t.turning[v as usize] && beyond.holds(t.p(v)))
                {
                    continue;
                }
                if !turning.any_in(&[beyond], 0) {
                    across[c] = (NONE, NONE);
                }
            }
        }
        WindowPruning {
            turning,
            across,
            first_idle: FIRST_PRUNE_IDLE,
        }
    }

    /// The same pruning, asking from the first piece a window crosses
    /// without seeing a corner (then the second, the fourth, ...): for
    /// tests, which should drop as many windows as they can.
    #[cfg(any(test, feature = "testing"))]
    pub(crate) fn eager(mut self) -> Self {
        self.first_idle = 1;
        self
    }
}

/// A window is asked whether anything it could still see matters
/// ([`PieceWalk::pruned_by`]) after crossing this many pieces without
/// seeing a corner, then after twice as many, and so on: a window that
/// sees corners pays nothing, one crossing `k` pieces of empty space pays
/// `log k` questions.
const FIRST_PRUNE_IDLE: u32 = 8;

impl<'a> PieceWalk<'a> {
    /// A walk from `s` with nothing seeded.
    pub(crate) fn new(t: &'a Triangulation, pieces: &'a ConvexPieces, s: Point) -> Self {
        PieceWalk::with_sides(t, pieces, s, Plain)
    }

    /// The walk, dropping a window when no turning vertex with id at least
    /// `min_id` lies in its part beyond the edge it crosses (known for the
    /// edge alone where none lies beyond it at all): every corner it or its
    /// parts could still visit lies there, so the walk visits the same such
    /// vertices as without, and possibly fewer others. Only for a walk that
    /// does not record its tests: the question tests the source's side of
    /// lines through the tree's boxes.
    pub(crate) fn pruned_by(mut self, pruning: &'a WindowPruning, min_id: u32) -> Self {
        self.across = &pruning.across;
        self.first_idle = pruning.first_idle;
        self.prune = Some((&pruning.turning, min_id));
        self
    }
}

/// The windows a walk's stack has room for before it grows (a gadget
/// tree's expansions hold a few dozen at a time).
const WALK_STACK_CAPACITY: usize = 64;

impl<'a, R: Sides> PieceWalk<'a, R> {
    /// A walk from `s` testing its sides by `sides`. Recording them
    /// ([`SideRecord`]) records every test of the source but the
    /// seeding's: a walk from a point for which the record holds takes the
    /// same steps and sees the same corners, provided the record starts
    /// with the edges of a face of the seeded pieces holding the source
    /// (inside it or on an edge), which decide the seeding's tests.
    pub(crate) fn with_sides(
        t: &'a Triangulation,
        pieces: &'a ConvexPieces,
        s: Point,
        sides: R,
    ) -> Self {
        Self {
            t,
            pieces,
            s,
            stack: Vec::with_capacity(WALK_STACK_CAPACITY),
            sides,
            across: &pieces.across,
            first_idle: u32::MAX,
            prune: None,
        }
    }

    /// The walk, dropping the windows that cross an edge beyond which no
    /// turning vertex lies: it visits the same turning vertices as without.
    /// No test of the source decides it, so a recording walk may cut too.
    pub(crate) fn cut_by(mut self, pruning: &'a WindowPruning) -> Self {
        self.across = &pruning.across;
        self
    }

    /// The exact side of the source relative to the line `p → q`
    /// (recorded if the walk records).
    #[inline]
    fn side(&self, p: Point, q: Point) -> Orientation {
        self.sides.orient(p, q, self.s)
    }

    /// Seeds piece `p`, which contains the source in its closure: visits
    /// all its corners and queues the window of each edge the source looks
    /// across (the source strictly inside the edge's half-plane).
    pub(crate) fn seed(&mut self, p: u32, visit: &mut impl FnMut(u32, u32)) {
        let m = self.pieces.size(p);
        for (v, f) in self.pieces.corners(p) {
            visit(v, f);
        }
        for k in 0..m {
            let a = self.t.p(self.pieces.vertex[self.pieces.corner(p, k)]);
            let b = self.t.p(self.pieces.vertex[self.pieces.corner(p, k + 1)]);
            // Not recorded: the source lies in a face of the piece or on
            // one of its edges, and a record starts with that face's edges
            // (a point on their same sides lies on the same sides of the
            // piece's edges too: the piece is convex and holds the face).
            if orient(a, b, self.s) == Orientation::Left {
                let (q, j) = self.across[self.pieces.corner(p, k)];
                if q != NONE {
                    self.stack
                        .push((q, j as usize, Window { right: a, left: b }, 0));
                }
            }
        }
    }

    /// Runs the queued windows to the end, calling `visit(vertex, face)`
    /// for every corner seen (possibly more than once for one vertex).
    ///
    /// A window enters piece `q` across the edge from its corner `j` (the
    /// window's left end) to corner `j + 1` (its right end). The corners
    /// from `j + 1` counterclockwise round to `j` (the far chain) are in
    /// angular order as seen from the source within the edge's cone, so
    /// binary searches find those in the window; each chain edge the
    /// window's interior crosses passes on the part of it between the
    /// corners, as triangular expansion would, one triangle at a time.
    pub(crate) fn run(&mut self, visit: &mut impl FnMut(u32, u32)) {
        let (t, pieces) = (self.t, self.pieces);
        while let Some((q, j, w, idle)) = self.stack.pop() {
            let range = pieces.range(q);
            let (base, m) = (range.start, range.len());
            // Corner index of chain position c (j + 1 + c < 2m).
            let chain = |c: usize| wrapped(base, m, j + 1 + c);
            let point = |c: usize| t.p(pieces.vertex[chain(c)]);
            if self.due(idle) && self.holds_nothing(w, point(m - 1), point(0)) {
                continue;
            }
            // Chain positions 0 (the right end) to m - 1 (the left end). Among
            // the corners between them, the first on or left of the right
            // ray and the first strictly left of the left ray. (The ends
            // themselves may sit on the rays, out of that order.)
            // (orient(s, a, b) is orient(a, b, s): a cyclic turn.)
            let lo = partition(1, m - 1, |c| {
                self.side(w.right, point(c)) != Orientation::Right
            });
            let hi = partition(lo, m - 1, |c| {
                self.side(w.left, point(c)) == Orientation::Left
            });
            for c in lo..hi {
                let k = chain(c);
                visit(pieces.vertex[k], pieces.face[k]);
            }
            let idle = if lo < hi { 0 } else { idle + 1 };
            for c in lo - 1..hi {
                let (at_corner_r, at_corner_l) = (c >= lo, c + 1 < hi);
                let right = if at_corner_r { point(c) } else { w.right };
                let left = if at_corner_l { point(c + 1) } else { w.left };
                // The window itself is never empty; a part bounded by a corner
                // is when the corner sits on the other bound's ray.
                if (at_corner_r || at_corner_l) && self.side(right, left) != Orientation::Left {
                    continue;
                }
                let (next, e) = self.across[chain(c)];
                if next != NONE {
                    self.stack
                        .push((next, e as usize, Window { right, left }, idle));
                }
            }
        }
    }

    /// Whether pruning is on and a window that crossed `idle` pieces
    /// without seeing a corner is due to be asked what it can still see.
    #[inline]
    fn due(&self, idle: u32) -> bool {
        idle >= self.first_idle && idle.is_power_of_two()
    }

    /// Whether no vertex that matters lies in window `w` strictly beyond
    /// the edge `a → b` it crosses (the source on its right), pruning on.
    /// A corner seen through the edge lies there or is one of its ends (no
    /// vertex lies inside a piece's edge), and the window's angle is below
    /// pi, so its two bounding half-planes make the cone.
    fn holds_nothing(&self, w: Window, a: Point, b: Point) -> bool {
        let Some((turning, min_id)) = self.prune else {
            return false;
        };
        let region = [
            HalfPlane {
                from: a,
                to: b,
                closed: false,
            },
            HalfPlane {
                from: self.s,
                to: w.right,
                closed: true,
            },
            HalfPlane {
                from: w.left,
                to: self.s,
                closed: true,
            },
        ];
        !turning.any_in(&region, min_id)
    }
}

/// Corner `k` of the piece whose `m` corners start at `base`, for `k` below
/// `2m` (no division on the walk's hot path).
#[inline]
fn wrapped(base: usize, m: usize, k: usize) -> usize {
    base + if k >= m { k - m } else { k }
}

/// The first index in `from..to` where `pred` holds (`to` if none), `pred`
/// being false then true along the range.
fn partition(from: usize, to: usize, pred: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (from, to);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if pred(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeded;

    /// Twice the signed area of a ring.
    fn area2(points: &[Point]) -> f64 {
        (0..points.len())
            .map(|i| {
                let (a, b) = (points[i], points[(i + 1) % points.len()]);
                a.x * b.y - a.y * b.x
            })
            .sum()
    }

    /// Every piece is convex (no corner turns right), the pieces cover the
    /// free faces' area, and the edges across match in both directions.
    fn check(domain: &crate::Domain) {
        let t = domain.triangulation();
        let pieces = ConvexPieces::build(t);
        let mut area = 0.0;
        for p in 0..pieces.len() as u32 {
            let pts: Vec<Point> = pieces.corners(p).map(|(v, _)| t.p(v)).collect();
            let m = pts.len();
            for k in 0..m {
                assert_ne!(
                    orient(pts[k], pts[(k + 1) % m], pts[(k + 2) % m]),
                    Orientation::Right,
                    "piece {p} turns right at corner {}",
                    (k + 1) % m
                );
                if let Some((q, j)) = pieces.across(p, k) {
                    assert_eq!(pieces.across(q, j), Some((p, k)));
                }
            }
            area += area2(&pts);
        }
        let free: f64 = t
            .triangles()
            .filter(|(_, c)| *c == crate::FaceClass::Free)
            .map(|(tri, _)| area2(&tri))
            .sum();
        assert!((area - free).abs() <= 1e-9 * free, "{area} vs {free}");
    }

    /// A convex room is one piece, however its triangulation fans out
    /// (its cocircular corners give vertices of high degree), and the
    /// inside of a ring of squares facing its centre is one piece too.
    #[test]
    fn a_convex_room_and_the_inside_of_a_ring_are_one_piece_each() {
        let n = 3000;
        let room: Vec<Point> = (0..n)
            .map(|k| {
                let a = k as f64 / n as f64 * std::f64::consts::TAU;
                Point::new(100.0 * a.cos(), 100.0 * a.sin())
            })
            .collect();
        let d = crate::Domain::new(room, Vec::new()).unwrap();
        let pieces = ConvexPieces::build(d.triangulation());
        assert_eq!(pieces.len(), 1);
        assert_eq!(pieces.corners(0).count(), n);
        let ring = seeded::squares_on_circle(400, seeded::Frame::Round).unwrap();
        let pieces = ConvexPieces::build(ring.triangulation());
        let biggest = (0..pieces.len() as u32)
            .map(|p| pieces.corners(p).count())
            .max();
        assert_eq!(biggest, Some(200), "two inner corners per square");
    }

    #[test]
    fn pieces_are_convex_and_tile_free_space() {
        check(&seeded::octagon_field(400, 5).unwrap());
        for frame in [seeded::Frame::Square, seeded::Frame::Round] {
            check(&seeded::squares_on_circle(200, frame).unwrap());
        }
    }
}
