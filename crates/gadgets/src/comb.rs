//! The decoy comb: the environment in which ModifiedGreedy's upper bound
//! 2/(lambda + 1) is tight (it is not one of the paper's gadgets; the
//! paper proves the bound without showing that it is attained).
//!
//! A straight corridor along the x axis with dead-end teeth going up from
//! it at x_0 < x_1 < ... The target runs along the corridor at full speed.
//! At the start of each of ModifiedGreedy's phases it stands at a tooth's
//! base and reports the point d_i/lambda deep inside the tooth (the error
//! allowed): the tracker walks D + D/lambda, the last D/lambda into the dead
//! end, while the target runs D(1 + 1/lambda) on. The phase ends with
//! D_(i+1) = D_i (1 + 2/lambda): rate (2 D/lambda)/(D (1 + 1/lambda)) =
//! 2/(lambda + 1), the bound. So the teeth stand at x_(i+1) = x_i + D_i (1 +
//! 1/lambda), D_i = d0 (1 + 2/lambda)^i, with the tracker starting at x = 0
//! and the target at x_0 = d0.

use crate::branching::union_domain;
use crate::phase::{check_lambda, check_positive};
use crate::ribbon::thick;
use crate::GadgetError;
use std::sync::Arc;
use trackability_geometry::{Domain, Point};

/// Builder of a [`Comb`].
///
/// ```
/// # fn main() -> Result<(), trackability_gadgets::GadgetError> {
/// use trackability_gadgets::DecoyComb;
/// let c = DecoyComb::new(4.0, 1.0).with_phases(3).build()?;
/// assert_eq!(c.teeth.len(), 4);
/// # Ok(()) }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct DecoyComb {
    lambda: f64,
    d0: f64,
    phases: usize,
}

/// One tooth: its base on the corridor's centerline and its depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tooth {
    /// Where the tooth leaves the corridor.
    pub base: Point,
    /// The design distance D_i at which the target reports into it.
    pub d: f64,
    /// How deep the tooth goes (more than d/lambda).
    pub depth: f64,
}

/// A built comb.
#[derive(Clone, Debug)]
pub struct Comb {
    /// Free space.
    pub domain: Arc<Domain>,
    /// The tracker's start.
    pub start: Point,
    /// The target's start (the first tooth's base).
    pub target_start: Point,
    /// The teeth, in order along the corridor.
    pub teeth: Vec<Tooth>,
    /// The corridors' half-width.
    pub half_width: f64,
    /// The time the schedule takes (phases 0 to n-1).
    pub duration: f64,
}

impl DecoyComb {
    /// A comb for precision `lambda` and start distance `d0`.
    pub fn new(lambda: f64, d0: f64) -> Self {
        Self {
            lambda,
            d0,
            phases: 5,
        }
    }

    /// The number of phases (teeth = phases + 1; default 5).
    pub fn with_phases(mut self, n: usize) -> Self {
        self.phases = n;
        self
    }

    /// Builds the comb.
    ///
    /// # Errors
    /// lambda < 1, d0 not positive, no phase or more than 64.
    pub fn build(self) -> Result<Comb, GadgetError> {
        check_lambda(self.lambda)?;
        check_positive("d0", self.d0)?;
        if self.phases == 0 || self.phases > 64 {
            return Err(GadgetError::Parameter {
                name: "phases",
                value: self.phases as f64,
                why: "between 1 and 64 phases",
            });
        }
        let l = self.lambda;
        let w = self.d0 / (64.0 * l);
        let mut teeth = Vec::new();
        let (mut x, mut d, mut duration) = (self.d0, self.d0, 0.0);
        for i in 0..=self.phases {
            teeth.push(Tooth {
                base: Point::new(x, 0.0),
                d,
                depth: 1.25 * d / l + 4.0 * w,
            });
            if i < self.phases {
                duration += d * (1.0 + 1.0 / l);
                x += d * (1.0 + 1.0 / l);
                d *= 1.0 + 2.0 / l;
            }
        }
        let end = x + d;
        let mut pieces = vec![thick(Point::origin(), Point::new(end, 0.0), w, true)];
        for t in &teeth {
            pieces.push(thick(t.base, Point::new(t.base.x, t.depth), w, true));
        }
        let domain = Arc::new(union_domain(&pieces)?);
        Ok(Comb {
            domain,
            start: Point::origin(),
            target_start: teeth[0].base,
            teeth,
            half_width: w,
            duration,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn teeth_follow_the_schedule_and_bad_input_is_refused() {
        let c = DecoyComb::new(2.0, 1.0).with_phases(2).build().unwrap();
        let xs: Vec<f64> = c.teeth.iter().map(|t| t.base.x).collect();
        assert_eq!(xs, vec![1.0, 2.5, 5.5]);
        assert!(c.domain.contains(Point::new(5.5, 0.6 * 4.0 / 2.0)));
        assert!(matches!(
            DecoyComb::new(0.5, 1.0).build(),
            Err(GadgetError::Parameter { name: "lambda", .. })
        ));
        assert!(matches!(
            DecoyComb::new(2.0, 1.0).with_phases(0).build(),
            Err(GadgetError::Parameter { name: "phases", .. })
        ));
    }
}
