//! Trees of ribbons laid out in one domain: the common skeleton of the
//! U-trap chain and of the gadget tree.
//!
//! The tracker starts at the end of a straight corridor of length d0 that
//! leads into the first ribbon's junction. A ribbon's q_a and q_b are the
//! junctions of its two children. The first ribbon runs east; a child
//! leaves its junction at a quarter turn (north from q_a, south from q_b),
//! runs a leg and bends back east (see [`crate::ribbon::Bend`]), so that
//! every body runs east and the tree spreads like a drawing of a binary
//! tree: the legs are as long as the subtrees below need to clear each
//! other (twice the half-height of a child's subtree, which doubles per
//! level). The branches never rejoin. The legs grow like 2^k sep while the
//! ribbons are about d long (sep ~ d/lambda), so for deeper trees the first
//! depths run straight instead ([`MAX_STRAIGHT_DEPTHS`]): depth 1's ribbons
//! part north and south of the first ribbon's end without a bend, and only
//! the depths below spread, each half of the tree in its own half-plane,
//! so the doubling starts one level lower. The builder checks that no two
//! ribbons other than a parent and its child come near each other, and
//! that every leg fits its ribbon, and takes the first layout that passes;
//! where none does, the tree is too deep at these parameters and the build
//! fails with [`GadgetError::Layout`] or [`GadgetError::Crowded`]. For the
//! gadget tree (which may also narrow its ribbons, see
//! [`crate::SEP_DIVISORS`]): k = 6 fits at lambda 2, 4 and 8,
//! k = 7 at lambda 4 and 8.
//!
//! After the union of all pieces is a [`Domain`], the builder measures and
//! tunes: it moves every end point along its dead end (by a secant
//! iteration on the measured shortest-path length) until the path from the
//! ribbon's junction to it is as long as prescribed, to [`LENGTH_TOLERANCE`]
//! relative. Only named points move, never the walls.

use crate::ribbon::{thick, Bend, Frame, Heading, RibbonShape};
use crate::{GadgetError, Property};
use std::sync::Arc;
use trackability_geometry::{
    Domain, MeshEngine, Path, Point, PolygonWithHoles, ShortestPathEngine,
};

/// Relative accuracy of every tuned path length.
pub const LENGTH_TOLERANCE: f64 = 1e-9;

/// The most ribbons a tree may have before it is refused (memory: about
/// 150 vertices each).
pub const MAX_RIBBONS: usize = 4095;

/// Steps of `dt` a phase of `length` lasts: rounded up to whole steps (one
/// rule for the branch targets, the trees' horizons and the trackers told
/// the schedule).
pub fn phase_steps(length: f64, dt: f64) -> u64 {
    (length / dt).ceil() as u64
}

/// Which end of a ribbon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// q_a (to the left).
    A,
    /// q_b (to the right).
    B,
    /// q_c (straight ahead, a dead end).
    C,
}

/// One ribbon of a tree, as built and measured.
#[derive(Clone, Debug)]
pub struct Branch {
    /// Depth in the tree (0 for the first).
    pub depth: usize,
    /// The design distance d_i of its phase.
    pub d: f64,
    /// The prescribed length of the paths to q_a, q_b and q_c.
    pub length: f64,
    /// The junction where its phase starts.
    pub root: Point,
    /// q_a, q_b, q_c (tuned).
    pub ends: [Point; 3],
    /// The measured shortest paths from `root` to q_a, q_b and q_c.
    pub paths: [Path; 3],
    /// The ribbons that start at q_a and at q_b.
    pub children: [Option<usize>; 2],
    /// The ribbon this one starts in, and at which end.
    pub parent: Option<(usize, End)>,
    /// The shape built.
    pub shape: RibbonShape,
    /// Where it was placed.
    pub frame: Frame,
}

impl Branch {
    /// How long a target needs for this phase: the longer of the measured
    /// paths to q_a and q_b.
    pub fn phase_length(&self) -> f64 {
        self.paths[0].length.max(self.paths[1].length)
    }

