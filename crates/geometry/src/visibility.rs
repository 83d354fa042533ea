//! Visibility in closed free space: an exact segment test and the
//! visibility graph.
//!
//! [`Domain::sight`] walks the segment through the triangulation, deciding
//! every step with exact orientation tests on input points: a segment may
//! graze vertices, run along boundary edges and pass through pinch points.
//!
//! [`VisibilityGraph`] joins the turning vertices (reflex corners of free
//! space and pinch points) that see each other, found by an expansion from
//! each vertex through the convex pieces of free space
//! ([`crate::convex_pieces`]): a search that narrows an angular window
//! bounded by rays through input vertices, so that every test is again an
//! exact orientation test, and that crosses an empty convex region in one
//! step (a binary search over its corners) where triangular expansion would
//! cross its triangles one by one. A window that can see no turning vertex
//! after the vertex it starts from (none lies beyond the edge it crosses,
//! or, asked of a window that crossed many pieces without seeing a corner,
//! none lies in its part beyond: [`crate::convex_pieces::WindowPruning`])
//! is dropped, so a window leaving a ring of squares into a fan of thin
//! triangles stops there. Its cost is about the number of vertices seen
//! times a logarithm, so the build follows the graph's size (dense
//! visibility: rings of squares, in round and square frames) rather than
//! n^3. Edges that cannot
//! lie on a taut path (the segment enters the obstacle wedge at a reflex
//! corner) are left out. [`naive_visibility_edges`] is the quadratic oracle
//! it is tested against, and triangular expansion the oracle of the
//! pieces' expansion.

#[cfg(any(test, feature = "testing"))]
use crate::convex_pieces::Window;
use crate::convex_pieces::{ConvexPieces, PieceWalk, Plain, Sides, WindowPruning};
use crate::predicates::{collinear_between, lex_cmp, orient, Orientation};
use crate::side_record::SideRecord;
use crate::triangulation::{Anchor, Triangulation, NONE};
use crate::{Domain, Point};
use petgraph::graph::{NodeIndex, UnGraph};

/// How a segment relates to free space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sight {
    /// Every point of the segment is in the interior of free space.
    Clear,
    /// The segment lies in closed free space and touches its boundary.
    Grazing,
    /// Some point of the segment is outside closed free space.
    Blocked,
}

impl Sight {
    /// Whether the segment lies in closed free space.
    pub fn is_visible(self) -> bool {
        self != Sight::Blocked
    }

    /// A segment in closed free space: grazing its boundary or clear.
    fn in_free_space(grazing: bool) -> Self {
        if grazing {
            Sight::Grazing
        } else {
            Sight::Clear
        }
    }
}

enum Walk {
    /// At vertex v, having arrived through the given free face (NONE at the start).
    AtVertex(u32, u32),
    /// Inside face `f`, having crossed its local edge `i` properly.
    Crossed {
        f: u32,
        i: usize,
    },
    Done,
    Blocked,
    /// Blocked where the segment crosses the edge between these vertices
    /// properly, out of a free face into one that is not.
    Wall(u32, u32),
}

impl Domain {
    /// Whether segment `[a, b]` lies in closed free space, exactly.
    ///
    /// ```
    /// # fn main() -> Result<(), trackability_geometry::DomainError> {
    /// use trackability_geometry::{Domain, Point, Sight};
    /// let sq = |x: f64, y: f64, s: f64| vec![Point::new(x, y), Point::new(x + s, y),
    ///     Point::new(x + s, y + s), Point::new(x, y + s)];
    /// let d = Domain::new(sq(0.0, 0.0, 4.0), vec![sq(1.0, 1.0, 2.0)])?;
    /// assert_eq!(d.sight(Point::new(0.5, 0.5), Point::new(3.5, 0.5)), Sight::Clear);
    /// assert_eq!(d.sight(Point::new(0.0, 1.0), Point::new(4.0, 1.0)), Sight::Grazing);
    /// assert_eq!(d.sight(Point::new(0.5, 2.0), Point::new(3.5, 2.0)), Sight::Blocked);
    /// # Ok(()) }
    /// ```
    pub fn sight(&self, a: Point, b: Point) -> Sight {
        segment_sight(self.triangulation(), a, b)
    }
}

pub(crate) fn segment_sight(t: &Triangulation, a: Point, b: Point) -> Sight {
    let Ok(anchor_a) = t.anchor(a) else {
        return Sight::Blocked;
    };
    let Ok(anchor_b) = t.anchor(b) else {
        return Sight::Blocked;
    };
    segment_sight_anchored(t, (a, anchor_a), (b, anchor_b))
}

/// [`segment_sight`] of two points whose anchors are known (a query's
/// ends, located once).
pub(crate) fn segment_sight_anchored(
    t: &Triangulation,
    a: (Point, Anchor),
    b: (Point, Anchor),
) -> Sight {
    segment_sight_walled(t, a, b).0
}

