//! Trackers: deterministic and cloneable, so that an adversary may
//! forward-simulate a copy, exactly as the proofs assume. A tracker never
//! sees lambda: only its observations.

use crate::Vector;

/// A pursuit strategy.
pub trait Tracker<const D: usize>: Send {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// The next position, given the current one, this step's observation
    /// of the target, the time step and the speed limit. Must move at most
    /// `sigma * dt` (the simulator checks).
    fn step(&mut self, p: &Vector<D>, observed: &Vector<D>, dt: f64, sigma: f64) -> Vector<D>;
    /// A copy in the same state.
    fn box_clone(&self) -> Box<dyn Tracker<D>>;
}

/// The names of the built-in trackers.
pub const TRACKERS: &[&str] = &["greedy", "modified-greedy", "predictive", "averaging"];

/// A built-in tracker by name.
pub fn by_name<const D: usize>(name: &str) -> Option<Box<dyn Tracker<D>>> {
    Some(match name {
        "greedy" => Box::new(Greedy),
        "modified-greedy" => Box::new(ModifiedGreedy::<D>::default()),
        "predictive" => Box::new(Predictive::<D>::default()),
        "averaging" => Box::new(Averaging::<D>::default()),
        _ => return None,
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
    fn step(&mut self, p: &Vector<D>, observed: &Vector<D>, dt: f64, sigma: f64) -> Vector<D> {
        toward(p, observed, sigma * dt)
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
    fn step(&mut self, p: &Vector<D>, observed: &Vector<D>, dt: f64, sigma: f64) -> Vector<D> {
        let goal = match self.goal {
            Some(g) if g != *p => g,
            _ => *observed,
        };
        self.goal = Some(goal);
        toward(p, &goal, sigma * dt)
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
    fn step(&mut self, p: &Vector<D>, observed: &Vector<D>, dt: f64, sigma: f64) -> Vector<D> {
        if let Some(last) = self.last {
            self.velocity = self.velocity * (1.0 - self.beta) + (observed - last) / dt * self.beta;
        }
        self.last = Some(*observed);
        let lead = (observed - p).norm() / sigma;
        toward(p, &(observed + self.velocity * lead), sigma * dt)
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
    fn step(&mut self, p: &Vector<D>, observed: &Vector<D>, dt: f64, sigma: f64) -> Vector<D> {
        self.window.push_back(*observed);
        while self.window.len() > self.k {
            self.window.pop_front();
        }
        let n = self.window.len() as f64;
        let mean = self.window.iter().fold(Vector::<D>::zeros(), |a, w| a + w) / n;
        toward(p, &mean, sigma * dt)
    }
    fn box_clone(&self) -> Box<dyn Tracker<D>> {
        Box::new(self.clone())
    }
}
