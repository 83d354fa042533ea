//! The decoy target on the comb ([`trackability_gadgets::DecoyComb`]): runs along
//! the corridor at full speed and reports into the nearest tooth, as deep
//! as the error bound allows. Against ModifiedGreedy, whose phases start
//! when the target passes a tooth, this attains the upper bound
//! 2/(lambda + 1) on the per-phase rate.

use crate::obstacle::{MoveError, ObstacleAction, ObstacleTarget, ObstacleTracker, TargetView};
use crate::sensor::ADVERSARY_MARGIN;
use std::sync::Arc;
use trackability_gadgets::Comb;
use trackability_geometry::Point;

/// The decoy target.
#[derive(Clone, Debug)]
pub struct DecoyTarget {
    comb: Arc<Comb>,
    lambda: f64,
}

impl DecoyTarget {
    /// The target on `comb` for precision `lambda`.
    pub fn new(comb: Arc<Comb>, lambda: f64) -> Self {
        Self { comb, lambda }
    }
}

impl ObstacleTarget for DecoyTarget {
    fn name(&self) -> &'static str {
        "decoy"
    }

    fn act(
        &mut self,
        view: &TargetView<'_>,
        _t: &dyn ObstacleTracker,
    ) -> Result<ObstacleAction, MoveError> {
        let (world, p, q, d, dt) = (view.world, view.p, view.q, view.d()?, view.dt);
        let w = self.comb.half_width;
        // Along the corridor, the geodesic and Euclidean distances from the
        // tooth's base agree; min(d, |p - q|) keeps both sensors' bounds.
        let allowed = (1.0 - ADVERSARY_MARGIN) * d.min((p - q).norm()) / self.lambda;
        let tooth = self
            .comb
            .teeth
            .iter()
            .min_by(|a, b| (a.base.x - q.x).abs().total_cmp(&(b.base.x - q.x).abs()));
        let report = match tooth {
            Some(t) => {
                let depth = (allowed - (t.base.x - q.x).abs()).min(t.depth - 2.0 * w);
                if depth > 0.0 {
                    Point::new(t.base.x, depth)
                } else {
                    q
                }
            }
            None => q,
        };
        let ahead = Point::new(q.x + dt, q.y);
        let next = if world.domain.contains(ahead) {
            ahead
        } else {
            q
        };
        Ok(ObstacleAction {
            report,
            next,
            phase_end: false,
        })
    }
}
