//! The game among polygonal obstacles: players move along shortest paths
//! in free space, D(t) is the geodesic distance, and the error bound is
//! relative, measured in the plane (Euclidean: `|Q - Q~| <= |P - Q| /
//! lambda`, the report in free space) or along shortest paths
//! (path-proportionate: `d_g(Q, Q~) <= d_g(P, Q) / lambda`).
//!
//! Step k: the target reports `O_k` (checked: in free space, within the
//! bound), the tracker chooses a goal and the simulator walks it along the
//! shortest path toward the goal by `sigma dt` (so it never leaves free
//! space), and the target moves to `Q_{k+1}` (checked: in free space and at
//! most `dt` from `Q_k` along a shortest path, so that it may round a
//! corner within a step). Every rule is checked every step.

use crate::simulation::SPEED_TOLERANCE;

/// How far a shortest-path length computed by the mesh engine may be off,
/// relative to the domain's extent (its windows are cut by constructed
/// intersection points, each rounded). Used where the simulator checks a
/// length measured along shortest paths: the target's move around a corner
/// and the geodesic error of a report.
pub const PATH_LENGTH_TOLERANCE: f64 = 1e-12;
use std::sync::Arc;
use trackability_geometry::{Domain, MeshEngine, Path, Point, QueryError, ShortestPathEngine};

/// How report errors are measured among obstacles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleSensor {
    /// `|Q - Q~| <= |P - Q| / lambda` (both Euclidean), Q~ in free space.
    Euclidean {
        /// Localization precision, at least 1.
        lambda: f64,
    },
    /// `d_g(Q, Q~) <= d_g(P, Q) / lambda` (path-proportionate error).
    Geodesic {
        /// Localization precision, at least 1.
        lambda: f64,
    },
}

impl ObstacleSensor {
    /// lambda.
    pub fn lambda(&self) -> f64 {
        match *self {
            ObstacleSensor::Euclidean { lambda } | ObstacleSensor::Geodesic { lambda } => lambda,
        }
    }

    /// The command-line name.
    pub fn name(&self) -> &'static str {
        match self {
            ObstacleSensor::Euclidean { .. } => "relative",
            ObstacleSensor::Geodesic { .. } => "geodesic",
        }
    }
}

/// The state seen by strategies among obstacles.
pub struct World {
    /// The domain.
    pub domain: Arc<Domain>,
    /// The engine measuring geodesic distances and paths.
    pub engine: MeshEngine,
}

impl World {
    /// A world over a domain.
    pub fn new(domain: Arc<Domain>) -> Self {
        let engine = MeshEngine::new(domain.clone());
        Self { domain, engine }
    }

    /// The geodesic distance (None if unreachable or not in free space).
    pub fn distance(&self, a: Point, b: Point) -> Option<f64> {
        self.engine.distance(a, b).ok().flatten()
    }

    /// The shortest path.
    ///
    /// # Errors
    /// An endpoint not in free space.
    pub fn path(&self, a: Point, b: Point) -> Result<Option<Path>, QueryError> {
        self.engine.shortest_path(a, b)
    }
}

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
pub struct ModifiedGreedy {
    goal: Option<Point>,
    started: bool,
}

impl ObstacleTracker for ModifiedGreedy {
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
        "modified-greedy" => Box::new(ModifiedGreedy::default()),
        "predictive" => Box::new(Predictive::default()),
        "averaging" => Box::new(Averaging::default()),
        _ => return None,
    })
}

/// A predictive pursuer among obstacles: estimates the observation's
/// heading (exponential smoothing) and aims as far ahead of the observation
/// along it as the observation is from the tracker, if that point is in
/// free space and in sight of the observation; otherwise at the
/// observation.
#[derive(Clone, Copy, Debug)]
pub struct Predictive {
    last: Option<Point>,
    velocity: nalgebra::Vector2<f64>,
    /// Smoothing weight of the newest displacement sample.
    pub beta: f64,
}

impl Default for Predictive {
    fn default() -> Self {
        Self {
            last: None,
            velocity: nalgebra::Vector2::zeros(),
            beta: 0.1,
        }
    }
}

