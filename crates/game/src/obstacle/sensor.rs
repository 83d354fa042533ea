//! How report errors are measured among obstacles.

/// How report errors are measured among obstacles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleSensor {
    /// `|Q - Q~| <= |P - Q| / lambda` (both Euclidean), Q~ in free space.
    Euclidean {
        /// Localization precision, at least 1.
        lambda: f64,
    },
    /// `d_g(Q, Q~) <= d_g(P, Q) / lambda` (path-proportionate error; the
    /// command line's `geodesic` sensor).
    PathProportional {
        /// Localization precision, at least 1.
        lambda: f64,
    },
}

impl ObstacleSensor {
    /// lambda.
    pub fn lambda(&self) -> f64 {
        match *self {
            ObstacleSensor::Euclidean { lambda } | ObstacleSensor::PathProportional { lambda } => {
                lambda
            }
        }
    }

    /// The command-line name.
    pub fn name(&self) -> &'static str {
        match self {
            ObstacleSensor::Euclidean { .. } => "relative",
            ObstacleSensor::PathProportional { .. } => "geodesic",
        }
    }
}
