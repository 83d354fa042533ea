//! The constrained Delaunay triangulation of a domain and its face classes.
//!
//! spade triangulates the convex hull of all ring vertices with every ring
//! edge as a constraint. Each triangle then gets a winding number by a flood
//! fill from the outer face: crossing a constraint edge changes it by the
//! number of ring edges running along that edge, counted with direction
//! (outer rings counterclockwise add one to their left, holes clockwise
//! subtract one inside). Free triangles have winding one. The same walk
//! counts outer rings alone, which separates holes (blocked) from the
//! exterior (outside). Winding numbers other than 0 and 1 reveal nesting
//! errors, which the domain reports.
//!
//! After construction the triangulation is copied into flat arrays (vertex
//! ids, neighbours, classes, vertex fans) that the searches read.

use crate::predicates::{collinear_between, orient, Orientation};
use crate::rings::{rings_containing, CleanRing, DomainError, Meeting, RingId, RingRole};
use crate::Point;
use spade::handles::{FixedDirectedEdgeHandle, FixedVertexHandle};
use spade::{
    ConstrainedDelaunayTriangulation, HierarchyHintGenerator, PositionInTriangulation,
    Triangulation as _,
};
use std::collections::HashMap;

pub(crate) type Cdt =
    ConstrainedDelaunayTriangulation<spade::Point2<f64>, (), (), (), HierarchyHintGenerator<f64>>;

/// No face / no vertex.
pub(crate) const NONE: u32 = u32::MAX;

/// What a triangle of the triangulation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FaceClass {
    /// Inside free space.
    Free,
    /// Inside a hole.
    Blocked,
    /// Outside every outer ring (inside the convex hull), or the outer face.
    Outside,
}

/// Whether a path may pass through a pinch point: a vertex where two
/// separate sectors of free space meet (two holes touching at a corner).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PinchPoints {
    /// Free space is closed: a path may pass through the point from one
    /// sector to another (the default for polygonal domains).
    #[default]
    Passable,
    /// Sectors connect only through edges, as in a navigation mesh whose
    /// faces touch at a vertex (Polyanya's semantics): a path may touch the
    /// point but not cross from one sector to another there.
    Closed,
}

/// Where a point lies relative to a domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum PointLocation {
    /// In the interior of free space.
    Free,
    /// On the boundary of free space (free: free space is closed).
    Boundary,
    /// Inside a hole.
    Blocked,
    /// Outside every outer ring.
    Outside,
}

impl PointLocation {
    /// Where the point is, in words: "in free space", "inside an obstacle"
    /// or "outside the domain" (for messages).
    pub fn description(self) -> &'static str {
        match self {
            PointLocation::Blocked => "inside an obstacle",
            PointLocation::Outside => "outside the domain",
            PointLocation::Free | PointLocation::Boundary => "in free space",
        }
    }
}

/// Where a point in closed free space sits in the triangulation (as a
/// point location first finds it, before it is classified, the face or
/// edge may be blocked or outside, and `left` or `right` the outer face 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    /// Interior of a free face.
    Face(u32),
    /// Interior of the edge `a → b`, which has `left` on its left and
    /// `right` on its right (either may be non-free, not both).
    Edge {
        a: u32,
        b: u32,
        left: u32,
        right: u32,
    },
    /// A vertex.
    Vertex(u32),
}

impl Anchor {
    /// The same anchor, an edge named from its lower vertex id (a point
    /// location may reach an edge from either side).
    pub(crate) fn named_from_lower_vertex(self) -> Self {
        match self {
            Anchor::Edge { a, b, left, right } if b < a => Anchor::Edge {
                a: b,
                b: a,
                left: right,
                right: left,
            },
            other => other,
        }
    }
}

/// The most faces a point location walks from a recent point's face
/// before it asks spade's hierarchy instead (a recent point is usually a
/// few faces away; the cap bounds a far one's walk).
pub(crate) const LOCATE_WALK_CAP: usize = 12;

/// What a search reads of a face, in one record of 32 bytes (half a cache
/// line) instead of four arrays: its corners (as [`Triangulation::tri`]),
/// the faces across its edges (as `adj`), its dead end's exit (as `exit`)
/// and whether it is free. A search reads a face's record when it decides
/// whether to enter the face and again when it does, so one cache miss
/// serves both (the four arrays cost up to four).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FaceRecord {
    pub(crate) v: [u32; 3],
    pub(crate) adj: [u32; 3],
    pub(crate) exit: u32,
    pub(crate) free: bool,
}

impl FaceRecord {
    /// Local index (0..3) of vertex `v` in the face.
    #[inline(always)]
    pub(crate) fn local(&self, v: u32) -> usize {
        local_in(self.v, v)
    }
}

/// Local index (0..3) of vertex `v` in a face of corners `tri` (2 when `v`
/// is neither of the first two).
#[inline(always)]
fn local_in(tri: [u32; 3], v: u32) -> usize {
    if tri[0] == v {
        0
    } else if tri[1] == v {
        1
    } else {
        2
    }
}

/// One entry of a vertex fan: the out-edge to `target` and the face on its
/// left (between this out-edge and the next one counterclockwise).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FanEntry {
    pub target: u32,
    pub face: u32,
}

