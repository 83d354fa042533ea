//! The fast engine: a Polyanya-style interval search over the triangulation.
//!
//! A search node is a *root* (the start or a turning vertex, with the
//! length `g` of the best known path to it) and an interval of a triangle
//! edge that the root sees, beyond which lies the triangle to expand. The
//! interval is not stored as constructed points: it is the edge clipped by a
//! window of two rays from the root, each ray a line through two input
//! points. Every decision (which edges the window reaches, which vertex
//! splits it, whether an interval ends exactly at a vertex where the path
//! may turn) is therefore an exact orientation test on input points; only
//! the A* priorities use floating-point interval endpoints.
//!
//! Successors of a node (Cui, Harabor and Grastien, "Compromise-free
//! Pathfinding on a Navigation Mesh", IJCAI 2017), in triangle terms:
//! * observable: the window projected through the triangle onto its other
//!   two edges (split at the third vertex if the window contains it);
//! * non-observable: where the interval ends exactly at a turning vertex
//!   `y`, the region behind `y` (beyond the extension of the ray root→y,
//!   up to the obstacle at `y`) is searched from `y` as a new root with
//!   `g + |root y|`; at a pinch point the other free sectors are searched
//!   from `y` too.
//!
//! The search never consults the visibility graph.

use super::{
    anchor_endpoint, kept_length, Endpoint, FxMap, MinKey, Path, QueryError, ShortestPathEngine,
};
use crate::predicates::{orient, Orientation};
use crate::triangulation::{Anchor, FanEntry, Triangulation, NONE};
use crate::{Domain, Point};
use std::collections::BinaryHeap;
use std::sync::Arc;

/// Relative tolerance of root-level pruning: a vertex reached as a root
/// with `g` larger than its best known `g` by more than this fraction is not
/// expanded again. Paths of mathematically equal length (common on grid
/// maps) may differ in their last bits; this keeps both. A search-order
/// tolerance only: no geometric decision depends on it.
pub const ROOT_PRUNE_TOLERANCE: f64 = 1e-12;

/// Below this many targets, [`ShortestPathEngine::distances_from`] runs one
/// goal-directed search per target; from it on, one exploration serves all
/// (measured on a 10k-vertex random domain, one exploration costs about as
/// much as 300 single queries; the crossover depends on the domain).
pub const ONE_TO_MANY_MIN_TARGETS: usize = 300;

/// A ray of a window: the line through `a` and `b`, directed a→b outward
/// from the root (the root lies on it).
#[derive(Clone, Copy, Debug)]
struct Ray {
    a: Point,
    b: Point,
}

impl Ray {
    #[inline]
    fn side(&self, p: Point) -> Orientation {
        orient(self.a, self.b, p)
    }
}

#[derive(Clone, Copy, Debug)]
struct Node {
    root: u32,
    /// The free face the interval was seen through; the interval lies on
    /// its local edge `li`, which runs from y to x (so x→y has the face
    /// beyond on its left; x is the left end as seen from the root).
    from: u32,
    li: u8,
    /// The interval's left end is exactly x / right end exactly y.
    left_at_x: bool,
    right_at_y: bool,
    /// The face beyond is not free: the node only turns at its ends.
    wall: bool,
    /// Bit 1: the corner at y was already visited for this root and side
    /// (by the node this one continues); bit 2: likewise for x.
    seen: u8,
    right: Ray,
    left: Ray,
}

#[derive(Clone, Copy, Debug)]
struct Root {
    p: Point,
    vertex: u32,
    parent: u32,
    g: f64,
}

/// What a search does with a face reached from a root through a window.
trait Sink {
    /// Called when `face` is reached from `root` with all points in the
    /// closed window visible (`window` None: the whole face is visible).
    fn reach(
        &mut self,
        t: &Triangulation,
        face: u32,
        root: u32,
        roots: &[Root],
        window: Option<(Ray, Ray)>,
    );
    /// Lower bound on the total cost of anything reached through an interval.
    fn heuristic(&self, root: Point, left: Point, right: Point) -> f64;
    /// Whether the search may stop before popping an entry of priority `f`.
    fn done(&mut self, f: f64) -> bool;
}

/// Shortest paths by a Polyanya-style interval search over the
/// triangulation (see the module documentation).
#[derive(Debug, Clone)]
pub struct MeshEngine {
    domain: Arc<Domain>,
}

impl MeshEngine {
    /// An engine over the domain's triangulation (no further preprocessing).
    pub fn new(domain: Arc<Domain>) -> Self {
        Self { domain }
    }
}

/// The search's containers, kept per thread between queries so that a
/// query allocates nothing once warm (they are cleared, capacity kept).
#[derive(Default)]
struct Scratch {
    roots: Vec<Root>,
    nodes: Vec<Node>,
    heap: BinaryHeap<MinKey>,
    best_g: BestG,
    /// The dead-end faces the search may enter: those whose subtree holds
    /// a goal or target (see `Search::want`).
    wanted: Marks,
    opened: FxMap<(u32, u32), f64>,
    corners_seen:
        std::collections::HashSet<(u32, u32, bool), std::hash::BuildHasherDefault<super::FxHasher>>,
    /// The fan faces a corner rotates through (see `Search::corner`).
    rotation: Vec<(usize, bool)>,
    /// Wall nodes waiting for their corners (see `Search::push_node`).
    walls: Vec<Node>,
    /// A found path's waypoints, for a distance summed without a `Path`.
    waypoints: Vec<Point>,
}

