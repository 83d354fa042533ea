//! Trackers among obstacles: each names a goal per step, and the simulator
//! walks it there along the shortest path (so a tracker never leaves free
//! space). Twins of the plane game's trackers, prefixed `Geodesic`.

use super::World;
use trackability_geometry::Point;

/// A tracker among obstacles: each step it names a goal; the simulator
/// walks it toward the goal along the shortest path at speed `sigma`.
pub trait ObstacleTracker: Send {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// The goal for this step, given the position and the observation.
    fn goal(&mut self, world: &World, p: Point, observed: Point) -> Point;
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
    fn goal(&mut self, _w: &World, _p: Point, observed: Point) -> Point {
        observed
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
    fn goal(&mut self, _w: &World, p: Point, observed: Point) -> Point {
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

/// The names of the trackers among obstacles.
pub const OBSTACLE_TRACKERS: &[&str] = &["greedy", "modified-greedy", "predictive", "averaging"];

/// A tracker among obstacles by name.
pub fn tracker_by_name(name: &str) -> Option<Box<dyn ObstacleTracker>> {
    Some(match name {
        "greedy" => Box::new(GeodesicGreedy),
        "modified-greedy" => Box::new(GeodesicModifiedGreedy::default()),
        "predictive" => Box::new(GeodesicPredictive::default()),
        "averaging" => Box::new(GeodesicAveraging::default()),
        _ => return None,
    })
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
    fn goal(&mut self, world: &World, p: Point, observed: Point) -> Point {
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
    fn goal(&mut self, _w: &World, _p: Point, observed: Point) -> Point {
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
