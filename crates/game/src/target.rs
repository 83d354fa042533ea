//! Targets: each step the target reports an observed position (within the
//! sensor's bound, chosen adversarially or by a report policy) and moves at
//! most `dt`.

use crate::sensor::{uniform_in_ball, ReportPolicy, Sensor};
use crate::tracker::Tracker;
use crate::{perpendicular, unit, Vector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What the target does in one step.
#[derive(Clone, Copy, Debug)]
pub struct TargetAction<const D: usize> {
    /// The observed position reported at the start of the step.
    pub report: Vector<D>,
    /// The position at the end of the step.
    pub next: Vector<D>,
    /// Whether a phase of the target's strategy ends with this step.
    pub phase_end: bool,
}

/// The state a target sees at the start of a step.
#[derive(Clone, Copy, Debug)]
pub struct Context<const D: usize> {
    /// Time.
    pub t: f64,
    /// Time step.
    pub dt: f64,
    /// Tracker position.
    pub p: Vector<D>,
    /// Target position.
    pub q: Vector<D>,
    /// The sensor (the target knows the error bound).
    pub sensor: Sensor,
    /// Tracker speed.
    pub sigma: f64,
    /// Steps left in the game, this one included: a forward simulation
    /// never plans past them.
    pub steps_left: u64,
}

impl<const D: usize> Context<D> {
    /// What the tracker sees `k` steps after this one, at `p`, observing
    /// `observed` (for forward simulations of a tracker's copy).
    pub fn view<'a>(
        &self,
        k: u64,
        p: &'a Vector<D>,
        observed: &'a Vector<D>,
    ) -> crate::tracker::TrackerView<'a, D> {
        crate::tracker::TrackerView {
            t: self.t + k as f64 * self.dt,
            dt: self.dt,
            sigma: self.sigma,
            lambda: self.sensor.lambda(),
            p,
            observed,
        }
    }
}

/// An evasion strategy.
pub trait Target<const D: usize> {
    /// The command-line name.
    fn name(&self) -> &'static str;
    /// One step: the report and the next position. May forward-simulate a
    /// clone of the tracker (in the state before this step).
    fn act(&mut self, ctx: &Context<D>, tracker: &dyn Tracker<D>) -> TargetAction<D>;
    /// The alpha played, for phase strategies.
    fn alpha(&self) -> Option<f64> {
        None
    }
    /// How many tracker steps this target has forward-simulated so far
    /// (counted against [`crate::simulation::GameConfig::max_steps`]).
    fn forward_steps(&self) -> u64 {
        0
    }
}

/// The names of the built-in targets of the plane game.
pub const TARGETS: &[&str] = &["phase", "tangent", "flee", "random-walk", "scripted"];

fn policy_report<const D: usize>(
    policy: ReportPolicy,
    rng: &mut ChaCha8Rng,
    ctx: &Context<D>,
) -> Vector<D> {
    match policy {
        ReportPolicy::Truth => ctx.q,
        ReportPolicy::Uniform => {
            uniform_in_ball(rng, &ctx.q, ctx.sensor.aim((ctx.q - ctx.p).norm()))
        }
        ReportPolicy::Perpendicular => match unit(&ctx.p, &ctx.q) {
            Some(u) => ctx.q + perpendicular(&u) * ctx.sensor.aim((ctx.q - ctx.p).norm()),
            None => ctx.q,
        },
    }
}

/// Flees radially from the tracker and reports the tangent point of its
/// error disk as seen from the tracker: GreedyTrack's worst case, which
/// deflects it by arcsin(1/lambda) at every instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct Tangent;

impl<const D: usize> Target<D> for Tangent {
    fn name(&self) -> &'static str {
        "tangent"
    }
    fn act(&mut self, ctx: &Context<D>, _tracker: &dyn Tracker<D>) -> TargetAction<D> {
        let Some(u) = unit(&ctx.p, &ctx.q) else {
            return TargetAction {
                report: ctx.q,
                next: ctx.q,
                phase_end: false,
            };
        };
        flee_reporting_tangent(ctx, u, perpendicular(&u))
    }
}