    /// Steps of `dt` a target needs for this phase: the phase length
    /// rounded up to whole steps (it rests at the end until the step is
    /// over).
    pub fn steps(&self, dt: f64) -> u64 {
        phase_steps(self.phase_length(), dt)
    }

    /// The measured path to an end.
    pub fn path(&self, end: End) -> &Path {
        &self.paths[end as usize]
    }
}

/// A tree of ribbons in one domain, with the tracker's start.
///
/// Layout: the first ribbon runs east from the start corridor; a child
/// leaves its parent's end at a quarter turn (north from q_a, south from
/// q_b), runs a leg and bends back to its parent's heading, so the tree
/// spreads like a drawing of a binary tree, the legs as long as the
/// subtrees below need to clear each other (they double per level). Where
/// the legs would not fit their ribbons, or subtrees would come too near,
/// the first [`BranchTree::straight_depths`] depths (at most
/// [`MAX_STRAIGHT_DEPTHS`]) run straight on without a bend instead, so
/// that each half of the tree spreads in its own half-plane and the
/// doubling starts lower. Only a parent and its child ever touch; the
/// builder checks it, and refuses a tree no layout holds.
#[derive(Clone, Debug)]
pub struct BranchTree {
    /// Free space.
    pub domain: Arc<Domain>,
    /// The tracker's start, at geodesic distance d0 from the first junction.
    pub start: Point,
    /// d0.
    pub d0: f64,
    /// The ribbons, parents before children (index 0 is the first phase).
    pub branches: Vec<Branch>,
    /// How many depths below the first ribbon run straight on from their
    /// parent's end instead of spreading (0 for a tree that fits the
    /// drawing of a binary tree; see [`MAX_STRAIGHT_DEPTHS`]).
    pub straight_depths: usize,
}

impl BranchTree {
    /// The number of phases (the tree's depth).
    pub fn phases(&self) -> usize {
        self.branches.iter().map(|b| b.depth + 1).max().unwrap_or(0)
    }

    /// Vertices of the domain.
    pub fn vertex_count(&self) -> usize {
        self.domain.num_vertices()
    }

    /// Steps of `dt` each phase lasts: at depth k the most
    /// [`Branch::steps`] of its ribbons.
    pub fn phase_steps(&self, dt: f64) -> Vec<u64> {
        let mut steps = vec![0u64; self.phases()];
        for b in &self.branches {
            steps[b.depth] = steps[b.depth].max(b.steps(dt));
        }
        steps
    }

    /// The time a target needs to walk every phase when it moves in whole
    /// steps of `dt` and rests until the step ends at each phase's end.
    pub fn horizon(&self, dt: f64) -> f64 {
        self.phase_steps(dt).iter().sum::<u64>() as f64 * dt
    }

    /// The points near ribbon `branch`'s junction at which a tracker may
    /// end its phase, as P3 samples them: 49 points along each measured
    /// path up to arc length `reach`, 9 along each rung within `2 reach`
    /// of the junction, the domain's vertices within `reach`, and the
    /// centroid and edge midpoints of every free triangle with a corner
    /// within `reach`; only points in free space, in that order (the
    /// certificate and the best-response tracker read the same set).
    ///
    /// # Panics
    /// If `branch` is not an index of [`BranchTree::branches`].
    pub fn near_root_samples(&self, branch: usize, reach: f64) -> Vec<Point> {
        use trackability_geometry::FaceClass;
        let b = &self.branches[branch];
        let mut near: Vec<Point> = Vec::new();
        for path in &b.paths {
            for j in 0..=48 {
                near.push(path.point_at(reach * j as f64 / 48.0));
            }
        }
        for (c_end, side_end) in b.shape.rung_segments(&b.frame) {
            if (c_end - b.root).norm() > 2.0 * reach {
                continue;
            }
            for j in 0..=8 {
                let t = j as f64 / 8.0;
                near.push(c_end + (side_end - c_end) * t);
            }
        }
        near.extend(
            self.domain
                .polygons()
                .iter()
                .flat_map(|p| p.outer.iter().chain(p.holes.iter().flatten()).copied())
                .filter(|v| (*v - b.root).norm() <= reach),
        );
        for (t, class) in self.domain.triangulation().triangles() {
            if class != FaceClass::Free || t.iter().all(|v| (*v - b.root).norm() > reach) {
                continue;
            }
            near.push(Point::from((t[0].coords + t[1].coords + t[2].coords) / 3.0));
            for k in 0..3 {
                near.push(Point::from((t[k].coords + t[(k + 1) % 3].coords) / 2.0));
            }
        }
        near.retain(|p| self.domain.contains(*p));
        near
    }