impl ObstacleTracker for Predictive {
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
pub struct Averaging {
    window: std::collections::VecDeque<Point>,
    /// Number of observations averaged.
    pub k: usize,
}

impl Default for Averaging {
    fn default() -> Self {
        Self {
            window: std::collections::VecDeque::new(),
            k: 10,
        }
    }
}

impl ObstacleTracker for Averaging {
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

/// What a target does in one step among obstacles.
#[derive(Clone, Copy, Debug)]
pub struct ObstacleAction {
    /// The report at the start of the step.
    pub report: Point,
    /// The position at the end of the step (a straight move of at most dt
    /// inside free space).
    pub next: Point,
    /// Whether a phase of the target's strategy ends with this step.
    pub phase_end: bool,
}

/// An evasion strategy among obstacles.
pub trait ObstacleTarget {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// One step. `d` is the current geodesic distance.
    fn act(
        &mut self,
        world: &World,
        p: Point,
        q: Point,
        d: f64,
        dt: f64,
        tracker: &dyn ObstacleTracker,
    ) -> ObstacleAction;
    /// How many tracker steps this target has forward-simulated so far
    /// (counted against [`ObstacleConfig::max_steps`]).
    fn forward_steps(&self) -> u64 {
        0
    }
}

/// Flees from the tracker at full speed, continuing the direction of the
/// shortest path from the tracker (turning as little as possible where a
/// wall is in the way), and reports the point ahead of it at the largest
/// allowed error (a straight free segment of length `(1 - margin) d / lambda`,
/// so the geodesic error is at most that): the case in which ModifiedGreedy's
/// phases are longest, the worst case of its bound.
#[derive(Clone, Copy, Debug)]
pub struct FleeAhead {
    /// lambda of the sensor (the target knows the bound).
    pub lambda: f64,
}

impl FleeAhead {
    fn direction(world: &World, p: Point, q: Point) -> Option<nalgebra::Vector2<f64>> {
        let path = world.path(p, q).ok().flatten()?;
        let n = path.points.len();
        let last = if n >= 2 { path.points[n - 2] } else { p };
        let d = q - last;
        let len = d.norm();
        (len > 0.0).then(|| d / len)
    }
}

impl ObstacleTarget for FleeAhead {
    fn name(&self) -> &'static str {
        "flee"
    }
    fn act(
        &mut self,
        world: &World,
        p: Point,
        q: Point,
        d: f64,
        dt: f64,
        _t: &dyn ObstacleTracker,
    ) -> ObstacleAction {
        let Some(u) = Self::direction(world, p, q) else {
            return ObstacleAction {
                report: q,
                next: q,
                phase_end: false,
            };
        };
        // Candidate headings: u, then turning by growing angles either way.
        let rot = |v: nalgebra::Vector2<f64>, deg: f64| {
            let (s, c) = deg.to_radians().sin_cos();
            nalgebra::Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
        };
        let mut next = q;
        let mut heading = u;
        'search: for k in 0..=18 {
            for sign in [1.0, -1.0] {
                let h = rot(u, sign * 10.0 * f64::from(k));
                let cand = q + h * dt;
                if world.domain.sight(q, cand).is_visible() {
                    next = cand;
                    heading = h;
                    break 'search;
                }
            }
        }
        // A straight visible report: its geodesic error is its length, and
        // |p - q| <= d keeps it inside the Euclidean bound too.
        let mut r = (1.0 - crate::sensor::ADVERSARY_MARGIN) * d.min((p - q).norm()) / self.lambda;
        let mut report = q;
        for _ in 0..30 {
            let cand = q + heading * r;
            if world.domain.sight(q, cand).is_visible() {
                report = cand;
                break;
            }
            r *= 0.5;
        }
        ObstacleAction {
            report,
            next,
            phase_end: false,
        }
    }
}

/// Visits waypoints in order along shortest paths at unit speed, one
/// straight piece per step, reporting the truth; then stays.
#[derive(Clone, Debug)]
pub struct Waypoints {
    points: Vec<Point>,
    next: usize,
}

impl Waypoints {
    /// A target visiting `points` in order.
    pub fn new(points: Vec<Point>) -> Self {
        Self { points, next: 0 }
    }
}

