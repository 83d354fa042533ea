//! Trackers: deterministic and cloneable, so that an adversary may
//! forward-simulate a copy, exactly as the proofs assume. Each step a
//! tracker sees a [`TrackerView`]: its position, the observation, the time,
//! the step, its speed and lambda (the paper's trackers use only the
//! observations; a tracker that knows more makes a lower-bound row
//! stronger).

use crate::strategy::{TrackerError, TrackerParams};
use crate::Vector;

/// What a tracker sees in one step.
#[derive(Clone, Copy, Debug)]
pub struct TrackerView<'a, const D: usize> {
    /// The time at the start of the step.
    pub t: f64,
    /// The time step.
    pub dt: f64,
    /// The tracker's speed limit.
    pub sigma: f64,
    /// The sensor's lambda, where it has one.
    pub lambda: Option<f64>,
    /// The tracker's position.
    pub p: &'a Vector<D>,
    /// This step's observation of the target.
    pub observed: &'a Vector<D>,
}

/// A pursuit strategy.
pub trait Tracker<const D: usize>: Send {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// The next position. Must move at most `sigma * dt` (the simulator
    /// checks).
    fn step(&mut self, view: &TrackerView<'_, D>) -> Vector<D>;
    /// A copy in the same state.
    fn box_clone(&self) -> Box<dyn Tracker<D>>;
}

/// The names of the built-in trackers.
pub const TRACKERS: &[&str] = &["greedy", "modified-greedy", "predictive", "averaging"];

/// A built-in tracker by name, with its parameters.
///
/// # Errors
/// An unknown name, or a parameter the tracker does not take.
pub fn by_name<const D: usize>(
    name: &str,
    params: &TrackerParams,
) -> Result<Box<dyn Tracker<D>>, TrackerError> {
    Ok(match name {
        "greedy" => {
            params.check("greedy", &[])?;
            Box::new(Greedy)
        }
        "modified-greedy" => {
            params.check("modified-greedy", &[])?;
            Box::new(ModifiedGreedy::<D>::default())
        }
        "predictive" => {
            params.check("predictive", &["beta"])?;
            let mut t = Predictive::<D>::default();
            t.beta = params.beta.unwrap_or(t.beta);
            Box::new(t)
        }
        "averaging" => {
            params.check("averaging", &["window"])?;
            let mut t = Averaging::<D>::default();
            t.k = params.window.unwrap_or(t.k);
            Box::new(t)
        }
        _ => {
            return Err(TrackerError::Unknown {
                name: name.into(),
                known: TRACKERS,
            })
        }
    })
}

fn toward<const D: usize>(p: &Vector<D>, goal: &Vector<D>, step: f64) -> Vector<D> {
    let d = goal - p;
    let n = d.norm();
    if n <= step {
        *goal
    } else {
        p + d * (step / n)
    }
}

/// GreedyTrack: move toward the observed position at full speed.
#[derive(Clone, Copy, Debug, Default)]
pub struct Greedy;

impl<const D: usize> Tracker<D> for Greedy {
    fn name(&self) -> &'static str {
        "greedy"
    }
    fn step(&mut self, v: &TrackerView<'_, D>) -> Vector<D> {
        toward(v.p, v.observed, v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<D>> {
        Box::new(*self)
    }
}

/// ModifiedGreedy: commit to the observation at the start of a phase and
/// walk to it; when reached, take the current observation as the next goal.
#[derive(Clone, Copy, Debug)]
pub struct ModifiedGreedy<const D: usize> {
    goal: Option<Vector<D>>,
}

impl<const D: usize> Default for ModifiedGreedy<D> {
    fn default() -> Self {
        Self { goal: None }
    }
}

impl<const D: usize> Tracker<D> for ModifiedGreedy<D> {
    fn name(&self) -> &'static str {
        "modified-greedy"
    }
    fn step(&mut self, v: &TrackerView<'_, D>) -> Vector<D> {
        let goal = match self.goal {
            Some(g) if g != *v.p => g,
            _ => *v.observed,
        };
        self.goal = Some(goal);
        toward(v.p, &goal, v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<D>> {
        Box::new(*self)
    }
}

/// A predictive pursuer: estimates the target's velocity from successive
/// observations (exponential smoothing) and aims where the target will be
/// when reached at full speed.
#[derive(Clone, Copy, Debug)]
pub struct Predictive<const D: usize> {
    last: Option<Vector<D>>,
    velocity: Vector<D>,
    /// Smoothing weight of the newest velocity sample.
    pub beta: f64,
}

impl<const D: usize> Default for Predictive<D> {
    fn default() -> Self {
        Self {
            last: None,
            velocity: Vector::<D>::zeros(),
            beta: 0.1,
        }
    }
}

impl<const D: usize> Tracker<D> for Predictive<D> {
    fn name(&self) -> &'static str {
        "predictive"
    }
    fn step(&mut self, v: &TrackerView<'_, D>) -> Vector<D> {
        if let Some(last) = self.last {
            self.velocity =
                self.velocity * (1.0 - self.beta) + (v.observed - last) / v.dt * self.beta;
        }
        self.last = Some(*v.observed);
        let lead = (v.observed - v.p).norm() / v.sigma;
        toward(v.p, &(v.observed + self.velocity * lead), v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<D>> {
        Box::new(*self)
    }
}

/// Averages the last `k` observations and moves toward the mean.
#[derive(Clone, Debug)]
pub struct Averaging<const D: usize> {
    window: std::collections::VecDeque<Vector<D>>,
    /// Number of observations averaged.
    pub k: usize,
}

impl<const D: usize> Default for Averaging<D> {
    fn default() -> Self {
        Self {
            window: std::collections::VecDeque::new(),
            k: 8,
        }
    }
}

impl<const D: usize> Tracker<D> for Averaging<D> {
    fn name(&self) -> &'static str {
        "averaging"
    }
    fn step(&mut self, v: &TrackerView<'_, D>) -> Vector<D> {
        self.window.push_back(*v.observed);
        while self.window.len() > self.k {
            self.window.pop_front();
        }
        let n = self.window.len() as f64;
        let mean = self.window.iter().fold(Vector::<D>::zeros(), |a, w| a + w) / n;
        toward(v.p, &mean, v.sigma * v.dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<D>> {
        Box::new(self.clone())
    }
}
