//! The simulator: steps the game, checks every rule at every step, records
//! the trajectory.
//!
//! Step k at time `t_k = k dt`: the target reports `O_k` (checked against
//! the sensor's bound for the true distance `D_k = |P_k - Q_k|`), the
//! tracker moves from `P_k` seeing `O_k` (at most `sigma dt`), and the target
//! moves from `Q_k` (at most `dt`). Nothing is clipped: a violation stops the
//! run with an error naming the step and the rule.

use crate::rules::Tolerances;
use crate::sensor::Sensor;
use crate::target::{Context, Target};
use crate::tracker::Tracker;
use crate::Vector;

/// The largest coordinate of two positions (the scale of their rounding).
fn scale<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> f64 {
    a.amax().max(b.amax())
}

/// The default cap on simulated steps ([`GameConfig::max_steps`]): the
/// game's own steps plus every step a target forward-simulates. It admits
/// every run of `reproduce` (the largest plays about 2 * 10^6 steps with
/// their forward simulations) with room to spare, and bounds a run to
/// minutes, not days.
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

/// The default cap on recorded samples of a game (`--max-samples`): a
/// trajectory.csv of about 150 MB; a longer game is recorded every k-th
/// step ([`record_stride`]).
pub const DEFAULT_MAX_SAMPLES: u64 = 1_000_000;

/// The recording stride that keeps at most about `max_samples` of `steps`
/// (at least 1): the `record_every` of both games' configs.
pub fn record_stride(steps: u64, max_samples: u64) -> u64 {
    steps.div_ceil(max_samples.max(1)).max(1)
}

/// How many steps a game of `horizon` and `dt` plays: the horizon rounded
/// to whole steps (saturating; [`GameConfig::validate`] refuses counts over
/// the cap before anything runs).
pub fn step_count(horizon: f64, dt: f64) -> u64 {
    (horizon / dt).round() as u64
}

/// A game's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GameConfig {
    /// The localization model.
    pub sensor: Sensor,
    /// Tracker speed (the target's is 1).
    pub sigma: f64,
    /// Initial distance.
    pub d0: f64,
    /// Horizon T.
    pub horizon: f64,
    /// Time step.
    pub dt: f64,
    /// The game ends as captured when D falls to this (default 1e-9 d0).
    pub capture_radius: f64,
    /// Keep every n-th step in the recorded trajectory (phase ends and the
    /// last step always kept); 1 keeps all.
    pub record_every: usize,
    /// The cap on simulated steps, forward simulations included
    /// ([`DEFAULT_MAX_STEPS`]): a game whose horizon needs more steps is
    /// refused before it starts, and one whose target's forward simulations
    /// pass it stops with [`RuleViolation::WorkCap`].
    pub max_steps: u64,
    /// The tolerances of the rule checks.
    pub tolerances: Tolerances,
}

impl Default for GameConfig {
    fn default() -> Self {
        Self {
            sensor: Sensor::Relative { lambda: 2.0 },
            sigma: 1.0,
            d0: 1.0,
            horizon: 100.0,
            dt: 0.01,
            capture_radius: 1e-9,
            record_every: 1,
            max_steps: DEFAULT_MAX_STEPS,
            tolerances: Tolerances::default(),
        }
    }
}

/// An invalid game parameter.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// lambda below 1 or not finite.
    #[error("lambda must be a finite number >= 1, got {0}")]
    Lambda(f64),
    /// eps not positive.
    #[error("eps must be a finite positive number, got {0}")]
    Eps(f64),
    /// sigma not positive.
    #[error("sigma (tracker speed) must be a finite positive number, got {0}")]
    Sigma(f64),
    /// d0 not positive.
    #[error("d0 must be a finite positive number, got {0}")]
    D0(f64),
    /// Horizon not positive.
    #[error("the horizon (time) must be a finite positive number, got {0}")]
    Horizon(f64),
    /// dt not positive or larger than the horizon.
    #[error("dt must be a finite positive number no larger than the horizon {horizon}, got {dt}")]
    Dt {
        /// The step.
        dt: f64,
        /// The horizon.
        horizon: f64,
    },
    /// The horizon needs more steps than the cap allows.
    #[error("the horizon {horizon} at dt {dt} needs {steps} steps, more than the cap of {cap} (--max-steps)")]
    TooManySteps {
        /// The horizon.
        horizon: f64,
        /// The step.
        dt: f64,
        /// Steps needed (saturated at u64::MAX).
        steps: u64,
        /// The cap.
        cap: u64,
    },
}

