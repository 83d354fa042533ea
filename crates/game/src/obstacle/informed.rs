//! Trackers that read what a tree or trap chain tells ([`Knowledge`]):
//! junction-wait (the U-trap's best response) and best-response (the
//! minimax point of each phase). They know more than the paper's tracker,
//! which only makes the lower-bound rows they play stronger.
//!
//! Both follow the phase schedule of the branch targets: phase k ends
//! after [`Knowledge::phase_end_steps`] steps, and at its start the target
//! stands at the junction of a ribbon of depth k; the tracker takes the
//! ribbon whose junction is nearest (along shortest paths) to the first
//! report of the phase. After the last phase both chase the report.

use super::{Knowledge, ObstacleTracker, ObstacleView};
use std::sync::Arc;
use trackability_geometry::Point;

/// Where a tracker is in the tree's schedule.
#[derive(Clone, Debug, Default)]
struct Schedule {
    /// Steps after which each phase ends (computed at the first step,
    /// from its dt).
    ends: Option<Vec<u64>>,
    /// The phase of the last step seen, and the ribbon taken for it.
    current: Option<(usize, Option<usize>)>,
}

/// The step of a view: its time in whole steps.
fn step_of(v: &ObstacleView<'_>) -> u64 {
    (v.t / v.dt).round() as u64
}

/// A step's place in the tree's schedule.
struct Place {
    /// The ribbon taken for this phase (`None` if no junction of its depth
    /// can be reached from the report).
    node: Option<usize>,
    /// Whether the phase starts at this step.
    new: bool,
    /// The steps left in the phase, this one included.
    steps_left: u64,
}

impl Schedule {
    /// Where this step is (`None` after the last phase). At a phase's first
    /// step the ribbon is chosen: the one of that depth whose junction is
    /// nearest the report. (The simulator checks reports before trackers
    /// see them, so the report is in free space; a failed query leaves no
    /// ribbon, and the tracker chases the report.)
    fn place(&mut self, knowledge: &Knowledge, v: &ObstacleView<'_>) -> Option<Place> {
        let (phase, new) = self.phase(knowledge, v);
        let (depth, steps_left) = phase?;
        if new {
            let node = knowledge
                .nearest_branch(v.world, depth, v.observed)
                .unwrap_or(None);
            self.current = Some((depth, node));
        }
        Some(Place {
            node: self.current.and_then(|(_, n)| n),
            new,
            steps_left,
        })
    }

    /// The phase of this step and the steps left in it (`None` after the
    /// last phase), and whether the phase starts here.
    fn phase(
        &mut self,
        knowledge: &Knowledge,
        v: &ObstacleView<'_>,
    ) -> (Option<(usize, u64)>, bool) {
        let ends = self
            .ends
            .get_or_insert_with(|| knowledge.phase_end_steps(v.dt));
        let k = step_of(v);
        let phase = ends.iter().position(|&e| k < e).map(|i| (i, ends[i] - k));
        let new = match (phase, self.current) {
            (Some((i, _)), Some((j, _))) => i != j,
            (Some(_), None) => true,
            (None, _) => false,
        };
        (phase, new)
    }
}

/// The Euclidean distance from `x` to the polyline `path` (a lower bound
/// of the geodesic distance).
fn distance_to_polyline(x: Point, path: &[Point]) -> f64 {
    if path.len() == 1 {
        return (x - path[0]).norm();
    }
    path.windows(2)
        .map(|w| (trackability_geometry::nearest_on_segment(w[0], w[1], x) - x).norm())
        .fold(f64::INFINITY, f64::min)
}

/// Walks to the junction of the target's ribbon and waits there until the
/// reports rule out every branch but one, then walks that branch to its
/// end; at the phase's end it takes the next ribbon's junction. A branch is
/// ruled out when the report is farther from its path (in the plane: a
/// lower bound of the geodesic distance) than the error can be, `d_g(P,
/// report)/(lambda - 1)` (the bound D/lambda with D <= d_g(P, report) +
/// D/lambda; sound for Euclidean and path-proportionate error alike).
///
/// On the U-trap chain and the gadget tree the reports follow the corridor
/// to q_c, within the error of both branches, so nothing is ever ruled
/// out: the tracker waits at each junction through the whole phase and the
/// target ends the phase a branch's length away. On the trap chain that is
/// the best response (the rate is exactly the trap's c = 1/2); on the
/// gadget tree waiting gives away the phase.
#[derive(Clone, Debug)]
pub struct JunctionWait {
    knowledge: Arc<Knowledge>,
    schedule: Schedule,
    /// The branch (0: a, 1: b) the reports left, once only one is left.
    follow: Option<usize>,
}

impl JunctionWait {
    /// A junction-wait tracker told `knowledge`.
    pub fn new(knowledge: Arc<Knowledge>) -> Self {
        Self {
            knowledge,
            schedule: Schedule::default(),
            follow: None,
        }
    }
}