/// The triangulation of a domain, classified.
pub struct Triangulation {
    /// This triangulation's key in the threads' location hints.
    id: u64,
    cdt: Cdt,
    pub(crate) points: Vec<Point>,
    /// Vertex ids of each face, counterclockwise. Face 0 is spade's outer face.
    pub(crate) tri: Vec<[u32; 3]>,
    /// `adj[f][i]`: the face across edge i (from `tri[f][i]` to `tri[f][i+1]`).
    pub(crate) adj: Vec<[u32; 3]>,
    pub(crate) class: Vec<FaceClass>,
    fan_start: Vec<u32>,
    fan: Vec<FanEntry>,
    /// Per fan entry: the free sector its face belongs to (NONE if not free).
    fan_sector: Vec<u32>,
    /// Vertices where a shortest path may bend: reflex corners of free space
    /// and pinch points (several free sectors).
    pub(crate) turning: Vec<bool>,
    /// Vertices with two or more free sectors (pinch points).
    pub(crate) pinch: Vec<bool>,
    /// For a vertex with exactly one free sector that is not the whole fan:
    /// the out-edge targets where the sector starts and ends
    /// (counterclockwise); NONE otherwise.
    pub(crate) sector_bounds: Vec<[u32; 2]>,
    /// Every free sector's bounds (the out-edge targets where it starts
    /// and ends, counterclockwise), sectors of vertex v at
    /// `sector_edges[sector_base[v]..sector_base[v + 1]]`; a whole free fan
    /// has one sector and no bounds (NONE).
    sector_base: Vec<u32>,
    sector_edges: Vec<[u32; 2]>,
    /// Connected component of closed free space, per free face.
    pub(crate) component: Vec<u32>,
    /// Whether free space is one component (then every two anchored
    /// points are connected).
    one_component: bool,
    /// Per free face of a *dead end*, the face it is entered from: the
    /// neighbour across the one edge joining the face and everything behind
    /// it (its subtree) to the rest of free space; NONE elsewhere. A
    /// shortest path that enters a subtree so and leaves it again can be
    /// shortened along that edge, so a search enters one only towards a
    /// goal inside it (see [`Self::build_dead_ends`]).
    pub(crate) exit: Vec<u32>,
    /// Per face, `tri`, `adj`, `exit` and whether it is free, together
    /// (built last, from them).
    pub(crate) records: Vec<FaceRecord>,
    /// Whether paths may cross pinch points.
    pub(crate) pinch_points: PinchPoints,
    constraint_edges: usize,
}

impl std::fmt::Debug for Triangulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Triangulation")
            .field("vertices", &self.points.len())
            .field("faces", &(self.tri.len() - 1))
            .field("free_faces", &self.num_free_faces())
            .finish()
    }
}

pub(crate) fn key(p: Point) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

pub(crate) fn sp(p: Point) -> spade::Point2<f64> {
    spade::Point2::new(p.x, p.y)
}

impl Triangulation {
    pub(crate) fn build(
        rings: &[CleanRing],
        pinch_points: PinchPoints,
    ) -> Result<Self, DomainError> {
        Self::build_with(rings, pinch_points, false).map(|(t, _)| t)
    }

    /// Builds with the even-odd rule when `even_odd` (every ring given
    /// counterclockwise, so the winding number counts the rings containing
    /// a face: free where odd), and then also returns each ring's nesting
    /// depth and parent ring (the innermost ring containing it).
    pub(crate) fn build_with(
        rings: &[CleanRing],
        pinch_points: PinchPoints,
        even_odd: bool,
    ) -> Result<(Self, Vec<(u32, u32)>), DomainError> {
        // Unique vertices (exact coordinates) and ring edges over them.
        let total: usize = rings.iter().map(|r| r.points.len()).sum();
        let mut ids: HashMap<(u64, u64), u32> = HashMap::with_capacity(total);
        let mut points: Vec<Point> = Vec::with_capacity(total);
        let mut ring_vids: Vec<Vec<u32>> = Vec::with_capacity(rings.len());
        for ring in rings {
            let vids = ring
                .points
                .iter()
                .map(|&p| {
                    *ids.entry(key(p)).or_insert_with(|| {
                        points.push(p);
                        (points.len() - 1) as u32
                    })
                })
                .collect();
            ring_vids.push(vids);
        }
        // The build's temporaries are dropped once used, so that what the
        // triangulation keeps reuses their memory instead of fresh pages.
        drop(ids);
        let mut edges: Vec<[usize; 2]> = Vec::with_capacity(total);
        for vids in &ring_vids {
            let n = vids.len();
            for k in 0..n {
                let (a, b) = (vids[k], vids[(k + 1) % n]);
                if a != b {
                    edges.push([a as usize, b as usize]);
                }
            }
        }
        let mut conflict: Option<[usize; 2]> = None;
        let cdt = Cdt::try_bulk_load_cdt(points.iter().map(|&p| sp(p)).collect(), edges, |e| {
            conflict.get_or_insert(e);
        })
        .map_err(DomainError::Insertion)?;
        if let Some([a, b]) = conflict {
            return Err(crossing_error(
                rings, &ring_vids, &points, a as u32, b as u32,
            ));
        }
        if cdt.num_vertices() != points.len() {
            return Err(DomainError::Triangulation(
                "vertex deduplication mismatch".into(),
            ));
        }
        let n_faces = cdt.num_all_faces();
        let n_dir = cdt.num_directed_edges();
        // Winding deltas per directed edge: rings along it minus rings against it.
        let mut delta = vec![0i32; n_dir];
        let mut delta_outer = vec![0i32; n_dir];
        let mut cover: Vec<(u32, u32)> = vec![(NONE, NONE); n_dir / 2];
        for (ri, vids) in ring_vids.iter().enumerate() {
            let n = vids.len();
            let is_outer = rings[ri].id.role == RingRole::Outer;
            for k in 0..n {
                let (a, b) = (vids[k], vids[(k + 1) % n]);
                let pieces = walk_constraint(&cdt, &points, a, b)
                    .ok_or_else(|| DomainError::Triangulation("constraint walk failed".into()))?;
                for e in pieces {
                    let idx = e.index();
                    delta[idx] += 1;
                    delta[idx ^ 1] -= 1;
                    if is_outer {
                        delta_outer[idx] += 1;
                        delta_outer[idx ^ 1] -= 1;
                    }
                    let c = &mut cover[idx / 2];
                    if c.0 == ri as u32 && c.1 != k as u32 {
                        let ring = &rings[ri];
                        let edge = cdt.directed_edge(e);
                        let [p, q] = [edge.from(), edge.to()].map(|v| points[v.fix().index()]);
                        return Err(DomainError::SelfIntersection {
                            ring: ring.id,
                            edge_a: ring.input_edge(c.1 as usize),
                            edge_b: ring.input_edge(k),
                            how: Meeting::Overlap,
                            x: 0.5 * (p.x + q.x),
                            y: 0.5 * (p.y + q.y),
                        });
                    }
                    if c.0 == NONE {
                        *c = (ri as u32, k as u32);
                    }
                }
            }
        }
        // Flat face arrays.
        let mut tri = vec![[NONE; 3]; n_faces];
        let mut adj = vec![[NONE; 3]; n_faces];
        let mut face_edges = vec![[0usize; 3]; n_faces];
        let mut wall = vec![[false; 3]; n_faces];
        for face in cdt.inner_faces() {
            let fi = face.fix().index();
            let es = face.adjacent_edges();
            for (i, e) in es.iter().enumerate() {
                tri[fi][i] = e.from().fix().index() as u32;
                adj[fi][i] = e.rev().face().fix().index() as u32;
                face_edges[fi][i] = e.fix().index();
                wall[fi][i] = e.is_constraint_edge();
            }
        }
        // Flood fill of winding numbers from the outer face (face 0).
        let mut wind = vec![i32::MIN; n_faces];
        let mut wind_outer = vec![0i32; n_faces];
        wind[0] = 0;
        let mut stack: Vec<usize> = Vec::new();
        for e in cdt.directed_edges().filter(|e| e.face().is_outer()) {
            // The outer face is on the left of `e`; the inner face on the left of e.rev().
            let r = e.rev();
            let g = r.face().fix().index();
            if wind[g] == i32::MIN {
                wind[g] = delta[r.fix().index()];
                wind_outer[g] = delta_outer[r.fix().index()];
                stack.push(g);
            }
        }
        while let Some(f) = stack.pop() {
            for i in 0..3 {
                let g = adj[f][i] as usize;
                if g == 0 || wind[g] != i32::MIN {
                    continue;
                }
                let e = face_edges[f][i];
                wind[g] = wind[f] - delta[e];
                wind_outer[g] = wind_outer[f] - delta_outer[e];
                stack.push(g);
            }
        }
        let mut class = vec![FaceClass::Outside; n_faces];
        for f in 1..n_faces {
            let (outer, total) = (wind_outer[f], wind[f]);
            class[f] = if even_odd {
                match total {
                    0 => FaceClass::Outside,
                    c if c % 2 == 1 => FaceClass::Free,
                    c if c > 0 => FaceClass::Blocked,
                    _ => return Err(nesting_error(rings, centroid(&points, tri[f]), total)),
                }
            } else {
                match total {
                    1 => FaceClass::Free,
                    0 if outer == 0 => FaceClass::Outside,
                    0 => FaceClass::Blocked,
                    _ => return Err(nesting_error(rings, centroid(&points, tri[f]), total)),
                }
            };
        }
        let nesting = if even_odd {
            ring_nesting(&cdt, &points, &ring_vids, &adj, &wall, &wind)
        } else {
            Vec::new()
        };
        drop((
            delta,
            delta_outer,
            cover,
            face_edges,
            wall,
            wind,
            wind_outer,
            stack,
        ));
        let mut t = Self {
            id: crate::locate_hint::next_id(),
            constraint_edges: cdt.num_constraints(),
            cdt,
            points,
            tri,
            adj,
            class,
            fan_start: Vec::new(),
            fan: Vec::new(),
            fan_sector: Vec::new(),
            turning: Vec::new(),
            pinch: Vec::new(),
            sector_bounds: Vec::new(),
            sector_base: Vec::new(),
            sector_edges: Vec::new(),
            pinch_points,
            component: Vec::new(),
            one_component: false,
            exit: Vec::new(),
            records: Vec::new(),
        };
        t.build_fans();
        t.build_components();
        t.build_dead_ends();
        t.records = (0..t.tri.len())
            .map(|f| FaceRecord {
                v: t.tri[f],
                adj: t.adj[f],
                exit: t.exit[f],
                free: t.is_free(f as u32),
            })
            .collect();
        Ok((t, nesting))
    }

