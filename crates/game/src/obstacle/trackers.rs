//! Trackers among obstacles: each names a goal per step, and the simulator
//! walks it there along the shortest path (so a tracker never leaves free
//! space). Twins of the plane game's trackers, prefixed `Geodesic`.

use super::World;
use crate::strategy::{TrackerError, TrackerParams};
use trackability_geometry::Point;

/// What a tracker among obstacles sees in one step.
#[derive(Clone, Copy)]
pub struct ObstacleView<'a> {
    /// The domain, the engine and what the environment tells
    /// ([`World::knowledge`]).
    pub world: &'a World,
    /// The time at the start of the step.
    pub t: f64,
    /// The time step.
    pub dt: f64,
    /// The tracker's speed limit.
    pub sigma: f64,
    /// The sensor's lambda.
    pub lambda: f64,
    /// The tracker's position.
    pub p: Point,
    /// This step's observation of the target.
    pub observed: Point,
}

/// A tracker among obstacles: each step it names a goal; the simulator
/// walks it toward the goal along the shortest path at speed `sigma`.
pub trait ObstacleTracker: Send {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// The goal for this step.
    fn goal(&mut self, view: &ObstacleView<'_>) -> Point;
    /// Whether the tracker started a new phase at the last call (for
    /// ModifiedGreedy's per-phase rates).
    fn phase_started(&self) -> bool {
        false
    }
    /// A copy in the same state.
    fn box_clone(&self) -> Box<dyn ObstacleTracker>;
}

/// GreedyTrack among obstacles: walk the shortest path to the observation.
#[derive(Clone, Copy, Debug, Default)]
pub struct GeodesicGreedy;

impl ObstacleTracker for GeodesicGreedy {
    fn name(&self) -> &'static str {
        "greedy"
    }
    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        v.observed
    }
    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(*self)
    }
}

/// ModifiedGreedy: at the start of a phase commit to the observation
/// Q~(t_i) and walk the shortest path to it; on arrival the next phase
/// starts with the current observation.
#[derive(Clone, Copy, Debug, Default)]
pub struct GeodesicModifiedGreedy {
    goal: Option<Point>,
    started: bool,
}

impl ObstacleTracker for GeodesicModifiedGreedy {
    fn name(&self) -> &'static str {
        "modified-greedy"
    }
    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        let (p, observed) = (v.p, v.observed);
        self.started = false;
        match self.goal {
            Some(g) if g != p => g,
            _ => {
                self.started = true;
                self.goal = Some(observed);
                observed
            }
        }
    }
    fn phase_started(&self) -> bool {
        self.started
    }
    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(*self)
    }
}

/// The trackers among obstacles that need nothing but their observations
/// (they play on any domain).
pub const OBSTACLE_TRACKERS: &[&str] = &["greedy", "modified-greedy", "predictive", "averaging"];

/// Every tracker name among obstacles: [`OBSTACLE_TRACKERS`] and the ones
/// that try something different, which need a tree or trap fixture's
/// [`super::Knowledge`] (delayed-greedy only for its default wait).
/// Reproduce plays them all on the trees.
pub const OBSTACLE_TRACKER_NAMES: &[&str] = &[
    "greedy",
    "modified-greedy",
    "predictive",
    "averaging",
    "delayed-greedy",
    "junction-wait",
    "best-response",
];

/// What a tracker may be built from besides its parameters.
#[derive(Clone, Copy, Debug)]
pub struct TrackerEnv<'a> {
    /// The sensor's lambda.
    pub lambda: f64,
    /// What the environment tells (a tree or trap fixture's).
    pub knowledge: Option<&'a super::Knowledge>,
}

