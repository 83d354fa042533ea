//! Targets among obstacles: each reports and moves once per step; the
//! simulator checks both. Twins of the plane game's targets, prefixed
//! `Geodesic`.

use super::{MoveError, ObstacleTracker, ObstacleView, World};
use std::cell::OnceCell;
use trackability_geometry::{Path, Point};

/// What a target among obstacles sees in one step.
#[derive(Clone, Copy)]
pub struct TargetView<'a> {
    /// The domain and the engine.
    pub world: &'a World,
    /// The time at the start of the step.
    pub t: f64,
    /// The time step.
    pub dt: f64,
    /// The tracker's speed limit.
    pub sigma: f64,
    /// The sensor's lambda (the target knows the bound).
    pub lambda: f64,
    /// The tracker's position.
    pub p: Point,
    /// The target's position.
    pub q: Point,
    /// The players' geodesic distance, once measured ([`TargetView::d`]).
    pub(crate) d: &'a OnceCell<f64>,
}

impl<'a> TargetView<'a> {
    /// The players' geodesic distance at the start of the step. The
    /// simulator measures it where a rule, a recorded sample or a strategy
    /// needs it, once a step: a target that does not ask does not pay for
    /// it.
    ///
    /// # Errors
    /// The engine finds no path between the players (the simulator checked
    /// that they lie in one component, so only an engine disagreeing with
    /// the domain gets here) or refuses a point.
    pub fn d(&self) -> Result<f64, MoveError> {
        players_distance(self.world, self.p, self.q, self.d)
    }

    /// What the tracker sees `k` steps after this one, at `p`, observing
    /// `observed` (for forward simulations of a tracker's copy).
    pub fn tracker_view(&self, k: u64, p: Point, observed: Point) -> ObstacleView<'a> {
        ObstacleView {
            world: self.world,
            t: self.t + k as f64 * self.dt,
            dt: self.dt,
            sigma: self.sigma,
            lambda: self.lambda,
            p,
            observed,
        }
    }
}

/// The geodesic distance from `p` to `q`, from `known` if it holds it,
/// else measured and kept there: the one way the simulator and the targets
/// measure the players' distance.
///
/// # Errors
/// As [`TargetView::d`].
pub(crate) fn players_distance(
    world: &World,
    p: Point,
    q: Point,
    known: &OnceCell<f64>,
) -> Result<f64, MoveError> {
    if let Some(&d) = known.get() {
        return Ok(d);
    }
    let d = world
        .distance(p, q)?
        .ok_or(MoveError::Unreachable { x: q.x, y: q.y })?;
    Ok(*known.get_or_init(|| d))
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
        view: &TargetView<'_>,
        tracker: &dyn ObstacleTracker,
    ) -> Result<ObstacleAction, MoveError>;
    /// How many tracker steps this target has forward-simulated so far
    /// (counted against [`super::ObstacleConfig::max_steps`]).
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
pub struct GeodesicFlee {
    /// lambda of the sensor (the target knows the bound).
    pub lambda: f64,
}

impl GeodesicFlee {
    /// The direction of the shortest path from the tracker at its end (None
    /// where the players stand on one point).
    fn direction(
        world: &World,
        p: Point,
        q: Point,
    ) -> Result<Option<nalgebra::Vector2<f64>>, MoveError> {
        let path = world
            .path(p, q)?
            .ok_or(MoveError::Unreachable { x: q.x, y: q.y })?;
        let n = path.points.len();
        let last = if n >= 2 { path.points[n - 2] } else { p };
        let d = q - last;
        let len = d.norm();
        Ok((len > 0.0).then(|| d / len))
    }
}

impl ObstacleTarget for GeodesicFlee {
    fn name(&self) -> &'static str {
        "flee"
    }
    fn act(
        &mut self,
        view: &TargetView<'_>,
        _t: &dyn ObstacleTracker,
    ) -> Result<ObstacleAction, MoveError> {
        let (world, p, q, d, dt) = (view.world, view.p, view.q, view.d()?, view.dt);
        let Some(u) = Self::direction(world, p, q)? else {
            return Ok(ObstacleAction {
                report: q,
                next: q,
                phase_end: false,
            });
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
        Ok(ObstacleAction {
            report,
            next,
            phase_end: false,
        })
    }
}

/// Visits waypoints in order along shortest paths at unit speed, one
/// straight piece per step, reporting the truth; then stays.
#[derive(Clone, Debug)]
pub struct GeodesicWaypoints {
    points: Vec<Point>,
    next: usize,
}

impl GeodesicWaypoints {
    /// A target visiting `points` in order.
    pub fn new(points: Vec<Point>) -> Self {
        Self { points, next: 0 }
    }
}

impl ObstacleTarget for GeodesicWaypoints {
    fn name(&self) -> &'static str {
        "scripted"
    }
    fn act(
        &mut self,
        view: &TargetView<'_>,
        _t: &dyn ObstacleTracker,
    ) -> Result<ObstacleAction, MoveError> {
        let (world, q, dt) = (view.world, view.q, view.dt);
        while self.next < self.points.len() && self.points[self.next] == q {
            self.next += 1;
        }
        let next = match self.points.get(self.next) {
            Some(&goal) => match world.path(q, goal)? {
                Some(path) => first_step(&path, dt),
                None => {
                    return Err(MoveError::Unreachable {
                        x: goal.x,
                        y: goal.y,
                    })
                }
            },
            None => q,
        };
        Ok(ObstacleAction {
            report: q,
            next,
            phase_end: false,
        })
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
