//! Trees of ribbons laid out in one domain: the common skeleton of the
//! U-trap chain and of the gadget tree.
//!
//! The tracker starts at the end of a straight corridor of length d0 that
//! leads into the first ribbon's junction. A ribbon's q_a and q_b are the
//! junctions of its two children, which turn left and right by a quarter
//! turn (an H-tree whose arms grow with the depth), so that the children
//! of a ribbon lie on opposite sides of it and never meet; the branches of
//! the tree never rejoin. The builder checks that no two ribbons other
//! than a parent and its child come near each other; where they would, the
//! tree is too deep for this layout and the build fails with
//! [`GadgetError::Layout`].
//!
//! After the union of all pieces is a [`Domain`], the builder measures and
//! tunes: it moves every end point along its dead end (by a secant
//! iteration on the measured shortest-path length) until the path from the
//! ribbon's junction to it is as long as prescribed, to [`LENGTH_TOLERANCE`]
//! relative. Only named points move, never the walls.

use crate::ribbon::{thick, Frame, Heading, RibbonShape};
use crate::GadgetError;
use std::sync::Arc;
use trackability_geometry::{
    Domain, MeshEngine, Path, Point, PolygonWithHoles, ShortestPathEngine,
};

/// Relative accuracy of every tuned path length.
pub const LENGTH_TOLERANCE: f64 = 1e-9;

/// The most ribbons a tree may have before it is refused (memory: about
/// 150 vertices each).
pub const MAX_RIBBONS: usize = 4095;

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

    /// The measured path to an end.
    pub fn path(&self, end: End) -> &Path {
        &self.paths[end as usize]
    }
}

/// A tree of ribbons in one domain, with the tracker's start.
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

    /// The time a target needs to walk every phase when it moves in whole
    /// steps of `dt` and rests until the step ends at each phase's end.
    pub fn horizon(&self, dt: f64) -> f64 {
        let mut steps = vec![0.0f64; self.phases()];
        for b in &self.branches {
            steps[b.depth] = steps[b.depth].max((b.phase_length() / dt).ceil());
        }
        steps.iter().sum::<f64>() * dt
    }
}

/// What the tree builder needs to know of each ribbon.
pub(crate) struct TreePlan {
    /// d0.
    pub d0: f64,
    /// Number of phases.
    pub phases: usize,
    /// d_{i+1} from d_i.
    pub next_d: Box<dyn Fn(f64) -> f64>,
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

/// The union of convex pieces as one domain.
pub(crate) fn union_domain(pieces: &[Vec<Point>]) -> Result<Domain, GadgetError> {
    use geo::{LineString, Polygon};
    let polys: Vec<Polygon<f64>> = pieces
        .iter()
        .map(|p| {
            Polygon::new(
                LineString::from(p.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>()),
                vec![],
            )
        })
        .collect();
    let union = geo::unary_union(&polys);
    let ring = |r: &LineString<f64>| {
        let mut pts: Vec<Point> = r.0.iter().map(|c| Point::new(c.x, c.y)).collect();
        if pts.len() > 1 && pts.first() == pts.last() {
            pts.pop();
        }
        pts
    };
    let polygons: Vec<PolygonWithHoles> = union
        .0
        .iter()
        .map(|p| {
            PolygonWithHoles::new(ring(p.exterior()), p.interiors().iter().map(ring).collect())
        })
        .collect();
    if polygons.len() != 1 {
        return Err(GadgetError::Layout(format!(
            "the corridors form {} separate regions instead of one",
            polygons.len()
        )));
    }
    Ok(Domain::from_polygons(polygons)?)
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
            .map_err(|e| GadgetError::Certificate(format!("tuning an end point: {e}")))?
            .ok_or_else(|| GadgetError::Certificate("an end point is unreachable".into()))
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
        return Err(GadgetError::Certificate(format!(
            "an end point could not be tuned: measured {} for {}",
            path.length, length
        )));
    }
    Ok((x, path))
}