/// Flees along `u` (the unit vector from the tracker) and reports the
/// tangent point of the error ball seen from the tracker in the direction
/// `w` (a unit vector perpendicular to `u`).
fn flee_reporting_tangent<const D: usize>(
    ctx: &Context<D>,
    u: Vector<D>,
    w: Vector<D>,
) -> TargetAction<D> {
    let d = (ctx.q - ctx.p).norm();
    let r = ctx.sensor.aim(d).min(d);
    let report = ctx.q + (-u * (r * r / d) + w * (r * (d * d - r * r).max(0.0).sqrt() / d));
    TargetAction {
        report,
        next: ctx.q + u * ctx.dt,
        phase_end: false,
    }
}

/// The unit vector perpendicular to `u` at `angle` about `u` from
/// [`perpendicular`]`(u)`, in R^3: `cos(angle) w1 + sin(angle) (u x w1)`.
fn turned(u: &Vector<3>, angle: f64) -> Vector<3> {
    let w1 = perpendicular(u);
    let w2 = u.cross(&w1);
    w1 * angle.cos() + w2 * angle.sin()
}

/// The tangent target in R^3 whose tangent point turns about the line PQ
/// at `rate` radians per unit time (the plain tangent target keeps it in
/// one plane, where GreedyTrack's run is the plane's): a deflection that
/// turns drives the tracker out of any one plane.
#[derive(Clone, Copy, Debug)]
pub struct TurningTangent {
    /// Radians per unit time.
    pub rate: f64,
}

impl Target<3> for TurningTangent {
    fn name(&self) -> &'static str {
        "tangent"
    }
    fn act(&mut self, ctx: &Context<3>, _tracker: &dyn Tracker<3>) -> TargetAction<3> {
        let Some(u) = unit(&ctx.p, &ctx.q) else {
            return TargetAction {
                report: ctx.q,
                next: ctx.q,
                phase_end: false,
            };
        };
        flee_reporting_tangent(ctx, u, turned(&u, self.rate * ctx.t))
    }
}

/// Flees radially from the tracker at full speed.
#[derive(Clone, Debug)]
pub struct Flee {
    policy: ReportPolicy,
    rng: ChaCha8Rng,
}

impl Flee {
    /// A fleeing target reporting by `policy` (random reports seeded).
    pub fn new(policy: ReportPolicy, seed: u64) -> Self {
        Self {
            policy,
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }
}

impl<const D: usize> Target<D> for Flee {
    fn name(&self) -> &'static str {
        "flee"
    }
    fn act(&mut self, ctx: &Context<D>, _tracker: &dyn Tracker<D>) -> TargetAction<D> {
        let u = unit(&ctx.p, &ctx.q).unwrap_or_else(|| {
            perpendicular(&Vector::<D>::from_fn(|i, _| f64::from(u8::from(i == 0))))
        });
        let report = policy_report(self.policy, &mut self.rng, ctx);
        TargetAction {
            report,
            next: ctx.q + u * ctx.dt,
            phase_end: false,
        }
    }
}

/// A seeded random walk: keeps a heading for a random time, then turns.
#[derive(Clone, Debug)]
pub struct RandomWalk<const D: usize> {
    policy: ReportPolicy,
    rng: ChaCha8Rng,
    heading: Vector<D>,
    left: f64,
}

impl<const D: usize> RandomWalk<D> {
    /// A random walk reporting by `policy`, seeded.
    pub fn new(policy: ReportPolicy, seed: u64) -> Self {
        Self {
            policy,
            rng: ChaCha8Rng::seed_from_u64(seed),
            heading: Vector::<D>::zeros(),
            left: 0.0,
        }
    }
}

impl<const D: usize> Target<D> for RandomWalk<D> {
    fn name(&self) -> &'static str {
        "random-walk"
    }
    fn act(&mut self, ctx: &Context<D>, _tracker: &dyn Tracker<D>) -> TargetAction<D> {
        if self.left <= 0.0 {
            let v = uniform_in_ball(&mut self.rng, &Vector::<D>::zeros(), 1.0);
            self.heading = if v.norm() > 0.0 {
                v / v.norm()
            } else {
                perpendicular(&v)
            };
            self.left = self.rng.random::<f64>() * 2.0;
        }
        self.left -= ctx.dt;
        let report = policy_report(self.policy, &mut self.rng, ctx);
        TargetAction {
            report,
            next: ctx.q + self.heading * ctx.dt,
            phase_end: false,
        }
    }
}