/// [`segment_sight_anchored`], and the wall found where the segment is
/// blocked by crossing an edge properly out of a free face into one that is
/// not (its two vertices): any segment that crosses that edge properly is
/// blocked too ([`crosses_wall`]), a certificate for the next queries.
pub(crate) fn segment_sight_walled(
    t: &Triangulation,
    (a, anchor_a): (Point, Anchor),
    (b, anchor_b): (Point, Anchor),
) -> (Sight, Option<[u32; 2]>) {
    // Both inside one free triangle (convex): in sight, through its
    // interior.
    if let (Anchor::Face(f), Anchor::Face(g)) = (anchor_a, anchor_b) {
        if f == g {
            return (Sight::Clear, None);
        }
    }
    walked_sight(t, (a, anchor_a), (b, anchor_b))
}

/// [`segment_sight_walled`] by a walk from `a`'s face across the faces the
/// segment meets.
fn walked_sight(
    t: &Triangulation,
    (a, anchor_a): (Point, Anchor),
    (b, anchor_b): (Point, Anchor),
) -> (Sight, Option<[u32; 2]>) {
    let mut grazing = on_boundary(t, anchor_a) || on_boundary(t, anchor_b);
    if a == b {
        return (Sight::in_free_space(grazing), None);
    }
    let mut state = match anchor_a {
        Anchor::Vertex(v) => Walk::AtVertex(v, NONE),
        Anchor::Face(f) => exit_face(t, f, a, b),
        Anchor::Edge {
            a: u,
            b: w,
            left,
            right,
        } => {
            let (pu, pw) = (t.p(u), t.p(w));
            match orient(pu, pw, b) {
                Orientation::Left if t.is_free(left) => exit_face(t, left, a, b),
                Orientation::Right if t.is_free(right) => exit_face(t, right, a, b),
                Orientation::Collinear => {
                    grazing |= !(t.is_free(left) && t.is_free(right));
                    let end = if same_direction(a, b, pw) { w } else { u };
                    if collinear_between(a, t.p(end), b) {
                        Walk::Done
                    } else {
                        Walk::AtVertex(end, if t.is_free(left) { left } else { right })
                    }
                }
                _ => return (Sight::Blocked, None),
            }
        }
    };
    loop {
        state = match state {
            Walk::Done => break,
            Walk::Blocked => return (Sight::Blocked, None),
            Walk::Wall(u, w) => return (Sight::Blocked, Some([u, w])),
            Walk::AtVertex(v, arrival) => {
                let pv = t.p(v);
                if pv == b {
                    break;
                }
                grazing |= !t.fan(v).iter().all(|e| t.is_free(e.face));
                match leave_vertex(t, v, arrival, a, b) {
                    Some((next, graze)) => {
                        grazing |= graze;
                        next
                    }
                    None => return (Sight::Blocked, None),
                }
            }
            Walk::Crossed { f, i } => {
                let tri = t.tri[f as usize];
                if in_closed_triangle(t, tri, b) {
                    break;
                }
                let r = tri[(i + 2) % 3];
                let sr = orient(a, b, t.p(r));
                if sr == Orientation::Collinear {
                    Walk::AtVertex(r, f)
                } else {
                    let s0 = orient(a, b, t.p(tri[i]));
                    // Exit through the edge whose endpoints lie on opposite sides.
                    let exit = if sr == s0 { (i + 1) % 3 } else { (i + 2) % 3 };
                    cross(t, f, exit)
                }
            }
        };
    }
    (Sight::in_free_space(grazing), None)
}

/// Whether segment `[a, b]` crosses the wall `[u, w]` (found by
/// [`segment_sight_walled`]) properly, each strictly across the other's
/// line: then the points just past the crossing lie inside a face that is
/// not free, and the segment is blocked.
pub(crate) fn crosses_wall(t: &Triangulation, a: Point, b: Point, [u, w]: [u32; 2]) -> bool {
    crate::predicates::segment_intersection(a, b, t.p(u), t.p(w))
        == crate::predicates::SegmentIntersection::Proper
}

fn on_boundary(t: &Triangulation, a: Anchor) -> bool {
    match a {
        Anchor::Face(_) => false,
        Anchor::Edge { left, right, .. } => !(t.is_free(left) && t.is_free(right)),
        Anchor::Vertex(v) => !t.fan(v).iter().all(|e| t.is_free(e.face)),
    }
}

/// Whether `p` lies on the ray from `a` through `b` beyond or at `a`, given
/// that it is collinear: direction of a→p equals direction of a→b.
fn same_direction(a: Point, b: Point, p: Point) -> bool {
    lex_cmp(a, p) == lex_cmp(a, b)
}

fn in_closed_triangle(t: &Triangulation, tri: [u32; 3], q: Point) -> bool {
    (0..3).all(|j| orient(t.p(tri[j]), t.p(tri[(j + 1) % 3]), q) != Orientation::Right)
}

/// Crossing the local edge `i` of face `f` properly into the neighbour.
fn cross(t: &Triangulation, f: u32, i: usize) -> Walk {
    let g = t.adj[f as usize][i];
    let from = t.tri[f as usize][(i + 1) % 3];
    if !t.is_free(g) {
        return Walk::Wall(t.tri[f as usize][i], from);
    }
    let gi = t.local(g, from);
    Walk::Crossed { f: g, i: gi }
}