    /// Samples that cover, with a certified radius, every point a tracker
    /// can reach from ribbon `branch`'s junction within `reach`: points
    /// along the longest edge of every free triangle that comes within
    /// `reach` of the junction (wide ones cut into pieces first), at most
    /// `reach` / [`COVER_SAMPLES`] apart, and the radius: every free point
    /// x with d(junction, x) <= reach lies within geodesic distance
    /// `radius` of one of them.
    ///
    /// Why it holds: such an x lies in a free triangle T within Euclidean
    /// distance `reach` of the junction, and in one of its pieces; the
    /// angles at a triangle's longest edge are acute, so x's foot y on that
    /// edge lies on it, at most the piece's height over it away; y is at
    /// most half a gap from a sample; the piece is convex and free, so the
    /// segment from x to that sample is free and its length is their
    /// geodesic distance. The radius is the largest height plus half gap.
    pub fn covering_samples(&self, branch: usize, reach: f64) -> (Vec<Point>, f64) {
        use trackability_geometry::FaceClass;
        let root = self.branches[branch].root;
        let h = reach / COVER_SAMPLES as f64;
        let mut samples = Vec::new();
        let mut radius: f64 = 0.0;
        for (t, class) in self.domain.triangulation().triangles() {
            if class != FaceClass::Free || triangle_distance(&t, root) > reach {
                continue;
            }
            // Wide triangles are cut into four by their edge midpoints until
            // each piece is at most reach / COVER_PIECES high over its
            // longest edge: each piece is convex and in the triangle, so the
            // argument holds piece by piece.
            let mut pieces = vec![t];
            while let Some(p) = pieces.pop() {
                if triangle_distance(&p, root) > reach {
                    continue;
                }
                let k = (0..3)
                    .max_by(|&i, &j| {
                        let len = |e: usize| (p[(e + 1) % 3] - p[e]).norm();
                        len(i).total_cmp(&len(j))
                    })
                    .unwrap_or(0);
                let (a, b) = (p[k], p[(k + 1) % 3]);
                let len = (b - a).norm();
                let area = ((p[1] - p[0]).perp(&(p[2] - p[0])) / 2.0).abs();
                let height = if len > 0.0 { 2.0 * area / len } else { 0.0 };
                if height > reach / COVER_PIECES as f64 {
                    let m = |a: Point, b: Point| Point::from((a.coords + b.coords) / 2.0);
                    let (m01, m12, m20) = (m(p[0], p[1]), m(p[1], p[2]), m(p[2], p[0]));
                    pieces.extend([
                        [p[0], m01, m20],
                        [m01, p[1], m12],
                        [m20, m12, p[2]],
                        [m01, m12, m20],
                    ]);
                    continue;
                }
                // Sampled a hair inside the piece (on its image under the
                // homothety about the opposite corner of ratio 1 -
                // COVER_SHRINK), so that no sample rounds out of free space
                // (a boundary edge's points would half of the time); that
                // adds at most COVER_SHRINK (height + length).
                let c = p[(k + 2) % 3];
                let (a, b) = (a + (c - a) * COVER_SHRINK, b + (c - b) * COVER_SHRINK);
                // Only the part of the edge that can hold the foot of an x
                // within reach: within reach + height + h of the junction.
                let Some((s0, s1)) = within_disk(a, b, root, reach + height + h) else {
                    continue;
                };
                let steps = ((s1 - s0) * len / h).ceil().max(1.0) as usize;
                // The gaps between the kept samples and to the interval's
                // ends (a point that rounds out of free space is left out and
                // widens its gap).
                let mut gap: f64 = 0.0;
                let mut last: Option<f64> = None;
                for j in 0..=steps {
                    let s = s0 + (s1 - s0) * j as f64 / steps as f64;
                    let q = a + (b - a) * s;
                    if self.domain.contains(q) {
                        gap = gap.max(last.map_or(2.0 * (s - s0), |l| s - l) * len);
                        last = Some(s);
                        samples.push(q);
                    }
                }
                gap = gap.max(last.map_or(2.0 * (s1 - s0), |l| 2.0 * (s1 - l)) * len);
                radius = radius.max(height + gap / 2.0 + COVER_SHRINK * (height + len));
            }
        }
        (samples, radius)
    }
}