impl ObstacleTarget for Waypoints {
    fn name(&self) -> &'static str {
        "scripted"
    }
    fn act(
        &mut self,
        world: &World,
        _p: Point,
        q: Point,
        _d: f64,
        dt: f64,
        _t: &dyn ObstacleTracker,
    ) -> ObstacleAction {
        while self.next < self.points.len() && self.points[self.next] == q {
            self.next += 1;
        }
        let next = match self.points.get(self.next) {
            Some(&goal) => match world.path(q, goal) {
                Ok(Some(path)) => first_step(&path, dt),
                _ => q,
            },
            None => q,
        };
        ObstacleAction {
            report: q,
            next,
            phase_end: false,
        }
    }
}

/// The point reached after walking `len` along a path, but never past its
/// first bend (so that the move is a straight segment in free space).
pub fn first_step(path: &Path, len: f64) -> Point {
    if path.points.len() < 2 {
        return path.points[0];
    }
    let (a, b) = (path.points[0], path.points[1]);
    let seg = (b - a).norm();
    if seg <= len {
        b
    } else {
        a + (b - a) * (len / seg)
    }
}

/// Walks `len` along the shortest path from `p` to `goal`, bend by bend.
pub(crate) fn walk(world: &World, p: Point, goal: Point, len: f64) -> Point {
    match world.path(p, goal) {
        Ok(Some(path)) => path.point_at(len),
        _ => p,
    }
}

/// A broken rule among obstacles.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ObstacleViolation {
    /// A position or report outside free space.
    #[error("step {step} (t = {t}): the {what} ({x:?}, {y:?}) is not in free space")]
    OutsideFreeSpace {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Which point.
        what: &'static str,
        /// Its coordinates.
        x: f64,
        /// Its coordinates.
        y: f64,
    },
    /// The target's move is longer than dt along shortest paths.
    #[error("step {step} (t = {t}): the target's move of length {moved} (limit {limit}) {how}")]
    TargetMove {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Length moved.
        moved: f64,
        /// Allowed.
        limit: f64,
        /// "is too long" or "leaves its component of free space".
        how: &'static str,
    },
    /// A report outside the error bound.
    #[error("step {step} (t = {t}): the report's error {error} exceeds the bound {bound}")]
    SensorBound {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// The error (Euclidean or geodesic, as the sensor measures it).
        error: f64,
        /// The bound.
        bound: f64,
    },
    /// The players are in different components.
    #[error("step {step}: the players are not connected in free space")]
    Disconnected {
        /// Step index.
        step: u64,
    },
    /// The game's parameters are invalid (checked before the first step).
    #[error("{0}")]
    Config(#[from] crate::simulation::ConfigError),
    /// The step cap was passed.
    #[error("{0}")]
    WorkCap(#[from] crate::simulation::WorkCapExceeded),
}

/// Parameters of an obstacle game.
#[derive(Clone, Copy, Debug)]
pub struct ObstacleConfig {
    /// The sensor.
    pub sensor: ObstacleSensor,
    /// Tracker speed.
    pub sigma: f64,
    /// Horizon.
    pub horizon: f64,
    /// Time step.
    pub dt: f64,
    /// Capture radius (absolute).
    pub capture_radius: f64,
    /// The cap on simulated steps, forward simulations included (as
    /// [`crate::GameConfig::max_steps`]).
    pub max_steps: u64,
}

impl ObstacleConfig {
    /// Checks every parameter: lambda >= 1, sigma > 0, the horizon, dt and
    /// the step cap.
    ///
    /// # Errors
    /// The first invalid parameter.
    pub fn validate(&self) -> Result<(), crate::simulation::ConfigError> {
        use crate::simulation::{check_lambda, check_sigma, validate_schedule};
        check_lambda(self.sensor.lambda())?;
        check_sigma(self.sigma)?;
        validate_schedule(self.horizon, self.dt, self.max_steps)
    }
}

/// A recorded step: time, positions, report, geodesic distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleSample {
    /// Time.
    pub t: f64,
    /// Tracker.
    pub p: Point,
    /// Target.
    pub q: Point,
    /// Report.
    pub o: Point,
    /// Geodesic distance.
    pub d: f64,
}