/// Marks over vertices or faces for the current query, in a flat array of
/// stamps: an entry is marked only where its stamp is the query's
/// generation, so a new query starts without clearing anything.
#[derive(Default)]
pub(super) struct Marks {
    stamp: Vec<u32>,
    generation: u32,
}

impl Marks {
    /// Starts a query over `n` entries, none marked.
    pub(super) fn start(&mut self, n: usize) {
        if self.stamp.len() < n {
            self.stamp.resize(n, 0);
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.fill(0);
            self.generation = 1;
        }
    }

    /// Whether entry `i` is marked in this query.
    #[inline]
    pub(super) fn is_marked(&self, i: u32) -> bool {
        self.stamp[i as usize] == self.generation
    }

    /// Marks entry `i`; false if it was marked already.
    #[inline]
    pub(super) fn mark(&mut self, i: u32) -> bool {
        let fresh = !self.is_marked(i);
        self.stamp[i as usize] = self.generation;
        fresh
    }
}

/// The best known length to each vertex in the current query, indexed by
/// vertex (an entry counts where it is marked).
#[derive(Default)]
struct BestG {
    g: Vec<f64>,
    known: Marks,
}

impl BestG {
    /// Starts a query over `n` vertices: every entry unknown (infinite).
    fn start(&mut self, n: usize) {
        if self.g.len() < n {
            self.g.resize(n, f64::INFINITY);
        }
        self.known.start(n);
    }

    /// The best known length to `v` (infinite if none).
    #[inline]
    fn get(&self, v: u32) -> f64 {
        if self.known.is_marked(v) {
            self.g[v as usize]
        } else {
            f64::INFINITY
        }
    }

    /// Records a path of length `g` to `v` if it is shorter.
    #[inline]
    fn lower(&mut self, v: u32, g: f64) {
        if g < self.get(v) {
            self.g[v as usize] = g;
            self.known.mark(v);
        }
    }
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

impl Scratch {
    /// Empties the containers, keeping their capacity (the stamped marks
    /// start anew in `Search::new`).
    fn clear(&mut self) {
        self.roots.clear();
        self.nodes.clear();
        self.heap.clear();
        self.opened.clear();
        self.corners_seen.clear();
        self.rotation.clear();
        self.walls.clear();
        self.waypoints.clear();
    }
}

/// Runs `f` on the thread's scratch, cleared first (so a search that
/// unwound mid-way leaves nothing behind): one access to the thread-local
/// per query, which in a shared library (the Python package) is a call. A
/// search nested in another on the same thread gets fresh containers.
fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut s) => {
            s.clear();
            f(&mut s)
        }
        Err(_) => f(&mut Scratch::default()),
    })
}

/// One query's search. Its small steps (an interval and its priority, a
/// face reached, a corner's quick tests and its extension, a new root, a
/// push from a window's rays) are marked `#[inline(always)]`: left to
/// itself the compiler kept them out of line in the expansion of every
/// sink, and the calls cost 12 % of a query's instructions on the public
/// maps (callgrind, 200 seeded queries on brc202d, 900, aurora and 6000:
/// the same lengths to the bit). `push_node` and `whole_face` stay out of
/// line: inlined, they cost more.
struct Search<'a> {
    t: &'a Triangulation,
    /// The containers: the thread's scratch, for the query.
    s: &'a mut Scratch,
    expanded: usize,
}

impl<'a> Search<'a> {
    fn new(t: &'a Triangulation, s: &'a mut Scratch, start: Point, start_vertex: u32) -> Self {
        s.best_g.start(t.num_vertices());
        s.wanted.start(t.tri.len());
        s.roots.push(Root {
            p: start,
            vertex: start_vertex,
            parent: NONE,
            g: 0.0,
        });
        if start_vertex != NONE {
            s.best_g.lower(start_vertex, 0.0);
        }
        Self { t, s, expanded: 0 }
    }

    /// Lets the search enter the dead ends that lead to a goal or target in
    /// free face `f`: `f` and every face on its way out (`exit`).
    fn want(&mut self, mut f: u32) {
        while f != NONE && self.s.wanted.mark(f) {
            f = self.t.exit[f as usize];
        }
    }

    /// The ends x (left) and y (right) of a node's edge.
    #[inline]
    fn ends(&self, n: &Node) -> (u32, u32) {
        let tri = self.t.records[n.from as usize].v;
        (tri[(n.li as usize + 1) % 3], tri[n.li as usize])
    }