/// Leaving a face in which `a` lies (in its interior or on its boundary,
/// with the segment entering the face): through a vertex or an edge.
fn exit_face(t: &Triangulation, f: u32, a: Point, b: Point) -> Walk {
    let tri = t.tri[f as usize];
    if in_closed_triangle(t, tri, b) {
        return Walk::Done;
    }
    let s = tri.map(|v| orient(a, b, t.p(v)));
    for j in 0..3 {
        if s[j] == Orientation::Collinear && t.p(tri[j]) != a && same_direction(a, b, t.p(tri[j])) {
            return Walk::AtVertex(tri[j], f);
        }
    }
    for j in 0..3 {
        if s[j] == Orientation::Right && s[(j + 1) % 3] == Orientation::Left {
            return cross(t, f, j);
        }
    }
    // Unreachable for a valid triangle.
    Walk::Blocked
}

/// From a vertex `v` on the segment, the next step towards `b`; the flag says
/// whether the step runs along a boundary edge.
fn leave_vertex(
    t: &Triangulation,
    v: u32,
    arrival: u32,
    a: Point,
    b: Point,
) -> Option<(Walk, bool)> {
    let may = |f: u32| arrival == NONE || t.may_pass(v, arrival, f);
    let pv = t.p(v);
    let fan = t.fan(v);
    let m = fan.len();
    for k in 0..m {
        let w = fan[k].target;
        let pw = t.p(w);
        if orient(a, b, pw) == Orientation::Collinear && same_direction(pv, b, pw) {
            let (left, right) = (fan[k].face, fan[(k + m - 1) % m].face);
            if !t.is_free(left) && !t.is_free(right) {
                return None;
            }
            let via = if t.is_free(left) { left } else { right };
            if !may(via) {
                return None;
            }
            let graze = !(t.is_free(left) && t.is_free(right));
            let next = if collinear_between(pv, pw, b) {
                Walk::Done
            } else {
                Walk::AtVertex(w, via)
            };
            return Some((next, graze));
        }
    }
    for k in 0..m {
        let (w0, w1) = (fan[k].target, fan[(k + 1) % m].target);
        if orient(pv, t.p(w0), b) == Orientation::Left
            && orient(pv, t.p(w1), b) == Orientation::Right
        {
            let f = fan[k].face;
            if !t.is_free(f) || !may(f) {
                return None;
            }
            let tri = t.tri[f as usize];
            if in_closed_triangle(t, tri, b) {
                return Some((Walk::Done, false));
            }
            // Cross the edge opposite v (from w0 to w1).
            let i = t.local(f, w0);
            return Some((cross(t, f, i), false));
        }
    }
    None
}

/// Every vertex visible from `s` in closed free space (seen through the
/// interior of free space, not only through a pinch point), by expansion
/// through the convex pieces from those containing `s` whose faces pass
/// `seed_filter`. Calls `visit(vertex, face)` once per sighting (possibly
/// more than once for the same vertex), with a free face at the vertex on
/// the side it is seen from.
#[cfg(any(test, feature = "testing"))]
pub(crate) fn expand_visible(
    t: &Triangulation,
    pieces: &ConvexPieces,
    s: Point,
    anchor: Anchor,
    seed_filter: impl Fn(u32) -> bool,
    mut visit: impl FnMut(u32, u32),
) {
    let walk = PieceWalk::new(t, pieces, s);
    expand_from_anchor(t, pieces, anchor, walk, seed_filter, &mut visit);
}

/// Seeds `walk` with each piece holding a face of `anchor` that
/// `seed_filter` lets in, once per piece, and runs it to the end.
fn expand_from_anchor<R: Sides>(
    t: &Triangulation,
    pieces: &ConvexPieces,
    anchor: Anchor,
    mut walk: PieceWalk<'_, R>,
    seed_filter: impl Fn(u32) -> bool,
    visit: &mut impl FnMut(u32, u32),
) {
    let mut seeded: Vec<u32> = Vec::new();
    for f in t.anchor_faces(anchor) {
        let p = pieces.piece_of(f);
        if seed_filter(f) && !seeded.contains(&p) {
            seeded.push(p);
            walk.seed(p, visit);
        }
    }
    walk.run(visit);
}

/// The visibility graph over the turning vertices of a domain.
///
/// A node is a turning vertex; where pinch points are closed
/// ([`crate::PinchPoints::Closed`]), a pinch point gets one node per free
/// sector, so that no path crosses it.
#[derive(Clone, Debug)]
pub struct VisibilityGraph {
    /// The graph: node weights are vertex ids, edge weights lengths.
    pub graph: UnGraph<u32, f64>,
    node_of: Vec<Option<NodeIndex>>,
    sector_nodes: std::collections::HashMap<(u32, u32), NodeIndex>,
    split: bool,
    /// Free space in convex pieces, for the expansions from query points.
    pieces: ConvexPieces,
    /// What lets expansions drop windows that can see no turning vertex.
    pruning: WindowPruning,
}