    fn build_fans(&mut self) {
        let nv = self.points.len();
        let (fan_start, fan) = fans_from_faces(nv, &self.tri);
        self.fan_start = fan_start;
        self.fan = fan;
        self.fan_sector = vec![NONE; self.fan.len()];
        self.turning = vec![false; nv];
        self.pinch = vec![false; nv];
        self.sector_bounds = vec![[NONE; 2]; nv];
        self.sector_base = Vec::with_capacity(nv + 1);
        self.sector_edges.clear();
        for v in 0..nv {
            self.sector_base.push(self.sector_edges.len() as u32);
            let (s, e) = (self.fan_start[v] as usize, self.fan_start[v + 1] as usize);
            let m = e - s;
            let free: Vec<bool> = (s..e).map(|k| self.is_free(self.fan[k].face)).collect();
            if free.iter().all(|&x| x) || free.iter().all(|&x| !x) {
                if free.iter().all(|&x| x) {
                    for k in s..e {
                        self.fan_sector[k] = 0;
                    }
                    self.sector_edges.push([NONE; 2]);
                }
                continue;
            }
            // Start at a non-free face so that no run of free faces wraps around.
            let start = (0..m).find(|&k| !free[k]).unwrap_or(0);
            let mut sectors = 0u32;
            let mut reflex = false;
            let mut j = 1;
            while j < m {
                let first = (start + j) % m;
                if !free[first] {
                    j += 1;
                    continue;
                }
                let mut last = first;
                while j + 1 < m && free[(start + j + 1) % m] {
                    j += 1;
                    last = (start + j) % m;
                }
                let mut q = first;
                loop {
                    self.fan_sector[s + q] = sectors;
                    if q == last {
                        break;
                    }
                    q = (q + 1) % m;
                }
                // The sector spans from out-edge `first` counterclockwise to the out-edge after `last`.
                let pv = self.points[v];
                let w0 = self.points[self.fan[s + first].target as usize];
                let w1 = self.points[self.fan[s + (last + 1) % m].target as usize];
                self.sector_bounds[v] = [
                    self.fan[s + first].target,
                    self.fan[s + (last + 1) % m].target,
                ];
                self.sector_edges.push(self.sector_bounds[v]);
                reflex |= match orient(pv, w0, w1) {
                    Orientation::Right => true,
                    Orientation::Left => false,
                    // Straight (180 degrees), or a full turn around a spike.
                    Orientation::Collinear => crate::predicates::same_direction(pv, w0, w1),
                };
                sectors += 1;
                j += 1;
            }
            let open = self.pinch_points == PinchPoints::Passable;
            self.turning[v] = (open && sectors >= 2) || reflex;
            self.pinch[v] = sectors >= 2;
            if sectors != 1 {
                self.sector_bounds[v] = [NONE; 2];
            }
        }
        self.sector_base.push(self.sector_edges.len() as u32);
    }

