//! The simulator among obstacles: every rule checked every step.

use super::targets::players_distance;
use super::{
    MoveError, ObstacleSensor, ObstacleTarget, ObstacleTracker, ObstacleView, TargetView, World,
};
use crate::rules::Tolerances;
use std::cell::OnceCell;
use trackability_geometry::Point;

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
    #[error("step {step} (t = {t}): the target's move of length {moved} is longer than {limit}")]
    TargetMove {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Length moved.
        moved: f64,
        /// Allowed.
        limit: f64,
    },
    /// The target's next position or its report lies in another component
    /// of free space.
    #[error("step {step} (t = {t}): the {what} is in another component of free space")]
    OtherComponent {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Which point: "target's next position" or "report".
        what: &'static str,
    },
    /// A player could not move: its goal, or a point its strategy measured,
    /// is not in free space or cannot be reached.
    #[error("step {step}: the {who} could not move: {source}")]
    Move {
        /// Step index.
        step: u64,
        /// "tracker" or "target".
        who: &'static str,
        /// Why.
        #[source]
        source: MoveError,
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
    /// [`crate::simulation::GameConfig::max_steps`]).
    pub max_steps: u64,
    /// The tolerances of the rule checks.
    pub tolerances: Tolerances,
    /// Keep every n-th step in the recorded samples (the first, the
    /// phases' starts and ends and the final state always kept); 1 keeps
    /// all. Every step is checked whatever this says.
    pub record_every: u64,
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
    let tol = cfg.tolerances;
    let path_slack = tol.path_length
        * [lo.x, lo.y, hi.x, hi.y]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
    let scale = |x: Point| x.x.abs().max(x.y.abs());
    // The players' distance, measured where a rule, a record or a strategy
    // needs it and kept for the step (`players_distance`): both players
    // were checked to be in free space and in one component.
    let distance =
        |k: u64, p: Point, q: Point, known: &OnceCell<f64>| -> Result<f64, ObstacleViolation> {
            players_distance(world, p, q, known).map_err(|source| match source {
                MoveError::Unreachable { .. } => ObstacleViolation::Disconnected { step: k },
                source => ObstacleViolation::Move {
                    step: k,
                    who: "tracker",
                    source,
                },
            })
        };
    let (mut p, mut q) = (p0, q0);
    let mut out = ObstacleOutcome::default();
    let lambda = cfg.sensor.lambda();
    // Record the next step whatever record_every says (the first step, and
    // the step after a phase mark).
    let mut force = true;
    // This step's distance, if measured.
    let mut known = OnceCell::new();
    for k in 0..steps {
        if k % crate::simulation::PROGRESS_EVERY == 0 {
            progress(k, steps);
        }
        let t = k as f64 * cfg.dt;
        // After the first step the target's position is the next position
        // the step before checked (the same point: checking it again would
        // ask the same question).
        let players: &[(&str, Point)] = if k == 0 {
            &[("tracker", p), ("target", q)]
        } else {
            &[("tracker", p)]
        };
        for &(what, x) in players {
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
        // The players in one component (both are in free space: in a
        // connected one, without a location).
        let joined = world.domain.free_space_is_connected()
            || world
                .domain
                .connected(p, q)
                .map_err(|e| ObstacleViolation::Move {
                    step: k,
                    who: "tracker",
                    source: e.into(),
                })?;
        if !joined {
            return Err(ObstacleViolation::Disconnected { step: k });
        }
        // A geodesic distance is at least the straight one, and an engine's
        // length is at most `path_slack` short of the true one
        // (PATH_LENGTH_TOLERANCE): players farther apart than the radius and
        // the slack are not captured, and their distance is not measured
        // for it.
        if (p - q).norm() <= cfg.capture_radius + path_slack {
            let d = distance(k, p, q, &known)?;
            if d <= cfg.capture_radius {
                out.captured = true;
                out.samples.push(ObstacleSample { t, p, q, o: q, d });
                break;
            }
        }
        let a = target
            .act(
                &TargetView {
                    world,
                    t,
                    dt: cfg.dt,
                    sigma: cfg.sigma,
                    lambda,
                    p,
                    q,
                    d: &known,
                },
                &*tracker,
            )
            .map_err(|source| ObstacleViolation::Move {
                step: k,
                who: "target",
                source,
            })?;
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
            ObstacleSensor::PathProportional { .. } => match world.distance(q, a.report) {
                Ok(Some(e)) => (e, distance(k, p, q, &known)? / lambda, path_slack),
                _ => {
                    return Err(ObstacleViolation::OtherComponent {
                        step: k,
                        t,
                        what: "report",
                    })
                }
            },
        };
        if !tol.report_allowed(error, bound, slack, scale(q)) {
            return Err(ObstacleViolation::SensorBound {
                step: k,
                t,
                error,
                bound,
            });
        }
        if k % cfg.record_every.max(1) == 0 || force {
            out.samples.push(ObstacleSample {
                t,
                p,
                q,
                o: a.report,
                d: distance(k, p, q, &known)?,
            });
            force = false;
        }
        let goal = tracker.goal(&ObstacleView {
            world,
            t,
            dt: cfg.dt,
            sigma: cfg.sigma,
            lambda,
            p,
            observed: a.report,
        });
        if tracker.phase_started() {
            out.tracker_phase_starts
                .push((t, distance(k, p, q, &known)?));
            force = true;
        }
        let p_next =
            world
                .walk(p, goal, cfg.sigma * cfg.dt)
                .map_err(|source| ObstacleViolation::Move {
                    step: k,
                    who: "tracker",
                    source,
                })?;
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
            match world.distance(q, a.next) {
                Ok(Some(m)) => (m, path_slack),
                _ => {
                    return Err(ObstacleViolation::OtherComponent {
                        step: k,
                        t,
                        what: "target's next position",
                    })
                }
            }
        };
        if !tol.move_allowed(moved, cfg.dt, slack, scale(q)) {
            return Err(ObstacleViolation::TargetMove {
                step: k,
                t,
                moved,
                limit: cfg.dt,
            });
        }
        p = p_next;
        q = a.next;
        known = OnceCell::new();
        out.steps_checked += 1;
        if a.phase_end {
            let d1 = distance(k, p, q, &known)?;
            out.target_phase_ends.push(((k + 1) as f64 * cfg.dt, d1));
            force = true;
        }
    }
    if !out.captured {
        let d = distance(steps, p, q, &known)?;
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