    #[inline(always)]
    fn interval(&self, n: &Node) -> (Point, Point) {
        let (x, y) = self.ends(n);
        let (px, py) = (self.t.p(x), self.t.p(y));
        let l = if n.left_at_x {
            px
        } else {
            clip(n.left, px, py)
        };
        let r = if n.right_at_y {
            py
        } else {
            clip(n.right, px, py)
        };
        (l, r)
    }

    /// Pushes the node for the local edge `li` of free face `from`, seen from
    /// `root` through the window; a wall node when the face beyond is not free.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn push(
        &mut self,
        root: u32,
        from: u32,
        li: usize,
        left_at_x: bool,
        right_at_y: bool,
        right: Ray,
        left: Ray,
        sink: &impl Sink,
    ) {
        if let Some(n) = self.make_node(root, from, li, left_at_x, right_at_y, right, left, 0) {
            self.push_node(n, sink);
        }
    }

    /// The node for the local edge `li` of free face `from`, or None for a
    /// wall whose ends are not vertices (nothing to do there).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn make_node(
        &self,
        root: u32,
        from: u32,
        li: usize,
        left_at_x: bool,
        right_at_y: bool,
        right: Ray,
        left: Ray,
        seen: u8,
    ) -> Option<Node> {
        let beyond = self.t.records[from as usize].adj[li];
        let b = &self.t.records[beyond as usize];
        // Into a dead end with no goal behind it: only the ends may turn.
        let wall = !b.free || (b.exit == from && !self.s.wanted.is_marked(beyond));
        if wall && !(left_at_x || right_at_y) {
            return None;
        }
        Some(Node {
            root,
            from,
            li: li as u8,
            left_at_x,
            right_at_y,
            wall,
            seen,
            right,
            left,
        })
    }

    /// Queues a node. A wall node only turns at its ends (`corner`), which
    /// costs the same whenever it happens, and nearly every node pushed is
    /// popped before the search ends: so a wall node skips the heap and
    /// its priority and waits on a stack that `run` empties before each
    /// pop (the search still ends only when the heap's least priority
    /// reaches the best length, with no wall waiting).
    fn push_node(&mut self, n: Node, sink: &impl Sink) {
        if n.wall {
            self.s.walls.push(n);
            return;
        }
        let (l, r) = self.interval(&n);
        let rt = self.s.roots[n.root as usize];
        let f = rt.g + sink.heuristic(rt.p, l, r);
        self.s.nodes.push(n);
        self.s
            .heap
            .push(MinKey::new(f, (self.s.nodes.len() - 1) as u32));
    }

    /// Makes the whole face `f` (counterclockwise `(v, a, b)` around root
    /// vertex or start `v`'s position `pv`) visible from `root`: reports it
    /// and pushes the node across its edge a→b.
    fn whole_face(&mut self, root: u32, f: u32, a: u32, b: u32, sink: &mut impl Sink) {
        let pv = self.s.roots[root as usize].p;
        sink.reach(self.t, f, root, &self.s.roots, None);
        let li = self.t.local(f, a);
        let (pa, pb) = (self.t.p(a), self.t.p(b));
        self.push(
            root,
            f,
            li,
            true,
            true,
            Ray { a: pv, b: pa },
            Ray { a: pv, b: pb },
            sink,
        );
    }

    /// Seeds the search from the start's anchor.
    fn seed(&mut self, anchor: Anchor, sink: &mut impl Sink) {
        let s = self.s.roots[0].p;
        for f in self.t.anchor_faces(anchor) {
            sink.reach(self.t, f, 0, &self.s.roots, None);
            let tri = self.t.tri[f as usize];
            for i in 0..3 {
                let (y, x) = (tri[i], tri[(i + 1) % 3]);
                let (py, px) = (self.t.p(y), self.t.p(x));
                if orient(py, px, s) == Orientation::Left {
                    self.push(
                        0,
                        f,
                        i,
                        true,
                        true,
                        Ray { a: s, b: py },
                        Ray { a: s, b: px },
                        sink,
                    );
                }
            }
        }
    }

    fn run(&mut self, sink: &mut impl Sink) {
        loop {
            while let Some(n) = self.s.walls.pop() {
                if !self.stale(&n) {
                    self.expanded += 1;
                    self.expand(n, sink);
                }
            }
            let Some(key) = self.s.heap.pop() else {
                return;
            };
            let (f, idx) = (key.priority(), key.id());
            if sink.done(f) {
                return;
            }
            let n = self.s.nodes[idx as usize];
            if !self.stale(&n) {
                self.expanded += 1;
                self.expand(n, sink);
            }
        }
    }

    /// Whether the node's root vertex has since been reached by a shorter
    /// path (beyond [`ROOT_PRUNE_TOLERANCE`]): then the node is skipped.
    #[inline]
    fn stale(&self, n: &Node) -> bool {
        let root = self.s.roots[n.root as usize];
        root.vertex != NONE
            && root.g > self.s.best_g.get(root.vertex) * (1.0 + ROOT_PRUNE_TOLERANCE)
    }

    /// Expands a node; a chain of single successors (a window passing
    /// through triangles without splitting) is followed at once, without the
    /// heap: Polyanya's intermediate-node rule.
    fn expand(&mut self, mut n: Node, sink: &mut impl Sink) {
        let t = self.t;
        loop {
            let (x, y) = self.ends(&n);
            if n.right_at_y && n.seen & 1 == 0 {
                self.corner(n.root, y, n.from, true, sink);
            }
            if n.left_at_x && n.seen & 2 == 0 {
                self.corner(n.root, x, n.from, false, sink);
            }
            if n.wall {
                return;
            }
            let seen = n.seen | u8::from(n.right_at_y) | (u8::from(n.left_at_x) << 1);
            let h = t.records[n.from as usize].adj[n.li as usize];
            let rh = &t.records[h as usize];
            let li = rh.local(x);
            let c = rh.v[(li + 2) % 3];
            let pc = t.p(c);
            sink.reach(t, h, n.root, &self.s.roots, Some((n.right, n.left)));
            let o_r = n.right.side(pc);
            let o_l = n.left.side(pc);
            // Observable successors: the left sub-edge c→x is h's local edge
            // li + 2 (its left end is still x), the right sub-edge y→c its
            // local edge li + 1 (its right end is still y).
            let (el, er) = ((li + 2) % 3, (li + 1) % 3);
            let next = if o_r == Orientation::Left && o_l == Orientation::Right {
                let ray_c = Ray {
                    a: self.s.roots[n.root as usize].p,
                    b: pc,
                };
                let a = self.make_node(n.root, h, el, n.left_at_x, true, ray_c, n.left, seen & 2);
                let b = self.make_node(n.root, h, er, true, n.right_at_y, n.right, ray_c, seen & 1);
                for m in [a, b].into_iter().flatten() {
                    self.push_node(m, sink);
                }
                None
            } else if o_r != Orientation::Left {
                let at = o_r == Orientation::Collinear;
                self.make_node(n.root, h, el, n.left_at_x, at, n.right, n.left, seen & 2)
            } else {
                let at = o_l == Orientation::Collinear;
                self.make_node(n.root, h, er, at, n.right_at_y, n.right, n.left, seen & 1)
            };
            match next {
                Some(m) => n = m,
                None => return,
            }
        }
    }

    /// Whether a root at vertex `v` with length `g` is pruned: `v` was
    /// reached shorter (beyond [`ROOT_PRUNE_TOLERANCE`]).
    #[inline]
    fn pruned(&self, v: u32, g: f64) -> bool {
        g > self.s.best_g.get(v) * (1.0 + ROOT_PRUNE_TOLERANCE)
    }

    /// A new root at vertex `v` reached from `parent` with length `g`;
    /// None if pruned.
    #[inline(always)]
    fn new_root(&mut self, parent: u32, v: u32, g: f64) -> Option<u32> {
        if self.pruned(v, g) {
            return None;
        }
        self.s.best_g.lower(v, g);
        self.s.roots.push(Root {
            p: self.t.p(v),
            vertex: v,
            parent,
            g,
        });
        Some((self.s.roots.len() - 1) as u32)
    }

    /// The root sees turning vertex `v` at the right (`right`) or left end of
    /// an interval lying in face `from`. Searches, from `v` as a new root,
    /// the region hidden behind `v`: in `v`'s sector containing `from`, from
    /// the extension of the ray root→v around to the obstacle (clockwise for
    /// a right end, counterclockwise for a left end); and at a pinch point
    /// every other free sector.
    #[inline(always)]
    fn corner(&mut self, root: u32, v: u32, from: u32, right: bool, sink: &mut impl Sink) {
        let t = self.t;
        if !t.turning[v as usize] || self.s.roots[root as usize].vertex == v {
            return;
        }
        // Quick test for a reflex corner with one sector starting at b0 and
        // ending at b1: turning right at v is taut iff b0 lies strictly right
        // of the line root→v, turning left iff b1 lies strictly left.
        let [b0, b1] = t.sector_bounds[v as usize];
        let (pr, pv) = (self.s.roots[root as usize], t.p(v));
        if b0 != NONE {
            let taut = if right {
                orient(pr.p, pv, t.p(b0)) == Orientation::Right
            } else {
                orient(pr.p, pv, t.p(b1)) == Orientation::Left
            };
            if !taut {
                return;
            }
        }
        // The length of a path turning at v. Where v is no pinch point, a
        // turn there does something only from a new root at v, which
        // `new_root` would prune: test that first.
        let g = pr.g + (pv - pr.p).norm();
        if !t.pinch[v as usize] && self.pruned(v, g) {
            return;
        }
        self.turn(root, v, g, from, right, sink);
    }

    /// The part of [`Self::corner`] past its quick tests (kept out of line:
    /// most corners stop at those), for a turn at `v` of length `g`.
    #[inline(never)]
    fn turn(&mut self, root: u32, v: u32, g: f64, from: u32, right: bool, sink: &mut impl Sink) {
        let t = self.t;
        if !self.s.corners_seen.insert((root, v, right)) {
            return;
        }
        let fan = t.fan(v);
        let sectors = t.fan_sectors(v);
        let m = fan.len();
        let Some(k_from) = fan.iter().position(|e| e.face == from) else {
            return;
        };
        let arrival = sectors[k_from];
        let rp = self.s.roots[root as usize].p;
        let pv = t.p(v);
        let side = |w: u32| orient(rp, pv, t.p(w));
        // Where the search for the extension starts (any start finds the
        // same): at a corner with one sector, from the sector's bound on the
        // turn's side (the faces between the extension and that bound are
        // the rotation's, one or two as a rule), turning towards the
        // extension.
        let [b0, b1] = t.sector_bounds[v as usize];
        let bound = |b: u32| fan.iter().position(|e| e.target == b);
        let (first, cw) = match (b0 != NONE, right) {
            (true, true) => (bound(b0).unwrap_or(k_from), false),
            (true, false) => (bound(b1).map_or(k_from, |k| (k + m - 1) % m), true),
            (false, _) => (k_from, false),
        };
        let (ext_face, ext_edge) = extension(t, fan, rp, pv, first, cw);
        let mut new_root: Option<u32> = None;
        let ext = Ray { a: rp, b: pv };
        let in_arrival = |k: usize| sectors[k] == arrival && sectors[k] != NONE;
        let start = match (ext_face, ext_edge) {
            (Some(k), _) if in_arrival(k) => Some((k, true)),
            (_, Some(k)) => Some((k, false)),
            _ => None,
        };
        if let Some((k, partial)) = start {
            // Faces to rotate through, the first one possibly partial. The
            // turn is taut only if the rotation meets the obstacle at v
            // before it reaches the half-plane behind the ray (where r sees
            // past v itself): `tight`.
            let mut faces = std::mem::take(&mut self.s.rotation);
            let mut tight = false;
            let step = |j: usize| if right { (j + m - 1) % m } else { (j + 1) % m };
            // The far bounding out-edge of fan face j in the rotation direction.
            let far = |j: usize| {
                if right {
                    fan[j].target
                } else {
                    fan[(j + 1) % m].target
                }
            };
            let ahead = if right {
                Orientation::Right
            } else {
                Orientation::Left
            };
            let mut j = if partial {
                faces.push((k, true));
                step(k)
            } else if right {
                (k + m - 1) % m
            } else {
                k
            };
            for _ in 0..m {
                if !in_arrival(j) {
                    tight = true;
                    break;
                }
                faces.push((j, false));
                if side(far(j)) != ahead {
                    break;
                }
                j = step(j);
            }
            if !tight {
                faces.clear();
            }
            if !faces.is_empty() {
                new_root = self.new_root(root, v, g);
            }
            // Pruned: v is reached shorter from elsewhere, nothing to do here.
            let pruned = !faces.is_empty() && new_root.is_none();
            if let Some(r) = new_root {
                for &(j, part) in &faces {
                    let f = fan[j].face;
                    let (a, b) = (fan[j].target, fan[(j + 1) % m].target);
                    if part {
                        let li = t.local(f, a);
                        let (pa, pb) = (t.p(a), t.p(b));
                        if right {
                            let win = (Ray { a: pv, b: pa }, ext);
                            sink.reach(t, f, r, &self.s.roots, Some(win));
                            self.push(r, f, li, false, true, win.0, win.1, sink);
                        } else {
                            let win = (ext, Ray { a: pv, b: pb });
                            sink.reach(t, f, r, &self.s.roots, Some(win));
                            self.push(r, f, li, true, false, win.0, win.1, sink);
                        }
                    } else {
                        self.whole_face(r, f, a, b, sink);
                    }
                }
            }
            faces.clear();
            self.s.rotation = faces;
            if pruned {
                return;
            }
        }
        if t.pinch[v as usize] && t.pinch_points == crate::PinchPoints::Passable {
            if let Some(&old) = self.s.opened.get(&(v, arrival)) {
                if g >= old * (1.0 - ROOT_PRUNE_TOLERANCE) {
                    return;
                }
            }
            self.s.opened.insert((v, arrival), g);
            let r = match new_root {
                Some(r) => r,
                None => match self.new_root(root, v, g) {
                    Some(r) => r,
                    None => return,
                },
            };
            for j in 0..m {
                if sectors[j] == arrival || sectors[j] == NONE {
                    continue;
                }
                self.whole_face(r, fan[j].face, fan[j].target, fan[(j + 1) % m].target, sink);
            }
        }
    }
}