    fn build_components(&mut self) {
        let n = self.tri.len();
        let mut parent: Vec<u32> = (0..n as u32).collect();
        let find = find_root;
        let union = |p: &mut Vec<u32>, a: u32, b: u32| {
            let (ra, rb) = (find(p, a), find(p, b));
            if ra != rb {
                p[ra as usize] = rb;
            }
        };
        for f in 1..n {
            if !self.is_free(f as u32) {
                continue;
            }
            for i in 0..3 {
                let g = self.adj[f][i];
                if self.is_free(g) {
                    union(&mut parent, f as u32, g);
                }
            }
        }
        // Closed free space: faces meeting at a vertex are connected through it.
        for v in 0..self.points.len() {
            if self.pinch_points == PinchPoints::Closed {
                break;
            }
            let mut first = NONE;
            for k in self.fan_start[v]..self.fan_start[v + 1] {
                let f = self.fan[k as usize].face;
                if self.is_free(f) {
                    if first == NONE {
                        first = f;
                    } else {
                        union(&mut parent, first, f);
                    }
                }
            }
        }
        self.component = (0..n as u32).map(|f| find(&mut parent, f)).collect();
        let mut free_roots = (1..n)
            .filter(|&f| self.is_free(f as u32))
            .map(|f| self.component[f]);
        let first = free_roots.next();
        self.one_component = free_roots.all(|c| Some(c) == first);
    }

    /// Finds the dead ends by peeling: a free face with exactly one free
    /// neighbour not yet peeled is peeled, its exit that neighbour, unless
    /// the vertex opposite that edge is a passable pinch point (through
    /// which paths could leave another way). Every vertex of a peeled
    /// subtree other than the two of its exit edge is the opposite vertex
    /// of one of its faces, so none of them is a passage. Where the free
    /// faces' adjacency is a tree (a simple polygon) all but one face are
    /// peeled, and a search follows the sleeve.
    fn build_dead_ends(&mut self) {
        let n = self.tri.len();
        self.exit = vec![NONE; n];
        let mut degree = vec![0u8; n];
        let mut stack = Vec::new();
        for (f, d) in degree.iter_mut().enumerate().skip(1) {
            if self.is_free(f as u32) {
                *d = self.adj[f].iter().filter(|&&g| self.is_free(g)).count() as u8;
                if *d == 1 {
                    stack.push(f as u32);
                }
            }
        }
        let passable = self.pinch_points == PinchPoints::Passable;
        while let Some(h) = stack.pop() {
            let hu = h as usize;
            if self.exit[hu] != NONE || degree[hu] != 1 {
                continue;
            }
            let Some(i) = (0..3).find(|&i| {
                let g = self.adj[hu][i];
                self.is_free(g) && self.exit[g as usize] == NONE
            }) else {
                continue;
            };
            let apex = self.tri[hu][(i + 2) % 3];
            if passable && self.pinch[apex as usize] {
                continue;
            }
            let g = self.adj[hu][i];
            self.exit[hu] = g;
            degree[g as usize] -= 1;
            if degree[g as usize] == 1 {
                stack.push(g);
            }
        }
    }

    /// The number of free faces in dead ends (for statistics and tests).
    pub fn num_dead_end_faces(&self) -> usize {
        self.exit.iter().filter(|&&e| e != NONE).count()
    }

    /// Whether paths may cross pinch points.
    pub fn pinch_points(&self) -> PinchPoints {
        self.pinch_points
    }

    /// The sector of face `f` at vertex `v` (NONE if not free or not incident).
    pub(crate) fn sector_at(&self, v: u32, f: u32) -> u32 {
        let fan = self.fan(v);
        fan.iter()
            .position(|e| e.face == f)
            .map_or(NONE, |k| self.fan_sectors(v)[k])
    }

    /// Whether crossing from face `a` to face `b` through their common
    /// vertex `v` is allowed.
    pub(crate) fn may_pass(&self, v: u32, a: u32, b: u32) -> bool {
        self.pinch_points == PinchPoints::Passable
            || !self.pinch[v as usize]
            || self.sector_at(v, a) == self.sector_at(v, b)
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.points.len()
    }

    /// Number of triangles (free or not).
    pub fn num_faces(&self) -> usize {
        self.tri.len() - 1
    }

    /// Number of free triangles.
    pub fn num_free_faces(&self) -> usize {
        self.class.iter().filter(|c| **c == FaceClass::Free).count()
    }

    /// Number of constraint edges (ring edges after splitting at vertices).
    pub fn num_constraint_edges(&self) -> usize {
        self.constraint_edges
    }

    /// Number of vertices where a shortest path may bend (reflex corners of
    /// free space and pinch points).
    pub fn num_turning_vertices(&self) -> usize {
        self.turning.iter().filter(|&&t| t).count()
    }

    /// Whether vertex `v` is a pinch point: two or more separate sectors of
    /// free space meet there.
    pub fn is_pinch(&self, v: usize) -> bool {
        self.pinch[v]
    }

    /// The vertex at exactly position `p`, if any.
    pub fn vertex_at(&self, p: Point) -> Option<usize> {
        match self.cdt.locate(sp(p)) {
            PositionInTriangulation::OnVertex(v) => Some(v.index()),
            _ => None,
        }
    }

    /// Position of vertex `v`.
    pub fn vertex(&self, v: usize) -> Point {
        self.points[v]
    }