impl VisibilityGraph {
    /// Builds the graph by expansion through the convex pieces from every
    /// turning vertex, keeping only edges that are tangent at both ends.
    pub fn build(domain: &Domain) -> Self {
        let t = domain.triangulation();
        let split = t.pinch_points == crate::PinchPoints::Closed;
        let mut graph = UnGraph::default();
        let mut node_of = vec![None; t.num_vertices()];
        let mut sector_nodes = std::collections::HashMap::new();
        // (vertex, sector or NONE) of each expansion source.
        let mut sources: Vec<(u32, u32)> = Vec::new();
        for v in 0..t.num_vertices() as u32 {
            if !t.turning[v as usize] {
                continue;
            }
            if split && t.pinch[v as usize] {
                let mut ss: Vec<u32> = t
                    .fan_sectors(v)
                    .iter()
                    .copied()
                    .filter(|&s| s != NONE)
                    .collect();
                ss.sort_unstable();
                ss.dedup();
                for s in ss {
                    sector_nodes.insert((v, s), graph.add_node(v));
                    sources.push((v, s));
                }
            } else {
                node_of[v as usize] = Some(graph.add_node(v));
                sources.push((v, NONE));
            }
        }
        let pieces = ConvexPieces::build(t);
        let mut vg = Self {
            graph,
            node_of,
            sector_nodes,
            split,
            pruning: WindowPruning::new(t, &pieces),
            pieces,
        };
        // Per node, the source that last found it (each found once per source).
        let mut seen_from = vec![NONE; vg.graph.node_count()];
        for (u, sector) in sources {
            let pu = t.p(u);
            let Some(nu) = vg.node_for(t, u, first_face(t, u, sector)) else {
                continue;
            };
            let mut found: Vec<(u32, u32)> = Vec::new();
            let filter = |f: u32| sector == NONE || t.sector_at(u, f) == sector;
            // Only turning vertices become nodes, and nodes are numbered in
            // the order of their vertices, so the nodes after u's are at
            // vertices from u on: windows that can see none are dropped.
            let walk = PieceWalk::new(t, &vg.pieces, pu).pruned_by(&vg.pruning, u);
            let mut visit = |w: u32, f: u32| {
                if let Some(nw) = vg.node_for(t, w, f) {
                    if nw.index() > nu.index() && seen_from[nw.index()] != nu.index() as u32 {
                        seen_from[nw.index()] = nu.index() as u32;
                        found.push((w, f));
                    }
                }
            };
            expand_from_anchor(t, &vg.pieces, Anchor::Vertex(u), walk, filter, &mut visit);
            let u_face = first_face(t, u, sector);
            for (w, f) in found {
                let Some(nw) = vg.node_for(t, w, f) else {
                    continue;
                };
                if tangent_at(t, u, u_face, w) && tangent_at(t, w, f, u) {
                    vg.graph.add_edge(nu, nw, (t.p(w) - pu).norm());
                }
            }
        }
        vg
    }

    /// The node of turning vertex `v` as seen from free face `f` (which
    /// decides the sector at a closed pinch point).
    pub(crate) fn node_for(&self, t: &Triangulation, v: u32, f: u32) -> Option<NodeIndex> {
        if self.split && t.pinch[v as usize] {
            self.sector_nodes.get(&(v, t.sector_at(v, f))).copied()
        } else {
            self.node_of[v as usize]
        }
    }

    /// The graph node of vertex `v`, if it is a turning vertex (for a closed
    /// pinch point, its first sector's node).
    pub fn node(&self, v: usize) -> Option<NodeIndex> {
        self.node_of.get(v).copied().flatten().or_else(|| {
            self.sector_nodes
                .iter()
                .filter(|((w, _), _)| *w as usize == v)
                .map(|(_, n)| *n)
                .min()
        })
    }

    /// Number of nodes.
    pub fn num_nodes(&self) -> usize {
        self.graph.node_count()
    }

    /// Number of edges.
    pub fn num_edges(&self) -> usize {
        self.graph.edge_count()
    }

    /// The edges as pairs of points.
    pub fn segments<'a>(&'a self, domain: &'a Domain) -> impl Iterator<Item = (Point, Point)> + 'a {
        let t = domain.triangulation();
        self.graph.edge_indices().filter_map(move |e| {
            let (a, b) = self.graph.edge_endpoints(e)?;
            Some((
                t.vertex(self.graph[a] as usize),
                t.vertex(self.graph[b] as usize),
            ))
        })
    }
}

/// A free face of `v`'s fan in the given sector (any free one for NONE).
fn first_face(t: &Triangulation, v: u32, sector: u32) -> u32 {
    let fan = t.fan(v);
    let sectors = t.fan_sectors(v);
    (0..fan.len())
        .find(|&k| t.is_free(fan[k].face) && (sector == NONE || sectors[k] == sector))
        .map_or(NONE, |k| fan[k].face)
}