/// Where the extension of the ray `rp`→`pv` leaves vertex `v` (at `pv`,
/// with counterclockwise fan `fan`): strictly inside the wedge of fan face
/// `k` (from out-edge `k` to out-edge `k + 1`), or along out-edge `k`.
/// Exactly one wedge or out-edge holds it (going counterclockwise, the
/// out-edges pass from the line's right to its left only across the
/// extension), so a search from any wedge `first`, either way round (`cw`:
/// clockwise), finds the same one; each step tests one new out-edge.
#[inline(always)]
fn extension(
    t: &Triangulation,
    fan: &[FanEntry],
    rp: Point,
    pv: Point,
    first: usize,
    cw: bool,
) -> (Option<usize>, Option<usize>) {
    let m = fan.len();
    let side = |k: usize| orient(rp, pv, t.p(fan[k].target));
    let next = |k: usize| if k + 1 == m { 0 } else { k + 1 };
    let (mut k, mut s_k, mut s_next) = (first, side(first), side(next(first)));
    for _ in 0..m {
        if s_k == Orientation::Collinear
            && crate::predicates::collinear_beyond(rp, pv, t.p(fan[k].target))
        {
            return (None, Some(k));
        }
        if s_k == Orientation::Right && s_next == Orientation::Left {
            return (Some(k), None);
        }
        if cw {
            k = if k == 0 { m - 1 } else { k - 1 };
            s_next = s_k;
            s_k = side(k);
        } else {
            k = next(k);
            s_k = s_next;
            s_next = side(next(k));
        }
    }
    (None, None)
}