    /// The triangles as vertex positions with their class.
    pub fn triangles(&self) -> impl Iterator<Item = ([Point; 3], FaceClass)> + '_ {
        (1..self.tri.len()).map(|f| (self.tri[f].map(|v| self.points[v as usize]), self.class[f]))
    }

    /// Checks the triangulation's invariants, as spade's own sanity check
    /// does for its triangulation: every face counterclockwise, neighbours
    /// symmetric, a class that changes only across a constraint edge (so
    /// free space is walled off from the outer face), every fan entry a face around its
    /// vertex, one component across each free edge. For proptests and fuzz
    /// targets (the `testing` feature).
    ///
    /// # Errors
    /// The first invariant that does not hold, in words.
    #[cfg(any(test, feature = "testing"))]
    pub fn sanity_check(&self) -> Result<(), String> {
        for face in self.cdt.inner_faces() {
            let f = face.fix().index();
            let [a, b, c] = self.tri[f].map(|v| self.points[v as usize]);
            if orient(a, b, c) != Orientation::Left {
                return Err(format!("face {f} is not counterclockwise"));
            }
            for (i, e) in face.adjacent_edges().iter().enumerate() {
                let g = self.adj[f][i] as usize;
                if g != e.rev().face().fix().index() {
                    return Err(format!("face {f}: neighbour {i} is not spade's"));
                }
                if g != 0 && !self.adj[g].contains(&(f as u32)) {
                    return Err(format!("faces {f} and {g}: neighbours not symmetric"));
                }
                let (cf, cg) = (self.class[f], self.class[g]);
                if !e.is_constraint_edge() && cf != cg {
                    return Err(format!(
                        "faces {f} and {g}: classes differ across a free edge"
                    ));
                }
                if cf == FaceClass::Free
                    && cg == FaceClass::Free
                    && !e.is_constraint_edge()
                    && self.component[f] != self.component[g]
                {
                    return Err(format!(
                        "faces {f} and {g}: components differ across a free edge"
                    ));
                }
            }
        }
        for v in 0..self.points.len() as u32 {
            for entry in self.fan(v) {
                let f = entry.face as usize;
                if f != 0 && f != NONE as usize && !self.tri[f].contains(&v) {
                    return Err(format!("vertex {v}: fan face {f} does not hold it"));
                }
            }
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn is_free(&self, f: u32) -> bool {
        f != NONE && self.class[f as usize] == FaceClass::Free
    }

    #[inline]
    pub(crate) fn p(&self, v: u32) -> Point {
        self.points[v as usize]
    }

    /// The fan of vertex `v`, counterclockwise.
    #[inline]
    pub(crate) fn fan(&self, v: u32) -> &[FanEntry] {
        &self.fan[self.fan_start[v as usize] as usize..self.fan_start[v as usize + 1] as usize]
    }

    /// Sector ids of the fan of `v` (parallel to [`Self::fan`]).
    #[inline]
    pub(crate) fn fan_sectors(&self, v: u32) -> &[u32] {
        &self.fan_sector
            [self.fan_start[v as usize] as usize..self.fan_start[v as usize + 1] as usize]
    }

    /// The bounds of free sector `sector` of vertex `v`: the out-edge
    /// targets where it starts and ends (counterclockwise), or `None` for a
    /// fan that is free all around (or an unknown sector).
    #[inline]
    pub(crate) fn sector_edges(&self, v: u32, sector: u32) -> Option<[u32; 2]> {
        let base = self.sector_base[v as usize];
        let end = self.sector_base[v as usize + 1];
        let k = base.checked_add(sector).filter(|&k| k < end)?;
        Some(self.sector_edges[k as usize]).filter(|b| b[0] != NONE)
    }

    /// Local index (0..3) of vertex `v` in face `f`.
    #[inline]
    pub(crate) fn local(&self, f: u32, v: u32) -> usize {
        local_in(self.tri[f as usize], v)
    }

    /// Where `p` lies in the triangulation.
    ///
    /// A point the exact predicates cannot locate (a coordinate non-finite,
    /// beyond 2^201 or non-zero below 2^-142, see
    /// [`crate::predicates::validate_point`]) is not anchored: `Outside`.
    /// Spade would panic on the first two; callers that take user input
    /// validate first, report the coordinate instead, and call
    /// [`Self::anchor_valid`].
    pub(crate) fn anchor(&self, p: Point) -> Result<Anchor, PointLocation> {
        if crate::predicates::validate_point(p).is_err() {
            return Err(PointLocation::Outside);
        }
        self.anchor_valid(p)
    }

    /// As [`Self::anchor`], for a point whose coordinates are already
    /// validated.
    ///
    /// A point the thread located lately (the same bits) gets the anchor
    /// found then; another is found by a walk from the face found for the
    /// nearest of the thread's recent points ([`crate::locate_hint`]), else
    /// (no recent point, or the walk reached the hull or its cap) by
    /// spade's location from its hierarchy; an edge is named from its lower
    /// vertex id, however it was reached.
    pub(crate) fn anchor_valid(&self, p: Point) -> Result<Anchor, PointLocation> {
        use crate::locate_hint::Hint;
        let found = match crate::locate_hint::hint(self.id, p) {
            Hint::Located(anchor) => Some(anchor),
            hint => self.locate_from(hint.face(), p),
        };
        match found {
            Some(Anchor::Face(f)) => {
                if self.is_free(f) {
                    Ok(Anchor::Face(f))
                } else {
                    Err(self.class_location(f))
                }
            }
            Some(edge @ Anchor::Edge { left, right, .. }) => {
                if self.is_free(left) || self.is_free(right) {
                    Ok(edge)
                } else {
                    Err(self.worst(self.class_location(left), self.class_location(right)))
                }
            }
            Some(Anchor::Vertex(v)) => {
                if self.fan(v).iter().any(|e| self.is_free(e.face)) {
                    Ok(Anchor::Vertex(v))
                } else {
                    let mut loc = PointLocation::Outside;
                    for e in self.fan(v) {
                        loc = self.worst(loc, self.class_location(e.face));
                    }
                    Err(loc)
                }
            }
            None => Err(PointLocation::Outside),
        }
    }

    /// Where `p` is (unclassified, [`Anchor`]), by a walk from face `start`
    /// if there is one, else (or where the walk gives up) by spade's
    /// hierarchy; noted as the thread's latest location
    /// ([`crate::locate_hint::note`]) with a face holding it. Inlined into
    /// [`Self::anchor_valid`], which every location runs (out of line it
    /// cost 1.4 % of a U-trap game's instructions).
    #[inline(always)]
    fn locate_from(&self, start: Option<u32>, p: Point) -> Option<Anchor> {
        let found = start
            .and_then(|f| self.walk_from(f, p))
            .or_else(|| self.spade_position(p))
            .map(Anchor::named_from_lower_vertex)?;
        let near = match found {
            Anchor::Face(f) => Some(f),
            Anchor::Edge { left, right, .. } => Some(if left == 0 { right } else { left }),
            Anchor::Vertex(v) => self.fan(v).first().map(|e| e.face),
        };
        if let Some(f) = near.filter(|&f| f != 0 && f != NONE) {
            crate::locate_hint::note(self.id, p, f, found);
        }
        Some(found)
    }

    /// Where spade's location from its hierarchy finds `p` (unclassified,
    /// [`Anchor`]); `None` outside the convex hull.
    pub(crate) fn spade_position(&self, p: Point) -> Option<Anchor> {
        match self.cdt.locate(sp(p)) {
            PositionInTriangulation::OnFace(f) => Some(Anchor::Face(f.index() as u32)),
            PositionInTriangulation::OnEdge(e) => {
                let (a, b, left, right) = self.edge_info(e);
                Some(Anchor::Edge { a, b, left, right })
            }
            PositionInTriangulation::OnVertex(v) => Some(Anchor::Vertex(v.index() as u32)),
            PositionInTriangulation::OutsideOfConvexHull(_)
            | PositionInTriangulation::NoTriangulation => None,
        }
    }

    /// Where `p` is (unclassified, [`Anchor`]), by a walk from face `f`
    /// (not the outer face) across the edges `p` lies beyond, at most
    /// [`LOCATE_WALK_CAP`] faces; `None` when the walk would leave the
    /// convex hull or passes the cap (the caller then asks spade). Each
    /// step is decided by exact orientation tests, so a face reached is the
    /// face (or edge or vertex) holding `p`.
    pub(crate) fn walk_from(&self, mut f: u32, p: Point) -> Option<Anchor> {
        for _ in 0..LOCATE_WALK_CAP {
            let tri = self.tri[f as usize];
            let [a, b, c] = tri.map(|v| self.p(v));
            let sides = [orient(a, b, p), orient(b, c, p), orient(c, a, p)];
            // Leave across an edge p lies strictly beyond (never the one
            // just crossed: p lies strictly on this side of it).
            if let Some(i) = (0..3).find(|&i| sides[i] == Orientation::Right) {
                let g = self.adj[f as usize][i];
                if g == 0 || g == NONE {
                    return None;
                }
                f = g;
                continue;
            }
            let mut on = (0..3).filter(|&i| sides[i] == Orientation::Collinear);
            return Some(match (on.next(), on.next()) {
                (None, _) => Anchor::Face(f),
                (Some(i), None) => Anchor::Edge {
                    a: tri[i],
                    b: tri[(i + 1) % 3],
                    left: f,
                    right: self.adj[f as usize][i],
                },
                (Some(i), Some(j)) => {
                    // The corner shared by edges i and j (i < j).
                    Anchor::Vertex(if j == i + 1 { tri[j] } else { tri[i] })
                }
            });
        }
        None
    }

    fn edge_info(&self, e: FixedDirectedEdgeHandle) -> (u32, u32, u32, u32) {
        let e = self.cdt.directed_edge(e);
        (
            e.from().fix().index() as u32,
            e.to().fix().index() as u32,
            e.face().fix().index() as u32,
            e.rev().face().fix().index() as u32,
        )
    }

    fn class_location(&self, f: u32) -> PointLocation {
        match self.class[f as usize] {
            FaceClass::Free => PointLocation::Free,
            FaceClass::Blocked => PointLocation::Blocked,
            FaceClass::Outside => PointLocation::Outside,
        }
    }

    /// Of two non-free locations, the one closer to the domain (blocked).
    fn worst(&self, a: PointLocation, b: PointLocation) -> PointLocation {
        if a == PointLocation::Blocked || b == PointLocation::Blocked {
            PointLocation::Blocked
        } else {
            PointLocation::Outside
        }
    }

    /// Classifies a point: free, boundary, blocked or outside.
    pub fn classify(&self, p: Point) -> PointLocation {
        match self.anchor(p) {
            Err(loc) => loc,
            Ok(Anchor::Face(_)) => PointLocation::Free,
            Ok(Anchor::Edge { left, right, .. }) => {
                if self.is_free(left) && self.is_free(right) {
                    PointLocation::Free
                } else {
                    PointLocation::Boundary
                }
            }
            Ok(Anchor::Vertex(v)) => {
                if self.fan(v).iter().all(|e| self.is_free(e.face)) {
                    PointLocation::Free
                } else {
                    PointLocation::Boundary
                }
            }
        }
    }

    /// The free faces whose closure contains the anchored point (no
    /// allocation: the query hot path calls it).
    pub(crate) fn anchor_faces(&self, a: Anchor) -> impl Iterator<Item = u32> + Clone + '_ {
        let (pair, fan): ([u32; 2], &[FanEntry]) = match a {
            Anchor::Face(f) => ([f, NONE], &[]),
            Anchor::Edge { left, right, .. } => ([left, right], &[]),
            Anchor::Vertex(v) => ([NONE, NONE], self.fan(v)),
        };
        pair.into_iter()
            .chain(fan.iter().map(|e| e.face))
            .filter(|&f| self.is_free(f))
    }

    /// Whether free face `f` is one of [`Self::anchor_faces`]`(a)`, in
    /// constant time.
    #[inline(always)]
    pub(crate) fn anchor_has_face(&self, a: Anchor, f: u32) -> bool {
        // The comparisons first: the searches ask this of every face they
        // reach, and nearly every answer is no.
        let listed = match a {
            Anchor::Face(g) => g == f,
            Anchor::Edge { left, right, .. } => left == f || right == f,
            Anchor::Vertex(v) => f != NONE && self.tri[f as usize].contains(&v),
        };
        listed && self.is_free(f)
    }

    /// Whether free space is one component.
    pub(crate) fn is_one_component(&self) -> bool {
        self.one_component
    }

    /// Whether two anchored points lie in one component of free space. (A
    /// point at a closed pinch point belongs to the components of all its
    /// sectors.)
    pub(crate) fn connected(&self, a: Anchor, b: Anchor) -> bool {
        // (An anchored point has a free face: with one component, it is
        // that one's; two points in faces are one lookup each.)
        if self.one_component {
            return true;
        }
        if let (Anchor::Face(f), Anchor::Face(g)) = (a, b) {
            return self.component[f as usize] == self.component[g as usize];
        }
        let cb = self.anchor_faces(b).map(|f| self.component[f as usize]);
        self.anchor_faces(a)
            .any(|f| cb.clone().any(|c| c == self.component[f as usize]))
    }
}