/// Whether a taut path may use segment u–w while bending at `u`, in the
/// sector of `u` containing free face `f`: the obstacle wedge at a reflex
/// corner lies on one side of the line. A passable pinch point allows every
/// direction.
pub(crate) fn tangent_at(t: &Triangulation, u: u32, f: u32, w: u32) -> bool {
    tangent_towards(t, u, f, t.p(w))
}

/// As [`tangent_at`], for the segment from `u` to any point `pw`.
pub(crate) fn tangent_towards(t: &Triangulation, u: u32, f: u32, pw: Point) -> bool {
    tangent_by(t, u, f, pw, Plain)
}

/// [`tangent_towards`] with its orientation tests (of `pw` against lines
/// through `u` and another vertex) made by `sides` (exactly, or recorded
/// too).
fn tangent_by(t: &Triangulation, u: u32, f: u32, pw: Point, sides: impl Sides) -> bool {
    let bounds = if t.pinch[u as usize] {
        if t.pinch_points == crate::PinchPoints::Passable {
            return true;
        }
        let s = t.sector_at(u, f);
        if s == NONE {
            return true;
        }
        t.sector_edges(u, s)
    } else {
        // One free sector: its bounds without a search of the fan for `f`
        // (a vertex may have thousands of faces).
        Some(t.sector_bounds[u as usize]).filter(|b| b[0] != NONE)
    };
    let Some([start, end]) = bounds else {
        return true;
    };
    let pu = t.p(u);
    // orient(pw, pu, x) is orient(pu, x, pw): a cyclic turn.
    let a = sides.orient(pu, t.p(start), pw);
    let b = sides.orient(pu, t.p(end), pw);
    !(a == Orientation::Left && b == Orientation::Right
        || a == Orientation::Right && b == Orientation::Left)
}

#[cfg(any(test, feature = "testing"))]
/// The quadratic oracle: all pairs of turning vertices whose segment lies in
/// closed free space (by [`Domain::sight`]) and is tangent at both ends, the
/// edges a visibility graph must connect at no greater length. For tests
/// only: O(n^2) walks. Meant for domains with passable pinch points.
pub fn naive_visibility_edges(domain: &Domain) -> Vec<(usize, usize)> {
    let t = domain.triangulation();
    let nodes: Vec<u32> = (0..t.num_vertices() as u32)
        .filter(|&v| t.turning[v as usize])
        .collect();
    let mut out = Vec::new();
    for (i, &u) in nodes.iter().enumerate() {
        for &w in &nodes[i + 1..] {
            let (fu, fw) = (first_face(t, u, NONE), first_face(t, w, NONE));
            if tangent_at(t, u, fu, w)
                && tangent_at(t, w, fw, u)
                && domain
                    .sight(t.vertex(u as usize), t.vertex(w as usize))
                    .is_visible()
            {
                out.push((u as usize, w as usize));
            }
        }
    }
    out
}

/// Graph nodes visible from `s` (for queries), deduplicated, with their
/// vertex ids, in the order of the nodes. With `tangent_only`, only the
/// nodes at which a taut path from `s` may bend ([`tangent_towards`]): the
/// first turn of a shortest path from `s` is at one of them.
pub(crate) fn visible_nodes(
    g: &VisibilityGraph,
    t: &Triangulation,
    s: Point,
    anchor: Anchor,
    tangent_only: bool,
) -> Vec<(NodeIndex, u32)> {
    let walk = PieceWalk::new(t, &g.pieces, s).pruned_by(&g.pruning, 0);
    walk_nodes(g, t, s, anchor, walk, Plain, tangent_only)
}

/// [`visible_nodes`] by `walk` from `s`, the source's sides tested by
/// `sides` (the walk's own).
/// The nodes an expansion's list has room for before it grows.
const WALK_NODES_CAPACITY: usize = 128;

fn walk_nodes<R: Sides + Copy>(
    g: &VisibilityGraph,
    t: &Triangulation,
    s: Point,
    anchor: Anchor,
    walk: PieceWalk<'_, R>,
    sides: R,
    tangent_only: bool,
) -> Vec<(NodeIndex, u32)> {
    // Room for a gadget tree's expansions without regrowing (a few dozen
    // nodes, each visited from several faces before the deduplication).
    let mut out = Vec::with_capacity(WALK_NODES_CAPACITY);
    let mut visit = |w: u32, f: u32| {
        if t.turning[w as usize] && (!tangent_only || tangent_by(t, w, f, s, sides)) {
            if let Some(n) = g.node_for(t, w, f) {
                out.push((n, w));
            }
        }
    };
    expand_from_anchor(t, &g.pieces, anchor, walk, |_| true, &mut visit);
    out.sort_unstable();
    out.dedup();
    out
}