/// The point where the ray's line meets segment [px, py] (floating point,
/// clamped to the segment; used for priorities only).
fn clip(ray: Ray, px: Point, py: Point) -> Point {
    let d = ray.b - ray.a;
    let cross = |u: nalgebra::Vector2<f64>, v: nalgebra::Vector2<f64>| u.x * v.y - u.y * v.x;
    let den = cross(d, py - px);
    if den == 0.0 {
        return px;
    }
    let u = (-cross(d, px - ray.a) / den).clamp(0.0, 1.0);
    px + (py - px) * u
}

/// Margin of the goal heuristic's one discrete decision, whether the
/// segment from the root to the (reflected) goal meets the interval: a
/// crossing parameter within this margin of [0, 1], or segments closer to
/// parallel than this sine, count as meeting. Meeting gives the straight
/// distance, a lower bound on every path through the interval, so the
/// margin can only weaken the heuristic. Without it, rounding next to a
/// sliver (a goal 1e-16 from the interval's line) sent the heuristic to an
/// interval end, 6 units too high, and the search stopped before the
/// shorter path (`overlay::tests::engines_agree_next_to_a_sliver_of_the_overlay`).
/// A search-order tolerance only: no geometric decision depends on it.
pub const HEURISTIC_MARGIN: f64 = 1e-6;