/// Vertex fans from the flat face arrays (sequential memory, no DCEL walk):
/// per vertex its out-edges counterclockwise with the face on the left of
/// each (0 for the outer face, at convex-hull vertices).
/// The root of `x` in a union-find forest given by `parent` (a root is its
/// own parent), halving the path on the way.
pub(crate) fn find_root(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        parent[x as usize] = parent[parent[x as usize] as usize];
        x = parent[x as usize];
    }
    x
}

fn fans_from_faces(nv: usize, tri: &[[u32; 3]]) -> (Vec<u32>, Vec<FanEntry>) {
    // Each inner face f with corner v gives the entry (v -> tri[i+1], f),
    // followed counterclockwise by the out-edge v -> tri[i+2].
    let mut degree = vec![0u32; nv];
    for t in tri.iter().skip(1) {
        for &v in t {
            degree[v as usize] += 1;
        }
    }
    let mut start = vec![0u32; nv + 1];
    for v in 0..nv {
        // One more slot for a hull vertex's outer-face entry.
        start[v + 1] = start[v] + degree[v] + 1;
    }
    let mut raw: Vec<(u32, u32, u32)> = vec![(NONE, NONE, NONE); start[nv] as usize];
    let mut fill = start.clone();
    for (f, t) in tri.iter().enumerate().skip(1) {
        for i in 0..3 {
            let v = t[i] as usize;
            raw[fill[v] as usize] = (t[(i + 1) % 3], f as u32, t[(i + 2) % 3]);
            fill[v] += 1;
        }
    }
    let mut fan_start = Vec::with_capacity(nv + 1);
    let mut fan = Vec::with_capacity(start[nv] as usize);
    fan_start.push(0u32);
    for v in 0..nv {
        let entries = &raw[start[v] as usize..fill[v] as usize];
        let n = entries.len();
        // At a hull vertex one out-edge (target t) starts no inner entry:
        // the outer face lies on its left, and it follows the entry whose
        // next target is t... start from the entry no other entry points to.
        let is_next = |t: u32| entries.iter().any(|e| e.2 == t);
        let first = entries.iter().position(|e| !is_next(e.0)).unwrap_or(0);
        let mut k = first;
        for _ in 0..n {
            let (target, face, next) = entries[k];
            fan.push(FanEntry { target, face });
            match entries.iter().position(|e| e.0 == next) {
                Some(j) => k = j,
                None => {
                    // `next` is the out-edge with the outer face on its left.
                    fan.push(FanEntry {
                        target: next,
                        face: 0,
                    });
                    break;
                }
            }
            if k == first {
                break;
            }
        }
        fan_start.push(fan.len() as u32);
    }
    (fan_start, fan)
}