/// Checks the horizon, the step and the step cap shared by both games.
///
/// # Errors
/// The first invalid parameter.
pub fn validate_schedule(horizon: f64, dt: f64, max_steps: u64) -> Result<(), ConfigError> {
    let pos = |x: f64| x.is_finite() && x > 0.0;
    if !pos(horizon) {
        return Err(ConfigError::Horizon(horizon));
    }
    if !pos(dt) || dt > horizon {
        return Err(ConfigError::Dt { dt, horizon });
    }
    let steps = step_count(horizon, dt);
    if steps > max_steps {
        return Err(ConfigError::TooManySteps {
            horizon,
            dt,
            steps,
            cap: max_steps,
        });
    }
    Ok(())
}

impl GameConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// The first invalid parameter.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        match self.sensor {
            Sensor::Relative { lambda } => check_lambda(lambda)?,
            Sensor::Absolute { eps } if !pos(eps) => return Err(ConfigError::Eps(eps)),
            _ => {}
        }
        check_sigma(self.sigma)?;
        if !pos(self.d0) {
            return Err(ConfigError::D0(self.d0));
        }
        validate_schedule(self.horizon, self.dt, self.max_steps)
    }
}

/// A broken rule.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RuleViolation {
    /// The target moved more than dt.
    #[error("step {step} (t = {t}): the target moved {moved}, more than its limit {limit}")]
    TargetSpeed {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Distance moved.
        moved: f64,
        /// Allowed.
        limit: f64,
    },
    /// The tracker moved more than sigma dt.
    #[error("step {step} (t = {t}): the tracker moved {moved}, more than its limit {limit}")]
    TrackerSpeed {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// Distance moved.
        moved: f64,
        /// Allowed.
        limit: f64,
    },
    /// A report outside the sensor's error bound.
    #[error("step {step} (t = {t}): the report is {error} from the target, beyond the sensor's bound {bound}")]
    SensorBound {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
        /// The report's error.
        error: f64,
        /// The bound.
        bound: f64,
    },
    /// A position became NaN or infinite.
    #[error("step {step} (t = {t}): a position is not finite")]
    NotFinite {
        /// Step index.
        step: u64,
        /// Time.
        t: f64,
    },
    /// The game's parameters are invalid (checked before the first step).
    #[error("{0}")]
    Config(#[from] ConfigError),
    /// The step cap was passed.
    #[error("{0}")]
    WorkCap(#[from] WorkCapExceeded),
}

/// The game's steps and its target's forward simulations passed the step
/// cap (both games stop with this).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("step {step}: {simulated} steps simulated (the target's forward simulations included), more than the cap of {cap} (--max-steps)")]
pub struct WorkCapExceeded {
    /// Step index.
    pub step: u64,
    /// Steps simulated so far.
    pub simulated: u64,
    /// The cap.
    pub cap: u64,
}

/// Checks the work done by step `step` (its steps so far plus `forward`
/// forward-simulated ones) against `cap`.
///
/// # Errors
/// [`WorkCapExceeded`] past the cap.
pub(crate) fn check_work(step: u64, forward: u64, cap: u64) -> Result<(), WorkCapExceeded> {
    let simulated = (step + 1).saturating_add(forward);
    if simulated > cap {
        return Err(WorkCapExceeded {
            step,
            simulated,
            cap,
        });
    }
    Ok(())
}

/// Checks lambda (finite, at least 1).
pub(crate) fn check_lambda(lambda: f64) -> Result<(), ConfigError> {
    if lambda.is_finite() && lambda >= 1.0 {
        Ok(())
    } else {
        Err(ConfigError::Lambda(lambda))
    }
}

/// Checks the tracker's speed (finite, positive).
pub(crate) fn check_sigma(sigma: f64) -> Result<(), ConfigError> {
    if sigma.is_finite() && sigma > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::Sigma(sigma))
    }
}

/// A recorded sample of the game.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const D: usize> {
    /// Time.
    pub t: f64,
    /// Tracker.
    pub p: Vector<D>,
    /// Target.
    pub q: Vector<D>,
    /// Report at this time.
    pub o: Vector<D>,
    /// Distance |P - Q|.
    pub d: f64,
}

/// The result of a game.
#[derive(Clone, Debug)]
pub struct Outcome<const D: usize> {
    /// Recorded samples: every `record_every` steps, the step after each
    /// phase end, and the final state (whose report is the truth).
    pub samples: Vec<Sample<D>>,
    /// (t, D) at each phase end.
    pub phase_ends: Vec<(f64, f64)>,
    /// Steps simulated, each with all rules checked.
    pub steps_checked: u64,
    /// Whether the tracker caught the target.
    pub captured: bool,
    /// The smallest distance seen.
    pub d_min: f64,
    /// The largest value of (D(t) - D(0)) / t over t >= 10 dt.
    pub max_rate: f64,
    /// The largest value of D(t) - D(0).
    pub max_gain: f64,
}

impl<const D: usize> Outcome<D> {
    /// D at the end.
    pub fn d_end(&self) -> f64 {
        self.samples.last().map_or(f64::NAN, |s| s.d)
    }