/// Follows a polyline (relative to its start) at unit speed, then stays.
#[derive(Clone, Debug)]
pub struct Scripted<const D: usize> {
    waypoints: Vec<Vector<D>>,
    next_index: usize,
    policy: ReportPolicy,
    rng: ChaCha8Rng,
}

impl<const D: usize> Scripted<D> {
    /// A scripted target visiting `waypoints` (absolute positions) in order.
    pub fn new(waypoints: Vec<Vector<D>>, policy: ReportPolicy, seed: u64) -> Self {
        Self {
            waypoints,
            next_index: 0,
            policy,
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }
}

impl<const D: usize> Target<D> for Scripted<D> {
    fn name(&self) -> &'static str {
        "scripted"
    }
    fn act(&mut self, ctx: &Context<D>, _tracker: &dyn Tracker<D>) -> TargetAction<D> {
        let report = policy_report(self.policy, &mut self.rng, ctx);
        let mut q = ctx.q;
        let mut budget = ctx.dt;
        while budget > 0.0 && self.next_index < self.waypoints.len() {
            let w = self.waypoints[self.next_index];
            let d = (w - q).norm();
            if d <= budget {
                q = w;
                budget -= d;
                self.next_index += 1;
            } else {
                q += (w - q) * (budget / d);
                budget = 0.0;
            }
        }
        TargetAction {
            report,
            next: q,
            phase_end: false,
        }
    }
}

/// The phase strategy of the paper's lower bound. At the start of phase i
/// (distance d_i), on the isosceles triangle with apex Q(t_i), sides 2 d_i
/// (rounded up to a whole number of steps) and base 2h perpendicular to the axis P(t_i)Q(t_i), the target walks to
/// one end of the base, q_a or q_b, reporting its projection onto the axis
/// (the same reports for both ends: the tracker cannot tell them apart). It
/// picks the end by forward-simulating a clone of the tracker over the
/// phase and going to the side opposite to where the tracker ends up. The
/// half-base h is `alpha d_i / lambda` (relative error) or `eps` (absolute
/// error), each less the adversary margin. If a report would leave the
/// error bound (a faster tracker closed in), the phase ends early.
#[derive(Clone, Debug)]
pub struct Phase<const D: usize> {
    alpha: Option<f64>,
    alpha_played: f64,
    /// In R^3: the base of phase i lies along the direction turned by i
    /// times this angle about the axis (see [`Phase::turning`]).
    turn: Option<(f64, Turn<D>)>,
    /// Phases planned so far.
    planned: u64,
    plan: Option<PhasePlan<D>>,
    /// Tracker steps forward-simulated so far (plans and look-aheads).
    simulated: u64,
}

#[derive(Clone, Copy, Debug)]
struct PhasePlan<const D: usize> {
    start: Vector<D>,
    /// Unit direction of the walk (to q_a or q_b).
    dir: Vector<D>,
    /// Cosine of the walk's angle to the axis.
    cos: f64,
    axis: Vector<D>,
    /// The phase lasts `steps` steps of length `step` (= dt); `done` so far.
    steps: u64,
    done: u64,
    step: f64,
}

impl<const D: usize> Phase<D> {
    /// A phase target; `alpha` None uses `alpha_max(lambda, sigma)`.
    pub fn new(alpha: Option<f64>) -> Self {
        Self {
            alpha,
            alpha_played: alpha.unwrap_or(0.0),
            turn: None,
            planned: 0,
            plan: None,
            simulated: 0,
        }
    }