/// The highest piece [`BranchTree::covering_samples`] samples along its
/// longest edge only: at most `reach` / 128 over it (higher triangles are
/// cut; the corridors' own triangles are lower).
pub const COVER_PIECES: usize = 128;

/// How far [`BranchTree::covering_samples`] pulls its samples in from the
/// edge towards the opposite corner (relative): far above rounding, far
/// below the radius.
pub const COVER_SHRINK: f64 = 1e-6;

/// The parameters [s0, s1] of the part of segment a + (b - a) s, s in
/// [0, 1], within distance `radius` of `c`, if any.
fn within_disk(a: Point, b: Point, c: Point, radius: f64) -> Option<(f64, f64)> {
    let ab = b - a;
    let (aa, bb) = (ab.norm_squared(), 2.0 * ab.dot(&(a - c)));
    let cc = (a - c).norm_squared() - radius * radius;
    if aa == 0.0 {
        return (cc <= 0.0).then_some((0.0, 1.0));
    }
    let disc = bb * bb - 4.0 * aa * cc;
    if disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    let (s0, s1) = ((-bb - root) / (2.0 * aa), (-bb + root) / (2.0 * aa));
    let (s0, s1) = (s0.max(0.0), s1.min(1.0));
    (s0 <= s1).then_some((s0, s1))
}

/// How finely [`BranchTree::covering_samples`] samples the longest
/// edges: at most `reach` / 128 apart, so the gaps add at most `reach` /
/// 256 to the radius (the pieces' height, at most `reach` /
/// [`COVER_PIECES`], adds the rest).
pub const COVER_SAMPLES: usize = 128;

/// The Euclidean distance from `p` to the closed triangle `t` (0 inside).
fn triangle_distance(t: &[Point; 3], p: Point) -> f64 {
    use trackability_geometry::predicates::{orient, Orientation};
    let ccw = orient(t[0], t[1], t[2]) != Orientation::Right;
    let inside = (0..3).all(|k| {
        let o = orient(t[k], t[(k + 1) % 3], p);
        o == Orientation::Collinear || (o == Orientation::Left) == ccw
    });
    if inside {
        return 0.0;
    }
    (0..3)
        .map(|k| segment_distance(t[k], t[(k + 1) % 3], p))
        .fold(f64::INFINITY, f64::min)
}

/// The Euclidean distance from `p` to the segment `[a, b]`.
fn segment_distance(a: Point, b: Point, p: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let s = if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    };
    (p - (a + ab * s)).norm()
}

/// What the tree builder needs to know of each ribbon.
pub(crate) struct TreePlan {
    /// The design distance d_i of each depth i (d_0 first; one per phase,
    /// from [`design_distances`]).
    pub distances: Vec<f64>,
    /// The ribbon of a phase with design distance d (its length included).
    pub shape: Box<dyn Fn(f64) -> RibbonShape>,
    /// Half-width of the start corridor.
    pub start_half_width: f64,
}

struct Placed {
    depth: usize,
    d: f64,
    shape: RibbonShape,
    frame: Frame,
    parent: Option<(usize, End)>,
    children: [Option<usize>; 2],
}

