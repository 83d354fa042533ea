//! Sensors: the error bound of a report as a function of the true state.

use crate::Vector;
use rand::Rng;

/// Adversaries aim this far inside the bound (report at `1 - margin` of the
/// allowed error), so that no honest run trips the check.
pub const ADVERSARY_MARGIN: f64 = 1e-9;

/// The localization model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sensor {
    /// The report is the true position.
    Exact,
    /// Relative error: `d(Q, Q~) <= D / lambda` with D the distance between
    /// the players (Euclidean in the plane; geodesic among obstacles, where
    /// the game supplies the distance).
    Relative {
        /// Localization precision, at least 1.
        lambda: f64,
    },
    /// Absolute error (Rote's model): `d(Q, Q~) <= eps`.
    Absolute {
        /// The error bound, positive.
        eps: f64,
    },
}

impl Sensor {
    /// The largest allowed report error when the players are `distance` apart.
    pub fn radius(&self, distance: f64) -> f64 {
        match *self {
            Sensor::Exact => 0.0,
            Sensor::Relative { lambda } => distance / lambda,
            Sensor::Absolute { eps } => eps,
        }
    }

    /// The radius an adversary aims at (inside by [`ADVERSARY_MARGIN`]).
    pub fn aim(&self, distance: f64) -> f64 {
        self.radius(distance) * (1.0 - ADVERSARY_MARGIN)
    }

    /// The name used on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Sensor::Exact => "exact",
            Sensor::Relative { .. } => "relative",
            Sensor::Absolute { .. } => "absolute",
        }
    }

    /// lambda, if relative.
    pub fn lambda(&self) -> Option<f64> {
        match *self {
            Sensor::Relative { lambda } => Some(lambda),
            _ => None,
        }
    }
}

/// How a non-adversarial target reports its position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReportPolicy {
    /// The true position.
    Truth,
    /// Uniformly at random in the error ball (seeded).
    Uniform,
    /// Offset perpendicular to the line tracker→target, at the largest
    /// allowed error (less the adversary margin).
    Perpendicular,
}

/// A point uniformly distributed in the ball of radius `r` around `c`.
pub fn uniform_in_ball<const D: usize>(rng: &mut impl Rng, c: &Vector<D>, r: f64) -> Vector<D> {
    loop {
        let mut v = Vector::<D>::zeros();
        for i in 0..D {
            v[i] = rng.random::<f64>() * 2.0 - 1.0;
        }
        if v.norm_squared() <= 1.0 {
            return c + v * r;
        }
    }
}