/// Lays out, unites and tunes a tree, twice: the first pass measures how
/// much shorter than their centerlines the paths to q_a and q_b are (the
/// corridors' width lets them cut corners) and the second lengthens the
/// side corridors' last turn by that much, so that the tuned end points,
/// where the next ribbons start, lie at the centers of their junctions.
pub(crate) fn build_tree(plan: &TreePlan) -> Result<BranchTree, GadgetError> {
    let first = build_pass(plan, &vec![0.0; plan.phases])?;
    let mut adjust = vec![0.0; plan.phases];
    for b in &first.branches {
        let local = b.shape.ends();
        let nominal = b.frame.at(local[0].0, local[0].1);
        adjust[b.depth] = (b.ends[0] - nominal).dot(&b.frame.dir(0.0, 1.0));
    }
    build_pass(plan, &adjust)
}

fn build_pass(plan: &TreePlan, turn_adjust: &[f64]) -> Result<BranchTree, GadgetError> {
    let ribbons = (1usize << plan.phases.min(30)) - 1;
    if plan.phases == 0 {
        return Err(GadgetError::Parameter {
            name: "k",
            value: 0.0,
            why: "at least one phase is needed",
        });
    }
    if ribbons > MAX_RIBBONS {
        return Err(GadgetError::Parameter {
            name: "k",
            value: plan.phases as f64,
            why: "too deep: 2^k - 1 ribbons would not fit in memory (at most 4095, k <= 12)",
        });
    }
    // Layout, parents first.
    let shape_at = |depth: usize, d: f64| {
        let mut s = (plan.shape)(d);
        s.turn_extra = turn_adjust[depth];
        s
    };
    let mut placed: Vec<Placed> = vec![Placed {
        depth: 0,
        d: plan.d0,
        shape: shape_at(0, plan.d0),
        frame: Frame {
            origin: Point::origin(),
            heading: Heading::East,
        },
        parent: None,
        children: [None, None],
    }];
    let mut i = 0;
    while i < placed.len() {
        if placed[i].depth + 1 < plan.phases {
            let d = (plan.next_d)(placed[i].d);
            let shape = shape_at(placed[i].depth + 1, d);
            let [qa, qb, _] = placed[i].shape.ends();
            let f = placed[i].frame;
            for (k, (end, (x, y), heading)) in [
                (End::A, qa, f.heading.left()),
                (End::B, qb, f.heading.right()),
            ]
            .into_iter()
            .enumerate()
            {
                placed[i].children[k] = Some(placed.len());
                placed.push(Placed {
                    depth: placed[i].depth + 1,
                    d,
                    shape,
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
    let start = Point::new(-plan.d0, 0.0);
    let start_piece = thick(start, Point::origin(), plan.start_half_width, true);
    let mut pieces = vec![start_piece.clone()];
    let mut boxes = vec![bbox(&[start_piece])];
    for p in &placed {
        let ps = p.shape.pieces(&p.frame);
        boxes.push(bbox(&ps));
        pieces.extend(ps);
    }
    // Only a parent and its child may touch. Box 0 is the start corridor
    // (the first ribbon's parent), box k >= 1 the ribbon placed[k - 1].
    let parent_of = |k: usize| (k > 0).then(|| placed[k - 1].parent.map_or(0, |(j, _)| j + 1));
    for a in 0..boxes.len() {
        for b in a + 1..boxes.len() {
            if parent_of(b) == Some(a) {
                continue;
            }
            let gap = 2.0 * plan.start_half_width;
            if overlap(boxes[a], boxes[b], gap) {
                let name = |k: usize| {
                    if k == 0 {
                        "the start corridor".to_string()
                    } else {
                        format!("the ribbon at depth {}", placed[k - 1].depth)
                    }
                };
                return Err(GadgetError::Layout(format!(
                    "{} and {} overlap: with {} phases the arms outgrow this H-tree layout \
                     (they grow by d_(i+1)/d_i per level while the tree turns by quarter \
                     turns, so the deepest ones reach back across the tree)",
                    name(a),
                    name(b),
                    plan.phases
                )));
            }
        }
    }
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
        let dirs = [
            p.frame.dir(0.0, 1.0),
            p.frame.dir(0.0, -1.0),
            p.frame.dir(1.0, 0.0),
        ];
        let mut ends = [Point::origin(); 3];
        let mut paths: Vec<Path> = Vec::with_capacity(3);
        for k in 0..3 {
            let guess = p.frame.at(local[k].0, local[k].1);
            let (x, path) = tune_end(&engine, root, guess, dirs[k], length)?;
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
        d0: plan.d0,
        branches,
    })
}