fn bbox(pieces: &[Vec<Point>]) -> (Point, Point) {
    // The box around every vertex of the pieces.
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pieces.iter().flatten() {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    (lo, hi)
}

fn overlap(a: (Point, Point), b: (Point, Point), gap: f64) -> bool {
    a.0.x < b.1.x + gap && b.0.x < a.1.x + gap && a.0.y < b.1.y + gap && b.0.y < a.1.y + gap
}

/// The union of convex pieces as one domain (the exact overlay: every
/// vertex the union does not cut is kept bit for bit).
pub(crate) fn union_domain(pieces: &[Vec<Point>]) -> Result<Domain, GadgetError> {
    let pieces: Vec<PolygonWithHoles> = pieces
        .iter()
        .map(|p| PolygonWithHoles::new(p.clone(), Vec::new()))
        .collect();
    let union = trackability_geometry::overlay::union(&pieces).map_err(GadgetError::Union)?;
    if union.polygons().len() != 1 {
        return Err(GadgetError::Regions(union.polygons().len()));
    }
    Ok(union)
}

/// Moves `guess` along `dir` until the shortest path from `from` to it is
/// `length` long (secant iteration on the measured length).
pub(crate) fn tune_end(
    engine: &MeshEngine,
    from: Point,
    guess: Point,
    dir: nalgebra::Vector2<f64>,
    length: f64,
) -> Result<(Point, Path), GadgetError> {
    let measure = |x: Point| -> Result<Path, GadgetError> {
        engine
            .shortest_path(from, x)
            .map_err(GadgetError::query("tuning an end point"))?
            .ok_or_else(|| GadgetError::unreachable("an end point being tuned"))
    };
    let mut x = guess;
    let mut path = measure(x)?;
    let mut slope = 1.0;
    for _ in 0..30 {
        let err = length - path.length;
        if err.abs() <= 1e-3 * LENGTH_TOLERANCE * length {
            break;
        }
        let step = err / slope;
        let x_next = x + dir * step;
        let next = measure(x_next)?;
        let change = next.length - path.length;
        if change.abs() > 0.0 && step.abs() > 0.0 {
            slope = (change / step).clamp(0.5, 1.0);
        }
        x = x_next;
        path = next;
    }
    if (path.length - length).abs() > LENGTH_TOLERANCE * length {
        return Err(GadgetError::Certificate {
            depth: 0,
            property: Property::Tuning,
            measured: path.length,
            limit: length,
        });
    }
    Ok((x, path))
}

/// The design distances of a tree of `phases` phases: d0, then each from
/// the last by `next` (in that order, so the values are the same on every
/// platform), after `phases` is checked.
///
/// # Errors
/// `phases` 0 or more than a tree of [`MAX_RIBBONS`] ribbons holds.
pub(crate) fn design_distances(
    d0: f64,
    phases: usize,
    next: impl Fn(f64) -> f64,
) -> Result<Vec<f64>, GadgetError> {
    check_phases(phases)?;
    let mut out = vec![d0];
    while out.len() < phases {
        out.push(next(out[out.len() - 1]));
    }
    Ok(out)
}

/// The number of ribbons of a tree of `phases` phases, or a typed error
/// when it has none or more than [`MAX_RIBBONS`].
fn check_phases(phases: usize) -> Result<usize, GadgetError> {
    if phases == 0 {
        return Err(GadgetError::Parameter {
            name: "k",
            value: 0.0,
            why: "at least one phase is needed",
        });
    }
    let ribbons = (1usize << phases.min(30)) - 1;
    if ribbons > MAX_RIBBONS {
        return Err(GadgetError::Parameter {
            name: "k",
            value: phases as f64,
            why: "too deep: 2^k - 1 ribbons would not fit in memory (at most 4095, k <= 12)",
        });
    }
    Ok(ribbons)
}

/// Lays out, unites and tunes a tree, in passes: each measures how much
/// shorter than their centerlines the paths to q_a and q_b are (the
/// corridors' width lets them cut corners) and the next lengthens the side
/// corridors' last turns by that much, so that the tuned end points, where
/// the next ribbons start, lie at the centers of their junctions.
pub(crate) fn build_tree(plan: &TreePlan) -> Result<BranchTree, GadgetError> {
    let ribbons = check_phases(plan.distances.len())?;
    check_size(plan)?;
    // Lengthen the side corridors' last turns by what the measured paths
    // fall short, until the tuned ends sit at their junctions' centers
    // (each pass moves the children, whose junctions change the corners
    // near the ends a little: a fixed-point iteration).
    let mut adjust = vec![[0.0; 2]; ribbons];
    let (straight, legs, placement) = layout(plan, &adjust)?;
    let mut tree = tune(plan, placement, straight)?;
    for _ in 0..4 {
        let mut worst: f64 = 0.0;
        for (i, b) in tree.branches.iter().enumerate() {
            let local = b.shape.ends();
            let dirs = b.shape.end_dirs();
            for k in 0..2 {
                let nominal = b.frame.at(local[k].0, local[k].1);
                let residual = (b.ends[k] - nominal).dot(&b.frame.dir(dirs[k].0, dirs[k].1));
                adjust[i][k] += residual;
                worst = worst.max(residual.abs());
            }
        }
        if worst <= 0.01 * plan.start_half_width {
            break;
        }
        tree = tune(plan, place(plan, &legs, &adjust)?, straight)?;
    }
    Ok(tree)
}

/// The cap on a gadget's vertices: the domain reader's default cap
/// (`trackability_geometry::io::DEFAULT_MAX_VERTICES`), so a gadget is never
/// larger than a domain file the tool would read.
pub const MAX_GADGET_VERTICES: usize = trackability_geometry::io::DEFAULT_MAX_VERTICES;

/// Refuses a tree whose ribbons would hold more than
/// [`MAX_GADGET_VERTICES`] vertices (every rung a quadrilateral, a few
/// dozen more per ribbon), counted before anything is allocated.
fn check_size(plan: &TreePlan) -> Result<(), GadgetError> {
    let mut vertices = 0.0;
    for (depth, &d) in plan.distances.iter().enumerate() {
        let shape = (plan.shape)(d);
        vertices += 2f64.powi(depth as i32) * (4.0 * shape.rung_count() + 64.0);
    }
    if vertices.is_nan() || vertices > MAX_GADGET_VERTICES as f64 {
        return Err(GadgetError::TooLarge {
            vertices,
            cap: MAX_GADGET_VERTICES,
        });
    }
    Ok(())
}

/// The most depths (after the first ribbon) whose ribbons run straight on
/// from their parent's end instead of spreading (see [`BranchTree`]): two
/// such depths cross the spreading axis twice, a third would lead the
/// subtrees back towards the first ribbon.
pub const MAX_STRAIGHT_DEPTHS: usize = 2;

/// How the ribbons of each depth leave their parent's end: `None` (depth 0
/// and the straight depths) runs on without a bend, `Some(leg)` runs `leg`
/// at a quarter turn and bends back to the parent's heading.
pub(crate) type Legs = Vec<Option<f64>>;

/// The layout of a tree: its legs and where every ribbon lies.
///
/// The first layout tried spreads every depth >= 1 (the drawing of a binary
/// tree, see the module doc): subtrees stack along one axis, so the legs
/// double per depth. Where they do not fit their ribbons, or subtrees come
/// too near each other, depths 1 .. s run straight for the least s <=
/// [`MAX_STRAIGHT_DEPTHS`] that fits: depth 1's two ribbons then part in
/// opposite directions (north and south of the first ribbon's end), depth
/// 2's (with s = 2) west and east of theirs, and only the depths below s
/// spread, each subtree in the half-plane its straight ribbons led it to. A
/// tree that fits without straight depths is laid out as it always was.
///
/// # Errors
/// The error of the last layout tried ([`GadgetError::Layout`] or
/// [`GadgetError::Crowded`]) when none fits.
fn layout(
    plan: &TreePlan,
    turn_adjust: &[[f64; 2]],
) -> Result<(usize, Legs, Placement), GadgetError> {
    let attempt = |straight: usize| {
        legs(plan, straight).and_then(|legs| {
            let placement = place(plan, &legs, turn_adjust)?;
            Ok((straight, legs, placement))
        })
    };
    let mut tried = attempt(0);
    for straight in 1..=MAX_STRAIGHT_DEPTHS.min(plan.distances.len().saturating_sub(1)) {
        if tried.is_ok() {
            break;
        }
        tried = attempt(straight);
    }
    tried
}

/// The legs of the spreading depths below `straight` straight ones: from
/// the half-height of the subtree below each depth (the room its ribbons
/// and their descendants take on either side of its body), the leg each
/// spreading depth runs before its bend, so that the subtrees of two
/// siblings clear each other.
fn legs(plan: &TreePlan, straight: usize) -> Result<Legs, GadgetError> {
    let k = plan.distances.len();
    let shapes: Vec<RibbonShape> = plan.distances.iter().map(|&d| (plan.shape)(d)).collect();
    // A ribbon's half-height about its body's centerline: the side
    // corridor, then the inner side's bump (sep more) or the end turn (its
    // length, the room to tune it and what the tuning adds, about a dozen
    // half-widths), then a corridor's width.
    let half = |s: &RibbonShape| {
        s.sep + s.sep.max(s.turn + s.end_room + 16.0 * s.half_width) + 4.0 * s.half_width
    };
    let mut ext = half(&shapes[k - 1]);
    let mut v = vec![None; k];
    for i in (straight + 1..k).rev() {
        let (parent, child) = (&shapes[i - 1], &shapes[i]);
        let gap = parent.sep;
        // Siblings' bodies lie sep + turn + leg above and below the parent's.
        let leg = child.leg_for(ext - parent.sep - parent.turn + gap);
        if leg > child.max_leg() {
            return Err(GadgetError::Layout {
                depth: i,
                leg_needed: leg,
                leg_available: child.max_leg(),
            });
        }
        v[i] = Some(leg);
        ext += parent.sep + parent.turn + leg;
        ext = ext.max(half(parent));
    }
    Ok(v)
}

/// Where every ribbon of a tree lies, and the convex pieces of its free
/// space.
pub(crate) struct Placement {
    placed: Vec<Placed>,
    pieces: Vec<Vec<Point>>,
    /// The tracker's start, at the far end of the start corridor.
    start: Point,
}

/// Places every ribbon with `legs` (parents first) and checks that only a
/// parent and its child come near each other.
///
/// # Errors
/// [`GadgetError::Crowded`] naming the depths of two ribbons that do.
fn place(plan: &TreePlan, legs: &Legs, turn_adjust: &[[f64; 2]]) -> Result<Placement, GadgetError> {
    let d0 = plan.distances[0];
    // Layout, parents first: the first ribbon heads east; every child turns
    // a quarter at its junction (left at q_a, right at q_b) and bends back
    // east after its leg, so that all bodies run east and the tree spreads
    // north and south like a drawing of a binary tree.
    let shape_of = |index: usize, depth: usize, d: f64, bend: Option<Bend>| {
        let mut s = (plan.shape)(d);
        s.turn_extra = turn_adjust[index];
        if depth > 0 {
            s.bend = bend;
        }
        s
    };
    let mut placed: Vec<Placed> = vec![Placed {
        depth: 0,
        d: d0,
        shape: shape_of(0, 0, d0, None),
        frame: Frame {
            origin: Point::origin(),
            heading: Heading::East,
        },
        parent: None,
        children: [None, None],
    }];
    let mut i = 0;
    while i < placed.len() {
        if placed[i].depth + 1 < plan.distances.len() {
            let depth = placed[i].depth + 1;
            let d = plan.distances[depth];
            let [qa, qb, _] = placed[i].shape.ends();
            let f = placed[i].frame;
            let last = placed[i].shape.final_heading(&f);
            for (k, (end, (x, y), heading, left)) in [
                (End::A, qa, last.left(), false),
                (End::B, qb, last.right(), true),
            ]
            .into_iter()
            .enumerate()
            {
                let index = placed.len();
                placed[i].children[k] = Some(index);
                placed.push(Placed {
                    depth,
                    d,
                    shape: shape_of(index, depth, d, legs[depth].map(|at| Bend { at, left })),
                    frame: Frame {
                        origin: f.at(x, y),
                        heading,
                    },
                    parent: Some((i, end)),
                    children: [None, None],
                });
            }
        }
        i += 1;
    }
    let start = Point::new(-d0, 0.0);
    let start_piece = thick(start, Point::origin(), plan.start_half_width, true);
    let mut pieces = vec![start_piece.clone()];
    // Per box (0: the start corridor, k >= 1: the ribbon placed[k - 1]) the
    // bounding boxes of its pieces, and of all of them.
    let mut groups: Vec<Vec<(Point, Point)>> = vec![vec![bbox(&[start_piece])]];
    for p in &placed {
        let ps = p.shape.pieces(&p.frame);
        groups.push(ps.iter().map(|q| bbox(std::slice::from_ref(q))).collect());
        pieces.extend(ps);
    }
    let boxes: Vec<(Point, Point)> = groups
        .iter()
        .map(|g| {
            g.iter().fold(
                (
                    Point::new(f64::INFINITY, f64::INFINITY),
                    Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
                ),
                |(lo, hi), (a, b)| {
                    (
                        Point::new(lo.x.min(a.x), lo.y.min(a.y)),
                        Point::new(hi.x.max(b.x), hi.y.max(b.y)),
                    )
                },
            )
        })
        .collect();
    // Only a parent and its child may touch.
    let parent_of = |k: usize| (k > 0).then(|| placed[k - 1].parent.map_or(0, |(j, _)| j + 1));
    let gap = 2.0 * plan.start_half_width;
    for a in 0..boxes.len() {
        for b in a + 1..boxes.len() {
            if parent_of(b) == Some(a) || !overlap(boxes[a], boxes[b], gap) {
                continue;
            }
            let touching = groups[a]
                .iter()
                .any(|pa| groups[b].iter().any(|pb| overlap(*pa, *pb, gap)));
            if touching {
                let depth = |k: usize| (k > 0).then(|| placed[k - 1].depth);
                return Err(GadgetError::Crowded {
                    a: depth(a),
                    b: depth(b).unwrap_or(0),
                    gap,
                });
            }
        }
    }
    Ok(Placement {
        placed,
        pieces,
        start,
    })
}

/// Unites a placement's pieces into one domain and tunes every end point
/// along its dead end until its path is as long as prescribed.
fn tune(
    plan: &TreePlan,
    placement: Placement,
    straight_depths: usize,
) -> Result<BranchTree, GadgetError> {
    let Placement {
        placed,
        pieces,
        start,
    } = placement;
    let domain = Arc::new(union_domain(&pieces)?);
    let engine = MeshEngine::new(domain.clone());
    let mut branches: Vec<Branch> = Vec::with_capacity(placed.len());
    for p in &placed {
        let root = match p.parent {
            None => Point::origin(),
            Some((j, end)) => branches[j].ends[end as usize],
        };
        let length = p.shape.length;
        let local = p.shape.ends();
        let dirs = p.shape.end_dirs().map(|(x, y)| p.frame.dir(x, y));
        let mut ends = [Point::origin(); 3];
        let mut paths: Vec<Path> = Vec::with_capacity(3);
        for k in 0..3 {
            let guess = p.frame.at(local[k].0, local[k].1);
            // The tuning's failure carries the ribbon's depth.
            let (x, path) =
                tune_end(&engine, root, guess, dirs[k], length).map_err(|e| match e {
                    GadgetError::Certificate {
                        property,
                        measured,
                        limit,
                        ..
                    } => GadgetError::Certificate {
                        depth: p.depth,
                        property,
                        measured,
                        limit,
                    },
                    other => other,
                })?;
            ends[k] = x;
            paths.push(path);
        }
        let paths: [Path; 3] = [paths[0].clone(), paths[1].clone(), paths[2].clone()];
        branches.push(Branch {
            depth: p.depth,
            d: p.d,
            length,
            root,
            ends,
            paths,
            children: p.children,
            parent: p.parent,
            shape: p.shape,
            frame: p.frame,
        });
    }
    Ok(BranchTree {
        domain,
        start,
        d0: plan.distances[0],
        branches,
        straight_depths,
    })
}