    /// Per-phase rates `(D(t_{i+1}) - D(t_i)) / (t_{i+1} - t_i)`, starting
    /// from `(0, d0)` ([`crate::rules::phase_rates`]).
    pub fn phase_rates(&self, d0: f64) -> Vec<f64> {
        crate::rules::phase_rates(Some((0.0, d0)), &self.phase_ends).0
    }
}

/// Plays a game from tracker position `p0` and target position `q0`.
///
/// # Errors
/// The first rule broken, naming the step.
pub fn play<const D: usize>(
    cfg: &GameConfig,
    tracker: &mut dyn Tracker<D>,
    target: &mut dyn Target<D>,
    p0: Vector<D>,
    q0: Vector<D>,
) -> Result<Outcome<D>, RuleViolation> {
    play_observed(cfg, tracker, target, p0, q0, &mut |_, _| {})
}

/// How often (in steps) the simulators report progress.
pub const PROGRESS_EVERY: u64 = 1 << 16;

/// As [`play`], calling `progress(steps done, steps in all)` every
/// [`PROGRESS_EVERY`] steps (for a progress bar).
///
/// # Errors
/// The first rule broken, naming the step.
pub fn play_observed<const D: usize>(
    cfg: &GameConfig,
    tracker: &mut dyn Tracker<D>,
    target: &mut dyn Target<D>,
    p0: Vector<D>,
    q0: Vector<D>,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Outcome<D>, RuleViolation> {
    cfg.validate()?;
    let steps = step_count(cfg.horizon, cfg.dt);
    let (mut p, mut q) = (p0, q0);
    let d0 = (q - p).norm();
    let mut out = Outcome {
        samples: Vec::new(),
        phase_ends: Vec::new(),
        steps_checked: 0,
        captured: false,
        d_min: d0,
        max_rate: f64::NEG_INFINITY,
        max_gain: 0.0,
    };
    let every = cfg.record_every.max(1) as u64;
    let mut force = true;
    let mut t_end = 0.0;
    for k in 0..steps {
        if k % PROGRESS_EVERY == 0 {
            progress(k, steps);
        }
        let t = k as f64 * cfg.dt;
        let d = (q - p).norm();
        let ctx = Context {
            t,
            dt: cfg.dt,
            p,
            q,
            sensor: cfg.sensor,
            sigma: cfg.sigma,
            steps_left: steps - k,
        };
        let action = target.act(&ctx, &*tracker);
        check_work(k, target.forward_steps(), cfg.max_steps)?;
        let error = (action.report - q).norm();
        let bound = cfg.sensor.radius((q - p).norm());
        if !cfg
            .tolerances
            .report_allowed(error, bound, 0.0, scale(&action.report, &q))
        {
            return Err(RuleViolation::SensorBound {
                step: k,
                t,
                error,
                bound,
            });
        }
        if force || k % every == 0 {
            out.samples.push(Sample {
                t,
                p,
                q,
                o: action.report,
                d,
            });
            force = false;
        }
        let p_next = tracker.step(&crate::tracker::TrackerView {
            t,
            dt: cfg.dt,
            sigma: cfg.sigma,
            lambda: cfg.sensor.lambda(),
            p: &p,
            observed: &action.report,
        });
        let moved_p = (p_next - p).norm();
        if !cfg
            .tolerances
            .move_allowed(moved_p, cfg.sigma * cfg.dt, 0.0, scale(&p_next, &p))
        {
            return Err(RuleViolation::TrackerSpeed {
                step: k,
                t,
                moved: moved_p,
                limit: cfg.sigma * cfg.dt,
            });
        }
        let moved_q = (action.next - q).norm();
        if !cfg
            .tolerances
            .move_allowed(moved_q, cfg.dt, 0.0, scale(&action.next, &q))
        {
            return Err(RuleViolation::TargetSpeed {
                step: k,
                t,
                moved: moved_q,
                limit: cfg.dt,
            });
        }
        if !p_next
            .iter()
            .chain(action.next.iter())
            .all(|c| c.is_finite())
        {
            return Err(RuleViolation::NotFinite { step: k, t });
        }
        p = p_next;
        q = action.next;
        out.steps_checked += 1;
        let t1 = (k + 1) as f64 * cfg.dt;
        let d1 = (q - p).norm();
        out.d_min = out.d_min.min(d1);
        out.max_gain = out.max_gain.max(d1 - d0);
        if k + 1 >= 10 {
            out.max_rate = out.max_rate.max((d1 - d0) / t1);
        }
        t_end = t1;
        let captured = d1 <= cfg.capture_radius * cfg.d0;
        if action.phase_end {
            out.phase_ends.push((t1, d1));
            force = true;
        }
        if captured {
            out.captured = true;
            break;
        }
    }
    // The final state (no report is made at the horizon: o is the truth).
    out.samples.push(Sample {
        t: t_end,
        p,
        q,
        o: q,
        d: (q - p).norm(),
    });
    Ok(out)
}