impl ObstacleTracker for JunctionWait {
    fn name(&self) -> &'static str {
        "junction-wait"
    }

    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        let Some(place) = self.schedule.place(&self.knowledge, v) else {
            return v.observed;
        };
        if place.new {
            self.follow = None;
        }
        let Some(node) = place.node else {
            return v.observed;
        };
        let b = &self.knowledge.branches[node];
        if let Some(end) = self.follow {
            return b.ends[end];
        }
        let error = match v.world.distance(v.p, v.observed) {
            Ok(Some(d)) if v.lambda > 1.0 => d / (v.lambda - 1.0),
            _ => f64::INFINITY,
        };
        let left: Vec<usize> = (0..2)
            .filter(|&e| distance_to_polyline(v.observed, &b.paths[e]) <= error)
            .collect();
        match left.as_slice() {
            [one] => {
                self.follow = Some(*one);
                b.ends[*one]
            }
            [] => v.observed,
            _ => b.root,
        }
    }

    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(self.clone())
    }
}

/// At the start of each phase, picks among the ribbon's sample points
/// ([`super::KnownBranch::samples`]) the one that minimises the larger
/// geodesic distance to q_a and q_b it can guarantee by the phase's end,
/// and walks there. A point x reachable in time counts `max(d(x, q_a),
/// d(x, q_b))`; one farther than the walk left, `sigma dt` times the steps
/// of the phase, counts that plus the shortfall (the tracker stops short
/// on the path to it, and the distances are 1-Lipschitz). Ties go to the
/// first point. Three queries per sample point and one path per phase (at
/// most [`super::MAX_BRANCH_SAMPLES`] points), one short walk per step.
/// Without a ribbon or a measurable sample it chases the report.
#[derive(Clone, Debug)]
pub struct BestResponse {
    knowledge: Arc<Knowledge>,
    schedule: Schedule,
    /// The shortest path to this phase's point and how far along it the
    /// tracker has walked: each step names the point one step further on
    /// it (a subpath of a shortest path is one, so the walk is the same as
    /// toward the point itself, and each step's search is short).
    route: Option<(trackability_geometry::Path, f64)>,
    /// Minimax points already chosen, shared with this tracker's copies
    /// (a target's forward simulation asks the same question at the same
    /// phase start): a pure function of (ribbon, position, walk left).
    chosen: Arc<std::sync::Mutex<MinimaxMemory>>,
}

/// What a minimax choice depends on: the ribbon, the tracker's position
/// and the walk left, bit for bit.
type MinimaxKey = (usize, u64, u64, u64);

/// The minimax points chosen so far, by what they depend on.
type MinimaxMemory = Vec<(MinimaxKey, Option<Point>)>;

impl BestResponse {
    /// A best-response tracker told `knowledge`.
    pub fn new(knowledge: Arc<Knowledge>) -> Self {
        Self {
            knowledge,
            schedule: Schedule::default(),
            route: None,
            chosen: Arc::default(),
        }
    }

    /// [`Self::minimax`], from the shared memory when a copy asked first.
    fn remembered_minimax(&self, v: &ObstacleView<'_>, node: usize, walk: f64) -> Option<Point> {
        let key = (node, v.p.x.to_bits(), v.p.y.to_bits(), walk.to_bits());
        let known = self
            .chosen
            .lock()
            .ok()
            .and_then(|c| c.iter().find(|(k, _)| *k == key).map(|(_, x)| *x));
        if let Some(x) = known {
            return x;
        }
        let x = self.minimax(v, node, walk);
        if let Ok(mut c) = self.chosen.lock() {
            c.push((key, x));
        }
        x
    }

    /// The minimax sample of ribbon `node` for a tracker at `v.p` with
    /// `walk` left to walk (three point-to-point queries per sample: the
    /// engine's one-to-many search explores the whole tree, slower here);
    /// `None` if no sample can be measured.
    fn minimax(&self, v: &ObstacleView<'_>, node: usize, walk: f64) -> Option<Point> {
        let b = &self.knowledge.branches[node];
        let d = |x: Point, y: Point| v.world.distance(x, y).ok().flatten();
        let mut best: Option<(f64, Point)> = None;
        for &x in &b.samples {
            let (Some(to_x), Some(da), Some(db)) = (d(v.p, x), d(b.ends[0], x), d(b.ends[1], x))
            else {
                continue;
            };
            let score = da.max(db) + (to_x - walk).max(0.0);
            if best.is_none_or(|(s, _)| score < s) {
                best = Some((score, x));
            }
        }
        best.map(|(_, x)| x)
    }
}

impl ObstacleTracker for BestResponse {
    fn name(&self) -> &'static str {
        "best-response"
    }

    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        let Some(place) = self.schedule.place(&self.knowledge, v) else {
            return v.observed;
        };
        if place.new {
            let walk = v.sigma * v.dt * place.steps_left as f64;
            let goal = place.node.and_then(|n| self.remembered_minimax(v, n, walk));
            self.route = goal
                .and_then(|g| v.world.path(v.p, g).ok().flatten())
                .map(|path| (path, 0.0));
        }
        match &mut self.route {
            Some((path, walked)) => {
                *walked = (*walked + v.sigma * v.dt).min(path.length);
                path.point_at(*walked)
            }
            None => v.observed,
        }
    }

    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(self.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distance_to_a_polyline_is_to_its_nearest_segment() {
        let path = [
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
        ];
        assert_eq!(distance_to_polyline(Point::new(1.0, 1.0), &path), 1.0);
        assert_eq!(
            distance_to_polyline(Point::new(3.0, 3.0), &path),
            2f64.sqrt()
        );
        assert_eq!(distance_to_polyline(Point::new(-1.0, 0.0), &path[..1]), 1.0);
    }
}