/// Shortest distance from `root` to `goal` through the segment [l, r]
/// (Polyanya's heuristic): reflect the goal when it lies on the root's side.
/// Never above the true distance through the interval: where the
/// floating-point crossing test is within [`HEURISTIC_MARGIN`] of its
/// decision it answers the straight distance.
#[inline(always)]
fn through_interval(root: Point, l: Point, r: Point, goal: Point) -> f64 {
    let e = r - l;
    let side = |p: Point| e.x * (p.y - l.y) - e.y * (p.x - l.x);
    let (sr, sg) = (side(root), side(goal));
    let goal = if sr != 0.0 && sg != 0.0 && (sr > 0.0) == (sg > 0.0) {
        // Reflect the goal across the line of the edge.
        let len2 = e.norm_squared();
        if len2 == 0.0 {
            goal
        } else {
            let proj = l + e * ((goal - l).dot(&e) / len2);
            proj + (proj - goal)
        }
    } else {
        goal
    };
    // Does segment root→goal meet [l, r]? (The straight distance to the
    // reflected goal is a lower bound in any case; only the answer through
    // an end may be too high, so doubt counts as meeting.)
    let d = goal - root;
    let den = d.x * e.y - d.y * e.x;
    if den * den <= HEURISTIC_MARGIN * HEURISTIC_MARGIN * d.norm_squared() * e.norm_squared() {
        return d.norm();
    }
    let u = ((l.x - root.x) * e.y - (l.y - root.y) * e.x) / den;
    let v = ((l.x - root.x) * d.y - (l.y - root.y) * d.x) / den;
    let within = |t: f64| (-HEURISTIC_MARGIN..=1.0 + HEURISTIC_MARGIN).contains(&t);
    if within(u) && within(v) {
        return d.norm();
    }
    let via = |p: Point| (p - root).norm() + (goal - p).norm();
    via(l).min(via(r))
}

/// Shortest distance from `root` to the segment [l, r].
fn to_interval(root: Point, l: Point, r: Point) -> f64 {
    let e = r - l;
    let len2 = e.norm_squared();
    if len2 == 0.0 {
        return (l - root).norm();
    }
    let u = ((root - l).dot(&e) / len2).clamp(0.0, 1.0);
    (l + e * u - root).norm()
}

fn in_window(window: Option<(Ray, Ray)>, p: Point) -> bool {
    match window {
        None => true,
        Some((r, l)) => r.side(p) != Orientation::Right && l.side(p) != Orientation::Left,
    }
}

struct GoalSink {
    goal: Point,
    /// Where the goal is anchored: the faces that may reach it.
    anchor: Anchor,
    best: f64,
    best_root: u32,
}