    fn plan(&mut self, ctx: &Context<D>, tracker: &dyn Tracker<D>) -> Option<PhasePlan<D>> {
        let axis = unit(&ctx.p, &ctx.q)?;
        let d = (ctx.q - ctx.p).norm();
        let h = match ctx.sensor {
            Sensor::Relative { lambda } => {
                let a = self
                    .alpha
                    .unwrap_or_else(|| crate::bounds::alpha_max(lambda, ctx.sigma));
                self.alpha_played = a;
                a * d / lambda * (1.0 - crate::sensor::ADVERSARY_MARGIN)
            }
            Sensor::Absolute { eps } => eps * (1.0 - crate::sensor::ADVERSARY_MARGIN),
            Sensor::Exact => 0.0,
        };
        // Sides 2 d_i, rounded up to whole steps so that the target never
        // takes a partial step while the tracker takes a full one.
        let steps = (2.0 * d / ctx.dt - 1e-9).ceil().max(1.0) as u64;
        let length = steps as f64 * ctx.dt;
        // The forward simulation stops where the game does: a phase longer
        // than the remaining horizon is played (and simulated) only up to it.
        let simulated_steps = steps.min(ctx.steps_left);
        self.simulated = self.simulated.saturating_add(simulated_steps);
        let cos = (1.0 - (h / length).powi(2)).max(0.0).sqrt();
        // Forward-simulate a clone with the reports both branches share.
        let mut clone = tracker.box_clone();
        let mut p = ctx.p;
        for k in 0..simulated_steps {
            let report = ctx.q + axis * (k as f64 * ctx.dt * cos);
            p = clone.step(&ctx.view(k, &p, &report));
        }
        let lateral = (p - ctx.q) - axis * (p - ctx.q).dot(&axis);
        // Opposite to the tracker's lateral offset; an offset at rounding
        // level (the tracker on the axis) has no direction: take a fixed one.
        let side = match self.turn {
            // The base along the turned direction b, its end on the side
            // away from the tracker: |p - q_c|^2 + h^2 - 2 h (p - q_c).(+-b)
            // is at least |p - q_c|^2 + h^2, so the phase's bound holds.
            Some((angle, turn)) => {
                let b = turn(&axis, angle * self.planned as f64);
                // An offset at rounding level has no side: keep +b.
                if lateral.dot(&b) > 1e-9 * d {
                    -b
                } else {
                    b
                }
            }
            None if lateral.norm() > 1e-9 * d => {
                let s = -lateral - axis * (-lateral).dot(&axis);
                s / s.norm()
            }
            None => perpendicular(&axis),
        };
        self.planned += 1;
        let end = ctx.q + axis * (length * cos) + side * h;
        let dir = (end - ctx.q) / (end - ctx.q).norm();
        Some(PhasePlan {
            start: ctx.q,
            dir,
            cos,
            axis,
            steps,
            done: 0,
            step: ctx.dt,
        })
    }
}

/// How a phase target turns its base: the unit vector perpendicular to
/// the axis at an angle about it.
type Turn<const D: usize> = fn(&Vector<D>, f64) -> Vector<D>;

impl Phase<3> {
    /// A phase target in R^3 that turns its base by `angle` about the axis
    /// each phase (choosing the base's end away from the tracker as
    /// before), so that the game leaves every plane.
    pub fn turning(alpha: Option<f64>, angle: f64) -> Self {
        Self {
            turn: Some((angle, turned)),
            ..Self::new(alpha)
        }
    }
}

impl<const D: usize> Target<D> for Phase<D> {
    fn name(&self) -> &'static str {
        "phase"
    }
    fn forward_steps(&self) -> u64 {
        self.simulated
    }
    fn alpha(&self) -> Option<f64> {
        Some(self.alpha_played)
    }
    fn act(&mut self, ctx: &Context<D>, tracker: &dyn Tracker<D>) -> TargetAction<D> {
        if self.plan.is_none() {
            self.plan = self.plan(ctx, tracker);
        }
        let Some(plan) = self.plan.as_mut() else {
            return TargetAction {
                report: ctx.q,
                next: ctx.q,
                phase_end: false,
            };
        };
        let report = plan.start + plan.axis * (plan.done as f64 * plan.step * plan.cos);
        plan.done += 1;
        let walked = plan.done as f64 * plan.step;
        let next = plan.start + plan.dir * walked;
        let mut phase_end = plan.done >= plan.steps;
        if !phase_end {
            // Look ahead with a clone of the tracker: if the next report
            // would leave the error bound, end the phase now instead.
            self.simulated += 1;
            let p_next = tracker.box_clone().step(&ctx.view(0, &ctx.p, &report));
            let next_report = plan.start + plan.axis * (walked * plan.cos);
            if (next - next_report).norm() > ctx.sensor.aim((next - p_next).norm()) {
                phase_end = true;
            }
        }
        if phase_end {
            self.plan = None;
        }
        TargetAction {
            report,
            next,
            phase_end,
        }
    }
}