/// Nesting of counterclockwise rings from the winding numbers (the number
/// of rings containing each face): a ring's depth is the smallest winding
/// just inside it minus one; its parent owns the edge-connected region just
/// outside it. Returns (depth, parent or NONE) per ring.
fn ring_nesting(
    cdt: &Cdt,
    points: &[Point],
    ring_vids: &[Vec<u32>],
    adj: &[[u32; 3]],
    wall: &[[bool; 3]],
    wind: &[i32],
) -> Vec<(u32, u32)> {
    let n_faces = adj.len();
    // Regions: faces connected across non-constraint edges.
    let mut region = vec![NONE; n_faces];
    let mut count = 0u32;
    let mut stack = Vec::new();
    for f0 in 1..n_faces {
        if region[f0] != NONE {
            continue;
        }
        region[f0] = count;
        stack.push(f0);
        while let Some(f) = stack.pop() {
            for i in 0..3 {
                let g = adj[f][i] as usize;
                if g == 0 || region[g] != NONE || wall[f][i] {
                    continue;
                }
                region[g] = count;
                stack.push(g);
            }
        }
        count += 1;
    }
    // For each ring edge, the faces on its left (inside) and right.
    // (The first piece of the edge where collinear vertices split it.)
    let sides = |a: u32, b: u32| -> Option<(usize, usize)> {
        let first = walk_constraint(cdt, points, a, b)?.into_iter().next()?;
        let e = cdt.directed_edge(first);
        Some((e.face().fix().index(), e.rev().face().fix().index()))
    };
    let mut depth = vec![u32::MAX; ring_vids.len()];
    let mut owner = vec![NONE; count as usize];
    let mut outside: Vec<Option<usize>> = vec![None; ring_vids.len()];
    for (r, vids) in ring_vids.iter().enumerate() {
        let n = vids.len();
        let mut best: Option<(i32, usize, usize)> = None;
        for k in 0..n {
            if let Some((left, right)) = sides(vids[k], vids[(k + 1) % n]) {
                if left != 0 && best.is_none_or(|(w, _, _)| wind[left] < w) {
                    best = Some((wind[left], left, right));
                }
            }
        }
        if let Some((w, left, _)) = best {
            depth[r] = (w - 1).max(0) as u32;
            owner[region[left] as usize] = r as u32;
        }
        // A face just outside at depth(r) (the parent's region).
        for k in 0..n {
            if let Some((_, right)) = sides(vids[k], vids[(k + 1) % n]) {
                if right != 0 && wind[right] == depth[r] as i32 {
                    outside[r] = Some(right);
                    break;
                }
            }
        }
    }
    (0..ring_vids.len())
        .map(|r| {
            let parent = match outside[r] {
                Some(f) if depth[r] > 0 => owner[region[f] as usize],
                _ => NONE,
            };
            (depth[r], parent)
        })
        .collect()
}

/// The sub-edges of the CDT that make up the constraint from `a` to `b`
/// (split at vertices lying on it), as directed edges from `a` towards `b`.
pub(crate) fn walk_constraint(
    cdt: &Cdt,
    points: &[Point],
    a: u32,
    b: u32,
) -> Option<Vec<FixedDirectedEdgeHandle>> {
    let (pa, pb) = (points[a as usize], points[b as usize]);
    let mut out = Vec::new();
    let mut v = a;
    let mut guard = 0usize;
    while v != b {
        guard += 1;
        if guard > points.len() {
            return None;
        }
        let vh = cdt.vertex(FixedVertexHandle::from_index(v as usize));
        let pv = points[v as usize];
        let mut next = None;
        for e in vh.out_edges() {
            let w = e.to().fix().index() as u32;
            let pw = points[w as usize];
            if w == b
                || (orient(pa, pb, pw) == Orientation::Collinear
                    && pw != pv
                    && collinear_between(pv, pb, pw))
            {
                next = Some((e.fix(), w));
                if w == b {
                    break;
                }
            }
        }
        let (e, w) = next?;
        out.push(e);
        v = w;
    }
    Some(out)
}

fn centroid(points: &[Point], t: [u32; 3]) -> Point {
    let [a, b, c] = t.map(|v| points[v as usize]);
    Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0)
}