impl Sink for GoalSink {
    #[inline(always)]
    fn reach(
        &mut self,
        t: &Triangulation,
        face: u32,
        root: u32,
        roots: &[Root],
        window: Option<(Ray, Ray)>,
    ) {
        if t.anchor_has_face(self.anchor, face) && in_window(window, self.goal) {
            let r = roots[root as usize];
            let g = r.g + (self.goal - r.p).norm();
            if g < self.best {
                self.best = g;
                self.best_root = root;
            }
        }
    }
    #[inline(always)]
    fn heuristic(&self, root: Point, left: Point, right: Point) -> f64 {
        through_interval(root, left, right, self.goal)
    }
    fn done(&mut self, f: f64) -> bool {
        f >= self.best
    }
}

struct TargetsSink {
    targets: Vec<Point>,
    by_face: FxMap<u32, Vec<u32>>,
    best: Vec<f64>,
    pending: usize,
    max_best: f64,
}

impl Sink for TargetsSink {
    fn reach(
        &mut self,
        _t: &Triangulation,
        face: u32,
        root: u32,
        roots: &[Root],
        window: Option<(Ray, Ray)>,
    ) {
        let Some(list) = self.by_face.get(&face) else {
            return;
        };
        let r = roots[root as usize];
        for &i in list {
            let p = self.targets[i as usize];
            if in_window(window, p) {
                let g = r.g + (p - r.p).norm();
                let b = &mut self.best[i as usize];
                if g < *b {
                    if b.is_infinite() {
                        self.pending -= 1;
                    }
                    *b = g;
                }
            }
        }
    }
    fn heuristic(&self, root: Point, left: Point, right: Point) -> f64 {
        to_interval(root, left, right)
    }
    fn done(&mut self, f: f64) -> bool {
        if self.pending > 0 {
            return false;
        }
        if f < self.max_best {
            return false;
        }
        self.max_best = self
            .best
            .iter()
            .copied()
            .filter(|b| b.is_finite())
            .fold(0.0, f64::max);
        f >= self.max_best
    }
}

impl MeshEngine {
    /// Runs a goal-directed search and hands `finish` the waypoints of the
    /// path found, start to goal (None: the goal is unreachable); returns
    /// its answer and the number of expanded nodes. The waypoints live in
    /// the thread's scratch: a warm query allocates nothing.
    fn search_goal<R>(
        &self,
        from: Point,
        to: Point,
        finish: impl FnOnce(Option<&[Point]>) -> R,
    ) -> Result<(R, usize), QueryError> {
        let t = self.domain.triangulation();
        let (from, a) = anchor_endpoint(&self.domain, from, Endpoint::Start)?;
        let (to, b) = anchor_endpoint(&self.domain, to, Endpoint::Goal)?;
        if !t.connected(a, b) {
            return Ok((finish(None), 0));
        }
        if from == to {
            return Ok((finish(Some(&[from, to])), 0));
        }
        let start_vertex = if let Anchor::Vertex(v) = a { v } else { NONE };
        Ok(with_scratch(|s| {
            let mut search = Search::new(t, s, from, start_vertex);
            for f in t.anchor_faces(b) {
                search.want(f);
            }
            let mut sink = GoalSink {
                goal: to,
                anchor: b,
                best: f64::INFINITY,
                best_root: NONE,
            };
            search.seed(a, &mut sink);
            search.run(&mut sink);
            let expanded = search.expanded;
            let answer = if sink.best_root == NONE {
                finish(None)
            } else {
                let s = &mut *search.s;
                s.waypoints.push(to);
                let mut r = sink.best_root;
                while r != NONE {
                    s.waypoints.push(s.roots[r as usize].p);
                    r = s.roots[r as usize].parent;
                }
                s.waypoints.reverse();
                finish(Some(&s.waypoints))
            };
            (answer, expanded)
        }))
    }

    /// Runs a search and also returns the number of expanded nodes.
    fn path_with_stats(&self, from: Point, to: Point) -> Result<(Option<Path>, usize), QueryError> {
        self.search_goal(from, to, |waypoints| {
            waypoints.map(|w| Path::from_points(w.to_vec()).without_collinear_waypoints())
        })
    }

    /// Like [`ShortestPathEngine::shortest_path`], also returning how many
    /// search nodes were expanded (for profiling; not part of the API).
    ///
    /// # Errors
    /// As [`ShortestPathEngine::shortest_path`].
    #[doc(hidden)]
    pub fn shortest_path_with_stats(
        &self,
        from: Point,
        to: Point,
    ) -> Result<(Option<Path>, usize), QueryError> {
        self.path_with_stats(from, to)
    }
}

impl ShortestPathEngine for MeshEngine {
    fn domain(&self) -> &Domain {
        &self.domain
    }

    fn shortest_path(&self, from: Point, to: Point) -> Result<Option<Path>, QueryError> {
        Ok(self.path_with_stats(from, to)?.0)
    }

    /// The length of [`Self::shortest_path`]'s path, to the bit, without
    /// building it.
    fn distance(&self, from: Point, to: Point) -> Result<Option<f64>, QueryError> {
        Ok(self
            .search_goal(from, to, |waypoints| waypoints.map(kept_length))?
            .0)
    }