/// A tracker among obstacles by name, with its parameters.
///
/// # Errors
/// An unknown name, a parameter the tracker does not take, or a default
/// the environment cannot give.
pub fn tracker_by_name(
    name: &str,
    params: &TrackerParams,
    env: &TrackerEnv<'_>,
) -> Result<Box<dyn ObstacleTracker>, TrackerError> {
    Ok(match name {
        "delayed-greedy" => {
            params.check("delayed-greedy", &["wait"])?;
            let wait = match (params.wait, env.knowledge) {
                (Some(w), _) => w,
                (None, Some(k)) => k.first_phase_length(env.lambda),
                (None, None) => {
                    return Err(TrackerError::NeedsKnowledge {
                        tracker: "delayed-greedy",
                        what: "--wait W is needed (its default, the first phase's duration, \
                               exists only on tree and trap fixtures)",
                    })
                }
            };
            Box::new(GeodesicDelayedGreedy { wait })
        }
        "junction-wait" | "best-response" => {
            let name = if name == "junction-wait" {
                "junction-wait"
            } else {
                "best-response"
            };
            params.check(name, &[])?;
            let Some(k) = env.knowledge else {
                return Err(TrackerError::NeedsKnowledge {
                    tracker: name,
                    what: "needs the junctions and branches that only a tree or trap fixture provides (--fixture with a gadget-tree or u-trap name)",
                });
            };
            let k = std::sync::Arc::new(k.clone());
            if name == "junction-wait" {
                Box::new(super::informed::JunctionWait::new(k))
            } else {
                Box::new(super::informed::BestResponse::new(k))
            }
        }
        "greedy" => {
            params.check("greedy", &[])?;
            Box::new(GeodesicGreedy)
        }
        "modified-greedy" => {
            params.check("modified-greedy", &[])?;
            Box::new(GeodesicModifiedGreedy::default())
        }
        "predictive" => {
            params.check("predictive", &["beta"])?;
            let mut t = GeodesicPredictive::default();
            t.beta = params.beta.unwrap_or(t.beta);
            Box::new(t)
        }
        "averaging" => {
            params.check("averaging", &["window"])?;
            let mut t = GeodesicAveraging::default();
            t.k = params.window.unwrap_or(t.k);
            Box::new(t)
        }
        _ => {
            return Err(TrackerError::Unknown {
                name: name.into(),
                known: OBSTACLE_TRACKER_NAMES,
            })
        }
    })
}

/// Stands still for `wait`, then chases greedily: a legal tracker that
/// gives up the first phase (against it a per-phase rate says little; the
/// cumulative growth is what the theorem bounds).
#[derive(Clone, Copy, Debug)]
pub struct GeodesicDelayedGreedy {
    /// How long it stands still.
    pub wait: f64,
}

impl ObstacleTracker for GeodesicDelayedGreedy {
    fn name(&self) -> &'static str {
        "delayed-greedy"
    }
    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        if v.t < self.wait {
            v.p
        } else {
            v.observed
        }
    }
    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(*self)
    }
}

/// A predictive pursuer among obstacles: estimates the observation's
/// heading (exponential smoothing) and aims as far ahead of the observation
/// along it as the observation is from the tracker, if that point is in
/// free space and in sight of the observation; otherwise at the
/// observation.
#[derive(Clone, Copy, Debug)]
pub struct GeodesicPredictive {
    last: Option<Point>,
    velocity: nalgebra::Vector2<f64>,
    /// Smoothing weight of the newest displacement sample.
    pub beta: f64,
}

impl Default for GeodesicPredictive {
    fn default() -> Self {
        Self {
            last: None,
            velocity: nalgebra::Vector2::zeros(),
            beta: 0.1,
        }
    }
}

impl ObstacleTracker for GeodesicPredictive {
    fn name(&self) -> &'static str {
        "predictive"
    }
    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        let (world, p, observed) = (v.world, v.p, v.observed);
        if let Some(last) = self.last {
            self.velocity = self.velocity * (1.0 - self.beta) + (observed - last) * self.beta;
        }
        self.last = Some(observed);
        // Players have equal speeds: a target that keeps its heading is
        // met about as far ahead of the observation as the tracker is
        // behind it.
        let speed = self.velocity.norm();
        if speed == 0.0 {
            return observed;
        }
        let aim = observed + self.velocity * ((observed - p).norm() / speed);
        if world.domain.contains(aim) && world.domain.sight(observed, aim).is_visible() {
            aim
        } else {
            observed
        }
    }
    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(*self)
    }
}

/// Heads for the recent observation nearest to the mean of the last `k`
/// (the plane game's averaging tracker, kept in free space by aiming at an
/// observation rather than at the mean itself).
#[derive(Clone, Debug)]
pub struct GeodesicAveraging {
    window: std::collections::VecDeque<Point>,
    /// Number of observations averaged.
    pub k: usize,
}

impl Default for GeodesicAveraging {
    fn default() -> Self {
        Self {
            window: std::collections::VecDeque::new(),
            k: 10,
        }
    }
}

impl ObstacleTracker for GeodesicAveraging {
    fn name(&self) -> &'static str {
        "averaging"
    }
    fn goal(&mut self, v: &ObstacleView<'_>) -> Point {
        let observed = v.observed;
        self.window.push_back(observed);
        while self.window.len() > self.k.max(1) {
            self.window.pop_front();
        }
        let n = self.window.len() as f64;
        let mean = self
            .window
            .iter()
            .fold(nalgebra::Vector2::zeros(), |s, q| s + q.coords)
            / n;
        self.window
            .iter()
            .copied()
            .min_by(|a, b| {
                (a.coords - mean)
                    .norm()
                    .total_cmp(&(b.coords - mean).norm())
            })
            .unwrap_or(observed)
    }
    fn box_clone(&self) -> Box<dyn ObstacleTracker> {
        Box::new(self.clone())
    }
}