fn names(ids: &[RingId]) -> String {
    ids.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

fn nesting_error(rings: &[CleanRing], at: Point, total: i32) -> DomainError {
    let inside = rings_containing(rings, at);
    let (x, y) = (at.x, at.y);
    if total >= 2 {
        let ids: Vec<RingId> = inside
            .into_iter()
            .filter(|r| r.role == RingRole::Outer)
            .collect();
        DomainError::PolygonsOverlap {
            rings: names(&ids),
            x,
            y,
        }
    } else {
        let holes: Vec<RingId> = inside
            .iter()
            .copied()
            .filter(|r| r.role != RingRole::Outer)
            .collect();
        // Negative winding: more holes than outer rings contain the point.
        // One hole there (and no outer ring) is a hole outside; several are
        // holes overlapping.
        if holes.len() <= 1 {
            DomainError::HoleOutside {
                ring: holes.first().copied().unwrap_or(RingId {
                    polygon: 0,
                    role: RingRole::Hole(0),
                }),
            }
        } else {
            DomainError::HolesOverlap {
                rings: names(&holes),
                x,
                y,
            }
        }
    }
}

/// The error for a constraint edge `a → b` that crosses another: finds the
/// crossing pair of ring edges by brute force (only on this error path).
fn crossing_error(
    rings: &[CleanRing],
    ring_vids: &[Vec<u32>],
    points: &[Point],
    a: u32,
    b: u32,
) -> DomainError {
    use crate::predicates::{segment_intersection, SegmentIntersection};
    let (pa, pb) = (points[a as usize], points[b as usize]);
    let mut first: Option<(usize, usize)> = None;
    for (ri, vids) in ring_vids.iter().enumerate() {
        let n = vids.len();
        for k in 0..n {
            let (u, w) = (vids[k], vids[(k + 1) % n]);
            if (u, w) == (a, b) || (u, w) == (b, a) {
                first.get_or_insert((ri, k));
            }
        }
    }
    let Some((ra, ka)) = first else {
        return DomainError::Triangulation("crossing constraint not found".into());
    };
    for (ri, vids) in ring_vids.iter().enumerate() {
        let n = vids.len();
        for k in 0..n {
            let (u, w) = (points[vids[k] as usize], points[vids[(k + 1) % n] as usize]);
            if segment_intersection(pa, pb, u, w) == SegmentIntersection::Proper {
                let (ea, eb) = (rings[ra].input_edge(ka), rings[ri].input_edge(k));
                let at = crate::predicates::crossing_point(pa, pb, u, w);
                return if ri == ra {
                    DomainError::SelfIntersection {
                        ring: rings[ra].id,
                        edge_a: ea.min(eb),
                        edge_b: ea.max(eb),
                        how: Meeting::Cross,
                        x: at.x,
                        y: at.y,
                    }
                } else {
                    DomainError::RingsCross {
                        a: rings[ra].id,
                        b: rings[ri].id,
                        edge_a: ea,
                        edge_b: eb,
                        x: at.x,
                        y: at.y,
                    }
                };
            }
        }
    }
    DomainError::Triangulation("crossing edge not found".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::{rect, square};
    use crate::{Domain, PolygonWithHoles};
    use proptest::prelude::*;

    /// The rule [`Triangulation::connected`] answers, without its shortcuts:
    /// some free face of one point's closure in the component of one of the
    /// other's.
    fn connected_by_faces(t: &Triangulation, a: Anchor, b: Anchor) -> bool {
        t.anchor_faces(a).any(|f| {
            t.anchor_faces(b)
                .any(|g| t.component[f as usize] == t.component[g as usize])
        })
    }

    /// A room of squares on a grid, a second room beside it, and two holes
    /// meeting at a pinch point, open or closed.
    fn domains(squares: &[(u8, u8, f64)]) -> Vec<Domain> {
        let holes: Vec<_> = squares
            .iter()
            .map(|&(i, j, s)| square(1.0 + 5.0 * f64::from(i), 1.0 + 5.0 * f64::from(j), s))
            .collect();
        let room = || PolygonWithHoles::new(square(0.0, 0.0, 20.0), holes.clone());
        let pinch = || {
            PolygonWithHoles::new(
                rect(0.0, 0.0, 10.0, 10.0),
                vec![rect(0.0, 5.0, 5.0, 9.0), rect(5.0, 1.0, 10.0, 5.0)],
            )
        };
        vec![
            Domain::from_polygons(vec![room()]).unwrap(),
            Domain::from_polygons(vec![
                room(),
                PolygonWithHoles::new(rect(30.0, 0.0, 50.0, 20.0), vec![]),
            ])
            .unwrap(),
            Domain::from_polygons(vec![pinch()]).unwrap(),
            Domain::from_polygons_with(vec![pinch()], crate::PinchPoints::Closed).unwrap(),
        ]
    }

    proptest! {
        /// Whether two anchored points are connected is the rule of their
        /// faces' components, in one component or several, at vertices
        /// (pinch points among them) and in faces.
        #[test]
        fn connected_is_the_rule_of_the_anchors_faces(
            cells in proptest::collection::btree_set((0u8..4, 0u8..4), 0..6),
            side in 0.5f64..4.0,
            points in proptest::collection::vec((-1.0f64..51.0, -1.0f64..21.0), 1..12),
        ) {
            let squares: Vec<_> = cells.into_iter().map(|(i, j)| (i, j, side)).collect();
            for d in domains(&squares) {
                let t = d.triangulation();
                let anchors: Vec<Anchor> = points
                    .iter()
                    .map(|&(x, y)| Point::new(x, y))
                    .chain((0..t.points.len()).map(|v| t.vertex(v)))
                    .filter_map(|p| t.anchor(p).ok())
                    .collect();
                for &a in &anchors {
                    for &b in &anchors {
                        prop_assert_eq!(t.connected(a, b), connected_by_faces(t, a, b));
                    }
                }
            }
        }

        /// Every face's record holds what the face arrays hold: its
        /// corners, neighbours, dead end's exit and whether it is free.
        #[test]
        fn face_records_hold_the_face_arrays(
            cells in proptest::collection::btree_set((0u8..4, 0u8..4), 0..6),
            side in 0.5f64..4.0,
        ) {
            let squares: Vec<_> = cells.into_iter().map(|(i, j)| (i, j, side)).collect();
            for d in domains(&squares) {
                let t = d.triangulation();
                prop_assert_eq!(t.records.len(), t.tri.len());
                for (f, r) in t.records.iter().enumerate() {
                    prop_assert_eq!(r.v, t.tri[f]);
                    prop_assert_eq!(r.adj, t.adj[f]);
                    prop_assert_eq!(r.exit, t.exit[f]);
                    prop_assert_eq!(r.free, t.is_free(f as u32));
                }
            }
        }
    }
}