/// The result of an obstacle game.
#[derive(Clone, Debug, Default)]
pub struct ObstacleOutcome {
    /// Every step.
    pub samples: Vec<ObstacleSample>,
    /// (t, D) at the target's phase ends.
    pub target_phase_ends: Vec<(f64, f64)>,
    /// (t, D) at the tracker's phase starts (ModifiedGreedy).
    pub tracker_phase_starts: Vec<(f64, f64)>,
    /// Steps checked.
    pub steps_checked: u64,
    /// Whether the tracker caught the target.
    pub captured: bool,
}

/// Per-phase rates `(D_(i+1) - D_i) / (t_(i+1) - t_i)` over consecutive
/// `(t, D)` marks (after `start`, if given), and the shortest phase.
pub fn phase_rates(start: Option<(f64, f64)>, marks: &[(f64, f64)]) -> (Vec<f64>, f64) {
    let mut prev = start;
    let mut rates = Vec::new();
    let mut shortest = f64::INFINITY;
    for &(t, d) in marks {
        if let Some((t0, d0)) = prev {
            if t > t0 {
                rates.push((d - d0) / (t - t0));
                shortest = shortest.min(t - t0);
            }
        }
        prev = Some((t, d));
    }
    (rates, shortest)
}

/// Plays a game among obstacles.
///
/// # Errors
/// The first broken rule, naming the step.
pub fn play_obstacles(
    world: &World,
    cfg: &ObstacleConfig,
    tracker: &mut dyn ObstacleTracker,
    target: &mut dyn ObstacleTarget,
    p0: Point,
    q0: Point,
) -> Result<ObstacleOutcome, ObstacleViolation> {
    play_obstacles_observed(world, cfg, tracker, target, p0, q0, &mut |_, _| {})
}