    fn distances_from(
        &self,
        from: Point,
        targets: &[Point],
    ) -> Result<Vec<Option<f64>>, QueryError> {
        let t = self.domain.triangulation();
        let (from, a) = anchor_endpoint(&self.domain, from, Endpoint::Start)?;
        let mut normalized = Vec::with_capacity(targets.len());
        let mut by_face: FxMap<u32, Vec<u32>> = FxMap::default();
        let mut best = vec![f64::INFINITY; targets.len()];
        let mut pending = 0;
        let mut reachable = vec![false; targets.len()];
        for (i, &p) in targets.iter().enumerate() {
            let (p, b) = anchor_endpoint(&self.domain, p, Endpoint::Target(i))?;
            normalized.push(p);
            if !t.connected(a, b) {
                continue;
            }
            reachable[i] = true;
            if p == from {
                best[i] = 0.0;
                continue;
            }
            pending += 1;
            for f in t.anchor_faces(b) {
                by_face.entry(f).or_default().push(i as u32);
            }
        }
        if pending < ONE_TO_MANY_MIN_TARGETS {
            // Few targets: independent goal-directed searches are cheaper than
            // one exploration of everything up to the farthest target.
            for (i, &p) in normalized.iter().enumerate() {
                if reachable[i] && best[i].is_infinite() {
                    best[i] = self.distance(from, p)?.unwrap_or(f64::INFINITY);
                }
            }
            return Ok(best
                .into_iter()
                .zip(reachable)
                .map(|(b, r)| (r && b.is_finite()).then_some(b))
                .collect());
        }
        let start_vertex = if let Anchor::Vertex(v) = a { v } else { NONE };
        let mut sink = TargetsSink {
            targets: normalized,
            by_face,
            best,
            pending,
            max_best: 0.0,
        };
        with_scratch(|s| {
            let mut search = Search::new(t, s, from, start_vertex);
            for &f in sink.by_face.keys() {
                search.want(f);
            }
            if sink.pending > 0 {
                search.seed(a, &mut sink);
                search.run(&mut sink);
            }
        });
        Ok(sink
            .best
            .into_iter()
            .zip(reachable)
            .map(|(b, r)| if r && b.is_finite() { Some(b) } else { None })
            .collect())
    }
}

#[cfg(test)]
mod heuristic_tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// A goal on the interval (up to the rounding of its coordinates) is
        /// reached through it at the straight distance: the heuristic is
        /// never above that, whatever side rounding puts the goal on.
        #[test]
        fn the_goal_heuristic_is_not_above_the_straight_distance_for_a_goal_on_the_interval(
            root in (-50.0f64..50.0, -50.0f64..50.0),
            l in (-50.0f64..50.0, -50.0f64..50.0),
            r in (-50.0f64..50.0, -50.0f64..50.0),
            t in 0.0f64..1.0,
        ) {
            let (root, l, r) = (Point::new(root.0, root.1), Point::new(l.0, l.1), Point::new(r.0, r.1));
            let goal = l + (r - l) * t;
            let straight = (goal - root).norm();
            let h = through_interval(root, l, r, goal);
            prop_assert!(h <= straight * (1.0 + 1e-12), "{h} > {straight}");
        }
    }

    /// At the margin's edge: a root-goal segment that misses the interval
    /// by twice the margin (in the interval's parameter) goes through its
    /// end; one that misses by half the margin counts as meeting it.
    #[test]
    fn the_goal_heuristic_goes_through_an_end_only_beyond_its_margin() {
        let (root, goal) = (Point::new(0.0, 0.0), Point::new(2.0, 0.0));
        let interval_from = |y0: f64| (Point::new(1.0, y0), Point::new(1.0, 1.0));
        let (l, r) = interval_from(2.0 * HEURISTIC_MARGIN);
        assert!(through_interval(root, l, r, goal) > 2.0);
        let (l, r) = interval_from(0.5 * HEURISTIC_MARGIN);
        assert_eq!(through_interval(root, l, r, goal), 2.0);
    }

    #[test]
    fn the_goal_heuristic_is_not_above_the_straight_distance_at_the_sliver() {
        // The node that lost the path: the needle's free edge, the goal
        // 1e-16 beside it.
        let root = Point::new(-35.22680412371134, -13.0);
        let (l, r) = (Point::new(-1.164948453608249, 15.0), Point::new(-1.0, -1.0));
        let goal = Point::new(-1.1099656357388323, 9.666666666666666);
        let h = through_interval(root, l, r, goal);
        assert!(h <= (goal - root).norm() * (1.0 + 1e-12), "{h}");
    }
}

#[cfg(test)]
mod scratch_tests {
    use super::*;

    #[test]
    fn the_scratch_starts_empty_and_a_nested_search_gets_fresh_containers() {
        let root = Root {
            p: Point::new(1.0, 2.0),
            vertex: NONE,
            parent: NONE,
            g: 0.0,
        };
        with_scratch(|s| {
            s.roots.push(root);
            with_scratch(|inner| assert!(inner.roots.is_empty()));
        });
        with_scratch(|s| assert!(s.roots.is_empty(), "left over from the last query"));
    }
}