/// The tangent nodes visible from `s` (as [`visible_nodes`] with
/// `tangent_only`) and, unless `s` is a vertex, the record of every test
/// of `s` that found them ([`SideRecord`]): the expansion and the tangent
/// tests decide everything by the side of `s` of lines through two
/// vertices, so a point for which the record holds gets the same nodes.
/// The record starts with the edges of a free face holding `s` (inside it,
/// or on one of its edges), so that such a point has the same anchor.
pub(crate) fn visible_nodes_recorded(
    g: &VisibilityGraph,
    t: &Triangulation,
    s: Point,
    anchor: Anchor,
) -> (Vec<(NodeIndex, u32)>, Option<SideRecord>) {
    let f = match anchor {
        Anchor::Face(f) => f,
        Anchor::Edge { left, right, .. } => {
            if t.is_free(left) {
                left
            } else {
                right
            }
        }
        Anchor::Vertex(_) => return (visible_nodes(g, t, s, anchor, true), None),
    };
    let record = SideRecord::new();
    // Counterclockwise: a point on the same sides of the three lines is
    // inside the face, or on the same edge's interior.
    let [a, b, c] = t.tri[f as usize].map(|v| t.p(v));
    for (p, q) in [(a, b), (b, c), (c, a)] {
        record.orient(p, q, s);
    }
    let walk = PieceWalk::with_sides(t, &g.pieces, s, &record).cut_by(&g.pruning);
    let out = walk_nodes(g, t, s, anchor, walk, &record, true);
    (out, Some(record))
}

/// Every vertex visible from `s` in closed free space (seen through the
/// interior of triangles), by triangular expansion: the oracle of
/// [`expand_visible`], which crosses convex pieces instead of triangles.
/// Calls `visit` once per visible vertex (possibly more than once for the
/// same vertex).
#[cfg(any(test, feature = "testing"))]
fn expand_visible_by_triangles(
    t: &Triangulation,
    s: Point,
    anchor: Anchor,
    seed_filter: impl Fn(u32) -> bool,
    mut visit: impl FnMut(u32, u32),
) {
    // Stack items: (face h, local index li of x in h, window): h is entered
    // across its edge x→y = (tri[h][li], tri[h][li + 1]).
    let mut stack: Vec<(u32, usize, Window)> = Vec::new();
    let seed_face =
        |f: u32, stack: &mut Vec<(u32, usize, Window)>, visit: &mut dyn FnMut(u32, u32)| {
            if !seed_filter(f) {
                return;
            }
            let tri = t.tri[f as usize];
            for v in tri {
                visit(v, f);
            }
            for i in 0..3 {
                let (y, x) = (tri[i], tri[(i + 1) % 3]);
                let (py, px) = (t.p(y), t.p(x));
                // Only edges that s looks across (s strictly on the face's side).
                if orient(py, px, s) == Orientation::Left {
                    let g = t.adj[f as usize][i];
                    if t.is_free(g) {
                        stack.push((
                            g,
                            t.local(g, x),
                            Window {
                                right: py,
                                left: px,
                            },
                        ));
                    }
                }
            }
        };
    match anchor {
        Anchor::Face(f) => seed_face(f, &mut stack, &mut visit),
        Anchor::Edge { left, right, .. } => {
            for f in [left, right] {
                if t.is_free(f) {
                    seed_face(f, &mut stack, &mut visit);
                }
            }
        }
        Anchor::Vertex(v) => {
            for e in t.fan(v) {
                if t.is_free(e.face) {
                    seed_face(e.face, &mut stack, &mut visit);
                }
            }
        }
    }
    while let Some((h, li, w)) = stack.pop() {
        let tri = t.tri[h as usize];
        let (x, c) = (tri[li], tri[(li + 2) % 3]);
        let pc = t.p(c);
        let o_r = orient(s, w.right, pc);
        let o_l = orient(s, w.left, pc);
        if o_r != Orientation::Right && o_l != Orientation::Left {
            visit(c, h);
        }
        // Left sub-edge: across c→x (local li + 2); right sub-edge: across y→c (local li + 1).
        let mut push = |edge: usize, from: u32, win: Window| {
            let g = t.adj[h as usize][edge];
            if t.is_free(g) {
                stack.push((g, t.local(g, from), win));
            }
        };
        if o_r == Orientation::Left && o_l == Orientation::Right {
            push(
                (li + 2) % 3,
                x,
                Window {
                    right: pc,
                    left: w.left,
                },
            );
            push(
                (li + 1) % 3,
                c,
                Window {
                    right: w.right,
                    left: pc,
                },
            );
        } else if o_r != Orientation::Left {
            push((li + 2) % 3, x, w);
        } else {
            push((li + 1) % 3, c, w);
        }
    }
}

/// The vertices visible from `p` (sorted, without repeats) found two ways:
/// by the expansion through convex pieces the visibility graph uses, and by
/// the triangle-by-triangle expansion it replaced. For tests, which demand
/// that they agree; None for a point outside free space.
#[cfg(any(test, feature = "testing"))]
pub fn visible_vertices_two_ways(domain: &Domain, p: Point) -> Option<(Vec<usize>, Vec<usize>)> {
    let t = domain.triangulation();
    let anchor = t.anchor(p).ok()?;
    let pieces = ConvexPieces::build(t);
    let mut by_pieces = Vec::new();
    expand_visible(
        t,
        &pieces,
        p,
        anchor,
        |_| true,
        |v, _| by_pieces.push(v as usize),
    );
    let mut by_triangles = Vec::new();
    expand_visible_by_triangles(t, p, anchor, |_| true, |v, _| by_triangles.push(v as usize));
    for list in [&mut by_pieces, &mut by_triangles] {
        list.sort_unstable();
        list.dedup();
    }
    Some((by_pieces, by_triangles))
}