/// As [`play_obstacles`], calling `progress(steps done, steps in all)`
/// every [`crate::simulation::PROGRESS_EVERY`] steps.
///
/// # Errors
/// The first broken rule, naming the step.
pub fn play_obstacles_observed(
    world: &World,
    cfg: &ObstacleConfig,
    tracker: &mut dyn ObstacleTracker,
    target: &mut dyn ObstacleTarget,
    p0: Point,
    q0: Point,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<ObstacleOutcome, ObstacleViolation> {
    cfg.validate()?;
    let steps = crate::simulation::step_count(cfg.horizon, cfg.dt);
    let (lo, hi) = world.domain.bounding_box();
    let path_slack = PATH_LENGTH_TOLERANCE
        * [lo.x, lo.y, hi.x, hi.y]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
    let (mut p, mut q) = (p0, q0);
    let mut out = ObstacleOutcome::default();
    let lambda = cfg.sensor.lambda();
    for k in 0..steps {
        if k % crate::simulation::PROGRESS_EVERY == 0 {
            progress(k, steps);
        }
        let t = k as f64 * cfg.dt;
        for (what, x) in [("tracker", p), ("target", q)] {
            if !world.domain.contains(x) {
                return Err(ObstacleViolation::OutsideFreeSpace {
                    step: k,
                    t,
                    what,
                    x: x.x,
                    y: x.y,
                });
            }
        }
        let d = world
            .distance(p, q)
            .ok_or(ObstacleViolation::Disconnected { step: k })?;
        if d <= cfg.capture_radius {
            out.captured = true;
            out.samples.push(ObstacleSample { t, p, q, o: q, d });
            break;
        }
        let a = target.act(world, p, q, d, cfg.dt, &*tracker);
        crate::simulation::check_work(k, target.forward_steps(), cfg.max_steps)?;
        if !world.domain.contains(a.report) {
            return Err(ObstacleViolation::OutsideFreeSpace {
                step: k,
                t,
                what: "report",
                x: a.report.x,
                y: a.report.y,
            });
        }
        let (error, bound, slack) = match cfg.sensor {
            ObstacleSensor::Euclidean { .. } => {
                ((a.report - q).norm(), (p - q).norm() / lambda, 0.0)
            }
            ObstacleSensor::Geodesic { .. } => (
                world.distance(q, a.report).unwrap_or(f64::INFINITY),
                d / lambda,
                path_slack,
            ),
        };
        if error
            > bound * (1.0 + crate::sensor::REPORT_TOLERANCE)
                + slack
                + 8.0 * f64::EPSILON * q.x.abs().max(q.y.abs())
        {
            return Err(ObstacleViolation::SensorBound {
                step: k,
                t,
                error,
                bound,
            });
        }
        out.samples.push(ObstacleSample {
            t,
            p,
            q,
            o: a.report,
            d,
        });
        let goal = tracker.goal(world, p, a.report);
        if tracker.phase_started() {
            out.tracker_phase_starts.push((t, d));
        }
        let p_next = walk(world, p, goal, cfg.sigma * cfg.dt);
        if !world.domain.contains(a.next) {
            return Err(ObstacleViolation::OutsideFreeSpace {
                step: k,
                t,
                what: "target's next position",
                x: a.next.x,
                y: a.next.y,
            });
        }
        let (moved, slack) = if world.domain.sight(q, a.next).is_visible() {
            ((a.next - q).norm(), 0.0)
        } else {
            (
                world.distance(q, a.next).unwrap_or(f64::INFINITY),
                path_slack,
            )
        };
        if moved
            > cfg.dt * (1.0 + SPEED_TOLERANCE)
                + slack
                + 8.0 * f64::EPSILON * q.x.abs().max(q.y.abs())
        {
            return Err(ObstacleViolation::TargetMove {
                step: k,
                t,
                moved,
                limit: cfg.dt,
                how: if moved.is_finite() {
                    "is too long"
                } else {
                    "leaves its component of free space"
                },
            });
        }
        p = p_next;
        q = a.next;
        out.steps_checked += 1;
        if a.phase_end {
            let d1 = world
                .distance(p, q)
                .ok_or(ObstacleViolation::Disconnected { step: k })?;
            out.target_phase_ends.push(((k + 1) as f64 * cfg.dt, d1));
        }
    }
    if !out.captured {
        let d = world.distance(p, q).unwrap_or(f64::NAN);
        out.samples.push(ObstacleSample {
            t: steps as f64 * cfg.dt,
            p,
            q,
            o: q,
            d,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world() -> World {
        let sq = |x: f64, y: f64, s: f64| {
            vec![
                Point::new(x, y),
                Point::new(x + s, y),
                Point::new(x + s, y + s),
                Point::new(x, y + s),
            ]
        };
        World::new(Arc::new(
            Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 2.0, 2.0)]).expect("valid"),
        ))
    }

    fn cfg(sensor: ObstacleSensor) -> ObstacleConfig {
        ObstacleConfig {
            sensor,
            sigma: 1.0,
            horizon: 4.0,
            dt: 0.05,
            capture_radius: 1e-9,
            max_steps: crate::simulation::DEFAULT_MAX_STEPS,
        }
    }

    #[test]
    fn tracker_walks_around_the_obstacle_and_distance_is_geodesic() {
        let w = world();
        let c = ObstacleConfig {
            sigma: 2.0,
            horizon: 10.0,
            ..cfg(ObstacleSensor::Geodesic { lambda: 2.0 })
        };
        let (p0, q0) = (Point::new(5.0, 1.0), Point::new(5.0, 5.0));
        let o = play_obstacles(
            &w,
            &c,
            &mut GeodesicGreedy,
            &mut Waypoints::new(vec![Point::new(5.0, 5.0)]),
            p0,
            q0,
        )
        .unwrap();
        // Geodesic, not Euclidean: the hole is in between.
        assert!(o.samples[0].d > 4.0 + 1e-6);
        assert!(o.captured, "a faster tracker catches a standing target");
        for s in &o.samples {
            assert!(w.domain.contains(s.p));
        }
    }

    struct BadReporter(Point);

    impl ObstacleTarget for BadReporter {
        fn name(&self) -> &'static str {
            "bad"
        }
        fn act(
            &mut self,
            _w: &World,
            _p: Point,
            q: Point,
            _d: f64,
            _dt: f64,
            _t: &dyn ObstacleTracker,
        ) -> ObstacleAction {
            ObstacleAction {
                report: self.0,
                next: q,
                phase_end: false,
            }
        }
    }

    #[test]
    fn reports_inside_obstacles_or_beyond_the_bound_are_caught() {
        let w = world();
        let (p0, q0) = (Point::new(1.0, 1.0), Point::new(9.0, 9.0));
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Euclidean { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(5.0, 3.0)),
            p0,
            q0,
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                ObstacleViolation::OutsideFreeSpace {
                    what: "report",
                    step: 0,
                    ..
                }
            ),
            "{e}"
        );
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Geodesic { lambda: 8.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(9.0, 5.0)),
            p0,
            q0,
        )
        .unwrap_err();
        assert!(
            matches!(e, ObstacleViolation::SensorBound { step: 0, .. }),
            "{e}"
        );
    }

    struct Jumper;

    impl ObstacleTarget for Jumper {
        fn name(&self) -> &'static str {
            "jumper"
        }
        fn act(
            &mut self,
            _w: &World,
            _p: Point,
            q: Point,
            _d: f64,
            dt: f64,
            _t: &dyn ObstacleTracker,
        ) -> ObstacleAction {
            // A short step straight into the hole.
            ObstacleAction {
                report: q,
                next: q + (Point::new(5.0, 3.0) - q).normalize() * dt,
                phase_end: false,
            }
        }
    }

    #[test]
    fn a_move_into_an_obstacle_is_caught() {
        let w = world();
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Geodesic { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut Jumper,
            Point::new(1.0, 9.0),
            Point::new(5.0, 4.02),
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                ObstacleViolation::OutsideFreeSpace {
                    what: "target's next position",
                    ..
                }
            ),
            "{e}"
        );
    }

    struct WallHopper;

    impl ObstacleTarget for WallHopper {
        fn name(&self) -> &'static str {
            "hopper"
        }
        fn act(
            &mut self,
            _w: &World,
            _p: Point,
            q: Point,
            _d: f64,
            _dt: f64,
            _t: &dyn ObstacleTracker,
        ) -> ObstacleAction {
            ObstacleAction {
                report: q,
                next: Point::new(q.x, 2.03),
                phase_end: false,
            }
        }
    }

    #[test]
    fn a_short_hop_through_a_thin_wall_is_too_long_along_shortest_paths() {
        // A wall 0.01 thick: the hop is 0.04 < dt in the plane, but about
        // 2 along shortest paths.
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            vec![
                Point::new(x0, y0),
                Point::new(x1, y0),
                Point::new(x1, y1),
                Point::new(x0, y1),
            ]
        };
        let w = World::new(Arc::new(
            Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 2.0, 6.0, 2.01)]).unwrap(),
        ));
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Geodesic { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut WallHopper,
            Point::new(1.0, 9.0),
            Point::new(5.0, 1.99),
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                ObstacleViolation::TargetMove {
                    how: "is too long",
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn the_euclidean_sensor_bounds_the_error_by_the_euclidean_distance() {
        // Players on either side of the hole: geodesic distance > 4,
        // Euclidean 4; a report 2.2 away is within d_g/2 but not |P - Q|/2.
        let w = world();
        let e = play_obstacles(
            &w,
            &cfg(ObstacleSensor::Euclidean { lambda: 2.0 }),
            &mut GeodesicGreedy,
            &mut BadReporter(Point::new(7.2, 5.0)),
            Point::new(5.0, 1.0),
            Point::new(5.0, 5.0),
        );
        assert!(
            matches!(e, Err(ObstacleViolation::SensorBound { step: 0, .. })),
            "{e:?}"
        );
    }

    #[test]
    fn modified_greedy_commits_to_its_phase_goal() {
        let w = world();
        let mut mg = ModifiedGreedy::default();
        let g1 = mg.goal(&w, Point::new(1.0, 1.0), Point::new(8.0, 8.0));
        assert!(mg.phase_started());
        let g2 = mg.goal(&w, Point::new(1.5, 1.5), Point::new(2.0, 8.0));
        assert_eq!(g1, g2);
        assert!(!mg.phase_started());
        let g3 = mg.goal(&w, Point::new(8.0, 8.0), Point::new(2.0, 8.0));
        assert_eq!(g3, Point::new(2.0, 8.0));
        assert!(mg.phase_started());
    }
}
