//! The branch adversaries of the lower bounds among obstacles: the U-trap
//! target (T5) and the gadget target (T7). Both play a tree of ribbons
//! ([`trackability_gadgets::BranchTree`]) the same way:
//!
//! at the start of each phase the target sits at the ribbon's junction
//! Q(t_i). It forward-simulates a clone of the tracker through the whole
//! phase, feeding it the reports it will send (the points of the path to
//! q_c, at the arc length walked so far: the same whichever branch the
//! target takes, so the simulation is exact), sees where the tracker will
//! be at the phase's end, and walks the shortest path to whichever of q_a
//! and q_b is then farther from it. It moves `dt` along the path per step
//! and rests at the end until the step is over, so phases end on the step
//! grid; the next phase starts in the ribbon at that end. After the last
//! phase it stays.
//!
//! The reports are legal by construction: under Euclidean error the point
//! of c at arc length l is within the trap's width of the target (U-trap);
//! under path-proportionate error it is within d_i/lambda along shortest
//! paths (the gadget's property P2), and the distance never drops below
//! d_i. The simulator checks every report anyway.

use crate::obstacle::{MoveError, ObstacleAction, ObstacleTarget, ObstacleTracker, TargetView};
use std::sync::Arc;
use trackability_gadgets::{BranchTree, End};
use trackability_geometry::Point;

/// The branch adversary.
#[derive(Clone, Debug)]
pub struct BranchTarget {
    tree: Arc<BranchTree>,
    name: &'static str,
    sigma: f64,
    node: Option<usize>,
    step: u64,
    choice: End,
    choices: Vec<(usize, End)>,
    /// Tracker steps forward-simulated so far.
    simulated: u64,
}

impl BranchTarget {
    /// The U-trap target over a chain of traps, against a tracker of speed
    /// `sigma`.
    pub fn u_trap(tree: Arc<BranchTree>, sigma: f64) -> Self {
        Self::new(tree, "u-trap", sigma)
    }

    /// The gadget target over a tree of gadgets.
    pub fn gadget(tree: Arc<BranchTree>, sigma: f64) -> Self {
        Self::new(tree, "gadget", sigma)
    }

    fn new(tree: Arc<BranchTree>, name: &'static str, sigma: f64) -> Self {
        Self {
            tree,
            name,
            sigma,
            node: Some(0),
            step: 0,
            choice: End::A,
            choices: Vec::new(),
            simulated: 0,
        }
    }

    /// Where the target starts: the first junction.
    pub fn start(&self) -> Point {
        self.tree.branches[0].root
    }

    /// The branches taken so far: (ribbon, end).
    pub fn choices(&self) -> &[(usize, End)] {
        &self.choices
    }

    /// Runs a copy of the tracker through the phase of ribbon `node` and
    /// returns the end it will be farther from.
    fn choose(
        &self,
        view: &TargetView<'_>,
        node: usize,
        tracker: &dyn ObstacleTracker,
    ) -> Result<End, MoveError> {
        let (world, p, dt) = (view.world, view.p, view.dt);
        let b = &self.tree.branches[node];
        let c = b.path(End::C);
        let mut clone = tracker.box_clone();
        let mut pp = p;
        world.begin_walks_ahead();
        for j in 0..b.steps(dt) {
            let report = c.point_at(j as f64 * dt);
            let goal = clone.goal(&view.tracker_view(j, pp, report));
            pp = world.walk_ahead(pp, goal, self.sigma * dt)?;
        }
        let far = |e: End| -> Result<f64, MoveError> {
            let end = b.ends[e as usize];
            world
                .distance(pp, end)?
                .ok_or(MoveError::Unreachable { x: end.x, y: end.y })
        };
        Ok(if far(End::B)? > far(End::A)? {
            End::B
        } else {
            End::A
        })
    }
}

impl ObstacleTarget for BranchTarget {
    fn name(&self) -> &'static str {
        self.name
    }

    fn forward_steps(&self) -> u64 {
        self.simulated
    }

    fn act(
        &mut self,
        view: &TargetView<'_>,
        tracker: &dyn ObstacleTracker,
    ) -> Result<ObstacleAction, MoveError> {
        let (q, dt) = (view.q, view.dt);
        let Some(node) = self.node else {
            return Ok(ObstacleAction {
                report: q,
                next: q,
                phase_end: false,
            });
        };
        if self.step == 0 {
            self.choice = self.choose(view, node, tracker)?;
            self.simulated = self
                .simulated
                .saturating_add(self.tree.branches[node].steps(dt));
            self.choices.push((node, self.choice));
        }
        let b = &self.tree.branches[node];
        let path = b.path(self.choice);
        let report = b.path(End::C).point_at(self.step as f64 * dt);
        self.step += 1;
        let walked = self.step as f64 * dt;
        let phase_end = self.step >= b.steps(dt);
        let next = path.point_at(walked);
        if phase_end {
            self.node = b.children[self.choice as usize];
            self.step = 0;
        }
        Ok(ObstacleAction {
            report,
            next,
            phase_end,
        })
    }
}