/// The turning vertices with id at least `min_id` visible from `p`
/// (sorted, without repeats) found two ways: by the expansion through
/// convex pieces that drops windows seeing none of them, asking as early as
/// it can ([`WindowPruning`]), and by triangular expansion. For tests,
/// which demand that they agree; None for a point outside free space.
#[cfg(any(test, feature = "testing"))]
pub fn visible_turning_vertices_pruned(
    domain: &Domain,
    p: Point,
    min_id: usize,
) -> Option<(Vec<usize>, Vec<usize>)> {
    let t = domain.triangulation();
    let anchor = t.anchor(p).ok()?;
    let pieces = ConvexPieces::build(t);
    let pruning = WindowPruning::new(t, &pieces).eager();
    let matters = |v: u32| t.turning[v as usize] && v as usize >= min_id;
    let mut pruned = Vec::new();
    let walk = PieceWalk::new(t, &pieces, p).pruned_by(&pruning, min_id as u32);
    let mut visit = |v: u32, _| {
        if matters(v) {
            pruned.push(v as usize);
        }
    };
    expand_from_anchor(t, &pieces, anchor, walk, |_| true, &mut visit);
    let mut by_triangles = Vec::new();
    expand_visible_by_triangles(
        t,
        p,
        anchor,
        |_| true,
        |v, _| {
            if matters(v) {
                by_triangles.push(v as usize);
            }
        },
    );
    for list in [&mut pruned, &mut by_triangles] {
        list.sort_unstable();
        list.dedup();
    }
    Some((pruned, by_triangles))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::room_with_squares;

    /// The graph's edges, as pairs of vertices, are the brute-force ones.
    fn assert_graph_is_naive(domain: &Domain) {
        let g = VisibilityGraph::build(domain);
        let mut edges: Vec<(usize, usize)> = g
            .graph
            .edge_indices()
            .map(|e| {
                let (a, b) = g.graph.edge_endpoints(e).unwrap();
                let (u, w) = (g.graph[a] as usize, g.graph[b] as usize);
                (u.min(w), u.max(w))
            })
            .collect();
        edges.sort_unstable();
        let mut naive = naive_visibility_edges(domain);
        naive.sort_unstable();
        assert_eq!(edges, naive);
    }

    /// Where windows leave a ring of squares through its gaps and see
    /// nothing more (most of all in a square frame, whose corners fan out to
    /// the ring in thin triangles), the graph built with those windows
    /// dropped keeps every edge.
    #[test]
    fn dropping_windows_that_see_nothing_keeps_every_edge_of_a_ring() {
        for frame in [crate::seeded::Frame::Square, crate::seeded::Frame::Round] {
            for n in [40, 200] {
                assert_graph_is_naive(&crate::seeded::squares_on_circle(n, frame).unwrap());
            }
        }
        assert_graph_is_naive(&crate::seeded::octagon_field(300, 3).unwrap());
    }

    /// The nodes of `visible_nodes_recorded` at `s'` whenever the record
    /// taken at `s` holds there, along a walk in small steps.
    fn check_walk(domain: &Domain, from: Point, to: Point, steps: u32) -> (usize, usize) {
        let t = domain.triangulation();
        let g = VisibilityGraph::build(domain);
        let (mut held, mut failed) = (0, 0);
        // The last point's nodes, record and anchor.
        type Last = (Vec<(NodeIndex, u32)>, SideRecord, Anchor);
        let mut last: Option<Last> = None;
        for k in 0..=steps {
            let s = from + (to - from) * (f64::from(k) / f64::from(steps));
            let Ok(anchor) = t.anchor(s) else {
                last = None;
                continue;
            };
            let (nodes, record) = visible_nodes_recorded(&g, t, s, anchor);
            assert_eq!(nodes, visible_nodes(&g, t, s, anchor, true));
            if let Some((old, old_record, old_anchor)) = &last {
                if old_record.holds_for(s) {
                    held += 1;
                    assert_eq!(&nodes, old, "step {k} at {s:?}");
                    assert_eq!(anchor, *old_anchor, "step {k} at {s:?}");
                } else {
                    failed += 1;
                }
            }
            last = record.map(|r| (nodes, r, anchor));
        }
        (held, failed)
    }

    #[test]
    fn a_recorded_expansion_that_holds_finds_the_same_nodes() {
        // Squares of several sizes: along the walk, lines through their
        // corners cut the view again and again.
        let holes: Vec<(u8, u8, f64)> = (0..4u8)
            .flat_map(|i| (0..4u8).map(move |j| (i, j, 0.5 + 0.7 * f64::from((i + 2 * j) % 4))))
            .collect();
        let d = room_with_squares(&holes);
        let (held, failed) = check_walk(&d, Point::new(0.3, 0.4), Point::new(19.6, 18.9), 4000);
        assert!(held > 1000 && failed > 50, "held {held}, failed {failed}");
        // Along a line through a corridor between squares' edges, grazing
        // their corners: points on the lines the expansion tests.
        let (held, failed) = check_walk(&d, Point::new(0.5, 1.0), Point::new(19.5, 1.0), 2000);
        assert!(held > 100 && failed > 0, "held {held}, failed {failed}");
    }

    proptest::proptest! {
        /// Two points inside one free triangle are in sight without a
        /// walk: the walk says so too (clear, no wall).
        #[test]
        fn two_points_inside_one_free_triangle_see_each_other_as_the_walk_finds(
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..3.5), 1..10),
            face in 0.0f64..1.0,
            weights in proptest::collection::vec((0.01f64..1.0, 0.01f64..1.0, 0.01f64..1.0), 2),
        ) {
            let d = room_with_squares(&holes);
            let t = d.triangulation();
            let free: Vec<u32> = (1..t.tri.len() as u32).filter(|&f| t.is_free(f)).collect();
            let f = free[((face * free.len() as f64) as usize).min(free.len() - 1)];
            let [u, v, w] = t.tri[f as usize].map(|x| t.p(x));
            let [a, b] = [weights[0], weights[1]].map(|(x, y, z)| {
                let s = x + y + z;
                Point::new((u.x * x + v.x * y + w.x * z) / s, (u.y * x + v.y * y + w.y * z) / s)
            });
            let (Ok(fa), Ok(fb)) = (t.anchor(a), t.anchor(b)) else {
                return Ok(());
            };
            if fa == Anchor::Face(f) && fb == Anchor::Face(f) {
                proptest::prop_assert_eq!(segment_sight_walled(t, (a, fa), (b, fb)), (Sight::Clear, None));
                proptest::prop_assert_eq!(walked_sight(t, (a, fa), (b, fb)), (Sight::Clear, None));
            }
        }

        /// A segment blocked where it crosses an edge into a face that is
        /// not free names that edge, a wall: every segment that crosses it
        /// properly is blocked too.
        #[test]
        fn a_segment_crossing_a_wall_found_by_a_blocked_walk_is_blocked(
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..3.5), 1..10),
            ends in proptest::collection::vec((0.1f64..19.9, 0.1f64..19.9), 2),
            others in proptest::collection::vec(
                (0.0f64..1.0, 0.0f64..std::f64::consts::TAU, -3.0f64..1.0, -3.0f64..1.0),
                40,
            ),
        ) {
            let d = room_with_squares(&holes);
            let t = d.triangulation();
            let [a, b] = [ends[0], ends[1]].map(|(x, y)| Point::new(x, y));
            let (Ok(fa), Ok(fb)) = (t.anchor(a), t.anchor(b)) else {
                return Ok(());
            };
            let (sight, wall) = segment_sight_walled(t, (a, fa), (b, fb));
            proptest::prop_assert_eq!(sight, segment_sight(t, a, b));
            if let Some(wall) = wall {
                proptest::prop_assert_eq!(sight, Sight::Blocked);
                proptest::prop_assert!(crosses_wall(t, a, b, wall));
                // Segments through points of the wall, at all angles.
                let (pu, pw) = (t.p(wall[0]), t.p(wall[1]));
                for (at, angle, l0, l1) in others {
                    let m = pu + (pw - pu) * at;
                    let dir = nalgebra::Vector2::new(angle.cos(), angle.sin());
                    let (c, e) = (m + dir * 10f64.powf(l0), m - dir * 10f64.powf(l1));
                    if crosses_wall(t, c, e, wall) {
                        proptest::prop_assert_eq!(segment_sight(t, c, e), Sight::Blocked);
                    }
                }
            }
        }

        /// A record taken at one point and holding at another means the
        /// same visible tangent nodes and the same anchor there.
        #[test]
        fn a_record_that_holds_elsewhere_means_the_same_nodes(
            holes in proptest::collection::vec((0u8..4, 0u8..4, 0.5f64..3.5), 1..10),
            (x, y) in (0.1f64..19.9, 0.1f64..19.9),
            (angle, scale) in (0.0f64..std::f64::consts::TAU, -6.0f64..0.5),
        ) {
            let d = room_with_squares(&holes);
            let t = d.triangulation();
            let g = VisibilityGraph::build(&d);
            let s = Point::new(x, y);
            let step = 10f64.powf(scale);
            let s2 = s + nalgebra::Vector2::new(angle.cos(), angle.sin()) * step;
            if let (Ok(a), Ok(a2)) = (t.anchor(s), t.anchor(s2)) {
                let (nodes, record) = visible_nodes_recorded(&g, t, s, a);
                if let Some(record) = record {
                    if record.holds_for(s2) {
                        proptest::prop_assert_eq!(a2, a);
                        proptest::prop_assert_eq!(visible_nodes(&g, t, s2, a2, true), nodes);
                    }
                }
            }
        }
    }
}
